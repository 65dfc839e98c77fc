"""The sinusoid scenarios start where the paper says (Sect. 6.2, Fig. 6-7): "the initial state
coincides with the initial desired state".

For the diving model's state (z, theta, q) and z' = -u0 sin(theta), the desired state of a
reference z_d(t) is z_d, theta_d = -asin(z_d'/u0) and q_d = theta_d'. The sine block's closed
form y = offset + A sin(w t + phase) gives them at t = 0 here, written out independently of the
block; the shipped diagrams must hold the same (z0, theta0, q0), and the run must start there.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from blocks.core.load.loader import load

TUNED = [f"diagrams/{c}_{k}.yaml" for k in ("sine_slow", "sine_disturbed")
         for c in ("anfsmc", "fsmc")]


def desired_state(ref, u0, t=0.0):
    """(z_d, theta_d, q_d) of the sine reference at t, from its closed form."""
    w = 2.0 * math.pi * ref.frequency
    arg = w * t + ref.phase
    z = ref.offset + ref.amplitude * math.sin(arg)
    zd = ref.amplitude * w * math.cos(arg)
    zdd = -ref.amplitude * w * w * math.sin(arg)
    theta = -math.asin(zd / u0)
    q = -(zdd / u0) / math.sqrt(1.0 - (zd / u0) ** 2)      # d/dt of -asin(z_d'/u0)
    return z, theta, q


@pytest.mark.parametrize("path", TUNED)
def test_shipped_sinusoids_start_in_the_desired_state(repo, path):
    df = load(repo / path, ["simulation.t_end=0.05", "simulation.dt=0.01",
                            "simulation.log_every=1"])
    ref, plant = df.diagram.blocks["ref"], df.diagram.blocks["plant"]
    want = desired_state(ref, float(plant.u0))
    assert want[1] == pytest.approx(-math.radians(24.76), abs=math.radians(0.01))
    got = (float(plant.z0), float(plant.theta0), float(plant.q0))
    assert got == pytest.approx(want, abs=1e-12)
    # the same by a finite difference of theta_d(t), and at the first logged sample
    h = 1e-5
    q_fd = (desired_state(ref, plant.u0, h)[1] - desired_state(ref, plant.u0, -h)[1]) / (2 * h)
    assert q_fd == pytest.approx(want[2], abs=1e-8)
    from blocks.app.runner import simulator_for
    res = simulator_for(df).run(seed=0)
    start = (res["plant.z"][0], res["plant.theta"][0], res["plant.q"][0])
    assert start == pytest.approx(want, abs=1e-12)
    # kinematics: the vehicle's depth rate at t = 0 is the reference's
    assert -float(plant.u0) * math.sin(start[1]) == pytest.approx(
        ref.amplitude * 2 * math.pi * ref.frequency, rel=1e-12)


@pytest.mark.parametrize("path", ["diagrams/anfsmc_sine_paper.yaml",
                                  "diagrams/fsmc_sine_paper.yaml"])
def test_the_printed_sinusoid_has_no_desired_pitch_and_starts_level(repo, path):
    df = load(repo / path)
    ref, plant = df.diagram.blocks["ref"], df.diagram.blocks["plant"]
    assert ref.amplitude * 2 * math.pi * ref.frequency > plant.u0   # |z_d'(0)| > u0
    with pytest.raises(ValueError):
        desired_state(ref, float(plant.u0))
    assert (plant.z0, plant.theta0, plant.q0) == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("ctrl", ["anfsmc", "fsmc"])
def test_slow_sinusoid_from_the_desired_state_meets_its_lines(repo, ctrl):
    """Issue 9's lines on the clean slow sinusoid: TV(delta) <= 2 rad over the run and an RMS
    error <= 0.02 m over the last period (20-40 s); written out from their definitions."""
    df = load(repo / f"diagrams/{ctrl}_sine_slow.yaml",
              ["simulation.dt=0.01", "simulation.log_every=1"])
    from blocks.app.runner import simulator_for
    res = simulator_for(df).run(seed=0)
    delta = np.asarray(res["stern.y"])
    assert float(np.sum(np.abs(np.diff(delta)))) <= 2.0
    late = res.t >= 20.0
    e = np.asarray(res["ref.y"])[late] - np.asarray(res["plant.z"])[late]
    assert float(np.sqrt(np.mean(e ** 2))) <= 0.02

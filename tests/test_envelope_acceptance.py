"""Issue 24's acceptance lines that are cheap: the shipped tuned diagrams as C-backend
batches at dt = 0.01 s (the controllers' period).

* every step from 0.5 m to 20 m at the nominal plant: overshoot <= 3 %, TV(delta) <= 2 rad,
  and the pitch inside the envelope's 50 deg (to 0.1 deg);
* the 32 corners of the five plant factors at +-30 % on the 2 m and 5 m steps: no
  divergence, overshoot <= 10 %.

The ratios to the open-loop optimum need `divesim bound` (minutes per step): they are
measured by tools/envelope_report.py and `divesim compare` (docs/reproduction.md). The
measures are written out here from their definitions, not taken from the code's metrics.
"""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from blocks.auv import envelope
from blocks.batch.batch import batch_run
from blocks.core.load.loader import load

HEIGHTS = (0.5, 1.0, 2.0, 3.5, 5.0, 8.0, 12.0, 20.0)
FACTORS = ("plant.k_B", "plant.k_Mq", "plant.k_Mds", "plant.k_Iy", "plant.k_Mqdot")


def lanes(repo, ctrl, values):
    df = load(repo / "diagrams" / f"{ctrl}_dive_5m.yaml",
              ["simulation.dt=0.01", "simulation.log_every=1", "simulation.backend=c"])
    n = len(next(iter(values.values())))
    data = {k: v for k, v in df.data.items() if k != "sweep"}
    res = batch_run(data, df.path, df.simulation,
                    {k: np.asarray(v, float) for k, v in values.items()}, [0] * n,
                    ["ref.y", "plant.z", "plant.theta", "stern.y"], 0)
    return res, n


def overshoot_pct(z, h):
    return 100.0 * max(0.0, float(np.max(z)) - h) / h


@pytest.mark.parametrize("ctrl", ["anfsmc", "fsmc"])
def test_every_step_from_half_a_metre_to_20_m_meets_its_lines(repo, ctrl):
    res, n = lanes(repo, ctrl, {"ref.final": list(HEIGHTS)})
    assert not np.any(np.isfinite(res.diverged))
    for i, h in enumerate(HEIGHTS):
        z = res["plant.z"][i]
        delta = res["stern.y"][i]
        assert overshoot_pct(z, h) <= 3.0, h
        assert float(np.sum(np.abs(np.diff(delta)))) <= 2.0, h
        assert np.abs(res["plant.theta"][i]).max() <= envelope.THETA_MAX + math.radians(0.1), h
        assert abs(z[-1] - h) < 0.01 * h, h        # settled by the end


@pytest.mark.parametrize("ctrl", ["anfsmc", "fsmc"])
def test_the_32_corners_at_30_percent_do_not_diverge_or_overshoot_10_percent(repo, ctrl):
    corners = np.array(list(itertools.product((0.7, 1.3), repeat=5)))
    for h in (2.0, 5.0):
        values = {f: corners[:, j] for j, f in enumerate(FACTORS)}
        values["ref.final"] = np.full(len(corners), h)
        res, n = lanes(repo, ctrl, values)
        assert not np.any(np.isfinite(res.diverged)), h
        worst = max(overshoot_pct(res["plant.z"][i], h) for i in range(n))
        assert worst <= 10.0, (h, worst)


def test_every_shipped_stern_plane_limit_is_the_envelopes(repo):
    """blocks/auv/envelope.py states the stern-plane limit once; every shipped dive
    diagram's saturation feeding plant.delta holds the same figure (25 deg)."""
    from blocks.auv.bound import problem_from_file
    files = sorted((repo / "diagrams").glob("*_dive_*.yaml")) + sorted(
        (repo / "diagrams" / "envelope").glob("*.yaml")) + sorted(
        (repo / "diagrams" / "paper").glob("*_dive_*.yaml"))
    files = [f for f in files if "fmu" not in f.name and "sub" not in f.name]
    assert len(files) > 20
    for f in files:
        p = problem_from_file(load(f), cell=0.02, reference="ref.y")
        assert p.lower == pytest.approx(-envelope.DELTA_MAX, abs=1e-15), f.name
        assert p.upper == pytest.approx(envelope.DELTA_MAX, abs=1e-15), f.name

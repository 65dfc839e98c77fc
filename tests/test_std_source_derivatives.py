"""The reference sources' derivative outputs y_dot, y_ddot against analytic derivatives."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import cumulative_trapezoid

from blocks.core import Diagram, simulate
from blocks.std.sources import Ramp, Sine, Staircase, Step

DT = 1e-3


def run(block, t_end=6.0):
    d = Diagram("src")
    d.add(block)
    return simulate(d, t_end=t_end, dt=DT)


@settings(max_examples=25, deadline=None)
@given(amp=st.floats(-3, 3), freq=st.floats(0.0, 2.0), phase=st.floats(-math.pi, math.pi),
       offset=st.floats(-5, 5))
def test_sine_derivatives_are_the_analytic_ones(amp, freq, phase, offset):
    res = run(Sine("s", amplitude=amp, frequency=freq, phase=phase, offset=offset), 2.0)
    w = 2 * math.pi * freq
    t = res.t
    assert np.allclose(res["s.y_dot"], amp * w * np.cos(w * t + phase), atol=1e-12, rtol=1e-12)
    assert np.allclose(res["s.y_ddot"], -amp * w * w * np.sin(w * t + phase), atol=1e-12,
                       rtol=1e-12)


def test_sine_derivatives_integrate_back_to_the_signal():
    res = run(Sine("s", amplitude=2.0, frequency=0.05, phase=0.3, offset=1.0), 20.0)
    for f, df in (("s.y", "s.y_dot"), ("s.y_dot", "s.y_ddot")):
        rebuilt = res[f][0] + cumulative_trapezoid(res[df], res.t, initial=0.0)
        assert np.max(np.abs(rebuilt - res[f])) < 1e-6


def test_ramp_rate_is_the_slope_from_its_start():
    res = run(Ramp("r", slope=-0.7, t_start=1.5, initial=2.0), 4.0)
    t = res.t
    assert np.array_equal(res["r.y_dot"], np.where(t >= 1.5 - 1e-12, -0.7, 0.0))
    assert np.all(res["r.y_ddot"] == 0.0)
    rebuilt = 2.0 + cumulative_trapezoid(res["r.y_dot"], t, initial=0.0)
    # the trapezoid smears the kink over one step: half a step's worth of slope
    assert np.max(np.abs(rebuilt - res["r.y"])) <= 0.7 * DT / 2 + 1e-12


@pytest.mark.parametrize("block", [Step("s", t_step=1.0, initial=1.0, final=5.0),
                                   Staircase("s", times=[0, 1, 2], values=[2, 5, 3])])
def test_piecewise_constant_references_have_zero_derivatives(block):
    res = run(block, 3.0)
    assert np.ptp(res["s.y"]) > 0  # the jumps are there ...
    assert np.all(res["s.y_dot"] == 0.0) and np.all(res["s.y_ddot"] == 0.0)  # ... not impulses


def test_batch_lanes_give_each_variant_its_derivative():
    from blocks.core import Simulator
    amp = np.array([0.5, 1.0, 2.0])
    d = Diagram("src")
    d.add(Sine("s", amplitude=amp, frequency=0.2))
    res = Simulator(d, DT, 1.0, lanes=3).run()
    w = 2 * math.pi * 0.2
    for i, a in enumerate(amp):
        assert np.allclose(res["s.y_dot"][i], a * w * np.cos(w * res.t), atol=1e-12)

"""Orders of accuracy of the fixed-step solvers against analytic solutions.

References are closed-form: no output of the code under test is used as truth.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from blocks.core import Diagram, simulate
from blocks.std.dynamic import Integrator, StateSpace
from blocks.std.math import Gain
from blocks.std.sources import Sine

ORDERS = {"euler": 1, "heun": 2, "rk4": 4}
T_END = 2.0


def decay_diagram(lam: float = -1.0) -> Diagram:
    """y' = lam y, y(0) = 1, as an integrator with a gain in feedback."""
    d = Diagram("decay")
    d.add(Integrator("i", initial=1.0))
    d.add(Gain("g", k=lam))
    d.connect("i.y", "g.u")
    d.connect("g.y", "i.u")
    return d


# Forced harmonic oscillator x'' + w0^2 x = F sin(w t), x(0) = X0, x'(0) = V0.
W0, F, FREQ, X0, V0 = 1.0, 1.0, 0.3, 1.0, -0.5
W = 2 * math.pi * FREQ


def oscillator_diagram() -> Diagram:
    d = Diagram("oscillator")
    d.add(Sine("f", amplitude=F, frequency=FREQ))
    d.add(StateSpace("osc", A=[[0.0, 1.0], [-W0 ** 2, 0.0]], B=[[0.0], [1.0]],
                     C=[[1.0, 0.0]], D=[[0.0]], x0=[X0, V0]))
    d.connect("f.y", "osc.u")
    return d


def oscillator_exact(t):
    p = F / (W0 ** 2 - W ** 2)
    return X0 * np.cos(W0 * t) + (V0 - p * W) / W0 * np.sin(W0 * t) + p * np.sin(W * t)


def value_at(result, name: str, t: float) -> float:
    i = int(np.argmin(np.abs(result.t - t)))
    assert abs(result.t[i] - t) < 1e-9
    return float(result[name][i])


def slope(dts, errors) -> float:
    return float(np.polyfit(np.log(dts), np.log(errors), 1)[0])


DTS = {"euler": [0.02, 0.01, 0.005, 0.0025],
       "heun": [0.05, 0.025, 0.02, 0.0125, 0.01],
       "rk4": [0.1, 0.05, 0.04, 0.025, 0.02]}


@pytest.mark.parametrize("solver", ORDERS)
def test_order_on_exponential_decay(solver):
    errors = []
    for dt in DTS[solver]:
        r = simulate(decay_diagram(), T_END, dt, solver=solver, log=["i.y"])
        errors.append(abs(value_at(r, "i.y", T_END) - math.exp(-T_END)))
    assert slope(DTS[solver], errors) == pytest.approx(ORDERS[solver], abs=0.3)


@pytest.mark.parametrize("solver", ORDERS)
def test_order_on_forced_oscillator(solver):
    """A time-dependent input: the source must be evaluated at the stage times."""
    errors = []
    for dt in DTS[solver]:
        r = simulate(oscillator_diagram(), T_END, dt, solver=solver, log=["osc.y"])
        errors.append(abs(value_at(r, "osc.y", T_END) - oscillator_exact(T_END)))
    assert slope(DTS[solver], errors) == pytest.approx(ORDERS[solver], abs=0.3)


@pytest.mark.parametrize("solver", ORDERS)
def test_stability_polynomial_of_each_method(solver):
    """For y' = lam y each explicit RK step multiplies y by the method's R(lam h) exactly."""
    lam, dt, n = -0.7, 0.1, 20
    z = lam * dt
    R = {"euler": 1 + z, "heun": 1 + z + z * z / 2,
         "rk4": 1 + z + z * z / 2 + z ** 3 / 6 + z ** 4 / 24}[solver]
    r = simulate(decay_diagram(lam), n * dt, dt, solver=solver, log=["i.y"])
    np.testing.assert_allclose(r["i.y"], R ** np.arange(n + 1), rtol=1e-13, atol=0)
    np.testing.assert_allclose(r.t, dt * np.arange(n + 1), rtol=0, atol=1e-12)


def test_rk4_oscillator_is_accurate_over_the_whole_run():
    r = simulate(oscillator_diagram(), 10.0, 0.01, solver="rk4", log=["osc.y"])
    np.testing.assert_allclose(r["osc.y"], oscillator_exact(r.t), rtol=0, atol=1e-8)


@pytest.mark.parametrize("solver", ORDERS)
def test_step_input_on_a_step_boundary_is_integrated_exactly(solver):
    """A step at t_s = 0.5 (a multiple of dt) integrates to exactly t - t_s.

    Over [t_k, t_k + dt] with t_k + dt = t_s the input is the value before the
    step (Simulink holds a discontinuous source's mode over the minor steps);
    any stage that sees the new value adds an O(dt) error, which ruins the
    order of every method for step inputs.
    """
    from blocks.std.sources import Step
    d = Diagram("step")
    d.add(Step("s", t_step=0.5, initial=0.0, final=1.0))
    d.add(Integrator("i"))
    d.connect("s.y", "i.u")
    r = simulate(d, 1.0, 0.1, solver=solver, log=["i.y"])
    np.testing.assert_allclose(r["i.y"], np.maximum(r.t - 0.5, 0.0), rtol=0, atol=1e-12)


@pytest.mark.parametrize("t_step,dt,n", [(0.5, 0.1, 10), (0.33, 0.03, 20), (0.9, 0.3, 6),
                                         (2.7, 0.3, 12)])
def test_step_time_written_as_a_multiple_of_dt_switches_on_that_sample(t_step, dt, n):
    """t_step = m*dt in decimal: the step is at sample m, although m*dt may round below t_step."""
    from blocks.std.sources import Step
    m = round(t_step / dt)
    d = Diagram("step")
    d.add(Step("s", t_step=t_step, initial=0.0, final=1.0))
    d.add(Integrator("i"))
    d.connect("s.y", "i.u")
    r = simulate(d, n * dt, dt, solver="rk4", log=["s.y", "i.y"])
    np.testing.assert_array_equal(r["s.y"], (np.arange(n + 1) >= m).astype(float))
    assert r["i.y"][-1] == pytest.approx((n - m) * dt, abs=1e-12)

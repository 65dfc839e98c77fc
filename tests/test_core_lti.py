"""Linear loops against python-control (an independent LTI solver)."""
from __future__ import annotations

import control
import numpy as np
import pytest

from blocks.core import Diagram, simulate
from blocks.std.dynamic import StateSpace, TransferFcn
from blocks.std.math import Gain, Sum
from blocks.std.sources import Ramp, Step

DT, T_END = 0.005, 10.0  # RK4 global error ~1e-10 here; tolerance 1e-8
NUM, DEN, K = [2.0, 1.0], [1.0, 0.8, 2.0, 0.5], 1.5  # (2s+1)/(s^3+0.8s^2+2s+0.5)


def closed_loop(source) -> Diagram:
    """r -> sum(+,-) -> gain K -> G(s) -> y, y fed back to the sum."""
    d = Diagram("loop")
    d.add(source)
    d.add(Sum("e", signs="+-"))
    d.add(Gain("k", k=K))
    d.add(TransferFcn("g", num=NUM, den=DEN))
    d.connect("r.y", "e.u1")
    d.connect("g.y", "e.u2")
    d.connect("e.y", "k.u")
    d.connect("k.y", "g.u")
    return d


def reference_loop():
    return control.feedback(K * control.tf(NUM, DEN), 1)


def test_closed_loop_step_matches_python_control():
    r = simulate(closed_loop(Step("r", final=1.0)), T_END, DT, solver="rk4")
    ref = control.step_response(reference_loop(), T=r.t)
    np.testing.assert_allclose(r["g.y"], np.squeeze(ref.outputs), rtol=0, atol=1e-8)
    # the error signal is consistent with the loop's algebra
    np.testing.assert_allclose(r["e.y"], 1.0 - r["g.y"], rtol=0, atol=1e-14)


def test_closed_loop_ramp_matches_forced_response():
    """Forced response with a ramp (exact under python-control's linear input hold)."""
    r = simulate(closed_loop(Ramp("r", slope=0.5, t_start=1.0)), T_END, DT, solver="rk4")
    u = 0.5 * np.maximum(r.t - 1.0, 0.0)
    ref = control.forced_response(reference_loop(), T=r.t, U=u)
    np.testing.assert_allclose(r["g.y"], np.squeeze(ref.outputs), rtol=0, atol=1e-8)


def test_biproper_transfer_function_open_loop():
    num, den = [3.0, 1.0, 2.0], [1.0, 1.2, 4.0]  # direct feedthrough 3
    d = Diagram("tf")
    d.add(Step("r", t_step=0.0, final=2.0))
    d.add(TransferFcn("g", num=num, den=den))
    d.connect("r.y", "g.u")
    r = simulate(d, T_END, DT, solver="rk4")
    ref = control.step_response(2.0 * control.tf(num, den), T=r.t)
    np.testing.assert_allclose(r["g.y"], np.squeeze(ref.outputs), rtol=0, atol=1e-8)


def test_state_space_mimo_with_initial_state():
    A = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, -3.0, -2.5]]
    B = [[0.0, 1.0], [0.0, 0.0], [1.0, 0.5]]
    C = [[1.0, 0.0, 0.0], [0.0, 1.0, -1.0]]
    D = [[0.0, 0.0], [0.2, 0.0]]
    x0 = [0.5, -1.0, 0.25]
    d = Diagram("ss")
    d.add(Step("a", final=1.0))
    d.add(Ramp("b", slope=-0.3))
    d.add(StateSpace("p", A=A, B=B, C=C, D=D, x0=x0))
    d.connect("a.y", "p.u1")
    d.connect("b.y", "p.u2")
    r = simulate(d, T_END, DT, solver="rk4")
    U = np.vstack([np.ones_like(r.t), -0.3 * r.t])
    ref = control.forced_response(control.ss(A, B, C, D), T=r.t, U=U, X0=x0)
    np.testing.assert_allclose(r["p.y1"], ref.outputs[0], rtol=0, atol=1e-8)
    np.testing.assert_allclose(r["p.y2"], ref.outputs[1], rtol=0, atol=1e-8)


@pytest.mark.parametrize("num,den", [([1.0], [2.0, 1.0]), ([0.0, 4.0], [1.0, 2.0, 4.0])])
def test_transfer_fcn_normalises_and_trims(num, den):
    """Leading zeros and a non-monic denominator are handled like python-control."""
    d = Diagram("tf")
    d.add(Step("r", final=1.0))
    d.add(TransferFcn("g", num=num, den=den))
    d.connect("r.y", "g.u")
    r = simulate(d, 5.0, DT, solver="rk4")
    ref = control.step_response(control.tf(num, den), T=r.t)
    np.testing.assert_allclose(r["g.y"], np.squeeze(ref.outputs), rtol=0, atol=1e-8)


def test_pid_loop_matches_python_control():
    """PID (parallel, filtered derivative kd N s/(s+N)) around a plant, step reference."""
    from blocks.std.dynamic import PID
    kp, ki, kd, n = 2.0, 0.8, 0.3, 20.0
    G = ([1.0], [1.0, 1.5, 0.5])
    d = Diagram("pid")
    d.add(Step("r", final=1.0))
    d.add(Sum("e", signs="+-"))
    d.add(PID("c", kp=kp, ki=ki, kd=kd, n=n))
    d.add(TransferFcn("g", num=G[0], den=G[1]))
    for w in ("r.y -> e.u1", "g.y -> e.u2", "e.y -> c.e", "c.y -> g.u"):
        d.connect(*w.split(" -> "))
    r = simulate(d, T_END, DT, solver="rk4")
    s = control.tf("s")
    C = kp + ki / s + kd * n * s / (s + n)
    ref = control.step_response(control.feedback(C * control.tf(*G), 1), T=r.t)
    np.testing.assert_allclose(r["g.y"], np.squeeze(ref.outputs), rtol=0, atol=1e-8)
    u_ref = control.step_response(control.feedback(C, control.tf(*G)), T=r.t)
    # the filter pole at -N = -20 (h N = 0.1) makes the control signal the least accurate
    np.testing.assert_allclose(r["c.y"], np.squeeze(u_ref.outputs), rtol=0, atol=5e-6)

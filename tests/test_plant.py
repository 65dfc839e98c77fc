"""The AUV diving plant block against the paper's equations, written out here.

Model (docs/paper-notes.md, eqs (55)-(57) with d_q of eq (7)):
    z'     = -u0 sin(theta)
    theta' = q
    q'     = (B_zCB sin(theta) + C_Mq u0 q + u0^2 C_Mds delta + d_q) / (I_y - C_Mqdot)
The printed values and the non-dimensional coefficients are copied from the
paper, not from blocks/auv/plant_table.py.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from blocks.auv.plant import AUVPlant
from blocks.core import Diagram, simulate
from blocks.std.sources import Constant, Sine, Step

RHO, L = 1025.0, 1.8
M_Q, M_QDOT, M_DS = -0.000641877, -0.00190690, -0.00786620
PRINTED = dict(u0=1.5, I_y=9.921, B_zCB=-3.5942, C_Mq=-34.5331, C_Mqdot=-18.4665,
               C_Mds=-23.5113)
# "recomputed": the paper's printed formulas C = rho/2 M L^n evaluated (docs/paper-notes.md errata)
RECOMPUTED = dict(PRINTED, C_Mq=0.5 * RHO * M_Q * L ** 4, C_Mqdot=0.5 * RHO * M_QDOT * L ** 5,
                  C_Mds=0.5 * RHO * M_DS * L ** 5)


def rhs(p, delta, d_q):
    def f(t, x):
        z, th, q = x
        m = p.get("k_Iy", 1.0) * p["I_y"] - p.get("k_Mqdot", 1.0) * p["C_Mqdot"]
        qd = (p.get("k_B", 1.0) * p["B_zCB"] * math.sin(th)
              + p.get("k_Mq", 1.0) * p["C_Mq"] * p["u0"] * q
              + p.get("k_Mds", 1.0) * p["u0"] ** 2 * p["C_Mds"] * delta(t) + d_q) / m
        return [-p["u0"] * math.sin(th), q, qd]
    return f


def reference(p, delta, d_q, x0, t, breaks=()):
    """solve_ivp (DOP853, rtol = atol = 1e-12), restarted at input discontinuities."""
    edges = [0.0, *breaks, t[-1]]
    out, x = [], list(x0)
    for a, b in zip(edges, edges[1:]):
        last = b >= t[-1]
        sel = (t >= a) & ((t <= b) if last else (t < b))
        # the input on [a, b) is its value there, also at the solver's stage at t = b
        seg = delta if last else (lambda tt, a=a, b=b: delta(min(max(tt, a), math.nextafter(b, a))))
        sol = solve_ivp(rhs(p, seg, d_q), (a, b), x, method="DOP853", rtol=1e-12,
                        atol=1e-12, t_eval=t[sel], dense_output=True)
        assert sol.success
        out.append(sol.y)
        x = sol.sol(b)
    return np.hstack(out)


def open_loop(source, d_q, **plant):
    d = Diagram("open_loop")
    d.add(source)
    d.add(Constant("dq", value=d_q))
    d.add(AUVPlant("plant", **plant))
    d.connect("u.y", "plant.delta")
    d.connect("dq.y", "plant.d_q")
    return d


X0 = dict(z0=1.0, theta0=0.2, q0=-0.05)
SINE = dict(amplitude=10 * math.pi / 180, frequency=0.1, phase=0.3)


def sine_delta(t):
    return SINE["amplitude"] * math.sin(2 * math.pi * SINE["frequency"] * t + SINE["phase"])


CASES = {
    "printed-sine": (PRINTED, {}, "sine"),
    "recomputed-sine": (RECOMPUTED, {"coefficients": "recomputed"}, "sine"),
    "printed-step": (PRINTED, {}, "step"),
    "recomputed-step-u0": (dict(RECOMPUTED, u0=1.8), {"coefficients": "recomputed", "u0": 1.8},
                           "step"),
    "factors": (dict(PRINTED, k_B=1.3, k_Mq=0.7, k_Mds=1.2, k_Iy=0.9, k_Mqdot=1.1),
                dict(k_B=1.3, k_Mq=0.7, k_Mds=1.2, k_Iy=0.9, k_Mqdot=1.1), "sine"),
}


@pytest.mark.parametrize("case", CASES)
def test_open_loop_matches_solve_ivp(case):
    p, block_params, kind = CASES[case]
    d_q, t_end = 0.4, 20.0
    if kind == "sine":
        src, delta, breaks = Sine("u", **SINE), sine_delta, ()
    else:
        src = Step("u", t_step=3.0, initial=-0.05, final=0.15)
        delta, breaks = (lambda t: 0.15 if t >= 3.0 else -0.05), (3.0,)
    r = simulate(open_loop(src, d_q, **X0, **block_params), t_end, 1e-3, solver="rk4",
                 log_every=20)
    ref = reference(p, delta, d_q, [X0["z0"], X0["theta0"], X0["q0"]], r.t, breaks)
    for i, name in enumerate(("z", "theta", "q")):
        np.testing.assert_allclose(r[f"plant.{name}"], ref[i], rtol=0, atol=1e-6,
                                   err_msg=f"plant.{name}")
    np.testing.assert_allclose(r["plant.zdot"], -p["u0"] * np.sin(ref[1]), rtol=0, atol=1e-6)
    # the motion is not trivial: the test would see a wrong coefficient
    assert np.ptp(ref[0]) > 1.0 and np.ptp(ref[2]) > 0.01


def test_recomputed_set_matches_the_notes():
    plant = AUVPlant("p", coefficients="recomputed")
    assert plant.C_Mq == pytest.approx(-3.4533, abs=1e-4)
    assert plant.C_Mqdot == pytest.approx(-18.4665, abs=1e-4)
    assert plant.C_Mds == pytest.approx(-76.18, abs=5e-3)
    printed = AUVPlant("p")
    for key, value in PRINTED.items():
        assert getattr(printed, key) == value


def test_printed_coefficients_give_the_papers_q_equation():
    """q' = -0.1266 sin(theta) - 1.8247 q - 1.8635 delta (+ d_q / 28.3875)."""
    plant = AUVPlant("p")
    rng = np.random.default_rng(1)
    for _ in range(20):
        z, th, q, delta, dq = rng.uniform(-1, 1, 5)
        got = plant.derivatives(0.0, (z, th, q), (delta, dq))
        assert got[0] == pytest.approx(-1.5 * math.sin(th), abs=1e-12)
        assert got[1] == pytest.approx(q, abs=1e-12)
        expected = -0.1266 * math.sin(th) - 1.8247 * q - 1.8635 * delta + dq / 28.3875
        assert got[2] == pytest.approx(expected, abs=1e-4)
    # each coefficient separately, to the printed 4 decimals
    f = lambda th=0.0, q=0.0, de=0.0: plant.derivatives(0.0, (0.0, th, q), (de, 0.0))[2]
    assert f(th=math.pi / 2) == pytest.approx(-0.1266, abs=5e-5)
    assert f(q=1.0) == pytest.approx(-1.8247, abs=5e-5)
    assert f(de=1.0) == pytest.approx(-1.8635, abs=5e-5)


def test_positive_stern_plane_dives():
    r = simulate(open_loop(Constant("u", value=0.1), 0.0), 5.0, 1e-3, log_every=100)
    assert r["plant.theta"][-1] < 0 and r["plant.z"][-1] > 0


def _fd_jacobian(plant, x, u, eps=1e-6):
    x, u = np.asarray(x, float), np.asarray(u, float)
    f = lambda xx, uu: np.array(plant.derivatives(0.0, tuple(xx), tuple(uu)))
    A = np.column_stack([(f(x + eps * e, u) - f(x - eps * e, u)) / (2 * eps) for e in np.eye(3)])
    B = np.column_stack([(f(x, u + eps * e) - f(x, u - eps * e)) / (2 * eps) for e in np.eye(2)])
    return A, B


def test_open_loop_poles():
    plant = AUVPlant("p")
    A, B, C, D = plant.jacobian(0.0, (0.0, 0.0, 0.0), (0.0, 0.0))
    A_fd, B_fd = _fd_jacobian(plant, (0.0, 0.0, 0.0), (0.0, 0.0))
    np.testing.assert_allclose(A, A_fd, atol=1e-8)
    np.testing.assert_allclose(B, B_fd, atol=1e-8)
    for M in (A, A_fd):
        poles = np.sort(np.linalg.eigvals(M).real)
        np.testing.assert_allclose(poles, [-1.752, -0.072, 0.0], atol=1e-3)
        assert np.allclose(np.linalg.eigvals(M).imag, 0.0)


def test_jacobian_away_from_trim():
    plant = AUVPlant("p", coefficients="recomputed", u0=1.7)
    x, u = (2.0, 0.4, -0.1), (0.05, 0.3)
    A, B, C, D = plant.jacobian(0.0, x, u)
    A_fd, B_fd = _fd_jacobian(plant, x, u)
    np.testing.assert_allclose(A, A_fd, atol=1e-8)
    np.testing.assert_allclose(B, B_fd, atol=1e-8)
    # outputs z, theta, q, zdot = -u0 sin(theta)
    y = lambda xx: np.array(plant.output(0.0, tuple(xx), u))
    C_fd = np.column_stack([(y(np.add(x, 1e-6 * e)) - y(np.subtract(x, 1e-6 * e))) / 2e-6
                            for e in np.eye(3)])
    np.testing.assert_allclose(C, C_fd, atol=1e-8)
    np.testing.assert_allclose(D, 0.0)
    # the recomputed pitch mode is lightly damped (zeta ~ 0.26 at u0 = 1.5, docs/paper-notes.md)
    p15 = AUVPlant("p", coefficients="recomputed")
    A15 = p15.jacobian(0.0, (0.0, 0.0, 0.0), (0.0, 0.0))[0]
    lam = [v for v in np.linalg.eigvals(A15) if abs(v.imag) > 1e-9][0]
    assert -lam.real / abs(lam) == pytest.approx(0.26, abs=0.01)

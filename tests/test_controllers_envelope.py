"""The controllers across the envelope: the glide-pitch limit, the braking curve of the
surface, and integral action with anti-windup (docs/controllers.md, "Beyond the paper").

References: the closed forms written out here, central differences along the plant's
vector field (tests/test_controllers.py's plant_rhs), python-control for the poles of
the sliding dynamics with the integral, and the envelope's figures as physical limits.
"""
from __future__ import annotations

import math

import control
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import blocks.std  # noqa: F401  (registers the std blocks)
from blocks.auv import envelope
from blocks.auv.controllers import ANFSMC, FSMC
from blocks.core import simulate
from tests.test_controllers import U0, plant_rhs
from tests.test_controllers_design import step_loop


def braking(e, knee):
    """The braking curve as its definition: knee (sqrt(1 + 2|e|/knee) - 1) sign(e)."""
    return math.copysign(knee * (math.sqrt(1.0 + 2.0 * abs(e) / knee) - 1.0), e)


def surface(blk, x, xi=0.0):
    """S = Kp sat(g(z), e_limit) + K_int xi - Ki theta - Kd q, written out here (z_d = 0)."""
    z, th, q = x
    lim = min(blk.e_max, blk.Ki * blk.theta_max / blk.Kp)
    g = braking(z, blk.e_knee) if math.isfinite(blk.e_knee) else z
    return blk.Kp * max(-lim, min(lim, g)) + blk.K_int * xi - blk.Ki * th - blk.Kd * q


@settings(max_examples=60, deadline=None)
@given(z=st.floats(-6, 6), th=st.floats(-1.0, 1.0), q=st.floats(-0.5, 0.5),
       knee=st.floats(0.05, 3.0), xi=st.floats(-0.05, 0.05))
def test_braking_curve_and_integral_in_S_and_u_eq_zeroes_its_rate(z, th, q, knee, xi):
    kw = dict(e_knee=knee, e_max=math.inf, K_int=3.0)
    for cls in (FSMC, ANFSMC):
        blk = cls("c", **kw)
        x0 = list(blk.discrete.initial)
        x0[-1] = xi                    # the integral is the last state of both blocks
        out = blk.output(0.0, tuple(x0), (0.0, z, th, q, 0.0, 0.0))
        assert out[1] == pytest.approx(surface(blk, (z, th, q), xi), abs=1e-10)
    blk = FSMC("c", **kw)
    lim = blk.Ki * blk.theta_max / blk.Kp
    if abs(abs(braking(z, knee)) - lim) < 1e-3 or abs(z) < 1e-3:
        return   # the kink of the limit, and the jump of g'' at 0, spoil a central difference
    u_eq = blk.output(0.0, (xi,), (0.0, z, th, q, 0.0, 0.0))[2]
    f = plant_rhs((z, th, q), u_eq)
    h = 1e-6
    gate = 1.0 if abs(z) < blk.e_int else 0.0   # xi' = e inside the band
    rate = ((surface(blk, np.array((z, th, q)) + h * f, xi + h * gate * z)
             - surface(blk, np.array((z, th, q)) - h * f, xi - h * gate * z)) / (2 * h))
    assert rate == pytest.approx(0.0, abs=1e-6)


def test_glide_pitch_limit_holds_a_deep_dive_to_the_envelope():
    """With e_max = inf the depth-error limit comes from theta_max alone: a 20 m dive
    glides at the envelope's 50 deg and never pitches beyond it by more than 0.1 deg."""
    for cls in (FSMC, ANFSMC):
        blk = cls("c", e_max=math.inf, e_knee=0.5)
        assert blk.e_limit == pytest.approx(blk.Ki * envelope.THETA_MAX / blk.Kp)
        r = simulate(step_loop(blk, 20.0), t_end=20.0, dt=0.01)
        top = np.abs(r["plant.theta"]).max()
        assert top <= envelope.THETA_MAX + math.radians(0.1)
        mid = (r.t > 6.0) & (r.t < 10.0)
        assert np.allclose(-r["plant.theta"][mid], envelope.THETA_MAX, atol=math.radians(0.2))
    free = simulate(step_loop(FSMC("c", e_max=math.inf, theta_max=math.inf), 20.0),
                    t_end=20.0, dt=0.01)
    assert np.abs(free["plant.theta"]).max() > 1.3 * envelope.THETA_MAX


def test_sliding_dynamics_with_the_integral_are_stable_below_the_routh_limit():
    """On S = 0 with e' = -u0 theta: Kd s^3 + Ki s^2 + u0 Kp s + u0 K_int, Hurwitz iff
    K_int < Ki Kp / Kd (Routh); python-control's poles of the companion form agree."""
    blk = FSMC("c")
    kp, ki, kd, kint = blk.Kp, blk.Ki, blk.Kd, blk.K_int
    assert 0 < kint < ki * kp / kd
    A = np.array([[0, 1, 0], [0, 0, 1], [-U0 * kint / kd, -U0 * kp / kd, -ki / kd]])
    sys = control.StateSpace(A, np.zeros((3, 1)), np.eye(3), np.zeros((3, 1)))
    assert np.all(sys.poles().real < 0)
    A[2, 0] = -U0 * 1.01 * ki * kp / kd / kd
    assert np.any(control.StateSpace(A, np.zeros((3, 1)), np.eye(3),
                                     np.zeros((3, 1))).poles().real > 0)


@pytest.mark.parametrize("cls", [FSMC, ANFSMC], ids=["fsmc", "anfsmc"])
def test_constant_disturbance_leaves_no_depth_error_after_20_s(cls):
    """d_q = +-2 N m from t = 0 on a 2 m dive: |z - z_d| <= 1 mm after 20 s with the tuned
    preset's integral; without it the offset the switching term needs is at least 5x larger
    (with the stage-2 gains it missed the line, 1.3 mm; the FSMC's stage-3 reaching gain
    brings it to 0.58 mm, the integral to 0.04 mm)."""
    for dq in (2.0, -2.0):
        errs = {}
        for kint in (None, 0.0):
            blk = cls("c") if kint is None else cls("c", K_int=kint)
            d = step_loop(blk, 2.0)
            d.blocks["dq"].value = dq
            r = simulate(d, t_end=30.0, dt=0.01)
            errs[kint] = np.abs(r["plant.z"] - 2.0)[r.t >= 20.0].max()
        assert errs[None] <= 1e-3, dq
        assert errs[0.0] > 5.0 * errs[None], dq


def test_anti_windup_keeps_the_integral_from_winding_up_on_a_long_dive():
    """Integrating over the whole 5 m approach (e_int = inf) winds the integral up and
    overshoots; the band |e| < e_int (and |u| < u_max) keeps the overshoot of the dive without integral."""
    over = {}
    for name, kw in (("none", dict(K_int=0.0)), ("band", {}),
                     ("windup", dict(e_int=100.0, u_max=100.0))):
        r = simulate(step_loop(FSMC("c", **kw), 5.0), t_end=30.0, dt=0.01)
        over[name] = max(0.0, r["plant.z"].max() - 5.0) / 5.0 * 100.0
    assert over["band"] <= over["none"] + 0.2
    assert over["windup"] > over["none"] + 2.0

"""The reference_model block: exactly the linear prefilter when unlimited, limits respected."""
from __future__ import annotations

import math

import control
import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

import blocks  # noqa: F401
from blocks.auv import checks
from blocks.core import Diagram, Simulator, simulate
from blocks.core.analysis import linearization as lin
from blocks.core.load.loader import load
from blocks.app.runner import CheckReport
from blocks.std.reference import ReferenceModel
from blocks.std.sources import Sine, Step

DT = 1e-3


def model_loop(height=1.0, source=None, **params) -> Diagram:
    d = Diagram("rm")
    d.add(source or Step("s", final=height))
    d.add(ReferenceModel("r", **params))
    d.connect("s.y", "r.u")
    return d


def linear_reference(wn, zeta, height, initial, t):
    """y, y', y'' of y'' = wn^2 (u - y) - 2 zeta wn y' from (initial, 0), u a step, by
    python-control."""
    A = [[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]]
    sys = control.ss(A, [[0.0], [wn ** 2]], [[1.0, 0.0], [0.0, 1.0], A[1]],
                     [[0.0], [0.0], [wn ** 2]])
    resp = control.forced_response(sys, T=t, U=np.full(t.size, height), X0=[initial, 0.0])
    return resp.outputs


@pytest.mark.parametrize("wn, zeta, height, initial", [(1.0, 1.0, 5.0, 0.0),
                                                      (0.4, 0.7, 2.0, 1.0),
                                                      (2.0, 0.3, -3.0, 0.5),
                                                      (0.5, 2.0, 1.0, 0.0)])
def test_unlimited_model_is_the_linear_prefilter(wn, zeta, height, initial):
    res = simulate(model_loop(height, wn=wn, zeta=zeta, initial=initial), t_end=12.0, dt=DT)
    y, yd, ydd = linear_reference(wn, zeta, height, initial, res.t)
    scale = abs(height - initial)
    assert np.max(np.abs(res["r.y"] - y)) < 1e-8 * scale
    assert np.max(np.abs(res["r.y_dot"] - yd)) < 1e-8 * scale * wn
    assert np.max(np.abs(res["r.y_ddot"] - ydd)) < 1e-8 * scale * wn ** 2


def test_unlimited_model_matches_the_step_response_of_its_transfer_function():
    wn, zeta = 0.8, 0.6
    res = simulate(model_loop(1.0, wn=wn, zeta=zeta), t_end=15.0, dt=DT)
    step = control.step_response(control.tf([wn ** 2], [1, 2 * zeta * wn, wn ** 2]), T=res.t)
    assert np.max(np.abs(res["r.y"] - step.outputs)) < 1e-8


def test_limits_that_never_bind_leave_it_exactly_linear():
    # 1 m step, wn = zeta = 1: peak rate h wn / e = 0.37 < 0.5, peak acceleration
    # h wn^2 = 1 < 2, and |u - y| <= 1 < 4 zeta^2 (0.8 * 2) / wn^2 = 6.4
    res = simulate(model_loop(1.0, wn=1.0, zeta=1.0, rate_max=0.5, accel_max=2.0),
                   t_end=15.0, dt=DT)
    y, yd, ydd = linear_reference(1.0, 1.0, 1.0, 0.0, res.t)
    assert np.max(np.abs(res["r.y"] - y)) < 1e-8
    assert np.max(np.abs(res["r.y_ddot"] - ydd)) < 1e-8


def test_limits_are_respected_and_the_set_point_is_reached():
    # 400 random models at once, as batch lanes
    rng = np.random.default_rng(9)
    n = 400
    wn, zeta = rng.uniform(0.3, 3.0, n), rng.uniform(0.5, 1.5, n)
    rate, accel = rng.uniform(0.2, 2.0, n), rng.uniform(0.05, 2.0, n)
    height = rng.uniform(-10.0, 10.0, n)
    d = model_loop(source=Step("s", final=height), wn=wn, zeta=zeta, rate_max=rate,
                   accel_max=accel)
    res = Simulator(d, 0.05, 200.0, lanes=n).run()
    y, yd, ydd = res["r.y"], res["r.y_dot"], res["r.y_ddot"]
    assert np.all(np.max(np.abs(yd), axis=1) <= rate * (1 + 1e-9))
    assert np.all(np.max(np.abs(ydd), axis=1) <= accel)
    assert np.all(np.abs(y[:, -1] - height) < 1e-3)
    # the outputs are one trajectory: y' and y'' integrate back to y and y'
    for f, df_ in ((y, yd), (yd, ydd)):
        rebuilt = f[:, :1] + cumulative_trapezoid(df_, res.t, initial=0.0, axis=1)
        assert np.max(np.abs(rebuilt - f)) < 0.02


def test_a_well_damped_limited_model_does_not_overshoot():
    grid = [(wn, r, a, h) for wn in (0.3, 1.0, 5.0)
            for r, a in ((1.2, 0.33), (0.5, 0.1), (math.inf, 0.3)) for h in (2.0, 5.0, 20.0)]
    wn, rate, accel, height = (np.array(c) for c in zip(*grid))
    d = model_loop(source=Step("s", final=height), wn=wn, zeta=1.0, rate_max=rate,
                   accel_max=accel)
    res = Simulator(d, 0.02, 150.0, lanes=len(grid), log=["r.y"]).run()
    assert np.all(np.max(res["r.y"], axis=1) <= height * (1 + 1e-6))
    assert np.all(np.abs(res["r.y"][:, -1] - height) < 1e-3 * height)


def test_a_bound_rate_limit_is_used():
    res = simulate(model_loop(50.0, wn=1.0, zeta=1.0, rate_max=1.2, accel_max=0.33),
                   t_end=60.0, dt=0.01)
    assert np.max(res["r.y_dot"]) > 1.2 * (1 - 1e-6)  # it cruises at the limit
    assert np.max(np.abs(res["r.y_ddot"])) == pytest.approx(0.33)


def test_batch_lanes_equal_single_runs():
    rates = np.array([0.3, 1.2, math.inf])
    batch = Simulator(model_loop(5.0, wn=1.0, rate_max=rates, accel_max=0.4), 0.01, 20.0,
                      lanes=3).run()
    for i, r in enumerate(rates):
        one = simulate(model_loop(5.0, wn=1.0, rate_max=float(r), accel_max=0.4), 20.0, 0.01)
        for name in ("r.y", "r.y_dot", "r.y_ddot"):
            assert np.array_equal(batch[name][i], one[name])


def test_linearisation_at_trim_is_the_prefilter():
    x, _ = lin.trim_block(ReferenceModel("r", wn=0.7, zeta=0.9), fixed_u={"u": 3.0})
    assert x["y"] == pytest.approx(3.0) and x["y_dot"] == pytest.approx(0.0, abs=1e-12)
    blk = ReferenceModel("r", wn=0.7, zeta=0.9, rate_max=1.0, accel_max=0.3)
    assert blk.derivatives(0.0, (3.0, 0.0), (3.0,)) == (0.0, 0.0)  # the same trim
    sys = lin.linearize_block(blk, x=(3.0, 0.0), u=(3.0,))
    ref = control.tf([0.49], [1, 2 * 0.9 * 0.7, 0.49])
    for omega in (0.05, 0.7, 5.0):
        assert complex(sys(1j * omega)[0, 0]) == pytest.approx(complex(ref(1j * omega)),
                                                               abs=1e-7)


def _reference_warnings(tmp_path, model: str) -> list[str]:
    path = tmp_path / "d.yaml"
    path.write_text(f"""
blocks:
  ref:   {{type: sine, amplitude: 2, frequency: 0.5}}
  rm:    {{type: reference_model, {model}}}
  ctrl:  {{type: anfsmc}}
  stern: {{type: saturation, lower: -25*deg, upper: 25*deg}}
  dq:    {{type: constant, value: 0}}
  plant: {{type: auv_plant}}
wires:
  - ref.y -> rm.u
  - rm.y -> ctrl.z_d
  - plant.z -> ctrl.z
  - plant.theta -> ctrl.theta
  - plant.q -> ctrl.q
  - ctrl.u -> stern.u
  - stern.y -> plant.delta
  - dq.y -> plant.d_q
""")
    report = CheckReport()
    checks.check_references(load(str(path)), report)
    return report.warnings


def test_reference_check_sees_through_an_unlimited_model_and_trusts_a_limited_one(tmp_path):
    unlimited = _reference_warnings(tmp_path, "wn: 1")
    assert len(unlimited) == 1 and "reference 'ref'" in unlimited[0]  # the 6.28 m/s sine
    assert _reference_warnings(tmp_path, "wn: 1, rate_max: 1.2") == []
    fast = _reference_warnings(tmp_path, "wn: 1, rate_max: 2")
    assert len(fast) == 1 and "reference 'rm'" in fast[0]


def inverse_stern_plane(res, plant, name="r"):
    """The stern plane a vehicle needs to follow the model exactly, from the plant's
    equations: theta = -asin(z'/u0), q = theta', q' = a sin(theta) + b q + c delta."""
    zd, zdd = res[f"{name}.y_dot"], res[f"{name}.y_ddot"]
    theta = -np.arcsin(zd / plant.u0)
    q = -zdd / (plant.u0 * np.cos(theta))
    delta = (np.gradient(q, res.t) - plant.a * np.sin(theta) - plant.b * q) / plant.c
    return theta, delta


@pytest.mark.parametrize("height, delta_max, theta_max, ise", [(2.0, 15.5, 24.6, 7.94),
                                                             (5.0, 19.4, 44.1, 76.52)])
def test_the_documented_auv_limits_are_feasible(height, delta_max, theta_max, ise):
    # docs/checks.md: wn = 1, zeta = 1, rate_max = u0 sin 45 deg, accel_max = u0 q_ss / 2
    from blocks.auv.plant import AUVPlant
    plant = AUVPlant("plant")
    q_ss = abs(plant.c * math.radians(25) / plant.b)
    assert q_ss == pytest.approx(0.4456, abs=1e-4) and 1 / abs(plant.b) == pytest.approx(
        0.548, abs=1e-3)
    res = simulate(model_loop(height, wn=1.0, zeta=1.0, rate_max=1.5 * math.sin(math.pi / 4),
                              accel_max=round(0.5 * 1.5 * q_ss, 2)), t_end=25.0, dt=2e-3)
    theta, delta = inverse_stern_plane(res, plant)
    after_start = res.t > 0.05  # the jump of y'' at t = 0 needs an impulse (pitch-rate lag)
    assert np.degrees(np.max(np.abs(delta[after_start]))) == pytest.approx(delta_max, abs=0.3)
    assert np.degrees(np.max(np.abs(theta))) == pytest.approx(theta_max, abs=0.05)
    assert np.trapezoid((res["r.y"] - height) ** 2, res.t) == pytest.approx(ise, abs=0.01)

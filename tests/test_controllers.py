"""ANFSMC and FSMC blocks: sign convention, control direction, closed-loop dives, tuning.

References are independent of the code under test: python-control for the
sliding dynamics, the plant's own vector field for S', a plain RK4 loop for
the framework's sample-and-hold semantics.
"""
import math

import control
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import blocks.std  # noqa: F401  (registers the std blocks)
from blocks.auv import plant_table
from blocks.auv.controllers import ANFSMC, FSMC
from blocks.auv.tuning import integral_costs, tune
from blocks.core import Diagram, DiagramError, simulate
from blocks.core.model.block import REGISTRY
from blocks.core.run.simulator import Simulator

P = plant_table.defaults("printed")
U0 = P["u0"]
M = P["I_y"] - P["C_Mqdot"]
A1 = P["B_zCB"] / M                 # q' = A1 sin(theta) + A2 q + B1 delta
A2 = P["C_Mq"] * U0 / M
B1 = U0 ** 2 * P["C_Mds"] / M
LIMIT = math.radians(25.0)


def plant_rhs(x, delta, dq=0.0):
    z, th, q = x
    return np.array([-U0 * math.sin(th), q, A1 * math.sin(th) + A2 * q + B1 * delta + dq / M])


def linear_plant():
    A = np.array([[0.0, -U0, 0.0], [0.0, 0.0, 1.0], [0.0, A1, A2]])
    B = np.array([[0.0], [0.0], [B1]])
    return A, B


def sliding_poles(c_z, c_theta, c_q):
    """Poles of the reduced dynamics on S = c_z (z - z_d) + c_theta theta + c_q q = 0."""
    A = np.array([[0.0, -U0], [-c_z / c_q, -c_theta / c_q]])
    return control.StateSpace(A, np.zeros((2, 1)), np.eye(2), np.zeros((2, 1))).poles()


# ------------------------------------------------------------- surface
@pytest.mark.parametrize("cls", [ANFSMC, FSMC])
def test_sliding_dynamics_stable_for_our_convention_unstable_for_papers(cls):
    blk = cls("c")
    s = blk.sliding_surface()
    ours = sliding_poles(s["c_z"], s["c_theta"], s["c_q"])
    assert np.all(ours.real < 0)
    paper = sliding_poles(s["Kp"], s["Ki"], s["Kd"])  # eq (8) as printed, positive gains
    assert np.any(paper.real > 0)
    # the same poles are the transmission zeros delta -> S of the full linear plant
    A, B = linear_plant()
    zeros = control.zeros(control.ss(A, B, [[s["c_z"], s["c_theta"], s["c_q"]]], 0.0))
    # ordered by (real part to 1e-6, imaginary part): a complex pair's real parts may differ
    # in the last bit, which would flip np.sort_complex's order
    def order(v):
        return np.array(sorted(np.asarray(v, complex), key=lambda c: (round(c.real, 6), c.imag)))
    assert np.allclose(order(zeros), order(ours), atol=1e-8)


@pytest.mark.parametrize("cls", [ANFSMC, FSMC])
@pytest.mark.parametrize("k_int", [5.0, 15.0, 250.0, 300.0, 2000.0])
def test_the_surface_integral_is_in_the_sliding_dynamics(cls, k_int):
    """With K_int the sliding dynamics are third order: python-control's zeros of the
    plant with xi' = z appended equal check's, and they are stable exactly when the
    Routh condition of Kd s^3 + Ki s^2 + u0 Kp s + u0 K_int holds (Ki Kp > Kd K_int)."""
    from blocks.auv.checks import sliding_zeros
    from blocks.auv.plant import AUVPlant
    s = cls("c", K_int=k_int).sliding_surface()
    assert s["c_xi"] == k_int
    A, B = linear_plant()
    A4 = np.zeros((4, 4))
    A4[:3, :3], A4[3, 0] = A, 1.0
    ref = control.zeros(control.ss(A4, np.vstack([B, [[0.0]]]),
                                   [[s["c_z"], s["c_theta"], s["c_q"], s["c_xi"]]], 0.0))
    ours = sliding_zeros(AUVPlant("p", coefficients="printed"), s["c_z"], s["c_theta"],
                         s["c_q"], s["c_xi"])
    assert np.allclose(np.sort_complex(np.round(ref, 8)), np.sort_complex(np.round(ours, 8)),
                       atol=1e-6)
    routh = s["Ki"] * s["Kp"] > s["Kd"] * k_int
    assert bool(np.all(ours.real < 0)) == routh
    assert cls("c", K_int=0.0).sliding_surface()["c_xi"] == 0.0


def test_check_names_an_integral_that_destabilises_the_surface(repo, cli):
    path = repo / "diagrams" / "anfsmc_dive_5m.yaml"
    code, out, err = cli("check", path, "--set", "ctrl.K_int=300")
    text = out + err
    assert code == 0 and "UNSTABLE with the surface's integral" in text
    assert "lower K_int below 270.9" in text  # Ki Kp / Kd = 48.050 * 74.574 / 13.228
    code, out, err = cli("check", path, "--set", "ctrl.K_int=250")
    assert "UNSTABLE" not in out + err


@settings(max_examples=50, deadline=None)
@given(kp=st.floats(0.01, 10), ki=st.floats(0.01, 10), kd=st.floats(0.01, 10))
def test_any_positive_gains_give_a_stable_surface(kp, ki, kd):
    s = FSMC("c", Kp=kp, Ki=ki, Kd=kd).sliding_surface()
    assert np.all(sliding_poles(s["c_z"], s["c_theta"], s["c_q"]).real < 0)
    assert np.any(sliding_poles(kp, ki, kd).real > 0)


def _surface_rate(blk, z_d, x, delta):
    """S' along the true plant vector field (z_d constant)."""
    s = blk.sliding_surface()
    c = np.array([s["c_z"], s["c_theta"], s["c_q"]])
    return float(c @ plant_rhs(x, delta))


@settings(max_examples=100, deadline=None)
@given(z=st.floats(-6, 6), th=st.floats(-0.5, 0.5), q=st.floats(-0.3, 0.3))
def test_switching_term_drives_S_to_zero(z, th, q):
    """S * (S'(delta = u_fe) - S'(0)) < 0: the Table-1 term reduces |S| (eq 52)."""
    for blk in (ANFSMC("c", k_eq=0.0), FSMC("c")):
        out = dict(zip([p.name for p in blk.outputs],
                       blk.output(0.0, blk.discrete.initial, (0.0, z, th, q, 0.0, 0.0))))
        S, u_fe = out["S"], out["u_fe"]
        if abs(S) < 1e-6:
            continue
        push = _surface_rate(blk, 0.0, (z, th, q), u_fe) - _surface_rate(blk, 0.0, (z, th, q), 0.0)
        assert S * push < 0


@settings(max_examples=50, deadline=None)
@given(z=st.floats(-6, 6), th=st.floats(-1.0, 1.0), q=st.floats(-0.5, 0.5))
def test_fsmc_equivalent_control_zeroes_S_rate_on_nominal_plant(z, th, q):
    blk = FSMC("c", e_max=math.inf, theta_max=math.inf, e_knee=math.inf,
               K_int=0.0)  # linear, no integral (limited: see e_max below)
    u_eq = blk.output(0.0, (), (0.0, z, th, q, 0.0, 0.0))[2]
    assert _surface_rate(blk, 0.0, (z, th, q), u_eq) == pytest.approx(0.0, abs=1e-9)


def _fd_gain(blk, x0):
    """d u / d (z, theta, q) of the block at a sample (frozen state), central FD."""
    K = np.zeros((1, 3))
    h = 1e-6
    for i in range(3):
        xp, xm = np.array(x0, float), np.array(x0, float)
        xp[i] += h
        xm[i] -= h
        up = blk.output(0.0, blk.discrete.initial, (0.0, *xp, 0.0, 0.0))[0]
        um = blk.output(0.0, blk.discrete.initial, (0.0, *xm, 0.0, 0.0))[0]
        K[0, i] = (up - um) / (2 * h)
    return K


@pytest.mark.parametrize("blk", [FSMC("c"), ANFSMC("c")], ids=["fsmc", "anfsmc"])
def test_frozen_linear_loop_is_stable(blk):
    A, B = linear_plant()
    K = _fd_gain(blk, (0.0, 0.0, 0.0))
    cl = control.StateSpace(A + B @ K, B, np.eye(3), np.zeros((3, 1)))
    assert np.all(cl.poles().real < 0)


# ------------------------------------------------------------- closed loop
def dive_diagram(ctrl, h, coefficients="printed", dq=0.0, ref=None):
    d = Diagram("dive")
    if ref is None:
        d.add(REGISTRY["step"]("ref", t_step=0.0, initial=0.0, final=h))
    else:
        d.add(ref)
    d.add(ctrl)
    d.add(REGISTRY["saturation"]("sat", lower=-LIMIT, upper=LIMIT))
    d.add(REGISTRY["constant"]("dq", value=dq))
    d.add(REGISTRY["auv_plant"]("plant", coefficients=coefficients))
    for a, b in (("ref.y", "c.z_d"), ("plant.z", "c.z"), ("plant.theta", "c.theta"),
                 ("plant.q", "c.q"), ("c.u", "sat.u"), ("sat.y", "plant.delta"),
                 ("dq.y", "plant.d_q")):
        d.connect(a, b)
    return d


def dive_metrics(r, h):
    t, z, delta = r.t, r["plant.z"], r["sat.y"]
    outside = np.nonzero(np.abs(z - h) > 0.02 * h)[0]
    settle = t[outside[-1] + 1] if len(outside) else 0.0
    late = t >= t[-1] - 10.0
    return {
        "settle": settle,
        "overshoot": max(0.0, (z.max() - h) / h),
        "max_delta": float(np.abs(delta).max()),
        "tv_delta": float(np.sum(np.abs(np.diff(delta)))),
        "tv_late": float(np.sum(np.abs(np.diff(delta[late])))),
        "late_err": float(np.abs(z[late] - h).max()),
        "late_theta": float(np.abs(r["plant.theta"][late]).max()),
    }


CASES = [(cls, h) for cls in (FSMC, ANFSMC) for h in (2.0, 5.0)]


@pytest.mark.parametrize("cls,h", CASES, ids=[f"{c.type_name}-{h:g}m" for c, h in CASES])
def test_dives_settle_without_chattering(cls, h):
    """The paper preset's dives (the tuned ones: tests/test_controllers_design.py)."""
    r = simulate(dive_diagram(cls("c", preset="paper"), h), t_end=40.0, dt=0.01)
    m = dive_metrics(r, h)
    assert m["settle"] < 20.0            # into +-2 % and stays there
    assert m["overshoot"] < 0.01
    assert m["max_delta"] <= LIMIT + 1e-12
    # no chattering: the stern plane moves about as much as one push and one
    # catch need (2 * limit), not a sample-rate zigzag
    assert m["tv_delta"] < 2.5 * LIMIT
    # no sustained oscillation: quiet and on depth over the last 10 s
    assert m["tv_late"] < 1e-3
    assert m["late_err"] < 0.005 * h
    assert m["late_theta"] < math.radians(0.1)


def test_anfsmc_adaptive_quantities_bounded_on_long_tracking():
    """Feasible sinusoid 2 sin(0.1 pi t) + 3, aggressive adaptation, 120 s."""
    def sine():
        return REGISTRY["sine"]("ref", amplitude=2.0, frequency=0.05, offset=3.0)
    blk = ANFSMC("c", eta1=0.5, eta2=0.05, eta3=0.5, mu=0.01)
    r = simulate(dive_diagram(blk, 0.0, ref=sine()), t_end=120.0, dt=0.01)
    for name, (lo, hi) in blk.gain_bounds().items():
        k = r[f"c.K_{name[1]}"]
        assert np.all(np.isfinite(k)) and k.min() >= lo - 1e-12 and k.max() <= hi + 1e-12
    assert k.max() - k.min() > 1e-3      # the gains did adapt
    assert np.all(np.isfinite(r["c.u_eq"])) and np.abs(r["c.u_eq"]).max() <= blk.k_eq
    assert np.all(r["c.alpha"] <= blk.alpha_max) and np.all(r["c.alpha"] >= 0)
    assert np.all(np.isfinite(r["c.k_f"]))
    # tracking no worse than the fixed FSMC (both lag: the surface has no
    # pitch reference, so a ramp z_d' = v leaves e = Ki v / (Kp u0))
    rf = simulate(dive_diagram(FSMC("c"), 0.0, ref=sine()), t_end=120.0, dt=0.01)
    late = r.t > 60.0
    err = np.abs(r["plant.z"] - r["ref.y"])[late].max()
    err_f = np.abs(rf["plant.z"] - rf["ref.y"])[late].max()
    assert err <= 1.05 * err_f


def test_paper_literal_nn_error_does_not_settle():
    """eqs (29)-(30) with err = S contradict Table 1's control direction."""
    r = simulate(dive_diagram(ANFSMC("c", preset="paper", nn_error="S"), 2.0), t_end=40.0,
                 dt=0.01)
    assert abs(r["plant.z"][-1] - 2.0) > 0.1


def test_framework_matches_plain_rk4_loop():
    """The block in simulate() == a plain loop: sample, hold delta, RK4."""
    h, dt, T, t_end = 5.0, 0.005, 0.01, 12.0
    r = simulate(dive_diagram(ANFSMC("c", period=T), h), t_end=t_end, dt=dt)
    blk = ANFSMC("c2", period=T)
    xd = blk.discrete.initial
    x = np.zeros(3)
    zs = []
    ratio = round(T / dt)
    delta = 0.0
    for k in range(round(t_end / dt) + 1):
        t = k * dt
        zs.append(x[0])
        if k % ratio == 0:
            u = (h, x[0], x[1], x[2], 0.0, 0.0)
            delta = min(max(blk.output(t, xd, u)[0], -LIMIT), LIMIT)
            xd = blk.update(t, xd, u)
        k1 = plant_rhs(x, delta)
        k2 = plant_rhs(x + 0.5 * dt * k1, delta)
        k3 = plant_rhs(x + 0.5 * dt * k2, delta)
        k4 = plant_rhs(x + dt * k3, delta)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    assert np.allclose(r["plant.z"], zs, atol=1e-9)


def test_batch_lanes_match_single_runs():
    # Per-lane dead bands share one table grid, exact to the tables' 1e-6 a like the single
    # run's own table. The paper preset keeps that below 1e-10 m; the tuned preset's steep
    # reaching gain (k_f >= 1.67 rad) amplifies it to ~4e-7 m over 10 s.
    ds = np.array([0.3, 0.5, 0.7])
    sim = Simulator(dive_diagram(ANFSMC("c", preset="paper", d=ds), 2.0), dt=0.01, t_end=10.0,
                    lanes=3)
    rb = sim.run()
    for i, d in enumerate(ds):
        r1 = simulate(dive_diagram(ANFSMC("c", preset="paper", d=float(d)), 2.0), t_end=10.0,
                      dt=0.01)
        assert np.allclose(rb["plant.z"][i], r1["plant.z"], atol=1e-10)
        assert np.allclose(rb["c.u"][i], r1["c.u"], atol=1e-10)


def test_parameter_checks():
    with pytest.raises(DiagramError):
        ANFSMC("c", a=1.0, d=1.0)
    with pytest.raises(DiagramError):
        ANFSMC("c", Kp=3.0, Kp_max=2.0)   # above Kp_max (the default box is [Kp/2, 2 Kp])
    with pytest.raises(DiagramError):
        FSMC("c", breakpoints=[0, 1, 2])
    with pytest.raises(DiagramError):
        FSMC("c", C_Mds=1.0)          # wrong control direction
    assert "anfsmc" in REGISTRY and "fsmc" in REGISTRY


# ------------------------------------------------------------- tuning
def _bowl(center):
    calls = []

    def run(d):
        calls.append(d)
        return (1.0 + (d - center) ** 2, 2.0 + 3 * (d - center) ** 2)
    return run, calls


def test_tune_climbs_to_a_larger_dead_band():
    run, calls = _bowl(0.9)
    res = tune(run, 0.5, outer_epochs=3, inner_epochs=4)
    assert len(res.history) == 12 and len(calls) == 12 and calls[0] == 0.5
    assert res.iaf < res.iaf0 and res.itaf < res.itaf0
    assert res.d == pytest.approx(0.5 * 1.25 ** 3)          # 0.977, the lattice point nearest 0.9
    for prev, step in zip(res.history, res.history[1:]):
        ratio = step["d"] / prev["d"]
        assert ratio == pytest.approx(1.25) or ratio == pytest.approx(0.8)


def test_printed_rule_never_goes_below_its_best_but_ties_decrease_does():
    run, _ = _bowl(0.3)
    literal = tune(run, 0.5, outer_epochs=2, inner_epochs=5)
    assert literal.d == 0.5 and (literal.iaf, literal.itaf) == (literal.iaf0, literal.itaf0)
    assert min(h["d"] for h in literal.history) == pytest.approx(0.5)
    walk = tune(run, 0.5, outer_epochs=2, inner_epochs=5, ties="decrease")
    assert walk.d == pytest.approx(0.32) and walk.iaf < walk.iaf0 and walk.itaf < walk.itaf0


@settings(max_examples=100, deadline=None)
@given(table=st.lists(st.tuples(st.floats(0, 10), st.floats(0, 10)), min_size=1, max_size=6),
       d0=st.floats(0.05, 0.95), outer=st.integers(1, 3), inner=st.integers(1, 4),
       ties=st.sampled_from(["increase", "decrease"]))
def test_tune_never_worse(table, d0, outer, inner, ties):
    """Whatever the costs, the result improves both costs or returns d0."""
    def run(d):
        return table[int(round(math.log(d / d0) / math.log(1.25) * 7)) % len(table)]

    res = tune(run, d0, outer_epochs=outer, inner_epochs=inner, ties=ties)
    assert len(res.history) == outer * inner
    assert (res.iaf0, res.itaf0) == tuple(table[0])
    if res.d == d0:
        assert (res.iaf, res.itaf) == (res.iaf0, res.itaf0)
    else:
        assert res.iaf < res.iaf0 and res.itaf < res.itaf0
    saved = [h for h in res.history if h["improved"]]
    if saved:
        assert saved[-1]["d"] == res.d


def test_tune_dead_band_in_closed_loop():
    """Sect. 4.1 on the real loop: pitch IAF/ITAF of a 2 m ANFSMC dive."""
    def run(d):
        r = simulate(dive_diagram(ANFSMC("c", a=1.0, d=d), 2.0), t_end=30.0, dt=0.01)
        return integral_costs(r.t, r["plant.theta"])

    res = tune(run, 0.5, outer_epochs=1, inner_epochs=4, d_max=0.95)
    assert res.iaf <= res.iaf0 and res.itaf <= res.itaf0
    assert all(0 < h["d"] <= 0.95 for h in res.history)
    assert res.iaf0 >= 2.0 / U0 * 0.99   # int |theta| dt >= h/u0 on any dive


def test_integral_costs():
    t = np.linspace(0, 2, 2001)
    iaf, itaf = integral_costs(t, -np.ones_like(t))
    assert iaf == pytest.approx(2.0) and itaf == pytest.approx(2.0)


def _limited_surface(blk, x):
    """S = Kp sat(z, e_max) - Ki theta - Kd q, written out here (z_d = 0)."""
    z, th, q = x
    lim = min(blk.e_max, blk.Ki * blk.theta_max / blk.Kp)   # the glide-pitch limit too
    return blk.Kp * max(-lim, min(lim, z)) - blk.Ki * th - blk.Kd * q


@settings(max_examples=60, deadline=None)
@given(z=st.floats(-6, 6), th=st.floats(-1.0, 1.0), q=st.floats(-0.5, 0.5),
       e_max=st.floats(0.3, 4.0))
def test_depth_error_limit_caps_S_and_u_eq_still_zeroes_its_rate(z, th, q, e_max):
    """With e_max the FSMC's S saturates in z - z_d, and its u_eq makes S' = 0 along the
    nominal plant (the rate of S by central differences along the plant's vector field)."""
    if abs(abs(z) - e_max) < 1e-3:          # the kink itself: S' is one-sided there
        return
    for cls in (FSMC, ANFSMC):
        blk = cls("c", e_max=e_max, e_knee=math.inf, K_int=0.0)
        x0 = blk.discrete.initial if cls is ANFSMC else ()
        out = blk.output(0.0, x0, (0.0, z, th, q, 0.0, 0.0))
        assert out[1] == pytest.approx(_limited_surface(blk, (z, th, q)), abs=1e-12)
    blk = FSMC("c", e_max=e_max, e_knee=math.inf, K_int=0.0)
    u_eq = blk.output(0.0, (), (0.0, z, th, q, 0.0, 0.0))[2]
    f = plant_rhs((z, th, q), u_eq)
    h = 1e-6
    rate = (_limited_surface(blk, np.array((z, th, q)) + h * f)
            - _limited_surface(blk, np.array((z, th, q)) - h * f)) / (2 * h)
    assert rate == pytest.approx(0.0, abs=1e-6)


def test_depth_error_limit_bounds_the_glide_pitch_of_a_deep_dive():
    """Far from the set point S = 0 means Ki theta + Kd q = -Kp e_max: the dive glides at
    theta = -Kp e_max / Ki (q = 0), so the largest |theta| of a 20 m dive is about that."""
    blk = FSMC("c", e_max=0.5)      # a glide below the envelope's pitch limit
    glide = blk.Kp * blk.e_max / blk.Ki
    assert glide < blk.theta_max
    from tests.test_controllers_design import step_loop
    r = simulate(step_loop(blk, 20.0), t_end=15.0, dt=0.01)
    mid = (r.t > 5.0) & (r.t < 8.0)                      # on the surface, still far away
    assert np.all(np.abs(r["c.S"][mid]) < 0.05)
    assert np.allclose(-r["plant.theta"][mid], glide, rtol=0.02)
    linear = simulate(step_loop(FSMC("c", e_max=math.inf, theta_max=math.inf), 20.0),
                      t_end=15.0, dt=0.01)
    assert np.abs(linear["plant.theta"]).max() > 1.5 * glide

"""Presets, reference feed-forward, the tracking adaptation law and the dead zone.

References: the old code's measured numbers (the paper preset must regenerate
them), the closed-form frequency response of the paper's sliding dynamics,
the analytic reference pitch -asin(z_d'/u0), and the laws' defining
properties (monotone gains, frozen outside the boundary layer, no learning
inside the dead zone).
"""
import math

import numpy as np
import pytest

import blocks.std  # noqa: F401  (registers the std blocks)
from blocks.app import compare_command as R
from blocks.auv.controllers import ANFSMC, FSMC, PRESETS
from blocks.core import Diagram, simulate
from blocks.core.model.block import REGISTRY
from blocks.core.run.simulator import Simulator

LIMIT = math.radians(25.0)
U0 = 1.5
A, W = 2.0, 0.1 * math.pi           # z_d = 2 sin(0.1 pi t)


def sine_loop(ctrl, plant=None, feedforward=True):
    """Closed loop on z_d = 2 sin(wt); its rate and acceleration from two more sines."""
    d = Diagram("sine")
    f = W / (2 * math.pi)
    d.add(REGISTRY["sine"]("ref", amplitude=A, frequency=f))
    d.add(REGISTRY["sine"]("ref_d", amplitude=A * W, frequency=f, phase=math.pi / 2))
    d.add(REGISTRY["sine"]("ref_dd", amplitude=A * W * W, frequency=f, phase=math.pi))
    d.add(ctrl)
    d.add(REGISTRY["saturation"]("sat", lower=-LIMIT, upper=LIMIT))
    d.add(REGISTRY["constant"]("dq"))
    d.add(plant or REGISTRY["auv_plant"]("plant", coefficients="printed"))
    wires = [("ref.y", "c.z_d"), ("plant.z", "c.z"), ("plant.theta", "c.theta"),
             ("plant.q", "c.q"), ("c.u", "sat.u"), ("sat.y", "plant.delta"),
             ("dq.y", "plant.d_q")]
    if feedforward:
        wires += [("ref_d.y", "c.z_d_dot"), ("ref_dd.y", "c.z_d_ddot")]
    for a, b in wires:
        d.connect(a, b)
    return d


def step_loop(ctrl, h):
    d = Diagram("dive")
    d.add(REGISTRY["step"]("ref", final=h))
    d.add(ctrl)
    d.add(REGISTRY["saturation"]("sat", lower=-LIMIT, upper=LIMIT))
    d.add(REGISTRY["constant"]("dq"))
    d.add(REGISTRY["auv_plant"]("plant", coefficients="printed"))
    for a, b in (("ref.y", "c.z_d"), ("plant.z", "c.z"), ("plant.theta", "c.theta"),
                 ("plant.q", "c.q"), ("c.u", "sat.u"), ("sat.y", "plant.delta"),
                 ("dq.y", "plant.d_q")):
        d.connect(a, b)
    return d


def fit_sine(t, y):
    """Amplitude and phase (rad) of y ~ amp sin(W t + phase) by least squares."""
    X = np.column_stack([np.sin(W * t), np.cos(W * t), np.ones_like(t)])
    (s, c, _), *_ = np.linalg.lstsq(X, y, rcond=None)
    return math.hypot(s, c), math.atan2(c, s)


# ------------------------------------------------------------- presets
def test_presets_fill_unset_parameters_and_explicit_ones_win():
    for cls in (ANFSMC, FSMC):
        for name, table in PRESETS[cls.type_name].items():
            blk = cls("c", preset=name)
            for key, value in table.items():
                assert getattr(blk, key) == value, (cls.type_name, name, key)
                assert blk.param_values[key] == value
    blk = ANFSMC("c", preset="paper", Kp=1.5, eta1=0.0)
    assert (blk.Kp, blk.Ki, blk.eta1, blk.adapt_law) == (1.5, 7.5, 0.0, "paper")
    assert (blk.Kp_min, blk.Kp_max) == (0.75, 3.0)      # the box follows the given Kp
    assert FSMC("c", preset="paper").reaching == "fixed"
    assert FSMC("c", preset="tuned").reaching == ANFSMC("c", preset="tuned").reaching


# Measured with the code before the presets existed (docs/reproduction.md's Table 2
# analogue; dt = 0.01 s reproduces the 1 ms figures to 1e-9).
OLD = {("dive_2m", "fsmc"): (13.1681, 10.3489), ("dive_2m", "anfsmc"): (12.8186, 9.92536),
       ("dive_5m", "fsmc"): (90.126, 27.6389), ("dive_5m", "anfsmc"): (85.6916, 25.7498),
       ("sine_slow", "anfsmc"): (80.4393, 50.2255),
       ("dive_5m_noise", "anfsmc"): (85.7875, 25.8849)}


@pytest.mark.parametrize("key,ctrl", list(OLD))
def test_paper_preset_diagrams_regenerate_the_old_table(repo, key, ctrl):
    df, res = R.run_scenario(key, ctrl, repo / "diagrams" / "paper", dt=R.QUICK_DT)
    assert df.diagram.blocks["ctrl"].preset == "paper"
    row = R.scenario_metrics(R.BY_KEY[key], df, res)
    assert (row["ISE"], row["IAE"]) == pytest.approx(OLD[(key, ctrl)], rel=2e-5)


# ------------------------------------------------------------- feed-forward
def test_paper_preset_lags_like_its_linear_sliding_dynamics():
    """Without feed-forward, z/z_d = w_n^2/(s^2 + 2 w_n s + w_n^2), w_n = 0.4."""
    r = simulate(sine_loop(FSMC("c", preset="paper"), feedforward=True), t_end=80.0, dt=0.01)
    late = r.t >= 40.0
    amp, ph = fit_sine(r.t[late], r["plant.z"][late])
    g = 0.16 / complex(0.16 - W * W, 0.8 * W)
    assert amp / A == pytest.approx(abs(g), rel=0.03)          # 0.62
    assert ph == pytest.approx(math.atan2(g.imag, g.real), abs=math.radians(3))  # -76 deg


@pytest.mark.parametrize("cls", [ANFSMC, FSMC], ids=["anfsmc", "fsmc"])
def test_feedforward_tracks_the_slow_sinusoid(cls):
    """The tracking errors go to 0: depth on z_d, pitch on -asin(z_d'/u0)."""
    r = simulate(sine_loop(cls("c", preset="tuned")), t_end=40.0, dt=0.01)
    late = r.t >= 20.0                                          # the last full period
    e = r["plant.z"][late] - r["ref.y"][late]
    rms = float(np.sqrt(np.mean(e ** 2)))
    assert rms < (0.02 if cls is ANFSMC else 0.04)
    theta_d = -np.arcsin(A * W * np.cos(W * r.t[late]) / U0)
    assert np.max(np.abs(r["plant.theta"][late] - theta_d)) < math.radians(1.0)
    # without the derivative inputs the same preset lags by metres
    r0 = simulate(sine_loop(cls("c", preset="tuned"), feedforward=False), t_end=40.0, dt=0.01)
    e0 = r0["plant.z"][late] - r0["ref.y"][late]
    assert np.sqrt(np.mean(e0 ** 2)) > 10 * rms


def test_feedforward_batch_lanes_match_single_runs():
    kps = np.array([2.0, 3.0])
    sim = Simulator(sine_loop(ANFSMC("c", preset="tuned", Kp=kps)), dt=0.01, t_end=8.0,
                    lanes=2)
    rb = sim.run()
    for i, kp in enumerate(kps):
        r1 = simulate(sine_loop(ANFSMC("c", preset="tuned", Kp=float(kp))), t_end=8.0,
                      dt=0.01)
        assert np.allclose(rb["plant.z"][i], r1["plant.z"], atol=1e-10)
        assert np.allclose(rb["c.u"][i], r1["c.u"], atol=1e-10)


# ------------------------------------------------------------- adaptation
def test_tracking_law_never_shrinks_the_surface_and_freezes_outside_the_layer():
    blk = ANFSMC("c", preset="tuned", adapt_law="tracking", eta1=5.0, eta2=5.0, eta3=5.0,
                 sigma=0.05, phi=0.3)
    r = simulate(step_loop(blk, 5.0), t_end=30.0, dt=0.01)
    K = np.column_stack([r["c.K_p"], r["c.K_i"], r["c.K_d"]])
    K0 = np.array([blk.Kp, blk.Ki, blk.Kd])
    assert np.all(K >= K0 - 1e-12)                             # never below the design
    assert np.max(K[:, 0] - K0[0]) > 1e-3                      # and it does adapt
    outside = np.abs(r["c.S"][:-1]) > blk.phi
    assert outside.sum() > 10
    assert np.all(np.diff(K, axis=0)[outside] == 0.0)          # frozen while |S| > phi
    # the paper's S^2 descent at the same rates shrinks Kp during the reaching phase
    paper = ANFSMC("c", preset="tuned", adapt_law="paper", eta1=5.0, eta2=0.0, eta3=0.0,
                   phi=float("inf"))
    rp = simulate(step_loop(paper, 5.0), t_end=30.0, dt=0.01)
    assert rp["c.K_p"].min() < 0.9 * paper.Kp


def test_network_does_not_learn_inside_the_dead_zone():
    blk = ANFSMC("c", preset="tuned", nn_inputs="e_edot", dead_zone=0.2, e_knee=float("inf"),
                 K_int=0.0)   # a linear depth term, so that z below gives S exactly
    x = blk.discrete.initial
    w = slice(6, None)
    theta = 0.01
    for s_target, moves in ((0.05, False), (0.5, True)):
        z = (s_target + blk.Ki * theta) / blk.Kp      # S = Kp z - Ki theta = s_target
        u = (0.0, z, theta, 0.0, 0.0, 0.0)
        s = blk.output(0.0, x, u)[1]
        assert (abs(s) > blk.dead_zone) == moves
        new = blk.update(0.0, x, u)
        assert (tuple(new[w]) != tuple(x[w])) == moves


@pytest.mark.parametrize("cls", [ANFSMC, FSMC], ids=["anfsmc", "fsmc"])
def test_tuned_controllers_trace_to_c(cls):
    """Every signal-dependent step goes through ops: the C backend takes the whole block."""
    a = Simulator(sine_loop(cls("c", preset="tuned")), dt=0.01, t_end=5.0).run()
    sim = Simulator(sine_loop(cls("c", preset="tuned")), dt=0.01, t_end=5.0, backend="c")
    b = sim.run()
    assert sim.c_python_only == {}
    assert np.allclose(a["plant.z"], b["plant.z"], atol=1e-12)


def test_paper_diagrams_differ_only_in_the_controller(repo):
    import yaml
    for scn in R.SCENARIOS:
        pair = [yaml.safe_load((repo / "diagrams" / "paper" / f"{c}_{scn.key}.yaml").read_text())
                for c in ("anfsmc", "fsmc")]
        for d, c in zip(pair, ("anfsmc", "fsmc")):
            assert d["blocks"].pop("ctrl") == {"type": c, "preset": "paper", "period": 0.01}
            d.pop("name"), d.pop("description")
        assert pair[0] == pair[1], scn.key


# ------------------------------------------------------------- acceptance (shipped diagrams)
@pytest.fixture(scope="module")
def shipped():
    keys = ("dive_2m", "dive_5m", "sine_slow", "dive_5m_noise")
    return {(k, c): R.run_scenario(k, c, dt=R.QUICK_DT) for k in keys for c in ("anfsmc", "fsmc")}


@pytest.mark.parametrize("ctrl", ["anfsmc", "fsmc"])
def test_shipped_dives_are_fast_smooth_and_within_5_percent_overshoot(shipped, ctrl):
    for key in ("dive_2m", "dive_5m"):
        df, res = shipped[(key, ctrl)]
        row = R.scenario_metrics(R.BY_KEY[key], df, res)
        assert row["overshoot_pct"] <= 5.0 and row["tv_delta_rad"] <= 2.0, key
        # issue 9's lines against the open-loop optima of docs/bound.md (ISE 7.158 and 67.47,
        # IAE 4.520 and 17.23; the paper preset's ISE is 12.8-13.2 and 85.7-90.1)
        assert row["ISE"] <= 1.05 * {"dive_2m": 7.158, "dive_5m": 67.47}[key]
        assert row["IAE"] <= 1.10 * {"dive_2m": 4.520, "dive_5m": 17.23}[key]


def test_shipped_anfsmc_tracks_the_slow_sinusoid_within_2_cm(shipped):
    _, res = shipped[("sine_slow", "anfsmc")]
    late = res.t >= res.t[-1] - 20.0                 # the last full period
    e = res["ref.y"][late] - res["plant.z"][late]
    assert np.sqrt(np.mean(e ** 2)) <= 0.02



@pytest.mark.parametrize("ctrl", ["anfsmc", "fsmc"])
def test_noise_costs_under_2_percent_ise_and_under_5_rad_of_stern_plane(shipped, ctrl):
    clean = R.scenario_metrics(R.BY_KEY["dive_5m"], *shipped[("dive_5m", ctrl)])
    noisy = R.scenario_metrics(R.BY_KEY["dive_5m_noise"], *shipped[("dive_5m_noise", ctrl)])
    assert abs(noisy["ISE"] / clean["ISE"] - 1.0) <= 0.02
    assert noisy["tv_delta_rad"] <= 5.0

def test_noise_on_S_stays_inside_the_dead_zone(shipped):
    """docs/controllers.md, "Dead zone": after the reaching phase the closed loop holds the
    noisy S below dead_zone, so the network never learns from the depth noise."""
    df, res = shipped[("dive_5m_noise", "anfsmc")]
    late = res.t >= 15.0
    s = res["ctrl.S"][late]
    zone = df.diagram.blocks["ctrl"].dead_zone
    clean = shipped[("dive_5m", "anfsmc")][1]["ctrl.S"][late]
    assert np.std(s) > 100 * np.std(clean)          # the noise does reach S
    assert np.max(np.abs(s)) < zone


def test_ablation_command_switches_one_part_off_per_row(cli):
    code, out, err = cli("ablation", "--quick", "--scenarios", "sine_slow")
    assert code == 0, err
    rows = [line.split(" | ") for line in out.splitlines()[2:]]
    assert [r[1] for r in rows] == [v[0] for v in __import__(
        "blocks.app.ablation_command", fromlist=["VARIANTS"]).VARIANTS]
    rms = {r[1]: float(r[-1].strip(" |")) for r in rows}
    # the network helps on the moving reference (measured 0.00045 m with it, 0.0023 m
    # without, docs/reproduction.md "Ablation")
    assert rms["network off"] > 1.5 * rms["ANFSMC as shipped (network on, surface fixed)"]
    code, _, err = cli("ablation", "--scenarios", "dive_9m")
    assert code == 2 and "dive_9m" in err


def test_shaped_staircase_keeps_the_stern_plane_under_2_rad(repo):
    """docs/reproduction.md, "Clean runs: total variation": the staircase fed as steps needs
    about 1.4 rad per step; the shipped staircase, shaped by its reference model, < 2 rad."""
    from blocks.auv import metrics as M
    from blocks.core.load.loader import load
    tv = {}
    for name in ("diagrams/anfsmc_staircase.yaml", "examples/anfsmc_staircase_steps.yaml"):
        df = load(str(repo / name), ["simulation.dt=0.01", "simulation.log_every=1"])
        s = df.simulation
        r = Simulator(df.diagram, s["dt"], s["t_end"], s["solver"],
                      ["stern.y", "plant.z", "ref.y"], s["log_every"]).run()
        tv[name] = M.total_variation(r.t, r["stern.y"])
        late = r.t >= 75.0                      # the last set point, 6 m, is reached
        assert np.max(np.abs(r["plant.z"][late] - 6.0)) < 0.05, name
    assert tv["diagrams/anfsmc_staircase.yaml"] <= 2.0
    assert tv["examples/anfsmc_staircase_steps.yaml"] > 4.0

"""``divesim bound`` and blocks/auv/bound.py: the open-loop optimum of a dive.

References independent of the code under test: central finite differences,
scipy's solve_ivp, a vectorised brute-force search written here, and the
shipped controllers run by the simulator.
"""
from __future__ import annotations

import csv
import itertools
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import solve_ivp

from blocks.auv import adjoint as A
from blocks.auv import bound as B
from blocks.auv.plant import AUVPlant
from blocks.core import Diagram
from blocks.core.load.loader import load
from blocks.std.math import Saturation
from blocks.std.sources import Constant, Sine, Step

MODEL = A.PlantModel.of(AUVPlant("p"))
DEG = math.pi / 180


def f_plant(x, delta, d, m=MODEL):
    z, th, q = x
    return np.array([-m.u0 * np.sin(th), q, m.a * np.sin(th) + m.b * q + m.c * delta + m.e * d])


@settings(max_examples=40, deadline=None)
@given(th=st.floats(-2.5, 2.5), q=st.floats(-1.0, 1.0), z=st.floats(-5, 5),
       delta=st.floats(-0.5, 0.5), d=st.floats(-1, 1), h=st.floats(1e-3, 0.2))
def test_rk4_step_jacobians_match_finite_differences(th, q, z, delta, d, h):
    x = np.array([z, th, q])
    dd = (d, 0.5 * d, -d)
    jx, jd = A.step_jacobian(MODEL, h, x, delta, dd)

    def step(x_, u_):
        return np.array(A.rk4_step(MODEL, h, *x_, u_, *dd)[:3])
    eps = 1e-6
    fd_x = np.column_stack([(step(x + eps * e, delta) - step(x - eps * e, delta)) / (2 * eps)
                            for e in np.eye(3)])
    fd_d = (step(x, delta + eps) - step(x, delta - eps)) / (2 * eps)
    assert np.allclose(jx, fd_x, atol=1e-7, rtol=1e-6)
    assert np.allclose(jd, fd_d, atol=1e-9, rtol=1e-6)


def test_rk4_map_matches_solve_ivp():
    rng = np.random.default_rng(1)
    n, ns, cell = 30, 4, 0.1
    delta = rng.uniform(-0.4, 0.4, n)
    t = np.arange(2 * n * ns + 1) * cell / ns / 2
    dq = 0.5 * np.sin(np.pi * t)
    hz = A.Horizon(MODEL, (0.1, 0.2, -0.1), cell / ns, ns, n, (0.0,) * (n * ns + 1),
                   tuple(dq))
    x = A.simulate(hz, delta)
    sol = solve_ivp(lambda tt, y: f_plant(y, delta[min(int(tt / cell), n - 1)],
                                          0.5 * np.sin(np.pi * tt)),
                    (0, n * cell), [0.1, 0.2, -0.1], rtol=1e-11, atol=1e-12, max_step=cell / 8,
                    t_eval=np.arange(n + 1) * cell)
    assert np.allclose(x[::ns], sol.y.T, atol=1e-7)


@pytest.mark.parametrize("kind,eps", [("ise", 0.0), ("iae", 0.05)])
def test_adjoint_gradient_matches_finite_differences(kind, eps):
    rng = np.random.default_rng(2)
    n, ns = 25, 3
    hz = A.Horizon(MODEL, (0.0, 0.0, 0.0), 0.1 / ns, ns, n,
                   tuple(np.linspace(0.2, 1.0, n * ns + 1)), (0.1,) * (2 * n * ns + 1))
    delta = rng.uniform(-0.4, 0.4, n)
    J, g = A.cost_and_gradient(hz, delta, kind, eps)
    fd = np.empty(n)
    for i in range(n):
        e = np.zeros(n)
        e[i] = 1e-6
        fd[i] = (A.cost_and_gradient(hz, delta + e, kind, eps)[0]
                 - A.cost_and_gradient(hz, delta - e, kind, eps)[0]) / 2e-6
    assert np.allclose(g, fd, rtol=1e-5, atol=1e-8 * np.abs(fd).max())
    assert J > 0


# ------------------------------------------------------- brute force
def small_diagram(final=0.3, z0=0.0, theta0=0.0, limit=25 * DEG):
    d = Diagram("small")
    for b in (Step("ref", final=final), Constant("u", value=0.0),
              Saturation("stern", lower=-limit, upper=limit), Constant("dq", value=0.0),
              AUVPlant("plant", z0=z0, theta0=theta0)):
        d.add(b)
    for a, b in (("u.y", "stern.u"), ("stern.y", "plant.delta"), ("dq.y", "plant.d_q")):
        d.connect(a, b)
    return d


def brute_costs(deltas, cell, ref, x0, h=5e-3):
    """ISE and IAE of every candidate history (rows), by a vectorised fine RK4 here."""
    n_lanes, n_cells = deltas.shape
    x = np.tile(np.asarray(x0, dtype=float)[:, None], (1, n_lanes))
    steps = round(cell / h)
    ise = np.zeros(n_lanes)
    iae = np.zeros(n_lanes)
    e_prev = x[0] - ref
    for i in range(n_cells):
        u = deltas[:, i]
        for _ in range(steps):
            k1 = f_plant(x, u, 0.0)
            k2 = f_plant(x + h / 2 * k1, u, 0.0)
            k3 = f_plant(x + h / 2 * k2, u, 0.0)
            k4 = f_plant(x + h * k3, u, 0.0)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            e = x[0] - ref
            ise += h / 2 * (e * e + e_prev * e_prev)
            iae += h / 2 * (np.abs(e) + np.abs(e_prev))
            e_prev = e
    return ise, iae


def test_optimum_agrees_with_a_brute_force_search():
    # 3 cells of 1 s from rest towards 0.3 m: the best history is not at the limits
    cell, ref, limit = 1.0, 0.3, 25 * DEG
    p = B.problem_from(small_diagram(ref), t_end=3.0, dt=0.005, cell=cell, substeps=20,
                       reference="ref.y")
    res = B.bound(p, starts=("zero", "bangbang"))
    grid = np.linspace(-limit, limit, 25)
    cands = np.array(list(itertools.product(grid, repeat=3)))
    ise, iae = brute_costs(cands, cell, ref, (0.0, 0.0, 0.0))
    for cost, brute in (("ise", ise), ("iae", iae)):
        found = res.figures[cost][cost.upper()]
        best = brute.min()
        # the optimiser may only beat the grid, and by little (the grid is 2.1 deg apart)
        assert found <= best + 1e-6 * best, cost
        assert found >= 0.97 * best, cost
        # its own history scores the same under the brute-force integrator
        again = brute_costs(res.best[cost].delta[None, :], cell, ref, (0, 0, 0))
        assert again[0 if cost == "ise" else 1][0] == pytest.approx(found, rel=1e-6)
    assert res.best["ise"].status == 0 and res.best["ise"].pg_norm < 1e-4
    interior = np.abs(res.best["ise"].delta) < limit - 1e-3
    assert interior.any()  # a real test of the gradient, not only of the box


def test_reference_and_disturbance_are_functions_of_time():
    d = small_diagram()
    d.blocks.pop("ref")
    d.add(Sine("ref", amplitude=1.0, frequency=0.1))
    d.blocks.pop("dq")
    d.add(Sine("dq", amplitude=0.5, frequency=0.5))
    p = B.problem_from(d, t_end=2.0, dt=0.01, cell=0.1, reference="ref.y")
    hz = B.horizon(p)
    t = np.arange(len(hz.ref)) * p.h
    assert np.allclose(hz.ref, np.sin(0.2 * np.pi * t), atol=1e-12)
    th = np.arange(len(hz.dq)) * p.h / 2
    assert np.allclose(hz.dq, 0.5 * np.sin(np.pi * th), atol=1e-12)
    # the re-simulation by the diagram's simulator agrees with the optimiser's RK4
    delta = np.linspace(-0.3, 0.3, p.n_cells)
    res = B.resimulate(p, delta)
    x = A.simulate(hz, delta)
    assert np.allclose(res["plant.z"][:: round(p.h / p.dt)], x[:, 0], atol=1e-8)


# ------------------------------------------------------- the shipped diagrams
def test_bound_lies_below_both_shipped_controllers_on_the_2m_step(repo):
    over = ["simulation.t_end=8", "simulation.dt=0.01"]
    figures = {}
    for ctrl in ("anfsmc", "fsmc"):
        df = load(repo / "diagrams" / f"{ctrl}_dive_2m.yaml", over)
        p = B.problem_from_file(df, cell=0.2, substeps=2)
        res = B.controller_run(p)
        figures[ctrl] = B.errors_of(p, res)
    # from starts that owe nothing to the controllers
    b = B.bound(p, starts=("zero", "bangbang"))
    for cost in ("ISE", "IAE"):
        found = b.figures[cost.lower()][cost]
        assert found < figures["anfsmc"][cost] and found < figures["fsmc"][cost], cost
        assert found >= (2.0 ** 3 / 4.5 if cost == "ISE" else 2.0 ** 2 / 3.0)  # kinematic
    s = b.summary()
    for cost in ("ise", "iae"):
        e = s["costs"][cost]
        assert e["status"] == 0 and "CONVERGENCE" in e["message"] and e["iterations"] > 0
        assert 0.0 < e["share_at_limit"] < 1.0 and math.isfinite(
            e["projected_gradient_inf_norm"])
    assert [st_["eps"] for st_ in s["costs"]["iae"]["stages"]] == list(B.IAE_EPS)


# ------------------------------------------------------- the command
def test_cli_writes_history_trajectories_figure_and_summary(cli, repo, tmp_path):
    code, out, err = cli("bound", repo / "diagrams" / "anfsmc_dive_2m.yaml",
                         "--set", "simulation.t_end=4", "--set", "simulation.dt=0.01",
                         "--cell", "0.2", "--substeps", "2", "--cost", "ise", "--out", tmp_path)
    assert code == 0, err
    stem = "anfsmc_dive_2m_bound"
    names = {p.name for p in tmp_path.iterdir()}
    assert {f"{stem}.json", f"{stem}.csv", f"{stem}.npz", f"{stem}.png",
            f"{stem}_history.csv"} == names
    summary = json.loads((tmp_path / f"{stem}.json").read_text())
    ise = summary["costs"]["ise"]
    assert ise["status"] == 0 and ise["iterations"] > 0 and "iae" not in summary["costs"]
    assert summary["n_cells"] == 20 and summary["controller"]["ISE"] > ise["ISE"]
    hist = np.genfromtxt(tmp_path / f"{stem}_history.csv", delimiter=",", names=True)
    assert len(hist) == 20 and np.all(np.abs(hist["delta_ise"]) <= 25 * DEG + 1e-12)
    data = np.load(tmp_path / f"{stem}.npz")
    assert data["t"].size == 401 and data["ise.z"][0] == 0.0
    assert (tmp_path / f"{stem}.png").read_bytes()[:4] == b"\x89PNG"
    assert "local optimum" in out and "infimum can only be lower" in out
    assert "converged" in out and "projected-gradient" in out and "at a limit" in out


def test_cli_without_a_saturation_exits_2(cli, tmp_path):
    path = tmp_path / "nosat.yaml"
    path.write_text("""name: nosat
blocks:
  ref:   {type: step, final: 2.0}
  err:   {type: sum, signs: "+-"}
  k:     {type: gain, k: 0.5}
  dq:    {type: constant, value: 0.0}
  plant: {type: auv_plant}
wires:
  - ref.y -> err.u1
  - plant.z -> err.u2
  - err.y -> k.u
  - k.y -> plant.delta
  - dq.y -> plant.d_q
simulation: {t_end: 2, dt: 0.01}
""")
    code, out, err = cli("bound", path, "--ref", "ref.y", "--out", tmp_path / "o")
    assert code == 2
    assert "nosat.yaml" in err and "saturation" in err and "plant.delta" in err
    assert "Traceback" not in err
    text = path.read_text().replace("  - k.y -> plant.delta", "  - k.y -> sat.u\n  - sat.y -> plant.delta")
    path.write_text(text.replace("  dq:", "  sat:   {type: saturation, lower: -0.4, upper: 0.4}\n  dq:"))
    code, _, err = cli("bound", path, "--out", tmp_path / "o")  # no z_d to read the reference
    assert code == 2 and "--ref" in err and "z_d" in err


def test_cli_bad_options_exit_2(cli, repo, tmp_path):
    dive = repo / "diagrams" / "anfsmc_dive_2m.yaml"
    code, _, err = cli("bound", dive, "--cell", "0.0155", "--out", tmp_path)
    assert code == 2 and "--cell" in err and "multiple" in err
    code, _, err = cli("bound", dive, "--starts", "zeros", "--out", tmp_path)
    assert code == 2 and "did you mean 'zero'" in err


# ------------------------------------------------------- divesim compare
def test_compare_prints_the_bound_with_each_controllers_ratio_and_caches_it(cli, tmp_path):
    args = ("compare", "--quick", "--no-figures", "--scenarios", "dive_2m,sine_slow",
            "--out", tmp_path)
    code, out, err = cli(*args)
    assert code == 0, err
    assert "Against the open-loop optimum" in out and "infimum can only be lower" in out
    with open(tmp_path / "table2.csv", newline="") as fh:
        rows = {(r["scenario"], r["controller"]): r for r in csv.DictReader(fh)}
    for ctrl in ("fsmc", "anfsmc"):
        r = rows[("dive_2m", ctrl)]
        for m in ("ISE", "IAE"):
            opt, ratio = float(r[f"{m}_optimum"]), float(r[f"{m}_ratio"])
            assert opt >= float(r[f"{m}_lower_bound"])  # the kinematic bound holds
            assert ratio == pytest.approx(float(r[m]) / opt, rel=1e-5) and ratio > 1.0
        assert rows[("sine_slow", ctrl)]["ISE_optimum"] == ""  # steps only
    meta = json.loads((tmp_path / "compare.json").read_text())
    assert meta["bounds"]["dive_2m"]["cached"] is False
    assert list(meta["bounds"]) == ["dive_2m"]
    first = (tmp_path / "table2.csv").read_bytes()
    code, out, err = cli(*args)
    assert code == 0, err
    assert json.loads((tmp_path / "compare.json").read_text())["bounds"]["dive_2m"]["cached"]
    assert (tmp_path / "table2.csv").read_bytes() == first


def test_a_tie_prefers_the_converged_run():
    from types import SimpleNamespace as R
    from blocks.auv.bound import _better
    converged, abnormal = R(value=7.0, status=0), R(value=7.0 * (1 - 1e-12), status=2)
    assert _better(converged, abnormal) and not _better(abnormal, converged)
    assert _better(R(value=6.9, status=2), converged)          # a lower optimum still wins
    assert not _better(R(value=7.1, status=0), abnormal)


# ------------------------------------------------------- the pitch limit of the envelope
def brute_pitch(deltas, cell, h=5e-3):
    """Largest |theta| of every candidate history (rows), by the fine RK4 here."""
    n_lanes, n_cells = deltas.shape
    x = np.zeros((3, n_lanes))
    top = np.zeros(n_lanes)
    for i in range(n_cells):
        u = deltas[:, i]
        for _ in range(round(cell / h)):
            k1 = f_plant(x, u, 0.0)
            k2 = f_plant(x + h / 2 * k1, u, 0.0)
            k3 = f_plant(x + h / 2 * k2, u, 0.0)
            k4 = f_plant(x + h * k3, u, 0.0)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            top = np.maximum(top, np.abs(x[1]))
    return top


def test_pitch_limit_agrees_with_a_brute_force_search_among_feasible_histories():
    from blocks.auv.envelope import Envelope
    cell, ref, limit, th_max = 1.0, 1.5, 25 * DEG, 8 * DEG
    p = B.problem_from(small_diagram(ref), t_end=3.0, dt=0.005, cell=cell, substeps=20,
                       reference="ref.y", envelope=Envelope(theta_max=th_max))
    res = B.bound(p, costs=("ise",), starts=("zero", "bangbang"))
    grid = np.linspace(-limit, limit, 25)
    cands = np.array(list(itertools.product(grid, repeat=3)))
    ise, _ = brute_costs(cands, cell, ref, (0.0, 0.0, 0.0))
    top = brute_pitch(cands, cell)
    best_free, best_feasible = ise.min(), ise[top <= th_max].min()
    assert best_feasible > 1.05 * best_free  # the limit is active
    found = res.figures["ise"]["ISE"]
    assert found <= best_feasible * (1 + 1e-6) and found >= 0.97 * best_feasible
    # its largest pitch is on the limit, by the brute-force integrator too
    theta = brute_pitch(res.best["ise"].delta[None, :], cell)[0]
    assert abs(theta - th_max) <= B.LIMIT_TOL
    assert abs(res.figures["ise"]["max_abs_theta"] - th_max) <= B.LIMIT_TOL
    assert res.best["ise"].penalty  # the penalty stages are recorded


def test_pitch_limit_binds_on_a_deep_step_and_leaves_a_shallow_one_unchanged(repo):
    from blocks.auv.envelope import UNCONSTRAINED, VEHICLE
    out = {}
    for h in (2.0, 6.0):
        df = load(repo / "diagrams" / "fsmc_dive_5m.yaml",
                  [f"ref.final={h}", "simulation.t_end=12", "simulation.dt=0.01"])
        for name, env in (("free", UNCONSTRAINED), ("vehicle", VEHICLE)):
            p = B.problem_from_file(df, cell=0.25, substeps=5, envelope=env)
            out[h, name] = B.bound(p, costs=("ise",), starts=("bangbang",))
    free, lim = out[6.0, "free"], out[6.0, "vehicle"]
    assert free.figures["ise"]["max_abs_theta"] > VEHICLE.theta_max + 0.05
    assert abs(lim.figures["ise"]["max_abs_theta"] - VEHICLE.theta_max) <= B.LIMIT_TOL
    assert lim.figures["ise"]["ISE"] > free.figures["ise"]["ISE"]
    # at 2 m the free optimum stays inside the limit: the same history, bit for bit
    assert out[2.0, "free"].figures["ise"]["max_abs_theta"] < VEHICLE.theta_max
    assert np.array_equal(out[2.0, "free"].best["ise"].delta, out[2.0, "vehicle"].best["ise"].delta)
    assert out[2.0, "vehicle"].best["ise"].penalty == []


def test_adjoint_gradient_with_the_state_penalty_matches_finite_differences():
    rng = np.random.default_rng(3)
    n, ns = 25, 3
    hz = A.Horizon(MODEL, (0.0, 0.3, 0.2), 0.1 / ns, ns, n,
                   tuple(np.linspace(0.2, 1.0, n * ns + 1)), (0.1,) * (2 * n * ns + 1))
    delta = rng.uniform(-0.4, 0.4, n)
    lim = (0.25, 0.15)
    J, g = A.cost_and_gradient(hz, delta, "ise", 0.0, lim, 50.0)
    assert J > A.cost_and_gradient(hz, delta, "ise")[0]  # the limits are violated
    fd = np.array([(A.cost_and_gradient(hz, delta + 1e-6 * e, "ise", 0.0, lim, 50.0)[0]
                    - A.cost_and_gradient(hz, delta - 1e-6 * e, "ise", 0.0, lim, 50.0)[0])
                   / 2e-6 for e in np.eye(n)])
    assert np.allclose(g, fd, rtol=1e-5, atol=1e-8 * np.abs(fd).max())


def test_cli_theta_max_limits_the_pitch_and_records_the_envelope(cli, repo, tmp_path):
    """--theta-max 20 on a 2 m step (whose optimum pitches to about 38 deg): the optimum's
    largest pitch is 20 deg to LIMIT_TOL, and the JSON names the envelope."""
    code, out, err = cli("bound", repo / "diagrams" / "fsmc_dive_2m.yaml",
                         "--set", "simulation.t_end=8", "--set", "simulation.dt=0.01",
                         "--cell", "0.2", "--substeps", "2", "--cost", "ise",
                         "--starts", "bangbang", "--theta-max", "20", "--out", tmp_path)
    assert code == 0, err
    summary = json.loads((tmp_path / "fsmc_dive_2m_bound.json").read_text())
    env = summary["envelope"]
    assert env["theta_max_rad"] == pytest.approx(20 * DEG) and env["q_max_rad_s"] is None
    ise = summary["costs"]["ise"]
    assert abs(ise["max_abs_theta"] - 20 * DEG) <= B.LIMIT_TOL and ise["penalty"]
    assert "|theta| <= 20 deg" in out and "penalty continuation" in out
    code, _, err = cli("bound", repo / "diagrams" / "fsmc_dive_2m.yaml", "--theta-max", "-3",
                       "--out", tmp_path / "x")
    assert code == 2 and "--theta-max" in err and "must be > 0 deg" in err


def test_cli_q_max_refusal_names_its_unit(cli, repo, tmp_path):
    code, _, err = cli("bound", repo / "diagrams" / "fsmc_dive_2m.yaml", "--q-max", "0",
                       "--out", tmp_path / "x")
    assert code == 2 and "--q-max" in err and "must be > 0 deg/s" in err

"""divesim optimize: the cost language, a known optimum (LQR), seeds, resume, corners, errors."""
from __future__ import annotations

import json
import math
import re
import shlex
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from blocks.auv import metrics as auv_metrics
from blocks.batch import measures
from blocks.batch.cost import Cost
from blocks.batch.optimize import (Cache, Evaluator, optimize, parse_corner, parse_param,
                                   problem)
from blocks.core.errors import UserError
from blocks.core.load.loader import load
from blocks.core.run.simulator import simulate
from dc_motor import motor_yaml

# x' = -a x + b u, u = -K x (K = ctrl.k), x(0) = 1; "zero" is the reference 0
A, B, R = 1.0, 2.0, 0.5
LQR = f"""\
name: lqr
blocks:
  zero:  {{type: constant, value: 0.0}}
  plant: {{type: state_space, A: [[{-A}]], B: [[{B}]], C: [[1.0]], D: [[0.0]], x0: [1.0]}}
  ctrl:  {{type: gain, k: 0.5}}
  neg:   {{type: gain, k: -1.0}}
  mix:   {{type: sum, signs: "++"}}
wires:
  - plant.y -> ctrl.u
  - ctrl.y -> neg.u
  - neg.y -> mix.u1
  - zero.y -> mix.u2
  - mix.y -> plant.u
simulation: {{t_end: 8, dt: 0.01, solver: rk4}}
"""
COST = f"ISE + {R}*ise(neg.y)"


@pytest.fixture
def lqr(tmp_path):
    path = tmp_path / "lqr.yaml"
    path.write_text(LQR)
    return path


def lqr_problem(path, **kw):
    return problem([load(path)], [parse_param("ctrl.k=0:3")], COST, track="plant.y:zero.y",
                   **kw)


def history(out):
    return (out / "optimize_history.csv").read_text()


# ---------------------------------------------------------------- metrics and cost
signals = st.lists(st.floats(-10, 10), min_size=3, max_size=40)


def _settling_reference(t, y, target, band=0.02):
    """Plain-Python 2 % settling time: the last crossing into the band, interpolated."""
    tol = band * abs(target - y[0])
    if tol == 0 or abs(y[-1] - target) > tol:
        return math.nan
    last = None
    for k in range(len(y)):
        if abs(y[k] - target) > tol:
            last = k
    if last is None:
        return 0.0
    d0, d1 = abs(y[last] - target) - tol, abs(y[last + 1] - target) - tol
    return t[last] + d0 / (d0 - d1) * (t[last + 1] - t[last]) - t[0]


def _rerun_cost(cli, diagram, fragment, out):
    """The LQR cost of one ``divesim run`` of ``diagram`` with the ``fragment`` applied."""
    code, _, err = cli("run", diagram, "--set-file", fragment, "--out", out, "--no-progress")
    assert code == 0, err
    one = np.load(out / f"{Path(diagram).stem}.npz")
    return (auv_metrics.ise(one["t"], one["plant.y"])
            + R * auv_metrics.ise(one["t"], one["neg.y"]))


@settings(max_examples=60, deadline=None)
@given(signals, st.floats(-5, 5))
def test_lane_measures_against_independent_references(values, target):
    """Every lane of blocks.batch.measures against scipy's trapezoid and plain loops."""
    from scipy.integrate import trapezoid
    y = np.array(values)
    t = np.linspace(0.0, 2.0, y.size)
    Y = np.vstack([y, y[::-1], 0.5 * y])
    targets = np.full(3, target)
    got = {name: fn(t, Y) for name, fn in (
        ("ise", measures.ise), ("iae", measures.iae), ("itae", measures.itae),
        ("tv", measures.total_variation), ("energy", measures.control_energy),
        ("max", measures.max_abs), ("rms", measures.rms))}
    over = measures.overshoot(t, Y, targets)
    settle = measures.settling_time(t, Y, targets)
    for k, row in enumerate(Y):
        approx = dict(rel=1e-9, abs=1e-9)
        assert got["ise"][k] == pytest.approx(trapezoid(row ** 2, t), **approx)
        assert got["iae"][k] == pytest.approx(trapezoid(np.abs(row), t), **approx)
        assert got["itae"][k] == pytest.approx(trapezoid(t * np.abs(row), t), **approx)
        assert got["rms"][k] == pytest.approx(math.sqrt(trapezoid(row ** 2, t) / 2.0), **approx)
        assert got["tv"][k] == pytest.approx(sum(abs(b - a) for a, b in zip(row, row[1:])),
                                             **approx)
        assert got["energy"][k] == pytest.approx(
            sum((t[i + 1] - t[i]) * row[i] ** 2 for i in range(len(row) - 1)), **approx)
        assert got["max"][k] == max(abs(v) for v in row)
        h = target - row[0]
        want = math.nan if h == 0 else 100 * max(0.0, max((v - target) * math.copysign(1, h)
                                                         for v in row)) / abs(h)
        assert (math.isnan(want) and math.isnan(over[k])) or over[k] == pytest.approx(want)
        want = _settling_reference(t, row, target)
        assert (math.isnan(want) and math.isnan(settle[k])) or \
            settle[k] == pytest.approx(want, abs=1e-9)


def test_cost_language_against_hand_computed_values():
    t = np.linspace(0.0, 40.0, 4001)
    y = np.vstack([2 * np.sin(0.1 * np.pi * t), 1.9 * np.sin(0.1 * np.pi * t - 0.1)])
    r = np.broadcast_to(2 * np.sin(0.1 * np.pi * t), y.shape)
    u = np.vstack([np.cos(t), 2 * np.cos(t)])
    sig = {"plant.z": y, "ref.y": r, "stern.y": u}
    dflt = {"Y": "plant.z", "R": "ref.y", "U": "stern.y"}
    c = Cost("rms(ref.y - plant.z, -20) + 10*max(0, maxu - 1.5) + N*TV", ("N",))
    cost, terms = c.evaluate(t, sig, dflt, {"N": 0.5})
    last = t >= 20.0
    e = r - y
    rms = np.sqrt(np.trapezoid(e[:, last] ** 2, t[last], axis=1) / 20.0)
    tv = np.abs(np.diff(u, axis=1)).sum(axis=1)
    expect = rms + 10 * np.maximum(0, np.abs(u).max(axis=1) - 1.5) + 0.5 * tv
    np.testing.assert_allclose(cost, expect, rtol=1e-12)
    assert rms[0] == 0.0 and rms[1] > 0.05
    assert set(terms) == {"rms(ref.y - plant.z, -20)", "maxu", "TV"}
    # the RMS of a sinusoid over its last full period is its amplitude / sqrt(2)
    sin_rms, _ = Cost("rms(plant.z, -20)").evaluate(t, sig)
    assert sin_rms[0] == pytest.approx(2 / math.sqrt(2), rel=1e-6)


# ---------------------------------------------------------------- the known optimum
def test_recovers_the_lqr_gain(lqr, tmp_path, cli):
    """ISE + r int u^2 of x' = -a x + b u, u = -K x is least at the LQR gain."""
    import control
    K_lqr, _, _ = control.lqr(np.array([[-A]]), np.array([[B]]), np.array([[1.0]]),
                              np.array([[R]]))
    k_star = (-A + math.sqrt(A * A + B * B / R)) / B
    assert float(K_lqr[0, 0]) == pytest.approx(k_star, rel=1e-9)
    res = optimize(lqr_problem(lqr), tmp_path / "out", seed=3, popsize=8, maxiter=20,
                   scheduler="none", plot=False)
    k = res.best_params["ctrl.k"]
    assert k == pytest.approx(k_star, rel=2e-3)
    # the optimal cost is P x0^2 with P = r K / b
    assert res.best["values"][0] == pytest.approx(R * k_star / B, rel=1e-3)
    meta = json.loads((tmp_path / "out" / "optimize.json").read_text())
    assert meta["best"]["params"]["ctrl.k"] == k
    from blocks.batch.optimize_report import shortest
    printed = shortest(k)   # the fewest digits within 1e-9 of k
    assert meta["best"]["set"] == f"--set ctrl.k={printed!r}"
    assert abs(printed - k) <= 1e-9 * abs(k) and len(repr(printed)) <= len(repr(k))
    fragment = (tmp_path / "out" / "optimize_best.yaml").read_text()
    import yaml
    assert yaml.safe_load(fragment) == {"blocks": {"ctrl": {"k": k}}}
    # the fragment, applied to the diagram, reproduces the best cost in a single run
    single = _rerun_cost(cli, lqr, tmp_path / "out" / "optimize_best.yaml", tmp_path / "run")
    assert single == pytest.approx(res.best["values"][0], rel=1e-12)


def test_a_named_parameter_is_tuned_and_its_fragment_applies(tmp_path, cli):
    """--param params.NAME tunes a value of the diagram's parameters: section."""
    path = tmp_path / "named.yaml"
    path.write_text(LQR.replace("name: lqr\n", "name: named\nparameters: {K: 0.5}\n")
                    .replace("ctrl:  {type: gain, k: 0.5}", "ctrl:  {type: gain, k: K}"))
    code, out, err = cli("optimize", path, "--param", "params.K=0:3", "--track",
                         "plant.y:zero.y", "--cost", COST, "--popsize", "4", "--maxiter", "2",
                         "--no-polish", "--scheduler", "none", "--out", tmp_path / "o",
                         "--no-progress")
    assert code == 0, err
    import yaml
    meta = json.loads((tmp_path / "o" / "optimize.json").read_text())
    k = meta["best"]["params"]["params.K"]
    fragment = yaml.safe_load((tmp_path / "o" / "optimize_best.yaml").read_text())
    assert fragment == {"parameters": {"K": k}}
    single = _rerun_cost(cli, path, tmp_path / "o" / "optimize_best.yaml", tmp_path / "run")
    assert single == pytest.approx(meta["best"]["cost"], rel=1e-12)


def test_same_seed_same_history_and_another_seed_differs(lqr, tmp_path):
    kw = dict(popsize=4, maxiter=3, polish=False, scheduler="none", plot=False)
    optimize(lqr_problem(lqr), tmp_path / "a", seed=7, **kw)
    optimize(lqr_problem(lqr), tmp_path / "b", seed=7, **kw)
    optimize(lqr_problem(lqr), tmp_path / "c", seed=8, **kw)
    assert history(tmp_path / "a") == history(tmp_path / "b")
    assert history(tmp_path / "a") != history(tmp_path / "c")


def test_an_interrupted_run_resumes_with_the_same_history(lqr, tmp_path):
    kw = dict(seed=5, popsize=5, maxiter=6, polish_iter=3, scheduler="none", plot=False)
    whole = optimize(lqr_problem(lqr), tmp_path / "whole", **kw)

    def stop(ev):
        if ev.batches == 3:
            raise KeyboardInterrupt
    out = tmp_path / "cut"
    with pytest.raises(KeyboardInterrupt):
        optimize(lqr_problem(lqr), out, on_batch=stop, **kw)
    assert not (out / "optimize.json").exists()
    prob = lqr_problem(lqr)
    cached = len(Cache(out / "optimize.cache.jsonl", prob.fingerprint(), prob.columns()).values)
    assert 10 < cached <= 15  # three generations of 5 (a repeated candidate runs once)
    # a batch cut short while it was written is dropped whole
    with open(out / "optimize.cache.jsonl", "a") as fh:
        fh.write('[[["0x1.0p+0"], [1.0')
    assert len(Cache(out / "optimize.cache.jsonl", prob.fingerprint(),
                     prob.columns()).values) == cached
    again = optimize(lqr_problem(lqr), out, **kw)
    assert history(out) == history(tmp_path / "whole")
    assert again.cached >= cached and again.computed == whole.computed - cached
    # a budget stops the search; the same command without it finishes the same run
    budget = tmp_path / "budget"
    part = optimize(lqr_problem(lqr), budget, max_evals=12, **kw)
    assert part.status == "stopped" and len(part.history) == 10
    optimize(lqr_problem(lqr), budget, **kw)
    assert history(budget) == history(tmp_path / "whole")


def test_the_cache_belongs_to_one_problem(lqr, tmp_path):
    kw = dict(popsize=2, maxiter=1, polish=False, scheduler="none", plot=False)
    optimize(lqr_problem(lqr), tmp_path / "o", **kw)
    other = problem([load(lqr)], [parse_param("ctrl.k=0:3")], "ISE", track="plant.y:zero.y")
    with pytest.raises(UserError, match="different problem"):
        optimize(other, tmp_path / "o", **kw)
    optimize(other, tmp_path / "o", restart=True, **kw)


# ---------------------------------------------------------------- corners, divergence
def test_worst_and_mean_over_corners_match_single_runs(lqr, tmp_path):
    # the plant's input gain b varies through the feedback gain 'neg' (u = neg.k * K x)
    corners = [parse_corner("neg.k=-0.8,-1.2")]
    X = np.array([[0.4], [1.1]])

    def single(k, g):
        df = load(lqr, [f"ctrl.k={k!r}", f"neg.k={g!r}"])
        one = simulate(df.diagram, df.simulation["t_end"], df.simulation["dt"], "rk4")
        return auv_metrics.ise(one.t, one["plant.y"])

    for over, nominal in (("worst", False), ("mean", False), ("mean", True), ("worst", True)):
        prob = problem([load(lqr)], [parse_param("ctrl.k=0:3")], "ISE", corners, over=over,
                       track="plant.y:zero.y", nominal=nominal)
        ev = Evaluator(prob, Cache(tmp_path / f"{over}{nominal}.jsonl", prob.fingerprint(),
                                   prob.columns()))
        got = ev(X)
        for i, k in enumerate(X[:, 0].tolist()):
            costs = [single(k, g) for g in (-0.8, -1.2)]
            want = max(costs) if over == "worst" else float(np.mean(costs))
            if nominal:                     # plus the diagram's own neg.k = -1
                want += single(k, -1.0)
                row = ev.history[-len(X) + i]["values"]
                assert row[prob.columns().index("lqr:nominal:ISE") + 1] == \
                    pytest.approx(single(k, -1.0), rel=1e-12)
            assert got[i] == pytest.approx(want, rel=1e-12)
    # NOMINAL (1 in the nominal run, 0 at the corners) weighs the runs apart
    prob = problem([load(lqr)], [parse_param("ctrl.k=0:3")], "NOMINAL*ISE + 2*(1 - NOMINAL)",
                   corners, over="mean", track="plant.y:zero.y", nominal=True)
    ev = Evaluator(prob, Cache(tmp_path / "flag.jsonl", prob.fingerprint(), prob.columns()))
    got = ev(X)
    for i, k in enumerate(X[:, 0].tolist()):
        assert got[i] == pytest.approx(single(k, -1.0) + 2.0, rel=1e-12)


def test_scenarios_with_their_own_costs_sum_or_max(lqr, tmp_path):
    """Two scenarios (x0 = 1 and x0 = 2: the ISE scales by 4), one cost each."""
    two = tmp_path / "lqr2.yaml"
    two.write_text(LQR.replace("x0: [1.0]", "x0: [2.0]"))
    X = np.array([[0.7]])
    df = load(lqr, ["ctrl.k=0.7"])
    one = simulate(df.diagram, df.simulation["t_end"], df.simulation["dt"], "rk4")
    ise1 = auv_metrics.ise(one.t, one["plant.y"])
    for aggregate, want in (("sum", ise1 + 3 * 4 * ise1), ("max", 3 * 4 * ise1)):
        prob = problem([load(lqr), load(two)], [parse_param("ctrl.k=0:3")], ["ISE", "W*ISE"],
                       aggregate=aggregate, defines={"W": [2.0, 3.0]}, track="plant.y:zero.y")
        ev = Evaluator(prob, Cache(tmp_path / f"{aggregate}.jsonl", prob.fingerprint(),
                                   prob.columns()))
        assert ev(X)[0] == pytest.approx(want, rel=1e-9)
        assert prob.columns() == ["lqr:cost", "lqr:ISE", "lqr2:cost", "lqr2:ISE"]


def test_chunks_on_dask_give_the_same_history(lqr, tmp_path):
    """Tasks cross to dask workers as pickles; a dask cluster gives the same history."""
    import pickle
    distributed = pytest.importorskip("dask.distributed")
    from blocks.batch.optimize import run_task

    def prob():
        return problem([load(lqr)], [parse_param("ctrl.k=0:3")], COST, track="plant.y:zero.y",
                       chunk=2)
    p = prob()
    ev = Evaluator(p, Cache(tmp_path / "c.jsonl", p.fingerprint(), p.columns()))
    task = ev.tasks(np.array([[0.3], [0.9], [1.5]]))[1]
    here, there = run_task(task), run_task(pickle.loads(pickle.dumps(task)))
    assert here["cost"].tobytes() == there["cost"].tobytes()
    kw = dict(popsize=5, maxiter=2, polish_iter=2, plot=False)
    optimize(prob(), tmp_path / "none", scheduler="none", **kw)
    cluster = distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                       protocol="tcp", dashboard_address=None,
                                       silence_logs=40)
    try:
        res = optimize(prob(), tmp_path / "dask", scheduler=cluster.scheduler_address, **kw)
    finally:
        cluster.close()
    assert res.scheduler.startswith("tcp://")
    assert history(tmp_path / "dask") == history(tmp_path / "none")


def test_a_diverging_candidate_costs_inf(lqr, tmp_path):
    # K < -a/b makes the loop unstable: at K = -25, x grows like exp(49 t) and overflows
    prob = problem([load(lqr)], [parse_param("ctrl.k=-25:3")], COST, track="plant.y:zero.y")
    ev = Evaluator(prob, Cache(tmp_path / "c.jsonl", prob.fingerprint(), prob.columns()))
    c = ev(np.array([[-25.0], [0.5]]))
    assert c[0] == math.inf and np.isfinite(c[1])


def test_auv_scenarios_with_corners_and_per_scenario_constants(repo, tmp_path, cli):
    """The documented multi-scenario AUV command, shortened: it runs and writes its files."""
    d = repo / "diagrams"
    code, out, err = cli(
        "optimize", d / "anfsmc_dive_2m.yaml", d / "anfsmc_dive_5m.yaml",
        "--set", "simulation.t_end=3", "--set", "simulation.dt=0.01",
        "--param", "ctrl.Kp=0.5:2", "--param", "ctrl.k1=0.05:2:log",
        "--corners", "plant.k_Mq=0.8,1.2", "--corners", "plant.k_Mds=0.8,1.2",
        "--define", "ISE0=1.78,27.8",
        "--cost", "ISE/ISE0 + 0.1*max(0, overshoot - 2) + 0.01*TV",
        "--popsize", "2", "--maxiter", "1", "--no-polish", "--scheduler", "none",
        "--out", tmp_path / "auv", "--no-progress")
    assert code == 0, err
    meta = json.loads((tmp_path / "auv" / "optimize.json").read_text())
    assert meta["n_corners"] == 4 and len(meta["scenarios"]) == 2
    assert meta["scenarios"][0]["signals"] == {"Y": "plant.z", "R": "ref.y", "U": "stern.y"}
    assert [s["constants"]["ISE0"] for s in meta["scenarios"]] == [1.78, 27.8]
    rows = history(tmp_path / "auv").splitlines()
    assert rows[0].split(",")[:6] == ["eval", "batch", "phase", "ctrl.Kp", "ctrl.k1", "cost"]
    assert "anfsmc_dive_5m:TV" in rows[0]
    # scipy's population is at least 5: 5 initial candidates and one generation of 5
    assert len(rows) - 1 == meta["evaluations"] == 10
    assert "--set ctrl.Kp=" in out



def test_the_documented_auv_example_runs_on_the_shipped_diagrams(repo, tmp_path, cli):
    """docs/optimize.md's AUV command as written, cut to its first population: it runs on
    the shipped diagrams (its box holds the tuned preset), and its evaluation 0 is the
    preset with the cost the guide quotes (7.898)."""
    text = (repo / "docs" / "optimize.md").read_text()
    block = next(b for b in re.findall(r"^```sh\n(.*?)^```", text, re.S | re.M)
                 if "anfsmc_sine_slow.yaml" in b)
    argv = shlex.split(block.replace("\\\n", " "))
    assert argv[:2] == ["divesim", "optimize"]
    argv = [str(repo / a) if a.endswith(".yaml") else a for a in argv[1:]]
    argv[argv.index("--out") + 1] = str(tmp_path / "auv")
    code, out, err = cli(*argv, "--popsize", "1", "--maxiter", "1", "--no-polish",
                         "--max-evals", "5", "--scheduler", "none", "--no-progress",
                         "--no-plot")
    assert code == 0, err
    rows = history(tmp_path / "auv").splitlines()
    head, first = rows[0].split(","), rows[1].split(",")
    assert len(rows) - 1 == 5
    assert float(first[head.index("ctrl.Kp")]) == pytest.approx(74.574)
    assert float(first[head.index("cost")]) == pytest.approx(7.898, abs=6e-4)


# ---------------------------------------------------------------- errors (exit 2)
@pytest.mark.parametrize("args, expect", [
    (["--param", "ctl.k=0:3"], ["no block named 'ctl'", "did you mean 'ctrl'"]),
    (["--param", "ctrl.kk=0:3"], ["has no parameter 'kk'", "did you mean 'k'"]),
    (["--param", "mix.signs=0:1"], ["is a str parameter", "float"]),
    (["--param", "ctrl.k=3:3"], ["range 3:3 is empty"]),
    (["--param", "ctrl.k=3:1"], ["range 3:1 is inverted"]),
    (["--param", "ctrl.k=0:3:log"], ["needs LOW > 0"]),
    (["--param", "ctrl.k=0"], ["not a range LOW:HIGH"]),
    (["--param", "ctrl.k=0:3", "--cost", "ISEE"], ["unknown metric or name 'ISEE'",
                                                   "did you mean 'ISE'"]),
    (["--param", "ctrl.k=0:3", "--cost", "ise(plant.yy)"], ["no signal 'plant.yy'",
                                                            "did you mean 'plant.y'"]),
    (["--param", "ctrl.k=0:3", "--cost", "foo(plant.y)"], ["unknown function 'foo'"]),
    (["--param", "ctrl.k=0:3", "--cost", "plant.y"], ["is a signal over time"]),
    (["--param", "ctrl.k=0:3", "--cost", "rms(plant.y, 20, 30)"], ["window holds no sample"]),
    (["--param", "ctrl.k=0:3", "--cost", "TV"], ["--actuator"]),
    (["--param", "ctrl.k=0:3", "--cost", "overshoot(zero.y, zero.y)"],
     ["NaN for every candidate"]),
    (["--param", "ctrl.k=0:3", "--corners", "ctrl.k=1,2"], ["either tuned or a corner"]),
    (["--param", "ctrl.k=0:3", "--nominal"], ["--nominal", "give --corners"]),
    (["--param", "ctrl.k=0:3", "--define", "N=1,2"], ["one value or one per diagram"]),
    (["--param", "ctrl.k=0:3", "--cost", "ISE", "--cost", "IAE"], ["one cost for every"]),
    (["--param", "ctrl.k=0:3", "--track", "plant.y"], ["OUTPUT:REFERENCE"]),
    (["--param", "ctrl.k=0:3", "--track", "plant.y:zro.y"], ["no signal 'zro.y'"]),
    (["--param", "ctrl.k=0:3", "--set-file", "lqr.yaml"], ["a parameter file is a mapping"]),
])
def test_user_errors_exit_2(lqr, tmp_path, cli, args, expect):
    args = [str(lqr) if a == "lqr.yaml" else a for a in args]
    if "--cost" not in args:
        args = args + ["--cost", "ISE"]
    code, out, err = cli("optimize", lqr, "--track", "plant.y:zero.y", *args, "--popsize", "2",
                         "--maxiter", "1", "--no-polish", "--scheduler", "none",
                         "--out", tmp_path / "o", "--no-progress")
    assert code == 2, (out, err)
    assert "Traceback" not in err
    for text in expect:
        assert text in err, err


# ---------------------------------------------------------------- at a bound
MOTOR = motor_yaml("motor", "{t_end: 3, dt: 0.001, solver: rk4}")


def test_a_best_value_at_a_bound_warns_and_prints_the_bound(tmp_path, cli):
    """The ISE falls with kp up to 300: the search ends at the bound of 5:300:log, where
    exp(log 5 + (log 300 - log 5)) is 299.99999999999994; 300.0 is printed."""
    path = tmp_path / "motor.yaml"
    path.write_text(MOTOR)
    code, out, err = cli("optimize", path, "--param", "pid.kp=5:300:log", "--track",
                         "motor.y:ref.y", "--cost", "ISE", "--popsize", "5", "--maxiter", "5",
                         "--scheduler", "none", "--out", tmp_path / "o", "--no-progress")
    assert code == 0, err
    assert "apply with: --set pid.kp=300.0\n" in out and "299.99" not in out
    assert "warning: pid.kp = 300.0 is at the upper bound of its range 5:300" in out
    meta = json.loads((tmp_path / "o" / "optimize.json").read_text())
    assert meta["best"]["set"] == "--set pid.kp=300.0" and len(meta["warnings"]) == 1
    assert "kp: 300.0" in (tmp_path / "o" / "optimize_best.yaml").read_text()


def test_printed_values_are_short_and_within_1e_9():
    from blocks.batch.optimize import Tuned
    from blocks.batch.optimize_report import at_bound, shortest, shown
    assert shortest(299.99999999999994) == 300.0
    assert shortest(1.23456789012) == 1.23456789      # 1.2345679 is 8e-9 away: too far
    assert shortest(math.pi) == 3.141592654 and shortest(1e-300) == 1e-300
    assert shortest(0.1 + 0.2) == 0.3 and shortest(-2.5000000000001) == -2.5
    p = Tuned("pid", "kp", 5.0, 300.0)
    assert at_bound(p, 300.0) == "upper" and at_bound(p, 5.0 + 1e-4) == "lower"
    assert at_bound(p, 299.99) is None and at_bound(p, 150.0) is None
    assert shown(p, 299.99999999999994) == 300.0 and shown(p, 123.456789012345) == 123.456789
    assert shown(p, 5.0 - 1e-14) == 5.0

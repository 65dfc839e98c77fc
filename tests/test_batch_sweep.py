"""divesim sweep: plans, seeds, divergence masking, resume, atomic writes, CLI errors."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

import blocks.batch.batch as bb
import blocks.batch.outputs as outputs
from blocks.auv import metrics as auv_metrics
from blocks.batch import sweep_metrics as metrics
from blocks.batch.variants import SweepSpec, make_plan, parse_arg, spec_from_file, variant_seed
from blocks.core.errors import UserError
from blocks.core.load.loader import load

REPO = Path(__file__).resolve().parents[1]
ANFSMC = REPO / "diagrams" / "anfsmc_dive_5m.yaml"

NOISY = (Path(__file__).parent / "data" / "noisy_dive.yaml").read_text().replace(
    "t_end: 6", "t_end: 8")

# y' = k y: variants with a large k overflow to inf, then NaN
BLOWUP = """\
name: blowup
blocks:
  ref: {type: constant, value: 0.0}
  g:   {type: gain, k: -1.0}
  x:   {type: integrator, initial: 1.0}
wires:
  - x.y -> g.u
  - g.y -> x.u
simulation: {t_end: 5, dt: 0.01, solver: rk4}
sweep:
  params:
    g.k: [-1.0, 800.0, -2.0, 900.0]
  metrics: {output: x.y, reference: ref.y, control: g.y}
"""


@pytest.fixture
def noisy(tmp_path):
    path = tmp_path / "noisy_dive.yaml"
    path.write_text(NOISY)
    return path


def read_table(path: Path) -> tuple[list[str], np.ndarray]:
    with open(path) as fh:
        names = fh.readline().strip().split(",")
    return names, np.atleast_2d(np.genfromtxt(path, delimiter=",", skip_header=1))


def col(table, name):
    names, data = table
    return data[:, names.index(name)]


# ---------------------------------------------------------------- plans
def test_grid_list_and_random_axes_make_the_documented_variants(noisy):
    df = load(noisy)
    spec = SweepSpec(axes=[parse_arg("k.k=0.2:0.6:3"), parse_arg("plant.k_Mq=uniform(0.8,1.2)"),
                           parse_arg("plant.k_Mds=[0.9, 1.1]")], samples=4)
    plan = make_plan(df, spec)
    assert plan.n == 3 * 4 * 2
    k, q, m = (plan.values[t] for t in ("k.k", "plant.k_Mq", "plant.k_Mds"))
    assert np.allclose(k[::8], [0.2, 0.4, 0.6]) and np.all(k[:8] == 0.2)   # first axis slowest
    assert np.all((q >= 0.8) & (q < 1.2)) and len(set(q)) == 4
    assert list(m[:4]) == [0.9, 1.1, 0.9, 1.1]
    again = make_plan(df, spec)
    assert all(np.array_equal(plan.values[t], again.values[t]) for t in plan.values)
    zipped = make_plan(df, SweepSpec(axes=[parse_arg("k.k=[1,2,3]"),
                                           parse_arg("plant.k_B=normal(1,0.1)")], combine="zip"))
    assert zipped.n == 3 and list(zipped.values["k.k"]) == [1, 2, 3]
    with pytest.raises(UserError, match="one length"):
        make_plan(df, SweepSpec(axes=[parse_arg("k.k=[1,2,3]"), parse_arg("plant.k_B=[1,2]")],
                                combine="zip"))
    replicas = make_plan(df, SweepSpec(samples=5))
    assert replicas.n == 5 and not replicas.values


def test_variant_seeds_are_distinct_reproducible_and_independent_of_the_count():
    seeds = [variant_seed(0, i) for i in range(200)]
    assert len(set(seeds)) == 200 and all(0 <= s < 2 ** 63 for s in seeds)
    assert seeds[:5] == [variant_seed(0, i) for i in range(5)]
    assert variant_seed(1, 0) != variant_seed(0, 0)
    spawned = np.random.SeedSequence(0).spawn(3)[2].generate_state(1, np.uint64)[0] >> 1
    assert seeds[2] == int(spawned)  # the i-th child of a SeedSequence spawn


def test_yaml_sweep_section(tmp_path, noisy):
    text = NOISY + """\
sweep:
  combine: grid
  samples: 3
  seed: 11
  params:
    k.k: "0.2:0.4:2"
    plant.k_Mds: {values: [0.9, 1.1]}
    plant.k_Mq: {uniform: [0.8, 1.2]}
    plant.k_B: normal(1, 0.05)
"""
    path = tmp_path / "swept.yaml"
    path.write_text(text)
    df = load(path)
    plan = make_plan(df, spec_from_file(df))
    assert plan.n == 2 * 2 * 3 and plan.draw_seed == 11 and plan.base_seed == 3
    bad = tmp_path / "bad.yaml"
    bad.write_text(NOISY + "sweep:\n  params:\n    k.k: 1:10:5\n")
    with pytest.raises(UserError) as exc:
        spec_from_file(load(bad))
    assert f"{bad}:19:" in str(exc.value) and "quoted" in str(exc.value)
    bad.write_text(NOISY + "sweep:\n  sample: 3\n")
    with pytest.raises(UserError, match="did you mean 'samples'"):
        spec_from_file(load(bad))


# ---------------------------------------------------------------- running
def test_sweep_table_reproduced_by_a_single_run_from_its_seed(noisy, tmp_path, cli):
    out = tmp_path / "sw"
    code, stdout, err = cli("sweep", noisy, "--sweep", "k.k=[0.3,0.5]", "--samples", "2",
                            "--sweep", "plant.k_Mq=uniform(0.8,1.2)", "--scheduler", "none",
                            "--out", out, "--no-progress")
    assert code == 0, err
    table = read_table(out / "noisy_dive_sweep.csv")
    names = table[0]
    assert names[:4] == ["variant", "seed", "k.k", "plant.k_Mq"]
    cols = metrics.columns(("plant.z", "ref.y", "sat.y"))
    assert names[6:] == [cols[k] for k in metrics.NAMES]
    assert names[6:] == ["ise(plant.z)", "iae(plant.z)", "overshoot(plant.z)",
                         "settling_time(plant.z)", "max_abs(sat.y)", "total_variation(sat.y)"]
    assert len(set(col(table, "seed"))) == 4
    with open(out / "noisy_dive_sweep.csv") as fh:  # seeds are exact in the CSV text
        row = fh.read().splitlines()[3].split(",")
    seed, k, kq = int(row[1]), row[2], row[3]
    run_out = tmp_path / "one"
    code, _, err = cli("run", noisy, "--set", f"simulation.seed={seed}", "--set", f"k.k={k}",
                       "--set", f"plant.k_Mq={kq}", "--out", run_out, "--no-progress")
    assert code == 0, err
    one = read_table(run_out / "noisy_dive.csv")
    m = metrics.one(col(one, "t"), col(one, "plant.z"), col(one, "ref.y"), col(one, "sat.y"))
    for name in metrics.NAMES:
        want, got = m[name], float(row[names.index(cols[name])])
        assert got == pytest.approx(want, rel=1e-12, abs=1e-12, nan_ok=True), name
    meta = json.loads((out / "noisy_dive_sweep.json").read_text())
    assert meta["variants"] == 4 and meta["diverged"] == []
    for f in meta["files"].values():
        assert (out / f).stat().st_size > 0
    summary = read_table(out / "noisy_dive_sweep_summary.csv")
    assert summary[1].shape == (len(metrics.NAMES), 7)


def test_diverging_variants_are_masked_and_the_others_run(tmp_path, cli):
    path = tmp_path / "blowup.yaml"
    path.write_text(BLOWUP)
    out = tmp_path / "sw"
    code, stdout, err = cli("sweep", path, "--scheduler", "none", "--out", out, "--no-progress",
                            "--no-plot")
    assert code == 0, err
    assert "2 variant(s) diverged" in stdout and "variant 1" in stdout and "g.k=800" in stdout
    table = read_table(out / "blowup_sweep.csv")
    assert list(col(table, "diverged")) == [0, 1, 0, 1]
    t_bad = col(table, "t_diverged")
    assert np.isnan(t_bad[[0, 2]]).all() and np.all((t_bad[[1, 3]] > 0.5) & (t_bad[[1, 3]] < 2))
    cols = metrics.columns(("x.y", "ref.y", "g.y"))
    for name in metrics.NAMES:
        v = col(table, cols[name])
        assert np.isnan(v[[1, 3]]).all() and np.isfinite(v[2]), name
    # the healthy variants have their own numbers: x = exp(k t)
    t = np.linspace(0, 5, 501)
    for i, k in ((0, -1.0), (2, -2.0)):
        x = np.exp(k * t)
        assert col(table, "iae(x.y)")[i] == pytest.approx(auv_metrics.iae(t, -x), rel=1e-8)
    assert col(table, "settling_time(x.y)")[0] == pytest.approx(np.log(50), abs=1e-3)
    assert col(table, "settling_time(x.y)")[2] == pytest.approx(np.log(50) / 2, abs=1e-3)
    band = np.load(out / "blowup_sweep_band.npz")
    assert int(band["count"]) == 2 and np.isfinite(band["mean"]).all()


def test_interrupted_sweep_keeps_finished_chunks_and_resumes(noisy, tmp_path, monkeypatch, cli):
    args = ["sweep", noisy, "--sweep", "k.k=0.2:0.6:5", "--chunk", "2", "--scheduler", "none",
            "--no-progress", "--no-plot"]
    code, _, err = cli(*args, "--out", tmp_path / "full")
    assert code == 0, err
    calls = []
    armed = [True]
    real = bb.run_chunk

    def failing(task, progress=None):
        calls.append(task.index)
        if armed[0] and len(calls) == 2:  # the first sweep is interrupted in its second chunk
            armed[0] = False
            raise KeyboardInterrupt
        return real(task, progress)

    monkeypatch.setattr(bb, "run_chunk", failing)
    out = tmp_path / "part"
    code, _, err = cli(*args, "--out", out)
    assert code == 130 and "resume" in err
    parts = out / "noisy_dive_sweep.parts"
    assert sorted(p.name for p in parts.glob("chunk_*")) == ["chunk_000000.npz"]
    assert not list(out.glob("*.csv")) and not list(out.glob("*.json"))
    assert not list(parts.glob(".*part"))
    calls.clear()
    code, stdout, err = cli(*args, "--out", out)
    assert code == 0, err
    assert calls == [1, 2] and "1 resumed" in stdout
    a = (tmp_path / "full" / "noisy_dive_sweep.csv").read_text()
    assert (out / "noisy_dive_sweep.csv").read_text() == a
    calls.clear()
    code, _, _ = cli(*args, "--out", out)   # all done: nothing runs again
    assert code == 0 and calls == []
    # another plan in the same folder is refused, unless --restart
    code, _, err = cli(*args[:3], "k.k=0.2:0.6:4", *args[4:], "--out", out)
    assert code == 2 and "different sweep" in err
    code, _, err = cli(*args[:3], "k.k=0.2:0.6:4", *args[4:], "--out", out, "--restart")
    assert code == 0, err


def test_outputs_are_atomic(noisy, tmp_path, monkeypatch):
    df = load(noisy)
    spec = SweepSpec(axes=[parse_arg("k.k=[0.3,0.5,0.7]")])
    out = tmp_path / "sw"
    bb.run_sweep(df, spec, out, scheduler="none", chunk=2, plot=False)
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}

    def broken(*a, **k):
        raise RuntimeError("disk full")

    # a failure while writing the plots: the previous complete set (JSON too) intact,
    # no temp files (deliberately changed: the old JSON used to be removed)
    monkeypatch.setattr(outputs, "plots", broken)  # write_outputs lives there
    with pytest.raises(RuntimeError):
        bb.run_sweep(df, spec, out, scheduler="none", chunk=2, plot=True)
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before
    assert "noisy_dive_sweep.json" in before
    assert not [p for p in out.rglob("*") if p.name.endswith(".part")]
    # a failure while writing a chunk leaves no chunk file
    monkeypatch.setattr(bb.np, "savez", broken)
    with pytest.raises(RuntimeError):
        bb.run_sweep(df, SweepSpec(axes=[parse_arg("k.k=[0.1,0.2]")]), tmp_path / "other",
                     scheduler="none")
    parts = tmp_path / "other" / "noisy_dive_sweep.parts"
    assert not list(parts.glob("chunk_*")) and not list(parts.glob(".*"))
    for p in out.iterdir():
        if p.is_file():
            assert oct(p.stat().st_mode & 0o777) == oct(0o666 & ~_umask())


def _umask():
    m = os.umask(0o022)
    os.umask(m)
    return m


def test_metric_signals_are_inferred(tmp_path):
    df = load(ANFSMC)
    assert bb.metric_signals(df) == ("plant.z", "ref.y", "stern.y")
    pid = load(REPO / "diagrams" / "pid_dive_5m.yaml")
    assert bb.metric_signals(pid) == ("plant.z", "ref.y", "stern.y")
    with pytest.raises(UserError, match="did you mean 'plant.z'"):
        bb.metric_signals(df, {"output": "plant.zz"})


# ---------------------------------------------------------------- CLI errors
@pytest.mark.parametrize("args,words", [
    (["--sweep", "plant.u0=1.2:1.8"], ["START:STOP:COUNT"]),
    (["--sweep", "plant.u0"], ["BLOCK.PARAM=START:STOP:COUNT"]),
    (["--sweep", "u0=1:2:3"], ["'u0' is not BLOCK.PARAM"]),
    (["--sweep", "plant.u0=1:2:2.5"], ["whole number"]),
    (["--sweep", "plant.u0=uniform(1)"], ["uniform(LOW,HIGH)"]),
    (["--sweep", "plant.u0=normal(1,-1)"], ["STD > 0"]),
    (["--sweep", "plant.u0=[1,,2]"], ["not a list"]),
    (["--sweep", "plant.u0=1.5"], ["--set"]),
    (["--sweep", "plant.u0=[1, pi/]"], ["pi/"]),
    (["--sweep", "plant.u00=[1,2]"], ["no parameter 'u00'", "did you mean 'u0'"]),
    (["--sweep", "plnt.u0=[1,2]"], ["no block named 'plnt'", "did you mean 'plant'"]),
    (["--sweep", "plant.coefficients=[1,2]"], ["str parameter", "only float"]),
    (["--sweep", "ctrl.seed=[1,2]"], ["int parameter", "only float"]),
    (["--sweep", "ctrl.period=[0.01,0.02]"], ["cannot vary between variants"]),
    (["--sweep", "plant.u0=[-1,1]"], ["u0 must be > 0"]),
    (["--sweep", "ctrl.d=[0.5,2]"], ["d"]),
    (["--sweep", "plant.k_Mq=uniform(0.8,1.2)"], ["--samples"]),
    (["--sweep", "plant.u0=[1,2]", "--sweep", "plant.u0=[3]"], ["swept twice"]),
    (["--sweep", "plant.u0=[1,2]", "--scheduler", "tpc://x:1"], ["tcp://HOST:PORT"]),
    (["--sweep", "plant.u0=[1,2]", "--chunk", "0"], ["--chunk must be >= 1"]),
    (["--sweep", "plant.u0=[1,2]", "--output", "plant.zz"], ["did you mean 'plant.z'"]),
    ([], ["nothing to sweep"]),
])
def test_cli_errors_exit_2(tmp_path, cli, args, words):
    code, out, err = cli("sweep", ANFSMC, "--scheduler", "none", *args, "--out", tmp_path / "o",
                         "--no-progress")
    assert code == 2, (out, err)
    assert "Traceback" not in err
    for w in words:
        assert w in err, err
    assert not (tmp_path / "o").exists()


def test_auto_scheduler_uses_a_cluster_only_when_it_pays(monkeypatch):
    monkeypatch.setattr(bb, "usable_cores", lambda: 2)
    assert bb.resolve_scheduler("auto", 4, 1e9) == "local"
    assert bb.resolve_scheduler("auto", 4, 1e6) == "none"     # less work than starting workers
    assert bb.resolve_scheduler("auto", 1, 1e9) == "none"     # one chunk: nothing to share
    monkeypatch.setattr(bb, "usable_cores", lambda: 1)
    assert bb.resolve_scheduler("auto", 4, 1e9) == "none"
    assert bb.resolve_scheduler("tcp://10.0.0.1:8786", 4) == "tcp://10.0.0.1:8786"
    with pytest.raises(UserError, match="tcp://HOST:PORT"):
        bb.resolve_scheduler("remote", 4)


def test_check_validates_the_sweep_section(tmp_path, cli):
    bad = tmp_path / "sw.yaml"
    bad.write_text(NOISY + "sweep:\n  params:\n    k.kk: '0.2:0.6:3'\n")
    code, out, err = cli("check", bad)
    assert code == 2
    assert f"{bad}:" in err and "did you mean 'k'" in err and "Traceback" not in err
    good = tmp_path / "ok.yaml"
    good.write_text(NOISY + "sweep:\n  params:\n    k.k: '0.2:0.6:3'\n")
    code, out, err = cli("check", good)
    assert code == 0 and "sweep: k.k (grid)" in out

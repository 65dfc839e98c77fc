"""The divesim command line: exit codes 0 / 1 / 2, messages without tracebacks, outputs."""
from __future__ import annotations

import contextlib
import hashlib
import io
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from blocks.cli import main

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "pid_dive_5m.yaml"
U0 = 1.5

SMALL = (Path(__file__).parent / "data" / "small.yaml").read_text()


def edit(old, new):
    assert SMALL.count(old) == 1
    return SMALL.replace(old, new)


BAD = {  # id: (text, line, words)
    "syntax": (edit("k: {type: gain, k: 2.0}", "k: {type: gain, k: 2.0"), (5, 6), ["syntax"]),
    "unknown-type": (edit("type: gain", "type: gian"), 5, ["did you mean 'gain'"]),
    "unknown-param": (edit("k: 2.0}", "kk: 2.0}"), 5, ["'kk'", "did you mean 'k'"]),
    "unknown-port": (edit("k.y -> sat.u", "k.y -> sat.uu"), 14, ["did you mean 'u'"]),
    "string-for-float": (edit("k: 2.0}", "k: fast}"), 5, ["fast"]),
    "bad-expression": (edit("k: 2.0}", 'k: "pi/"}'), 5, ["pi/"]),
    "saturation-order": (edit("lower: -1, upper: 1", "lower: 1, upper: -1"), 6, ["lower"]),
    "noise-std": (edit("std: 0.1", "std: -1"), 8, ["std"]),
    "unknown-top-key": (SMALL + "outputz: {}\n", 19, ["'outputz'", "did you mean 'outputs'"]),
    "duplicated-key": (edit('signs: "++"}', 'signs: "++", signs: "+-"}'), 9, ["twice"]),
    "algebraic-loop": (edit("type: transfer_fcn, num: [1.0], den: [1.0, 1.0]", "type: gain"),
                       range(11, 18), ["algebraic loop"]),
    "period-not-multiple": (edit("period: 0.1", "period: 0.015"), (8, 18), ["'n'", "multiple"]),
    "plot-unknown-signal": (SMALL + "outputs:\n  plot:\n    - {signals: [k.yy]}\n", (19, 20, 21),
                            ["k.yy", "did you mean 'k.y'"]),
}


def no_traceback(err: str) -> None:
    assert "Traceback" not in err and 'File "' not in err, err


@pytest.mark.parametrize("command", ["run", "check"])
@pytest.mark.parametrize("case", BAD)
def test_bad_diagram_exit_2_with_file_line(tmp_path, cli, case, command):
    text, lines, words = BAD[case]
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    args = [command, path] + (["--out", tmp_path / "out"] if command == "run" else [])
    code, out, err = cli(*args)
    no_traceback(err)
    assert code == 2, err
    m = re.search(rf"{re.escape(str(path))}:(\d+)", err)
    assert m, err
    assert int(m.group(1)) in ((lines,) if isinstance(lines, int) else tuple(lines)), err
    for w in words:
        assert w in err
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("args,words", [
    (["run", "no/such/file.yaml"], ["no/such/file.yaml"]),
    (["run", "{small}", "--set", "k"], ["--set 'k'", "BLOCK.PARAM=VALUE"]),
    (["run", "{small}", "--set", "kay.k=1"], ["did you mean 'k'"]),
    (["run", "{small}", "--set", "k.k=pi/"], ["error: --set 'k.k=pi/': ", "pi/"]),
    (["run", "{small}", "--set", "k.k.x=1"], ["k.k.x"]),
    (["run", "{small}", "--set", "simulation.dt=0.3"], ["whole number of steps"]),
    (["run", "{small}", "--bogus"], ["--bogus"]),
    (["run"], ["diagram"]),
    (["rnu", "{small}"], ["did you mean 'run'"]),
    (["blocks", "gian"], ["did you mean 'gain'"]),
    ([], ["usage"]),
])
def test_user_errors_exit_2(tmp_path, cli, args, words):
    small = tmp_path / "small.yaml"
    small.write_text(SMALL)
    argv = [a.replace("{small}", str(small)) for a in args]
    if argv[:1] == ["run"] and len(argv) > 1:
        argv += ["--out", str(tmp_path / "out")]
    code, out, err = cli(*argv)
    no_traceback(err)
    assert code == 2
    for w in words:
        assert w.replace("{small}", str(small)) in out + err
    assert not (tmp_path / "out").exists()


def test_subprocess_bad_yaml_has_no_traceback(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD["unknown-param"][0])
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.run([sys.executable, "-m", "blocks", "run", str(path), "--out",
                           str(tmp_path / "out")], capture_output=True, text=True,
                          cwd=REPO, env=env, timeout=120)
    assert proc.returncode == 2
    no_traceback(proc.stderr)
    assert f"{path}:5:" in proc.stderr and "did you mean 'k'" in proc.stderr


# ---------------------------------------------------------------- the 5 m dive
def run_main(*argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:
            code = exc.code
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def dive(tmp_path_factory):
    out = tmp_path_factory.mktemp("dive")
    code, stdout, stderr = run_main("run", DIVE, "--plot", "--out", out, "--no-progress")
    assert code == 0, stderr
    return out, stdout


def load_csv(path: Path) -> dict[str, np.ndarray]:
    with open(path) as fh:
        names = fh.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {n: data[:, i] for i, n in enumerate(names)}


def test_dive_writes_csv_npz_json_png(dive):
    out, stdout = dive
    assert sorted(p.name for p in out.iterdir()) == [
        "pid_dive_5m.csv", "pid_dive_5m.json", "pid_dive_5m.npz", "pid_dive_5m.png"]
    assert (out / "pid_dive_5m.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    meta = json.loads((out / "pid_dive_5m.json").read_text())
    assert re.fullmatch(r"[0-9a-f]{64}", meta["diagram_sha256"])
    assert (meta["solver"], meta["dt"], meta["seed"]) == ("rk4", 0.001, 0)
    for pkg in ("python", "divesim", "numpy", "scipy"):
        assert meta["versions"][pkg]
    csv = load_csv(out / "pid_dive_5m.csv")
    with np.load(out / "pid_dive_5m.npz") as npz:
        np.testing.assert_array_equal(npz["t"], csv["t"])
        np.testing.assert_array_equal(npz["plant.z"], csv["plant.z"])
    assert meta["samples"] == csv["t"].size == 4001  # 40 s, dt 1 ms, every 10th step
    assert "wrote" in stdout


def test_dive_settles_within_physical_limits(dive):
    csv = load_csv(dive[0] / "pid_dive_5m.csv")
    t, z, zdot, theta = csv["t"], csv["plant.z"], csv["plant.zdot"], csv["plant.theta"]
    assert abs(z[-1] - 5.0) <= 0.02 * 5.0
    assert np.all(np.abs(z[t >= 35.0] - 5.0) <= 0.02 * 5.0)
    assert np.all(np.abs(zdot) <= U0 + 1e-12)
    np.testing.assert_allclose(zdot, -U0 * np.sin(theta), atol=1e-12)
    # the depth itself moves no faster than u0 between samples
    assert np.all(np.abs(np.diff(z) / np.diff(t)) <= U0 + 1e-9)
    stern = csv["stern.y"]
    assert np.all(np.abs(stern) <= np.radians(25.0) + 1e-12)


def test_check_exits_0(cli):
    code, out, err = cli("check", DIVE)
    assert code == 0, err
    assert "ok" in out and "11 blocks" in out


def test_blocks_lists_the_plant_with_its_ports(cli):
    code, out, err = cli("blocks")
    assert code == 0
    text = out[out.index("auv_plant:"):]
    ports = re.search(r"inputs: (.*?)\s+outputs: (.*)", text)
    assert [p.strip() for p in ports.group(1).split(",")] == ["delta", "d_q"]
    assert [p.strip() for p in ports.group(2).split(",")] == ["z", "theta", "q", "zdot"]
    for name in ("gain", "sum", "integrator", "unit_delay", "noise", "transfer_fcn"):
        assert f"\n{name}:" in "\n" + out
    code, one, _ = cli("blocks", "auv_plant")
    assert code == 0 and one.startswith("auv_plant:") and "u0" in one


def test_set_changes_the_result_and_is_recorded(dive, tmp_path, cli):
    code, out, err = cli("run", DIVE, "--set", "plant.u0=1.8", "--out", tmp_path, "--no-progress")
    assert code == 0, err
    base = load_csv(dive[0] / "pid_dive_5m.csv")
    fast = load_csv(tmp_path / "pid_dive_5m.csv")
    assert np.max(np.abs(fast["plant.z"] - base["plant.z"])) > 1e-3
    # the pitch command saturates at 30 deg, so the fastest descent is ~u0 sin(30 deg)
    for csv, u0 in ((base, U0), (fast, 1.8)):
        assert np.all(np.abs(csv["plant.zdot"]) <= u0 + 1e-12)
        assert np.max(np.abs(csv["plant.zdot"])) == pytest.approx(u0 * 0.5, rel=0.01)
    meta = json.loads((tmp_path / "pid_dive_5m.json").read_text())
    base_meta = json.loads((dive[0] / "pid_dive_5m.json").read_text())
    assert meta["overrides"] == ["plant.u0=1.8"]
    assert base_meta["overrides"] == []


def test_run_is_reproducible_and_hash_is_stable(dive, tmp_path):
    code, _, err = run_main("run", DIVE, "--out", tmp_path, "--no-progress")
    assert code == 0, err
    a = (dive[0] / "pid_dive_5m.csv").read_bytes()
    b = (tmp_path / "pid_dive_5m.csv").read_bytes()
    assert hashlib.sha256(a).digest() == hashlib.sha256(b).digest()
    m1 = json.loads((dive[0] / "pid_dive_5m.json").read_text())
    m2 = json.loads((tmp_path / "pid_dive_5m.json").read_text())
    assert m1["diagram_sha256"] == m2["diagram_sha256"]


def test_seed_from_the_command_line(tmp_path, cli):
    small = tmp_path / "small.yaml"
    small.write_text(SMALL)
    csv = {}
    for tag, seed in (("a", 0), ("b", 0), ("c", 1)):
        code, _, err = cli("run", small, "--set", f"simulation.seed={seed}", "--out", tmp_path / tag)
        assert code == 0, err
        csv[tag] = load_csv(tmp_path / tag / "small.csv")["n.y"]
        assert json.loads((tmp_path / tag / "small.json").read_text())["seed"] == seed
    np.testing.assert_array_equal(csv["a"], csv["b"])
    assert not np.array_equal(csv["a"], csv["c"])


def test_out_that_is_a_file_is_a_user_error(tmp_path, cli):
    small = tmp_path / "small.yaml"
    small.write_text(SMALL)
    blocker = tmp_path / "results"
    blocker.write_text("not a folder")
    code, out, err = cli("run", small, "--out", blocker)
    no_traceback(err)
    assert code == 2
    assert str(blocker) in err
    assert blocker.read_text() == "not a folder"


def test_parameter_that_overflows_in_setup_is_a_user_error(cli):
    code, out, err = cli("run", DIVE, "--set", "plant.u0=1e300", "--out", "/nonexistent/x")
    assert code == 2
    assert "pid_dive_5m.yaml:" in err and "block 'plant'" in err and "Traceback" not in err

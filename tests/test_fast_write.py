"""Result writing: the CSV text reads back as the same doubles; up to FAST_VALUES values
it is numpy.savetxt's %.17g, above it pyarrow's shortest text; --no-csv."""
from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import example, given, settings, strategies as st

from blocks.cli import main as cli
from blocks.core.io import results

REPO = Path(__file__).resolve().parents[1]

doubles = st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True, width=64)


def savetxt(t, signals) -> str:
    buf = io.StringIO()
    np.savetxt(buf, np.column_stack([t, *signals.values()]) if signals else t[:, None],
               delimiter=",", header=",".join(["t", *signals]), comments="", fmt="%.17g")
    return buf.getvalue()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(doubles, doubles, doubles), max_size=30), st.integers(1, 7))
def test_csv_text_is_savetxts_for_any_doubles(rows, block):
    arr = np.array(rows, dtype=float).reshape(-1, 3)
    t, signals = arr[:, 0], {"a.y": arr[:, 1], "b.q": arr[:, 2]}
    want = savetxt(t, signals)
    text = io.StringIO()
    results.write_csv(text, t, signals, rows=block, fast=False)
    raw = io.BytesIO()
    results.write_csv(raw, t, signals, rows=block, fast=False)
    assert text.getvalue() == want
    assert raw.getvalue() == want.encode()
    if rows:
        back = np.loadtxt(io.StringIO(want), delimiter=",", skiprows=1, ndmin=2)
        assert np.array_equal(back, arr, equal_nan=True)  # 17 digits read back as the same doubles


def test_csv_of_time_only_and_of_no_rows():
    t = np.array([0.0, 0.1, 1e-300])
    assert results.csv_text(t, {}) == savetxt(t, {})
    assert results.csv_text(np.zeros(0), {"a.y": np.zeros(0)}) == "t,a.y\n"
    for fast in (False, True):
        buf = io.StringIO()
        results.write_csv(buf, np.zeros(0), {"a.y": np.zeros(0)}, fast=fast)
        assert buf.getvalue() == "t,a.y\n"
        buf = io.StringIO()
        results.write_csv(buf, t, {}, fast=fast)
        assert [float(x) for x in buf.getvalue().split()[1:]] == t.tolist()


def fast_csv(t, signals, rows=50_000) -> str:
    buf = io.StringIO()
    results.write_csv(buf, t, signals, rows=rows, fast=True)
    return buf.getvalue()


def bits(a) -> np.ndarray:
    """The doubles' bit patterns, every NaN as the one quiet NaN (text keeps no payload)."""
    a = np.array(a, dtype=np.float64)
    a[np.isnan(a)] = np.nan
    return a.view(np.int64)


def digits(token: str) -> int:
    """Significant digits of a decimal token ('1.2345e-7' -> 5, '0.00012' -> 2)."""
    mant = token.lstrip("-").split("e")[0].replace(".", "").lstrip("0").rstrip("0")
    return max(len(mant), 1)


SPECIAL = [0.0, -0.0, 5e-324, -5e-324, 2.2250738585072009e-308, 2.2250738585072014e-308,
           1.7976931348623157e308, -1.7976931348623157e308, float("inf"), float("-inf"),
           float("nan"), 0.1, 1 / 3, 1e15, 1e16, 1e21, 1e22, 1e-5, 1e-7, 123456789012345678.0,
           9007199254740993.0, 0.30000000000000004]


@settings(max_examples=80, deadline=None)
@given(st.lists(st.tuples(doubles, doubles, doubles), max_size=30), st.integers(1, 7))
@example([(x, -x, x / 3) for x in SPECIAL], 4)
def test_fast_csv_reads_back_bit_identical_in_the_fewest_digits(rows, block):
    arr = np.array(rows, dtype=float).reshape(-1, 3)
    t, signals = arr[:, 0], {"a.y": arr[:, 1], "b.q": arr[:, 2]}
    text = fast_csv(t, signals, rows=block)
    raw = io.BytesIO()
    results.write_csv(raw, t, signals, rows=block, fast=True)
    assert raw.getvalue() == text.encode()
    assert text == fast_csv(t, signals)  # the same text however it is chunked
    lines = text.splitlines()
    assert lines[0] == "t,a.y,b.q" and len(lines) == 1 + len(arr)
    tokens = [line.split(",") for line in lines[1:]]
    parsed = np.array([[float(x) for x in r] for r in tokens], dtype=float).reshape(-1, 3)
    assert np.array_equal(bits(parsed), bits(arr))
    if rows:
        back = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2)
        assert np.array_equal(bits(back), bits(arr))
    for token, x in zip((x for r in tokens for x in r), arr.ravel().tolist()):
        if np.isfinite(x):  # no fewer digits read back as x (Python's %g rounds correctly)
            n = digits(token)
            assert n == 1 or float("%.*g" % (n - 1, x)) != x, (token, x)
        else:
            assert token in ("nan", "inf", "-inf")


def test_the_writer_is_chosen_by_size_and_both_give_the_same_doubles(monkeypatch):
    t = np.arange(40) * 0.1  # 0.1 * 3 is 0.30000000000000004: %.17g and shortest differ
    signals = {"a.y": np.sin(t), "b.y": np.exp(t) * 1e-310}
    assert results.csv_text(t, signals) == savetxt(t, signals)  # 120 values: %.17g
    monkeypatch.setattr(results, "FAST_VALUES", 119)
    fast = results.csv_text(t, signals)
    assert fast == fast_csv(t, signals) != savetxt(t, signals)
    assert len(fast) < len(savetxt(t, signals))
    a, b = (np.loadtxt(io.StringIO(x), delimiter=",", skiprows=1) for x in (fast, savetxt(t, signals)))
    assert np.array_equal(bits(a), bits(b))


def test_without_pyarrow_the_fast_path_writes_the_percent_text(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # import pyarrow raises ImportError
    monkeypatch.delitem(sys.modules, "pyarrow.csv", raising=False)
    t = np.arange(7) * 0.1
    assert fast_csv(t, {"a.y": -t}) == savetxt(t, {"a.y": -t})


def test_the_fast_csv_does_not_import_pandas():
    probe = ("import sys, io, numpy as np\nfrom blocks.core.io import results\n"
             "results.write_csv(io.BytesIO(), np.arange(3.0), {'a.y': np.ones(3)}, fast=True)\n"
             "print('pyarrow' in sys.modules, 'pandas' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         cwd=REPO, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
                         check=True).stdout
    assert out.split() == ["True", "False"]  # pa.array would import pandas (0.25 s)


def test_run_above_the_size_writes_the_fast_csv_of_the_npz(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(results, "FAST_VALUES", 0)
    path = str(REPO / "diagrams" / "pid_dive_5m.yaml")
    assert cli(["run", path, "--out", str(tmp_path), "--no-progress",
                "--set", "simulation.t_end=2"]) == 0
    capsys.readouterr()
    npz = np.load(tmp_path / "pid_dive_5m.npz")
    with open(tmp_path / "pid_dive_5m.csv") as fh:
        names = fh.readline().strip().split(",")
        text = fh.read()
    assert names[0] == "t" and sorted(names) == sorted(npz.files)
    back = np.loadtxt(io.StringIO(text), delimiter=",", ndmin=2)
    for i, name in enumerate(names):
        assert np.array_equal(bits(back[:, i]), bits(npz[name])), name
    assert ",".join(names) + "\n" + text == fast_csv(npz["t"], {n: npz[n] for n in names[1:]})
    assert cli(["verify", str(tmp_path)]) == 0


def test_run_no_csv_writes_the_npz_and_json_only(tmp_path, capsys):
    path = str(REPO / "diagrams" / "pid_dive_5m.yaml")
    args = ["--no-progress", "--set", "simulation.t_end=2"]
    assert cli(["run", path, "--out", str(tmp_path / "all"), *args]) == 0
    assert cli(["run", path, "--out", str(tmp_path / "npz"), "--no-csv", *args]) == 0
    capsys.readouterr()
    names = sorted(p.name for p in (tmp_path / "npz").iterdir())
    assert names == ["pid_dive_5m.json", "pid_dive_5m.npz"]
    meta = json.loads((tmp_path / "npz" / "pid_dive_5m.json").read_text())
    assert "csv" not in meta["files"]
    a, b = (np.load(tmp_path / d / "pid_dive_5m.npz") for d in ("all", "npz"))
    assert sorted(a.files) == sorted(b.files)
    for k in a.files:
        assert np.array_equal(a[k], b[k])
    assert cli(["verify", str(tmp_path / "npz")]) == 0


def test_a_fast_csv_stopped_after_a_chunk_leaves_the_previous_set(tmp_path, capsys, monkeypatch):
    import signal
    from blocks.core.util.interrupts import Interrupted
    monkeypatch.setattr(results, "FAST_VALUES", 0)
    path = str(REPO / "diagrams" / "pid_dive_5m.yaml")
    args = ["run", path, "--out", str(tmp_path), "--no-progress", "--set", "simulation.t_end=2"]
    assert cli(args) == 0
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    chunks = []

    def stop_after_the_first_chunk():
        chunks.append(sys._getframe(1).f_code.co_name)
        raise Interrupted(signal.SIGTERM)

    monkeypatch.setattr(results.write_csv, "__defaults__", (100, None))  # 100-row chunks
    monkeypatch.setattr(results, "check_interrupted", stop_after_the_first_chunk)
    assert cli(args + ["--set", "simulation.t_end=3"]) == 128 + signal.SIGTERM
    capsys.readouterr()
    assert chunks == ["write_csv"]  # stopped between two chunks of the CSV
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before
    assert sorted(p.name for p in tmp_path.parent.iterdir() if ".new-" in p.name) == []
    assert cli(["verify", str(tmp_path)]) == 0


def test_a_short_run_writes_its_csv_without_importing_pyarrow(tmp_path):
    probe = ("import sys\nfrom blocks.cli import main\n"
             f"rc = main(['run', {str(REPO / 'diagrams' / 'anfsmc_dive_5m.yaml')!r}, "
             f"'--no-progress', '--out', {str(tmp_path)!r}])\n"
             "print(rc, 'pyarrow' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         cwd=REPO, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
                         check=True).stdout
    assert out.split()[-2:] == ["0", "False"]  # 3,001 rows x 19 columns: below FAST_VALUES
    text = (tmp_path / "anfsmc_dive_5m.csv").read_text()
    npz = np.load(tmp_path / "anfsmc_dive_5m.npz")
    names = text.split("\n", 1)[0].split(",")
    assert text == savetxt(npz["t"], {n: npz[n] for n in names[1:]})

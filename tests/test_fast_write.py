"""Result writing: the CSV text is numpy.savetxt's, however it is formatted; --no-csv."""
from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
from hypothesis import given, settings, strategies as st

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
    results.write_csv(text, t, signals, rows=block)
    raw = io.BytesIO()
    results.write_csv(raw, t, signals, rows=block)
    assert text.getvalue() == want
    assert raw.getvalue() == want.encode()
    if rows:
        back = np.loadtxt(io.StringIO(want), delimiter=",", skiprows=1, ndmin=2)
        assert np.array_equal(back, arr, equal_nan=True)  # 17 digits read back as the same doubles


def test_csv_of_time_only_and_of_no_rows():
    t = np.array([0.0, 0.1, 1e-300])
    assert results.csv_text(t, {}) == savetxt(t, {})
    assert results.csv_text(np.zeros(0), {"a.y": np.zeros(0)}) == "t,a.y\n"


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

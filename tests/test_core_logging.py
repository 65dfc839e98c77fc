"""Logging into preallocated arrays chunk by chunk, and streaming the log to an NPZ.

The reference is the generated loop run as one chunk over the whole run, its
rows collected in one list and converted at the end (how every run logged
before the log was preallocated): the chunked log must give the same bits.
"""
from __future__ import annotations

import math
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from blocks.batch.variants import build_chunk
from blocks.cli import main as cli
from blocks.core import Diagram, Simulator
from blocks.core.run import log_buffers as logbuf
from blocks.core.load.loader import load
from blocks.core.io.results import csv_text
from blocks.core.run.simulator import Divergence
from blocks.std.dynamic import Integrator
from blocks.std.sources import Ramp
from test_core_divergence import Sqrt

REPO = Path(__file__).resolve().parents[1]
DIAGRAMS = sorted(p for p in (REPO / "diagrams").glob("*.yaml") if not p.stem.endswith("_fmu"))


def one_chunk(sim: Simulator, seed=0, seeds=None):
    """``t`` and the signals of one unchunked run, converted as a whole."""
    X, D, L = sim._initial(seed, seeds)
    rows: list = []
    if sim.lanes is not None:
        sim._bad_first = np.full(sim.lanes, np.nan)
    with np.errstate(all="ignore"):
        sim._fast(0, sim.n_steps + 1, X, D, L, rows.append)
    names = sim.log_names
    t = np.array([r[0] for r in rows])
    if sim.lanes is None:
        return t, {n: np.array([r[i + 1] for r in rows]) for i, n in enumerate(names)}
    return t, {n: np.array([np.broadcast_to(r[i + 1], (sim.lanes,)) for r in rows]).T
               for i, n in enumerate(names)}


def same(result, t, signals):
    assert list(result.signals) == list(signals)
    assert np.array_equal(result.t, t)
    for name, v in signals.items():
        assert result[name].shape == v.shape, name
        assert np.array_equal(result[name], v), name


@pytest.fixture
def small_buffer(monkeypatch):
    """A buffer of a few rows: chunks end between logged samples and mid-interval."""
    monkeypatch.setattr(logbuf, "BUFFER_BYTES", 3000)


def sim_for(path: Path, t_end: float, log_every: int, lanes=None, values=None):
    df = load(path, [f"simulation.t_end={t_end:g}"])
    s = df.simulation
    diagram = df.diagram if values is None else build_chunk(df.data, df.path, values)
    return Simulator(diagram, s["dt"], s["t_end"], s["solver"], None, log_every, lanes=lanes), s


@pytest.mark.parametrize("path", DIAGRAMS, ids=lambda p: p.stem)
def test_single_run_log_equals_one_unchunked_run(path, small_buffer, tmp_path):
    sim, s = sim_for(path, 1.0, 7)
    t, signals = one_chunk(sim, int(s["seed"]))
    same(sim.run(seed=int(s["seed"])), t, signals)
    streamed = sim.run(seed=int(s["seed"]), stream=tmp_path / "run.npz")
    same(streamed, t, signals)
    with np.load(tmp_path / "run.npz") as z:
        assert z.files == ["t"] + list(signals)
        same(type(streamed)(z["t"], {n: z[n] for n in signals}, "", 0, 0), t, signals)
    assert [p.name for p in tmp_path.iterdir()] == ["run.npz"]  # no raw chunk files left


@pytest.mark.parametrize("stem", ["anfsmc_dive_5m", "fsmc_dive_5m_noise", "pid_dive_5m"])
def test_batch_log_equals_one_unchunked_run(stem, small_buffer, tmp_path):
    lanes = 5
    values = {"plant.u0": np.linspace(1.2, 1.8, lanes)}
    sim, s = sim_for(REPO / "diagrams" / f"{stem}.yaml", 1.0, 3, lanes, values)
    seeds = list(range(10, 10 + lanes))
    t, signals = one_chunk(sim, 0, seeds)
    res = sim.run(seed=0, seeds=seeds)
    same(res, t, signals)
    assert all(v.flags.c_contiguous for v in res.signals.values())
    same(sim.run(seed=0, seeds=seeds, stream=tmp_path / "b.npz"), t, signals)
    with np.load(tmp_path / "b.npz") as z:
        assert np.array_equal(z["plant.z"], signals["plant.z"])


def test_the_rows_of_a_chunk_fit_the_buffer(monkeypatch):
    """Structural bound: the rows held before a copy never exceed BUFFER_BYTES (as
    :func:`logbuf.row_bytes` counts them, itself checked against sys.getsizeof)."""
    seen = []
    add = logbuf.MemoryLog.add

    def spy(self, rows):
        seen.append((len(rows), rows[0] if rows else None))
        add(self, rows)
    monkeypatch.setattr(logbuf.MemoryLog, "add", spy)
    monkeypatch.setattr(logbuf, "BUFFER_BYTES", 200_000)
    for lanes in (None, 50):
        values = None if lanes is None else {"plant.u0": np.linspace(1.2, 1.8, lanes)}
        sim, _ = sim_for(REPO / "diagrams" / "anfsmc_dive_5m.yaml", 5.0, 1, lanes, values)
        seen.clear()
        sim.run(seeds=None if lanes is None else list(range(lanes)))
        width = len(sim.log_signals)
        per_row = logbuf.row_bytes(width, lanes)
        assert max(n for n, _ in seen) * per_row <= logbuf.BUFFER_BYTES
        assert len(seen) > 2  # the run was cut into chunks
        row = seen[0][1]
        actual = sys.getsizeof(row) + sum(sys.getsizeof(v) for v in row)
        assert actual <= per_row


def test_a_failed_streamed_run_leaves_no_files(tmp_path):
    for with_state in (False, True):  # a NaN in a logged signal only / in a state
        d = Diagram()
        d.add(Ramp("r", slope=-1.0, initial=1.0))
        d.add(Sqrt("s"))
        d.connect("r.y", "s.u")
        if with_state:
            d.add(Integrator("i"))
            d.connect("s.y", "i.u")
        with pytest.raises(Divergence):
            Simulator(d, 0.01, 3.0).run(stream=tmp_path / "x.npz")
        assert list(tmp_path.iterdir()) == []


def test_streamed_arrays_are_read_only_maps(tmp_path):
    sim, _ = sim_for(REPO / "diagrams" / "pid_dive_5m.yaml", 1.0, 1)
    res = sim.run(stream=tmp_path / "r.npz")
    assert not res["plant.z"].flags.writeable
    assert isinstance(res["plant.z"].base, np.memmap)
    assert math.isfinite(float(res["plant.z"][-1]))


@pytest.mark.skipif(shutil.which("cc") is None and shutil.which("gcc") is None,
                    reason="no C compiler")
def test_c_backend_stream_equals_its_in_memory_log(tmp_path, monkeypatch):
    monkeypatch.setenv("DIVESIM_CACHE_DIR", str(tmp_path / "cache"))
    df = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml", ["simulation.t_end=1"])
    for lanes in (None, 3):
        diagram = (df.diagram if lanes is None
                   else build_chunk(df.data, df.path, {"plant.u0": np.linspace(1.2, 1.8, 3)}))
        sim = Simulator(diagram, 0.001, 1.0, "rk4", None, 10, lanes=lanes, backend="c")
        seeds = None if lanes is None else [0, 1, 2]
        mem = sim.run(seeds=seeds)
        same(sim.run(seeds=seeds, stream=tmp_path / "c.npz"), mem.t, mem.signals)


@pytest.mark.parametrize("n", [0, 1, 5, 12])
def test_csv_written_in_blocks_is_one_savetxt(n, monkeypatch):
    import io
    from blocks.core.io import results
    rng = np.random.default_rng(n)
    t = np.arange(n) * 0.1
    signals = {"a.y": rng.normal(size=n), "b.y": rng.normal(size=n) * 1e300}
    buf = io.StringIO()
    np.savetxt(buf, np.column_stack([t, signals["a.y"], signals["b.y"]]), delimiter=",",
               header="t,a.y,b.y", comments="", fmt="%.17g")
    whole = csv_text(t, signals)
    monkeypatch.setattr(results.write_csv, "__defaults__", (5, None))  # blocks of 5 rows
    assert csv_text(t, signals) == whole == buf.getvalue()


def test_cli_stream_writes_the_same_result_set(tmp_path, capsys):
    path = str(REPO / "diagrams" / "pid_dive_5m.yaml")
    for name, extra in (("mem", []), ("stream", ["--stream"])):
        assert cli(["run", path, "--out", str(tmp_path / name), "--no-progress",
                    "--set", "simulation.t_end=3", *extra]) == 0
    capsys.readouterr()
    a, b = (tmp_path / n / "pid_dive_5m" for n in ("mem", "stream"))
    assert (Path(f"{a}.csv").read_bytes() == Path(f"{b}.csv").read_bytes())
    with np.load(f"{a}.npz") as za, np.load(f"{b}.npz") as zb:
        assert za.files == zb.files
        assert all(np.array_equal(za[k], zb[k]) for k in za.files)
    assert sorted(p.name for p in (tmp_path / "stream").iterdir()) == [
        "pid_dive_5m.csv", "pid_dive_5m.json", "pid_dive_5m.npz"]
    assert cli(["verify", str(tmp_path / "stream")]) == 0


def test_simulation_stream_key_streams_the_run(tmp_path, capsys, monkeypatch):
    used = []
    finish = logbuf.StreamLog.finish

    def spy(self):
        used.append(self.path.name)
        return finish(self)
    monkeypatch.setattr(logbuf.StreamLog, "finish", spy)
    path = str(REPO / "diagrams" / "pid_dive_5m.yaml")
    assert cli(["run", path, "--out", str(tmp_path / "a"), "--no-progress",
                "--set", "simulation.t_end=1", "--set", "simulation.stream=true"]) == 0
    assert used == ["pid_dive_5m.npz"]
    assert cli(["run", path, "--out", str(tmp_path / "b"), "--no-progress",
                "--set", "simulation.t_end=1"]) == 0
    assert used == ["pid_dive_5m.npz"]  # not streamed without the key
    assert cli(["run", path, "--out", str(tmp_path / "c"), "--no-progress",
                "--set", "simulation.stream=3"]) == 2
    assert "simulation.stream" in capsys.readouterr().err

"""Run the variants of a sweep in chunks, in-process or on dask, and write the results.

One chunk is one compiled diagram whose swept parameters are numpy arrays
(one value per variant, see :mod:`blocks.core.model.ops`): the signals are arrays
of the chunk's variants and the loop runs once for all of them. Chunks are
independent tasks (:func:`run_chunk`, a plain function of plain data) that
run in this process (``scheduler="none"``), on a dask LocalCluster
(``"local"``) or on an existing dask cluster (``"tcp://HOST:PORT"``). A
chunk's arrays depend only on the chunk (its variants, their seeds and
parameters), never on where it ran, so the results are the same bit for bit.

Every finished chunk is written at once (``OUT/NAME_sweep.parts/``); a
sweep started again with the same plan skips the chunks already there.
When all are done the per-variant CSV, the summary, the output's band and the
plots are written atomically, the metadata JSON last
(:mod:`blocks.batch.outputs`); the measured signals are chosen by
:mod:`blocks.batch.signals`.
"""
from __future__ import annotations

import contextlib
import importlib.util
import json
import os
import re
import shutil
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from ..core.errors import UserError
from ..core.io.resultset import ResultSet
from ..core.io.results import atomic_path, write_bytes
from ..core.run.simulator import Result, Simulator
from . import sweep_metrics
from .outputs import write_outputs
from .signals import metric_signals, signal_unit
from .sweep_result import SweepResult
from .variants import Plan, SweepSpec, build_chunk, check_buildable, make_plan

SCHEDULERS = ("auto", "local", "none")
_ADDRESS = re.compile(r"^(tcp|tls)://[^\s:/]+:\d+$")


# ---------------------------------------------------------------- one chunk
@dataclass
class ChunkTask:
    """Everything a worker needs to run one chunk (plain, picklable data)."""
    index: int
    start: int
    stop: int
    data: dict
    file: str
    simulation: dict
    signals: tuple[str, str, str]
    values: dict
    seeds: np.ndarray
    base_seed: int
    fingerprint: str = ""


def batch_run(data: dict, file: str, simulation: dict, values: dict, seeds,
              log: list[str] | None = None, base_seed: int = 0,
              progress: Callable[[float], None] | None = None) -> Result:
    """Run ``len(seeds)`` variants of a diagram's data as one batch.

    ``values`` maps ``BLOCK.PARAM`` to one value per variant. Returns the
    batch :class:`Result`: signals of shape (variants, samples) and
    ``diverged`` (the first non-finite time per variant, NaN if none).
    """
    seeds = [int(s) for s in seeds]
    diagram = build_chunk(data, file, values)
    sim = simulation
    simulator = Simulator(diagram, sim["dt"], sim["t_end"], sim["solver"], log,
                          sim["log_every"], lanes=len(seeds),
                          backend=sim.get("backend", "python"))
    return simulator.run(seed=int(base_seed), seeds=seeds, progress=progress)


def run_chunk(task: ChunkTask, progress: Callable[[float], None] | None = None) -> dict:
    """Run one chunk; its metrics (NaN for diverged variants) and the output's band statistics."""
    res = batch_run(task.data, task.file, task.simulation, task.values, task.seeds,
                    list(dict.fromkeys(task.signals)), task.base_seed, progress)
    n = task.stop - task.start
    y, r, u = (np.broadcast_to(res[s], (n, res.t.size)) for s in task.signals)
    m = sweep_metrics.compute(res.t, y, r, u)
    table = np.column_stack([m[k] for k in sweep_metrics.NAMES])
    diverged_t = np.asarray(res.diverged, dtype=float)
    bad = ~np.isnan(diverged_t)
    table[bad] = np.nan
    good = ~bad
    count = int(good.sum())
    every = count == n  # no copies of the signals when no variant diverged
    ok = y if every else y[good]
    with np.errstate(all="ignore"):
        mean = ok.mean(axis=0) if count else np.full(res.t.size, np.nan)
        m2 = ((ok - mean) ** 2).sum(axis=0) if count else np.full(res.t.size, np.nan)
        lo = ok.min(axis=0) if count else np.full(res.t.size, np.nan)
        hi = ok.max(axis=0) if count else np.full(res.t.size, np.nan)
        rmean = (r if every else r[good]).mean(axis=0) if count else np.full(res.t.size, np.nan)
    return {"index": task.index, "start": task.start, "stop": task.stop,
            "fingerprint": task.fingerprint, "seeds": np.asarray(task.seeds, dtype=np.int64),
            "metrics": table, "diverged_t": diverged_t, "t": res.t, "count": count,
            "y_mean": mean, "y_m2": m2, "y_min": lo, "y_max": hi, "r_mean": rmean}


# ---------------------------------------------------------------- parts on disk
class PartStore:
    """Finished chunks of one sweep plan, one NPZ each, in ``OUT/NAME_sweep.parts``."""

    def __init__(self, out: Path, stem: str, fingerprint: str, restart: bool = False):
        self.dir = out / f"{stem}_sweep.parts"
        self.fingerprint = fingerprint
        plan_file = self.dir / "plan.json"
        if self.dir.exists():
            old = None
            with contextlib.suppress(OSError, ValueError):
                old = json.loads(plan_file.read_text()).get("fingerprint")
            if old != fingerprint:
                if not restart:
                    raise UserError(
                        f"{self.dir} holds chunks of a different sweep (another diagram, "
                        "parameters, seeds or chunk size); use another --out, or --restart "
                        "to discard them")
                shutil.rmtree(self.dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        if not plan_file.exists():
            write_bytes(plan_file, (json.dumps({"fingerprint": fingerprint}) + "\n").encode())

    def path(self, index: int) -> Path:
        return self.dir / f"chunk_{index:06d}.npz"

    def done(self) -> set[int]:
        out = set()
        for p in self.dir.glob("chunk_*.npz"):
            with contextlib.suppress(ValueError):
                out.add(int(p.stem.split("_")[1]))
        return out

    def write(self, part: dict) -> None:
        with atomic_path(self.path(part["index"])) as tmp:
            with open(tmp, "wb") as fh:
                np.savez(fh, **{k: np.asarray(v) for k, v in part.items()})

    def load(self, index: int) -> dict:
        with np.load(self.path(index), allow_pickle=False) as z:
            part = {k: z[k] for k in z.files}
        if str(part["fingerprint"]) != self.fingerprint:
            raise UserError(f"{self.path(index)} belongs to another sweep; use --restart")
        return part


# ---------------------------------------------------------------- schedulers
def usable_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


#: ``auto`` uses a LocalCluster from this much work (variants x steps, ~10 s in one
#: process): below it, starting the workers (~3 s) costs more than they save.
AUTO_LOCAL_WORK = 5e7


def resolve_scheduler(name: str, pending: int, work: float = float("inf")) -> str:
    """``auto`` is ``local`` with more than one core, more than one chunk to run,
    ``work`` (variants x steps) of at least :data:`AUTO_LOCAL_WORK` and dask
    installed (the ``cluster`` extra); else ``none``."""
    if name == "auto":
        return ("local" if usable_cores() > 1 and pending > 1 and work >= AUTO_LOCAL_WORK
                and importlib.util.find_spec("distributed") is not None else "none")
    if name in ("local", "none") or _ADDRESS.match(name):
        return name
    raise UserError(f"--scheduler must be auto, local, none or tcp://HOST:PORT, got '{name}'")


@contextlib.contextmanager
def dask_client(scheduler: str, workers: int | None = None, pending: int = 1):
    """A dask.distributed Client: a LocalCluster of processes, or a running cluster."""
    from ..core.util.extras import require
    distributed = require("dask.distributed", "cluster",
                          f"--scheduler {scheduler} (or use --scheduler none)")
    Client, LocalCluster = distributed.Client, distributed.LocalCluster
    cluster = None
    if scheduler == "local":
        n = workers or max(1, min(usable_cores(), pending))
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
        client = Client(cluster)
    else:
        try:
            client = Client(scheduler, timeout=10)
        except (OSError, TimeoutError) as exc:
            raise UserError(f"cannot reach the dask scheduler at {scheduler}: {exc}") from None
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def execute(tasks: list[ChunkTask], scheduler: str, on_done: Callable[[dict], None],
            progress: Callable[[float], None] | None = None, workers: int | None = None,
            runner: Callable = None, client=None) -> None:
    """Run ``tasks``; ``on_done(part)`` as each finishes (in completion order).

    ``client``: an open dask Client to use (kept open) instead of starting one.
    """
    runner = runner or run_chunk
    if not tasks:
        return
    if scheduler == "none":
        total = sum(t.stop - t.start for t in tasks)
        done = 0
        for task in tasks:
            n = task.stop - task.start
            sub = None
            if progress is not None:
                sub = (lambda f, d=done, n=n: progress((d + f * n) / total))
            on_done(runner(task, sub))
            done += n
        return
    context = (contextlib.nullcontext(client) if client is not None
               else dask_client(scheduler, workers, len(tasks)))
    with context as client:
        from dask.distributed import as_completed
        # a key of its own per call: a client kept open across calls (divesim optimize)
        # must never hand back a finished task of an earlier call under the same key
        token = uuid.uuid4().hex[:8]
        futures = [client.submit(runner, task, key=f"divesim-chunk-{task.fingerprint[:12]}-"
                                 f"{token}-{task.index}", pure=False) for task in tasks]
        total = sum(t.stop - t.start for t in tasks)
        done = 0
        try:
            for fut in as_completed(futures):
                part = fut.result()
                on_done(part)
                done += part["stop"] - part["start"]
                if progress is not None:
                    progress(done / total)
        except BaseException:
            client.cancel(futures)
            raise


# ---------------------------------------------------------------- the sweep
def plan_sweep(df, spec: SweepSpec, chunk: int | None = None) -> tuple[Plan, tuple]:
    """The checked plan and metric signals of a sweep (nothing runs)."""
    signals = metric_signals(df, spec.metrics)
    plan = make_plan(df, spec, chunk)
    check_buildable(df, plan, list(dict.fromkeys(signals)))
    return plan, signals


def diagram_digest(df) -> str:
    """SHA-256 of the diagram as run (overrides applied), without its sweep section."""
    import hashlib
    data = {k: v for k, v in df.data.items() if k != "sweep"}
    text = json.dumps([data, df.simulation], sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def tasks_for(df, plan: Plan, signals, fingerprint: str) -> list[ChunkTask]:
    data = {k: v for k, v in df.data.items() if k != "sweep"}
    return [ChunkTask(i, a, b, data, df.path, dict(df.simulation), tuple(signals),
                      {t: v[a:b] for t, v in plan.values.items()}, plan.seeds[a:b],
                      plan.base_seed, fingerprint)
            for i, (a, b) in enumerate(plan.chunks())]


def run_sweep(df, spec: SweepSpec, out: str | Path, scheduler: str = "auto",
              chunk: int | None = None, progress: Callable[[float], None] | None = None,
              restart: bool = False, plot: bool = True, workers: int | None = None,
              runner: Callable | None = None) -> SweepResult:
    """Run (or resume) a sweep of ``df`` and write its results into ``out``."""
    out = Path(out)
    resolve_scheduler(scheduler, 1)  # a bad name is an error before anything is written
    plan, signals = plan_sweep(df, spec, chunk)
    stem = df.name or Path(df.path).stem  # the name: key names the results
    fingerprint = plan.fingerprint(diagram_digest(df), list(signals))
    steps = round(df.simulation["t_end"] / df.simulation["dt"]) + 1
    samples = steps // int(df.simulation["log_every"]) + 1
    # table rows, the band and every chunk's band, and the plots
    size = plan.n * 800 + samples * 6 * 8 * (len(plan.chunks()) + 1) + (2_000_000 if plot else 0)
    with ResultSet(out, f"{stem}_sweep.json", expected_bytes=size, probe_target=True) as rs:
        store = PartStore(out, stem, fingerprint, restart)
        tasks = tasks_for(df, plan, signals, fingerprint)
        finished = store.done() & set(range(len(tasks)))
        pending = [t for t in tasks if t.index not in finished]
        work = sum(t.stop - t.start for t in pending) * steps
        sched = resolve_scheduler(scheduler, len(pending), work) if pending else "none"
        ran: list[int] = []

        def on_done(part):
            store.write(part)
            ran.append(int(part["index"]))

        base = sum(t.stop - t.start for t in tasks if t.index in finished)
        sub = None
        if progress is not None:
            left = plan.n - base
            sub = (lambda f: progress((base + f * left) / plan.n))
        execute(pending, sched, on_done, sub, workers, runner)
        parts = [store.load(t.index) for t in tasks]
        result = _assemble(plan, signals, parts)
        result.ran, result.resumed, result.scheduler = sorted(ran), sorted(finished), sched
        result.signal_units = {s: signal_unit(df, s) for s in dict.fromkeys(signals)}
        result.units = sweep_metrics.units(result.signal_units[signals[0]],
                                           result.signal_units[signals[2]])
        result.paths = write_outputs(df, result, rs, stem, fingerprint, plot)
    return result


def _assemble(plan: Plan, signals, parts: list[dict]) -> SweepResult:
    table = np.concatenate([p["metrics"] for p in parts], axis=0)
    diverged_t = np.concatenate([p["diverged_t"] for p in parts])
    seeds = np.concatenate([p["seeds"] for p in parts])
    if not np.array_equal(seeds, plan.seeds):
        raise UserError("the chunks on disk do not match the plan's seeds; use --restart")
    t = parts[0]["t"]
    # combine the chunks' output statistics in chunk order (Chan et al.)
    n, mean, m2 = 0, np.full(t.size, np.nan), np.full(t.size, np.nan)
    lo, hi, rsum = np.full(t.size, np.inf), np.full(t.size, -np.inf), np.zeros(t.size)
    for p in parts:
        nb = int(p["count"])
        if nb == 0:
            continue
        if n == 0:
            mean, m2 = p["y_mean"].copy(), p["y_m2"].copy()
        else:
            delta = p["y_mean"] - mean
            tot = n + nb
            mean = mean + delta * (nb / tot)
            m2 = m2 + p["y_m2"] + delta * delta * (n * nb / tot)
        n += nb
        lo, hi = np.minimum(lo, p["y_min"]), np.maximum(hi, p["y_max"])
        rsum = rsum + p["r_mean"] * nb
    with np.errstate(all="ignore"):
        std = np.sqrt(m2 / (n - 1)) if n > 1 else np.zeros(t.size) * mean
        rmean = rsum / n if n else np.full(t.size, np.nan)
    if n == 0:
        lo, hi = np.full(t.size, np.nan), np.full(t.size, np.nan)
    band = {"t": t, "mean": mean, "std": std, "min": lo, "max": hi, "reference": rmean,
            "count": np.array(n)}
    m = {k: table[:, i] for i, k in enumerate(sweep_metrics.NAMES)}
    return SweepResult(plan, tuple(signals), seeds, m, diverged_t, band)

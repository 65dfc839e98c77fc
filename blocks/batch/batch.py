"""Run the variants of a sweep in chunks, in-process or on dask, and write the results.

One chunk is one compiled diagram whose swept parameters are numpy arrays
(one value per variant, see :mod:`blocks.core.ops`): the signals are arrays
of the chunk's variants and the loop runs once for all of them. Chunks are
independent tasks (:func:`run_chunk`, a plain function of plain data) that
run in this process (``scheduler="none"``), on a dask LocalCluster
(``"local"``) or on an existing dask cluster (``"tcp://HOST:PORT"``). A
chunk's arrays depend only on the chunk (its variants, their seeds and
parameters), never on where it ran, so the results are the same bit for bit.

Every finished chunk is written at once (``OUT/NAME_sweep.parts/``); a
sweep started again with the same plan skips the chunks already there.
When all are done the per-variant CSV, the summary, the depth band and the
plots are written atomically, the metadata JSON last.
"""
from __future__ import annotations

import contextlib
import importlib.util
import io
import json
import os
import re
import shutil
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from ..core.errors import UserError, did_you_mean
from ..core.results import atomic_path, package_versions, write_bytes
from ..core.simulate import Result, Simulator
from . import metrics as _metrics
from .variants import Plan, SweepSpec, build_chunk, check_buildable, make_plan

SCHEDULERS = ("auto", "local", "none")
_ADDRESS = re.compile(r"^(tcp|tls)://[^\s:/]+:\d+$")


# ---------------------------------------------------------------- signals
def _wire_sources(diagram) -> dict[tuple[str, str], str]:
    return {w.dst: f"{w.src[0]}.{w.src[1]}" for w in diagram.wires}


def metric_signals(df, chosen: dict | None = None,
                   need: tuple[str, ...] = ("output", "reference", "control"),
                   options: dict | None = None) -> tuple[str, str, str]:
    """(output, reference, control) signal names for the metrics.

    Given ones are checked; missing ones are inferred: the output is the
    ``z`` of the diagram's ``auv_plant``, the control the signal wired to its
    ``delta``, the reference the signal wired to an input named ``z_d`` (a
    controller's) or to the other input of a ``sum`` fed by the output.
    One that cannot be inferred is an error if it is in ``need`` (``options``
    names the option that gives it, for the message), else None.
    """
    chosen = {k: v for k, v in (chosen or {}).items() if v}
    diagram = df.diagram
    names = diagram.compile().signal_names
    src = _wire_sources(diagram)
    plants = [b for b in diagram.blocks.values() if b.type_name == "auv_plant"]
    out = chosen.get("output") or (f"{plants[0].name}.z" if plants else None)
    ctrl = chosen.get("control")
    if ctrl is None and plants:
        ctrl = src.get((plants[0].name, "delta"))
    ref = chosen.get("reference")
    if ref is None:
        for (block, port), s in src.items():
            if port == "z_d":
                ref = s
                break
    if ref is None and out is not None:
        for (block, port), s in src.items():
            blk = diagram.blocks[block]
            if s == out and blk.type_name == "sum":
                others = [src.get((block, p.name)) for p in blk.inputs if p.name != port]
                if others and others[0]:
                    ref = others[0]
                    break
    picked = {"output": out, "reference": ref, "control": ctrl}
    for key, name in picked.items():
        if name is None:
            if key not in need:
                continue
            option = (options or {}).get(key, f"--{key} BLOCK.PORT (or sweep.metrics.{key})")
            raise UserError(f"cannot tell which signal is the {key} of the metrics in "
                            f"{df.path}; name it with {option}")
        if name not in names:
            raise UserError(f"metrics {key}: no signal '{name}'{did_you_mean(name, names)}")
    return out, ref, ctrl


def signal_unit(df, name: str) -> str:
    """The unit of an output port, or else of an input port it is wired to."""
    block, port = name.rsplit(".", 1)
    blk = df.diagram.blocks[block]
    unit = next((p.unit for p in blk.outputs if p.name == port), "")
    if not unit:
        for w in df.diagram.wires:
            if f"{w.src[0]}.{w.src[1]}" == name:
                dst = df.diagram.blocks[w.dst[0]]
                unit = next((p.unit for p in dst.inputs if p.name == w.dst[1] and p.unit), "")
                if unit:
                    break
    return unit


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
    """Run one chunk; its metrics (NaN for diverged variants) and depth band statistics."""
    res = batch_run(task.data, task.file, task.simulation, task.values, task.seeds,
                    list(dict.fromkeys(task.signals)), task.base_seed, progress)
    n = task.stop - task.start
    y, r, u = (np.broadcast_to(res[s], (n, res.t.size)) for s in task.signals)
    m = _metrics.compute(res.t, y, r, u)
    table = np.column_stack([m[k] for k in _metrics.NAMES])
    diverged_t = np.asarray(res.diverged, dtype=float)
    bad = ~np.isnan(diverged_t)
    table[bad] = np.nan
    good = ~bad
    ok = y[good]
    count = int(good.sum())
    with np.errstate(all="ignore"):
        mean = ok.mean(axis=0) if count else np.full(res.t.size, np.nan)
        m2 = ((ok - mean) ** 2).sum(axis=0) if count else np.full(res.t.size, np.nan)
        lo = ok.min(axis=0) if count else np.full(res.t.size, np.nan)
        hi = ok.max(axis=0) if count else np.full(res.t.size, np.nan)
        rmean = r[good].mean(axis=0) if count else np.full(res.t.size, np.nan)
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
    from ..core.extras import require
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
@dataclass
class SweepResult:
    """A finished sweep: the per-variant table, the depth band and the files written."""
    plan: Plan
    signals: tuple[str, str, str]
    seeds: np.ndarray
    metrics: dict[str, np.ndarray]
    diverged_t: np.ndarray
    band: dict[str, np.ndarray]
    units: dict[str, str] = field(default_factory=dict)
    paths: dict[str, Path] = field(default_factory=dict)
    ran: list[int] = field(default_factory=list)       # chunks run now
    resumed: list[int] = field(default_factory=list)   # chunks found on disk
    scheduler: str = "none"

    @property
    def diverged(self) -> np.ndarray:
        return ~np.isnan(self.diverged_t)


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
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out} is a file; name a folder (it is created if missing)")
    resolve_scheduler(scheduler, 1)  # a bad name is an error before anything is written
    plan, signals = plan_sweep(df, spec, chunk)
    stem = df.name or Path(df.path).stem
    fingerprint = plan.fingerprint(diagram_digest(df), list(signals))
    store = PartStore(out, stem, fingerprint, restart)
    tasks = tasks_for(df, plan, signals, fingerprint)
    finished = store.done() & set(range(len(tasks)))
    pending = [t for t in tasks if t.index not in finished]
    steps = round(df.simulation["t_end"] / df.simulation["dt"]) + 1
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
    result.units = _metrics.units(signal_unit(df, signals[0]), signal_unit(df, signals[2]))
    result.paths = write_outputs(df, result, out, stem, fingerprint, plot)
    return result


def _assemble(plan: Plan, signals, parts: list[dict]) -> SweepResult:
    table = np.concatenate([p["metrics"] for p in parts], axis=0)
    diverged_t = np.concatenate([p["diverged_t"] for p in parts])
    seeds = np.concatenate([p["seeds"] for p in parts])
    if not np.array_equal(seeds, plan.seeds):
        raise UserError("the chunks on disk do not match the plan's seeds; use --restart")
    t = parts[0]["t"]
    # combine the chunks' depth statistics in chunk order (Chan et al.)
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
    m = {k: table[:, i] for i, k in enumerate(_metrics.NAMES)}
    return SweepResult(plan, tuple(signals), seeds, m, diverged_t, band)


# ---------------------------------------------------------------- outputs
def _fmt(v) -> str:
    return repr(float(v)) if np.isfinite(v) else ("nan" if np.isnan(v) else
                                                 ("inf" if v > 0 else "-inf"))


def table_csv(result: SweepResult) -> str:
    plan = result.plan
    cols = ["variant", "seed"] + list(plan.values) + ["diverged", "t_diverged"] + \
        list(_metrics.NAMES)
    lines = [",".join(cols)]
    for i in range(plan.n):
        row = [str(i), str(int(result.seeds[i]))]
        row += [_fmt(v[i]) for v in plan.values.values()]
        row += ["1" if result.diverged[i] else "0", _fmt(result.diverged_t[i])]
        row += [_fmt(result.metrics[k][i]) for k in _metrics.NAMES]
        lines.append(",".join(row))
    return "\n".join(lines) + "\n"


def summary(result: SweepResult) -> dict[str, dict]:
    """Per metric over the non-diverged variants with a finite value: n, mean, std
    (sample, ddof=1), min, max."""
    out = {}
    for name, unit in _metrics.METRICS:
        v = result.metrics[name]
        v = v[np.isfinite(v)]
        out[name] = {"unit": result.units.get(name, unit), "n": int(v.size),
                     "mean": float(v.mean()) if v.size else float("nan"),
                     "std": float(v.std(ddof=1)) if v.size > 1 else float("nan"),
                     "min": float(v.min()) if v.size else float("nan"),
                     "max": float(v.max()) if v.size else float("nan")}
    return out


def summary_csv(stats: dict) -> str:
    lines = ["metric,unit,n,mean,std,min,max"]
    for name, s in stats.items():
        lines.append(",".join([name, s["unit"], str(s["n"])] +
                              [_fmt(s[k]) for k in ("mean", "std", "min", "max")]))
    return "\n".join(lines) + "\n"


def _png(fig) -> bytes:
    import matplotlib.pyplot as plt
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def plots(result: SweepResult, title: str) -> dict[str, bytes]:
    """PNG bytes: the mean +- sigma band of the output, metric histograms and scatter."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = {}
    b = result.band
    out_sig, ref_sig, _ = result.signals
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.fill_between(b["t"], b["min"], b["max"], color="C0", alpha=0.12, label="min-max")
    ax.fill_between(b["t"], b["mean"] - b["std"], b["mean"] + b["std"], color="C0",
                    alpha=0.35, label="mean ± σ")
    ax.plot(b["t"], b["mean"], color="C0", label=f"{out_sig} (mean)")
    ax.plot(b["t"], b["reference"], "k--", lw=1, label=f"{ref_sig} (mean)")
    if out_sig.endswith(".z"):
        ax.invert_yaxis()  # depth positive down
    ax.set_xlabel("t [s]")
    ax.set_title(f"{title}: {int(b['count'])} of {result.plan.n} variants"
                 f" ({int(result.diverged.sum())} diverged)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out["band"] = _png(fig)
    fig, axes = plt.subplots(2, 3, figsize=(11, 6))
    for ax, name in zip(axes.flat, _metrics.NAMES):
        unit = result.units.get(name, "")
        v = result.metrics[name]
        v = v[np.isfinite(v)]
        if v.size:
            ax.hist(v, bins=min(30, max(5, int(np.sqrt(v.size)))), color="C1", alpha=0.8)
        ax.set_title(f"{name} [{unit}]", fontsize=9)
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    out["hist"] = _png(fig)
    if result.plan.values:
        (xname, x), *rest = result.plan.values.items()
        color = rest[0][1] if rest else None
        fig, axes = plt.subplots(2, 3, figsize=(11, 6.5), layout="constrained")
        for ax, name in zip(axes.flat, _metrics.NAMES):
            unit = result.units.get(name, "")
            v = result.metrics[name]
            sc = ax.scatter(x, v, c=color, s=8, cmap="viridis" if rest else None)
            ax.set_xlabel(xname, fontsize=8)
            ax.set_title(f"{name} [{unit}]", fontsize=9)
            ax.grid(True, alpha=0.3)
        if rest:
            fig.colorbar(sc, ax=axes, label=rest[0][0], shrink=0.8)
        out["scatter"] = _png(fig)
    return out


def write_outputs(df, result: SweepResult, out: Path, stem: str, fingerprint: str,
                  plot: bool = True) -> dict[str, Path]:
    """Write the table, summary, band and plots atomically, then the JSON (last)."""
    base = f"{stem}_sweep"
    meta_path = out / f"{base}.json"
    with contextlib.suppress(FileNotFoundError):
        meta_path.unlink()
    paths = {"csv": out / f"{base}.csv", "summary": out / f"{base}_summary.csv",
             "band": out / f"{base}_band.npz"}
    stats = summary(result)
    write_bytes(paths["csv"], table_csv(result).encode())
    write_bytes(paths["summary"], summary_csv(stats).encode())
    with atomic_path(paths["band"]) as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **result.band)
    if plot:
        for name, data in plots(result, stem).items():
            paths[f"{name}_png"] = out / f"{base}_{name}.png"
            write_bytes(paths[f"{name}_png"], data)
    plan = result.plan
    meta = {"diagram": df.path, "diagram_sha256": df.sha256, "overrides": df.overrides,
            "variants": plan.n, "chunk": plan.chunk, "chunks": len(plan.chunks()),
            "combine": plan.combine, "samples": plan.samples,
            "axes": [a.describe() for a in plan.axes],
            "simulation": {k: df.simulation[k] for k in ("t_end", "dt", "solver", "log_every")},
            "seed": plan.base_seed, "draw_seed": plan.draw_seed,
            "seeds": "variant i runs with seed SeedSequence(seed).spawn(n)[i]"
                     ".generate_state(1, uint64)[0] >> 1 (column 'seed')",
            "signals": dict(zip(("output", "reference", "control"), result.signals)),
            "diverged": [int(i) for i in np.flatnonzero(result.diverged)],
            "summary": stats, "fingerprint": fingerprint, "scheduler": result.scheduler,
            "versions": package_versions(), "files": {k: p.name for k, p in paths.items()},
            "written": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    write_bytes(meta_path, (json.dumps(meta, indent=2, default=str) + "\n").encode())
    paths["json"] = meta_path
    return paths


def describe(result: SweepResult, df) -> str:
    """A short report for the command line."""
    plan = result.plan
    lines = [f"swept {df.path}: {plan.n} variants in {len(plan.chunks())} chunks of <= "
             f"{plan.chunk} ({len(result.ran)} run on '{result.scheduler}', "
             f"{len(result.resumed)} resumed)"]
    for a in plan.axes:
        lines.append(f"  {a.describe()}")
    bad = np.flatnonzero(result.diverged)
    if bad.size:
        lines.append(f"warning: {bad.size} variant(s) diverged (metrics NaN, 'diverged' = 1):")
        for i in bad[:10]:
            params = ", ".join(f"{k}={v[i]:.6g}" for k, v in plan.values.items())
            lines.append(f"  variant {i} (seed {int(result.seeds[i])}{', ' if params else ''}"
                         f"{params}) at t = {result.diverged_t[i]:.6g} s")
        if bad.size > 10:
            lines.append(f"  ... and {bad.size - 10} more")
    stats = summary(result)
    lines.append(f"  {'metric':16s} {'n':>6s} {'mean':>12s} {'std':>12s} {'min':>12s} "
                 f"{'max':>12s}")
    for name, s in stats.items():
        lines.append(f"  {name:16s} {s['n']:6d} " + " ".join(
            f"{s[k]:12.6g}" for k in ("mean", "std", "min", "max")))
    lines.append("wrote " + ", ".join(str(p) for p in result.paths.values()))
    return "\n".join(lines)

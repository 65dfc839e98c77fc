"""Run or check a loaded diagram file: the work behind ``divesim run`` and ``check``."""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.analysis import check_table as _registry
from ..core.util import phases
from ..core.util.interrupts import check_interrupted
from ..core.errors import DiagramError, UserError, where as _where
from ..core.load.loader import DiagramFile
from ..core.util.phases import phase
from ..core.io.plot import default_panels, figure_png, panel_signals
from ..core.io.results import expected_size, write_run
from ..core.io.resultset import ResultSet
from ..core.model.diagram import with_aliases
from ..core.run.failures import MAX_ABS
from ..core.run.simulator import Simulator
from ..core.run.variable_step import VARIABLE_SOLVERS, StepOptions, VariableStepSimulator, step_options
from ..core.analysis.metric_table import METRICS, compute_metrics, metric_units, summary_lines

@dataclass
class CheckReport:
    """What the checks found: warnings to act on, and notes (trim, margins...)."""
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    #: False for ``divesim run``: the checks give every warning but may leave out
    #: notes that only ``divesim check`` prints (the loop margins)
    full: bool = True


#: Checks: f(diagram_file, report) -> None; the generic loop check, then those
#: contributed by block libraries (see :mod:`~blocks.core.analysis.check_table`).
CHECKS = _registry.CHECKS


def simulator_for(df: DiagramFile, lanes: int | None = None) -> Simulator:
    sim = df.simulation
    # a subsystem's ports name signals too (aliases, resolved when logging)
    ports = df.diagram.signal_names()
    # plot panels, finals and metrics are checked before anything runs
    panels_for(df, ports)
    _check_outputs(df, ports)
    log = df.outputs.get("log", "all")
    log = None if log == "all" else list(log)
    if log is not None:
        log = [df.diagram.signal(s) for s in log]
        log.extend(df.diagram.signal(s) for s in wanted_signals(df))
        log = list(dict.fromkeys(log))
    args = (df.diagram, sim["dt"], sim["t_end"], sim["solver"], log, sim["log_every"])
    kw = {"lanes": lanes, "backend": sim.get("backend", "python"),
          "max_abs": sim.get("max_abs", MAX_ABS)}
    try:
        if sim["solver"] in VARIABLE_SOLVERS or any(k in sim for k in STEP_KEYS):
            options = step_options(sim["solver"], **{k: sim[k] for k in STEP_KEYS if k in sim})
            return VariableStepSimulator(*args, **kw, options=options)
        return Simulator(*args, **kw)
    except DiagramError as exc:
        raise UserError(exc.message, exc.loc or _where(df.locs, ("simulation",), df.path)) from None


STEP_KEYS = tuple(StepOptions.__dataclass_fields__)  # simulation: options of rk45, dop853, bdf


def c_callback_notes(sim: Simulator) -> list[str]:
    """One line per block that a run on the C backend called back in Python, and why."""
    types = {blk.name: blk.type_name for blk in sim.schedule.blocks}
    return [f"backend c: block '{name}' ({types.get(name, '?')}) has no C form ({why}); "
            "the C loop calls it back in Python at every step (same results, slower; "
            "docs/c-backend.md)" for name, why in sim.c_python_only.items()]


def wanted_signals(df: DiagramFile) -> list[str]:
    """Signals the outputs section names: plotted, final values, metrics."""
    out = [name for panel in df.outputs.get("plot", []) for name, _ in panel_signals(panel)]
    out += list(df.outputs.get("final", []))
    for e in df.outputs.get("metrics", []):
        out += [e["signal"]] + ([e["reference"]] if e.get("reference") else [])
    return list(dict.fromkeys(out))


def _unknown_signal(what: str, name: str, names, where):
    from ..core.errors import did_you_mean
    width = 0
    while f"{name}[{width + 1}]" in names:
        width += 1
    if width:
        return UserError(f"{what}: '{name}' is a vector of width {width}; name its elements, "
                         f"{name}[1] ... {name}[{width}]", where)
    return UserError(f"{what}: no signal '{name}'{did_you_mean(name, names)}", where)


def panels_for(df: DiagramFile, names: list[str]) -> list[dict]:
    panels = df.outputs.get("plot") or default_panels(names)
    for i, panel in enumerate(panels):
        for s, _ in panel_signals(panel):
            if s not in names:
                raise _unknown_signal(f"plot panel {i + 1}", s, names,
                                      _where(df.locs, ("outputs", "plot", i), df.path))
    return panels


def _check_outputs(df: DiagramFile, names: list[str]) -> None:
    from ..core.errors import did_you_mean
    for i, s in enumerate(df.outputs.get("final", [])):
        if s not in names:
            raise _unknown_signal("outputs.final", s, names,
                                  _where(df.locs, ("outputs", "final", i), df.path))
    for i, e in enumerate(df.outputs.get("metrics", [])):
        where = _where(df.locs, ("outputs", "metrics", i), df.path)
        metric = METRICS.get(e["metric"])
        if metric is None:
            raise UserError(f"outputs.metrics: unknown metric '{e['metric']}'"
                            f"{did_you_mean(e['metric'], METRICS)}", where)
        for key in ("signal", "reference"):
            if e.get(key) is not None and e[key] not in names:
                raise _unknown_signal(f"outputs.metrics ({e['metric']}, {key})", e[key],
                                      names, where)
        if metric.reference == "required" and not e.get("reference"):
            raise UserError(f"outputs.metrics: '{e['metric']}' needs a reference "
                            f"(reference: BLOCK.PORT): {metric.doc}", where)
        if metric.reference == "none" and e.get("reference"):
            raise UserError(f"outputs.metrics: '{e['metric']}' takes no reference "
                            f"({metric.doc})", where)


def finals_for(df: DiagramFile) -> list[tuple[str, str]]:
    """``(name, label)`` of the signals whose final value ``run`` prints: ``outputs.final``,
    or else the plotted signals (at most 8)."""
    labels = {n: lab for p in df.outputs.get("plot", []) for n, lab in panel_signals(p)}
    if "final" in df.outputs:
        return [(n, labels.get(n, n)) for n in df.outputs["final"]]
    return list(labels.items())[:8]


def run_checks(df: DiagramFile, full: bool = True) -> CheckReport:
    """Every check of :data:`CHECKS`. A check that cannot be done for these values
    (an overflow, a singular matrix, a failed trim...) adds a warning "cannot
    check: ..." and the others go on; user errors (e.g. a bad sweep section) stop."""
    import warnings
    report = CheckReport(full=full)
    for check in CHECKS:
        check_interrupted()  # a signal held while a check imported its libraries
        try:
            with warnings.catch_warnings(), np.errstate(all="ignore"):
                warnings.simplefilter("ignore")
                check(df, report)
        except UserError:
            raise
        except Exception as exc:  # advisory checks never stop a run on strange values
            what = (check.__doc__ or check.__name__).strip().splitlines()[0].rstrip(".")
            report.warnings.append(f"cannot check: {what}: {type(exc).__name__}: {exc}")
    return report


def run_checks_cached(df: DiagramFile) -> tuple[CheckReport, bool]:
    """:func:`run_checks` for ``divesim run`` (every warning; no margins), or the report
    of an earlier identical run from the user cache (:mod:`~blocks.app.checkcache`);
    also whether it came from the cache."""
    from . import checkcache
    try:
        key = checkcache.cache_key(df, CHECKS)
    except Exception:  # a key that cannot be taken only costs the cache
        return run_checks(df, full=False), False
    hit = checkcache.lookup(key)
    if hit is not None:
        return CheckReport(hit["warnings"], hit["notes"], full=False), True
    report = run_checks(df, full=False)
    checkcache.store(key, report.warnings, report.notes)
    return report, False


def check_file(df: DiagramFile) -> tuple[str, list[str]]:
    """A summary of the compiled diagram and the warnings of every check."""
    sim = simulator_for(df)
    sched = sim.schedule
    rates = sorted({b.discrete.period or df.simulation["dt"] for b in sched.blocks if b.is_discrete})
    own = sched.n_diagram_blocks
    vector_wires = df.diagram.vector_wires
    written = len(df.diagram.wires) - sum(v.width - 1 for v in vector_wires)
    lines = [f"{df.path}: ok — {own} blocks, {written} wires"
             + (f" ({len(vector_wires)} carrying vectors)" if vector_wires else "") + ", "
             f"{sched.n_states} continuous states, "
             f"{sum(b.is_discrete for b in sched.blocks)} discrete blocks"
             + (f" (sample periods {', '.join(f'{r:g}' for r in rates)} s)" if rates else ""),
             f"  evaluation order: "
             f"{' -> '.join(sched.blocks[b].name for b in sched.order if b < own)}",
             f"  solver {df.simulation['solver']}, dt {df.simulation['dt']:g} s, "
             f"t_end {df.simulation['t_end']:g} s" + _step_note(sim)]
    vectors = [f"{b.name}.{g.name} [{g.width}]" for b in sched.blocks[:own]
               for g in b.output_groups.values() if g.width > 1]
    if vectors:
        lines.append("  vector signals (width): " + ", ".join(vectors))
    if sched.defaults:
        lines.append("  unwired inputs at their defaults: " + ", ".join(
            f"{sched.blocks[b].name} = {sched.blocks[b].value:g}"
            for b in range(own, len(sched.blocks))))
    report = run_checks(df)
    warnings = report.warnings
    for note in report.notes:
        lines.append(f"  {note}")
    for w in warnings:
        lines.append(f"warning: {w}")
    if not warnings:
        lines.append("  no warnings")
    return "\n".join(lines), warnings


def _step_note(sim) -> str:
    """The variable-step options of ``check``'s solver line ("" for a fixed-step run)."""
    opt = getattr(sim, "options", None)
    if opt is None:
        return ""
    return (f" (variable step: rtol {opt.rtol:g}, atol {opt.atol:g}, max_step "
            f"{opt.max_step:g} s, events {'located to %g s' % opt.event_tol if opt.events else 'at step ends'}; "
            "dt is the log grid)")


def run_file(df: DiagramFile, out: Path, plot: bool = False, progress=None,
             strict: bool = False, stream: bool = False, csv: bool = True) -> str:
    """Run a diagram file and write its results into ``out``; a summary for the user.

    The output folder is locked and checked (writable, room for the expected
    size) before anything runs; the results replace the previous ones as a
    unit (see :class:`~blocks.core.io.resultset.ResultSet`). ``stream`` (or
    ``simulation.stream: true``): the log goes to the set's NPZ chunk by chunk
    while the run goes on (same files). ``csv=False``: no CSV (the NPZ and JSON only).
    """
    stream = stream or bool(df.simulation.get("stream", False))
    with phase("compile"):
        sim = simulator_for(df)
    stem = df.name or Path(df.path).stem  # the name: key names the results
    samples = sim.n_steps // sim.log_every + 1
    size = expected_size(samples, len(sim.log_signals), plot)
    with ResultSet(out, f"{stem}.json", expected_bytes=size) as rs:
        with phase("checks"):
            report, cached = run_checks_cached(df)
        warnings = report.warnings
        if warnings and strict:
            raise UserError("check warnings with --strict:\n  " + "\n  ".join(warnings))
        npz = rs.path(f"{stem}.npz") if stream else None
        with phase("simulate"):
            result = sim.run(seed=int(df.simulation["seed"]), progress=progress, stream=npz)
        for note in c_callback_notes(sim) + ([sim.backend_note] if getattr(
                sim, "backend_note", "") else []):
            print(f"note: {note}", file=sys.stderr)
        t_write = time.perf_counter()
        extra = {}
        signals = with_aliases(result.signals, df.diagram.aliases)  # no new log columns
        if plot:
            panels = (panels_for(df, list(signals)) if df.outputs.get("plot")
                      else default_panels(result.names))
            extra[f"{stem}.png"] = figure_png(result.t, signals, panels, stem)
        entries = df.outputs.get("metrics", [])
        metrics = compute_metrics(entries, result.t, signals)
        units = metric_units(entries, lambda name: _unit(df, name))
        meta = {"diagram": df.path, "diagram_sha256": df.sha256,
                "t_end": df.simulation["t_end"], "log_every": df.simulation["log_every"],
                "backend": df.simulation.get("backend", "python"),
                "overrides": df.overrides, "warnings": warnings, "metrics": metrics,
                "metric_units": units}
        if result.meta.get("solver_stats"):  # variable-step runs: counts and events
            meta["solver_stats"] = result.meta["solver_stats"]
            meta["events"] = result.meta.get("events", [])
        paths = write_run(rs, result, stem, meta, extra, npz_written=stream, csv=csv)
    phases.add("write", time.perf_counter() - t_write)  # the swap into place included
    lines = [f"warning: {w}" for w in warnings]
    if cached:
        lines.append("checks: as in an earlier run of this same diagram and code, read from "
                     "the cache (divesim check runs them again)")
    lines.append(f"ran {stem} ({df.path}): {result.t.size} samples to t = {result.t[-1]:g} s")
    stats = result.meta.get("solver_stats")
    if stats:
        lines.append(f"  solver {stats['solver']}: {stats['derivative_evaluations']} derivative "
                     f"evaluations, {stats['steps']} steps, {stats['events']} events")
    lines += summary_lines(finals_for(df), result.t, signals, metrics, units)
    lines.append("wrote " + ", ".join(str(p) for p in paths.values()))
    return "\n".join(lines)


def _unit(df: DiagramFile, name: str) -> str:
    """The unit of a signal (of its port, or of the input it feeds), "" if unknown."""
    from ..batch.signals import signal_unit
    try:
        return signal_unit(df, name)
    except (KeyError, ValueError):
        return ""

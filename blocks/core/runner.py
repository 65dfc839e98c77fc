"""Run or check a loaded diagram file: the work behind ``divesim run`` and ``check``."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import DiagramError, UserError
from .loader import DiagramFile, _where
from .plot import default_panels, figure_png
from .results import write_result
from .simulate import Simulator

@dataclass
class CheckReport:
    """What the checks found: warnings to act on, and notes (trim, margins...)."""
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


#: Checks contributed by block libraries: f(diagram_file, report) -> None.
CHECKS: list = []


def simulator_for(df: DiagramFile, lanes: int | None = None) -> Simulator:
    sim = df.simulation
    log = df.outputs.get("log", "all")
    log = None if log == "all" else list(log)
    if log is not None:
        for panel in df.outputs.get("plot", []):
            log.extend(s for s in panel["signals"] if s not in log)
    try:
        simulator = Simulator(df.diagram, sim["dt"], sim["t_end"], sim["solver"], log,
                              sim["log_every"], lanes=lanes,
                              backend=sim.get("backend", "python"))
    except DiagramError as exc:
        raise UserError(exc.message, exc.loc or _where(df.locs, ("simulation",), df.path)) from None
    # plot panels are checked before anything runs
    panels_for(df, [simulator.schedule.signal_names[j] for j in simulator.log_signals])
    return simulator


def panels_for(df: DiagramFile, names: list[str]) -> list[dict]:
    panels = df.outputs.get("plot") or default_panels(names)
    for i, panel in enumerate(panels):
        for s in panel["signals"]:
            if s not in names:
                from .errors import did_you_mean
                raise UserError(f"plot panel {i + 1}: no signal '{s}'{did_you_mean(s, names)}",
                                _where(df.locs, ("outputs", "plot", i), df.path))
    return panels


def run_checks(df: DiagramFile) -> CheckReport:
    report = CheckReport()
    for check in CHECKS:
        check(df, report)
    return report


def check_file(df: DiagramFile) -> tuple[str, list[str]]:
    """A summary of the compiled diagram and the warnings of every check."""
    sim = simulator_for(df)
    sched = sim.schedule
    rates = sorted({b.discrete.period or df.simulation["dt"] for b in sched.blocks if b.is_discrete})
    own = sched.n_diagram_blocks
    lines = [f"{df.path}: ok — {own} blocks, {len(df.diagram.wires)} wires, "
             f"{sched.n_states} continuous states, "
             f"{sum(b.is_discrete for b in sched.blocks)} discrete blocks"
             + (f" (sample periods {', '.join(f'{r:g}' for r in rates)} s)" if rates else ""),
             f"  evaluation order: "
             f"{' -> '.join(sched.blocks[b].name for b in sched.order if b < own)}",
             f"  solver {df.simulation['solver']}, dt {df.simulation['dt']:g} s, "
             f"t_end {df.simulation['t_end']:g} s"]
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


def run_file(df: DiagramFile, out: Path, plot: bool = False, progress=None,
             strict: bool = False) -> str:
    """Run a diagram file and write its results into ``out``; a summary for the user."""
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out} is a file; name a folder (it is created if missing)")
    warnings = run_checks(df).warnings
    if warnings and strict:
        raise UserError("check warnings with --strict:\n  " + "\n  ".join(warnings))
    sim = simulator_for(df)
    result = sim.run(seed=int(df.simulation["seed"]), progress=progress)
    stem = df.name or Path(df.path).stem  # the name: key names the results
    extra = {}
    if plot:
        panels = panels_for(df, result.names())
        extra[f"{stem}.png"] = figure_png(result.t, result.signals, panels, stem)
    meta = {"diagram": df.path, "diagram_sha256": df.sha256,
            "t_end": df.simulation["t_end"], "log_every": df.simulation["log_every"],
            "backend": df.simulation.get("backend", "python"),
            "overrides": df.overrides, "warnings": warnings}
    paths = write_result(result, out, stem, meta, extra)
    lines = [f"warning: {w}" for w in warnings]
    lines.append(f"ran {stem} ({df.path}): {result.t.size} samples to t = {result.t[-1]:g} s")
    shown = [s for p in (df.outputs.get("plot") or []) for s in p["signals"]][:8]
    for name in shown:
        lines.append(f"  final {name} = {float(np.asarray(result[name])[-1]):.6g}")
    lines.append("wrote " + ", ".join(str(p) for p in paths.values()))
    return "\n".join(lines)

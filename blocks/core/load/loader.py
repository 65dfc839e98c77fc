"""Load a YAML diagram file into a :class:`Diagram` and its run settings.

:func:`load` reads the file (:mod:`.yaml_source`: plain data and the line
and column of every key and item), applies ``--set`` overrides
(:mod:`.overrides`), checks the data against the schema (:mod:`.schema`),
reads the subsystem files into it and builds the flattened diagram
(:mod:`.subsystems`). Every error names the file, line and column.
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import DiagramError, Loc, UserError, shorten, where
from ..model.arithmetic import ExpressionError, evaluate
from ..model.diagram import Diagram
from ..model.vectors import resolve_widths
from ..util.gcpause import gc_paused
from .overrides import apply_overrides, fragment_overrides, parse_override
from .schema import check_schema
from .sections import SECTIONS
from .subsystems import embed, flatten
from .trust import Trust
from .yaml_source import MAX_BLOCKS, MAX_DEPTH, read

__all__ = ["DiagramFile", "SIMULATION_DEFAULTS", "build", "diagram_name", "load",
           # the rest of the load layer's entry points, importable from here too
           "MAX_BLOCKS", "MAX_DEPTH", "apply_overrides", "check_schema", "fragment_overrides",
           "parse_override", "read"]

SIMULATION_DEFAULTS = {"t_end": 10.0, "dt": 0.001, "solver": "rk4", "log_every": 1, "seed": 0}


@dataclass
class DiagramFile:
    """A loaded diagram with its settings."""
    path: str
    diagram: Diagram
    simulation: dict
    outputs: dict
    data: dict
    sha256: str
    locs: dict = field(default_factory=dict)
    #: the raw data of the sections the upper layers registered (:mod:`.sections`), by name
    sections: dict = field(default_factory=dict)
    overrides: list = field(default_factory=list)
    name: str = ""  # the diagram's name: key, or the file name (names the results)


def _number(value, what: str, loc: Loc) -> float:
    if isinstance(value, bool):
        raise UserError(f"{what} must be a number, got {shorten(repr(value))}", loc)
    if isinstance(value, (int, float)):
        return float(value)
    try:
        return evaluate(str(value))
    except ExpressionError as exc:
        raise UserError(f"{what}: {exc}", loc) from None


def diagram_name(data: dict, file: str) -> str:
    """The diagram's ``name:``, or the file name without its suffix."""
    return data.get("name") or Path(file).stem


def build(data: dict, locs: dict, file: str) -> Diagram:
    """The :class:`Diagram` described by checked data (subsystems flattened)."""
    diagram = Diagram(diagram_name(data, file))
    flatten(diagram, data, locs, file)
    return diagram


@gc_paused
def load(path: str | Path, overrides: list[str] | None = None,
         check_wiring: bool = True, allow_imports: bool | Trust | None = None) -> DiagramFile:
    """Load, check and build a diagram file (``--set`` style ``overrides`` applied).

    ``check_wiring=False`` skips compiling the diagram (``divesim fmu export``
    turns unconnected inputs into FMU inputs). ``allow_imports`` says whether
    the ``imports:`` of the diagram and its subsystem files may run: a bool, a
    :class:`Trust`, or None for :func:`current_trust` (the command line's policy).
    """
    file = str(path)
    data, locs = read(file)
    if overrides:
        apply_overrides(data, overrides, file, locs)
    check_schema(data, locs, file)
    if data.get("inports") or data.get("outports"):
        key = "inports" if data.get("inports") else "outports"
        raise UserError(f"{file} declares {key}: it is a subsystem; use it as a block of "
                        "another diagram (type: subsystem, file: ...)",
                        where(locs, (key, "__key__"), file))
    trust = Trust(allow_imports) if isinstance(allow_imports, bool) else allow_imports
    embed(data, locs, file, trust=trust)
    if len(data["blocks"]) > MAX_BLOCKS:
        raise UserError(f"the diagram has {len(data['blocks'])} blocks; divesim takes at most "
                        f"{MAX_BLOCKS} (loading and compiling grow with the size)",
                        where(locs, ("blocks",), file))
    sim = dict(SIMULATION_DEFAULTS)
    sim.update(data.get("simulation") or {})
    for key in ("t_end", "dt"):
        sim[key] = _number(sim[key], f"simulation.{key}", where(locs, ("simulation", key), file))
    if not (sim["dt"] > 0 and math.isfinite(sim["dt"])):
        raise UserError(f"simulation.dt must be > 0 s, got {sim['dt']:g}",
                        where(locs, ("simulation", "dt"), file))
    if not (sim["t_end"] > 0 and math.isfinite(sim["t_end"])):
        raise UserError(f"simulation.t_end must be > 0 s, got {sim['t_end']:g}",
                        where(locs, ("simulation", "t_end"), file))
    if "max_abs" in sim:
        sim["max_abs"] = _number(sim["max_abs"], "simulation.max_abs",
                                 where(locs, ("simulation", "max_abs"), file))
        if not sim["max_abs"] > 0:
            raise UserError(f"simulation.max_abs must be > 0 (inf: no bound), got "
                            f"{sim['max_abs']:g}", where(locs, ("simulation", "max_abs"), file))
    diagram = build(data, locs, file)
    try:
        resolve_widths(diagram)
        if check_wiring:
            diagram.compile()
    except DiagramError as exc:
        raise UserError(exc.message, exc.loc or Loc(file)) from None
    outputs = data.get("outputs") or {}
    digest = hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()
    sections = {name: data[name] for name in SECTIONS if name in data}
    return DiagramFile(file, diagram, sim, outputs, data, digest, locs, sections=sections,
                       overrides=list(overrides or []), name=diagram.name)

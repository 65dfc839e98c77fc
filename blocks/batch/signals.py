"""Which signals a sweep measures: the output, the reference and the control of
its metrics, chosen by the user, found from the wiring of a library's plant or
from the diagram's ``outputs.metrics``, and their units."""
from __future__ import annotations

from ..core.errors import UserError, did_you_mean

# What block libraries register, for the signals not given:
#: block type -> (output port, control input): the default output and control are those of
#: the diagram's first block of a registered type (a library's plant)
PLANTS: dict[str, tuple[str, str]] = {}
#: input ports whose source is the default reference (e.g. a controller's set point)
REFERENCE_INPUTS: list[str] = []
#: output ports that grow downwards (e.g. a depth): the band plot turns their axis over
DOWNWARD_OUTPUTS: set[str] = set()


def _wire_sources(diagram) -> dict[tuple[str, str], str]:
    return {w.dst: f"{w.src[0]}.{w.src[1]}" for w in diagram.wires}


def _from_outputs(df) -> dict[str, str]:
    """The output, reference and control named by the diagram's ``outputs.metrics``: the
    signal and reference of its first entry with a reference, the signal of its first
    entry without one that measures another signal."""
    found: dict[str, str] = {}
    entries = (df.outputs or {}).get("metrics", []) or []
    for e in entries:
        if e.get("reference") and "output" not in found:
            found["output"], found["reference"] = e["signal"], e["reference"]
    for e in entries:
        if not e.get("reference") and e.get("signal") != found.get("output"):
            found.setdefault("control", e["signal"])
    return found


def metric_signals(df, chosen: dict | None = None,
                   need: tuple[str, ...] = ("output", "reference", "control"),
                   options: dict | None = None) -> tuple[str, str, str]:
    """(output, reference, control) signal names for the metrics.

    Given ones are checked; missing ones are inferred: the output and the
    control are those of the diagram's first block of a type in
    :data:`PLANTS` (its output port, the signal wired to its control input),
    the reference the signal wired to an input of :data:`REFERENCE_INPUTS`
    or to the other input of a ``sum`` fed by the output. Without such a
    block, they are those of ``outputs.metrics`` (the signal and reference of
    its first entry with a reference, the signal of an entry without one).
    Those that cannot be inferred are an error (one message naming every
    option to give) if they are in ``need`` (``options`` names the option
    that gives each, for the message), else None.
    """
    diagram = df.diagram
    chosen = {k: diagram.signal(v) for k, v in (chosen or {}).items() if v}  # aliases too
    names = diagram.compile().signal_names
    src = _wire_sources(diagram)
    plant = next((b for b in diagram.blocks.values() if b.type_name in PLANTS), None)
    if plant is None:
        chosen = {**_from_outputs(df), **chosen}
    output_port, control_port = PLANTS[plant.type_name] if plant else (None, None)
    out = chosen.get("output") or (f"{plant.name}.{output_port}" if plant else None)
    ctrl = chosen.get("control")
    if ctrl is None and plant:
        ctrl = src.get((plant.name, control_port))
    ref = chosen.get("reference")
    if ref is None:
        for (block, port), s in src.items():
            if port in REFERENCE_INPUTS:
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
    missing = [key for key, name in picked.items() if name is None and key in need]
    if missing:
        given = list(dict.fromkeys((options or {}).get(key, f"--{key} BLOCK.PORT")
                                   for key in missing))
        yaml = ", ".join(f"{key}: BLOCK.PORT" for key in missing)
        also = "" if options else f" (or sweep: metrics: {{{yaml}}} in the diagram)"
        raise UserError(f"cannot tell which signal is the {_and(missing)} of the metrics in "
                        f"{df.path} (no block of a library's plant type and no outputs.metrics "
                        f"naming it); give {_and(given)}{also}")
    for key, name in picked.items():
        if name is not None and name not in names:
            raise UserError(f"metrics {key}: no signal '{name}'{did_you_mean(name, names)}")
    return out, ref, ctrl


def _and(words: list[str]) -> str:
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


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

"""Which signals a sweep measures: the output, the reference and the control of
its metrics, chosen by the user or found from the wiring, and their units."""
from __future__ import annotations


from ..core.errors import UserError, did_you_mean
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

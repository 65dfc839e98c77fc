"""Which blocks and ports of a diagram an exported FMU holds (:mod:`fmu.export`)."""
from __future__ import annotations

from dataclasses import dataclass

from blocks.core.errors import UserError, did_you_mean


@dataclass
class Interface:
    """What part of a diagram an FMU holds and what its ports are."""
    keep: list[str]                            # the blocks exported
    inputs: list[tuple[str, list[tuple[str, str]]]]  # FMU input -> the leaf inputs it feeds
    outputs: list[tuple[str, str]]             # FMU output -> the signal "block.port"


def _elements(block, port: str, kind: str) -> list[str]:
    """A vector port's element names (``u[1]`` ...); ``[port]`` for anything else. An FMU
    variable is a scalar, so a port of width n becomes n variables ``port[1]`` ...
    (FMI 2.0's structured naming, declared in the modelDescription)."""
    groups = block.input_groups if kind == "input" else block.output_groups
    group = groups.get(port)
    return list(group.names) if group is not None and group.width > 1 else [port]


def _vector(name: str, port: str, element: str) -> str:
    """The FMU variable of ``element`` of a port that the FMU calls ``name``."""
    return name + element[len(port):]


def _input_port(src, ref: str, option: str, keep=None) -> tuple[str, str]:
    from blocks.core.model.diagram import split_port
    b, p = split_port(ref)
    names = [n for n in src.blocks if keep is None or n in keep]
    if b not in names:
        raise UserError(f"{option}: no block '{b}'{did_you_mean(b, names)}")
    ports = [q.name for q in src.blocks[b].inputs] + [
        g for g in src.blocks[b].input_groups if g not in src.blocks[b].input_groups[g].names]
    if p not in ports:
        raise UserError(f"{option}: block '{b}' has no input port '{p}'{did_you_mean(p, ports)}")
    return b, p


def interface(src, inputs=None, outputs=None, subsystem: str | None = None,
              keep: list[str] | None = None) -> Interface:
    """The FMU's blocks and ports (see the module docstring).

    ``subsystem`` exports one flattened subsystem (its inports and outports
    by their own names); ``keep`` (a list of block names, :mod:`fmu.ssp`)
    exports those blocks, every wire into them cut into an FMU input named
    by the input port it fed.
    """
    prefix = ""
    if subsystem is not None:
        ports = src.subsystems.get(subsystem)
        if ports is None:
            raise UserError(f"--subsystem: no subsystem '{subsystem}'"
                            f"{did_you_mean(subsystem, src.subsystems)}"
                            + ("" if src.subsystems else " (the diagram has none)"))
        prefix = subsystem + "."
        keep = [n for n in src.blocks if n.startswith(prefix)]
    keep = list(src.blocks) if keep is None else keep
    kept = set(keep)
    chosen: list[tuple[str, list[tuple[str, str]]]] = []
    taken: set[tuple[str, str]] = set()

    def add(name, targets):
        chosen.append((name, targets))
        taken.update(targets)

    if subsystem is not None:
        for port, targets in ports.inputs.items():
            leaves = [(t.rsplit(".", 1)[0], t.rsplit(".", 1)[1]) for t, _ in targets]
            if not leaves:
                continue
            b0, p0 = leaves[0]
            for e in _elements(src.blocks[b0], p0, "input"):
                add(_vector(port, p0, e), [(b, _vector(p, p0, e)) for b, p in leaves])
    for ref in inputs or []:
        b, p = _input_port(src, ref, "--inputs", kept)
        name = ref[len(prefix):] if ref.startswith(prefix) else ref
        for e in _elements(src.blocks[b], p, "input"):
            if (b, e) not in taken:
                add(_vector(name.strip(), p, e), [(b, e)])
    wired = {}
    for w in src.wires:
        wired.setdefault(w.dst, w.src)
    for b in keep:
        for q in src.blocks[b].inputs:
            if (b, q.name) in taken:
                continue
            origin = wired.get((b, q.name))
            if origin is None or origin[0] not in kept:  # unconnected, or fed from outside
                add(f"{b[len(prefix):]}.{q.name}", [(b, q.name)])
    signals = [f"{b}.{q.name}" for b in keep for q in src.blocks[b].outputs]
    outs: list[tuple[str, str]] = []
    groups = {f"{b}.{g}": src.blocks[b].output_groups[g].names for b in keep
              for g in src.blocks[b].output_groups if src.blocks[b].output_groups[g].width > 1}

    def vector_out(name, full):  # a vector output: one FMU output per element
        if full not in groups:
            return [(name, full)]
        port = full.rsplit(".", 1)[1]
        block = full.rsplit(".", 1)[0]
        return [(_vector(name, port, e), f"{block}.{e}") for e in groups[full]]

    for ref in outputs or []:
        if subsystem is not None and ref in ports.outputs:
            outs += vector_out(ref, ports.outputs[ref])
            continue
        full = ref if ref in signals or ref in groups else prefix + ref
        if full not in signals and full not in groups:
            shown = [*groups, *signals] if subsystem is None else list(ports.outputs) + [
                n[len(prefix):] for n in [*groups, *signals]]
            raise UserError(f"--outputs: no output port '{ref}'{did_you_mean(ref, shown)}")
        outs += vector_out(full[len(prefix):], full)
    if not outputs:
        if subsystem is not None:
            outs = [o for name, ref in ports.outputs.items() for o in vector_out(name, ref)]
        else:
            outs = [(n, n) for n in signals]
    names = [n for n, _ in chosen] + [n for n, _ in outs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise UserError(f"FMU variable names must be unique; {dup} is both an input and an "
                        "output (or named twice)")
    return Interface(keep, chosen, outs)

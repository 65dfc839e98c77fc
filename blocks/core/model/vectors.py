"""Vector signals: the widths of a diagram's ports, and its wires made scalar.

A block declares a port of width n as n scalar ports ``name[1]`` ... ``name[n]``
(:class:`~blocks.core.model.ports.PortGroup`), so that everything after
compilation (schedule, both backends, batches, linearisation, logging, FMU
export) sees scalars only. :func:`resolve_widths` runs before a diagram is
compiled: it sets up again, with the widths wired to them, the blocks whose
inputs inherit their width (until no width changes), then replaces every wire
by one wire per element. A wire end is a whole port (``a.y``: all its elements)
or one element (``a.y[2]``, 1-based).
"""
from __future__ import annotations

import re
from collections import deque
from dataclasses import dataclass

from ..errors import DiagramError, Loc

__all__ = ["MAX_SETUPS", "VectorWire", "resolve_widths", "port_width"]

#: how often one block may be set up again before the widths are said not to settle
MAX_SETUPS = 50

_ELEMENT = re.compile(r"^(?P<name>[A-Za-z_]\w*)\[(?P<index>\d+)\]$")


@dataclass(frozen=True)
class VectorWire:
    """A wire as written that carries a vector: its text, width and location."""
    text: str
    width: int
    loc: Loc | None = None


def _groups(block, kind: str) -> dict:
    return block.input_groups if kind == "input" else block.output_groups


def _end(block, port: str, kind: str, wire=None):
    """The element names a wire end stands for (a whole port: all of them), or None if
    the block has no such port (the schedule then reports it). An element out of
    range is an error naming ``wire``."""
    groups = _groups(block, kind)
    if port in groups:
        return groups[port].names
    match = _ELEMENT.match(port)
    if match and match["name"] in groups:
        group = groups[match["name"]]
        index = int(match["index"])
        if not 1 <= index <= group.width:
            hint = (" (its width is inherited from a wire to the whole port; an element "
                    "wire does not set it)" if group.inherited else "")
            raise DiagramError(f"wire '{wire}': {kind} '{block.name}.{group.name}' has "
                               f"{_width_text(group.width)}{hint}; index {index} is out of "
                               f"range (elements are numbered 1 to {group.width})",
                               getattr(wire, "loc", None))
        return (group.names[index - 1],)
    ports = block.inputs if kind == "input" else block.outputs
    return (port,) if port in [p.name for p in ports] else None


def port_width(block, port: str, kind: str = "output") -> int | None:
    """The width of ``block``'s port (a whole port or one element), None if it has none."""
    try:
        end = _end(block, port, kind)
    except DiagramError:
        return None
    return None if end is None else len(end)


def resolve_widths(diagram) -> None:
    """Settle the widths of ``diagram``'s inherited inputs and make its wires scalar."""
    wires = diagram.wires
    if all("[" not in w.src[1] and "[" not in w.dst[1] for w in wires) and not any(
            g.width > 1 for b in diagram.blocks.values()
            for g in (*b.input_groups.values(), *b.output_groups.values())) and not any(
            b._deferred for b in diagram.blocks.values()):
        return  # scalars only (every diagram before vectors): nothing to do
    _settle(diagram)
    for name, block in list(diagram.blocks.items()):
        # set up once more, with the settled widths: now an error (unless a wrong name
        # feeding it is the cause: the schedule then reports that)
        if block._deferred and _inputs_known(diagram, name):
            diagram.blocks[name] = _again(diagram, block, {
                g.name: g.width for g in block.input_groups.values() if g.inherited})
    scalar, vectors = [], []
    for wire in wires:
        pairs = _expand(diagram, wire)
        if pairs is None:
            scalar.append(wire)  # a wrong name: the schedule reports it
            continue
        if len(pairs) > 1:
            vectors.append(VectorWire(str(wire), len(pairs), wire.loc))
        scalar.extend(type(wire)((wire.src[0], s), (wire.dst[0], d), wire.loc)
                      for s, d in pairs)
    diagram.wires = scalar
    diagram.vector_wires = getattr(diagram, "vector_wires", []) + vectors
    _alias_elements(diagram)


def _alias_elements(diagram) -> None:
    """An alias of a vector (a subsystem's port) becomes one alias per element."""
    for alias, target in list(diagram.aliases.items()):
        block, _, port = target.rpartition(".")
        group = diagram.blocks[block].output_groups.get(port) \
            if block in diagram.blocks else None
        if group is not None and group.width > 1:
            del diagram.aliases[alias]
            for e in group.names:
                diagram.aliases[alias + e[len(port):]] = f"{block}.{e}"


def _inputs_known(diagram, name: str) -> bool:
    """False if a wire into block ``name`` names a block or port that does not exist (its
    width was then not counted, and the block's own width error would mislead); an
    element out of range is an error naming the wire."""
    for wire in diagram.wires:
        if wire.dst[0] != name:
            continue
        src = diagram.blocks.get(wire.src[0])
        if src is None or _end(src, wire.src[1], "output", wire) is None:
            return False
        if _end(diagram.blocks[name], wire.dst[1], "input", wire) is None:
            return False
    return True


def _feeds(diagram):
    """Per block name, the whole-port wires into its inherited inputs: [(port, wire)]."""
    feeds: dict[str, list] = {}
    for wire in diagram.wires:
        block = diagram.blocks.get(wire.dst[0])
        group = block.input_groups.get(wire.dst[1]) if block is not None else None
        if group is not None and group.inherited and wire.src[0] in diagram.blocks:
            feeds.setdefault(wire.dst[0], []).append((wire.dst[1], wire))
    return feeds


def _settle(diagram) -> None:
    """Set up again every block whose inherited input widths differ from those wired."""
    feeds = _feeds(diagram)
    readers: dict[str, set] = {}
    for name, items in feeds.items():
        for _, wire in items:
            readers.setdefault(wire.src[0], set()).add(name)
    queue = deque(feeds)
    queued = set(queue)
    setups: dict[str, int] = {}
    while queue:
        name = queue.popleft()
        queued.discard(name)
        block = diagram.blocks[name]
        wanted = {g.name: g.width for g in block.input_groups.values() if g.inherited}
        for port, wire in feeds[name]:
            width = port_width(diagram.blocks[wire.src[0]], wire.src[1])
            if width is not None:
                wanted[port] = width
        if all(block.input_groups[p].width == w for p, w in wanted.items()):
            continue
        setups[name] = setups.get(name, 0) + 1
        if setups[name] > MAX_SETUPS:
            raise DiagramError(f"the widths of block '{name}' do not settle (its inputs were "
                               f"set to {wanted} after {MAX_SETUPS} changes); give one of the "
                               "blocks on its loop a fixed width", diagram.block_locs.get(name))
        before = {g.name: g.width for g in block.output_groups.values()}
        diagram.blocks[name] = _again(diagram, block, wanted, final=False)
        after = {g.name: g.width for g in diagram.blocks[name].output_groups.values()}
        if after != before:
            for reader in readers.get(name, ()):
                if reader not in queued:
                    queue.append(reader)
                    queued.add(reader)


def _again(diagram, block, widths, final=True):
    shown = ", ".join(f"{p} of width {w}" for p, w in widths.items())
    try:
        return block.rebuilt(None, widths, final)
    except DiagramError as exc:
        raise DiagramError(f"{exc.message} (inputs {shown})",
                           exc.loc or diagram.block_locs.get(block.name)) from None


def _expand(diagram, wire):
    """The (source element, destination element) pairs of ``wire``, None for a wrong name."""
    src_block, dst_block = diagram.blocks.get(wire.src[0]), diagram.blocks.get(wire.dst[0])
    if src_block is None or dst_block is None:
        return None
    src = _end(src_block, wire.src[1], "output", wire)
    dst = _end(dst_block, wire.dst[1], "input", wire)
    if src is None or dst is None:
        return None
    if len(src) != len(dst):
        raise DiagramError(
            f"wire '{wire}': output '{wire.src[0]}.{wire.src[1]}' has "
            f"{_width_text(len(src))} but input '{wire.dst[0]}.{wire.dst[1]}' has "
            f"{_width_text(len(dst))}; wire an element (BLOCK.PORT[i]) or use a mux, "
            "demux or selector block to match them", wire.loc)
    return list(zip(src, dst))


def _width_text(width: int) -> str:
    return "width 1 (a scalar)" if width == 1 else f"width {width}"

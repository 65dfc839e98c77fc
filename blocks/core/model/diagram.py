"""Diagrams: blocks plus wires, and their compilation into a schedule.

Compilation resolves names, checks that every input has exactly one wire
(an unwired input with a default reads a constant the schedule adds), and
sorts the blocks once by direct feedthrough, rejecting algebraic loops.
"""
from __future__ import annotations

from dataclasses import dataclass

from .block import Block
from .vectors import resolve_widths
from ..errors import DiagramError, Loc, did_you_mean, shorten

__all__ = ["Wire", "split_port", "Diagram", "DefaultInput", "Schedule", "with_aliases"]


@dataclass(frozen=True)
class Wire:
    """A wire from ``src`` (block, output port) to ``dst`` (block, input port)."""
    src: tuple[str, str]
    dst: tuple[str, str]
    loc: Loc | None = None

    def __str__(self) -> str:
        return f"{self.src[0]}.{self.src[1]} -> {self.dst[0]}.{self.dst[1]}"


def split_port(ref: str, loc: Loc | None = None) -> tuple[str, str]:
    """``"block.port"`` as ``("block", "port")``."""
    block, dot, port = ref.strip().rpartition(".")
    if not dot or not block or not port:
        raise DiagramError(f"'{shorten(ref)}' is not a port reference: write BLOCK.PORT, e.g. "
                           "plant.z", loc)
    return block, port


class Diagram:
    """Blocks and wires, built in code or loaded from YAML.

    Examples
    --------
    >>> d = Diagram()
    >>> d.add(Constant("c", value=2.0)); d.add(Gain("g", k=3.0))
    >>> d.connect("c.y", "g.u")
    """

    def __init__(self, name: str = "diagram"):
        self.name = name
        self.blocks: dict[str, Block] = {}
        self.wires: list[Wire] = []
        self.block_locs: dict[str, Loc] = {}
        #: flattened subsystems by path: their interface (blocks.core.load.subsystems.Ports)
        self.subsystems: dict[str, object] = {}
        #: other names of signals, e.g. a subsystem's ports: ``speed.u`` -> ``speed.sat.y``
        self.aliases: dict[str, str] = {}
        #: the wires as written that carry vectors (blocks.core.model.vectors.VectorWire)
        self.vector_wires: list = []
        #: the named parameters' values in scope of each level, by block-name prefix
        #: ("" the top level, "auto." a subsystem's; set by the loader)
        self.parameters: dict[str, dict] = {}

    def signal(self, name: str) -> str:
        """The signal ``name`` stands for: an alias's target, else ``name`` itself."""
        return self.aliases.get(name.strip(), name) if isinstance(name, str) else name

    def signal_names(self) -> list[str]:
        """Every output port's ``block.port`` (a vector's elements ``block.port[i]``),
        then the aliases."""
        ports = [f"{b.name}.{p.name}" for b in self.blocks.values() for p in b.outputs]
        return ports + [a for a in self.aliases if a not in ports]

    def add(self, block: Block, loc: Loc | None = None) -> Block:
        if block.name in self.blocks:
            raise DiagramError(f"two blocks are named '{block.name}'", loc)
        # a block inside a subsystem is named by its path, e.g. auto.ctrl
        if not all(part.isidentifier() for part in block.name.split(".")):
            raise DiagramError(f"block name '{block.name}' must be an identifier "
                               "(letters, digits and _; not starting with a digit)", loc)
        self.blocks[block.name] = block
        if loc is not None:
            self.block_locs[block.name] = loc
        return block

    def connect(self, src: str, dst: str, loc: Loc | None = None) -> None:
        """Wire output port ``src`` ("block.port") to input port ``dst``."""
        self.wires.append(Wire(split_port(src, loc), split_port(dst, loc), loc))

    def compile(self) -> "Schedule":
        """The schedule, after the widths of vector ports are settled (see
        :mod:`blocks.core.model.vectors`: then every wire is scalar)."""
        resolve_widths(self)
        return Schedule(self)


def with_aliases(signals: dict, aliases: dict) -> dict:
    """``signals`` plus one entry per alias whose target it holds (the same arrays)."""
    out = dict(signals)
    out.update({a: signals[t] for a, t in aliases.items() if t in signals and a not in signals})
    return out


class DefaultInput(Block):
    """The constant feeding an unwired input that has a default (added by the schedule).

    It is named ``BLOCK.PORT`` (a name no diagram block can have) and its
    one output ``default`` gives the signal ``BLOCK.PORT.default``.
    """
    type_name = "default_input"
    is_constant = True

    def __init__(self, name: str, value: float):
        self.value = float(value)
        super().__init__(name)

    def setup(self) -> None:
        self.declare_output("default", feedthrough=False)

    def output(self, t, x, u) -> tuple:
        return (self.value,)


class Schedule:
    """A compiled diagram: signals, the input map and one evaluation order.

    Attributes
    ----------
    blocks : list of Block, in the order they were added, then one
        :class:`DefaultInput` per unwired input that has a default.
    n_diagram_blocks : the number of the diagram's own blocks (the first ones).
    defaults : signal indices of the :class:`DefaultInput` outputs.
    signal_names : list of "block.port", one per output port.
    signal_of : dict (block index, output index) -> signal index.
    input_signals : per block, the tuple of signal indices feeding its inputs.
    order : block indices in evaluation order (feedthrough respected).
    state_offset : per block, the index of its first continuous state.
    """

    def __init__(self, diagram: Diagram):
        self.diagram = diagram
        self.blocks = list(diagram.blocks.values())
        index = {b.name: i for i, b in enumerate(self.blocks)}
        self.signal_names: list[str] = []
        self.signal_of: dict[tuple[int, int], int] = {}
        for bi, block in enumerate(self.blocks):
            for oi, port in enumerate(block.outputs):
                self.signal_of[(bi, oi)] = len(self.signal_names)
                self.signal_names.append(f"{block.name}.{port.name}")
        self._producers = {s: key for key, s in self.signal_of.items()}
        sources: list[list[int | None]] = [[None] * len(b.inputs) for b in self.blocks]
        wire_at: dict[tuple[int, int], Wire] = {}
        for wire in diagram.wires:
            sb, so = self._resolve(wire, wire.src, index, "output")
            db, di = self._resolve(wire, wire.dst, index, "input")
            if sources[db][di] is not None:
                first = wire_at[(db, di)]
                raise DiagramError(
                    f"input '{wire.dst[0]}.{wire.dst[1]}' has two wires ({first} and {wire}); "
                    "an input takes exactly one: add a sum block to combine signals", wire.loc)
            sources[db][di] = self.signal_of[(sb, so)]
            wire_at[(db, di)] = wire
        self.n_diagram_blocks = len(self.blocks)
        self.defaults: list[int] = []
        for bi, block in enumerate(self.blocks[:self.n_diagram_blocks]):
            for ii, src in enumerate(sources[bi]):
                port = block.inputs[ii]
                if src is None and port.default is not None:
                    self.signal_of[(len(self.blocks), 0)] = len(self.signal_names)
                    self.defaults.append(len(self.signal_names))
                    self._producers[len(self.signal_names)] = (len(self.blocks), 0)
                    self.signal_names.append(f"{block.name}.{port.name}.default")
                    self.blocks.append(DefaultInput(f"{block.name}.{port.name}", port.default))
                    sources.append([])
                    sources[bi][ii] = self.defaults[-1]
        for bi, block in enumerate(self.blocks):
            for ii, src in enumerate(sources[bi]):
                if src is None:
                    raise DiagramError(
                        f"input '{block.name}.{block.inputs[ii].name}' is not connected: "
                        f"add a wire such as 'SOURCE.PORT -> {block.name}.{block.inputs[ii].name}'",
                        diagram.block_locs.get(block.name))
        self.input_signals = [tuple(s) for s in sources]  # type: ignore[arg-type]
        self.wire_at = wire_at
        self.state_offset = []
        n = 0
        for block in self.blocks:
            self.state_offset.append(n)
            n += len(block.continuous.names)
        self.n_states = n
        self.state_names = [f"{b.name}.{s}" for b in self.blocks for s in b.continuous.names]
        self.order = self._sort()

    def _resolve(self, wire: Wire, ref: tuple[str, str], index, kind: str) -> tuple[int, int]:
        name, port = ref
        if name not in index:
            raise DiagramError(f"wire '{wire}': no block named '{name}'"
                               f"{did_you_mean(name, index)}", wire.loc)
        block = self.blocks[index[name]]
        ports = block.outputs if kind == "output" else block.inputs
        names = [p.name for p in ports]
        if port not in names:
            if kind == "output" and port in getattr(block, "output_groups", {}):
                # a whole vector port stays so only when the wire's other end is wrong
                self._resolve(wire, wire.dst, index, "input")
            other = block.inputs if kind == "output" else block.outputs
            hint = (f"; '{port}' is an {'input' if kind == 'output' else 'output'}, "
                    f"wires go from an output to an input" if port in [p.name for p in other]
                    else did_you_mean(port, {*names, *getattr(block, f"{kind}_groups", ())})
                    if names else f"; it has no {kind}s")
            explain = getattr(block, "missing_port_hint", None)
            note = explain(kind, port) if callable(explain) else None
            if note:
                hint = f": {note}"
            raise DiagramError(f"wire '{wire}': block '{name}' ({block.type_name}) has no "
                               f"{kind} port '{port}'{hint}", wire.loc)
        return index[name], names.index(port)

    def producer(self, signal: int) -> tuple[int, int]:
        """(block index, output index) of a signal."""
        return self._producers[signal]

    def _sort(self) -> list[int]:
        """Topological order over feedthrough edges; an algebraic loop is an error."""
        n = len(self.blocks)
        deps: list[list[tuple[int, int]]] = []  # per block: (source block, input index)
        for bi, block in enumerate(self.blocks):
            ft = block.feedthrough_inputs()
            deps.append([(self.producer(self.input_signals[bi][ii])[0], ii) for ii in sorted(ft)])
        order: list[int] = []
        state = [0] * n  # 0 new, 1 on the walk, 2 done
        # Depth-first post-order with an explicit stack (a chain of 100,000
        # feedthrough blocks must not exhaust Python's recursion limit).
        for root in range(n):
            if state[root]:
                continue
            state[root] = 1
            stack = [[root, 0]]  # (block, index of its next dependency)
            path: list[tuple[int, int]] = []  # (block, input index) edges walked
            while stack:
                top = stack[-1]
                b, i = top
                if i < len(deps[b]):
                    top[1] += 1
                    src, ii = deps[b][i]
                    if state[src] == 1:
                        raise DiagramError(self._loop_message(path + [(b, ii)], src),
                                           self.wire_at[(b, ii)].loc)
                    if state[src] == 0:
                        state[src] = 1
                        path.append((b, ii))
                        stack.append([src, 0])
                else:
                    stack.pop()
                    state[b] = 2
                    order.append(b)
                    if path:
                        path.pop()
        return order

    def _loop_message(self, path: list[tuple[int, int]], start: int) -> str:
        # path holds (block, input index) pairs walked backwards along feedthrough.
        names = [bi for bi, _ in path]
        cut = names.index(start) if start in names else 0
        loop = path[cut:]
        parts = []
        for bi, ii in reversed(loop):
            wire = self.wire_at[(bi, ii)]
            parts.append(str(wire))
        blocks = sorted({self.blocks[bi].name for bi, _ in loop})
        return ("algebraic loop: " + "; ".join(parts) + f" (blocks {', '.join(blocks)}). "
                "Every block on it passes its input straight to its output; break the loop "
                "with a block that has state, e.g. a unit_delay, integrator or transfer_fcn")

"""A layered (Sugiyama-style) layout of a block diagram, with orthogonal wires.

Steps: feedback edges are the back edges of a depth-first search from the
sources (so a loop's return wire is the one that goes back); blocks get
layers by the longest forward path; a few barycentre sweeps order each
layer; boxes are sized by their text and stacked per layer. A wire between
neighbouring layers runs in the channel between them; a wire that skips
layers runs along a lane above the boxes, and a feedback wire along a lane
below them, back to the left of its target: feedback visibly runs back.
All lengths are in pixels.
"""
from __future__ import annotations

from dataclasses import dataclass, field

CHAR_W = 7.2  # width of one character of the 12 px font
PORT_H = 18.0  # vertical space per port
MARGIN = 30.0
LAYER_GAP = 70.0  # horizontal gap between layers (the wire channel)
ROW_GAP = 30.0  # vertical gap between boxes of one layer
LANE_GAP = 14.0  # between lanes of long wires
HEAD, FOOT = 22.0, 20.0  # room for the name above the ports and the type below


@dataclass
class Node:
    """A box: its name, type, ports and (after layout) position and size."""
    name: str
    kind: str
    inputs: list[str]
    outputs: list[str]
    layer: int = 0
    x: float = 0.0
    y: float = 0.0
    w: float = 0.0
    h: float = 0.0

    def _port_y(self, i: int, n: int) -> float:
        # ports share the band between the name (top) and the type (bottom)
        return self.y + HEAD + (self.h - HEAD - FOOT) * (i + 0.5) / n

    def in_port(self, port: str) -> tuple[float, float]:
        return self.x, self._port_y(self.inputs.index(port), len(self.inputs))

    def out_port(self, port: str) -> tuple[float, float]:
        return self.x + self.w, self._port_y(self.outputs.index(port), len(self.outputs))


@dataclass
class Edge:
    """A wire from ``src.sport`` to ``dst.dport``; ``points`` is its polyline."""
    src: str
    sport: str
    dst: str
    dport: str
    feedback: bool = False
    points: list[tuple[float, float]] = field(default_factory=list)


@dataclass
class Layout:
    nodes: dict[str, Node]
    edges: list[Edge]
    width: float
    height: float


def _feedback_edges(names: list[str], succ: dict[str, list[str]], sources: list[str]) -> set:
    """Back edges of a DFS started from the sources (then from any unvisited block)."""
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    back = set()
    for root in sources + names:
        if root in state:
            continue
        stack = [(root, iter(succ[root]))]
        state[root] = 1
        while stack:
            node, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                state[node] = 2
                stack.pop()
            elif state.get(nxt) == 1:
                back.add((node, nxt))
            elif nxt not in state:
                state[nxt] = 1
                stack.append((nxt, iter(succ[nxt])))
    return back


def _order(layers: list[list[str]], preds: dict, succs: dict, sweeps: int = 4) -> None:
    """Barycentre heuristic, alternating downward and upward sweeps (in place)."""
    def pos_in(layer):
        return {n: i for i, n in enumerate(layer)}
    for k in range(sweeps):
        rng = range(1, len(layers)) if k % 2 == 0 else range(len(layers) - 2, -1, -1)
        for li in rng:
            ref = pos_in(layers[li - 1] if k % 2 == 0 else layers[li + 1])
            nbrs = preds if k % 2 == 0 else succs
            current = pos_in(layers[li])

            def key(n):
                near = [ref[m] for m in nbrs[n] if m in ref]
                return (sum(near) / len(near)) if near else current[n]
            layers[li].sort(key=key)


def layout(nodes: list[Node], edges: list[Edge]) -> Layout:
    """Place ``nodes`` and route ``edges`` (see the module docstring)."""
    by_name = {n.name: n for n in nodes}
    names = [n.name for n in nodes]
    succ: dict[str, list[str]] = {n: [] for n in names}
    for e in edges:
        if e.dst not in succ[e.src]:
            succ[e.src].append(e.dst)
    sources = [n.name for n in nodes if not n.inputs]
    back = _feedback_edges(names, succ, sources)
    for e in edges:
        e.feedback = (e.src, e.dst) in back or e.src == e.dst
    fwd = {n: [m for m in succ[n] if (n, m) not in back and m != n] for n in names}
    # longest-path layering over the forward (acyclic) edges, in topological order
    indeg = {n: 0 for n in names}
    for n in names:
        for m in fwd[n]:
            indeg[m] += 1
    ready = [n for n in names if indeg[n] == 0]
    layer = {n: 0 for n in names}
    while ready:
        n = ready.pop(0)
        for m in fwd[n]:
            layer[m] = max(layer[m], layer[n] + 1)
            indeg[m] -= 1
            if indeg[m] == 0:
                ready.append(m)
    # a source sits just before its first consumer, not far to the left
    for n in sources:
        if fwd[n]:
            layer[n] = max(layer[n], min(layer[m] for m in fwd[n]) - 1)
    count = max(layer.values(), default=0) + 1
    layers: list[list[str]] = [[] for _ in range(count)]
    for n in names:
        layers[layer[n]].append(n)
    preds = {n: [m for m in names if n in fwd[m]] for n in names}
    _order(layers, preds, fwd)
    # sizes and positions
    for node in nodes:
        node.layer = layer[node.name]
        text = max([len(node.name), len(node.kind) + 2] +
                   [len(a) + len(b) + 3 for a, b in zip(node.inputs + [""] * 9,
                                                         node.outputs + [""] * 9)])
        node.w = max(70.0, CHAR_W * text + 16)
        node.h = HEAD + FOOT + PORT_H * max(len(node.inputs), len(node.outputs), 1)
    x = MARGIN
    long_fwd = [e for e in edges if not e.feedback and layer[e.dst] - layer[e.src] != 1]
    top = MARGIN + LANE_GAP * len(long_fwd)
    bottom = top
    for col in layers:
        y = top
        for name in col:
            node = by_name[name]
            node.x, node.y = x, y
            y += node.h + ROW_GAP
        bottom = max(bottom, y - ROW_GAP)
        x += max((by_name[n].w for n in col), default=0.0) + LAYER_GAP
    width = x - LAYER_GAP + MARGIN
    _route(edges, by_name, layer, top, bottom)
    feedback_lanes = sum(e.feedback for e in edges)
    height = bottom + LANE_GAP * (feedback_lanes + 1) + MARGIN
    width = max([width] + [p[0] + MARGIN for e in edges for p in e.points])
    return Layout(by_name, edges, width, height)


def _route(edges, nodes, layer, top, bottom) -> None:
    over = under = 0
    channel: dict[int, int] = {}
    for e in edges:
        s, d = nodes[e.src], nodes[e.dst]
        x0, y0 = s.out_port(e.sport)
        x1, y1 = d.in_port(e.dport)
        if e.feedback:
            under += 1
            lane = bottom + LANE_GAP * under
            out_x = x0 + 10 + 4 * under
            in_x = x1 - 10 - 4 * under
            e.points = [(x0, y0), (out_x, y0), (out_x, lane), (in_x, lane), (in_x, y1), (x1, y1)]
        elif layer[e.dst] - layer[e.src] == 1:
            k = channel.get(layer[e.src], 0)
            channel[layer[e.src]] = k + 1
            mid = x1 - LAYER_GAP / 2 + (k % 5 - 2) * 6
            e.points = [(x0, y0), (mid, y0), (mid, y1), (x1, y1)]
        else:
            over += 1
            lane = top - LANE_GAP * over
            out_x = x0 + 10 + 4 * over
            in_x = x1 - 10 - 4 * over
            e.points = [(x0, y0), (out_x, y0), (out_x, lane), (in_x, lane), (in_x, y1), (x1, y1)]


def overlaps(lay: Layout) -> list[tuple[str, str]]:
    """Pairs of boxes that overlap (touching edges do not count)."""
    boxes = list(lay.nodes.values())
    out = []
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            if a.x < b.x + b.w and b.x < a.x + a.w and a.y < b.y + b.h and b.y < a.y + a.h:
                out.append((a.name, b.name))
    return out

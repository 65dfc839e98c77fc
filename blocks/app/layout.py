"""A layered (Sugiyama-style) layout of a block diagram, with orthogonal wires.

Steps:

1. feedback edges are the back edges of a depth-first search from the
   sources (so a loop's return wire is the one that goes back);
2. blocks get layers by the longest forward path (a source sits just before
   its first consumer);
3. barycentre sweeps order each layer, keeping the order with the fewest
   crossings between neighbouring layers;
4. the layers (columns) are wrapped into rows when one row would be wider
   than 3:1, as many as bring the picture nearest 3:2 (a long cascade
   becomes a few rows, not one strip); the blocks of a subsystem stay next
   to each other in their column, so that its frame holds only them.

Every wire is routed on its own tracks: each vertical run has its own slot in
the channel between two columns, each horizontal run its own lane in the gap
between rows. A wire between neighbouring columns runs in their channel; one
that skips columns along a lane above its row; a feedback wire along a lane
below its row, back to the left of its target (feedback visibly runs back);
a wire to another row leaves along a lane below its row and, unless that row
is the next one, climbs or descends in a corridor at the side. All lengths
are in pixels; y grows downwards.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

CHAR_W = 7.2  # width of one character of the 12 px font
PORT_H = 18.0  # vertical space per port
MARGIN = 30.0
LAYER_GAP = 70.0  # the least horizontal gap between columns (a wire channel)
SLOT = 7.0  # between vertical runs in one channel
ROW_GAP = 30.0  # vertical gap between boxes of one column
LANE_GAP = 12.0  # between horizontal lanes of a gap (and corridors)
HEAD, FOOT = 22.0, 20.0  # room for the name above the ports and the type below
ASPECT = 1.5  # the width:height the row wrapping aims at...
WIDEST = 3.0  # ...once a picture is wider than this (fewer rows are kept if they fit)
MIN_ROW = 3  # columns in a row at the least (a short chain stays one row)


@dataclass
class Node:
    """A box: its name, type, ports and (after layout) position and size."""
    name: str
    kind: str
    inputs: list[str]
    outputs: list[str]
    layer: int = 0
    row: int = 0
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
    """Placed boxes and routed wires; ``rows`` is the number of rows of columns."""
    nodes: dict[str, Node]
    edges: list[Edge]
    width: float
    height: float
    rows: int = 1

    def shift(self, dx: float, dy: float) -> None:
        """Move everything by (dx, dy) (the size grows to keep the origin's margin)."""
        for n in self.nodes.values():
            n.x, n.y = n.x + dx, n.y + dy
        for e in self.edges:
            e.points = [(x + dx, y + dy) for x, y in e.points]
        self.width, self.height = self.width + dx, self.height + dy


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


def crossings(layers: list[list[str]], succs: dict) -> int:
    """Crossings of the edges between neighbouring layers (edges that skip layers not counted)."""
    total = 0
    for upper, lower in zip(layers, layers[1:]):
        pos = {n: i for i, n in enumerate(lower)}
        pairs = [(i, pos[m]) for i, n in enumerate(upper) for m in succs[n] if m in pos]
        total += sum(1 for a, (i, j) in enumerate(pairs) for k, l in pairs[a + 1:]
                     if (i - k) * (j - l) < 0)
    return total


def _order(layers: list[list[str]], preds: dict, succs: dict, sweeps: int = 12) -> None:
    """Barycentre sweeps, alternating down and up; keeps the best order found (in place)."""
    def pos_in(layer):
        return {n: i for i, n in enumerate(layer)}
    best, fewest = [list(c) for c in layers], crossings(layers, succs)
    for k in range(sweeps):
        if not fewest:
            break
        down = k % 2 == 0
        for li in (range(1, len(layers)) if down else range(len(layers) - 2, -1, -1)):
            ref = pos_in(layers[li - 1] if down else layers[li + 1])
            nbrs = preds if down else succs
            current = pos_in(layers[li])

            def key(n):
                near = [ref[m] for m in nbrs[n] if m in ref]
                return (sum(near) / len(near)) if near else current[n]
            layers[li].sort(key=key)
        count = crossings(layers, succs)
        if count < fewest:
            best, fewest = [list(c) for c in layers], count
    layers[:] = [_grouped(c) for c in best]


def _grouped(layer: list[str]) -> list[str]:
    """``layer`` with the blocks of one subsystem (``SUB.BLOCK``) next to each other, at the
    mean place of its blocks (nested ones likewise), so that its frame holds only them."""
    place: dict[str, list[int]] = {}
    for i, n in enumerate(layer):
        parts = n.split(".")
        for k in range(1, len(parts)):
            place.setdefault(".".join(parts[:k]), []).append(i)

    def key(item):
        i, n = item
        parts = n.split(".")
        chain = [".".join(parts[:k]) for k in range(1, len(parts))]
        return tuple(sum(place[p]) / len(place[p]) for p in chain) + (i,)
    return [n for _, n in sorted(enumerate(layer), key=key)]


def _layers(nodes: list[Node], edges: list[Edge]) -> tuple[list[list[str]], dict]:
    """Mark feedback edges; the ordered layers and each block's layer."""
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
    for n in sources:  # a source sits just before its first consumer, not far to the left
        if fwd[n]:
            layer[n] = max(layer[n], min(layer[m] for m in fwd[n]) - 1)
    layers: list[list[str]] = [[] for _ in range(max(layer.values(), default=0) + 1)]
    for n in names:
        layers[layer[n]].append(n)
    preds = {n: [m for m in names if n in fwd[m]] for n in names}
    _order(layers, preds, fwd)
    return layers, layer


def _size(node: Node) -> None:
    text = max([len(node.name), len(node.kind) + 2] +
               [len(a) + len(b) + 3 for a, b in zip(node.inputs + [""] * 99,
                                                     node.outputs + [""] * 99)])
    node.w = max(70.0, CHAR_W * text + 16)
    node.h = HEAD + FOOT + PORT_H * max(len(node.inputs), len(node.outputs), 1)


class _Tracks:
    """Which slots, lanes and corridors each wire takes, for one wrapping into rows."""

    def __init__(self, edges, row, col):
        self.slots: dict[tuple[int, int], list] = {}   # (row, channel) -> [(edge, end)]
        self.upper: dict[int, list] = {}   # gap -> lanes of the row above it (top down)
        self.lower: dict[int, list] = {}   # gap -> lanes of the row below it (bottom up)
        self.right: list = []
        self.left: list = []
        self.kind = {}

        def span(e):
            return abs(col[e.dst] - col[e.src]) + abs(row[e.dst] - row[e.src]) * 100
        for e in sorted(edges, key=span):
            rs, rd, cs, cd = row[e.src], row[e.dst], col[e.src], col[e.dst]
            self.slots.setdefault((rs, cs + 1), []).append((id(e), "out"))
            if rs == rd and not e.feedback and cd - cs == 1:
                self.kind[id(e)] = "next"
                continue
            self.slots.setdefault((rd, cd), []).append((id(e), "in"))
            if rs == rd and not e.feedback and cd > cs:
                self.kind[id(e)] = "over"
                self.lower.setdefault(rs - 1, []).append((id(e), "in"))
            elif rs == rd:
                self.kind[id(e)] = "under"
                self.upper.setdefault(rs, []).append((id(e), "out"))
            else:
                self.upper.setdefault(rs, []).append((id(e), "out"))
                if rd == rs + 1:
                    self.kind[id(e)] = "down"
                else:
                    self.kind[id(e)] = "side"
                    (self.right if rd > rs else self.left).append((id(e), "side"))
                    self.lower.setdefault(rd - 1, []).append((id(e), "in"))

    def lanes(self, gap: int) -> int:
        return len(self.upper.get(gap, [])) + len(self.lower.get(gap, []))


def _place(nodes, layers, n_rows: int, edges) -> Layout:
    """Place the columns in ``n_rows`` rows (of as even lengths as can be) and route the wires."""
    by_name = {n.name: n for n in nodes}
    row_of = [li * n_rows // len(layers) for li in range(len(layers))]
    first = {r: row_of.index(r) for r in reversed(row_of)}
    rows = [[c for li, c in enumerate(layers) if row_of[li] == r] for r in range(n_rows)]
    row = {n: row_of[li] for li, c in enumerate(layers) for n in c}
    col = {n: li - first[row_of[li]] for li, c in enumerate(layers) for n in c}
    tr = _Tracks(edges, row, col)
    left = MARGIN + LANE_GAP * len(tr.left)
    channel: dict[tuple[int, int], tuple[float, float]] = {}
    gap_y: dict[int, tuple[float, float]] = {}
    y = MARGIN
    right = 0.0
    for r, cols in enumerate(rows):
        n_lanes = tr.lanes(r - 1)
        h_gap = max(LANE_GAP * (n_lanes + 1), ROW_GAP * 1.5) if r else LANE_GAP * n_lanes
        gap_y[r - 1] = (y, y + h_gap)
        y += h_gap
        x = left
        heights = [sum(by_name[n].h for n in c) + ROW_GAP * (len(c) - 1) for c in cols]
        row_h = max(heights)
        for c, names in enumerate(cols + [[]]):
            n_slots = len(tr.slots.get((r, c), []))
            edge = c == 0 or c == len(cols)
            width = (SLOT * (n_slots + 1) if edge else
                     max(LAYER_GAP, SLOT * (n_slots + 1)))
            channel[(r, c)] = (x, x + width)
            x += width
            if not names:
                continue
            cy = y + (row_h - heights[c]) / 2
            for name in names:
                node = by_name[name]
                node.x, node.y, node.row = x, cy, r
                cy += node.h + ROW_GAP
            x += max(by_name[n].w for n in names)
        right = max(right, x)
        y += row_h
    last = len(rows) - 1
    gap_y[last] = (y, y + LANE_GAP * (tr.lanes(last) + 1))
    y = gap_y[last][1]
    _route(edges, by_name, tr, channel, gap_y, (left, right), row, col)
    width = right + LANE_GAP * len(tr.right) + MARGIN
    return Layout(by_name, edges, width, y + MARGIN, len(rows))


def _route(edges, nodes, tr: _Tracks, channel, gap_y, sides, row, col) -> None:
    def slot(r, c, key):
        # wires leaving the column on the left first; those arriving at the column on the
        # right in reverse, so that a wire on an inner lane turns nearer its box (nested)
        taken = [k for k in tr.slots[(r, c)] if k[1] == "out"]
        taken += [k for k in reversed(tr.slots[(r, c)]) if k[1] == "in"]
        x0, x1 = channel[(r, c)]
        return x0 + (x1 - x0) * (taken.index(key) + 1) / (len(taken) + 1)

    def lane(gap, key):
        upper, lower = tr.upper.get(gap, []), tr.lower.get(gap, [])
        y0, y1 = gap_y[gap]
        if key in upper:
            return y0 + LANE_GAP * (upper.index(key) + 1)
        return y1 - LANE_GAP * (lower.index(key) + 1)

    for e in edges:
        k = id(e)
        s, d = nodes[e.src], nodes[e.dst]
        (x0, y0), (x1, y1) = s.out_port(e.sport), d.in_port(e.dport)
        rs, rd = row[e.src], row[e.dst]
        out_x = slot(rs, col[e.src] + 1, (k, "out"))
        kind = tr.kind[k]
        if kind == "next":
            e.points = [(x0, y0), (out_x, y0), (out_x, y1), (x1, y1)]
            continue
        in_x = slot(rd, col[e.dst], (k, "in"))
        if kind == "over":
            ly = lane(rs - 1, (k, "in"))
            mid = [(out_x, ly), (in_x, ly)]
        elif kind in ("under", "down"):
            ly = lane(rs, (k, "out"))
            mid = [(out_x, ly), (in_x, ly)]
        else:
            side = tr.right if rd > rs else tr.left
            i = side.index((k, "side"))
            sx = sides[1] + LANE_GAP * (i + 1) if rd > rs else sides[0] - LANE_GAP * (i + 1)
            ly, ay = lane(rs, (k, "out")), lane(rd - 1, (k, "in"))
            mid = [(out_x, ly), (sx, ly), (sx, ay), (in_x, ay)]
        e.points = [(x0, y0)] + mid[:1] + mid[1:] + [(in_x, y1), (x1, y1)]
        e.points.insert(1, (out_x, y0))


def layout(nodes: list[Node], edges: list[Edge]) -> Layout:
    """Place ``nodes`` and route ``edges`` (see the module docstring)."""
    layers, layer = _layers(nodes, edges)
    for node in nodes:
        node.layer = layer[node.name]
        _size(node)
    best = None
    for n_rows in range(1, max(1, len(layers) // MIN_ROW) + 1):
        lay = _place(nodes, layers, n_rows, edges)
        miss = abs(math.log(lay.width / lay.height / ASPECT))
        if best is None or miss < best[0]:
            best = (miss, n_rows)
        if lay.width <= WIDEST * lay.height:
            break  # wide enough: more rows only make it taller
    return _place(nodes, layers, best[1], edges)


def overlaps(lay: Layout) -> list[tuple[str, str]]:
    """Pairs of boxes that overlap (touching edges do not count)."""
    boxes = list(lay.nodes.values())
    out = []
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            if a.x < b.x + b.w and b.x < a.x + a.w and a.y < b.y + b.h and b.y < a.y + a.h:
                out.append((a.name, b.name))
    return out

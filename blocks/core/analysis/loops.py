"""Feedback loops of a diagram: the strongly connected parts of its block graph.

A feedback loop is a set of blocks each reachable from every other along
wires (Tarjan's strongly connected components with more than one block, or a
block wired to itself). :func:`loop_path` spells one cycle of a loop as wires,
the way messages name it.
"""
from __future__ import annotations

from ..model.diagram import Diagram

__all__ = ["successors", "components", "feedback_loops", "loop_of", "loop_path",
           "frozen_cut"]


def successors(diagram: Diagram) -> dict[str, list[str]]:
    """Block name -> the blocks its outputs are wired to (in wire order, no repeats)."""
    out: dict[str, list[str]] = {name: [] for name in diagram.blocks}
    for w in diagram.wires:
        if w.src[0] in out and w.dst[0] not in out[w.src[0]]:
            out[w.src[0]].append(w.dst[0])
    return out


def components(diagram: Diagram) -> list[list[str]]:
    """Strongly connected components of the block graph, in diagram order each."""
    succ = successors(diagram)
    order = {name: i for i, name in enumerate(diagram.blocks)}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in diagram.blocks:
        if root in index:
            continue
        # iterative Tarjan: (node, iterator over successors)
        work = [(root, iter(succ[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, it = work[-1]
            nxt = next(it, None)
            if nxt is None:
                work.pop()
                if work:
                    parent = work[-1][0]
                    low[parent] = min(low[parent], low[node])
                if low[node] == index[node]:
                    comp = []
                    while True:
                        b = stack.pop()
                        on_stack.discard(b)
                        comp.append(b)
                        if b == node:
                            break
                    found.append(sorted(comp, key=order.get))
            elif nxt not in index:
                index[nxt] = low[nxt] = len(index)
                stack.append(nxt)
                on_stack.add(nxt)
                work.append((nxt, iter(succ[nxt])))
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
    return sorted(found, key=lambda c: order[c[0]])


def feedback_loops(diagram: Diagram) -> list[list[str]]:
    """The components that are feedback loops (more than one block, or a self-wire)."""
    succ = successors(diagram)
    return [c for c in components(diagram) if len(c) > 1 or c[0] in succ[c[0]]]


def loop_of(diagram: Diagram, block: str) -> list[str] | None:
    """The feedback loop that contains ``block``, or None."""
    return next((c for c in feedback_loops(diagram) if block in c), None)


def loop_path(diagram: Diagram, loop: list[str], start: str | None = None) -> str:
    """One cycle of ``loop`` from ``start`` (default its first block) as
    ``a.y -> b.u, b.y -> c.u, c.y -> a.u``: the shortest way back to ``start``."""
    members = set(loop)
    start = start or loop[0]
    wires = [w for w in diagram.wires if w.src[0] in members and w.dst[0] in members]
    # breadth-first search for the shortest cycle through start
    prev: dict[str, object] = {}
    frontier = [start]
    while frontier:
        nxt = []
        for b in frontier:
            for w in wires:
                if w.src[0] != b:
                    continue
                if w.dst[0] == start:
                    path = [w]
                    node = b
                    while node != start:
                        path.append(prev[node])
                        node = prev[node].src[0]
                    return ", ".join(str(x) for x in reversed(path))
                if w.dst[0] not in prev:
                    prev[w.dst[0]] = w
                    nxt.append(w.dst[0])
        frontier = nxt
    return " -> ".join(loop)


def frozen_cut(diagram: Diagram, loop: list[str]) -> list[str]:
    """The discrete blocks without direct feedthrough (a unit delay) that cut every
    cycle of ``loop`` in the frozen-gain picture (their output held at its initial
    value), or [] when a cycle remains without them."""
    members = set(loop)
    cut = [b for b in loop if diagram.blocks[b].is_discrete
           and not any(p.feedthrough for p in diagram.blocks[b].outputs)]
    if not cut:
        return []
    succ: dict[str, set[str]] = {b: set() for b in loop}
    for w in diagram.wires:
        if w.src[0] in members and w.dst[0] in members and w.src[0] not in cut:
            succ[w.src[0]].add(w.dst[0])
    # a cycle remains iff a depth-first search finds a back edge
    state: dict[str, int] = {}

    def cyclic(node: str) -> bool:
        state[node] = 1
        for nxt in succ[node]:
            if state.get(nxt) == 1 or (nxt not in state and cyclic(nxt)):
                return True
        state[node] = 2
        return False

    return [] if any(b not in state and cyclic(b) for b in loop) else cut

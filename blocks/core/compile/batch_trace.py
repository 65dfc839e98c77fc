"""A discrete block's ``output`` and ``update`` as numpy lines of a batch loop.

A block without expressions is called in a batch loop as a method, and its
Python (attribute look-ups, argument tuples, a cache of its last call) costs
about as much as its array arithmetic. Its code is traced instead, as the
C backend traces it (:mod:`blocks.core.compile.trace`: the same code on symbols, a
hash-consed graph), and each operation of the graph becomes one line of the
loop, computing what the block's code computes on the arrays, in the same
order, so with the same bits. The update is computed with the outputs (a
discrete block's update reads the inputs and state of its sample hit, as
its outputs do), so what both compute is computed once.

Only blocks whose every operation has a numpy form here are traced; the
others stay method calls. Tracing happens when the loop is generated;
:func:`fingerprint` tells whether a block's attributes are still those it
was traced with (``initialize`` may change them before a run).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .trace import BoundTrace, Graph, TraceError, python_only_reason

__all__ = ["FUNCTIONS", "Traced", "trace_discrete", "fingerprint"]

_INFIX = {"add": "+", "sub": "-", "mul": "*", "div": "/", "pow": "**", "lt": "<",
          "le": "<=", "gt": ">", "ge": ">=", "eq": "==", "ne": "!="}
#: graph operation -> name of the loop's function (bound in make from ops)
FUNCTIONS = {"abs": "F_abs", "sin": "F_sin", "cos": "F_cos", "asin": "F_asin",
             "tan": "F_tan", "tanh": "F_tanh", "exp": "F_exp", "sqrt": "F_sqrt",
             "floor": "F_floor", "sign": "F_sign", "clip": "F_clip", "where": "F_where",
             "minimum": "F_minimum", "maximum": "F_maximum", "isfinite": "isfinite",
             "interp": "F_interp"}


@dataclass
class Traced:
    """The lines of a block's sample hit and the expressions of its results."""
    lines: list[str]
    outputs: list[str]
    update: list[str]
    values: dict = field(default_factory=dict)


def trace_discrete(block, b: int, lanes: int, inputs: list[str], states: list[str],
                   values: dict) -> Traced | None:
    """``block`` (index ``b``) traced with the loop's variable names, or None.

    ``inputs``/``states`` name the loop variables of its inputs and state entries;
    tables and per-variant parameters are added to ``values`` (``T{b}_i``, ``A{b}_i``).
    """
    if python_only_reason(block) is not None or not block.is_discrete:
        return None
    g = Graph(lanes)
    bound = BoundTrace(block)
    try:
        t = g.leaf("t")
        x = tuple(g.leaf(n) for n in states)
        u = tuple(g.leaf(n) for n in inputs)
        outs = bound.call("output", t, x, u)
        new = bound.call("update", t, x, u)
        if len(outs) != len(block.outputs) or len(new) != len(block.discrete.initial):
            return None
    except TraceError:
        return None
    finally:
        bound.restore()
    emit = _Emitter(g, f"b{b}_", values)
    try:
        out = [emit.expr(n) for n in outs]
        upd = [emit.expr(n) for n in new]
    except _NoForm:
        return None
    return Traced(emit.lines, out, upd)


class _NoForm(Exception):
    pass


class _Emitter:
    def __init__(self, graph: Graph, prefix: str, values: dict):
        self.g, self.prefix, self.values = graph, prefix, values
        self.lines: list[str] = []
        self.done: dict[int, str] = {}

    def _bind(self, kind: str, i: int, value) -> str:
        name = f"{kind}{self.prefix}{i}"
        self.values[name] = value
        return name

    def expr(self, node) -> str:
        stack = [(node, False)]
        while stack:
            n, ready = stack.pop()
            if id(n) in self.done:
                continue
            if n.op == "leaf":
                self.done[id(n)] = n.data
            elif n.op == "const":
                v = n.data[1]
                if not np.isfinite(v):
                    self.done[id(n)] = self._bind("N", len(self.done), np.float64(v))
                else:
                    self.done[id(n)] = f"({v!r})" if np.signbit(v) else repr(v)
            elif n.op == "lane":
                self.done[id(n)] = self._bind("A", n.data, self.g.lane_consts[n.data])
            elif not ready:
                stack.append((n, True))
                stack.extend((a, False) for a in n.args if id(a) not in self.done)
            else:
                self.done[id(n)] = self._line(n, [self.done[id(a)] for a in n.args])
        return self.done[id(node)]

    def _line(self, n, a: list[str]) -> str:
        op = n.op
        if op in _INFIX:
            text = f"{a[0]} {_INFIX[op]} {a[1]}"
        elif op == "neg":
            text = f"-{a[0]}"
        elif op == "interp":
            ix, ifp, _ = n.data
            xp = self._bind("T", ix, self.g.table_objects[ix])
            fp = self._bind("T", ifp, self.g.table_objects[ifp])
            text = f"F_interp({a[0]}, {xp}, {fp})"
        elif op in FUNCTIONS:
            text = f"{FUNCTIONS[op]}({', '.join(a)})"
        else:  # lookup (a per-run table), not: no numpy form here
            raise _NoForm(op)
        name = f"{self.prefix}{len(self.lines)}"
        self.lines.append(f"{name} = {text}")
        return name


def fingerprint(block) -> tuple:
    """A block's attributes: numbers and strings by value, small arrays by bytes, other
    objects by identity (what a traced block's lines were made from)."""
    items = []
    for k, v in vars(block).items():
        if v is None or isinstance(v, (bool, int, float, str)):
            items.append((k, v))
        elif isinstance(v, np.ndarray) and v.size <= 256:
            items.append((k, v.dtype.str, v.shape, v.tobytes()))
        else:
            items.append((k, id(v)))
    return tuple(items)

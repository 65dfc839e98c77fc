"""C statements from traced expression graphs (see :mod:`blocks.core.compile.trace`).

:class:`CEmitter` turns nodes into C expressions, writing one ``const``
temporary per operation the first time a node is needed and reusing it
afterwards (common subexpressions are shared because the graph is
hash-consed). Temporaries live in C block scopes: :meth:`CEmitter.push`
opens one (e.g. the body of ``if (sample hit)``) and :meth:`CEmitter.pop`
forgets what was computed inside it.

The C mirrors Python's float semantics: the same operations in the same
order on IEEE doubles, the same libm functions, no fused multiply-add
(compile with ``-ffp-contract=off``), ``clip``/``where``/``min``/``max`` as
the conditional expressions of :mod:`blocks.core.model.ops`. ``batch`` selects
numpy's semantics where they differ (NaN-propagating minimum/maximum,
``np.interp``'s formula).
"""
from __future__ import annotations

import math

from .trace import Sym

__all__ = ["PRELUDE", "literal", "CEmitter"]

_INFIX = {"add": "+", "sub": "-", "mul": "*", "div": "/", "lt": "<", "le": "<=",
          "gt": ">", "ge": ">=", "eq": "==", "ne": "!="}
_LIBM = {"sin": "sin", "cos": "cos", "asin": "asin", "tan": "tan", "tanh": "tanh", "exp": "exp",
         "sqrt": "sqrt", "abs": "fabs", "floor": "floor", "pow": "pow"}

#: Helpers the emitted expressions call (static functions in the C source).
PRELUDE = r"""
#include <math.h>
#include <stdint.h>

/* ops.interp on one float: Python's _interp_scalar, step for step */
static double dv_interp(double x, const double *xp, const double *fp, int64_t n) {
    if (x <= xp[0]) return fp[0];
    if (x >= xp[n - 1]) return fp[n - 1];
    if (x != x) return x;
    int64_t lo = 0, hi = n;
    while (lo < hi) { int64_t mid = (lo + hi) / 2; if (x < xp[mid]) hi = mid; else lo = mid + 1; }
    int64_t i = lo - 1;
    double x0 = xp[i];
    return fp[i] + (fp[i + 1] - fp[i]) * (x - x0) / (xp[i + 1] - x0);
}

/* np.interp's formula (batch runs) */
static double dv_interp_np(double x, const double *xp, const double *fp, int64_t n) {
    if (x != x) return x;
    if (x < xp[0]) return fp[0];
    if (x > xp[n - 1]) return fp[n - 1];
    if (x == xp[n - 1]) return fp[n - 1];
    int64_t lo = 0, hi = n;
    while (lo < hi) { int64_t mid = (lo + hi) / 2; if (x < xp[mid]) hi = mid; else lo = mid + 1; }
    int64_t j = lo - 1;
    double slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]);
    double r = slope * (x - xp[j]) + fp[j];
    if (r != r) {
        r = slope * (x - xp[j + 1]) + fp[j + 1];
        if (r != r && fp[j] == fp[j + 1]) r = fp[j];
    }
    return r;
}

static int64_t dv_row(double i, int64_t rows) {
    int64_t r = (int64_t)i;
    return r < 0 ? 0 : (r >= rows ? rows - 1 : r);
}
"""


def literal(value: float) -> str:
    """A C literal that parses to exactly ``value``."""
    if math.isnan(value):
        return "NAN"
    if math.isinf(value):
        return "INFINITY" if value > 0 else "(-INFINITY)"
    text = repr(float(value))
    return f"({text})" if text.startswith("-") else text


class CEmitter:
    """Emit C for graph nodes into ``lines``, sharing temporaries by node.

    ``table(i)``/``rows(i)`` give the C expressions of run-time table ``i``
    and its row count, ``lane`` the C expression of the variant index used
    by per-variant lookup tables.
    """

    def __init__(self, batch: bool = False, table=lambda i: f"T[{i}]",
                 rows=lambda i: f"TN[{i}]", lanes: str = "lanes", lane: str = "lane",
                 prefix: str = "v", hoist: str | None = None):
        self.batch = batch
        # leaves named ``hoist...`` (run-time parameters, ``P[``) are the same for the
        # whole run: an operation on them and constants only goes into ``hoisted``,
        # computed once before the loop (the same operation, once instead of each step)
        self.hoist = hoist
        self.hoisted: list[str] = []
        self._invariant: dict[int, bool] = {}
        self.table, self.rows, self.lanes, self.lane = table, rows, lanes, lane
        self.prefix = prefix
        self.lines: list[str] = []
        self.indent = "    "
        self._layers: list[dict] = [{}]
        self._count = 0

    # scopes
    def push(self, known: dict | None = None) -> None:
        """Open a scope (``known``: what a scope :meth:`pop` returned, to reuse)."""
        self._layers.append(dict(known or {}))

    def pop(self) -> dict:
        return self._layers.pop()

    def line(self, text: str) -> None:
        self.lines.append(self.indent + text)

    def _known(self, node):
        for layer in reversed(self._layers):
            c = layer.get(node)
            if c is not None:
                return c
        return None

    # expressions
    def expr(self, node: Sym) -> str:
        """The C expression of ``node`` (emitting the temporaries it needs)."""
        done = self._known(node)
        if done is not None:
            return done
        stack = [(node, False)]
        while stack:
            n, ready = stack.pop()
            if self._known(n) is not None:
                continue
            if n.op in ("leaf", "const", "lane"):
                self._layers[-1][n] = self._atom(n)
                continue
            if not ready:
                stack.append((n, True))
                stack.extend((a, False) for a in n.args if self._known(a) is None)
                continue
            args = [self._known(a) for a in n.args]
            text = self._op(n, args)
            name = f"{self.prefix}{self._count}"
            self._count += 1
            ctype = "int" if n.kind == "b" else "double"
            if self.hoist is not None and self.invariant(n):
                self.hoisted.append(f"  const {ctype} {name} = {text};")
                self._layers[0][n] = name
                continue
            self.line(f"const {ctype} {name} = {text};")
            self._layers[-1][n] = name
        return self._known(node)

    def invariant(self, n: Sym) -> bool:
        """True if ``n`` depends on constants and ``hoist`` leaves only (not on a lane or
        a table row: a lookup reads a lane's column)."""
        done = self._invariant.get(id(n))
        if done is None:
            if n.op == "leaf":
                done = n.data.startswith(self.hoist)
            elif n.op == "const":
                done = True
            elif n.op in ("lane", "lookup"):
                done = False
            else:
                done = all(self.invariant(a) for a in n.args)
            self._invariant[id(n)] = done
        return done

    def _atom(self, n: Sym) -> str:
        if n.op == "leaf":
            return n.data
        if n.op == "const":
            return literal(n.data[1])
        return f"c{n.data}"

    def _num(self, a: Sym, text: str) -> str:
        return f"(double){text}" if a.kind == "b" else text

    def _op(self, n: Sym, args: list[str]) -> str:
        op = n.op
        a = [self._num(x, s) for x, s in zip(n.args, args)]
        if op in _INFIX:
            return f"{a[0]} {_INFIX[op]} {a[1]}"
        if op == "neg":
            return f"-{a[0]}"
        if op in _LIBM:
            return f"{_LIBM[op]}({', '.join(a)})"
        if op == "isfinite":
            return f"isfinite({a[0]})"
        if op == "sign":
            x = a[0]
            return f"({x} > 0 ? 1.0 : ({x} < 0 ? -1.0 : ({x} == {x} ? 0.0 : {x})))"
        if op == "clip":
            x, lo, hi = a
            return f"({x} < {lo} ? {lo} : ({x} > {hi} ? {hi} : {x}))"
        if op == "where":
            return f"({args[0]} ? {a[1]} : {a[2]})"
        if op in ("minimum", "maximum"):
            x, y = a
            cmp = "<" if op == "minimum" else ">"
            if self.batch:  # numpy: NaN wins; | (not ||): no branch, which a vectoriser needs
                eq = "<=" if op == "minimum" else ">="
                return f"((({x} {eq} {y}) | ({x} != {x})) ? {x} : {y})"
            return f"({y} {cmp} {x} ? {y} : {x})"  # Python's min/max(x, y)
        if op == "interp":
            ix, ifp, _ = n.data
            fn = "dv_interp_np" if self.batch else "dv_interp"
            return f"{fn}({a[0]}, {self.table(ix)}, {self.table(ifp)}, {self.rows(ix)})"
        if op == "lookup":
            it, _ = n.data
            return (f"{self.table(it)}[dv_row({a[0]}, {self.rows(it)}) * {self.lanes} "
                    f"+ {self.lane}]")
        raise AssertionError(op)

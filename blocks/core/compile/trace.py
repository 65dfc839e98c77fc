"""Tracing ops: run a block's own code on symbols and record what it computes.

Every block computes through ``self.ops`` (see :mod:`blocks.core.model.ops`). Bound
to :data:`TRACE`, the same code runs on :class:`Sym` values instead of
floats: each arithmetic operation and each ops function call adds a node to
an expression graph (a DAG, hash-consed so that equal subexpressions are one
node). The C backend (:mod:`blocks.core.compile.c_loop`) emits C from the graph, so a
block's C form is generated from its Python code and the two cannot drift.

What traces: ``+ - * / **``, unary ``-``, ``abs``, comparisons (``< <= > >=``
with any operand; ``== !=`` against a number), and every function of
:mod:`blocks.core.model.ops`: sin cos asin tan tanh exp sqrt abs sign clip where minimum
maximum floor bipolar_sigmoid isfinite, ``interp`` over constant tables and
``lookup`` (an index into a per-run table, e.g. pre-drawn noise).

What does not: turning a symbol into a Python ``bool``, ``float`` or ``int``
(an ``if`` on a signal value, ``math.sin(x)``, list indexing by a signal),
numpy functions applied to a symbol directly. These raise
:class:`TraceError`, and the block is then Python-only (see
:func:`trace_block`). ``sym == sym`` is identity (so that a block may cache
its last call by its arguments, as a controller with a cache does).

In a batch run (``lanes``), a block attribute that holds one value per
variant becomes a *lane constant* node, loaded per variant at run time.
"""
from __future__ import annotations

import ast
import operator
from functools import lru_cache
from numbers import Number
from types import SimpleNamespace

import numpy as np

__all__ = ["TraceError", "Sym", "UNARY", "BINARY", "BOOL_OPS", "Graph", "TRACE",
           "python_only_reason", "BoundTrace", "trace_block"]


class TraceError(Exception):
    """A block's code did something that cannot be turned into C."""


class Sym:
    """A symbolic value: one node of a :class:`Graph`.

    ``op`` is the operation, ``args`` the operand nodes, ``data`` extra
    payload (a constant's value, a leaf's name, a table index) and ``kind``
    ``"d"`` (double) or ``"b"`` (a truth value).
    """
    __slots__ = ("op", "args", "data", "kind", "graph", "__weakref__")
    __array_ufunc__ = None  # numpy defers to our reflected operators

    def __init__(self, graph, op, args, data, kind):
        self.graph, self.op, self.args, self.data, self.kind = graph, op, args, data, kind

    def __repr__(self):
        return f"<Sym {self.op} {self.data!r}>" if not self.args else f"<Sym {self.op}>"

    # arithmetic
    def _bin(self, op, other, swap=False):
        g = self.graph
        other = g.lift(other)
        return g.node(op, (other, self) if swap else (self, other))

    def __add__(self, o): return self._bin("add", o)
    def __radd__(self, o): return self._bin("add", o, True)
    def __sub__(self, o): return self._bin("sub", o)
    def __rsub__(self, o): return self._bin("sub", o, True)
    def __mul__(self, o): return self._bin("mul", o)
    def __rmul__(self, o): return self._bin("mul", o, True)
    def __truediv__(self, o): return self._bin("div", o)
    def __rtruediv__(self, o): return self._bin("div", o, True)
    def __pow__(self, o): return self._bin("pow", o)
    def __rpow__(self, o): return self._bin("pow", o, True)
    def __neg__(self): return self.graph.node("neg", (self,))
    def __pos__(self): return self
    def __abs__(self): return self.graph.node("abs", (self,))

    # comparisons give truth-valued nodes
    def __lt__(self, o): return self._bin("lt", o)
    def __le__(self, o): return self._bin("le", o)
    def __gt__(self, o): return self._bin("gt", o)
    def __ge__(self, o): return self._bin("ge", o)

    # ``==`` between two signals is a node too (it once compared the symbols by
    # identity, so ``u1 == u2`` was silently constant in C)
    def __eq__(self, o): return self._bin("eq", o)
    def __ne__(self, o): return self._bin("ne", o)

    __hash__ = object.__hash__

    def __bool__(self):
        raise TraceError("the code branches on a signal value (an 'if', 'and', 'or', "
                         "min() or max() on a signal); use ops.where / ops.clip / "
                         "ops.minimum / ops.maximum")

    def __float__(self):
        raise TraceError("the code converts a signal to a Python float (math.* or float()); "
                         "use the functions of self.ops")

    def __int__(self):
        raise TraceError("the code converts a signal to an int (indexing by a signal?); "
                         "use ops.lookup")

    __index__ = __int__

    def __iter__(self):
        raise TraceError("the code iterates over a signal")


#: Operations and their arity (leaves, constants and tables aside).
UNARY = ("neg", "abs", "sin", "cos", "asin", "tan", "tanh", "exp", "sqrt", "floor", "sign",
         "isfinite", "not")
BINARY = ("add", "sub", "mul", "div", "pow", "lt", "le", "gt", "ge", "eq", "ne",
          "minimum", "maximum")
BOOL_OPS = ("lt", "le", "gt", "ge", "eq", "ne", "isfinite", "not")


def _fold_table():
    import math
    import operator

    from ..model.ops import SCALAR
    table = {"add": operator.add, "sub": operator.sub, "mul": operator.mul,
             "div": operator.truediv, "pow": lambda a, b: a ** b if a >= 0 else None,
             "neg": operator.neg, "lt": operator.lt, "le": operator.le, "gt": operator.gt,
             "ge": operator.ge, "eq": operator.eq, "ne": operator.ne,
             "where": lambda c, a, b: a if c else b}
    for name in ("sin", "cos", "tan", "tanh", "exp", "sqrt", "abs", "sign", "floor",
                 "clip", "minimum", "maximum"):
        table[name] = getattr(SCALAR, name)
    table["isfinite"] = math.isfinite
    return table


_FOLD = _fold_table()


class Graph:
    """Hash-consed expression nodes, and the tables and lane constants they use.

    ``lanes`` is None for a single run or the number of variants of a batch
    run. ``tables`` holds float arrays a node reads at run time (interp
    tables and lookup tables), ``lane_consts`` per-variant parameter arrays.
    """

    def __init__(self, lanes: int | None = None):
        self.lanes = lanes
        self._nodes: dict = {}
        self.tables: list[np.ndarray] = []
        self.table_rows: list[int] = []
        self.table_objects: list = []  # what the block code passed (for re-reading per run)
        self._table_ids: dict[int, int] = {}
        self.lane_consts: list[np.ndarray] = []
        self._lane_ids: dict[int, int] = {}
        self._keep: list = []  # objects whose id() keys a table or lane constant

    def node(self, op, args=(), data=None) -> Sym:
        if args and op in _FOLD and all(a.op == "const" for a in args):
            try:  # the same float operation Python would do at run time
                value = _FOLD[op](*(a.data[1] for a in args))
            except (ArithmeticError, ValueError):
                value = None
            if value is not None:
                return self.const(float(value))
        key = (op, tuple(id(a) for a in args), data)
        found = self._nodes.get(key)
        if found is None:
            kind = "b" if op in BOOL_OPS else "d"
            found = self._nodes[key] = Sym(self, op, tuple(args), data, kind)
        return found

    def leaf(self, name: str) -> Sym:
        return self.node("leaf", (), name)

    def const(self, value: float) -> Sym:
        value = float(value)
        return self.node("const", (), (value.hex() if value == value else "nan", value))

    def table(self, values) -> int:
        """Index of a run-time table (a C ``const double *``)."""
        i = self._table_ids.get(id(values))
        if i is None:
            arr = np.asarray(values, dtype=float)
            i = self._table_ids[id(values)] = len(self.tables)
            self.tables.append(np.ascontiguousarray(arr.ravel()))
            self.table_rows.append(int(arr.shape[0]))
            self.table_objects.append(values)
            self._keep.append(values)
        return i

    def lift(self, v) -> Sym:
        """A node for a symbol, a number or (batch runs) an array of variants."""
        if isinstance(v, Sym):
            if v.graph is not self:
                raise TraceError("a symbol of another trace")
            return v
        if isinstance(v, (bool, np.bool_)):
            return self.const(1.0 if v else 0.0)
        if isinstance(v, (Number, np.number)):
            return self.const(float(v))
        if isinstance(v, np.ndarray):
            if v.ndim == 0:
                return self.const(float(v))
            if v.ndim == 1 and self.lanes is not None and v.shape[0] == self.lanes:
                if np.all(v == v[0]) and not np.isnan(v[0]):
                    return self.const(float(v[0]))
                i = self._lane_ids.get(id(v))
                if i is None:
                    i = self._lane_ids[id(v)] = len(self.lane_consts)
                    self.lane_consts.append(np.ascontiguousarray(v, dtype=float))
                    self._keep.append(v)
                return self.node("lane", (), i)
            raise TraceError(f"an array of shape {v.shape} in the block's arithmetic")
        raise TraceError(f"a value of type {type(v).__name__} in the block's arithmetic")


# ------------------------------------------------------------------ TRACE ops
def _graph_of(*values) -> Graph:
    for v in values:
        if isinstance(v, Sym):
            return v.graph
    return None


def _plain(op):
    """The SCALAR or ARRAY function of ``op`` for values that are not symbols."""
    from ..model import ops
    scalar, array = getattr(ops.SCALAR, op), getattr(ops.ARRAY, op)
    return lambda *a: (array if any(isinstance(v, np.ndarray) for v in a) else scalar)(*a)


def _unary(op, name=None):
    plain = _plain(name or op)

    def f(x):
        g = _graph_of(x)
        if g is None:
            return plain(x)
        return g.node(op, (g.lift(x),))
    return f


def _binary(op):
    plain = _plain(op)

    def f(a, b):
        g = _graph_of(a, b)
        if g is None:
            return plain(a, b)
        return g.node(op, (g.lift(a), g.lift(b)))
    return f


def _where(cond, a, b):
    g = _graph_of(cond, a, b)
    if g is None:
        from ..model.ops import ARRAY
        return ARRAY.where(cond, a, b) if isinstance(cond, np.ndarray) else (a if cond else b)
    if not isinstance(cond, Sym):
        if isinstance(cond, np.ndarray):
            raise TraceError("ops.where with an array condition")
        return g.lift(a if cond else b)
    return g.node("where", (cond, g.lift(a), g.lift(b)))


def _clip(x, lo, hi):
    g = _graph_of(x, lo, hi)
    if g is None:
        return _plain("clip")(x, lo, hi)
    return g.node("clip", (g.lift(x), g.lift(lo), g.lift(hi)))


def _interp(x, xp, fp):
    g = _graph_of(x)
    if g is None:
        return _plain("interp")(x, xp, fp)
    if isinstance(xp, Sym) or isinstance(fp, Sym):
        raise TraceError("ops.interp with symbolic tables")
    xs, fs = np.asarray(xp, dtype=float), np.asarray(fp, dtype=float)
    if xs.ndim != 1 or xs.shape != fs.shape or xs.size < 2:
        raise TraceError("ops.interp needs two 1-d tables of the same length >= 2")
    return g.node("interp", (g.lift(x),), (g.table(xp), g.table(fp), xs.size))


def _lookup(table, i):
    g = _graph_of(i)
    if g is None:
        return _plain("lookup")(table, i)
    arr = np.asarray(table)
    rows = arr.shape[0]
    if g.lanes is None and arr.ndim != 1 or g.lanes is not None and arr.shape[1:] != (g.lanes,):
        raise TraceError(f"ops.lookup table of shape {arr.shape}")
    return g.node("lookup", (g.lift(i),), (g.table(table), rows))


_tanh = _unary("tanh")


def _bipolar(x):
    if _graph_of(x) is None:
        return _plain("bipolar_sigmoid")(x)
    return _tanh(0.5 * x)


TRACE = SimpleNamespace(
    name="trace",
    sin=_unary("sin"), cos=_unary("cos"), asin=_unary("asin"), tan=_unary("tan"),
    tanh=_tanh,
    exp=_unary("exp"), sqrt=_unary("sqrt"), abs=_unary("abs"), sign=_unary("sign"),
    floor=_unary("floor"), isfinite=_unary("isfinite"),
    clip=_clip, where=_where, minimum=_binary("minimum"), maximum=_binary("maximum"),
    interp=_interp, lookup=_lookup, bipolar_sigmoid=_bipolar,
)


# ------------------------------------------------------------------ blocks
def python_only_reason(block) -> str | None:
    """Why ``block`` has no C form before trying (None: try tracing it)."""
    if not getattr(block, "rerunnable", True):
        return "it holds state outside its declared state"
    if getattr(block, "c_form", True) is False:
        return "it declares c_form = False"
    return None


class BoundTrace:
    """A block bound to the TRACE ops while a schedule is traced; restores it after."""

    def __init__(self, block):
        self.block = block
        self._saved = dict(vars(block))
        # expression blocks: their expressions are evaluated on symbols directly, with
        # tk (the major step's time) apart from t, as the generated loops inline them
        self._expr = {}
        if block.output_expr:
            self._expr["output"] = "output_expr"
        if block.derivative_expr:
            self._expr["derivatives"] = "derivative_expr"
        if self._expr:
            block.ops = TRACE
        else:
            block.bind_ops(TRACE)

    def call(self, method: str, t, x, u, tk=None) -> tuple:
        """The block's ``output``/``derivatives``/``update`` on symbols, as nodes.

        ``tk`` is the major step's time (default ``t``).
        """
        try:
            if method in self._expr:
                out = _expressions(self.block, self._expr[method], t, x, u,
                                   t if tk is None else tk)
            else:
                out = getattr(self.block, method)(t, x, u)
            out = tuple(out)
        except TraceError:
            raise
        except Exception as exc:  # the block's Python cannot run on symbols
            raise TraceError(f"{type(exc).__name__}: {exc}") from None
        g = t.graph
        return tuple(g.lift(v) for v in out)

    def restore(self):
        vars(self.block).clear()
        vars(self.block).update(self._saved)


@lru_cache(maxsize=4096)
def _parsed(expr: str):
    return ast.parse(expr, mode="eval").body


_BINOPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
           ast.Div: operator.truediv, ast.Pow: operator.pow}
_CMPOPS = {ast.Lt: operator.lt, ast.LtE: operator.le, ast.Gt: operator.gt,
           ast.GtE: operator.ge, ast.Eq: operator.eq, ast.NotEq: operator.ne}


def _expressions(block, kind, t, x, u, tk) -> tuple:
    """A block's expressions (``output_expr``/``derivative_expr``) evaluated on symbols."""
    env = {"t": t, "tk": tk}
    env.update((p.name, v) for p, v in zip(block.inputs, u))
    env.update(zip(block.continuous.names, x))

    def ev(node):
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return node.value
        if isinstance(node, ast.Name):
            if node.id in env:
                return env[node.id]
            return getattr(block, node.id)
        if isinstance(node, ast.BinOp) and type(node.op) in _BINOPS:
            return _BINOPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = ev(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if (isinstance(node, ast.Compare) and len(node.ops) == 1
                and type(node.ops[0]) in _CMPOPS):
            return _CMPOPS[type(node.ops[0])](ev(node.left), ev(node.comparators[0]))
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and hasattr(TRACE, node.func.id) and not node.keywords):
            return getattr(TRACE, node.func.id)(*(ev(a) for a in node.args))
        raise TraceError(f"expression syntax {type(node).__name__} has no C form")

    return tuple(ev(_parsed(e)) for e in getattr(block, kind).values())


def trace_block(block, graph: Graph) -> str | None:
    """None if every method of ``block`` traces on generic symbols, else why not."""
    reason = python_only_reason(block)
    if reason:
        return reason
    bound = BoundTrace(block)
    try:
        t = graph.leaf("probe_t")
        u = tuple(graph.leaf(f"probe_u{i}") for i in range(len(block.inputs)))
        if block.is_discrete:
            x = tuple(graph.leaf(f"probe_d{i}") for i in range(len(block.discrete.initial)))
        else:
            x = tuple(graph.leaf(f"probe_x{i}") for i in range(len(block.continuous.names)))
        if block.outputs:
            if len(bound.call("output", t, x, u)) != len(block.outputs):
                return "its output() returns the wrong number of values"
        if block.continuous.names:
            if len(bound.call("derivatives", t, x, u)) != len(block.continuous.names):
                return "its derivatives() returns the wrong number of values"
        if block.is_discrete:
            if len(bound.call("update", t, x, u)) != len(block.discrete.initial):
                return "its update() returns the wrong number of values"
    except TraceError as exc:
        return str(exc)
    finally:
        bound.restore()
    return None

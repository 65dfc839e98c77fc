"""Rewrites of a generated batch loop (arrays of variants) that change no bit.

A batch loop computes with numpy arrays, one entry per variant, and a numpy
call costs about as much as the arithmetic of a thousand lanes, so every
array operation saved counts. Before the general passes of
:mod:`blocks.core.compile.python_passes` (value numbering, dead stores, forwarding; nothing
inlined, as the values are arrays) run on it, the swept parameters are
prepared:

* **shared parameters**: the expressions of a block are inlined at every
  Runge-Kutta stage, each time with its own name for a parameter
  (``P_0``, ``P_3``, ...). Parameters with equal values (the same bytes) get
  one name, so the value numbering sees the stages compute the same thing
  (``c * delta`` with ``delta`` held over the step is computed once a step);
* **lane-uniform parameters** (every variant has the same value) become a
  numpy scalar: the same numbers broadcast, and numpy's semantics are kept
  (a division by zero still gives inf);
* **parameter-only subexpressions** (``-u0``, ``u0 * u0``) are computed once
  when the loop is built, not at every stage of every step;
* a ``where`` whose condition and branches do not depend on the variants
  (a step source switching on the time) becomes a conditional expression:
  it picks the same value without a numpy call.

After the general passes, the numbers in arithmetic with an array of
variants, and in numpy calls, become 0-d arrays (:func:`_array_numbers`):
numpy converts a Python float on every call, which costs about a third of
an operation on 1,000 lanes.
"""
from __future__ import annotations

import ast

import numpy as np

from ..model import expressions, ops
from . import python_passes as passes
from .value_numbering import number_literal

__all__ = ["share_values", "optimize"]

#: the loop's names whose values are the same for every variant (time and step)
_SCALAR_NAMES = {"t", "ts", "k", "k0", "k1", "H"}


def share_values(values: dict) -> tuple[dict, dict[str, str]]:
    """``(values, rename)``: one name per distinct value, lane-uniform arrays as scalars.

    ``rename`` maps each dropped name to the name kept for its value.
    """
    kept: dict[bytes, str] = {}
    out, rename = {}, {}
    for key, v in values.items():
        if isinstance(v, np.ndarray) and v.dtype == np.float64 and v.ndim == 1 and v.size:
            bits = v.view(np.uint64)
            if np.all(bits == bits[0]):
                v = np.float64(v[0])
        if isinstance(v, (np.ndarray, np.float64)) and v.dtype == np.float64 and v.ndim <= 1:
            ident = np.asarray(v).tobytes() + bytes([np.ndim(v)])
            if ident in kept:
                rename[key] = kept[ident]
                continue
            kept[ident] = key
        out[key] = v
    return out, rename


class _Prepare(ast.NodeTransformer):
    """Renames shared parameters, hoists parameter-only subexpressions (into
    ``hoisted``, as ``name -> source``) and turns lane-free ``where`` into ``IfExp``."""

    def __init__(self, rename: dict[str, str], params: set[str], scalars: set[str]):
        self.rename, self.params, self.scalars = rename, params, scalars
        self.hoisted: dict[str, str] = {}  # name -> source, evaluated in make()
        self.numbers: dict[str, np.float64] = {}  # name -> numpy scalar, bound from V
        self._by_source: dict[str, str] = {}

    def visit_Name(self, node):
        new = self.rename.get(node.id)
        return ast.copy_location(ast.Name(id=new, ctx=node.ctx), node) if new else node

    def _kind(self, node) -> tuple[bool, bool] | None:
        """``(parameters only, lane-free)`` of a pure expression, or None (not pure).

        Parameters-only: parameters and numbers (computed once when the loop is
        built); lane-free: no array of variants in it (numbers, numpy scalars, time).
        """
        if isinstance(node, ast.Constant):
            return (True, True) if isinstance(node.value, (int, float)) else None
        if isinstance(node, ast.Name):
            if node.id in self.params:
                return True, node.id in self.scalars
            return (False, True) if node.id in self.scalars else None
        if isinstance(node, ast.BinOp):
            parts = [node.left, node.right]
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            parts = [node.operand]
        elif isinstance(node, ast.Compare) and len(node.ops) == 1:
            parts = [node.left, node.comparators[0]]
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
              and node.func.id in _PURE and not node.keywords):
            parts = node.args
        else:
            return None
        kinds = [self._kind(p) for p in parts]
        if None in kinds:
            return None
        return all(k[0] for k in kinds), all(k[1] for k in kinds)

    def generic_visit(self, node):
        if isinstance(node, ast.expr) and not isinstance(node, (ast.Name, ast.Constant)):
            node = self._rename(node)
            kind = self._kind(node)
            if kind and kind[0] and _uses(node, self.params):
                return self._hoist(node)
        node = super().generic_visit(node)
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id == "F_where" and len(node.args) == 3 and not node.keywords
                and all((self._kind(a) or (0, 0))[1] for a in node.args)):
            c, a, b = node.args
            return ast.IfExp(test=c, body=self._numpy(a), orelse=self._numpy(b))
        return node

    def _numpy(self, node):
        """A literal as a numpy scalar (what np.where gave: numpy's arithmetic after it)."""
        lit = number_literal(node)
        if lit is None:
            return node
        value = np.float64(lit[0])
        name = f"W_{len(self.numbers)}"
        self.numbers[name] = value
        return ast.Name(id=name, ctx=ast.Load())

    def _rename(self, node):
        for n in ast.walk(node):
            if isinstance(n, ast.Name) and n.id in self.rename:
                n.id = self.rename[n.id]
        return node

    def _hoist(self, node) -> ast.Name:
        src = ast.unparse(node)
        name = self._by_source.get(src)
        if name is None:
            name = self._by_source[src] = f"Q_{len(self.hoisted)}"
            self.hoisted[name] = src
        return ast.Name(id=name, ctx=ast.Load())


_PURE = {f"F_{n}" for n in expressions.FUNCTIONS} | {"F_asin", "F_interp"}


def _uses(node, names: set[str]) -> bool:
    return any(isinstance(n, ast.Name) and n.id in names for n in ast.walk(node))


def optimize(source: str, values: dict) -> tuple[str, dict]:
    """The batch loop ``source`` (of :func:`blocks.core.compile.python_loop.generate`) rewritten, and
    the values it binds: parameters shared and hoisted, :func:`passes.optimize`, then
    the numbers of array arithmetic as 0-d arrays (:func:`_array_numbers`)."""
    values, rename = share_values(values)
    scalars = {k for k, v in values.items() if isinstance(v, np.float64)}
    tree = ast.parse(source)
    run = _run_chunk(tree)
    prep = _Prepare(rename, set(values), _SCALAR_NAMES | scalars)
    run.body = [prep.visit(stmt) for stmt in run.body]
    functions = {f"F_{n}": getattr(ops.ARRAY, n) for n in expressions.FUNCTIONS}
    with np.errstate(all="ignore"):  # as in the run
        for name, src in prep.hoisted.items():
            values[name] = eval(src, dict(functions), values)  # our own generated source
    values.update(prep.numbers)
    source = _bind(tree, values, rename)
    fold = {f"F_{n}": _as_float(getattr(ops.ARRAY, n)) for n in expressions.FUNCTIONS}
    source = passes.optimize(source, "run_chunk", _PURE | {"isfinite"}, {}, fold)
    tree = ast.parse(source)
    _array_numbers(_run_chunk(tree), values)
    return _bind(tree, values, {}), values


def _run_chunk(tree) -> ast.FunctionDef:
    return next(n for n in tree.body[0].body
                if isinstance(n, ast.FunctionDef) and n.name == "run_chunk")


def _bind(tree, values: dict, dropped) -> str:
    """The source of ``tree`` with ``make`` binding every name of ``values`` from ``V``
    (once, before ``run_chunk``) and none of ``dropped``."""
    make = tree.body[0]
    bound = set()
    body = []
    for stmt in make.body:
        target = (stmt.targets[0].id if isinstance(stmt, ast.Assign)
                  and isinstance(stmt.targets[0], ast.Name) else None)
        if target in dropped:
            continue
        bound.add(target)
        if isinstance(stmt, ast.FunctionDef) and stmt.name == "run_chunk":
            body.extend(ast.parse(f"{k} = V[{k!r}]").body[0] for k in values if k not in bound)
        body.append(stmt)
    make.body = body
    return ast.unparse(ast.fix_missing_locations(tree)) + "\n"


#: numpy calls whose result is an array if one argument is (the ufuncs and where)
_ARRAY_CALLS = _PURE | {"isfinite"}
_ARITH = (ast.Add, ast.Sub, ast.Mult, ast.Div)


def _array_names(run: ast.FunctionDef, values: dict) -> set[str]:
    """Names of ``run`` that always hold an array of variants: the states, the
    per-variant parameters, and what every assignment computes from one of them."""
    arrays = {k for k, v in values.items() if isinstance(v, np.ndarray) and v.ndim == 1}
    states, assigns = set(), []
    for node in ast.walk(run):
        if isinstance(node, ast.Assign):
            targets = node.targets
            if (len(targets) == 1 and isinstance(targets[0], ast.Tuple)
                    and isinstance(node.value, ast.Name) and node.value.id == "X"):
                states.update(e.id for e in targets[0].elts)  # x0, x1, ... = X
                continue
            for t in targets:
                for n in ast.walk(t):
                    if isinstance(n, ast.Name):
                        assigns.append((n.id, node.value if t is n else None))
        elif isinstance(node, ast.For):
            assigns.append((node.target.id, None))
    lane = arrays | states | {name for name, _ in assigns}
    changed = True
    while changed:  # drop a name as soon as one of its assignments may not give an array
        changed = False
        for name, value in assigns:
            if name in lane and (value is None or not _is_array(value, lane)):
                lane.discard(name)
                changed = True
    return lane


def _is_array(node, lane: set[str]) -> bool:
    if isinstance(node, ast.Name):
        return node.id in lane
    if isinstance(node, ast.BinOp) and isinstance(node.op, _ARITH):
        return _is_array(node.left, lane) or _is_array(node.right, lane)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return _is_array(node.operand, lane)
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
            and node.func.id in _ARRAY_CALLS and not node.keywords):
        return any(_is_array(a, lane) for a in node.args)
    if isinstance(node, ast.IfExp):
        return _is_array(node.body, lane) and _is_array(node.orelse, lane)
    return False


def _array_numbers(run: ast.FunctionDef, values: dict) -> None:
    """Numbers (literals and numpy scalars) in arithmetic with an array of variants, and
    in the numpy calls, replaced by 0-d arrays (in ``values``): numpy converts a Python
    number on every call, which costs about a third of an operation on 1,000 values.
    The arithmetic is the same, so are the bits (``**`` is left alone: numpy squares
    for a number 2, calls pow for an array)."""
    lane = _array_names(run, values)
    made: dict[str, str] = {}

    def number(node):
        lit = number_literal(node)
        if lit is not None and not isinstance(lit[0], bool):
            value = np.array(float(lit[0]))
        elif isinstance(node, ast.Name) and isinstance(values.get(node.id), np.float64):
            value = np.array(values[node.id])
        else:
            return node
        key = value.tobytes()
        name = made.get(key)
        if name is None:
            name = made[key] = f"Z_{len(made)}"
            values[name] = value
        return ast.Name(id=name, ctx=ast.Load())

    for node in ast.walk(run):
        if isinstance(node, ast.BinOp) and isinstance(node.op, _ARITH):
            if _is_array(node.right, lane):
                node.left = number(node.left)
            if _is_array(node.left, lane):
                node.right = number(node.right)
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
              and node.func.id in _ARRAY_CALLS and not node.keywords):
            node.args = [number(a) for a in node.args]  # numpy converts them anyway


def _as_float(fn):
    """``fn`` on numbers as a Python float (a folded constant is written as a literal)."""
    def folded(*args):
        value = fn(*args)
        return float(value) if np.ndim(value) == 0 and np.isrealobj(value) else None
    return folded

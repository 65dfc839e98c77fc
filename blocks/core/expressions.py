"""Block math written once as expressions, compiled and inlined by the framework.

A simple block may state its outputs and derivatives as Python expressions
over its input names, its state names, ``t``, ``tk``, its own attributes (parameters
and values derived in ``setup``) and the functions of :mod:`blocks.core.ops`::

    self.output_expr = {"y": "clip(u, lower, upper)"}

The framework then (a) builds the block's ``output``/``derivatives`` methods
from them and (b) inlines them into the generated simulation loop, which
removes a Python call per block per stage. Direct feedthrough is read off
the expressions, so it cannot be declared wrongly.

``tk`` is the time of the current major step. A discontinuous source decides
its mode on ``tk`` (as Simulink holds a block's mode over the minor steps),
so a step at a multiple of dt is integrated exactly instead of leaking into
the stages of the step before it.
"""
from __future__ import annotations

import ast
from numbers import Number

import numpy as np

from .errors import DiagramError

FUNCTIONS = ("sin", "cos", "tan", "tanh", "exp", "sqrt", "abs", "sign", "clip", "where",
             "minimum", "maximum", "floor", "bipolar_sigmoid")


def _parse(block, expr: str) -> ast.expr:
    try:
        return ast.parse(expr, mode="eval").body
    except SyntaxError as exc:
        raise DiagramError(f"block '{block.name}': bad expression '{expr}': {exc.msg}") from None


def names_in(block, expr: str) -> set[str]:
    return {n.id for n in ast.walk(_parse(block, expr)) if isinstance(n, ast.Name)}


def check(block) -> None:
    """Every name in the block's expressions must be known; set feedthrough."""
    inputs = [p.name for p in block.inputs]
    states = list(block.continuous.names)
    known = set(inputs) | set(states) | {"t", "tk"} | set(FUNCTIONS)
    for kind in ("output_expr", "derivative_expr"):
        exprs = getattr(block, kind)
        if not exprs:
            continue
        targets = [p.name for p in block.outputs] if kind == "output_expr" else states
        if list(exprs) != targets:
            raise DiagramError(f"block '{block.name}': {kind} must give {targets} in order, "
                               f"got {list(exprs)}")
        for name, expr in exprs.items():
            for n in names_in(block, expr) - known:
                if not hasattr(block, n):
                    raise DiagramError(f"block '{block.name}': expression for '{name}' uses "
                                       f"unknown name '{n}'")
    if block.output_expr:
        for port in block.outputs:
            used = names_in(block, block.output_expr[port.name])
            port.feedthrough = tuple(n for n in inputs if n in used)


class _Rename(ast.NodeTransformer):
    def __init__(self, mapping):
        self.mapping = mapping

    def visit_Name(self, node):
        new = self.mapping.get(node.id)
        if new is None:
            return node
        return ast.copy_location(ast.parse(new, mode="eval").body, node)


def _value_name(block, name: str, values: dict) -> str:
    """A literal for a scalar attribute, else a name bound in ``values``."""
    value = getattr(block, name)
    if isinstance(value, (bool, np.bool_)):
        return repr(bool(value))
    if isinstance(value, Number) and np.isfinite(float(value)):
        return repr(float(value))
    key = f"P_{len(values)}"
    values[key] = value
    return key


def inline(block, expr: str, signals: dict[str, str], values: dict) -> str:
    """``expr`` with block names replaced by loop variables and constants.

    ``signals`` maps input, state and time names to variables of the loop;
    non-literal attribute values are added to ``values`` under fresh names.
    """
    mapping: dict[str, str] = {}
    for n in names_in(block, expr):
        if n in signals:
            mapping[n] = signals[n]
        elif n in FUNCTIONS:
            mapping[n] = f"F_{n}"
        else:
            mapping[n] = _value_name(block, n, values)
    tree = _Rename(mapping).visit(_parse(block, expr))
    return "(" + ast.unparse(tree) + ")"


def method(block, kind: str, major_time: bool = False):
    """A plain ``f(t, x, u) -> tuple`` built from the block's expressions.

    With ``major_time`` it is ``f(t, x, u, tk)``, ``tk`` the major step's time
    (as the generated loops inline it); otherwise ``tk`` is ``t``.
    """
    exprs = getattr(block, kind)
    signals = {"t": "t", "tk": "tk" if major_time else "t"}
    signals.update({n: f"u[{i}]" for i, p in enumerate(block.inputs) for n in [p.name]})
    signals.update({n: f"x[{i}]" for i, n in enumerate(block.continuous.names)})
    values: dict = {}
    body = ", ".join(inline(block, e, signals, values) for e in exprs.values())
    args = "t, x, u, tk" if major_time else "t, x, u"
    src = f"def f({args}):\n    return ({body}{',' if len(exprs) == 1 else ''})\n"
    namespace = dict(values)
    namespace.update({f"F_{n}": getattr(block.ops, n) for n in FUNCTIONS})
    exec(compile(src, f"<{block.type_name} '{block.name}' {kind}>", "exec"), namespace)
    return namespace["f"]

"""Block math written once as expressions, compiled and inlined by the framework.

A simple block may state its outputs and derivatives as Python expressions
over its input names, its state names, ``t``, ``tk``, its own attributes (parameters
and values derived in ``setup``) and the functions of :mod:`blocks.core.model.ops`::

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
import re
from functools import lru_cache
from numbers import Number
from types import CodeType

import numpy as np

from ..errors import DiagramError

__all__ = ["FUNCTIONS", "names_in", "check", "inline", "live_reads", "method"]

FUNCTIONS = ("sin", "cos", "tan", "tanh", "exp", "sqrt", "abs", "sign", "clip", "where",
             "minimum", "maximum", "floor", "bipolar_sigmoid")


def _parse(block, expr: str) -> ast.expr:
    try:
        return ast.parse(expr, mode="eval").body
    except SyntaxError as exc:
        raise DiagramError(f"block '{block.name}': bad expression '{expr}': {exc.msg}") from None


def names_in(block, expr: str) -> set[str]:
    return set(_names(block, expr)[0])


def _names(block, expr: str):
    try:
        return _template(expr)
    except SyntaxError as exc:
        raise DiagramError(f"block '{block.name}': bad expression '{expr}': {exc.msg}") from None


@lru_cache(maxsize=8192)
def _template(expr: str):
    """``(names, spans)`` of an expression: the names it uses, and where each
    ``Name`` stands in its UTF-8 bytes as ``(start, end, name)`` (None if the text
    cannot be spliced: several lines or a comment). Parsed once per text: a
    diagram of 10,000 blocks has a few distinct expressions."""
    tree = ast.parse(expr, mode="eval").body
    nodes = [n for n in ast.walk(tree) if isinstance(n, ast.Name)]
    names = tuple(dict.fromkeys(n.id for n in nodes))
    if "\n" in expr or "\r" in expr or "#" in expr:
        return names, None
    spans = tuple(sorted((n.col_offset, n.end_col_offset, n.id) for n in nodes))
    return names, spans


_ATOM = re.compile(r"[A-Za-z_]\w*(\[\d+\])?")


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


def _value_name(block, name: str, values: dict, live: dict | None = None) -> str:
    """A literal for a scalar attribute, else a name bound in ``values``; with ``live``
    a float attribute is a name the caller reads from the block at run time
    (``live[(id(block), name)] = (variable, block, name)``)."""
    value = getattr(block, name)
    if isinstance(value, (bool, np.bool_)):
        return repr(bool(value))
    if live is not None and isinstance(value, (float, np.floating)):
        key = (id(block), name)
        if key not in live:
            live[key] = (f"Q_{len(live)}", block, name)
        return live[key][0]
    if isinstance(value, Number) and np.isfinite(float(value)):
        return repr(float(value))
    key = f"P_{len(values)}"
    values[key] = value
    return key


def inline(block, expr: str, signals: dict[str, str], values: dict,
           live: dict | None = None) -> str:
    """``expr`` with block names replaced by loop variables and constants.

    ``signals`` maps input, state and time names to variables of the loop;
    non-literal attribute values are added to ``values`` under fresh names;
    with ``live``, float attributes are names read at run time (see ``_value_name``).
    """
    names, spans = _names(block, expr)
    mapping: dict[str, str] = {}
    for n in names:
        if n in signals:
            mapping[n] = signals[n]
        elif n in FUNCTIONS:
            mapping[n] = f"F_{n}"
        else:
            mapping[n] = _value_name(block, n, values, live)
    if spans is None:
        tree = _Rename(mapping).visit(_parse(block, expr))
        return "(" + ast.unparse(tree) + ")"
    # splice the replacements into the text (what _Rename + unparse would give,
    # with a literal or compound replacement in parentheses)
    text = expr.encode()
    out, at = [], 0
    for start, end, name in spans:
        new = mapping[name]
        out.append(text[at:start].decode())
        out.append(new if _ATOM.fullmatch(new) else f"({new})")
        at = end
    out.append(text[at:].decode())
    return "(" + "".join(out).strip() + ")"


def live_reads(live: dict | None, values: dict, indent: str) -> list[str]:
    """Lines ``Q_i = BK_j.name`` reading the attributes :func:`inline` named in ``live``
    from their blocks (each block bound in ``values`` as ``BK_j``)."""
    lines, bound = [], {}
    for var, block, name in (live or {}).values():
        key = bound.get(id(block))
        if key is None:
            key = bound[id(block)] = f"BK_{len(bound)}"
            values[key] = block
        lines.append(f"{indent}{var} = {key}.{name}")
    return lines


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
    exec(_compiled(src, f"<{block.type_name} '{block.name}' {kind}>"), namespace)
    return namespace["f"]


@lru_cache(maxsize=1024)
def _code(src: str):
    return compile(src, "<expression block>", "exec")


def _named(code, filename: str):
    consts = tuple(_named(c, filename) if isinstance(c, CodeType) else c
                   for c in code.co_consts)
    return code.replace(co_filename=filename, co_consts=consts)


def _compiled(src: str, filename: str):
    """``compile(src, filename, "exec")``, compiled once per source text (the blocks of
    one type and parameters share it) and renamed for each block."""
    return _named(_code(src), filename)

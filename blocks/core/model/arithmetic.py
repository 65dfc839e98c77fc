"""A safe evaluator for arithmetic in parameter values, such as ``pi/6``.

Only numbers, the operators ``+ - * / ** %``, parentheses, a few constants,
a few math functions and the caller's named values (a diagram's
``parameters``) are allowed; anything else is rejected. Nothing is passed to
:func:`eval`. A named value may be a 1-D numpy array (one value per variant
of a sweep); the result is then an array too.
"""
from __future__ import annotations

import ast
import math
import operator

import numpy as np

__all__ = ["CONSTANTS", "FUNCTIONS", "MAX_LENGTH", "ExpressionError", "names_in", "evaluate"]

CONSTANTS = {"pi": math.pi, "e": math.e, "deg": math.pi / 180.0, "inf": math.inf}
FUNCTIONS = {"sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin,
             "acos": math.acos, "atan": math.atan, "sqrt": math.sqrt,
             "exp": math.exp, "log": math.log, "radians": math.radians,
             "degrees": math.degrees, "abs": abs}
_ARRAY_FUNCTIONS = {"sin": np.sin, "cos": np.cos, "tan": np.tan, "asin": np.arcsin,
                    "acos": np.arccos, "atan": np.arctan, "sqrt": np.sqrt,
                    "exp": np.exp, "log": np.log, "radians": np.radians,
                    "degrees": np.degrees, "abs": np.abs}
_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
           ast.Div: operator.truediv, ast.Pow: lambda a, b: np.asarray(a, dtype=float) ** b
           if isinstance(a, np.ndarray) or isinstance(b, np.ndarray) else float(a) ** b,
           ast.Mod: operator.mod}
_UNARY = {ast.UAdd: operator.pos, ast.USub: operator.neg}
MAX_LENGTH = 200


class ExpressionError(ValueError):
    """An expression that is not plain arithmetic."""


def _parse(text: str) -> ast.expr:
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"expression longer than {MAX_LENGTH} characters")
    try:
        return ast.parse(text.strip(), mode="eval").body
    except SyntaxError:
        raise ExpressionError(f"'{text}' is not a number or an arithmetic expression") from None


def names_in(text: str) -> set[str]:
    """The names an expression uses, other than constants and functions (parse errors raise)."""
    return {n.id for n in ast.walk(_parse(text)) if isinstance(n, ast.Name)
            and n.id not in CONSTANTS and n.id not in FUNCTIONS}


def evaluate(text: str, names: dict | None = None):
    """Value of an arithmetic expression such as ``"-25*deg"``, ``"pi/6"`` or ``"2*Kp"``.

    ``names`` maps extra names to numbers or 1-D arrays; the result is a float,
    or an array if a name used is one.
    """
    tree = _parse(text)
    try:
        with np.errstate(all="ignore"):
            value = _eval(tree, names or {})  # overflow and complex results are errors too
        if isinstance(value, np.ndarray):
            value = np.asarray(value, dtype=float)
            if np.isnan(value).any():
                raise ExpressionError(f"'{text}' is not a number for some variants")
            return value
        value = float(value)
    except (ArithmeticError, ValueError, TypeError) as exc:
        if isinstance(exc, ExpressionError):
            raise
        raise ExpressionError(f"cannot evaluate '{text}': {exc}") from None
    return value


def _eval(node, names: dict):
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        return node.value
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        left, right = _eval(node.left, names), _eval(node.right, names)
        if isinstance(node.op, ast.Pow) and np.any(np.abs(right) > 1000):
            raise ExpressionError("exponent too large")
        return _BINARY[type(node.op)](left, right)
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        return _UNARY[type(node.op)](_eval(node.operand, names))
    if isinstance(node, ast.Name):
        if node.id in names:
            value = names[node.id]
            if not isinstance(value, (int, float, np.ndarray)) or isinstance(value, bool):
                raise ExpressionError(f"'{node.id}' is a list, not a number; use it alone "
                                      "as the value of a list or matrix parameter")
            return value
        if node.id in CONSTANTS:
            return CONSTANTS[node.id]
        from ..errors import did_you_mean
        known = sorted(CONSTANTS) + sorted(names)
        hint = did_you_mean(node.id, known)
        raise ExpressionError(f"unknown name '{node.id}'"
                              + (hint if "did you mean" in hint else f" (known: {', '.join(known)})"))
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
            and node.func.id in FUNCTIONS and not node.keywords and len(node.args) == 1):
        arg = _eval(node.args[0], names)
        table = _ARRAY_FUNCTIONS if isinstance(arg, np.ndarray) else FUNCTIONS
        return table[node.func.id](arg)
    raise ExpressionError(
        f"only numbers, + - * / ** %, parentheses, {', '.join(sorted(CONSTANTS))}, "
        f"{', '.join(sorted(FUNCTIONS))}() and the diagram's parameters are allowed")

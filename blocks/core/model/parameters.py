"""Named parameters: a diagram's ``parameters:`` section and the values that use them.

A parameter is a number, an arithmetic expression over constants and other
parameters (``Ki: Kp/10``), or a list (of numbers or expressions) that a
list or matrix block parameter may name as a whole. Block parameters of a
numeric kind are evaluated with the parameters in scope; ``str`` and
``bool`` parameters are taken literally. A parameter may hold a 1-D array
(one value per variant of a sweep), which flows into every expression that
uses it.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from ..errors import Loc, UserError, did_you_mean
from .arithmetic import CONSTANTS, FUNCTIONS, ExpressionError, evaluate, names_in

__all__ = ["RESERVED", "PREFIX", "parameter_value", "evaluate_section", "resolve",
           "check_target"]

RESERVED = frozenset(CONSTANTS) | frozenset(FUNCTIONS)
#: The ``--set``/``--sweep`` prefix that targets a parameter: ``params.NAME``.
PREFIX = "params"


def _names(value: Any) -> set[str]:
    """The names a parameter value uses (in strings anywhere in a list too)."""
    if isinstance(value, str):
        try:
            return names_in(value)
        except ExpressionError:
            return set()  # reported when it is evaluated
    if isinstance(value, list):
        return set().union(*(_names(v) for v in value)) if value else set()
    return set()


def _has_nan(value) -> bool:
    if isinstance(value, list):
        return any(_has_nan(v) for v in value)
    return bool(np.isnan(value).any())


def _deps(value: Any, known) -> set[str]:
    return _names(value) & set(known)


def parameter_value(value: Any, env: dict, what: str):
    """A parameter's value: float, array, or nested list of them."""
    if isinstance(value, bool):
        raise ExpressionError(f"{what} must be a number, an expression or a list, got {value!r}")
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, np.ndarray):
        return np.asarray(value, dtype=float)
    if isinstance(value, str):
        return evaluate(value, env)
    if isinstance(value, list):
        return [parameter_value(v, env, what) for v in value]
    raise ExpressionError(f"{what} must be a number, an expression or a list, got {value!r}")


def evaluate_section(section: dict | None, where: Callable[[tuple], Loc],
                     given: dict | None = None) -> dict:
    """Every parameter's value, in dependency order.

    ``where(path)`` gives the location of ``(NAME,)`` for errors; ``given``
    holds values set from outside (a parent diagram), used instead of the
    section's own. A cycle or an unknown name is a :class:`UserError` at the
    parameter's line.
    """
    section = dict(section or {})
    given = dict(given or {})
    for name in section:
        if name in RESERVED:
            raise UserError(f"parameter '{name}' hides the built-in {name}; choose another name",
                            where((name, "__key__")))
        if not name.isidentifier():
            raise UserError(f"parameter name '{name}' must be an identifier", where((name, "__key__")))
    env: dict = {}
    state: dict[str, int] = {}   # 1 being evaluated, 2 done

    def visit(name: str, path: list[str]) -> None:
        if state.get(name) == 2:
            return
        if state.get(name) == 1:
            cycle = path[path.index(name):] + [name]
            raise UserError(f"parameters form a cycle: {' -> '.join(cycle)}; "
                            "a parameter cannot depend on itself", where((cycle[0],)))
        state[name] = 1
        if name in given:
            env[name] = given[name]
        else:
            unknown = sorted(_names(section[name]) - set(section))
            if unknown:
                raise UserError(f"parameter '{name}': unknown name '{unknown[0]}'"
                                f"{did_you_mean(unknown[0], list(section) + sorted(CONSTANTS))}",
                                where((name,)))
            for dep in sorted(_deps(section[name], section)):
                visit(dep, path + [name])
            try:
                env[name] = parameter_value(section[name], env, f"parameter '{name}'")
            except ExpressionError as exc:
                raise UserError(f"parameter '{name}': {exc}", where((name,))) from None
            if _has_nan(env[name]):  # here, where it was set, not at the blocks that use it
                raise UserError(f"parameter '{name}' is NaN; every number must be finite",
                                where((name,)))
        state[name] = 2

    for name in section:
        visit(name, [])
    return env


def resolve(value: Any, kind: str, env: dict):
    """A block parameter's value with the parameters ``env`` substituted.

    Numbers stay as they are; expressions of ``float``/``int`` parameters are
    evaluated; a ``floats``/``matrix`` parameter may be a list parameter's
    bare name, or a list whose items are expressions. Raises
    :class:`ExpressionError`.
    """
    if kind in ("float", "int"):
        if isinstance(value, list):  # a vector parameter (e.g. gain k): resolve its entries
            return resolve(value, "matrix", env)
        return evaluate(value, env) if isinstance(value, str) else value
    if kind in ("floats", "matrix"):
        if isinstance(value, str) and value.strip() in env:
            return _plain(env[value.strip()])
        if isinstance(value, list):
            return [resolve(v, "matrix" if isinstance(v, list) else "float", env) for v in value]
        if isinstance(value, str):
            return evaluate(value, env)
    return value


def _plain(value):
    return [_plain(v) for v in value] if isinstance(value, list) else value


def check_target(parameters: dict | None, name: str, what: str, loc: Loc | None = None) -> None:
    """``params.NAME`` must name a parameter of the diagram."""
    names = list(parameters or {})
    if name not in names:
        where = "the diagram has no 'parameters:' section" if not names else \
            f"no parameter '{name}'{did_you_mean(name, names)}"
        raise UserError(f"{what}: {where}", loc)

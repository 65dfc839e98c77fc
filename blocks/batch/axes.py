"""Sweep axes: one swept ``BLOCK.PARAM`` (or ``params.NAME``) each, parsed from a
diagram's ``sweep:`` section or a ``--sweep`` argument (see :mod:`blocks.batch.variants`
for the syntax).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.errors import Loc, UserError
from ..core.model.arithmetic import ExpressionError, evaluate

KINDS = ("grid", "list", "uniform", "normal")
COMBINE = ("grid", "zip")
SYNTAX = ("write BLOCK.PARAM=START:STOP:COUNT, BLOCK.PARAM=[V1,V2,...], "
          "BLOCK.PARAM=uniform(LOW,HIGH) or BLOCK.PARAM=normal(MEAN,STD), "
          "e.g. plant.u0=1.2:1.8:7")
_RANDOM = re.compile(r"^(uniform|normal)\s*\((.*)\)$", re.S)
MAX_VARIANTS = 10_000_000


@dataclass(frozen=True)
class Axis:
    """One swept parameter: ``values`` for grid/list, ``args`` for random draws."""
    block: str
    param: str
    kind: str
    values: tuple[float, ...] = ()
    args: tuple[float, ...] = ()
    text: str = ""

    @property
    def target(self) -> str:
        return f"{self.block}.{self.param}"

    @property
    def random(self) -> bool:
        return self.kind in ("uniform", "normal")

    def describe(self) -> str:
        if self.kind == "grid":
            return f"{self.target}={self.values[0]:g}:{self.values[-1]:g}:{len(self.values)}"
        if self.kind == "list":
            return f"{self.target}=[{','.join(f'{v:g}' for v in self.values)}]"
        return f"{self.target}={self.kind}({self.args[0]:g},{self.args[1]:g})"


def _num(text: str, what: str, loc: Loc | None) -> float:
    if isinstance(text, bool):
        raise UserError(f"{what}: expected a number, got {text!r}", loc)
    if isinstance(text, (int, float)):
        return float(text)
    try:
        value = evaluate(str(text).strip())
    except ExpressionError as exc:
        raise UserError(f"{what}: {exc}", loc) from None
    if not np.isfinite(value):
        raise UserError(f"{what}: {text!r} is not a finite number", loc)
    return value


def split_target(key: str, what: str, loc: Loc | None) -> tuple[str, str]:
    """``BLOCK.PARAM`` as ``(block, param)``; a :class:`UserError` naming ``what`` if not."""
    parts = key.strip().split(".")
    if len(parts) != 2 or not all(p.strip() for p in parts):
        raise UserError(f"{what}: '{key}' is not BLOCK.PARAM; {SYNTAX}", loc)
    return parts[0].strip(), parts[1].strip()


def _grid(start, stop, count, what, loc) -> tuple[float, ...]:
    a, b = _num(start, what, loc), _num(stop, what, loc)
    try:
        n = _num(count, what, loc)
    except UserError:
        n = float("nan")
    if not (n == int(n) if np.isfinite(n) else False) or n < 1:
        raise UserError(f"{what}: the count of START:STOP:COUNT must be a whole number >= 1, "
                        f"got {count!r}", loc)
    if n == 1 and a != b:
        raise UserError(f"{what}: a grid of 1 point needs START == STOP; "
                        "use a list [V] for one value", loc)
    return tuple(float(v) for v in np.linspace(a, b, int(n)))


def _distribution(kind: str, args: list, what: str, loc) -> tuple[float, ...]:
    if len(args) != 2:
        name = "uniform(LOW,HIGH)" if kind == "uniform" else "normal(MEAN,STD)"
        raise UserError(f"{what}: write {name} with two numbers", loc)
    a, b = (_num(v, what, loc) for v in args)
    if kind == "uniform" and not a < b:
        raise UserError(f"{what}: uniform(LOW,HIGH) needs LOW < HIGH, got {a:g}, {b:g}", loc)
    if kind == "normal" and not b > 0:
        raise UserError(f"{what}: normal(MEAN,STD) needs STD > 0, got {b:g}", loc)
    return (a, b)


def parse_value(block: str, param: str, value: Any, what: str, loc: Loc | None = None) -> Axis:
    """An :class:`Axis` from a value: a string in the sweep syntax, a list or a mapping."""
    if isinstance(value, dict):  # YAML {grid: [a, b, n]}, {values: [...]}, {uniform: [a, b]}
        if len(value) != 1 or next(iter(value)) not in ("grid", "values", "uniform", "normal"):
            raise UserError(f"{what}: a mapping must have one key: grid: [START, STOP, COUNT], "
                            "values: [...], uniform: [LOW, HIGH] or normal: [MEAN, STD]", loc)
        key, args = next(iter(value.items()))
        if not isinstance(args, list):
            raise UserError(f"{what}: '{key}' takes a list, e.g. {key}: [1, 2"
                            f"{', 3' if key == 'grid' else ''}]", loc)
        if key == "values":
            value = args
        elif key == "grid":
            if len(args) != 3:
                raise UserError(f"{what}: grid: [START, STOP, COUNT] takes three numbers", loc)
            return Axis(block, param, "grid", _grid(*args, what, loc), text=str(value))
        else:
            return Axis(block, param, key, args=_distribution(key, args, what, loc),
                        text=str(value))
    if isinstance(value, list):
        if not value:
            raise UserError(f"{what}: the list of values is empty", loc)
        return Axis(block, param, "list", tuple(_num(v, what, loc) for v in value),
                    text=str(value))
    if not isinstance(value, str) or isinstance(value, bool):
        hint = ("; a grid START:STOP:COUNT of whole numbers must be quoted in YAML "
                "('1:10:5' reads as the base-60 integer 4205)" if isinstance(value, int) else "")
        raise UserError(f"{what}: {value!r} is one value, not a sweep (use --set for one "
                        f"value); {SYNTAX}{hint}", loc)
    text = value.strip()
    m = _RANDOM.match(text)
    if m:
        kind = m.group(1)
        return Axis(block, param, kind, args=_distribution(kind, m.group(2).split(","), what, loc),
                    text=text)
    if text.startswith("[") and text.endswith("]"):
        items = [s for s in (p.strip() for p in text[1:-1].split(","))]
        if not items or items == [""] or "" in items:
            raise UserError(f"{what}: '{text}' is not a list of numbers like [0.8,1,1.2]", loc)
        return Axis(block, param, "list", tuple(_num(v, what, loc) for v in items), text=text)
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise UserError(f"{what}: '{text}' is not START:STOP:COUNT; {SYNTAX}", loc)
        return Axis(block, param, "grid", _grid(*parts, what, loc), text=text)
    raise UserError(f"{what}: '{text}' is not a sweep (use --set for one value); {SYNTAX}", loc)


def parse_arg(text: str) -> Axis:
    """An axis from one ``--sweep BLOCK.PARAM=SPEC`` argument."""
    key, eq, value = text.partition("=")
    what = f"--sweep '{text}'"
    if not eq or not value.strip():
        raise UserError(f"{what}: {SYNTAX}")
    block, param = split_target(key, what, None)
    return parse_value(block, param, value.strip(), what)

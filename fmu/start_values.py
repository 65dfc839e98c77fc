"""FMU start values: ``start_values`` text (``"u0=1.8, z0=1"``) and the variables it sets.

Shared by the ``fmu`` block (:mod:`fmu.block`) and the FMU linearisation
(:mod:`fmu.linearize`), which set an FMU's parameters the same way.
"""
from __future__ import annotations

import math

from blocks.core.errors import did_you_mean
from blocks.core.model.arithmetic import ExpressionError, evaluate


def start_variable(by_name: dict, name: str, value, input_hint: str):
    """The model variable a start value ``name = value`` sets, or a ValueError saying why not."""
    if name not in by_name:
        params = [n for n, v in by_name.items() if v.causality == "parameter"]
        raise ValueError(f"no variable '{name}'{did_you_mean(name, params)}")
    v = by_name[name]
    if v.causality != "parameter":
        raise ValueError(f"'{name}' is {'an' if v.causality[0] in 'aeiou' else 'a'} "
                         f"{v.causality}, not a parameter"
                         + (f"; {input_hint}" if v.causality == "input" else ""))
    if (v.type in ("Integer", "Enumeration") and isinstance(value, (int, float))
            and value != int(value)):
        raise ValueError(f"'{name}' is an Integer, got {value!r}")
    return v


def parse_start_items(text: str | dict | None) -> list[tuple[str, object]]:
    """``"u0=1.8, tag=abc"`` (or a mapping) as ``[("u0", "1.8"), ("tag", "abc")]``, unevaluated.

    Raises :class:`ValueError` naming an item that is not ``name=value``.
    """
    if text is None:
        return []
    if isinstance(text, dict):
        return list(text.items())
    items = []
    for part in (p.strip() for p in str(text).replace(";", ",").split(",")):
        if not part:
            continue
        name, eq, value = part.partition("=")
        if not eq or not name.strip():
            raise ValueError(f"'{part}' is not name=value")
        items.append((name.strip(), value.strip()))
    return items


def start_number(name: str, value):
    """One start value as a number or bool: arithmetic (``pi/6``) or ``true``/``false``."""
    if isinstance(value, bool):
        return value
    if isinstance(value, (int, float)):
        out = value
    elif isinstance(value, str) and value.lower() in ("true", "false"):
        return value.lower() == "true"
    else:
        try:
            out = evaluate(str(value))
        except ExpressionError as exc:
            raise ValueError(f"value of '{name}': {exc}") from None
    if not math.isfinite(out):
        raise ValueError(f"value of '{name}' must be finite, got {out}")
    return out


def parse_start_values(text: str | dict | None) -> dict[str, float | int | bool]:
    """``"u0=1.8, h_int=5e-4"`` (or a mapping) as ``{"u0": 1.8, "h_int": 0.0005}``.

    Values may be arithmetic (``pi/6``) or ``true``/``false``. Raises
    :class:`ValueError` with a message naming the bad item.
    """
    return {name: start_number(name, value) for name, value in parse_start_items(text)}

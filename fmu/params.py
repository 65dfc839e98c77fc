"""Which block parameters an exported FMU can take as run-time (tunable) parameters.

A scalar ``float`` parameter is *tunable* when the block's run-time methods
are all it enters: the block built and initialised again with that one value
changed has every other attribute (ports, state declarations, tables,
values derived in ``setup``/``initialize``) unchanged. Its value is then read
by the generated C from the FMU's variable array (the traced methods get a
symbol for it, see :func:`blocks.core.compile.c_loop.generate`). A scalar float that
changes nothing but one entry of the block's initial state, by the same
value (an initial depth ``z0``, the ANFSMC's initial gains ``Kp``), is a
*fixed* parameter: the FMU sets that state from it at initialisation.
Every other numeric parameter (integers, lists, strings, and floats that
``setup`` turns into coefficients, tables or port shapes) is folded into
the C as a constant and shown in the FMU as a constant.

Changing a tunable parameter in the FMU changes that attribute only: a
parameter whose default the block derives from it in ``setup`` (say the
ANFSMC's ``Kp_min = 0.5 Kp``) keeps its exported value.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from blocks.core.run.simulator import RunContext


@dataclass
class BlockParam:
    """One parameter of one block, as the FMU shows it."""
    block: str        # the block's name (dotted inside a subsystem)
    attr: str         # the parameter's name (the block attribute)
    value: float
    unit: str
    doc: str
    tunable: bool
    initial: tuple[str, int] | None = None  # fixed: ("continuous"|"discrete", state index)


def _same(a, b, depth: int = 0) -> bool:
    if depth > 6:
        return True
    if a is b:
        return True
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        try:
            return bool(np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True))
        except TypeError:
            return bool(np.array_equal(np.asarray(a), np.asarray(b)))
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    if isinstance(a, (int, str, bool, type(None), complex, float)):
        return type(a) is type(b) and a == b
    if isinstance(a, (list, tuple)):
        return (type(a) is type(b) and len(a) == len(b)
                and all(_same(x, y, depth + 1) for x, y in zip(a, b)))
    if isinstance(a, dict):
        return (isinstance(b, dict) and a.keys() == b.keys()
                and all(_same(a[k], b[k], depth + 1) for k in a))
    if callable(a) and not hasattr(a, "__dict__"):
        return True  # a builtin or a bound method: no data of its own
    if type(a) is not type(b):
        return False
    if hasattr(a, "__dict__"):
        if callable(a) and not isinstance(a, type) and hasattr(a, "__func__"):
            return True
        return _same(vars(a), vars(b), depth + 1)
    return a == b


def _state(block, context) -> dict:
    block.initialize(context)
    return {k: v for k, v in vars(block).items() if k not in ("param_values", "given_values", "ops")}


def _probe_value(spec, value: float) -> float | None:
    """A value of the parameter other than ``value`` that its declaration allows."""
    for cand in (value * 1.25 + 0.125, value * 0.8 - 0.0625, value + 1.0, value - 1.0):
        lo, hi = spec.min, spec.max
        if lo is not None and (cand < lo or (spec.open_min and cand == lo)):
            continue
        if hi is not None and (cand > hi or (spec.open_max and cand == hi)):
            continue
        if cand != value and math.isfinite(cand):
            return cand
    return None


def block_params(block, context: RunContext) -> list[BlockParam]:
    """Every numeric parameter of an initialised ``block``, each marked tunable or not."""
    cls = type(block)
    base = _state(block.rebuilt(), context)  # with the widths the diagram gave it
    out = []
    for attr, spec in cls.params.items():
        value = getattr(block, attr, None)
        if spec.kind not in ("float", "int") or isinstance(value, bool) \
                or not isinstance(value, (int, float)) or not math.isfinite(value):
            continue
        tunable, initial = False, None
        probe = _probe_value(spec, float(value)) if spec.kind == "float" else None
        if probe is not None:
            try:
                other = block.rebuilt({attr: probe})
                state = _state(other, context)
            except Exception:  # noqa: BLE001 - a value the block refuses: keep it fixed
                state = None
            if state is not None and getattr(other, attr) == probe:
                state[attr] = base[attr]
                diff = [k for k in base if not _same(base[k], state.get(k))] \
                    if state.keys() == base.keys() else [None]
                tunable = not diff
                if diff in (["continuous"], ["discrete"]):
                    initial = _initial_entry(base[diff[0]], state[diff[0]], value, probe)
                    initial = initial and (diff[0], initial[0])
        out.append(BlockParam(block.name, attr, float(value), spec.unit, spec.doc, tunable,
                              initial if not tunable else None))
    return out


def _initial_entry(a, b, value, probe):
    """(i,) if state declarations a and b differ only in initial[i], value vs probe."""
    if a is None or b is None or a.names != b.names or a.period != b.period:
        return None
    changed = [i for i, (x, y) in enumerate(zip(a.initial, b.initial)) if not _same(x, y)]
    if len(changed) == 1 and len(a.initial) == len(b.initial):
        i = changed[0]
        if _same(float(a.initial[i]), float(value)) and _same(float(b.initial[i]), probe):
            return (i,)
    return None

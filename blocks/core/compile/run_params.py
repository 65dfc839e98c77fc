"""Block parameters read by the compiled C loop at run time instead of being folded.

Every float attribute of a traced block (its parameters, and what ``setup`` or
``initialize`` derived from them) becomes an element ``P[j]`` of an array the
loop reads: a run with other values passes another array and reuses the
compiled library. Only a structural change (an int, a bool, a string, an
array's shape, the wiring) changes the C source.

The arithmetic is the same: the trace folds an operation only when all its
operands are constants, with the same IEEE double operation the C does at run
time (no algebraic identities such as ``x * 1 -> x``), so reading a value from
``P`` instead of a literal gives the same bits.

A block whose Python code needs a parameter as a Python number (it branches on
it, converts it with ``float()`` or ``math.*``) keeps all its values folded: a
probe trace with symbols for its attributes decides.
"""
from __future__ import annotations

import numpy as np

from .trace import BoundTrace, Graph

__all__ = ["is_tunable", "tunable_attributes", "run_time_params", "values_of"]


def is_tunable(value) -> bool:
    """A float (Python's or numpy's; not a bool, an int or an array): read from ``P``."""
    return isinstance(value, (float, np.floating))


def tunable_attributes(block) -> list[str]:
    """The block's float attributes (:func:`is_tunable`), in definition order."""
    return [k for k, v in vars(block).items() if is_tunable(v)]


def _traces_with_symbols(block, attrs: list[str], lanes) -> bool:
    g = Graph(lanes)
    bound = BoundTrace(block)
    try:
        for a in attrs:
            setattr(block, a, g.leaf(f"probe_p_{a}"))
        t = g.leaf("probe_t")
        u = tuple(g.leaf(f"probe_u{i}") for i in range(len(block.inputs)))
        n = len(block.discrete.initial) if block.is_discrete else len(block.continuous.names)
        x = tuple(g.leaf(f"probe_x{i}") for i in range(n))
        if block.outputs:
            bound.call("output", t, x, u)
        if block.continuous.names:
            bound.call("derivatives", t, x, u)
        if block.is_discrete:
            bound.call("update", t, x, u)
        return True
    except Exception:  # any failure on symbols (TraceError or other): keep the values folded
        return False
    finally:
        bound.restore()


def run_time_params(blocks, skip, lanes, array: str = "P"
                    ) -> tuple[dict[int, dict[str, str]], list[tuple[int, str]]]:
    """``({block: {attribute: "P[j]"}}, [(block, attribute) for j])`` for the blocks not in
    ``skip`` whose code traces with symbols for their float attributes."""
    params: dict[int, dict[str, str]] = {}
    order: list[tuple[int, str]] = []
    for b, blk in enumerate(blocks):
        if b in skip:
            continue
        attrs = tunable_attributes(blk)
        if attrs and _traces_with_symbols(blk, attrs, lanes):
            params[b] = {}
            for a in attrs:
                params[b][a] = f"{array}[{len(order)}]"
                order.append((b, a))
    return params, order


def values_of(blocks, order: list[tuple[int, str]]) -> np.ndarray:
    """The current values of the run-time parameters, in ``P``'s order (0 where unread)."""
    return np.array([float(getattr(blocks[b], a)) if a is not None else 0.0
                     for b, a in order] or [0.0], dtype=float)

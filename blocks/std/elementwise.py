"""Helpers of the element-wise blocks: widths, scalar expansion and vector parameters.

An element-wise block (gain, sum, product, saturation, integrator) takes inputs of
inherited width: each is a scalar (width 1, used for every element) or of the
block's width n, and its output has width n. At width 1 the blocks keep their
scalar expressions, so diagrams without vectors compute exactly as before.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.model.block import Param

__all__ = ["VectorParam", "common_width", "split_inputs", "per_element", "as_array"]


@dataclass(frozen=True)
class VectorParam(Param):
    """A ``float`` parameter that may also be a list (one value per element) or, with
    ``matrix=True``, a list of rows. A number stays a float (or a batch's array)."""
    matrix: bool = False

    def coerce(self, value: Any, what: str) -> Any:
        if isinstance(value, (list, tuple)):
            rows = bool(value) and all(isinstance(v, (list, tuple)) for v in value)
            if rows and not self.matrix:
                raise ValueError(f"{what} must be a number or a list of numbers, got a matrix")
            kind = "matrix" if rows else "floats"
            out = Param(self.default, kind=kind, min=self.min, max=self.max,
                        open_min=self.open_min, open_max=self.open_max,
                        allow_inf=self.allow_inf).coerce(value, what)
            if not out or (rows and not out[0]):
                raise ValueError(f"{what} must not be empty")
            return out
        return super().coerce(value, what)

    def describe(self) -> str:
        text = super().describe()
        extra = ("a number, a list (one per element) or a matrix (list of rows)"
                 if self.matrix else "a number or a list (one per element)")
        return text.replace("[float", f"[float | list{' | matrix' if self.matrix else ''}", 1) \
            + f" ({extra})"


def common_width(block, names, extra: int = 1) -> int:
    """The width of element-wise inputs ``names``: the largest (and ``extra``, e.g. a
    list parameter's length); others must be 1 or equal to it (else a width error)."""
    widths = [block.input_width(n) for n in names] + [extra]
    n = max(widths)
    bad = [f"{name} has width {w}" for name, w in zip(names, widths) if w not in (1, n)]
    if bad:
        block.width_error(f"element-wise inputs must have one width (or width 1, a "
                          f"scalar used for every element): {', '.join(bad)}, another {n}")
    return n


def split_inputs(block, u, n: int) -> list:
    """The flat input tuple ``u`` as one n-element list per declared input (a scalar
    input repeated n times)."""
    out, at = [], 0
    for group in block.input_groups.values():
        part = list(u[at:at + group.width])
        at += group.width
        out.append(part * n if group.width == 1 else part)
    return out


def per_element(value, n: int, what: str, block) -> list:
    """A number or list parameter as n values (a list must have n entries)."""
    if isinstance(value, tuple):
        if len(value) not in (1, n):
            block.width_error(f"{what} has {len(value)} entries, the signal has width {n}")
            return list(value[:1]) * n if len(value) < n else list(value[:n])
        return list(value) * (n if len(value) == 1 else 1)
    return [value] * n


def as_array(value) -> np.ndarray:
    """A number or a list parameter as a float array (for checks)."""
    return np.asarray(value, dtype=float) if not isinstance(value, np.ndarray) else value

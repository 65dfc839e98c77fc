"""The compiled derivative function of a variable-step run on the C backend.

:func:`c_derivatives` compiles :mod:`blocks.core.compile.c_rhs` for a
:class:`~blocks.core.run.events.ModalPlan` and wraps it as ``deriv(t, X)`` (the
signature of the Python function), one ctypes call per evaluation into preallocated
buffers. Runs with moded blocks (zero crossings) keep the Python function.
"""
from __future__ import annotations

import ctypes
from typing import Callable

import numpy as np

from ..compile import c_compiler
from ..compile.c_rhs import rhs_source

__all__ = ["CDerivatives", "c_derivatives"]

_P = ctypes.c_void_p


class CDerivatives:
    """``deriv(t, X)`` through the compiled ``dv_rhs``, reading the plan's ``S`` and ``tk``."""

    def __init__(self, fn, S: list, tk: list, n_states: int, tables: list[np.ndarray]):
        self.fn, self.S_list, self.tk = fn, S, tk
        self.S = np.zeros(max(1, len(S)))
        self.K = np.zeros(max(1, n_states))
        self.n = n_states
        self.tables = [np.ascontiguousarray(a, dtype=float) for a in tables]
        self.T = (_P * max(1, len(self.tables)))(*[a.ctypes.data for a in self.tables])
        self.TN = np.array([a.size for a in self.tables] or [0], dtype=np.int64)
        self._ptrs = (self.S.ctypes.data, self.K.ctypes.data, ctypes.cast(self.T, _P),
                      self.TN.ctypes.data)

    def __call__(self, t: float, X) -> np.ndarray:
        X = np.ascontiguousarray(X, dtype=float)
        self.S[:len(self.S_list)] = self.S_list
        Sp, Kp, Tp, TNp = self._ptrs
        self.fn(t, self.tk[0], X.ctypes.data, Sp, Kp, Tp, TNp)
        return self.K[:self.n].copy()


def c_derivatives(plan) -> tuple[Callable | None, str]:
    """The compiled ``deriv`` of ``plan`` (blocks initialized) and its C source, or None
    and why the Python function serves (moded blocks, a block without a C form)."""
    if plan.moded:
        names = ", ".join(f"'{plan.blocks[b].name}'" for b in plan.moded)
        return None, (f"blocks {names} have zero crossings: their modes are evaluated in "
                      "Python")
    src = rhs_source(plan.s, plan.minor, plan.continuous)
    if src.why:
        return None, src.why
    lib, _ = c_compiler.load(src.source)
    fn = lib.dv_rhs
    fn.restype = None
    fn.argtypes = [ctypes.c_double, ctypes.c_double, _P, _P, _P, _P, _P]
    rows = src.table_rows or []
    deriv = CDerivatives(fn, plan.S, plan.tk, plan.s.n_states, src.tables or [])
    deriv.TN[:len(rows)] = rows
    return deriv, src.source

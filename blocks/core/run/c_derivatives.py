"""The compiled derivative function of a variable-step run on the C backend.

:func:`c_derivatives` compiles :mod:`blocks.core.compile.c_rhs` for a
:class:`~blocks.core.run.events.ModalPlan` and wraps it as ``deriv(t, X)`` (the
signature of the Python function), one ctypes call per evaluation into preallocated
buffers. With moded blocks (zero crossings) there is one compiled function per
combination of their modes (held between events), compiled when it first occurs; a
combination whose arithmetic does not trace uses the Python function (see ``notes``).
"""
from __future__ import annotations

import ctypes
import operator
from typing import Callable

import numpy as np

from ..compile import c_compiler
from ..compile.c_rhs import RhsSource, rhs_refusal, rhs_source

__all__ = ["CDerivatives", "c_derivatives"]

_P = ctypes.c_void_p


class _Compiled:
    """One loaded ``dv_rhs`` and the tables it reads."""

    def __init__(self, src: RhsSource, nx: int):
        self.nx = nx
        lib, _ = c_compiler.load(src.source)
        self.fn = fn = lib.dv_rhs
        fn.restype = None
        fn.argtypes = None  # the arguments are ready c_void_p: no conversion per call
        self.tables = [np.ascontiguousarray(a, dtype=float) for a in src.tables or []]
        self.T = (_P * max(1, len(self.tables)))(*[a.ctypes.data for a in self.tables])
        self.TN = np.array(src.table_rows or [0], dtype=np.int64)
        self.n_read = m = len(src.read or [])
        self.A = np.zeros(2 + nx + m)
        self.K = np.zeros(max(1, nx))
        self.dx = self.K[:nx]
        self.get = operator.itemgetter(*src.read) if m else None
        self.args = (_P(self.A.ctypes.data), _P(self.K.ctypes.data), ctypes.cast(self.T, _P),
                     _P(self.TN.ctypes.data))

    def __call__(self, t: float, tk: float, X, S: list) -> np.ndarray:
        A, nx, m = self.A, self.nx, self.n_read
        A[0] = t
        A[1] = tk
        A[2:2 + nx] = X
        if m == 1:
            A[2 + nx] = self.get(S)
        elif m:
            A[2 + nx:] = self.get(S)
        self.fn(*self.args)
        return self.dx.copy()


class CDerivatives:
    """``deriv(t, X)`` through the compiled ``dv_rhs``, reading the plan's ``S``, ``tk``
    and (moded blocks) ``mode``."""

    def __init__(self, plan):
        self.plan, self.S_list, self.tk = plan, plan.S, plan.tk
        self.moded = [b for b in plan.moded if b in set(plan.minor) | set(plan.continuous)]
        self.n = plan.s.n_states
        self._python_fn: Callable | None = None
        self.by_modes: dict = {}
        self.sources: list[str] = []
        self.notes: list[str] = []

    def _key(self):
        key = tuple(map(self.plan.mode.get, self.moded))
        try:
            hash(key)
        except TypeError:
            key = repr(key)
        return key

    def _compile(self, key):
        modes = {b: self.plan.mode.get(b) for b in self.moded}
        src = rhs_source(self.plan.s, self.plan.minor, self.plan.continuous, modes)
        if src.why:
            self.notes.append(f"modes {key}: derivatives in Python ({src.why})")
            self.by_modes[key] = None
            return None
        self.sources.append(src.source)
        c = self.by_modes[key] = _Compiled(src, self.n)
        return c

    def __call__(self, t: float, X):
        key = self._key() if self.moded else ()
        c = self.by_modes[key] if key in self.by_modes else self._compile(key)
        if c is None:
            if self._python_fn is None:
                self._python_fn = self.plan.python_derivatives()[0]
            return self._python_fn(t, X)
        return c(t, self.tk[0], X, self.S_list)


def c_derivatives(plan) -> tuple[CDerivatives | None, str]:
    """The compiled ``deriv`` of ``plan`` (blocks initialized; each mode combination
    compiled when it first occurs), or None and why the Python function serves."""
    why = rhs_refusal(plan.blocks, list(dict.fromkeys(plan.minor + plan.continuous)))
    if why:
        return None, why
    return CDerivatives(plan), ""

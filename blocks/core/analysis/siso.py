"""Single-input single-output state-space arithmetic in numpy, for the checks that
``divesim run`` does without importing python-control (about 2 s of CPU).

A system is a tuple ``(A, B, C, D)`` of 2-d arrays (B one column, C one row).
``divesim check`` and ``divesim linearize`` keep python-control for their
margins and reports; the tests compare these functions with it.
"""
from __future__ import annotations

import numpy as np

__all__ = ["ss", "pade", "series", "feedback_poles", "zeros"]


def ss(A, B, C, D):
    """``(A, B, C, D)`` as float arrays of the SISO shapes."""
    A = np.atleast_2d(np.asarray(A, float))
    n = A.shape[0] if A.size else 0
    A = A.reshape(n, n)
    return (A, np.asarray(B, float).reshape(n, 1), np.asarray(C, float).reshape(1, n),
            np.asarray(D, float).reshape(1, 1))


def pade(delay: float):
    """The 2nd-order Padé approximation of ``exp(-delay s)`` as a system:
    (1 - s T/2 + s^2 T^2/12) / (1 + s T/2 + s^2 T^2/12)."""
    a1, a0 = 6.0 / delay, 12.0 / delay ** 2          # den s^2 + a1 s + a0; num s^2 - a1 s + a0
    A = np.array([[0.0, 1.0], [-a0, -a1]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[0.0, -2.0 * a1]])                  # num - den = -2 a1 s
    return ss(A, B, C, [[1.0]])


def series(first, second):
    """``second`` after ``first`` (the output of ``first`` drives ``second``)."""
    A1, B1, C1, D1 = first
    A2, B2, C2, D2 = second
    n1, n2 = A1.shape[0], A2.shape[0]
    A = np.block([[A1, np.zeros((n1, n2))], [B2 @ C1, A2]])
    B = np.vstack([B1, B2 @ D1])
    C = np.hstack([D2 @ C1, C2])
    return ss(A, B, C, D2 @ D1)


def feedback_poles(L) -> np.ndarray:
    """Poles of ``L`` closed by unity negative feedback, ``L / (1 + L)``."""
    A, B, C, D = L
    gain = 1.0 + float(D[0, 0])
    if A.size == 0:
        return np.zeros(0, complex)
    return np.linalg.eigvals(A - B @ C / gain).astype(complex)


def zeros(system) -> np.ndarray:
    """Transmission zeros: the roots of ``C adj(sI - A) B + D det(sI - A)``, from
    ``det(sI - A + B C) - det(sI - A)`` (a rank-one update), sorted by real part."""
    A, B, C, D = system
    den = np.poly(A) if A.size else np.ones(1)
    num = (np.poly(A - B @ C) - den if A.size else np.zeros(1)) + float(D[0, 0]) * den
    nz = np.flatnonzero(np.abs(num) > 1e-12 * np.max(np.abs(num), initial=0.0))
    if nz.size == 0:
        return np.zeros(0, complex)
    roots = np.roots(num[nz[0]:]).astype(complex)
    return roots[np.lexsort((roots.imag, roots.real))]

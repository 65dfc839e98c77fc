"""A branch-free ``np.interp`` for loops over lanes: bucket table, then a few compares.

``dv_interp_np`` (:data:`blocks.core.compile.c_emit.PRELUDE`) finds a point's
segment by a binary search, a loop whose trip count differs between lanes:
a vectoriser cannot run it over the lanes. :data:`HELPER` finds the same
segment without a branch: the range ``[xp[0], xp[n-1]]`` is cut into ``nb``
buckets of equal width, a table gives each bucket's first candidate segment,
and :data:`STEPS` compares ``i += (x >= xp[i + 1])`` move to the segment
(the last ``j`` with ``xp[j] <= x``, as the binary search). The value is then
the same formula on the same doubles, so the same bits.

:func:`build` makes the table and proves it: the bucket of ``x`` is computed
as ``min(nb - 1, (int)((x - xp[0]) * inv))`` in C and in numpy with the same
IEEE operations, a non-decreasing function of ``x``; a point of segment ``j``
(``xp[j] <= x < xp[j + 1]``) falls in a bucket ``b`` with
``f(xp[j]) <= b <= f(xp[j + 1])``, so ``start[b]`` is the first segment whose
right end maps to ``b`` or later, and the compares needed are at most the
largest ``last[b] - start[b]`` (``last[b]``: the last segment whose left end
maps to ``b`` or before). The number of buckets doubles until that is at
most :data:`STEPS`; a table that would need more than :data:`MAX_BUCKETS`
(or is not sorted and finite) gets ``ok = 0`` and the loop keeps the binary
search.
"""
from __future__ import annotations

import numpy as np

__all__ = ["STEPS", "MAX_BUCKETS", "HELPER", "build"]

#: compares after the bucket's first candidate (a compile-time constant: unrolled)
STEPS = 4
#: the most buckets a table may have (int32 each)
MAX_BUCKETS = 1 << 17

_STEP = "    i += (xc >= xp[i + 1]);\n"

#: the C helper (after PRELUDE); ``lo, hi, f0, fn`` are xp[0], xp[n-1], fp[0], fp[n-1]
#: loaded before the lanes' loop (a load of them inside stops the vectoriser)
HELPER = ("""
/* dv_interp_np's value, its segment found by a bucket table and STEPS compares */
static inline __attribute__((always_inline)) double dv_interp_nb(
    double x, const double *xp, const double *fp, double lo, double hi, double f0, double fn,
    double inv, int nbm1, const int32_t *start) {
    const double xc = ((x >= lo) & (x < hi)) ? x : lo;
    int b = (int)((xc - lo) * inv);
    b = b > nbm1 ? nbm1 : b;
    int i = start[b];
""" + _STEP * STEPS + """    const double slope = (fp[i + 1] - fp[i]) / (xp[i + 1] - xp[i]);
    double r = slope * (x - xp[i]) + fp[i];
    const double r2 = slope * (x - xp[i + 1]) + fp[i + 1];
    r = (r != r) ? ((r2 != r2 && fp[i] == fp[i + 1]) ? fp[i] : r2) : r;
    r = x < lo ? f0 : r;
    r = x >= hi ? fn : r;
    return x != x ? x : r;
}
""")


def _bucket(x: np.ndarray, lo: float, inv: float, nb: int) -> np.ndarray:
    """The bucket index C computes for each ``x >= lo`` (same operations, same order)."""
    return np.minimum(nb - 1, np.floor((x - lo) * inv)).astype(np.int64)


def build(xp) -> tuple[np.ndarray, np.ndarray]:
    """(header ``[ok, inv, nb - 1]`` as doubles, the buckets' first segments as int32).

    ``ok`` is 0 (and the loop must use the binary search) when ``xp`` is not a
    finite non-decreasing table of at least 2 points with ``xp[-1] > xp[0]``, or
    when :data:`MAX_BUCKETS` buckets would still need more than :data:`STEPS` compares.
    """
    xp = np.ascontiguousarray(xp, dtype=float)
    n = xp.size
    refused = (np.array([0.0, 0.0, 0.0]), np.zeros(1, dtype=np.int32))
    if n < 2 or not np.all(np.isfinite(xp)) or np.any(xp[1:] < xp[:-1]):
        return refused
    lo, hi = float(xp[0]), float(xp[-1])
    width = hi - lo
    if not (width > 0 and np.isfinite(width)):
        return refused
    nb = 1 << max(0, int(n - 1).bit_length())
    while nb <= MAX_BUCKETS:
        inv = nb / width
        if np.isfinite(inv) and (width * inv) < 2.0 ** 31:
            f = _bucket(xp, lo, inv, nb)
            b = np.arange(nb)
            start = np.minimum(np.searchsorted(f[1:], b, side="left"), n - 2)
            last = np.searchsorted(f[:-1], b, side="right") - 1
            if int(np.max(last - start)) <= STEPS:
                return np.array([1.0, inv, float(nb - 1)]), start.astype(np.int32)
        nb *= 2
    return refused

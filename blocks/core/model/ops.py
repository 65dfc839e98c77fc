"""Math for block code that runs on plain floats or on arrays of variants.

A block computes with ``self.ops`` instead of ``math`` or ``numpy``. In a
single run ``ops`` is :data:`SCALAR` (floats and :mod:`math`, fast in a
Python loop); in a batch run it is :data:`ARRAY` and every signal, state and
swept parameter is a numpy array with one entry per variant. Block code must
therefore branch on signal values only through ``ops.where``/``ops.clip``.
The C backend runs the same code on symbols (:data:`blocks.core.compile.trace.TRACE`)
to generate the block's C form; code that turns a signal into a Python
float, int or bool (``math.sin(x)``, ``if x > 0``) makes the block
Python-only there (docs/c-backend.md).
"""
from __future__ import annotations

import bisect
import math
from types import SimpleNamespace

import numpy as np

__all__ = ["SCALAR", "ARRAY"]


def _clip(x, lo, hi):
    # NaN falls through both comparisons and stays NaN, so divergence is seen.
    return lo if x < lo else (hi if x > hi else x)


def _where(cond, a, b):
    return a if cond else b


def _sign(x):
    # x itself for 0 and NaN; no bool arithmetic (numpy bools cannot subtract)
    return 1.0 if x > 0 else (-1.0 if x < 0 else x)


def _interp_scalar(x, xp, fp):
    """np.interp for one float with sorted Python lists ``xp`` and ``fp``."""
    if x <= xp[0]:
        return fp[0]
    if x >= xp[-1]:
        return fp[-1]
    if x != x:
        return x
    i = bisect.bisect_right(xp, x) - 1
    x0 = xp[i]
    return fp[i] + (fp[i + 1] - fp[i]) * (x - x0) / (xp[i + 1] - x0)


def _lookup_scalar(table, i):
    """``table[i]``: an entry of a per-run table (e.g. pre-drawn noise) by a signal index."""
    return table[int(i)]


def _bipolar_sigmoid(x):
    # 2 / (1 + exp(-x)) - 1 == tanh(x / 2), without overflow for large |x|.
    return math.tanh(0.5 * x)


SCALAR = SimpleNamespace(
    name="scalar", sin=math.sin, cos=math.cos, asin=math.asin, tan=math.tan,
    tanh=math.tanh,
    exp=math.exp, sqrt=math.sqrt, abs=abs, sign=_sign, clip=_clip, where=_where,
    minimum=min, maximum=max, interp=_interp_scalar, isfinite=math.isfinite,
    floor=math.floor, bipolar_sigmoid=_bipolar_sigmoid, lookup=_lookup_scalar,
)


def _interp_array(x, xp, fp):
    return np.interp(x, xp, fp)


def _lookup_array(table, i):
    # table[i[v], v] for every variant v: a table has one column per variant
    return np.take_along_axis(table, i.astype(int)[None, :], axis=0)[0]


def _bipolar_array(x):
    return np.tanh(0.5 * x)


try:  # the ufunc behind np.clip, without its Python argument checks (same bits, 3x faster)
    from numpy._core.umath import clip as _clip_array
except ImportError:  # numpy < 2
    try:
        from numpy.core.umath import clip as _clip_array
    except ImportError:
        _clip_array = np.clip


ARRAY = SimpleNamespace(
    name="array", sin=np.sin, cos=np.cos, asin=np.arcsin, tan=np.tan, tanh=np.tanh,
    exp=np.exp,
    sqrt=np.sqrt, abs=np.abs, sign=np.sign, clip=_clip_array, where=np.where,
    minimum=np.minimum, maximum=np.maximum, interp=_interp_array,
    isfinite=np.isfinite, floor=np.floor, bipolar_sigmoid=_bipolar_array,
    lookup=_lookup_array,
)

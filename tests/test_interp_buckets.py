"""The lane kernel's branch-free np.interp (blocks/core/compile/interp_buckets.py).

Compiled with the kernel's options in a vectorised loop and compared bit for bit
with numpy.interp (the independent reference) on random tables: random points,
the nodes themselves, their floating-point neighbours, the ends, NaN and
infinities. Also: the tables it must refuse (the loop then keeps the binary
search), and a batch whose table is refused gives the lane-by-lane bits.
"""
from __future__ import annotations

import ctypes
import shutil

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from blocks.core import Diagram, Simulator
from blocks.core.compile import c_compiler, c_split, interp_buckets as ib
from blocks.core.compile.c_emit import PRELUDE
from blocks.std.dynamic import Integrator
from blocks.std.lookup import Lookup1D
from blocks.std.math import Gain, Sum
from blocks.std.sources import Step

pytestmark = pytest.mark.skipif(not (shutil.which("cc") or shutil.which("gcc")),
                                reason="needs a C compiler")

_TEST = r"""
void dv_test(const double *x, double *out, int64_t m, const double *xp, const double *fp,
             int64_t n, const double *h, const int32_t *s) {
    const double lo = xp[0], hi = xp[n - 1], f0 = fp[0], fn = fp[n - 1], inv = h[1];
    const int nb = (int)h[2];
    #pragma omp simd
    for (int64_t j = 0; j < m; j++)
        out[j] = dv_interp_nb(x[j], xp, fp, lo, hi, f0, fn, inv, nb, s);
}
"""
_P = ctypes.POINTER(ctypes.c_double)


@pytest.fixture(scope="module")
def helper():
    source = (f"{c_split.FLAGS_MARK} {' '.join(c_split.KERNEL_FLAGS)} */\n"
              + PRELUDE + ib.HELPER + _TEST)
    lib, _ = c_compiler.load(source)
    fn = lib.dv_test
    fn.restype = None

    def run(x, xp, fp):
        head, starts = ib.build(xp)
        assert head[0] == 1.0, "the table was refused"
        x, xp, fp = (np.ascontiguousarray(a, dtype=float) for a in (x, xp, fp))
        out = np.empty_like(x)
        fn(x.ctypes.data_as(_P), out.ctypes.data_as(_P), ctypes.c_int64(x.size),
           xp.ctypes.data_as(_P), fp.ctypes.data_as(_P), ctypes.c_int64(xp.size),
           head.ctypes.data_as(_P), starts.ctypes.data_as(ctypes.c_void_p))
        return out
    return run


def _points(xp: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    lo, hi = xp[0], xp[-1]
    span = hi - lo
    near = np.concatenate([np.nextafter(xp, -np.inf), xp, np.nextafter(xp, np.inf)])
    mid = (xp[:-1] + xp[1:]) / 2
    rand = rng.uniform(lo - 0.1 * span, hi + 0.1 * span, 500)
    edges = [lo, hi, np.nan, np.inf, -np.inf, lo - span, hi + span, -0.0, 0.0]
    return np.concatenate([near, mid, rand, edges])


def _same(a, b) -> bool:
    return np.array_equal(a, b, equal_nan=True) and np.array_equal(np.signbit(a), np.signbit(b))


@settings(max_examples=60, deadline=None)
@given(n=st.integers(2, 400), seed=st.integers(0, 2**32 - 1),
       spread=st.floats(0.0, 8.0), repeats=st.booleans())
def test_the_same_bits_as_numpy_interp_on_random_tables(helper, n, seed, spread, repeats):
    rng = np.random.default_rng(seed)
    # widths spread over `spread` decades (an adaptive grid), some zero (a repeated node)
    widths = 10.0 ** rng.uniform(-spread, 0.0, n - 1)
    if repeats:
        widths[rng.random(n - 1) < 0.05] = 0.0
        widths[0] = max(widths[0], 1e-3)
    xp = rng.uniform(-10, 10) + np.concatenate([[0.0], np.cumsum(widths)]) * rng.uniform(0.01, 100)
    fp = rng.normal(size=n) * 10.0 ** rng.uniform(-3, 3)
    if xp[-1] <= xp[0] or ib.build(xp)[0][0] == 0.0:
        return  # refused tables: see below
    x = _points(xp, rng)
    assert _same(helper(x, xp, fp), np.interp(x, xp, fp))


def test_the_dyadic_grid_with_kinks_like_an_adaptive_table(helper):
    # a dyadic grid refined near 0 (spacings 6.1e-5 .. 2e-3) plus kinks off the grid
    coarse = np.linspace(-1, 1, 1025)
    fine = np.linspace(-0.1, 0.1, 3277)
    kinks = np.array([-0.3333, 0.01234567, 0.7071067811865476])
    xp = np.unique(np.concatenate([coarse, fine, kinks]))
    fp = np.tanh(5 * xp) + 0.1 * np.abs(xp)
    x = _points(xp, np.random.default_rng(1))
    assert _same(helper(x, xp, fp), np.interp(x, xp, fp))
    head, starts = ib.build(xp)
    assert head[0] == 1.0 and starts.size <= ib.MAX_BUCKETS


@pytest.mark.parametrize("xp", [
    [1.0],                                 # too short
    [0.0, 2.0, 1.0],                       # not sorted
    [0.0, np.nan, 1.0],                    # not finite
    [0.0, np.inf],
    [3.0, 3.0, 3.0],                       # no width
    [-1e308, 1e308],                       # its width overflows
    np.concatenate([[0.0], 0.5 + 1e-13 * np.arange(20), [1.0]]),  # 20 nodes in 2e-12
])
def test_tables_that_would_need_more_compares_or_are_not_tables_are_refused(xp):
    head, starts = ib.build(np.asarray(xp, dtype=float))
    assert head[0] == 0.0


def test_a_refused_table_keeps_the_binary_search_and_the_lane_by_lane_bits(monkeypatch):
    if not c_split.vector_libm():
        pytest.skip("the lane kernel needs glibc's libmvec (x86-64, glibc >= 2.35)")
    monkeypatch.setattr(c_split, "SIMD_LIBM", ())  # no vector libm: the same bits
    gains = np.linspace(0.5, 2.0, 9)
    for bp in (np.linspace(-2.0, 2.0, 41),  # bucketed
               np.concatenate([[-2.0], 1e-13 * np.arange(30), [2.0]])):  # refused

        def make():
            d = Diagram("table")
            d.add(Step("src", final=1.0))
            d.add(Sum("e", signs="+-"))
            d.add(Lookup1D("f", breakpoints=list(bp), table=list(np.sin(3 * bp))))
            d.add(Gain("g", k=gains))
            d.add(Integrator("x"))
            d.connect("src.y", "e.u1")
            d.connect("x.y", "e.u2")
            d.connect("e.y", "f.u")
            d.connect("f.y", "g.u")
            d.connect("g.y", "x.u")
            return Simulator(d, 0.01, 1.0, "rk4", log=["x.y", "f.y"], lanes=len(gains),
                             backend="c")
        out, gens = [], []
        for flag in ("1", "0"):
            monkeypatch.setenv("DIVESIM_SIMD_LIBM", flag)
            sim = make()
            out.append(sim.run(seeds=list(range(len(gains)))))
            gens.append(sim._c_prepared.gen)
        assert gens[0].source.startswith(c_split.FLAGS_MARK) and len(gens[0].buckets) == 1
        assert "dv_interp_nb" in gens[0].source and not gens[1].buckets
        assert ib.build(bp)[0][0] == (1.0 if bp.size == 41 else 0.0)
        for name in ("x.y", "f.y"):
            assert np.array_equal(out[0][name], out[1][name]), name
        # the independent reference at the logged points: np.interp of the logged input
        assert np.array_equal(out[0]["f.y"], np.interp(1.0 - out[0]["x.y"], bp, np.sin(3 * bp)))

"""The Mamdani switching term against scikit-fuzzy (an independent implementation)."""
import math

import numpy as np
import pytest
import skfuzzy as fz
from hypothesis import given, settings, strategies as st

from blocks.core.model import ops
from blocks.auv import fuzzy


def skfuzzy_output(s, peaks=fuzzy.DEFAULT_PEAKS, sets=None, n_out=4001):
    """Table 1 inference built from skfuzzy primitives only.

    Input sets are trimf on a fine universe that contains the peaks, with the
    outer sets peaking at the universe ends; interp_membership holds the end
    values outside (saturating shoulders). Output sets are trimf on the
    output universe; min implication, max aggregation, centroid.
    """
    if sets is None:
        sets = fuzzy.deadband_sets()
    p = peaks
    x = np.union1d(np.linspace(p[0], p[4], 2001), p)
    mfs = [fz.trimf(x, [p[0], p[0], p[1]]), fz.trimf(x, [p[0], p[1], p[2]]),
           fz.trimf(x, [p[1], p[2], p[3]]), fz.trimf(x, [p[2], p[3], p[4]]),
           fz.trimf(x, [p[3], p[4], p[4]])]
    mu = [float(fz.interp_membership(x, m, s, zero_outside_x=False)) for m in mfs]
    lo = min(t[0] for t in sets)
    hi = max(t[2] for t in sets)
    y = np.union1d(np.linspace(lo, hi, n_out), [v for t in sets for v in t])
    n_set, z_set, p_set = (fz.trimf(y, list(t)) for t in sets)
    fired = {"P": max(mu[0], mu[1]), "Z": mu[2], "N": max(mu[3], mu[4])}
    agg = np.fmax(np.fmax(np.fmin(fired["N"], n_set), np.fmin(fired["Z"], z_set)),
                  np.fmin(fired["P"], p_set))
    return float(fz.defuzz(y, agg, "centroid"))


def _grid(peaks):
    lo, hi = peaks[0], peaks[-1]
    w = hi - lo
    s = np.linspace(lo - 0.3 * w, hi + 0.3 * w, 201)        # covers both shoulders
    dead = np.linspace(-0.05 * w, 0.05 * w, 21)  # around S = 0 (output in the dead band)
    return np.concatenate([s, dead, np.asarray(peaks)])


CASES = [
    ("default a=1 d=0.5", fuzzy.DEFAULT_PEAKS, fuzzy.deadband_sets(1.0, 0.5)),
    ("narrow dead band", fuzzy.DEFAULT_PEAKS, fuzzy.deadband_sets(0.4, 0.05)),
    ("asymmetric peaks", (-1.3, -0.7, 0.1, 0.35, 1.9), fuzzy.deadband_sets(2.0, 1.7)),
    ("full triangles", fuzzy.DEFAULT_PEAKS, fuzzy.full_triangle_sets(1.0)),
]


@pytest.mark.parametrize("name,peaks,sets", CASES, ids=[c[0] for c in CASES])
def test_matches_skfuzzy(name, peaks, sets):
    table = fuzzy.FuzzyTable(peaks, sets)
    s_values = _grid(peaks)
    assert len(s_values) >= 200
    ref = np.array([skfuzzy_output(s, peaks, sets) for s in s_values])
    exact = np.array([fuzzy.centroid_exact(s, peaks, sets) for s in s_values])
    fast_scalar = np.array([table(float(s), ops.SCALAR) for s in s_values])
    fast_array = table(s_values, ops.ARRAY)
    assert np.max(np.abs(exact - ref)) < 1e-4
    assert np.max(np.abs(fast_scalar - ref)) < 1e-4
    assert np.max(np.abs(fast_array - ref)) < 1e-4
    # outside [p0, p4] only a shoulder fires: constant output
    assert table(peaks[0] - 10.0) == pytest.approx(table(peaks[0]), abs=1e-12)
    assert table(peaks[-1] + 10.0) == pytest.approx(table(peaks[-1]), abs=1e-12)


def test_deadband_switch_scales_with_a_and_matches_skfuzzy():
    a, d = 0.35, 0.1
    sw = fuzzy.DeadbandSwitch(fuzzy.DEFAULT_PEAKS, a=a, d=d)
    for s in np.linspace(-1.4, 1.4, 57):
        assert sw(float(s)) == pytest.approx(
            skfuzzy_output(s, sets=fuzzy.deadband_sets(a, d)), abs=1e-4)


def test_per_lane_tables_match_skfuzzy():
    a = np.array([1.0, 2.0, 0.5])
    d = np.array([0.5, 0.4, 0.45])
    sw = fuzzy.DeadbandSwitch(fuzzy.DEFAULT_PEAKS, a=a, d=d)
    for s in (-2.0, -0.7, -0.2, 0.0, 0.13, 0.49, 0.8, 3.0):
        got = sw(np.full(3, s), ops.ARRAY)
        want = [skfuzzy_output(s, sets=fuzzy.deadband_sets(ai, di)) for ai, di in zip(a, d)]
        assert np.allclose(got, want, atol=1e-4)


def test_full_triangles_bounded_by_two_thirds_and_not_monotone():
    """docs/paper-notes.md: full triangles over [-1, 1] -> |output| <= 2/3, not monotone."""
    sets = fuzzy.full_triangle_sets(1.0)
    s = np.linspace(0.0, 1.5, 151)
    ref = np.array([skfuzzy_output(v, sets=sets) for v in s])
    assert np.max(np.abs(ref)) == pytest.approx(2.0 / 3.0, abs=1e-4)
    assert np.max(np.abs(ref)) <= 2.0 / 3.0 + 1e-6
    mag = np.abs(ref)
    # |u| reaches 2/3 at the PS peak (0.5), dips between PS and PL, recovers at PL
    i_ps, i_mid, i_pl = (int(np.argmin(np.abs(s - v))) for v in (0.5, 0.75, 1.0))
    assert mag[i_mid] < mag[i_ps] - 0.01 and mag[i_mid] < mag[i_pl] - 0.01
    assert np.any(np.diff(mag) < -1e-3)  # decreasing somewhere on S > 0: not monotone
    table = fuzzy.FuzzyTable(sets=sets)
    assert np.allclose(table(s, ops.ARRAY), ref, atol=1e-4)


def test_deadband_saturation_value():
    """A fully fired N (S at the PS or PL peak) has centroid -(2a + d)/3."""
    for a, d in ((1.0, 0.5), (2.0, 0.2), (0.3, 0.25)):
        sw = fuzzy.DeadbandSwitch(a=a, d=d)
        assert sw(0.5) == pytest.approx(-(2 * a + d) / 3, abs=1e-9)
        assert sw(5.0) == pytest.approx(-(2 * a + d) / 3, abs=1e-9)
        assert sw(-1.0) == pytest.approx((2 * a + d) / 3, abs=1e-9)
        assert sw(0.0) == pytest.approx(0.0, abs=1e-12)


def test_rejects_bad_geometry():
    with pytest.raises(ValueError):
        fuzzy.deadband_sets(1.0, 1.0)
    with pytest.raises(ValueError):
        fuzzy.check_peaks((0, 1, 1, 2, 3))
    with pytest.raises(ValueError):
        fuzzy.DeadbandSwitch(a=1.0, d=np.array([0.5, 1.2]))


finite = st.floats(-1e6, 1e6, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(s=finite, a=st.sampled_from([0.2, 1.0, 3.0]), r=st.sampled_from([0.1, 0.5, 0.9]))
def test_properties(s, a, r):
    sw = fuzzy.DeadbandSwitch(a=a, d=r * a)
    u = sw(s)
    assert math.isfinite(u)
    assert abs(u) <= a + 1e-12
    assert sw(-s) == pytest.approx(-u, abs=1e-12)   # odd symmetry (symmetric peaks)
    if abs(s) > 1e-9:
        assert u * s < 0  # Table 1: the output opposes S
    assert sw(np.array([s, -s]), ops.ARRAY) == pytest.approx([u, -u], abs=1e-12)


@settings(max_examples=60, deadline=None)
@given(s=st.floats(-1.2, 1.2), a=st.floats(0.1, 5.0), r=st.floats(0.05, 0.95))
def test_exact_centroid_matches_skfuzzy_random(s, a, r):
    sets = fuzzy.deadband_sets(a, r * a)
    assert fuzzy.centroid_exact(s, sets=sets) == pytest.approx(
        skfuzzy_output(s, sets=sets), abs=1e-4 * a)


def test_nan_propagates():
    sw = fuzzy.DeadbandSwitch()
    assert math.isnan(sw(float("nan")))


def test_cached_table_is_bit_identical_to_a_fresh_build(tmp_path, monkeypatch):
    """The table read back from the user cache (a new process would) equals a fresh
    build bit for bit; a damaged entry is rebuilt, not trusted."""
    monkeypatch.setenv("DIVESIM_CACHE", "on")
    monkeypatch.setenv("DIVESIM_CACHE_DIR", str(tmp_path))
    args = ((-1.0, -0.4, 0.1, 0.5, 1.2), fuzzy.deadband_sets(1.0, 0.3), 257, 1e-6)
    fresh = fuzzy._build_table(*args)
    fuzzy._table.cache_clear()
    first = fuzzy._table(*args)            # computes and stores
    entries = list((tmp_path / "fuzzy").iterdir())
    assert len(entries) == 1
    fuzzy._table.cache_clear()
    again = fuzzy._table(*args)            # reads the stored entry
    assert first == fresh and again == fresh
    entries[0].write_bytes(np.arange(16, dtype="<f8").tobytes())  # not a table of these peaks
    fuzzy._table.cache_clear()
    assert fuzzy._table(*args) == fresh
    fuzzy._table.cache_clear()


@pytest.mark.parametrize("geometry", fuzzy.SHIPPED_GEOMETRIES)
def test_the_shipped_tables_are_the_built_ones(geometry):
    # stale after a change of the inference: python -m blocks.auv.fuzzy writes them again
    with np.load(fuzzy.SHIPPED_TABLES) as z:
        shipped = z[fuzzy.shipped_name(*geometry)]
    xs, fs = fuzzy._build_table(*geometry)
    assert np.array_equal(shipped[0], xs) and np.array_equal(shipped[1], fs)
    # and against the exact centroid at the nodes
    for i in range(0, len(xs), 97):
        assert fs[i] == pytest.approx(fuzzy.centroid_of(
            fuzzy.rule_heights(xs[i], geometry[0]), geometry[1]), abs=1e-15)


def test_the_anfsmc_default_geometry_is_read_not_built(monkeypatch):
    from blocks.auv.controllers import ANFSMC
    fuzzy._table.cache_clear()
    monkeypatch.setattr(fuzzy, "_build_table", lambda *a: pytest.fail(f"built {a}"))
    block = ANFSMC("c")
    assert (block.switch.table.peaks, block.switch.table.sets, 1025, 1e-06) \
        == fuzzy.SHIPPED_GEOMETRIES[0]
    fuzzy._table.cache_clear()

"""Single-input Mamdani inference for the sliding-mode switching term (eqs 12-17).

Rule base (Table 1)::

    S   : NL  NS  ZE  PS  PL
    u_f :  P   P   Z   N   N

Inference: the crisp S is a singleton (eq 14), implication is ``min``,
aggregation is ``max`` (eq 15), defuzzification is the centroid of area
(eq 16). Because two rules share each of P and N, only three clip heights
matter: ``h_P = max(NL, NS)``, ``h_Z = ZE``, ``h_N = max(PS, PL)``.

Input sets (Fig. 3 is missing from the paper's text; our choice)
    Five ``peaks`` ``p0 < p1 < p2 < p3 < p4`` (default -1, -0.5, 0, 0.5, 1).
    NS, ZE, PS are triangles between neighbouring peaks; NL is 1 for
    ``S <= p0`` and falls to 0 at ``p1``; PL rises from 0 at ``p3`` to 1 at
    ``p4`` and stays 1 beyond (saturating shoulders). The memberships sum
    to 1 everywhere.

Output sets: the dead-band family (our reading of Sect. 4.1)
    On the output universe ``[-a, a]`` with dead band ``0 < d < a``::

        N = tri(-a, -a, -d)    peak at -a, zero from -d inwards
        Z = tri(-d,  0,  d)    the dead band: its base is [-d, d]
        P = tri( d,  a,  a)

    The three sets touch at ``+-d`` and never overlap, so ``d`` is "the base
    value of the output fuzzy variable" that Sect. 4.1 tunes (start
    ``d = a/2``). A larger ``d`` widens Z (softer near S = 0) and moves the
    centroids of N and P outwards: a fully fired N has centroid
    ``-(2a + d)/3``. The crisp output always lies in ``[-a, a]``.

Two facts of this inference (tests show them against scikit-fuzzy):

* the output is bounded by the centroid of a fully fired outer set, e.g.
  by 2/3 with full triangles N=(-1,-1,0), Z=(-1,0,1), P=(0,1,1);
* it is not monotone in S: between two peaks that fire the same output set
  (NL/NS or PS/PL) the clip height dips to 1/2, and the centroid of a
  clipped right triangle moves towards its short side.

Computation: :func:`centroid_exact` integrates the piecewise-linear
aggregated membership exactly (no sampling). :class:`FuzzyTable` tabulates
it once at construction on a grid of S that contains every kink of the
input-output map (peaks, equal-height points, heights where clipped sets
start or stop intersecting), so linear interpolation (``ops.interp``) is
accurate to O(h^2) everywhere. Tables are cached per geometry.
"""
from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import numpy as np

from blocks.core.model import ops as _ops

DEFAULT_PEAKS: tuple[float, ...] = (-1.0, -0.5, 0.0, 0.5, 1.0)
#: Table 1: the output set fired by each input set, in the order NL..PL.
RULES: tuple[str, ...] = ("P", "P", "Z", "N", "N")

Triangle = tuple[float, float, float]


# --------------------------------------------------------------- sets
def check_peaks(peaks: Sequence[float]) -> tuple[float, ...]:
    """``peaks`` as a tuple of 5 strictly increasing floats, or ValueError."""
    p = tuple(float(v) for v in peaks)
    if len(p) != 5:
        raise ValueError(f"need 5 input breakpoints (NL, NS, ZE, PS, PL peaks), got {len(p)}")
    if any(not b > a for a, b in zip(p, p[1:])):
        raise ValueError(f"input breakpoints must increase strictly, got {p}")
    return p


def deadband_sets(a: float = 1.0, d: float = 0.5) -> tuple[Triangle, Triangle, Triangle]:
    """Output sets (N, Z, P) of the dead-band family, as (left, peak, right)."""
    a = float(a)
    d = float(d)
    if not a > 0:
        raise ValueError(f"output universe a must be > 0, got {a}")
    if not 0 < d < a:
        raise ValueError(f"dead band d must satisfy 0 < d < a = {a}, got {d}")
    return ((-a, -a, -d), (-d, 0.0, d), (d, a, a))


def full_triangle_sets(a: float = 1.0) -> tuple[Triangle, Triangle, Triangle]:
    """docs/paper-notes.md's case: N=(-a,-a,0), Z=(-a,0,a), P=(0,a,a) (overlapping)."""
    a = float(a)
    return ((-a, -a, 0.0), (-a, 0.0, a), (0.0, a, a))


def input_memberships(s: float, peaks: Sequence[float] = DEFAULT_PEAKS) -> tuple[float, ...]:
    """Memberships (NL, NS, ZE, PS, PL) of one crisp ``s``."""
    p = peaks
    mu = [0.0] * 5
    if s <= p[0]:
        mu[0] = 1.0
    elif s >= p[4]:
        mu[4] = 1.0
    else:
        for k in range(4):
            if p[k] <= s <= p[k + 1]:
                t = (s - p[k]) / (p[k + 1] - p[k])
                mu[k] = 1.0 - t
                mu[k + 1] = t
                break
    return tuple(mu)


def rule_heights(s: float, peaks: Sequence[float] = DEFAULT_PEAKS) -> tuple[float, float, float]:
    """Clip heights (h_N, h_Z, h_P) of the output sets after Table 1 and max."""
    nl, ns, ze, ps, pl = input_memberships(s, peaks)
    return (max(ps, pl), ze, max(nl, ns))


def _tri(y: float, tri: Triangle) -> float:
    left, c, right = tri
    if y == c:
        return 1.0
    if left < y < c:
        return (y - left) / (c - left)
    if c < y < right:
        return (right - y) / (right - c)
    return 0.0


def _knots(tri: Triangle, h: float) -> list[float]:
    left, c, right = tri
    out = [left, c, right]
    if 0.0 < h < 1.0:
        if c > left:
            out.append(left + h * (c - left))
        if right > c:
            out.append(right - h * (right - c))
    return out


def centroid_of(heights: Sequence[float], sets: Sequence[Triangle],
                universe: tuple[float, float] | None = None) -> float:
    """Exact centroid of ``max_i min(h_i, set_i(y))`` over ``universe``.

    The aggregated membership is piecewise linear; between consecutive knots
    (set vertices, clip points and pairwise crossings) it is linear, and the
    area and first moment of each piece are integrated in closed form.
    ``universe`` defaults to the union of the sets' supports.
    """
    live = [(tri, h) for tri, h in zip(sets, heights) if h > 0.0]
    if universe is None:
        lo = min(t[0] for t in sets)
        hi = max(t[2] for t in sets)
    else:
        lo, hi = universe
    pts = {lo, hi}
    for tri, h in live:
        pts.update(k for k in _knots(tri, h) if lo < k < hi)
    grid = sorted(pts)

    def parts(y):
        return [min(h, _tri(y, tri)) for tri, h in live]

    # add pairwise crossings inside each interval
    extra = []
    prev = parts(grid[0])
    for y0, y1 in zip(grid, grid[1:]):
        cur = parts(y1)
        for i in range(len(live)):
            for j in range(i + 1, len(live)):
                d0 = prev[i] - prev[j]
                d1 = cur[i] - cur[j]
                if d0 * d1 < 0.0:
                    extra.append(y0 + (y1 - y0) * d0 / (d0 - d1))
        prev = cur
    if extra:
        grid = sorted(set(grid).union(extra))
    mu = [max(parts(y), default=0.0) for y in grid]
    area = 0.0
    moment = 0.0
    for y0, y1, m0, m1 in zip(grid, grid[1:], mu, mu[1:]):
        w = y1 - y0
        area += 0.5 * w * (m0 + m1)
        moment += w / 6.0 * (m0 * (2.0 * y0 + y1) + m1 * (y0 + 2.0 * y1))
    if area <= 0.0:
        return 0.0
    return moment / area


def centroid_exact(s: float, peaks: Sequence[float] = DEFAULT_PEAKS,
                   sets: Sequence[Triangle] | None = None,
                   universe: tuple[float, float] | None = None) -> float:
    """Reference: the exact Mamdani/COA output for one crisp ``s``.

    ``sets`` are the output triangles (N, Z, P); the default is
    :func:`deadband_sets` with a = 1, d = 0.5.
    """
    if sets is None:
        sets = deadband_sets()
    return centroid_of(rule_heights(float(s), peaks), sets, universe)


# --------------------------------------------------------------- table
def _kinks(peaks: tuple[float, ...], sets: tuple[Triangle, ...]) -> list[float]:
    """S values where the input-output map may have a kink."""
    levels = {0.5}
    # heights at which two sets' sides (or a side and a vertex) meet
    sides = []
    for left, c, right in sets:
        if c > left:
            sides.append((left, c, 1.0 / (c - left), -left / (c - left)))
        if right > c:
            sides.append((c, right, -1.0 / (right - c), right / (right - c)))
    for i in range(len(sides)):
        for j in range(i + 1, len(sides)):
            a0, a1, m1, b1 = sides[i]
            c0, c1, m2, b2 = sides[j]
            if m1 == m2:
                continue
            y = (b2 - b1) / (m1 - m2)
            if max(a0, c0) <= y <= min(a1, c1):
                h = m1 * y + b1
                if 0.0 < h < 1.0:
                    levels.add(h)
    out = list(peaks)
    for k in range(4):
        w = peaks[k + 1] - peaks[k]
        for lv in levels:
            out.append(peaks[k] + lv * w)
            out.append(peaks[k + 1] - lv * w)
        # the map bends hardest next to the peaks (a clip height -> 0):
        # refine geometrically there
        for j in range(2, 14):
            out.append(peaks[k] + w * 2.0 ** -j)
            out.append(peaks[k + 1] - w * 2.0 ** -j)
    return out


#: tables shipped with the package (the shipped diagrams' geometries, written by
#: ``python -m blocks.auv.fuzzy``): a first run on a machine reads the table instead of
#: building it; tests/test_fuzzy.py checks they are what :func:`_build_table` gives
SHIPPED_TABLES = Path(__file__).with_name("fuzzy_tables.npz")
#: the geometries shipped: (peaks, output sets, points, tol) as :class:`FuzzyTable` uses them
SHIPPED_GEOMETRIES = ((DEFAULT_PEAKS, ((-1.0, -1.0, -0.63632), (-0.63632, 0.0, 0.63632),
                                       (0.63632, 1.0, 1.0)), 1025, 1e-06),)


def shipped_name(peaks, sets, points, tol) -> str:
    """The member of :data:`SHIPPED_TABLES` holding the table of one geometry."""
    return "t" + hashlib.sha256(repr((tuple(peaks), tuple(sets), int(points),
                                      float(tol))).encode()).hexdigest()[:32]


def _shipped(peaks, sets, points, tol):
    try:
        with np.load(SHIPPED_TABLES) as z:
            name = shipped_name(peaks, sets, points, tol)
            if name not in z.files:
                return None
            v = np.asarray(z[name], dtype=float)
    except (OSError, ValueError):
        return None
    if v.ndim == 2 and v.shape[0] == 2 and v[0, 0] == peaks[0] and v[0, -1] == peaks[4]:
        return tuple(v[0].tolist()), tuple(v[1].tolist())
    return None


@lru_cache(maxsize=64)
def _table(peaks: tuple[float, ...], sets: tuple[Triangle, ...],
           points: int, tol: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """:func:`_build_table`, read from :data:`SHIPPED_TABLES` for the shipped geometries,
    else kept in the user cache (``fuzzy`` folder) keyed by its arguments and this
    module's source: the same bits, without the 0.3 s of building it again in each
    new process."""
    got = _shipped(peaks, sets, points, tol)
    if got is not None:
        return got
    from blocks.core.util import usercache
    name = usercache.key(peaks, sets, points, tol, usercache.source_stamp(__file__)) + ".f64"
    raw = usercache.read("fuzzy", name)
    if raw is not None and len(raw) % 16 == 0 and raw:
        v = np.frombuffer(raw, dtype="<f8")
        xs = v[:v.size // 2]
        if xs[0] == peaks[0] and xs[-1] == peaks[4] and np.all(np.diff(xs) > 0):
            return tuple(xs.tolist()), tuple(v[v.size // 2:].tolist())
    xs, fs = _build_table(peaks, sets, points, tol)
    usercache.write("fuzzy", name, np.asarray(xs + fs, dtype="<f8").tobytes())
    return xs, fs


def write_shipped_tables(path: Path = SHIPPED_TABLES) -> None:
    """Build the tables of :data:`SHIPPED_GEOMETRIES` and write them to ``path``."""
    tables = {shipped_name(*g): np.array(_build_table(*g), dtype="<f8")
              for g in SHIPPED_GEOMETRIES}
    np.savez(path, **tables)


def _build_table(peaks: tuple[float, ...], sets: tuple[Triangle, ...],
                 points: int, tol: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Adaptive table of the exact map: kinks + ``points`` uniform nodes,
    then intervals are halved until linear interpolation misses the exact
    value at every interval midpoint by at most ``tol``."""
    scale = max(max(abs(v) for v in t) for t in sets)
    atol = tol * scale
    grid = set(np.linspace(peaks[0], peaks[4], points).tolist())
    grid.update(k for k in _kinks(peaks, sets) if peaks[0] <= k <= peaks[4])
    xs = sorted(grid)
    clean = [xs[0]]
    for x in xs[1:]:  # drop near-duplicates produced by floating point
        if x - clean[-1] > 1e-12 * (1.0 + abs(x)):
            clean.append(x)

    def f(x):
        return centroid_of(rule_heights(x, peaks), sets)

    nodes = [(x, f(x)) for x in clean]
    for _ in range(40):
        out = [nodes[0]]
        split = False
        for (x0, f0), (x1, f1) in zip(nodes, nodes[1:]):
            if x1 - x0 > 1e-9 * (1.0 + abs(x0)):
                xm = 0.5 * (x0 + x1)
                fm = f(xm)
                if abs(fm - 0.5 * (f0 + f1)) > atol:
                    out.append((xm, fm))
                    split = True
            out.append((x1, f1))
        nodes = out
        if not split:
            break
    return tuple(x for x, _ in nodes), tuple(v for _, v in nodes)


class FuzzyTable:
    """Fast evaluator of the Mamdani switching map ``u_fuzzy(S)``.

    ``FuzzyTable(peaks, sets)`` tabulates :func:`centroid_exact` for one
    geometry. Call ``table(s, ops)`` with ``s`` a float (``ops.SCALAR``) or
    an array (``ops.ARRAY``). Outside ``[p0, p4]`` the map is constant (only
    a shoulder fires) and interpolation clamps to the end values.

    The grid is ``points`` uniform nodes on ``[p0, p4]`` plus every kink,
    halved where the exact value at an interval midpoint differs from the
    interpolated one by more than ``tol`` times the largest set vertex.
    """

    def __init__(self, peaks: Sequence[float] = DEFAULT_PEAKS,
                 sets: Sequence[Triangle] | None = None, points: int = 1025,
                 tol: float = 1e-6):
        self.peaks = check_peaks(peaks)
        self.sets = tuple(tuple(float(v) for v in t) for t in
                          (deadband_sets() if sets is None else sets))
        xs, fs = _table(self.peaks, self.sets, int(points), float(tol))
        self.xp = list(xs)
        self.fp = list(fs)
        self.xp_array = np.asarray(xs)
        self.fp_array = np.asarray(fs)

    def __call__(self, s, ops=_ops.SCALAR):
        if ops is _ops.SCALAR or ops.name == "scalar":
            return ops.interp(s, self.xp, self.fp)
        return ops.interp(s, self.xp_array, self.fp_array)


class DeadbandSwitch:
    """The block-facing switching map ``u_fuzzy(S; a, d)`` of the dead-band family.

    Uses ``u(S; a, d) = a * u(S; 1, d/a)``, so ``a`` may be an array of
    variants. If ``d/a`` differs between variants, one table per variant is
    built (same S grid) and evaluated lane by lane with a vectorised gather.
    """

    def __init__(self, peaks: Sequence[float] = DEFAULT_PEAKS, a=1.0, d=0.5,
                 points: int = 1025, tol: float = 1e-6):
        self.peaks = check_peaks(peaks)
        self.a = a
        ratio = np.asarray(d, dtype=float) / np.asarray(a, dtype=float)
        if np.any(~(ratio > 0)) or np.any(~(ratio < 1)) or np.any(np.asarray(a) <= 0):
            raise ValueError(f"need a > 0 and 0 < d < a, got a = {a}, d = {d}")
        if ratio.ndim == 0 or np.all(ratio == ratio.flat[0]):
            self.lanes = None
            self.table = FuzzyTable(self.peaks, deadband_sets(1.0, float(ratio.flat[0])), points, tol)
        else:
            self.lanes = ratio.shape[0]
            tables = [FuzzyTable(self.peaks, deadband_sets(1.0, float(r)), points, tol)
                      for r in ratio]
            # union of the lanes' grids keeps every lane's interpolant exact
            self.xp = np.unique(np.concatenate([t.xp_array for t in tables]))
            self.fp = np.stack([np.interp(self.xp, t.xp_array, t.fp_array) for t in tables])
            self._rows = np.arange(self.lanes)

    def __call__(self, s, ops=_ops.SCALAR):
        if self.lanes is None:
            return self.a * self.table(s, ops)
        s = np.broadcast_to(np.asarray(s, dtype=float), (self.lanes,))
        xp = self.xp
        sc = np.clip(s, xp[0], xp[-1])
        i = np.clip(np.searchsorted(xp, sc, side="right") - 1, 0, len(xp) - 2)
        w = (sc - xp[i]) / (xp[i + 1] - xp[i])
        f = self.fp[self._rows, i] * (1.0 - w) + self.fp[self._rows, i + 1] * w
        return self.a * np.where(np.isnan(s), s, f)


if __name__ == "__main__":
    write_shipped_tables()
    print(f"wrote {SHIPPED_TABLES}")

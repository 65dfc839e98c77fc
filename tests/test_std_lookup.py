"""lookup_1d against numpy.interp, lookup_2d against scipy's RegularGridInterpolator,
on both backends; CSV tables; parameter errors; Jacobians and kinks."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.interpolate import RegularGridInterpolator

from blocks.core import Diagram, Simulator, UserError
from blocks.core.analysis import linearization as lin
from blocks.core.errors import ParamError
from blocks.core.load.loader import load
from blocks.std.lookup import Lookup1D, Lookup2D
from blocks.std.sources import Clock, Sine

BP = [-1.0, 0.0, 0.5, 2.0]
TAB = [1.0, -1.0, 2.0, 0.25]
BP2 = [0.0, 1.0, 3.0]
GRID = [[1.0, 2.0, 3.0], [0.0, 0.0, 1.0], [4.0, 5.0, 6.0], [1.0, -1.0, 1.0]]


def _run(blocks, wires, backend, t_end=6.0, dt=0.01):
    d = Diagram("lookup")
    d.add(Clock("c"))
    d.add(Sine("s", amplitude=3.0, frequency=0.3, offset=0.2))
    for b in blocks:
        d.add(b)
    for w in wires:
        d.connect(*w.split(" -> "))
    sim = Simulator(d, dt, t_end, backend=backend)
    r = sim.run()
    if backend == "c":
        assert sim.c_python_only == {}  # the tables trace into C
    return r


def _numpy_linear(x, xp, fp):
    """np.interp continued by the first and last segments (written independently)."""
    xp, fp = np.asarray(xp), np.asarray(fp)
    y = np.interp(x, xp, fp)
    lo, hi = x < xp[0], x > xp[-1]
    y[lo] = fp[0] + (fp[1] - fp[0]) / (xp[1] - xp[0]) * (x[lo] - xp[0])
    y[hi] = fp[-1] + (fp[-1] - fp[-2]) / (xp[-1] - xp[-2]) * (x[hi] - xp[-1])
    return y


@pytest.mark.parametrize("backend", ["python", "c"])
def test_lookup_1d_equals_numpy_interp(backend):
    r = _run([Lookup1D("clip", breakpoints=BP, table=TAB),
              Lookup1D("lin", breakpoints=BP, table=TAB, extrapolation="linear")],
             ["s.y -> clip.u", "s.y -> lin.u"], backend)
    u = r["s.y"]
    assert u.min() < BP[0] and u.max() > BP[-1]  # both extrapolation sides are visited
    np.testing.assert_allclose(r["clip.y"], np.interp(u, BP, TAB), rtol=0, atol=1e-13)
    np.testing.assert_allclose(r["lin.y"], _numpy_linear(u, BP, TAB), rtol=0, atol=1e-12)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_lookup_2d_equals_regular_grid_interpolator(backend):
    r = _run([Lookup2D("clip", breakpoints1=BP, breakpoints2=BP2, table=GRID),
              Lookup2D("lin", breakpoints1=BP, breakpoints2=BP2, table=GRID,
                       extrapolation="linear")],
             ["s.y -> clip.u1", "c.y -> clip.u2", "s.y -> lin.u1", "c.y -> lin.u2"], backend)
    pts = np.column_stack([r["s.y"], r["c.y"]])
    assert pts[:, 1].max() > BP2[-1]
    rgi = RegularGridInterpolator((BP, BP2), np.asarray(GRID), bounds_error=False,
                                  fill_value=None)
    np.testing.assert_allclose(r["lin.y"], rgi(pts), rtol=0, atol=1e-12)
    held = np.column_stack([np.clip(pts[:, 0], BP[0], BP[-1]), np.clip(pts[:, 1], BP2[0], BP2[-1])])
    np.testing.assert_allclose(r["clip.y"], rgi(held), rtol=0, atol=1e-12)


def test_lookup_batch_lanes_match_single_runs():
    d = Diagram("lk")
    d.add(Sine("s", amplitude=3.0, frequency=np.array([0.1, 0.3, 0.7])))
    d.add(Lookup2D("m", breakpoints1=BP, breakpoints2=BP2, table=GRID, extrapolation="linear"))
    d.add(Lookup1D("l", breakpoints=BP, table=TAB, extrapolation="linear"))
    d.connect("s.y", "m.u1")
    d.connect("s.y", "m.u2")
    d.connect("s.y", "l.u")
    rgi = RegularGridInterpolator((BP, BP2), np.asarray(GRID), bounds_error=False,
                                  fill_value=None)
    for backend in ("python", "c"):
        r = Simulator(d, 0.01, 3.0, lanes=3, backend=backend).run()
        u = np.asarray(r["s.y"])
        np.testing.assert_allclose(r["m.y"], rgi(np.stack([u, u], -1)), atol=1e-12)
        np.testing.assert_allclose(r["l.y"], _numpy_linear(u.ravel(), BP, TAB).reshape(u.shape),
                                   atol=1e-12)


def test_tables_from_csv_files_beside_the_diagram(tmp_path):
    (tmp_path / "tables").mkdir()
    (tmp_path / "tables" / "curve.csv").write_text(
        "# a gain curve\nx,gain\n" + "".join(f"{a},{b}\n" for a, b in zip(BP, TAB)))
    rows = ["," + ",".join(map(str, BP2))] + [f"{a}," + ",".join(map(str, r))
                                             for a, r in zip(BP, GRID)]
    (tmp_path / "tables" / "map.csv").write_text("\n".join(rows) + "\n")
    (tmp_path / "d.yaml").write_text("""
name: csv_tables
blocks:
  s: {type: sine, amplitude: 3.0, frequency: 0.3}
  c: {type: clock}
  l: {type: lookup_1d, file: tables/curve.csv}
  m: {type: lookup_2d, file: tables/map.csv}
wires: [s.y -> l.u, s.y -> m.u1, c.y -> m.u2]
simulation: {t_end: 4.0, dt: 0.01}
""")
    df = load(tmp_path / "d.yaml")
    r = Simulator(df.diagram, 0.01, 4.0).run()
    np.testing.assert_allclose(r["l.y"], np.interp(r["s.y"], BP, TAB), atol=1e-13)
    rgi = RegularGridInterpolator((BP, BP2), np.asarray(GRID))
    pts = np.column_stack([np.clip(r["s.y"], BP[0], BP[-1]), np.clip(r["c.y"], 0.0, 3.0)])
    np.testing.assert_allclose(r["m.y"], rgi(pts), atol=1e-12)


@pytest.mark.parametrize("text, words", [
    ("x,y\n0,1\n1,oops\n", ["bad.csv line 3, column 2", "'oops' is not a number"]),
    ("0,1\n1\n", ["bad.csv line 2", "expected 2 columns"]),
    ("0,oops\n1,2\n", ["bad.csv line 1, column 2", "'oops' is not a number"]),
    ("0,1\n2,3\n1,4\n", ["strictly increasing", "column 1 of", "entry 2 (1)"]),
    ("0,1\n", ["at least 2 breakpoints"]),
])
def test_bad_csv_names_block_file_and_line(tmp_path, text, words):
    (tmp_path / "bad.csv").write_text(text)
    (tmp_path / "d.yaml").write_text("name: x\nblocks:\n  c: {type: clock}\n"
                                     "  tab: {type: lookup_1d, file: bad.csv}\n"
                                     "wires: [c.y -> tab.u]\n")
    with pytest.raises(UserError) as info:
        load(tmp_path / "d.yaml")
    msg = str(info.value)
    assert "block 'tab'" in msg and "d.yaml:4" in msg, msg
    for w in words:
        assert w in msg, msg


def test_missing_csv_file_says_where_it_looked(tmp_path):
    (tmp_path / "d.yaml").write_text("name: x\nblocks:\n  c: {type: clock}\n"
                                     "  tab: {type: lookup_2d, file: none.csv}\n"
                                     "wires: [c.y -> tab.u1, c.y -> tab.u2]\n")
    with pytest.raises(UserError) as info:
        load(tmp_path / "d.yaml")
    msg = str(info.value)
    assert "cannot read its table file" in msg and str(tmp_path / "none.csv") in msg, msg


@pytest.mark.parametrize("kwargs, words", [
    (dict(breakpoints=[0, 1, 1], table=[1, 2, 3]), ["breakpoints", "strictly increasing"]),
    (dict(breakpoints=[0, 1, 2], table=[1, 2]), ["table has 2 values", "3 breakpoints"]),
    (dict(breakpoints=[0, 1]), ["table is missing"]),
    (dict(breakpoints=[0, 1], table=[1, 2], file="t.csv"), ["either file or"]),
    (dict(breakpoints=[0, 1], table=[1, 2], extrapolation="nearest"), ["clip, linear"]),
])
def test_lookup_1d_parameter_errors(kwargs, words):
    with pytest.raises(ParamError) as info:
        Lookup1D("tab", **kwargs)
    msg = str(info.value)
    assert "'tab'" in msg and all(w in msg for w in words), msg


def test_lookup_2d_table_shape_is_checked():
    with pytest.raises(ParamError, match=r"table is 2x3 but the breakpoints make it 2x2"):
        Lookup2D("m", breakpoints1=[0, 1], breakpoints2=[0, 1], table=[[1, 2, 3], [4, 5, 6]])
    with pytest.raises(ParamError, match=r"breakpoints2 must be strictly increasing"):
        Lookup2D("m", breakpoints1=[0, 1], breakpoints2=[1, 0], table=[[1, 2], [4, 5]])


@pytest.mark.parametrize("extrapolation", ["clip", "linear"])
@pytest.mark.parametrize("u", [-1.7, -0.3, 0.2, 1.1, 2.6])
def test_lookup_jacobians_are_the_segment_slopes(u, extrapolation):
    one = Lookup1D("l", breakpoints=BP, table=TAB, extrapolation=extrapolation)
    D = lin.block_jacobian(one, (), (u,))[3]
    i = int(np.clip(np.searchsorted(BP, u) - 1, 0, len(BP) - 2))
    slope = (TAB[i + 1] - TAB[i]) / (BP[i + 1] - BP[i])
    if extrapolation == "clip" and not BP[0] <= u <= BP[-1]:
        slope = 0.0
    assert D[0, 0] == pytest.approx(slope, rel=1e-12, abs=1e-14)
    two = Lookup2D("m", breakpoints1=BP, breakpoints2=BP2, table=GRID, extrapolation=extrapolation)
    for u2 in (0.4, 2.2, 3.5):
        Da = lin.block_jacobian(two, (), (u, u2))[3]
        Dn = lin.block_jacobian(two, (), (u, u2), numeric=True)[3]
        np.testing.assert_allclose(Da, Dn, rtol=1e-6, atol=1e-9)


def test_kink_names_a_breakpoint_and_a_held_edge():
    one = Lookup1D("l", breakpoints=BP, table=TAB)
    assert "breakpoint 2 (0.5)" in one.kink(0.0, (), (0.5,))
    assert "above the last breakpoint 2" in one.kink(0.0, (), (3.0,))
    assert one.kink(0.0, (), (0.2,)) is None
    lin_tab = Lookup1D("l", breakpoints=BP, table=TAB, extrapolation="linear")
    assert lin_tab.kink(0.0, (), (3.0,)) is None and lin_tab.kink(0.0, (), (2.0,)) is None
    two = Lookup2D("m", breakpoints1=BP, breakpoints2=BP2, table=GRID)
    assert "input u2 = 1 on its breakpoint 1" in two.kink(0.0, (), (0.2, 1.0))
    assert two.kink(0.0, (), (0.2, 0.5)) is None


def test_gain_schedule_example_linearises_and_names_a_breakpoint(cli, repo):
    path = repo / "examples" / "gain_schedule.yaml"
    code, out, err = cli("linearize", path, "--input", "ref.y", "--output", "s_y.y",
                         "--at", "s_y.x=6,f_y.x=5", "--no-trim")
    assert code == 0, err
    assert "block 's_k' has input u = 6 on its breakpoint 3 (6)" in out
    assert "block 's_b' has input u = 6 on its breakpoint 3 (6)" in out
    assert "block 'f_b'" not in out  # f_y = 5 lies inside a segment
    code, out, err = cli("linearize", path, "--input", "ref.y", "--output", "s_y.y",
                         "--at", "s_y.x=5,f_y.x=5", "--no-trim")
    assert code == 0 and "non-smooth" not in out, out


_finite = st.floats(-1e3, 1e3, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.01, 10.0), min_size=2, max_size=8), st.data())
def test_lookup_1d_scalar_equals_numpy_on_random_tables(steps, data):
    bp = list(np.cumsum(steps) - 5.0)
    tab = data.draw(st.lists(_finite, min_size=len(bp), max_size=len(bp)))
    xs = np.array(data.draw(st.lists(st.floats(-30.0, 30.0), min_size=1, max_size=10)))
    clip = Lookup1D("c", breakpoints=bp, table=tab)
    line = Lookup1D("l", breakpoints=bp, table=tab, extrapolation="linear")
    scale = 1e-12 * (1.0 + np.max(np.abs(tab)) * (1.0 + np.max(np.abs(xs)) / min(steps)))
    for x in xs:
        assert abs(clip.output(0.0, (), (float(x),))[0] - np.interp(x, bp, tab)) <= scale
        ref = _numpy_linear(np.array([x]), bp, tab)[0]
        assert abs(line.output(0.0, (), (float(x),))[0] - ref) <= scale

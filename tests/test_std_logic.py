"""Quantizer, switch, min/max, comparison, logic and backlash against closed forms,
on the Python and the C backend."""
from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal

import numpy as np
import pytest

from blocks.core import Diagram, Simulator
from blocks.core.errors import ParamError
from blocks.std.logic import CompareToConstant, Logic, RelationalOperator, Switch
from blocks.std.nonlinear import Backlash, MinMax, Quantizer
from blocks.std.sources import Constant, Sine, Staircase

BACKENDS = ("python", "c")


def run(blocks, wires, backend, t_end=4.0, dt=0.01, lanes=None):
    d = Diagram("logic")
    d.add(Sine("a", amplitude=2.0, frequency=0.4))
    d.add(Sine("b", amplitude=1.5, frequency=0.25, phase=1.0, offset=0.2))
    # exact 0/1 and halves of 0.25: the edges of the comparisons and the quantiser
    d.add(Staircase("s", times=[0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0],
                    values=[0.0, 1.0, 0.625, -0.625, 0.0, 0.375, -2.0]))
    for b in blocks:
        d.add(b)
    for w in wires:
        d.connect(*w.split(" -> "))
    sim = Simulator(d, dt, t_end, backend=backend, lanes=lanes)
    r = sim.run()
    if backend == "c":
        assert sim.c_python_only == {}
    return r


def _round_half_away(v: float) -> float:
    return float(Decimal(v).quantize(Decimal(1), rounding=ROUND_HALF_UP))


@pytest.mark.parametrize("backend", BACKENDS)
def test_quantizer_rounds_half_away_from_zero(backend):
    q = 0.25
    r = run([Quantizer("qa", interval=q), Quantizer("qs", interval=q)],
            ["a.y -> qa.u", "s.y -> qs.u"], backend)
    for src, out in (("a.y", "qa.y"), ("s.y", "qs.y")):
        ref = [q * _round_half_away(v / q) for v in r[src]]
        np.testing.assert_array_equal(r[out], ref)
    # 0.625 / 0.25 = 2.5 -> 3; -0.625 -> -3
    assert {0.75, -0.75} <= set(r["qs.y"])


@pytest.mark.parametrize("backend", BACKENDS)
def test_switch_criteria(backend):
    blocks = [Switch("ge", threshold=0.625), Switch("gt", criterion="u2 > threshold",
                                                   threshold=0.625),
              Switch("nz", criterion="u2 != 0")]
    wires = [w for n in ("ge", "gt", "nz") for w in (f"a.y -> {n}.u1", f"s.y -> {n}.u2",
                                                    f"b.y -> {n}.u3")]
    r = run(blocks, wires, backend)
    a, b, s = r["a.y"], r["b.y"], r["s.y"]
    np.testing.assert_array_equal(r["ge.y"], np.where(s >= 0.625, a, b))
    np.testing.assert_array_equal(r["gt.y"], np.where(s > 0.625, a, b))
    np.testing.assert_array_equal(r["nz.y"], np.where(s != 0, a, b))
    assert np.any(r["ge.y"] != r["gt.y"])  # s == 0.625 somewhere


@pytest.mark.parametrize("backend", BACKENDS)
def test_min_max_and_comparisons(backend):
    ops = ("==", "!=", "<", "<=", ">", ">=")
    blocks = [MinMax("mn", n=3), MinMax("mx", function="max", n=3)]
    blocks += [CompareToConstant(f"c{i}", operator=op, constant=0.625) for i, op in enumerate(ops)]
    blocks += [RelationalOperator(f"r{i}", operator=op) for i, op in enumerate(ops)]
    wires = [f"{x}.y -> {m}.u{j + 1}" for m in ("mn", "mx") for j, x in enumerate("abs")]
    wires += [f"s.y -> c{i}.u" for i in range(6)]
    wires += [w for i in range(6) for w in (f"s.y -> r{i}.u1", f"a.y -> r{i}.u2")]
    r = run(blocks, wires, backend)
    a, b, s = r["a.y"], r["b.y"], r["s.y"]
    np.testing.assert_array_equal(r["mn.y"], np.minimum(np.minimum(a, b), s))
    np.testing.assert_array_equal(r["mx.y"], np.maximum(np.maximum(a, b), s))
    refs = (np.equal, np.not_equal, np.less, np.less_equal, np.greater, np.greater_equal)
    for i, f in enumerate(refs):
        np.testing.assert_array_equal(r[f"c{i}.y"], f(s, 0.625).astype(float))
        np.testing.assert_array_equal(r[f"r{i}.y"], f(s, a).astype(float))
    assert r["c0.y"].max() == 1.0 and r["c0.y"].min() == 0.0


@pytest.mark.parametrize("backend", BACKENDS)
def test_logic_gates_on_nonzero_inputs(backend):
    gates = ("and", "or", "xor", "nand", "nor")
    blocks = [Logic(g, operator=g, n=3) for g in gates] + [Logic("inv", operator="not"),
                                                           Constant("tiny", value=1e-300)]
    wires = [f"{x}.y -> {g}.u{j + 1}" for g in gates for j, x in enumerate(("s", "a", "tiny"))]
    wires.append("s.y -> inv.u")
    r = run(blocks, wires, backend)
    p, q = r["s.y"] != 0, r["a.y"] != 0  # 1e-300 is true
    ref = {"and": p & q, "or": np.ones_like(p), "xor": ~(p ^ q), "nand": ~(p & q),
           "nor": np.zeros_like(p)}
    for g in gates:
        np.testing.assert_array_equal(r[f"{g}.y"], ref[g].astype(float), err_msg=g)
    np.testing.assert_array_equal(r["inv.y"], (~p).astype(float))


def test_logic_and_switch_in_a_batch():
    d_lanes = 3
    for backend in BACKENDS:
        r = run([Logic("x", operator="xor", n=2), Switch("sw", threshold=np.array([-1.0, 0.0, 1.0]))],
                ["s.y -> x.u1", "a.y -> x.u2", "a.y -> sw.u1", "s.y -> sw.u2", "b.y -> sw.u3"],
                backend, lanes=d_lanes)
        s, a, b = (np.asarray(r[n]) for n in ("s.y", "a.y", "b.y"))
        np.testing.assert_array_equal(r["x.y"], ((s != 0) ^ (a != 0)).astype(float))
        th = np.array([-1.0, 0.0, 1.0])[:, None]
        np.testing.assert_array_equal(r["sw.y"], np.where(s >= th, a, b))


@pytest.mark.parametrize("backend", BACKENDS)
def test_backlash_play(backend):
    w = 0.8
    r = run([Backlash("bl", width=w, initial=0.3)], ["a.y -> bl.u"], backend)
    y, prev = [], 0.3
    for u in r["a.y"]:  # the play operator, written out
        if u > prev + w / 2:
            prev = u - w / 2
        elif u < prev - w / 2:
            prev = u + w / 2
        y.append(prev)
    np.testing.assert_allclose(r["bl.y"], y, rtol=0, atol=1e-15)
    # a sine of amplitude 2 through a play of width 0.8 peaks at 2 - 0.4
    assert max(y) == pytest.approx(1.6, abs=1e-3)


def test_parameter_errors_name_the_block():
    with pytest.raises(ParamError, match="'q'.*must be > 0"):
        Quantizer("q", interval=0.0)
    with pytest.raises(ParamError, match="operator not takes one input"):
        Logic("l", operator="not", n=2)
    with pytest.raises(ParamError, match="operator and needs n >= 2"):
        Logic("l", operator="and", n=1)
    with pytest.raises(ParamError, match="must be one of u2 >= threshold"):
        Switch("s", criterion="u2 < threshold")
    with pytest.raises(ParamError, match="must be one of =="):
        CompareToConstant("c", operator="=>")


def test_kinks_of_backlash_and_quantizer():
    bl = Backlash("bl", width=1.0, initial=0.0)
    assert "inside its backlash band" in bl.kink(0.0, (0.0,), (0.2,))
    assert "on the edge" in bl.kink(0.0, (0.0,), (0.5,))
    assert bl.kink(0.0, (0.0,), (0.9,)) is None  # pushing: slope 1
    assert "slope is 0" in Quantizer("q").kink(0.0, (), (0.3,))


@pytest.mark.parametrize("backend", BACKENDS)
def test_equality_of_two_signals_is_computed_not_assumed(backend):
    """``u1 == u2`` on two traced signals is a node of the C loop (it once compared the
    symbols by identity, so it was constant in C); the reference is numpy's."""
    from blocks.core.model.block import Block

    class Equal(Block):
        type_name = "test_equal"

        def setup(self):
            self.declare_input("u1")
            self.declare_input("u2")
            self.declare_output("y")

        def output(self, t, x, u):
            return (self.ops.where(u[0] == u[1], 1.0, 0.0),)

    r = run([Constant("c", value=0.625), Equal("eq")], ["s.y -> eq.u1", "c.y -> eq.u2"], backend)
    np.testing.assert_array_equal(r["eq.y"], (r["s.y"] == 0.625).astype(float))
    assert r["eq.y"].max() == 1.0

"""Diagrams with thousands of states: no expression or function grows with their count.

The closed form: a step of 1 through gains of 1/2 into a chain of integrators gives
state i the polynomial (t/2)^(i+1) / (i+1)!, which RK4 integrates exactly up to degree 4.
"""
from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

from blocks.core import Diagram, Simulator
from blocks.core.compile import c_split
from blocks.core.run.simulator import Divergence
from blocks.std.dynamic import Integrator
from blocks.std.math import Gain
from blocks.std.sources import Constant, Step

needs_cc = pytest.mark.skipif(not (shutil.which("cc") or shutil.which("gcc")),
                              reason="no C compiler")


def integrator_chain(n_states: int, k: float = 0.5) -> Diagram:
    d = Diagram(f"chain{n_states}")
    d.add(Step("src", final=1.0))
    prev = "src"
    for i in range(n_states):
        d.add(Gain(f"g{i}", k=k))
        d.add(Integrator(f"i{i}"))
        d.connect(f"{prev}.y", f"g{i}.u")
        d.connect(f"g{i}.y", f"i{i}.u")
        prev = f"i{i}"
    return d


def closed_form(t: np.ndarray, i: int) -> np.ndarray:
    return (t / 2) ** (i + 1) / math.factorial(i + 1)


def check_first_states(res, n: int = 3) -> None:
    t = np.asarray(res.t)
    for i in range(n):
        np.testing.assert_allclose(res[f"i{i}.y"], closed_form(t, i), rtol=1e-12, atol=1e-300)


def test_a_python_loop_with_3000_states_compiles_and_runs():
    # the finiteness test summed every state in one expression: from about 3,000
    # states Python's compiler raised RecursionError
    d = integrator_chain(3000)
    res = Simulator(d, 0.001, 0.005, "rk4", log=["i0.y", "i1.y", "i2.y", "i2999.y"]).run()
    check_first_states(res)
    assert np.all(res["i2999.y"] == 0.0)  # (t/2)^3000 / 3000! underflows


@needs_cc
def test_a_split_c_loop_gives_the_python_loops_values(monkeypatch):
    monkeypatch.setattr(c_split, "SPLIT_LINES", 40)
    monkeypatch.setattr(c_split, "PART_LINES", 16)
    d = integrator_chain(60)
    log = [f"i{i}.y" for i in (0, 1, 2, 30, 59)]
    sim = Simulator(d, 0.01, 0.2, "rk4", log=log, backend="c")
    res = sim.run()
    assert "dv_p3(" in sim._c_prepared.gen.source  # the step was split into parts
    check_first_states(res)
    ref = Simulator(d, 0.01, 0.2, "rk4", log=log).run()
    for name in log:  # the same operations in the same order: the same bits
        assert np.array_equal(res[name], ref[name]), name


@pytest.mark.parametrize("backend", ["python", pytest.param("c", marks=needs_cc)])
def test_a_non_finite_state_past_the_first_group_of_the_test_stops_the_run(backend, monkeypatch):
    monkeypatch.setattr(c_split, "SPLIT_LINES", 40)
    d = Diagram("late_inf")
    d.add(Constant("zero", value=0.0))
    for i in range(150):  # states 0..149 stay 0
        d.add(Integrator(f"z{i}"))
        d.connect("zero.y", f"z{i}.u")
    d.add(Constant("big", value=1e300))
    d.add(Integrator("a"))
    d.add(Gain("g", k=1e300))
    d.add(Integrator("b"))  # b' = 1e300 * a = 1e300 * 1e300 t: inf at once
    d.connect("big.y", "a.u")
    d.connect("a.y", "g.u")
    d.connect("g.y", "b.u")
    with pytest.raises(Divergence) as info:
        Simulator(d, 0.01, 0.1, "rk4", log=["b.y"], backend=backend).run()
    assert info.value.block in ("b", "g"), str(info.value)

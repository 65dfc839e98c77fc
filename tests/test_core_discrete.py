"""Zero-order hold timing of discrete blocks (Simulink fixed-step semantics).

At a sample hit t_k = k*dt a discrete block computes its output from its
inputs at t_k and holds it until its next hit; a unit delay outputs the input
of the previous hit. The expectations below are written from those rules.
"""
from __future__ import annotations

import numpy as np
import pytest

from blocks.core import Diagram, DiagramError, simulate
from blocks.std.dynamic import Integrator, UnitDelay, ZeroOrderHold
from blocks.std.sources import Clock, Ramp

DT, PERIOD, RATIO = 0.01, 0.1, 10


def sampled(block_factory, t_end=1.0, source=None):
    d = Diagram("sampled")
    d.add(source or Clock("c"))
    d.add(block_factory())
    d.connect(f"{next(iter(d.blocks))}.y", "b.u")
    return simulate(d, t_end, DT, solver="rk4")


def test_zoh_samples_at_multiples_of_its_period_and_holds():
    r = sampled(lambda: ZeroOrderHold("b", period=PERIOD))
    k = np.arange(r.t.size)
    hit = (k // RATIO) * RATIO  # index of the last sample hit
    np.testing.assert_array_equal(r["b.y"], r["c.y"][hit])
    changes = np.flatnonzero(np.diff(r["b.y"]) != 0) + 1
    np.testing.assert_array_equal(changes, np.arange(RATIO, r.t.size, RATIO))
    np.testing.assert_allclose(r.t[changes], PERIOD * np.arange(1, changes.size + 1), atol=1e-12)


def test_unit_delay_lags_one_period():
    r = sampled(lambda: UnitDelay("b", period=PERIOD, initial=-7.0),
                source=Ramp("c", slope=2.0, initial=3.0))
    k = np.arange(r.t.size)
    prev_hit = (k // RATIO - 1) * RATIO
    expected = np.where(k < RATIO, -7.0, 3.0 + 2.0 * DT * prev_hit)
    np.testing.assert_allclose(r["b.y"], expected, rtol=0, atol=1e-12)
    # holds between hits, changes only at multiples of the period
    changes = np.flatnonzero(np.diff(r["b.y"]) != 0) + 1
    np.testing.assert_array_equal(changes, np.arange(RATIO, r.t.size, RATIO))


def test_unit_delay_without_period_runs_at_the_base_step():
    r = sampled(lambda: UnitDelay("b", initial=5.0))
    assert r["b.y"][0] == 5.0
    np.testing.assert_array_equal(r["b.y"][1:], r["c.y"][:-1])


def test_held_signal_is_constant_over_the_integration_step():
    """An integrator of a zoh'd clock integrates a staircase exactly."""
    d = Diagram("stairs")
    d.add(Clock("c"))
    d.add(ZeroOrderHold("h", period=PERIOD))
    d.add(Integrator("i"))
    d.connect("c.y", "h.u")
    d.connect("h.y", "i.u")
    r = simulate(d, 1.0, DT, solver="rk4")
    # integral of PERIOD*floor(t/PERIOD) over [0, 1]: sum_j PERIOD * (j PERIOD), j = 0..9
    assert r["i.y"][-1] == pytest.approx(PERIOD * PERIOD * sum(range(10)), abs=1e-12)
    # at t = 0.25: 0.1*(0 + 0.1) + 0.05*0.2
    i = int(round(0.25 / DT))
    assert r["i.y"][i] == pytest.approx(0.01 + 0.05 * 0.2, abs=1e-12)


@pytest.mark.parametrize("period", [0.015, 0.105, 0.005])
def test_period_not_a_multiple_of_dt_is_a_diagram_error(period):
    d = Diagram("bad")
    d.add(Clock("c"))
    d.add(ZeroOrderHold("b", period=period))
    d.connect("c.y", "b.u")
    with pytest.raises(DiagramError) as info:
        simulate(d, 1.0, DT)
    msg = str(info.value)
    assert "'b'" in msg and "not a multiple" in msg and f"{period:g}" in msg


def test_period_must_be_positive():
    with pytest.raises(DiagramError, match="period"):
        UnitDelay("b", period=0.0)
    with pytest.raises(DiagramError, match="period"):
        ZeroOrderHold("b", period=-0.1)


def test_hold_and_delay_across_run_chunks():
    """A long run (several internal chunks of steps) keeps the sample grid and held values."""
    d = Diagram("long")
    d.add(Clock("c"))
    d.add(ZeroOrderHold("h", period=0.07))
    d.add(UnitDelay("z", period=0.07, initial=-1.0))
    d.connect("c.y", "h.u")
    d.connect("c.y", "z.u")
    r = simulate(d, 45.01, DT, solver="rk4")  # 4502 samples
    k = np.arange(r.t.size)
    hit = (k // 7) * 7
    np.testing.assert_array_equal(r["h.y"], r["c.y"][hit])
    np.testing.assert_array_equal(r["z.y"][7:], r["c.y"][hit - 7][7:])
    assert np.all(r["z.y"][:7] == -1.0)
    np.testing.assert_allclose(r.t, DT * k, rtol=0, atol=1e-9)

"""Static and rate-limited standard blocks against numpy formulas."""
from __future__ import annotations

import numpy as np

from blocks.core import Diagram, simulate
from blocks.std.math import DeadZone, Gain, Product, RateLimiter, Saturation, Sum
from blocks.std.sources import Clock, Constant, Ramp, Sine, Staircase, Step


def test_static_blocks():
    d = Diagram("static")
    d.add(Sine("a", amplitude=2.0, frequency=0.5, phase=0.1, offset=0.3))
    d.add(Ramp("b", slope=-0.5, t_start=1.0, initial=0.25))
    d.add(Sum("s", signs="+-+"))
    d.add(Constant("c", value=1.5))
    d.add(Gain("g", k=-3.0))
    d.add(Product("p", n=3))
    d.add(Saturation("sat", lower=-0.5, upper=1.0))
    d.add(DeadZone("dz", lower=-0.4, upper=0.6))
    for w in ("a.y -> s.u1", "b.y -> s.u2", "c.y -> s.u3", "a.y -> g.u", "a.y -> p.u1",
              "b.y -> p.u2", "c.y -> p.u3", "a.y -> sat.u", "a.y -> dz.u"):
        d.connect(*w.split(" -> "))
    r = simulate(d, 5.0, 0.01)
    t = r.t
    a = 0.3 + 2.0 * np.sin(2 * np.pi * 0.5 * t + 0.1)
    b = 0.25 - 0.5 * np.maximum(t - 1.0, 0.0)
    np.testing.assert_allclose(r["a.y"], a, atol=1e-14)
    np.testing.assert_allclose(r["b.y"], b, atol=1e-14)
    np.testing.assert_allclose(r["s.y"], a - b + 1.5, atol=1e-14)
    np.testing.assert_allclose(r["g.y"], -3.0 * a, atol=1e-14)
    np.testing.assert_allclose(r["p.y"], a * b * 1.5, atol=1e-14)
    np.testing.assert_allclose(r["sat.y"], np.clip(a, -0.5, 1.0), atol=1e-14)
    np.testing.assert_allclose(r["dz.y"], np.where(a > 0.6, a - 0.6, np.where(a < -0.4, a + 0.4, 0.0)),
                               atol=1e-14)


def test_staircase_block_can_be_built():
    """Its parameter 'values' must not be shadowed by Block.values (the parameter dict)."""
    st = Staircase("st", times=[0.0, 1.0, 2.5], values=[3.0, -1.0, 2.0])
    assert tuple(st.values["values"] if isinstance(st.values, dict) else st.values) == (3.0, -1.0, 2.0)


def test_staircase_and_step_values_on_the_grid():
    d = Diagram("stairs")
    d.add(Staircase("st", times=[0.0, 1.0, 2.5], values=[3.0, -1.0, 2.0]))
    d.add(Step("sp", t_step=1.5, initial=-2.0, final=4.0))
    r = simulate(d, 4.0, 0.1)
    k = np.arange(r.t.size)
    np.testing.assert_array_equal(r["st.y"], np.where(k >= 25, 2.0, np.where(k >= 10, -1.0, 3.0)))
    np.testing.assert_array_equal(r["sp.y"], np.where(k >= 15, 4.0, -2.0))


def test_rate_limiter_slews_at_its_rates():
    """A +-1 square wave through rising 2/s, falling -0.5/s limits, sampled every dt."""
    dt = 0.01
    d = Diagram("slew")
    d.add(Step("u", t_step=2.0, initial=1.0, final=-1.0))
    d.add(RateLimiter("rl", rising=2.0, falling=-0.5))
    d.connect("u.y", "rl.u")
    r = simulate(d, 6.0, dt)
    # reference: y_k = clip(u_k, y_{k-1} - 0.5 dt, y_{k-1} + 2 dt), y_{-1} = 0
    y, prev = [], 0.0
    for uk in r["u.y"]:
        prev = min(max(uk, prev - 0.5 * dt), prev + 2.0 * dt)
        y.append(prev)
    np.testing.assert_allclose(r["rl.y"], y, atol=1e-12)
    assert r["rl.y"][60] == 1.0 and abs(r["rl.y"][-1] - (1.0 - 0.5 * 4.0)) < 0.02

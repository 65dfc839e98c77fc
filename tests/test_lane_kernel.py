"""C batches with the variants innermost (c_split.lane_kernel) against the lane-by-lane loop.

Where no vector libm function is involved the bits are the same; with libmvec's
``sin`` etc. (a few ulp from glibc's scalar ones) a 5 s dive stays within 1e-14
relative. DIVESIM_SIMD_LIBM=0 gives the lane-by-lane loop.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from blocks.batch.variants import build_chunk
from blocks.core import Diagram, Simulator
from blocks.core.compile import c_split
from blocks.core.load.loader import load
from blocks.std.dynamic import Integrator
from blocks.std.math import Gain, Sum
from blocks.std.sources import Step

pytestmark = pytest.mark.skipif(
    not (shutil.which("cc") or shutil.which("gcc")) or not c_split.vector_libm(),
    reason="needs a C compiler and glibc's libmvec (x86-64, glibc >= 2.35)")
REPO = Path(__file__).resolve().parents[1]


def both(monkeypatch, make):
    """(kernel result, lane-by-lane result, kernel simulator)."""
    out = []
    for flag in ("1", "0"):
        monkeypatch.setenv("DIVESIM_SIMD_LIBM", flag)
        sim = make()
        out.append((sim.run(seeds=list(range(sim.lanes))), sim))
    assert out[0][1]._c_prepared.gen.source.startswith(c_split.FLAGS_MARK)
    assert not out[1][1]._c_prepared.gen.source.startswith(c_split.FLAGS_MARK)
    return out[0][0], out[1][0]


def test_first_order_lags_are_the_lane_by_lane_bits_and_the_closed_form(monkeypatch):
    a = np.linspace(0.5, 3.0, 37)  # x' = a (1 - x): x = 1 - exp(-a t)

    def make():
        d = Diagram("lags")
        d.add(Step("src", final=1.0))
        d.add(Sum("e", signs="+-"))
        d.add(Gain("g", k=a))
        d.add(Integrator("x"))
        d.connect("src.y", "e.u1")
        d.connect("x.y", "e.u2")
        d.connect("e.y", "g.u")
        d.connect("g.y", "x.u")
        return Simulator(d, 0.01, 2.0, "rk4", log=["x.y"], lanes=len(a), backend="c")

    kern, lane = both(monkeypatch, make)
    assert np.array_equal(kern["x.y"], lane["x.y"])
    t = np.asarray(kern.t)
    np.testing.assert_allclose(kern["x.y"], 1 - np.exp(-np.outer(a, t)), rtol=1e-8, atol=1e-12)


def test_the_anfsmc_dive_batch_is_within_1e_14_of_the_lane_by_lane_loop(monkeypatch):
    df = load(str(REPO / "diagrams" / "anfsmc_dive_5m.yaml"))
    u0 = np.linspace(1.2, 1.8, 24)

    def make():
        d = build_chunk(df.data, df.path, {"plant.u0": u0})
        return Simulator(d, 0.001, 5.0, "rk4", ["plant.z", "plant.theta", "ctrl.u"], 10,
                         lanes=len(u0), backend="c")

    kern, lane = both(monkeypatch, make)
    # the states within 1e-14 of their range; the sliding-mode command (its switching
    # and adaptive terms amplify the last bits of S) within 1e-13 (measured 1.2e-14)
    for name, tol in (("plant.z", 1e-14), ("plant.theta", 1e-14), ("ctrl.u", 1e-13)):
        scale = np.max(np.abs(lane[name]))
        assert np.max(np.abs(kern[name] - lane[name])) <= tol * scale, name


def test_without_vector_libm_the_kernel_gives_the_lane_by_lane_bits(monkeypatch):
    # the kernel's own arithmetic (tiles, work array, -O3 -march=native
    # -fno-trapping-math) changes no bit: only libmvec's functions differ
    monkeypatch.setattr(c_split, "SIMD_LIBM", ())
    df = load(str(REPO / "diagrams" / "anfsmc_dive_5m.yaml"))
    u0 = np.linspace(1.2, 1.8, 70)  # more than one tile of 64

    def make():
        d = build_chunk(df.data, df.path, {"plant.u0": u0})
        return Simulator(d, 0.001, 3.0, "rk4", ["plant.z", "ctrl.u", "stern.y"], 10,
                         lanes=len(u0), backend="c")

    kern, lane = both(monkeypatch, make)
    for name in ("plant.z", "ctrl.u", "stern.y"):
        assert np.array_equal(kern[name], lane[name]), name


def test_updates_reusing_their_outputs_at_a_hit_are_the_recurrence(monkeypatch):
    # two discrete blocks at the same hits (every 5 steps): the PID's update shares its
    # output's terms (the kernel reuses them), the state-space block reads the PID's
    # held output; the plant integrates the held command. Reference: the recurrence.
    from blocks.std.discrete import DiscretePID, DiscreteStateSpace
    monkeypatch.setattr(c_split, "SIMD_LIBM", ())
    kp = np.linspace(0.5, 4.0, 67)
    dt, ts, t_end, lo, hi, ki = 0.01, 0.05, 3.0, -0.8, 0.8, 2.0

    def make():
        d = Diagram("hits")
        d.add(Step("src", final=1.0))
        d.add(Sum("e", signs="+-"))
        d.add(DiscretePID("pid", kp=kp, ki=ki, n=10.0, lower=lo, upper=hi, anti_windup="clamping",
                          period=ts))
        d.add(DiscreteStateSpace("ss", A=[[0.5]], B=[[1.0]], C=[[1.0]], D=[[0.25]],
                                 period=ts))
        d.add(Integrator("x"))
        for a, b in (("src.y", "e.u1"), ("x.y", "e.u2"), ("e.y", "pid.e"), ("pid.y", "ss.u"),
                     ("ss.y", "x.u")):
            d.connect(a, b)
        return Simulator(d, dt, t_end, "rk4", log=["x.y", "pid.y", "ss.y"], lanes=len(kp),
                         backend="c")

    kern, lane = both(monkeypatch, make)
    for name in ("x.y", "pid.y", "ss.y"):
        assert np.array_equal(kern[name], lane[name]), name
    x, integral, s = np.zeros_like(kp), np.zeros_like(kp), np.zeros_like(kp)
    xs, ys = [], []
    for k in range(int(round(t_end / dt)) + 1):
        if k % 5 == 0:
            e = 1.0 - x
            v = kp * e + integral
            y = np.clip(v, lo, hi)
            inc = ki * ts * e
            integral = integral + np.where((v - y) * inc > 0.0, 0.0, inc)
            u = s + 0.25 * y
            s = 0.5 * s + y
        xs.append(x.copy())
        ys.append(u.copy())
        x = x + dt * u
    np.testing.assert_allclose(kern["x.y"], np.array(xs).T, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(kern["ss.y"], np.array(ys).T, rtol=1e-11, atol=1e-12)

"""Seeded noise: reproducible per seed, independent per block, held between samples."""
from __future__ import annotations

import numpy as np
import pytest

from blocks.core import Diagram, Simulator, simulate
from blocks.std.math import Gain, Sum
from blocks.std.sources import GaussianNoise


def noisy(extra: bool = False, **noise) -> Diagram:
    d = Diagram("noisy")
    d.add(GaussianNoise("n", **noise))
    d.add(GaussianNoise("m", **noise))
    d.add(Sum("s", signs="++"))
    d.connect("n.y", "s.u1")
    d.connect("m.y", "s.u2")
    if extra:  # an unrelated block must not change anyone's stream
        d.add(GaussianNoise("other"))
        d.add(Gain("g"))
        d.connect("other.y", "g.u")
    return d


def test_same_seed_same_numbers_different_seed_different():
    a = simulate(noisy(), 10.0, 0.01, seed=3)
    b = simulate(noisy(), 10.0, 0.01, seed=3)
    c = simulate(noisy(), 10.0, 0.01, seed=4)
    np.testing.assert_array_equal(a["n.y"], b["n.y"])
    np.testing.assert_array_equal(a["s.y"], b["s.y"])
    assert not np.any(a["n.y"][::10] == c["n.y"][::10])


def test_rerun_and_new_simulator_reproduce():
    sim = Simulator(noisy(), 0.01, 5.0)
    first, again = sim.run(seed=11), sim.run(seed=11)
    fresh = Simulator(noisy(extra=True), 0.01, 5.0).run(seed=11)
    np.testing.assert_array_equal(first["n.y"], again["n.y"])
    np.testing.assert_array_equal(first["n.y"], fresh["n.y"])
    np.testing.assert_array_equal(first["m.y"], fresh["m.y"])


def test_blocks_draw_independent_streams():
    r = simulate(noisy(), 100.0, 0.01, seed=0)
    n, m = r["n.y"][::10], r["m.y"][::10]
    assert not np.any(n == m)
    assert abs(np.corrcoef(n, m)[0, 1]) < 0.1


def test_sampled_and_held_with_the_right_statistics():
    r = simulate(noisy(mean=2.0, std=0.5, period=0.1), 500.0, 0.01, seed=5)
    y = r["n.y"]
    k = np.arange(y.size)
    np.testing.assert_array_equal(y, y[(k // 10) * 10])  # held between hits
    samples = y[::10]
    assert samples.size == 5001
    assert np.unique(samples).size == samples.size  # a new draw at every hit
    se = 0.5 / np.sqrt(samples.size)
    assert samples.mean() == pytest.approx(2.0, abs=4 * se)
    assert samples.std() == pytest.approx(0.5, rel=0.05)
    np.testing.assert_allclose(r["s.y"], r["n.y"] + r["m.y"], rtol=0, atol=1e-15)


def test_zero_std_is_the_mean():
    r = simulate(noisy(mean=-1.25, std=0.0), 1.0, 0.01)
    assert np.all(r["n.y"] == -1.25)

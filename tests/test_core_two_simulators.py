"""Simulators built on one diagram do not share their operations: a batch and a scalar
simulator of the same diagram, run in turn, each give the results of a fresh one."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from blocks.batch.variants import variant_seeds
from blocks.core import Simulator
from blocks.core.load.loader import load

NOISY = Path(__file__).parent / "data" / "noisy_dive.yaml"
LANES = 3
LOG = ["plant.z", "n.y", "sat.y"]


def simulator(diagram, lanes, backend):
    return Simulator(diagram, 0.01, 3.0, "rk4", LOG, lanes=lanes, backend=backend)


def fresh(lanes, backend, **run):
    """The result of a simulator built alone on a diagram loaded anew."""
    return simulator(load(NOISY).diagram, lanes, backend).run(**run)


def same_bits(a, b) -> bool:
    return a.names == b.names and np.array_equal(a.t, b.t) and all(
        np.array_equal(np.asarray(a[n]).view(np.int64), np.asarray(b[n]).view(np.int64))
        for n in a.names)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_batch_and_a_scalar_simulator_of_one_diagram_run_in_turn(backend):
    seeds = [int(s) for s in variant_seeds(3, LANES)]
    diagram = load(NOISY).diagram
    batch = simulator(diagram, LANES, backend)
    scalar = simulator(diagram, None, backend)  # built after the batch one: binds its own ops
    first = batch.run(seeds=seeds)
    one = scalar.run(seed=seeds[0])
    again = batch.run(seeds=seeds)
    reference = fresh(LANES, backend, seeds=seeds)
    assert same_bits(first, reference)
    assert same_bits(again, reference)
    assert same_bits(one, fresh(None, backend, seed=seeds[0]))
    for i, seed in enumerate(seeds):
        lone = one if i == 0 else scalar.run(seed=seed)
        assert same_bits(lone, fresh(None, backend, seed=seed))
        np.testing.assert_array_equal(first["n.y"][i], lone["n.y"])  # the same draws
        for name in LOG:
            lane = np.broadcast_to(first[name], (LANES, lone.t.size))[i]
            assert np.allclose(lane, lone[name], rtol=1e-12, atol=1e-12), name

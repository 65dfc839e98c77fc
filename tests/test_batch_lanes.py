"""Batch runs: N variants as arrays of N equal N single runs (every block type, the dives)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from blocks.batch.batch import batch_run
from blocks.batch.variants import variant_seeds
from blocks.core import Diagram, Simulator
from blocks.core.model.block import REGISTRY
from blocks.core.load.loader import load
from blocks.std.sources import Sine

REPO = Path(__file__).resolve().parents[1]
ANFSMC = REPO / "diagrams" / "anfsmc_dive_5m.yaml"
TOL = 1e-12


def close(a, b, tol=TOL):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))) <= tol


def lone(type_name: str, params: dict) -> Diagram:
    """The block fed by a distinct sine on every input."""
    blk = REGISTRY[type_name]("b", **params)
    d = Diagram("lone")
    for i, _ in enumerate(blk.inputs):
        d.add(Sine(f"src{i}", amplitude=0.3, frequency=0.3 + 0.17 * i, phase=0.4 * i,
                   offset=0.1 * i))
    d.add(blk)
    for i, port in enumerate(blk.inputs):
        d.connect(f"src{i}.y", f"b.{port.name}")
    return d


def sweepable():
    for name, cls in sorted(REGISTRY.items()):
        if name == "fmu":  # its batch test is in test_fmu_block.py
            continue
        if cls.needs_events:  # variable-step only (single runs): tests/test_events.py
            continue
        for pname, spec in cls.params.items():
            if spec.kind == "float" and pname != "period":
                yield name, pname


@pytest.mark.parametrize("type_name", sorted(set(n for n, _ in sweepable())))
def test_every_float_parameter_of_every_block_runs_in_lanes(type_name):
    seeds = [5, 6, 7]
    for name, pname in sweepable():
        if name != type_name:
            continue
        default = REGISTRY[name].params[pname].default
        if default is None:   # filled in by the block (a preset, a coefficient set)
            default = getattr(REGISTRY[name]("b"), pname)
        v = 1.0 if default is None else float(default)
        vals = [0.9 * v, v, 1.1 * v] if v else [0.05, 0.0, 0.1]
        batch = Simulator(lone(name, {pname: np.array(vals)}), 0.01, 2.0, lanes=3).run(
            seeds=seeds)
        assert np.all(np.isnan(batch.diverged))
        for i, value in enumerate(vals):
            one = Simulator(lone(name, {pname: value}), 0.01, 2.0).run(seed=seeds[i])
            for sig in one.names:
                lane = np.broadcast_to(batch[sig], (3, one.t.size))[i]
                assert close(lane, one[sig]), (name, pname, sig)


def single(path, overrides, seed, log, t_end):
    df = load(path, overrides + [f"simulation.t_end={t_end}"])
    s = df.simulation
    return Simulator(df.diagram, s["dt"], s["t_end"], s["solver"], log, s["log_every"]).run(
        seed=seed)


def test_anfsmc_dive_batch_equals_single_runs():
    df = load(ANFSMC, ["simulation.t_end=8"])
    values = {"plant.k_Mq": np.array([0.8, 1.0, 1.2, 0.9]),
              "ctrl.Kp": np.array([0.7, 1.0, 1.3, 1.9]),
              "plant.u0": np.array([1.2, 1.5, 1.8, 1.6])}
    log = ["plant.z", "plant.theta", "stern.y", "ctrl.S", "ctrl.K_p"]
    seeds = variant_seeds(0, 4)
    res = batch_run(df.data, df.path, df.simulation, values, seeds, log)
    assert res["plant.z"].shape == (4, res.t.size)
    for i in range(4):
        sets = [f"{k}={float(v[i])!r}" for k, v in values.items()]
        one = single(ANFSMC, sets, int(seeds[i]), log, 8)
        np.testing.assert_array_equal(res.t, one.t)
        for sig in log:
            assert close(res[sig][i], one[sig]), sig
    # the variants really differ
    assert np.ptp(res["plant.z"][:, -1]) > 0.1


NOISY = (Path(__file__).parent / "data" / "noisy_dive.yaml").read_text()


@pytest.fixture
def noisy(tmp_path):
    path = tmp_path / "noisy_dive.yaml"
    path.write_text(NOISY)
    return path


def test_noise_diagram_batch_equals_single_runs_with_their_seeds(noisy):
    df = load(noisy)
    seeds = variant_seeds(3, 5)
    values = {"k.k": np.linspace(0.2, 0.6, 5)}
    log = ["plant.z", "n.y", "sat.y"]
    res = batch_run(df.data, df.path, df.simulation, values, seeds, log, base_seed=3)
    for i in range(5):
        one = single(noisy, [f"k.k={float(values['k.k'][i])!r}"], int(seeds[i]), log, 6)
        np.testing.assert_array_equal(res["n.y"][i], one["n.y"])  # same draws, bit for bit
        for sig in log:
            assert close(res[sig][i], one[sig]), sig
    # per-variant noise streams are independent: no two variants share draws
    draws = res["n.y"][:, ::5]
    corr = np.corrcoef(draws)
    assert np.all(np.abs(corr[~np.eye(5, dtype=bool)]) < 0.5)

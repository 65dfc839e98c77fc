"""Sect. 4.1 tuning with speculative batches: the same trials as the sequential algorithm."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from blocks.auv.tuning import integral_costs, tune
from blocks.auv.batch_tuning import dead_band_costs, speculative, tune_batched
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator

REPO = Path(__file__).resolve().parents[1]
ANFSMC = REPO / "diagrams" / "anfsmc_dive_5m.yaml"


def bowl(center):
    def run(d):
        return 1.0 + (d - center) ** 2, 2.0 + 3 * (math.sin(7 * d) + (d - center) ** 2)

    def run_batch(ds):
        out = np.array([run(float(d)) for d in ds])
        return out[:, 0], out[:, 1]
    return run, run_batch


@pytest.mark.parametrize("center", [0.3, 0.9, 2.0])
@pytest.mark.parametrize("kw", [{}, {"ties": "decrease"}, {"restart_from_best": True},
                                {"d_max": 0.95, "ties": "decrease"}, {"d_min": 0.45}])
@pytest.mark.parametrize("lookahead", [0, 1, 3])
def test_batched_tuning_makes_the_sequential_trials(center, kw, lookahead):
    run, run_batch = bowl(center)
    want = tune(run, 0.5, outer_epochs=3, inner_epochs=4, **kw)
    got, stats = tune_batched(run_batch, 0.5, outer_epochs=3, inner_epochs=4,
                              lookahead=lookahead, **kw)
    assert got.history == want.history
    assert (got.d, got.iaf, got.itaf, got.iaf0, got.itaf0) == \
        (want.d, want.iaf, want.itaf, want.iaf0, want.itaf0)
    assert stats.calls == 12
    if lookahead == 0:
        assert stats.batches == stats.evaluated <= 12
    else:
        assert stats.batches <= math.ceil(12 / 2)   # at least two trials per batch


def test_candidates_follow_the_printed_steps():
    spec = speculative(lambda ds: (ds, ds), lookahead=2, d_max=0.7)
    c = spec.candidates(0.5)
    assert c == [0.5, 0.5 * 1.25, 0.5 * 0.8, 0.7, 0.5 * 0.8 * 0.8]  # the lattice, clipped


def test_dead_band_tuning_of_the_anfsmc_dive_in_batches():
    df = load(ANFSMC, ["simulation.t_end=12", "simulation.dt=0.01"])
    run_batch = dead_band_costs(df, "ctrl", "d", "plant.theta")

    def run(d):
        one = load(ANFSMC, ["simulation.t_end=12", "simulation.dt=0.01", f"ctrl.d={d!r}"])
        s = one.simulation
        r = Simulator(one.diagram, s["dt"], s["t_end"], s["solver"], ["plant.theta"],
                      s["log_every"]).run(seed=s["seed"])
        return integral_costs(r.t, r["plant.theta"])

    ds = np.array([0.5, 0.625, 0.4])
    iaf, itaf = run_batch(ds)
    for i, d in enumerate(ds):
        a, b = run(float(d))
        assert iaf[i] == pytest.approx(a, rel=1e-12) and itaf[i] == pytest.approx(b, rel=1e-12)
    by_error = dead_band_costs(df, "ctrl", cost=lambda r: r["ref.y"] - r["plant.z"],
                               log=["ref.y", "plant.z"])
    one = load(ANFSMC, ["simulation.t_end=12", "simulation.dt=0.01", "ctrl.d=0.4"])
    r = Simulator(one.diagram, 0.01, 12.0, log=["ref.y", "plant.z"],
                  log_every=one.simulation["log_every"]).run()
    want = integral_costs(r.t, r["ref.y"] - r["plant.z"])
    assert [float(c[0]) for c in by_error([0.4])] == pytest.approx(want, rel=1e-12)
    got, stats = tune_batched(run_batch, 0.5, outer_epochs=1, inner_epochs=4, d_max=0.95)
    assert stats.batches <= 2 and stats.calls == 4
    want = tune(run, 0.5, outer_epochs=1, inner_epochs=4, d_max=0.95)
    assert [h["d"] for h in got.history] == [h["d"] for h in want.history]
    assert got.d == want.d and got.iaf == pytest.approx(want.iaf, rel=1e-12)

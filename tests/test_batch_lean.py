"""The rewritten batch loop (blocks.core.lanepasses) gives the bits of the loop as written.

The reference is the batch loop generated without the rewrite (``optimize=False``),
run on the same arrays: the rewrite may only remove work, never change a value,
a logged sample or a diverged time.
"""
from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from blocks.batch.variants import build_chunk, variant_seeds
from blocks.core import Diagram, Simulator, codegen
from blocks.core.lanepasses import share_values
from blocks.core.loader import load
from blocks.std.math import Gain
from blocks.std.sources import Step

REPO = Path(__file__).resolve().parents[1]
DIAGRAMS = sorted(p for p in [*(REPO / "diagrams").glob("*.yaml"),
                              *(REPO / "diagrams" / "paper").glob("*.yaml")]
                  if not p.stem.endswith("_fmu"))
LANES = 3


def as_written(sim: Simulator) -> Simulator:
    """``sim`` running the batch loop without the rewrite."""
    src = codegen.generate(sim.schedule, codegen.SOLVERS[sim.solver], sim.dt, sim.ratios,
                           sim.log_signals, sim.log_every, sim.n_steps, batch=True,
                           optimize=False)
    assert "Q_" not in src[0] and "W_" not in src[0]
    sim.generated = src
    sim._fast = codegen.build(src, sim.schedule, sim.ops, sim._chk, sim._bad)
    return sim


def same_bits(x, y) -> bool:
    x, y = np.asarray(x, float), np.asarray(y, float)
    return x.shape == y.shape and np.array_equal(x.view(np.int64), y.view(np.int64))


def batch(path, values):
    df = load(path, ["simulation.t_end=1"])
    s = df.simulation

    def make():
        return Simulator(build_chunk(df.data, df.path, values), s["dt"], s["t_end"],
                         s["solver"], None, s["log_every"], lanes=LANES)
    return make


@pytest.mark.parametrize("path", DIAGRAMS, ids=lambda p: str(p.relative_to(REPO)))
def test_shipped_diagrams_give_the_same_bits(path):
    blocks = load(path).data["blocks"]
    values = {}
    if "plant" in blocks:  # swept (distinct per lane) and lane-uniform parameters
        values = {"plant.u0": np.array([1.2, 1.5, 1.8]), "plant.k_B": np.full(LANES, 1.1)}
    make = batch(path, values)
    seeds = [int(s) for s in variant_seeds(0, LANES)]
    lean, ref = make(), as_written(make())
    assert lean.generated[0] != ref.generated[0]
    a, b = lean.run(seeds=seeds), ref.run(seeds=seeds)
    assert a.names == b.names
    for name in a.names:
        assert same_bits(a[name], b[name]), name
    assert same_bits(a.diverged, b.diverged)


def test_diverged_times_are_the_same():
    """A lane that blows up is found at the same time by both loops."""
    make = batch(REPO / "diagrams" / "anfsmc_dive_5m.yaml",
                 {"plant.k_Mq": np.array([1.0, -3000.0, -1e5])})  # pitch damping < 0
    seeds = [0, 1, 2]
    a, b = make().run(seeds=seeds), as_written(make()).run(seeds=seeds)
    assert np.isnan(a.diverged[0]) and 0 < a.diverged[2] < a.diverged[1] < 1
    assert same_bits(a.diverged, b.diverged)


def test_the_dive_loop_is_rewritten():
    """Shared parameters, ``-u0`` computed once, no numpy where for the step source,
    no stage value nothing reads (the depth's stage values), numbers as 0-d arrays."""
    make = batch(REPO / "diagrams" / "anfsmc_dive_5m.yaml",
                 {"plant.u0": np.array([1.2, 1.5, 1.8])})
    src, values = make().generated
    run = next(n for n in ast.walk(ast.parse(src))
               if isinstance(n, ast.FunctionDef) and n.name == "run_chunk")
    body = ast.unparse(run)
    assert "F_where" not in body
    u0 = np.array([1.2, 1.5, 1.8])
    assert "-P_" not in body and any(np.array_equal(v, -u0) for v in values.values())
    lanes = [v for v in values.values() if isinstance(v, np.ndarray) and v.ndim == 1]
    assert len(lanes) == 4  # u0, b, c and -u0, one name each
    assert body.count("F_sin(") == 4  # one per stage
    assert "xs0" not in body  # nothing reads the depth at the stages
    # the Runge-Kutta coefficients as 0-d arrays (numpy converts a Python float every call)
    assert "0.0005 *" not in body and any(np.shape(v) == () and float(v) == 0.0005
                                          for v in values.values() if isinstance(v, np.ndarray))


def test_share_values():
    a = np.array([1.0, 2.0])
    out, rename = share_values({"P_0": a, "P_1": a.copy(), "P_2": np.full(2, -0.0),
                                "P_3": np.array([0.0, -0.0]), "P_4": np.full(2, np.nan)})
    assert rename == {"P_1": "P_0"}
    assert isinstance(out["P_2"], np.float64) and np.signbit(out["P_2"])
    assert isinstance(out["P_3"], np.ndarray)  # 0.0 and -0.0 are not one value
    assert isinstance(out["P_4"], np.float64) and np.isnan(out["P_4"])


def test_uniform_parameter_is_a_numpy_scalar_with_the_same_bits():
    d = Diagram()
    d.add(Step("ref", final=1.0))
    d.add(Gain("g", k=np.full(LANES, 0.3)))
    d.connect("ref.y", "g.u")
    sim = Simulator(d, 0.1, 0.5, lanes=LANES)
    assert all(isinstance(v, np.float64) for v in sim.generated[1].values())
    res = sim.run(seeds=[0, 1, 2])
    ref = as_written(Simulator(d, 0.1, 0.5, lanes=LANES)).run(seeds=[0, 1, 2])
    for name in res.names:
        assert same_bits(np.broadcast_to(res[name], (LANES, res.t.size)),
                         np.broadcast_to(ref[name], (LANES, ref.t.size))), name

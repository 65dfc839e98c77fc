"""The rewritten batch loop (blocks.core.compile.batch_passes) gives the bits of the loop as written.

The reference is the batch loop generated without the rewrite (``optimize=False``:
no rewrite, no traced blocks), run on the same arrays: the rewrite may only remove
work, never change a value, a logged sample or a diverged time.
"""
from __future__ import annotations

from dataclasses import replace
import ast
from pathlib import Path

import numpy as np
import pytest

from blocks.batch.variants import build_chunk, variant_seeds
from blocks.core import Diagram, Simulator
from blocks.core.compile import python_loop as codegen
from blocks.core.compile.batch_passes import share_values
from blocks.core.model.block import Block
from blocks.core.load.loader import load
from blocks.std.dynamic import UnitDelay
from blocks.std.math import Gain, Sum
from blocks.std.sources import Sine, Step

REPO = Path(__file__).resolve().parents[1]
DIAGRAMS = sorted(p for p in [*(REPO / "diagrams").glob("*.yaml"),
                              *(REPO / "diagrams" / "paper").glob("*.yaml")]
                  if not p.stem.endswith("_fmu"))
LANES = 3


def as_written(sim: Simulator) -> Simulator:
    """``sim`` running the batch loop without the rewrite."""
    src = codegen.generate(replace(sim.spec, optimize=False))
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


def test_a_variant_diverging_in_a_later_chunk_after_another_did():
    """States are checked once a chunk (2 s here): a variant that blows up in the second
    chunk, after another blew up in the first, is found at its step."""
    df = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml", ["simulation.t_end=5"])
    s = df.simulation
    values = {"plant.k_Mq": np.array([1.0, -100.0, -3000.0])}

    def make():
        return Simulator(build_chunk(df.data, df.path, values), s["dt"], s["t_end"],
                         s["solver"], None, s["log_every"], lanes=LANES)
    a, b = make().run(seeds=[0, 1, 2]), as_written(make()).run(seeds=[0, 1, 2])
    assert np.isnan(a.diverged[0]) and 2 < a.diverged[1] < 4 and a.diverged[2] < 1
    assert same_bits(a.diverged, b.diverged)
    for name in a.names:
        assert same_bits(a[name], b[name]), name


def test_the_dive_loop_is_rewritten():
    """Shared parameters, ``-u0`` computed once, no numpy where for the step source,
    no stage value nothing reads (the depth's stage values), numbers as 0-d arrays."""
    make = batch(REPO / "diagrams" / "anfsmc_dive_5m.yaml",
                 {"plant.u0": np.array([1.2, 1.5, 1.8])})
    generated = make().generated
    src, values = generated.source, generated.values
    run = next(n for n in ast.walk(ast.parse(src))
               if isinstance(n, ast.FunctionDef) and n.name == "run_chunk")
    body = ast.unparse(run)
    assert "s0 = W_" in body  # the step source picks a number, no np.where
    u0 = np.array([1.2, 1.5, 1.8])
    assert "-P_" not in body and any(np.array_equal(v, -u0) for v in values.values())
    lanes = [v for v in values.values() if isinstance(v, np.ndarray) and v.shape == (LANES,)]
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


class _Scaled(Block):
    """A discrete gain whose gain ``initialize`` sets (the loop is traced before it)."""
    type_name = "test_scaled_gain"

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")
        self.declare_discrete_state((0.0,), 0.1, names=("n",))
        self.gain = 1.0

    def initialize(self, context):
        self.gain = 3.0 + context.dt

    def output(self, t, x, u):
        return (self.gain * u[0] + x[0],)

    def update(self, t, x, u):
        return (x[0] + self.ops.sin(u[0]),)


def loop(sim) -> str:
    run = next(n for n in ast.walk(ast.parse(sim.generated[0]))
               if isinstance(n, ast.FunctionDef) and n.name == "run_chunk")
    return ast.unparse(run)


def test_the_controller_is_traced_into_the_loop():
    """The ANFSMC's output and update are numpy lines, not method calls (same bits: above)."""
    sim = batch(REPO / "diagrams" / "anfsmc_dive_5m.yaml",
                {"plant.u0": np.array([1.2, 1.5, 1.8])})()
    body = loop(sim)
    assert "o1(" not in body and "u1(" not in body and "F_tanh(" in body
    assert sim._traced


def diagram_with(block) -> Diagram:
    d = Diagram()
    d.add(Sine("src", amplitude=0.5, frequency=0.7))
    d.add(block)
    d.add(UnitDelay("z", period=0.1))  # in feedback: its input comes after its output
    d.add(Sum("sum", signs="++"))
    d.connect("src.y", "sum.u1")
    d.connect("z.y", "sum.u2")
    d.connect("sum.y", f"{block.name}.u")
    d.connect(f"{block.name}.y", "z.u")
    return d


def test_a_block_changed_by_initialize_is_run_untraced():
    d = diagram_with(_Scaled("g", ))
    sim = Simulator(d, 0.1, 2.0, lanes=LANES)
    assert "o1(" not in loop(sim)  # traced with the gain of setup ...
    a = sim.run(seeds=[0, 1, 2])
    assert "o1(" in loop(sim) and not sim._traced  # ... so run with its method calls
    b = as_written(Simulator(d, 0.1, 2.0, lanes=LANES)).run(seeds=[0, 1, 2])
    for name in a.names:
        assert same_bits(np.broadcast_to(a[name], (LANES, a.t.size)),
                         np.broadcast_to(b[name], (LANES, b.t.size))), name
    one = Simulator(d, 0.1, 2.0).run()  # and a single run agrees (gain 3.1)
    assert np.allclose(np.broadcast_to(a["g.y"], (LANES, a.t.size))[0], one["g.y"],
                       rtol=1e-12, atol=0)


def test_a_delay_whose_input_comes_later_is_not_traced():
    sim = Simulator(diagram_with(Gain("g", k=0.5)), 0.1, 1.0, lanes=LANES)
    z = [b for b, blk in enumerate(sim.schedule.blocks) if blk.name == "z"][0]
    assert z not in sim._traced and f"o{z}(" in loop(sim)

"""C backend: block parameters are arguments of the compiled loop (a new value reuses it)."""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from blocks.core import Block, Diagram, Simulator
from blocks.core.load.loader import load
from blocks.std.dynamic import Integrator
from blocks.std.math import Gain
from blocks.std.sources import Step

needs_cc = pytest.mark.skipif(not (shutil.which("cc") or shutil.which("gcc")),
                              reason="no C compiler")
REPO = Path(__file__).resolve().parents[1]


class SignByParam(Block):
    """Test-only: y = u if k > 0 else -u (Python branches on the parameter)."""
    type_name = "test_sign_by_param"
    params = {}

    def __init__(self, name, k):
        self.k = float(k)
        super().__init__(name)

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")

    def output(self, t, x, u):
        return (u[0] if self.k > 0 else -u[0],)


def ramp_diagram(block) -> Diagram:
    d = Diagram("p")
    d.add(Step("src", final=1.0))
    d.add(block)
    d.add(Integrator("i"))
    d.connect("src.y", f"{block.name}.u")
    d.connect(f"{block.name}.y", "i.u")
    return d


@needs_cc
def test_a_new_gain_reuses_the_compiled_loop_and_is_used():
    g = Gain("g", k=2.0)
    sim = Simulator(ramp_diagram(g), 0.01, 1.0, "rk4", log=["i.y"], backend="c")
    first = sim.run()
    assert sim.c_timing["reused"] is False
    for k in (3.0, -0.25, 1e-3):
        g.k = k
        res = sim.run()
        assert sim.c_timing["reused"] is True and sim.c_timing["compiled"] is False
        np.testing.assert_allclose(res["i.y"], k * np.asarray(res.t), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(first["i.y"], 2.0 * np.asarray(first.t), rtol=1e-12)


@needs_cc
def test_a_parameter_python_branches_on_is_folded_and_a_change_retraces():
    blk = SignByParam("s", 1.0)
    sim = Simulator(ramp_diagram(blk), 0.01, 0.5, "rk4", log=["i.y"], backend="c")
    up = sim.run()
    blk.k = -1.0
    down = sim.run()
    assert sim.c_timing["reused"] is False  # the new value changed the C
    np.testing.assert_allclose(up["i.y"], np.asarray(up.t), rtol=1e-12)
    np.testing.assert_allclose(down["i.y"], -np.asarray(down.t), rtol=1e-12)


@needs_cc
def test_a_controller_parameter_changed_between_c_runs_gives_the_python_runs_bits():
    df = load(str(REPO / "diagrams" / "pid_dive_5m.yaml"))
    sim = Simulator(df.diagram, 0.01, 5.0, "rk4", log=["plant.z"], backend="c")
    sim.run()
    blk = next(b for b in sim.schedule.blocks if b.name == "depth_ctrl")
    blk.k = -0.4  # was -0.25
    c = sim.run()
    assert sim.c_timing["reused"] is True
    py = Simulator(df.diagram, 0.01, 5.0, "rk4", log=["plant.z"])
    next(b for b in py.schedule.blocks if b.name == "depth_ctrl").k = -0.4
    ref = py.run()
    assert np.array_equal(c["plant.z"], ref["plant.z"])
    blk.k = -0.25
    assert not np.array_equal(sim.run()["plant.z"], ref["plant.z"])


def test_the_python_loop_reads_an_inlined_parameter_at_each_run():
    # a gain's y = k * u is inlined into the loop: k is read from the block per chunk
    g = Gain("g", k=2.0)
    sim = Simulator(ramp_diagram(g), 0.01, 1.0, "rk4", log=["i.y"])
    source = sim.generated.source
    for k in (2.0, -3.5, 0.125):
        g.k = k
        res = sim.run()
        np.testing.assert_allclose(res["i.y"], k * np.asarray(res.t), rtol=1e-12, atol=1e-15)
    assert sim.generated.source is source  # the same loop throughout


def test_a_python_run_after_a_change_diverges_where_the_new_value_says():
    from blocks.core.run.simulator import Divergence
    g = Gain("g", k=1.0)
    sim = Simulator(ramp_diagram(g), 0.01, 0.1, "rk4", log=["i.y"])
    sim.run()
    g.k = float("inf")
    with pytest.raises(Divergence) as info:
        sim.run()
    assert info.value.block in ("g", "i"), str(info.value)

"""Optional inputs: an input declared with a default may be left unwired and reads it."""
from __future__ import annotations

import math

import control
import numpy as np
import pytest

from blocks.app.base_commands import describe_block
from blocks.cli import main
from blocks.core import Block, Diagram, DiagramError, Simulator, simulate
from blocks.core.analysis import linearization as lin
from blocks.core.model.block import REGISTRY, Param
from blocks.core.load.loader import load
from blocks.app.runner import check_file
from blocks.std.sources import Constant

W0 = 0.5  # the default of input w


class Leaky(Block):
    """x' = -a x + u + w, y = x, z = 2 w (w optional, default 0.5)."""
    type_name = "test_leaky"
    params = {"a": Param(1.0, "rate", min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_input("w", default=W0)
        self.declare_output("y", feedthrough=False)
        self.declare_output("z", feedthrough=("w",))
        self.declare_continuous_state(["x"], [0.0])

    def output(self, t, x, u):
        return x[0], 2.0 * u[1]

    def derivatives(self, t, x, u):
        return (-self.a * x[0] + u[0] + u[1],)


class LeakyExpr(Leaky):
    """The same block written as expressions (inlined into the generated loop)."""
    type_name = "test_leaky_expr"
    output_expr = {"y": "x", "z": "2.0 * w"}
    derivative_expr = {"x": "-a * x + u + w"}


def loop(cls=Leaky, w=None, **params) -> Diagram:
    d = Diagram("opt")
    d.add(Constant("c", value=1.0))
    d.add(cls("b", **params))
    d.connect("c.y", "b.u")
    if w is not None:
        d.add(Constant("cw", value=w))
        d.connect("cw.y", "b.w")
    return d


def analytic(t, a, w):
    return (1.0 + w) / a * (1.0 - np.exp(-a * t))


@pytest.mark.parametrize("cls", [Leaky, LeakyExpr])
@pytest.mark.parametrize("w", [None, 2.0])
def test_single_run_reads_the_default_or_the_wire(cls, w):
    res = simulate(loop(cls, w), t_end=3.0, dt=0.01)
    value = W0 if w is None else w
    assert np.max(np.abs(res["b.y"] - analytic(res.t, 1.0, value))) < 1e-9
    assert np.all(res["b.z"] == 2.0 * value)
    assert "b.w.default" not in res  # the hidden constant is not logged by default


def test_the_default_can_be_logged_by_name():
    res = simulate(loop(), t_end=0.1, dt=0.01, log=["b.y", "b.w.default"])
    assert np.all(res["b.w.default"] == W0)


@pytest.mark.parametrize("cls", [Leaky, LeakyExpr])
def test_batch_lanes_read_the_default(cls):
    a = np.array([0.5, 1.0, 2.0])
    batch = Simulator(loop(cls, a=a), 0.01, 3.0, lanes=3).run()
    assert np.all(np.isnan(batch.diverged))
    for i, ai in enumerate(a):
        single = simulate(loop(cls, a=float(ai)), t_end=3.0, dt=0.01)
        assert np.array_equal(batch["b.y"][i], single["b.y"])
        assert np.max(np.abs(single["b.y"] - analytic(single.t, ai, W0))) < 1e-9


def test_linearisation_and_trim_see_the_default():
    d = loop(a=2.0)
    trim = lin.trim_diagram(d)
    assert trim["b.x"] == pytest.approx((1.0 + W0) / 2.0, abs=1e-10)
    # an input point at the unwired input: w -> y is 1/(s + 2), w -> z is 2
    sys = lin.linearize_diagram(d, ["b.w"], ["b.y", "b.z"], x=[trim["b.x"]])
    ref = control.ss([[-2.0]], [[1.0]], [[1.0], [0.0]], [[0.0], [2.0]])
    for omega in (0.1, 1.0, 10.0):
        assert np.allclose(sys(1j * omega), ref(1j * omega), atol=1e-7)


def test_an_unwired_input_without_default_is_still_an_error():
    d = Diagram("bad")
    d.add(Leaky("b"))  # u has no default
    with pytest.raises(DiagramError, match=r"input 'b\.u' is not connected"):
        d.compile()


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_a_non_finite_default_is_rejected(bad):
    class Bad(Block):
        type_name = "test_bad_default"

        def setup(self):
            self.declare_input("u", default=bad)

    with pytest.raises(DiagramError, match="default of input 'u' must be a finite number"):
        Bad("x")


def test_blocks_listing_shows_the_default():
    text = describe_block(Leaky)
    assert "inputs: u, w=0.5" in text
    assert "optional input" in text


def test_yaml_diagram_with_an_unwired_optional_input(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(REGISTRY, Leaky.type_name, Leaky)
    path = tmp_path / "opt.yaml"
    path.write_text("blocks:\n  c: {type: constant, value: 1}\n  b: {type: test_leaky}\n"
                    "wires:\n  - c.y -> b.u\nsimulation: {t_end: 1, dt: 0.01}\n")
    text, warnings = check_file(load(str(path)))
    assert "2 blocks" in text and "b.w = 0.5" in text and "b.w" not in text.split(
        "evaluation order:")[1].splitlines()[0]
    assert main(["run", str(path), "--out", str(tmp_path / "out"), "--no-progress"]) == 0
    header = (tmp_path / "out" / "opt.csv").read_text().splitlines()[0]
    assert "default" not in header


@pytest.mark.parametrize("lanes", [None, 3])
def test_the_c_backend_reads_the_default_too(lanes, tmp_path, monkeypatch):
    monkeypatch.setenv("DIVESIM_CACHE_DIR", str(tmp_path))
    kw = {"a": np.array([0.5, 1.0, 2.0])} if lanes else {}
    py, c = (Simulator(loop(LeakyExpr, **kw), 0.01, 3.0, lanes=lanes, backend=b).run()
             for b in ("python", "c"))
    assert np.array_equal(py["b.y"], c["b.y"]) and np.array_equal(py["b.z"], c["b.z"])

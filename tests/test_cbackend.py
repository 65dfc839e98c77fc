"""The C backend: same results as the Python backend, same errors, a cache."""
from __future__ import annotations

import math
import zlib
from pathlib import Path

import numpy as np
import pytest

from blocks.core import Diagram, Simulator
from blocks.core.compile import c_compiler as ccompile
from blocks.core.model.block import Block
from blocks.core.errors import DiagramError
from blocks.core.load.loader import load
from blocks.core.run.simulator import Divergence
from blocks.std.sources import Clock, GaussianNoise

REPO = Path(__file__).resolve().parents[1]
DIAGRAMS = sorted(p for p in (REPO / "diagrams").glob("*.yaml") if not p.stem.endswith("_fmu"))


@pytest.fixture(autouse=True, scope="module")
def cache(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    folder = tmp_path_factory.mktemp("ccache")
    mp.setenv("DIVESIM_CACHE_DIR", str(folder))
    yield folder
    mp.undo()


def both(diagram, dt, t_end, solver="rk4", log=None, log_every=1, seed=0, lanes=None,
         seeds=None, python_only=()):
    """Results on the Python and C backends; C must call back only ``python_only``."""
    out = []
    for backend in ("python", "c"):
        sim = Simulator(diagram, dt, t_end, solver, log, log_every, lanes=lanes, backend=backend)
        out.append(sim.run(seed=seed, seeds=seeds))
    assert set(sim.c_python_only) == set(python_only), sim.c_python_only
    return out


def assert_agree(a, b, rtol=1e-12):
    assert a.names == b.names
    np.testing.assert_array_equal(a.t, b.t)
    for name in a.names:
        x, y = np.asarray(a[name]), np.asarray(b[name])
        assert x.shape == y.shape, name
        scale = np.maximum(np.abs(x), np.abs(y))
        assert np.all(np.abs(x - y) <= rtol * scale + 1e-300), name


@pytest.mark.parametrize("path", DIAGRAMS, ids=[p.stem for p in DIAGRAMS])
def test_every_shipped_diagram_agrees_with_the_python_backend(path):
    df = load(path)
    sim = df.simulation
    t_end = min(sim["t_end"], 4.0)
    a, b = both(df.diagram, sim["dt"], t_end, sim["solver"], log_every=sim["log_every"],
                seed=sim["seed"])
    assert a.t.size > 10
    assert_agree(a, b)


def test_fmu_plant_runs_through_the_callback(tmp_path, monkeypatch):
    """The fallback for FMUs the C cannot drive (here forced; tests/test_fmu_cbackend.py
    has the FMU stepped from C)."""
    from blocks.auv import plant_fmu
    fmu = plant_fmu.build_fmu(tmp_path)
    df = load(REPO / "diagrams" / "anfsmc_dive_5m_fmu.yaml", [f"plant.path={fmu}"])
    monkeypatch.setenv("DIVESIM_FMU_C", "0")
    a, b = both(df.diagram, df.simulation["dt"], 2.0, seed=0, python_only=["plant"])
    assert_agree(a, b)


@pytest.mark.parametrize("solver", ["euler", "heun", "rk4"])
def test_solvers_and_logging_every_kth_step(solver):
    df = load(REPO / "diagrams" / "anfsmc_staircase.yaml")
    a, b = both(df.diagram, 0.01, 3.0, solver, log=["plant.z", "ctrl.u"], log_every=7)
    assert a.t.size == 3.0 / 0.01 // 7 + 1
    assert_agree(a, b)


def test_noise_draws_the_same_numbers_as_numpy():
    d = Diagram("noise")
    d.add(GaussianNoise("w", mean=0.5, std=2.0, period=0.1))
    d.add(Clock("clk"))
    a, b = both(d, 0.05, 3.0, seed=11)
    assert_agree(a, b, rtol=0.0)
    # independent reference: the block's documented stream, sample k held over [0.1k, 0.1k+0.1)
    draws = np.random.default_rng([11, zlib.crc32(b"w")]).standard_normal(40)
    k = np.floor(b.t / 0.1 + 1e-9).astype(int)
    np.testing.assert_array_equal(b["w.y"], 0.5 + 2.0 * draws[k])


def test_batch_lanes_agree_with_the_python_batch():
    import blocks.batch.variants  # noqa: F401
    df = load(REPO / "tests" / "data" / "noisy_dive.yaml")
    plant = df.diagram.blocks["plant"]
    lanes = 5
    # a swept plant parameter: one value per variant
    df = load(REPO / "tests" / "data" / "noisy_dive.yaml")
    from blocks.batch.batch import build_chunk
    values = {"plant.u0": np.linspace(1.2, 1.8, lanes), "k.k": np.linspace(0.2, 0.6, lanes)}
    diagram = build_chunk(df.data, df.path, values)
    a, b = both(diagram, 0.01, 3.0, lanes=lanes, seeds=[1, 2, 3, 4, 5])
    assert a["plant.z"].shape == (lanes, a.t.size)
    assert_agree(a, b)
    assert np.all(np.isnan(a.diverged)) and np.all(np.isnan(b.diverged))
    assert plant.name == "plant"
    # the variants really differ (per-lane constants and per-lane noise streams)
    assert np.ptp(b["plant.z"][:, -1]) > 1e-3
    assert np.ptp(b["n.y"][:, 10]) > 1e-3


class PythonOnly(Block):
    """y = sin(u) written with math.sin on a float: no C form."""
    type_name = "test_python_only"
    params = {}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")

    def output(self, t, x, u):
        return (math.sin(float(u[0])),)


def python_only_diagram():
    d = Diagram("pyonly")
    d.add(Clock("clk"))
    d.add(PythonOnly("f"))
    d.connect("clk.y", "f.u")
    return d


def test_python_only_block_is_called_back_in_a_single_run():
    a, b = both(python_only_diagram(), 0.01, 1.0, python_only=["f"])
    assert_agree(a, b, rtol=0.0)
    np.testing.assert_allclose(b["f.y"], np.sin(b.t), rtol=1e-15)


def test_python_only_block_is_refused_in_a_batch_naming_it():
    sim = Simulator(python_only_diagram(), 0.01, 1.0, lanes=3, backend="c")
    with pytest.raises(DiagramError, match=r"block 'f' \(test_python_only\) has no C form.*"
                                           r"float"):
        sim.run()


def test_a_blow_up_names_the_block_port_and_time_as_on_python():
    from blocks.std.math import Gain
    from blocks.std.dynamic import Integrator
    d = Diagram("blowup")
    d.add(Integrator("i", initial=1.0))
    d.add(Gain("g", k=1e3))
    d.connect("i.y", "g.u")
    d.connect("g.y", "i.u")
    msgs = []
    for backend in ("python", "c"):
        with pytest.raises(Divergence) as info:
            Simulator(d, 0.01, 10.0, backend=backend).run()
        msgs.append(str(info.value))
    assert msgs[0] == msgs[1]
    assert "'i.x'" in msgs[1] or "'g.y'" in msgs[1] or "'i.y'" in msgs[1]


def test_rerun_hits_the_cache(cache):
    df = load(REPO / "diagrams" / "fsmc_dive_5m.yaml")
    s1 = Simulator(df.diagram, 0.01, 1.0, backend="c")
    s1.run()
    ccompile._loaded.clear()  # as a new process would: only the disk cache is left
    s2 = Simulator(df.diagram, 0.01, 1.0, backend="c")
    s2.run()
    assert s2.c_timing["compiled"] is False
    assert any((cache / "c").glob("dv_*.so"))  # DIVESIM_CACHE_DIR is the cache root


def test_unknown_backend_is_a_user_error():
    with pytest.raises(DiagramError, match="unknown backend 'fortran'"):
        Simulator(python_only_diagram(), 0.01, 1.0, backend="fortran")


def test_cli_backend_flag(cli, tmp_path):
    code, out, err = cli("run", REPO / "diagrams" / "fsmc_dive_5m.yaml", "--backend", "c",
                         "--set", "simulation.t_end=2", "--out", tmp_path, "--no-progress")
    assert code == 0, err
    import json
    meta = json.loads((tmp_path / "fsmc_dive_5m.json").read_text())
    assert meta["backend"] == "c"


def test_every_standard_block_has_a_c_form(tmp_path):
    text = """
name: allstd
blocks:
  sine:  {type: sine, amplitude: 2.0, frequency: 0.3, phase: 0.2, offset: 0.1}
  ramp:  {type: ramp, slope: 0.5, t_start: 0.3}
  stair: {type: staircase, times: [0, 0.5, 1.2], values: [0, 1.0, -0.5]}
  c:     {type: constant, value: 0.7}
  prod:  {type: product, n: 3}
  dz:    {type: dead_zone, lower: -0.2, upper: 0.3}
  rl:    {type: rate_limiter, rising: 2.0, falling: -1.0, period: 0.02}
  ud:    {type: unit_delay, period: 0.03}
  zoh:   {type: zoh, period: 0.05}
  tf:    {type: transfer_fcn, num: [1, 2], den: [1, 3, 2]}
  ss:    {type: state_space, A: [[0, 1], [-4, -0.4]], B: [[0], [1]], C: [[1, 0]], D: [[0.1]]}
  pid:   {type: pid, kp: 1.0, ki: 0.5, kd: 0.1, n: 50}
  int:   {type: integrator, initial: 0.2}
  sum:   {type: sum, signs: "+-+"}
  sat:   {type: saturation, lower: -0.5, upper: 0.6}
  g:     {type: gain, k: -1.5}
  sc:    {type: scope, n: 2}
  rm:    {type: reference_model, wn: 3.0, zeta: 0.7, rate_max: 0.8, accel_max: 2.0}
  mx:    {type: mux, n: 3}
  dm:    {type: demux, widths: [1, 2]}
  sel:   {type: selector, indices: [3, 1]}
  relay: {type: relay, on_point: 0.3, off_point: -0.2}
wires:
  - sine.y -> prod.u1
  - ramp.y -> prod.u2
  - c.y -> prod.u3
  - prod.y -> dz.u
  - dz.y -> rl.u
  - rl.y -> ud.u
  - stair.y -> zoh.u
  - zoh.y -> tf.u
  - tf.y -> ss.u
  - ss.y -> sum.u1
  - ud.y -> sum.u2
  - sine.y -> sum.u3
  - sum.y -> pid.e
  - pid.y -> sat.u
  - sat.y -> g.u
  - g.y -> int.u
  - int.y -> sc.u1
  - sat.y -> sc.u2
  - sine.y -> rm.u
  - sine.y -> mx.u1
  - c.y -> mx.u2
  - ramp.y -> mx.u3
  - mx.y -> dm.u
  - mx.y -> sel.u
  - sine.y -> relay.u
"""
    path = tmp_path / "allstd.yaml"
    path.write_text(text)
    df = load(path)
    types = {b.type_name for b in df.diagram.blocks.values()}
    import blocks.std as std
    from blocks.core.model.block import REGISTRY
    shipped = {n for n, c in REGISTRY.items() if c.__module__.startswith(std.__name__)}
    from test_std_fmu import std_types  # the lookup, logic, discrete ... blocks: tested there
    # bouncing_ball needs events: variable-step only (tests/test_events.py)
    assert shipped - types - std_types() == {"clock", "noise", "step", "bouncing_ball"}
    for solver in ("rk4", "heun"):
        a, b = both(df.diagram, 0.01, 2.5, solver)
        assert_agree(a, b, rtol=0.0)


def test_a_simulator_reruns_without_tracing_again_and_rereads_the_noise():
    df = load(REPO / "diagrams" / "fsmc_dive_5m_noise.yaml")
    c = Simulator(df.diagram, 0.01, 3.0, backend="c")
    p = Simulator(df.diagram, 0.01, 3.0)
    first = c.run(seed=1)
    for seed in (1, 2):
        b = c.run(seed=seed)
        assert c.c_timing["reused"] is True
        assert_agree(p.run(seed=seed), b, rtol=0.0)
    noise = [n for n, blk in df.diagram.blocks.items() if blk.type_name == "noise"][0]
    assert not np.array_equal(first[f"{noise}.y"], b[f"{noise}.y"])  # seed 2 drew anew


def test_a_step_into_a_continuous_block_switches_on_the_major_step():
    """tk: a source's mode is held over the stages of a step, as the Python loop inlines it."""
    from blocks.std.dynamic import Integrator
    from blocks.std.sources import Step
    d = Diagram("tk")
    d.add(Step("s", t_step=0.3, final=2.0))
    d.add(Integrator("i"))
    d.connect("s.y", "i.u")
    a, b = both(d, 0.1, 1.0)
    assert_agree(a, b, rtol=0.0)
    np.testing.assert_allclose(b["i.y"][-1], 2.0 * 0.7, rtol=1e-14)  # exactly 0.7 s of input


class OpsProbe(Block):
    """Every ops function and operator on a sequence of values (one per sample)."""
    type_name = "test_ops_probe"
    params = {}

    def setup(self):
        self.declare_output("y", feedthrough=False)
        self.declare_discrete_state((0.0,), None, names=("i",))
        self.values = [0.0]
        self.xp, self.fp = [-1.0, -0.25, 0.0, 2.0], [3.0, -1.0, 0.5, 0.25]

    def initialize(self, context):
        self._vals = np.asarray(self.values, dtype=float)
        self._next = np.roll(self._vals, 1)

    def output(self, t, x, u):
        o = self.ops
        v = o.lookup(self._vals, x[0])
        w = o.lookup(self._next, x[0])
        terms = (o.clip(v, -0.5, w), o.where(v >= w, v - w, w * 0.5), o.minimum(v, w),
                 o.maximum(v, -w), o.sign(v), o.abs(w), o.floor(v), o.interp(v, self.xp, self.fp),
                 o.sin(v) * o.cos(w), o.tanh(v), o.exp(o.minimum(v, 50.0)),
                 o.sqrt(o.abs(v)), o.bipolar_sigmoid(w), v / (1.0 + w * w), (v - w) ** 2,
                 -v, o.where(v < 0.0, 1.0, 0.0), o.where(v == 0.0, 2.0, 0.0))
        acc = 0.0
        for k, term in enumerate(terms):
            acc = acc + (k + 1.0) * term
        return (acc,)

    def update(self, t, x, u):
        return (x[0] + 1.0,)


from hypothesis import given, settings, strategies as st  # noqa: E402

_PROBE = OpsProbe("p")
_DIAGRAM = Diagram("probe")
_DIAGRAM.add(_PROBE)
_SIMS = {b: Simulator(_DIAGRAM, 1.0, 39.0, backend=b) for b in ("python", "c")}


@settings(max_examples=25, deadline=None)
@given(st.lists(st.one_of(st.floats(-1e3, 1e3, allow_nan=False),
                          st.sampled_from([0.0, -0.0, -1.0, -0.25, 2.0, 0.5, -0.5, 1e-300])),
                min_size=40, max_size=40))
def test_every_op_gives_the_same_bits_in_c(values):
    _PROBE.values = values
    a, b = (_SIMS[k].run() for k in ("python", "c"))
    assert _SIMS["c"].c_python_only == {}  # really C, not a callback
    np.testing.assert_array_equal(a["p.y"], b["p.y"])


class PythonOnlyOscillator(Block):
    """x'' = -sin(x) with math.sin on floats: continuous state, no C form."""
    type_name = "test_python_only_pendulum"
    params = {}

    def setup(self):
        self.declare_input("torque")
        self.declare_output("angle", feedthrough=False)
        self.declare_continuous_state(("x", "v"), (1.0, 0.0))

    def output(self, t, x, u):
        return (x[0],)

    def derivatives(self, t, x, u):
        return (x[1], -math.sin(float(x[0])) + u[0])


def test_python_only_continuous_block_is_integrated_through_the_callback():
    from blocks.std.sources import Sine
    d = Diagram("pend")
    d.add(Sine("s", amplitude=0.3))
    d.add(PythonOnlyOscillator("p"))
    d.connect("s.y", "p.torque")
    a, b = both(d, 0.01, 5.0, python_only=["p"])
    assert_agree(a, b, rtol=0.0)


def test_a_blow_up_in_a_later_chunk_is_diagnosed_from_that_chunk():
    from blocks.std.dynamic import Integrator
    from blocks.std.math import Gain
    d = Diagram("late")
    d.add(Integrator("i", initial=1.0))
    d.add(Gain("g", k=28.0))
    d.connect("i.y", "g.u")
    d.connect("g.y", "i.u")
    msgs = []
    for backend in ("python", "c"):  # no max_abs: the state runs on to inf
        with pytest.raises(Divergence) as info:
            Simulator(d, 1e-3, 30.0, log=["i.y"], backend=backend).run()
        msgs.append((str(info.value), info.value.t))
    assert msgs[0] == msgs[1]
    assert 20.0 < msgs[1][1] < 30.0  # past the first C chunk of 20000 steps
    bounded = []
    for backend in ("python", "c"):  # a diagram's default bound stops it where it passes 1e12
        with pytest.raises(Divergence) as info:
            Simulator(d, 1e-3, 30.0, log=["i.y"], backend=backend, max_abs=1e12).run()
        bounded.append((str(info.value), info.value.t, info.value.block))
    assert bounded[0] == bounded[1] and bounded[0][2] == "i"
    assert bounded[0][1] == pytest.approx(np.log(1e12) / 28.0, abs=2e-3)

"""The optimised single-run loop (blocks.core.compile.python_passes) gives the checked loop's bits.

The reference is the loop as generated before the passes, with a finiteness
check after every block call (the one a failed run is re-run with): the
passes may only remove work, never change a value, a logged sample or an
error message.
"""
from __future__ import annotations

from dataclasses import replace
import ast
import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from blocks.core import Diagram, Simulator
from blocks.core.compile import python_loop as codegen
from blocks.core.load.loader import load
from blocks.app.runner import simulator_for
from blocks.core.run.simulator import Divergence
from blocks.std.dynamic import Integrator, TransferFcn, UnitDelay, ZeroOrderHold
from blocks.std.math import DeadZone, Gain, Product, RateLimiter, Saturation, Sum
from blocks.std.reference import ReferenceModel
from blocks.std.sources import Clock, Constant, Noise, Ramp, Sine, Step

REPO = Path(__file__).resolve().parents[1]
DIAGRAMS = sorted(p for p in [*(REPO / "diagrams").glob("*.yaml"),
                              *(REPO / "diagrams" / "paper").glob("*.yaml")]
                  if not p.stem.endswith("_fmu"))


def checked(sim: Simulator) -> Simulator:
    """``sim`` running the unoptimised loop, checked after every block call."""
    src = codegen.generate(replace(sim.spec, checked=True))
    assert "chk(" in src[0]  # as written, not rewritten
    sim._fast = codegen.build(src, sim.schedule, sim.ops, sim._chk, sim._bad)
    return sim


def assert_same_bits(a, b):
    assert a.names == b.names
    for name, x in [("t", a.t), *a.signals.items()]:
        y = b.t if name == "t" else b.signals[name]
        assert x.shape == y.shape, name
        assert np.array_equal(x.view(np.int64), y.view(np.int64)), name  # -0.0 and NaN too


def run_both(make, seed=0):
    """(optimised result or error text, checked result or error text)."""
    out = []
    for sim in (make(), checked(make())):
        try:
            out.append(sim.run(seed=seed))
        except Divergence as exc:
            out.append(str(exc))
    return out


@pytest.mark.parametrize("path", DIAGRAMS, ids=lambda p: str(p.relative_to(REPO)))
def test_shipped_diagrams_give_the_same_bits(path):
    df = load(path, ["simulation.t_end=0.5"])
    lean, ref = run_both(lambda: simulator_for(df))
    assert_same_bits(lean, ref)


def test_the_benchmark_loop_is_rewritten():
    """The rewrite does what it is for: no unread output, one sin per stage, no clip call."""
    d = Diagram()
    d.add(Step("ref", final=5.0))
    d.add(Sum("err", signs="+-"))
    d.add(Gain("k", k=0.5))
    d.add(Saturation("sat", lower=-0.4, upper=0.4))
    d.add(Constant("dq", value=0.0))
    from blocks.auv.plant import AUVPlant
    d.add(AUVPlant("plant"))
    for a, b in [("ref.y", "err.u1"), ("plant.z", "err.u2"), ("err.y", "k.u"),
                 ("k.y", "sat.u"), ("sat.y", "plant.delta"), ("dq.y", "plant.d_q")]:
        d.connect(a, b)
    log = ["ref.y", "plant.z", "plant.theta", "plant.q", "sat.y"]
    sim = Simulator(d, 0.01, 2.0, log=log)
    src = sim.generated[0]
    loop = src.split("for k in range(")[1].split("if k1 >")[0]
    assert loop.count("F_sin(") == 4          # one per RK4 stage (zdot and qdot share it)
    assert "F_clip" not in loop and "F_where" not in loop
    assert "isfinite" not in loop              # once per chunk, after the loop
    assert "k ==" not in loop                  # the last step is done after the loop
    zdot = sim.schedule.signal_names.index("plant.zdot")
    assert f"s{zdot} =" not in src            # nobody reads or logs it
    assert_same_bits(sim.run(), checked(Simulator(d, 0.01, 2.0, log=log)).run())


# ------------------------------------------------------------------ random diagrams
SOURCES = [lambda n, r: Step(n, t_step=r(0, 0.3), initial=r(-1, 1), final=r(-2, 2)),
           lambda n, r: Sine(n, amplitude=r(0, 2), frequency=r(0, 3), phase=r(-1, 1)),
           lambda n, r: Ramp(n, slope=r(-2, 2), t_start=r(0, 0.2)),
           lambda n, r: Constant(n, value=r(-1, 1)),
           lambda n, r: Clock(n),
           lambda n, r: Noise(n, std=r(0, 1), period=0.02)]
ONE_INPUT = [lambda n, r: Gain(n, k=r(-3, 3)),
             lambda n, r: Saturation(n, lower=r(-1, 0), upper=r(0, 1)),
             lambda n, r: DeadZone(n, lower=r(-0.5, 0), upper=r(0, 0.5)),
             lambda n, r: RateLimiter(n, rising=r(0.1, 5), falling=-r(0.1, 5)),
             lambda n, r: ZeroOrderHold(n, period=0.03),
             lambda n, r: ReferenceModel(n, wn=r(0.5, 3), zeta=r(0.3, 1.5)),
             lambda n, r: TransferFcn(n, num=[1.0], den=[1.0, r(0.5, 3)])]
TWO_INPUTS = [lambda n, r: Sum(n, signs="+-"), lambda n, r: Sum(n, signs="++"),
              lambda n, r: Product(n, n=2)]
MEMORY = [lambda n, r: Integrator(n, initial=r(-1, 1)),
          lambda n, r: UnitDelay(n, initial=r(-1, 1), period=0.02)]


@st.composite
def diagrams(draw):
    """A random diagram: sources, then blocks fed by earlier outputs, and integrators or
    delays fed back from anywhere (no algebraic loop)."""
    r = lambda lo, hi: draw(st.floats(lo, hi, allow_nan=False))  # noqa: E731
    d = Diagram()
    outs = []
    feedback = []
    for i in range(draw(st.integers(1, 2))):
        b = d.add(draw(st.sampled_from(MEMORY))(f"m{i}", r))
        feedback.append(b.name)
        outs.append(f"m{i}.y")
    for i in range(draw(st.integers(1, 2))):
        b = d.add(draw(st.sampled_from(SOURCES))(f"src{i}", r))
        outs.append(f"src{i}.y")
    for i in range(draw(st.integers(1, 6))):
        if draw(st.booleans()):
            b = d.add(draw(st.sampled_from(ONE_INPUT))(f"b{i}", r))
            d.connect(draw(st.sampled_from(outs)), f"b{i}.u")
        else:
            b = d.add(draw(st.sampled_from(TWO_INPUTS))(f"b{i}", r))
            d.connect(draw(st.sampled_from(outs)), f"b{i}.u1")
            d.connect(draw(st.sampled_from(outs)), f"b{i}.u2")
        outs.extend(f"b{i}.{p.name}" for p in b.outputs)
    for name in feedback:
        d.connect(draw(st.sampled_from(outs)), f"{name}.u")
    solver = draw(st.sampled_from(["euler", "heun", "rk4"]))
    log = draw(st.none() | st.lists(st.sampled_from(outs), min_size=1, max_size=3, unique=True))
    log_every = draw(st.sampled_from([1, 1, 3]))
    return d, solver, log, log_every


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(diagrams(), st.integers(0, 3))
def test_random_diagrams_give_the_same_bits(case, seed):
    d, solver, log, log_every = case
    lean, ref = run_both(lambda: Simulator(d, 0.01, 0.6, solver, log, log_every), seed)
    if isinstance(ref, str):
        assert lean == ref
    else:
        assert_same_bits(lean, ref)


def test_a_stage_time_held_under_two_names_is_read_where_it_is_set():
    """Found by the test above: in RK4's second stage ``ts = t + 0.005`` is assigned
    again, so the clock's copy ``s1 = ts`` of the first stage became where the stage
    time was read, in a block call; the call was rewritten in place and dead-store
    elimination, still seeing it read ``ts``, dropped ``s1 = ts`` (NameError)."""
    d = Diagram()
    d.add(Integrator("x"))
    d.add(Clock("clock"))
    d.add(ReferenceModel("ref", wn=0.65, zeta=0.39))
    d.connect("clock.y", "ref.u")
    d.connect("ref.y_ddot", "x.u")
    for log_every in (1, 3):
        lean, ref = run_both(lambda: Simulator(d, 0.01, 0.6, "rk4", ["clock.y", "x.y"],
                                               log_every))
        assert_same_bits(lean, ref)


def test_a_rewritten_call_keeps_what_it_reads_alive():
    """A kept (impure) call reads names the numbering rewrites: the liveness after the
    rewrite is the rewritten call's, not the call's as written."""
    from blocks.core.compile import python_passes as passes

    source = ("def f(a, g):\n"
              "    u = a + 1.0\n"
              "    v = u\n"
              "    w = v * 2.0\n"
              "    u = a + 1.0\n"       # the value u already holds
              "    y, = g(u, w)\n"
              "    t = 0.5\n"
              "    z, = g(t, y)\n"      # becomes g(0.5, y): t = 0.5 is dead then
              "    return z\n")
    out = passes.optimize(source, "f", set())
    plain, lean = {}, {}
    exec(source, plain)
    exec(out, lean)
    g = lambda p, q: (p - 3.0 * q,)  # noqa: E731
    assert lean["f"](1.25, g) == plain["f"](1.25, g)
    assert "t =" not in out


# ------------------------------------------------------------------ divergence
def feedback(k: float) -> Diagram:
    d = Diagram()
    d.add(Integrator("x", initial=1.0))
    d.add(Gain("g", k=k))
    d.add(Sine("s", amplitude=1e-3))
    d.add(Sum("sum", signs="++"))
    d.connect("x.y", "g.u")
    d.connect("g.y", "sum.u1")
    d.connect("s.y", "sum.u2")
    d.connect("sum.y", "x.u")
    return d


@pytest.mark.parametrize("t_end", [10.0, 60.0])  # the blow-up inside the first or a later chunk
def test_a_blow_up_is_named_as_by_the_checked_loop(t_end):
    """x' = 30 x overflows near t = 23.5 s; with a chunk of 2000 steps of 0.01 s the
    optimised loop notices it only at the chunk's end, and must still name the step."""
    lean, ref = run_both(lambda: Simulator(feedback(30.0), 0.01, t_end))
    if t_end < 20:
        assert_same_bits(lean, ref)
        return
    assert isinstance(lean, str) and lean == ref, (lean, ref)
    assert "'g.y'" in lean or "'sum.y'" in lean or "'x.y'" in lean
    t = float(lean.split("t = ")[1].split(" s")[0])
    # RK4 on x' = 30 x multiplies x by about e^(30 dt) per step: 30 x passes 1.8e308 at
    assert abs(t - (math.log(1.7976931348623157e308) - math.log(30.0)) / 30.0) < 0.1


def test_an_error_in_a_shared_subexpression_names_its_block():
    """sqrt(u) twice in one expression is computed once, into a temporary that still
    names the block when it raises (math domain error)."""
    from blocks.core import Block

    class Root(Block):
        type_name = "test_lean_root"
        params = {}

        def setup(self):
            self.declare_input("u")
            self.declare_output("y")
            self.output_expr = {"y": "sqrt(u) + 2.0 * sqrt(u)"}

    d = Diagram()
    d.add(Ramp("r", slope=-1.0, initial=0.5))
    d.add(Root("root"))
    d.connect("r.y", "root.u")
    sim = Simulator(d, 0.01, 1.0)
    assert re.search(r"s\d+__\d+ = F_sqrt\(", sim.generated[0])
    from blocks.core.run import failures
    with pytest.raises(ValueError) as info:
        sim._fast(0, 101, *sim._initial(0, None), [].append)
    b, t = failures.failing_block(info.value.__traceback__, sim.schedule)
    assert sim.schedule.blocks[b].name == "root" and t == pytest.approx(0.51)


def test_the_rewritten_source_is_valid_and_smaller():
    sim = Simulator(feedback(-1.0), 0.01, 1.0)
    ref = codegen.generate(replace(sim.spec, checked=True))[0]
    ast.parse(sim.generated[0])
    assert len(sim.generated[0].splitlines()) < len(ref.splitlines())


def test_a_long_chain_is_rewritten_without_deep_nesting():
    """300 gains in a row: values read once are moved into their reader, but not into one
    expression 300 deep (too deep to compile)."""
    d = Diagram()
    d.add(Sine("src"))
    prev = "src.y"
    for i in range(300):
        d.add(Gain(f"g{i}", k=1.001))
        d.connect(prev, f"g{i}.u")
        prev = f"g{i}.y"
    d.add(Integrator("x"))
    d.connect(prev, "x.u")
    make = lambda: Simulator(d, 0.01, 0.2, log=["x.y", "g299.y"])  # noqa: E731
    sim = make()
    plain = codegen.generate(replace(sim.spec, optimize=False))[0]
    assert len(sim.generated[0].splitlines()) < len(plain.splitlines())  # rewritten

    def depth(node):
        return 1 + max((depth(c) for c in ast.iter_child_nodes(node)), default=0)
    assert depth(ast.parse(sim.generated[0])) < 60
    lean, ref = run_both(make)
    assert_same_bits(lean, ref)

"""Benchmarks of batch runs, and of one closed loop in divesim, bdsim and pydrake.

1. Per-run cost of a batch: the ANFSMC 5 m dive (diagrams/anfsmc_dive_5m.yaml,
   20 s at dt = 1 ms, RK4, the controller sampled every 10 ms) as one batch of
   ``--lanes`` variants (plant.u0 on a grid, plant.k_Mq drawn, one seed each)
   against single runs of the same compiled loop, all logging the three
   metric signals, on the Python and the C backend. The single runs are timed
   as a block of consecutive runs about as long as the batch, interleaved with
   it (a short run timed alone catches the quiet moments of a shared machine
   and a long one cannot). Printed: the ratio single-run time / (batch time /
   lanes) (target >= 50), run only and with building and compiling included,
   on Python also the batch loop as written (without the rewrite of
   blocks/core/compile/batch_passes.py and the traced blocks, timed interleaved: what
   the rewrite gains), and what bounds the ratio, from numbers measured in
   the same run:

   * the cost of each kind of numpy call, the fastest of each repeat
     (interleaved with the runs: the quietest moment of the run);
   * the step's work: the operations of the C backend's traced batch step
     (hash-consed and constant-folded, so shared and folded work is counted
     once) whose value depends on a variant, a sample's operations divided
     by its period: arithmetic, and the transcendental calls by function;
   * Python: bound 1 is the transcendental calls alone (numpy runs glibc's
     sin one value at a time: 4 a step, one per RK4 stage), bound 2 adds
     one array call per arithmetic operation at the cost of the cheapest
     call there is (``np.add(a, b, out=c)`` on the lanes: no Python, no
     temporary). Against the single run's cost per step this gives the
     highest ratio a numpy batch could reach; the generated loop's own
     array calls (counted) are printed too;
   * C: a batch shares only a run's fixed cost (a run of t_end = 0: block
     initialisation, the C set-up, the result); the lane-by-lane loop's
     stepping vectorised 4 doubles wide with glibc's scalar libm calls kept.
     That is a bound of that loop only: the lane kernel (variants innermost,
     libmvec's vector sin etc.; the default on glibc >= 2.35) is measured by
     benchmarks/bench_lanes.py. The ratio is in CPU time, which more threads
     do not reduce.

   Each bound says whether 50x is reachable by that kind of loop.
2. The same single-run loop in divesim, bdsim and pydrake (when installed:
   ``pip install bdsim drake``). The controller is the same Python code in all
   three (divesim's ANFSMC block's ``output``/``update``, called by each
   tool's discrete-time block), the saturation is each tool's own block and
   the plant is written in each tool's continuous-time API. Step 1 ms in all:
   pydrake's RungeKutta2 (explicit trapezoid, order 2) against divesim's heun
   (the same method); bdsim integrates with scipy's solve_ivp only, so it
   runs RK45 held to 1 ms steps (``first_step = max_step = dt``, tolerances
   so loose that no step is rejected: order 5, 6 evaluations a step) against
   divesim's RK4 (order 4). Printed: time ratios (target divesim >= 5x
   faster) and the final depths (they agree to the integrators' accuracy).

Timings are CPU times of this process (``time.process_time``), medians of
runs interleaved in this process; only ratios mean anything on a shared
machine. Peak memory: benchmarks/bench_memory.py. Not a
test: run it by hand::

    python benchmarks/bench_batch.py [--lanes 1000] [--repeat 3] [--backend python|c|both]
                                     [--no-tools]
"""
from __future__ import annotations

import argparse
import math
import os
import re
import statistics
import sys
import time
import timeit
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import blocks  # noqa: E402,F401
from blocks.auv.controllers import ANFSMC  # noqa: E402
from blocks.auv.plant import AUVPlant  # noqa: E402
from blocks.batch.variants import build_chunk, variant_seeds  # noqa: E402
from blocks.core.load.loader import load  # noqa: E402
from blocks.core.run.simulator import Simulator  # noqa: E402

DIAGRAM = ROOT / "diagrams" / "anfsmc_dive_5m.yaml"
#: CPU time of this process: on a shared machine wall time also counts the other jobs
CLOCK = time.process_time
T_END, DT, PERIOD, DEPTH = 20.0, 1e-3, 0.01, 5.0
LIMIT = 25 * math.pi / 180
LOG = ["plant.z", "ref.y", "stern.y"]


def _median(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = CLOCK()
        out = fn()
        times.append(CLOCK() - t0)
    return statistics.median(times), out


def dive(solver="rk4"):
    return load(DIAGRAM, [f"simulation.t_end={T_END:g}", f"simulation.dt={DT:g}",
                          f"simulation.solver={solver}"])


def simulator(df, lanes=None, values=None, backend="python", t_end=None):
    s = df.simulation
    diagram = df.diagram if values is None else build_chunk(df.data, df.path, values)
    return Simulator(diagram, s["dt"], s["t_end"] if t_end is None else t_end, s["solver"],
                     LOG, s["log_every"], lanes=lanes, backend=backend)


# ---------------------------------------------------------------- 1. batch
def as_written(sim):
    """``sim`` (a Python batch) running its loop as generated, without the rewrite of
    blocks.core.compile.batch_passes and without traced blocks (the same bits)."""
    from blocks.core.compile import python_loop as codegen
    from dataclasses import replace
    src = codegen.generate(replace(sim.spec, optimize=False))
    sim._fast = codegen.build(src, sim.schedule, sim.ops, sim._chk, sim._bad)
    return sim


def _block(run, n):
    """Seconds per call of ``n`` consecutive calls of ``run``."""
    t0 = CLOCK()
    for _ in range(n):
        run()
    return (CLOCK() - t0) / n


def bench_batch(lanes: int, repeat: int, backend: str = "python") -> None:
    df = dive()
    rng = np.random.default_rng(0)
    values = {"plant.u0": np.linspace(1.2, 1.8, lanes), "plant.k_Mq": rng.uniform(0.8, 1.2, lanes)}
    seeds = [int(s) for s in variant_seeds(0, lanes)]
    single = simulator(df, backend=backend)
    batch = simulator(df, lanes, values, backend)
    empty = simulator(df, backend=backend, t_end=0.0)  # a single run's fixed cost
    single.run(), empty.run(), batch.run(seeds=seeds)  # warm (and compile, on C)
    t0 = CLOCK()
    batch.run(seeds=seeds)
    n = max(3, min(lanes, round((CLOCK() - t0) / max(_block(single.run, 3), 1e-6))))
    plain = as_written(simulator(df, lanes, values, backend)) if backend == "python" else None
    ops = traced_ops(df, lanes, values)
    table = batch.schedule.blocks[1].switch.table
    t_single, t_batch, t_empty, t_plain, costs = [], [], [], [], []
    for _ in range(repeat):  # interleaved
        costs.append(call_costs(lanes, ops, table, backend == "c"))
        t_single.append(_block(single.run, n))
        t_empty.append(_block(empty.run, n))
        t0 = CLOCK()
        res = batch.run(seeds=seeds)
        t_batch.append(CLOCK() - t0)
        if plain is not None:
            t0 = CLOCK()
            plain.run(seeds=seeds)
            t_plain.append(CLOCK() - t0)
    ts, tb, te = (statistics.median(v) for v in (t_single, t_batch, t_empty))
    t_single_e2e = _median(lambda: simulator(dive(), backend=backend).run(), repeat)[0]
    t_batch_e2e = _median(lambda: simulator(dive(), lanes, values, backend).run(seeds=seeds),
                          1)[0]
    diverged = int(np.sum(~np.isnan(res.diverged)))
    steps = round(T_END / DT)
    print(f"ANFSMC 5 m dive, {T_END:g} s at dt = {DT:g} s, RK4 ({steps} steps), "
          f"backend {backend}")
    print(f"  single run ({n} in a row)     : {ts * 1e3:8.2f} ms")
    print(f"  batch of {lanes:5d} variants     : {tb * 1e3:8.1f} ms = {tb / lanes * 1e3:.3f} ms "
          f"per variant ({diverged} diverged)")
    print(f"  per-run ratio single / (batch / {lanes}) = {ts / (tb / lanes):.1f}x  (target >= 50)")
    if plain is not None:
        tp = statistics.median(t_plain)
        print(f"  the batch loop as written (no lanepasses, no traced blocks): {tp * 1e3:.1f} ms, "
              f"{ts / (tp / lanes):.1f}x; the rewrite makes the batch {tp / tb:.2f}x faster")
    print(f"  with load + build + compile: single {t_single_e2e * 1e3:.1f} ms, batch "
          f"{t_batch_e2e * 1e3:.1f} ms: {t_single_e2e / (t_batch_e2e / lanes):.1f}x")
    stepping = max(ts - te, 1e-12)
    print(f"  single run split: fixed {te * 1e3:.3f} ms (a run of t_end = 0), stepping "
          f"{stepping * 1e3:.3f} ms = {stepping / steps * 1e9:.0f} ns per step")
    step_single, step_batch = stepping / steps, tb / lanes / steps  # s per step, per variant
    cost = {k: min(c[k] for c in costs) for k in costs[0]}  # the quietest moment of the run
    arith = ops.pop("arith", 0.0)
    t_add = cost["add"]
    t_libm = {f: cost[f] for f in ops}
    libm = sum(n * t_libm[f] for f, n in ops.items())  # s per step for all lanes
    print(f"  the step's work (the C backend's traced step: shared and constant-folded, only "
          f"what depends on a variant): {arith:.1f} arithmetic operations and "
          f"{', '.join(f'{n:g} {f}' for f, n in ops.items())} per step (a sample's work "
          "divided by its period)")
    print(f"  measured on {lanes} values (fastest call, interleaved with the runs): "
          f"np.add(a, b, out=c) {t_add * 1e6:.2f} us (the cheapest array call); "
          + "; ".join(f"np.{f} {t * 1e6:.2f} us" for f, t in t_libm.items()))
    if backend == "c":
        per_value = {f[:-6]: t for f, t in cost.items() if f.endswith("/value")}
        ceiling_c(ts, te, step_batch, lanes, ops, steps, per_value)
    else:
        ceiling_python(lanes, values, seeds, step_single, step_batch, arith, t_add, libm)


def ceiling_python(lanes, values, seeds, step_single, step_batch, arith, t_add, libm):
    """What bounds the per-run ratio of a numpy batch (printed)."""
    calls = ufunc_calls(lanes, values, seeds)
    print(f"  array calls of the generated batch loop per step (ufuncs on the variants, counted "
          f"over 200 steps): {sum(calls.values()):.1f} "
          f"({', '.join(f'{k} {v:.1f}' for k, v in calls.items() if v >= 0.5)})")
    floor_libm = libm / lanes
    floor = (libm + arith * t_add) / lanes
    best = step_single / floor
    print(f"  bound 1, the transcendental calls alone (libm, one value at a time; every variant "
          f"has its own pitch at every stage): >= {floor_libm * 1e9:.1f} ns per variant and "
          f"step: ratio <= {step_single / floor_libm:.0f}x")
    print(f"  bound 2, plus one array call per arithmetic operation at the cheapest cost (no "
          f"Python, no temporaries): >= {floor * 1e9:.1f} ns per variant and step against "
          f"{step_single * 1e9:.0f} ns for a single step: ratio <= {best:.0f}x; measured "
          f"{step_batch * 1e9:.0f} ns per variant and step "
          f"({step_single / step_batch:.1f}x, stepping only)")
    if best < 50:
        need = (step_single / 50 * lanes - libm) / t_add
        print(f"  => 50x is NOT reachable on the python backend at {lanes} lanes: it needs "
              f"<= {step_single / 50 * 1e9:.0f} ns per variant and step, i.e. at most "
              f"{max(need, 0):.0f} array calls per step besides the transcendental ones, "
              f"against the {arith:.0f} operations the step is made of (numpy does one "
              "operation per call; a compiled kernel fusing them does the same IEEE "
              "operations: see the C backend's lane kernel, benchmarks/bench_lanes.py)")
    else:
        print("  => 50x is not excluded by these bounds; the gap to the measured ratio is "
              "the loop's Python overhead and temporaries")


def call_costs(lanes: int, ops: dict, table, per_value: bool = False) -> dict[str, float]:
    """The fastest numpy call of each kind the step makes, on ``lanes`` values, now (s);
    with ``per_value`` also the transcendental functions' fastest time per value (s,
    keys ``"sin/value"``...; the cheapest of a few array sizes)."""
    a, b, o = np.linspace(-0.5, 0.5, lanes), np.linspace(1.0, 2.0, lanes), np.empty(lanes)
    out = {"add": _fastest(lambda: np.add(a, b, out=o))}
    for f in ops:
        if f == "interp":
            out[f] = _fastest(lambda: np.interp(a, table.xp_array, table.fp_array))
        elif f != "arith":
            out[f] = _fastest(lambda f=f: getattr(np, f)(a, out=o))
    if per_value:
        for n in (lanes, 4096, 100_000):
            big, res = np.linspace(-0.5, 0.5, n), np.empty(n)
            for f in ops:
                if f not in ("interp", "arith"):
                    t = _fastest(lambda f=f: getattr(np, f)(big, out=res), number=5) / n
                    out[f + "/value"] = min(t, out.get(f + "/value", t))
    return out


def ceiling_c(ts, te, step_batch, lanes, ops, steps, per_value):
    """What bounds the per-run ratio of a C batch (printed)."""
    libm = sum(n * per_value[f] for f, n in ops.items() if f in per_value)
    rest = max(step_batch - libm, 0.0)
    floor = libm + rest / 4
    print(f"  per value (numpy's float64 sin is glibc's, one value at a time; the cheapest "
          f"of {lanes}, 4,096 and 100,000 values): "
          + "; ".join(f"{f} {t * 1e9:.1f} ns" for f, t in per_value.items())
          + f": {libm * 1e9:.1f} ns of the step's transcendental calls per variant")
    print(f"  a batch shares a run's fixed part only: {te * 1e3:.3f} ms of {ts * 1e3:.3f} ms "
          f"(all of it shared: {ts / (ts - te):.2f}x); the rest is each variant's own "
          f"stepping, measured {step_batch * 1e9:.0f} ns per variant and step in the batch")
    print(f"  the lane-by-lane loop's stepping vectorised 4 wide (AVX2 doubles) with libm's "
          f"scalar calls kept: >= {floor * 1e9:.1f} ns per variant and step: ratio <= "
          f"{ts / (steps * floor):.1f}x; more threads do not change the CPU time per run")
    print("  (this assumes glibc's scalar sin etc.; the lane kernel, variants innermost with "
          "libmvec's vector forms, is not bound by it: benchmarks/bench_lanes.py)")


def traced_ops(df, lanes: int, values: dict) -> dict[str, float]:
    """Operations per step of the dive's batch step as the C backend traces it.

    The C generator's graph is hash-consed and constant-folded, and only what a
    statement needs is emitted; counted here are its operations whose value depends
    on a variant (a state, a held output, a per-variant parameter), a sample's
    operations divided by its period, an operation computed again in a later block
    of the same rate once. ``arith`` counts arithmetic, comparisons and selections;
    the transcendental calls are counted by function.
    """
    from blocks.core.compile import c_loop as cgen
    # the lane-by-lane source has the same operations as the lane kernel, written as
    # one statement each in the step loop, which count_ops reads
    old = os.environ.get("DIVESIM_SIMD_LIBM")
    os.environ["DIVESIM_SIMD_LIBM"] = "0"
    try:
        sim = simulator(df, lanes, values, "c")
        sim._initial(0, [0] * lanes)
        gen = cgen.generate(sim.spec)
    finally:
        if old is None:
            os.environ.pop("DIVESIM_SIMD_LIBM")
        else:
            os.environ["DIVESIM_SIMD_LIBM"] = old
    return count_ops(gen.source)


_LANE = re.compile(r"\b(?:x\d+|xs\d+_\d+|d\d+|L\d+|c\d+|k\d+_\d+)\b")
_VREF = re.compile(r"\b(?:v\d+|k\d+_\d+)\b")
_DEF = re.compile(r"(?:const (?:double|int) )?(\w+) = (.*);$")
_CALL = {"sin": "sin", "cos": "cos", "tan": "tan", "tanh": "tanh", "exp": "exp",
         "asin": "arcsin", "sqrt": "sqrt", "dv_interp_np": "interp"}
_INFIX = re.compile(r"(?<=[\w)]) [-+*/] ")
_IDENT = re.compile(r"\b[A-Za-z_]\w*\b")


def _n_ops(expr: str) -> tuple[str, int]:
    """(kind, numpy calls) of one C expression of the generator."""
    call = re.match(r"(\w+)\(", expr)
    if call:
        return _CALL.get(call.group(1), "arith"), 1
    if "?" in expr or re.search(r" (?:<|<=|>|>=|==|!=) ", expr):
        return "arith", 1  # a selection (where, clip, minimum) or a comparison
    if re.fullmatch(r"-\w+", expr):
        return "arith", 1
    return "arith", len(_INFIX.findall(expr))  # 0 for a copy


def count_ops(source: str) -> dict[str, float]:
    """See :func:`traced_ops`: the count over the step loop of a generated C batch."""
    body = source[source.index("for (k = k0; k < k1; k++) {"):].splitlines()[1:]
    body = [ln.strip() for ln in body[:body.index("    }")]]
    read = set()
    for s in body:  # names read anywhere in the step (what is never read is dead)
        m = _DEF.match(s)
        read.update(_IDENT.findall(m.group(2) if m else s))
    key: dict[str, str] = {}   # variable -> its value as an expression of the step's inputs
    lane: set[str] = set()     # variables whose value depends on a variant
    seen: dict[str, tuple] = {}
    rates = []
    for s in body:
        if s.endswith("{"):
            m = re.match(r"if \((LOG && )?k % (\d+) == 0\) \{", s)
            skip = s.startswith("if (LOG") or "isfinite" in s  # logging and the check
            rates.append(0.0 if skip else 1.0 / int(m.group(2)) if m else 1.0)
            continue
        if s == "}":
            rates.pop()
            continue
        m = _DEF.match(s)
        rate = math.prod(rates)
        if not m or rate == 0.0:
            continue
        name, expr = m.groups()
        canon = _VREF.sub(lambda r: key.get(r.group(), r.group()), expr)
        if re.fullmatch(r"x\d+", name):  # a state's update
            seen[f"{name} = {canon}"] = (rate, "arith", _n_ops(expr)[1])
            continue
        key[name] = f"({canon})"
        if name not in read:
            continue
        if _LANE.search(expr) or any(v in lane for v in _VREF.findall(expr)):
            lane.add(name)
            kind, n = _n_ops(expr)
            if n:
                seen[canon] = (max(rate, seen.get(canon, (0.0,))[0]), kind, n)
    out: dict[str, float] = {}
    for rate, kind, n in seen.values():
        out[kind] = out.get(kind, 0.0) + rate * n
    return out


def _fastest(fn, number=200):
    return min(timeit.repeat(fn, number=number, repeat=5, timer=CLOCK)) / number


class _Counted(np.ndarray):
    """An array that counts the ufunc calls made on it (and on arrays computed from it)."""
    calls: dict = {}

    def __array_ufunc__(self, ufunc, method, *inputs, **kw):
        _Counted.calls[ufunc.__name__] = _Counted.calls.get(ufunc.__name__, 0) + 1
        inputs = [i.view(np.ndarray) if isinstance(i, _Counted) else i for i in inputs]
        if "out" in kw:
            kw["out"] = tuple(o.view(np.ndarray) if isinstance(o, _Counted) else o
                              for o in kw["out"])
        r = getattr(ufunc, method)(*inputs, **kw)
        return r.view(_Counted) if isinstance(r, np.ndarray) and r.ndim else r


def ufunc_calls(lanes: int, values: dict, seeds, steps: int = 200) -> dict[str, float]:
    """Ufunc calls per step on the variants' arrays (a lower bound of the array calls:
    np.where and np.interp are no ufuncs, and values computed without the swept
    parameters or the states are not seen)."""
    df = load(DIAGRAM, [f"simulation.t_end={steps * DT:g}", f"simulation.dt={DT:g}"])
    sim = simulator(df, lanes, {k: v.view(_Counted) for k, v in values.items()})
    X, D, L = sim._initial(0, seeds)

    def cast(v):
        return np.asarray(v).view(_Counted) if np.ndim(v) else v
    X = tuple(cast(v) for v in X)
    D = tuple(tuple(cast(v) for v in d) for d in D)
    L = tuple(cast(v) for v in L)
    sim._bad_first = np.full(lanes, np.nan)
    _Counted.calls = {}
    with np.errstate(all="ignore"):
        sim._fast(0, steps, X, D, L, [].append)
    return {k: v / steps for k, v in sorted(_Counted.calls.items(), key=lambda kv: -kv[1])}


# ---------------------------------------------------------------- 2. other tools
def _controller():
    return ANFSMC("ctrl", period=PERIOD)


def bench_bdsim(repeat: int):
    try:
        import bdsim
        from bdsim.block import ContinuousBlock
        from bdsim.components import SampledBlock
    except ImportError as exc:
        return None, f"bdsim not installed ({exc}); pip install bdsim"
    import contextlib
    import io
    ctrl, plant = _controller(), AUVPlant("plant")

    class Law(SampledBlock):
        """The ANFSMC law at the clock ticks; its output (held) is the last state entry.

        bdsim's clock first ticks at t = T, so the sample at t = 0 (the plant at
        rest, z_d = DEPTH) is taken here, as the initial state.
        """
        nin, nout = 4, 1

        def __init__(self, clock, **kw):
            x0, u0 = ctrl.discrete.initial, (DEPTH, 0.0, 0.0, 0.0)
            first = ctrl.update(0.0, x0, u0) + (ctrl.output(0.0, x0, u0)[0],)
            super().__init__(clock=clock, x0=list(first), nin=4, nout=1, **kw)

        def output(self, t, inputs, x):
            return [x[-1]]

        def next(self, t, inputs, x):
            u = tuple(float(v) for v in inputs)
            xd = tuple(x[:-1])
            return np.array(ctrl.update(t, xd, u) + (ctrl.output(t, xd, u)[0],))

    class Plant(ContinuousBlock):
        nin, nout = 2, 3

        def __init__(self, **kw):
            super().__init__(nstates=3, x0=[0.0, 0.0, 0.0], nin=2, nout=3, **kw)

        def output(self, t, u, x):
            return [x[0], x[1], x[2]]

        def deriv(self, t, u, x):
            s = math.sin(x[1])
            return np.array([-plant.u0 * s, x[2],
                             plant.a * s + plant.b * x[2] + plant.c * u[0] + plant.e * u[1]])

    def run():
        ctrl.initialize(None)
        with contextlib.redirect_stdout(io.StringIO()):
            sim = bdsim.BDSim(animation=False, graphics=False, progress=False, quiet=True)
            bd = sim.blockdiagram()
            clock = bd.clock(PERIOD, offset=0.0)
            ref, dq = bd.CONSTANT(DEPTH), bd.CONSTANT(0.0)
            law, p = Law(clock), Plant()
            bd.add_block(law)
            bd.add_block(p)
            sat = bd.CLIP(min=-LIMIT, max=LIMIT)
            bd.connect(ref, law[0])
            for i in range(3):
                bd.connect(p[i], law[i + 1])
            bd.connect(law[0], sat)
            bd.connect(sat, p[0])
            bd.connect(dq, p[1])
            bd.compile()
            out = sim.run(bd, T_END, dt=PERIOD, max_step=DT, solver="RK45",
                          solver_args={"first_step": DT, "rtol": 1e3, "atol": 1e3})
        return float(out.x[-1][0])
    t, z = _median(run, repeat)
    return (t, z), "bdsim (scipy RK45 held to 1 ms steps)"


def bench_drake(repeat: int):
    try:
        from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator as DSim
        from pydrake.systems.framework import DiagramBuilder, LeafSystem
        from pydrake.systems.primitives import ConstantVectorSource, Saturation
    except ImportError as exc:
        return None, f"pydrake not installed ({exc}); pip install drake"
    ctrl, plant = _controller(), AUVPlant("plant")

    class Law(LeafSystem):
        def __init__(self):
            super().__init__()
            self.DeclareVectorInputPort("z_d", 1)
            self.DeclareVectorInputPort("x", 3)
            self.n = len(ctrl.discrete.initial)
            self.state = self.DeclareDiscreteState(np.array(list(ctrl.discrete.initial) + [0.0]))
            self.DeclarePeriodicDiscreteUpdateEvent(PERIOD, 0.0, self.update)
            self.DeclareVectorOutputPort("delta", 1, self.out,
                                         prerequisites_of_calc={
                                             self.discrete_state_ticket(self.state)})

        def update(self, context, discrete_state):
            t = context.get_time()
            xd = tuple(context.get_discrete_state(self.state).get_value()[:-1])
            z, th, q = self.get_input_port(1).Eval(context)
            u = (self.get_input_port(0).Eval(context)[0], z, th, q)
            new = ctrl.update(t, xd, u) + (ctrl.output(t, xd, u)[0],)
            discrete_state.get_mutable_vector(self.state).SetFromVector(np.array(new))

        def out(self, context, output):
            output.SetAtIndex(0, context.get_discrete_state(self.state).GetAtIndex(self.n))

    class Plant(LeafSystem):
        def __init__(self):
            super().__init__()
            self.DeclareVectorInputPort("delta", 1)
            self.DeclareVectorInputPort("d_q", 1)
            self.DeclareStateOutputPort("x", self.DeclareContinuousState(3))

        def DoCalcTimeDerivatives(self, context, derivatives):
            z, th, q = context.get_continuous_state_vector().CopyToVector()
            d = self.get_input_port(0).Eval(context)[0]
            e = self.get_input_port(1).Eval(context)[0]
            s = math.sin(th)
            derivatives.get_mutable_vector().SetFromVector(np.array(
                [-plant.u0 * s, q, plant.a * s + plant.b * q + plant.c * d + plant.e * e]))

    def run():
        ctrl.initialize(None)
        b = DiagramBuilder()
        ref = b.AddSystem(ConstantVectorSource([DEPTH]))
        dq = b.AddSystem(ConstantVectorSource([0.0]))
        law, sat, p = b.AddSystem(Law()), b.AddSystem(Saturation([-LIMIT], [LIMIT])), \
            b.AddSystem(Plant())
        b.Connect(ref.get_output_port(), law.get_input_port(0))
        b.Connect(p.get_output_port(0), law.get_input_port(1))
        b.Connect(law.get_output_port(0), sat.get_input_port())
        b.Connect(sat.get_output_port(), p.get_input_port(0))
        b.Connect(dq.get_output_port(), p.get_input_port(1))
        diagram = b.Build()
        sim = DSim(diagram)
        ResetIntegratorFromFlags(sim, "runge_kutta2", DT)
        sim.Initialize()
        sim.AdvanceTo(T_END)
        ctx = p.GetMyContextFromRoot(sim.get_context())
        return float(ctx.get_continuous_state_vector().GetAtIndex(0))
    t, z = _median(run, repeat)
    return (t, z), "pydrake (RungeKutta2, fixed 1 ms)"


def bench_tools(repeat: int) -> None:
    print(f"\nOne closed loop (ANFSMC 5 m dive, {T_END:g} s, dt = {DT:g} s), single run:")
    ours = {}
    for solver in ("heun", "rk4"):
        df = dive(solver)
        t, r = _median(lambda: simulator(dive(solver)).run(), repeat)  # load + build + run
        ours[solver] = (t, float(r["plant.z"][-1]))
        print(f"  divesim {solver:4s}: {t * 1e3:8.1f} ms (load, compile and run), "
              f"final z = {ours[solver][1]:.9f} m")
    for name, fn, mine in (("pydrake", bench_drake, "heun"), ("bdsim", bench_bdsim, "rk4")):
        res, text = fn(max(1, repeat // 3) if name == "bdsim" else repeat)
        if res is None:
            print(f"  {name}: {text}")
            continue
        t, z = res
        ratio = t / ours[mine][0]
        print(f"  {text}: {t * 1e3:8.1f} ms, final z = {z:.9f} m; divesim {mine} is "
              f"{ratio:.1f}x faster (target >= 5)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lanes", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--backend", choices=("python", "c", "both"), default="both")
    ap.add_argument("--no-tools", action="store_true", help="skip bdsim and pydrake")
    args = ap.parse_args(argv)
    for backend in (("python", "c") if args.backend == "both" else (args.backend,)):
        bench_batch(args.lanes, args.repeat, backend)
    if not args.no_tools:
        bench_tools(args.repeat)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

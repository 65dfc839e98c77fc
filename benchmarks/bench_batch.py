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
   and what bounds it: on Python the cost of ``np.sin`` on the lanes (libm,
   one value at a time: the RK4 stages need 4 per step) against the whole
   single step; on C a single run's fixed cost (a run of t_end = 0: block
   initialisation, the C set-up, the result) against its stepping, since a
   batch can save only the fixed part.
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
from blocks.core.loader import load  # noqa: E402
from blocks.core.simulate import Simulator  # noqa: E402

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
    t_single, t_batch, t_empty = [], [], []
    for _ in range(repeat):  # interleaved
        t_single.append(_block(single.run, n))
        t_empty.append(_block(empty.run, n))
        t0 = CLOCK()
        res = batch.run(seeds=seeds)
        t_batch.append(CLOCK() - t0)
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
    print(f"  with load + build + compile: single {t_single_e2e * 1e3:.1f} ms, batch "
          f"{t_batch_e2e * 1e3:.1f} ms: {t_single_e2e / (t_batch_e2e / lanes):.1f}x")
    stepping = max(ts - te, 1e-12)
    print(f"  single run split: fixed {te * 1e3:.3f} ms (a run of t_end = 0), stepping "
          f"{stepping * 1e3:.3f} ms = {stepping / steps * 1e9:.0f} ns per step")
    if backend == "c":
        print(f"  a batch can save at most the fixed part: single / stepping = "
              f"{ts / stepping:.2f}x; the batch steps at {tb / lanes / steps * 1e9:.0f} ns "
              "per variant and step")
        return
    calls = ufunc_calls(lanes, values, seeds)
    per_step = sum(calls.values())
    a, b, o = np.linspace(-0.5, 0.5, lanes), np.linspace(1.0, 2.0, lanes), np.empty(lanes)
    t_add = _fastest(lambda: np.add(a, b, out=o))
    t_sin = _fastest(lambda: np.sin(a, out=o))
    table = batch.schedule.blocks[1].switch.table
    t_interp = _fastest(lambda: np.interp(a, table.xp_array, table.fp_array))
    n_sin = calls.get("sin", 0)
    floor = per_step * t_add + n_sin * (t_sin - t_add)
    print(f"  array calls per step (ufuncs on the variants, counted over 200 steps): "
          f"{per_step:.1f} ({', '.join(f'{k} {v:.1f}' for k, v in calls.items() if v >= 0.5)})")
    print(f"  cheapest array call, np.add(a, b, out=c) of {lanes} values: {t_add * 1e6:.2f} us; "
          f"np.sin {t_sin * 1e6:.2f} us; np.interp on the fuzzy table {t_interp * 1e6:.1f} us "
          f"(once a sample)")
    print(f"  even at that cost for every call (no Python, no temporaries) a batch step takes "
          f">= {floor * 1e6:.1f} us = {floor / lanes * 1e9:.0f} ns per variant, against "
          f"{stepping / steps * 1e9:.0f} ns for a single step: ratio <= "
          f"{stepping / steps / (floor / lanes):.0f}x; measured "
          f"{tb / lanes / steps * 1e9:.0f} ns per variant and step")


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

"""Benchmark: the variable-step solvers against fixed-step RK4, in this process.

1. The stiff loop of examples/events/stiff_actuator.yaml (time constants 1e-4 s and
   10 s) to 100 s: bdf (rtol 1e-8) against RK4 at dt = 1e-4 s (about the largest stable
   step: RK4's stability bound is 2.8 tau = 2.8e-4 s, and its error is fine there);
   scipy's Radau (rtol 1e-10) is the reference for both.
2. The 5 m dive (diagrams/anfsmc_dive_5m.yaml, 30 s, controller sampled every 10 ms):
   rk45 (rtol 1e-8) against the shipped RK4 at 1 ms; the derivative evaluations
   of both and the largest depth difference.
3. The same rk45 dive on the C backend (the derivative function compiled) against the
   Python backend: the time inside derivative evaluations, per evaluation, and the ratio;
   then the same for a loop of 40 second-order lags in series (80 states), where the
   arithmetic, not the call, is the cost.

    python benchmarks/bench_events.py [--repeat 3]

Only the ratios in one run mean anything (the machines here are shared).
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from blocks.app.runner import simulator_for
from blocks.core.load.loader import load

ROOT = Path(__file__).resolve().parents[1]


def timed(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def stiff(repeat: int) -> None:
    path = ROOT / "examples" / "events" / "stiff_actuator.yaml"
    bdf = simulator_for(load(path))
    df = load(path)
    for key in ("rtol", "atol"):
        df.simulation.pop(key, None)
    df.simulation.update(solver="rk4", dt=1e-4, log_every=1000)
    rk4 = simulator_for(df)
    t_bdf, r_bdf = timed(bdf.run, repeat)
    t_rk4, r_rk4 = timed(rk4.run, 1)

    def f(t, x):
        u = 2.0 * (1.0 - x[1])
        return [(u - x[0]) / 1e-4, (x[0] - x[1]) / 10.0]
    ref = solve_ivp(f, (0, 100), [0.0, 0.0], method="Radau", rtol=1e-10, atol=1e-12,
                    t_eval=r_bdf.t)
    e_bdf = np.max(np.abs(r_bdf["plant.y"] - ref.y[1]))
    e_rk4 = np.max(np.abs(r_rk4["plant.y"] - ref.y[1]))
    n = r_bdf.meta["solver_stats"]["derivative_evaluations"]
    print(f"stiff loop to 100 s: bdf {t_bdf:.3f} s ({n} derivative evaluations, max error "
          f"{e_bdf:.2g}); rk4 at 1e-4 s {t_rk4:.3f} s ({4 * rk4.n_steps} evaluations, "
          f"max error {e_rk4:.2g}); rk4/bdf time {t_rk4 / t_bdf:.1f}x")


def dive(repeat: int) -> None:
    path = ROOT / "diagrams" / "anfsmc_dive_5m.yaml"
    rk4 = simulator_for(load(path))
    rk45 = simulator_for(load(path, overrides=["simulation.solver=rk45",
                                               "simulation.rtol=1e-8",
                                               "simulation.atol=1e-10"]))
    t_rk4, r_rk4 = timed(rk4.run, repeat)
    t_rk45, r_rk45 = timed(rk45.run, repeat)
    n = r_rk45.meta["solver_stats"]["derivative_evaluations"]
    dz = np.max(np.abs(r_rk45["plant.z"] - r_rk4["plant.z"]))
    print(f"5 m dive, 30 s: rk4 at 1 ms {t_rk4:.3f} s ({4 * rk4.n_steps} derivative "
          f"evaluations); rk45 {t_rk45:.3f} s ({n} evaluations, "
          f"{r_rk45.meta['solver_stats']['steps']} steps between 3000 sample hits); "
          f"max |z difference| {dz:.2g} m; rk45/rk4 time {t_rk45 / t_rk4:.1f}x")


def derivative_time(make, repeat: int) -> tuple:
    """(seconds inside derivative evaluations, run seconds, evaluations), median run."""
    sim = make()
    sim.run()  # compiles (C) and warms up
    inner, clock = sim.plan.derivatives, [0.0]

    def timed_deriv(t, x):
        t0 = time.perf_counter()
        out = inner(t, x)
        clock[0] += time.perf_counter() - t0
        return out
    sim.plan.derivatives = timed_deriv  # the run hands the plan's method to scipy
    runs = []
    for _ in range(repeat):
        clock[0] = 0.0
        t_run, r = timed(sim.run, 1)
        runs.append((clock[0], t_run, r.meta["solver_stats"]["derivative_evaluations"]))
    return sorted(runs)[len(runs) // 2]


def lag_chain(backend: str, n: int = 40):
    from blocks.core.model.block import REGISTRY
    from blocks.core.model.diagram import Diagram
    from blocks.core.run.variable_step import VariableStepSimulator, step_options
    d = Diagram()
    d.add(REGISTRY["step"]("r", t_step=0.0, initial=0.0, final=1.0))
    d.add(REGISTRY["sum"]("e", signs="+-"))
    d.connect("r.y", "e.u1")
    prev = "e.y"
    for i in range(n):
        d.add(REGISTRY["transfer_fcn"](f"p{i}", num=[1.0], den=[0.01, 0.2, 1.0]))
        d.connect(prev, f"p{i}.u")
        prev = f"p{i}.y"
    d.connect(prev, "e.u2")
    return VariableStepSimulator(d, 0.01, 5.0, "rk45", backend=backend,
                                 options=step_options("rk45", rtol=1e-8, atol=1e-10))


def c_derivatives(repeat: int) -> None:
    path = ROOT / "diagrams" / "anfsmc_dive_5m.yaml"
    over = ["simulation.solver=rk45", "simulation.rtol=1e-8", "simulation.atol=1e-10"]
    cases = {"5 m dive rk45": lambda b: simulator_for(load(
        path, overrides=over + [f"simulation.backend={b}"])),
        "40 lags in a loop rk45": lag_chain}
    for label, make in cases.items():
        (tp, rp, n), (tc, rc, _) = (derivative_time(lambda: make(b), repeat)
                                    for b in ("python", "c"))
        print(f"{label}, {n} derivative evaluations: python {tp:.3f} s "
              f"({1e6 * tp / n:.1f} us each, run {rp:.3f} s); c {tc:.3f} s "
              f"({1e6 * tc / n:.1f} us each, run {rc:.3f} s); derivatives python/c "
              f"{tp / tc:.2f}x, whole run python/c {rp / rc:.2f}x")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    stiff(args.repeat)
    dive(args.repeat)
    c_derivatives(args.repeat)

"""Benchmark: C runs with new parameter values reuse the compiled loop (issue 23).

The ANFSMC 5 m dive (diagrams/anfsmc_dive_5m.yaml, 20 s at dt = 1 ms, RK4,
logging the depth every 10 steps) on the C backend:

* ``loop``: one Simulator, ``--runs`` runs in a Python loop, each with another
  value of the controller's reaching gain ``ctrl.k1`` (set as the block's
  attribute, ``block.k1 = value``, then ``sim.run()``: what
  ``Simulator.set_parameters`` ends with for a float the block computes with,
  without its checks and rebuild, a few ms here): the float attributes
  are read by the compiled loop at run time (blocks/core/compile/run_params.py),
  so the loop compiles once; printed: how many runs compiled or re-traced;
* ``batch``: the same values as one batch of ``--runs`` variants.

Both are warmed once (the batch's C differs from the single run's: its
per-variant values are lane constants) and timed in the same process, wall
and CPU. Printed: the loop's cost per run against the batch's (target <= 1.5x)
and the largest difference of the final depths between a loop run and its lane.

    python benchmarks/bench_params.py [--runs 1000] [--t-end 20]
"""
from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from blocks.batch.variants import build_chunk
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--t-end", type=float, default=20.0)
    args = ap.parse_args()
    path = str(ROOT / "diagrams" / "anfsmc_dive_5m.yaml")
    df = load(path)
    k1 = float(next(b for b in df.diagram.compile().blocks if b.name == "ctrl").k1)
    values = np.linspace(0.5 * k1, 1.5 * k1, args.runs)
    print(f"ANFSMC dive, {args.t_end:g} s, C backend, {args.runs} values of ctrl.k1 "
          f"({values[0]:.4g} .. {values[-1]:.4g}); load {os.getloadavg()[0]:.2f} "
          f"on {os.cpu_count()} cores")

    sim = Simulator(df.diagram, 0.001, args.t_end, "rk4", ["plant.z"], 10, backend="c")
    blk = next(b for b in sim.schedule.blocks if b.name == "ctrl")
    sim.run()  # compiles (or reads the user cache)
    traced = compiled = 0
    finals = []
    w0, c0 = time.perf_counter(), time.process_time()
    for v in values:
        blk.k1 = float(v)
        res = sim.run()
        traced += not sim.c_timing["reused"]
        compiled += sim.c_timing["compiled"]
        finals.append(res["plant.z"][-1])
    loop_wall, loop_cpu = time.perf_counter() - w0, time.process_time() - c0

    bdiag = build_chunk(df.data, df.path, {"ctrl.k1": values})
    bsim = Simulator(bdiag, 0.001, args.t_end, "rk4", ["plant.z"], 10, lanes=args.runs,
                     backend="c")
    bsim.run(seeds=list(range(args.runs)))  # compiles the batch loop
    w0, c0 = time.perf_counter(), time.process_time()
    bres = bsim.run(seeds=list(range(args.runs)))
    batch_wall, batch_cpu = time.perf_counter() - w0, time.process_time() - c0
    diff = float(np.max(np.abs(np.asarray(finals) - bres["plant.z"][:, -1])))

    n = args.runs
    print(f"loop : {loop_wall:7.3f} s wall {loop_cpu:7.3f} s cpu  "
          f"({1e3 * loop_wall / n:.3f} ms a run); runs that re-traced {traced}, compiled {compiled}")
    print(f"batch: {batch_wall:7.3f} s wall {batch_cpu:7.3f} s cpu  ({1e3 * batch_wall / n:.3f} ms a run)")
    print(f"loop / batch: {loop_wall / batch_wall:.2f}x wall, {loop_cpu / batch_cpu:.2f}x cpu "
          f"(target <= 1.5x); final depth, loop run against its lane: max |diff| {diff:.3g} m")


if __name__ == "__main__":
    main()

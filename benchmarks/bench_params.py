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
* ``single``: the same Simulator run ``--runs`` times with one value (what a
  run costs with no parameter change);
* ``batch``: the same values as one batch of ``--runs`` variants (the lane
  kernel, variants innermost);
* ``lane by lane``: that batch with ``DIVESIM_SIMD_LIBM=0`` (each variant's
  steps one after another, the batch loop before issue 23's kernel).

All are warmed once (a batch's C differs from the single run's: its
per-variant values are lane constants) and timed in the same process, wall
and CPU. Printed: the loop's cost per run against each (issue 23's target:
loop <= 1.5x the batch) and the largest difference of the final depths between
a loop run and its lane. A loop of single runs cannot beat a batch whose lanes
are cheaper than a single run: the loop / kernel ratio is bounded below by
single / kernel lane, which issue 23 asks to be >= 4.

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

    blk.k1 = k1
    w0, c0 = time.perf_counter(), time.process_time()
    for _ in values:
        sim.run()
    single_wall, single_cpu = time.perf_counter() - w0, time.process_time() - c0

    bdiag = build_chunk(df.data, df.path, {"ctrl.k1": values})
    timed = {}
    for name, simd in (("batch", "1"), ("lane by lane", "0")):
        os.environ["DIVESIM_SIMD_LIBM"] = simd
        bsim = Simulator(bdiag, 0.001, args.t_end, "rk4", ["plant.z"], 10, lanes=args.runs,
                         backend="c")
        bsim.run(seeds=list(range(args.runs)))  # compiles the batch loop
        w0, c0 = time.perf_counter(), time.process_time()
        bres = bsim.run(seeds=list(range(args.runs)))
        timed[name] = (time.perf_counter() - w0, time.process_time() - c0, bres)
    os.environ.pop("DIVESIM_SIMD_LIBM")
    diff = float(np.max(np.abs(np.asarray(finals) - timed["batch"][2]["plant.z"][:, -1])))

    n = args.runs
    print(f"loop        : {loop_wall:7.3f} s wall {loop_cpu:7.3f} s cpu  "
          f"({1e3 * loop_cpu / n:.3f} ms cpu a run); runs that re-traced {traced}, compiled {compiled}")
    print(f"single      : {single_wall:7.3f} s wall {single_cpu:7.3f} s cpu  "
          f"({1e3 * single_cpu / n:.3f} ms cpu a run, no parameter change)")
    for name, (wall, cpu, _) in timed.items():
        print(f"{name:12s}: {wall:7.3f} s wall {cpu:7.3f} s cpu  ({1e3 * cpu / n:.3f} ms cpu a run)")
    for name, (wall, cpu, _) in timed.items():
        print(f"loop / {name}: {loop_wall / wall:.2f}x wall, {loop_cpu / cpu:.2f}x cpu"
              + (" (target <= 1.5x)" if name == "batch" else ""))
    print(f"loop / single: {loop_cpu / single_cpu:.2f}x cpu (the cost of a new value); "
          f"final depth, loop run against its lane: max |diff| {diff:.3g} m")


if __name__ == "__main__":
    main()

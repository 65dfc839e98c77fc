"""Benchmark: a C batch with the variants innermost against single runs (issue 23).

The ANFSMC 5 m dive (diagrams/anfsmc_dive_5m.yaml, 20 s at dt = 1 ms, RK4, the
controller every 10 ms, logging depth and pitch every 10 steps), plant.u0 on a
grid of ``--lanes`` values, all in one process, after a warm-up of each (so no
compile is timed):

* ``python single``: one run on the Python backend (the median of ``--repeat``);
* ``C single``: one run on the C backend (the median of ``--repeat``);
* ``C batch, lanes innermost``: one batch of ``--lanes`` variants with the lane
  kernel (blocks/core/compile/c_split.py, libmvec's vector sin etc.);
* ``C batch, lane by lane``: the same batch with ``DIVESIM_SIMD_LIBM=0`` (the
  loop before issue 23: each variant's steps one after another, scalar libm).

Printed: each one's CPU time (medians; a shared machine's waiting left out),
each batch's cost per run and the ratios single / (batch / lanes).
Targets (issue 23): C single / kernel per run >= 4, Python single / kernel per
run >= 100. Also the largest difference of the logged depth between the two
batches, relative to its range.

    python benchmarks/bench_lanes.py [--lanes 1000] [--repeat 5]
"""
from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import numpy as np

from blocks.batch.variants import build_chunk
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator

ROOT = Path(__file__).resolve().parents[1]
LOG = ["plant.z", "plant.theta"]


def timed(sim, repeat, **kw):
    """The median CPU time of ``repeat`` runs (CPU: a shared machine's waiting left out)."""
    sim.run(**kw)  # warm-up: compiles or reads the cache
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        res = sim.run(**kw)
        times.append(time.process_time() - t0)
    return statistics.median(times), res


def batch(df, lanes, simd: str, repeat: int):
    os.environ["DIVESIM_SIMD_LIBM"] = simd
    d = build_chunk(df.data, df.path, {"plant.u0": np.linspace(1.2, 1.8, lanes)})
    sim = Simulator(d, 0.001, 20.0, "rk4", LOG, 10, lanes=lanes, backend="c")
    return timed(sim, repeat, seeds=list(range(lanes)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lanes", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    df = load(str(ROOT / "diagrams" / "anfsmc_dive_5m.yaml"))
    print(f"ANFSMC dive 20 s, {args.lanes} lanes; load {os.getloadavg()[0]:.2f} on "
          f"{os.cpu_count()} cores")
    py, _ = timed(Simulator(df.diagram, 0.001, 20.0, "rk4", LOG, 10), max(1, args.repeat // 2))
    c1, _ = timed(Simulator(df.diagram, 0.001, 20.0, "rk4", LOG, 10, backend="c"),
                  20 * args.repeat)
    kern, rk = batch(df, args.lanes, "1", args.repeat)
    old, ro = batch(df, args.lanes, "0", args.repeat)
    n = args.lanes
    print(f"python single            {1e3 * py:9.2f} ms")
    print(f"C single                 {1e3 * c1:9.3f} ms")
    print(f"C batch, lanes innermost {1e3 * kern:9.1f} ms  ({1e3 * kern / n:.3f} ms a run)")
    print(f"C batch, lane by lane    {1e3 * old:9.1f} ms  ({1e3 * old / n:.3f} ms a run)")
    print(f"C single / kernel per run:  {c1 / (kern / n):6.2f}x (target >= 4); "
          f"lane by lane {c1 / (old / n):.2f}x")
    print(f"python single / kernel per run: {py / (kern / n):6.1f}x (target >= 100)")
    print(f"kernel / lane by lane: {old / kern:.2f}x faster; depth max |diff| / range "
          f"{np.max(np.abs(rk['plant.z'] - ro['plant.z'])) / np.ptp(ro['plant.z']):.2g}")


if __name__ == "__main__":
    main()

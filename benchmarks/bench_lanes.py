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

The contenders are timed in interleaved rounds (each round: a Python run, a
tenth of ``--lanes`` C single runs, one batch of each kind), so each ratio
compares runs made under the same load. Printed: each one's CPU time (medians
over the rounds; a shared machine's waiting left out), each batch's cost per
run, and the ratios single / (batch / lanes): the median over the rounds and
their range.
Targets (issue 23): C single / kernel per run >= 4, Python single / kernel per
run >= 100. Also the largest difference of the logged depth between the two
batches, relative to its range.

    python benchmarks/bench_lanes.py [--lanes 1000] [--repeat 7]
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


def cpu(sim, runs, **kw):
    """CPU seconds of one run of ``sim``: the median of ``runs`` runs (CPU: a shared
    machine's waiting left out)."""
    times = []
    for _ in range(runs):
        t0 = time.process_time()
        res = sim.run(**kw)
        times.append(time.process_time() - t0)
    return statistics.median(times), res


def batch_sim(df, lanes, simd: str):
    os.environ["DIVESIM_SIMD_LIBM"] = simd  # read when the batch loop is generated
    d = build_chunk(df.data, df.path, {"plant.u0": np.linspace(1.2, 1.8, lanes)})
    sim = Simulator(d, 0.001, 20.0, "rk4", LOG, 10, lanes=lanes, backend="c")
    sim.run(seeds=list(range(lanes)))  # warm-up: compiles or reads the cache
    return sim


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lanes", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=7, help="interleaved rounds")
    args = ap.parse_args()
    df = load(str(ROOT / "diagrams" / "anfsmc_dive_5m.yaml"))
    n = args.lanes
    print(f"ANFSMC dive 20 s, {n} lanes; load {os.getloadavg()[0]:.2f} on "
          f"{os.cpu_count()} cores; {args.repeat} interleaved rounds")
    py_sim = Simulator(df.diagram, 0.001, 20.0, "rk4", LOG, 10)
    c_sim = Simulator(df.diagram, 0.001, 20.0, "rk4", LOG, 10, backend="c")
    for sim in (py_sim, c_sim):
        sim.run()
    sims = {"kernel": batch_sim(df, n, "1"), "lane by lane": batch_sim(df, n, "0")}
    os.environ.pop("DIVESIM_SIMD_LIBM")
    seeds = list(range(n))
    rows = {k: [] for k in ("python", "c", "kernel", "lane by lane")}
    ratios = {"c": [], "python": [], "lane by lane": []}
    res = {}
    # each round times every contender once, so a ratio compares runs a few seconds apart;
    # the C single runs are repeated to last about as long as a batch
    for _ in range(args.repeat):
        rows["python"].append(cpu(py_sim, 1)[0])
        rows["c"].append(cpu(c_sim, max(5, n // 10))[0])
        for name, sim in sims.items():
            t, res[name] = cpu(sim, 1, seeds=seeds)
            rows[name].append(t)
        lane = rows["kernel"][-1] / n
        ratios["c"].append(rows["c"][-1] / lane)
        ratios["python"].append(rows["python"][-1] / lane)
        ratios["lane by lane"].append(rows["c"][-1] / (rows["lane by lane"][-1] / n))
    med = {k: statistics.median(v) for k, v in rows.items()}
    print(f"python single            {1e3 * med['python']:9.2f} ms")
    print(f"C single                 {1e3 * med['c']:9.3f} ms")
    print(f"C batch, lanes innermost {1e3 * med['kernel']:9.1f} ms  ({1e3 * med['kernel'] / n:.3f} ms a run)")
    print(f"C batch, lane by lane    {1e3 * med['lane by lane']:9.1f} ms  "
          f"({1e3 * med['lane by lane'] / n:.3f} ms a run)")
    c = sorted(ratios["c"])
    print(f"C single / kernel per run:  {statistics.median(c):6.2f}x median of the rounds "
          f"({c[0]:.2f}..{c[-1]:.2f}; target >= 4); lane by lane "
          f"{statistics.median(ratios['lane by lane']):.2f}x")
    print(f"python single / kernel per run: {statistics.median(ratios['python']):6.1f}x (target >= 100)")
    rk, ro = res["kernel"], res["lane by lane"]
    print(f"kernel / lane by lane: {med['lane by lane'] / med['kernel']:.2f}x faster; depth max "
          f"|diff| / range {np.max(np.abs(rk['plant.z'] - ro['plant.z'])) / np.ptp(ro['plant.z']):.2g}")


if __name__ == "__main__":
    main()

"""Benchmark: ``divesim bound`` on the 5 m step against one plain run of the same diagram.

The plain run is the diagram as shipped (the ANFSMC, RK4, dt = 1 ms, 30 s),
timed three times (median); the bound is the default ``divesim bound`` job
(cell 20 ms, starts zero, bang-bang and the controller's history, ISE then
IAE), timed once in the same process. Machines here are shared and noisy:
only the ratio means anything. It prints CPU time too (process time), which
load on the machine disturbs less than wall time.

    python benchmarks/bench_bound.py [--cost ise|iae|both] [--diagram PATH]
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import blocks  # noqa: F401
from blocks.auv.bound import bound, problem_from_file
from blocks.core.load.loader import load
from blocks.app.runner import simulator_for

DIAGRAM = Path(__file__).resolve().parents[1] / "diagrams" / "anfsmc_dive_5m.yaml"


def timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return time.perf_counter() - w, time.process_time() - c, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cost", choices=("ise", "iae", "both"), default="both")
    ap.add_argument("--diagram", default=str(DIAGRAM))
    args = ap.parse_args()
    df = load(args.diagram)
    sim = simulator_for(df)
    sim.run()  # warm up
    plain = [timed(lambda: sim.run(seed=int(df.simulation["seed"]))) for _ in range(3)]
    wall_sim = statistics.median(p[0] for p in plain)
    cpu_sim = statistics.median(p[1] for p in plain)
    costs = ("ise", "iae") if args.cost == "both" else (args.cost,)
    wall_b, cpu_b, b = timed(lambda: bound(problem_from_file(df), costs=costs))
    print(f"{Path(args.diagram).name}: t_end {df.simulation['t_end']:g} s, dt "
          f"{df.simulation['dt']:g} s, {df.simulation['solver']}")
    print(f"one plain run:     {wall_sim:8.3f} s wall, {cpu_sim:8.3f} s CPU (median of 3)")
    print(f"bound ({args.cost}):       {wall_b:8.3f} s wall, {cpu_b:8.3f} s CPU, "
          f"{sum(r.evaluations for r in b.runs)} cost+gradient evaluations in {len(b.runs)} runs")
    for cost, f in b.figures.items():
        print(f"  {cost.upper()} optimum {f[cost.upper()]:.6g} ({b.best[cost].message})")
    print(f"ratio bound / plain run: {wall_b / wall_sim:.0f}x wall, {cpu_b / cpu_sim:.0f}x CPU")


if __name__ == "__main__":
    main()

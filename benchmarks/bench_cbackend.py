"""Benchmark: the C backend against the Python backend on the ANFSMC 5 m dive,
and the C backend's compile times.

Prints, measured in this process:

* the run time of ``diagrams/anfsmc_dive_5m.yaml`` (its own dt, t_end and
  logging) on both backends, median of ``--repeat`` runs of one compiled
  ``Simulator`` each, and their ratio (target >= 20x);
* the first compile (trace + generate + cc, into an empty cache folder) and
  a cached compile (trace + generate + load the library from the cache, as a
  new process would), targets <= 0.5 s and close to 0 s.

    python benchmarks/bench_cbackend.py [--repeat 5] [--diagram FILE]
"""
from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import blocks  # noqa: F401
from blocks.core import Simulator
from blocks.core.compile import c_compiler as ccompile
from blocks.core.load.loader import load

ROOT = Path(__file__).resolve().parents[1]


def simulator(df, backend):
    s = df.simulation
    log = df.outputs.get("log", "all")
    return Simulator(df.diagram, s["dt"], s["t_end"], s["solver"],
                     None if log == "all" else list(log), s["log_every"], backend=backend)


def timed_runs(sim, seed, repeat):
    times, res = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = sim.run(seed=seed)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--diagram", default=str(ROOT / "diagrams" / "anfsmc_dive_5m.yaml"))
    args = ap.parse_args(argv)
    df = load(args.diagram)
    seed = int(df.simulation["seed"])
    with tempfile.TemporaryDirectory() as cache:
        os.environ["DIVESIM_CACHE_DIR"] = cache
        sim_c = simulator(df, "c")
        t0 = time.perf_counter()
        sim_c.run(seed=seed)
        first_run = time.perf_counter() - t0
        first = sim_c.c_timing
        ccompile._loaded.clear()  # a new process: only the disk cache is left
        again = simulator(df, "c")
        again.run(seed=seed)
        cached = again.c_timing
        sim_p = simulator(df, "python")
        sim_p.run(seed=seed)
        tp, rp = timed_runs(sim_p, seed, args.repeat)
        tc, rc = timed_runs(sim_c, seed, args.repeat)
    worst = max(float(np.max(np.abs(rp[n] - rc[n]) / np.maximum(np.abs(rp[n]), 1e-300)))
                for n in rp.names)
    name = Path(args.diagram).name
    print(f"{name}: {rp.t.size} samples, {len(rp.names)} signals logged")
    print(f"python backend run      : {tp * 1e3:9.2f} ms (median of {args.repeat})")
    print(f"c backend run           : {tc * 1e3:9.2f} ms (median of {args.repeat})")
    print(f"speed-up c / python     : {tp / tc:9.1f}x  (target >= 20x); "
          f"largest relative difference {worst:.1e}")
    print(f"first compile           : {first['trace'] + first['compile']:9.3f} s "
          f"(trace {first['trace']:.3f} s + cc {first['compile']:.3f} s wall, "
          f"{first['compile_cpu']:.3f} s cpu; target <= 0.5 s); first run in all "
          f"{first_run:.3f} s; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"cached compile          : {cached['trace'] + cached['compile']:9.3f} s "
          f"(trace {cached['trace']:.3f} s + load {cached['compile']:.4f} s; compiled again: "
          f"{cached['compiled']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

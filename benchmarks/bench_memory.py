"""Peak memory of logging: a long single run and a wide batch, in fresh processes.

1. Single run: the ANFSMC 5 m dive (diagrams/anfsmc_dive_5m.yaml) for
   ``--t-end`` s (default 2000) at dt = 1 ms, every output port logged at every
   step, in memory and streamed to an NPZ (``Simulator.run(stream=...)``).
2. Batch: the same dive, 20 s, ``--lanes`` variants (default 10,000) as one
   batch logging the three metric signals every 10 ms (as a sweep chunk does;
   plant.u0 on a grid, plant.k_Mq drawn, one seed each), in memory and
   streamed; and the same as one chunk of ``divesim sweep`` (the batch run,
   then its metrics and depth-band statistics: ``blocks.batch.batch.run_chunk``).

Each case runs in a child process that reports its peak resident set
(``resource.getrusage(RUSAGE_SELF).ru_maxrss``) and its resident set just
before the run (imports, diagram, compiled loop). Printed: the logged data
(the result's arrays), the peak, the peak over the pre-run baseline, and the
acceptance bound of a batch (peak <= 2 x logged data + 100 MB). ``--against
DIR`` runs the same children on another source tree (e.g. a checkout of the
code before this change) for a before/after in one run. Not a test::

    python benchmarks/bench_memory.py [--t-end 2000] [--lanes 10000] [--against DIR]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MB = 1e6

CHILD = r"""
import json, resource, sys
import numpy as np
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator
kind, t_end, lanes, stream = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]

def rss():
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * resource.getpagesize()

df = load("diagrams/anfsmc_dive_5m.yaml", [f"simulation.t_end={t_end:g}", "simulation.dt=0.001"])
s = df.simulation
kw = {}
if kind == "single":
    sim = Simulator(df.diagram, s["dt"], s["t_end"], s["solver"], None, 1)
else:
    from blocks.batch.variants import build_chunk, variant_seeds
    rng = np.random.default_rng(0)
    values = {"plant.u0": np.linspace(1.2, 1.8, lanes), "plant.k_Mq": rng.uniform(0.8, 1.2, lanes)}
    seeds = [int(v) for v in variant_seeds(0, lanes)]
    sim = Simulator(build_chunk(df.data, df.path, values), s["dt"], s["t_end"], s["solver"],
                    ["plant.z", "ref.y", "stern.y"], 10, lanes=lanes)
    kw["seeds"] = seeds
if stream != "-":
    kw["stream"] = stream
before = rss()
if kind == "sweep":  # one chunk of divesim sweep: the batch run, then metrics and depth band
    from blocks.batch.batch import ChunkTask, run_chunk
    data = {k: v for k, v in df.data.items() if k != "sweep"}
    sim_cfg = dict(df.simulation, log_every=10)
    task = ChunkTask(0, 0, lanes, data, df.path, sim_cfg, ("plant.z", "ref.y", "stern.y"),
                     values, np.asarray(seeds), 0)
    part = run_chunk(task)
    signals, samples = 3, int(part["t"].size)
    logged = (signals * lanes + 1) * samples * 8
else:
    res = sim.run(**kw)
    signals, samples = len(res.signals), int(res.t.size)
    logged = res.t.nbytes + sum(v.nbytes for v in res.signals.values())
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"logged": logged, "peak": peak, "before": before,
                  "signals": signals, "samples": samples}))
"""


def child(tree: Path, kind: str, t_end: float, lanes: int, stream: str | None) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree))
    out = subprocess.run([sys.executable, "-c", CHILD, kind, str(t_end), str(lanes),
                          stream or "-"], cwd=tree, env=env, capture_output=True, text=True)
    if out.returncode:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr else "failed"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def show(label: str, r: dict, bound: bool = False) -> None:
    if "error" in r:
        print(f"  {label:34s}: {r['error']}")
        return
    logged, peak, before = r["logged"] / MB, r["peak"] / MB, r["before"] / MB
    line = (f"  {label:34s}: logged {logged:8.1f} MB, peak {peak:8.1f} MB "
            f"(before the run {before:6.1f} MB; run adds {peak - before:8.1f} MB = "
            f"{(peak - before) / logged:5.2f}x logged)")
    if bound:
        limit = 2 * logged + 100
        line += f"; bound 2x + 100 = {limit:.0f} MB: {'ok' if peak <= limit else 'EXCEEDED'}"
    print(line)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=2000.0)
    ap.add_argument("--lanes", type=int, default=10000)
    ap.add_argument("--against", type=Path, help="another source tree to measure too")
    args = ap.parse_args(argv)
    trees = [("this tree", ROOT)] + ([("--against", args.against.resolve())]
                                     if args.against else [])
    with tempfile.TemporaryDirectory() as tmp:
        npz = str(Path(tmp) / "stream.npz")
        print(f"Single run, ANFSMC 5 m dive, {args.t_end:g} s at dt = 1 ms, all signals "
              "logged every step")
        for name, tree in trees:
            show(f"{name}, in memory", child(tree, "single", args.t_end, 0, None))
            if name == "this tree":
                show(f"{name}, streamed to NPZ", child(tree, "single", args.t_end, 0, npz))
        print(f"Batch, {args.lanes} lanes, 20 s, 3 signals every 10 ms")
        for name, tree in trees:
            show(f"{name}, in memory", child(tree, "batch", 20.0, args.lanes, None), True)
            if name == "this tree":
                show(f"{name}, streamed to NPZ", child(tree, "batch", 20.0, args.lanes, npz),
                     True)
        print(f"One sweep chunk of {args.lanes} variants (the batch run, then its metrics and "
              "depth band, as divesim sweep)")
        for name, tree in trees:
            show(name, child(tree, "sweep", 20.0, args.lanes, None), True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

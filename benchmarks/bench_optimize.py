"""Benchmark of divesim optimize: evaluations per second in batch against single runs.

The problem is the ANFSMC 5 m dive (diagrams/anfsmc_dive_5m.yaml, ``--t-end``
s at dt = 1 ms, RK4, the controller sampled every 10 ms) with ``ctrl.Kp`` and
``ctrl.k1`` tuned and the cost ``ISE + 10*max(0, overshoot - 2) + 0.01*TV``,
optionally over the 4 corners of ``plant.k_Mq`` and ``plant.k_Mds`` at
0.8 and 1.2 (``--corners``). One population of ``--pop`` random candidates
is evaluated

* in batch: as :func:`blocks.batch.optimize.optimize` does it, one
  :class:`~blocks.batch.optimize.Evaluator` call, every candidate x corner a
  lane of one compiled diagram (no cache hits: a fresh cache each time);
* as single runs: every candidate x corner loaded with ``--set`` overrides,
  compiled and run alone (scalar mode), the same cost evaluated on its signals.

Both give the same costs (checked, to 1e-9 relative). Printed: evaluations
per second of each and their ratio. Timings are medians of runs interleaved
in this process; only the ratio means anything on a shared machine. Not a
test: run it by hand::

    python benchmarks/bench_optimize.py [--pop 30] [--repeat 3] [--t-end 10] [--corners]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import blocks  # noqa: E402,F401
from blocks.batch.optimize import (Cache, Evaluator, parse_corner, parse_param,  # noqa: E402
                                   problem)
from blocks.core.load.loader import load  # noqa: E402
from blocks.core.run.simulator import simulate  # noqa: E402

DIAGRAM = ROOT / "diagrams" / "anfsmc_dive_5m.yaml"
COST = "ISE + 10*max(0, overshoot - 2) + 0.01*TV"
PARAMS = ["ctrl.Kp=0.5:2", "ctrl.k1=0.05:2:log"]
CORNERS = ["plant.k_Mq=0.8,1.2", "plant.k_Mds=0.8,1.2"]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--pop", type=int, default=30, help="candidates (default 30)")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--t-end", type=float, default=10.0)
    p.add_argument("--corners", action="store_true", help="the 4 corners of k_Mq, k_Mds")
    args = p.parse_args(argv)
    sets = [f"simulation.t_end={args.t_end}"]
    corners = [parse_corner(c) for c in CORNERS] if args.corners else []
    prob = problem([load(DIAGRAM, sets)], [parse_param(t) for t in PARAMS], COST, corners)
    rng = np.random.default_rng(0)
    U = rng.uniform(size=(args.pop, len(prob.params)))
    X = np.column_stack([q.to_value(U[:, j]) for j, q in enumerate(prob.params)])
    sc = prob.scenarios[0]
    grid = [dict(zip(prob.corner_values, vals)) for vals in
            zip(*prob.corner_values.values())] or [{}]

    def batch():
        with tempfile.TemporaryDirectory() as tmp:
            ev = Evaluator(prob, Cache(Path(tmp) / "c.jsonl", prob.fingerprint(),
                                       prob.columns()))
            return ev(X)

    def single():
        out = []
        for x in X:
            costs = []
            for corner in grid:
                over = sets + [f"{q.target}={float(v)!r}" for q, v in zip(prob.params, x)] + \
                    [f"{k}={float(v)!r}" for k, v in corner.items()]
                df = load(DIAGRAM, over)
                sim = df.simulation
                res = simulate(df.diagram, sim["t_end"], sim["dt"], sim["solver"], sc.log,
                               sim["log_every"], sim["seed"])
                sig = {s: res[s][None] for s in sc.log}
                c, _ = sc.cost.evaluate(res.t, sig, sc.defaults, sc.constants)
                costs.append(float(c[0]))
            out.append(max(costs))
        return np.array(out)

    tb, ts = [], []
    cb = cs = None
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        cb = batch()
        tb.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        cs = single()
        ts.append(time.perf_counter() - t0)
    np.testing.assert_allclose(cb, cs, rtol=1e-9)
    n = args.pop
    lanes = n * prob.n_corners
    b, s = statistics.median(tb), statistics.median(ts)
    print(f"ANFSMC 5 m dive, {args.t_end:g} s at 1 ms (RK4), cost {COST!r}")
    print(f"{n} candidates x {prob.n_corners} corner(s) = {lanes} runs, median of "
          f"{args.repeat}")
    print(f"batch:  {b:8.3f} s  {n / b:9.2f} evaluations/s")
    print(f"single: {s:8.3f} s  {n / s:9.2f} evaluations/s")
    print(f"ratio batch/single evaluations per second: {s / b:.1f}x (same costs to 1e-9)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

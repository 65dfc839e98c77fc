"""``divesim sweep``: run many variants of a diagram as batches and tabulate their metrics."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .commands import Progress, add_diagram_args, command, load_diagram
from ..core.errors import UserError

EPILOG = """\
sweep syntax (--sweep, repeatable; or the diagram's sweep: section):
  plant.u0=1.2:1.8:7           grid START:STOP:COUNT
  plant.k_Mds=[0.8,1,1.2]      list of values
  plant.k_Mq=uniform(0.8,1.2)  random draws (with --samples N)
  plant.k_B=normal(1,0.1)      random draws (mean, standard deviation)
Several axes combine as a grid (Cartesian product, first axis slowest) or,
with --combine zip, element by element. --sweep on the command line replaces
the diagram's sweep.params. Every variant gets its own seed (column 'seed');
'divesim run DIAGRAM --set simulation.seed=SEED --set BLOCK.PARAM=VALUE ...'
reproduces it.
"""


@command("sweep", "run many variants as batches (grid, lists, random draws); CSV of metrics")
def cmd_sweep(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim sweep", epilog=EPILOG,
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                description="Run the variants of a diagram as batches and "
                                "write one CSV row of metrics per variant, a summary and plots.")
    add_diagram_args(p)
    p.add_argument("--sweep", dest="sweeps", action="append", default=[],
                   metavar="B.P=SPEC", help="a swept float parameter (see below)")
    p.add_argument("--samples", type=int, default=None,
                   help="number of random draws (or of seed-only replicas without random axes)")
    p.add_argument("--combine", choices=("grid", "zip"), default=None,
                   help="how several axes combine (default grid, or the diagram's)")
    p.add_argument("--draw-seed", type=int, default=None,
                   help="seed of the random parameter draws (default simulation.seed)")
    p.add_argument("--out", default=None, help="output folder (default results/<name>_sweep)")
    p.add_argument("--scheduler", default="auto", metavar="auto|local|none|tcp://HOST:PORT",
                   help="where chunks run: a dask LocalCluster (local), an existing dask "
                   "cluster, or this process (none); auto = local if more than one core, "
                   "more than one chunk and at least 5e7 variant-steps, else none")
    p.add_argument("--workers", type=int, default=None, help="LocalCluster workers "
                   "(default: one per core, at most one per chunk)")
    p.add_argument("--chunk", type=int, default=None,
                   help="variants per chunk (default min(N, 500)); results depend on the "
                   "chunking at the last bit only, never on the scheduler")
    p.add_argument("--restart", action="store_true",
                   help="discard finished chunks of a different sweep in --out")
    p.add_argument("--output", default=None, metavar="B.PORT",
                   help="signal the metrics judge (default: a library's plant output, e.g. "
                   "the auv_plant's z, else the first outputs.metrics entry with a reference)")
    p.add_argument("--reference", default=None, metavar="B.PORT",
                   help="its reference (default: the signal wired to a library's set point, "
                   "e.g. z_d, or that entry's reference)")
    p.add_argument("--control", default=None, metavar="B.PORT",
                   help="the control of max_abs and total_variation (default: the signal "
                   "wired to the plant's control input, e.g. delta, else the first "
                   "outputs.metrics entry without a reference)")
    p.add_argument("--no-plot", action="store_true", help="write no PNGs")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = p.parse_args(argv)
    from ..batch.batch import run_sweep
    from ..batch.outputs import describe
    from ..batch.variants import parse_arg, spec_from_file
    for name in ("samples", "workers", "chunk"):
        v = getattr(args, name)
        if v is not None and v < 1:
            raise UserError(f"--{name} must be >= 1, got {v}")
    if args.draw_seed is not None and args.draw_seed < 0:
        raise UserError(f"--draw-seed must be >= 0, got {args.draw_seed}")
    axes = [parse_arg(text) for text in args.sweeps]  # syntax first, before loading
    df = load_diagram(args)
    spec = spec_from_file(df)
    if axes:
        spec.axes, spec.locs = axes, {}
    if args.samples is not None:
        spec.samples = args.samples
    if args.combine is not None:
        spec.combine = args.combine
    if args.draw_seed is not None:
        spec.seed = args.draw_seed
    for key in ("output", "reference", "control"):
        if getattr(args, key):
            spec.metrics[key] = getattr(args, key)
    out = Path(args.out) if args.out else Path("results") / f"{df.name}_sweep"
    progress = Progress(not args.no_progress, label="sweep")
    try:
        result = run_sweep(df, spec, out, scheduler=args.scheduler, chunk=args.chunk,
                           progress=progress, restart=args.restart, plot=not args.no_plot,
                           workers=args.workers)
    except KeyboardInterrupt as exc:
        from ..core.util.interrupts import exit_code, signal_name
        progress.close()
        print(f"interrupted ({signal_name(exc)}): every finished chunk is kept in {out}; "
              "run the same command again to resume", file=sys.stderr)
        return exit_code(exc)
    progress.close()
    print(describe(result, df))
    return 0

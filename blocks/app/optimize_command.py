"""``divesim optimize``: tune float parameters of one or more diagrams to minimise a cost."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .commands import Progress, add_trust_arg, command, overrides
from ..core.errors import UserError

EPILOG = """\
examples:
  divesim optimize diagrams/pid_dive_5m.yaml --param ctrl.k=-2:-0.01 \\
      --cost "ISE + 10*max(0, overshoot - 2)"
  divesim optimize diagrams/anfsmc_dive_2m.yaml diagrams/anfsmc_dive_5m.yaml \\
      --param ctrl.Kp=0.2:3 --param ctrl.k1=0.05:2:log \\
      --corners plant.k_Mq=0.8,1.2 --corners plant.k_Mds=0.8,1.2 --over worst \\
      --define ISE0=1.78,27.8 --cost "ISE/ISE0 + 0.1*max(0, overshoot - 2) + 0.01*TV"

cost language (docs/optimize.md): arithmetic of numbers, --define names, signals
BLOCK.PORT and metrics. Bare metrics use --track Y:R and --actuator U (inferred
for AUV diagrams): ISE IAE ITAE RMS maxe (of R - Y), overshoot settling (Y against
R), TV energy maxu (of U). Metric functions take a signal and an optional window
[T0, T1] in s (negative: from the end): ise iae itae rms energy tv maxabs mean
final, e.g. rms(ref.y - plant.z, -20); overshoot(Y, R), settling(Y, R[, BAND]).
max(a, b, ...), min(...), abs, sqrt, exp, log. A run that diverges costs inf.
"""


@command("optimize", "tune parameters of one or more diagrams to minimise a cost (DE + polish)")
def cmd_optimize(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim optimize", epilog=EPILOG,
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                description="Minimise a cost over the float parameters of one "
                                "or more diagrams (scenarios): differential evolution with "
                                "every population run as one batch, then an L-BFGS-B polish.")
    p.add_argument("diagrams", nargs="+", metavar="DIAGRAM", help="YAML diagram file(s): the "
                   "scenarios, every one with the same tuned parameters")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V",
                   help="override a parameter in every diagram, e.g. --set simulation.dt=0.01")
    p.add_argument("--set-file", dest="set_files", action="append", default=[], metavar="FILE",
                   help="apply a YAML fragment 'blocks: {B: {P: V}}' (e.g. an earlier "
                   "optimize_best.yaml) to every diagram, before the --set options")
    p.add_argument("--param", dest="params", action="append", default=[],
                   metavar="B.P=LOW:HIGH[:log]", help="a tuned float parameter and its bounds "
                   "(repeatable; :log searches on a logarithmic scale)")
    p.add_argument("--cost", dest="costs", action="append", required=True,
                   help="the cost expression (see below): once for every diagram, or once "
                   "per diagram in order")
    p.add_argument("--track", default=None, metavar="Y:R",
                   help="output and reference signals of the bare metrics, e.g. plant.z:ref.y "
                   "(default: the auv_plant's z and the signal wired to z_d)")
    p.add_argument("--actuator", default=None, metavar="U",
                   help="actuator signal of TV, energy and maxu, e.g. stern.y (default: the "
                   "signal wired to the auv_plant's delta)")
    p.add_argument("--corners", action="append", default=[], metavar="B.P=V1,V2,...",
                   help="corner values of a parameter (repeatable: every combination runs "
                   "for every candidate and scenario)")
    p.add_argument("--over", choices=("worst", "mean"), default="worst",
                   help="combine a scenario's corners: the worst (largest) cost or the mean "
                   "(default worst)")
    p.add_argument("--nominal", action="store_true",
                   help="also run every scenario at the diagram's own values of the corner "
                   "parameters; its cost is that nominal cost plus the corners' (worst or "
                   "mean), and the cost's name NOMINAL is 1 there and 0 at the corners")
    p.add_argument("--aggregate", choices=("sum", "max"), default="sum",
                   help="combine the scenarios' costs: sum or max (default sum)")
    p.add_argument("--define", dest="defines", action="append", default=[],
                   metavar="NAME=V[,V,...]", help="a constant of the cost: one value, or one "
                   "per diagram in order (e.g. a per-scenario normalisation)")
    p.add_argument("--seed", type=int, default=0, help="seed of the search (default 0)")
    p.add_argument("--popsize", type=int, default=15,
                   help="population = popsize x number of parameters (default 15)")
    p.add_argument("--maxiter", type=int, default=50,
                   help="most generations of differential evolution (default 50)")
    p.add_argument("--tol", type=float, default=0.01,
                   help="relative tolerance of convergence of differential evolution "
                   "(default 0.01)")
    p.add_argument("--no-polish", action="store_true", help="skip the L-BFGS-B polish")
    p.add_argument("--polish-iter", type=int, default=20,
                   help="most L-BFGS-B iterations of the polish (default 20)")
    p.add_argument("--max-evals", type=int, default=None,
                   help="stop before the evaluation budget is exceeded (status 'stopped'; "
                   "the same command with a larger budget goes on from the cache)")
    p.add_argument("--out", default=None,
                   help="output folder (default results/<first diagram>_optimize)")
    p.add_argument("--scheduler", default="auto", metavar="auto|local|none|tcp://HOST:PORT",
                   help="where the chunks of a batch run, as for divesim sweep (auto: a dask "
                   "LocalCluster for large generations on more than one core)")
    p.add_argument("--workers", type=int, default=None, help="LocalCluster workers")
    p.add_argument("--chunk", type=int, default=1024,
                   help="most lanes (candidates x corners) per batch run (default 1024)")
    p.add_argument("--restart", action="store_true",
                   help="discard the evaluation cache of a different problem in --out")
    p.add_argument("--no-plot", action="store_true", help="write no PNG")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_trust_arg(p)
    args = p.parse_args(argv)
    import blocks  # noqa: F401  (registers the block libraries)
    from ..batch.optimize import optimize, parse_corner, parse_define, parse_param, problem
    from ..batch.optimize_report import describe
    from ..core.load.loader import load
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers must be >= 1, got {args.workers}")
    params = [parse_param(t) for t in args.params]
    corners = [parse_corner(t) for t in args.corners]
    defines = dict(parse_define(t) for t in args.defines)
    sets = overrides(args)
    dfs = [load(path, sets) for path in args.diagrams]
    prob = problem(dfs, params, args.costs, corners, args.over, args.aggregate, defines,
                   args.track, args.actuator, args.chunk, args.nominal)
    out = (Path(args.out) if args.out else
           Path("results") / f"{Path(args.diagrams[0]).stem}_optimize")
    progress = Progress(not args.no_progress, label="optimize")
    try:
        result = optimize(prob, out, seed=args.seed, popsize=args.popsize,
                          maxiter=args.maxiter, tol=args.tol, polish=not args.no_polish,
                          polish_iter=args.polish_iter, scheduler=args.scheduler,
                          workers=args.workers, restart=args.restart,
                          max_evals=args.max_evals, progress=progress,
                          plot=not args.no_plot)
    except KeyboardInterrupt as exc:
        from ..core.util.interrupts import exit_code, signal_name
        progress.close()
        print(f"interrupted ({signal_name(exc)}): every finished evaluation is kept in {out}; "
              "run the same command again to resume", file=sys.stderr)
        return exit_code(exc)
    progress.close()
    print(describe(result))
    return 0

"""``divesim tune``: the Sect. 4.1 dead-band tuning of one block."""
from __future__ import annotations

import argparse
import math
import time
from pathlib import Path


from .commands import add_trust_arg, command
from ..core.errors import UserError, did_you_mean
from .report_tables import csv_table


def _cost_signal(df, block, signal: str):
    """A function result -> samples of the tuning signal, and its description."""
    from ..auv.plant import AUVPlant
    plants = [b for b in df.diagram.blocks.values() if isinstance(b, AUVPlant)]
    if signal in ("pitch", "error"):
        if len(plants) != 1:
            raise UserError(f"--signal {signal} needs exactly one auv_plant in the diagram; "
                            "name a logged signal BLOCK.PORT instead")
        plant = plants[0].name
        if signal == "pitch":
            return (lambda r: r[f"{plant}.theta"]), f"{plant}.theta (the paper's eqs 38-39)"
        src = next((w.src for w in df.diagram.wires if w.dst == (block.name, "z_d")), None)
        if src is None:
            raise UserError(f"--signal error: block '{block.name}' has no z_d input; name a "
                            "logged signal BLOCK.PORT instead")
        ref = f"{src[0]}.{src[1]}"
        return (lambda r: r[ref] - r[f"{plant}.z"]), f"{ref} - {plant}.z"
    return (lambda r: r[signal]), signal


@command("tune", "tune a block's dead band d by the paper's Sect. 4.1 algorithm")
def cmd_tune(argv) -> int:
    p = argparse.ArgumentParser(
        prog="divesim tune",
        description="Tune the dead band d of one block (anfsmc, fsmc) with the Sect. 4.1 "
                    "algorithm: repeated runs of the diagram with --set BLOCK.d=..., IAF and "
                    "ITAF (int |x| dt, int t|x| dt) of --signal. Writes "
                    "NAME_BLOCK_tune.json and NAME_BLOCK_tune.csv into --out.")
    p.add_argument("diagram", help="YAML diagram file")
    p.add_argument("--block", required=True, help="the block whose parameter d is tuned")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V",
                   help="override a parameter for every run, as in divesim run")
    p.add_argument("--epochs", type=int, nargs="+", default=[3, 4], metavar="N",
                   help="OUTER [INNER] epochs (default 3 4: 12 runs)")
    p.add_argument("--signal", default="pitch",
                   help="cost signal: pitch (default, the paper's theta), error (z_d - z) "
                        "or a logged BLOCK.PORT")
    p.add_argument("--ties", choices=("increase", "decrease"), default="increase",
                   help="increase: the printed rule (a tie steps d up); decrease: a tie "
                        "steps d down")
    p.add_argument("--restart-from-best", action="store_true",
                   help="start every outer epoch from the best d so far")
    p.add_argument("--d-min", type=float, default=None, help="lower limit of d (default 0.05 a)")
    p.add_argument("--d-max", type=float, default=None, help="upper limit of d (default 0.95 a)")
    p.add_argument("--out", default=None, help="output folder (default results/tune)")
    add_trust_arg(p)
    args = p.parse_args(argv)
    import blocks  # noqa: F401
    from ..core.load.loader import load
    from ..core.io.resultset import ResultSet
    from .runner import simulator_for
    from ..auv.tuning import tune

    if len(args.epochs) > 2 or any(n < 1 for n in args.epochs):
        raise UserError("--epochs takes OUTER [INNER], whole numbers >= 1")
    outer = args.epochs[0]
    inner = args.epochs[1] if len(args.epochs) == 2 else 4
    df = load(args.diagram, args.overrides)
    blocks_ = df.diagram.blocks
    if args.block not in blocks_:
        raise UserError(f"{args.diagram}: no block named '{args.block}'"
                        f"{did_you_mean(args.block, blocks_)}")
    block = blocks_[args.block]
    if "d" not in type(block).params:
        tunable = [n for n, b in blocks_.items() if "d" in type(b).params]
        raise UserError(f"block '{args.block}' ({block.type_name}) has no parameter 'd' (the "
                        "dead band) to tune" + (f"; blocks with one: {', '.join(tunable)}"
                                                if tunable else ""))
    a = float(block.param_values.get("a", math.inf))
    d0 = float(block.param_values["d"])
    d_min = args.d_min if args.d_min is not None else (0.05 * a if math.isfinite(a) else 1e-6)
    d_max = args.d_max if args.d_max is not None else (0.95 * a if math.isfinite(a) else math.inf)
    if not (0 < d_min <= d0 <= d_max < a):
        raise UserError(f"need 0 < d_min <= d <= d_max < a, got d_min = {d_min:g}, d = {d0:g}, "
                        f"d_max = {d_max:g}, a = {a:g}")
    cost_of, cost_text = _cost_signal(df, block, args.signal)
    names = simulator_for(df).schedule.signal_names
    if args.signal not in ("pitch", "error") and args.signal not in names:
        raise UserError(f"--signal: no signal '{args.signal}'{did_you_mean(args.signal, names)}")

    from ..auv.batch_tuning import dead_band_costs, speculative
    # the trials of the printed algorithm, evaluated with their x1.25 and x0.8
    # follow-ups as one batch run (same trials and costs as one run at a time)
    run = speculative(dead_band_costs(df, args.block, cost=cost_of), d_min=d_min, d_max=d_max)

    stem = f"{Path(args.diagram).stem}_{args.block}_tune"
    out = Path(args.out) if args.out else Path("results") / "tune"
    with ResultSet(out, f"{stem}.json", expected_bytes=200_000) as rs:
        t0 = time.perf_counter()
        res = tune(run, d0, outer_epochs=outer, inner_epochs=inner, d_min=d_min, d_max=d_max,
                   restart_from_best=args.restart_from_best, ties=args.ties)
        seconds = time.perf_counter() - t0
        hist_cols = ("trial", "d", "iaf", "itaf", "improved", "next_d")
        hist = [{"trial": str(i + 1), **h} for i, h in enumerate(res.history)]
        summary = {"diagram": args.diagram, "diagram_sha256": df.sha256, "block": args.block,
                   "overrides": args.overrides, "signal": cost_text, "a": a,
                   "d0": res.d0, "iaf0": res.iaf0, "itaf0": res.itaf0,
                   "d": res.d, "iaf": res.iaf, "itaf": res.itaf,
                   "outer_epochs": outer, "inner_epochs": inner, "ties": args.ties,
                   "restart_from_best": args.restart_from_best, "d_min": d_min, "d_max": d_max,
                   "seconds": round(seconds, 3), "history": res.history}
        rs.write_bytes(f"{stem}.csv", csv_table(hist, hist_cols).encode())
        rs.commit(summary)
    print(f"tuning d of '{args.block}' in {args.diagram}: IAF = int |x| dt, ITAF = int t|x| dt "
          f"of x = {cost_text}")
    print(f"{'trial':>5} {'d':>10} {'IAF':>12} {'ITAF':>12}  saved  next d")
    for h in hist:
        print(f"{h['trial']:>5} {h['d']:10.6g} {h['iaf']:12.6g} {h['itaf']:12.6g}  "
              f"{'yes' if h['improved'] else 'no ':5}  {h['next_d']:.6g}")
    change = "unchanged" if res.d == res.d0 else f"from {res.d0:g}"
    print(f"tuned d = {res.d:.6g} ({change}): IAF {res.iaf:.6g} (d0: {res.iaf0:.6g}), "
          f"ITAF {res.itaf:.6g} (d0: {res.itaf0:.6g}); {len(hist)} runs in {seconds:.1f} s")
    print(f"wrote {out / (stem + '.csv')}, {out / (stem + '.json')}")
    return 0

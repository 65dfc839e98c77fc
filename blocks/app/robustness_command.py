"""``divesim robustness``: every corner of the plant's +-20 % factors as batch lanes.

Each diagram runs once per corner of the factors (2^5 = 32 for the five
plant factors), all corners in one batch through the sweep machinery
(:func:`blocks.batch.batch.run_sweep`), and the report gives, per diagram,
the worst ISE, overshoot and max |delta| over the corners, with the corner
that attains each, and flags corners that diverge or (for a step) do not
settle by the end of the run.
"""
from __future__ import annotations

import argparse
import csv
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .commands import Progress, add_trust_arg, command
from ..core.errors import UserError

#: The five plant variation factors (blocks/auv/plant_table.py).
FACTORS = ("plant.k_B", "plant.k_Mq", "plant.k_Mds", "plant.k_Iy", "plant.k_Mqdot")
SPREAD = 0.2
#: The scenarios of issue 9's robustness report, both controllers.
DEFAULT_DIAGRAMS = tuple(f"diagrams/{c}_{k}.yaml" for k in ("dive_2m", "dive_5m",
                                                            "sine_disturbed")
                         for c in ("fsmc", "anfsmc"))
COLUMNS = ("diagram", "corners", "diverged", "unsettled", "ISE_worst", "ISE_worst_corner",
           "ISE_best", "overshoot_pct_worst", "overshoot_worst_corner",
           "max_abs_delta_deg_worst", "max_abs_delta_worst_corner", "tv_delta_rad_worst")


@dataclass
class Report:
    """The worst case of one diagram over the corners."""
    diagram: str
    factors: tuple[str, ...]
    corners: np.ndarray        # (n, len(factors)) factor values
    metrics: dict              # name -> (n,) values over the corners (NaN where diverged)
    diverged: np.ndarray       # (n,) bool
    step: bool                 # the reference is one constant set point
    delta_unit: str

    def worst(self, name: str) -> tuple[float, int | None]:
        v = self.metrics[name]
        if np.all(np.isnan(v)):
            return math.nan, None
        i = int(np.nanargmax(v))
        return float(v[i]), i

    def corner(self, i: int | None) -> str:
        """A corner as its factors' signs in order, e.g. ``-+--+`` (- is 1 - spread)."""
        if i is None:
            return ""
        return "".join("+" if v > 1.0 else "-" for v in self.corners[i])

    def where_worst(self, name: str) -> str:
        """The corner of the worst value, or ``all`` when every corner gives it."""
        value, i = self.worst(name)
        v = self.metrics[name]
        if i is not None and np.all(np.abs(v - value) <= 1e-9 * max(1.0, abs(value))):
            return "all"
        return self.corner(i)

    @property
    def unsettled(self) -> int:
        if not self.step:
            return 0
        return int(np.sum(np.isnan(self.metrics["settling_time"]) & ~self.diverged))

    def delta_scale(self) -> float:
        return math.degrees(1.0) if self.delta_unit == "rad" else 1.0

    def row(self) -> dict:
        ise, _ = self.worst("ise")
        over, _ = self.worst("overshoot") if self.step else (math.nan, None)
        dmax, _ = self.worst("max_abs")
        tv, _ = self.worst("total_variation")
        return {"diagram": self.diagram, "corners": len(self.diverged),
                "diverged": int(self.diverged.sum()), "unsettled": self.unsettled,
                "ISE_worst": ise, "ISE_worst_corner": self.where_worst("ise"),
                "ISE_best": float(np.nanmin(self.metrics["ise"]))
                if not np.all(np.isnan(self.metrics["ise"])) else math.nan,
                "overshoot_pct_worst": over,
                "overshoot_worst_corner": self.where_worst("overshoot") if self.step else "",
                "max_abs_delta_deg_worst": dmax * self.delta_scale(),
                "max_abs_delta_worst_corner": self.where_worst("max_abs"),
                "tv_delta_rad_worst": tv}


def corner_axes(factors, spread: float):
    """One list axis [1 - spread, 1 + spread] per factor (their grid is the corners)."""
    from ..batch.variants import parse_arg
    if not 0.0 < spread < 1.0:
        raise UserError(f"--spread must be between 0 and 1 (a factor 1 +- spread), got {spread}")
    if len(set(factors)) != len(factors):
        raise UserError(f"--factors names a parameter twice: {', '.join(factors)}")
    return [parse_arg(f"{f}=[{1.0 - spread!r},{1.0 + spread!r}]") for f in factors]


def robustness(df, factors=FACTORS, spread: float = SPREAD, out: Path | None = None,
               scheduler: str = "none", plot: bool = False, progress=None) -> Report:
    """Run the 2^len(factors) corners of ``df`` as one sweep and summarise them."""
    from ..batch.batch import run_sweep
    from ..batch.signals import signal_unit
    from ..batch.variants import spec_from_file
    spec = spec_from_file(df)  # keeps the diagram's sweep.metrics signals, if any
    spec.axes, spec.locs, spec.combine, spec.samples = corner_axes(tuple(factors), spread), \
        {}, "grid", None
    stem = df.name or Path(df.path).stem
    folder = Path(out or "results/robustness") / stem
    result = run_sweep(df, spec, folder, scheduler=scheduler, progress=progress,
                       restart=True, plot=plot)
    corners = np.column_stack([result.plan.values[f] for f in factors])
    ref = result.band["reference"]
    step = bool(np.all(np.isfinite(ref)) and np.ptp(ref[1:]) == 0.0) if ref.size > 1 else True
    return Report(_shown(df.path), tuple(factors), corners, result.metrics, result.diverged, step,
                  signal_unit(df, result.signals[2]))


def _shown(path: str) -> str:
    """``path`` relative to the working folder when it lies below it."""
    p = Path(path).resolve()
    try:
        return str(p.relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _num(v, digits=4) -> str:
    if isinstance(v, str):
        return v
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    return f"{v:.{digits}g}"


def _fixed(v) -> str:
    return "n/a" if math.isnan(v) else f"{v:.2f}"


def markdown(reports: list[Report], spread: float) -> str:
    factors = reports[0].factors if reports else FACTORS
    lines = [f"Corners: every combination of {', '.join(f.split('.')[-1] for f in factors)} "
             f"in {{{1 - spread:g}, {1 + spread:g}}}; a corner is written as their signs "
             f"in that order (- = {1 - spread:g}, + = {1 + spread:g}).", "",
             "| diagram | corners | diverged | unsettled | worst ISE (corner) | best ISE "
             "| worst overshoot % (corner) | worst max \\|δ\\| deg (corner) | worst TV(δ) rad |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for rep in reports:
        r = rep.row()
        over = (f"{_num(r['overshoot_pct_worst'], 3)} ({r['overshoot_worst_corner']})"
                if rep.step else "n/a (tracking)")
        lines.append(
            f"| {Path(r['diagram']).stem} | {r['corners']} | {r['diverged']} | "
            f"{r['unsettled'] if rep.step else 'n/a'} | {_fixed(r['ISE_worst'])} "
            f"({r['ISE_worst_corner']}) | {_fixed(r['ISE_best'])} | {over} | "
            f"{_num(r['max_abs_delta_deg_worst'], 3)} ({r['max_abs_delta_worst_corner']}) | "
            f"{_num(r['tv_delta_rad_worst'], 3)} |")
    return "\n".join(lines) + "\n"


def summary_csv(reports: list[Report]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    for rep in reports:
        w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in rep.row().items()})
    return buf.getvalue()


@command("robustness", "the 32 corners of the plant's +-20 % factors as batch lanes: "
         "worst ISE, overshoot and max|delta| per diagram")
def cmd_robustness(argv) -> int:
    p = argparse.ArgumentParser(
        prog="divesim robustness",
        description="Run every corner of the plant's variation factors (default the five "
        "factors at +-20 %: 32 corners, one batch per diagram) and report the worst ISE, "
        "overshoot and max |delta| with their corners, and corners that diverge or do not "
        "settle. Without diagrams: the 2 m and 5 m steps and the disturbed sinusoid, "
        "FSMC and ANFSMC.")
    p.add_argument("diagrams", nargs="*", help="YAML diagram files (default: "
                   + ", ".join(DEFAULT_DIAGRAMS) + ")")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V",
                   help="override a parameter in every diagram, e.g. --set ctrl.Kp=1.5")
    p.add_argument("--factors", default=",".join(FACTORS), metavar="B.P,...",
                   help="the float parameters varied to 1 +- spread (default: the five "
                   "plant factors)")
    p.add_argument("--spread", type=float, default=SPREAD, help="relative spread (default 0.2)")
    p.add_argument("--out", default="results/robustness",
                   help="output folder: robustness.md, robustness.csv and one sweep "
                   "folder per diagram (per-corner metrics)")
    p.add_argument("--scheduler", default="none", metavar="none|auto|local|tcp://HOST:PORT",
                   help="where the batches run (as in divesim sweep; default this process)")
    p.add_argument("--plot", action="store_true", help="also write each sweep's plots")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_trust_arg(p)
    args = p.parse_args(argv)
    import blocks  # noqa: F401  (registers the block types)
    from ..core.load.loader import load
    from ..core.io.resultset import ResultSet
    factors = tuple(f.strip() for f in args.factors.split(",") if f.strip())
    if not factors:
        raise UserError("--factors: name at least one parameter, e.g. plant.k_B")
    corner_axes(factors, args.spread)  # option errors before anything runs
    paths = args.diagrams or [str(Path(__file__).resolve().parents[2] / d)
                              for d in DEFAULT_DIAGRAMS]
    dfs = [load(path, args.overrides) for path in paths]
    out = Path(args.out)
    reports = []
    # the summary and its JSON are one result set; each diagram's corners are a
    # sweep set of their own in OUT/NAME, kept in place when the summary is swapped in
    with ResultSet(out, "robustness.json", expected_bytes=1_000_000, probe_target=True) as rs:
        for df in dfs:
            progress = Progress(not args.no_progress, label=Path(df.path).stem)
            try:
                reports.append(robustness(df, factors, args.spread, out, args.scheduler,
                                          args.plot, progress))
            finally:
                progress.close()
        text = markdown(reports, args.spread)
        rs.write_bytes("robustness.md", text.encode())
        rs.write_bytes("robustness.csv", summary_csv(reports).encode())
        rs.commit({"diagrams": [r.diagram for r in reports], "factors": list(factors),
                   "spread": args.spread, "files": ["robustness.md", "robustness.csv"]})
    print(text, end="")
    bad = [Path(r.diagram).stem for r in reports if r.diverged.any()]
    if bad:
        print(f"DIVERGED: {', '.join(bad)} (see the sweep folders in {out})")
    print(f"wrote {out / 'robustness.md'}, {out / 'robustness.csv'}")
    return 0

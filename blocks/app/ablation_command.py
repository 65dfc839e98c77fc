"""``divesim ablation``: each adaptive part of the ANFSMC on and off, on every scenario.

The variants are ``--set`` overrides of the shipped ANFSMC diagrams (the
FSMC rows are the shipped FSMC diagrams). The tuned preset ships with the
surface adaptation off (``eta1 = eta2 = eta3 = 0``: it did not earn its
place, docs/reproduction.md); the rows switch it on with the tracking law at
the rates ``eta = 0.1`` and ``1``. The network off is ``k_eq = 0`` (its
output is then exactly 0). Every other parameter is the diagram's, so a row
differs from the shipped ANFSMC by one part only. The measures are the ones of
``divesim compare`` plus the RMS error over the last 20 s of a run.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .commands import command
from ..core.errors import UserError, did_you_mean
from . import compare_command as C
from .report_tables import format_number



def surface_on(eta: float) -> list[str]:
    """Overrides that switch the tracking-law surface adaptation on at rate ``eta``."""
    return ["ctrl.adapt_law=tracking"] + [f"ctrl.eta{i}={eta:g}" for i in (1, 2, 3)]


NETWORK_OFF = ["ctrl.k_eq=0"]
#: (label, controller prefix, overrides) in table order.
VARIANTS = (
    ("ANFSMC as shipped (network on, surface fixed)", "anfsmc", []),
    ("surface adaptation on, eta 0.1", "anfsmc", surface_on(0.1)),
    ("surface adaptation on, eta 1", "anfsmc", surface_on(1.0)),
    ("network off", "anfsmc", NETWORK_OFF),
    ("FSMC (nominal-model u_eq)", "fsmc", []),
)
COLUMNS = ("ISE", "IAE", "overshoot_pct", "tv_delta_rad", "rms_last20")


def ablation_rows(keys, dt=None, diagrams: Path = C.DIAGRAMS) -> list[dict]:
    """One row per scenario and variant with the measures of :data:`COLUMNS`."""
    rows = []
    for key in keys:
        scn = C.BY_KEY[key]
        for label, ctrl, overrides in VARIANTS:
            df, res = C.run_scenario(key, ctrl, diagrams, dt, overrides)
            row = C.scenario_metrics(scn, df, res)
            late = res.t >= res.t[-1] - 20.0
            err = np.asarray(res["ref.y"]) - np.asarray(res["plant.z"])
            row["rms_last20"] = float(np.sqrt(np.mean(err[late] ** 2)))
            rows.append({"scenario": key, "title": scn.title, "variant": label, **row})
    return rows


def markdown(rows: list[dict]) -> str:
    lines = ["| scenario | variant | ISE | IAE | overshoot % | TV(δ) rad | RMS last 20 s m |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| " + " | ".join([r["title"], r["variant"]] + [
            format_number(r[c], 4) for c in COLUMNS]) + " |")
    return "\n".join(lines) + "\n"


@command("ablation", "the ANFSMC's adaptive parts on and off on every scenario (markdown table)")
def cmd_ablation(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim ablation", description=__doc__.split("\n\n")[0])
    p.add_argument("--scenarios", default="all", help="comma-separated keys (default all)")
    p.add_argument("--quick", action="store_true", help=f"dt = {C.QUICK_DT} s (the controllers' "
                   "sample period; equal to the 1 ms figures to ~1e-9, docs/reproduction.md)")
    p.add_argument("--diagrams", default=str(C.DIAGRAMS), help="folder of the scenario diagrams")
    p.add_argument("--out", default=None, help="also write the table to this file")
    args = p.parse_args(argv)
    keys = [s.key for s in C.SCENARIOS] if args.scenarios == "all" else \
        [k.strip() for k in args.scenarios.split(",") if k.strip()]
    for k in keys:
        if k not in C.BY_KEY:
            raise UserError(f"--scenarios: unknown scenario '{k}'"
                            f"{did_you_mean(k, C.BY_KEY)}")
    text = markdown(ablation_rows(keys, C.QUICK_DT if args.quick else None,
                                  Path(args.diagrams)))
    print(text, end="")
    if args.out:
        from ..core.io.results import write_bytes
        write_bytes(args.out, text.encode())  # atomic: the old file or the new one
    return 0

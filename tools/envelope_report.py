"""The autopilot across its envelope: steps 0.5-20 m, +-30 % corners, d_q = +-2 N m.

Measures the shipped tuned diagrams (both controllers) as C-backend batches at
dt = 0.01 s (the controllers' period; the tuned figures agree with dt = 1 ms to
about 1e-4) and prints markdown tables (docs/reproduction.md, "The envelope"):

* steps of 0.5, 1, 2, 3.5, 5, 8, 12 and 20 m from rest (30 s): ISE and IAE, their
  ratios to the open-loop optimum inside the envelope (`divesim bound` with
  |theta| <= 50 deg; cells of 0.1 s, RK4 at 20 ms; cached in --cache), overshoot,
  TV(delta) and the largest |theta| (for the deep steps, where `divesim bound`'s ISE can
  stall, tools/envelope_optimum.py writes the same cache files from a feasible start);
* the 32 corners of the five plant factors at 1 -+ spread (0.3) on the 2 m and 5 m
  steps: diverged runs and the worst overshoot;
* a constant d_q = +-2 N m on the 2 m and 5 m steps: the largest |z - z_d| after 20 s;
* the moving references (slow and disturbed sinusoid, staircase) and the noisy 5 m dive:
  whole-run ISE, IAE
  and TV, and the RMS error over the last 20 s.

Usage: python tools/envelope_report.py [--set ctrl.K=V ...] [--no-bound] [--only KIND]
"""
from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from blocks import load  # noqa: E402
from blocks.auv import metrics as M  # noqa: E402
from blocks.batch.batch import batch_run  # noqa: E402

HEIGHTS = (0.5, 1.0, 2.0, 3.5, 5.0, 8.0, 12.0, 20.0)
FACTORS = ("plant.k_B", "plant.k_Mq", "plant.k_Mds", "plant.k_Iy", "plant.k_Mqdot")
CTRLS = ("anfsmc", "fsmc")
LOG = ["ref.y", "plant.z", "plant.theta", "stern.y"]


def lanes(path, values, overrides, log=LOG):
    """One batch of the diagram with ``values`` (BLOCK.PARAM -> one value per lane)."""
    df = load(str(path), overrides=["simulation.dt=0.01", "simulation.log_every=1",
                                    "simulation.backend=c"] + list(overrides))
    n = len(next(iter(values.values())))
    data = {k: v for k, v in df.data.items() if k != "sweep"}
    res = batch_run(data, df.path, df.simulation, {k: np.asarray(v, float)
                                                   for k, v in values.items()},
                    [int(df.simulation["seed"])] * n, log, int(df.simulation["seed"]))
    return res


def lane(res, name, i):
    n = res.diverged.size
    return np.broadcast_to(res[name], (n, res.t.size))[i]


def step_rows(ctrl, overrides):
    res = lanes(ROOT / "diagrams" / f"{ctrl}_dive_5m.yaml", {"ref.final": list(HEIGHTS)},
                overrides)
    out = []
    for i, h in enumerate(HEIGHTS):
        z, r = lane(res, "plant.z", i), lane(res, "ref.y", i)
        e = M.tracking_error(r, z)
        out.append({"h": h, "ISE": M.ise(res.t, e), "IAE": M.iae(res.t, e),
                    "overshoot": M.overshoot(res.t, z, float(r[-1])), "TV": M.total_variation(
                        res.t, lane(res, "stern.y", i)),
                    "theta_max_deg": float(np.degrees(np.abs(lane(res, "plant.theta", i)).max())),
                    "diverged": bool(np.isfinite(res.diverged[i]))})
    return out


def optimum(h, cache: Path):
    """ISE and IAE optima of an h-metre step inside the envelope (cached)."""
    from blocks.auv.bound import bound, problem_from_file
    key = cache / f"step_{h:g}.json"
    if key.is_file():
        return json.loads(key.read_text())
    df = load(str(ROOT / "diagrams" / "fsmc_dive_5m.yaml"),
              overrides=[f"ref.final={h}", "simulation.dt=0.01"])
    p = problem_from_file(df, cell=0.1, substeps=5)
    t0 = time.perf_counter()
    b = bound(p, starts=("bangbang", "controller"))
    s = b.summary()
    out = {"ISE": s["costs"]["ise"]["ISE"], "IAE": s["costs"]["iae"]["IAE"],
           "theta_ise_deg": float(np.degrees(s["costs"]["ise"]["max_abs_theta"])),
           "theta_iae_deg": float(np.degrees(s["costs"]["iae"]["max_abs_theta"])),
           "status": [s["costs"][c]["message"] for c in ("ise", "iae")],
           "seconds": round(time.perf_counter() - t0, 1)}
    cache.mkdir(parents=True, exist_ok=True)
    key.write_text(json.dumps(out, indent=1))
    return out


def corner_rows(ctrl, overrides, spread):
    corners = np.array(list(itertools.product((1 - spread, 1 + spread), repeat=5)))
    out = []
    for h in (2.0, 5.0):
        vals = {f: corners[:, j] for j, f in enumerate(FACTORS)}
        vals["ref.final"] = np.full(len(corners), h)
        res = lanes(ROOT / "diagrams" / f"{ctrl}_dive_5m.yaml", vals, overrides)
        over = [M.overshoot(res.t, lane(res, "plant.z", i), float(lane(res, "ref.y", i)[-1]))
                for i in range(len(corners))]
        ise = [M.ise(res.t, M.tracking_error(lane(res, "ref.y", i), lane(res, "plant.z", i)))
               for i in range(len(corners))]
        worst = int(np.nanargmax(over))
        sign = "".join("+" if v > 1 else "-" for v in corners[worst])
        out.append({"h": h, "diverged": int(np.sum(np.isfinite(res.diverged))),
                    "worst_overshoot": float(over[worst]), "corner": sign,
                    "over_10": int(np.sum(np.asarray(over) > 10.0)),
                    "worst_ISE": float(np.nanmax(ise)), "mean_ISE": float(np.nanmean(ise)),
                    "worst_TV": max(M.total_variation(res.t, lane(res, "stern.y", i))
                                    for i in range(len(corners)))})
    return out


def disturbance_rows(ctrl, overrides):
    out = []
    for h in (2.0, 5.0):
        res = lanes(ROOT / "diagrams" / f"{ctrl}_dive_5m.yaml",
                    {"dq.value": [2.0, -2.0], "ref.final": [h, h]}, overrides)
        late = res.t >= 20.0
        for i, d in enumerate((2.0, -2.0)):
            e = lane(res, "plant.z", i) - lane(res, "ref.y", i)
            out.append({"h": h, "d_q": d, "max_err_after_20s_mm": 1e3 * float(np.abs(e[late]).max()),
                        "IAE": M.iae(res.t, e),
                        "final_err_mm": 1e3 * float(e[-1]),
                        "overshoot": M.overshoot(res.t, lane(res, "plant.z", i),
                                                 float(lane(res, "ref.y", i)[-1]))})
    return out


def moving_rows(ctrl, overrides):
    out = []
    for key in ("sine_slow", "sine_disturbed", "staircase", "dive_5m_noise"):
        res = lanes(ROOT / "diagrams" / f"{ctrl}_{key}.yaml", {"plant.z0": [0.0]}, overrides)
        z, r = lane(res, "plant.z", 0), lane(res, "ref.y", 0)
        e = M.tracking_error(r, z)
        late = res.t >= res.t[-1] - 20.0
        rms = float(np.sqrt(np.trapezoid(e[late] ** 2, res.t[late]) / 20.0))
        out.append({"scenario": key, "ISE": M.ise(res.t, e), "IAE": M.iae(res.t, e),
                    "TV": M.total_variation(res.t, lane(res, "stern.y", 0)), "rms_last20": rms})
    return out


def fmt(v, d=4):
    return f"{v:.{d}g}" if isinstance(v, float) else str(v)


def table(rows, cols):
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(fmt(r.get(c, "")) for c in cols) + " |" for r in rows]
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", action="append", default=[], help="override, e.g. ctrl.K_int=2")
    ap.add_argument("--anfsmc-set", action="append", default=[],
                    help="override for the ANFSMC diagrams only, e.g. ctrl.k_eq=0")
    ap.add_argument("--no-bound", action="store_true", help="no optimum (no ratios)")
    ap.add_argument("--only", default="steps,corners,disturbance,moving")
    ap.add_argument("--spread", type=float, default=0.3)
    ap.add_argument("--bound-heights", default=",".join(f"{h:g}" for h in HEIGHTS),
                    help="the steps whose optimum is computed (or read from --cache)")
    ap.add_argument("--cache", default=str(ROOT / "results" / "envelope_bound"))
    args = ap.parse_args(argv)
    only = set(args.only.split(","))
    sets = {"anfsmc": args.set + args.anfsmc_set, "fsmc": args.set}
    t0 = time.perf_counter()
    print(f"overrides: {' '.join(args.set) or '(none)'}; ANFSMC only: "
          f"{' '.join(args.anfsmc_set) or '(none)'}\n")
    if "steps" in only:
        chosen = [float(v) for v in args.bound_heights.split(",") if v.strip()]
        opt = {} if args.no_bound else {h: optimum(h, Path(args.cache)) for h in chosen}
        rows = []
        for ctrl in CTRLS:
            for r in step_rows(ctrl, sets[ctrl]):
                o = opt.get(r["h"])
                if o:
                    r.update(ISE_opt=o["ISE"], IAE_opt=o["IAE"], ISE_ratio=r["ISE"] / o["ISE"],
                             IAE_ratio=r["IAE"] / o["IAE"], opt_theta_deg=o["theta_iae_deg"])
                rows.append({"ctrl": ctrl, **r})
        print(table(rows, ["ctrl", "h", "ISE", "ISE_opt", "ISE_ratio", "IAE", "IAE_opt",
                           "IAE_ratio", "overshoot", "TV", "theta_max_deg", "opt_theta_deg"]))
        print()
    if "corners" in only:
        rows = [{"ctrl": c, **r} for c in CTRLS for r in corner_rows(c, sets[c], args.spread)]
        print(table(rows, ["ctrl", "h", "diverged", "worst_overshoot", "corner", "over_10",
                           "worst_TV", "worst_ISE", "mean_ISE"]))
        print()
    if "disturbance" in only:
        rows = [{"ctrl": c, **r} for c in CTRLS for r in disturbance_rows(c, sets[c])]
        print(table(rows, ["ctrl", "h", "d_q", "max_err_after_20s_mm", "final_err_mm",
                           "IAE", "overshoot"]))
        print()
    if "moving" in only:
        rows = [{"ctrl": c, **r} for c in CTRLS for r in moving_rows(c, sets[c])]
        print(table(rows, ["ctrl", "scenario", "ISE", "IAE", "TV", "rms_last20"]))
        print()
    print(f"took {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()

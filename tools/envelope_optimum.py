"""The open-loop optimum of a step inside the envelope, warm-started from a feasible dive.

`divesim bound` first solves without the pitch limit and then pulls the optimum back
inside it by a penalty continuation. On a deep step the unconstrained optimum pitches far
past 90 deg, and pulling it back can stall (the 20 m ISE stopped at L-BFGS-B's 3000
iterations above the controllers' own ISE). Here the start is the shipped FSMC's stern-plane
history (per cell), which is inside the envelope already, and the penalty is on from the
first stage: weight 1e4 (--mu; 1e6 at once leaves a violation inside the 1e-3 rad
tolerance, so no shift, but converges slowly), then the penalised limit shifted inwards by the
violation left over (as `divesim bound` does), each stage warm-started from the last, up
to --maxiter iterations each. Each stage's discrete cost, its change from the previous
stage, the largest |theta| and the inf-norm of the projected gradient are printed, so the
convergence can be read off. The IAE is its eps continuation (sqrt(e^2 + eps^2)) from the
ISE optimum at the last penalty weight and shift.

The best history is re-simulated by the diagram's own simulator (dt = 0.01 s); those
ISE/IAE go into --cache as tools/envelope_report.py reads them (step_H.json).

Usage: python tools/envelope_optimum.py H [--maxiter N] [--cell 0.1] [--cache DIR]
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from blocks import load  # noqa: E402
from blocks.auv import adjoint  # noqa: E402
from blocks.auv.bound import (IAE_EPS, LIMIT_TOL, PENALTY_MU, controller_run, errors_of,  # noqa: E402
                              horizon, per_cell, problem_from_file, projected_gradient,
                              resimulate)

SHIFTS = 8


def minimise(p, hz, d0, kind, eps, lim, mu, maxiter):
    from scipy.optimize import minimize
    from threadpoolctl import threadpool_limits
    half = 0.5 * (p.upper - p.lower)

    def fun(v):
        J, g = adjoint.cost_and_gradient(hz, p.to_delta(v), kind, eps, lim, mu)
        return J, g * half
    with threadpool_limits(1):
        res = minimize(fun, p.to_unit(d0), jac=True, method="L-BFGS-B",
                       bounds=[(-1.0, 1.0)] * p.n_cells,
                       options={"maxiter": maxiter, "maxfun": 2 * maxiter, "ftol": 1e-14,
                                "gtol": 1e-10, "maxcor": 20})
    return res, p.to_delta(res.x)


def continuation(p, hz, d0, kind, eps, maxiter, mus=PENALTY_MU, shift=0.0, log=print):
    """Penalty stages from ``d0``; returns (delta, last mu, shift, stage records)."""
    th_max = p.envelope.limits[0]
    delta, prev, rec = np.asarray(d0, float), None, []
    plan = [(mu, False) for mu in mus] + [(mus[-1], True)] * SHIFTS
    for mu, shifting in plan:
        if shifting:
            true_viol = adjoint.violations(hz, delta, (th_max, math.inf))[0]
            if abs(true_viol) <= LIMIT_TOL:
                break
            shift = max(0.0, shift + true_viol)
        t0 = time.perf_counter()
        res, delta = minimise(p, hz, delta, kind, eps, (th_max - shift, math.inf), mu, maxiter)
        J = adjoint.cost_and_gradient(hz, delta, kind, eps)[0]
        _, g = adjoint.cost_and_gradient(hz, delta, kind, eps, (th_max - shift, math.inf), mu)
        pg = float(np.max(np.abs(projected_gradient(p, delta, g))))
        viol = adjoint.violations(hz, delta, (th_max, math.inf))[0]
        r = {"kind": kind, "eps": eps, "mu": mu, "shift_rad": shift, "cost": J,
             "change": None if prev is None else J - prev, "theta_over_rad": viol,
             "pg_norm": pg, "iterations": int(res.nit), "status": int(res.status),
             "message": str(res.message), "seconds": round(time.perf_counter() - t0, 1)}
        rec.append(r)
        change = "-" if prev is None else f"{J - prev:+.2e}"
        log(f"  {kind} eps {eps:g} mu {mu:g} shift {shift:.2e}: cost {J:.6f} change {change} "
            f"theta over {viol:+.2e} rad, pg {pg:.2e}, {res.nit} it, status {res.status}, "
            f"{r['seconds']} s", flush=True)
        prev = J
    return delta, mu, shift, rec


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("height", type=float)
    ap.add_argument("--maxiter", type=int, default=20000)
    ap.add_argument("--cell", type=float, default=0.1)
    ap.add_argument("--cache", default=str(ROOT / "results" / "envelope_bound"))
    ap.add_argument("--costs", default="ise,iae")
    ap.add_argument("--mu", default="1e4", help="penalty weights of the ISE stages, comma-separated "
                    "(default 1e4 at once: the start is inside the limit already)")
    args = ap.parse_args(argv)
    h = args.height
    df = load(str(ROOT / "diagrams" / "fsmc_dive_5m.yaml"),
              overrides=[f"ref.final={h}", "simulation.dt=0.01"])
    p = problem_from_file(df, cell=args.cell, substeps=5)
    hz = horizon(p)
    t0 = time.perf_counter()
    ctrl = controller_run(p)
    d0 = per_cell(p, ctrl.t, ctrl[p.delta_signal])
    print(f"{h:g} m step, {p.n_cells} cells of {p.cell:g} s, {p.envelope.text()}; start: "
          f"the FSMC's history (discrete ISE {adjoint.cost_and_gradient(hz, d0, 'ise')[0]:.4f}, "
          f"theta over {adjoint.violations(hz, d0, p.envelope.limits)[0]:+.2e} rad)", flush=True)
    out = {"height_m": h, "cell_s": p.cell, "start": "FSMC history, penalty from the start",
           "maxiter_per_stage": args.maxiter, "stages": []}
    mus = tuple(float(v) for v in args.mu.split(","))
    d_ise, mu, shift, rec = continuation(p, hz, d0, "ise", 0.0, args.maxiter, mus=mus)
    out["stages"] += rec
    fig = errors_of(p, resimulate(p, d_ise))
    out.update(ISE=fig["ISE"], theta_ise_deg=math.degrees(fig["max_abs_theta"]))
    print(f"ISE optimum (re-simulated, dt 0.01): ISE {fig['ISE']:.5f}, IAE {fig['IAE']:.5f}, "
          f"max |theta| {math.degrees(fig['max_abs_theta']):.3f} deg", flush=True)
    if "iae" in args.costs:
        delta, best = d_ise, None
        for eps in IAE_EPS:
            delta, mu, shift, rec = continuation(p, hz, delta, "iae", eps, args.maxiter,
                                                 mus=(mu,), shift=shift)
            out["stages"] += rec
            fig_e = errors_of(p, resimulate(p, delta))
            print(f"  eps {eps:g}: re-simulated IAE {fig_e['IAE']:.5f}, max |theta| "
                  f"{math.degrees(fig_e['max_abs_theta']):.3f} deg", flush=True)
            if math.degrees(fig_e["max_abs_theta"]) <= math.degrees(p.envelope.limits[0]) + \
                    math.degrees(LIMIT_TOL) and (best is None or fig_e["IAE"] < best["IAE"]):
                best = fig_e
        out.update(IAE=best["IAE"], theta_iae_deg=math.degrees(best["max_abs_theta"]))
        print(f"IAE optimum: {best['IAE']:.5f}", flush=True)
    out["seconds"] = round(time.perf_counter() - t0, 1)
    cache = Path(args.cache)
    cache.mkdir(parents=True, exist_ok=True)
    key = cache / f"step_{h:g}.json"
    old = json.loads(key.read_text()) if key.is_file() else {}
    for k in ("ISE", "IAE"):  # keep the lower (better) of an earlier optimum and this one
        if k in old and k in out and old[k] < out[k]:
            out[k] = old[k]
            out[f"{k}_from"] = "earlier run (lower)"
    key.write_text(json.dumps({**old, **out}, indent=1))
    print(f"took {out['seconds']} s -> {key}")


if __name__ == "__main__":
    main()

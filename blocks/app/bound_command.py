"""``divesim bound``: the open-loop optimum of a dive diagram (see blocks/auv/bound.py).

Writes into ``--out``, as one result set (:class:`~blocks.core.io.resultset.ResultSet`):
``NAME_bound_history.csv`` (the stern plane per cell),
``NAME_bound.csv`` and ``NAME_bound.npz`` (the trajectories at the diagram's
dt), ``NAME_bound.png`` (depth against reference, and the stern plane, for the
optimum and the diagram's controller) and ``NAME_bound.json``, written last.
"""
from __future__ import annotations

import argparse
import io
import json
import math
import sys
from pathlib import Path

import numpy as np

from .commands import add_diagram_args, command, load_diagram, positive_float
from ..core.errors import UserError
from ..core.io.plot import plain

DEG = 180.0 / math.pi


def _cell(text: str) -> float:
    return positive_float(text, "s")


def add_bound_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--cost", choices=("ise", "iae", "both"), default="both",
                   help="minimise the ISE, the IAE or each in turn (default both)")
    p.add_argument("--cell", type=_cell, default=0.02,
                   help="stern plane held constant over cells of this many seconds "
                        "(default 0.02; a multiple of the diagram's dt)")
    p.add_argument("--substeps", type=int, default=None,
                   help="RK4 steps per cell while optimising (default: steps <= 20 ms); the "
                        "reported figures come from a re-simulation at the diagram's dt")
    p.add_argument("--starts", default="zero,bangbang,controller",
                   help="comma-separated starts: zero, bangbang, controller (the diagram's "
                        "own stern-plane history, averaged per cell); default all")
    p.add_argument("--ref", default=None, metavar="BLOCK.PORT",
                   help="the depth reference (default: what the controller's z_d reads)")
    p.add_argument("--maxiter", type=int, default=3000,
                   help="L-BFGS-B iterations per run (per eps stage for the IAE)")
    p.add_argument("--theta-max", type=_limit, default=None, metavar="DEG",
                   help="pitch limit |theta| <= DEG of the optimum (default: the vehicle's "
                        "envelope, 50; inf for none); met by penalty continuation")
    p.add_argument("--q-max", type=_rate_limit, default=None, metavar="DEG_S",
                   help="pitch-rate limit |q| <= DEG_S deg/s (default: the envelope's, none)")


def _limit(text: str, unit: str = "deg") -> float:
    if text.strip().lower() in ("inf", "none"):
        return math.inf
    v = positive_float(text, unit)
    return v / DEG


def _rate_limit(text: str) -> float:
    return _limit(text, "deg/s")


def envelope_of(args):
    """The :class:`~blocks.auv.envelope.Envelope` of ``--theta-max`` and ``--q-max``."""
    from dataclasses import replace
    from ..auv.envelope import VEHICLE
    env = VEHICLE
    if args.theta_max is not None:
        env = replace(env, theta_max=args.theta_max)
    if args.q_max is not None:
        env = replace(env, q_max=None if math.isinf(args.q_max) else args.q_max)
    return env


def costs_of(text: str) -> tuple[str, ...]:
    return ("ise", "iae") if text == "both" else (text,)


def starts_of(text: str) -> tuple[str, ...]:
    from ..auv.bound import STARTS
    from ..core.errors import did_you_mean
    out = tuple(s.strip() for s in text.split(",") if s.strip())
    for s in out:
        if s not in STARTS:
            raise UserError(f"--starts: unknown start '{s}'{did_you_mean(s, STARTS)}")
    if not out:
        raise UserError("--starts: name at least one of " + ", ".join(STARTS))
    return out


def report_text(b) -> str:
    """The printed summary of a :class:`blocks.auv.bound.Bound`."""
    p = b.problem
    s = b.summary()
    lines = [f"open-loop bound of {p.name}: {p.n_cells} cells of {p.cell:g} s in "
             f"[{p.lower * DEG:.4g}, {p.upper * DEG:.4g}] deg (saturation '{p.saturation}'), "
             f"reference {p.reference}, d_q from {p.disturbance}, t_end {p.t_end:g} s",
             f"  optimised with RK4 at {p.h:g} s ({p.substeps} per cell) and its exact adjoint, "
             f"L-BFGS-B; figures re-simulated at dt = {p.dt:g} s ({p.solver})",
             f"  envelope: {p.envelope.text()}"
             + (" (state limits by penalty continuation)" if p.envelope.constrained else "")]
    if b.controller:
        lines.append(f"  the diagram's controller: ISE {b.controller['ISE']:.6g}, "
                     f"IAE {b.controller['IAE']:.6g}")
    for note in b.notes:
        lines.append(f"  note: {note}")
    for cost, e in s["costs"].items():
        key = cost.upper()
        ratio = (f"; the controller's {key} is {e['controller_ratio']:.4g}x this"
                 if "controller_ratio" in e else "")
        lines.append(f"{key} optimum: {key} {e[key]:.6g} (ISE {e['ISE']:.6g}, IAE "
                     f"{e['IAE']:.6g}), best start '{e['best_start']}'{ratio}")
        conv = "converged" if e["status"] == 0 else "NOT converged"
        lines.append(f"  {conv} (scipy status {e['status']}: {e['message']}), "
                     f"{e['iterations']} iterations, {e['evaluations']} evaluations, "
                     f"projected-gradient inf-norm {e['projected_gradient_inf_norm']:.3g} "
                     f"per rad, {100 * e['share_at_limit']:.1f} % of the time at a limit")
        if e.get("max_abs_theta") is not None:
            lines.append(f"  largest |theta| {e['max_abs_theta'] * DEG:.4g} deg, |q| "
                         f"{e['max_abs_q'] * DEG:.4g} deg/s"
                         + (f"; penalty stages {len(e['penalty'])}" if e["penalty"] else ""))
        for st in e["stages"]:
            lines.append(f"    eps {st['eps']:g} m: smoothed {st['smoothed']:.6g}, true IAE "
                         f"{st['iae']:.6g}, {st['iterations']} iterations, status "
                         f"{st['status']}")
    lines.append("runs: " + "; ".join(
        f"{r['cost'].upper()} from {r['start']}"
        + (f" (eps {', '.join(f'{e:g}' for e in r['eps'])})" if r["eps"] else "")
        + f" -> {r['value']:.6g}" for r in s["runs"]))
    lines.append("note: " + s["caveat"])
    lines.append(f"bound took {b.seconds:.1f} s")
    return "\n".join(lines)


def figure(b) -> bytes:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    p = b.problem
    fig, ax = plt.subplots(2, 1, figsize=(8, 5.6), sharex=True)
    first = next(iter(b.resimulated.values()))
    ax[0].plot(first.t, first[p.reference], "k--", lw=0.9, label="reference")
    colours = {"ise": "tab:green", "iae": "tab:purple"}
    for cost, res in b.resimulated.items():
        ax[0].plot(res.t, res[f"{p.plant.name}.z"], color=colours[cost], lw=1.3,
                   label=f"{cost.upper()} optimum")
        ax[1].plot(res.t, DEG * res["bound.delta"], color=colours[cost], lw=1.0,
                   label=f"{cost.upper()} optimum")
    if b.controller_result is not None:
        r = b.controller_result
        ax[0].plot(r.t, r[f"{p.plant.name}.z"], color="tab:blue", lw=1.0,
                   label="diagram's controller")
        ax[1].plot(r.t, DEG * r[p.delta_signal], color="tab:blue", lw=0.8, alpha=0.8,
                   label="diagram's controller")
    ax[0].invert_yaxis()
    ax[0].set_ylabel("depth z (m, down)")
    ax[1].set_ylabel("stern plane δ (deg)")
    ax[1].set_xlabel("t [s]")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(plain(p.name) + ": open-loop optimum (a local optimum; the infimum can only be "
                 "lower)", fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return buf.getvalue()


def write_outputs(b, rs, stem: str, meta: dict) -> list[Path]:
    """History, trajectories, figure and the JSON summary, as the result set ``rs``."""
    from ..core.io.results import csv_text, package_versions
    p = b.problem
    edges = np.arange(p.n_cells + 1) * p.cell
    hist = {"t_start": edges[:-1], "t_stop": edges[1:]}
    for cost, run in b.best.items():
        hist[f"delta_{cost}"] = run.delta
    from ..auv.bound import per_cell
    if b.controller_result is not None:
        r = b.controller_result
        hist["delta_controller"] = per_cell(p, r.t, r[p.delta_signal])
    paths = [f"{stem}_history.csv", f"{stem}.csv", f"{stem}.npz", f"{stem}.png"]
    buf = io.StringIO()
    np.savetxt(buf, np.column_stack(list(hist.values())), delimiter=",", comments="",
               header=",".join(hist), fmt="%.17g")
    rs.write_bytes(paths[0], buf.getvalue().encode())
    first = next(iter(b.resimulated.values()))
    traj = {p.reference: first[p.reference]}
    pl = p.plant.name
    for cost, res in b.resimulated.items():
        for s in ("z", "theta", "q"):
            traj[f"{cost}.{s}"] = res[f"{pl}.{s}"]
        traj[f"{cost}.delta"] = res["bound.delta"]
    if b.controller_result is not None:
        r = b.controller_result
        traj["controller.z"] = r[f"{pl}.z"]
        traj["controller.delta"] = r[p.delta_signal]
    rs.write_bytes(paths[1], csv_text(first.t, traj).encode())
    with rs.open(paths[2]) as fh:
        np.savez(fh, t=first.t, t_cell=edges[:-1], **traj,
                 **{f"history.{k}": v for k, v in hist.items() if k.startswith("delta")})
    rs.write_bytes(paths[3], figure(b))
    summary = {**meta, **b.summary(), "files": paths, "versions": package_versions()}
    final = rs.commit(json.loads(json.dumps(summary, default=float)))
    return [final[q] for q in paths] + [final[rs.json_name]]


@command("bound", "the open-loop optimum (best stern-plane history) of a dive diagram")
def cmd_bound(argv) -> int:
    p = argparse.ArgumentParser(
        prog="divesim bound",
        description="Find the stern-plane history, piecewise constant on --cell, within the "
                    "diagram's saturation, that minimises the ISE and/or the IAE of the true "
                    "depth error for the diagram's nonlinear plant (direct optimal control: "
                    "RK4 adjoint gradients, L-BFGS-B, several starts). A local optimum: the "
                    "true infimum can only be lower.")
    add_diagram_args(p)
    add_bound_args(p)
    p.add_argument("--out", default=None, help="output folder (default results/<name>_bound)")
    args = p.parse_args(argv)
    from ..auv.bound import bound, problem_from_file
    if args.maxiter < 1:
        raise UserError("--maxiter must be >= 1")
    starts = starts_of(args.starts)
    df = load_diagram(args)
    stem = f"{Path(args.diagram).stem}_bound"
    out = Path(args.out) if args.out else Path("results") / stem
    prob = problem_from_file(df, cell=args.cell, substeps=args.substeps, reference=args.ref,
                             envelope=envelope_of(args))
    from ..core.io.resultset import ResultSet
    with ResultSet(out, f"{stem}.json", expected_bytes=2_000_000) as rs:  # checked first
        res = bound(prob, costs_of(args.cost), starts, maxiter=args.maxiter,
                    progress=lambda s: print(f"  optimising: {s}", file=sys.stderr, flush=True))
        meta = {"command": "divesim bound " + " ".join(argv), "diagram_path": df.path,
                "diagram_sha256": df.sha256, "overrides": df.overrides}
        paths = write_outputs(res, rs, stem, meta)
    print(report_text(res))
    print("wrote " + ", ".join(str(q) for q in paths))
    return 0


# ---------------------------------------------------------------- for divesim compare
#: Settings of the bounds ``divesim compare`` prints: full, and coarse under --quick.
COMPARE_SETTINGS = {
    "full": {"cell": 0.02, "substeps": None, "maxiter": 3000, "eps": None},
    "quick": {"cell": 0.25, "substeps": 5, "maxiter": 150, "eps": (0.1, 0.01)},
}
CACHE_VERSION = 2  # bump when the method changes, so that old cache entries are not read


def _digest(*arrays) -> str:
    import hashlib
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(np.asarray(a, dtype=float)).tobytes())
    return h.hexdigest()


def problem_key(prob, hz, settings: dict, starts: dict) -> str:
    """A hash of everything the bound depends on: plant, box, reference, settings, starts."""
    import hashlib
    m = hz.model
    data = {"version": CACHE_VERSION, "model": [m.u0, m.a, m.b, m.c, m.e], "x0": hz.x0,
            "box": [prob.lower, prob.upper], "envelope": repr(prob.envelope.limits),
            "t_end": prob.t_end, "dt": prob.dt,
            "solver": prob.solver, "cell": prob.cell, "substeps": prob.substeps,
            "signals": _digest(hz.ref, hz.dq), "settings": repr(sorted(settings.items())),
            "starts": {k: _digest(v) for k, v in sorted(starts.items())}}
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def cached_bound(df, histories: dict, cache_dir: Path, mode: str = "full",
                 reference: str = "ref.y", memo: dict | None = None) -> dict:
    """The bound of a diagram file for ``divesim compare``, read from or written to a cache.

    ``histories`` maps a start name to ``(t, delta)`` samples of a controller's
    stern plane (each becomes a start, averaged per cell), besides the
    bang-bang start. The summary (see :meth:`Bound.summary`) is stored as
    ``cache_dir/KEY.json``, KEY a hash of the problem, the settings and the
    starts; the returned dict has ``cached`` (True if it was read) and ``key``.
    ``memo`` (a dict kept by the caller) shares one optimum between diagrams
    with the same problem whatever their starts (e.g. the 5 m dive with and
    without depth noise: the noise reaches only the controller); such a
    result has ``shared_with`` (the diagram it was computed for).
    """
    from ..auv.bound import IAE_EPS, bound, horizon, per_cell, problem_from_file
    from ..core.io.results import write_bytes
    s = COMPARE_SETTINGS[mode]
    prob = problem_from_file(df, cell=s["cell"], substeps=s["substeps"], reference=reference)
    hz = horizon(prob)
    base = problem_key(prob, hz, s, {})
    if memo is not None and base in memo:
        return {**memo[base], "shared_with": memo[base]["diagram"]}
    starts = {name: per_cell(prob, t, d) for name, (t, d) in histories.items()}
    key = problem_key(prob, hz, s, starts)
    path = Path(cache_dir) / f"{key[:24]}.json"
    if path.is_file():
        try:
            out = json.loads(path.read_text())
        except ValueError:
            out = None
        if out is not None and out.get("key") == key:
            out["cached"] = True
            if memo is not None:
                memo[base] = out
            return out
    b = bound(prob, starts=("bangbang",), extra_starts=starts, maxiter=s["maxiter"],
              eps_schedule=s["eps"] or IAE_EPS)
    out = {**b.summary(), "mode": mode, "key": key}
    write_bytes(path, (json.dumps(out, indent=2) + "\n").encode())
    out["cached"] = False
    if memo is not None:
        memo[base] = out
    return out

"""The files of an optimisation: history CSV, convergence plot, best parameters, summary.

Written into the output folder: ``optimize_history.csv`` (every evaluation),
``optimize_convergence.png``, ``optimize_best.yaml`` (the best parameters as
a ``blocks:`` fragment of a diagram, and as ``--set`` options in a comment),
and ``optimize.json`` last (a result without it is incomplete).
"""
from __future__ import annotations

import csv
import io
import json
import time
from pathlib import Path

import numpy as np

from ..core.io.results import package_versions

FILES = {"history": "optimize_history.csv", "convergence_png": "optimize_convergence.png",
         "best": "optimize_best.yaml", "json": "optimize.json"}
#: a value within this fraction of its range from a bound is at the bound (a warning)
AT_BOUND = 1e-6
#: what is printed is the shortest number within this relative distance of the value
PRINT_REL = 1e-9


def _num(v) -> str:
    v = float(v)
    return repr(v) if np.isfinite(v) else ("nan" if np.isnan(v) else
                                           ("inf" if v > 0 else "-inf"))


def history_csv(result) -> str:
    """One row per evaluation: eval, batch, phase, the parameters, the cost, its parts."""
    prob = result.problem
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["eval", "batch", "phase"] + [p.target for p in prob.params] + ["cost"]
               + prob.columns())
    for h in result.history:
        w.writerow([h["eval"], h["batch"], h["phase"]] + [_num(v) for v in h["x"]]
                   + [_num(v) for v in h["values"]])
    return buf.getvalue()


def shortest(v: float, rel: float = PRINT_REL) -> float:
    """The number of fewest significant digits within ``rel * |v|`` of ``v``
    (``299.99999999999994`` -> ``300.0``); ``v`` itself if none is shorter."""
    v = float(v)
    if not np.isfinite(v) or v == 0.0:
        return v
    for digits in range(1, 18):
        x = float(f"{v:.{digits}g}")
        if abs(x - v) <= rel * abs(v):
            return x
    return v


def at_bound(param, v: float) -> str | None:
    """``"lower"`` or ``"upper"`` if ``v`` is within :data:`AT_BOUND` of ``param``'s
    range (in its search scale, log or linear) from that bound, else None."""
    u = float(param.to_unit(float(v)))
    if u <= AT_BOUND:
        return "lower"
    if u >= 1.0 - AT_BOUND:
        return "upper"
    return None


def snapped(param, v: float) -> float:
    """``v``, or the bound itself when ``v`` is within :data:`PRINT_REL` of the range
    from it (``299.99999999999994`` of ``5:300:log`` is 300)."""
    v = float(v)
    span = abs(param.high - param.low)
    for bound in (param.low, param.high):
        if abs(v - bound) <= PRINT_REL * max(span, abs(bound)):
            return float(bound)
    return v


def shown(param, v: float) -> float:
    """``v`` as printed: the bound when :func:`snapped` to it, else :func:`shortest`,
    kept within the bounds."""
    v = float(v)
    if snapped(param, v) != v:
        return snapped(param, v)
    return float(min(max(shortest(v), param.low), param.high))


def printed_params(result) -> dict[str, float]:
    """The best parameters as printed (:func:`shown`): short, within 1e-9 of the values."""
    if result.best is None:
        return {}
    return {p.target: shown(p, v) for p, v in zip(result.problem.params, result.best["x"])}


def bound_warnings(result) -> list[str]:
    """One warning per best parameter at a bound of its search range."""
    if result.best is None:
        return []
    out = []
    for p, v in zip(result.problem.params, result.best["x"]):
        side = at_bound(p, v)
        if side:
            bound = p.low if side == "lower" else p.high
            out.append(f"{p.target} = {shown(p, v)!r} is at the {side} bound of its range "
                       f"{p.low:g}:{p.high:g}: the best value may lie beyond it; widen "
                       f"--param {p.target}=LOW:HIGH past {bound:g}")
    return out


def set_options(result) -> str:
    """``--set B.P=V`` for every best parameter, as printed (:func:`printed_params`)."""
    return " ".join(f"--set {k}={v!r}" for k, v in printed_params(result).items())


def best_yaml(result) -> str:
    """The best parameters as a diagram fragment (full precision, so that it reproduces
    the best cost, but a value at a bound is the bound; the comment's ``--set`` options
    are rounded as printed)."""
    if result.best is None:
        return "# divesim optimize: no candidate had a finite cost\nblocks: {}\n"
    from ..core.model.parameters import PREFIX
    named: dict[str, float] = {}
    by_block: dict[str, dict] = {}
    params = {p.target: p for p in result.problem.params}
    for target, v in result.best_params.items():
        v = snapped(params[target], v)
        block, param = target.split(".")
        if block == PREFIX:
            named[param] = v
        else:
            by_block.setdefault(block, {})[param] = v
    lines = [f"# divesim optimize: best cost {float(result.best['values'][0])!r} "
             f"(evaluation {result.best['eval']} of {len(result.history)}, {result.status})",
             "# apply with --set-file THIS_FILE, or with:", f"#   {set_options(result)}"]
    if named:
        lines.append("parameters:")
        lines.extend(f"  {k}: {v!r}" for k, v in named.items())
    if by_block:
        lines.append("blocks:")
        for block, params in by_block.items():
            lines.append(f"  {block}:")
            lines.extend(f"    {k}: {v!r}" for k, v in params.items())
    return "\n".join(lines) + "\n"


def convergence_png(result) -> bytes:
    """Cost of every evaluation and the best so far, against the evaluation number."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c = np.array([h["values"][0] for h in result.history], dtype=float)
    i = np.arange(c.size)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ok = np.isfinite(c)
    best = np.fmin.accumulate(np.where(ok, c, np.nan)) if c.size else c
    if ok.any():
        ax.scatter(i[ok], c[ok], s=6, color="C0", alpha=0.35, label="evaluation")
        ax.plot(i, best, color="C3", lw=1.8, label="best so far")
        if (c[ok] > 0).all():
            ax.set_yscale("log")
    polish = [h["eval"] for h in result.history if h["phase"] == "polish"]
    if polish:
        ax.axvline(polish[0], color="k", ls="--", lw=0.8, label="polish (L-BFGS-B)")
    bad = int((~ok).sum())
    ax.set_xlabel("evaluation")
    ax.set_ylabel("cost")
    ax.set_title(f"divesim optimize: {c.size} evaluations"
                 f"{f' ({bad} not finite, not shown)' if bad else ''}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def summary(result) -> dict:
    prob = result.problem
    best = result.best
    cols = prob.columns()
    return {
        "status": result.status,
        "best": None if best is None else {
            "cost": float(best["values"][0]), "eval": int(best["eval"]),
            "params": result.best_params, "printed": printed_params(result),
            "parts": {k: float(v) for k, v in zip(cols, best["values"][1:])},
            "set": set_options(result)},
        "warnings": bound_warnings(result),
        "evaluations": len(result.history), "computed": result.computed,
        "from_cache": result.cached, "batches": result.batches,
        "differential_evolution": result.de, "polish": result.polish,
        "scenarios": [{"label": s.label, "diagram": s.df.path, "sha256": s.df.sha256,
                       "overrides": s.df.overrides, "signals": s.defaults,
                       "cost": s.cost.text, "terms": s.cost.terms(),
                       "constants": s.constants} for s in prob.scenarios],
        "params": [p.describe() for p in prob.params],
        "corners": {k: v.tolist() for k, v in prob.corner_values.items()},
        "n_corners": prob.n_corners, "nominal": prob.nominal,
        "over": prob.over, "aggregate": prob.aggregate, "chunk": prob.chunk,
        "settings": result.settings, "scheduler": result.scheduler,
        "elapsed_s": round(result.elapsed, 3), "fingerprint": prob.fingerprint(),
        "versions": package_versions(), "written": time.strftime("%Y-%m-%dT%H:%M:%S%z")}


def write_outputs(result, rs, plot: bool = True) -> dict[str, Path]:
    """Write the history, plot and best parameters into the result set ``rs``, then
    commit it: the JSON (with every file's SHA-256) and the swap into place."""
    names = dict(FILES)
    rs.write_bytes(names["history"], history_csv(result).encode())
    rs.write_bytes(names["best"], best_yaml(result).encode())
    if plot:
        rs.write_bytes(names["convergence_png"], convergence_png(result))
    else:
        del names["convergence_png"]
    meta = summary(result)
    meta["files"] = names
    final = rs.commit(meta)
    return {k: final[n] for k, n in names.items()}


def describe(result) -> str:
    """A short report for the command line."""
    prob = result.problem
    lines = [f"optimized {len(prob.params)} parameter(s) over {len(prob.scenarios)} scenario(s)"
             f" x {prob.n_corners} corner(s){' + nominal' if prob.nominal else ''}: "
             f"{len(result.history)} evaluations in "
             f"{result.batches} batches ({result.computed} run, {result.cached} from the cache) "
             f"on '{result.scheduler}', {result.elapsed:.1f} s; {result.status}"]
    if result.de:
        lines.append(f"  differential evolution: {result.de.get('generations')} generations, "
                     f"{result.de.get('message')}")
    if result.polish:
        lines.append(f"  polish (L-BFGS-B): {result.polish.get('message')}")
    if result.best is None:
        lines.append("no candidate had a finite cost (every run diverged?)")
    else:
        lines.append(f"best cost {result.best['values'][0]:.8g} (evaluation "
                     f"{result.best['eval']})")
        for k, v in printed_params(result).items():
            lines.append(f"  {k} = {v!r}")
        for k, v in zip(prob.columns(), result.best["values"][1:]):
            lines.append(f"  {k:32s} {v:.6g}")
        lines.append(f"apply with: {set_options(result)}")
        lines += [f"warning: {w}" for w in bound_warnings(result)]
    lines.append("wrote " + ", ".join(str(p) for p in result.paths.values()))
    return "\n".join(lines)

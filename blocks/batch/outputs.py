"""What a sweep writes: the per-variant table, the summary, the plots and the JSON,
each file atomically and the JSON last, and the text summary for the terminal."""
from __future__ import annotations

import io
import json
import time
from pathlib import Path

import numpy as np

from ..core.io.plot import plain
from ..core.io.results import package_versions
from . import sweep_metrics
from .signals import DOWNWARD_OUTPUTS
from .sweep_result import SweepResult

# ---------------------------------------------------------------- outputs
def _fmt(v) -> str:
    return repr(float(v)) if np.isfinite(v) else ("nan" if np.isnan(v) else
                                                 ("inf" if v > 0 else "-inf"))


def table_csv(result: SweepResult) -> str:
    plan = result.plan
    cols = ["variant", "seed"] + list(plan.values) + ["diverged", "t_diverged"] + \
        [result.columns[k] for k in sweep_metrics.NAMES]
    lines = [",".join(cols)]
    for i in range(plan.n):
        row = [str(i), str(int(result.seeds[i]))]
        row += [_fmt(v[i]) for v in plan.values.values()]
        row += ["1" if result.diverged[i] else "0", _fmt(result.diverged_t[i])]
        row += [_fmt(result.metrics[k][i]) for k in sweep_metrics.NAMES]
        lines.append(",".join(row))
    return "\n".join(lines) + "\n"


def summary(result: SweepResult) -> dict[str, dict]:
    """Per metric, by its column name, over the non-diverged variants with a finite
    value: unit, n, mean, std (sample, ddof=1), min, max."""
    out = {}
    for name in sweep_metrics.NAMES:
        v = result.metrics[name]
        v = v[np.isfinite(v)]
        out[result.columns[name]] = {"unit": result.units.get(name, ""), "n": int(v.size),
                     "mean": float(v.mean()) if v.size else float("nan"),
                     "std": float(v.std(ddof=1)) if v.size > 1 else float("nan"),
                     "min": float(v.min()) if v.size else float("nan"),
                     "max": float(v.max()) if v.size else float("nan")}
    return out


def summary_csv(stats: dict) -> str:
    lines = ["metric,unit,n,mean,std,min,max"]
    for name, s in stats.items():
        lines.append(",".join([name, s["unit"], str(s["n"])] +
                              [_fmt(s[k]) for k in ("mean", "std", "min", "max")]))
    return "\n".join(lines) + "\n"


def _png(fig) -> bytes:
    import matplotlib.pyplot as plt
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def plots(result: SweepResult, title: str) -> dict[str, bytes]:
    """PNG bytes: the mean +- sigma band of the output, metric histograms and scatter."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = {}
    b = result.band
    out_sig, ref_sig, _ = result.signals
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.fill_between(b["t"], b["min"], b["max"], color="C0", alpha=0.12, label="min-max")
    ax.fill_between(b["t"], b["mean"] - b["std"], b["mean"] + b["std"], color="C0",
                    alpha=0.35, label="mean ± σ")
    ax.plot(b["t"], b["mean"], color="C0", label=plain(f"{out_sig} (mean)"))
    ax.plot(b["t"], b["reference"], "k--", lw=1, label=plain(f"{ref_sig} (mean)"))
    if out_sig.rsplit(".", 1)[-1] in DOWNWARD_OUTPUTS:
        ax.invert_yaxis()
    unit = result.signal_units.get(out_sig, "")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(plain(f"{out_sig} [{unit}]" if unit else out_sig))
    ax.set_title(plain(f"{title}: {int(b['count'])} of {result.plan.n} variants"
                       f" ({int(result.diverged.sum())} diverged)"), fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out["band"] = _png(fig)
    fig, axes = plt.subplots(2, 3, figsize=(11, 6))
    for ax, name in zip(axes.flat, sweep_metrics.NAMES):
        v = result.metrics[name]
        v = v[np.isfinite(v)]
        if v.size:
            ax.hist(v, bins=min(30, max(5, int(np.sqrt(v.size)))), color="C1", alpha=0.8)
        ax.set_title(plain(result.label(name)), fontsize=9)
        ax.set_xlabel(plain(result.label(name)), fontsize=8)
        ax.set_ylabel("variants", fontsize=8)
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    out["hist"] = _png(fig)
    if result.plan.values:
        (xname, x), *rest = result.plan.values.items()
        color = rest[0][1] if rest else None
        fig, axes = plt.subplots(2, 3, figsize=(11, 6.5), layout="constrained")
        for ax, name in zip(axes.flat, sweep_metrics.NAMES):
            v = result.metrics[name]
            sc = ax.scatter(x, v, c=color, s=8, cmap="viridis" if rest else None)
            ax.set_xlabel(plain(xname), fontsize=8)
            ax.set_ylabel(plain(result.label(name)), fontsize=8)
            ax.set_title(plain(result.label(name)), fontsize=9)
            ax.grid(True, alpha=0.3)
        if rest:
            fig.colorbar(sc, ax=axes, label=plain(rest[0][0]), shrink=0.8)
        out["scatter"] = _png(fig)
    return out


def write_outputs(df, result, rs, stem: str, fingerprint: str,
                  plot: bool = True) -> dict[str, Path]:
    """Write the table, summary, band and plots into ``rs``, then commit it (JSON last)."""
    base = f"{stem}_sweep"
    names = {"csv": f"{base}.csv", "summary": f"{base}_summary.csv", "band": f"{base}_band.npz"}
    stats = summary(result)
    rs.write_bytes(names["csv"], table_csv(result).encode())
    rs.write_bytes(names["summary"], summary_csv(stats).encode())
    with rs.open(names["band"]) as fh:
        np.savez(fh, **result.band)
    if plot:
        for name, data in plots(result, stem).items():
            names[f"{name}_png"] = f"{base}_{name}.png"
            rs.write_bytes(names[f"{name}_png"], data)
    plan = result.plan
    meta = {"diagram": df.path, "diagram_sha256": df.sha256, "overrides": df.overrides,
            "variants": plan.n, "chunk": plan.chunk, "chunks": len(plan.chunks()),
            "combine": plan.combine, "samples": plan.samples,
            "axes": [a.describe() for a in plan.axes],
            "simulation": {k: df.simulation[k] for k in ("t_end", "dt", "solver", "log_every")},
            "seed": plan.base_seed, "draw_seed": plan.draw_seed,
            "seeds": "variant i runs with seed SeedSequence(seed).spawn(n)[i]"
                     ".generate_state(1, uint64)[0] >> 1 (column 'seed')",
            "signals": dict(zip(("output", "reference", "control"), result.signals)),
            "signal_units": result.signal_units,
            "columns": {result.columns[k]: k for k in sweep_metrics.NAMES},
            "diverged": [int(i) for i in np.flatnonzero(result.diverged)],
            "summary": stats, "fingerprint": fingerprint, "scheduler": result.scheduler,
            "versions": package_versions(), "files": names,
            "written": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    final = rs.commit(meta)
    paths = {k: final[n] for k, n in names.items()}
    paths["json"] = final[rs.json_name]
    return paths


def describe(result: SweepResult, df) -> str:
    """A short report for the command line."""
    plan = result.plan
    lines = [f"swept {df.path}: {plan.n} variants in {len(plan.chunks())} chunks of <= "
             f"{plan.chunk} ({len(result.ran)} run on '{result.scheduler}', "
             f"{len(result.resumed)} resumed)"]
    for a in plan.axes:
        lines.append(f"  {a.describe()}")
    bad = np.flatnonzero(result.diverged)
    if bad.size:
        lines.append(f"warning: {bad.size} variant(s) diverged (metrics NaN, 'diverged' = 1):")
        for i in bad[:10]:
            params = ", ".join(f"{k}={v[i]:.6g}" for k, v in plan.values.items())
            lines.append(f"  variant {i} (seed {int(result.seeds[i])}{', ' if params else ''}"
                         f"{params}) at t = {result.diverged_t[i]:.6g} s")
        if bad.size > 10:
            lines.append(f"  ... and {bad.size - 10} more")
    stats = summary(result)
    width = max([16] + [len(name) for name in stats])
    lines.append(f"  {'metric':{width}s} {'n':>6s} {'mean':>12s} {'std':>12s} {'min':>12s} "
                 f"{'max':>12s}  unit")
    for name, s in stats.items():
        lines.append(f"  {name:{width}s} {s['n']:6d} " + " ".join(
            f"{s[k]:12.6g}" for k in ("mean", "std", "min", "max")) + f"  {s['unit']}".rstrip())
    lines.append("wrote " + ", ".join(str(p) for p in result.paths.values()))
    return "\n".join(lines)

"""``divesim compare`` (FSMC against ANFSMC, the paper's Table 2 and Figs. 5-10)
and ``divesim tune`` (the Sect. 4.1 dead-band tuning of one block).

The scenarios are pairs of shipped diagrams, ``diagrams/fsmc_KEY.yaml`` and
``diagrams/anfsmc_KEY.yaml``, which differ only in their ``ctrl`` block, so
every number of the table can be re-run alone with ``divesim run``. The
signals used are the ones every scenario diagram names alike: ``ref.y``
(z_d), ``plant.z``, ``plant.theta``, ``plant.q``, ``plant.zdot``,
``stern.y`` (the stern-plane angle after the +-25 deg limit) and ``ctrl.*``.
"""
from __future__ import annotations

import argparse
import csv
import io
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..cli import command
from ..core.errors import UserError, did_you_mean
from ..auv import metrics as M

#: The shipped diagrams, next to the package.
DIAGRAMS = Path(__file__).resolve().parents[2] / "diagrams"
#: (file prefix, label) in table order.
CONTROLLERS = (("fsmc", "FSMC"), ("anfsmc", "ANFSMC"))
#: ANFSMC outputs that adapt or learn; they must stay finite and in their boxes.
ADAPTIVE = ("ctrl.K_p", "ctrl.K_i", "ctrl.K_d", "ctrl.alpha", "ctrl.u_eq")
QUICK_DT = 0.01  # s: the controllers' sample period (see docs/reproduction.md)


@dataclass(frozen=True)
class Scenario:
    """One row pair of the table: the diagrams ``{fsmc,anfsmc}_KEY.yaml``.

    ``kind`` is ``step`` (one set point from rest: overshoot, settling time
    and the physical bounds apply), ``staircase`` (piecewise-constant set
    points: overshoot and settling time are the worst over the steps) or
    ``tracking`` (a moving reference: only the integrals apply). ``paper``
    maps a controller prefix to the paper's Table 2 (ISE, IAE).
    """
    key: str
    title: str
    kind: str
    figure: str
    height: float | None = None
    paper: dict = field(default_factory=dict)


SCENARIOS = (
    Scenario("dive_2m", "2 m set point", "step", "5", 2.0,
             {"fsmc": (0.5243, 3.248), "anfsmc": (0.3425, 1.541)}),
    Scenario("dive_5m", "5 m set point", "step", "5", 5.0,
             {"fsmc": (0.4123, 2.832), "anfsmc": (0.2513, 1.216)}),
    Scenario("sine_paper", "z_d = 2 sin(pi t) as printed (infeasible)", "tracking", "6"),
    Scenario("sine_slow", "z_d = 2 sin(0.1 pi t)", "tracking", "6"),
    Scenario("sine_disturbed", "2 sin(0.1 pi t), d_q = 0.5 sin(pi t), +-20 % parameters",
             "tracking", "7"),
    Scenario("staircase", "set points 2, 5, 3, 6 m every 20 s", "staircase", "9"),
    Scenario("dive_5m_noise", "5 m set point, depth noise 0.1 m every 0.1 s", "step", "10",
             5.0, {"fsmc": (3.878, 5.875), "anfsmc": (1.985, 3.752)}),
)
BY_KEY = {s.key: s for s in SCENARIOS}

COLUMNS = ("scenario", "controller", "diagram", "ISE", "IAE", "ITAE", "overshoot_pct",
           "settling_2pct_s", "max_abs_delta_deg", "energy_delta2_rad2s", "tv_delta_rad",
           "paper_ISE", "paper_IAE", "ISE_lower_bound", "IAE_lower_bound",
           "ISE_optimum", "IAE_optimum", "ISE_ratio", "IAE_ratio")
ADAPTIVE_COLUMNS = ("scenario",) + tuple(f"{n.split('.')[1]}_{m}" for n in ADAPTIVE
                                          for m in ("min", "max")) + ("all_finite",)


# ---------------------------------------------------------------- running
def diagram_path(key: str, ctrl: str, diagrams: Path = DIAGRAMS) -> Path:
    return Path(diagrams) / f"{ctrl}_{key}.yaml"


def load_scenario(key: str, ctrl: str, diagrams: Path = DIAGRAMS, dt: float | None = None,
                  overrides: list[str] | None = None):
    """Load one scenario diagram; log at the controller's sample period.

    ``dt`` (optional) replaces the diagram's step. Logging every controller
    sample keeps the total variation of the stern plane exact (it changes
    only at those samples) whatever the step.
    """
    import blocks  # noqa: F401  (registers the block types)
    from ..core.loader import load
    path = diagram_path(key, ctrl, diagrams)
    if not path.is_file():
        raise UserError(f"scenario '{key}': no diagram {path}")
    ov = list(overrides or [])
    if dt is not None:
        ov.append(f"simulation.dt={dt!r}")
    df = load(path, ov)
    if "ctrl" not in df.diagram.blocks or "plant" not in df.diagram.blocks:
        raise UserError(f"{path}: a scenario diagram needs blocks named 'ctrl' and 'plant'")
    step = df.simulation["dt"]
    every = max(1, round(float(df.diagram.blocks["ctrl"].period) / step))
    if every != df.simulation["log_every"]:
        df = load(path, ov + [f"simulation.log_every={every}"])
    return df


def run_scenario(key: str, ctrl: str, diagrams: Path = DIAGRAMS, dt: float | None = None,
                 overrides: list[str] | None = None):
    """``(DiagramFile, Result)`` of one scenario diagram."""
    from ..core.runner import simulator_for
    df = load_scenario(key, ctrl, diagrams, dt, overrides)
    result = simulator_for(df).run(seed=int(df.simulation["seed"]))
    return df, result


def scenario_metrics(scn: Scenario, df, result) -> dict:
    """The table's measures of one run.

    None where a measure does not apply (overshoot and settling time of a
    tracking run, bounds without a step from rest); a settling time is NaN
    if the run has not settled by its end.
    """
    t = result.t
    z_d, z, delta = result["ref.y"], result["plant.z"], result["stern.y"]
    e = M.tracking_error(z_d, z)
    row = {"ISE": M.ise(t, e), "IAE": M.iae(t, e), "ITAE": M.itae(t, e),
           "overshoot_pct": None, "settling_2pct_s": None,
           "max_abs_delta_deg": math.degrees(M.max_abs(t, delta)),
           "energy_delta2_rad2s": M.control_energy(t, delta),
           "tv_delta_rad": M.total_variation(t, delta),
           "paper_ISE": None, "paper_IAE": None,
           "ISE_lower_bound": None, "IAE_lower_bound": None}
    if scn.kind == "step":
        row["overshoot_pct"] = M.overshoot(t, z, scn.height, z[0])
        row["settling_2pct_s"] = M.settling_time(t, z, scn.height, z[0])
        bounds = M.step_bounds(scn.height, float(df.diagram.blocks["plant"].u0))
        row["ISE_lower_bound"], row["IAE_lower_bound"] = bounds["ISE"], bounds["IAE"]
    elif scn.kind == "staircase":
        over, settle = [], []
        for a, b in M.segments(t, z_d):
            over.append(M.overshoot(t[a:b], z[a:b], z_d[a], z[a]))
            settle.append(M.settling_time(t[a:b], z[a:b], z_d[a], z[a]))
        over = [v for v in over if not math.isnan(v)]
        row["overshoot_pct"] = max(over) if over else None
        row["settling_2pct_s"] = math.nan if any(map(math.isnan, settle)) else max(settle)
    return row


def adaptive_ranges(result) -> dict:
    """Min and max of each adaptive ANFSMC output, and whether all are finite."""
    out, finite = {}, True
    for name in ADAPTIVE:
        v = np.asarray(result[name], dtype=float)
        finite &= bool(np.all(np.isfinite(v)))
        short = name.split(".")[1]
        out[f"{short}_min"], out[f"{short}_max"] = float(np.min(v)), float(np.max(v))
    out["all_finite"] = finite
    return out


# ---------------------------------------------------------------- tables
def _csv_value(v) -> str:
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return str(v).lower()
    return "" if v is None else f"{v:.6g}"


def csv_table(rows: list[dict], columns) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_csv_value(r.get(c)) for c in columns])
    return buf.getvalue()


def _fmt(v, digits=4, missing="—") -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return missing
    return f"{v:.{digits}g}"


def markdown_table(rows: list[dict], settings: dict) -> str:
    by = {(r["scenario"], r["controller"]): r for r in rows}
    lines = ["# Table 2 analogue: FSMC against ANFSMC", "",
             f"Measured by `{settings['command']}` "
             f"(solver {settings['solver']}, dt {settings['dt']}, controllers sampled every "
             f"0.01 s, stern plane limited to +-25 deg, e = z_d - z on the true depth). "
             "The paper's 'EDFSMC' column is the ANFSMC. The bounds hold for any "
             "controller on a step from rest (|z'| <= u0 = 1.5 m/s): ISE >= h^3/(3 u0), "
             "IAE >= h^2/(2 u0).", ""]
    paper_rows = [s for s in SCENARIOS if s.paper and any((s.key, c) in by
                                                         for c, _ in CONTROLLERS)]
    if paper_rows:
        lines += ["## As in the paper's Table 2", "",
                  "| case | | ISE FSMC | ISE ANFSMC | ISE bound | IAE FSMC | IAE ANFSMC "
                  "| IAE bound |", "|---|---|---|---|---|---|---|---|"]
        for s in paper_rows:
            for who, src in (("ours", None), ("paper", "paper")):
                cells = []
                for metric, idx in (("ISE", 0), ("IAE", 1)):
                    for c, _ in CONTROLLERS:
                        r = by.get((s.key, c))
                        if src == "paper":
                            cells.append(_fmt(s.paper[c][idx]))
                        else:
                            cells.append(_fmt(r[metric]) if r else "—")
                    any_r = by.get((s.key, "fsmc")) or by.get((s.key, "anfsmc"))
                    cells.append(_fmt(any_r[f"{metric}_lower_bound"], 3) if any_r else "—")
                lines.append(f"| {s.title} | {who} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += bound_section(rows, settings)
    lines += ["## Every scenario", "",
              "| scenario | controller | ISE | IAE | ITAE | overshoot % | 2 % settling s "
              "| max abs(δ) deg | ∫δ² dt rad²s | TV(δ) rad | paper ISE | paper IAE "
              "| ISE bound | IAE bound |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        s = BY_KEY[r["scenario"]]
        settle = r["settling_2pct_s"]
        settle_txt = "not settled" if settle is not None and math.isnan(settle) else _fmt(settle)
        lines.append("| " + " | ".join([
            s.title, r["label"], _fmt(r["ISE"]), _fmt(r["IAE"]), _fmt(r["ITAE"]),
            _fmt(r["overshoot_pct"], 3), settle_txt, _fmt(r["max_abs_delta_deg"], 3),
            _fmt(r["energy_delta2_rad2s"]), _fmt(r["tv_delta_rad"]),
            _fmt(r["paper_ISE"]), _fmt(r["paper_IAE"]),
            _fmt(r["ISE_lower_bound"], 3), _fmt(r["IAE_lower_bound"], 3)]) + " |")
    lines.append("")
    return "\n".join(lines)


def bound_section(rows: list[dict], settings: dict) -> list[str]:
    """The step scenarios against the open-loop optimum of ``divesim bound``."""
    by = {(r["scenario"], r["controller"]): r for r in rows}
    keys = [s.key for s in SCENARIOS if any(by.get((s.key, c), {}).get("ISE_optimum")
                                              is not None for c, _ in CONTROLLERS)]
    if not keys:
        return []
    b = settings.get("bound", {})
    lines = ["## Against the open-loop optimum (`divesim bound`)", "",
             f"The optimum is the best stern-plane history for the same plant, limits and "
             f"reference ({b.get('text', '')}); see docs/bound.md. It is a local optimum of "
             "a direct (open-loop, full-knowledge) problem: the true infimum can only be "
             "lower, and no causal controller can beat the infimum, so a ratio is >= 1 only "
             "up to that caveat. The kinematic bounds h^3/(3 u0) and h^2/(2 u0) are beside it.",
             "", "| scenario | ISE optimum | ISE FSMC / opt | ISE ANFSMC / opt | ISE kinematic "
             "| IAE optimum | IAE FSMC / opt | IAE ANFSMC / opt | IAE kinematic |",
             "|---|---|---|---|---|---|---|---|---|"]
    for key in keys:
        f, a = by.get((key, "fsmc"), {}), by.get((key, "anfsmc"), {})
        any_r = f or a
        cells = []
        for m in ("ISE", "IAE"):
            cells += [_fmt(any_r[f"{m}_optimum"]), _fmt(f.get(f"{m}_ratio"), 3),
                      _fmt(a.get(f"{m}_ratio"), 3), _fmt(any_r[f"{m}_lower_bound"], 3)]
        lines.append(f"| {BY_KEY[key].title} | " + " | ".join(cells) + " |")
    lines.append("")
    return lines


# ---------------------------------------------------------------- figures
DEG = 180.0 / math.pi
STYLE = {"fsmc": dict(color="tab:orange", lw=1.2), "anfsmc": dict(color="tab:blue", lw=1.2)}
LABEL = dict(CONTROLLERS)


def _png(fig) -> bytes:
    import matplotlib.pyplot as plt
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=72)
    plt.close(fig)
    # a 64-colour palette keeps the committed figures small (about a third)
    from PIL import Image
    small = io.BytesIO()
    Image.open(io.BytesIO(buf.getvalue())).convert("RGB").quantize(64).save(
        small, format="png", optimize=True)
    return small.getvalue()


def _axes(rows, cols, title, height=1.9, width=8.0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(rows, cols, figsize=(width, height * rows + 0.7),
                             sharex="col", squeeze=False)
    fig.suptitle(title, fontsize=10)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
    return fig, axes


def _time_panels(axes_col, runs: dict, panels, ref=True):
    """``panels``: (title, signal, scale); ``runs``: ctrl -> Result."""
    for ax, (title, name, scale) in zip(axes_col, panels):
        first = None
        for ctrl, res in runs.items():
            first = first or res
            if name in SHARED:  # the same for both controllers: drawn once
                ax.plot(res.t, scale * np.asarray(res[name]), color="k", lw=0.9, label=name)
                break
            if name == "error":
                y = M.tracking_error(res["ref.y"], res["plant.z"])
            else:
                y = scale * np.asarray(res[name])
            ax.plot(res.t, y, label=LABEL[ctrl], **STYLE[ctrl])
        if ref and name == "plant.z" and first is not None:
            ax.plot(first.t, first["ref.y"], "k--", lw=0.9, label="z_d")
        if name == "plant.z":
            ax.invert_yaxis()  # depth positive down, drawn downwards
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7, loc="best")
    axes_col[-1].set_xlabel("t [s]", fontsize=8)


SHARED = ("dq.y",)  # signals that do not depend on the controller
SETPOINT_PANELS = (("depth z (m, down)", "plant.z", 1.0), ("pitch θ (deg)", "plant.theta", DEG),
                   ("pitch rate q (deg/s)", "plant.q", DEG),
                   ("stern plane δ (deg)", "stern.y", DEG))
TRACK_PANELS = (("depth z (m, down)", "plant.z", 1.0), ("error e = z_d - z (m)", "error", 1.0),
                ("stern plane δ (deg)", "stern.y", DEG))


def figures(runs: dict) -> dict[str, bytes]:
    """PNG analogues of Figs. 5-10 from ``runs[(key, ctrl)] = Result``; a figure
    whose scenarios were not run is skipped."""
    def have(*keys):
        return all((k, c) in runs for k in keys for c, _ in CONTROLLERS)

    def pair(key):
        return {c: runs[(key, c)] for c, _ in CONTROLLERS}

    out = {}
    if have("dive_2m", "dive_5m"):
        fig, ax = _axes(4, 2, "Fig. 5 analogue: set-point dives, 2 m and 5 m")
        _time_panels(ax[:, 0], pair("dive_2m"), SETPOINT_PANELS)
        _time_panels(ax[:, 1], pair("dive_5m"), SETPOINT_PANELS)
        out["fig5_setpoint.png"] = _png(fig)
    if have("sine_paper", "sine_slow"):
        fig, ax = _axes(3, 2, "Fig. 6 analogue: sinusoid tracking. Left: 2 sin(πt) as printed "
                        "(infeasible, needs 6.3 m/s); right: 2 sin(0.1πt)")
        _time_panels(ax[:, 0], pair("sine_paper"), TRACK_PANELS)
        _time_panels(ax[:, 1], pair("sine_slow"), TRACK_PANELS)
        out["fig6_sine.png"] = _png(fig)
    if have("sine_disturbed"):
        fig, ax = _axes(4, 1, "Fig. 7 analogue: 2 sin(0.1πt) with d_q = 0.5 sin(πt) N·m and "
                        "±20 % parameter variation")
        _time_panels(ax[:, 0], pair("sine_disturbed"),
                     TRACK_PANELS + (("disturbance d_q (N·m)", "dq.y", 1.0),))
        out["fig7_disturbed.png"] = _png(fig)
    if have("dive_5m"):
        fig, ax = _axes(1, 3, "Fig. 8 analogue: phase portraits of the 5 m dive", 3.0, 10.0)
        for c, res in pair("dive_5m").items():
            e = M.tracking_error(res["ref.y"], res["plant.z"])
            edot = -np.asarray(res["plant.zdot"])  # z_d constant after t = 0
            S = np.asarray(res["ctrl.S"])
            Sdot = np.gradient(S, res.t)
            ax[0, 0].plot(e, edot, label=LABEL[c], **STYLE[c])
            ax[0, 1].plot(S[1:], Sdot[1:], label=LABEL[c], **STYLE[c])
            ax[0, 2].plot(DEG * res["plant.theta"], DEG * res["plant.q"], label=LABEL[c],
                          **STYLE[c])
        for a, (xl, yl) in zip(ax[0], (("e (m)", "de/dt (m/s)"), ("S", "dS/dt (1/s)"),
                                       ("θ (deg)", "q (deg/s)"))):
            a.set_xlabel(xl, fontsize=8)
            a.set_ylabel(yl, fontsize=8)
            a.plot([0], [0], "k+", ms=8)
            a.legend(fontsize=7)
        out["fig8_phase.png"] = _png(fig)
    if have("staircase"):
        fig, ax = _axes(2, 1, "Fig. 9 analogue: set-point variation 2, 5, 3, 6 m")
        _time_panels(ax[:, 0], pair("staircase"), (SETPOINT_PANELS[0], SETPOINT_PANELS[3]))
        out["fig9_staircase.png"] = _png(fig)
    if have("dive_5m_noise"):
        fig, ax = _axes(3, 1, "Fig. 10 analogue: 5 m dive, sampled Gaussian depth noise "
                        "(std 0.1 m, every 0.1 s)")
        runs_n = pair("dive_5m_noise")
        _time_panels(ax[:, 0], runs_n, (SETPOINT_PANELS[0], SETPOINT_PANELS[3]))
        res = runs_n["anfsmc"]
        ax[2, 0].plot(res.t, res["zmeas.y"], color="0.6", lw=0.8, label="measured (fed back)")
        ax[2, 0].plot(res.t, res["plant.z"], color="tab:blue", lw=1.2, label="true z (ANFSMC)")
        ax[2, 0].invert_yaxis()
        ax[2, 0].set_title("measured against true depth (m)", fontsize=9)
        ax[2, 0].legend(fontsize=7)
        ax[2, 0].set_xlabel("t [s]", fontsize=8)
        out["fig10_noise.png"] = _png(fig)
    return out


# ---------------------------------------------------------------- compare
def compare(out: Path, keys: list[str], dt: float | None = None, diagrams: Path = DIAGRAMS,
            with_figures: bool = True, command_line: str = "divesim compare",
            seed: int | None = None, bound: str | None = None) -> dict:
    """Run every scenario pair, write the tables (and figures) into ``out``.

    Returns ``{"rows", "adaptive", "files", "seconds"}``. The files and
    ``compare.json`` (settings, versions, timings, every file's SHA-256) are
    written as one set (:class:`~blocks.core.resultset.ResultSet`): the
    folder is checked before the runs and replaced as a unit after them.

    ``bound`` ("full", "quick" or None) adds the open-loop optimum of every step
    scenario (:func:`blocks.app.bound.cached_bound`, cached in
    ``out/bound_cache``) and each controller's ratio to it.
    """
    from ..core.resultset import ResultSet
    start = time.perf_counter()
    # the bound cache lives in the live folder: probe it too
    with ResultSet(out, "compare.json", expected_bytes=(3_000_000 if with_figures else 100_000),
                   probe_target=True) as rs:
        res = _compare(rs, Path(out), keys, dt, diagrams, with_figures, command_line, seed,
                       bound, start)
    res["seconds"] = time.perf_counter() - start
    return res


def _compare(rs, out, keys, dt, diagrams, with_figures, command_line, seed, bound,
             start) -> dict:
    from ..core.results import package_versions
    overrides = [] if seed is None else [f"simulation.seed={int(seed)}"]
    rows, adaptive, runs, runinfo, dfs = [], [], {}, [], {}
    solver, steps = set(), set()
    for key in keys:
        scn = BY_KEY[key]
        for ctrl, label in CONTROLLERS:
            t0 = time.perf_counter()
            df, res = run_scenario(key, ctrl, diagrams, dt, overrides)
            runs[(key, ctrl)] = res
            dfs[(key, ctrl)] = df
            solver.add(res.solver)
            steps.add(res.dt)
            row = {"scenario": key, "controller": ctrl, "label": label,
                   "diagram": Path(df.path).name, **scenario_metrics(scn, df, res)}
            if scn.paper:
                row["paper_ISE"], row["paper_IAE"] = scn.paper[ctrl]
            rows.append(row)
            if ctrl == "anfsmc":
                adaptive.append({"scenario": key, **adaptive_ranges(res)})
            runinfo.append({"diagram": df.path, "sha256": df.sha256, "dt": res.dt,
                            "t_end": df.simulation["t_end"], "seed": res.seed,
                            "seconds": round(time.perf_counter() - t0, 3)})
    sim_seconds = time.perf_counter() - start
    bounds = scenario_bounds(keys, rows, runs, dfs, out, bound) if bound else {}
    settings = {"command": command_line, "solver": "/".join(sorted(solver)),
                "dt": "/".join(f"{s:g} s" for s in sorted(steps))}
    if bound:
        from .bound import COMPARE_SETTINGS
        cs = COMPARE_SETTINGS[bound]
        settings["bound"] = {"text": f"stern plane constant on {cs['cell']:g} s cells"
                             + (", coarse --quick settings" if bound == "quick" else "")}
    files = {"table2.md": markdown_table(rows, settings).encode(),
             "table2.csv": csv_table(rows, COLUMNS).encode(),
             "adaptive.csv": csv_table(adaptive, ADAPTIVE_COLUMNS).encode()}
    if with_figures:
        files.update(figures(runs))
    for name, data in files.items():
        rs.write_bytes(name, data)
    seconds = time.perf_counter() - start
    meta = {"command": command_line, "scenarios": keys, "dt_override": dt,
            "seed_override": seed, "bounds": bounds,
            "runs": runinfo, "simulation_seconds": round(sim_seconds, 3),
            "total_seconds": round(seconds, 3), "files": sorted(files),
            "versions": package_versions()}
    rs.commit(meta)
    return {"rows": rows, "adaptive": adaptive, "files": sorted(files) + ["compare.json"],
            "seconds": seconds, "markdown": files["table2.md"].decode()}


def scenario_bounds(keys, rows, runs, dfs, out: Path, mode: str) -> dict:
    """The open-loop optimum of each step scenario, and each row's ratio to it.

    Both controllers' stern-plane histories are starts. Scenarios with the same
    problem (the noise scenario's plant, limits and reference are the 5 m
    dive's) share one optimum within a run.
    """
    from .bound import cached_bound
    found, memo = {}, {}
    for key in keys:
        if BY_KEY[key].kind != "step":
            continue
        hist = {c: (runs[(key, c)].t, runs[(key, c)]["stern.y"]) for c, _ in CONTROLLERS}
        t0 = time.perf_counter()
        b = cached_bound(dfs[(key, "anfsmc")], hist, out / "bound_cache", mode, memo=memo)
        found[key] = {"ISE": b["costs"]["ise"]["ISE"], "IAE": b["costs"]["iae"]["IAE"],
                      "cached": b["cached"], "mode": mode, "key": b["key"],
                      "ise_status": b["costs"]["ise"]["message"],
                      "iae_status": b["costs"]["iae"]["message"],
                      "shared_with": b.get("shared_with"),
                      "seconds": round(time.perf_counter() - t0, 3)}
        for r in rows:
            if r["scenario"] == key:
                for m in ("ISE", "IAE"):
                    r[f"{m}_optimum"] = found[key][m]
                    r[f"{m}_ratio"] = r[m] / found[key][m]
    return found


def _positive_float(text: str) -> float:
    from ..core.expr import ExpressionError, evaluate
    try:
        v = evaluate(text)
    except ExpressionError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return v


@command("compare", "run FSMC against ANFSMC over every scenario: Table 2 and Figs. 5-10")
def cmd_compare(argv) -> int:
    p = argparse.ArgumentParser(
        prog="divesim compare",
        description="Run the FSMC and the ANFSMC on every scenario diagram pair "
                    "(diagrams/{fsmc,anfsmc}_KEY.yaml) and write table2.md, table2.csv, "
                    "adaptive.csv, fig5..fig10 PNGs and compare.json into --out.")
    p.add_argument("--out", default="results/compare", help="output folder "
                   "(default results/compare)")
    p.add_argument("--scenarios", default="all",
                   help="comma-separated scenario keys (default all): "
                        + ", ".join(BY_KEY))
    p.add_argument("--dt", type=_positive_float, default=None,
                   help="replace every diagram's base step (s); it must divide the 0.01 s "
                        "controller period and the noise period")
    p.add_argument("--quick", action="store_true",
                   help=f"coarse step dt = {QUICK_DT:g} s (the controllers' period) unless "
                        "--dt is given")
    p.add_argument("--seed", type=int, default=None,
                   help="replace every diagram's simulation.seed (only the noise scenario "
                        "draws random numbers; the diagrams use 0)")
    p.add_argument("--no-figures", action="store_true", help="tables only")
    p.add_argument("--no-bound", action="store_true",
                   help="skip the open-loop optimum of the step scenarios (divesim bound); it "
                        "is cached in OUT/bound_cache, and --quick computes it coarsely")
    p.add_argument("--diagrams", default=str(DIAGRAMS), help="folder of the scenario diagrams")
    args = p.parse_args(argv)
    if args.scenarios.strip() in ("", "all"):
        keys = list(BY_KEY)
    else:
        keys = [k.strip() for k in args.scenarios.split(",") if k.strip()]
        for k in keys:
            if k not in BY_KEY:
                raise UserError(f"--scenarios: unknown scenario '{k}'{did_you_mean(k, BY_KEY)};"
                                f" the scenarios are {', '.join(BY_KEY)}")
    dt = args.dt if args.dt is not None else (QUICK_DT if args.quick else None)
    line = "divesim compare" + "".join(f" {a}" for a in argv)
    bound = None if args.no_bound else ("quick" if args.quick else "full")
    res = compare(Path(args.out), keys, dt, Path(args.diagrams), not args.no_figures, line,
                  args.seed, bound)
    print(res["markdown"])
    print(f"wrote {', '.join(str(Path(args.out) / f) for f in res['files'])}")
    print(f"compare took {res['seconds']:.1f} s")
    return 0


# ---------------------------------------------------------------- tune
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
    args = p.parse_args(argv)
    import blocks  # noqa: F401
    from ..core.loader import load
    from ..core.resultset import ResultSet
    from ..core.runner import simulator_for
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

    from ..batch.tuning import dead_band_costs, speculative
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

"""``divesim compare``: FSMC against ANFSMC, the paper's Table 2 and Figs. 5-10.

The scenarios live in :mod:`.scenarios`, the tables in :mod:`.report_tables`, the
figures in :mod:`.report_figures` (their names are re-exported here);
``divesim tune`` is in :mod:`.tune_command`.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from .commands import command, positive_float
from ..core.errors import UserError, did_you_mean
from .scenarios import (ADAPTIVE, ADAPTIVE_COLUMNS, BY_KEY, COLUMNS, CONTROLLERS,  # noqa: F401
                        DIAGRAMS, QUICK_DT, SCENARIOS, Scenario, adaptive_ranges,
                        run_scenario, scenario_metrics)
from .report_tables import bound_section, csv_table, markdown_table  # noqa: F401
from .report_figures import figures  # noqa: F401


def compare(out: Path, keys: list[str], dt: float | None = None, diagrams: Path = DIAGRAMS,
            with_figures: bool = True, command_line: str = "divesim compare",
            seed: int | None = None, bound: str | None = None) -> dict:
    """Run every scenario pair, write the tables (and figures) into ``out``.

    Returns ``{"rows", "adaptive", "files", "seconds"}``. The files and
    ``compare.json`` (settings, versions, timings, every file's SHA-256) are
    written as one set (:class:`~blocks.core.io.resultset.ResultSet`): the
    folder is checked before the runs and replaced as a unit after them.

    ``bound`` ("full", "quick" or None) adds the open-loop optimum of every step
    scenario (:func:`blocks.app.bound_command.cached_bound`, cached in
    ``out/bound_cache``) and each controller's ratio to it.
    """
    from ..core.io.resultset import ResultSet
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
    from ..core.io.results import package_versions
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
        from .bound_command import COMPARE_SETTINGS
        cs = COMPARE_SETTINGS[bound]
        from ..auv.envelope import VEHICLE
        settings["bound"] = {"text": f"stern plane constant on {cs['cell']:g} s cells, "
                             f"inside the envelope {VEHICLE.text()}"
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
    from .bound_command import cached_bound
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
    p.add_argument("--dt", type=positive_float, default=None,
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



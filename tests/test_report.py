"""Scenario diagrams, ``divesim compare`` and ``divesim tune`` (blocks/app/compare_command.py).

Runs use the coarse step dt = 0.01 s (the controllers' sample period): with
RK4 on this plant it reproduces the 1 ms results to ~1e-9 relative
(docs/reproduction.md), and keeps this file fast.
"""
import csv
import json
import math

import numpy as np
import pytest
import yaml

from blocks.auv import metrics as M
from blocks.app import compare_command as R

QUICK = R.QUICK_DT
KEYS = [s.key for s in R.SCENARIOS]


@pytest.fixture(scope="module")
def quick_runs():
    """Every scenario pair at dt = 0.01 s: {(key, ctrl): (DiagramFile, Result)}."""
    return {(k, c): R.run_scenario(k, c, dt=QUICK) for k in KEYS for c, _ in R.CONTROLLERS}


def read_csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


# ------------------------------------------------------------- the diagrams
def test_every_scenario_has_a_pair_that_differs_only_in_the_controller(repo):
    for key in KEYS:
        a = yaml.safe_load((repo / "diagrams" / f"anfsmc_{key}.yaml").read_text())
        f = yaml.safe_load((repo / "diagrams" / f"fsmc_{key}.yaml").read_text())
        assert a["blocks"].pop("ctrl")["type"] == "anfsmc"
        assert f["blocks"].pop("ctrl")["type"] == "fsmc"
        for d in (a, f):
            d.pop("name"), d.pop("description")
        assert a == f, key


@pytest.mark.parametrize("key", KEYS)
def test_scenario_diagrams_limit_the_stern_plane_to_25_deg(quick_runs, key):
    for ctrl, _ in R.CONTROLLERS:
        df, res = quick_runs[(key, ctrl)]
        stern = df.diagram.blocks["stern"]
        assert (stern.lower, stern.upper) == pytest.approx((-math.radians(25), math.radians(25)))
        assert any(w.src == ("stern", "y") and w.dst == ("plant", "delta")
                   for w in df.diagram.wires)
        assert M.max_abs(res.t, res["stern.y"]) <= math.radians(25) + 1e-12


def test_check_flags_the_printed_sinusoid_only(cli, repo):
    for key in KEYS:
        code, out, _ = cli("check", repo / "diagrams" / f"anfsmc_{key}.yaml")
        assert code == 0
        flagged = "reference 'ref' asks for a depth rate" in out
        assert flagged == (key == "sine_paper"), (key, out)
    code, out, _ = cli("check", repo / "diagrams" / "fsmc_sine_paper.yaml")
    assert "6.28 m/s" in out


def test_a_scenario_diagram_runs_alone(cli, repo, tmp_path):
    code, out, err = cli("run", repo / "diagrams" / "fsmc_staircase.yaml", "--no-progress",
                         "--set", "simulation.dt=0.01", "--set", "simulation.log_every=1",
                         "--out", tmp_path)
    assert code == 0, err
    assert (tmp_path / "fsmc_staircase.json").exists()


def test_runs_beat_no_physical_bound(quick_runs):
    for key in ("dive_2m", "dive_5m", "dive_5m_noise"):
        scn = R.BY_KEY[key]
        for ctrl, _ in R.CONTROLLERS:
            df, res = quick_runs[(key, ctrl)]
            row = R.scenario_metrics(scn, df, res)
            assert row["ISE"] > row["ISE_lower_bound"] > 0
            assert row["IAE"] > row["IAE_lower_bound"] > 0
            assert row["settling_2pct_s"] < 20.0  # every dive settles
            # the paper's Table 2 sits below the bounds, except the 2 m IAE
            assert scn.paper[ctrl][0] < row["ISE_lower_bound"]
            assert (scn.paper[ctrl][1] < row["IAE_lower_bound"]) == (key != "dive_2m")


@pytest.mark.parametrize("key", KEYS)
def test_anfsmc_adaptive_quantities_stay_bounded_and_finite(quick_runs, key):
    df, res = quick_runs[(key, "anfsmc")]
    ctrl = df.diagram.blocks["ctrl"]
    for name in R.ADAPTIVE:
        assert np.all(np.isfinite(res[name])), name
    for port, lo, hi in (("K_p", ctrl.Kp_min, ctrl.Kp_max), ("K_i", ctrl.Ki_min, ctrl.Ki_max),
                         ("K_d", ctrl.Kd_min, ctrl.Kd_max), ("alpha", 0.0, ctrl.alpha_max)):
        v = res[f"ctrl.{port}"]
        assert lo - 1e-12 <= v.min() and v.max() <= hi + 1e-12, port
    assert np.max(np.abs(res["ctrl.u_eq"])) <= ctrl.k_eq  # |u_eq| <= k_eq by construction
    ranges = R.adaptive_ranges(res)
    assert ranges["all_finite"] is True


def test_noise_scenario_is_reproducible_from_its_seed():
    _, a = R.run_scenario("dive_5m_noise", "anfsmc", dt=QUICK)
    _, b = R.run_scenario("dive_5m_noise", "anfsmc", dt=QUICK)
    _, c = R.run_scenario("dive_5m_noise", "anfsmc", dt=QUICK,
                          overrides=["simulation.seed=7"])
    assert np.array_equal(a["zmeas.y"], b["zmeas.y"]) and np.array_equal(a["plant.z"],
                                                                          b["plant.z"])
    assert not np.array_equal(a["zmeas.y"], c["zmeas.y"])
    noise = (a["zmeas.y"] - a["plant.z"])[::10]  # one value per 0.1 s sample
    assert abs(noise.std() - 0.1) < 0.02 and abs(noise.mean()) < 0.02


# ------------------------------------------------------------- compare
def test_compare_quick_subset_writes_every_file(cli, tmp_path):
    out = tmp_path / "cmp"
    code, text, err = cli("compare", "--quick", "--scenarios", "dive_2m,dive_5m,dive_5m_noise",
                          "--out", out)
    assert code == 0, err
    names = {p.name for p in out.iterdir()}
    assert {"table2.md", "table2.csv", "adaptive.csv", "compare.json",
            "fig5_setpoint.png", "fig8_phase.png", "fig10_noise.png"} <= names
    assert not any(n.startswith(".") for n in names)  # no temporary files left
    for png in out.glob("*.png"):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = read_csv(out / "table2.csv")
    assert tuple(rows[0]) == R.COLUMNS
    assert [(r["scenario"], r["controller"]) for r in rows] == [
        (k, c) for k in ("dive_2m", "dive_5m", "dive_5m_noise") for c in ("fsmc", "anfsmc")]
    by = {(r["scenario"], r["controller"]): r for r in rows}
    assert float(by[("dive_5m", "anfsmc")]["paper_ISE"]) == 0.2513
    assert float(by[("dive_2m", "fsmc")]["paper_IAE"]) == 3.248
    assert float(by[("dive_5m_noise", "fsmc")]["paper_ISE"]) == 3.878
    assert float(by[("dive_2m", "fsmc")]["ISE_lower_bound"]) == pytest.approx(8 / 4.5, rel=1e-5)
    assert float(by[("dive_5m", "fsmc")]["IAE_lower_bound"]) == pytest.approx(25 / 3, rel=1e-5)
    for r in rows:
        for c in ("ISE", "IAE", "ITAE", "overshoot_pct", "settling_2pct_s",
                  "max_abs_delta_deg", "energy_delta2_rad2s", "tv_delta_rad"):
            assert math.isfinite(float(r[c])), (r["scenario"], c)
    md = (out / "table2.md").read_text()
    assert "0.2513" in md and "27.8" in md and "EDFSMC" in md
    meta = json.loads((out / "compare.json").read_text())
    assert meta["dt_override"] == QUICK and len(meta["runs"]) == 6
    adaptive = read_csv(out / "adaptive.csv")
    assert tuple(adaptive[0]) == R.ADAPTIVE_COLUMNS
    assert all(r["all_finite"] == "true" for r in adaptive)
    assert "compare took" in text


def test_compare_is_deterministic_and_the_seed_moves_only_the_noise_rows(cli, tmp_path):
    tables = []
    for name, seed in (("a", "0"), ("b", "0"), ("c", "5")):
        code, _, err = cli("compare", "--quick", "--no-figures", "--seed", seed,
                           "--out", tmp_path / name)
        assert code == 0, err
        tables.append((tmp_path / name / "table2.csv").read_bytes())
    assert tables[0] == tables[1]
    a = read_csv(tmp_path / "a" / "table2.csv")
    c = read_csv(tmp_path / "c" / "table2.csv")
    assert len(a) == 2 * len(KEYS)
    for ra, rc in zip(a, c):
        assert (ra == rc) == (ra["scenario"] != "dive_5m_noise"), ra["scenario"]
    # tracking scenarios have no overshoot, settling time or bounds
    sine = next(r for r in a if r["scenario"] == "sine_slow")
    assert sine["overshoot_pct"] == sine["settling_2pct_s"] == sine["ISE_lower_bound"] == ""


def test_compare_user_errors(cli, tmp_path):
    code, _, err = cli("compare", "--scenarios", "dive_3m", "--out", tmp_path)
    assert code == 2 and "dive_3m" in err and "dive_2m" in err
    f = tmp_path / "file"
    f.write_text("x")
    code, _, err = cli("compare", "--quick", "--scenarios", "dive_2m", "--out", f)
    assert code == 2 and "is a file" in err


# ------------------------------------------------------------- tune
def tune_args(repo, *extra):
    return ("tune", repo / "diagrams" / "paper" / "anfsmc_dive_2m.yaml", "--block", "ctrl",
            "--set", "simulation.dt=0.01", "--set", "simulation.log_every=1", *extra)


@pytest.mark.parametrize("signal", ["pitch", "error"])
def test_tune_lowers_both_costs_or_keeps_d(cli, repo, tmp_path, signal):
    code, out, err = cli(*tune_args(repo, "--signal", signal, "--epochs", "2", "3",
                                    "--out", tmp_path))
    assert code == 0, err
    res = json.loads((tmp_path / "anfsmc_dive_2m_ctrl_tune.json").read_text())
    hist = read_csv(tmp_path / "anfsmc_dive_2m_ctrl_tune.csv")
    assert len(hist) == len(res["history"]) == 6
    assert res["d0"] == 0.5 and float(hist[0]["d"]) == 0.5
    if res["d"] == res["d0"]:
        assert (res["iaf"], res["itaf"]) == (res["iaf0"], res["itaf0"])
    else:
        assert res["iaf"] < res["iaf0"] and res["itaf"] < res["itaf0"]
    assert 0.05 <= min(h["d"] for h in res["history"])
    assert max(h["d"] for h in res["history"]) <= 0.95
    assert f"tuned d = {res['d']:.6g}" in out
    if signal == "error":  # measured: the depth-error costs move d up to 0.625
        assert res["d"] == pytest.approx(0.625)
    else:                  # on pitch IAF and ITAF trade off: d stays at a/2
        assert res["d"] == 0.5


def test_tune_reruns_match_a_direct_run(repo, tmp_path, cli):
    code, _, err = cli(*tune_args(repo, "--signal", "error", "--epochs", "1", "1",
                                  "--out", tmp_path))
    assert code == 0, err
    res = json.loads((tmp_path / "anfsmc_dive_2m_ctrl_tune.json").read_text())
    _, r = R.run_scenario("dive_2m", "anfsmc", repo / "diagrams" / "paper", dt=QUICK)
    e = M.tracking_error(r["ref.y"], r["plant.z"])
    assert res["iaf0"] == pytest.approx(M.iae(r.t, e), rel=1e-12)
    assert res["itaf0"] == pytest.approx(M.itae(r.t, e), rel=1e-12)


@pytest.mark.parametrize("block, message", [
    ("ctl", "no block named 'ctl' (did you mean 'ctrl'?)"),
    ("plant", "has no parameter 'd'"),
    ("stern", "blocks with one: ctrl"),
])
def test_tune_bad_block_is_a_user_error(cli, repo, tmp_path, block, message):
    code, out, err = cli("tune", repo / "diagrams" / "fsmc_dive_2m.yaml", "--block", block,
                         "--out", tmp_path)
    assert code == 2 and message in err
    assert not list(tmp_path.iterdir())


def test_tune_bad_options_are_user_errors(cli, repo, tmp_path):
    code, _, err = cli(*tune_args(repo, "--epochs", "1", "2", "3", "--out", tmp_path))
    assert code == 2 and "--epochs" in err
    code, _, err = cli(*tune_args(repo, "--signal", "plant.zz", "--out", tmp_path))
    assert code == 2 and "plant.z" in err
    code, _, err = cli(*tune_args(repo, "--d-max", "1.5", "--out", tmp_path))
    assert code == 2 and "d_max" in err

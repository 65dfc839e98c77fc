"""divesim robustness: the corners as batch lanes equal single runs; divergence is flagged."""
from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

import blocks  # noqa: F401
from blocks.app.robustness_command import FACTORS, robustness
from blocks.auv import metrics as M
from blocks.auv.plant_table import PARAMETERS
from blocks.cli import main
from blocks.core import Simulator
from blocks.core.load.loader import load

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_2m.yaml"

# x' = 10 (k - 1.1) x^2, x(0) = 1: x = 1 / (1 - 10 (k - 1.1) t) blows up at t = 1 for
# k = 1.2 and decays for k = 0.8
BLOWUP = """
blocks:
  c:    {type: constant, value: 0.0}
  x:    {type: integrator, initial: 1.0}
  sq:   {type: product, n: 2}
  g:    {type: gain, k: 1.0}
  h:    {type: gain, k: 1.1}
  d:    {type: sum, signs: "+-"}
  s:    {type: gain, k: 10.0}
wires:
  - x.y -> sq.u1, sq.u2
  - sq.y -> g.u, h.u
  - g.y -> d.u1
  - h.y -> d.u2
  - d.y -> s.u
  - s.y -> x.u
simulation: {t_end: 3, dt: 0.01}
sweep:
  metrics: {output: x.y, reference: c.y, control: g.y}
"""


def test_the_factors_are_the_plants():
    names = {p.name for p in PARAMETERS if p.kind == "factor"}
    assert {f.split(".")[1] for f in FACTORS} == names and len(FACTORS) == 5


def test_corner_metrics_equal_single_runs(tmp_path):
    over = ["simulation.t_end=3"]
    factors = ("plant.k_B", "plant.k_Mds")
    rep = robustness(load(DIVE, over), factors, 0.2, tmp_path)
    assert rep.corners.shape == (4, 2) and not rep.diverged.any() and rep.step
    seen = set()
    for i, (k_b, k_mds) in enumerate(rep.corners):
        seen.add((float(k_b), float(k_mds)))
        df = load(DIVE, over + [f"plant.k_B={float(k_b)!r}", f"plant.k_Mds={float(k_mds)!r}"])
        s = df.simulation
        res = Simulator(df.diagram, s["dt"], s["t_end"], s["solver"],
                        log_every=s["log_every"]).run(seed=s["seed"])
        ise = M.ise(res.t, res["ref.y"] - res["plant.z"])
        assert rep.metrics["ise"][i] == pytest.approx(ise, rel=1e-9)
        assert rep.metrics["max_abs"][i] == pytest.approx(
            M.max_abs(res.t, res["stern.y"]), rel=1e-9)
    assert seen == {(a, b) for a in (0.8, 1.2) for b in (0.8, 1.2)}
    row = rep.row()
    assert row["ISE_worst"] == pytest.approx(np.max(rep.metrics["ise"]))
    assert row["max_abs_delta_deg_worst"] == pytest.approx(
        math.degrees(np.max(rep.metrics["max_abs"])))


def test_divergence_is_flagged_on_the_command_line(tmp_path, capsys):
    path = tmp_path / "blowup.yaml"
    path.write_text(BLOWUP)
    out = tmp_path / "rob"
    assert main(["robustness", str(path), "--factors", "g.k", "--out", str(out),
                 "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "DIVERGED: blowup" in text
    rows = list(csv.DictReader((out / "robustness.csv").open()))
    assert rows[0]["corners"] == "2" and rows[0]["diverged"] == "1"
    assert "| blowup | 2 | 1 |" in (out / "robustness.md").read_text()


@pytest.mark.parametrize("args, message", [(["--spread", "1.5"], "--spread"),
                                           (["--factors", "plant.k_B,plant.k_B"], "twice"),
                                           (["--factors", "plant.nope"], "nope")])
def test_bad_options_are_user_errors(tmp_path, capsys, args, message):
    code = main(["robustness", str(DIVE), "--out", str(tmp_path), "--no-progress", *args])
    assert code == 2
    assert message in capsys.readouterr().err

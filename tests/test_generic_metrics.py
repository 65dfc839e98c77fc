"""Generic metrics on a diagram without any AUV block: a DC motor's speed loop.

The run's metrics come from blocks/batch/run_metrics.py with their units,
the settling time is measured from the step, and a sweep names its columns
after the signals and finds them from outputs.metrics.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import blocks  # noqa: F401  (registers the libraries)
from blocks.batch import measures, run_metrics
from blocks.batch.batch import run_sweep
from blocks.batch.variants import parse_arg, spec_from_file
from blocks.core.analysis.metric_table import METRICS
from blocks.core.load.loader import load
from dc_motor import motor_yaml

REPO = Path(__file__).resolve().parents[1]

MOTOR = motor_yaml("dc_motor", "{t_end: 5, dt: 0.001, solver: rk4, log_every: 1}", """\
outputs:
  log: all
  metrics:
    - {metric: ise, signal: motor.y, reference: ref.y}
    - {metric: overshoot, signal: motor.y, reference: ref.y}
    - {metric: settling_time, signal: motor.y, reference: ref.y}
    - {metric: rise_time, signal: motor.y, reference: ref.y}
    - {metric: max_abs, signal: sat.y}
    - {metric: total_variation, signal: sat.y}
""")


@pytest.fixture
def motor(tmp_path):
    path = tmp_path / "dc_motor.yaml"
    path.write_text(MOTOR)
    return path


def _settled_at(t, y, target, band=0.02):
    """The absolute time of the last sample outside the band (a plain loop)."""
    tol = band * abs(target - y[0])
    last = max(k for k in range(len(y)) if abs(y[k] - target) > tol)
    return t[last], t[last + 1]


def test_the_generic_metrics_are_not_the_auv_librarys():
    for name in ("ise", "iae", "itae", "overshoot", "settling_time", "rise_time", "max_abs",
                 "total_variation", "control_energy"):
        assert METRICS[name].fn.__module__ == "blocks.batch.run_metrics", name
    assert METRICS["overshoot"].unit == "%" and METRICS["settling_time"].unit == "s"


def test_run_prints_metrics_with_units_and_settling_from_the_step(motor, tmp_path, cli):
    code, out, err = cli("run", motor, "--out", tmp_path / "o", "--no-progress")
    assert code == 0, err
    lines = {ln.split(" = ")[0].strip(): ln.split(" = ")[1] for ln in out.splitlines()
             if " = " in ln and not ln.startswith("ran")}
    assert lines["overshoot"].endswith(" %") and lines["settling_time"].endswith(" s")
    assert lines["rise_time"].endswith(" s")
    assert lines["ise"] == lines["ise"].split()[0]        # a unit only where known
    values = json.loads((tmp_path / "o" / "dc_motor.json").read_text())
    m, units = values["metrics"], values["metric_units"]
    assert units == {"ise": "", "overshoot": "%", "settling_time": "s", "rise_time": "s",
                     "max_abs": "", "total_variation": ""}
    one = np.load(tmp_path / "o" / "dc_motor.npz")
    t, y = one["t"], one["motor.y"]
    a, b = _settled_at(t, y, 1.0)
    assert a <= m["settling_time"] + 0.5 <= b      # the step is at 0.5 s
    assert m["settling_time"] == pytest.approx(1.689, abs=2e-3)   # settles at 2.19 s
    assert m["overshoot"] == pytest.approx(100 * (y.max() - 1.0), rel=1e-12)
    assert m["overshoot"] == pytest.approx(22.5, abs=0.1)
    assert m["max_abs"] == 24.0
    # from t[0] it would be 0.5 s longer; the rise time does not depend on the step's time
    assert run_metrics.settling_time(t, y, 1.0) == pytest.approx(m["settling_time"] + 0.5)
    assert run_metrics.rise_time(t, y, 1.0) == pytest.approx(m["rise_time"], abs=1e-12)


def test_settling_and_rise_time_of_a_late_first_order_step():
    t = np.linspace(0.0, 6.0, 6001)
    r = np.where(t >= 1.25, 2.0, 0.0)
    y = np.where(t >= 1.25, 2.0 * (1.0 - np.exp(-3.0 * (t - 1.25))), 0.0)
    assert measures.step_time(t, r) == 1.25
    assert run_metrics.settling_time(t, y, 2.0, r=r) == pytest.approx(math.log(50) / 3, abs=1e-6)
    assert run_metrics.rise_time(t, y, 2.0, r=r) == pytest.approx(math.log(9) / 3, abs=1e-6)
    # a step at t = 0 is measured from t[0], as before
    y0 = 2.0 * (1.0 - np.exp(-3.0 * t))
    r0 = np.full_like(t, 2.0)
    assert run_metrics.settling_time(t, y0, 2.0, r=r0) == run_metrics.settling_time(t, y0, 2.0)
    # lanes: one value per lane, each from its own step; downward steps too
    lanes = measures.settling_time(t, np.stack([y, -y]), np.array([2.0, -2.0]),
                                   r=np.stack([r, -r]))
    np.testing.assert_allclose(lanes, math.log(50) / 3, atol=1e-6)


def test_sweep_without_options_names_the_signals_it_measures(motor, tmp_path):
    df = load(motor)
    spec = spec_from_file(df)
    spec.axes = [parse_arg("pid.kp=[80,100,120]")]
    res = run_sweep(df, spec, tmp_path / "sw", scheduler="none", plot=True)
    assert res.signals == ("motor.y", "ref.y", "sat.y")     # from outputs.metrics
    header = (tmp_path / "sw" / "dc_motor_sweep.csv").read_text().splitlines()[0].split(",")
    assert header[5:] == ["ise(motor.y)", "iae(motor.y)", "overshoot(motor.y)",
                          "settling_time(motor.y)", "max_abs(sat.y)", "total_variation(sat.y)"]
    assert res.label("overshoot") == "overshoot(motor.y) [%]"
    assert res.label("settling_time") == "settling_time(motor.y) [s]"
    assert res.label("ise") == "ise(motor.y)"                # no unit known: none shown
    meta = json.loads((tmp_path / "sw" / "dc_motor_sweep.json").read_text())
    assert meta["summary"]["overshoot(motor.y)"]["unit"] == "%"
    assert meta["columns"]["max_abs(sat.y)"] == "max_abs"
    # the middle variant is the single run above: settling from the step at 0.5 s
    assert res.metrics["settling_time"][1] == pytest.approx(1.689, abs=2e-3)
    assert res.metrics["overshoot"][1] == pytest.approx(22.5, abs=0.1)


def test_sweep_without_a_plant_or_metrics_says_which_options_to_give(tmp_path, cli):
    path = tmp_path / "bare.yaml"
    path.write_text(MOTOR.split("outputs:")[0])
    code, out, err = cli("sweep", path, "--sweep", "pid.kp=[80,100]", "--scheduler", "none",
                         "--no-progress", "--no-plot", "--out", tmp_path / "sw")
    assert code == 2
    assert "--output BLOCK.PORT, --reference BLOCK.PORT and --control BLOCK.PORT" in err
    assert "auv" not in err.lower()
    code, out, err = cli("sweep", path, "--sweep", "pid.kp=[80,100]", "--output", "motor.y",
                         "--control", "sat.y", "--scheduler", "none", "--no-progress",
                         "--no-plot", "--out", tmp_path / "sw")
    assert code == 0, err                                  # the reference: the sum's other input
    assert "settling_time(motor.y)" in out and "max_abs(sat.y)" in out


def test_an_auv_sweep_names_the_depth_and_the_stern_plane_with_their_units(tmp_path):
    df = load(REPO / "diagrams" / "anfsmc_dive_2m.yaml", ["simulation.t_end=2"])
    spec = spec_from_file(df)
    spec.axes = [parse_arg("plant.k_B=[0.9,1.1]")]
    res = run_sweep(df, spec, tmp_path / "sw", scheduler="none", plot=False)
    assert res.columns["ise"] == "ise(plant.z)" and res.columns["max_abs"] == "max_abs(stern.y)"
    assert res.label("ise") == "ise(plant.z) [m^2 s]"
    assert res.label("total_variation") == "total_variation(stern.y) [rad]"

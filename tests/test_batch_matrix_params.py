"""Sweeps of named parameters that reach list and matrix block parameters (issue 19, item 3)."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from blocks.batch.batch import batch_run
from blocks.batch.variants import SweepSpec, check_buildable, make_plan, parse_arg
from blocks.core.errors import UserError
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator

MOTOR = """\
name: motor_pi
description: DC motor speed loop; the plant's matrices are built from named parameters.
parameters: {J: 0.01, b: 0.1, Kt: 0.01, Ke: 0.01, R: 1.0, L: 0.5}
blocks:
  ref: {type: step, t_step: 0.1, final: 1.0}
  err: {type: sum, signs: "+-"}
  ctrl: {type: pid, kp: 100, ki: 200}
  motor:
    type: state_space
    A: [[-b/J, Kt/J], [-Ke/L, -R/L]]
    B: [[0], [1/L]]
    C: [[1, 0]]
    D: [[0]]
    x0: [0, 0.01 * J]
  lag: {type: transfer_fcn, num: [1], den: [J, 1]}
wires:
  - ref.y -> err.u1
  - motor.y -> err.u2, lag.u
  - err.y -> ctrl.e
  - ctrl.y -> motor.u
simulation: {t_end: 1.0, dt: 0.001, solver: rk4, log_every: 5}
"""
LOG = ["motor.y", "ctrl.y", "lag.y"]


@pytest.fixture
def motor(tmp_path):
    path = tmp_path / "motor_pi.yaml"
    path.write_text(MOTOR)
    return path


def monte_carlo(path, n, backend="python", combine=None):
    df = load(path)
    axes = [parse_arg("params.J=uniform(0.008,0.012)")]
    plan = make_plan(df, SweepSpec(axes=axes, samples=n))
    check_buildable(df, plan, [])
    sim = dict(df.simulation, backend=backend)
    return plan, batch_run(df.data, df.path, sim, plan.values, plan.seeds, LOG)


def single(path, J, seed, backend="python"):
    df = load(path, [f"params.J={J!r}"])
    s = df.simulation
    return Simulator(df.diagram, s["dt"], s["t_end"], s["solver"], LOG, s["log_every"],
                     backend=backend).run(seed=seed)


def test_monte_carlo_of_a_matrix_parameter_equals_single_runs_bit_for_bit(motor):
    plan, res = monte_carlo(motor, 200)
    assert res["motor.y"].shape == (200, res.t.size)
    for i in range(plan.n):
        one = single(motor, float(plan.values["params.J"][i]), int(plan.seeds[i]))
        np.testing.assert_array_equal(res.t, one.t)
        for sig in LOG:
            np.testing.assert_array_equal(res[sig][i], one[sig], err_msg=f"{sig} variant {i}")
    # the variants really differ
    assert np.ptp(res["motor.y"][:, res.t.size // 4]) > 1e-3


def test_c_batch_of_a_matrix_parameter_matches_the_single_runs(motor):
    plan, res = monte_carlo(motor, 200, backend="c")
    _, py = monte_carlo(motor, 200)  # == the single runs, bit for bit (the test above)
    for sig in LOG:
        scale = np.maximum(1.0, np.abs(py[sig]))
        assert np.max(np.abs(res[sig] - py[sig]) / scale) <= 1e-12, sig
    for i in (0, 117):
        one = single(motor, float(plan.values["params.J"][i]), int(plan.seeds[i]), "c")
        assert np.max(np.abs(res["motor.y"][i] - one["motor.y"])) <= 1e-12


def test_transfer_fcn_whose_order_would_change_is_refused(motor):
    df = load(motor, ["lag.den=[J - 0.01, 1]"])
    plan = make_plan(df, SweepSpec(axes=[parse_arg("params.J=[0.01,0.02]")]))
    with pytest.raises(UserError, match="order of the transfer function differs"):
        check_buildable(df, plan, [])


def test_a_block_that_takes_one_list_for_all_variants_names_the_parameter(tmp_path):
    path = tmp_path / "stairs.yaml"
    path.write_text("name: stairs\nparameters: {h: 1.0}\n"
                    "blocks:\n  s: {type: staircase, times: [0, 1], values: [0, h]}\n"
                    "  k: {type: gain, k: 2}\nwires: [s.y -> k.u]\n"
                    "simulation: {t_end: 2, dt: 0.01}\n")
    df = load(path)
    plan = make_plan(df, SweepSpec(axes=[parse_arg("params.h=[1,2]")]))
    with pytest.raises(UserError) as info:
        check_buildable(df, plan, [])
    for words in ("'values' of block 's'", "cannot vary between variants"):
        assert words in str(info.value), str(info.value)


def test_cli_monte_carlo_of_a_matrix_parameter(motor, tmp_path):
    r = subprocess.run([sys.executable, "-m", "blocks", "sweep", str(motor), "--sweep",
                        "params.J=uniform(0.008,0.012)", "--samples", "8", "--output",
                        "motor.y", "--reference", "ref.y", "--control", "ctrl.y",
                        "--scheduler", "none", "--no-plot", "--no-progress",
                        "--out", str(tmp_path / "sw")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = (tmp_path / "sw" / "motor_pi_sweep.csv").read_text().splitlines()
    assert "params.J" in rows[0] and len(rows) == 9


def test_a_matrix_swept_directly_points_to_a_named_parameter(motor):
    df = load(motor)
    with pytest.raises(UserError, match="is a floats parameter.*sweep params.NAME"):
        make_plan(df, SweepSpec(axes=[parse_arg("motor.x0=[1,2]")]))

"""Trim, linearisation and the gain sanity checks, against closed forms and python-control."""
from __future__ import annotations

import glob
import math
import time

import control
import numpy as np
import pytest

import blocks  # noqa: F401
from blocks.auv import checks
from blocks.auv.plant import AUVPlant
from blocks.cli import main
from blocks.core import Diagram
from blocks.core.analysis import linearization as lin
from blocks.core.load.loader import load
from blocks.app.runner import CheckReport
from blocks.std.dynamic import StateSpace
from blocks.std.sources import Constant

U0 = 1.5


def _warnings(check, df):
    report = CheckReport()
    check(df, report)
    return report.warnings
# q' = a sin(theta) + b q + c delta with the printed values (docs/paper-notes.md)
A_, B_, C_ = -0.1266, -1.8247, -1.8635


def test_plant_linearisation_matches_closed_form_and_notes():
    plant = AUVPlant("plant")
    for theta in (0.0, 0.3):
        sys_num = lin.linearize_block(plant, x=(1.0, theta, 0.0), numeric=True)
        sys_ana = lin.linearize_block(plant, x=(1.0, theta, 0.0))
        closed = np.array([[0, -U0 * math.cos(theta), 0], [0, 0, 1],
                           [0, A_ * math.cos(theta), B_]])
        np.testing.assert_allclose(sys_ana.A, closed, atol=1e-4)
        np.testing.assert_allclose(sys_num.A, sys_ana.A, atol=1e-8)
        np.testing.assert_allclose(sys_num.B, sys_ana.B, atol=1e-8)
        np.testing.assert_allclose(sys_num.C, sys_ana.C, atol=1e-8)
    poles = np.sort(lin.linearize_block(plant, x=(0, 0, 0)).poles().real)
    np.testing.assert_allclose(poles, [-1.752, -0.072, 0.0], atol=1e-3)
    assert isinstance(sys_ana, control.StateSpace)
    assert sys_ana.state_labels == ["z", "theta", "q"]
    assert sys_ana.input_labels == ["delta", "d_q"]


def test_recomputed_coefficients_give_lightly_damped_pitch():
    # docs/paper-notes.md: printed C_Mq -> zeta ~ 2.6 (overdamped); recomputed -> zeta ~ 0.26.
    for name, zeta_expected in (("printed", 2.6), ("recomputed", 0.26)):
        plant = AUVPlant("p", coefficients=name)
        A = lin.linearize_block(plant, x=(0, 0, 0)).A[1:, 1:]  # the pitch subsystem
        # s^2 - A[1,1] s - A[1,0] : zeta = -A11 / (2 sqrt(-A10))
        zeta = -A[1, 1] / (2 * math.sqrt(-A[1, 0]))
        assert zeta == pytest.approx(zeta_expected, rel=0.05)


def test_trim_block_and_infeasible_trim():
    plant = AUVPlant("plant")
    x, u = lin.trim_block(plant, {"z": 5.0, "theta": 0.0}, {"d_q": 0.0})
    assert abs(u["delta"]) < 1e-12 and abs(x["q"]) < 1e-12
    # a steady dive at 1 m/s: sin(theta) = -1/u0
    x, u = lin.trim_block(plant, {"z": 0.0}, {"d_q": 0.0}, target_dx={"z": 1.0})
    assert math.sin(x["theta"]) == pytest.approx(-1.0 / U0, abs=1e-9)
    with pytest.raises(blocks.UserError, match="no trim"):
        lin.trim_block(plant, {"z": 0.0}, {"d_q": 0.0}, target_dx={"z": 2.0})


def test_trim_of_diagram_with_known_equilibrium():
    A = [[-1.0, 2.0], [-3.0, -4.0]]
    B = [[1.0], [0.5]]
    d = Diagram("lti")
    d.add(Constant("u", value=2.0))
    d.add(StateSpace("sys", A=A, B=B, C=[[1.0, 0.0]], D=[[0.0]], x0=[3.0, -1.0]))
    d.connect("u.y", "sys.u")
    trim = lin.trim_diagram(d)
    expected = -np.linalg.solve(np.array(A), np.array(B)[:, 0] * 2.0)
    np.testing.assert_allclose(list(trim.values()), expected, atol=1e-9)
    sys_ = lin.linearize_diagram(d, ["sys.u"], ["sys.y"], list(trim.values()))
    np.testing.assert_allclose(sys_.A, A, atol=1e-7)
    np.testing.assert_allclose(np.sort_complex(sys_.poles()),
                               np.sort_complex(np.linalg.eigvals(A)), atol=1e-7)


def test_sliding_zeros_flag_paper_convention_and_pass_stable_one():
    plant = AUVPlant("plant")
    kp, ki, kd = 0.5, 1.0, 0.8
    paper = checks.sliding_zeros(plant, kp, ki, kd)        # S = Kp(z - zd) + Ki th + Kd q
    stable = checks.sliding_zeros(plant, -kp, ki, kd)      # S = Kp(zd - z) + Ki th + Kd q
    # closed form: Kd s^2 + Ki s - c_z u0
    np.testing.assert_allclose(np.sort_complex(paper), np.sort_complex(np.roots([kd, ki, -kp * U0])),
                               atol=1e-9)
    np.testing.assert_allclose(np.sort_complex(stable), np.sort_complex(np.roots([kd, ki, kp * U0])),
                               atol=1e-9)
    assert np.any(paper.real > 0)
    assert np.all(stable.real < 0)


def _sine_diagram(tmp_path, amplitude, freq):
    text = f"""
blocks:
  ref: {{type: sine, amplitude: {amplitude}, frequency: {freq}}}
  err: {{type: sum, signs: "+-"}}
  k: {{type: gain, k: 0.5}}
  sat: {{type: saturation, lower: -25*deg, upper: 25*deg}}
  dq: {{type: constant}}
  plant: {{type: auv_plant}}
wires: [ref.y -> err.u1, plant.z -> err.u2, err.y -> k.u, k.y -> sat.u, sat.y -> plant.delta,
        dq.y -> plant.d_q]
simulation: {{t_end: 2, dt: 0.01}}
"""
    p = tmp_path / "s.yaml"
    p.write_text(text)
    return load(p)


def test_reference_feasibility(tmp_path):
    paper = _warnings(checks.check_references, _sine_diagram(tmp_path, 2, 0.5))   # 2 sin(pi t)
    assert paper and "6.28 m/s" in paper[0] and "4.2x" in paper[0]
    assert _warnings(checks.check_references, _sine_diagram(tmp_path, 2, 0.05)) == []  # 2 sin(0.1 pi t)


def test_check_every_shipped_diagram_quickly(capsys):
    for path in sorted(glob.glob("diagrams/*.yaml")):
        if "fmu" in path:
            continue  # needs the built FMU; covered by the FMU tests
        t0 = time.perf_counter()
        assert main(["check", path]) == 0, path
        assert time.perf_counter() - t0 < 20.0, path
    out = capsys.readouterr().out
    assert "ok" in out


def test_linearize_cli(tmp_path, capsys):
    js = tmp_path / "lin.json"
    code = main(["linearize", "diagrams/pid_dive_5m.yaml", "--block", "plant", "--at", "z=5",
                 "--json", str(js), "--bode", str(tmp_path / "b.png"), "--step",
                 str(tmp_path / "s.png")])
    assert code == 0
    out = capsys.readouterr().out
    assert "poles" in out and "controllability rank 3" in out
    assert js.exists() and (tmp_path / "b.png").stat().st_size > 1000
    assert main(["linearize", "diagrams/pid_dive_5m.yaml", "--block", "nope"]) == 2
    assert main(["linearize", "diagrams/pid_dive_5m.yaml", "--at", "z"]) == 2
    # whole loop: closed loop at trim is stable
    assert main(["linearize", "diagrams/pid_dive_5m.yaml"]) == 0
    out = capsys.readouterr().out
    assert "poles" in out


def test_check_flags_the_papers_surface_and_passes_the_stable_one(capsys):
    stable = load("diagrams/anfsmc_dive_5m.yaml")
    assert _warnings(checks.check_sliding, stable) == []
    paper = load("diagrams/anfsmc_dive_5m.yaml", ["ctrl.surface=paper"])
    warnings = _warnings(checks.check_sliding, paper)
    assert any("UNSTABLE" in w and "surface: stable" in w for w in warnings)
    assert any("control direction" in w for w in warnings)
    assert main(["check", "diagrams/anfsmc_dive_5m.yaml", "--set", "ctrl.surface=paper",
                 "--strict"]) == 2
    assert main(["check", "diagrams/fsmc_dive_5m.yaml", "--strict"]) == 0


def test_a_disturbance_sine_is_not_taken_for_a_depth_reference():
    df = load("diagrams/anfsmc_sine_disturbed.yaml")   # d(t) = 0.5 sin(pi t) into d_q
    assert _warnings(checks.check_references, df) == []
    paper = load("diagrams/anfsmc_sine_paper.yaml")
    assert any("6.28 m/s" in w for w in _warnings(checks.check_references, paper))

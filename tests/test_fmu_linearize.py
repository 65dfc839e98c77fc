"""fmu.linearize: the exported FMU linearised through its directional derivatives.

Oracles: the native ``auv_plant`` block linearised by
blocks.core.analysis.linearization.linearize_block (its analytic Jacobian, and central
differences of its equations), and the open-loop poles of docs/paper-notes.md.
"""
from __future__ import annotations

import json
import math
import re
import zipfile
from pathlib import Path

import control
import numpy as np
import pytest

import blocks  # noqa: F401
from blocks.auv import plant_table
from blocks.auv.plant import AUVPlant
from blocks.cli import main as cli_main
from blocks.core.errors import UserError
from blocks.core.analysis.linearization import linearize_block
from blocks.auv import plant_fmu
from fmu.linearize import linearization, linearize_fmu, signals

STATES, INPUTS = ["z", "theta", "q"], ["delta", "d_q"]


@pytest.fixture(scope="module")
def fmu_path(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("fmu_lin"))


@pytest.fixture(scope="module")
def fmu3_path(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("fmu_lin3"), fmi_version="3.0")


RECOMPUTED = plant_table.COEFFICIENT_SETS["recomputed"]
# (native block parameters, FMU start values)
CASES = {
    "printed": ({}, {}),
    "recomputed": ({"coefficients": "recomputed"}, dict(RECOMPUTED)),
    "remus100": ({"coefficients": "remus100"}, dict(plant_table.COEFFICIENT_SETS["remus100"])),
    "varied": ({"coefficients": "recomputed", "u0": 1.8, "k_B": 1.2, "k_Mq": 0.9,
                "k_Mds": 1.1, "k_Iy": 1.05, "k_Mqdot": 0.95},
               {**RECOMPUTED, "u0": 1.8, "k_B": 1.2, "k_Mq": 0.9, "k_Mds": 1.1,
                "k_Iy": 1.05, "k_Mqdot": 0.95}),
}
POINTS = [((0.0, 0.0, 0.0), (0.0, 0.0)),
          ((5.0, 0.3, -0.2), (0.1, 0.5)),
          ((-1.0, -0.7, 0.4), (-0.35, -2.0)),
          ((2.0, math.pi / 2, 0.0), (0.2, 0.0)),  # cos(theta) = 0
          ((0.0, 2.5, 1.0), (0.0, 1.0))]


@pytest.mark.parametrize("case", CASES)
def test_fmu_and_native_linearisations_agree(fmu_path, case):
    params, starts = CASES[case]
    plant = AUVPlant("plant", **params)
    worst = 0.0
    for x, u in POINTS:
        got = linearize_fmu(fmu_path, x, u, start_values=starts)
        assert got.state_labels == STATES and got.input_labels == INPUTS
        assert got.output_labels == STATES
        for numeric in (False, True):  # analytic Jacobian, and central differences
            want = linearize_block(plant, x, u, numeric=numeric)
            rows = [want.output_labels.index(n) for n in got.output_labels]
            tol = 1e-12 if not numeric else 1e-8
            for G, W in ((got.A, want.A), (got.B, want.B), (got.C, want.C[rows]),
                         (got.D, want.D[rows])):
                err = float(np.max(np.abs(G - W)))
                assert err < tol, (case, x, u, numeric, err)
                if not numeric:
                    worst = max(worst, err)
    print(f"{case}: largest |FMU - native| entry {worst:.1e}")


def test_poles_and_damping_match_notes(fmu_path):
    poles = np.sort(linearize_fmu(fmu_path).poles().real)
    np.testing.assert_allclose(poles, [-1.752, -0.072, 0.0], atol=1e-3)  # docs/paper-notes.md
    recomputed = linearize_fmu(fmu_path, start_values=RECOMPUTED)
    pitch = [p for p in recomputed.poles() if abs(p) > 1e-9]
    assert all(p.imag != 0 for p in pitch)
    assert -pitch[0].real / abs(pitch[0]) == pytest.approx(0.26, abs=0.01)  # zeta ~ 0.26


def test_operating_point_by_name_order_and_start_values(fmu_path):
    lin = linearization(fmu_path, x={"theta": 0.4}, u={"d_q": 0.3},
                        start_values="z0=2, q0=-0.1, u0=1.7")
    assert lin.x == {"z": 2.0, "theta": 0.4, "q": -0.1}  # unnamed states: initial values
    assert lin.u == {"delta": 0.0, "d_q": 0.3}
    assert lin.A[0, 1] == pytest.approx(-1.7 * math.cos(0.4), rel=1e-15)
    same = linearize_fmu(fmu_path, [2.0, 0.4, -0.1], [0.0, 0.3], {"u0": 1.7})
    assert np.array_equal(lin.A, same.A) and np.array_equal(lin.B, same.B)
    assert isinstance(same, control.StateSpace) and same.name == "AUVDiving"
    assert signals(fmu_path) == (STATES, INPUTS, STATES)


def test_fmi3_variant_gives_the_same_linearisation(fmu_path, fmu3_path):
    x, u = (1.0, 0.3, -0.2), (0.1, 0.5)
    a = linearize_fmu(fmu_path, x, u, RECOMPUTED)
    b = linearize_fmu(fmu3_path, x, u, RECOMPUTED)
    for m in "ABCD":
        np.testing.assert_array_equal(getattr(a, m), getattr(b, m))
    assert b.state_labels == STATES and b.input_labels == INPUTS


def test_errors_name_the_fmu_and_the_problem(fmu_path, tmp_path):
    with pytest.raises(UserError, match=r"no state 'tehta' \(did you mean 'theta'\?\)"):
        linearize_fmu(fmu_path, x={"tehta": 0.1})
    with pytest.raises(UserError, match=r"2 state values given, it has 3"):
        linearize_fmu(fmu_path, x=[0.0, 0.1])
    with pytest.raises(UserError, match=r"start_values: no variable 'u00'.*did you mean 'u0'"):
        linearize_fmu(fmu_path, start_values="u00=1")
    with pytest.raises(UserError, match=r"'delta' is an input, not a parameter; give it in u"):
        linearize_fmu(fmu_path, start_values="delta=1")
    with pytest.raises(UserError, match=r"exitInitializationMode failed: .*u0 must be > 0"):
        linearize_fmu(fmu_path, start_values="u0=-1")
    with pytest.raises(UserError, match=r"no such file; build it with: divesim fmu build"):
        linearize_fmu(tmp_path / "build" / "AUVDiving.fmu")
    # an FMU that does not provide directional derivatives is refused
    flag = re.compile(rb'(<ModelExchange[^>]*providesDirectionalDerivative=)"true"')
    without = tmp_path / "without.fmu"
    with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(without, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                data, n = flag.subn(rb'\1"false"', data)
                assert n == 1
            dst.writestr(item, data)
    with pytest.raises(UserError, match="provides no directional derivatives"):
        linearize_fmu(without)


def test_cli_linearize_fmu(fmu_path, tmp_path, capsys):
    out_json = tmp_path / "lin.json"
    code = cli_main(["linearize", "--fmu", str(fmu_path), "--at", "theta=0.2,delta=0.01",
                     "--start-values", "u0=1.8", "--json", str(out_json)])
    out = capsys.readouterr().out
    assert code == 0, out
    assert out.startswith("operating point (not trimmed): z = 0, theta = 0.2, q = 0, "
                          "delta = 0.01, d_q = 0\n")
    data = json.loads(out_json.read_text())
    want = linearize_block(AUVPlant("plant", u0=1.8), (0.0, 0.2, 0.0), (0.01, 0.0))
    np.testing.assert_allclose(data["A"], want.A, atol=1e-12)
    np.testing.assert_allclose(data["B"], want.B, atol=1e-12)
    assert data["states"] == STATES and data["inputs"] == INPUTS
    for argv, message in ((["linearize"], "a diagram file or --fmu"),
                          (["linearize", "--fmu", str(fmu_path), "--at", "thta=1"],
                           "no state or input 'thta'"),
                          (["linearize", "--fmu", str(fmu_path), "--block", "plant"],
                           "--block and --set apply to a diagram")):
        assert cli_main(argv) == 2
        assert message in capsys.readouterr().err

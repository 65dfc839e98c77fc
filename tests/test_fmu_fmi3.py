"""The FMI 3.0 variant of the AUVDiving FMU, built from the same model.c."""
from __future__ import annotations

import ctypes
import math
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

import fmpy
import fmpy.validation
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave

from blocks.auv import plant_table
from blocks.auv import plant_fmu

# the independent oracle of the FMI 2.0 tests
try:  # tests/ is on sys.path (pytest's default import mode)
    from test_fmu_build import TEST_PARAMS, f, reference_step, schedule
except ImportError:  # tests as a package
    from tests.test_fmu_build import TEST_PARAMS, f, reference_step, schedule

PARAM_NAMES = [p.name for p in plant_table.PARAMETERS]
STATES = ["z", "theta", "q"]
DERS = ["der(z)", "der(theta)", "der(q)"]


@pytest.fixture(scope="session")
def fmu3_path(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("fmu3"), fmi_version="3.0")


@pytest.fixture(scope="session")
def unzip3(fmu3_path, tmp_path_factory) -> Path:
    target = tmp_path_factory.mktemp("unzipped3")
    with zipfile.ZipFile(fmu3_path) as zf:
        zf.extractall(target)
    return target


@pytest.fixture(scope="session")
def md3(fmu3_path):
    return read_model_description(fmu3_path)


@pytest.fixture(scope="session")
def vr3(md3) -> dict[str, int]:
    return {v.name: v.valueReference for v in md3.modelVariables}


def make(cls, md3, unzip3, token=None, messages=None):
    fmu = cls(guid=token or md3.guid, unzipDirectory=str(unzip3),
              modelIdentifier=md3.coSimulation.modelIdentifier, instanceName="auv3")

    def log(env, status, category, message):
        if messages is not None:
            messages.append(message.decode())

    fmu.instantiate(logMessage=log)
    return fmu


def start(fmu, vr, values=None):
    fmu.enterInitializationMode(startTime=0.0)
    for k, v in (values or {}).items():
        fmu.setFloat64([vr[k]], [v])
    fmu.exitInitializationMode()


def run(fmu, vr, sched, t0=0.0):
    out, t = [], t0
    for H, delta, d_q in sched:
        fmu.setFloat64([vr["delta"], vr["d_q"]], [delta, d_q])
        fmu.doStep(t, H)
        t += H
        out.append(fmu.getFloat64([vr[s] for s in STATES]))
    return np.array(out)


def test_validates_and_has_the_same_variables_as_fmi2(fmu3_path, md3):
    assert fmpy.validation.validate_fmu(str(fmu3_path)) == []
    assert md3.fmiVersion == "3.0" and md3.modelExchange and md3.coSimulation
    names = set(zipfile.ZipFile(fmu3_path).namelist())
    assert "binaries/x86_64-linux/AUVDiving.so" in names and "sources/fmi3Functions.c" in names
    md2_vars = {v.name: v.vr for v in plant_fmu.variables()}
    vr = {v.name: v.valueReference for v in md3.modelVariables}
    assert vr.pop("time") == len(md2_vars) and vr == md2_vars
    for p in plant_table.PARAMETERS:
        v = next(x for x in md3.modelVariables if x.name == p.name)
        assert float(v.start) == p.default and v.unit == p.unit


def test_exports_only_fmi3_symbols(unzip3):
    so = unzip3 / "binaries" / "x86_64-linux" / "AUVDiving.so"
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True,
                         text=True, check=True).stdout
    names = [line.split()[-1] for line in out.splitlines() if line.strip()]
    assert len(names) > 60 and all(n.startswith("fmi3") for n in names)
    assert "Py" not in subprocess.run(["nm", "-D", str(so)], capture_output=True, text=True).stdout


def test_cs_matches_python_rk4(md3, unzip3, vr3):
    fmu = make(FMU3Slave, md3, unzip3)
    start(fmu, vr3, TEST_PARAMS)
    got = run(fmu, vr3, schedule())
    assert fmu.getFloat64([vr3["time"]])[0] == pytest.approx(sum(H for H, _, _ in schedule()))
    fmu.terminate()
    fmu.freeInstance()
    x, want = [TEST_PARAMS["z0"], TEST_PARAMS["theta0"], TEST_PARAMS["q0"]], []
    for H, delta, d_q in schedule():
        x = reference_step(x, H, 1e-3, delta, d_q, TEST_PARAMS)
        want.append(x)
    want = np.array(want)
    assert np.all(np.abs(got - want) <= 1e-12 * np.max(np.abs(want), axis=0))


def test_me_cvode_matches_solve_ivp(fmu3_path):
    from scipy.integrate import solve_ivp
    inputs = {"delta": 0.08, "d_q": 0.3}
    result = fmpy.simulate_fmu(str(fmu3_path), fmi_type="ModelExchange", solver="CVode",
                               relative_tolerance=1e-10, stop_time=20.0, output_interval=0.1,
                               start_values={**TEST_PARAMS, **inputs}, output=STATES)
    ref = solve_ivp(lambda _t, x: f(x, inputs["delta"], inputs["d_q"], TEST_PARAMS), (0, 20.0),
                    [TEST_PARAMS["z0"], TEST_PARAMS["theta0"], TEST_PARAMS["q0"]],
                    method="DOP853", rtol=1e-10, atol=1e-12, dense_output=True)
    got = np.column_stack([result[s] for s in STATES])
    assert np.max(np.abs(got - ref.sol(result["time"]).T)) < 1e-5


def test_directional_and_adjoint_derivatives(md3, unzip3, vr3):
    fmu = make(FMU3Model, md3, unzip3)
    start(fmu, vr3, {**TEST_PARAMS, "delta": 0.12, "d_q": -0.4})
    fmu.enterContinuousTimeMode()
    x = [2.0, 0.3, -0.2]
    fmu.setContinuousStates((ctypes.c_double * 3)(*x), 3)
    knowns = [vr3[k] for k in [*STATES, "delta", "d_q"]]
    unknowns = [vr3[u] for u in [*DERS, *STATES]]
    J = np.array([fmu.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T

    def derivatives():
        dx = (ctypes.c_double * 3)()
        fmu.getContinuousStateDerivatives(dx, 3)
        return np.array(dx[:])

    for j in range(3):
        h = 1e-6 * (1 + abs(x[j]))
        xs = list(x)
        xs[j] += h
        fmu.setContinuousStates((ctypes.c_double * 3)(*xs), 3)
        up = derivatives()
        xs[j] -= 2 * h
        fmu.setContinuousStates((ctypes.c_double * 3)(*xs), 3)
        down = derivatives()
        np.testing.assert_allclose(J[:3, j], (up - down) / (2 * h), rtol=1e-7, atol=1e-9)
    fmu.setContinuousStates((ctypes.c_double * 3)(*x), 3)
    assert np.array_equal(J[3:, :3], np.eye(3)) and not J[3:, 3:].any()
    # the adjoint is the transpose: seed^T J
    seed = [0.7, -1.3, 0.4, 2.0, 0.5, -0.1]
    adjoint = fmu.getAdjointDerivative(unknowns, knowns, seed, nSensitivity=len(knowns))
    np.testing.assert_allclose(adjoint, np.array(seed) @ J, rtol=1e-14, atol=1e-15)
    fmu.freeInstance()


def test_state_and_reset_reproduce_bitwise(md3, unzip3, vr3):
    sched = schedule()
    first, second = sched[:50], sched[50:]
    t_mid = sum(H for H, _, _ in first)
    fmu = make(FMU3Slave, md3, unzip3)
    start(fmu, vr3, TEST_PARAMS)
    full = np.vstack([run(fmu, vr3, first), run(fmu, vr3, second, t_mid)])
    fmu.reset()
    start(fmu, vr3, TEST_PARAMS)
    run(fmu, vr3, first)
    state = fmu.getFMUState()
    blob = fmu.serializeFMUState(state)
    rest = run(fmu, vr3, second, t_mid)
    assert np.array_equal(rest, full[50:])
    fmu.setFMUState(state)
    assert np.array_equal(run(fmu, vr3, second, t_mid), rest)
    fmu.freeFMUState(state)
    fmu.reset()
    start(fmu, vr3)
    restored = fmu.deserializeFMUState(blob)
    fmu.setFMUState(restored)
    assert np.array_equal(run(fmu, vr3, second, t_mid), rest)
    fmu.freeInstance()


def test_token_mismatch_and_invalid_parameters(md3, unzip3, vr3):
    messages: list[str] = []
    with pytest.raises(Exception, match="Failed to instantiate"):
        make(FMU3Slave, md3, unzip3, token="{00000000-0000-0000-0000-000000000000}",
             messages=messages)
    assert any("instantiationToken mismatch" in m for m in messages)
    messages.clear()
    fmu = make(FMU3Slave, md3, unzip3, messages=messages)
    fmu.enterInitializationMode()
    fmu.setFloat64([vr3["u0"]], [0.0])
    with pytest.raises(FMICallException):
        fmu.exitInitializationMode()
    assert any("u0 must be > 0" in m for m in messages)
    fmu.freeInstance()


@pytest.mark.skipif(shutil.which("cmake") is None, reason="fmpy compile needs cmake")
def test_fmpy_compile_rebuilds_from_build_description(fmu3_path, tmp_path):
    from fmpy.build import build_platform_binary
    work = tmp_path / "rebuild"
    with zipfile.ZipFile(fmu3_path) as zf:
        zf.extractall(work)
    (work / "binaries" / "x86_64-linux" / "AUVDiving.so").unlink()
    (tmp_path / "cmake").mkdir()
    build_platform_binary(str(work), build_dir=str(tmp_path / "cmake"))
    a = fmpy.simulate_fmu(str(fmu3_path), stop_time=2.0, start_values={"delta": 0.1})
    b = fmpy.simulate_fmu(str(work), stop_time=2.0, start_values={"delta": 0.1})
    np.testing.assert_allclose(b["z"], a["z"], rtol=1e-13, atol=1e-15)


def test_cli_fmi3(tmp_path, capsys):
    assert plant_fmu.main(["--out", str(tmp_path), "--fmi-version", "3.0"]) == 0
    path = Path(capsys.readouterr().out.strip())
    assert read_model_description(path).fmiVersion == "3.0"

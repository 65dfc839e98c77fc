"""The AUVDiving FMU: build, validate, and check it against independent oracles.

The FMU is built once per session into a temporary directory. Oracles:
a pure-Python classic RK4 of the same equations (Co-Simulation, 1e-12),
scipy's solve_ivp (Model Exchange with CVode), central finite differences
(directional derivatives), the native ``auv_plant`` block's Jacobian,
libcosim (an independent importer) and a C host with no Python at all.
"""
from __future__ import annotations

import ctypes
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import fmpy
import fmpy.model_description
import fmpy.validation
from fmpy import read_model_description
from fmpy.fmi2 import (FMU2Model, FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE,
                       fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE)
from fmpy.fmi1 import FMICallException

from blocks.auv import plant_table
from blocks.auv import plant_fmu
from fmu import package as fmu_package

PARAM_NAMES = [p.name for p in plant_table.PARAMETERS]
LINUX_X86_64 = sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64")


# ---------------------------------------------------------------- fixtures

@pytest.fixture(scope="session")
def fmu_path(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("fmu"))


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory) -> Path:
    target = tmp_path_factory.mktemp("unzipped")
    with zipfile.ZipFile(fmu_path) as zf:
        zf.extractall(target)
    return target


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def vr(md) -> dict[str, int]:
    return {v.name: v.valueReference for v in md.modelVariables}


class Log:
    """fmi2 callbacks that collect the FMU's log messages."""

    def __init__(self):
        self.messages: list[tuple[int, str, str]] = []

        def logger(env, name, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)

    def text(self) -> str:
        return "\n".join(m for _, _, m in self.messages)


def slave(md, unzipdir, cls=FMU2Slave, guid=None, log=None, name="auv"):
    fmu = cls(guid=guid or md.guid, unzipDirectory=str(unzipdir),
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate(callbacks=log.callbacks if log else None)
    return fmu


def start(fmu, vr, params=None, inputs=None, start_time=0.0):
    fmu.setupExperiment(startTime=start_time)
    fmu.enterInitializationMode()
    for name, value in {**(params or {}), **(inputs or {})}.items():
        fmu.setReal([vr[name]], [value])
    fmu.exitInitializationMode()


# ----------------------------------------------------------- the oracle

def f(x, delta, d_q, p):
    """The plant equations, written independently of model.c."""
    z, theta, q = x
    inertia = p["k_Iy"] * p["I_y"] - p["k_Mqdot"] * p["C_Mqdot"]
    return (-p["u0"] * math.sin(theta),
            q,
            (p["k_B"] * p["B_zCB"] * math.sin(theta) + p["k_Mq"] * p["C_Mq"] * p["u0"] * q
             + p["k_Mds"] * p["C_Mds"] * p["u0"] ** 2 * delta + d_q) / inertia)


def rk4_step(x, h, delta, d_q, p):
    k1 = f(x, delta, d_q, p)
    k2 = f([a + h / 2 * b for a, b in zip(x, k1)], delta, d_q, p)
    k3 = f([a + h / 2 * b for a, b in zip(x, k2)], delta, d_q, p)
    k4 = f([a + h * b for a, b in zip(x, k3)], delta, d_q, p)
    return [a + h / 6 * (b1 + 2 * b2 + 2 * b3 + b4)
            for a, b1, b2, b3, b4 in zip(x, k1, k2, k3, k4)]


def reference_step(x, H, h_int, delta, d_q, p):
    n = max(1, math.ceil(H / h_int * (1 - 1e-9)))
    for _ in range(n):
        x = rk4_step(x, H / n, delta, d_q, p)
    return x


TEST_PARAMS = {**plant_table.defaults("recomputed"), "k_B": 1.2, "k_Mq": 0.9, "k_Mds": 1.1,
               "k_Iy": 1.05, "k_Mqdot": 0.95, "u0": 1.8, "z0": 1.0, "theta0": 0.1,
               "q0": -0.05}


def schedule():
    """(H, delta, d_q) per communication step: varied step sizes and inputs."""
    steps = [0.01] * 40 + [0.0137] * 30 + [0.05] * 12 + [0.001] * 7 + [0.2] * 3
    return [(H, 0.25 * math.sin(0.3 * k), 0.4 * math.cos(0.1 * k)) for k, H in enumerate(steps)]


def run_cs(fmu, vr, sched, t0=0.0):
    out, t = [], t0
    for H, delta, d_q in sched:
        fmu.setReal([vr["delta"], vr["d_q"]], [delta, d_q])
        fmu.doStep(t, H)
        t += H
        out.append(fmu.getReal([vr["z"], vr["theta"], vr["q"]]))
    return np.array(out)


# ------------------------------------------------------------------ tests

def test_validate_fmu_reports_no_problems(fmu_path):
    assert fmpy.validation.validate_fmu(str(fmu_path)) == []


def test_archive_layout(fmu_path, unzipdir):
    names = set(zipfile.ZipFile(fmu_path).namelist())
    assert {"modelDescription.xml", "binaries/linux64/AUVDiving.so", "sources/model.c",
            "sources/fmi2Functions.c", "sources/config.h", "sources/model.h",
            "sources/cosimulation.c", "sources/cosimulation.h",
            "sources/params.h", "sources/buildDescription.xml"} <= names
    # the build description is valid FMI 3.0 build-description XML
    configs = fmpy.model_description.read_build_description(str(unzipdir), validate=True)
    assert configs[0].modelIdentifier == "AUVDiving"
    assert set(configs[0].sourceFileSets[0].sourceFiles) == {"model.c", "cosimulation.c",
                                                             "fmi2Functions.c"}
    # no temporary files left next to the FMU
    assert sorted(p.name for p in fmu_path.parent.iterdir()) == ["AUVDiving.fmu"]


def test_model_description_follows_plant_table(md, unzipdir):
    assert md.fmiVersion == "2.0"
    assert md.modelExchange and md.coSimulation
    for iface in (md.modelExchange, md.coSimulation):
        assert iface.modelIdentifier == "AUVDiving"
        assert iface.providesDirectionalDerivative
        assert iface.canGetAndSetFMUstate and iface.canSerializeFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    by_name = {v.name: v for v in md.modelVariables}
    for p in plant_table.PARAMETERS:
        v = by_name[p.name]
        assert (v.causality, v.variability, v.initial) == ("parameter", "fixed", "exact")
        assert float(v.start) == p.default and v.unit == p.unit and v.description
    assert float(by_name["h_int"].start) == 1e-3 and by_name["h_int"].unit == "s"
    assert [v.name for v in md.modelVariables if v.causality == "input"] == ["delta", "d_q"]
    assert [v.name for v in md.modelVariables if v.causality == "output"] == ["z", "theta", "q"]
    assert [d.variable.name for d in md.derivatives] == ["der(z)", "der(theta)", "der(q)"]
    units = {u.name for u in md.unitDefinitions}
    assert all(v.unit in units for v in md.modelVariables)
    # params.h (compiled into the binary) carries the same GUID and start values
    header = (unzipdir / "sources" / "params.h").read_text()
    assert f'#define INSTANTIATION_TOKEN "{md.guid}"' in header
    starts = re.search(r"#define REAL_START_VALUES \{(.*?)\}", header, re.S).group(1)
    starts = [float(value) for value in re.findall(r"^\s*(\S+), /\*", starts, re.M)]
    assert len(starts) == len(md.modelVariables)
    for v in md.modelVariables:
        assert starts[v.valueReference] == (float(v.start) if v.start is not None else 0.0)


def test_guid_is_a_content_hash(monkeypatch):
    first = plant_fmu.instantiation_token()
    assert first == plant_fmu.instantiation_token()  # reproducible
    changed = tuple(plant_table.PlantParameter(p.name, p.default + (p.name == "u0"), p.unit,
                                               p.description, p.kind)
                    for p in plant_table.PARAMETERS)
    monkeypatch.setattr(plant_table, "PARAMETERS", changed)
    assert plant_fmu.instantiation_token() != first
    assert 'start="2.5"' in plant_fmu.model_description_xml()
    assert "2.5, /* u0 */" in plant_fmu.params_header("{x}")


def test_exports_only_fmi2_symbols_and_needs_no_python(unzipdir):
    so = unzipdir / "binaries" / "linux64" / "AUVDiving.so"
    defined = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True,
                             text=True, check=True).stdout
    exported = [line.split()[-1] for line in defined.splitlines() if line.strip()]
    assert len(exported) >= 40 and all(s.startswith("fmi2") for s in exported), exported
    everything = subprocess.run(["nm", "-D", str(so)], capture_output=True, text=True,
                                check=True).stdout
    assert "Py" not in everything
    needed = subprocess.run(["readelf", "-d", str(so)], capture_output=True, text=True).stdout
    assert "libm.so" in needed and "python" not in needed.lower()


def test_cs_matches_python_rk4(md, unzipdir, vr):
    for h_int in (1e-3, 7e-4):
        params = {**TEST_PARAMS, "h_int": h_int}
        fmu = slave(md, unzipdir)
        start(fmu, vr, params)
        got = run_cs(fmu, vr, schedule())
        fmu.terminate()
        fmu.freeInstance()
        x, want = [params["z0"], params["theta0"], params["q0"]], []
        for H, delta, d_q in schedule():
            x = reference_step(x, H, h_int, delta, d_q, params)
            want.append(x)
        want = np.array(want)
        scale = np.max(np.abs(want), axis=0)
        assert np.all(np.abs(got - want) <= 1e-12 * scale), np.max(np.abs(got - want) / scale)
        assert np.ptp(want[:, 0]) > 0.1 and np.ptp(want[:, 1]) > 0.1  # it moved


def test_cs_default_parameters_dive(md, unzipdir, vr):
    fmu = slave(md, unzipdir)
    start(fmu, vr, inputs={"delta": 0.1})
    z = run_cs(fmu, vr, [(0.01, 0.1, 0.0)] * 1000)[:, 0]
    fmu.freeInstance()
    assert z[-1] > 5.0 and np.all(np.diff(z) >= 0)  # positive delta dives
    assert np.all(np.diff(z) <= 1.5 * 0.01 + 1e-12)  # |z'| <= u0


def test_me_cvode_matches_solve_ivp(fmu_path):
    from scipy.integrate import solve_ivp
    params = {**TEST_PARAMS}
    inputs = {"delta": 0.08, "d_q": 0.3}
    t_end = 20.0
    result = fmpy.simulate_fmu(str(fmu_path), fmi_type="ModelExchange", solver="CVode",
                               relative_tolerance=1e-10, stop_time=t_end, output_interval=0.1,
                               start_values={**params, **inputs}, output=["z", "theta", "q"])
    t = result["time"]
    ref = solve_ivp(lambda _t, x: f(x, inputs["delta"], inputs["d_q"], params), (0.0, t_end),
                    [params["z0"], params["theta0"], params["q0"]], method="DOP853",
                    rtol=1e-10, atol=1e-12, t_eval=t, dense_output=True)
    want = ref.sol(t).T
    got = np.column_stack([result["z"], result["theta"], result["q"]])
    assert np.max(np.abs(got - want)) < 1e-5
    assert abs(want[-1, 0] - params["z0"]) > 1.0


def _me_instance(md, unzipdir, vr, params, x, inputs):
    fmu = FMU2Model(guid=md.guid, unzipDirectory=str(unzipdir),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    fmu.instantiate()
    start(fmu, vr, params, inputs)
    fmu.enterContinuousTimeMode()
    fmu.setContinuousStates((ctypes.c_double * 3)(*x), 3)
    return fmu


def _derivatives(fmu):
    dx = (ctypes.c_double * 3)()
    fmu.getDerivatives(dx, 3)
    return np.array(dx[:])


def _jacobian(fmu, vr, unknowns, knowns):
    return np.array([[fmu.getDirectionalDerivative([vr[u]], [vr[k]], [1.0])[0] for k in knowns]
                     for u in unknowns])


DERS = ["der(z)", "der(theta)", "der(q)"]
STATES = ["z", "theta", "q"]


def test_directional_derivatives_match_finite_differences(md, unzipdir, vr):
    x = [2.0, 0.3, -0.2]
    inputs = {"delta": 0.12, "d_q": -0.4}
    fmu = _me_instance(md, unzipdir, vr, TEST_PARAMS, x, inputs)
    A = _jacobian(fmu, vr, DERS, STATES)
    B = _jacobian(fmu, vr, DERS, ["delta", "d_q"])
    C = _jacobian(fmu, vr, STATES, STATES)
    D = _jacobian(fmu, vr, STATES, ["delta", "d_q"])
    # a combined seed gives the same as the sum of the columns
    seed = [0.3, -1.1, 2.0]
    combo = fmu.getDirectionalDerivative([vr[d] for d in DERS], [vr[s] for s in STATES], seed)
    assert np.allclose(combo, A @ seed, rtol=1e-14, atol=1e-15)

    def central(set_value, value):
        h = 1e-6 * (1 + abs(value))
        set_value(value + h)
        up = _derivatives(fmu), np.array(fmu.getReal([vr[s] for s in STATES]))
        set_value(value - h)
        down = _derivatives(fmu), np.array(fmu.getReal([vr[s] for s in STATES]))
        set_value(value)
        return (up[0] - down[0]) / (2 * h), (up[1] - down[1]) / (2 * h)

    for j in range(3):
        def set_state(v, j=j):
            xs = list(x)
            xs[j] = v
            fmu.setContinuousStates((ctypes.c_double * 3)(*xs), 3)
        dder, dout = central(set_state, x[j])
        np.testing.assert_allclose(A[:, j], dder, rtol=1e-7, atol=1e-9)
        np.testing.assert_allclose(C[:, j], dout, rtol=1e-7, atol=1e-9)
    for j, name in enumerate(["delta", "d_q"]):
        dder, dout = central(lambda v, name=name: fmu.setReal([vr[name]], [v]), inputs[name])
        np.testing.assert_allclose(B[:, j], dder, rtol=1e-7, atol=1e-9)
        np.testing.assert_allclose(D[:, j], dout, atol=1e-12)
    assert np.array_equal(C, np.eye(3)) and np.array_equal(D, np.zeros((3, 2)))
    fmu.freeInstance()

    # the native auv_plant block has the same linearisation
    from blocks.auv.plant import AUVPlant
    native = AUVPlant("plant", coefficients="recomputed",
                      **{k: v for k, v in TEST_PARAMS.items() if k in PARAM_NAMES})
    An, Bn, Cn, Dn = native.jacobian(0.0, x, [inputs["delta"], inputs["d_q"]])
    np.testing.assert_allclose(A, An, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(B, Bn, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(C, Cn[:3], atol=0)


def test_directional_derivatives_wrt_parameters_in_initialization_mode(md, unzipdir, vr):
    params = {**TEST_PARAMS, "theta0": 0.4, "q0": 0.25}
    inputs = {"delta": 0.1, "d_q": 0.2}
    fmu = FMU2Model(guid=md.guid, unzipDirectory=str(unzipdir),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="init")
    fmu.instantiate()
    fmu.setupExperiment()
    fmu.enterInitializationMode()
    values = {**params, **inputs}
    for k, v in values.items():
        fmu.setReal([vr[k]], [v])
    knowns = [*PARAM_NAMES, "delta", "d_q"]
    unknowns = [*STATES, *DERS]
    J = _jacobian(fmu, vr, unknowns, knowns)
    for j, name in enumerate(knowns):
        h = 1e-6 * (1 + abs(values[name]))
        rows = []
        for v in (values[name] + h, values[name] - h):
            fmu.setReal([vr[name]], [v])
            rows.append(np.array(fmu.getReal([vr[u] for u in unknowns])))
        fmu.setReal([vr[name]], [values[name]])
        np.testing.assert_allclose(J[:, j], (rows[0] - rows[1]) / (2 * h), rtol=1e-6, atol=1e-9,
                                   err_msg=name)
    # the declared InitialUnknowns dependencies are exactly the non-zeros
    declared = {u.variable.name: {d.name for d in u.dependencies} for u in md.initialUnknowns}
    for i, name in enumerate(unknowns):
        assert declared[name] == {k for j, k in enumerate(knowns) if J[i, j] != 0.0}, name
    fmu.freeInstance()


def test_declared_derivative_and_output_dependencies_match_jacobian(md, unzipdir, vr):
    fmu = _me_instance(md, unzipdir, vr, TEST_PARAMS, [1.0, 0.2, 0.1], {"delta": 0.1, "d_q": 0.1})
    knowns = [*STATES, "delta", "d_q"]
    for unknowns, structure in ((DERS, md.derivatives), (STATES, md.outputs)):
        J = _jacobian(fmu, vr, unknowns, knowns)
        declared = {u.variable.name: {d.name for d in u.dependencies} for u in structure}
        for i, name in enumerate(unknowns):
            assert declared[name] == {k for j, k in enumerate(knowns) if J[i, j] != 0.0}, name
    fmu.freeInstance()


def test_cs_directional_derivatives(md, unzipdir, vr):
    fmu = slave(md, unzipdir)
    start(fmu, vr, TEST_PARAMS, {"delta": 0.1})
    run_cs(fmu, vr, schedule()[:10])
    p = TEST_PARAMS
    inertia = p["k_Iy"] * p["I_y"] - p["k_Mqdot"] * p["C_Mqdot"]
    assert fmu.getDirectionalDerivative([vr["der(q)"]], [vr["delta"]], [1.0])[0] == \
        pytest.approx(p["k_Mds"] * p["C_Mds"] * p["u0"] ** 2 / inertia, rel=1e-14)
    # outputs have no direct feedthrough
    assert fmu.getDirectionalDerivative([vr["z"], vr["theta"], vr["q"]],
                                        [vr["delta"], vr["d_q"]], [1.0, 1.0]) == [0.0, 0.0, 0.0]
    fmu.freeInstance()


def test_reset_restores_start_values_and_reproduces_bitwise(md, unzipdir, vr):
    fresh = slave(md, unzipdir, name="fresh")
    start(fresh, vr)
    want = run_cs(fresh, vr, schedule())
    fresh.freeInstance()

    fmu = slave(md, unzipdir)
    start(fmu, vr, TEST_PARAMS)
    changed = run_cs(fmu, vr, schedule())
    assert not np.array_equal(changed, want)
    fmu.terminate()
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    assert fmu.getReal([vr[n] for n in PARAM_NAMES]) == [p.default for p in plant_table.PARAMETERS]
    assert fmu.getReal([vr["h_int"], vr["delta"], vr["d_q"]]) == [1e-3, 0.0, 0.0]
    fmu.exitInitializationMode()
    assert np.array_equal(run_cs(fmu, vr, schedule()), want)
    # and a reset without terminate (mid-run), then a run with the test parameters
    fmu.reset()
    start(fmu, vr, TEST_PARAMS)
    assert np.array_equal(run_cs(fmu, vr, schedule()), changed)
    fmu.freeInstance()


def test_fmu_state_get_set_and_serialize_reproduce_bitwise(md, unzipdir, vr):
    sched = schedule()
    first, second = sched[:50], sched[50:]
    fmu = slave(md, unzipdir)
    start(fmu, vr, TEST_PARAMS)
    run_cs(fmu, vr, first)
    t_mid = sum(H for H, _, _ in first)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    want = run_cs(fmu, vr, second, t0=t_mid)
    fmu.setFMUstate(state)
    assert np.array_equal(run_cs(fmu, vr, second, t0=t_mid), want)
    fmu.freeFMUstate(state)
    fmu.freeInstance()

    # a new instance (default parameters) restored from the serialized bytes
    other = slave(md, unzipdir, name="other")
    start(other, vr)
    restored = other.deSerializeFMUstate(blob)
    other.setFMUstate(restored)
    other.freeFMUstate(restored)
    assert other.getReal([vr["u0"]]) == [TEST_PARAMS["u0"]]
    assert np.array_equal(run_cs(other, vr, second, t0=t_mid), want)
    # garbage is rejected
    log = Log()
    bad = slave(md, unzipdir, log=log, name="bad")
    with pytest.raises(FMICallException):
        bad.deSerializeFMUstate(b"\0" * len(blob))
    assert "not a serialized state" in log.text()
    other.freeInstance()
    bad.freeInstance()


def test_guid_mismatch_is_refused_with_a_message(md, unzipdir):
    log = Log()
    with pytest.raises(Exception, match="Failed to instantiate"):
        slave(md, unzipdir, guid="{00000000-0000-0000-0000-000000000000}", log=log)
    assert "GUID mismatch" in log.text() and md.guid in log.text()


@pytest.mark.parametrize("params, message", [
    ({"u0": 0.0}, "u0 must be > 0"),
    ({"u0": -1.5}, "u0 must be > 0"),
    ({"k_Iy": 0.0, "k_Mqdot": 0.0}, "effective pitch inertia"),
    ({"I_y": -18.4665}, "effective pitch inertia"),
    ({"h_int": 0.0}, "h_int must be > 0"),
])
def test_invalid_parameters_give_fmi2error(md, unzipdir, vr, params, message):
    log = Log()
    fmu = slave(md, unzipdir, log=log)
    fmu.setupExperiment()
    fmu.enterInitializationMode()
    for k, v in params.items():
        fmu.setReal([vr[k]], [v])
    with pytest.raises(FMICallException, match="fmi2ExitInitializationMode"):
        fmu.exitInitializationMode()
    assert message in log.text()
    assert all(status == 3 for status, _, _ in log.messages)
    fmu.freeInstance()


def test_illegal_calls_are_errors_not_crashes(md, unzipdir, vr):
    log = Log()
    fmu = slave(md, unzipdir, log=log)
    start(fmu, vr)
    with pytest.raises(FMICallException):
        fmu.setReal([vr["u0"]], [2.0])  # fixed parameter after initialization
    assert "can only be set" in log.text()
    fmu.reset()
    start(fmu, vr)
    with pytest.raises(FMICallException):
        fmu.doStep(5.0, 0.1)  # wrong communication point
    fmu.reset()
    start(fmu, vr)
    with pytest.raises(FMICallException):
        fmu.getReal([999])
    fmu.freeInstance()


@pytest.mark.skipif(not LINUX_X86_64, reason="libcosimpy (test extras) is installed on "
                    "Linux x86_64 only")
def test_libcosim_runs_the_fmu(fmu_path, vr):
    # a real import: on Linux x86_64 libcosimpy is in the test extras, so a
    # missing install fails here instead of skipping
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    step_ns = 10_000_000  # libcosim's times are integer nanoseconds: 10 ms
    execution = CosimExecution.from_step_size(step_size=step_ns)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="auv"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    names = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    assert names["z"] == vr["z"] and names["delta"] == vr["delta"]
    for name, value in {"delta": 0.1, "z0": 1.0, "u0": 1.6}.items():
        assert execution.real_initial_value(index, vr[name], value)
    assert execution.simulate_until(target_time=5 * 10 ** 9)
    got = observer.last_real_values(index, [vr["z"], vr["theta"], vr["q"]])
    p = {**plant_table.defaults(), "u0": 1.6}
    x = [1.0, 0.0, 0.0]
    for _ in range(500):
        x = reference_step(x, 0.01, 1e-3, 0.1, 0.0, p)
    np.testing.assert_allclose(got, x, rtol=1e-10)


HOST_C = r"""
/* A minimal FMI 2.0 co-simulation master: no Python anywhere. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include "fmi2FunctionTypes.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    printf("LOG %s %d %s: %s\n", name, (int)status, category, message);
}

#define LOAD(f) f##TYPE *f = (f##TYPE *)dlsym(lib, #f); \
    if (!f) { fprintf(stderr, "missing %s\n", #f); return 2; }

int main(int argc, char **argv) {
    void *lib;
    fmi2Component c;
    fmi2CallbackFunctions withLog = {logger, calloc, free, NULL, NULL};
    fmi2CallbackFunctions noLog = {NULL, calloc, free, NULL, NULL};
    const fmi2ValueReference vrDelta = @VR_DELTA@, vrOut[3] = {@VR_Z@, @VR_THETA@, @VR_Q@};
    const fmi2ValueReference vrU0 = @VR_U0@;
    fmi2Real delta = 0.1, out[3], bad = -1.0, t = 0.0;
    int k;
    if (argc != 3) return 2;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    {
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2Terminate) LOAD(fmi2FreeInstance)

    /* a GUID mismatch returns NULL, whatever the callbacks */
    printf("mismatch %s\n", fmi2Instantiate("a", fmi2CoSimulation, "{wrong}", "", &withLog,
                                            fmi2False, fmi2False) ? "instance" : "NULL");
    printf("mismatch-nolog %s\n", fmi2Instantiate("b", fmi2CoSimulation, "{wrong}", "", &noLog,
                                                  fmi2False, fmi2False) ? "instance" : "NULL");
    printf("mismatch-nocallbacks %s\n", fmi2Instantiate("c", fmi2CoSimulation, "{wrong}", "",
                                                        NULL, fmi2False, fmi2True) ? "instance" : "NULL");

    /* a run with a NULL logger */
    c = fmi2Instantiate("host", fmi2CoSimulation, argv[2], "", &noLog, fmi2False, fmi2True);
    if (!c) return 3;
    if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return 4;
    if (fmi2EnterInitializationMode(c) != fmi2OK) return 4;
    if (fmi2SetReal(c, &vrDelta, 1, &delta) != fmi2OK) return 4;
    if (fmi2ExitInitializationMode(c) != fmi2OK) return 4;
    for (k = 1; k <= 1000; k++) {
        if (fmi2DoStep(c, t, 0.01, fmi2True) != fmi2OK) return 5;
        t = k * 0.01;
        if (k % 250 == 0) {
            fmi2GetReal(c, vrOut, 3, out);
            printf("t %.17g z %.17g theta %.17g q %.17g\n", t, out[0], out[1], out[2]);
        }
    }
    fmi2Terminate(c);
    fmi2FreeInstance(c);

    /* an error (u0 < 0) with no callbacks at all, and one with a logger */
    c = fmi2Instantiate("quiet", fmi2CoSimulation, argv[2], "", NULL, fmi2False, fmi2True);
    fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    fmi2EnterInitializationMode(c);
    fmi2SetReal(c, &vrU0, 1, &bad);
    printf("invalid-nocallbacks status %d\n", (int)fmi2ExitInitializationMode(c));
    fmi2FreeInstance(c);
    c = fmi2Instantiate("loud", fmi2CoSimulation, argv[2], "", &withLog, fmi2False, fmi2False);
    fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    fmi2EnterInitializationMode(c);
    fmi2SetReal(c, &vrU0, 1, &bad);
    printf("invalid-logged status %d\n", (int)fmi2ExitInitializationMode(c));
    fmi2FreeInstance(c);
    }
    dlclose(lib);
    printf("done\n");
    return 0;
}
"""


def test_c_host_runs_the_fmu_without_python(unzipdir, md, vr, tmp_path):
    source = HOST_C
    for key, name in (("DELTA", "delta"), ("Z", "z"), ("THETA", "theta"), ("Q", "q"), ("U0", "u0")):
        source = source.replace(f"@VR_{key}@", str(vr[name]))
    (tmp_path / "host.c").write_text(source)
    exe = tmp_path / "host"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-o", str(exe),
                    str(tmp_path / "host.c"), f"-I{fmu_package.fmi_headers_dir()}", "-ldl"],
                   check=True, capture_output=True, text=True)
    so = unzipdir / "binaries" / "linux64" / "AUVDiving.so"
    run = subprocess.run([str(exe), str(so), md.guid], capture_output=True, text=True,
                         timeout=30, env={"PATH": "/usr/bin:/bin"})
    assert run.returncode == 0, run.stdout + run.stderr
    out = run.stdout
    assert "mismatch NULL\nmismatch-nolog NULL\nmismatch-nocallbacks NULL\n" in out
    assert "LOG a 3 logStatusError: fmi2Instantiate: GUID mismatch" in out
    assert "invalid-nocallbacks status 3" in out and "invalid-logged status 3" in out
    assert "LOG loud 3 logStatusError: invalid parameters: forward speed u0 must be > 0" in out
    assert out.rstrip().endswith("done")
    rows = [list(map(float, line.split()[1::2])) for line in out.splitlines()
            if line.startswith("t ")]
    assert [r[0] for r in rows] == [2.5, 5.0, 7.5, 10.0]
    x, p = [0.0, 0.0, 0.0], plant_table.defaults()
    for k in range(1, 1001):
        x = reference_step(x, 0.01, 1e-3, 0.1, 0.0, p)
        if k == 1000:
            np.testing.assert_allclose(rows[-1][1:], x, rtol=1e-12)
    assert 5.0 < rows[-1][1] < 1.5 * 10  # plausible: dived, no faster than u0


@pytest.mark.skipif(shutil.which("cmake") is None, reason="fmpy compile needs cmake")
def test_fmpy_compile_rebuilds_from_sources(fmu_path, tmp_path, vr):
    from fmpy.build import build_platform_binary
    work = tmp_path / "rebuild"
    with zipfile.ZipFile(fmu_path) as zf:
        zf.extractall(work)
    (work / "binaries" / "linux64" / "AUVDiving.so").unlink()
    (tmp_path / "cmake").mkdir()
    build_platform_binary(str(work), build_dir=str(tmp_path / "cmake"))
    assert (work / "binaries" / "linux64" / "AUVDiving.so").exists()
    a = fmpy.simulate_fmu(str(fmu_path), stop_time=2.0, output_interval=0.1,
                          start_values={"delta": 0.1})
    b = fmpy.simulate_fmu(str(work), stop_time=2.0, output_interval=0.1,
                          start_values={"delta": 0.1})
    np.testing.assert_allclose(b["z"], a["z"], rtol=1e-13, atol=1e-15)


def test_cli_builds_and_reports_compiler_failures(tmp_path, capsys, monkeypatch):
    assert plant_fmu.main(["--out", str(tmp_path / "a")]) == 0
    printed = capsys.readouterr().out.strip()
    assert printed == str(tmp_path / "a" / "AUVDiving.fmu") and Path(printed).is_file()
    assert plant_fmu.main(["build", "--out", str(tmp_path / "b" / "x.fmu")]) == 0
    assert (tmp_path / "b" / "x.fmu").is_file()
    capsys.readouterr()

    monkeypatch.setenv("CC", "false")  # a compiler that always fails
    assert plant_fmu.main(["--out", str(tmp_path / "c")]) == 1
    err = capsys.readouterr().err
    assert "error: false failed" in err and "Traceback" not in err
    assert not (tmp_path / "c" / "AUVDiving.fmu").exists()
    assert not (tmp_path / "c").exists()  # nothing half-written, not even the folder
    monkeypatch.setenv("CC", "no-such-compiler-here")
    assert plant_fmu.main(["--out", str(tmp_path / "c")]) == 1
    assert "not found" in capsys.readouterr().err
    monkeypatch.delenv("CC")
    assert plant_fmu.main(["--fmi-version", "1.0"]) == 2  # argparse's usage error


def test_rebuild_replaces_atomically_and_reproducibly(tmp_path):
    first = plant_fmu.build_fmu(tmp_path)
    a = zipfile.ZipFile(first).read("modelDescription.xml")
    inode = os.stat(first).st_ino
    second = plant_fmu.build_fmu(tmp_path / "AUVDiving.fmu")
    assert second == first and os.stat(second).st_ino != inode  # replaced, not rewritten
    assert zipfile.ZipFile(second).read("modelDescription.xml") == a
    assert sorted(p.name for p in tmp_path.iterdir()) == ["AUVDiving.fmu"]

"""FMUs on the C backend: a Co-Simulation FMU stepped from the generated C.

References: the same diagram on the Python backend (which drives the FMU
through fmpy's ctypes functions, tested against independent references in
test_fmu_block.py and test_fmu_import.py), and the native ``auv_plant``
dive on the C backend (the shipped FMU diagram reproduces it to rounding).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import blocks  # noqa: F401  (registers the block types)
from blocks.app.runner import c_callback_notes
from blocks.auv import plant_fmu
from blocks.batch.variants import build_chunk
from blocks.core import Simulator
from blocks.core.errors import SimulationError
from blocks.core.load.loader import load

REPO = Path(__file__).resolve().parents[1]
FMU_DIVE = REPO / "diagrams" / "anfsmc_dive_5m_fmu.yaml"


pytestmark = pytest.mark.usefixtures("private_c_cache")


@pytest.fixture(scope="module")
def plant2(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("c2") / "AUVDiving.fmu")


@pytest.fixture(scope="module")
def plant3(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("c3") / "AUVDiving.fmu",
                               fmi_version="3.0")


def run(diagram, backend, t_end=2.0, lanes=None, dt=0.001, log_every=10):
    sim = Simulator(diagram, dt, t_end, "rk4", log_every=log_every, lanes=lanes,
                    backend=backend)
    return sim.run(), sim


def through_fmpy(diagram, monkeypatch, **kw):
    """The Python backend calling the FMU through fmpy's ctypes functions (no C driver)."""
    with monkeypatch.context() as mp:
        mp.setenv("DIVESIM_FMU_C", "0")
        return run(diagram, "python", **kw)[0]


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_fmu_dive_on_c_equals_the_python_backend_bit_for_bit(version, plant2, plant3,
                                                              monkeypatch):
    fmu = plant2 if version == "2.0" else plant3
    df = load(FMU_DIVE, [f"plant.path={fmu}"])
    ref = through_fmpy(df.diagram, monkeypatch)
    py, _ = run(df.diagram, "python")  # one call per step through fmu.c_driver
    c, sim = run(df.diagram, "c")
    for name in ref.names:
        np.testing.assert_array_equal(py[name], ref[name], err_msg=name)
    assert sim.c_python_only == {}  # no callback: the FMU is stepped from C
    assert c.names == py.names
    for name in py.names:  # the same calls with the same values: the same bits
        np.testing.assert_array_equal(c[name], py[name], err_msg=name)
    assert c["plant.z"][-1] > 0.5  # it dives
    # and it reproduces the native plant's C loop to rounding (the diagram's claim)
    native, _ = run(load(REPO / "diagrams" / "anfsmc_dive_5m.yaml").diagram, "c")
    for port in ("z", "theta", "q"):
        np.testing.assert_allclose(c[f"plant.{port}"], native[f"plant.{port}"],
                                   rtol=0, atol=1e-12)
    # a second run resets the FMU instances (initialize) and reuses the compiled loop
    again, _ = run(df.diagram, "c")
    np.testing.assert_array_equal(again["plant.z"], c["plant.z"])


def open_loop(tmp_path, fmu, delta=0.1, starts="{}") -> Path:
    path = tmp_path / "open_loop.yaml"
    path.write_text(
        "blocks:\n"
        f"  big: {{type: constant, value: {delta}}}\n"
        "  delta: {type: gain, k: 10}\n"
        "  dq: {type: constant, value: 0.0}\n"
        f"  plant: {{type: fmu, path: '{fmu}', step: 0.01, start_values: {starts}}}\n"
        "wires:\n  - big.y -> delta.u\n  - delta.y -> plant.delta\n  - dq.y -> plant.d_q\n"
        "simulation: {t_end: 1.0, dt: 0.005}\n")
    return path


def test_batch_with_an_fmu_on_c_each_lane_equals_its_single_run(tmp_path, plant2, monkeypatch):
    path = open_loop(tmp_path, plant2)
    df = load(path)
    deltas = np.array([-0.02, 0.005, 0.03])
    diagram = build_chunk(df.data, df.path, {"big.value": deltas})
    batch, sim = run(diagram, "c", t_end=1.0, lanes=3, dt=0.005, log_every=1)
    assert sim.c_python_only == {}
    assert batch["plant.z"].shape == (3, batch.t.size)
    for lane, d in enumerate(deltas):
        single, _ = run(load(path, [f"big.value={d}"]).diagram, "c", t_end=1.0, dt=0.005,
                        log_every=1)
        python = through_fmpy(load(path, [f"big.value={d}"]).diagram, monkeypatch, t_end=1.0,
                              dt=0.005, log_every=1)
        for port in ("z", "theta", "q"):
            np.testing.assert_array_equal(batch[f"plant.{port}"][lane], single[f"plant.{port}"])
            np.testing.assert_array_equal(single[f"plant.{port}"], python[f"plant.{port}"])
    assert np.ptp(batch["plant.z"][:, -1]) > 1e-3  # the variants differ
    # held between the 10 ms communication points, as on the Python backend
    z = batch["plant.z"][1]
    assert np.all(z[:2] == z[0]) and z[2] != z[1]


def failures(diagram, lanes=None):
    messages = []
    for backend, driver in (("python", "0"), ("python", "1"), ("c", "1")):
        with pytest.MonkeyPatch.context() as mp, pytest.raises(SimulationError) as err:
            mp.setenv("DIVESIM_FMU_C", driver)
            run(diagram, backend, t_end=1.0, dt=0.005, lanes=lanes)
        messages.append(str(err.value))
    # the C driver says what the calls through fmpy say
    assert messages[0] == messages[1] == messages[2], messages
    return messages[2]


def test_a_failing_doStep_is_named_as_on_the_python_backend(tmp_path, plant2):
    # a pitch damping of 1e6 makes the FMU's own RK4 blow up: fmi2DoStep fails
    df = load(open_loop(tmp_path, plant2, starts="{C_Mq: 1e6}"))
    msg = failures(df.diagram)
    assert msg.startswith("block 'plant' (fmu '") and "doStep at t = 0.05 s (step 0.01 s)" in msg
    assert "the state became non-finite" in msg  # the FMU's own message


def test_a_failing_input_of_one_lane_is_named(tmp_path, plant2):
    df = load(open_loop(tmp_path, plant2))
    # 10 * 1e308 is inf: the FMU refuses it (fmi2SetReal) in variant 1
    diagram = build_chunk(df.data, df.path, {"big.value": np.array([0.01, 1e308])})
    msg = failures(diagram, lanes=2)
    assert "block 'plant'" in msg and "variant 1: fmi2SetReal at t = 0 s" in msg
    assert "not finite" in msg


def test_the_python_callback_is_the_announced_fallback(tmp_path, plant2, monkeypatch):
    df = load(open_loop(tmp_path, plant2))
    c, _ = run(df.diagram, "c", t_end=1.0, dt=0.005)
    monkeypatch.setenv("DIVESIM_FMU_C", "0")
    fallback, sim = run(df.diagram, "c", t_end=1.0, dt=0.005)
    assert set(sim.c_python_only) == {"plant"}
    assert "DIVESIM_FMU_C=0" in sim.c_python_only["plant"]
    notes = c_callback_notes(sim)
    assert len(notes) == 1 and "block 'plant' (fmu)" in notes[0] and "calls it back" in notes[0]
    np.testing.assert_array_equal(fallback["plant.z"], c["plant.z"])
    # the same simulator, asked again with and without the C step, follows the setting
    sim = Simulator(df.diagram, 0.005, 1.0, "rk4", backend="c")
    first = sim.run()
    assert set(sim.c_python_only) == {"plant"}
    monkeypatch.setenv("DIVESIM_FMU_C", "1")
    second = sim.run()
    assert sim.c_python_only == {}
    np.testing.assert_array_equal(first["plant.z"], second["plant.z"])


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_model_exchange_from_c_equals_the_python_backend(version, plant2, plant3, monkeypatch):
    fmu = plant2 if version == "2.0" else plant3
    df = load(FMU_DIVE, [f"plant.path={fmu}", "plant.interface=model-exchange",
                         "plant.start_values="])
    ref = through_fmpy(df.diagram, monkeypatch, t_end=1.0)
    c, sim = run(df.diagram, "c", t_end=1.0)
    assert sim.c_python_only == {}  # setTime, states, derivatives ... called from C
    for name in ref.names:
        np.testing.assert_array_equal(c[name], ref[name], err_msg=name)
    native, _ = run(load(REPO / "diagrams" / "anfsmc_dive_5m.yaml").diagram, "c", t_end=1.0)
    np.testing.assert_allclose(c["plant.z"], native["plant.z"], rtol=0, atol=1e-12)


def test_model_exchange_batch_from_c(tmp_path, plant2, monkeypatch):
    path = open_loop(tmp_path, plant2)
    text = path.read_text().replace("step: 0.01, start_values: {}",
                                    "interface: model-exchange")
    path.write_text(text)
    df = load(path)
    deltas = np.array([-0.02, 0.03])
    batch, sim = run(build_chunk(df.data, df.path, {"big.value": deltas}), "c", t_end=1.0,
                     lanes=2, dt=0.005, log_every=1)
    assert sim.c_python_only == {}
    for lane, d in enumerate(deltas):
        ref = through_fmpy(load(path, [f"big.value={d}"]).diagram, monkeypatch, t_end=1.0,
                           dt=0.005, log_every=1)
        np.testing.assert_array_equal(batch["plant.z"][lane], ref["plant.z"])


def test_an_fmu_with_integer_and_boolean_ports_is_called_back(tmp_path_factory):
    from test_fmu_import import TYPE_STARTS, compile_fmu, types_diagram

    from fmu.block import FmuBlock
    fmu = compile_fmu(tmp_path_factory.mktemp("types"), "modelDescription.xml", "types.c",
                      "linux64", "types")
    block = FmuBlock("f", path=str(fmu), interface="co-simulation", start_values=TYPE_STARTS)
    d = types_diagram(block)
    py, _ = run(d, "python", t_end=1.0, dt=0.01, log_every=1)
    c, sim = run(d, "c", t_end=1.0, dt=0.01, log_every=1)
    assert "Integer" in sim.c_python_only["f"] and "only Real" in sim.c_python_only["f"]
    for name in py.names:
        np.testing.assert_array_equal(c[name], py[name], err_msg=name)

    # and in Model Exchange (its time events alone would not keep it in Python)
    block = FmuBlock("f", path=str(fmu), interface="model-exchange", start_values=TYPE_STARTS)
    _, sim = run(types_diagram(block), "c", t_end=0.5, dt=0.01)
    assert "only Real" in sim.c_python_only["f"]

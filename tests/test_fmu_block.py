"""The ``fmu`` block: the AUVDiving FMU as a discrete block in a divesim diagram."""
from __future__ import annotations

import math
import re
import zipfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import blocks  # noqa: F401  (registers the standard block types)
from blocks.auv import plant_table
from blocks.core import Diagram, simulate
from blocks.core.errors import DiagramError, SimulationError, UserError
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator
from blocks.auv import plant_fmu
from fmu.block import FmuBlock
from fmu.start_values import parse_start_values

DIAGRAMS = Path(__file__).resolve().parents[1] / "diagrams"


@pytest.fixture(scope="session")
def fmu_path(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("fmu_block"))


def context(dt=0.01, t_end=1.0, lanes=None):
    return SimpleNamespace(dt=dt, t_end=t_end, seed=0, block_name="plant", lanes=lanes)


def rk4_reference(x, H, h_int, delta, d_q, p, steps):
    """Independent classic RK4 of the plant (n = ceil(H/h_int) substeps per step)."""
    def f(x):
        z, theta, q = x
        J = p["k_Iy"] * p["I_y"] - p["k_Mqdot"] * p["C_Mqdot"]
        return (-p["u0"] * math.sin(theta), q,
                (p["k_B"] * p["B_zCB"] * math.sin(theta) + p["k_Mq"] * p["C_Mq"] * p["u0"] * q
                 + p["k_Mds"] * p["C_Mds"] * p["u0"] ** 2 * delta + d_q) / J)
    n = max(1, math.ceil(H / h_int * (1 - 1e-9)))
    h = H / n
    out = []
    for _ in range(steps):
        for _ in range(n):
            k1 = f(x)
            k2 = f([a + h / 2 * b for a, b in zip(x, k1)])
            k3 = f([a + h / 2 * b for a, b in zip(x, k2)])
            k4 = f([a + h * b for a, b in zip(x, k3)])
            x = [a + h / 6 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(x, k1, k2, k3, k4)]
        out.append(x)
    return out


def test_ports_follow_the_model_description(fmu_path):
    block = FmuBlock("plant", path=str(fmu_path), step=0.01)
    assert [p.name for p in block.inputs] == ["delta", "d_q"]
    assert [p.name for p in block.outputs] == ["z", "theta", "q"]
    assert [p.unit for p in block.outputs] == ["m", "rad", "rad/s"]
    assert block.feedthrough_inputs() == set()
    assert block.is_discrete and block.discrete.period == 0.01


def test_methods_match_rk4_reference_and_reinitialize(fmu_path):
    block = FmuBlock("plant", path=str(fmu_path), step=0.02,
                     start_values="z0=1.5, theta0=0.1, u0=1.8, h_int=5e-4")
    p = {**plant_table.defaults(), "u0": 1.8}
    want = rk4_reference([1.5, 0.1, 0.0], 0.02, 5e-4, 0.1, 0.3, p, 50)
    runs = []
    for _ in range(2):  # the second initialize resets the FMU
        block.initialize(context(dt=0.01, t_end=1.0))
        x = block.discrete.initial
        assert x == (1.5, 0.1, 0.0)
        got = []
        for k in range(50):
            assert block.output(k * 0.02, x, (0.1, 0.3)) == tuple(x)  # held, no feedthrough
            x = block.update(k * 0.02, x, (0.1, 0.3))
            got.append(x)
        runs.append(np.array(got))
    np.testing.assert_allclose(runs[0], want, rtol=1e-12, atol=1e-15)
    assert np.array_equal(runs[0], runs[1])
    block.close()


def test_start_values_parsing():
    assert parse_start_values("u0=1.8, h_int = 5e-4; z0=pi/2") == \
        {"u0": 1.8, "h_int": 5e-4, "z0": math.pi / 2}
    assert parse_start_values("") == {} and parse_start_values({"a": 1}) == {"a": 1}
    with pytest.raises(ValueError, match="name=value"):
        parse_start_values("u0")


def test_start_values_as_a_mapping(fmu_path):
    block = FmuBlock("plant", path=str(fmu_path), start_values={"z0": 2.0, "q0": 0.01})
    block.initialize(context())
    assert block.discrete.initial == (2.0, 0.0, 0.01)


def test_fmu_in_the_loop_matches_the_native_plant(fmu_path, tmp_path):
    """The 5 m PID dive with the FMU instead of auv_plant: same closed loop up to
    the one-step input delay of co-simulation (O(dt))."""
    native = load(DIAGRAMS / "pid_dive_5m.yaml")
    text = (DIAGRAMS / "pid_dive_5m.yaml").read_text()
    text, n = re.subn(r"plant:\s*\{type: auv_plant[^}]*\}", f"plant: {{type: fmu, path: '{fmu_path}'}}",
                      text)
    assert n == 1
    (tmp_path / "fmu_dive.yaml").write_text(text)
    with_fmu = load(tmp_path / "fmu_dive.yaml")
    a = simulate(native.diagram, t_end=20.0, dt=0.001)
    b = simulate(with_fmu.diagram, t_end=20.0, dt=0.001)
    assert a["plant.z"][-1] > 4.9
    for port in ("z", "theta", "q"):
        assert np.max(np.abs(a[f"plant.{port}"] - b[f"plant.{port}"])) < 2e-3, port
    # a second run of the same diagram reproduces exactly (initialize resets the FMU)
    c = simulate(with_fmu.diagram, t_end=20.0, dt=0.001)
    assert np.array_equal(b["plant.z"], c["plant.z"])


def test_step_is_a_multiple_of_dt(fmu_path):
    d = Diagram()
    d.add(blocks.REGISTRY["constant"]("delta", value=0.1))
    d.add(blocks.REGISTRY["constant"]("dq", value=0.0))
    d.add(FmuBlock("plant", path=str(fmu_path), step=0.01))
    d.connect("delta.y", "plant.delta")
    d.connect("dq.y", "plant.d_q")
    r = simulate(d, t_end=1.0, dt=0.001)
    z = r["plant.z"]
    # held between communication points, changing at them
    assert np.all(z[1:10] == z[0]) and z[10] != z[9]
    want = rk4_reference([0.0, 0.0, 0.0], 0.01, 1e-3, 0.1, 0.0, plant_table.defaults(), 100)
    np.testing.assert_allclose(z[10::10], [w[0] for w in want], rtol=1e-12, atol=1e-15)
    with pytest.raises(DiagramError, match="multiple"):
        Simulator(d, dt=0.003, t_end=0.9)


def test_batch_run_uses_one_instance_per_variant(fmu_path):
    d = Diagram()
    d.add(blocks.REGISTRY["constant"]("delta", value=0.1))
    d.add(blocks.REGISTRY["constant"]("dq", value=0.0))
    d.add(FmuBlock("plant", path=str(fmu_path)))
    d.connect("delta.y", "plant.delta")
    d.connect("dq.y", "plant.d_q")
    single = simulate(d, t_end=0.5, dt=0.01)["plant.z"]
    batch = Simulator(d, dt=0.01, t_end=0.5, lanes=3).run()["plant.z"]
    assert batch.shape == (3, len(single))  # one row per variant
    assert all(np.array_equal(batch[i], single) for i in range(3))


# ----------------------------------------------------------------- errors

def _copy_with(fmu_path: Path, target: Path, edit) -> Path:
    with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(target, "w") as dst:
        for item in src.infolist():
            name, data = edit(item.filename, src.read(item))
            if name:
                dst.writestr(name, data)
    return target


def test_missing_file_names_block_and_file(tmp_path):
    missing = tmp_path / "nope" / "AUVDiving.fmu"
    with pytest.raises(DiagramError, match=r"block 'plant'.*nope/AUVDiving.fmu.*no such file"):
        FmuBlock("plant", path=str(missing))
    with pytest.raises(DiagramError, match="'path' is required"):
        FmuBlock("plant")
    (tmp_path / "junk.fmu").write_text("not a zip")
    with pytest.raises(DiagramError, match="junk.fmu.*not an FMU"):
        FmuBlock("plant", path=str(tmp_path / "junk.fmu"))


def test_wrong_platform(fmu_path, tmp_path):
    other = _copy_with(fmu_path, tmp_path / "win.fmu",
                       lambda n, d: (n.replace("linux64/AUVDiving.so", "win64/AUVDiving.dll"), d))
    with pytest.raises(DiagramError, match=r"win.fmu.*no binary for this platform.*win64"):
        FmuBlock("plant", path=str(other))


def test_guid_mismatch(fmu_path, tmp_path):
    guid = re.compile(rb'guid="\{[0-9a-f-]+\}"')
    other = _copy_with(fmu_path, tmp_path / "guid.fmu", lambda n, d: (n, guid.sub(
        b'guid="{12345678-1234-4234-8234-123456789abc}"', d) if n == "modelDescription.xml" else d))
    block = FmuBlock("plant", path=str(other))  # the description alone reads fine
    with pytest.raises(DiagramError, match=r"block 'plant' \(fmu '.*guid.fmu'\).*GUID mismatch"):
        block.initialize(context())


def test_unknown_or_unsettable_variables(fmu_path):
    with pytest.raises(DiagramError, match=r"block 'plant'.*no variable 'u00'.*did you mean 'u0'"):
        FmuBlock("plant", path=str(fmu_path), start_values="u00=1.8")
    with pytest.raises(DiagramError, match="'z' is an output, not a parameter"):
        FmuBlock("plant", path=str(fmu_path), start_values="z=1")
    with pytest.raises(DiagramError, match="'delta' is an input.*wire its port"):
        FmuBlock("plant", path=str(fmu_path), start_values="delta=1")
    with pytest.raises(DiagramError, match="start_values"):
        FmuBlock("plant", path=str(fmu_path), start_values="u0=1.8=2")
    d = Diagram()
    d.add(blocks.REGISTRY["constant"]("c", value=0.0))
    d.add(FmuBlock("plant", path=str(fmu_path)))
    d.connect("c.y", "plant.deltaa")
    with pytest.raises(DiagramError, match="deltaa"):
        d.compile()


def test_invalid_parameter_is_a_diagram_error(fmu_path):
    block = FmuBlock("plant", path=str(fmu_path), start_values="u0=-1")
    with pytest.raises(DiagramError, match=r"block 'plant'.*u0 must be > 0"):
        block.initialize(context())


def test_step_failure_is_a_simulation_error(fmu_path):
    block = FmuBlock("plant", path=str(fmu_path), step=0.01)
    block.initialize(context())
    x = block.discrete.initial
    with pytest.raises(SimulationError, match=r"block 'plant'.*doStep at t = 5.*currentCommunicationPoint"):
        block.update(5.0, x, (0.0, 0.0))  # the FMU is at t = 0


def test_yaml_errors_point_at_the_block(fmu_path, tmp_path):
    (tmp_path / "bad.yaml").write_text(
        "blocks:\n"
        "  c: {type: constant, value: 0.0}\n"
        f"  plant: {{type: fmu, path: '{tmp_path}/missing.fmu'}}\n"
        "wires:\n"
        "  - c.y -> plant.delta\n")
    with pytest.raises(UserError, match=r"bad.yaml:3.*block 'plant'.*missing.fmu.*no such file"):
        load(tmp_path / "bad.yaml")

"""divesim ssp: the 5 m dive as an SSP archive, run by libcosim and by fmpy's SSP master."""
from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd, read_ssv

from blocks.core import Simulator
from blocks.core.load.loader import load
from blocks.auv import plant_fmu
from fmu.export import export_fmu
from fmu.ssp import simulate_sequential, write_ssp

REPO = Path(__file__).resolve().parents[1]
DELAY = REPO / "diagrams" / "anfsmc_dive_5m_delay.yaml"   # one-sample computation delay
FEED = REPO / "diagrams" / "anfsmc_dive_5m_sub.yaml"      # direct feedthrough z -> delta
LOOP = REPO / "diagrams" / "anfsmc_dive_5m.yaml"
T_END = 30.0          # the whole 5 m dive
STEP_NS = 10_000_000  # the controller's period, 10 ms, as libcosim's step
N = int(round(T_END / 0.01))


def native(path, overrides=()):
    df = load(path, list(overrides))
    s = df.simulation
    assert s["t_end"] == T_END and s["dt"] == 0.001
    return Simulator(df.diagram, s["dt"], T_END, s["solver"], log_every=10).run()


def libcosim(ssp_or_execution, signals):
    """Run to T_END at 10 ms; ``signals`` = [(component, variable)] at every step 1..N."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)
    ex = ssp_or_execution
    if not isinstance(ex, CosimExecution):
        ex = CosimExecution.from_ssp_file(str(ssp_or_execution), step_size=STEP_NS)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    refs = [(index[c], {v.name.decode(): v.reference
                        for v in ex.slave_variables(index[c])}[n]) for c, n in signals]
    rows = []
    for k in range(1, N + 1):
        assert ex.simulate_until(target_time=k * STEP_NS)
        rows.append([observer.last_real_values(i, [r])[0] for i, r in refs])
    return np.array(rows)


@pytest.fixture(scope="module")
def ssps(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ssp")
    return {"delay": write_ssp(load(DELAY), tmp / "delay.ssp"),
            "feed": write_ssp(load(FEED), tmp / "feed.ssp"),
            "loop": write_ssp(load(LOOP), tmp / "loop.ssp")}


@pytest.fixture(scope="module")
def hand_plant(tmp_path_factory):
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("hand"))


@pytest.fixture(scope="module")
def delay_native():
    return native(DELAY)


@pytest.fixture(scope="module")
def feed_native():
    return native(FEED)


def test_the_archive_is_valid_ssp_with_one_fmu_per_part(ssps, tmp_path, fmu_checks):
    ssp = ssps["delay"]
    with zipfile.ZipFile(ssp) as zf:
        names = set(zf.namelist())
    assert names == {"SystemStructure.ssd", "resources/auto.fmu", "resources/auto.ssv",
                     "resources/rest.fmu", "resources/rest.ssv"}
    ssd = read_ssd(str(ssp))  # validates against the SSP 1.0 schema
    comps = {c.name: c for c in ssd.system.elements}
    assert set(comps) == {"auto", "rest"}
    assert {c.name for c in comps["rest"].connectors if c.kind == "input"} == {"plant.delta"}
    links = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections}
    assert links == {("rest", f"plant.{s}", "auto", f"auto.ctrl.{s}") for s in ("z", "theta", "q")
                     } | {("auto", "auto.stern.y", "rest", "plant.delta")}
    # every part passes the checks of an exported FMU (fmpy validate, fmutool -check,
    # libcosim and the bare C host agreeing with fmpy), driven with held inputs
    held = {"auto": ({"auto.ctrl.z": 1.0, "auto.ctrl.theta": 0.05, "auto.ctrl.q": 0.0},
                     ["auto.stern.y"]),
            "rest": ({"plant.delta": 0.1}, ["plant.z", "plant.theta"])}
    with zipfile.ZipFile(ssp) as zf:
        for part in ("auto", "rest"):
            fmu = Path(tmp_path) / f"{part}.fmu"
            fmu.write_bytes(zf.read(f"resources/{part}.fmu"))
            inputs, outputs = held[part]
            out = fmu_checks(fmu, inputs, outputs, 50, 0.01)
            assert np.all(np.isfinite(out)) and np.any(out != 0.0), part
    values = {p.name: float(p.value) for p in read_ssv(str(ssp), "resources/auto.ssv").parameters}
    assert values["ref.final"] == 5.0 and values["auto.stern.upper"] == pytest.approx(25 * np.pi / 180)


def test_libcosim_runs_the_delayed_loop_as_divesim_does(ssps, delay_native):
    """Acceptance: controller FMU + plant FMU under libcosim's (Jacobi) master, 5 m dive."""
    got = libcosim(ssps["delay"], [("rest", "plant.z"), ("rest", "plant.theta"),
                                  ("auto", "auto.stern.y")])
    n = delay_native
    assert n.t[N] == pytest.approx(T_END) and abs(n["plant.z"][N] - 5.0) < 0.05
    for j, name in enumerate(("plant.z", "plant.theta", "auto.stern.y")):
        np.testing.assert_allclose(got[:, j], n[name][1:N + 1], rtol=0, atol=1e-9)


def test_fmpy_runs_the_same_archive(ssps, delay_native):
    """fmpy's SSP master (also Jacobi; its row at t holds the values at t + step)."""
    r = simulate_ssp(str(ssps["delay"]), stop_time=T_END, step_size=0.01)
    n = delay_native
    for name, col in (("plant.z", "rest.plant.z"), ("auto.stern.y", "auto.auto.stern.y")):
        np.testing.assert_allclose(r[col][:N], n[name][1:N + 1], rtol=0, atol=1e-9)


def test_parameter_values_in_the_ssv_are_applied(ssps, tmp_path):
    """libcosim applies the .ssv: ref.final = 3 there gives divesim's --set ref.final=3."""
    edited = tmp_path / "edited.ssp"
    with zipfile.ZipFile(ssps["delay"]) as src, zipfile.ZipFile(edited, "w") as out:
        for name in src.namelist():
            data = src.read(name)
            if name == "resources/auto.ssv":
                old = b'name="ref.final"><ssv:Real value="5.0"/>'
                assert old in data
                data = data.replace(old, b'name="ref.final"><ssv:Real value="3.0"/>')
            out.writestr(name, data)
    got = libcosim(edited, [("rest", "plant.z")])
    n = native(DELAY, ["ref.final=3"])
    np.testing.assert_allclose(got[:, 0], n["plant.z"][1:N + 1], rtol=0, atol=1e-9)
    assert abs(got[-1, 0] - 3.0) < 0.05


def test_direct_feedthrough_is_one_step_late_under_a_jacobi_master(ssps, feed_native):
    """The shipped loop (z -> delta at the same sample): libcosim's master gives the
    controller's output computed from the previous step's depth. Measured, not hidden."""
    got = libcosim(ssps["feed"], [("rest", "plant.z")])
    dev = np.max(np.abs(got[:, 0] - feed_native["plant.z"][1:N + 1]))
    assert 1e-4 < dev < 0.05  # not the native run, but close to it


def test_a_sequential_master_runs_the_feedthrough_loop_as_divesim_does(ssps, feed_native):
    """Gauss-Seidel (controller's inputs first, then the plant's): the same archive matches."""
    got = simulate_sequential(ssps["feed"], T_END, 0.01, ["auto", "rest"],
                              [("rest", "plant.z"), ("rest", "plant.delta")])
    np.testing.assert_allclose(got[:, 0], feed_native["plant.z"][1:N + 1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(got[:, 1], feed_native["auto.stern.y"][1:N + 1], rtol=0,
                               atol=1e-9)


def test_whole_loop_as_one_fmu_matches_native(ssps):
    """Acceptance: the feedthrough loop as one exported FMU, in libcosim and fmpy."""
    n = native(LOOP)
    got = libcosim(ssps["loop"], [("loop", "plant.z"), ("loop", "stern.y")])
    np.testing.assert_allclose(got[:, 0], n["plant.z"][1:N + 1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(got[:, 1], n["stern.y"][1:N + 1], rtol=0, atol=1e-9)
    r = simulate_ssp(str(ssps["loop"]), stop_time=T_END, step_size=0.01)
    np.testing.assert_allclose(r["loop.plant.z"][:N], n["plant.z"][1:N + 1], rtol=0, atol=1e-9)


def test_controller_fmu_alone_with_the_hand_written_plant_fmu(tmp_path, delay_native,
                                                              fmu_checks, hand_plant):
    """Acceptance: `fmu export --subsystem auto` + AUVDiving.fmu wired in libcosim."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave
    ctrl = export_fmu(load(DELAY), tmp_path, subsystem="auto")
    out = fmu_checks(ctrl, {"z_d": 5.0, "z": 1.0, "theta": 0.05, "q": 0.0},
                     ["delta", "S"], 50, 0.01)
    assert out[0] != 0.0
    plant = hand_plant
    ex = CosimExecution.from_step_size(step_size=STEP_NS)
    c = ex.add_local_slave(CosimLocalSlave(fmu_path=str(ctrl), instance_name="ctrl"))
    p = ex.add_local_slave(CosimLocalSlave(fmu_path=str(plant), instance_name="plant"))
    cv = {v.name.decode(): v.reference for v in ex.slave_variables(c)}
    pv = {v.name.decode(): v.reference for v in ex.slave_variables(p)}
    for s in ("z", "theta", "q"):
        assert ex.connect_real_variables(p, pv[s], c, cv[s]) == 0  # 0: success
    assert ex.connect_real_variables(c, cv["delta"], p, pv["delta"]) == 0
    assert ex.real_initial_value(c, cv["z_d"], 5.0)   # ref.y: the 5 m step at t = 0
    assert ex.real_initial_value(p, pv["h_int"], 0.001)
    got = libcosim(ex, [("plant", "z"), ("ctrl", "delta")])
    np.testing.assert_allclose(got[:, 0], delay_native["plant.z"][1:N + 1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(got[:, 1], delay_native["auto.stern.y"][1:N + 1], rtol=0,
                               atol=1e-9)


def test_bad_input_is_a_user_error(cli, tmp_path, hand_plant):
    fmu = hand_plant
    code, out, err = cli("ssp", REPO / "diagrams" / "anfsmc_dive_5m_fmu.yaml", "--set",
                         f"plant.path={fmu}", "-o", tmp_path / "x.ssp")
    assert code == 2 and "block 'plant' (fmu) has no C form" in err
    code, out, err = cli("ssp", FEED, "--part", "ctrl=auto.ctrll", "-o", tmp_path / "x.ssp")
    assert code == 2 and "'auto.ctrll' matches no block" in err and "auto.ctrl" in err
    code, out, err = cli("ssp", FEED, "--part", "ctrl", "-o", tmp_path / "x.ssp")
    assert code == 2 and "NAME=PATTERN" in err
    code, out, err = cli("ssp", FEED, "--outputs", "plant.zz", "-o", tmp_path / "x.ssp")
    assert code == 2 and "no output port 'plant.zz'" in err and "plant.z" in err
    code, out, err = cli("ssp", FEED, "-o", tmp_path / "x.zip")
    assert code == 2 and "ends in .ssp" in err
    (tmp_path / "best.yaml").write_text("blocks: {nosuch: {k: 1}}\n")  # as fmu export takes it
    code, out, err = cli("ssp", FEED, "--set-file", tmp_path / "best.yaml", "-o",
                         tmp_path / "x.ssp")
    assert code == 2 and "no block named 'nosuch'" in err
    assert not list(tmp_path.glob("x.*"))


def test_direct_feedthrough_between_parts_is_found():
    """divesim ssp notes it (the one-step lag above); the delayed autopilot has none."""
    from fmu.ssp import feedthrough, plan
    df = load(FEED)
    found = {c.part.name: feedthrough(df.diagram, c) for c in plan(df)}
    assert set(found["auto"]) == {(f"auto.ctrl.{s}", "auto.stern.y") for s in ("z", "theta", "q")}
    assert found["rest"] == []  # the plant's outputs are its states
    df = load(DELAY)
    assert all(feedthrough(df.diagram, c) == [] for c in plan(df))

"""divesim fmu export: a diagram as a Co-Simulation FMU from the C backend's generator."""
from __future__ import annotations

import contextlib
import shutil
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from blocks.core import Simulator
from blocks.core.load.loader import load
from blocks.auv import plant_fmu
from fmu.export import export_fmu

REPO = Path(__file__).resolve().parents[1]
PLANT = """
name: plant_only
blocks:
  plant: {type: auv_plant}
wires: []
simulation: {t_end: 20, dt: 0.001, solver: rk4}
"""


@pytest.fixture(scope="module")
def plant_fmus(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("export")
    (tmp / "plant.yaml").write_text(PLANT)
    df = load(tmp / "plant.yaml", check_wiring=False)
    gen = export_fmu(df, tmp, outputs=["plant.z", "plant.theta", "plant.q"])
    return gen, plant_fmu.build_fmu(tmp / "hand")


def test_generated_plant_fmu_matches_the_hand_written_one(plant_fmus):
    gen, hand = plant_fmus
    assert validate_fmu(str(gen)) == []
    md = read_model_description(str(gen))
    assert [v.name for v in md.modelVariables if v.causality in ("input", "output")] == [
        "plant.delta", "plant.d_q", "plant.z", "plant.theta", "plant.q"]
    t = [0.0, 5.0, 20.0]
    rows = list(zip(t, [0.1, -0.05, -0.05], [0.0, 2.0, 2.0]))
    u_hand = np.array(rows, dtype=[("time", float), ("delta", float), ("d_q", float)])
    u_gen = np.array(rows, dtype=[("time", float), ("plant.delta", float),
                                  ("plant.d_q", float)])
    a = simulate_fmu(str(hand), stop_time=20.0, output_interval=0.01, input=u_hand,
                     start_values={"h_int": 0.001})
    b = simulate_fmu(str(gen), stop_time=20.0, output_interval=0.01, input=u_gen)
    for name in ("z", "theta", "q"):
        scale = np.max(np.abs(a[name]))
        assert scale > 1e-3
        np.testing.assert_allclose(b[f"plant.{name}"], a[name], rtol=0, atol=1e-12 * scale)


def test_whole_closed_loop_fmu_matches_the_native_run(tmp_path):
    df = load(REPO / "diagrams" / "anfsmc_dive_5m_noise.yaml", ["simulation.t_end=5"])
    fmu = export_fmu(df, tmp_path, outputs=["plant.z", "ctrl.u", "noise.y"], fmi_version="3.0")
    assert validate_fmu(str(fmu)) == []
    s = df.simulation
    native = Simulator(df.diagram, s["dt"], 5.0, s["solver"], log_every=10).run(seed=s["seed"])
    r = simulate_fmu(str(fmu), stop_time=5.0, output_interval=0.01)
    for name in ("plant.z", "ctrl.u", "noise.y"):
        np.testing.assert_allclose(r[name], native[name], rtol=1e-12, atol=1e-300)


def test_controller_alone_follows_the_native_loop_step_by_step(tmp_path):
    """The ANFSMC exported with its plant inputs as FMU inputs, driven by a tiny master."""
    df = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml", ["simulation.t_end=3"])
    s = df.simulation
    native = Simulator(df.diagram, s["dt"], 3.0, s["solver"], log_every=1).run()
    fmu = export_fmu(df, tmp_path, inputs=["ctrl.z", "ctrl.theta", "ctrl.q"],
                     outputs=["ctrl.u"], name="ctrl_only")
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    assert {"ctrl.z", "ctrl.theta", "ctrl.q", "ctrl.u"} <= set(vr)
    plant = {"ctrl.z": "plant.z", "ctrl.theta": "plant.theta", "ctrl.q": "plant.q"}
    got = _drive(fmu, lambda k: {i: native[o][k] for i, o in plant.items()}, ["ctrl.u"],
                 native.t.size, s["dt"])[:, 0]
    np.testing.assert_allclose(got, native["ctrl.u"], rtol=1e-12, atol=1e-300)


def test_python_only_block_and_unknown_port_are_user_errors(cli, tmp_path):
    (tmp_path / "plant.yaml").write_text(PLANT)
    code, out, err = cli("fmu", "export", tmp_path / "plant.yaml", "--outputs", "plant.zz",
                         "--out", tmp_path)
    assert code == 2 and "no output port 'plant.zz'" in err and "plant.z" in err
    code, out, err = cli("fmu", "export", tmp_path / "plant.yaml", "--inputs", "plant.x",
                         "--out", tmp_path)
    assert code == 2 and "no input port 'x'" in err
    fmu = plant_fmu.build_fmu(tmp_path / "hand")
    code, out, err = cli("fmu", "export", REPO / "diagrams" / "anfsmc_dive_5m_fmu.yaml",
                         "--set", f"plant.path={fmu}", "--out", tmp_path)
    assert code == 2 and "block 'plant' (fmu) has no C form" in err
    assert "exporting an FMU" in err


def test_a_step_that_is_not_a_multiple_of_dt_fails_clearly(plant_fmus):
    gen, _ = plant_fmus
    with pytest.raises(Exception):
        simulate_fmu(str(gen), stop_time=0.01, output_interval=0.0015)


def test_libcosim_runs_the_exported_closed_loop(tmp_path):
    """The whole 5 m ANFSMC loop as one FMU in libcosim matches divesim's native run."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    df = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml", ["simulation.t_end=10"])
    fmu = export_fmu(df, tmp_path, outputs=["plant.z", "ctrl.u"])
    s = df.simulation
    native = Simulator(df.diagram, s["dt"], 10.0, s["solver"], log_every=10).run()
    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_step_size(step_size=10_000_000)  # 10 ms
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="loop"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    names = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for second in range(1, 11):
        assert execution.simulate_until(target_time=second * 10 ** 9)
        z, u = observer.last_real_values(index, [names["plant.z"], names["ctrl.u"]])
        k = int(np.argmin(np.abs(native.t - second)))
        assert native.t[k] == pytest.approx(second)
        np.testing.assert_allclose([z, u], [native["plant.z"][k], native["ctrl.u"][k]],
                                   rtol=1e-9, atol=1e-12)


@contextlib.contextmanager
def _instance(fmu, before_init=lambda slave, var: None):
    """An initialized FMI 2.0 co-simulation instance of ``fmu`` and its variables by name
    (``before_init(slave, var)`` runs in initialization mode); freed afterwards."""
    md = read_model_description(str(fmu))
    var = {v.name: v for v in md.modelVariables}
    unzip = tempfile.mkdtemp()
    zipfile.ZipFile(fmu).extractall(unzip)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="c")
    try:
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        before_init(slave, var)
        slave.exitInitializationMode()
        yield slave, var
    finally:
        slave.freeInstance()
        shutil.rmtree(unzip, ignore_errors=True)


def _drive(fmu, inputs, outputs, n, dt):
    """Step ``fmu`` n times by dt with ``inputs(k) -> {name: value}``; the outputs at each k."""
    got = []
    with _instance(fmu) as (slave, var):
        vr = {name: v.valueReference for name, v in var.items()}
        for k in range(n):
            values = inputs(k)
            slave.setReal([vr[name] for name in values], list(values.values()))
            got.append(slave.getReal([vr[name] for name in outputs]))
            slave.doStep(k * dt, dt)
        slave.terminate()
    return np.array(got)


def test_subsystem_exports_with_its_inports_and_outports(tmp_path):
    """--subsystem auto: the autopilot alone, driven with the native loop's signals."""
    df = load(REPO / "diagrams" / "anfsmc_dive_5m_sub.yaml", ["simulation.t_end=2"])
    s = df.simulation
    native = Simulator(df.diagram, s["dt"], 2.0, s["solver"], log_every=1).run()
    fmu = export_fmu(df, tmp_path, subsystem="auto")
    assert fmu.name == "anfsmc_dive_5m_sub_auto.fmu"
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    ports = {v.name: v.causality for v in md.modelVariables if v.causality != "parameter"
             and v.variability != "constant"}
    assert ports == {"z_d": "input", "z": "input", "theta": "input", "q": "input",
                     "ctrl.z_d_dot": "input", "ctrl.z_d_ddot": "input",
                     "delta": "output", "S": "output"}
    units = {v.name: v.unit for v in md.modelVariables}
    assert units["z"] == "m" and units["q"] == "rad/s" and units["ctrl.u0"] == "m/s"

    def inputs(k):
        return {"z_d": native["ref.y"][k], "z": native["plant.z"][k],
                "theta": native["plant.theta"][k], "q": native["plant.q"][k]}
    got = _drive(fmu, inputs, ["delta", "S"], native.t.size, s["dt"])
    np.testing.assert_allclose(got[:, 0], native["auto.stern.y"], rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose(got[:, 1], native["auto.ctrl.S"], rtol=1e-12, atol=1e-300)
    assert np.ptp(got[:, 1]) > 0.1  # a signal that moves (delta saturates at first)


def test_tunable_parameters_change_the_run_as_set_does(tmp_path):
    """Tunable parameters set in fmpy give the native run of the same --set, bit for bit."""
    df = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml", ["simulation.t_end=4"])
    fmu = export_fmu(df, tmp_path, outputs=["plant.z", "stern.y"], name="loop")
    md = read_model_description(str(fmu))
    kind = {v.name: (v.causality, v.variability) for v in md.modelVariables}
    assert kind["stern.upper"] == ("parameter", "tunable")
    assert kind["ctrl.eta1"] == ("parameter", "tunable")
    # setup() derives coefficients or tables from these: compiled in, shown as constants
    # (the controller's gains too: setup derives their limits Kp_min ... from them, as a
    # new load with --set ctrl.Kp=... does)
    for name in ("plant.u0", "plant.C_Mq", "ctrl.period", "ref.t_step", "ctrl.Kp", "ctrl.Kd"):
        assert kind[name] == ("local", "constant")
    # these are an initial state: fixed parameters
    for name in ("plant.z0", "plant.theta0"):
        assert kind[name] == ("parameter", "fixed")
    values = {"stern.upper": 0.2, "ctrl.eta1": 0.3, "ref.final": 3.0, "plant.z0": 1.0,
              "plant.theta0": -0.05}
    d2 = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml",
              ["simulation.t_end=4"] + [f"{k}={v}" for k, v in values.items()])
    s = d2.simulation
    native = Simulator(d2.diagram, s["dt"], 4.0, s["solver"], log_every=10).run()
    default = Simulator(df.diagram, s["dt"], 4.0, s["solver"], log_every=10).run()
    r = simulate_fmu(str(fmu), stop_time=4.0, output_interval=0.01, start_values=values)
    for name in ("plant.z", "stern.y"):
        np.testing.assert_allclose(r[name], native[name], rtol=1e-12, atol=1e-300)
        assert np.max(np.abs(native[name] - default[name])) > 1e-3  # the values mattered
    assert np.max(r["stern.y"]) == pytest.approx(0.2)


def test_unknown_subsystem_is_a_user_error(cli, tmp_path):
    code, out, err = cli("fmu", "export", REPO / "diagrams" / "anfsmc_dive_5m_sub.yaml",
                         "--subsystem", "autp", "--out", tmp_path)
    assert code == 2 and "no subsystem 'autp'" in err and "auto" in err


def test_exported_fmus_pass_every_checker_and_host(plant_fmus, fmu_checks):
    """fmpy validate, fmu-manipulation-toolbox -check, libcosim and a bare C host agree.

    (The exported controller gets the same checks in tests/test_ssp.py.)
    """
    gen, _ = plant_fmus
    out = fmu_checks(gen, {"plant.delta": 0.1}, ["plant.z", "plant.theta", "plant.q"], 200,
                     0.01)
    assert out[0] > 0.1  # dived


def test_fmpy_compile_rebuilds_an_exported_fmu_from_its_sources(plant_fmus, tmp_path):
    """sources/ and buildDescription.xml are enough: fmpy's cmake build gives the same run."""
    if shutil.which("cmake") is None:
        pytest.skip("fmpy compile needs cmake")
    from fmpy.build import build_platform_binary
    gen, _ = plant_fmus
    work = tmp_path / "rebuild"
    with zipfile.ZipFile(gen) as zf:
        zf.extractall(work)
        assert {"sources/buildDescription.xml", "sources/model.c", "sources/params.h",
                "sources/fmi2Functions.c"} <= set(zf.namelist())
    so = work / "binaries" / "linux64" / f"{gen.stem}.so"
    so.unlink()
    (tmp_path / "cmake").mkdir()
    build_platform_binary(str(work), build_dir=str(tmp_path / "cmake"))
    assert so.exists()
    u = np.array([(0.0, 0.1)], dtype=[("time", float), ("plant.delta", float)])
    a = simulate_fmu(str(gen), stop_time=5.0, output_interval=0.01, input=u)
    b = simulate_fmu(str(work), stop_time=5.0, output_interval=0.01, input=u)
    assert np.ptp(a["plant.z"]) > 1.0
    np.testing.assert_allclose(b["plant.z"], a["plant.z"], rtol=1e-13, atol=1e-15)


SINE_PLANT = """
name: sine_plant
blocks:
  plant: {type: auv_plant}
  src: {type: sine, amplitude: 0.1, frequency: 0.2}
wires:
  - src.y -> plant.delta
simulation: {t_end: 20, dt: 0.001, solver: rk4}
"""


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_a_continuous_part_also_has_model_exchange(tmp_path, version, fmu_checks):
    """No discrete block: ModelExchange is declared; CVode on it matches solve_ivp of the
    native block's own equations (the source's time dependence included)."""
    from scipy.integrate import solve_ivp
    (tmp_path / "p.yaml").write_text(SINE_PLANT)
    df = load(tmp_path / "p.yaml", check_wiring=False)
    fmu = export_fmu(df, tmp_path / f"p{version[0]}.fmu", outputs=["plant.z", "plant.theta"],
                     fmi_version=version)
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert [v.name for v in md.modelVariables if v.name.startswith("der(")] == [
        "der(state.plant.z)", "der(state.plant.theta)", "der(state.plant.q)"]
    r = simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode",
                     relative_tolerance=1e-10, stop_time=20.0, output_interval=0.1,
                     output=["plant.z", "plant.theta"])
    plant, src = df.diagram.blocks["plant"], df.diagram.blocks["src"]
    ref = solve_ivp(lambda t, x: plant.derivatives(t, tuple(x), (src.output(t, (), ())[0], 0.0)),
                    (0.0, 20.0), list(plant.continuous.initial), method="DOP853", rtol=1e-11,
                    atol=1e-12, dense_output=True)
    want = ref.sol(r["time"])
    assert np.ptp(want[0]) > 1.0
    np.testing.assert_allclose(r["plant.z"], want[0], rtol=0, atol=1e-6)
    np.testing.assert_allclose(r["plant.theta"], want[1], rtol=0, atol=1e-6)
    if version == "3.0":  # 2.0 exports go through them in the other tests
        fmu_checks(fmu, {}, ["plant.z", "plant.theta"], 100, 0.01)


def test_a_part_with_discrete_blocks_is_co_simulation_only(tmp_path):
    df = load(REPO / "diagrams" / "anfsmc_dive_5m_sub.yaml", ["simulation.t_end=1"])
    md = read_model_description(str(export_fmu(df, tmp_path, subsystem="auto")))
    assert md.modelExchange is None and md.coSimulation is not None


def test_a_parameter_the_code_branches_on_stays_a_constant_with_a_note(tmp_path):
    """The detection says tunable (setup ignores k), tracing says no (Python `if` on it)."""
    from types import SimpleNamespace

    from blocks.core.model.block import Block, Param
    from blocks.core.model.diagram import Diagram
    from blocks.std.sources import Constant
    from fmu.export import Export

    class Branchy(Block):
        type_name = "branchy_test"
        params = {"k": Param(2.0, "gain, or sign flip when <= 0"),
                  "g": Param(3.0, "a plain gain", "1/s")}

        def setup(self):
            self.declare_input("u")
            self.declare_output("y")
            self.declare_output("z")

        def output(self, t, x, u):
            return (u[0] * self.k if self.k > 0 else -u[0], self.g * u[0])

    d = Diagram("branchy")
    d.add(Constant("c", value=1.5))
    d.add(Branchy("b"))
    d.connect("c.y", "b.u")
    df = SimpleNamespace(diagram=d, path=str(tmp_path / "branchy.yaml"),
                         simulation={"dt": 0.01, "solver": "rk4", "t_end": 1.0, "seed": 0})
    ex = Export(df, outputs=["b.y", "b.z"])
    assert [ex.param_name(p) for p in ex.tunable] == ["c.value"]
    assert {ex.param_name(p) for p in ex.constants} == {"b.k", "b.g"}
    assert any("block 'b': parameters k, g compiled as constants" in n for n in ex.notes)
    r = simulate_fmu(str(ex.write(tmp_path)), stop_time=0.1, output_interval=0.01,
                     start_values={"c.value": -2.0})
    np.testing.assert_array_equal(r["b.y"], -4.0)  # k = 2 compiled in, c.value tuned
    np.testing.assert_array_equal(r["b.z"], -6.0)


def test_fixed_parameters_are_refused_after_initialization(plant_fmus):
    """plant.z0 is fixed (it sets an initial state): settable before, an error after."""
    from fmpy.fmi1 import FMICallException
    gen, _ = plant_fmus
    md = read_model_description(str(gen))
    var = {v.name: v for v in md.modelVariables}
    assert (var["plant.z0"].causality, var["plant.z0"].variability) == ("parameter", "fixed")
    z0 = var["plant.z0"].valueReference
    with _instance(gen, lambda slave, _: slave.setReal([z0], [2.5])) as (slave, _):
        assert slave.getReal([var["plant.z"].valueReference]) == [2.5]
        with pytest.raises(FMICallException):
            slave.setReal([z0], [1.0])


def test_model_exchange_reads_the_time_without_any_tunable_parameter(tmp_path):
    """tunable=False (every parameter compiled in): ME still evaluates at the set time."""
    (tmp_path / "c.yaml").write_text(SINE_PLANT.replace("type: sine, amplitude: 0.1, "
                                                        "frequency: 0.2", "type: clock"))
    df = load(tmp_path / "c.yaml", check_wiring=False)
    fmu = export_fmu(df, tmp_path, outputs=["src.y", "plant.z"], tunable=False)
    md = read_model_description(str(fmu))
    assert not [v for v in md.modelVariables if v.causality == "parameter"]
    r = simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode", stop_time=2.0,
                     output_interval=0.25, output=["src.y"])
    np.testing.assert_array_equal(r["src.y"], r["time"])

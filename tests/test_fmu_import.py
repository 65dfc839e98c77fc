"""Import in the ``fmu`` block: FMI 2.0 and 3.0, Co-Simulation and Model Exchange,
Integer, Boolean and String variables.

Test FMUs, all built here: the project's plant (``blocks/auv/plant_fmu.py``) as FMI 2.0 and
3.0, the 2.0 plant repackaged without its CoSimulation element (Model Exchange
only), and ``tests/data/fmu_types`` (a tiny hand-written FMI 2.0 FMU with Real,
Integer, Boolean and String variables and a time event), compiled with gcc.

References: fmpy's own ``simulate_fmu`` of the same FMU (Co-Simulation, same
communication points: 1e-12), and ``scipy.integrate.solve_ivp`` of the
equations written out here (Model Exchange with RK4 at dt = 1 ms: 1e-6).
"""
from __future__ import annotations

import math
import re
import shutil
import subprocess
import zipfile
import xml.etree.ElementTree as ET
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path

import fmpy
import numpy as np
import pytest
from hypothesis import given, strategies as st
from scipy.integrate import solve_ivp

import blocks  # noqa: F401  (registers the block types)
from blocks.auv import plant_table
from blocks.core import Diagram
from blocks.core.model.block import REGISTRY
from blocks.core.errors import DiagramError, SimulationError, UserError
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator
from blocks.auv import plant_fmu
from fmu import package as fmu_package
from fmu.block import FmuBlock
from fmu.fmi import round_half_away, to_boolean, to_integer

TYPES_SRC = Path(__file__).parent / "data" / "fmu_types"
DT = 1e-3


# ------------------------------------------------------------------ test FMUs
@pytest.fixture(scope="module")
def plant2(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("imp2") / "AUVDiving.fmu")


@pytest.fixture(scope="module")
def plant3(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("imp3") / "AUVDiving.fmu",
                              fmi_version="3.0")


def repackage(src: Path, dst: Path, edit) -> Path:
    """``src`` with its modelDescription.xml passed through ``edit``."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item)
            if item.filename == "modelDescription.xml":
                data = edit(data.decode()).encode()
            zout.writestr(item, data)
    return dst


@pytest.fixture(scope="module")
def me_only(plant2, tmp_path_factory) -> Path:
    def drop_cs(xml):
        root = ET.fromstring(xml)
        root.remove(root.find("CoSimulation"))
        return ET.tostring(root, encoding="unicode")
    return repackage(plant2, tmp_path_factory.mktemp("me") / "AUVDiving_ME.fmu", drop_cs)


def compile_fmu(root: Path, xml: str, source: str, platform_dir: str, name: str,
                folder: Path = TYPES_SRC) -> Path:
    """A test FMU from C source in ``folder`` (tests/data/fmu_types): its XML and gcc's binary."""
    if shutil.which("gcc") is None:
        pytest.skip("gcc not found")
    tree = root / "tree"
    (tree / "binaries" / platform_dir).mkdir(parents=True)
    shutil.copy(folder / xml, tree / "modelDescription.xml")
    subprocess.run(["gcc", "-std=c99", "-O2", "-fPIC", "-shared", "-Wall",
                    f"-I{fmu_package.fmi_headers_dir()}", str(folder / source),
                    "-o", str(tree / "binaries" / platform_dir / f"{name}.so"), "-lm"],
                   check=True, capture_output=True)
    out = root / f"{name}.fmu"
    with zipfile.ZipFile(out, "w") as zf:
        for f in sorted(tree.rglob("*")):
            if f.is_file():
                zf.write(f, f.relative_to(tree).as_posix())
    return out


@pytest.fixture(scope="module")
def types_fmu(tmp_path_factory) -> Path:
    return compile_fmu(tmp_path_factory.mktemp("types"), "modelDescription.xml", "types.c",
                       "linux64", "types")


@pytest.fixture(scope="module")
def types3_fmu(tmp_path_factory) -> Path:
    return compile_fmu(tmp_path_factory.mktemp("types3"), "modelDescription3.xml", "types3.c",
                       "x86_64-linux", "types3")


# ------------------------------------------------------------------ helpers
def run(diagram, t_end, log=None, backend="python", lanes=None):
    return Simulator(diagram, DT, t_end, "rk4", log=log, backend=backend,
                     lanes=lanes).run()


def plant_diagram(fmu_block, amp=0.1, freq=0.2, d_q=0.02):
    d = Diagram("imp")
    d.add(REGISTRY["sine"]("u", amplitude=amp, frequency=freq))
    d.add(REGISTRY["constant"]("dq", value=d_q))
    d.add(fmu_block)
    d.connect("u.y", "plant.delta")
    d.connect("dq.y", "plant.d_q")
    return d


def plant_f(p, delta, d_q):
    """The diving-plane equations (docs/paper-notes.md), written out independently."""
    J = p["k_Iy"] * p["I_y"] - p["k_Mqdot"] * p["C_Mqdot"]

    def f(t, x):
        z, theta, q = x
        dl = delta(t)
        return [-p["u0"] * math.sin(theta), q,
                (p["k_B"] * p["B_zCB"] * math.sin(theta) + p["k_Mq"] * p["C_Mq"] * p["u0"] * q
                 + p["k_Mds"] * p["C_Mds"] * p["u0"] ** 2 * dl + d_q) / J]
    return f


def types_diagram(fmu_block):
    """u a sine, n steps 0.4 -> -2.5 at 0.3 s (rounds to 0, -3), b steps 0 -> 1 at 0.6 s."""
    d = Diagram("types")
    d.add(REGISTRY["sine"]("u", amplitude=1.0, frequency=1.0))
    d.add(REGISTRY["step"]("n", t_step=0.3, initial=0.4, final=-2.5))
    d.add(REGISTRY["step"]("b", t_step=0.6, initial=0.0, final=1.0))
    d.add(fmu_block)
    for p in "unb":
        d.connect(f"{p}.y", f"f.{p}")
    return d


TYPE_STARTS = {"tag": "hello", "m": 2, "flip": True, "k": 1.5}


# ------------------------------------------------------------------ acceptance
def test_fmi3_co_simulation_matches_fmpy(plant3):
    block = FmuBlock("plant", path=str(plant3), start_values={"h_int": DT})
    assert block.is_discrete and block._interface == "co-simulation"
    res = run(plant_diagram(block), 5.0)
    signals = np.zeros(len(res.t), dtype=[("time", float), ("delta", float), ("d_q", float)])
    signals["time"], signals["delta"], signals["d_q"] = res.t, res["u.y"], 0.02
    ref = fmpy.simulate_fmu(str(plant3), stop_time=5.0, output_interval=DT,
                            start_values={"h_int": DT}, input=signals)
    assert len(ref) == len(res.t) and np.allclose(ref["time"], res.t, rtol=0, atol=1e-12)
    dev = max(np.max(np.abs(res[f"plant.{s}"] - ref[s])) for s in ("z", "theta", "q"))
    print(f"FMI 3.0 CS vs fmpy simulate_fmu: max |dev| = {dev:.3g}")
    assert dev <= 1e-12
    assert np.ptp(res["plant.z"]) > 0.1  # the dive moves


@pytest.mark.parametrize("which", ["me_only", "plant3"])
def test_model_exchange_matches_solve_ivp(which, request):
    path = request.getfixturevalue(which)
    block = FmuBlock("plant", path=str(path), interface="auto" if which == "me_only"
                     else "model-exchange", start_values="u0=1.8, theta0=0.1")
    assert not block.is_discrete and block.continuous.names == ("z", "theta", "q")
    assert block.feedthrough_inputs() == set()  # the outputs are states
    res = run(plant_diagram(block), 5.0)
    p = {**plant_table.defaults(), "u0": 1.8}
    f = plant_f(p, lambda t: 0.1 * math.sin(2 * math.pi * 0.2 * t), 0.02)
    ref = solve_ivp(f, (0.0, 5.0), [0.0, 0.1, 0.0], method="DOP853", t_eval=res.t,
                    rtol=1e-12, atol=1e-12)
    dev = max(np.max(np.abs(res[f"plant.{s}"] - ref.y[i]))
              for i, s in enumerate(("z", "theta", "q")))
    print(f"{which} ME (RK4, dt = 1 ms) vs solve_ivp: max |dev| = {dev:.3g}")
    assert dev <= 1e-6
    assert np.ptp(res["plant.z"]) > 0.1


def test_model_exchange_plant_in_the_shipped_closed_loop_matches_native(me_only, tmp_path):
    """The ANFSMC 5 m dive with the ME-only plant FMU in place of auv_plant: the same
    RK4 integrates the same equations, so the loops agree to rounding."""
    native = Path(__file__).resolve().parents[1] / "diagrams" / "anfsmc_dive_5m.yaml"
    text = native.read_text()
    line = "  plant: {type: auv_plant, coefficients: printed}"
    assert line in text
    mine = tmp_path / "anfsmc_dive_5m.yaml"
    mine.write_text(text.replace(line, f"  plant: {{type: fmu, path: '{me_only}'}}"))
    runs = []
    for path in (native, mine):
        df = load(path)
        sim = df.simulation
        runs.append(Simulator(df.diagram, sim["dt"], 10.0, sim["solver"]).run(seed=sim["seed"]))
    dev = max(float(np.max(np.abs(runs[0][n] - runs[1][n])))
              for n in ("plant.z", "plant.theta", "plant.q", "ctrl.u"))
    print(f"ANFSMC loop, ME plant FMU vs native auv_plant, 10 s: max |dev| = {dev:.3g}")
    assert dev <= 1e-9
    assert np.max(runs[1]["plant.z"]) > 3.0  # it dives


def test_model_exchange_block_reruns_and_linearises(me_only):
    """A second run resets the FMU (same bits); the block linearised by finite
    differences matches the FMU's analytic directional derivatives."""
    from blocks.core.analysis.linearization import linearize_block
    from blocks.core.run.simulator import RunContext
    from fmu.linearize import linearization

    block = FmuBlock("plant", path=str(me_only), start_values="u0=1.8")
    sim = Simulator(plant_diagram(block), DT, 1.0, "rk4")
    first, second = sim.run(), sim.run()
    assert all(np.array_equal(first[n], second[n]) for n in first.names)
    block.initialize(RunContext(DT, 1.0, 0, "plant"))
    x, u = (0.3, 0.2, -0.1), (0.05, 0.01)
    sys = linearize_block(block, x, u)
    lin = linearization(me_only, x=list(x), u=list(u), start_values="u0=1.8")
    for got, want in zip((sys.A, sys.B, sys.C, sys.D), (lin.A, lin.B, lin.C, lin.D)):
        assert np.allclose(got, want, rtol=0, atol=1e-7)
    assert block.analysis_surrogate is None  # linear analysis uses the block itself


def test_model_exchange_only_fmu_refuses_co_simulation(me_only):
    with pytest.raises(DiagramError, match=r"AUVDiving_ME.fmu'\): the FMU has no Co-Simulation "
                                           r"interface \(it is Model Exchange only\); set "
                                           r"interface: model-exchange"):
        FmuBlock("plant", path=str(me_only), interface="co-simulation")


def _round_ref(v):
    return np.where(v >= 0, np.floor(v + 0.5), -np.floor(-v + 0.5))


def test_integer_boolean_string_ports_co_simulation_match_fmpy(types_fmu):
    block = FmuBlock("f", path=str(types_fmu), start_values=TYPE_STARTS)
    assert [p.name for p in block.inputs] == ["u", "n", "b"]  # s (String) has no port
    assert [p.name for p in block.outputs] == ["y", "ni", "taglen", "ticks", "steps", "bo",
                                               "stepev"]
    res = run(types_diagram(block), 1.0)
    sig = np.zeros(len(res.t), dtype=[("time", float), ("u", float), ("n", np.int32),
                                      ("b", np.bool_)])
    sig["time"], sig["u"] = res.t, res["u.y"]
    sig["n"], sig["b"] = _round_ref(res["n.y"]), res["b.y"] != 0
    ref = fmpy.simulate_fmu(str(types_fmu), stop_time=1.0, output_interval=DT,
                            start_values=TYPE_STARTS, input=sig)
    assert len(ref) == len(res.t)
    # divesim's CS block holds the outputs of the step that ended at t; fmpy's row at t
    # is the same values (both after the doStep to t)
    dev = {o: float(np.max(np.abs(res[f"f.{o}"] - ref[o].astype(float))))
           for o in ("y", "ni", "taglen", "ticks", "steps", "bo", "stepev")}
    print(f"types FMU CS vs fmpy simulate_fmu: max |dev| by output = {dev}")
    assert max(dev.values()) <= 1e-12
    # and the values are the ones meant: tag "hello" has 5 characters, n rounds to -3
    assert set(res["f.taglen"]) == {5.0}
    assert res["f.ni"][-1] == 2 * -3 and res["f.ni"][200] == 0
    assert set(res["f.bo"][res.t < 0.6]) == {1.0} and res["f.bo"][-1] == 0.0  # flip = true


def test_integer_boolean_string_ports_model_exchange(types_fmu):
    block = FmuBlock("f", path=str(types_fmu), start_values=TYPE_STARTS,
                     interface="model-exchange")
    assert block.continuous.names == ("y",)
    # ModelStructure: ni depends on n, bo on b, y (a state) on nothing
    assert [p.feedthrough for p in block.outputs] == [(), ("n",), (), (), (), ("b",), ()]
    res = run(types_diagram(block), 1.0)
    k, m = 1.5, 2

    def f(t, x):
        n = 0 if t < 0.3 else -3
        return [k * math.sin(2 * math.pi * t) + m * n + (1.0 if t >= 0.6 else 0.0)]
    # integrate piece by piece between the input switches (solve_ivp, tight tolerances)
    y, x0 = np.empty(len(res.t)), [0.5]
    for a, b in ((0.0, 0.3), (0.3, 0.6), (0.6, 1.0)):
        sel = (res.t >= a - 1e-12) & (res.t <= b + 1e-12) if b == 1.0 else \
            (res.t >= a - 1e-12) & (res.t < b - 1e-12)
        sol = solve_ivp(f, (a, b), x0, method="DOP853", rtol=1e-12, atol=1e-12,
                        dense_output=True, t_eval=None)
        y[sel] = sol.sol(res.t[sel])[0]
        x0 = [sol.y[0, -1]]
    dev = float(np.max(np.abs(res["f.y"] - y)))
    print(f"types FMU ME (RK4, dt = 1 ms) vs solve_ivp: max |dev| = {dev:.3g}")
    assert dev <= 1e-6
    # direct feedthrough: the rounded input shows at the same instant
    assert res["f.ni"][res.t < 0.3].max() == 0 and set(res["f.ni"][res.t >= 0.3]) == {-6.0}
    assert set(res["f.bo"][res.t >= 0.6]) == {0.0} and set(res["f.bo"][res.t < 0.6]) == {1.0}
    # time events every 0.25 s are handled at the step boundaries they fall on
    assert np.array_equal(res["f.ticks"], np.floor(res.t / 0.25 + 1e-9))
    # completedIntegratorStep once per completed step: at t_k, k steps are done
    assert np.array_equal(res["f.steps"], np.arange(len(res.t)))
    assert set(res["f.stepev"]) == {0.0}


def test_model_exchange_step_events_termination_and_state_resets(types_fmu):
    def run_with(starts, t_end=1.0):
        block = FmuBlock("f", path=str(types_fmu), interface="model-exchange",
                         start_values={**TYPE_STARTS, **starts})
        return run(types_diagram(block), t_end)
    # a step event (completedIntegratorStep asks for Event Mode) every 100 steps
    res = run_with({"every": 100})
    assert np.array_equal(res["f.stepev"], np.floor(np.arange(len(res.t)) / 100))
    with pytest.raises(SimulationError, match=r"block 'f' .*types.fmu'\): the FMU asked to "
                                              r"terminate the simulation at t = 0.5 s"):
        run_with({"stop_at": 0.5})
    with pytest.raises(SimulationError, match=r"at an event at t = 0.25 s the FMU changed the "
                                              r"values of its continuous states, which the "
                                              r"diagram's solver owns.*use interface: "
                                              r"co-simulation"):
        run_with({"jump": True})


def test_model_exchange_batch_and_c_backend_match_the_single_run(types_fmu):
    def make():
        return FmuBlock("f", path=str(types_fmu), start_values=TYPE_STARTS,
                        interface="model-exchange")
    one = run(types_diagram(make()), 0.5)
    c = run(types_diagram(make()), 0.5, backend="c")
    lanes = run(types_diagram(make()), 0.5, lanes=2)
    for name in ("f.y", "f.ni", "f.ticks", "f.steps"):
        assert np.array_equal(c[name], one[name]), name
        assert np.array_equal(lanes[name][0], one[name]) and \
            np.array_equal(lanes[name][1], one[name]), name


#: FMI 3.0 inputs of types3.c: (port, dtype, source block and its parameters); the
#: values are near or at the ends of each type's range, and halves (rounded away from 0)
T3_INPUTS = [
    ("x32", np.float32, "sine", {"amplitude": 1.3, "frequency": 2.0}),
    ("i8", np.int8, "step", {"t_step": 0.4, "initial": 100.5, "final": -128.4}),
    ("u8", np.uint8, "constant", {"value": 254.5}),
    ("i16", np.int16, "step", {"t_step": 0.7, "initial": -300.5, "final": 12}),
    ("u16", np.uint16, "constant", {"value": 65535}),
    ("i32", np.int32, "constant", {"value": -2147483648}),
    ("u32", np.uint32, "constant", {"value": 4294967295}),
    ("i64", np.int64, "constant", {"value": -4e15}),
    ("u64", np.uint64, "constant", {"value": 2.0 ** 53}),
    ("flag", np.bool_, "step", {"t_step": 0.5, "initial": 0, "final": -1}),
]
T3_STARTS = {"gain": 2, "name": "hello", "key": "0a0b0c"}  # Int16, String, Binary


def types3_diagram(block):
    d = Diagram("types3")
    for port, _, kind, params in T3_INPUTS:
        d.add(REGISTRY[kind](port, **params))
    d.add(block)
    for port, *_ in T3_INPUTS:
        d.connect(f"{port}.y", f"f.{port}")
    return d


def test_fmi3_types_co_simulation_match_fmpy(types3_fmu):
    block = FmuBlock("f", path=str(types3_fmu), start_values=T3_STARTS)
    assert [p.name for p in block.inputs] == [p for p, *_ in T3_INPUTS]  # text, blob: no port
    res = run(types3_diagram(block), 1.0)
    sig = np.zeros(len(res.t), dtype=[("time", float)] + [(p, t) for p, t, *_ in T3_INPUTS])
    sig["time"] = res.t
    for port, dtype, *_ in T3_INPUTS:
        v = res[f"{port}.y"]
        sig[port] = v != 0 if dtype is np.bool_ else v if port == "x32" else _round_ref(v)
    assert sig["i8"][0] == 101 and sig["i8"][-1] == -128 and sig["u8"][0] == 255
    ref = fmpy.simulate_fmu(str(types3_fmu), stop_time=1.0, output_interval=DT,
                            start_values=T3_STARTS, input=sig)
    assert len(ref) == len(res.t)
    # from the first step on: at t = 0 the block shows the outputs after initialization
    # under the inputs' start values (its inputs at t = 0 are set by the first doStep),
    # fmpy sets the inputs during initialization
    dev = {o: float(np.max(np.abs(res[f"f.{o}"][1:] - ref[o][1:].astype(float))))
           for o in ("s", "y32", "sum", "o_i8", "o_u64", "o_flag", "plen")}
    rel = {o: d / max(1.0, float(np.max(np.abs(ref[o].astype(float))))) for o, d in dev.items()}
    print(f"types3 FMU (FMI 3.0) CS vs fmpy simulate_fmu: max |dev| / max(1, |range|) = {rel}")
    assert max(rel.values()) <= 1e-12
    assert set(res["f.plen"]) == {8.0}  # len("hello") + 3 bytes of key: both start values set
    assert res["f.o_i8"][-1] == 128 - 256 and set(res["f.o_flag"][res.t >= 0.501]) == {0.0}


def test_fmi3_types_model_exchange(types3_fmu):
    block = FmuBlock("f", path=str(types3_fmu), start_values=T3_STARTS,
                     interface="model-exchange")
    res = run(types3_diagram(block), 1.0)
    # y32 = 2 x32 in float32, at the same instant (direct feedthrough)
    want = (np.float32(2.0) * res["x32.y"].astype(np.float32)).astype(float)
    assert np.array_equal(res["f.y32"], want)
    # der(s) = sum is constant over each step (the step sources switch at major steps),
    # so the exact solution is the running sum of dt * sum
    exact = np.concatenate([[0.0], np.cumsum(DT * res["f.sum"][:-1])])
    dev = float(np.max(np.abs(res["f.s"] - exact)) / np.max(np.abs(exact)))
    print(f"types3 FMU (FMI 3.0) ME: max relative |s - exact| = {dev:.3g}")
    assert dev <= 1e-12


def test_an_exported_diagram_fmu_runs_as_a_block(tmp_path):
    """``divesim fmu export`` of a part of tests/data/small.yaml (FMI 3.0): its dotted
    variable names (``g.u``) become ports (``g_u``); the block matches fmpy."""
    from fmu.export import export_fmu

    df = load(Path(__file__).parent / "data" / "small.yaml")
    path = export_fmu(df, tmp_path, inputs=["g.u"], outputs=["g.y"], fmi_version="3.0",
                      name="lag")
    block = FmuBlock("f", path=str(path), step=0.01)
    assert [p.name for p in block.inputs] == ["g_u"] and [p.name for p in block.outputs] == ["g_y"]
    d = Diagram("drive")
    d.add(REGISTRY["sine"]("u", amplitude=2.0, frequency=0.5))
    d.add(block)
    d.connect("u.y", "f.g_u")
    res = Simulator(d, 0.01, 3.0, "rk4").run()
    sig = np.zeros(len(res.t), dtype=[("time", float), ("g.u", float)])
    sig["time"], sig["g.u"] = res.t, res["u.y"]
    ref = fmpy.simulate_fmu(str(path), stop_time=3.0, output_interval=0.01, input=sig)
    dev = float(np.max(np.abs(res["f.g_y"] - ref["g.y"])))
    print(f"exported FMI 3.0 FMU as a block vs fmpy: max |dev| = {dev:.3g}")
    assert dev <= 1e-12 and np.ptp(res["f.g_y"]) > 0.5


# ------------------------------------------------------------------ rules and errors
@given(st.floats(min_value=-1e9, max_value=1e9, allow_nan=False))
def test_rounding_is_half_away_from_zero(v):
    want = int(Decimal(v).quantize(Decimal(1), rounding=ROUND_HALF_UP))
    assert round_half_away(v) == want


def test_rounding_examples_and_ranges():
    import ctypes
    assert [round_half_away(v) for v in (2.5, -2.5, 0.5, -0.5, 2.4999, -0.49)] == \
        [3, -3, 1, -1, 2, 0]
    assert to_integer(255.4, ctypes.c_uint8) == 255
    with pytest.raises(ValueError, match="outside the range 0 .. 255"):
        to_integer(255.5, ctypes.c_uint8)
    with pytest.raises(ValueError, match="not a finite number"):
        to_integer(float("nan"), ctypes.c_int32)
    assert [to_boolean(v) for v in (0.0, -0.0, 1.0, -1.0, 1e-300, 0.4)] == \
        [False, False, True, True, True, True]
    with pytest.raises(ValueError, match="NaN is neither true nor false"):
        to_boolean(float("nan"))


def test_bad_integer_input_names_the_port(types_fmu):
    block = FmuBlock("f", path=str(types_fmu), interface="model-exchange")
    d = Diagram("bad")
    d.add(REGISTRY["constant"]("c", value=3e9))
    d.add(REGISTRY["constant"]("z", value=0.0))
    d.add(block)
    d.connect("c.y", "f.n")
    d.connect("z.y", "f.u")
    d.connect("z.y", "f.b")
    with pytest.raises(SimulationError, match=r"block 'f' .*input 'n' \(Integer\) at t = 0 s: "
                                              r"3e\+09 rounds to 3000000000, outside the range"):
        run(d, 0.01)


def test_wired_string_port_is_a_clear_error_with_file_line(types_fmu, tmp_path):
    shutil.copy(types_fmu, tmp_path / "types.fmu")
    (tmp_path / "bad.yaml").write_text(
        "name: bad\nblocks:\n  c: {type: constant, value: 1}\n"
        "  f: {type: fmu, path: types.fmu}\nwires:\n  - c.y -> f.s\n"
        "simulation: {t_end: 0.1, dt: 0.01}\n")
    with pytest.raises((DiagramError, UserError),
                       match=r"bad.yaml:6.*no input port 's': input 's' of FMU types.fmu is of "
                             r"type String.*leave it unwired"):
        df = load(tmp_path / "bad.yaml")
        df.diagram.compile()


def test_start_values_are_type_checked(types_fmu):
    cases = {"m=2.5": r"'m' is an Integer, got 2.5",
             "flip=2": r"'flip' is a Boolean, give true or false",
             "m=true": r"'m' is an Integer, got True",
             "m=1e10": r"'m' is an Integer \(-2147483648 .. 2147483647\)",
             "k=abc": r"value of 'k': unknown name 'abc'",
             "ni=1": r"'ni' is an output, not a parameter"}
    for text, message in cases.items():
        with pytest.raises(DiagramError, match=r"block 'f' \(fmu '.*types.fmu'\): start_values: "
                                               + message):
            FmuBlock("f", path=str(types_fmu), start_values=text)


def test_model_exchange_refusals(types_fmu, plant2, tmp_path):
    with pytest.raises(DiagramError, match=r"parameter 'step' is the co-simulation "
                                           r"communication step.*remove 'step'"):
        FmuBlock("f", path=str(types_fmu), interface="model-exchange", step=0.01)
    events = repackage(plant2, tmp_path / "events.fmu", lambda xml: xml.replace(
        'numberOfEventIndicators="0"', 'numberOfEventIndicators="2"', 1))
    # event indicators (state events) need a variable-step run with events
    # (tests/test_fmu_events.py); the fixed-step solvers refuse the block
    d = Diagram()
    plant = d.add(FmuBlock("plant", path=str(events), interface="model-exchange"))
    d.add(REGISTRY["constant"]("c", value=0.0))
    for port in plant.inputs:
        d.connect("c.y", f"plant.{port.name}")
    with pytest.raises(DiagramError, match=r"block 'plant' \(fmu\) needs events: use a "
                                           r"variable-step solver \(solver: rk45\), not rk4"):
        Simulator(d, DT, 1.0)
    FmuBlock("plant", path=str(events))  # co-simulation still runs it
    stateless = repackage(types_fmu, tmp_path / "stateless.fmu", lambda xml: re.sub(
        r"<Derivatives>.*?</Derivatives>", "", xml, flags=re.S))
    with pytest.raises(DiagramError, match=r"stateless.fmu has no continuous states; the fmu "
                                           r"block runs Model Exchange FMUs with at least one "
                                           r"\(use interface: co-simulation\)"):
        FmuBlock("f", path=str(stateless), interface="model-exchange")

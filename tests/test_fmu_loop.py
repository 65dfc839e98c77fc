"""The closed loop with the exported plant FMU in place of the native plant block.

* Co-Simulation (the shipped diagram diagrams/anfsmc_dive_5m_fmu.yaml): with
  the discrete ANFSMC the stern plane is piecewise constant, so with the FMU's
  internal RK4 step h_int = dt = the communication step, the FMU does over
  each base step exactly what the framework's RK4 does with the native block
  (stage states x + (h/2) k, then x + h/6 (k1 + 2 k2 + 2 k3 + k4), in both
  codegen.py and model.c): the loops agree to rounding, far below 1e-9.
* Model Exchange: fmpy's CVode integrating the FMU under the stern-plane
  trajectory of the native loop reproduces its states to 1e-5.
* Paths in a diagram are relative to the diagram's folder; a missing FMU
  names the build command.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import fmpy
import numpy as np
import pytest
import yaml

import blocks  # noqa: F401
from blocks.cli import main as cli_main
from blocks.core.errors import DiagramError, UserError
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator
from blocks.auv import plant_fmu
from fmu.block import FmuBlock

DIAGRAMS = Path(__file__).resolve().parents[1] / "diagrams"
NATIVE = DIAGRAMS / "anfsmc_dive_5m.yaml"
SHIPPED = DIAGRAMS / "anfsmc_dive_5m_fmu.yaml"
STATES = ("z", "theta", "q")


@pytest.fixture(scope="module")
def fmu_path(tmp_path_factory) -> Path:
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("fmu_loop"))


def run(df, solver=None, **overrides):
    sim = {**df.simulation, **overrides}
    return Simulator(df.diagram, sim["dt"], sim["t_end"], solver or sim["solver"],
                     log_every=sim["log_every"]).run(seed=sim["seed"])


@pytest.fixture(scope="module")
def native():
    df = load(NATIVE)
    return df, run(df)


def test_shipped_diagram_is_the_native_one_with_the_fmu_plant():
    a = yaml.safe_load(NATIVE.read_text())
    b = yaml.safe_load(SHIPPED.read_text())
    assert a["blocks"]["plant"] == {"type": "auv_plant", "coefficients": "printed"}
    assert b["blocks"]["plant"]["type"] == "fmu"
    assert b["blocks"]["plant"]["start_values"] == {"h_int": a["simulation"]["dt"]}
    assert "step" not in b["blocks"]["plant"]  # the communication step is dt
    for key in ("wires", "simulation", "outputs"):
        assert a[key] == b[key], key
    assert {k: v for k, v in a["blocks"].items() if k != "plant"} == \
        {k: v for k, v in b["blocks"].items() if k != "plant"}


def test_fmu_loop_matches_the_native_loop_to_rounding(fmu_path, native):
    df_n, a = native
    df_f = load(SHIPPED, [f"plant.path={fmu_path}"])
    plant = df_f.diagram.blocks["plant"]
    b = run(df_f)
    assert plant._H == df_f.simulation["dt"] == 0.001  # communication step = dt = h_int
    assert df_f.simulation["solver"] == "rk4" and a.t.size == b.t.size == 3001
    assert a["plant.z"][-1] == pytest.approx(5.0, abs=1e-3)  # it does dive
    for s in STATES:
        assert np.max(np.abs(a[f"plant.{s}"] - b[f"plant.{s}"])) < 1e-12, s
    for signal in ("stern.y", "ctrl.S", "ctrl.K_p"):
        assert np.max(np.abs(a[signal] - b[signal])) < 1e-9, signal
    # the comparison is sharp: even Heun's method in the native loop is 1000x off
    c = run(df_n, solver="heun")
    assert np.max(np.abs(c["plant.z"] - b["plant.z"])) > 1e-9


def test_communication_step_of_the_controller_period_also_matches(fmu_path, native):
    """step = 10 ms = the ANFSMC period, h_int = dt: ten FMU RK4 substeps per doStep
    are the ten native RK4 steps under the same held stern plane (compared at the
    communication points; the FMU outputs are held in between)."""
    _, a = native
    df_f = load(SHIPPED, [f"plant.path={fmu_path}", "plant.step=0.01"])
    b = run(df_f)
    for s in STATES:
        assert np.max(np.abs(a[f"plant.{s}"] - b[f"plant.{s}"])) < 1e-12, s


def test_model_exchange_cvode_reproduces_the_native_loop(fmu_path, native):
    """The native loop's stern plane (held over each 10 ms sample) drives the
    FMU's Model Exchange interface under fmpy's CVode: same states to 1e-5."""
    df, a = native
    t, delta = a.t, a["stern.y"]
    assert df.simulation["log_every"] * df.simulation["dt"] == pytest.approx(0.01)
    # a step input: delta[k] on [t_k, t_k+1) (a repeated time is a discontinuity)
    times = np.repeat(t, 2)[1:]
    values = np.repeat(delta, 2)[:-1]
    signals = np.array(list(zip(times, values, np.zeros(times.size))),
                       dtype=[("time", float), ("delta", float), ("d_q", float)])
    res = fmpy.simulate_fmu(str(fmu_path), fmi_type="ModelExchange", solver="CVode",
                            relative_tolerance=1e-10, stop_time=float(t[-1]),
                            output_interval=0.01, input=signals, output=list(STATES))
    rows = np.searchsorted(res["time"], t + 1e-12) - 1  # the row at each t_k
    assert np.max(np.abs(res["time"][rows] - t)) < 1e-9
    errors = {s: float(np.max(np.abs(res[s][rows] - a[f"plant.{s}"]))) for s in STATES}
    assert max(errors.values()) < 1e-5, errors
    assert np.ptp(delta) > 0.1  # the stern plane does move (the input is exercised)


# ----------------------------------------------------------- finding the FMU

def test_relative_path_is_resolved_against_the_diagram_folder(fmu_path, tmp_path, monkeypatch):
    (tmp_path / "diagrams").mkdir()
    shutil.copy(SHIPPED, tmp_path / "diagrams" / SHIPPED.name)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    diagram = tmp_path / "diagrams" / SHIPPED.name
    with pytest.raises(UserError) as err:
        load(diagram)
    text = str(err.value)
    assert f"{SHIPPED.name}:16" in text and "block 'plant'" in text and "no such file" in text
    assert f"divesim fmu build --out {tmp_path / 'build'}" in text
    # what the message says, from the repository root: divesim fmu build --out build
    monkeypatch.chdir(tmp_path)
    with pytest.raises(UserError, match=r"no such file; build it with: divesim fmu build "
                                        r"--out build$"):
        load(Path("diagrams") / SHIPPED.name)
    assert cli_main(["fmu", "build", "--out", "build"]) == 0
    monkeypatch.chdir(elsewhere)  # the working directory does not matter
    df = load(diagram, ["simulation.t_end=0.5"])
    assert Path(df.diagram.blocks["plant"].path).resolve() == \
        (tmp_path / "build" / "AUVDiving.fmu").resolve()
    assert run(df)["plant.z"][-1] > 0.0
    # --set paths are relative to the diagram's folder too; absolute paths stay as they are
    shutil.copy(fmu_path, tmp_path / "diagrams" / "here.fmu")
    df = load(diagram, ["plant.path=here.fmu"])
    assert Path(df.diagram.blocks["plant"].path) == tmp_path / "diagrams" / "here.fmu"
    df = load(diagram, [f"plant.path={fmu_path}"])
    assert df.diagram.blocks["plant"].path == str(fmu_path)


def test_python_api_paths_are_relative_to_the_working_directory(fmu_path, monkeypatch):
    monkeypatch.chdir(fmu_path.parent)
    block = FmuBlock("plant", path="AUVDiving.fmu")
    assert block.model_description.modelName == "AUVDiving"
    with pytest.raises(DiagramError, match=r"no such file; build it with: divesim fmu build "
                                           r"--out out$"):
        FmuBlock("plant", path="out/AUVDiving.fmu")
    with pytest.raises(DiagramError) as err:
        FmuBlock("plant", path="other.fmu")  # not ours: no build hint
    assert str(err.value).endswith("no such file")


def test_cli_runs_the_shipped_diagram(fmu_path, tmp_path, capsys):
    code = cli_main(["run", str(SHIPPED), "--set", f"plant.path={fmu_path}",
                     "--set", "simulation.t_end=2", "--out", str(tmp_path / "out"),
                     "--no-progress"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "ran " in out and (tmp_path / "out" / "anfsmc_dive_5m_fmu.csv").is_file()


def test_benchmark_runs(fmu_path, capsys):
    """benchmarks/bench_fmu.py runs (its figure is printed, not asserted: shared machines)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "bench_fmu", Path(__file__).resolve().parents[1] / "benchmarks" / "bench_fmu.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    assert bench.run(str(fmu_path), repeat=1) == 0
    out = capsys.readouterr().out
    assert "plant cost ratio FMU / native" in out
    assert "C backend:      whole-loop ratio FMU / native" in out
    assert float(out.split("largest state difference")[1].strip()) < 1e-9

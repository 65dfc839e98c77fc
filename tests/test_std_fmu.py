"""Every block type of lookup/logic/nonlinear/discrete/delays in one exported FMU:
fmpy's validator accepts it, and fmpy's simulation matches the native run."""
from __future__ import annotations

import numpy as np
import pytest
import yaml
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from blocks.core import Simulator
from blocks.core.model.block import REGISTRY
from blocks.core.load.loader import load
from fmu.export import export_fmu

DIAGRAM = """
name: std_blocks
blocks:
  a: {type: sine, amplitude: 2.0, frequency: 0.4}
  b: {type: sine, amplitude: 1.0, frequency: 1.1, offset: 0.2}
  t1: {type: lookup_1d, breakpoints: [-1, 0, 1.5], table: [2, -1, 0.5], extrapolation: linear}
  t2: {type: lookup_2d, file: map.csv}
  q: {type: quantizer, interval: 0.25}
  sw: {type: switch, criterion: u2 > threshold, threshold: 0.1}
  mm: {type: min_max, function: max, n: 3}
  cmp: {type: compare_to_constant, operator: "<", constant: 0.5}
  rel: {type: relational_operator, operator: ">="}
  lg: {type: logic, operator: xor, n: 2}
  inv: {type: logic, operator: not}
  bl: {type: backlash, width: 0.6}
  dtf: {type: discrete_transfer_fcn, num: [0.3, 0.1], den: [1, -0.6], period: 0.05}
  dss: {type: discrete_state_space, A: [[0.5, 0.1], [0, 0.8]], B: [[1], [1]], C: [[1, -1]], D: [[0.1]]}
  pid: {type: discrete_pid, kp: 1, ki: 2, kd: 0.1, n: 20, method: trapezoidal, lower: -1, upper: 1, anti_windup: back_calculation, kb: 3}
  td: {type: transport_delay, delay: 0.123, initial: 0.5}
  tdp: {type: transport_delay, delay: 0.25, period: 0.1, initial: -0.5}
  rl: {type: relay, on_point: 0.3, off_point: -0.2, on_value: 2.0, off_value: -1.0}
wires:
  - a.y -> t1.u
  - a.y -> t2.u1
  - b.y -> t2.u2
  - a.y -> q.u
  - a.y -> sw.u1
  - b.y -> sw.u2
  - t1.y -> sw.u3
  - a.y -> mm.u1
  - b.y -> mm.u2
  - q.y -> mm.u3
  - a.y -> cmp.u
  - a.y -> rel.u1
  - b.y -> rel.u2
  - cmp.y -> lg.u1
  - rel.y -> lg.u2
  - a.y -> bl.u
  - a.y -> dtf.u
  - b.y -> dss.u
  - a.y -> pid.e
  - a.y -> td.u
  - lg.y -> inv.u
  - a.y -> tdp.u
  - a.y -> rl.u
simulation: {t_end: 3.0, dt: 0.01, solver: rk4}
"""
OUTPUTS = ["t1.y", "t2.y", "q.y", "sw.y", "mm.y", "cmp.y", "rel.y", "lg.y", "bl.y",
           "dtf.y", "dss.y", "pid.y", "td.y", "inv.y", "tdp.y", "rl.y"]


@pytest.fixture(scope="module")
def diagram(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("stdfmu")
    (tmp / "map.csv").write_text(",-1,0,2\n-2,1,0,3\n0,2,-1,0\n2,0,1,1\n")
    (tmp / "d.yaml").write_text(DIAGRAM)
    return tmp


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_every_new_block_exports_to_a_valid_fmu_that_matches_native(diagram, version):
    df = load(diagram / "d.yaml", check_wiring=False)
    fmu = export_fmu(df, diagram / version, outputs=OUTPUTS, fmi_version=version)
    assert validate_fmu(str(fmu)) == []
    native = Simulator(load(diagram / "d.yaml").diagram, 0.01, 3.0, "rk4").run()
    r = simulate_fmu(str(fmu), stop_time=3.0, output_interval=0.01)
    assert r["time"].size == native.t.size
    for name in OUTPUTS:
        assert np.ptp(native[name]) > 0, name  # each output moves
        np.testing.assert_allclose(r[name], native[name], rtol=1e-12, atol=1e-14, err_msg=name)


def std_types() -> set[str]:
    """The block types of DIAGRAM (test_cbackend's list of every std block counts them)."""
    return {spec["type"] for spec in yaml.safe_load(DIAGRAM)["blocks"].values()}


def test_the_diagram_holds_every_block_type_of_the_new_modules():
    modules = {f"blocks.std.{m}" for m in ("lookup", "logic", "nonlinear", "discrete", "delays")}
    # relay too; bouncing_ball needs events, which an exported FMU's fixed step has not
    assert std_types() >= {n for n, c in REGISTRY.items() if c.__module__ in modules} | {"relay"}


@pytest.mark.parametrize("solver", ["rk4", "heun"])
def test_c_backend_is_bit_identical_to_python(diagram, solver):
    d = load(diagram / "d.yaml").diagram
    runs = []
    for backend in ("python", "c"):
        sim = Simulator(d, 0.01, 3.0, solver, backend=backend)
        runs.append(sim.run())
    assert sim.c_python_only == {}
    for name in runs[0].names:
        np.testing.assert_array_equal(runs[1][name], runs[0][name], err_msg=name)


def test_every_new_block_runs_in_a_batch_on_both_backends(diagram):
    d = load(diagram / "d.yaml").diagram
    one = Simulator(d, 0.01, 3.0, "rk4").run()
    for backend in ("python", "c"):
        batch = Simulator(d, 0.01, 3.0, "rk4", lanes=2, backend=backend).run()
        for name in OUTPUTS:
            for lane in range(2):
                np.testing.assert_allclose(np.asarray(batch[name])[lane], one[name], rtol=1e-12,
                                           atol=1e-14, err_msg=f"{backend} {name}")

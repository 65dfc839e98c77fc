"""FMU export of vector ports: a port of width n is n variables port[1] ... port[n]."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from blocks.core.load.loader import load
from fmu.export import export_fmu

PLANT = """
name: vplant
blocks:
  plant: {type: state_space, vector_ports: true, A: [[-1, 0.5], [0, -2]],
          B: [[1, 0], [0, 1]], C: [[1, 0], [0, 1], [1, 1]], D: [[0, 0], [0, 0], [0, 0]]}
  K: {type: gain, k: [[2, 0, 1], [0, 3, 0]]}
wires:
  - plant.y -> K.u
simulation: {t_end: 5, dt: 0.01, solver: rk4}
"""


def test_vector_ports_export_as_structured_scalar_variables(tmp_path: Path):
    (tmp_path / "vplant.yaml").write_text(PLANT)
    df = load(tmp_path / "vplant.yaml", check_wiring=False)
    fmu = export_fmu(df, tmp_path, inputs=["plant.u"], outputs=["K.y", "plant.y[3]"])
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    assert md.variableNamingConvention == "structured"
    assert [v.name for v in md.modelVariables if v.causality in ("input", "output")] == [
        "plant.u[1]", "plant.u[2]", "K.y[1]", "K.y[2]", "plant.y[3]"]
    u = np.array([(0.0, 1.0, -2.0), (5.0, 1.0, -2.0)],
                 dtype=[("time", float), ("plant.u[1]", float), ("plant.u[2]", float)])
    r = simulate_fmu(str(fmu), stop_time=5.0, output_interval=0.01, input=u)
    # closed form: x2 = -(1 - e^-2t), x1' = -x1 + 0.5 x2 + 1
    t = r["time"]
    x2 = -(1 - np.exp(-2 * t))
    x1 = 0.5 * (1 - np.exp(-2 * t))  # solves x1' = -x1 + 0.5 x2 + 1, x1(0) = 0
    np.testing.assert_allclose(r["plant.y[3]"], x1 + x2, atol=1e-8)
    np.testing.assert_allclose(r["K.y[1]"], 2 * x1 + x1 + x2, atol=1e-8)
    np.testing.assert_allclose(r["K.y[2]"], 3 * x2, atol=1e-8)


ROUTING = """
name: routing
blocks:
  a: {type: sine, amplitude: 2.0, frequency: 0.4}
  b: {type: constant, value: [1.5, -0.5]}
  m: {type: mux, n: 2}
  sel: {type: selector, indices: [3, 1, 3]}
  dm: {type: demux, widths: [2, 1]}
wires:
  - a.y -> m.u1
  - b.y -> m.u2
  - m.y -> sel.u
  - sel.y -> dm.u
simulation: {t_end: 2.0, dt: 0.01, solver: rk4}
"""


def test_mux_selector_demux_export_to_a_valid_fmu(tmp_path: Path):
    (tmp_path / "routing.yaml").write_text(ROUTING)
    df = load(tmp_path / "routing.yaml", check_wiring=False)
    fmu = export_fmu(df, tmp_path, outputs=["m.y", "dm.y1", "dm.y2"])
    assert validate_fmu(str(fmu)) == []
    r = simulate_fmu(str(fmu), stop_time=2.0, output_interval=0.01)
    a = 2.0 * np.sin(2 * np.pi * 0.4 * r["time"])
    np.testing.assert_allclose(r["m.y[1]"], a, atol=1e-12)
    np.testing.assert_array_equal(r["m.y[2]"], 1.5)
    np.testing.assert_array_equal(r["m.y[3]"], -0.5)
    # sel.y = (m3, m1, m3) -> dm.y1 = (m3, m1), dm.y2 = m3
    np.testing.assert_array_equal(r["dm.y1[1]"], -0.5)
    np.testing.assert_allclose(r["dm.y1[2]"], a, atol=1e-12)
    np.testing.assert_array_equal(r["dm.y2"], -0.5)


def test_unknown_output_suggests_the_vector_port(tmp_path: Path):
    import pytest
    from blocks.core.errors import UserError
    (tmp_path / "vplant.yaml").write_text(PLANT)
    df = load(tmp_path / "vplant.yaml", check_wiring=False)
    with pytest.raises(UserError, match=r"did you mean 'K\.y'\?"):
        export_fmu(df, tmp_path, outputs=["K.yy"])

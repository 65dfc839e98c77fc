"""Results people read: plot labels, inverted axes and limits, final values and
metrics from ``outputs``, the Result API, and the small fixes of issue 11."""
from __future__ import annotations

import io
import json
import re
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from blocks.core import Diagram, simulate  # noqa: E402
from blocks.core.model.block import REGISTRY  # noqa: E402
from blocks.core.io.plot import draw_panel  # noqa: E402
from blocks.std.dynamic import StateSpace  # noqa: E402
from blocks.std.sources import Constant, Clock  # noqa: E402

REPO = Path(__file__).resolve().parents[1]

# e = 1 - t on [0, 2]: ISE = 2/3, IAE = 1, ITAE = int t|1-t| = 1; max |t| = 2
RAMP = """\
name: ramp
blocks:
  one: {type: constant, value: 1.0}
  clk: {type: clock}
  g:   {type: gain, k: 1.0}
wires:
  - clk.y -> g.u
simulation: {t_end: 2.0, dt: 0.001}
outputs:
  log: [g.y]
  final: [clk.y]
  metrics:
    - {metric: ise, signal: clk.y, reference: one.y}
    - {metric: iae, signal: clk.y, reference: one.y}
    - {metric: itae, signal: clk.y, reference: one.y}
    - {metric: max_abs, signal: clk.y, name: biggest}
  plot:
    - {title: time, signals: [{signal: clk.y, label: the clock}], invert: true, limits: [0, 2]}
"""


def write(tmp_path, text, name="ramp.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_run_prints_finals_and_metrics_and_writes_them_into_the_json(cli, tmp_path):
    code, out, err = cli("run", write(tmp_path, RAMP), "--out", tmp_path / "o", "--no-progress")
    assert code == 0, err
    assert re.search(r"final the clock \(clk\.y\) = 2\b", out)
    values = json.loads((tmp_path / "o" / "ramp.json").read_text())["metrics"]
    assert values["ise"] == pytest.approx(2 / 3, abs=1e-6)
    assert values["iae"] == pytest.approx(1.0, abs=1e-6)
    assert values["itae"] == pytest.approx(1.0, abs=1e-6)
    assert values["biggest"] == 2.0
    for key in values:
        assert re.search(rf"^  {key} = ", out, re.M)


@pytest.mark.parametrize("old, new, words", [
    ("metric: ise,", "metric: isee,", ["unknown metric 'isee'", "did you mean 'ise'"]),
    ("{metric: max_abs, signal: clk.y,", "{metric: overshoot, signal: clk.y,", ["needs a reference"]),
    ("{metric: max_abs, signal: clk.y,", "{metric: max_abs, signal: clk.y, reference: one.y,",
     ["takes no reference"]),
    ("signal: clk.y, reference: one.y}\n    - {metric: iae",
     "signal: clk.yy, reference: one.y}\n    - {metric: iae", ["no signal 'clk.yy'"]),
    ("final: [clk.y]", "final: [clk.z]", ["outputs.final", "no signal 'clk.z'"]),
])
def test_bad_outputs_name_the_line(cli, tmp_path, old, new, words):
    assert RAMP.count(old) == 1
    text = RAMP.replace(old, new)
    line = next(i + 1 for i, s in enumerate(text.splitlines()) if new.split("\n")[0] in s)
    code, out, err = cli("run", write(tmp_path, text), "--out", tmp_path / "o", "--no-progress")
    assert code == 2 and "Traceback" not in err
    assert f"ramp.yaml:{line}:" in err
    for w in words:
        assert w in err


def test_panel_labels_invert_and_limits():
    fig, ax = plt.subplots()
    t = np.linspace(0, 1, 11)
    draw_panel(ax, t, {"p.z": t, "r.y": 0 * t + 1},
               {"signals": [{"signal": "p.z", "label": "depth"}, "r.y"], "invert": True,
                "limits": [-0.5, 1.5], "scale": 2.0})
    labels = [text.get_text() for text in ax.get_legend().get_texts()]
    assert labels == ["depth", "r.y", "limits"]
    assert ax.yaxis_inverted()
    dashed = [ln for ln in ax.get_lines() if ln.get_linestyle() == "--"]
    assert sorted(ln.get_ydata()[0] for ln in dashed) == [-0.5, 1.5]
    np.testing.assert_array_equal(ax.get_lines()[0].get_ydata(), 2 * t)
    plt.close(fig)


def test_shipped_diagrams_invert_depth_and_draw_the_stern_limits():
    import yaml
    for path in sorted((REPO / "diagrams").glob("*.yaml")):
        panels = yaml.safe_load(path.read_text())["outputs"]["plot"]
        depth = next(p for p in panels if p["title"].startswith("Depth"))
        assert depth.get("invert") is True, path.name
        assert all(isinstance(s, dict) and s.get("label") for s in depth["signals"])
        stern = next(p for p in panels if p["title"].startswith("Stern"))
        assert stern["limits"] == [-25, 25], path.name


def ramp_result():
    d = Diagram("r")
    d.add(Clock("clk"))
    d.add(Constant("one", value=1.0))
    return simulate(d, t_end=1.0, dt=0.25)


def test_result_names_is_a_property_and_to_csv_round_trips(tmp_path):
    res = ramp_result()
    assert res.names == ["clk.y", "one.y"]
    text = res.to_csv(tmp_path / "r.csv")
    assert (tmp_path / "r.csv").read_text() == text
    assert text.splitlines()[0] == "t,clk.y,one.y"
    table = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1)
    np.testing.assert_array_equal(table[:, 0], res.t)
    np.testing.assert_array_equal(table[:, 1], res["clk.y"])


def test_result_to_dataframe_and_plot(tmp_path):
    pd = pytest.importorskip("pandas")
    res = ramp_result()
    frame = res.to_dataframe()
    assert isinstance(frame, pd.DataFrame) and list(frame.columns) == res.names
    np.testing.assert_array_equal(frame.index.to_numpy(), res.t)
    np.testing.assert_array_equal(frame["clk.y"].to_numpy(), res["clk.y"])
    png = res.plot(path=tmp_path / "r.png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and (tmp_path / "r.png").read_bytes() == png
    with pytest.raises(KeyError, match="did you mean 'clk.y'"):
        res.plot([{"signals": ["clk.yy"]}])


def test_to_dataframe_without_pandas_gives_the_pip_command(monkeypatch):
    import sys
    from blocks.core.errors import UserError
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(UserError, match=re.escape("pip install 'divesim[pandas]'")):
        ramp_result().to_dataframe()


def test_blocks_state_space_names_the_ports_of_several_inputs(cli):
    code, out, _ = cli("blocks", "state_space")
    assert code == 0
    assert "u1 ... um" in out and "y1 ... yp" in out
    # what it promises is what a block with two inputs and two outputs has
    blk = StateSpace("ss", A=[[-1.0]], B=[[1.0, 2.0]], C=[[1.0], [2.0]], D=[[0.0, 0.0]] * 2)
    assert [p.name for p in blk.inputs] == ["u1", "u2"]
    assert [p.name for p in blk.outputs] == ["y1", "y2"]


def test_block_class_names_match_their_yaml_types():
    from blocks.std import sources
    assert REGISTRY["noise"] is sources.Noise and sources.GaussianNoise is sources.Noise
    abbreviations = {"zoh": "ZeroOrderHold"}  # Simulink's name for the block
    for type_name, cls in REGISTRY.items():
        if cls.__module__.startswith("blocks.std"):
            camel = "".join(w.capitalize() for w in type_name.split("_"))
            assert cls.__name__.lower() == abbreviations.get(type_name, camel).lower(), type_name


def test_no_file_mentions_notes_md():
    tracked = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                             check=True).stdout.split()
    files = [REPO / f for f in tracked if Path(f).suffix in (".md", ".py", ".yaml", ".c", ".h")
             and Path(f).name != "test_outputs.py"]
    assert [str(p) for p in files if "NOTES" in p.read_text(errors="ignore")] == []
    notes = (REPO / "docs" / "paper-notes.md").read_text()
    for fact in ["-3.4533", "-76.18", "s^2 + (Ki/Kd) s - u0 Kp / Kd", "h³/(3 u0)",
                 "h²/(2 u0)", "6.28 m/s", "|z'| = u0 |sin(theta)| <= u0"]:
        assert fact in notes


def test_docs_first_example_dives_to_the_reference(cli, tmp_path):
    text = (REPO / "docs" / "diagram-format.md").read_text()
    example = text.split("```yaml\n")[1].split("```")[0]
    code, out, err = cli("run", write(tmp_path, example, "doc.yaml"), "--out", tmp_path / "o",
                         "--no-progress", "--set", "simulation.t_end=30")
    assert code == 0, err
    data = np.load(tmp_path / "o" / "pd_dive_5m.npz")  # named by its name: key
    assert data["plant.z"].min() > -1e-9  # never above the surface
    assert abs(data["plant.z"][-1] - 5.0) < 1e-3
    assert "warning" not in out

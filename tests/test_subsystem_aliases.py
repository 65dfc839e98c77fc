"""A subsystem's declared ports are signal names: in plots, finals, metrics, linearize
points, optimize's --track and draw's labels, without adding log columns."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from blocks.app.draw_command import draw
from blocks.core.load.loader import load

DATA = Path(__file__).resolve().parent / "data" / "subsystem_alias"


@pytest.fixture
def top(tmp_path):
    for f in DATA.glob("*.yaml"):
        shutil.copy(f, tmp_path / f.name)
    return tmp_path / "top.yaml"


def test_the_flattened_diagram_records_its_ports_as_aliases(top):
    d = load(top).diagram
    assert d.aliases == {"speed.u": "speed.sat.y", "speed.r": "ref.y", "speed.y": "motor.y"}
    assert d.signal("speed.u") == "speed.sat.y" and d.signal("motor.y") == "motor.y"


def test_outports_in_plots_finals_and_metrics(top, cli, tmp_path):
    code, out, err = cli("run", top, "--out", tmp_path / "out", "--plot")
    assert code == 0, err
    assert "final speed.u = " in out and (tmp_path / "out" / "top.png").is_file()
    data = np.load(tmp_path / "out" / "top.npz")
    assert "speed.u" not in data.files and "speed.sat.y" in data.files   # no new columns
    meta = json.loads((tmp_path / "out" / "top.json").read_text())
    assert meta["metrics"]["max_abs"] == pytest.approx(np.abs(data["speed.sat.y"]).max())


def test_ports_as_linearize_points(top, cli):
    code, out, err = cli("linearize", top, "--input", "speed.r", "--output", "speed.u",
                         "--open", "speed.u")
    assert code == 0, err
    assert "from speed.err.u1 (added) to speed.sat.y" in out and "phase margin" in out


def test_ports_in_optimize_track(top, cli, tmp_path):
    code, out, err = cli("optimize", top, "--param", "ref.final=0.5:2", "--cost", "ise",
                         "--track", "motor.y:speed.r", "--actuator", "speed.u", "--popsize", 3,
                         "--maxiter", 1, "--no-plot", "--no-progress", "--no-polish",
                         "--out", tmp_path / "opt")
    assert code == 0, err


def test_draw_labels_a_collapsed_subsystem_with_its_declared_ports(top):
    lay, _ = draw(load(top).diagram)
    assert lay.nodes["speed"].inputs == ["r", "y"] and lay.nodes["speed"].outputs == ["u"]



def test_a_port_the_subsystem_does_not_declare_names_the_ports_it_has(cli, repo):
    code, _, err = cli("linearize", repo / "diagrams" / "anfsmc_dive_5m_sub.yaml",
                       "--output", "auto.u", "--input", "ref.y")
    assert code == 2 and "Traceback" not in err
    assert "subsystem 'auto' has no port 'u' (its ports: auto.S, auto.delta" in err

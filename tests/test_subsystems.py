"""Subsystems: a diagram file as a block, flattened at load time."""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from blocks.batch.batch import batch_run
from blocks.batch.variants import SweepSpec, check_buildable, make_plan, parse_arg
from blocks.core.errors import UserError
from blocks.core.load.loader import load
from blocks.app.runner import simulator_for

ROOT = Path(__file__).resolve().parents[1]
SHORT = ["simulation.t_end=8"]


def run(path, overrides=()):
    df = load(path, list(overrides))
    return df, simulator_for(df).run(seed=int(df.simulation["seed"]))


def test_shipped_subsystem_diagram_is_bit_identical_to_the_flat_one():
    flat_df, flat = run(ROOT / "diagrams" / "anfsmc_dive_5m.yaml", SHORT)
    sub_df, sub = run(ROOT / "diagrams" / "anfsmc_dive_5m_sub.yaml", SHORT)
    assert sorted(sub_df.diagram.blocks) == ["auto.ctrl", "auto.stern", "dq", "plant", "ref"]
    renamed = {n.replace("auto.", "", 1): n for n in sub.signals}
    assert sorted(renamed) == sorted(flat.signals)
    np.testing.assert_array_equal(sub.t, flat.t)
    for name, sub_name in renamed.items():
        np.testing.assert_array_equal(sub[sub_name], flat[name], err_msg=name)
    assert flat["plant.z"][-1] > 3.5   # it dives (a real run, not two empty ones)


def test_subsystem_parameters_are_overridable_from_the_parent():
    path = ROOT / "diagrams" / "anfsmc_dive_5m_sub.yaml"
    _, res = run(path, SHORT + ["auto.params.limit=10*deg"])
    peak = np.max(np.abs(res["auto.stern.y"]))
    assert peak == pytest.approx(math.radians(10), rel=1e-12)   # the limit is reached, not passed
    _, res = run(path, SHORT)
    assert np.max(np.abs(res["auto.stern.y"])) == pytest.approx(math.radians(25), rel=1e-12)


# ---------------------------------------------------------------- a small family of files
LEAF = """\
inports: [u]
outports: {y: g.y}
parameters: {k: 2.0}
blocks:
  g: {type: gain, k: k}
wires:
  - in.u -> g.u
"""
MIDDLE = """\
inports: [u]
outports: {y: x.y, raw: inner.y}
parameters: {k: 1.0, rate: 3.0}
blocks:
  inner: {type: subsystem, file: leaf.yaml, params: {k: k * rate}}
  x: {type: integrator}
wires:
  - in.u -> inner.u
  - inner.y -> x.u
"""
TOP = """\
parameters: {a: 0.5}
blocks:
  ref: {type: step, final: 1.0}
  mid: {type: subsystem, file: sub/middle.yaml, params: {k: a}}
  out: {type: gain, k: 1.0}
wires:
  - ref.y -> mid.u
  - mid.y -> out.u
simulation: {t_end: 1.0, dt: 0.01, solver: rk4}
"""


@pytest.fixture
def family(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "leaf.yaml").write_text(LEAF)
    (tmp_path / "sub" / "middle.yaml").write_text(MIDDLE)
    (tmp_path / "top.yaml").write_text(TOP)
    return tmp_path


def test_nested_subsystems_flatten_with_path_names_and_parameters(family):
    df, res = run(family / "top.yaml")
    assert sorted(df.diagram.blocks) == ["mid.inner.g", "mid.x", "out", "ref"]
    # y = integral of (a * rate) * step = 1.5 t
    np.testing.assert_allclose(res["out.y"], 1.5 * res.t, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(res["mid.inner.g.y"], 1.5, rtol=1e-15)
    _, res = run(family / "top.yaml", ["params.a=2", "mid.params.rate=0.25"])
    np.testing.assert_allclose(res["out.y"], 0.5 * res.t, rtol=1e-12, atol=1e-12)


def test_a_swept_parent_parameter_flows_into_subsystems(family):
    df = load(family / "top.yaml")
    plan = make_plan(df, SweepSpec(axes=[parse_arg("params.a=[0.5,1,2]")]))
    check_buildable(df, plan, ["out.y"])
    res = batch_run(df.data, df.path, df.simulation, plan.values, plan.seeds, ["out.y"])
    for i, a in enumerate(plan.values["params.a"]):
        np.testing.assert_allclose(res["out.y"][i], 3.0 * a * res.t, rtol=1e-12, atol=1e-12)


def error_of(path, overrides=()):
    with pytest.raises(UserError) as info:
        load(path, list(overrides))
    return str(info.value)


def line_of(path, text):
    return next(i + 1 for i, line in enumerate(Path(path).read_text().splitlines())
                if text in line)


@pytest.mark.parametrize("where,old,new,at,words", [
    # (file edited, old text, new text, file:line expected (file, text on that line), words)
    ("top.yaml", "file: sub/middle.yaml", "file: sub/nope.yaml", ("top.yaml", "mid:"),
     ["no such file 'sub/nope.yaml'"]),
    ("top.yaml", "ref.y -> mid.u", "ref.y -> mid.uu", ("top.yaml", "mid.uu"),
     ["subsystem 'mid'", "no inport 'uu'", "did you mean 'u'"]),
    ("top.yaml", "mid.y -> out.u", "mid.yy -> out.u", ("top.yaml", "mid.yy"),
     ["no outport 'yy'", "did you mean 'y'"]),
    ("top.yaml", "params: {k: a}", "params: {kk: a}", ("top.yaml", "mid:"),
     ["no parameter 'kk'", "did you mean 'k'"]),
    ("top.yaml", "params: {k: a}", "params: {k: b}", ("top.yaml", "mid:"),
     ["'k' of subsystem 'mid'", "unknown name 'b'"]),
    ("top.yaml", "  - ref.y -> mid.u\n", "", ("top.yaml", "mid:"),
     ["inport 'mid.u'", "not connected"]),
    ("sub/middle.yaml", "x: {type: integrator}", "x: {type: integrator, initiall: 1}",
     ("sub/middle.yaml", "initiall"), ["'initiall'", "did you mean 'initial'"]),
    ("sub/middle.yaml", "in.u -> inner.u", "in.v -> inner.u", ("sub/middle.yaml", "in.v"),
     ["no inport 'v'"]),
    ("sub/middle.yaml", "raw: inner.y", "raw: inner.z", ("sub/middle.yaml", "raw:"),
     ["no outport 'z'"]),
    ("sub/leaf.yaml", "outports: {y: g.y}", "outports: {y: g.q}", ("sub/leaf.yaml", "outports"),
     ["outport 'y'", "no output port 'q'"]),
    ("sub/leaf.yaml", "outports: {y: g.y}", "outports: {y: h.y}", ("sub/leaf.yaml", "outports"),
     ["no block named 'h'", "valid: g"]),
    ("sub/leaf.yaml", "g: {type: gain, k: k}", "g: {type: gain, k: kk}", ("sub/leaf.yaml", "g:"),
     ["unknown name 'kk'"]),
    ("sub/middle.yaml", "rate: 3.0}", "rate: 2 * rate}", ("sub/middle.yaml", "param"),
     ["cycle: rate -> rate"]),
    ("sub/leaf.yaml", "  g: {type: gain, k: k}", "  g: {type: gian, k: k}",
     ("sub/leaf.yaml", "gian"), ["unknown block type 'gian'"]),
])
def test_subsystem_errors_point_into_the_right_file_and_line(family, where, old, new, at, words):
    path = family / where
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new))
    msg = error_of(family / "top.yaml")
    file, marker = at
    expected = f"{family / file}:{line_of(family / file, marker)}:"
    assert msg.startswith(expected), (msg, expected)
    for w in words:
        assert w in msg, msg


def test_recursive_inclusion_is_an_error_naming_the_cycle(family):
    leaf = family / "sub" / "leaf.yaml"
    leaf.write_text(LEAF.replace("  g: {type: gain, k: k}",
                                 "  g: {type: gain, k: k}\n  again: {type: subsystem, file: middle.yaml}"))
    msg = error_of(family / "top.yaml")
    assert msg.startswith(f"{leaf}:"), msg
    assert "recursive inclusion middle.yaml -> leaf.yaml -> middle.yaml" in msg
    (family / "self.yaml").write_text(TOP.replace("file: sub/middle.yaml", "file: self.yaml"))
    assert "recursive inclusion self.yaml -> self.yaml" in error_of(family / "self.yaml")


def test_a_subsystem_file_alone_is_not_a_runnable_diagram(family):
    msg = error_of(family / "sub" / "leaf.yaml")
    assert "it is a subsystem" in msg


def test_cli_runs_the_shipped_subsystem_diagram(tmp_path):
    r = subprocess.run([sys.executable, "-m", "blocks", "run",
                        str(ROOT / "diagrams" / "anfsmc_dive_5m_sub.yaml"), "--set",
                        "simulation.t_end=1", "--set", "auto.params.limitt=1", "--out",
                        str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "--set 'auto.params.limitt=1'" in r.stderr and "did you mean 'limit'" in r.stderr


# ---------------------------------------------------------------- hypothesis
@settings(max_examples=25, deadline=None)
@given(st.lists(st.floats(-4, 4, allow_nan=False).filter(lambda v: abs(v) > 1e-3),
                min_size=1, max_size=5))
def test_a_chain_of_nested_gain_subsystems_multiplies(tmp_path_factory, gains):
    """Level i wraps level i+1 and a gain k_i: the output is the product of the gains."""
    folder = tmp_path_factory.mktemp("chain")
    n = len(gains)
    for i, k in enumerate(gains):
        inner = (f"  inner: {{type: subsystem, file: level{i + 1}.yaml}}\n" if i + 1 < n else "")
        wires = ("  - in.u -> g.u\n  - g.y -> inner.u\n" if i + 1 < n else "  - in.u -> g.u\n")
        out = "inner.y" if i + 1 < n else "g.y"
        (folder / f"level{i}.yaml").write_text(
            f"inports: [u]\noutports: {{y: {out}}}\nparameters: {{k: {k!r}}}\n"
            f"blocks:\n  g: {{type: gain, k: k}}\n{inner}wires:\n{wires}")
    (folder / "top.yaml").write_text(
        "blocks:\n  c: {type: constant, value: 1.0}\n  s: {type: subsystem, file: level0.yaml}\n"
        "  o: {type: gain, k: 1}\nwires:\n  - c.y -> s.u\n  - s.y -> o.u\n"
        "simulation: {t_end: 0.01, dt: 0.01}\n")
    df, res = run(folder / "top.yaml")
    assert f"s{'.inner' * (n - 1)}.g" in df.diagram.blocks
    assert res["o.y"][-1] == pytest.approx(float(np.prod(gains)), rel=1e-12)

"""The parameters: section: named values, their use in blocks, --set params.NAME, sweeps."""
from __future__ import annotations

import math
import re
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

LAG = """\
name: lag_demo
parameters:
  K: 2.0
  tau: 0.5
  gain: K/tau          # a parameter using others
  den: [tau, 1]        # a list parameter, used whole
blocks:
  ref: {type: step, final: 1.0}
  err: {type: sum, signs: "+-"}
  rate: {type: gain, k: 1/tau}
  x: {type: integrator}
  k: {type: gain, k: gain * tau}
  g: {type: transfer_fcn, num: [1], den: den}
wires:
  - ref.y -> err.u1, g.u
  - x.y -> err.u2, k.u
  - err.y -> rate.u
  - rate.y -> x.u
simulation: {t_end: 2.0, dt: 0.001, solver: rk4}
"""


def write(tmp_path, text, name="d.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def run(path, overrides=()):
    df = load(path, list(overrides))
    return simulator_for(df).run(seed=0)


def lag(t, K, tau):
    return K * (1.0 - np.exp(-t / tau))   # the analytic step response of K/(tau s + 1)


def test_parameters_flow_into_blocks_and_overrides(tmp_path):
    path = write(tmp_path, LAG)
    res = run(path)
    assert np.allclose(res["x.y"], lag(res.t, 1.0, 0.5), atol=1e-9)
    assert np.allclose(res["g.y"], lag(res.t, 1.0, 0.5), atol=1e-9)   # den: [tau, 1]
    assert np.allclose(res["k.y"], res["x.y"] * 2.0, rtol=1e-12)   # gain*tau = K
    res = run(path, ["params.K=3", "params.tau=0.25"])   # derived values follow
    assert np.allclose(res["x.y"], lag(res.t, 1.0, 0.25), atol=1e-8)
    assert np.allclose(res["g.y"], lag(res.t, 1.0, 0.25), atol=1e-8)
    assert np.allclose(res["k.y"], res["x.y"] * 3.0, rtol=1e-12)
    res = run(path, ["params.K=2*tau"])   # an override may use other parameters
    assert np.allclose(res["k.y"], res["x.y"] * 1.0, rtol=1e-12)


def test_name_key_names_the_results(tmp_path):
    path = write(tmp_path, LAG, "file_name.yaml")
    out = subprocess.run([sys.executable, "-m", "blocks", "run", str(path), "--no-progress"],
                         capture_output=True, text=True, cwd=tmp_path, check=True).stdout
    assert (tmp_path / "results" / "lag_demo" / "lag_demo.csv").is_file(), out
    assert "ran lag_demo" in out
    assert load(path).diagram.name == "lag_demo"


@pytest.mark.parametrize("text_change,line,words", [
    (("gain: K/tau", "gain: K/taux"), 5, ["gain", "'taux'", "did you mean 'tau'"]),
    (("K: 2.0", "K: gain*2"), 3, ["cycle", "K -> gain -> K"]),
    (("K: 2.0", "K: K+1"), 3, ["cycle", "K -> K"]),
    (("k: gain * tau}", "k: gainn * tau}"), 12, ["'k'", "'gainn'", "did you mean 'gain'"]),
    (("k: gain * tau}", "k: den}"), 12, ["'den' is a list"]),
    (("  K: 2.0", "  pi: 2.0"), 3, ["hides the built-in pi"]),
    (("  K: 2.0", "  K: true"), 3, ["parameters.K", "not of type"]),
])
def test_parameter_mistakes_are_file_line_errors(tmp_path, text_change, line, words):
    old, new = text_change
    assert old in LAG
    path = write(tmp_path, LAG.replace(old, new, 1))
    with pytest.raises(UserError) as info:
        load(path)
    msg = str(info.value)
    assert msg.startswith(f"{path}:{line}:"), msg
    for w in words:
        assert w in msg, msg


@pytest.mark.parametrize("override,words", [
    ("params.KK=1", ["--set 'params.KK=1'", "did you mean 'K'"]),
    ("params.K=KK", ["--set 'params.K=KK'", "unknown name 'KK'"]),
    ("params.K=gain", ["--set 'params.K=gain'", "cycle"]),
    ("g.numm=[1]", ["--set 'g.numm=[1]'", "did you mean 'num'"]),
    ("ref.final=[1, 2]", ["--set 'ref.final=[1, 2]'", "must be a number"]),
    ("simulation.dtt=0.1", ["--set 'simulation.dtt=0.1'", "did you mean 'dt'"]),
    ("k.k=pi/", ["--set 'k.k=pi/'", "pi/"]),
])
def test_set_mistakes_are_option_errors_not_file_lines(tmp_path, override, words):
    path = write(tmp_path, LAG)
    with pytest.raises(UserError) as info:
        load(path, [override])
    msg = str(info.value)
    assert not msg.startswith(str(path)), msg
    for w in words:
        assert w in msg, msg


def test_sweep_of_a_named_parameter_flows_into_every_use(tmp_path):
    path = write(tmp_path, LAG)
    df = load(path)
    spec = SweepSpec(axes=[parse_arg("params.K=[0.5,1,4]"), parse_arg("params.tau=[0.25,1]")])
    plan = make_plan(df, spec)
    g = load(path, ["g.den=[1, 1]"])
    check_buildable(g, make_plan(g, spec), ["x.y", "k.y"])
    check_buildable(df, plan, ["x.y", "k.y"])  # tau reaches g's den: a list per variant
    both = batch_run(df.data, df.path, df.simulation, plan.values, plan.seeds, ["g.y"])
    for i in range(plan.n):
        sets = [f"params.{k}={float(plan.values['params.' + k][i])!r}" for k in ("K", "tau")]
        np.testing.assert_array_equal(both["g.y"][i], run(path, sets)["g.y"])
    res = batch_run(g.data, g.path, g.simulation, plan.values, plan.seeds, ["x.y", "k.y"])
    for i in range(plan.n):
        K, tau = float(plan.values["params.K"][i]), float(plan.values["params.tau"][i])
        assert np.allclose(res["x.y"][i], lag(res.t, 1.0, tau), atol=1e-7)
        assert np.allclose(res["k.y"][i], K * res["x.y"][i], rtol=1e-12)
        one = run(path, ["g.den=[1, 1]", f"params.K={K!r}", f"params.tau={tau!r}"])
        assert np.allclose(res["k.y"][i], one["k.y"], rtol=0, atol=1e-14)


@pytest.mark.parametrize("arg,words", [
    ("params.KK=[1,2]", ["no parameter 'KK'", "did you mean 'K'"]),
    ("params.den=[1,2]", ["list parameter"]),
])
def test_sweep_of_a_named_parameter_is_checked(tmp_path, arg, words):
    df = load(write(tmp_path, LAG))
    with pytest.raises(UserError) as info:
        plan = make_plan(df, SweepSpec(axes=[parse_arg(arg)]))
        check_buildable(df, plan, ["g.y"])
    for w in words:
        assert w in str(info.value), str(info.value)


def test_cli_sweep_of_a_named_parameter(tmp_path):
    path = write(tmp_path, LAG)
    r = subprocess.run([sys.executable, "-m", "blocks", "sweep", str(path), "--sweep",
                        "params.K=[1,2]", "--output", "x.y", "--reference", "ref.y",
                        "--control", "k.y", "--scheduler", "none", "--no-plot", "--no-progress",
                        "--out", str(tmp_path / "sw")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    table = (tmp_path / "sw" / "lag_demo_sweep.csv").read_text()
    assert "params.K" in table.splitlines()[0]


# ---------------------------------------------------------------- hypothesis
NAMES = [f"p{i}" for i in range(6)]


@st.composite
def sections(draw):
    """A parameters section whose p_i use only p_j with j < i (no cycle), and the
    Python values of its expressions (the reference)."""
    section, values = {}, {}
    for i, name in enumerate(NAMES[:draw(st.integers(1, len(NAMES)))]):
        terms = [repr(draw(st.floats(-100, 100, allow_nan=False)))]
        for _ in range(draw(st.integers(0, 3))):
            op = draw(st.sampled_from(["+", "-", "*"]))
            ref = draw(st.sampled_from(NAMES[:i] or ["2.5"]))
            terms.append(f"{op} {ref}")
        section[name] = " ".join(terms)
        values[name] = eval(section[name], {}, dict(values))  # noqa: S307 (the reference)
    return section, values


@settings(max_examples=60, deadline=None)
@given(sections())
def test_parameter_values_match_python(section_values):
    from blocks.core.model.parameters import evaluate_section
    section, values = section_values
    env = evaluate_section(dict(reversed(list(section.items()))), lambda p: None)
    for name, v in values.items():
        assert env[name] == pytest.approx(v, rel=1e-12, abs=1e-9)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 5), st.data())
def test_any_cycle_is_found_and_named(n, data):
    from blocks.core.model.parameters import evaluate_section
    cycle = data.draw(st.permutations(NAMES[:n]))
    section = {cycle[i]: f"1 + {cycle[(i + 1) % n]}" for i in range(n)}
    section["free"] = "3"
    with pytest.raises(UserError) as info:
        evaluate_section(section, lambda p: None)
    m = re.search(r"cycle: ([\w >-]+);", str(info.value))
    found = m.group(1).split(" -> ")
    assert found[0] == found[-1] and sorted(found[:-1]) == sorted(cycle)


def test_optimize_tunes_a_named_parameter(cli, tmp_path):
    """k.y = K (1 - exp(-t/tau)); the K minimising the ISE of k.y - 1.5 over [0, 2] is
    1.5 * int(x) / int(x^2) (least squares), computed here in closed form."""
    path = write(tmp_path, LAG)
    code, out, err = cli("optimize", path, "--param", "params.K=0.5:3", "--cost",
                         "ise(k.y - 1.5)", "--maxiter", "3", "--popsize", "4",
                         "--scheduler", "none", "--no-plot", "--no-progress",
                         "--out", tmp_path / "opt")
    assert code == 0, err
    T, tau = 2.0, 0.5
    int_x = T - tau * (1 - math.exp(-T / tau))
    int_x2 = T - 2 * tau * (1 - math.exp(-T / tau)) + tau / 2 * (1 - math.exp(-2 * T / tau))
    best = float(re.search(r"--set params\.K=([0-9.e+-]+)", out).group(1))
    assert best == pytest.approx(1.5 * int_x / int_x2, rel=1e-4)

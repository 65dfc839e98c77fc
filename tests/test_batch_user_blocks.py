"""User blocks in batches (issue 19, item 5): plain Python on a signal fails with the fix
named; the ops form runs and equals the single runs; the C backend says which block it
calls back in Python."""
from __future__ import annotations

import shutil

import numpy as np
import pytest

from blocks.batch.batch import batch_run
from blocks.batch.variants import variant_seeds
from blocks.core.load.loader import load
from blocks.core.run.simulator import Simulator

BLOCK = '''\
from blocks import Block, Param, register


@register
class Relay(Block):
    """On-off: +high if u > 0, else -high."""
    type_name = "{name}"
    params = {{"high": Param(1.0, "output level")}}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")

    def output(self, t, x, u):
{body}
'''
IF = "        if u[0] > 0:\n            return (self.high,)\n        return (-self.high,)"
WHERE = "        return (self.ops.where(u[0] > 0, self.high, -self.high),)"
MATH = "        import math\n        return (self.high * math.sin(u[0]),)"

DIAGRAM = """\
name: relay_loop
imports: [{name}.py]
blocks:
  ref: {{type: sine, amplitude: 1.0, frequency: 0.5}}
  k: {{type: gain, k: 1.0}}
  r: {{type: {name}, high: 2.0}}
  x: {{type: integrator}}
wires:
  - ref.y -> k.u
  - k.y -> r.u
  - r.y -> x.u
simulation: {{t_end: 2, dt: 0.01, solver: rk4}}
"""
SWEEP = ["--sweep", "k.k=[-1,0.5,2]", "--output", "x.y", "--reference", "ref.y",
         "--control", "r.y", "--scheduler", "none", "--no-plot", "--no-progress"]


def diagram(tmp_path, name, body):
    (tmp_path / f"{name}.py").write_text(BLOCK.format(name=name, body=body))
    path = tmp_path / f"{name}.yaml"
    path.write_text(DIAGRAM.format(name=name))
    return path


def test_a_plain_if_on_a_signal_fails_in_a_sweep_naming_the_block_and_the_fix(tmp_path, cli):
    path = diagram(tmp_path, "relay_if", IF)
    code, out, err = cli("sweep", path, "--allow-imports", *SWEEP, "--out", tmp_path / "sw")
    assert code != 0
    for words in ("block 'r'", "relay_if", "output()", "relay_if.py:15", "truth value",
                  "ops.where", "ops.clip"):
        assert words in err, err
    # the same block runs alone (floats): the hint is only for batches
    code, out, err = cli("run", path, "--allow-imports", "--out", tmp_path / "one",
                         "--no-progress")
    assert code == 0, err


def test_math_on_a_signal_fails_in_a_sweep_with_the_ops_named(tmp_path, cli, monkeypatch):
    monkeypatch.setenv("DIVESIM_ALLOW_IMPORTS", "1")
    path = diagram(tmp_path, "relay_math", MATH)
    code, out, err = cli("sweep", path, *SWEEP, "--out", tmp_path / "sw")
    assert code != 0
    for words in ("block 'r'", "output()", "math.*", "self.ops"):
        assert words in err, err


def test_the_ops_form_runs_in_a_batch_and_equals_the_single_runs(tmp_path, cli, monkeypatch):
    path = diagram(tmp_path, "relay_where", WHERE)
    code, out, err = cli("sweep", path, "--allow-imports", *SWEEP, "--out", tmp_path / "sw")
    assert code == 0, err
    monkeypatch.setenv("DIVESIM_ALLOW_IMPORTS", "1")
    df = load(path)
    ks = np.array([-1.0, 0.5, 2.0])
    seeds = variant_seeds(0, 3)
    res = batch_run(df.data, df.path, df.simulation, {"k.k": ks}, seeds, ["x.y", "r.y"])
    for i, k in enumerate(ks):
        one_df = load(path, [f"k.k={float(k)!r}"])
        s = one_df.simulation
        one = Simulator(one_df.diagram, s["dt"], s["t_end"], s["solver"],
                        ["x.y", "r.y"]).run(seed=int(seeds[i]))
        for sig in ("x.y", "r.y"):
            np.testing.assert_array_equal(res[sig][i], one[sig])


@pytest.mark.skipif(shutil.which("cc") is None and shutil.which("gcc") is None,
                    reason="no C compiler")
def test_backend_c_says_once_which_block_it_calls_back_in_python(tmp_path, cli):
    path = diagram(tmp_path, "relay_c", IF)
    code, out, err = cli("run", path, "--allow-imports", "--backend", "c", "--out",
                         tmp_path / "one", "--no-progress")
    assert code == 0, err
    notes = [line for line in err.splitlines() if line.startswith("note: backend c")]
    assert len(notes) == 1, err
    for words in ("block 'r' (relay_c)", "no C form", "branches on a signal value",
                  "ops.where", "calls it back in Python"):
        assert words in notes[0], notes[0]
    # a batch on the C backend refuses it, naming the block and the way out
    code, out, err = cli("sweep", path, "--allow-imports", "--set", "simulation.backend=c",
                         *SWEEP, "--out", tmp_path / "sw")
    assert code == 2
    assert "block 'r' (relay_c) has no C form" in err and "backend python" in err, err

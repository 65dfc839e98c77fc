"""Fault suite, hostile user code and input: a block that exits or gives a string, costs
that recurse or mean nothing, messages that point at the --set and stay short.

Every case runs the CLI in a fresh process, as a user starts it.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from blocks.batch.cost import MAX_NESTING, Cost
from blocks.core.errors import UserError

REPO = Path(__file__).resolve().parents[1]


def divesim(*argv, cwd) -> subprocess.CompletedProcess:
    """``python -m blocks ARGV`` in a new process, in ``cwd``."""
    env = dict(os.environ, PYTHONPATH=str(REPO), DIVESIM_CACHE="off",
               DIVESIM_ALLOW_IMPORTS="1")  # the opt-in for a diagram's imports:
    return subprocess.run([sys.executable, "-m", "blocks", *map(str, argv)], capture_output=True,
                          text=True, cwd=cwd, env=env, timeout=300)


def left_behind(folder: Path, before: set[str]) -> set[str]:
    return {p.name for p in folder.iterdir()} - before


# ---------------------------------------------------------------- user blocks
BLOCKS = '''\
import sys
import numpy as np
from blocks import Block, register


class Base(Block):
    """A test block: y = u, or what the case makes it."""
    type_name = "base_for_tests"

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")

    def output(self, t, x, u):
        return (u[0],)


@register
class ExitsInOutput(Base):
    """sys.exit(0) late in the run."""
    type_name = "exits_in_output"

    def output(self, t, x, u):
        if t > 0.5:
            sys.exit(0)
        return (u[0],)


@register
class ExitsInInitialize(Base):
    """sys.exit(3) before the first step."""
    type_name = "exits_in_initialize"

    def initialize(self, ctx):
        sys.exit(3)


@register
class ExitsInDerivatives(Base):
    """sys.exit() in its derivatives."""
    type_name = "exits_in_derivatives"

    def setup(self):
        super().setup()
        self.declare_continuous_state(["x"], [0.0])

    def derivatives(self, t, x, u):
        sys.exit()


@register
class ExitsInUpdate(Base):
    """sys.exit(0) in its update."""
    type_name = "exits_in_update"

    def setup(self):
        super().setup()
        self.declare_discrete_state([0.0], 0.1)

    def update(self, t, x, u):
        sys.exit(0)


@register
class Interrupts(Base):
    """Ctrl-C from inside a block."""
    type_name = "interrupts"

    def output(self, t, x, u):
        if t > 0.2:
            raise KeyboardInterrupt
        return (u[0],)


@register
class GivesAString(Base):
    """A string output after 0.2 s."""
    type_name = "gives_a_string"

    def output(self, t, x, u):
        return ("abc" if t > 0.2 else u[0],)


@register
class GivesAVector(Base):
    """Three values on a scalar port."""
    type_name = "gives_a_vector"

    def output(self, t, x, u):
        return (np.array([1.0, 2.0, 3.0]),)
'''

DIAGRAM = """\
imports: [user_blocks.py]
blocks:
  src: {{type: sine, amplitude: 1.0}}
  b: {{type: {type}}}
  g: {{type: gain, k: 2.0}}
  i: {{type: integrator}}
wires:
  - src.y -> b.u
  - {wire}
  - g.y -> i.u
simulation: {{t_end: 1.0, dt: 0.01}}
"""


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "user_blocks.py").write_text(BLOCKS)
    return tmp_path


def diagram(folder: Path, type_name: str, read: bool = True) -> Path:
    """The diagram of a user block ``b``, whose output the gain reads, or only logged."""
    path = folder / "d.yaml"
    path.write_text(DIAGRAM.format(type=type_name, wire="b.y -> g.u" if read else "src.y -> g.u"))
    return path


def line_of(text: str) -> int:
    """The line of ``text`` in BLOCKS (1-based)."""
    return BLOCKS.splitlines().index(text) + 1


@pytest.mark.parametrize("type_name, method, line, when", [
    ("exits_in_output", "output()", "            sys.exit(0)", "at t = 0.5"),
    ("exits_in_initialize", "initialize()", "        sys.exit(3)", ""),
    ("exits_in_derivatives", "derivatives()", "        sys.exit()", "at t = 0 s"),
    ("exits_in_update", "update()", "        sys.exit(0)", "at t = 0 s"),
])
@pytest.mark.parametrize("backend", ["python", "c"])
def test_sys_exit_in_a_block_method_is_a_failed_run(folder, type_name, method, line, when,
                                                    backend):
    before = {p.name for p in folder.iterdir()}
    r = divesim("run", diagram(folder, type_name), "--backend", backend, "--out", "out",
                "--no-progress", cwd=folder)
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr
    if backend == "c":
        when = ""  # a block called back from C: its time is not known
    for text in [f"block 'b' ({type_name}, from {folder / 'user_blocks.py'})",
                 "raised SystemExit", f"in {method}",
                 f"{folder / 'user_blocks.py'}:{line_of(line)}", when,
                 "a block may not end the process"]:
        assert text in r.stderr, r.stderr
    assert left_behind(folder, before) == {"d.yaml"}


@pytest.mark.parametrize("source, words", [
    ("import sys\nsys.exit(0)\n", ["imports: importing", "failed: it called sys.exit(0)",
                                     "exits.py:2"]),
    ("import sys\nfrom blocks import Block, register\n\n\n@register\nclass E(Block):\n"
     "    \"\"\"Exits in setup.\"\"\"\n    type_name = 'exits_in_setup'\n\n"
     "    def setup(self):\n        sys.exit(0)\n",
     ["block 'b' (exits_in_setup, from", "failed in setup: SystemExit: 0", "exits.py:11"]),
])
def test_sys_exit_while_loading_user_code_is_a_user_error(tmp_path, source, words):
    (tmp_path / "exits.py").write_text(source)
    block = "exits_in_setup" if "setup" in source else "constant"
    (tmp_path / "d.yaml").write_text(f"imports: [exits.py]\nblocks:\n  b: {{type: {block}}}\n"
                                     "wires: []\nsimulation: {t_end: 1.0, dt: 0.01}\n")
    r = divesim("run", "d.yaml", "--out", "out", "--no-progress", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()


def _sweep(folder, type_name: str, spec: str):
    return divesim("sweep", diagram(folder, type_name), "--sweep", spec, "--scheduler", "none",
                   "--output", "i.y", "--reference", "src.y", "--control", "g.y", "--out",
                   "out", "--no-progress", cwd=folder)


def test_a_sweep_whose_block_exits_is_a_failed_run(folder):
    r = _sweep(folder, "exits_in_output", "g.k=1:2:3")
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr and "raised SystemExit" in r.stderr
    assert "in output()" in r.stderr
    assert not (folder / "out" / "d_sweep.json").exists()


def test_an_interrupt_from_a_block_is_still_an_interrupt(folder):
    r = divesim("run", diagram(folder, "interrupts"), "--out", "out", "--no-progress",
                cwd=folder)
    assert r.returncode == 130, r.stderr
    assert "interrupted (SIGINT)" in r.stderr and "Traceback" not in r.stderr
    assert not (folder / "out").exists()


@pytest.mark.parametrize("type_name, shown", [("gives_a_string", "a str 'abc'"),
                                              ("gives_a_vector", "an array of shape (3,)")])
@pytest.mark.parametrize("read", [True, False])   # read by a gain, or only logged
@pytest.mark.parametrize("backend", ["python", "c"])
def test_an_output_that_is_not_a_number_names_the_block_and_port(folder, type_name, shown, read,
                                                                 backend):
    r = divesim("run", diagram(folder, type_name, read), "--backend", backend, "--out", "out",
                "--no-progress", cwd=folder)
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr
    for text in [f"block 'b' ({type_name}, from {folder / 'user_blocks.py'})",
                 f"gave output 'b.y' = {shown}", "an output must be a float"]:
        assert text in r.stderr, r.stderr
    assert not (folder / "out").exists()


def test_an_output_that_is_not_a_number_in_a_batch_says_what_a_batch_takes(folder):
    r = _sweep(folder, "gives_a_string", "g.k=1:2:4")
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr
    for text in ["block 'b' (gives_a_string", "gave output 'b.y' = a str 'abc'",
                 "a float or an array of 4 floats (one per variant of the batch)"]:
        assert text in r.stderr, r.stderr


# ---------------------------------------------------------------- costs
def test_a_long_flat_cost_parses_evaluates_and_pickles():
    import pickle
    terms = 499
    text = "+".join(["ISE"] * terms)     # 1,995 characters: a chain 499 levels deep
    assert len(text) <= 2000
    cost = pickle.loads(pickle.dumps(Cost(text)))
    t = np.linspace(0.0, 1.0, 11)
    sig = {"a.y": np.ones((2, t.size)), "b.y": np.zeros((2, t.size))}
    value, parts = cost.evaluate(t, sig, {"Y": "a.y", "R": "b.y"})
    assert np.allclose(value, terms * parts["ISE"]) and np.allclose(parts["ISE"], 1.0)
    # a metric whose argument is a long sum: the term is named as written
    inner = "ise(" + "+".join(["a.y"] * 450) + ")"
    cost = Cost(inner)
    assert cost.terms() == [inner]
    value, _ = cost.evaluate(t, sig)
    assert np.allclose(value, 450.0 ** 2)


@pytest.mark.parametrize("text, levels", [("-" * 1980 + "ISE", 1981),
                                          ("2**" * 600 + "ISE", 601)])
def test_a_deeply_nested_cost_is_refused_naming_the_limit(text, levels):
    with pytest.raises(UserError) as info:
        Cost(text)
    msg = str(info.value)
    assert f"nested {levels} levels deep" in msg and f"at most {MAX_NESTING} levels" in msg
    assert len(msg) < 600   # the cost is cut in the message


LQR = """\
name: lqr
blocks:
  zero:  {type: constant, value: 0.0}
  plant: {type: state_space, A: [[-1.0]], B: [[2.0]], C: [[1.0]], D: [[0.0]], x0: [1.0]}
  ctrl:  {type: gain, k: 0.5}
  neg:   {type: gain, k: -1.0}
  mix:   {type: sum, signs: "++"}
wires:
  - plant.y -> ctrl.u
  - ctrl.y -> neg.u
  - neg.y -> mix.u1
  - zero.y -> mix.u2
  - mix.y -> plant.u
simulation: {t_end: 2, dt: 0.01, solver: rk4}
"""


def optimize(folder: Path, cost: str, param: str = "ctrl.k=0:3"):
    (folder / "lqr.yaml").write_text(LQR)
    return divesim("optimize", "lqr.yaml", "--track", "plant.y:zero.y", "--param", param,
                   f"--cost={cost}", "--popsize", "2", "--maxiter", "1", "--no-polish",
                   "--scheduler", "none", "--out", "out", "--no-progress", cwd=folder)


@pytest.mark.parametrize("cost, words", [
    ("1/0", ["names no signal or measure", "ISE, IAE", "ise(ref.y - plant.z)"]),
    ("abs(-3) * pi", ["names no signal or measure"]),
    ("-" * 1980 + "ISE", ["nested 1981 levels deep", f"at most {MAX_NESTING} levels",
                          "(1,983 characters)"]),
    ("ISE+inf", ["is inf for every candidate of the first population",
                 "a division by zero? inf in the cost?"]),
    ("ISE*0*inf", ["is NaN for every candidate of the first population"]),
])
def test_costs_that_mean_nothing_exit_2_and_write_nothing(tmp_path, cost, words):
    r = optimize(tmp_path, cost)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    assert left_behind(tmp_path, set()) == {"lqr.yaml"}   # no optimize.json, no best, no cache


def test_a_search_where_every_run_diverges_exits_2_and_says_so(tmp_path):
    # K < -a/b makes the loop unstable: x grows like exp(-(a + b K) t), past 1e308 in 2 s
    r = optimize(tmp_path, "ISE", "ctrl.k=-500:-400")
    assert r.returncode == 2, r.stderr
    assert "is inf for every candidate" in r.stderr and "every run diverged" in r.stderr
    assert left_behind(tmp_path, set()) == {"lqr.yaml"}


def test_a_long_flat_cost_optimizes(tmp_path):
    r = optimize(tmp_path, "+".join(["ISE"] * 499))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out" / "optimize_best.yaml").exists()


# ---------------------------------------------------------------- messages
PARAMS = """\
name: p
parameters:
  a: 1.0
blocks:
  c: {type: constant, value: a}
wires: []
simulation: {t_end: 0.1, dt: 0.01}
"""


@pytest.mark.parametrize("value", [".nan", "[1, .nan]", "inf - inf"])
def test_a_nan_parameter_set_by_an_option_is_reported_at_the_option(tmp_path, value):
    (tmp_path / "p.yaml").write_text(PARAMS)
    r = divesim("run", "p.yaml", "--set", f"params.a={value}", "--out", "o", "--no-progress",
                cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"error: --set 'params.a={value}': parameter 'a' is NaN"), r.stderr
    assert "p.yaml:" not in r.stderr


@pytest.mark.parametrize("setting", ["c.value={}", "params.a={}", "simulation.dt={}", "{}=1",
                                     "c.{}=1", "c.value=1{}"])
def test_a_huge_set_value_is_cut_in_the_message(tmp_path, setting):
    (tmp_path / "p.yaml").write_text(PARAMS)
    huge = setting.format("x" * 100_000 if "1{}" not in setting else "9" * 100_000)
    r = divesim("run", "p.yaml", "--set", huge, "--out", "o", "--no-progress", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert len(r.stderr) < 1000, len(r.stderr)
    assert f"... ({len(huge):,} characters)" in r.stderr, r.stderr

"""User blocks: imports: in a diagram, the divesim.blocks entry point, and their errors."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from blocks.core.load import user_blocks as plugins
from blocks.core.model.block import REGISTRY
from blocks.core.errors import SimulationError, UserError
from blocks.core.load.loader import load
from blocks.app.runner import simulator_for

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "user_blocks"
PACKAGE = ROOT / "tests" / "data" / "divesim_example_blocks"
DOC = (ROOT / "docs" / "writing-blocks.md").read_text()


def sub_cli(*args, env_path=(), cwd=None):
    """The CLI in a fresh process (entry points are read from its sys.path)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([*map(str, env_path), str(ROOT)])
    return subprocess.run([sys.executable, "-m", "blocks", *map(str, args)], capture_output=True,
                          text=True, env=env, cwd=cwd)


def csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data


@pytest.fixture
def clean_registry():
    """Block types registered by a test are forgotten after it."""
    before, imported = dict(REGISTRY), dict(plugins._IMPORTED)
    yield
    REGISTRY.clear()
    REGISTRY.update(before)
    plugins._IMPORTED.clear()
    plugins._IMPORTED.update(imported)


@pytest.mark.parametrize("path", [EXAMPLE / "sensor_lag.py", EXAMPLE / "lagged_step.yaml",
                                  PACKAGE / "divesim_example_blocks" / "__init__.py",
                                  PACKAGE / "pyproject.toml", PACKAGE / "averaged_sine.yaml"])
def test_the_docs_show_the_tested_files_verbatim(path):
    assert f"\n{path.read_text()}```" in DOC, path


# ---------------------------------------------------------------- example 1: imports:
def test_expression_block_through_imports_from_the_cli(tmp_path, clean_registry):
    r = sub_cli("run", EXAMPLE / "lagged_step.yaml", "--out", tmp_path, "--no-progress",
                "--allow-imports")
    assert r.returncode == 0, r.stderr
    d = csv(tmp_path / "lagged_step.csv")
    t, y = d["t"], d["lagy"]
    expected = np.where(t >= 1.0, 1.0 - np.exp(-(t - 1.0) / 0.5), 0.0)  # tau y' = u - y
    assert np.max(np.abs(y - expected)) < 1e-9

def test_user_blocks_are_listed_with_their_source(cli, clean_registry):
    code, out, err = cli("blocks", "--diagram", EXAMPLE / "lagged_step.yaml", "sensor_lag",
                         "--allow-imports")
    assert code == 0, err
    assert "sensor_lag: First-order sensor lag" in out
    assert f"from: {EXAMPLE / 'sensor_lag.py'}" in out
    assert "tau: [float, s] default 0.5" in out
    code, out, err = cli("blocks", "sensor_lag")   # already imported in this process
    assert code == 0 and "from:" in out
    code, out, err = cli("blocks", "gain")
    assert code == 0 and "from:" not in out   # shipped blocks have no source line


def test_the_imports_example_follows_its_parameter(cli, tmp_path, clean_registry):
    code, out, err = cli("run", EXAMPLE / "lagged_step.yaml", "--set", "params.tau=0.25",
                         "--out", tmp_path, "--allow-imports")
    assert code == 0, err
    d = csv(tmp_path / "lagged_step.csv")
    expected = np.where(d["t"] >= 1.0, 1.0 - np.exp(-(d["t"] - 1.0) / 0.25), 0.0)
    assert np.max(np.abs(d["lagy"] - expected)) < 1e-8


# ---------------------------------------------------------------- example 2: an entry point
@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """The example package 'installed' into a folder: its code and a dist-info with the
    entry points of its pyproject.toml (what pip writes), found by importlib.metadata."""
    site = tmp_path_factory.mktemp("site")
    shutil.copytree(PACKAGE / "divesim_example_blocks", site / "divesim_example_blocks")
    toml = (PACKAGE / "pyproject.toml").read_text()
    section = re.search(r'\[project\.entry-points\."divesim\.blocks"\]\n(.*?)(\n\[|\Z)', toml,
                        re.S).group(1).strip()
    section = section.replace('"', "")   # TOML strings -> entry_points.txt values
    info = site / "divesim_example_blocks-0.1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: divesim-example-blocks\n"
                                   "Version: 0.1.0\n")
    (info / "entry_points.txt").write_text(f"[divesim.blocks]\n{section}\n")
    (info / "RECORD").write_text("")
    return site


def test_discrete_block_through_an_entry_point_from_the_cli(installed, tmp_path):
    r = sub_cli("blocks", env_path=[installed])
    assert r.returncode == 0, r.stderr
    listing = r.stdout
    assert "moving_average: y = mean of the last n samples" in listing
    assert "from: entry point 'moving_average = divesim_example_blocks' of " \
           "divesim-example-blocks" in listing
    assert "gain: y = k u." in listing   # the shipped ones are still there
    r = sub_cli("run", PACKAGE / "averaged_sine.yaml", "--out", tmp_path, "--no-progress",
                env_path=[installed])
    assert r.returncode == 0, r.stderr
    d = csv(tmp_path / "averaged_sine.csv")
    t, u, y = d["t"], d["wavey"], d["avgy"]
    hits = np.flatnonzero(np.isclose((t / 0.1) % 1.0, 0.0, atol=1e-9)
                          | np.isclose((t / 0.1) % 1.0, 1.0, atol=1e-9))
    samples = u[hits]
    reference = np.convolve(samples, np.ones(5) / 5)[:samples.size]
    assert np.max(np.abs(y[hits] - reference)) < 1e-12
    held = y[hits[0]:hits[1]]
    assert np.all(held == held[0])   # held between sample hits
    # without the package the type is unknown: the entry point is what made it known
    r = sub_cli("run", PACKAGE / "averaged_sine.yaml", "--out", tmp_path)
    assert r.returncode == 2 and "unknown block type 'moving_average'" in r.stderr


def test_a_broken_entry_point_names_itself(tmp_path):
    site = tmp_path / "site"
    info = site / "broken_pkg-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: broken-pkg\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[divesim.blocks]\nbroken = broken_blocks\n")
    (site / "broken_blocks.py").write_text("import math\nx = 1 / 0\n")
    r = sub_cli("blocks", env_path=[site])
    assert r.returncode == 2 and "Traceback" not in r.stderr
    for w in ["entry point 'broken = broken_blocks' of broken-pkg", "ZeroDivisionError",
              "broken_blocks.py:2", "pip uninstall broken-pkg"]:
        assert w in r.stderr, r.stderr


# ---------------------------------------------------------------- mistakes in user code
DIAGRAM = """\
imports: [{imports}]
blocks:
  src: {{type: sine, amplitude: 1.0}}
  b: {{type: {type}}}
wires:
  - src.y -> b.u
simulation: {{t_end: 1.0, dt: 0.01}}
"""
HEADER = "from blocks.core.model.block import Block, Param, register\n\n\n@register\n"


def user_block(body: str, type_name: str) -> str:
    return HEADER + (f"class UserThing(Block):\n    \"\"\"A test block.\"\"\"\n"
                     f"    type_name = \"{type_name}\"\n" + body)


SETUP = ("    def setup(self):\n        self.declare_input('u')\n"
         "        self.declare_output('y')\n")
CASES = {
    "setup-raises": (SETUP + "        raise KeyError('oops')\n", 2,
                     ["block 'b'", "failed in setup", "KeyError", "blk.py:11"]),
    "output-raises": (SETUP + "    def output(self, t, x, u):\n"
                      "        if t > 0.5:\n            raise ValueError('too late')\n"
                      "        return (u[0],)\n", 1,
                      ["block 'b'", "raised ValueError: too late", "blk.py:13", "t = 0.51"]),
    "expression-divides-by-zero": (SETUP + "        self.output_expr = {'y': 'u / (t - t)'}\n", 1,
                                   ["block 'b'", "ZeroDivisionError", "t = 0"]),
    "unknown-name-in-expression": (SETUP + "        self.output_expr = {'y': 'u * gainn'}\n", 2,
                                   ["block 'b'", "unknown name 'gainn'", "blk.py"]),
}


@pytest.mark.parametrize("case", list(CASES))
def test_errors_in_user_blocks_name_the_block_and_its_file(cli, tmp_path, clean_registry, case):
    body, expected, words = CASES[case]
    type_name = "thing_" + case.replace("-", "_")
    (tmp_path / "blk.py").write_text(user_block(body, type_name))
    (tmp_path / "d.yaml").write_text(DIAGRAM.format(imports="blk.py", type=type_name))
    code, out, err = cli("run", tmp_path / "d.yaml", "--out", tmp_path / "out", "--no-progress",
                         "--allow-imports")
    assert code == expected, err   # an unexpected exception would propagate here instead
    for w in words + [str(tmp_path / "blk.py")]:
        assert w in err, err
    if code == 2:
        assert f"{tmp_path / 'd.yaml'}:4:" in err   # the block's line
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("source,imports,words", [
    (None, "no_such_module_xyz", ["no module named 'no_such_module_xyz'", "no_such_module_xyz.py"]),
    (None, "nothere.py", ["no such file 'nothere.py'"]),
    ("def broken(:\n", "blk.py", ["syntax error", "blk.py:1"]),
    ("import math\nraise RuntimeError('at import')\n", "blk.py",
     ["RuntimeError: at import", "blk.py:2"]),
    (HEADER + "class G(Block):\n    \"\"\"Again.\"\"\"\n    type_name = 'gain'\n", "blk.py",
     ["'gain' registered twice"]),
    (None, "'not a module'", ["neither a module name"]),
])
def test_import_errors_are_at_the_imports_line(tmp_path, clean_registry, source, imports, words):
    if source is not None:
        (tmp_path / "blk.py").write_text(source)
    (tmp_path / "d.yaml").write_text(DIAGRAM.format(imports=imports, type="gain"))
    with pytest.raises(UserError) as info:
        load(tmp_path / "d.yaml")
    msg = str(info.value)
    assert msg.startswith(f"{tmp_path / 'd.yaml'}:1:"), msg
    for w in words:
        assert w in msg, msg
    assert REGISTRY["gain"].__module__ == "blocks.std.math"   # nothing shipped was replaced


def test_a_module_import_by_name_and_a_run_error_in_process(tmp_path, clean_registry,
                                                            monkeypatch):
    (tmp_path / "my_user_blocks.py").write_text(user_block(
        SETUP + "    def output(self, t, x, u):\n        return (1.0 / (u[0] - u[0]),)\n",
        "thing_module"))
    monkeypatch.syspath_prepend(str(tmp_path))
    (tmp_path / "d.yaml").write_text(DIAGRAM.format(imports="my_user_blocks", type="thing_module"))
    df = load(tmp_path / "d.yaml")
    assert plugins.source(type(df.diagram.blocks["b"])) == str(tmp_path / "my_user_blocks.py")
    with pytest.raises(SimulationError) as info:
        simulator_for(df).run()
    msg = str(info.value)
    assert "block 'b' (thing_module, from" in msg and "ZeroDivisionError" in msg
    assert "my_user_blocks.py:12" in msg and "t = 0 s" in msg

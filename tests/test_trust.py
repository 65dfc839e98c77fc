"""Issue 20: the trust gate for a diagram's imports:, user code at import, deep subsystems.

Each case runs ``python -m blocks`` in a new process, with its own
XDG_CONFIG_HOME and HOME (no trusted-folders file of the machine is read).
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import blocks
from blocks.core.errors import UserError

REPO = Path(__file__).resolve().parents[1]
MARK = "from pathlib import Path\nPath(__file__).with_name('marker').write_text('ran')\n"
SUB = """\
inports: [u]
outports: {{y: {inner}.y}}
{imports}blocks:
  {inner}: {{type: {kind}{file}}}
wires:
  - in.u -> {inner}.u
"""
TOP = """\
blocks:
  src: {type: step, t_step: 0.1, final: 1.0}
  a: {type: subsystem, file: a.yaml}
wires:
  - src.y -> a.u
simulation: {t_end: 0.5, dt: 0.01}
"""


def divesim(*args, cwd, env=None, config=None, **popen):
    """``python -m blocks ARGS`` with a private config folder (``config``: trusted.yaml)."""
    home = Path(cwd) / "home"
    (home / "cfg" / "divesim").mkdir(parents=True, exist_ok=True)
    if config is not None:
        (home / "cfg" / "divesim" / "trusted.yaml").write_text(config)
    full = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": str(REPO),
            "HOME": str(home), "XDG_CONFIG_HOME": str(home / "cfg"), "DIVESIM_CACHE": "off",
            **(env or {})}
    argv = [sys.executable, "-m", "blocks", *map(str, args)]
    if popen:
        return subprocess.Popen(argv, cwd=cwd, env=full, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, **popen)
    return subprocess.run(argv, cwd=cwd, env=full, capture_output=True, text=True, timeout=120)


@pytest.fixture
def nested(tmp_path):
    """top.yaml > a.yaml > b.yaml > c.yaml; c.yaml (the third level) imports mark.py."""
    d = tmp_path / "models"
    d.mkdir()
    (d / "top.yaml").write_text(TOP)
    (d / "a.yaml").write_text(SUB.format(inner="b", imports="", kind="subsystem",
                                         file=", file: b.yaml"))
    (d / "b.yaml").write_text(SUB.format(inner="c", imports="", kind="subsystem",
                                         file=", file: c.yaml"))
    (d / "c.yaml").write_text(SUB.format(inner="g", imports="imports: [mark.py]\n",
                                         kind="gain", file=""))
    (d / "mark.py").write_text(MARK)
    return d


ARGS = {"run": ["--out", "out", "--no-progress"], "check": [], "draw": ["--out", "out.svg"]}


@pytest.mark.parametrize("cmd", list(ARGS))
def test_imports_at_the_third_level_are_refused_without_an_opt_in(nested, cmd):
    r = divesim(cmd, "top.yaml", *ARGS[cmd], cwd=nested)
    assert r.returncode == 2, r.stderr
    assert not (nested / "marker").exists()
    assert "Traceback" not in r.stderr and r.stdout == ""
    for words in ("error: c.yaml:3:11: ", "imports: 'mark.py' would run Python code",
                  "nothing was imported", "--allow-imports", "DIVESIM_ALLOW_IMPORTS=1",
                  f"list the folder {nested} in {nested / 'home/cfg/divesim/trusted.yaml'}",
                  "docs/security.md"):
        assert words in r.stderr, r.stderr
    assert sorted(p.name for p in nested.iterdir()) == ["a.yaml", "b.yaml", "c.yaml", "home",
                                                       "mark.py", "top.yaml"]


@pytest.mark.parametrize("cmd,how", [("run", "flag"), ("check", "env"), ("draw", "config"),
                                     ("run", "config"), ("check", "flag"), ("draw", "env")])
def test_each_opt_in_lets_the_imports_run(nested, cmd, how):
    flag = ["--allow-imports"] if how == "flag" else []
    env = {"DIVESIM_ALLOW_IMPORTS": "1"} if how == "env" else {}
    config = f"# trusted\n- {nested.parent}\n" if how == "config" else "- /nowhere/else\n"
    r = divesim(cmd, "top.yaml", *ARGS[cmd], *flag, cwd=nested, env=env, config=config)
    assert r.returncode == 0, r.stderr
    assert (nested / "marker").read_text() == "ran"


def test_blocks_diagram_is_gated_too(nested):
    r = divesim("blocks", "--diagram", "c.yaml", cwd=nested)
    assert r.returncode == 2 and "--allow-imports" in r.stderr
    assert not (nested / "marker").exists()
    r = divesim("blocks", "--diagram", "c.yaml", "gain", "--allow-imports", cwd=nested)
    assert r.returncode == 0 and (nested / "marker").exists(), r.stderr


def test_another_folder_or_another_env_value_is_not_trust(nested):
    r = divesim("check", "top.yaml", cwd=nested, env={"DIVESIM_ALLOW_IMPORTS": "yes"},
                config=f"- {nested / 'home'}\n")   # a folder, but not the diagrams'
    assert r.returncode == 2 and not (nested / "marker").exists()


@pytest.mark.parametrize("config,words", [
    ("- [unclosed\n", "is not valid YAML"),
    ("folders: /x\n", "must be a YAML list of folders"),
    ("- relative/path\n", "'relative/path' is not an absolute folder"),
])
def test_a_broken_trusted_folders_file_is_a_clear_error(nested, config, words):
    r = divesim("check", "top.yaml", cwd=nested, config=config)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert words in r.stderr and "trusted.yaml" in r.stderr, r.stderr
    assert not (nested / "marker").exists()
    # a diagram that asks for no code does not read the file
    assert divesim("check", REPO / "tests/data/small.yaml", cwd=nested, config=config).returncode == 0


def test_the_python_api_runs_imports_unless_told_not_to(nested):
    with pytest.raises(UserError, match="allow_imports=True"):
        blocks.load(nested / "top.yaml", allow_imports=False)
    assert not (nested / "marker").exists()
    df = blocks.load(nested / "top.yaml")
    assert (nested / "marker").exists() and "a.b.c.g" in df.diagram.blocks


# ---------------------------------------------------------------- user code at import
D = """\
imports: [{item}]
blocks:
  src: {{type: step}}
wires: []
simulation: {{t_end: 0.1, dt: 0.01}}
"""


@pytest.mark.parametrize("body,words", [
    ("import sys\nsys.exit(0)\n", ["it called sys.exit(0)", "bad.py:2"]),
    ("x = 1\nraise KeyboardInterrupt\n", ["KeyboardInterrupt", "bad.py:2"]),
    ("x = 1\nraise SystemExit('bye')\n", ["it called sys.exit('bye')", "bad.py:2"]),
])
def test_exits_and_interrupts_raised_at_import_are_errors(tmp_path, body, words):
    (tmp_path / "bad.py").write_text(body)
    (tmp_path / "d.yaml").write_text(D.format(item="bad.py"))
    r = divesim("run", "d.yaml", "--out", "out", "--allow-imports", cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    for w in words + ["error: d.yaml:1:11: ", f"importing {tmp_path / 'bad.py'} failed"]:
        assert w in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()


def _sigint_default():
    signal.signal(signal.SIGINT, signal.SIG_DFL)   # pytest's runner may ignore it


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=lambda s: s.name)
@pytest.mark.parametrize("first", ["", "import json, csv\n"], ids=["plain", "after-imports"])
def test_a_module_that_loops_at_import_stops_on_a_signal(tmp_path, sig, first):
    (tmp_path / "loop.py").write_text(first + "open('started', 'w').close()\nwhile True:\n"
                                      "    pass\n")
    (tmp_path / "d.yaml").write_text(D.format(item="loop.py"))
    proc = divesim("run", "d.yaml", "--out", "out", "--allow-imports", cwd=tmp_path,
                   preexec_fn=_sigint_default)
    deadline = time.monotonic() + 60
    while not (tmp_path / "started").exists() and time.monotonic() < deadline:
        time.sleep(0.01)   # waiting for the import to start (not a timing assertion)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 128 + sig, err
    assert err.strip().count("\n") == 0 and "Traceback" not in err
    loop = tmp_path / "loop.py"
    assert f"interrupted ({sig.name}) while importing {loop} (at {loop}:" in err, err
    assert "; imports: at d.yaml:1:11): nothing was written" in err, err
    left = sorted(p.name for p in tmp_path.iterdir() if p.name != "__pycache__")  # Python's
    assert left == ["d.yaml", "home", "loop.py", "started"]


def _installed(site: Path, value: str, module: str = "") -> None:
    info = site / "odd_pkg-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: odd-pkg\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[divesim.blocks]\nthing = {value}\n")
    (site / "odd_blocks.py").write_text(module)


@pytest.mark.parametrize("module,value,words", [
    ("thing = 42\n", "odd_blocks:thing", ["names 42 (int)", "neither a module nor a Block"]),
    ("import sys\nsys.exit(3)\n", "odd_blocks", ["it called sys.exit(3)", "odd_blocks.py:2"]),
])
def test_an_odd_entry_point_names_itself_and_its_package(tmp_path, module, value, words):
    _installed(tmp_path / "site", value, module)
    r = divesim("blocks", cwd=tmp_path,
                env={"PYTHONPATH": os.pathsep.join([str(tmp_path / "site"), str(REPO)])})
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    for w in words + [f"entry point 'thing = {value}' of odd-pkg", "pip uninstall odd-pkg"]:
        assert w in r.stderr, r.stderr


@pytest.mark.parametrize("cmd", ["run", "check", "draw", "blocks", "sweep", "optimize",
                                 "linearize", "bound", "robustness", "tune", "ssp"])
def test_every_command_that_loads_a_diagram_shows_the_opt_in(cli, cmd):
    code, out, _ = cli(cmd, "-h")
    assert code == 0 and "--allow-imports" in out

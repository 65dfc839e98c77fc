"""The light install: the main job runs without the extras, and a missing extra says
which pip command brings it."""
from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
HEAVY = ("dask", "distributed", "fmpy", "pandas")

# A meta-path finder that makes the heavy packages look uninstalled.
BLOCKER = """
import sys
class Block:
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in {heavy!r}:
            raise ModuleNotFoundError(f"No module named '{{name}}'", name=name)
sys.meta_path.insert(0, Block())
"""


def test_base_dependencies_are_light():
    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    base = " ".join(project["dependencies"]).lower()
    assert "dask" not in base and "fmpy" in base  # fmpy is a core dependency, imported lazily
    assert any("dask[distributed]" in d for d in project["optional-dependencies"]["cluster"])


def test_readme_test_command_installs_every_extra_and_ci_runs_it():
    extras = tomllib.loads((REPO / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]
    readme = (REPO / "README.md").read_text()
    command = next(line for line in readme.splitlines() if "python -m pytest" in line)
    wanted = command.split("'.[")[1].split("]'")[0].split(",")
    assert sorted(wanted) == sorted(extras)
    assert command.strip() in (REPO / ".ci" / "run").read_text().splitlines()


def test_main_job_runs_without_the_extras(tmp_path):
    code = BLOCKER.format(heavy=HEAVY) + (
        "from blocks.cli import main\n"
        f"rc = main(['run', {str(REPO / 'diagrams' / 'anfsmc_dive_5m.yaml')!r}, '--plot',"
        f" '--no-progress', '--out', {str(tmp_path)!r}])\n"
        f"assert not any(m.split('.')[0] in {HEAVY!r} for m in sys.modules)\n"
        "raise SystemExit(rc)\n")
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True,
                          text=True, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "anfsmc_dive_5m.png").stat().st_size > 1000


@pytest.fixture
def without(monkeypatch):
    def hide(*names):
        for name in names:
            for key in [k for k in sys.modules if k == name or k.startswith(name + ".")]:
                monkeypatch.delitem(sys.modules, key)
            monkeypatch.setitem(sys.modules, name, None)  # import now raises ImportError
    return hide


def test_sweep_on_a_cluster_without_dask_gives_the_pip_command(without, cli, repo, tmp_path):
    without("dask", "distributed")
    code, out, err = cli("sweep", repo / "tests" / "data" / "noisy_dive.yaml", "--sweep",
                         "k.k=0.2:0.6:2", "--scheduler", "local", "--no-progress",
                         "--out", tmp_path)
    assert code == 2, err
    assert "pip install 'divesim[cluster]'" in err and "Traceback" not in err


def test_fmu_diagram_with_a_broken_fmpy_install_gives_the_pip_command(without, cli, repo):
    without("fmpy")
    code, out, err = cli("check", repo / "diagrams" / "anfsmc_dive_5m_fmu.yaml")
    assert code == 2, err
    assert "pip install fmpy" in err and "Traceback" not in err

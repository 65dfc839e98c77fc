"""The user cache: ``divesim run`` reuses the check report of an identical earlier run
(and only then); a diagram that passed the schema is not validated again."""
import shutil
from pathlib import Path

import pytest

from blocks.core.load.loader import load
from blocks.app.runner import check_file, run_checks

REPO = Path(__file__).resolve().parents[1]
SMALL = REPO / "tests" / "data" / "small.yaml"
CACHED = "read from the cache"
UNSTABLE = ("--set", "k.k=-2", "--set", "sat.upper=100", "--set", "sat.lower=-100")


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("DIVESIM_CACHE", "on")
    monkeypatch.setenv("DIVESIM_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


def _warnings(out: str) -> list[str]:
    return [line for line in out.splitlines() if line.startswith("warning:")]


def test_a_rerun_reads_the_same_verdicts_from_the_cache(cli, cache, tmp_path):
    args = ("run", SMALL, *UNSTABLE, "--out", tmp_path / "o", "--no-progress")
    code, first, _ = cli(*args)
    assert code == 0 and CACHED not in first
    assert any("UNSTABLE" in w for w in _warnings(first))
    assert len(list((cache / "checks").iterdir())) == 1
    code, second, _ = cli(*args)
    assert code == 0 and CACHED in second
    assert _warnings(second) == _warnings(first)
    # the full analysis (divesim check, and run_checks) agrees with the cached verdicts
    df = load(SMALL, ["k.k=-2", "sat.upper=100", "sat.lower=-100"])
    assert ["warning: " + w for w in run_checks(df).warnings] == _warnings(second)
    text, _ = check_file(df)
    assert _warnings(text) == _warnings(second) and CACHED not in text


def test_a_changed_parameter_runs_the_checks_again(cli, cache, tmp_path):
    out = ("--out", tmp_path / "o", "--no-progress")
    assert CACHED not in cli("run", SMALL, "--set", "k.k=-2", *out)[1]
    code, text, _ = cli("run", SMALL, "--set", "k.k=2", *out)
    assert code == 0 and CACHED not in text and not _warnings(text)
    assert CACHED in cli("run", SMALL, "--set", "k.k=2", *out)[1]


def test_changed_user_block_code_runs_the_checks_again(cache, tmp_path):
    """In new processes (a user block type registers once per process)."""
    import os
    import subprocess
    import sys
    src = tmp_path / "user"
    shutil.copytree(REPO / "examples" / "user_blocks", src)
    env = dict(os.environ, PYTHONPATH=str(REPO))

    def run():
        proc = subprocess.run([sys.executable, "-m", "blocks", "run", str(src / "lagged_step.yaml"),
                               "--out", str(tmp_path / "o"), "--no-progress", "--allow-imports"],
                              capture_output=True, text=True, env=env, cwd=REPO)
        assert proc.returncode == 0, proc.stderr
        return proc.stdout

    assert CACHED not in run()
    assert CACHED in run()
    code_file = src / "sensor_lag.py"
    code_file.write_text(code_file.read_text() + "\n# changed\n")
    assert CACHED not in run()


def test_no_cache_when_turned_off(cli, cache, tmp_path, monkeypatch):
    monkeypatch.setenv("DIVESIM_CACHE", "off")
    out = ("--out", tmp_path / "o", "--no-progress")
    for _ in range(2):
        assert CACHED not in cli("run", SMALL, *out)[1]
    assert not (cache / "checks").exists()


def test_a_schema_pass_is_remembered_and_a_bad_file_still_fails(cache, tmp_path):
    from blocks.core.errors import UserError
    load(SMALL)
    assert len(list((cache / "schema").iterdir())) == 1
    load(SMALL)  # the marker is read: nothing new is stored
    assert len(list((cache / "schema").iterdir())) == 1
    bad = tmp_path / "bad.yaml"
    bad.write_text(SMALL.read_text().replace("simulation: {", "simulation: {colour: red, "))
    for _ in range(2):
        with pytest.raises(UserError, match="unknown key 'colour'"):
            load(bad)
    assert len(list((cache / "schema").iterdir())) == 1


def test_package_versions_from_the_cache_are_the_installed_ones(cache):
    from importlib import metadata
    from blocks.core.io.results import PACKAGES, package_versions
    first = package_versions()
    assert len(list((cache / "versions").iterdir())) == 1
    assert package_versions() == first
    for pkg in PACKAGES:
        try:
            assert first[pkg] == metadata.version(pkg)
        except metadata.PackageNotFoundError:
            assert first[pkg] == "not installed"


def test_a_rerun_reads_the_rewritten_loop_from_the_cache(cache, monkeypatch):
    """The loop the passes rewrote is stored once and read back as the same text (so the
    same bits); a damaged entry is rewritten, not trusted; another loop has its own."""
    from blocks.core.compile import python_passes as passes
    from blocks.core.run.simulator import Simulator
    df = load(SMALL)
    fresh = Simulator(df.diagram, 0.01, 1.0).generated[0]
    entries = list((cache / "loops").iterdir())
    assert len(entries) == 1
    calls = []
    real = passes.optimize
    monkeypatch.setattr(passes, "optimize", lambda *a, **k: calls.append(1) or real(*a, **k))
    assert Simulator(df.diagram, 0.01, 1.0).generated[0] == fresh and calls == []
    entries[0].write_bytes(entries[0].read_bytes().replace(b"run_chunk", b"run_chonk"))
    assert Simulator(df.diagram, 0.01, 1.0).generated[0] == fresh and calls == [1]
    assert Simulator(df.diagram, 0.02, 1.0).generated[0] != fresh and calls == [1, 1]
    assert len(list((cache / "loops").iterdir())) == 2

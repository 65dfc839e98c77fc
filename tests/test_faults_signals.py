"""Fault suite, interrupts: SIGTERM, SIGINT and SIGHUP at several points of a run and a sweep.

In-process trials send the signal to this process at a chosen point (the
command's handlers turn it into an exception, as for a real signal); the
subprocess trials send it from outside to a running ``python -m blocks run``.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

import blocks.batch.batch as bb
from blocks.core.io import resultset
from blocks.core.run.simulator import Simulator

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_5m.yaml"
NOISY = REPO / "tests" / "data" / "noisy_dive.yaml"
SMALL = REPO / "tests" / "data" / "small.yaml"
SIGNALS = [signal.SIGTERM, signal.SIGINT, signal.SIGHUP]


@pytest.fixture(autouse=True)
def sigint_as_in_a_terminal():
    """A job started in the background (``cmd &``, some CI runners) inherits an
    ignored SIGINT, and then Python never raises KeyboardInterrupt. These tests
    are about a terminal's Ctrl-C, so they restore Python's own SIGINT handler."""
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, old)


def _sigint_default():  # in a child, before exec: Python then installs its handler
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def beside(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.parent.iterdir() if p.name.startswith(f".{folder.name}."))


def snapshot(folder: Path) -> dict:
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()} \
        if folder.exists() else {}


def kill_self(sig):
    os.kill(os.getpid(), sig)
    time.sleep(1)  # the handler runs at the next bytecode; never reached


@pytest.fixture
def private_tmp(tmp_path, monkeypatch):
    """The temporary folder of the process, to see that nothing is left in it."""
    t = tmp_path / "tmp"
    t.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(t))
    return t


POINTS = {  # where in `divesim run` the signal arrives
    "simulating": lambda mp, sig: mp.setattr(Simulator, "run", lambda *a, **k: kill_self(sig)),
    "writing": lambda mp, sig: mp.setattr(resultset.ResultSet, "commit",
                                          lambda *a, **k: kill_self(sig)),
    "swapping": None,  # signals are blocked during the swap: see its own test
}


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
@pytest.mark.parametrize("point", ["simulating", "writing"])
def test_a_run_interrupted_keeps_the_previous_set(cli, tmp_path, monkeypatch, private_tmp,
                                                   sig, point):
    out = tmp_path / "out"
    assert cli("run", DIVE, "--set", "simulation.t_end=1", "--out", out, "--no-progress")[0] == 0
    before = snapshot(out)
    POINTS[point](monkeypatch, sig)
    code, text, err = cli("run", DIVE, "--set", "simulation.t_end=1", "--out", out,
                          "--no-progress")
    assert code == 128 + sig
    assert err.strip().count("\n") == 0 and f"interrupted ({sig.name})" in err
    assert "Traceback" not in err
    assert snapshot(out) == before and beside(out) == []
    assert list(private_tmp.iterdir()) == []


def test_a_signal_during_the_swap_waits_for_it(cli, tmp_path, monkeypatch):
    """SIGTERM while the folders are exchanged: delivered after, the new set is whole."""
    out = tmp_path / "out"
    assert cli("run", DIVE, "--set", "simulation.t_end=1", "--out", out, "--no-progress")[0] == 0
    real = resultset.ResultSet._swap

    def swap_under_fire(self):
        os.kill(os.getpid(), signal.SIGTERM)  # blocked: pending until the swap is done
        real(self)
    monkeypatch.setattr(resultset.ResultSet, "_swap", swap_under_fire)
    code, _, err = cli("run", DIVE, "--set", "simulation.t_end=2", "--out", out,
                       "--no-progress")
    assert code == 143 and "interrupted (SIGTERM)" in err
    meta = json.loads((out / "anfsmc_dive_5m.json").read_text())
    assert meta["t_end"] == 2  # the new set went in whole
    assert cli("verify", out)[0] == 0 and beside(out) == []


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
def test_an_fmu_run_interrupted_removes_the_extracted_fmu(cli, tmp_path, monkeypatch,
                                                          private_tmp, sig):
    from blocks.auv.plant_fmu import build_fmu
    fmu = build_fmu(tmp_path / "build")
    text = (REPO / "diagrams" / "anfsmc_dive_5m_fmu.yaml").read_text()
    diagram = tmp_path / "d" / "dive_fmu.yaml"
    diagram.parent.mkdir()
    diagram.write_text(text.replace("../build/AUVDiving.fmu", str(fmu)))
    real = Simulator.run
    seen = []

    def in_the_run(fraction):
        seen.extend(p.name for p in private_tmp.iterdir())  # the FMU is extracted by now
        kill_self(sig)
    monkeypatch.setattr(Simulator, "run",
                        lambda self, *a, **k: real(self, *a, **{**k, "progress": in_the_run}))
    code, _, err = cli("run", diagram, "--set", "simulation.t_end=0.5", "--out",
                       tmp_path / "out", "--no-progress")
    assert code == 128 + sig, err
    assert any(n.startswith("divesim-fmu-") for n in seen), seen
    assert list(private_tmp.iterdir()) == []


# ---------------------------------------------------------------- sweeps
SWEEP = ["sweep", NOISY, "--sweep", "k.k=0.3:0.7:6", "--chunk", "2", "--scheduler", "none",
         "--no-plot", "--no-progress"]


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
@pytest.mark.parametrize("after", [0, 1, 2, "outputs"])
def test_an_interrupted_sweep_keeps_its_finished_chunks_and_resumes(cli, tmp_path,
                                                                    monkeypatch, sig, after):
    out = tmp_path / "sw"
    real_write = bb.PartStore.write
    written = []

    def write(self, part):
        if after != "outputs" and len(written) == after:
            kill_self(sig)
        real_write(self, part)
        written.append(int(part["index"]))
    monkeypatch.setattr(bb.PartStore, "write", write)
    if after == "outputs":
        monkeypatch.setattr(bb, "write_outputs", lambda *a, **k: kill_self(sig))
    code, _, err = cli(*SWEEP, "--out", out)
    assert code == 128 + sig and f"interrupted ({sig.name})" in err
    assert "every finished chunk is kept" in err and "Traceback" not in err
    parts = sorted(p.name for p in (out / "noisy_dive_sweep.parts").glob("chunk_*.npz"))
    assert len(parts) == len(written) == (3 if after == "outputs" else after)
    assert not list(out.glob("*.json")) and beside(out) == []
    monkeypatch.undo()
    code, text, err = cli(*SWEEP, "--out", out)
    assert code == 0, err
    assert f"{len(written)} resumed" in text
    assert cli("verify", out)[0] == 0


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
def test_a_signal_while_taking_the_lock_leaves_no_lock_file(cli, tmp_path, monkeypatch, sig):
    """The lock file exists from its open() on: a signal then must not leave it behind."""
    real = resultset.os.pwrite

    def pwrite(fd, data, offset):
        os.kill(os.getpid(), sig)  # held until the lock is taken whole
        return real(fd, data, offset)
    monkeypatch.setattr(resultset.os, "pwrite", pwrite)
    out = tmp_path / "out"
    code, _, err = cli("run", SMALL, "--out", out, "--no-progress")
    assert code == 128 + sig and f"interrupted ({sig.name})" in err, err
    assert beside(out) == [] and not out.exists()


def test_an_interrupt_the_command_handled_is_reported_once(cli, tmp_path, monkeypatch):
    """sweep prints its own message; the check for swallowed signals must not add one."""
    real_write = bb.PartStore.write

    def write(self, part):
        real_write(self, part)
        kill_self(signal.SIGINT)
    monkeypatch.setattr(bb.PartStore, "write", write)
    code, _, err = cli(*SWEEP, "--out", tmp_path / "sw")
    assert code == 130 and err.strip().count("\n") == 0, err
    assert "every finished chunk is kept" in err


def test_a_swallowed_interrupt_is_acted_on_at_the_next_chunk(cli, tmp_path, monkeypatch):
    """A library that eats the KeyboardInterrupt (as a pybind11 module init did):
    the run still stops, at the simulator's next chunk, and writes nothing."""
    from blocks.app import runner
    real_checks = runner.run_checks

    def checks_that_swallow(df, **kw):
        try:
            kill_self(signal.SIGINT)
        except KeyboardInterrupt:
            pass  # what the library did
        return real_checks(df, **kw)
    monkeypatch.setattr(runner, "run_checks", checks_that_swallow)
    monkeypatch.setenv("DIVESIM_CACHE", "off")  # the checks run (not read from the cache)
    steps = []
    real_run = Simulator.run
    monkeypatch.setattr(Simulator, "run", lambda self, *a, **k: real_run(
        self, *a, **{**k, "progress": steps.append}))
    out = tmp_path / "out"
    code, _, err = cli("run", DIVE, "--set", "simulation.t_end=10", "--out", out,
                       "--no-progress")
    assert code == 130 and "interrupted (SIGINT)" in err, err
    assert steps == []  # stopped at the end of the first chunk, before its progress
    assert not out.exists() and beside(out) == []


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
def test_a_signal_during_an_import_lets_the_import_finish(cli, tmp_path, monkeypatch, sig):
    """A module is never cut off half-imported (that broke a scipy extension so badly the
    interpreter crashed at exit); the run stops at its next check instead."""
    import importlib
    import sys as _sys
    (tmp_path / "slow_import_mod.py").write_text(
        "import os, signal, time\n"
        f"os.kill(os.getpid(), {int(sig)})\n"
        "for _ in range(1000):\n    time.sleep(0.0001)  # bytecode runs: the handler could fire\n"
        "COMPLETE = True\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    from blocks.app import runner
    real_checks = runner.run_checks
    seen = {}

    def checks_that_import(df, **options):
        mod = importlib.import_module("slow_import_mod")
        seen["complete"] = getattr(mod, "COMPLETE", False)
        return real_checks(df, **options)
    monkeypatch.setattr(runner, "run_checks", checks_that_import)
    monkeypatch.setenv("DIVESIM_CACHE", "off")  # the checks run (not read from the cache)
    out = tmp_path / "out"
    try:
        code, _, err = cli("run", DIVE, "--set", "simulation.t_end=10", "--out", out,
                           "--no-progress")
    finally:
        _sys.modules.pop("slow_import_mod", None)
    assert seen == {"complete": True}
    assert code == 128 + sig and f"interrupted ({sig.name})" in err, err
    assert err.strip().count("\n") == 0 and not out.exists() and beside(out) == []


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
def test_a_signal_while_a_user_import_imports_a_library(cli, tmp_path, monkeypatch, sig):
    """Inside a diagram's imports: the library the user module imports still finishes; the
    signal then stops the user module, which loops without importing anything more."""
    from blocks.core.util import interrupts
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "slow_library_mod.py").write_text(
        "import os, time\n"
        f"os.kill(os.getpid(), {int(sig)})\n"
        "for _ in range(1000):\n    time.sleep(0.0001)\n"
        "COMPLETE = True\n")
    (tmp_path / "user_mod.py").write_text(
        "import slow_library_mod\nopen('after_library', 'w').write(str(slow_library_mod.COMPLETE))"
        "\nwhile True:\n    pass\n")   # no import more: the held signal must still stop it
    (tmp_path / "d.yaml").write_text(
        "imports: [user_mod.py]\nblocks:\n  s: {type: step}\nwires: []\n")
    monkeypatch.syspath_prepend(str(lib))
    monkeypatch.setattr(interrupts, "_LIBRARIES", interrupts._LIBRARIES + (str(lib),))
    monkeypatch.chdir(tmp_path)
    try:
        code, _, err = cli("check", "d.yaml", "--allow-imports")
    finally:
        sys.modules.pop("slow_library_mod", None)
    assert code == 128 + sig, err
    assert (tmp_path / "after_library").read_text() == "True"
    assert f"interrupted ({sig.name}) while importing {tmp_path / 'user_mod.py'} (at " \
           f"{tmp_path / 'user_mod.py'}:" in err and "; imports: at d.yaml:1:11)" in err, err
    assert signal.getsignal(signal.SIGALRM) is signal.SIG_DFL   # the poll is gone


# ---------------------------------------------------------------- real signals
def _start_run(tmp_path: Path):
    """``python -m blocks run`` of a long dive, with TMPDIR private; returns once it
    holds its output lock (the run has started: imports done, handlers installed)."""
    out = tmp_path / "out"
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    # the check cache off: the checks import python-control and scipy after the lock,
    # the window where a Ctrl-C used to be lost
    env = dict(os.environ, PYTHONPATH=str(REPO), TMPDIR=str(tmp), DIVESIM_CACHE="off")
    proc = subprocess.Popen([sys.executable, "-m", "blocks", "run", str(DIVE), "--set",
                             "simulation.t_end=2000", "--out", str(out), "--no-progress"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                            preexec_fn=_sigint_default)
    lock = tmp_path / ".out.lock"
    deadline = time.monotonic() + 120
    while not lock.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)  # waiting for the run to start (not a timing assertion)
    assert lock.exists(), proc.stderr.read().decode() if proc.poll() is not None else "slow"
    return proc, out, tmp


def _interrupted_cleanly(proc, out, tmp, sig) -> None:
    _, err = proc.communicate(timeout=120)
    err = err.decode()
    assert proc.returncode == 128 + sig, err
    assert err.strip().count("\n") == 0 and f"interrupted ({sig.name})" in err
    assert beside(out) == [] and list(tmp.iterdir()) == []
    assert not out.exists() or list(out.iterdir()) == []


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
def test_a_real_signal_from_outside(tmp_path, sig):
    """A batch scheduler's SIGTERM (or Ctrl-C, or a closed terminal) during a long run."""
    proc, out, tmp = _start_run(tmp_path)
    proc.send_signal(sig)
    _interrupted_cleanly(proc, out, tmp, sig)


#: Delays (s) after the run took its lock: while it imports scipy and python-control
#: for its checks, where a Ctrl-C used to be lost or to end in status -2 (see
#: blocks/core/util/interrupts.py), and later in the simulation.
DELAYS = (0.0, 0.2, 0.6, 1.2)
#: Trials per delay; DIVESIM_SIGNAL_TRIALS=30 for a stress run (about 2-3 s a trial).
TRIALS = int(os.environ.get("DIVESIM_SIGNAL_TRIALS", "1"))


@pytest.mark.parametrize("delay", DELAYS)
def test_ctrl_c_from_outside_in_the_first_moments_of_a_run(tmp_path, delay):
    """SIGINT sent from outside soon after the start: never lost (exit 0), never -2."""
    for trial in range(TRIALS):
        folder = tmp_path / str(trial)
        folder.mkdir()
        proc, out, tmp = _start_run(folder)
        time.sleep(delay)  # where in the start-up the signal lands (not a timing assertion)
        proc.send_signal(signal.SIGINT)
        _interrupted_cleanly(proc, out, tmp, signal.SIGINT)


#: ``divesim``'s launcher with a signal sent to itself while it imports blocks.cli
#: (an __import__ hook: where the signal lands is exact, not a matter of timing).
EARLY = """\
import builtins, os, signal, sys
real = builtins.__import__
def hook(name, *args, **kw):
    if name == "blocks.cli":
        os.kill(os.getpid(), signal.{sig})
    return real(name, *args, **kw)
builtins.__import__ = hook
import divesim
sys.exit(divesim.main(["blocks"]))
"""


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: s.name)
def test_a_signal_while_the_divesim_command_starts(repo, sig):
    """Before blocks.cli.main installs its handlers: one line and 128 + N, no traceback."""
    proc = subprocess.run([sys.executable, "-c", EARLY.format(sig=sig.name)], cwd=repo,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 128 + sig, proc.stderr
    assert proc.stderr.strip() == (f"interrupted ({sig.name}) while starting: nothing was "
                                   "run or written")
    assert proc.stdout == ""


def test_the_divesim_command_is_the_launcher(repo):
    """The console script and ``python -m divesim`` run blocks.cli through the launcher."""
    tomllib = pytest.importorskip("tomllib")   # Python 3.11+
    scripts = tomllib.loads((repo / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts["divesim"] == "divesim:main"
    proc = subprocess.run([sys.executable, "-m", "divesim", "blocks"], cwd=repo,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0 and "anfsmc" in proc.stdout, proc.stderr

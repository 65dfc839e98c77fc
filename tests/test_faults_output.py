"""Fault suite, output folders: concurrent writers, locks, read-only and full file systems.

The mixing of concurrent runs is checked through the SHA-256s each set's JSON
records (an independent ``hashlib`` recomputation, not the code under test).
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import multiprocessing as mp
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from blocks.core.io import results
from blocks.core.errors import OutputError
from blocks.core.io.resultset import ResultSet
from blocks.core.run.simulator import Result, Simulator

REPO = Path(__file__).resolve().parents[1]
SMALL = REPO / "tests" / "data" / "small.yaml"
FORK = mp.get_context("fork")


def manifest_ok(folder: Path, json_name: str) -> bool:
    """Every file the JSON lists has the recorded SHA-256 and size (hashlib, independently)."""
    meta = json.loads((folder / json_name).read_text())
    for name, rec in meta["manifest"].items():
        data = (folder / name).read_bytes()
        if hashlib.sha256(data).hexdigest() != rec["sha256"] or len(data) != rec["size"]:
            return False
    return True


def beside(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.parent.iterdir() if p.name.startswith(f".{folder.name}."))


def result_of(tag: int, n: int = 200) -> Result:
    t = np.linspace(0.0, 1.0, n)
    return Result(t, {"a.y": np.full(n, float(tag)), "b.y": t * tag}, "rk4", 0.01, tag)


# ---------------------------------------------------------------- concurrency
def _writer(out: str, tag: int, start, outcome) -> None:
    start.wait()
    try:
        results.write_result(result_of(tag), out, "run", {"tag": tag})
        outcome.put((tag, "ok"))
    except OutputError as exc:
        outcome.put((tag, str(exc)))


def _reader(out: str, stop, seen) -> None:
    """Open the folder once, read JSON and CSV through it: a mix would show here."""
    mixed = reads = 0
    while not stop.is_set():
        time.sleep(0.0005)  # leave the CPU to the writers
        try:
            fd = os.open(out, os.O_RDONLY | os.O_DIRECTORY)
        except FileNotFoundError:
            continue
        try:
            with open(os.open("run.json", os.O_RDONLY, dir_fd=fd)) as fh:
                meta = json.load(fh)
            with open(os.open("run.csv", os.O_RDONLY, dir_fd=fd), "rb") as fh:
                csv = fh.read()
        except (FileNotFoundError, ValueError):
            continue  # the old folder was deleted under us: nothing read, nothing mixed
        finally:
            os.close(fd)
        reads += 1
        if hashlib.sha256(csv).hexdigest() != meta["manifest"]["run.csv"]["sha256"]:
            mixed += 1
    seen.put((reads, mixed))


def test_concurrent_writers_never_mix_a_set(tmp_path):
    """25 trials of 4 processes racing into one folder while a reader reads through it."""
    trials, writers = 25, 4
    out = tmp_path / "out"
    counts = {"ok": 0, "busy": 0}
    stop, seen = FORK.Event(), FORK.Queue()
    reader = FORK.Process(target=_reader, args=(str(out), stop, seen))
    reader.start()
    try:
        for trial in range(trials):
            start, outcome = FORK.Event(), FORK.Queue()
            procs = [FORK.Process(target=_writer, args=(str(out), trial * 10 + w, start, outcome))
                     for w in range(writers)]
            for p in procs:
                p.start()
            start.set()
            for p in procs:
                p.join(60)
                assert p.exitcode == 0
            got = [outcome.get(timeout=10) for _ in procs]
            winners = [tag for tag, what in got if what == "ok"]
            for tag, what in got:
                if what != "ok":
                    assert "is being written by another divesim run" in what and str(out) in what
                    assert "pid" in what
            counts["ok"] += len(winners)
            counts["busy"] += writers - len(winners)
            assert winners  # someone always gets through
            meta = json.loads((out / "run.json").read_text())
            assert meta["tag"] in winners and manifest_ok(out, "run.json")
            csv = np.loadtxt(out / "run.csv", delimiter=",", skiprows=1)
            assert np.all(csv[:, 1] == meta["tag"])  # the CSV is the JSON's run
            assert sorted(p.name for p in out.iterdir()) == ["run.csv", "run.json", "run.npz"]
            assert beside(out) == []
    finally:
        stop.set()
        reader.join(30)
    reads, mixed = seen.get(timeout=10)
    print(f"{trials} trials x {writers} writers: {counts['ok']} wrote, {counts['busy']} "
          f"refused (busy); reader: {reads} consistent reads, {mixed} mixed")
    assert mixed == 0 and reads > 0


def _hold(out: str, ready, release) -> None:
    with ResultSet(out, "run.json"):
        ready.set()
        release.wait(60)


def test_a_second_run_fails_at_once_naming_the_folder_and_the_pid(tmp_path, cli, monkeypatch):
    out = tmp_path / "out"
    ready, release = FORK.Event(), FORK.Event()
    holder = FORK.Process(target=_hold, args=(str(out), ready, release))
    holder.start()
    try:
        assert ready.wait(30)
        ran = []
        monkeypatch.setattr(Simulator, "run", lambda *a, **k: ran.append(1))
        code, _, err = cli("run", SMALL, "--out", out)
        assert code == 2 and not ran  # refused before simulating
        assert f"the output folder {out} is being written by another divesim run " \
               f"(pid {holder.pid})" in err
        assert "Traceback" not in err
    finally:
        release.set()
        holder.join(30)
    monkeypatch.undo()
    assert cli("run", SMALL, "--out", out)[0] == 0  # the lock went with its holder


def test_a_stale_lock_of_a_dead_process_is_cleaned(tmp_path, cli):
    out = tmp_path / "out"
    dead = subprocess.Popen(["true"])
    dead.wait()
    lock = tmp_path / ".out.lock"
    lock.write_text(f"{dead.pid}\n")  # a run killed with SIGKILL leaves this (no flock held)
    (tmp_path / ".out.new-killed").mkdir()  # and its staging folder
    (tmp_path / ".out.new-killed" / "run.csv").write_text("half")
    code, _, err = cli("run", SMALL, "--out", out)
    assert code == 0, err
    assert f"took over the lock of pid {dead.pid}" in err
    assert beside(out) == []  # lock file and the dead run's staging folder are gone
    assert cli("verify", out)[0] == 0


# ---------------------------------------------------------------- verify
def test_verify_exit_codes(tmp_path, cli):
    out = tmp_path / "out"
    assert cli("run", SMALL, "--out", out, "--plot")[0] == 0
    code, text, _ = cli("verify", out)
    assert code == 0 and "3 files match" in text
    png = out / "small.png"
    data = bytearray(png.read_bytes())
    data[100] ^= 1  # same size, one bit flipped
    png.write_bytes(bytes(data))
    code, _, err = cli("verify", out)
    assert code == 1 and f"{png}: SHA-256 differs" in err
    png.unlink()
    code, _, err = cli("verify", out)
    assert code == 1 and f"{png}: missing" in err
    (tmp_path / "plain").mkdir()
    (tmp_path / "plain" / "x.json").write_text('{"a": 1}')
    assert cli("verify", tmp_path / "plain")[0] == 2
    assert cli("verify", tmp_path / "nothing")[0] == 2
    assert cli("verify", png.with_name("small.csv"))[0] == 2  # a file, not a folder


def test_out_must_not_be_the_current_folder(tmp_path, cli, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for out in (".", str(tmp_path), "/"):
        code, _, err = cli("run", SMALL, "--out", out)
        assert code == 2 and "name a folder of their own" in err, out
    assert list(tmp_path.iterdir()) == []


# ---------------------------------------------------------------- read-only, full
@contextlib.contextmanager
def tmpfs(path: Path, size: str, readonly: bool = False):
    """A small tmpfs at ``path`` (root only); skips the test where it cannot mount."""
    path.mkdir()
    opts = f"size={size}" + (",ro" if readonly else "")
    try:
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", opts, "tmpfs", str(path)],
                           capture_output=True, text=True)
    except FileNotFoundError:
        pytest.skip("no mount command: cannot make a small or read-only file system")
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs (needs root or CAP_SYS_ADMIN): {r.stderr.strip()}")
    try:
        yield path
    finally:
        subprocess.run(["umount", "-l", str(path)], check=False)


def remount(path: Path, opts: str) -> None:
    subprocess.run(["mount", "-o", f"remount,{opts}", str(path)], check=True)


def test_a_read_only_folder_exits_2_before_simulating(tmp_path, cli, monkeypatch):
    """On a read-only mount (works as root, where chmod would not stop writes)."""
    with tmpfs(tmp_path / "ro", "4m") as mnt:
        out = mnt / "res"
        assert cli("run", SMALL, "--out", out)[0] == 0
        before = {p.name: p.read_bytes() for p in out.iterdir()}
        remount(mnt, "ro")
        try:
            ran = []
            monkeypatch.setattr(Simulator, "run", lambda *a, **k: ran.append(1))
            for target in (out, mnt / "new" / "deeper"):
                code, _, err = cli("run", SMALL, "--out", target)
                assert code == 2 and not ran
                assert str(target) in err and "Read-only file system" in err
                assert "Traceback" not in err
            assert {p.name: p.read_bytes() for p in out.iterdir()} == before
        finally:
            remount(mnt, "rw")


def test_a_full_file_system_exits_2_before_simulating(tmp_path, cli, monkeypatch):
    with tmpfs(tmp_path / "full", "256k") as mnt:
        ran = []
        monkeypatch.setattr(Simulator, "run", lambda *a, **k: ran.append(1))
        code, _, err = cli("run", SMALL, "--out", mnt / "res")
        assert code == 2 and not ran
        assert f"the output folder {mnt / 'res'} has" in err and "MB free" in err
        assert list(mnt.iterdir()) == []  # nothing at all: no folder, staging or lock


def test_a_disk_filling_up_during_the_run_keeps_the_previous_set(tmp_path, cli, monkeypatch):
    with tmpfs(tmp_path / "fill", "3m") as mnt:
        out = mnt / "res"
        assert cli("run", SMALL, "--out", out, "--plot")[0] == 0
        before = {p.name: p.read_bytes() for p in out.iterdir()}
        real = Simulator.run

        def run_then_fill(self, *a, **k):
            res = real(self, *a, **k)
            with open(mnt / "ballast", "wb") as fh:  # someone else fills the disk
                with contextlib.suppress(OSError):
                    while True:
                        fh.write(b"\0" * 65536)
                        fh.flush()
            return res
        monkeypatch.setattr(Simulator, "run", run_then_fill)
        code, _, err = cli("run", SMALL, "--out", out, "--plot")
        assert code == 2, err
        assert "No space left on device" in err and str(out) in err
        assert "previous results there are kept" in err and "Traceback" not in err
        (mnt / "ballast").unlink()
        assert {p.name: p.read_bytes() for p in out.iterdir()} == before
        assert sorted(p.name for p in mnt.iterdir()) == ["res"]  # no staging, no lock
        assert cli("verify", out)[0] == 0

"""Fault suite, hostile input: damaged compiled code, hostile SSP archives, unsafe names,
output folders that cannot be written.

The CLI runs in a subprocess (``python -m blocks``), as a user would run it: each test
checks the exit code, the message, that no traceback was printed and that nothing was
left behind.
"""
from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SMALL = REPO / "tests" / "data" / "small.yaml"


def divesim(*argv, cwd: Path, **env) -> subprocess.CompletedProcess:
    """``python -m blocks ARGV`` in ``cwd`` with this checkout first on the path."""
    full = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": str(REPO),
            "HOME": os.environ.get("HOME", str(cwd)), "MPLBACKEND": "Agg", **env}
    return subprocess.run([sys.executable, "-m", "blocks", *map(str, argv)], cwd=cwd,
                          env=full, capture_output=True, text=True, timeout=600)


def beside(folder: Path) -> list[str]:
    """Entries divesim keeps beside ``folder`` (lock, staging, old): none once it exits."""
    return sorted(p.name for p in folder.parent.iterdir() if p.name.startswith(f".{folder.name}."))


# ---------------------------------------------------------------- compiled code
def test_a_damaged_compiled_library_is_rebuilt_not_loaded(tmp_path):
    cache = tmp_path / "cache"
    first = divesim("run", SMALL, "--backend", "c", "--out", "one", "--no-progress",
                    cwd=tmp_path, DIVESIM_CACHE_DIR=str(cache))
    assert first.returncode == 0, first.stderr
    (lib,) = (cache / "c").glob("dv_*.so")
    digest = lib.with_name(lib.name + ".sha256")
    assert digest.read_text().strip() == hashlib.sha256(lib.read_bytes()).hexdigest()
    data = bytearray(lib.read_bytes())
    for at in range(len(data) // 4, len(data), 97):  # damage the code all over
        data[at] ^= 0xFF
    lib.write_bytes(bytes(data))
    again = divesim("run", SMALL, "--backend", "c", "--out", "two", "--no-progress",
                    cwd=tmp_path, DIVESIM_CACHE_DIR=str(cache))
    assert again.returncode == 0, again.stderr
    assert "Traceback" not in again.stderr
    assert digest.read_text().strip() == hashlib.sha256(lib.read_bytes()).hexdigest()
    assert lib.read_bytes() != bytes(data)
    for name in ("small.csv", "small.npz"):
        assert (tmp_path / "one" / name).read_bytes() == (tmp_path / "two" / name).read_bytes()
    assert beside(tmp_path / "two") == []


def test_a_library_without_its_digest_is_rebuilt(tmp_path, monkeypatch):
    from blocks.core.compile import c_compiler as cc
    monkeypatch.setenv("DIVESIM_CACHE_DIR", str(tmp_path))
    source = "int dv_answer(void) { return 42; }\n"
    path = cc.library_path(source)
    cc.compile_to(source, path)
    assert cc.intact(path)
    cc.digest_path(path).unlink()
    assert not cc.intact(path)
    lib, compiled = cc.load(source)
    assert compiled and cc.intact(path) and lib.dv_answer() == 42


@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_failed_run_leaves_no_staging_folder(tmp_path, backend):
    (tmp_path / "bad.yaml").write_text(
        "name: bad\nblocks:\n  i: {type: integrator, initial: 1.0}\n  g: {type: gain, k: 1000}\n"
        "wires:\n  - i.y -> g.u\n  - g.y -> i.u\nsimulation: {t_end: 10.0, dt: 0.01}\n")
    assert divesim("run", SMALL, "--out", "res", cwd=tmp_path).returncode == 0
    before = sorted(p.name for p in (tmp_path / "res").iterdir())
    proc = divesim("run", "bad.yaml", "--backend", backend, "--out", "res", "--no-progress",
                   cwd=tmp_path, DIVESIM_CACHE_DIR=str(tmp_path / "cache"))
    assert proc.returncode not in (0, 139) and "Traceback" not in proc.stderr, proc.stderr
    assert beside(tmp_path / "res") == []
    assert sorted(p.name for p in (tmp_path / "res").iterdir()) == before

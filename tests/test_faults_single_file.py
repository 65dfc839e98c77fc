"""Fault suite, single-file outputs: written aside and renamed, never half-written.

``draw -o``, ``linearize --json``, ``fmu build`` and ``fmu export`` write one
file each through :func:`blocks.core.io.results.atomic_path`. A failure in the
middle of the write (here a full disk, simulated after half the bytes, or an
interrupt) must leave the previous file byte for byte and no temporary file.
"""
from __future__ import annotations

import errno
import pathlib
import zipfile
from pathlib import Path

import pytest

from blocks.core.io.results import atomic_path, write_bytes

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_5m.yaml"
SMALL = REPO / "tests" / "data" / "small.yaml"
OLD = b"the previous complete file\n"


def full_disk_halfway(monkeypatch):
    """Path.write_bytes writes half its data, then fails as a full disk does."""
    real = pathlib.Path.write_bytes

    def half(self, data):
        real(self, bytes(data)[:len(data) // 2])
        raise OSError(errno.ENOSPC, "No space left on device", str(self))
    monkeypatch.setattr(pathlib.Path, "write_bytes", half)


def zip_fails_after_first_entry(monkeypatch):
    """An FMU's zip fails (full disk) after its first entry is written."""
    import fmu.package as fb
    real, calls = fb.zip_write, []

    def write(zf, name, data, executable=False):
        if calls:
            raise OSError(errno.ENOSPC, "No space left on device")
        calls.append(name)
        real(zf, name, data, executable)
    monkeypatch.setattr(fb, "zip_write", write)


def only_the_old_file(path: Path) -> None:
    assert path.read_bytes() == OLD
    assert sorted(p.name for p in path.parent.iterdir()) == [path.name]  # no .part left


@pytest.mark.parametrize("failure", [OSError(errno.ENOSPC, "No space left on device"),
                                     KeyboardInterrupt()], ids=["full-disk", "interrupt"])
def test_atomic_path_keeps_the_old_file_when_the_write_fails(tmp_path, failure):
    target = tmp_path / "out" / "x.bin"
    target.parent.mkdir()
    target.write_bytes(OLD)
    with pytest.raises(type(failure)) as info:
        with atomic_path(target) as tmp:
            tmp.write_bytes(b"half of the new")
            assert target.read_bytes() == OLD  # nothing is visible until the rename
            raise failure
    only_the_old_file(target)
    if isinstance(failure, OSError):
        assert info.value.filename == str(target)  # names the file asked for, not the .part
    write_bytes(target, b"new")
    assert target.read_bytes() == b"new"
    assert sorted(p.name for p in target.parent.iterdir()) == ["x.bin"]


@pytest.mark.parametrize("suffix", [".svg", ".png"])
def test_draw_o_half_written_keeps_the_old_drawing(cli, tmp_path, monkeypatch, suffix):
    out = tmp_path / "pic" / f"dive{suffix}"
    out.parent.mkdir()
    out.write_bytes(OLD)
    full_disk_halfway(monkeypatch)
    code, _, err = cli("draw", DIVE, "-o", out)
    assert code == 2 and "No space left on device" in err and str(out) in err, err
    assert "Traceback" not in err
    only_the_old_file(out)
    monkeypatch.undo()
    assert cli("draw", DIVE, "-o", out)[0] == 0
    data = out.read_bytes()
    assert data.startswith(b"<svg" if suffix == ".svg" else b"\x89PNG") or b"<svg" in data[:200]


def test_linearize_json_half_written_keeps_the_old_json(cli, tmp_path, monkeypatch):
    out = tmp_path / "lin" / "plant.json"
    out.parent.mkdir()
    out.write_bytes(OLD)
    full_disk_halfway(monkeypatch)
    code, _, err = cli("linearize", DIVE, "--block", "plant", "--json", out)
    assert code == 2 and "No space left on device" in err and str(out) in err, err
    only_the_old_file(out)
    monkeypatch.undo()
    assert cli("linearize", DIVE, "--block", "plant", "--json", out)[0] == 0
    import json
    assert "A" in json.loads(out.read_text())


def test_fmu_build_failing_mid_zip_keeps_the_old_fmu(tmp_path, monkeypatch):
    from blocks.auv.plant_fmu import build_fmu
    target = tmp_path / "b" / "AUVDiving.fmu"
    target.parent.mkdir()
    target.write_bytes(OLD)
    zip_fails_after_first_entry(monkeypatch)
    with pytest.raises(OSError, match="No space left on device"):
        build_fmu(target)
    only_the_old_file(target)


def test_fmu_export_failing_mid_zip_keeps_the_old_fmu(cli, tmp_path, monkeypatch):
    target = tmp_path / "e" / "small.fmu"
    target.parent.mkdir()
    target.write_bytes(OLD)
    zip_fails_after_first_entry(monkeypatch)
    code, _, err = cli("fmu", "export", SMALL, "--out", target)
    assert code == 2 and "No space left on device" in err and str(target) in err, err
    only_the_old_file(target)
    monkeypatch.undo()
    assert cli("fmu", "export", SMALL, "--out", target)[0] == 0
    with zipfile.ZipFile(target) as zf:
        assert "modelDescription.xml" in zf.namelist()

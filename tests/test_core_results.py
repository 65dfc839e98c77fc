"""Atomic result writing: a set of results is complete or visibly incomplete."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

from blocks.core.io import results
from blocks.core.run.simulator import Result


def make_result() -> Result:
    t = np.linspace(0.0, 1.0, 11)
    return Result(t, {"a.y": np.sin(t) / 3.0, "b.z": np.exp(-t) * 1e-7}, "rk4", 0.1, 7)


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".part")
                  or p.name.startswith("."))


def test_writes_csv_npz_and_json(tmp_path):
    r = make_result()
    paths = results.write_result(r, tmp_path, "run", {"diagram": "x.yaml"},
                                 extra={"run.png": b"\x89PNG fake"})
    assert {p.name for p in tmp_path.iterdir()} == {"run.csv", "run.npz", "run.json", "run.png"}
    header = (tmp_path / "run.csv").read_text().splitlines()[0]
    assert header == "t,a.y,b.z"
    data = np.loadtxt(tmp_path / "run.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(data[:, 0], r.t)  # %.17g round-trips exactly
    np.testing.assert_array_equal(data[:, 1], r["a.y"])
    np.testing.assert_array_equal(data[:, 2], r["b.z"])
    with np.load(tmp_path / "run.npz") as npz:
        np.testing.assert_array_equal(npz["t"], r.t)
        np.testing.assert_array_equal(npz["a.y"], r["a.y"])
    meta = json.loads((tmp_path / "run.json").read_text())
    assert meta["diagram"] == "x.yaml"
    assert (meta["solver"], meta["dt"], meta["seed"], meta["samples"]) == ("rk4", 0.1, 7, 11)
    assert meta["signals"] == ["a.y", "b.z"]
    assert meta["versions"]["numpy"] == np.__version__
    assert set(meta["files"].values()) == {"run.csv", "run.npz", "run.png"}
    assert paths["json"] == tmp_path / "run.json"
    assert leftovers(tmp_path) == []


def test_json_records_the_sha256_and_size_of_every_file(tmp_path):
    import hashlib
    results.write_result(make_result(), tmp_path, "run", {}, extra={"run.png": b"png"})
    manifest = json.loads((tmp_path / "run.json").read_text())["manifest"]
    assert sorted(manifest) == ["run.csv", "run.npz", "run.png"]
    for name, rec in manifest.items():
        data = (tmp_path / name).read_bytes()
        assert rec == {"sha256": hashlib.sha256(data).hexdigest(), "size": len(data)}


def siblings(folder: Path) -> list[str]:
    """Staging folders or lock files a result set left beside ``folder``."""
    return sorted(p.name for p in folder.parent.iterdir()
                  if p.name.startswith(f".{folder.name}."))


def test_files_are_created_like_ordinary_files(tmp_path):
    """Results are shared files: their mode follows the umask, as open() would."""
    (tmp_path / "plain").write_text("x")
    results.write_result(make_result(), tmp_path, "run", {})
    want = (tmp_path / "plain").stat().st_mode & 0o777
    for name in ("run.csv", "run.npz", "run.json"):
        assert (tmp_path / name).stat().st_mode & 0o777 == want, name


@pytest.mark.parametrize("exc", [RuntimeError("disk full"), KeyboardInterrupt()])
def test_interrupted_npz_keeps_the_previous_set_and_no_temp(tmp_path, monkeypatch, exc):
    out = tmp_path / "out"
    results.write_result(make_result(), out, "run", {"tag": "old"})
    before = {p.name: p.read_bytes() for p in out.iterdir()}

    def boom(fh, **arrays):
        fh.write(b"PK\x03\x04 half a zip")
        raise exc
    monkeypatch.setattr(np, "savez", boom)
    with pytest.raises(type(exc)):
        results.write_result(make_result(), out, "run", {"tag": "new"})
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert siblings(out) == []


def test_a_write_error_names_the_folder_and_keeps_the_old_set(tmp_path, monkeypatch):
    from blocks.core.errors import OutputError
    out = tmp_path / "out"
    results.write_result(make_result(), out, "run", {"tag": "old"})
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    real = results.csv_text
    monkeypatch.setattr(results, "csv_text", lambda *a: real(*a) + "x" * 10)

    def full(fh, **arrays):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(np, "savez", full)
    with pytest.raises(OutputError, match=r"cannot write run.npz into the output folder "
                       r".*out: No space left on device; the previous results there are kept"):
        results.write_result(make_result(), out, "run", {"tag": "new"})
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert siblings(out) == []


def test_a_failed_swap_keeps_the_previous_set(tmp_path, monkeypatch):
    """Deliberate change: a failed rewrite used to delete the old JSON; now the old set stays."""
    from blocks.core.io import resultset
    from blocks.core.errors import OutputError
    out = tmp_path / "out"
    results.write_result(make_result(), out, "run", {"tag": "old"})
    before = {p.name: p.read_bytes() for p in out.iterdir()}

    def refuse(a, b):
        raise OSError(5, "Input/output error")
    monkeypatch.setattr(resultset, "_exchange", refuse)
    with pytest.raises(OutputError, match="previous results there are kept"):
        results.write_result(make_result(), out, "run", {"tag": "new"})
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert siblings(out) == []


def test_other_files_in_the_folder_survive_and_stale_files_of_the_set_go(tmp_path):
    out = tmp_path / "out"
    results.write_result(make_result(), out, "run", {}, extra={"run.png": b"png"})
    (out / "notes.txt").write_text("mine")
    (out / "sub").mkdir()
    (out / "sub" / "f").write_text("deep")
    results.write_result(make_result(), out, "other", {})
    results.write_result(make_result(), out, "run", {})  # no PNG this time
    names = sorted(p.name for p in out.iterdir())
    assert names == ["notes.txt", "other.csv", "other.json", "other.npz", "run.csv",
                     "run.json", "run.npz", "sub"]
    assert (out / "sub" / "f").read_text() == "deep"
    assert (out / "notes.txt").read_text() == "mine"


def test_the_fallback_swap_without_rename_exchange(tmp_path, monkeypatch):
    from blocks.core.io import resultset
    monkeypatch.setattr(resultset, "_exchange", lambda a, b: False)
    out = tmp_path / "out"
    results.write_result(make_result(), out, "run", {"tag": "old"})
    results.write_result(make_result(), out, "run", {"tag": "new"})
    assert json.loads((out / "run.json").read_text())["tag"] == "new"
    assert siblings(out) == []


def test_a_crash_between_the_fallback_renames_is_recovered(tmp_path):
    """The old folder left at .out.old-* (no out) is put back by the next writer."""
    out = tmp_path / "out"
    results.write_result(make_result(), out, "run", {"tag": "old"})
    os.rename(out, tmp_path / ".out.old-crash")
    (tmp_path / ".out.new-crash").mkdir()  # a staging folder of the crashed run
    with pytest.raises(RuntimeError):
        with resultset_for(out):
            raise RuntimeError
    assert json.loads((out / "run.json").read_text())["tag"] == "old"
    assert siblings(out) == []


def resultset_for(out):
    from blocks.core.io.resultset import ResultSet
    return ResultSet(out, "run.json")


def test_atomic_path_keeps_the_old_file_on_failure(tmp_path):
    target = tmp_path / "f.txt"
    target.write_text("old")
    with pytest.raises(ValueError):
        with results.atomic_path(target) as tmp:
            tmp.write_text("new, half")
            raise ValueError
    assert target.read_text() == "old"
    assert leftovers(tmp_path) == []

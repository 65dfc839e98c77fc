"""Fault suite, hostile input: damaged compiled code, hostile SSP archives, unsafe names,
output folders that cannot be written.

The CLI runs in a subprocess (``python -m blocks``), as a user would run it: each test
checks the exit code, the message, that no traceback was printed and that nothing was
left behind.
"""
from __future__ import annotations

import hashlib
import os
import re
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import pytest

from blocks.core.errors import UserError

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


# ---------------------------------------------------------------- SSP archives
@pytest.fixture(scope="module")
def small_ssp(tmp_path_factory) -> Path:
    from blocks import load
    from fmu.ssp import write_ssp
    return write_ssp(load(SMALL), tmp_path_factory.mktemp("ssp") / "small.ssp")


def rewrite(ssp: Path, out: Path, rename: dict[str, str] | None = None,
            extra: list[tuple[zipfile.ZipInfo | str, bytes]] = ()) -> Path:
    """A copy of ``ssp`` with entries renamed (in the SSD too) and ``extra`` entries added."""
    rename = rename or {}
    with zipfile.ZipFile(ssp) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            data = src.read(info)
            if info.filename == "SystemStructure.ssd":
                text = data.decode()
                for old, new in rename.items():
                    text = text.replace(old, new)
                data = text.encode()
            dst.writestr(rename.get(info.filename, info.filename), data)
        for info, data in extra:
            dst.writestr(info, data)
    return out


@pytest.fixture
def private_tmp(tmp_path, monkeypatch) -> Path:
    """tempfile's folder, two levels down in tmp_path: a climb of ../../ lands in tmp_path."""
    folder = tmp_path / "a" / "b"
    folder.mkdir(parents=True)
    monkeypatch.setattr(tempfile, "tempdir", str(folder))
    return folder


def test_an_ssp_component_named_to_climb_out_stays_inside(small_ssp, tmp_path, private_tmp):
    from fmu.ssp import simulate_sequential
    bad = rewrite(small_ssp, tmp_path / "bad.ssp", {'name="loop"': 'name="../../X"'})
    want = simulate_sequential(small_ssp, 1.0, 0.01, ["loop"], [("loop", "g.y")])
    got = simulate_sequential(bad, 1.0, 0.01, ["../../X"], [("../../X", "g.y")])
    assert (got == want).all()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a", "bad.ssp"]
    assert list(private_tmp.iterdir()) == [] and list((tmp_path / "a").iterdir()) == [private_tmp]


@pytest.mark.parametrize("entry", ["../evil.fmu", "/abs/evil.fmu", "resources/../../evil.fmu"])
def test_an_ssp_entry_that_climbs_out_is_refused(small_ssp, tmp_path, private_tmp, entry):
    from fmu.ssp import simulate_sequential
    bad = rewrite(small_ssp, tmp_path / "bad.ssp", {"resources/loop.fmu": entry})
    with pytest.raises(UserError, match=r"SSP '.*bad.ssp': entry .* (climbs out|absolute)"):
        simulate_sequential(bad, 1.0, 0.01, ["loop"], [("loop", "g.y")])
    assert list(private_tmp.iterdir()) == [] and not (tmp_path / "evil.fmu").exists()


def test_an_ssp_source_that_names_no_entry_is_refused(small_ssp, tmp_path, private_tmp):
    from fmu.ssp import simulate_sequential
    bad = rewrite(small_ssp, tmp_path / "bad.ssp",
                  {'source="resources/loop.fmu"': 'source="../../loop.fmu"'})
    with pytest.raises(UserError, match=r"component 'loop': its source '../../loop.fmu' is no"):
        simulate_sequential(bad, 1.0, 0.01, ["loop"], [("loop", "g.y")])
    assert list(private_tmp.iterdir()) == []


def test_an_ssp_padding_entry_over_the_size_limit_is_refused(small_ssp, tmp_path, private_tmp,
                                                            monkeypatch):
    from fmu.ssp import simulate_sequential
    pad = zipfile.ZipInfo("resources/padding.bin")
    pad.compress_type = zipfile.ZIP_STORED  # no ratio to catch: only the size
    bad = rewrite(small_ssp, tmp_path / "bad.ssp", extra=[(pad, os.urandom(3 << 20))])
    monkeypatch.setenv("DIVESIM_FMU_MAX_BYTES", str(2 << 20))
    with pytest.raises(UserError, match=r"unpacks to \d+ bytes, more than the limit of 2097152"):
        simulate_sequential(bad, 1.0, 0.01, ["loop"], [("loop", "g.y")])
    assert list(private_tmp.iterdir()) == []


def test_an_ssp_zip_bomb_is_refused_before_anything_is_extracted(small_ssp, tmp_path,
                                                                 private_tmp):
    from fmu.ssp import simulate_sequential
    bad = rewrite(small_ssp, tmp_path / "bad.ssp", extra=[("resources/bomb.bin", bytes(64 << 20))])
    with pytest.raises(UserError, match=r"entry 'resources/bomb.bin' is compressed .* zip bomb"):
        simulate_sequential(bad, 1.0, 0.01, ["loop"], [("loop", "g.y")])
    assert list(private_tmp.iterdir()) == []


def test_only_the_components_of_an_ssp_are_extracted(small_ssp, tmp_path):
    from fmu.archive import extract_ssp
    bad = rewrite(small_ssp, tmp_path / "padded.ssp",
                  extra=[("resources/padding.bin", os.urandom(1 << 20)), ("notes.txt", b"hi")])
    target = tmp_path / "x"
    target.mkdir()
    ssd, found = extract_ssp(bad, target)
    assert list(found) == ["loop"] and found["loop"][0] == target / "0"
    files = sorted(str(p.relative_to(target)) for p in target.rglob("*") if p.is_file())
    assert files == ["0/binaries/linux64/small_loop.so", "0/modelDescription.xml"]


# ---------------------------------------------------------------- names
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,63}")


def test_model_identifiers_are_ascii_short_and_distinct():
    from fmu.export import model_identifier
    names = ["ünï日本", "unï日本", "a" * 250, "a" * 249 + "b", "1x", "m_1x", "my-loop", "my_loop",
             "", "x" * 64, "x" * 65]
    ids = [model_identifier(n) for n in names]
    assert all(IDENTIFIER.fullmatch(i) for i in ids), ids
    assert len(set(ids)) == len(ids)
    assert model_identifier("small") == "small" and model_identifier("x" * 64) == "x" * 64


@pytest.mark.parametrize("stem", ["ünï日本", "a" * 250])
def test_fmu_export_of_any_file_name_writes_a_safe_identifier(tmp_path, stem):
    from fmpy import read_model_description
    (tmp_path / f"{stem}.yaml").write_text(SMALL.read_text())
    proc = divesim("fmu", "export", f"{stem}.yaml", "--out", "build", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr and "File name too long" not in proc.stderr
    (fmu,) = (tmp_path / "build").iterdir()
    ident = read_model_description(str(fmu)).coSimulation.modelIdentifier
    assert IDENTIFIER.fullmatch(ident) and fmu.name == f"{ident}.fmu"
    with zipfile.ZipFile(fmu) as zf:
        assert f"binaries/linux64/{ident}.so" in zf.namelist()


def test_a_dollar_in_names_and_titles_is_drawn_as_typed(tmp_path):
    (tmp_path / "p$x^$.yaml").write_text(SMALL.read_text() + (
        "outputs:\n  plot:\n    - {title: 'p$x^$', ylabel: '$a', "
        "signals: [{signal: g.y, label: 'cost $$ \\frac'}]}\n"))
    drawn = divesim("draw", "p$x^$.yaml", "-o", "p.png", cwd=tmp_path)
    assert drawn.returncode == 0 and "Traceback" not in drawn.stderr, drawn.stderr
    ran = divesim("run", "p$x^$.yaml", "--plot", "--out", "res", "--no-progress", cwd=tmp_path)
    assert ran.returncode == 0 and "Traceback" not in ran.stderr, ran.stderr
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "res" / "small.png").read_bytes()[:4] == b"\x89PNG"


# ---------------------------------------------------------------- output folders
def test_fmu_build_into_a_device_exits_2(tmp_path):
    proc = divesim("fmu", "build", "--out", "/dev/full", cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert "--out /dev/full is not a folder" in proc.stderr and "Traceback" not in proc.stderr
    assert not any(p.name.startswith(".full.") for p in Path("/dev").iterdir())


@pytest.mark.parametrize("command", [("fmu", "build"), ("run", SMALL, "--no-progress")],
                         ids=["fmu-build", "run"])
@pytest.mark.parametrize("content", [False, True], ids=["empty", "with-a-file"])
def test_a_write_protected_folder_is_refused_even_as_root(tmp_path, command, content):
    np_ = tmp_path / "np"
    np_.mkdir()
    if content:
        (np_ / "mine.txt").write_text("keep me")
    np_.chmod(0o555)
    try:
        for out in ("np", "np/sub", "np/sub/deeper"):
            proc = divesim(*command, "--out", out, cwd=tmp_path)
            assert proc.returncode == 2, (out, proc.stdout, proc.stderr)
            assert "write-protected (mode 555" in proc.stderr and "chmod u+w" in proc.stderr
            assert "Traceback" not in proc.stderr
            assert sorted(p.name for p in np_.iterdir()) == (["mine.txt"] if content else [])
            assert sorted(p.name for p in tmp_path.iterdir()) == ["np"]
    finally:
        np_.chmod(0o755)


def _two_sets_as(uid: int, gid: int, out: str, outcome) -> None:
    from blocks.core.io.resultset import ResultSet
    os.setgid(gid)
    os.setuid(uid)
    try:
        for k in range(2):  # the second set swaps out the first one's folder
            with ResultSet(out, "x.json") as rs:
                rs.write_bytes("x.txt", b"%d" % k)
                rs.commit({})
        outcome.put(beside(Path(out)))
    except Exception as exc:  # reported to the test
        outcome.put(repr(exc))


@pytest.mark.skipif(os.geteuid() != 0, reason="writes as another user (needs root)")
def test_read_only_folders_of_an_old_set_leave_no_staging_folder():
    """Not as root: a read-only subfolder kept in the output folder (its files linked into
    the new set) still lets the old folder, swapped out, be removed."""
    import multiprocessing
    import pwd
    import shutil
    nobody = pwd.getpwnam("nobody")
    top = Path(tempfile.mkdtemp(prefix="dv-nobody-", dir="/tmp"))  # outside root's 0700 tmp
    try:
        keep = top / "res" / "keep"
        keep.mkdir(parents=True)
        (keep / "notes.txt").write_text("mine")
        for p in (top, top / "res", keep, keep / "notes.txt"):
            os.chown(p, nobody.pw_uid, nobody.pw_gid)
        keep.chmod(0o555)
        ctx = multiprocessing.get_context("fork")
        outcome = ctx.Queue()
        child = ctx.Process(target=_two_sets_as,
                            args=(nobody.pw_uid, nobody.pw_gid, str(top / "res"), outcome))
        child.start()
        child.join(60)
        assert outcome.get(timeout=5) == []
        assert (keep / "notes.txt").read_text() == "mine" and (top / "res" / "x.txt").exists()
    finally:
        shutil.rmtree(top, ignore_errors=True)

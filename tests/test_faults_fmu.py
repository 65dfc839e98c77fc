"""Fault suite, hostile FMU archives: bombs, traversal, broken descriptions.

Every archive is built here from a real ``AUVDiving.fmu`` (or by hand) and
given to ``divesim run`` (the ``fmu`` block) and ``divesim linearize --fmu``.
Each must end in exit 2 with a message naming the FMU file, no traceback, and
nothing left in the temporary folder. The limits are lowered through their
environment variables so that no case needs a large file.
"""
from __future__ import annotations

import os
import re
import stat
import struct
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import pytest

from fmu import archive as fa

REPO = Path(__file__).resolve().parents[1]
COMMANDS = ["run", "linearize"]


@pytest.fixture(scope="module")
def real(tmp_path_factory) -> Path:
    from blocks.auv.plant_fmu import build_fmu
    return build_fmu(tmp_path_factory.mktemp("real"))


@pytest.fixture(scope="module")
def real3(tmp_path_factory) -> Path:
    from blocks.auv.plant_fmu import build_fmu
    return build_fmu(tmp_path_factory.mktemp("real3") / "AUVDiving3.fmu", fmi_version="3.0")


@pytest.fixture
def private_tmp(tmp_path, monkeypatch):
    """The process's temporary folder (TMPDIR), to see that nothing is left in it."""
    t = tmp_path / "tmp"
    t.mkdir()
    monkeypatch.setenv("TMPDIR", str(t))
    monkeypatch.setattr(tempfile, "tempdir", str(t))
    return t


def copy_with(src: Path, target: Path, edit=lambda name, data: (name, data), extra=()) -> Path:
    """``src`` rewritten entry by entry (``edit`` may rename, change or drop: name None)."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            name, data = edit(item.filename, zin.read(item))
            if name:
                zout.writestr(name, data)
        for entry in extra:
            zout.writestr(*entry) if isinstance(entry, tuple) else zout.writestr(entry, b"x")
    return target


def edit_xml(fn):
    return lambda n, d: (n, fn(d.decode()).encode() if n == "modelDescription.xml" else d)


def attempt(cli, command: str, fmu: Path, tmp_path: Path):
    """(exit code, stderr) of ``divesim run`` (a diagram with the FMU) or ``linearize --fmu``."""
    if command == "linearize":
        code, _, err = cli("linearize", "--fmu", fmu)
        return code, err
    diagram = tmp_path / "with_fmu.yaml"
    diagram.write_text(
        "name: with_fmu\nblocks:\n  delta: {type: constant, value: 0.0}\n"
        "  dq: {type: constant, value: 0.0}\n"
        f"  plant: {{type: fmu, path: '{fmu}'}}\n"
        "wires: [delta.y -> plant.delta, dq.y -> plant.d_q]\n"
        "simulation: {t_end: 0.05, dt: 0.01, solver: euler}\n")
    code, _, err = cli("run", diagram, "--out", tmp_path / "out", "--no-progress")
    return code, err


def refused(cli, command, fmu, tmp_path, private_tmp, pattern):
    code, err = attempt(cli, command, fmu, tmp_path)
    assert code == 2, err
    assert "Traceback" not in err and err.strip().count("\n") == 0, err
    assert str(fmu) in err, err  # names the FMU file
    assert re.search(pattern, err), err
    assert list(private_tmp.iterdir()) == []
    assert not (tmp_path / "out").exists()
    return err


def lie_about_size(path: Path, name: str, claimed: int) -> None:
    """Patch both headers of entry ``name`` to claim ``claimed`` uncompressed bytes."""
    data = bytearray(path.read_bytes())
    raw = name.encode()
    for sig, size_at, name_at in ((b"PK\x03\x04", 22, 30), (b"PK\x01\x02", 24, 46)):
        start = 0
        while (i := data.find(sig, start)) >= 0:
            if data[i + name_at:i + name_at + len(raw)] == raw:
                data[i + size_at:i + size_at + 4] = struct.pack("<I", claimed)
            start = i + 4
    path.write_bytes(bytes(data))


# ---------------------------------------------------------------- the good case

def test_a_sound_fmu_runs_and_only_what_is_needed_is_extracted(cli, real, tmp_path,
                                                                private_tmp):
    code, err = attempt(cli, "run", real, tmp_path)
    assert code == 0, err
    assert list(private_tmp.iterdir()) == []
    with_res = copy_with(real, tmp_path / "res.fmu", extra=[("resources/table.txt", b"1 2 3")])
    target = tmp_path / "x"
    target.mkdir()
    fa.open_fmu(with_res).extract(target)
    files = sorted(str(p.relative_to(target)) for p in target.rglob("*") if p.is_file())
    assert files == ["binaries/linux64/AUVDiving.so", "modelDescription.xml",
                     "resources/table.txt"]  # no sources/
    assert (target / "resources/table.txt").read_bytes() == b"1 2 3"


# ---------------------------------------------------------------- bombs and limits

@pytest.mark.parametrize("command", COMMANDS)
def test_a_high_ratio_entry_is_refused(cli, real, tmp_path, private_tmp, command):
    zeros = b"\0" * (3 * 2**20)  # 3 MiB of zeros deflate about 1000 : 1
    bomb = copy_with(real, tmp_path / "bomb.fmu", extra=[("resources/zeros.bin", zeros)])
    refused(cli, command, bomb, tmp_path, private_tmp,
            r"entry 'resources/zeros.bin' is compressed \d+ : \d+, more than the limit "
            r"of 200 : 1")


@pytest.mark.parametrize("command", COMMANDS)
def test_an_entry_whose_header_lies_about_its_size_is_refused(cli, real, tmp_path,
                                                              private_tmp, command):
    liar = copy_with(real, tmp_path / "liar.fmu",
                     extra=[("resources/big.bin", b"\0" * (3 * 2**20))])
    lie_about_size(liar, "resources/big.bin", 1000)  # under the ratio floor and every limit
    with zipfile.ZipFile(liar) as zf:
        assert zf.getinfo("resources/big.bin").file_size == 1000
    refused(cli, command, liar, tmp_path, private_tmp,
            r"entry 'resources/big\.bin' is unreadable: Bad CRC-32")
    # extracted by hand: no more than the claimed 1000 bytes reached the disk
    target = tmp_path / "x"
    target.mkdir()
    with pytest.raises(fa.UserError, match="Bad CRC-32"):
        fa.open_fmu(liar).extract(target)
    assert (target / "resources/big.bin").stat().st_size <= 1000


def test_the_running_byte_cap_holds_whatever_the_headers_say(real, tmp_path):
    """The stream count alone stops an extraction past the limit (here the
    headers are honest, but the cap is lowered after the header check)."""
    fmu = copy_with(real, tmp_path / "r.fmu", extra=[("resources/r.bin", os.urandom(200_000))])
    archive = fa.open_fmu(fmu)
    archive.limits = fa.Limits(max_bytes=100_000)
    target = tmp_path / "x"
    target.mkdir()
    with pytest.raises(fa.UserError, match=r"r\.fmu.*unpacks to more than the limit of 100000 "
                                           r"bytes in all"):
        archive.extract(target)
    assert sum(p.stat().st_size for p in target.rglob("*") if p.is_file()) <= 100_000


@pytest.mark.parametrize("command", COMMANDS)
def test_too_large_in_all_is_refused(cli, real, tmp_path, private_tmp, monkeypatch, command):
    monkeypatch.setenv("DIVESIM_FMU_MAX_BYTES", "300000")
    big = copy_with(real, tmp_path / "big.fmu", extra=[("resources/r.bin", os.urandom(400_000))])
    refused(cli, command, big, tmp_path, private_tmp,
            r"unpacks to \d+ bytes, more than the limit of 300000 \(DIVESIM_FMU_MAX_BYTES\)")


@pytest.mark.parametrize("command", COMMANDS)
def test_too_many_entries_are_refused(cli, real, tmp_path, private_tmp, monkeypatch, command):
    monkeypatch.setenv("DIVESIM_FMU_MAX_ENTRIES", "20")
    many = copy_with(real, tmp_path / "many.fmu", extra=[f"resources/{i}" for i in range(30)])
    refused(cli, command, many, tmp_path, private_tmp,
            r"40 entries, more than the limit of 20 \(DIVESIM_FMU_MAX_ENTRIES\)")


def test_a_bad_limit_in_the_environment_is_a_user_error(cli, real, tmp_path, private_tmp,
                                                         monkeypatch):
    monkeypatch.setenv("DIVESIM_FMU_MAX_RATIO", "lots")
    code, err = attempt(cli, "linearize", real, tmp_path)
    assert code == 2 and "DIVESIM_FMU_MAX_RATIO='lots' is not a number" in err


# ---------------------------------------------------------------- unsafe names

def symlink_entry(name: str, target: str) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name)
    info.external_attr = (stat.S_IFLNK | 0o777) << 16
    return info, target


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("entry, why", [
    (("../evil.txt", b"x"), r"a name that climbs out of the archive"),
    (("resources/../../evil.txt", b"x"), r"a name that climbs out of the archive"),
    (("resources\\..\\..\\evil.txt", b"x"), r"a name that climbs out of the archive"),
    (("/tmp/evil.txt", b"x"), r"an absolute name"),
    (("C:/evil.txt", b"x"), r"an absolute name"),
    (symlink_entry("resources/link", "/etc/passwd"), r"a symbolic link"),
], ids=["dotdot", "nested-dotdot", "backslash-dotdot", "absolute", "drive", "symlink"])
def test_unsafe_names_are_refused(cli, real, tmp_path, private_tmp, command, entry, why):
    hostile = copy_with(real, tmp_path / "hostile.fmu", extra=[entry])
    refused(cli, command, hostile, tmp_path, private_tmp,
            rf"entry .* has {why}.*; refusing to extract the archive")
    assert not (tmp_path / "evil.txt").exists() and not Path("/tmp/evil.txt").exists()


# ---------------------------------------------------------------- unreadable parts

def write(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


def drop(*names):
    return lambda n, d: (None if any(n.startswith(x) for x in names) else n, d)


CASES = {  # name: (how to make it from the real FMI 2.0 FMU, the message)
    "not-a-zip": (lambda real, p: write(p, b"PK not really a zip"),
                  r"not an FMU \(not a zip archive\)"),
    "empty-zip": (lambda real, p: zipfile.ZipFile(p, "w").close() or p,
                  r"no modelDescription\.xml at the root of the archive"),
    "no-description": (lambda real, p: copy_with(real, p, drop("modelDescription.xml")),
                       r"no modelDescription\.xml at the root of the archive"),
    "description-in-a-folder": (
        lambda real, p: copy_with(real, p, lambda n, d: (
            "model/" + n if n == "modelDescription.xml" else n, d)),
        r"no modelDescription\.xml at the root"),
    "malformed-xml": (lambda real, p: copy_with(real, p, edit_xml(lambda x: x[:len(x) // 2])),
                      r"modelDescription\.xml is not well-formed XML: .*line \d+"),
    "not-xml": (lambda real, p: copy_with(real, p, edit_xml(lambda x: "\x00\x01 binary")),
                r"modelDescription\.xml is not well-formed XML"),
    "wrong-root": (lambda real, p: copy_with(real, p, edit_xml(
        lambda x: x.replace("fmiModelDescription", "somethingElse"))),
        r"root element is <somethingElse>, not <fmiModelDescription>"),
    "no-fmiVersion": (lambda real, p: copy_with(real, p, edit_xml(
        lambda x: re.sub(r'\s+fmiVersion="2\.0"', "", x))),
        r"no fmiVersion attribute on <fmiModelDescription>"),
    "unknown-fmiVersion": (lambda real, p: copy_with(real, p, edit_xml(
        lambda x: x.replace('fmiVersion="2.0"', 'fmiVersion="banana"'))),
        r'fmiVersion "banana" is not supported \("2\.0" or "3\.0"\)'),
    "fmi-1.0": (lambda real, p: copy_with(real, p, edit_xml(
        lambda x: x.replace('fmiVersion="2.0"', 'fmiVersion="1.0"'))),
        r'fmiVersion "1\.0" is not supported'),
    "3.0-written-as-2.0": (lambda real, p: copy_with(real, p, edit_xml(
        lambda x: x.replace('fmiVersion="2.0"', 'fmiVersion="3.0"'))),
        r'labelled fmiVersion "3\.0" but written as FMI 2\.0 \(guid, <ScalarVariable>\)'),
    "no-guid-no-token": (lambda real, p: copy_with(real, p, edit_xml(
        lambda x: re.sub(r'\s+guid="[^"]*"', "", x).replace("ScalarVariable", "Variable"))),
        r"neither a guid \(FMI 2\.0\) nor an instantiationToken"),
    "unreadable-variable": (lambda real, p: copy_with(real, p, edit_xml(
        lambda x: x.replace('valueReference="0"', 'valueReference="zero"'))),
        r"cannot read modelDescription\.xml: .*zero"),
    "no-binary-at-all": (lambda real, p: copy_with(real, p, drop("binaries/")),
                         r"no binary for this platform \(linux64: binaries/linux64/AUVDiving\.so\)"
                         r"; the FMU has: none \(sources only\)"),
    "binary-of-another-name": (lambda real, p: copy_with(real, p, lambda n, d: (
        n.replace("AUVDiving.so", "Other.so"), d)),
        r"no binary for this platform .*the FMU has: linux64"),
}


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("case", list(CASES))
def test_each_unreadable_part_has_its_message(cli, real, tmp_path, private_tmp, command, case):
    make, pattern = CASES[case]
    fmu = make(real, tmp_path / f"{case}.fmu")
    refused(cli, command, fmu, tmp_path, private_tmp, pattern)


@pytest.mark.parametrize("command", COMMANDS)
def test_2_0_label_on_a_3_0_document(cli, real3, tmp_path, private_tmp, command):
    fmu = copy_with(real3, tmp_path / "relabelled.fmu", edit_xml(
        lambda x: x.replace('fmiVersion="3.0"', 'fmiVersion="2.0"')))
    refused(cli, command, fmu, tmp_path, private_tmp,
            r'labelled fmiVersion "2\.0" but written as FMI 3\.0 \(instantiationToken')


def test_a_3_0_fmu_runs_in_the_block_and_linearize(cli, real3, tmp_path, private_tmp):
    # the fmu block imports FMI 3.0 since issue 13 (it refused it before)
    code, err = attempt(cli, "run", real3, tmp_path)
    assert code == 0, err
    code, err = attempt(cli, "linearize", real3, tmp_path)  # linearize takes FMI 3.0
    assert code == 0, err


@pytest.mark.parametrize("command", COMMANDS)
def test_a_corrupt_binary_entry_is_refused_on_extraction(cli, real, tmp_path, private_tmp,
                                                         command):
    fmu = copy_with(real, tmp_path / "corrupt.fmu")
    with zipfile.ZipFile(fmu) as zf:
        info = zf.getinfo("binaries/linux64/AUVDiving.so")
    data = bytearray(fmu.read_bytes())
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    for i in range(start + 100, start + 200):
        data[i] ^= 0x5A  # scramble the deflate stream in the middle of the library
    fmu.write_bytes(bytes(data))
    refused(cli, command, fmu, tmp_path, private_tmp,
            r"entry 'binaries/linux64/AUVDiving\.so' is unreadable")


@pytest.mark.parametrize("command", COMMANDS)
def test_a_directory_is_refused_with_how_to_zip_it(cli, real, tmp_path, private_tmp, command):
    folder = tmp_path / "unzipped"
    with zipfile.ZipFile(real) as zf:
        zf.extractall(folder)
    err = refused(cli, command, folder, tmp_path, private_tmp,
                  r"is a directory; an FMU must be an \.fmu \(zip\) archive")
    assert "zip -r" in err and "no such file" not in err


@pytest.mark.parametrize("command", COMMANDS)
def test_a_missing_file_is_still_no_such_file(cli, tmp_path, private_tmp, command):
    refused(cli, command, tmp_path / "gone.fmu", tmp_path, private_tmp, r"no such file")


def test_a_hostile_fmu_from_a_real_process(real, tmp_path):
    """The same through ``python -m blocks`` with TMPDIR set: exit 2, one line, clean temp."""
    liar = copy_with(real, tmp_path / "liar.fmu", extra=[("resources/big.bin", b"\0" * 2**21)])
    lie_about_size(liar, "resources/big.bin", 1000)
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    env = dict(os.environ, PYTHONPATH=str(REPO), TMPDIR=str(tmp))
    proc = subprocess.run([sys.executable, "-m", "blocks", "linearize", "--fmu", str(liar)],
                          capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr and str(liar) in proc.stderr
    assert "Bad CRC-32" in proc.stderr
    assert list(tmp.iterdir()) == []


def test_limits_read_from_the_environment(monkeypatch):
    assert fa.Limits.from_environment() == fa.Limits(fa.MAX_BYTES, fa.MAX_ENTRIES, fa.MAX_RATIO)
    monkeypatch.setenv("DIVESIM_FMU_MAX_BYTES", "123")
    monkeypatch.setenv("DIVESIM_FMU_MAX_RATIO", "7.5")
    assert fa.Limits.from_environment() == fa.Limits(123, fa.MAX_ENTRIES, 7.5)
    monkeypatch.setenv("DIVESIM_FMU_MAX_ENTRIES", "0")
    with pytest.raises(fa.UserError, match="must be > 0"):
        fa.Limits.from_environment()



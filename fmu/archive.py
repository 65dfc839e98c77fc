"""Open an FMU archive without trusting it: bounded, checked, partial extraction.

::

    from fmu.archive import open_fmu
    fmu = open_fmu("build/Plant.fmu")       # checks the archive, reads modelDescription.xml
    fmu.md                                  # fmpy's ModelDescription
    fmu.require_binary("Plant")             # binaries/<this platform>/Plant.so is there
    fmu.extract(target)                     # modelDescription.xml, that binary folder, resources/

An FMU is a zip archive (FMI 2.0 and 3.0 alike) with ``modelDescription.xml``
at its root; a directory is refused with a message saying how to zip it.
Before anything is extracted, :func:`open_fmu` checks the central directory
against :class:`Limits`: the number of entries, the total uncompressed size
and, for every entry larger than :data:`RATIO_FLOOR`, its compression ratio.
It refuses entry names that climb out of the archive (``..``), absolute
names and symbolic links. The headers are not trusted alone: every entry is
read as a stream with a running byte count, so an entry whose header
understates its size cannot write more than the limit (Python's zipfile also
stops at the declared size and then fails the CRC check).

``modelDescription.xml`` is read (bounded) and parsed here, its
``fmiVersion`` checked against the way the document is written (FMI 3.0 has
``instantiationToken`` and typed variables such as ``<Float64>``; FMI 2.0
has ``guid`` and ``<ScalarVariable>``), and only then handed to fmpy, as an
in-memory archive holding that one file: fmpy never opens the untrusted zip.

An SSP archive goes through the same checks (:func:`extract_ssp`): the
whole archive against :class:`Limits`, then only ``SystemStructure.ssd``
and its parameter files (``.ssv``, ``.ssm``, ``.ssb``) are read, into memory,
for fmpy; each component's FMU is copied out of the SSP with a running byte
count into a folder named by its position (never by the component's name,
which is only a label) and opened with :func:`open_fmu`. Nothing else of
the SSP is extracted.

Every problem is a :class:`~blocks.core.errors.UserError` (exit 2) whose
message starts with ``FMU 'PATH':`` (``SSP 'PATH':`` for an SSP). The limits are module-level defaults,
overridden by the environment variables ``DIVESIM_FMU_MAX_BYTES``,
``DIVESIM_FMU_MAX_ENTRIES`` and ``DIVESIM_FMU_MAX_RATIO``, or by a
:class:`Limits` argument.
"""
from __future__ import annotations

import io
import os
import stat
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path

from blocks.core.errors import UserError

#: Largest total uncompressed size of an FMU's entries, bytes (256 MiB).
MAX_BYTES = 256 * 2**20
#: Largest number of entries in an FMU archive.
MAX_ENTRIES = 10_000
#: Largest compression ratio (uncompressed / compressed size) of an entry.
MAX_RATIO = 200.0
#: Entries up to this size (1 MiB) are not held to :data:`MAX_RATIO`: small
#: text files compress well and cannot fill a disk.
RATIO_FLOOR = 2**20
_CHUNK = 2**16


@dataclass(frozen=True)
class Limits:
    """Bounds for an FMU archive (see the module docstring)."""
    max_bytes: int = MAX_BYTES
    max_entries: int = MAX_ENTRIES
    max_ratio: float = MAX_RATIO

    @classmethod
    def from_environment(cls) -> "Limits":
        """The defaults, each overridden by its ``DIVESIM_FMU_MAX_*`` variable if set."""
        def get(name, cast, default):
            text = os.environ.get(name)
            if not text:
                return default
            try:
                value = cast(text)
            except ValueError:
                raise UserError(f"environment variable {name}={text!r} is not a number") from None
            if not value > 0:
                raise UserError(f"environment variable {name}={text!r} must be > 0")
            return value
        return cls(get("DIVESIM_FMU_MAX_BYTES", int, MAX_BYTES),
                   get("DIVESIM_FMU_MAX_ENTRIES", int, MAX_ENTRIES),
                   get("DIVESIM_FMU_MAX_RATIO", float, MAX_RATIO))


def _unsafe_name(info: zipfile.ZipInfo) -> str | None:
    """Why an entry may not be extracted (traversal, absolute, link), or None."""
    name = info.filename.replace("\\", "/")
    if name.startswith("/") or (len(name) > 1 and name[1] == ":"):
        return "an absolute name"
    if ".." in name.split("/"):
        return "a name that climbs out of the archive ('..')"
    if stat.S_ISLNK(info.external_attr >> 16):
        return "a symbolic link"
    return None


def _host_platforms() -> tuple[str, ...]:
    from fmpy import platform, platform_tuple
    return platform, platform_tuple  # FMI 2.0 (linux64) and FMI 3.0 (x86_64-linux) names


class FmuArchive:
    """A checked FMU archive: its model description and what to extract of it."""

    def __init__(self, path: Path, infos: list[zipfile.ZipInfo], limits: Limits, fail):
        self.path, self.limits, self._infos, self._fail = path, limits, infos, fail
        self.xml, self.root, self.md = b"", None, None  # modelDescription.xml: bytes, tree, fmpy

    @property
    def platforms(self) -> list[str]:
        """The platform folders under ``binaries/`` that hold a file."""
        found = []
        for info in self._infos:
            parts = info.filename.split("/")
            if len(parts) >= 3 and parts[0] == "binaries" and parts[2] and parts[1] not in found:
                found.append(parts[1])
        return found

    def require_binary(self, model_identifier: str) -> None:
        """Refuse an FMU with no ``binaries/<this platform>/<model_identifier>`` library."""
        from fmpy import sharedLibraryExtension
        names = {i.filename for i in self._infos}
        hosts = _host_platforms()
        if not any(f"binaries/{p}/{model_identifier}{sharedLibraryExtension}" in names
                   for p in hosts):
            have = ", ".join(self.platforms) or "none (sources only)"
            raise self._fail(f"no binary for this platform ({hosts[0]}: binaries/{hosts[0]}/"
                             f"{model_identifier}{sharedLibraryExtension}); the FMU has: {have}")

    def _needed(self, info: zipfile.ZipInfo) -> bool:
        name = info.filename
        if name == "modelDescription.xml" or name.startswith("resources/"):
            return True
        return any(name.startswith(f"binaries/{p}/") for p in _host_platforms())

    def extract(self, target: str | os.PathLike) -> None:
        """Write ``modelDescription.xml``, this platform's ``binaries/`` folder and
        ``resources/`` into the existing folder ``target``, with a running byte cap."""
        budget = [self.limits.max_bytes]
        target = Path(target)
        with self._zip() as zf:
            for info in self._infos:
                if not self._needed(info):
                    continue
                dest = target / info.filename
                if info.is_dir():
                    dest.mkdir(parents=True, exist_ok=True)
                    continue
                dest.parent.mkdir(parents=True, exist_ok=True)
                mode = 0o755 if info.filename.startswith("binaries/") else 0o644
                fd = os.open(dest, os.O_WRONLY | os.O_CREAT | os.O_EXCL
                             | getattr(os, "O_NOFOLLOW", 0), mode)
                with os.fdopen(fd, "wb") as handle:
                    self._stream(zf, info, handle.write, budget)

    def _zip(self) -> zipfile.ZipFile:
        try:
            return zipfile.ZipFile(self.path)
        except (zipfile.BadZipFile, OSError) as exc:  # changed since it was checked
            raise self._fail(f"cannot reopen the archive: {exc}") from None

    def _stream(self, zf, info: zipfile.ZipInfo, sink, budget: list[int]) -> None:
        """Copy one entry to ``sink``, failing once more than ``budget[0]`` bytes came."""
        try:
            with zf.open(info) as src:
                while True:
                    chunk = src.read(_CHUNK)
                    if not chunk:
                        return
                    budget[0] -= len(chunk)
                    if budget[0] < 0:
                        raise self._fail(
                            f"entry '{info.filename}' unpacks to more than the limit of "
                            f"{self.limits.max_bytes} bytes in all (its header said "
                            f"{info.file_size}); raise DIVESIM_FMU_MAX_BYTES if it is genuine")
                    sink(chunk)
        except (zipfile.BadZipFile, zipfile.LargeZipFile, zlib.error, RuntimeError, EOFError,
                NotImplementedError, ValueError) as exc:
            raise self._fail(f"entry '{info.filename}' is unreadable: {exc}") from None
        except OSError as exc:
            if exc.filename is None:  # zlib and truncation errors come without one
                raise self._fail(f"entry '{info.filename}' is unreadable: {exc}") from None
            raise


def _check_entries(path: Path, limits: Limits, fail) -> list[zipfile.ZipInfo]:
    """The entries of the archive at ``path``, checked against ``limits``."""
    try:
        with zipfile.ZipFile(path) as zf:
            infos = zf.infolist()
    except zipfile.BadZipFile:
        raise fail("not an FMU (not a zip archive)") from None
    except (zipfile.LargeZipFile, NotImplementedError, ValueError, EOFError) as exc:
        raise fail(f"unreadable zip archive: {exc}") from None
    if len(infos) > limits.max_entries:
        raise fail(f"{len(infos)} entries, more than the limit of {limits.max_entries} "
                   "(DIVESIM_FMU_MAX_ENTRIES)")
    total = 0
    for info in infos:
        why = _unsafe_name(info)
        if why:
            raise fail(f"entry '{info.filename}' has {why}; refusing to extract the archive")
        total += info.file_size
        if info.file_size > RATIO_FLOOR and \
                info.file_size > limits.max_ratio * max(info.compress_size, 1):
            raise fail(f"entry '{info.filename}' is compressed {info.file_size} : "
                       f"{info.compress_size}, more than the limit of {limits.max_ratio:g} : 1 "
                       "(a zip bomb? DIVESIM_FMU_MAX_RATIO)")
    if total > limits.max_bytes:
        raise fail(f"unpacks to {total} bytes, more than the limit of {limits.max_bytes} "
                   "(DIVESIM_FMU_MAX_BYTES)")
    return infos


_FMI3_VARIABLES = ("Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32",
                   "UInt32", "Int64", "UInt64", "Binary", "Clock")


def _check_version(root, fail) -> str:
    """The document's fmiVersion, refused if missing, unknown or not how it is written."""
    if root.tag != "fmiModelDescription":
        raise fail(f"the root element is <{root.tag}>, not <fmiModelDescription>")
    version = root.get("fmiVersion")
    if version is None:
        raise fail("no fmiVersion attribute on <fmiModelDescription> (\"2.0\" or \"3.0\")")
    if version != "2.0" and not version.startswith("3."):
        raise fail(f"fmiVersion \"{version}\" is not supported (\"2.0\" or \"3.0\")")
    variables = root.find("ModelVariables")
    tags = {child.tag for child in variables} if variables is not None else set()
    looks3 = root.get("instantiationToken") is not None or bool(tags & set(_FMI3_VARIABLES))
    looks2 = root.get("guid") is not None or "ScalarVariable" in tags
    written = "3.0" if looks3 and not looks2 else "2.0" if looks2 and not looks3 else None
    if written is None:
        raise fail(f"fmiVersion \"{version}\", but the document mixes FMI 2.0 (guid, "
                   "<ScalarVariable>) and FMI 3.0 (instantiationToken, <Float64> ...) forms"
                   if looks2 else
                   f"fmiVersion \"{version}\", but it has neither a guid (FMI 2.0) nor an "
                   "instantiationToken (FMI 3.0)")
    if (written == "3.0") != version.startswith("3."):
        evidence = ("instantiationToken, typed variables like <Float64>" if written == "3.0"
                    else "guid, <ScalarVariable>")
        raise fail(f"labelled fmiVersion \"{version}\" but written as FMI {written} "
                   f"({evidence}); fix the label or the document")
    return version


def open_fmu(path: str | os.PathLike, limits: Limits | None = None, where: str | None = None,
             error: type[UserError] = UserError, hint: str = "") -> FmuArchive:
    """Check the FMU at ``path`` and read its model description (nothing is extracted).

    Raises ``error`` (a :class:`~blocks.core.errors.UserError`), its message
    starting with ``where`` (default ``FMU 'PATH'``), for a missing file (then
    followed by ``hint``), a directory, a file that is not a zip archive, an
    archive over the limits or with unsafe names, and a missing, malformed or
    inconsistent ``modelDescription.xml``.
    """
    from lxml import etree
    path = Path(path)
    where = where or f"FMU '{path}'"
    fail = lambda what: error(f"{where}: {what}")  # noqa: E731
    limits = limits or Limits.from_environment()
    if path.is_dir():
        raise fail("is a directory; an FMU must be an .fmu (zip) archive with "
                   "modelDescription.xml at its root (zip the folder's contents: "
                   f"cd {path} && zip -r ../{path.name}.fmu .)")
    if not path.is_file():
        raise fail(f"no such file{hint}")
    infos = _check_entries(path, limits, fail)
    info = next((i for i in infos if i.filename == "modelDescription.xml"), None)
    if info is None:
        raise fail("no modelDescription.xml at the root of the archive")
    archive = FmuArchive(path, infos, limits, fail)
    buf = bytearray()
    with archive._zip() as zf:
        archive._stream(zf, info, buf.extend, [limits.max_bytes])
    xml = bytes(buf)
    try:
        root = etree.fromstring(xml, etree.XMLParser(resolve_entities=False, no_network=True))
    except etree.XMLSyntaxError as exc:
        raise fail(f"modelDescription.xml is not well-formed XML: {exc}") from None
    _check_version(root, lambda what: fail(f"modelDescription.xml: {what}"))
    from fmpy import read_model_description
    inner = io.BytesIO()
    with zipfile.ZipFile(inner, "w") as zf:
        zf.writestr("modelDescription.xml", xml)
    inner.seek(0)
    try:
        md = read_model_description(inner, validate=False)
    except Exception as exc:  # fmpy raises bare exceptions on malformed documents
        detail = f"{type(exc).__name__}: {exc}" if isinstance(exc, (KeyError, AttributeError,
                                                                     TypeError)) else str(exc)
        raise fail(f"cannot read modelDescription.xml: {detail}") from None
    archive.xml, archive.root, archive.md = xml, root, md
    return archive


_SSP_TEXT = (".ssd", ".ssv", ".ssm", ".ssb")


def extract_ssp(path: str | os.PathLike, target: str | os.PathLike,
                limits: Limits | None = None) -> tuple[object, dict[str, tuple[Path, object]]]:
    """Check the SSP at ``path`` and extract its components' FMUs into the folder ``target``.

    Returns fmpy's ``SystemStructureDescription`` and, for every component of
    the top-level system, its name -> (the folder its FMU was extracted to,
    fmpy's ``ModelDescription`` of it). The caller removes ``target``.
    """
    from fmpy.ssp.ssd import read_ssd
    path, target = Path(path), Path(target)
    fail = lambda what: UserError(f"SSP '{path}': {what}")  # noqa: E731
    limits = limits or Limits.from_environment()
    if not path.is_file():
        raise fail("no such file" if not path.exists() else "not a file; an SSP is a zip archive")
    infos = _check_entries(path, limits, fail)
    archive = FmuArchive(path, infos, limits, fail)
    budget = [limits.max_bytes]
    inner = io.BytesIO()
    with archive._zip() as zf, zipfile.ZipFile(inner, "w") as copy:
        for info in infos:
            if not info.is_dir() and info.filename.lower().endswith(_SSP_TEXT):
                buf = bytearray()
                archive._stream(zf, info, buf.extend, budget)
                copy.writestr(info.filename, bytes(buf))
    if "SystemStructure.ssd" not in {i.filename for i in infos}:
        raise fail("no SystemStructure.ssd at the root of the archive")
    try:
        ssd = read_ssd(inner)
    except Exception as exc:  # fmpy raises whatever its parsing meets
        raise fail(f"cannot read SystemStructure.ssd: {type(exc).__name__}: {exc}") from None
    by_name = {i.filename: i for i in infos}
    found: dict[str, tuple[Path, object]] = {}
    with archive._zip() as zf:
        for k, comp in enumerate(ssd.system.elements):
            name, source = str(comp.name), str(getattr(comp, "source", None))
            if name in found:
                raise fail(f"two components are named {name!r}")
            info = by_name.get(source)
            if info is None or info.is_dir():
                raise fail(f"component {name!r}: its source {source!r} is no file of the "
                           "archive")
            packed = target / f"{k}.fmu"
            with open(packed, "xb") as handle:
                archive._stream(zf, info, handle.write, budget)
            fmu = open_fmu(packed, limits, where=f"SSP '{path}': component {name!r}")
            fmu.require_binary(fmu.md.coSimulation.modelIdentifier
                               if fmu.md.coSimulation else "?")
            folder = target / str(k)
            folder.mkdir()
            fmu.extract(folder)
            packed.unlink()
            found[name] = (folder, fmu.md)
    return ssd, found

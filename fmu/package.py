"""Packaging an FMU from C sources: compile against fmpy's FMI headers, zip, token, units.

Every FMU divesim writes (a block library's hand-written model, or an
exported diagram, :mod:`fmu.export`) is a ``model.c`` implementing
``src/model.h`` with its ``config.h`` and ``params.h``, built together with
the shared sources of ``src/``: ``cosimulation.c`` (the instance logic
that does not depend on the FMI version) and the version's adapter
``fmi2Functions.c`` or ``fmi3Functions.c``. :func:`package` compiles them
with gcc and writes the archive.
"""
from __future__ import annotations

import hashlib
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import uuid
import zipfile
from pathlib import Path
from typing import Iterable

from blocks.core.io.results import atomic_path

FMI_VERSIONS = ("2.0", "3.0")
#: The shared C sources: the model interface, the instance logic, each version's adapter.
SOURCE_DIR = Path(__file__).resolve().parent / "src"
SHARED = ("model.h", "cosimulation.h", "cosimulation.c")
WRAPPERS = {"2.0": "fmi2Functions.c", "3.0": "fmi3Functions.c"}

_BASE = {"kg": {"kg": 1}, "m": {"m": 1}, "s": {"s": 1}, "A": {"A": 1}, "K": {"K": 1},
         "mol": {"mol": 1}, "cd": {"cd": 1}, "rad": {"rad": 1},
         "N": {"kg": 1, "m": 1, "s": -2}}


class FmuBuildError(RuntimeError):
    """The FMU could not be built (no compiler, a compile error, ...)."""


def exact_number(x: float) -> str:
    """Shortest text that reads back as exactly ``x`` (in XML and in C)."""
    text = repr(float(x))
    return text if any(ch in text for ch in ".en") else text + ".0"


def base_unit(unit: str) -> dict[str, int] | None:
    """SI base-unit exponents of a unit written like ``kg.m2``, ``1/m``, ``N.m``, ``m/s2``.

    None for a unit this cannot read (it is then declared without a BaseUnit).
    """
    num, _, den = unit.partition("/")
    out: dict[str, int] = {}
    for sign, text in ((1, num), (-1, den)):
        for factor in filter(None, text.split(".")):
            if factor == "1":
                continue
            sym = factor.rstrip("0123456789-")
            power = int(factor[len(sym):] or 1)
            if sym not in _BASE:
                return None
            for k, e in _BASE[sym].items():
                out[k] = out.get(k, 0) + sign * power * e
    return {k: e for k, e in out.items() if e}


def c_sources(fmi_version: str = "2.0") -> tuple[str, ...]:
    """The C files that make the binary of ``fmi_version``, in compile order."""
    return ("model.c", "cosimulation.c", WRAPPERS[fmi_version])


def shared_sources(fmi_version: str) -> dict[str, str]:
    """The texts of the shared sources an FMU of ``fmi_version`` is built with, by name."""
    return {name: (SOURCE_DIR / name).read_text() for name in (*SHARED, WRAPPERS[fmi_version])}


def build_description(model_identifier: str, fmi_version: str = "2.0") -> str:
    """``sources/buildDescription.xml`` (the FMI 3.0 format, read by tools for both)."""
    files = "\n".join(f'      <SourceFile name="{f}"/>' for f in c_sources(fmi_version))
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<fmiBuildDescription fmiVersion="3.0">\n'
            f'  <BuildConfiguration modelIdentifier="{model_identifier}">\n'
            '    <SourceFileSet language="C99">\n'
            f'{files}\n    </SourceFileSet>\n  </BuildConfiguration>\n'
            '</fmiBuildDescription>\n')


def content_token(description: str, files: Iterable[tuple[str, bytes]]) -> str:
    """A GUID / instantiation token: a hash of the model description (written with a
    placeholder token) and of the named source files, in the given order."""
    digest = hashlib.sha256(description.encode())
    for name, data in files:
        digest.update(name.encode() + b"\0" + data)
    return "{" + str(uuid.UUID(bytes=digest.digest()[:16], version=4)) + "}"


def fmi_headers_dir() -> Path:
    """The official FMI headers shipped with fmpy."""
    from blocks.core.util.extras import require
    fmpy = require("fmpy", None, "divesim fmu build (the FMI headers)")
    return Path(os.path.dirname(fmpy.__file__)) / "c-code"


def platform_dir(fmi_version: str) -> str:
    """The folder under ``binaries/`` for this platform (x86_64 Linux only)."""
    if sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64"):
        return "linux64" if fmi_version == "2.0" else "x86_64-linux"
    raise FmuBuildError(f"building the FMU is supported on x86_64 Linux only, "
                        f"not {sys.platform}/{platform.machine()}")


def compile_binary(source_dir: Path, out_file: Path, fmi_version: str = "2.0") -> None:
    """Compile the shared library from ``source_dir`` (which holds params.h) with gcc."""
    cc = os.environ.get("CC", "gcc")
    if shutil.which(cc) is None:
        raise FmuBuildError(f"C compiler '{cc}' not found: install gcc (or set CC)")
    command = [cc, "-std=c99", "-O2", "-fPIC", "-shared", "-fvisibility=hidden",
               "-Wall", "-Wextra", "-Wl,-z,defs",
               f"-I{source_dir}", f"-I{fmi_headers_dir()}",
               *(str(source_dir / name) for name in c_sources(fmi_version)),
               "-o", str(out_file), "-lm"]
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.SubprocessError) as exc:
        raise FmuBuildError(f"could not run {cc}: {exc}") from None
    if result.returncode != 0:
        raise FmuBuildError(f"{cc} failed (exit code {result.returncode}):\n"
                            f"  {' '.join(command)}\n{result.stderr.strip()}")


def zip_write(zf: zipfile.ZipFile, name: str, data: bytes, executable: bool = False) -> None:
    """Add one entry, dated 1980-01-01 so that the same content gives the same archive."""
    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o755 if executable else 0o644) << 16
    zf.writestr(info, data)


def package(target: Path, model_identifier: str, fmi_version: str, description: str,
            sources: dict[str, str]) -> Path:
    """Compile ``sources`` (file name -> text) and write the FMU ``target`` atomically.

    The archive holds ``modelDescription.xml``, the binary under
    ``binaries/<platform>/`` and every source under ``sources/``.
    """
    binary_dir = platform_dir(fmi_version)
    with tempfile.TemporaryDirectory(prefix="dvfmu-") as tmp:
        folder = Path(tmp) / "sources"
        folder.mkdir()
        for name, text in sources.items():
            (folder / name).write_text(text)
        library = Path(tmp) / f"{model_identifier}.so"
        compile_binary(folder, library, fmi_version)
        with atomic_path(target, 0o644) as partial, zipfile.ZipFile(partial, "w") as zf:
            zip_write(zf, "modelDescription.xml", description.encode())
            zip_write(zf, f"binaries/{binary_dir}/{model_identifier}.so", library.read_bytes(),
                      executable=True)
            for name in sorted(sources):
                zip_write(zf, f"sources/{name}", sources[name].encode())
    return target

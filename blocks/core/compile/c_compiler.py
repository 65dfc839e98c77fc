"""Compile generated C into a shared library, cached by content hash.

The library for a source lives in the ``c`` folder of divesim's user cache
(:mod:`blocks.core.util.usercache`: ``~/.cache/divesim/c`` by default), named
by the SHA-256 of the source and the compiler command, so a rerun of the
same diagram loads it without compiling. Writes are atomic (a temporary
file renamed into place), so concurrent runs may share the cache.

Beside each library ``dv_KEY.so`` lies ``dv_KEY.so.sha256``, the SHA-256 of
the library as it was compiled, written (atomically) after it. A library is
loaded only if it matches its digest; a missing or mismatched digest (a
damaged file, a crash between the two writes) means the library is rebuilt,
never loaded: loading damaged machine code could crash the process.
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import resource
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from ..util import usercache
from ..errors import UserError

__all__ = ["FLAGS", "last_compile_cpu", "cache_dir", "compiler", "key_of", "library_path",
           "digest_path", "intact", "load", "compile_to"]

#: IEEE semantics as Python's: no fused multiply-add, no fast-math; errno
#: is not used, which lets the compiler treat libm functions as pure; pow
#: stays a libm call as Python's ``**`` is (gcc would turn pow(x, 2.0) into
#: x*x, which differs from glibc's pow in the last bit for some x).
FLAGS = ("-O2", "-fPIC", "-shared", "-ffp-contract=off", "-fno-math-errno",
         "-fno-builtin-pow", "-std=c99")

_loaded: dict[str, ctypes.CDLL] = {}
#: CPU seconds of the last compiler run (the wall time also counts waiting for a busy machine)
last_compile_cpu = 0.0


def cache_dir() -> Path:
    return usercache.folder("c")


def compiler() -> str:
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and shutil.which(name):
            return name
    raise UserError("backend c needs a C compiler (cc, gcc or clang) on PATH; install one "
                    "(e.g. apt-get install gcc) or use backend python")


def source_flags(source: str) -> list[str]:
    """The options a source asks for on its first line (``/* divesim-cflags: ... */``, written
    by :func:`blocks.core.compile.c_split.lane_kernel`), after :data:`FLAGS`."""
    from .c_split import FLAGS_MARK, KERNEL_FLAGS
    first = source.split("\n", 1)[0]
    if not first.startswith(FLAGS_MARK):
        return []
    asked = first[len(FLAGS_MARK):].replace("*/", "").split()
    return [f for f in asked if f in KERNEL_FLAGS]  # only the generator's own options


def _cpu() -> str:
    """This machine's CPU features (``-march=native`` builds for them)."""
    try:
        with open("/proc/cpuinfo") as fh:
            return next((line for line in fh if line.startswith("flags")), "")
    except OSError:
        import platform
        return platform.processor() or platform.machine()


def key_of(source: str) -> str:
    cc = compiler()
    extra = source_flags(source)
    cpu = _cpu() if "-march=native" in extra else ""
    return hashlib.sha256("\0".join((cc, *FLAGS, *extra, cpu, sys.platform, source)).encode()
                          ).hexdigest()


def library_path(source: str) -> Path:
    return cache_dir() / f"dv_{key_of(source)[:32]}.so"


def digest_path(path: Path) -> Path:
    """Where the SHA-256 of the library at ``path`` is kept."""
    return path.with_name(path.name + ".sha256")


def _sha256(path: Path) -> str:
    with open(path, "rb") as fh:
        return hashlib.file_digest(fh, "sha256").hexdigest()


def intact(path: Path) -> bool:
    """True if the library at ``path`` matches the digest stored beside it."""
    try:
        want = digest_path(path).read_text().strip()
        return len(want) == 64 and _sha256(path) == want
    except (OSError, UnicodeDecodeError):
        return False


def load(source: str) -> tuple[ctypes.CDLL, bool]:
    """The loaded library of ``source`` and whether it was compiled just now."""
    path = library_path(source)
    key = str(path)
    if key in _loaded:
        return _loaded[key], False
    compiled = False
    if not intact(path):
        compile_to(source, path)
        compiled = True
    lib = ctypes.CDLL(str(path))
    _loaded[key] = lib
    return lib, compiled


def compile_to(source: str, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=path.parent) as tmp:
        src = Path(tmp) / "model.c"
        out = Path(tmp) / "model.so"
        src.write_text(source)
        cmd = [compiler(), *FLAGS, *source_flags(source), str(src), "-o", str(out), "-lm"]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        proc = subprocess.run(cmd, capture_output=True, text=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        global last_compile_cpu
        last_compile_cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        if proc.returncode != 0:
            # generated code that does not compile is our bug, not the user's
            raise RuntimeError(f"the C backend's generated code failed to compile:\n"
                               f"{' '.join(cmd)}\n{proc.stderr[-4000:]}")
        digest = Path(tmp) / "model.sha256"
        digest.write_text(_sha256(out) + "\n")
        os.replace(out, path)
        os.replace(digest, digest_path(path))

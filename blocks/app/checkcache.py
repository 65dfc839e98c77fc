"""Check reports kept in the user cache, so that ``divesim run`` of a diagram it has
checked before does not analyse it again (``divesim check`` always does).

A report is reused only for the same key: the diagram's content after
overrides and subsystems (``DiagramFile.sha256``) and its run settings; the
check functions; every file a block reads (``file_params``, e.g. an FMU); the
source of every module loaded from outside the Python installation (divesim
itself, user blocks, ``imports:``); and the numeric libraries (numpy, and
scipy and python-control, which the checks import when they run) by the size
and modification time of their ``__init__``. Any change there
runs the checks again.
"""
from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import sys
from pathlib import Path

from ..core.util import usercache

KIND = "checks"
#: libraries the checks import only while they run (not loaded when the key is taken)
ANALYSIS_LIBRARIES = ("scipy", "control")


def _stat(path: str) -> tuple:
    try:
        st = os.stat(path)
        return (path, st.st_size, st.st_mtime_ns)
    except OSError:
        return (path, None, None)


def _code_stamp() -> str:
    """The code outside the Python installation (divesim, user blocks and modules) by
    content: every ``.py`` file of each loaded top-level package (whether or not the
    checks have loaded that module yet); the numeric libraries by the (size, mtime)
    of their ``__init__``."""
    installed = tuple({f(p) for p in (sys.prefix, sys.base_prefix) for f in (str, os.path.realpath)})
    files = set()
    for name, module in list(sys.modules.items()):
        if "." in name:
            continue
        path = getattr(module, "__file__", None)
        if not isinstance(path, str) or path.startswith(installed):
            continue
        if getattr(module, "__path__", None):
            for folder in module.__path__:
                files.update(str(p) for p in Path(folder).rglob("*.py"))
        else:
            files.add(path)
    h = hashlib.sha256()
    for path in sorted(files):
        h.update(path.encode() + b"\0")
        try:
            h.update(Path(path).read_bytes())
        except OSError:
            h.update(b"\0missing\0")
    for lib in ("numpy",) + ANALYSIS_LIBRARIES:
        spec = importlib.util.find_spec(lib)
        h.update(repr(_stat(spec.origin) if spec and spec.origin else (lib, None)).encode())
    return h.hexdigest()


def _files_stamp(diagram) -> list:
    out = []
    for block in diagram.blocks.values():
        for key in getattr(type(block), "file_params", ()):
            path = getattr(block, key, None)
            if isinstance(path, str) and path:
                out.append(_stat(os.path.abspath(path)))
    return out


def cache_key(df, checks) -> str:
    """The key of ``df``'s report under the check functions ``checks``."""
    fns = [(getattr(c, "__module__", ""), getattr(c, "__qualname__", repr(c))) for c in checks]
    sim = json.dumps(df.simulation, sort_keys=True, default=str)
    return usercache.key("run checks", df.sha256, sim, fns, _files_stamp(df.diagram),
                         _code_stamp())


def lookup(key: str) -> dict | None:
    """The stored ``{"warnings": [...], "notes": [...]}`` of ``key``, or None."""
    raw = usercache.read(KIND, key + ".json")
    if raw is None:
        return None
    try:
        data = json.loads(raw)
    except ValueError:
        return None
    ok = isinstance(data, dict) and all(
        isinstance(data.get(k), list) and all(isinstance(s, str) for s in data[k])
        for k in ("warnings", "notes"))
    return data if ok else None


def store(key: str, warnings: list[str], notes: list[str]) -> None:
    usercache.write(KIND, key + ".json",
                    json.dumps({"warnings": warnings, "notes": notes}).encode())

"""Where a command's time goes: with ``DIVESIM_PROFILE=1`` the CLI prints the wall
time of each phase (import, parse, compile, checks, simulate, write) to stderr
as one line ``divesim-profile: {json}`` (``benchmarks/bench_main.py`` reads it).

``import`` runs from the first line of ``blocks/__init__.py`` to the start of
the command; the Python interpreter's own start-up comes before it.
"""
from __future__ import annotations

import os
import sys
import time
from contextlib import contextmanager

__all__ = ["START", "enabled", "begin_command", "add", "phase", "report"]

#: perf_counter() when ``blocks`` began importing (set by blocks/__init__.py)
START = time.perf_counter()
_times: dict[str, float] = {}


def enabled() -> bool:
    return os.environ.get("DIVESIM_PROFILE", "") not in ("", "0")


_imported = False
_begun = START


def begin_command() -> None:
    """Start a command's split: its ``import`` phase is the time since ``blocks`` began
    importing for the process's first command, 0 for later ones (in-process calls)."""
    global _imported, _begun
    _times.clear()
    _begun = time.perf_counter()
    add("import", 0.0 if _imported else _begun - START)
    _imported = True


def add(name: str, seconds: float) -> None:
    _times[name] = _times.get(name, 0.0) + seconds


@contextmanager
def phase(name: str):
    """Count the wall time of the ``with`` body as phase ``name``."""
    t0 = time.perf_counter()
    try:
        yield
    finally:
        add(name, time.perf_counter() - t0)


def report() -> None:
    """Print the phases to stderr (only with ``DIVESIM_PROFILE`` set)."""
    if enabled():
        import json
        out = {k: round(v, 6) for k, v in _times.items()}
        out["total"] = round(_times.get("import", 0.0) + time.perf_counter() - _begun, 6)
        sys.stderr.write("divesim-profile: " + json.dumps(out) + "\n")

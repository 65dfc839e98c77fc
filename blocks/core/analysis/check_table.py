"""The checks ``divesim check`` and ``run`` apply: ``f(diagram_file, report) -> None``.

The generic loop check comes first; block libraries append theirs. A module of
its own, so that a library can register a check without importing the runner
(and with it the loader, YAML and the result writers) when ``blocks`` is imported.
"""
from __future__ import annotations

from .stability import check_loops

__all__ = ["CHECKS"]

CHECKS: list = [check_loops]

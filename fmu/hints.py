"""How to make a missing FMU: build commands that the libraries shipping FMUs register.

The AUV library, for instance, registers ``AUVDiving.fmu`` with its
``divesim fmu build`` command. A missing FMU of a registered name is then
reported with the command that builds it into the folder the diagram expects.
"""
from __future__ import annotations

import os
import shlex
from pathlib import Path

__all__ = ["BUILD_COMMANDS", "build_hint"]

#: FMU file name -> the command that builds it, with ``{folder}`` for the target folder
BUILD_COMMANDS: dict[str, str] = {}


def build_hint(path: Path) -> str:
    """``"; build it with: COMMAND"`` for a registered FMU name, else ``""``."""
    command = BUILD_COMMANDS.get(Path(path).name)
    if command is None:
        return ""
    folder = os.path.normpath(Path(path).parent)
    try:
        rel = os.path.relpath(folder)
        folder = rel if not rel.startswith(os.pardir) else os.path.abspath(folder)
    except ValueError:  # another drive
        pass
    return "; build it with: " + command.format(folder=shlex.quote(folder))

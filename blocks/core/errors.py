"""Errors a user can fix, each able to say where the mistake is."""
from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Loc", "where", "UserError", "DiagramError", "ParamError", "OutputError",
           "SimulationError", "did_you_mean", "shorten", "MAX_SHOWN"]

#: Most characters of user text (a value, an option, an expression) a message echoes.
MAX_SHOWN = 200


def shorten(text, limit: int = MAX_SHOWN) -> str:
    """``text`` for a message: as it is, or its first ``limit`` characters, "..." and its length."""
    text = str(text)
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({len(text):,} characters)"


@dataclass(frozen=True)
class Loc:
    """A place in a diagram file (1-based line and column), or a command-line option."""
    file: str
    line: int | None = None
    col: int | None = None

    @classmethod
    def option(cls, text: str) -> "Loc":
        """The place of a value given as ``--set TEXT`` rather than in the file."""
        return cls(f"--set '{shorten(text)}'")

    def __str__(self) -> str:
        parts = [self.file]
        if self.line is not None:
            parts.append(str(self.line))
            if self.col is not None:
                parts.append(str(self.col))
        return ":".join(parts)


def where(locs: dict, path: tuple, file: str) -> Loc:
    """The location of ``path`` in ``locs`` (a loaded diagram's map from key paths to places).

    A path not in the map falls back to its nearest parent in it, and then to ``file``.
    """
    path = tuple(path)
    while path and path not in locs:
        path = path[:-1]
    return locs.get(path, Loc(file))


class UserError(Exception):
    """A mistake in the user's input: shown as a message, exit code 2."""

    def __init__(self, message: str, loc: Loc | None = None):
        super().__init__(message)
        self.message = message
        self.loc = loc

    def __str__(self) -> str:
        return f"{self.loc}: {self.message}" if self.loc else self.message


class DiagramError(UserError):
    """A diagram that cannot be built or compiled."""


class ParamError(DiagramError):
    """A bad block parameter; ``param`` names it so a loader can point at it."""

    def __init__(self, message: str, param: str, loc: Loc | None = None):
        super().__init__(message, loc)
        self.param = param


class OutputError(UserError):
    """An output folder that cannot be used (unwritable, full, or locked by another run)."""


class SimulationError(Exception):
    """A run that failed (for example a NaN blow-up): exit code 1."""


def did_you_mean(name: str, valid) -> str:
    """`` (did you mean 'x'?)`` for the nearest valid name, or a list of them."""
    valid = sorted(valid)
    import difflib  # only when a name is wrong
    close = difflib.get_close_matches(name, valid, n=1, cutoff=0.5)
    if close:
        return f" (did you mean '{close[0]}'?)"
    if not valid:
        return ""
    shown = ", ".join(valid[:12]) + (", ..." if len(valid) > 12 else "")
    return f" (valid: {shown})"

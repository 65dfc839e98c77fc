"""Which diagram files may run the Python code their ``imports:`` name: a policy.

The load layer asks :class:`Trust` before it imports a file's ``imports:``;
its caller decides the policy (``load(..., allow_imports=...)``, or
:func:`set_trust` for the loads that pass none: the command line refuses
by default). This module imports nothing heavy, so that setting the policy
costs nothing at start.
"""
from __future__ import annotations

from pathlib import Path

from ..errors import Loc, UserError

__all__ = ["Trust", "set_trust", "current_trust", "refuse", "real_path"]


def real_path(path, what: str, loc: Loc | None = None) -> Path:
    """``path`` made absolute with its symlinks followed; a symlink loop is a UserError."""
    try:
        return Path(path).resolve()
    except (RuntimeError, OSError) as exc:  # Python < 3.13 raises RuntimeError("Symlink loop")
        raise UserError(f"{what}: {path} is a symlink loop ({exc}); point the link at a "
                        "real file", loc) from None


class Trust:
    """Which diagram files may run the Python code their ``imports:`` name.

    ``Trust()`` allows every file (what a Python caller gets: it runs code
    anyway); ``Trust(False, folders, hint)`` only the files under ``folders``.
    ``hint`` ends the refusal's message: how to allow them (``{folder}``: the file's folder).
    """

    def __init__(self, allow_imports: bool = True, folders=(),
                 hint: str = "Load it with allow_imports=True to run them."):
        self.allow_imports = allow_imports
        self.folders = tuple(folders)
        self.hint = hint

    def trusted_folders(self) -> tuple:
        return self.folders

    def allows(self, file: str) -> bool:
        if self.allow_imports:
            return True
        path = real_path(file, "diagram file")
        return any(path.is_relative_to(real_path(f, "trusted folder"))
                   for f in self.trusted_folders())


_POLICY = [Trust()]  # the policy of loads that pass none: set_trust (the command line sets it)


def set_trust(trust: Trust) -> Trust:
    """Make ``trust`` the policy of loads that pass none; the previous one is returned."""
    previous, _POLICY[0] = _POLICY[0], trust
    return previous


def current_trust() -> Trust:
    return _POLICY[0]


def refuse(trust: Trust, item: str, file: str, loc: Loc | None) -> None:
    """Raise the UserError for ``imports:`` of an untrusted ``file``."""
    raise UserError(f"imports: '{item}' would run Python code, and {file} is not trusted to "
                    f"run code; nothing was imported. "
                    + trust.hint.format(folder=real_path(file, "diagram file").parent), loc)

"""Whether ``divesim`` may run the Python code a diagram names (its ``imports:``).

The command line refuses it unless one of three opt-ins says yes
(docs/security.md): the ``--allow-imports`` option, the environment variable
``DIVESIM_ALLOW_IMPORTS=1``, or the diagram file being under a folder listed
in the trusted-folders file, ``$XDG_CONFIG_HOME/divesim/trusted.yaml``
(``~/.config/divesim/trusted.yaml`` by default)::

    # folders whose diagrams (and their subsystem files) may run their imports:
    - ~/work/diagrams
    - /srv/shared/divesim-models
"""
from __future__ import annotations

import os
from pathlib import Path

from ..core.errors import UserError
from ..core.load.trust import Trust

FLAG = "--allow-imports"
ENV = "DIVESIM_ALLOW_IMPORTS"


def config_file() -> Path:
    """The trusted-folders file (it need not exist)."""
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "divesim" / "trusted.yaml"


def trusted_folders(path: Path) -> tuple[Path, ...]:
    """The folders the file ``path`` lists (none if it does not exist)."""
    import yaml
    try:
        text = path.read_text()
    except FileNotFoundError:
        return ()
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"cannot read the trusted-folders file {path}: {exc}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise UserError(f"the trusted-folders file {path} is not valid YAML: {exc}") from None
    if data is None:
        return ()
    if not isinstance(data, list) or not all(isinstance(x, str) and x for x in data):
        raise UserError(f"the trusted-folders file {path} must be a YAML list of folders, "
                        "e.g. '- ~/work/diagrams' (see docs/security.md)")
    folders = tuple(Path(x).expanduser() for x in data)
    for folder in folders:
        if not folder.is_absolute():
            raise UserError(f"the trusted-folders file {path}: '{folder}' is not an absolute "
                            "folder (start it with / or ~)")
    return folders


class CommandTrust(Trust):
    """The command line's policy; the trusted-folders file is read when a diagram asks
    (a broken file then fails only a diagram that asks for imports)."""

    def __init__(self, allow_imports: bool, hint: str):
        super().__init__(allow_imports, (), hint)
        self.folders = None

    def trusted_folders(self) -> tuple:
        if self.folders is None:
            self.folders = trusted_folders(config_file())
        return self.folders


def decide(flag: bool) -> Trust:
    """The policy of a command: ``flag`` is whether ``--allow-imports`` was given."""
    allow = flag or os.environ.get(ENV, "") == "1"
    hint = (f"To run them, pass {FLAG}, set {ENV}=1, or list the folder {{folder}} in "
            f"{config_file()} (see docs/security.md).")
    return CommandTrust(allow, hint)

"""The application layer: commands and reports built on the libraries.

Nothing below (``blocks.core``, ``blocks.std``, ``blocks.auv``, ``blocks.batch``)
imports from here. Each module registers its commands with
:func:`blocks.app.commands.command`; :data:`~blocks.app.commands.COMMAND_MODULES`
lists them, and :mod:`blocks.cli` dispatches to them.
"""
from ..core.load.sections import SECTIONS as _SECTIONS

# a diagram's free-form scenario: notes (no command reads them yet)
_SECTIONS["scenario"] = {"type": "object"}

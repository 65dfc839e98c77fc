"""The command table of ``divesim`` and the helpers the commands share.

Each application module registers its commands with :func:`command`;
:data:`COMMAND_MODULES` lists those modules. ``blocks.cli`` reads the table and
dispatches. This module imports nothing heavy: ``divesim run`` and ``check``
start without the command modules.
"""
from __future__ import annotations

import argparse
import sys
import time

#: command name -> (function(argv) -> exit code, one-line help)
COMMANDS = {}

#: Modules of the application layer that register commands with :func:`command`, each
#: named for its command (``NAME_command.py``). Add a module here to add its commands.
#: They are imported only for a command not defined in :mod:`blocks.app.base_commands`,
#: or for the help.
COMMAND_MODULES = ("blocks.app.compare_command", "blocks.app.tune_command",
                   "blocks.app.sweep_command", "blocks.app.optimize_command",
                   "blocks.app.linearize_command", "blocks.app.draw_command",
                   "blocks.app.robustness_command", "blocks.app.ablation_command",
                   "blocks.app.bound_command", "blocks.app.verify_command",
                   "blocks.app.ssp_command", "blocks.app.serve_command")


def command(name: str, help: str):
    """Register the decorated ``fn(argv) -> int`` as ``divesim NAME``."""
    def deco(fn):
        COMMANDS[name] = (fn, help)
        return fn
    return deco


class Progress:
    """A one-line progress bar on stderr, shown only on a terminal after 2 s."""

    def __init__(self, enabled: bool, label: str = "run"):
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.monotonic()
        self.label = label
        self.shown = False

    def __call__(self, fraction: float, note: str = "") -> None:
        if not self.enabled or time.monotonic() - self.start < 2.0:
            return
        n = int(30 * fraction)
        note = f" {note}" if note else ""
        sys.stderr.write(f"\r{self.label} [{'#' * n}{'.' * (30 - n)}] {100 * fraction:5.1f}%"
                         f"{note}\033[K")
        sys.stderr.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")


def positive_float(text: str, unit: str = "") -> float:
    """An argparse ``type``: a positive number, arithmetic allowed (``1/50``)."""
    from ..core.model.arithmetic import ExpressionError, evaluate
    try:
        v = evaluate(text)
    except ExpressionError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be > 0{' ' + unit if unit else ''}, got {text}")
    return v


def add_diagram_args(p: argparse.ArgumentParser, required: bool = True) -> None:
    """Add the diagram argument and its ``--set`` and ``--set-file`` options to ``p``."""
    p.add_argument("diagram", nargs=None if required else "?", help="YAML diagram file")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V",
                   help="override a parameter, e.g. --set plant.u0=1.8 or --set simulation.dt=0.01")
    p.add_argument("--set-file", dest="set_files", action="append", default=[], metavar="FILE",
                   help="apply a YAML fragment 'blocks: {B: {P: V}}' (e.g. divesim optimize's "
                   "optimize_best.yaml) as --set options, before the --set options")
    add_trust_arg(p)


def add_trust_arg(p: argparse.ArgumentParser) -> None:
    """Show ``--allow-imports`` in ``p``'s help.

    :mod:`blocks.cli` takes the option out of every command's arguments and
    sets the policy of every load from it (:mod:`blocks.app.trust`), so a
    command need not read it.
    """
    p.add_argument("--allow-imports", action="store_true",
                   help="let the diagrams' imports: (and their subsystems') run their Python "
                   "code; see docs/security.md")


def overrides(args) -> list[str]:
    """The ``--set-file`` fragments' overrides, then the ``--set`` options."""
    from ..core.load.loader import fragment_overrides
    files = getattr(args, "set_files", None) or []
    return [o for f in files for o in fragment_overrides(f)] + list(args.overrides)


def load_diagram(args):
    """Load ``args.diagram`` with its overrides (:func:`add_diagram_args`)."""
    import blocks  # noqa: F401  (registers the block libraries)
    from ..core.load.loader import load
    return load(args.diagram, overrides(args))

"""The ``divesim`` command line: dispatch to the commands, signal handling, exit codes.

The commands are registered in :data:`blocks.app.commands.COMMANDS`: ``run``,
``check``, ``blocks`` and ``fmu`` at start, the others when a command not yet
in the table (or the help) asks for :data:`~blocks.app.commands.COMMAND_MODULES`.

Exit codes: 0 success, 1 a failed run (e.g. a NaN blow-up), 2 a user error
(bad diagram, option or value). User errors print a message, never a traceback.
"""
from __future__ import annotations

import os
import signal
import sys

from .app import base_commands  # noqa: F401  (registers run, check, blocks, fmu)
from .app.commands import COMMAND_MODULES, COMMANDS
from .core.errors import SimulationError, UserError


def _extra_commands() -> None:
    """Import the command modules: they register the commands not yet in the table."""
    import importlib
    for module in COMMAND_MODULES:
        importlib.import_module(module)


def _dispatch(argv: list[str]) -> int:
    if not argv or argv[0] not in COMMANDS:
        _extra_commands()  # run, check... start without them
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: divesim COMMAND [options]\n\ncommands:")
        for name, (_, help) in COMMANDS.items():
            print(f"  {name:10s} {help}")
        return 0 if argv else 2
    if argv[0] in ("-V", "--version"):
        from . import __version__
        print(f"divesim {__version__}")
        return 0
    name = argv[0]
    if name not in COMMANDS:
        from .core.errors import did_you_mean
        print(f"divesim: unknown command '{name}'{did_you_mean(name, COMMANDS)}; "
              "see divesim --help", file=sys.stderr)
        return 2
    from .core.util import phases
    phases.begin_command()
    return COMMANDS[name][0](argv[1:])


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    from .core.util import interrupts as cleanup, phases
    previous = cleanup.install_signal_handlers()  # before the command modules are imported
    from .app import trust
    from .core.load import trust as policies
    # --allow-imports is an option of every command: a diagram's imports: run only with it,
    # DIVESIM_ALLOW_IMPORTS=1 or a trusted folder (every load of the command uses this policy)
    policy = policies.set_trust(trust.decide(trust.FLAG in argv))
    argv = [a for a in argv if a != trust.FLAG]
    try:
        try:
            code = _dispatch(argv)
            cleanup.check_interrupted()  # a signal whose exception a library swallowed
            phases.report()
            sys.stdout.flush()  # a closed pipe shows here, not at interpreter exit
            return code
        finally:
            cleanup.remove_all()
            cleanup.restore_signal_handlers(previous)
            policies.set_trust(policy)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except SimulationError as exc:
        print(f"run failed: {exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # the reader went away (e.g. `divesim blocks | head -1`): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    except KeyboardInterrupt as exc:
        print(f"interrupted ({cleanup.signal_name(exc)}){getattr(exc, 'during', '')}: "
              "nothing was written for the unfinished run", file=sys.stderr)
        return cleanup.exit_code(exc)
    except OSError as exc:  # the file system refused something (full, read-only...)
        where = f" ({exc.filename})" if exc.filename else ""
        print(f"error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())

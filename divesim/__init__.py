"""The ``divesim`` command: signals handled from its first moment.

``blocks.cli.main`` installs divesim's signal handlers when it starts, but
importing it (numpy and the block libraries) takes about 0.1-0.2 s first. A
Ctrl-C, SIGTERM or SIGHUP in that window used to end in Python's
KeyboardInterrupt traceback or a silent kill. This module imports nothing
heavy: it holds those signals while ``blocks.cli`` is imported, and a signal
there ends the command with the one-line message and status 128 + N, as
later ones do. Only the interpreter's own start (about 0.04 s) is left.
"""
from __future__ import annotations

import signal
import sys

_NAMES = ("SIGINT", "SIGTERM", "SIGHUP")


class _Early(BaseException):
    """A signal that arrived before the command started."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _raise(signum, frame):
    raise _Early(signum)


def main(argv: list[str] | None = None) -> int:
    """Import the command line with the start-up signals held, then run it."""
    previous = {}
    try:
        try:
            for name in _NAMES:
                sig = getattr(signal, name, None)
                # as blocks.cli does: an ignored SIGINT (a background job) stays ignored
                if sig is not None and (sig != signal.SIGINT or signal.getsignal(sig)
                                        is signal.default_int_handler):
                    previous[sig] = signal.signal(sig, _raise)
            from blocks.cli import main as run
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)
    except _Early as exc:
        print(f"interrupted ({signal.Signals(exc.signum).name}) while starting: nothing was "
              "run or written", file=sys.stderr)
        return 128 + exc.signum
    return run(argv)

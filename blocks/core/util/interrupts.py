"""Interrupts and temporary paths: SIGTERM and SIGHUP handled like SIGINT.

:func:`install_signal_handlers` makes SIGINT, SIGTERM and SIGHUP raise
:class:`Interrupted` (a :class:`KeyboardInterrupt`), so that every
``finally`` and context manager on the way out runs: a result set's staging
folder is removed, its lock released. Libraries register temporary paths
they own (e.g. an extracted FMU) with :func:`register`; :func:`remove_all`
deletes whatever is still registered.

SIGINT goes through the same handler rather than Python's own, for two
reasons. (1) CPython sets a process-wide "unhandled KeyboardInterrupt" flag
whenever a plain ``KeyboardInterrupt`` leaves code run by ``exec()`` of a
string (scipy's import runs ``exec("from numpy import *")``), even if it is
caught later, and ``python -m`` then kills itself with SIGINT at exit: status
-2 after our message instead of 130. The flag is set for that exact type
only, not for :class:`Interrupted`. (2) The handler records the signal and
does not raise it while an import is running. It is raised when the next
top-level import starts (an audit hook, added then), or at the next
:func:`check_interrupted` (the simulator between chunks, a result set before
its swap, a single file before its rename, a run's checks, the command line
after the command), whichever comes first. A
KeyboardInterrupt raised inside a third-party import was seen to vanish (in
the module init of scipy's pybind11 extension ``scipy.optimize._highspy._core``,
which the checks import through python-control: the run went on to exit 0)
and to leave that module broken so that the interpreter crashed at exit
("Fatal Python error: PyThreadState_Get", status -6).

User code imported inside :func:`user_code` (a diagram's ``imports:``, an
entry point) is not held that way: a module that loops at import must stop.
A signal there is raised at once, unless it lands in a library's own code
(the standard library, site-packages) that the user module is importing:
then it is raised as soon as user code runs again (looked at every 50 ms,
with SIGALRM, and at its next import statement), and a second signal is
raised at once in any case.
"""
from __future__ import annotations

import contextlib
import os
import shutil
import signal
import sys
import sysconfig
import threading

__all__ = ["Interrupted", "exit_code", "signal_name", "install_signal_handlers",
           "restore_signal_handlers", "check_interrupted", "deferred_signals", "register",
           "unregister", "remove_all", "user_code", "handling"]

_PATHS: set[str] = set()
_RECEIVED: list[int] = []  # signals whose handler ran since install_signal_handlers
_LOCK = threading.Lock()
_USER: list[bool] = []     # one item per user_code() block being run
_LIBRARIES = tuple(sorted({sysconfig.get_path(k) for k in ("stdlib", "platstdlib", "purelib",
                                                            "platlib")} - {None}))


class Interrupted(KeyboardInterrupt):
    """A termination signal (SIGTERM, SIGHUP) raised as an exception."""

    during = ""  # e.g. " while importing FILE": what the signal stopped, for the message

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def exit_code(exc: KeyboardInterrupt) -> int:
    """128 + the signal number (SIGINT for a plain KeyboardInterrupt).

    Every handler of an interrupt asks this, so it also marks the recorded
    signals handled (:func:`check_interrupted` does not raise them again)."""
    _RECEIVED.clear()
    return 128 + getattr(exc, "signum", signal.SIGINT)


def signal_name(exc: KeyboardInterrupt) -> str:
    return signal.Signals(getattr(exc, "signum", signal.SIGINT)).name


def _importing(frame) -> bool:
    """Whether ``frame`` runs inside an import (the import system's frames are on the stack)."""
    while frame is not None:
        if frame.f_code.co_filename.startswith("<frozen importlib"):
            return True
        frame = frame.f_back
    return False


def _at_the_next_import(event: str, args) -> None:
    """Audit hook: a held signal is raised as the next top-level import starts
    (before anything of it runs), so it need not wait for the next check."""
    if event == "import" and _RECEIVED:
        frame = sys._getframe(1)
        if not _importing(frame) or (_USER and not _in_library(frame)):
            raise Interrupted(_RECEIVED[0])


_HOOKED: list[bool] = []


def _in_library(frame) -> bool:
    name = frame.f_code.co_filename
    return name.startswith("<") or name.startswith(_LIBRARIES)


def _raise(signum, frame):
    _RECEIVED.append(signum)
    # in user code (user_code()), at once: a module that loops at import must stop; but
    # a library it imports is held as below, unless this is the second signal
    user = _USER and (len(_RECEIVED) > 1 or not _in_library(frame))
    if _importing(frame) and not user:
        # A module cut off in the middle of its import can be left broken (a
        # pybind11 extension of scipy then crashed the interpreter at exit, status
        # -6): let the import finish; the signal is raised when the next import
        # starts or at the next check_interrupted(), whichever comes first.
        if not _HOOKED:  # audit hooks stay for the process: added once, when needed
            sys.addaudithook(_at_the_next_import)
            _HOOKED.append(True)
        if _USER and hasattr(signal, "setitimer"):
            _poll()  # user code that imports no more must still stop
        return
    raise Interrupted(signum)


_POLL = 0.05    # s between looks at where a held signal could be raised in user code
_ALARM: list = []  # the SIGALRM handler _poll replaced


def _poll() -> None:
    if signal.getsignal(signal.SIGALRM) is not _look:
        _ALARM.append(signal.signal(signal.SIGALRM, _look))
    signal.setitimer(signal.ITIMER_REAL, _POLL)


def _look(signum, frame):
    """SIGALRM: raise the held signal once user code runs again (the library's import is done)."""
    if _RECEIVED and _USER:
        if not _in_library(frame):
            raise Interrupted(_RECEIVED[0])
        signal.setitimer(signal.ITIMER_REAL, _POLL)


def install_signal_handlers() -> dict:
    """SIGTERM, SIGHUP and (unless it is ignored, as in a background job) SIGINT
    raise :class:`Interrupted` in the main thread and are recorded for
    :func:`check_interrupted`; the previous handlers are returned (for
    :func:`restore_signal_handlers`)."""
    if threading.current_thread() is not threading.main_thread():
        return {}
    _RECEIVED.clear()
    sigs = [signal.SIGTERM, signal.SIGHUP]
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        sigs.append(signal.SIGINT)
    return {sig: signal.signal(sig, _raise) for sig in sigs}


def handling() -> bool:
    """Whether :func:`install_signal_handlers` is in force (a signal raises :class:`Interrupted`)."""
    return signal.getsignal(signal.SIGTERM) is _raise


@contextlib.contextmanager
def user_code():
    """Run user code (an import of it): a signal stops it even inside an import."""
    _USER.append(True)
    try:
        yield
    finally:
        _USER.pop()
        if not _USER and _ALARM:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, _ALARM.pop())


def restore_signal_handlers(previous: dict) -> None:
    for sig, handler in previous.items():
        signal.signal(sig, handler)
    _RECEIVED.clear()


def check_interrupted() -> None:
    """Raise :class:`Interrupted` if a signal came whose exception was swallowed."""
    if _RECEIVED:
        raise Interrupted(_RECEIVED[0])


@contextlib.contextmanager
def deferred_signals():
    """Hold SIGINT, SIGTERM and SIGHUP until the block is done, then act on the first.

    (``pthread_sigmask`` is not enough: the kernel hands a signal sent to the
    process to any thread that does not block it.) Outside the main thread,
    where handlers cannot be changed, this does nothing.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []
    sigs = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
    old = {sig: signal.signal(sig, lambda n, frame: pending.append(n)) for sig in sigs}
    try:
        yield
    finally:
        for sig, handler in old.items():
            signal.signal(sig, handler)
        if pending:
            handler = old[pending[0]]
            if callable(handler):
                handler(pending[0], None)
            elif handler == signal.SIG_DFL:
                signal.raise_signal(pending[0])


def register(path: str | os.PathLike) -> None:
    """Remember a temporary file or folder to delete if the program is interrupted."""
    with _LOCK:
        _PATHS.add(os.fspath(path))


def unregister(path: str | os.PathLike) -> None:
    with _LOCK:
        _PATHS.discard(os.fspath(path))


def remove_all() -> None:
    """Delete every registered path that still exists."""
    with _LOCK:
        paths = list(_PATHS)
        _PATHS.clear()
    for p in paths:
        if os.path.isdir(p) and not os.path.islink(p):
            shutil.rmtree(p, ignore_errors=True)
        else:
            with contextlib.suppress(OSError):
                os.unlink(p)

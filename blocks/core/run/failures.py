"""What a failed run reports: the block, port and time of a NaN or inf, or of an exception.

A divergence names the block whose call gave the first non-finite value
(:func:`check_values`, called by the checked loop after every block call) or
the state that holds it (:func:`raise_from_state`). An exception raised by a
user block names the block from the generated loop's line it was raised on
(:func:`run_failure`; the names are read with :mod:`blocks.core.compile.loop_names`).
"""
from __future__ import annotations

import linecache
import math
import traceback

import numpy as np

from ..compile import loop_names
from ..errors import SimulationError, shorten

__all__ = ["MAX_ABS", "Divergence", "show_bad", "check_values", "check_types",
           "raise_from_state", "beyond", "first_beyond", "raise_beyond", "run_failure",
           "failing_block", "block_of_line"]

MAX_ABS = 1e12  # simulation.max_abs: a continuous state past it stops a run as a NaN does


class Divergence(SimulationError):
    """A NaN or inf in a signal: names the block, the port and the time."""

    def __init__(self, message: str, block: str = "", port: str = "", t: float = math.nan):
        super().__init__(message)
        self.block, self.port, self.t = block, port, t


def show_bad(v) -> str:
    """"NaN", "inf" or "-inf": what makes ``v`` not finite."""
    a = np.asarray(v, dtype=float)
    if np.isnan(a).any():
        return "NaN"
    return "inf" if (a > 0).any() else "-inf"


def check_values(block, k: int, t: float, what: str, values) -> None:
    """Raise :class:`Divergence` if a value of a ``block`` call (``what``: "output",
    "derivative" or "state") at step ``k`` is not finite."""
    for i, v in enumerate(values):
        if not np.all(np.isfinite(v)):
            port, kind = _port(block, what, i)
            raise Divergence(
                f"signal blew up: {kind} '{block.name}.{port}' is {show_bad(v)} at "
                f"t = {t:.6g} s (step {k}). Check the block's parameters and inputs, "
                "or reduce dt", block.name, port, t)


def _port(block, what: str, i: int) -> tuple[str, str]:
    """The name and kind of the ``i``-th value of a ``block`` call (``what``, as above)."""
    if what == "output":
        return block.outputs[i].name, "output"
    if what == "derivative":
        return block.continuous.names[i], "derivative of state"
    return f"state[{i}]", "discrete"


def check_types(block, k: int, t: float, what: str, values, lanes: int | None = None) -> None:
    """Raise :class:`SimulationError` if a value of a ``block`` call (as in
    :func:`check_values`) is not a number: a float, or in a batch of ``lanes``
    variants a float or an array of one per variant."""
    for i, v in enumerate(values):
        bad = _not_a_number(v, lanes)
        if bad:
            from ..load import user_blocks  # only a failed run needs it
            cls = type(block)
            source = user_blocks.source(cls)
            named = f"{cls.type_name}, from {source}" if source else cls.type_name
            port, kind = _port(block, what, i)
            expected = "a float" if lanes is None else \
                f"a float or an array of {lanes} floats (one per variant of the batch)"
            what = {"output": "an output", "derivative": "a derivative"}.get(what, "a state")
            raise SimulationError(
                f"block '{block.name}' ({named}) gave {kind} "
                f"'{block.name}.{port}' = {bad} at t = {t:.6g} s (step {k}); "
                f"{what} must be {expected}")


def _not_a_number(v, lanes: int | None) -> str | None:
    """What ``v`` is if it is not a value a block may give ("a str 'abc'"), else None."""
    if isinstance(v, (float, int, np.floating, np.integer)):
        return None
    if isinstance(v, np.ndarray):
        if v.dtype.kind in "biuf" and (v.shape == () or (lanes is not None and v.shape == (lanes,))):
            return None
        return f"an array of shape {v.shape} ({v.dtype})"
    return f"a {type(v).__name__} {shorten(repr(v), 60)}"


def raise_from_state(schedule, t: float, k_bad: int, X, L=()) -> None:
    """No block call gave a NaN or inf: name the state or held signal that did, or
    the largest one (finite values near the float limit overflow when summed)."""
    held = [(b.name, p.name) for b in schedule.blocks if b.is_discrete for p in b.outputs]
    named = ([tuple(n.split(".", 1)) + ("state",) for n in schedule.state_names]
             + [h + ("output",) for h in held])
    values = [np.max(np.abs(np.asarray(v, dtype=float))) for v in tuple(X) + tuple(L)]
    pairs = list(zip(named, values))
    if pairs:
        with np.errstate(invalid="ignore"):
            bad = [p for p in pairs if not np.isfinite(p[1])]
        (block, port, kind), v = bad[0] if bad else max(pairs, key=lambda p: p[1])
        if bad or v > 1e300:
            how = show_bad(v) if bad else f"{v:.3g}, too close to the float limit 1.8e308"
            raise Divergence(f"the run diverged at t = {t:.6g} s (step {k_bad}): {kind} "
                             f"'{block}.{port}' is {how}; check the block's parameters "
                             "and initial values, or reduce dt", block, port, t)
    raise Divergence(f"the run diverged (a NaN or inf) at t = {t:.6g} s "
                     f"(step {k_bad}); reduce dt or check the parameters", t=t)


def beyond(max_abs: float, X) -> bool:
    """True if a continuous state of a single run is past ``max_abs`` in magnitude."""
    return max(map(abs, X), default=0.0) > max_abs


def first_beyond(step, max_abs: float, k0: int, k1: int, state):
    """Run ``step(k, k + 1, X, D, L, append)`` from ``state`` = (X, D, L) at step ``k0``
    until a state is past ``max_abs``: (k, X) of that step (its end, at k + 1)."""
    X, D, L = state
    for k in range(k0, k1):
        _, X, D, L = step(k, k + 1, X, D, L, lambda row: None)
        if beyond(max_abs, X):
            return k, X
    return k1 - 1, X


def raise_beyond(schedule, max_abs: float, t: float, k: int, X) -> None:
    """Raise :class:`Divergence` naming the largest continuous state of a run whose
    states grew past ``max_abs`` by time ``t``."""
    values = [abs(float(v)) for v in X]
    i = max(range(len(values)), key=values.__getitem__)
    block, port = schedule.state_names[i].split(".", 1)
    raise Divergence(f"the run diverged: state '{block}.{port}' is {values[i]:.3g}, past "
                     f"simulation.max_abs = {max_abs:g}, at t = {t:.6g} s (step {k}); check "
                     "the signs and sizes of the gains (divesim check names an unstable loop), "
                     "or raise simulation.max_abs", block, port, t)


def run_failure(exc: BaseException, schedule, lanes: int | None = None) -> SimulationError | None:
    """A :class:`SimulationError` naming the user block that raised ``exc`` during a run,
    the method it was in, and the file and line (and in a batch of ``lanes`` the fix
    for plain Python on a signal).

    None if the exception did not come from a user block (a bug in divesim:
    its traceback is shown).
    """
    b, t = failing_block(exc.__traceback__, schedule)
    if b is None:
        return None
    from ..load import user_blocks  # only a failed run needs it: ``import blocks`` skips it
    block = schedule.blocks[b]
    cls = type(block)
    if not user_blocks.is_user(cls):
        return None
    when = f" at t = {t:.6g} s" if t is not None else ""
    hint = ("; a block may not end the process (sys.exit, exit): raise an exception instead"
            if isinstance(exc, SystemExit) else user_blocks.batch_hint(exc) if lanes else "")
    return SimulationError(f"block '{block.name}' ({cls.type_name}, from "
                           f"{user_blocks.source(cls)}) raised "
                           f"{user_blocks.describe(exc, cls)} in {_method(exc.__traceback__, block)}"
                           f"{when}{hint}")


def _method(tb, block) -> str:
    """The method of ``block`` the loop called (its outermost frame), or its expressions."""
    for frame, _ in traceback.walk_tb(tb):
        if frame.f_locals.get("self") is block:
            return f"{frame.f_code.co_name}()"
    return "its expressions"


def failing_block(tb, schedule):
    """(block index, time) of the innermost frame of a schedule's block, or (None, None)."""
    index = {id(b): i for i, b in enumerate(schedule.blocks)}
    found, t = None, None
    for frame, lineno in traceback.walk_tb(tb):
        if "t" in frame.f_locals and frame.f_code.co_filename.startswith(loop_names.LOOP_FILE):
            t = frame.f_locals.get("t")
            b = block_of_line(linecache.getline(frame.f_code.co_filename, lineno), schedule)
            if b is not None:
                found = b
        this = frame.f_locals.get("self")
        if id(this) in index:
            found = index[id(this)]
    return found, t


def block_of_line(line: str, schedule) -> int | None:
    """The block a line of the generated loop computes, or None."""
    b = loop_names.called_block(line)
    if b is not None:
        return b
    first = loop_names.first_target(line)
    if first is None:
        return None
    j = loop_names.signal_index(first)
    if j is not None:
        return schedule.producer(j)[0]
    state = loop_names.derivative_state(first)
    if state is not None:
        offsets = schedule.state_offset
        return max(i for i, off in enumerate(offsets)
                   if off <= state and schedule.blocks[i].continuous.names)
    return None

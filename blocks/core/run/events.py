"""A schedule evaluated with modes: the passes a variable-step run needs, and its events.

A block that declares zero-crossing functions (``Block.declare_zero_crossings``) has a
*mode* here, held constant between events: it computes through ``output_in_mode`` and
``derivatives_in_mode``. An event is a sign change of one of the functions; at an event
the block may reset its continuous state (``Block.reset``) and every mode is settled
again (``Block.mode_after``) until none changes. A discrete block that declares
zero-crossing functions with no sample period (a relay) is such a moded block here: its
mode, not its sample hits, holds its output.
"""
from __future__ import annotations

import math
from typing import Callable, Sequence

from ..errors import SimulationError
from ..model.block import Block
from ..compile.loop_spec import stage_blocks

__all__ = ["ModalPlan", "crossed", "locate", "MAX_SETTLE"]

MAX_SETTLE = 50  # mode passes at one instant before the modes are said not to settle


class ModalPlan:
    """The blocks of ``schedule`` evaluated one by one (no generated code), with modes.

    ``S`` holds every signal's latest value, ``D`` the discrete states, ``mode`` the
    moded blocks' modes (by block index). ``nfev`` counts derivative evaluations.
    """

    def __init__(self, schedule):
        self.s = s = schedule
        self.blocks = blocks = s.blocks
        self.ins = [tuple(s.input_signals[b]) for b in range(len(blocks))]
        self.outs = [tuple(s.signal_of[(b, o)] for o in range(len(blk.outputs)))
                     for b, blk in enumerate(blocks)]
        self.xs = [slice(s.state_offset[b], s.state_offset[b] + len(blk.continuous.names))
                   for b, blk in enumerate(blocks)]
        self.moded = [b for b in s.order if blocks[b].zero_crossing_names]
        self.timed = [b for b in s.order
                      if type(blocks[b]).next_time_event is not Block.next_time_event]
        self.stepped = [b for b in s.order
                        if type(blocks[b]).completed_step is not Block.completed_step]
        self.tk = [0.0]  # the time the generated derivatives read as ``tk``: the restart's
        self.is_moded = moded = set(self.moded)
        self.sampled = [b for b in range(len(blocks))
                        if blocks[b].is_discrete and b not in moded]
        continuous = [b for b in range(len(blocks)) if blocks[b].continuous.names]
        minor, self.constant = stage_blocks(s, blocks, continuous)
        self.minor = [b for b in minor if b not in moded or not blocks[b].is_discrete]
        self.continuous = continuous
        self.zc_owner = [(b, i) for b in self.moded
                         for i in range(len(blocks[b].zero_crossing_names))]
        self.S = [0.0] * len(s.signal_names)
        self.D: dict[int, tuple] = {}
        self.mode: dict[int, object] = {}
        self.nfev = 0
        self.passes = 0
        self._deriv: Callable | None = None
        self.source = ""

    # -- the values of one block
    def _u(self, b: int) -> tuple:
        S = self.S
        return tuple(S[j] for j in self.ins[b])

    def _x(self, b: int, X) -> tuple:
        blk = self.blocks[b]
        return () if blk.is_discrete else tuple(X[self.xs[b]])

    def _output(self, b: int, t: float, X) -> None:
        blk = self.blocks[b]
        if b in self.is_moded:
            values = blk.output_in_mode(t, self._x(b, X), self._u(b), self.mode.get(b))
        elif blk.is_discrete:
            values = blk.output(t, self.D[b], self._u(b))
        else:
            values = blk.output(t, self._x(b, X), self._u(b))
        S = self.S
        for j, v in zip(self.outs[b], values):
            S[j] = v

    # -- passes
    def start(self, t: float) -> None:
        """Discrete states at their initial values, constant blocks' outputs computed."""
        self.D = {b: tuple(float(v) for v in self.blocks[b].discrete.initial)
                  for b in self.sampled}
        self.mode.clear()
        self.nfev = self.passes = 0
        for b in sorted(self.constant):
            self._output(b, t, ())

    def full(self, t: float, X, hits: Sequence[int] = ()) -> None:
        """Every block's outputs at ``t`` (sampled blocks only at their ``hits``)."""
        self.passes += 1
        hit = set(hits)
        for b in self.s.order:
            if b in self.constant or not self.blocks[b].outputs:
                continue
            if b in self.D and b not in hit:
                continue  # held since its last hit
            self._output(b, t, X)

    def update(self, t: float, hits: Sequence[int]) -> None:
        """The discrete states of the blocks at their ``hits`` (after a full pass at ``t``)."""
        for b in hits:
            self.D[b] = tuple(self.blocks[b].update(t, self.D[b], self._u(b)))

    def derivatives(self, t: float, X) -> list[float]:
        """dX/dt with the modes and held outputs as they are (X: a numpy array), from the
        generated function of :mod:`blocks.core.compile.rhs`."""
        self.nfev += 1
        if self._deriv is None:
            self._deriv, self.source = self.python_derivatives()
        return self._deriv(t, X)

    def python_derivatives(self) -> tuple[Callable, str]:
        """The generated Python ``deriv(t, X)`` and its source."""
        from ..compile.rhs import derivative_function
        ops = self.blocks[0].ops if self.blocks else None
        return derivative_function(self.s, self.minor, self.continuous, self.is_moded,
                                   (self.S, self.mode, self.tk), ops)

    def use_derivatives(self, deriv: Callable, source: str) -> None:
        """Evaluate dX/dt with ``deriv(t, X)`` (the C backend's compiled function)."""
        self._deriv, self.source = deriv, source

    def zero_crossings(self, t: float, X) -> list[float]:
        """Every moded block's zero-crossing values at ``t`` (after a full pass)."""
        self.full(t, X)
        g: list[float] = []
        for b in self.moded:
            blk = self.blocks[b]
            g.extend(float(v) for v in blk.zero_crossings(t, self._x(b, X), self._u(b),
                                                          self.mode.get(b)))
        return g

    def settle(self, t: float, X) -> None:
        """Modes as the values at ``t`` call for, pass after pass until none changes."""
        for _ in range(MAX_SETTLE):
            self.full(t, X)
            changed = False
            for b in self.moded:
                blk = self.blocks[b]
                new = blk.mode_after(t, self._x(b, X), self._u(b), self.mode.get(b))
                if b not in self.mode or new != self.mode[b]:
                    self.mode[b] = new
                    changed = True
            if not changed:
                return
        names = ", ".join(self.blocks[b].name for b in self.moded)
        raise SimulationError(f"the modes of blocks {names} do not settle at t = {t:.9g} s "
                              f"({MAX_SETTLE} passes): they switch each other back and forth")

    def next_time_event(self, t: float) -> tuple[float, list[int]]:
        """The first time event after ``t`` (inf if none) and the blocks that have it."""
        first, who = math.inf, []
        for b in self.timed:
            te = self.blocks[b].next_time_event(t)
            if te is None or not te > t:
                continue
            if te < first:
                first, who = te, [b]
            elif te == first:
                who.append(b)
        return first, who

    def steps_done(self, t: float, X, fresh: bool = False) -> list[int]:
        """Tell the blocks that want it that a step ended at ``t``; those asking for an event
        (``fresh``: the outputs at ``t``, ``X`` are computed already, by a zero-crossing pass)."""
        if not fresh:
            self.full(t, X)
        return [b for b in self.stepped
                if self.blocks[b].completed_step(t, self._x(b, X), self._u(b))]

    def apply(self, t: float, X, which: Sequence[int],
              timed: Sequence[int] = ()) -> tuple[list, list[str]]:
        """Resets of the blocks whose functions ``which`` crossed (and of the blocks
        ``timed`` at their time event), then settled modes; the new states and the names
        of the blocks that had an event."""
        X = list(X)
        self.full(t, X)
        by_block: dict[int, list[int]] = {b: [] for b in timed}
        for k in which:
            b, i = self.zc_owner[k]
            by_block.setdefault(b, []).append(i)
        for b, idx in by_block.items():
            blk = self.blocks[b]
            new = blk.reset(t, self._x(b, X), self._u(b), self.mode.get(b), tuple(idx))
            if new is not None and not blk.is_discrete:
                X[self.xs[b]] = [float(v) for v in new]
        self.settle(t, X)
        return X, [self.blocks[b].name for b in by_block]


def crossed(gl: Sequence[float], gr: Sequence[float]) -> list[int]:
    """The functions that changed sign from ``gl`` to ``gr`` (leaving 0 is no crossing)."""
    return [i for i, (a, b) in enumerate(zip(gl, gr))
            if (a < 0 < b) or (a > 0 > b) or (a != 0 and b == 0)]


def _secant_refined(g, ta, tb, gl, gr, tol):
    """The bracket narrowed around the secant root of the earliest crossing function.

    Within a bracket of width ``tol`` a smooth function is linear to O(tol^2), so the
    secant root is far closer than ``tol``; the new right end lies a few ulps past it
    (kept only if the sign has changed there, so the bracket stays a bracket)."""
    roots = [ta + (tb - ta) * gl[i] / (gl[i] - gr[i]) for i in crossed(gl, gr)
             if gl[i] != gr[i]]
    if not roots:
        return ta, tb, gl, gr
    ts = min(roots)
    step = max(1e-6 * tol, 8 * math.ulp(max(abs(ts), 1.0)))
    t1 = ts + step
    if not (ta < t1 < tb):
        return ta, tb, gl, gr
    g1 = g(t1)
    if crossed(gl, g1) and all(math.isfinite(v) for v in g1):
        return ta, t1, gl, g1
    return t1, tb, g1, gr


def locate(g: Callable[[float], list], ta: float, tb: float, gl, gr, tol: float):
    """Bisection for the first sign change in ``(ta, tb]``: ``(t_left, t_right, g_left,
    g_right)`` with ``t_right - t_left <= tol`` and a crossing between them. A last
    secant step then brings ``t_right`` to just past the crossing (the event is applied
    at ``t_right``: without it, up to ``tol`` late)."""
    while tb - ta > tol:
        tm = 0.5 * (ta + tb)
        if not (ta < tm < tb):  # no float between them
            break
        gm = g(tm)
        if crossed(gl, gm):
            tb, gr = tm, gm
        else:
            ta, gl = tm, gm
    ta, tb, gl, gr = _secant_refined(g, ta, tb, gl, gr, tol)
    if not all(math.isfinite(v) for v in gr):
        raise SimulationError(f"a zero-crossing function is not finite at t = {tb:.9g} s")
    return ta, tb, gl, gr

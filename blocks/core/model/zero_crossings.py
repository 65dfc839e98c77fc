"""The event methods every block has: zero-crossing functions, modes, resets, time and
step events (all inert by default).

A variable-step run (:mod:`blocks.core.run.variable_step`) gives a block that declares
zero-crossing functions a *mode*, constant between events, and locates where a function
changes sign; fixed-step loops ignore all of this (they call ``output``/``derivatives``).
See docs/events-and-solvers.md.
"""
from __future__ import annotations

from typing import ClassVar

__all__ = ["EventMethods"]


class EventMethods:
    """The defaults of :class:`~blocks.core.model.block.Block`'s event methods."""

    #: Names of the block's zero-crossing functions (``declare_zero_crossings``). A
    #: variable-step run (see :mod:`blocks.core.run.variable_step`) gives such a block a
    #: *mode*, constant between events, and locates where a function changes sign.
    #: Fixed-step loops ignore all of this (they call ``output``/``derivatives``).
    zero_crossing_names: tuple[str, ...] = ()
    #: True for a block that is wrong without events (a bouncing ball): the fixed-step
    #: solvers refuse it.
    needs_events: ClassVar[bool] = False

    def declare_zero_crossings(self, names) -> None:
        """Declare zero-crossing functions (computed by :meth:`zero_crossings`)."""
        self.zero_crossing_names = tuple(names)

    def zero_crossings(self, t, x, u, mode) -> tuple:
        """The values of the zero-crossing functions (an event where one changes sign)."""
        return ()

    def mode_after(self, t, x, u, mode):
        """The mode these values call for (``mode`` is None at the start of a run)."""
        return None

    def reset(self, t, x, u, mode, crossed: tuple[int, ...]) -> tuple | None:
        """The continuous state right after an event of functions ``crossed``, or None."""
        return None

    def next_time_event(self, t: float) -> float | None:
        """The time of the block's first time event after ``t`` (a breakpoint of a
        variable-step run, where ``reset`` is called), or None."""
        return None

    def completed_step(self, t, x, u) -> bool:
        """Called after each accepted step of a variable-step run; True asks for an event
        there (a step event: ``reset`` is called with no functions crossed)."""
        return False

    def output_in_mode(self, t, x, u, mode) -> tuple:
        """The outputs with the mode held (default: :meth:`output`)."""
        return self.output(t, x, u)

    def derivatives_in_mode(self, t, x, u, mode) -> tuple:
        """The derivatives with the mode held (default: :meth:`derivatives`)."""
        return self.derivatives(t, x, u)

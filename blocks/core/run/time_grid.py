"""The run's time grid: the base step, the number of steps, and sample periods on it."""
from __future__ import annotations

import math

from ..errors import DiagramError

__all__ = ["MAX_STEPS", "time_grid", "steps_per_period"]

MAX_STEPS = 1e12  # more steps than any run could finish (and than an int64 counter needs)


def time_grid(dt: float, t_end: float, log_every: int = 1, what: str = "") -> int:
    """The number of steps of ``dt`` to ``t_end``, or a clear error (``what`` names the grid)."""
    if not (dt > 0 and math.isfinite(dt)):
        raise DiagramError(f"dt must be a positive number of seconds, got {dt}")
    if not (t_end >= 0 and math.isfinite(t_end)):
        raise DiagramError(f"t_end must be >= 0 s, got {t_end}")
    if not t_end / dt <= MAX_STEPS:
        raise DiagramError(f"t_end / dt = {t_end:g} s / {dt:g} s is more than {MAX_STEPS:.0e} "
                           "steps; make dt larger or t_end shorter")
    n = round(t_end / dt)
    if abs(n * dt - t_end) > 1e-9 * max(1.0, t_end):
        raise DiagramError(f"t_end = {t_end:g} s is not a whole number of steps of "
                           f"dt = {dt:g} s{what}")
    if log_every < 1:
        raise DiagramError(f"log_every must be a whole number >= 1, got {log_every}")
    return n


def steps_per_period(period: float | None, dt: float, what: str, loc=None) -> int:
    """A sample period as a whole number of base steps, or a clear error."""
    if period is None:
        return 1
    ratio = period / dt
    if not (math.isfinite(ratio) and ratio <= MAX_STEPS):
        raise DiagramError(f"{what}: sample period {period:g} s is more than {MAX_STEPS:.0e} "
                           f"base steps of dt = {dt:g} s; make it shorter", loc)
    m = round(ratio)
    if m < 1 or abs(ratio - m) > 1e-9 * max(1.0, ratio):
        raise DiagramError(f"{what}: sample period {period:g} s is not a multiple of the "
                           f"base step dt = {dt:g} s; make it k*dt for a whole k >= 1", loc)
    return m

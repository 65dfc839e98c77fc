"""The vehicle's operating envelope: the one place its limits are stated.

* the stern plane ``|delta| <= DELTA_MAX`` (25 deg; the diagrams' ``stern``
  saturation block holds the same figure, a test checks every shipped one);
* the pitch ``|theta| <= THETA_MAX`` (50 deg), the steepest glide a real
  vehicle of this kind is flown at;
* optionally the pitch rate ``|q| <= Q_MAX`` (None: no limit).

The controllers read ``THETA_MAX`` for their glide-pitch limit
(:mod:`blocks.auv.controllers`, parameter ``theta_max``); ``divesim bound``
(:mod:`blocks.auv.bound`) constrains the open-loop optimum to the same pitch
and pitch-rate limits, so that ``divesim compare`` measures the controllers
against the best dive inside the envelope.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

DEG = math.pi / 180.0

#: Stern-plane limit (rad).
DELTA_MAX = 25.0 * DEG
#: Pitch limit (rad).
THETA_MAX = 50.0 * DEG
#: Pitch-rate limit (rad/s), or None for none.
Q_MAX: float | None = None


@dataclass(frozen=True)
class Envelope:
    """State limits of the vehicle: ``|theta| <= theta_max``, ``|q| <= q_max``.

    ``inf`` (or None for ``q_max``) means no limit. The stern-plane limit is
    the diagram's saturation block; ``delta_max`` is the figure it should hold.
    """
    delta_max: float = DELTA_MAX
    theta_max: float = THETA_MAX
    q_max: float | None = Q_MAX

    @property
    def limits(self) -> tuple[float, float]:
        """``(theta_max, q_max)`` with ``inf`` for an absent limit."""
        q = math.inf if self.q_max is None else float(self.q_max)
        return float(self.theta_max), q

    @property
    def constrained(self) -> bool:
        """True if a state limit is finite."""
        return any(math.isfinite(v) for v in self.limits)

    def text(self) -> str:
        th, q = self.limits
        parts = [f"|delta| <= {self.delta_max / DEG:g} deg"]
        parts.append(f"|theta| <= {th / DEG:g} deg" if math.isfinite(th) else "theta free")
        if math.isfinite(q):
            parts.append(f"|q| <= {q / DEG:g} deg/s")
        return ", ".join(parts)


#: The vehicle's envelope.
VEHICLE = Envelope()
#: No state limits (the stern-plane box only): the unconstrained optimum.
UNCONSTRAINED = Envelope(theta_max=math.inf, q_max=None)

__all__ = ["DEG", "DELTA_MAX", "THETA_MAX", "Q_MAX", "Envelope", "VEHICLE", "UNCONSTRAINED"]

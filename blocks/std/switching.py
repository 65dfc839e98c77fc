"""Blocks that switch: a relay with hysteresis and a bouncing ball (state events).

Both declare zero-crossing functions: with a variable-step solver and events on
(docs/events-and-solvers.md) their switching instants are located inside the step.
"""
from __future__ import annotations

import numpy as np

from ..core.errors import DiagramError
from ..core.model.block import Block, Param, register

FLY, REST = 1, 0


@register
class Relay(Block):
    """A relay with hysteresis: y = on_value once u >= on_point, off_value once u <= off_point.

    Between the two points the output stays where it was. With a fixed-step solver the
    relay decides at every base step (a discrete block with the base step as period);
    with a variable-step solver and events on it switches where u crosses the point.
    """
    type_name = "relay"
    params = {"on_point": Param(0.5, "u at or above which the relay switches on"),
              "off_point": Param(-0.5, "u at or below which it switches off"),
              "on_value": Param(1.0, "output when on"),
              "off_value": Param(0.0, "output when off"),
              "initial": Param(False, "on at the start (when u is between the points)",
                               kind="bool")}

    def setup(self):
        if np.any(np.asarray(self.off_point) > np.asarray(self.on_point)):  # (variants too)
            raise DiagramError(f"block '{self.name}': off_point ({self.off_point}) must not "
                               f"exceed on_point ({self.on_point}): the hysteresis band "
                               "is [off_point, on_point]")
        self.declare_input("u")
        self.declare_output("y")
        self.declare_discrete_state((1.0 if self.initial else 0.0,), None, ("on",))
        self.declare_zero_crossings(("switch",))

    def _on(self, u, was):
        where = self.ops.where
        return where(u >= self.on_point, 1.0, where(u <= self.off_point, 0.0, was))

    def output(self, t, x, u):
        on = self._on(u[0], x[0])
        return (self.off_value + (self.on_value - self.off_value) * on,)

    def update(self, t, x, u):
        return (self._on(u[0], x[0]),)

    # with events (a variable-step run): the mode is on (True) or off
    def zero_crossings(self, t, x, u, mode):
        return (u[0] - self.off_point,) if mode else (u[0] - self.on_point,)

    def mode_after(self, t, x, u, mode):
        if u[0] >= self.on_point:
            return True
        if u[0] <= self.off_point:
            return False
        return bool(self.initial) if mode is None else mode

    def output_in_mode(self, t, x, u, mode):
        if mode is None:
            mode = self.mode_after(t, x, u, None)
        return (self.on_value if mode else self.off_value,)


@register
class BouncingBall(Block):
    """A ball falling onto a floor at height 0: h' = v, v' = -g; at impact v -> -e v.

    Below a rebound speed of ``v_min`` the ball comes to rest on the floor. The impact is
    a state event: the block runs only with a variable-step solver (events on locate it).
    """
    type_name = "bouncing_ball"
    needs_events = True
    params = {"h0": Param(1.0, "initial height", "m", min=0.0),
              "v0": Param(0.0, "initial velocity (up)", "m/s"),
              "g": Param(9.81, "gravity", "m/s^2", min=0.0, open_min=True),
              "e": Param(0.7, "coefficient of restitution", min=0.0, max=1.0),
              "v_min": Param(1e-3, "rebound speed below which the ball rests", "m/s",
                             min=0.0)}

    def setup(self):
        self.declare_output("h", "m", feedthrough=False)
        self.declare_output("v", "m/s", feedthrough=False)
        self.declare_continuous_state(("h", "v"), (self.h0, self.v0))
        self.declare_zero_crossings(("impact",))

    def output(self, t, x, u):
        return (x[0], x[1])

    def derivatives(self, t, x, u):
        return (x[1], -self.g)

    def derivatives_in_mode(self, t, x, u, mode):
        return (x[1], -self.g) if mode != REST else (0.0, 0.0)

    def zero_crossings(self, t, x, u, mode):
        return (x[0],) if mode != REST else (1.0,)

    def reset(self, t, x, u, mode, crossed):
        if x[1] >= 0.0:  # rising through the floor: not an impact
            return None
        v = -self.e * x[1]
        return (0.0, v) if v >= self.v_min else (0.0, 0.0)

    def mode_after(self, t, x, u, mode):
        resting = mode == REST or (x[0] <= 0.0 and x[1] == 0.0)
        return REST if resting else FLY

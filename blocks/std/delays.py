"""Transport delay: y(t) = u(t - delay), by linear interpolation in a buffer of past inputs."""
from __future__ import annotations

import math

from ..core.errors import DiagramError
from ..core.model.block import Block, Param, register

__all__ = ["TransportDelay"]

DEFAULT_BUFFER = 128


@register
class TransportDelay(Block):
    """y(t) = u(t - delay) for t >= delay, ``initial`` before.

    The input is sampled into a buffer every ``period`` s (default: the base step
    dt); the output at each sample time interpolates linearly between the two
    buffered inputs around t - delay, so the delay need not be a multiple of the
    period, and is held until the next sample. The delay must be at least one
    period (a shorter one would need the input of the same step). The buffer holds
    ``buffer`` samples (with ``period`` given: exactly the samples the delay
    needs); a delay longer than the buffer is an error saying how large it must be.
    """
    type_name = "transport_delay"
    params = {"delay": Param(1.0, "time delay", "s", min=0.0, open_min=True),
              "initial": Param(0.0, "output for t < delay"),
              "buffer": Param(None, "number of past samples held (default: 128, or with "
                              "period given the samples the delay needs)", kind="int",
                              min=1, max=100_000),
              "period": Param(None, "sample period of the buffer (default: base step dt)",
                              "s", min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y", feedthrough=False)
        size = self.buffer if self.buffer is not None else DEFAULT_BUFFER
        if self.period is not None:
            size = self._taps(self.period)[2]
            if self.buffer is not None and size > self.buffer:
                raise DiagramError(self._too_long(self.period, size))
        self.declare_discrete_state((self.initial,) * size, self.period,
                                    names=[f"u_{j + 1}" for j in range(size)])
        self._m, self._f = self._taps(self.period)[:2] if self.period is not None else (1, 0.0)

    def _taps(self, ts: float) -> tuple[int, float, int]:
        """(m, f, samples): u(t - delay) lies f of the way from the input m samples
        back to the one m + 1 samples back; ``samples`` are needed."""
        ratio = self.delay / ts
        m = math.floor(ratio + 1e-9)
        f = ratio - m
        if f < 1e-9:
            f = 0.0
        if m < 1:
            raise DiagramError(f"block '{self.name}': delay {self.delay:g} s is shorter than "
                               f"the sample period {ts:g} s; a transport delay needs at least "
                               "one period (give a smaller dt or period, or a longer delay)")
        return m, f, m + (1 if f else 0)

    def _too_long(self, ts: float, size: int) -> str:
        held = len(self.discrete.initial) if self.discrete else self.buffer
        return (f"block '{self.name}': delay {self.delay:g} s needs {size} samples of "
                f"{ts:g} s but buffer holds {held}; set buffer: {size} or more "
                "(or a longer period)")

    def initialize(self, context):
        ts = self.period if self.period is not None else context.dt
        self._m, self._f, size = self._taps(ts)
        if size > len(self.discrete.initial):
            raise DiagramError(self._too_long(ts, size))

    def output(self, t, x, u):
        m, f = self._m, self._f
        y = x[m - 1] if not f else (1.0 - f) * x[m - 1] + f * x[m]
        if not f:
            return (y,)
        # the oldest sample around t - delay is from before t = 0 until t reaches the delay
        return (self.ops.where(t < self.delay * (1.0 - 1e-12), self.initial, y),)

    def update(self, t, x, u):
        return (u[0],) + tuple(x[:-1])

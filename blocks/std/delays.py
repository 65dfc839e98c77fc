"""Transport delay: y(t) = u(t - delay), by linear interpolation in a buffer of past inputs."""
from __future__ import annotations

import numpy as np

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
            size = self._taps(self.period)[1]
            if self.buffer is not None and size > self.buffer:
                raise DiagramError(self._too_long(self.period, size))
        self.declare_discrete_state((self.initial,) * size, self.period,
                                    names=[f"u_{j + 1}" for j in range(size)])
        self._weights, self._mixed = ((0, 1.0),), False
        if self.period is not None:
            self._weights, _, self._mixed = self._taps(self.period)

    def _taps(self, ts: float):
        """``(weights, samples, mixed)``: y = sum of w x[j] over ``weights`` (j, w);
        ``samples`` are needed; ``mixed``: some y interpolates between two samples.

        u(t - delay) lies f of the way from the input m samples back to the one
        m + 1 back. A delay that differs between variants gives each variant its
        own weights (arrays, 0 where a sample is not its own).
        """
        delays = np.atleast_1d(np.asarray(self.delay, dtype=float))
        ratio = delays / ts
        m = np.floor(ratio + 1e-9).astype(int)
        f = ratio - m
        f[f < 1e-9] = 0.0
        if np.any(m < 1):
            raise DiagramError(f"block '{self.name}': delay {float(np.min(delays)):g} s is "
                               f"shorter than the sample period {ts:g} s; a transport delay "
                               "needs at least one period (give a smaller dt or period, or a "
                               "longer delay)")
        scalar = np.ndim(self.delay) == 0
        weights = []
        for j in range(int(np.min(m)) - 1, int(np.max(m + (f > 0)))):
            w = np.where(m - 1 == j, 1.0 - f, 0.0) + np.where(m == j, f, 0.0)
            if scalar and w[0] == 0.0:
                continue
            weights.append((j, float(w[0]) if scalar else w))
        return tuple(weights), int(np.max(m + (f > 0))), bool(np.any(f > 0))

    def _too_long(self, ts: float, size: int) -> str:
        held = len(self.discrete.initial) if self.discrete else self.buffer
        return (f"block '{self.name}': delay {float(np.max(self.delay)):g} s needs {size} "
                f"samples of {ts:g} s but buffer holds {held}; set buffer: {size} or more "
                "(or a longer period)")

    def initialize(self, context):
        ts = self.period if self.period is not None else context.dt
        self._weights, size, self._mixed = self._taps(ts)
        if size > len(self.discrete.initial):
            raise DiagramError(self._too_long(ts, size))

    def output(self, t, x, u):
        y = None
        for j, w in self._weights:
            term = x[j] if isinstance(w, float) and w == 1.0 else w * x[j]
            y = term if y is None else y + term
        if not self._mixed:
            return (y,)
        # the oldest sample around t - delay is from before t = 0 until t reaches the delay
        return (self.ops.where(t < self.delay * (1.0 - 1e-12), self.initial, y),)

    def update(self, t, x, u):
        return (u[0],) + tuple(x[:-1])

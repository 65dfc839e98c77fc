"""Source blocks: signals that depend on time only."""
from __future__ import annotations

import numpy as np

from ..core.model.block import Block, Param, register
from .elementwise import VectorParam


def switch_time(t_switch):
    """The time a major step must reach to switch at ``t_switch``.

    ``k * dt`` may round just below a switching time written as a multiple of
    dt (11 * 0.03 = 0.32999999999999996); a relative tolerance far below any
    step keeps such a switch on its own sample.
    """
    return t_switch - 1e-9 * np.maximum(1.0, np.abs(t_switch))


class _Source(Block):
    def setup(self):
        self.declare_output("y", feedthrough=False)


class _Reference(_Source):
    """A source with its analytic time derivatives as outputs ``y_dot``, ``y_ddot``.

    They let a controller feed the reference's rate and acceleration forward.
    At a jump (a step, a staircase switch, a ramp's start) the derivative is
    an impulse that is not represented: the outputs hold the derivative of
    the piece the major step is on (right derivative), 0 for a jump.
    """

    def setup(self):
        super().setup()
        self.declare_output("y_dot", doc="dy/dt (0 at a jump)", feedthrough=False)
        self.declare_output("y_ddot", doc="d2y/dt2 (0 at a jump)", feedthrough=False)


@register
class Constant(_Source):
    """y = value; a list value gives a vector of its length."""
    type_name = "constant"
    is_constant = True
    ports_note = "y of width 1, or of the length of a list value"
    params = {"value": VectorParam(0.0, "the constant value")}
    output_expr = {"y": "value"}

    def setup(self):
        if isinstance(self.value, tuple):
            self.output_expr = None
            self.declare_output("y", feedthrough=False, width=len(self.value))
        else:
            super().setup()

    def output(self, t, x, u):
        return tuple(self.value)


@register
class Step(_Reference):
    """y = initial for t < t_step, final from t_step on; y_dot = y_ddot = 0."""
    type_name = "step"
    params = {"t_step": Param(0.0, "time of the step", "s", min=0.0),
              "initial": Param(0.0, "value before the step"),
              "final": Param(1.0, "value from the step on")}
    # the mode is decided at the major step (tk), see blocks.core.model.expressions
    output_expr = {"y": "where(tk >= t_on, final, initial)", "y_dot": "0.0", "y_ddot": "0.0"}

    def setup(self):
        super().setup()
        self.t_on = switch_time(self.t_step)

    def next_time_event(self, t):
        """The step, a breakpoint of a variable-step run."""
        return float(self.t_on) if self.t_on > t else None


@register
class Sine(_Reference):
    """y = offset + amplitude sin(2 pi frequency t + phase), and its derivatives."""
    type_name = "sine"
    params = {"amplitude": Param(1.0, "amplitude"),
              "frequency": Param(1.0, "frequency", "Hz", min=0.0),
              "phase": Param(0.0, "phase", "rad"),
              "offset": Param(0.0, "offset")}

    def setup(self):
        super().setup()
        self.omega = 2.0 * np.pi * self.frequency
        self.a1 = self.amplitude * self.omega
        self.a2 = -self.amplitude * self.omega ** 2
        self.output_expr = {"y": "offset + amplitude * sin(omega * t + phase)",
                            "y_dot": "a1 * cos(omega * t + phase)",
                            "y_ddot": "a2 * sin(omega * t + phase)"}

    def max_rate(self) -> float:
        """Largest |dy/dt| (used by reference-feasibility checks)."""
        return float(np.max(np.abs(self.amplitude * self.omega)))


@register
class Ramp(_Reference):
    """y = initial + slope (t - t_start) for t >= t_start, initial before.

    y_dot = slope from t_start on (0 before), y_ddot = 0.
    """
    type_name = "ramp"
    params = {"slope": Param(1.0, "slope", "1/s"),
              "t_start": Param(0.0, "start time", "s", min=0.0),
              "initial": Param(0.0, "value before the start")}
    output_expr = {"y": "initial + slope * maximum(t - t_start, 0.0)",
                   "y_dot": "where(tk >= t_on, slope, 0.0)", "y_ddot": "0.0"}

    def setup(self):
        super().setup()
        self.t_on = switch_time(self.t_start)

    def next_time_event(self, t):
        """The start, a breakpoint of a variable-step run."""
        return float(self.t_on) if self.t_on > t else None

    def max_rate(self) -> float:
        return float(np.max(np.abs(self.slope)))


@register
class Staircase(_Reference):
    """Piecewise-constant reference: y = values[i] for times[i] <= t < times[i+1].

    y_dot = y_ddot = 0 (the jumps are impulses, not represented).
    """
    type_name = "staircase"
    params = {"times": Param((0.0,), "switching times, increasing, first one 0", "s",
                             kind="floats", min=0.0),
              "values": Param((0.0,), "value from each switching time on", kind="floats")}

    def setup(self):
        from ..core.errors import DiagramError
        if len(self.times) != len(self.values) or not self.times:
            raise DiagramError(f"block '{self.name}': times and values must have the same "
                               f"non-zero length, got {len(self.times)} and {len(self.values)}")
        if any(b <= a for a, b in zip(self.times, self.times[1:])):
            raise DiagramError(f"block '{self.name}': times must be strictly increasing")
        super().setup()
        # y = v0 + sum_i (v_i - v_{i-1}) [tk >= t_i], the mode held over a step
        self.output_expr = {"y": " + ".join(
            [repr(self.values[0])] + [f"where(tk >= {float(switch_time(tt))!r}, {b - a!r}, 0.0)" for tt, a, b
                                      in zip(self.times[1:], self.values, self.values[1:])]),
            "y_dot": "0.0", "y_ddot": "0.0"}

    def next_time_event(self, t):
        """The next switch, a breakpoint of a variable-step run."""
        later = [float(switch_time(tt)) for tt in self.times[1:] if switch_time(tt) > t]
        return later[0] if later else None


@register
class Clock(_Source):
    """y = t."""
    type_name = "clock"
    params = {}
    output_expr = {"y": "t"}


@register
class Noise(Block):
    """Seeded Gaussian noise, sampled every ``period`` s and held between samples.

    The whole sequence is drawn at the start of a run from the block's own
    generator (simulation seed and block name), so a run is reproducible and
    batch variants with their own seeds draw independent sequences.
    """
    type_name = "noise"
    params = {"mean": Param(0.0, "mean"),
              "std": Param(1.0, "standard deviation", min=0.0),
              "period": Param(0.1, "sample period", "s", min=0.0, open_min=True)}

    def setup(self):
        self.declare_output("y", feedthrough=False)
        self.declare_discrete_state((0,), self.period, names=("index",))
        self._draws = np.zeros(1)

    def initialize(self, context):
        n = int(np.floor(context.t_end / self.period + 1e-9)) + 2
        if context.lanes is None:
            self._draws = context.rng().standard_normal(n).tolist()
        else:
            self._draws = np.stack([context.rng(i).standard_normal(n)
                                    for i in range(context.lanes)], axis=1)

    def output(self, t, x, u):
        w = self.ops.lookup(self._draws, x[0])
        return (self.mean + self.std * w,)

    def update(self, t, x, u):
        return (x[0] + 1,)


#: The former class name (the YAML type was always ``noise``).
GaussianNoise = Noise

"""Nonlinear static and play-type blocks: quantizer, min/max, backlash."""
from __future__ import annotations

from ..core.model.block import Block, Param, register

__all__ = ["Quantizer", "MinMax", "Backlash"]


@register
class Quantizer(Block):
    """y = q round(u / q): u quantised to multiples of the interval q.

    Halves round away from zero (Simulink's Quantizer, MATLAB's ``round``):
    with q = 1, 2.5 -> 3 and -2.5 -> -3.
    """
    type_name = "quantizer"
    params = {"interval": Param(0.5, "quantisation interval q", min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")
        self.output_expr = {"y": "interval * sign(u) * floor(abs(u) / interval + 0.5)"}

    def kink(self, t, x, u):
        """A quantiser is a staircase: its slope is 0 (or undefined on a step)."""
        return f"is a quantiser (input {float(u[0]):.6g}): its slope is 0 between steps"


@register
class MinMax(Block):
    """y = the smallest (``function: min``) or largest (``max``) of the n inputs."""
    type_name = "min_max"
    ports_note = "inputs u1 ... un, one per n; output y"
    params = {"function": Param("min", "min or max", kind="str", choices=("min", "max")),
              "n": Param(2, "number of inputs", kind="int", min=1)}

    def setup(self):
        names = [f"u{i + 1}" for i in range(self.n)]
        for name in names:
            self.declare_input(name)
        self.declare_output("y")
        fn = "minimum" if self.function == "min" else "maximum"
        expr = names[0]
        for name in names[1:]:
            expr = f"{fn}({expr}, {name})"
        self.output_expr = {"y": expr}


@register
class Backlash(Block):
    """Backlash (play) of total width ``width``: y moves only when u pushes it.

    y follows u only once u has crossed the band [y - width/2, y + width/2].
    y[k] = clip(y[k-1], u[k] - width/2, u[k] + width/2), evaluated at every base
    step (or every ``period``) and held in between; y before the first step is
    ``initial``. Simulink's Backlash block does the same in continuous time.
    """
    type_name = "backlash"
    params = {"width": Param(1.0, "width of the dead band", min=0.0),
              "initial": Param(0.0, "output before the first step"),
              "period": Param(None, "sample period (default: base step dt)", "s",
                              min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")
        self.declare_discrete_state((self.initial,), self.period, names=("y",))
        self.half = 0.5 * self.width

    def output(self, t, x, u):
        return (self.ops.clip(x[0], u[0] - self.half, u[0] + self.half),)

    def update(self, t, x, u):
        return self.output(t, x, u)

    def kink(self, t, x, u):
        """Inside the band the output does not move (slope 0); on its edge it is undefined."""
        e = float(u[0]) - float(x[0])
        if abs(e) < self.half:
            return (f"is inside its backlash band (input {float(u[0]):.6g}, output "
                    f"{float(x[0]):.6g}): its slope there is 0")
        if abs(abs(e) - self.half) <= 1e-9 * max(1.0, self.half):
            return f"is on the edge of its backlash band (input {float(u[0]):.6g})"
        return None

"""A reference model: any set point as a smooth trajectory within rate and acceleration limits."""
from __future__ import annotations

import math

import numpy as np

from ..core.model.block import Block, Param, register

#: Share of ``accel_max`` the braking curve plans with. The inner velocity
#: loop lags its command; planning with 80 % leaves it the rest, so that the
#: limited model overshoots no more than the linear one would.
BRAKING_SHARE = 0.8


@register
class ReferenceModel(Block):
    """Second-order prefilter with rate and acceleration limits: y, y_dot, y_ddot.

    Without limits (``inf``) it is exactly y'' = wn^2 (u - y) - 2 zeta wn y',
    written as a velocity command ``v_c = wn/(2 zeta) (u - y)`` tracked with
    ``y'' = 2 zeta wn (v_c - y')``. With limits, ``|v_c| <= rate_max``,
    ``|y''| <= accel_max``, and far from the set point ``v_c`` follows a
    braking curve ``sqrt(2 a_b (|u - y| - a_b/(2 k^2)))`` (k = wn/(2 zeta),
    a_b = 0.8 accel_max) so that it stops in time; the curve meets the linear
    command with the same slope at ``|u - y| = a_b/k^2``. The model is
    therefore exactly linear while ``|u - y| <= 4 zeta^2 a_b/wn^2``,
    ``|v_c| <= rate_max`` and ``|y''| <= accel_max``. ``y'`` starts at 0
    and never leaves ``[-rate_max, rate_max]``.
    """
    type_name = "reference_model"
    params = {"wn": Param(1.0, "natural frequency", "rad/s", min=0.0, open_min=True),
              "zeta": Param(1.0, "damping ratio", min=0.0, open_min=True),
              "rate_max": Param(math.inf, "largest |y'|, in units of u per s (inf: no limit)",
                                min=0.0, open_min=True, allow_inf=True),
              "accel_max": Param(math.inf, "largest |y''|, in units of u per s^2 "
                                 "(inf: no limit)", min=0.0, open_min=True, allow_inf=True),
              "initial": Param(0.0, "y at t = 0 (y' starts at 0)")}

    def setup(self):
        self.declare_input("u", doc="set point")
        self.declare_output("y", doc="trajectory")
        self.declare_output("y_dot", doc="its rate")
        self.declare_output("y_ddot", doc="its acceleration")
        self.declare_continuous_state(("y", "y_dot"), (self.initial, 0.0))
        self.k = self.wn / (2.0 * self.zeta)  # set-point error -> velocity command
        self.g = 2.0 * self.zeta * self.wn    # velocity error -> acceleration
        a_b = BRAKING_SHARE * self.accel_max
        self.two_a_b = 2.0 * a_b
        self.e_lin = a_b / self.k ** 2        # inf without an acceleration limit
        self.half_e_lin = 0.5 * self.e_lin
        ae = "abs(u - y)"
        # without an acceleration limit inf * (finite - inf) = -inf: clipped to 0, never chosen
        brake = f"sqrt(maximum(two_a_b * ({ae} - half_e_lin), 0.0))"
        v_c = f"sign(u - y) * minimum(rate_max, where({ae} <= e_lin, k * {ae}, {brake}))"
        accel = f"clip(g * ({v_c} - y_dot), -accel_max, accel_max)"
        self.output_expr = {"y": "y", "y_dot": "y_dot", "y_ddot": accel}
        self.derivative_expr = {"y": "y_dot", "y_dot": accel}

    def max_rate(self) -> float:
        """Largest |y'| (inf without a rate limit); read by reference-feasibility checks."""
        return float(np.max(self.rate_max))

    def output(self, t, x, u):
        return x[0], x[1], self._accel(x[0], x[1], u[0])

    def derivatives(self, t, x, u):
        return x[1], self._accel(x[0], x[1], u[0])

"""The AUV diving plant, eqs (55)-(57) of the paper, in full nonlinear form."""
from __future__ import annotations

import numpy as np

from ..core.model.block import Block, Param, register
from ..core.errors import DiagramError
from . import plant_table as table


def _params() -> dict[str, Param]:
    out = {"coefficients": Param("printed", "named coefficient set: printed (the paper's, "
                                 "default), recomputed (from the paper's formulas), remus100",
                                 kind="str", choices=tuple(table.COEFFICIENT_SETS))}
    for p in table.PARAMETERS:
        doc = f"{p.description} (default {p.default:g}"
        doc += ", or from the coefficient set)" if p.kind == "coefficient" else ")"
        out[p.name] = Param(None if p.kind == "coefficient" else p.default, doc, p.unit)
    return out


@register
class AUVPlant(Block):
    """Vertical-plane AUV: states z (m, down), theta (rad, nose-up), q (rad/s).

    Inputs ``delta`` (stern plane, rad; positive dives) and ``d_q``
    (disturbance moment, N m). Outputs ``z``, ``theta``, ``q`` and ``zdot``.
    Parameters not given take the values of the ``coefficients`` set.
    """
    type_name = "auv_plant"
    params = _params()

    def setup(self):
        values = table.defaults(self.coefficients)
        for p in table.PARAMETERS:
            if getattr(self, p.name) is None:
                setattr(self, p.name, values[p.name])
            self.param_values[p.name] = getattr(self, p.name)
        if np.any(np.asarray(self.u0) <= 0):
            raise DiagramError(f"block '{self.name}': u0 must be > 0 (the model assumes "
                               f"forward motion), got {self.u0}")
        m = self.k_Iy * self.I_y - self.k_Mqdot * self.C_Mqdot
        if np.any(np.asarray(m) <= 0):
            raise DiagramError(f"block '{self.name}': the pitch inertia k_Iy*I_y - "
                               f"k_Mqdot*C_Mqdot must be > 0, got {m}")
        # q' = a sin(theta) + b q + c delta + e d_q
        self.a = self.k_B * self.B_zCB / m
        self.b = self.k_Mq * self.C_Mq * self.u0 / m
        self.c = self.k_Mds * self.C_Mds * self.u0 ** 2 / m
        self.e = 1.0 / m
        for name, unit, doc in table.INPUTS:
            self.declare_input(name, unit, doc)
        for name, unit, doc in table.OUTPUTS:
            self.declare_output(name, unit, doc, feedthrough=False)
        self.declare_continuous_state([s[0] for s in table.STATES],
                                      (self.z0, self.theta0, self.q0))
        zdot = "-u0 * sin(theta)"
        self.output_expr = {"z": "z", "theta": "theta", "q": "q", "zdot": zdot}
        self.derivative_expr = {"z": zdot, "theta": "q",
                                "q": "a * sin(theta) + b * q + c * delta + e * d_q"}

    def jacobian(self, t, x, u):
        theta = float(x[1])
        ct = np.cos(theta)
        A = np.array([[0.0, -self.u0 * ct, 0.0],
                      [0.0, 0.0, 1.0],
                      [0.0, self.a * ct, self.b]])
        B = np.array([[0.0, 0.0], [0.0, 0.0], [self.c, self.e]])
        C = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0],
                      [0.0, -self.u0 * ct, 0.0]])
        return A, B, C, np.zeros((4, 2))

    def max_depth_rate(self) -> float:
        """|dz/dt| <= u0 whatever the controller does."""
        return float(np.max(self.u0))

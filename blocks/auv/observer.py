"""A depth observer: the noisy depth measurement fused with the kinematic rate -u0 sin(theta)."""
from __future__ import annotations

import numpy as np

from ..core.model.block import Block, Param, register


def kalman_gain(q, r, period):
    """Steady-state gain L of the continuous Kalman filter for z' = -u0 sin(theta) + w.

    ``w`` is white with spectral density ``q`` (m^2/s); each depth sample has
    variance ``r`` (m^2) and is held for ``period`` s, which is measurement
    noise of spectral density ``r * period``. The Riccati equation
    ``0 = q - P^2 / (r period)`` gives ``P = sqrt(q r period)`` and
    ``L = P / (r period) = sqrt(q / (r period))``.
    """
    return np.sqrt(q / (r * period))


@register
class DepthObserver(Block):
    """Depth estimate from a noisy depth measurement and the pitch: z_hat' = -u0 sin(theta) + L (z_meas - z_hat).

    A continuous first-order observer (integrated with the diagram's solver,
    so it predicts between the sensor's samples). ``method: complementary``
    takes L = 1/tau: the measurement is low-passed with time constant ``tau``
    and the kinematic rate fills in above it, without the lag of a plain
    low-pass filter. ``method: kalman`` takes the steady-state Kalman gain
    L = sqrt(q / (r period)) for depth samples of variance ``r`` held for
    ``period`` s and rate noise of spectral density ``q``. ``z_dot_hat`` is
    the kinematic rate -u0 sin(theta), which carries no measurement noise.
    """
    type_name = "depth_observer"
    params = {"method": Param("complementary", "complementary (gain 1/tau) or kalman "
                              "(steady-state gain from r, q and period)", kind="str",
                              choices=("complementary", "kalman")),
              "u0": Param(1.5, "forward speed (as the plant's)", "m/s", min=0.0,
                          open_min=True),
              "tau": Param(1.0, "complementary: time constant of the measurement's low pass",
                           "s", min=0.0, open_min=True),
              "r": Param(0.01, "kalman: variance of one depth sample", "m^2", min=0.0,
                         open_min=True),
              "q": Param(0.001, "kalman: spectral density of the rate-model noise", "m^2/s",
                         min=0.0, open_min=True),
              "period": Param(0.1, "kalman: the depth sensor's sample period", "s", min=0.0,
                              open_min=True),
              "initial": Param(0.0, "z_hat at t = 0", "m")}

    def setup(self):
        self.declare_input("z_meas", "m", "measured depth (noisy, positive down)")
        self.declare_input("theta", "rad", "pitch (positive nose-up)")
        self.declare_output("z_hat", "m", "estimated depth")
        self.declare_output("z_dot_hat", "m/s", "estimated depth rate (kinematic)")
        self.declare_continuous_state(("z_hat",), (self.initial,))
        self.gain = (kalman_gain(self.q, self.r, self.period) if self.method == "kalman"
                     else 1.0 / self.tau)
        self.output_expr = {"z_hat": "z_hat", "z_dot_hat": "-u0 * sin(theta)"}
        self.derivative_expr = {"z_hat": "-u0 * sin(theta) + gain * (z_meas - z_hat)"}


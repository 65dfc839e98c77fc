"""Performance measures of a dive: what is AUV-specific, and the generic ones again.

The generic single-run measures (``ise``, ``settling_time``, ...) and their
registration for ``outputs.metrics`` are :mod:`blocks.batch.run_metrics`;
they are imported here too, for the AUV's scripts. This module adds the
dive's tracking error, the physical bounds of a depth step, the staircase's
segments, and what the sweeps measure in an AUV diagram. The tracking error
of the paper's eqs (58)-(59) is ``e = z_d - z`` (:func:`tracking_error`).

Lower bounds for a depth step of height ``h`` from rest (:func:`step_bounds`):
the depth rate is ``|z'| = u0 |sin(theta)| <= u0``, so ``|e(t)| >= |h| - u0 t``
for ``t <= |h|/u0`` whatever the controller does, and

* ISE  >= int_0^{h/u0} (h - u0 t)^2 dt   = |h|^3 / (3 u0),
* IAE  >= int_0^{h/u0} (h - u0 t) dt     = h^2 / (2 u0),
* ITAE >= int_0^{h/u0} t (h - u0 t) dt   = |h|^3 / (6 u0^2).
"""
from __future__ import annotations

import numpy as np

from ..batch.run_metrics import (control_energy, iae, ise, itae, max_abs, overshoot,
                                 rise_time, settling_time, total_variation)

__all__ = ["tracking_error", "ise", "iae", "itae", "overshoot", "settling_time", "rise_time",
           "max_abs", "control_energy", "total_variation", "step_bounds", "segments"]


def tracking_error(z_d, z) -> np.ndarray:
    """The tracking error of eqs (58)-(59).

    Parameters
    ----------
    z_d, z : array_like
        Desired and actual depth in m (positive down), sampled together.

    Returns
    -------
    numpy.ndarray
        ``e = z_d - z`` (positive when the vehicle is too shallow).
    """
    return np.asarray(z_d, dtype=float) - np.asarray(z, dtype=float)


def step_bounds(h, u0) -> dict:
    """Physical lower bounds of the error integrals for a depth step from rest.

    Parameters
    ----------
    h : float
        Step height in m (either sign).
    u0 : float
        Forward speed in m/s: ``|z'| <= u0``.

    Returns
    -------
    dict
        ``ISE`` = ``|h|^3/(3 u0)``, ``IAE`` = ``h^2/(2 u0)`` and ``ITAE`` =
        ``|h|^3/(6 u0^2)``: no controller can do better, because the error
        can fall at most at ``u0`` (see the module docstring). For 2 m at
        1.5 m/s: 1.78, 1.33, 0.593; for 5 m: 27.8, 8.33, 9.26.
    """
    h = abs(float(h))
    u0 = float(u0)
    if not u0 > 0:
        raise ValueError(f"u0 must be > 0, got {u0}")
    return {"ISE": h ** 3 / (3.0 * u0), "IAE": h ** 2 / (2.0 * u0),
            "ITAE": h ** 3 / (6.0 * u0 ** 2)}


def segments(t, ref) -> list[tuple[int, int]]:
    """Index ranges on which a piecewise-constant reference is constant.

    Parameters
    ----------
    t : array_like
        Sample times.
    ref : array_like
        The reference at ``t``.

    Returns
    -------
    list of (start, stop)
        Half-open index ranges ``[start, stop)`` covering all samples, a new
        one starting at every sample where ``ref`` changes.
    """
    t, ref = np.asarray(t, dtype=float), np.asarray(ref, dtype=float)
    if t.ndim != 1 or ref.shape != t.shape:
        raise ValueError(f"t and the reference must be 1-D arrays of one length, got shapes "
                         f"{t.shape} and {ref.shape}")
    if ref.size == 0:
        return []
    starts = [0] + [int(i) + 1 for i in np.flatnonzero(np.diff(ref) != 0.0)]
    return list(zip(starts, starts[1:] + [int(ref.size)]))


def _register_sweeps() -> None:
    """Tell the sweeps what to measure in an AUV diagram: the plant's depth ``z`` (down),
    its stern plane ``delta``, a controller's set point ``z_d``."""
    from ..batch import signals
    signals.PLANTS["auv_plant"] = ("z", "delta")
    signals.REFERENCE_INPUTS.append("z_d")
    signals.DOWNWARD_OUTPUTS.add("z")


_register_sweeps()

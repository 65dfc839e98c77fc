"""Performance measures of a dive: small functions of ``(t, signal)``.

The computations are those of :mod:`blocks.batch.measures` (one value per
lane of a batch); these are their one-run forms, which check the shapes.

All integrals use the trapezoidal rule on the logged samples, except
:func:`control_energy`, whose default treats the signal as zero-order held
(as the stern-plane command of a sampled controller is). The tracking error
of the paper's eqs (58)-(59) is ``e = z_d - z`` (:func:`tracking_error`).

Lower bounds for a depth step of height ``h`` from rest (:func:`step_bounds`):
the depth rate is ``|z'| = u0 |sin(theta)| <= u0``, so ``|e(t)| >= |h| - u0 t``
for ``t <= |h|/u0`` whatever the controller does, and

* ISE  >= int_0^{h/u0} (h - u0 t)^2 dt   = |h|^3 / (3 u0),
* IAE  >= int_0^{h/u0} (h - u0 t) dt     = h^2 / (2 u0),
* ITAE >= int_0^{h/u0} t (h - u0 t) dt   = |h|^3 / (6 u0^2).
"""
from __future__ import annotations

import math

import numpy as np

from ..batch import measures as _lanes

__all__ = ["tracking_error", "ise", "iae", "itae", "overshoot", "settling_time",
           "max_abs", "control_energy", "total_variation", "step_bounds", "segments"]


def _arrays(t, x):
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or x.shape != t.shape:
        raise ValueError(f"t and the signal must be 1-D arrays of one length, got shapes "
                         f"{t.shape} and {x.shape}")
    return t, x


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


def ise(t, e) -> float:
    """Integral of the squared error, eq (58).

    Parameters
    ----------
    t : array_like
        Sample times in s, increasing.
    e : array_like
        Error samples at ``t``.

    Returns
    -------
    float
        ``int e^2 dt`` (trapezoidal rule), in the error's unit squared times s.
    """
    t, e = _arrays(t, e)
    return _lanes.ise(t, e)


def iae(t, e) -> float:
    """Integral of the absolute error, eq (59).

    Parameters
    ----------
    t : array_like
        Sample times in s, increasing.
    e : array_like
        Error samples at ``t``.

    Returns
    -------
    float
        ``int |e| dt`` (trapezoidal rule).
    """
    t, e = _arrays(t, e)
    return _lanes.iae(t, e)


def itae(t, e) -> float:
    """Integral of time times the absolute error.

    Parameters
    ----------
    t : array_like
        Sample times in s, increasing (the weight is ``t`` itself, so start
        the run at t = 0).
    e : array_like
        Error samples at ``t``.

    Returns
    -------
    float
        ``int t |e| dt`` (trapezoidal rule).
    """
    t, e = _arrays(t, e)
    return _lanes.itae(t, e)


def overshoot(t, y, target, y0=None) -> float:
    """Overshoot of a step response, in percent of the step.

    Parameters
    ----------
    t : array_like
        Sample times (only their number is used).
    y : array_like
        The response.
    target : float
        The value the step goes to.
    y0 : float, optional
        Where the step starts; ``y[0]`` by default.

    Returns
    -------
    float
        ``100 * max(0, max over samples of (y - target) * sign(target - y0)) /
        |target - y0|``: how far the response goes beyond the target in the
        direction of the step; 0 if it never does. NaN for a step of zero
        height.
    """
    t, y = _arrays(t, y)
    if y.size == 0:
        return math.nan
    return _lanes.overshoot(t, y, target, y0)


def settling_time(t, y, target, y0=None, band=0.02) -> float:
    """Time from ``t[0]`` until ``y`` stays within ``band`` of the step around the target.

    Parameters
    ----------
    t : array_like
        Sample times in s, increasing.
    y : array_like
        The response.
    target : float
        The value the step goes to.
    y0 : float, optional
        Where the step starts; ``y[0]`` by default.
    band : float
        Half-width of the tolerance band as a fraction of the step height
        ``|target - y0|`` (0.02: the 2 % settling time).

    Returns
    -------
    float
        ``T - t[0]``, where ``T`` is the last time ``|y - target|`` crosses
        ``band * |target - y0|`` (linearly interpolated between samples);
        0 if the response is always within the band; NaN if it is outside
        the band at the last sample (not settled) or the step has zero height.
    """
    t, y = _arrays(t, y)
    if y.size == 0:
        return math.nan
    return _lanes.settling_time(t, y, target, y0, band)


def max_abs(t, u) -> float:
    """Largest magnitude of a signal.

    Parameters
    ----------
    t : array_like
        Sample times (only checked for shape).
    u : array_like
        The signal, e.g. the stern-plane angle in rad.

    Returns
    -------
    float
        ``max |u|``.
    """
    t, u = _arrays(t, u)
    return _lanes.max_abs(t, u)


def control_energy(t, u, hold=True) -> float:
    """Control energy ``int u^2 dt``.

    Parameters
    ----------
    t : array_like
        Sample times in s, increasing.
    u : array_like
        The control signal at ``t`` (e.g. the stern plane in rad).
    hold : bool
        True (default): ``u`` is zero-order held from each sample to the
        next (left rectangles, exact for a sampled controller logged at its
        sample hits); False: trapezoidal rule.

    Returns
    -------
    float
        ``int u^2 dt`` in rad^2 s for a stern-plane angle.
    """
    t, u = _arrays(t, u)
    return _lanes.control_energy(t, u, hold)


def total_variation(t, u) -> float:
    """Chattering measure: the total variation of a signal.

    Parameters
    ----------
    t : array_like
        Sample times (only checked for shape).
    u : array_like
        The signal, e.g. the stern-plane angle in rad, logged at least as
        often as it changes (at every sample hit of a discrete controller).

    Returns
    -------
    float
        ``sum_k |u[k+1] - u[k]|`` (rad for a stern-plane angle). A monotone
        move from a to b gives ``|b - a|``; every extra reversal adds to it.
    """
    t, u = _arrays(t, u)
    return _lanes.total_variation(t, u)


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
    t, ref = _arrays(t, ref)
    if ref.size == 0:
        return []
    starts = [0] + [int(i) + 1 for i in np.flatnonzero(np.diff(ref) != 0.0)]
    return list(zip(starts, starts[1:] + [int(ref.size)]))


def _register_sweeps() -> None:
    """Tell the sweeps what to measure in an AUV diagram: the plant's depth ``z`` (down),
    its stern plane ``delta``, a controller's set point ``z_d``; name the control's metrics
    for ``delta`` (the sweep CSV's ``max_abs_delta``, ``tv_delta``)."""
    from ..batch import signals, sweep_metrics
    signals.PLANTS["auv_plant"] = ("z", "delta")
    signals.REFERENCE_INPUTS.append("z_d")
    signals.DOWNWARD_OUTPUTS.add("z")
    sweep_metrics.rename("max_abs", "max_abs_delta")
    sweep_metrics.rename("total_variation", "tv_delta")


def _register() -> None:
    """Offer these measures to ``outputs.metrics`` of any diagram."""
    from ..core.analysis.metric_table import register_metric

    def err(y, r):
        return np.asarray(y, float) if r is None else tracking_error(r, y)

    def target(r):
        return float(np.asarray(r, float)[-1])

    register_metric("ise", lambda t, y, r: ise(t, err(y, r)), "optional",
                    "integral of (reference - signal)^2, or of signal^2 without a reference")
    register_metric("iae", lambda t, y, r: iae(t, err(y, r)), "optional",
                    "integral of |reference - signal|, or of |signal|")
    register_metric("itae", lambda t, y, r: itae(t, err(y, r)), "optional",
                    "integral of t |reference - signal|, or of t |signal|")
    register_metric("overshoot", lambda t, y, r: overshoot(t, y, target(r)), "required",
                    "percent beyond the final reference, of the step from the first sample")
    register_metric("settling_time", lambda t, y, r: settling_time(t, y, target(r)),
                    "required", "2 % settling time to the final reference (NaN if not settled)")
    register_metric("max_abs", lambda t, y, r: max_abs(t, y), "none", "largest |signal|")
    register_metric("total_variation", lambda t, y, r: total_variation(t, y), "none",
                    "sum of |steps| of the signal")
    register_metric("control_energy", lambda t, y, r: control_energy(t, y), "none",
                    "integral of signal^2, zero-order held")


_register()
_register_sweeps()

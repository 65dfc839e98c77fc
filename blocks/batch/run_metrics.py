"""Single-run measures of a signal, and their registration for ``outputs.metrics``.

These are the one-run forms of :mod:`blocks.batch.measures` (one value per
lane of a batch), which check the shapes. They know nothing of what a signal
is: any diagram gets them. All integrals use the trapezoidal rule on the
logged samples, except :func:`control_energy`, whose default treats the
signal as zero-order held (as a sampled controller's command is).

Step measures (``overshoot``, ``settling_time``, ``rise_time``) go from the
first sample to the final reference. ``settling_time`` is measured from the
step: the reference's last change before the response settles (``t[0]`` for
a step at the start). ``overshoot`` is in percent of the step.
"""
from __future__ import annotations

import math

import numpy as np

from . import measures as _m

__all__ = ["ise", "iae", "itae", "overshoot", "settling_time", "rise_time", "max_abs",
           "control_energy", "total_variation", "register_all"]


def _arrays(t, x):
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or x.shape != t.shape:
        raise ValueError(f"t and the signal must be 1-D arrays of one length, got shapes "
                         f"{t.shape} and {x.shape}")
    return t, x


def _step_arrays(t, y, r):
    """``t``, the response ``y`` and the optional reference ``r`` as checked arrays."""
    t, y = _arrays(t, y)
    return t, y, None if r is None else _arrays(t, r)[1]


def _checked(measure, doc: str):
    """``measure(t, x)`` of :mod:`blocks.batch.measures`, its arguments checked as 1-D
    arrays of one length (``t``: sample times in s, increasing; ``x``: the samples)."""
    def checked(t, x) -> float:
        t, x = _arrays(t, x)
        return measure(t, x)
    checked.__name__ = checked.__qualname__ = measure.__name__
    checked.__doc__ = doc
    return checked


ise = _checked(_m.ise, "Integral of the squared error ``int e^2 dt`` (trapezoidal rule), "
               "in the error's unit squared times s.")
iae = _checked(_m.iae, "Integral of the absolute error ``int |e| dt`` (trapezoidal rule).")
itae = _checked(_m.itae, "Integral of time times the absolute error ``int t |e| dt`` "
                "(trapezoidal rule; the weight is ``t`` itself, so start the run at t = 0).")
max_abs = _checked(_m.max_abs, "Largest magnitude ``max |u|`` of a signal "
                   "(``t`` only checked for shape).")
total_variation = _checked(
    _m.total_variation, "Chattering measure: ``sum_k |u[k+1] - u[k]|``, in the signal's unit "
    "(log the signal at least as often as it changes). A monotone move from a to b gives "
    "``|b - a|``; every extra reversal adds to it.")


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
    return _m.overshoot(t, y, target, y0)


def settling_time(t, y, target, y0=None, band=0.02, r=None) -> float:
    """Time from the step until ``y`` stays within ``band`` of the step around the target.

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
    r : array_like, optional
        The reference at ``t``: the step is at its last change before ``y``
        settles. Without it the step is at ``t[0]``.

    Returns
    -------
    float
        ``T - t_step``, where ``T`` is the last time ``|y - target|`` crosses
        ``band * |target - y0|`` (linearly interpolated between samples): a
        step at 0.5 s that settles at 2.19 s gives 1.69 s. 0 if the response
        is always within the band; NaN if it is outside the band at the last
        sample (not settled) or the step has zero height.
    """
    t, y, r = _step_arrays(t, y, r)
    return math.nan if y.size == 0 else _m.settling_time(t, y, target, y0, band, r)


def rise_time(t, y, target, y0=None, r=None) -> float:
    """The 10 %-90 % rise time of a step response.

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
    r : array_like, optional
        The reference at ``t``: crossings count from its last change before
        ``y`` reaches 90 % (the step); without it from ``t[0]``.

    Returns
    -------
    float
        Time from ``y`` first reaching 10 % of the step after the step to it
        first reaching 90 % (interpolated between samples); the same for a
        later step. NaN if it never reaches 90 % or the step has zero height.
    """
    t, y, r = _step_arrays(t, y, r)
    return math.nan if y.size == 0 else _m.rise_time(t, y, target, y0, r=r)


def control_energy(t, u, hold=True) -> float:
    """Control energy ``int u^2 dt``.

    Parameters
    ----------
    t : array_like
        Sample times in s, increasing.
    u : array_like
        The control signal at ``t`` .
    hold : bool
        True (default): ``u`` is zero-order held from each sample to the
        next (left rectangles, exact for a sampled controller logged at its
        sample hits); False: trapezoidal rule.

    Returns
    -------
    float
        ``int u^2 dt``, in the signal's unit squared times s.
    """
    t, u = _arrays(t, u)
    return _m.control_energy(t, u, hold)


def _error(y, r):
    return np.asarray(y, float) if r is None else np.asarray(r, float) - np.asarray(y, float)


def _target(r):
    return float(np.asarray(r, float)[-1])


def register_all() -> None:
    """Offer these measures to ``outputs.metrics`` of any diagram (with their units)."""
    from ..core.analysis.metric_table import register_metric
    reg = register_metric
    reg("ise", lambda t, y, r: ise(t, _error(y, r)), "optional",
        "integral of (reference - signal)^2, or of signal^2 without a reference", "Y^2 s")
    reg("iae", lambda t, y, r: iae(t, _error(y, r)), "optional",
        "integral of |reference - signal|, or of |signal|", "Y s")
    reg("itae", lambda t, y, r: itae(t, _error(y, r)), "optional",
        "integral of t |reference - signal|, or of t |signal|", "Y s^2")
    reg("overshoot", lambda t, y, r: overshoot(t, y, _target(r)), "required",
        "percent beyond the final reference, of the step from the first sample", "%")
    reg("settling_time", lambda t, y, r: settling_time(t, y, _target(r), r=r), "required",
        "2 % settling time to the final reference, from the step (NaN if not settled)", "s")
    reg("rise_time", lambda t, y, r: rise_time(t, y, _target(r), r=r), "required",
        "10 %-90 % rise time of the step to the final reference", "s")
    reg("max_abs", lambda t, y, r: max_abs(t, y), "none", "largest |signal|", "Y")
    reg("total_variation", lambda t, y, r: total_variation(t, y), "none",
        "sum of |steps| of the signal", "Y")
    reg("control_energy", lambda t, y, r: control_energy(t, y), "none",
        "integral of signal^2, zero-order held", "Y^2 s")


register_all()

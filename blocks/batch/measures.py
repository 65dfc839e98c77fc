"""Performance measures of many runs at once: functions of ``(t, x)`` along the last axis.

``x`` is ``(T,)`` for one run or ``(N, T)`` for N lanes of a batch; every
function returns one value per lane (a float for 1-D input, an ``(N,)``
array otherwise). Integrals use the trapezoidal rule on the samples, except
:func:`control_energy`, which holds each sample to the next (a sampled
control). Nothing here knows what the signals are: a block library's
single-run metrics give them their meaning.
"""
from __future__ import annotations

import numpy as np

__all__ = ["trapezoid", "ise", "iae", "itae", "rms", "overshoot", "settling_time",
           "max_abs", "control_energy", "total_variation", "window"]


def _out(value, x):
    return float(value) if np.ndim(x) == 1 else np.asarray(value, dtype=float)


def trapezoid(t, y):
    """``int y dt`` along the last axis (trapezoidal rule; 0 for fewer than 2 samples)."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    if t.size < 2:
        return _out(np.zeros(y.shape[:-1]), y)
    return _out(np.sum(0.5 * np.diff(t) * (y[..., 1:] + y[..., :-1]), axis=-1), y)


def ise(t, e):
    """``int e^2 dt``."""
    e = np.asarray(e, dtype=float)
    return trapezoid(t, e * e)


def iae(t, e):
    """``int |e| dt``."""
    return trapezoid(t, np.abs(np.asarray(e, dtype=float)))


def itae(t, e):
    """``int t |e| dt`` (the weight is ``t`` itself: start the run at t = 0)."""
    t = np.asarray(t, dtype=float)
    return trapezoid(t, t * np.abs(np.asarray(e, dtype=float)))


def rms(t, e):
    """Root mean square over the time span, ``sqrt(int e^2 dt / (t[-1] - t[0]))``;
    ``|e[0]|`` for a single sample."""
    t, e = np.asarray(t, dtype=float), np.asarray(e, dtype=float)
    if t.size < 2 or t[-1] == t[0]:
        return _out(np.abs(e[..., 0]), e)
    with np.errstate(invalid="ignore"):
        return _out(np.sqrt(np.asarray(ise(t, e)) / (t[-1] - t[0])), e)


def overshoot(t, y, target, y0=None):
    """Percent of the step from ``y0`` (default ``y[..., 0]``) to ``target`` by which ``y``
    goes beyond the target in the step's direction; 0 if never; NaN for a zero step."""
    y = np.asarray(y, dtype=float)
    target = np.asarray(target, dtype=float)
    y0 = y[..., 0] if y0 is None else np.asarray(y0, dtype=float)
    h = target - y0
    with np.errstate(invalid="ignore", divide="ignore"):
        beyond = (y - target[..., None]) * np.sign(h)[..., None]
        value = 100.0 * np.maximum(0.0, beyond.max(axis=-1)) / np.abs(h)
    return _out(np.where(h == 0.0, np.nan, value), y)


def settling_time(t, y, target, y0=None, band=0.02):
    """Time from ``t[0]`` until ``y`` stays within ``band * |target - y0|`` of ``target``.

    The last crossing is interpolated linearly between samples; 0 if always
    within the band; NaN if outside it at the last sample or for a zero step.
    """
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    target = np.asarray(target, dtype=float)
    y0 = y[..., 0] if y0 is None else np.asarray(y0, dtype=float)
    tol = band * np.abs(target - y0)
    dev = np.abs(y - target[..., None]) - tol[..., None]   # > 0 outside the band
    outside = dev > 0.0
    n = y.shape[-1]
    # index of the last sample outside (-1: none)
    last = np.where(outside.any(axis=-1), n - 1 - np.argmax(outside[..., ::-1], axis=-1), -1)
    i = np.clip(last, 0, max(n - 2, 0))
    d0 = np.take_along_axis(dev, i[..., None], axis=-1)[..., 0]
    d1 = np.take_along_axis(dev, np.minimum(i + 1, n - 1)[..., None], axis=-1)[..., 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = d0 / (d0 - d1)
        ts = t[i] + frac * (t[np.minimum(i + 1, n - 1)] - t[i]) - t[0]
    value = np.where(last < 0, 0.0, ts)
    value = np.where((tol == 0.0) | (last == n - 1), np.nan, value)
    return _out(value, y)


def max_abs(t, u):
    """``max |u|`` (0 for no samples)."""
    u = np.asarray(u, dtype=float)
    if u.shape[-1] == 0:
        return _out(np.zeros(u.shape[:-1]), u)
    return _out(np.max(np.abs(u), axis=-1), u)


def control_energy(t, u, hold=True):
    """``int u^2 dt``: zero-order held samples (left rectangles) or, ``hold=False``,
    the trapezoidal rule."""
    t, u = np.asarray(t, dtype=float), np.asarray(u, dtype=float)
    if not hold:
        return trapezoid(t, u * u)
    if t.size < 2:
        return _out(np.zeros(u.shape[:-1]), u)
    return _out(np.sum(np.diff(t) * u[..., :-1] ** 2, axis=-1), u)


def total_variation(t, u):
    """``sum_k |u[k+1] - u[k]|``: the chattering measure."""
    u = np.asarray(u, dtype=float)
    return _out(np.sum(np.abs(np.diff(u, axis=-1)), axis=-1), u)


def window(t, t0=None, t1=None) -> slice:
    """The samples of ``t`` in ``[t0, t1]``; a negative ``t0`` or ``t1`` counts back
    from the last sample (``t0 = -20``: the last 20 s)."""
    t = np.asarray(t, dtype=float)
    end = float(t[-1]) if t.size else 0.0
    tol = 1e-9 * max(1.0, abs(end))
    lo = -np.inf if t0 is None else (end + t0 if t0 < 0 else t0)
    hi = np.inf if t1 is None else (end + t1 if t1 < 0 else t1)
    a = int(np.searchsorted(t, lo - tol, side="left"))
    b = int(np.searchsorted(t, hi + tol, side="right"))
    return slice(a, b)

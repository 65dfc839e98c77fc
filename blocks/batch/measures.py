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

__all__ = ["trapezoid", "ise", "iae", "itae", "rms", "overshoot", "step_time", "settling_time",
           "rise_time", "max_abs", "control_energy", "total_variation", "window"]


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


def step_time(t, r, until=None):
    """The time of the step: the last sample at which the reference ``r`` changed.

    Only changes at or before ``until`` (one time, or one per lane) count;
    ``t[0]`` if ``r`` never changed (a step at the start). For a step at
    0.5 s logged at 0.5 s this is 0.5.
    """
    t, r = np.asarray(t, dtype=float), np.asarray(r, dtype=float)
    if t.size < 2:
        return _out(np.full(r.shape[:-1], t[0] if t.size else np.nan), r)
    changed = np.diff(r, axis=-1) != 0.0                    # change at t[1:]
    if until is not None:
        until = np.asarray(until, dtype=float)
        tol = 1e-9 * max(1.0, float(np.abs(t).max()))
        changed = changed & (t[1:] <= np.nan_to_num(until, nan=np.inf)[..., None] + tol)
    n = changed.shape[-1]
    last = n - 1 - np.argmax(changed[..., ::-1], axis=-1)
    return _out(np.where(changed.any(axis=-1), t[1:][last], t[0]), r)


def _settle_instant(t, y, target, y0, band):
    """The absolute time ``y`` enters the band for good (NaN: never or zero step;
    -inf: always inside)."""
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
        ts = t[i] + frac * (t[np.minimum(i + 1, n - 1)] - t[i])
    value = np.where(last < 0, -np.inf, ts)
    return np.where((tol == 0.0) | (last == n - 1), np.nan, value)


def settling_time(t, y, target, y0=None, band=0.02, r=None):
    """Time from the step until ``y`` stays within ``band * |target - y0|`` of ``target``.

    The step is at ``t[0]``, or, given the reference ``r``, at its last
    change before ``y`` settles (:func:`step_time`): a step at 0.5 s that
    settles at 2.19 s gives 1.69 s. The last crossing is interpolated
    linearly between samples; 0 if always within the band; NaN if outside
    it at the last sample or for a zero step.
    """
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    target = np.asarray(target, dtype=float)
    y0 = y[..., 0] if y0 is None else np.asarray(y0, dtype=float)
    instant = _settle_instant(t, y, target, y0, band)
    if r is None:
        start = t[0]
    else:
        start = np.asarray(step_time(t, r, np.where(np.isinf(instant), t[0], instant)))
    with np.errstate(invalid="ignore"):
        value = np.where(np.isinf(instant), 0.0, np.maximum(instant - start, 0.0))
    return _out(value, y)


def _first_reach(t, y, level, after):
    """The first time after ``after`` that ``y`` reaches ``level`` (interpolated; NaN: never)."""
    reached = (y >= level[..., None]) & (t >= after[..., None])
    n = y.shape[-1]
    k = np.argmax(reached, axis=-1)
    prev = np.maximum(k - 1, 0)
    y1 = np.take_along_axis(y, k[..., None], axis=-1)[..., 0]
    y0 = np.take_along_axis(y, prev[..., None], axis=-1)[..., 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = np.where((k > 0) & (t[prev] >= after) & (y1 != y0), (level - y0) / (y1 - y0), 1.0)
        value = t[prev] + np.clip(frac, 0.0, 1.0) * (t[k] - t[prev])
    return np.where(reached.any(axis=-1) & (n > 0), value, np.nan)


def rise_time(t, y, target, y0=None, limits=(0.1, 0.9), r=None):
    """The 10 %-90 % rise time: from ``y`` first reaching 10 % of the step to 90 %.

    The step goes from ``y0`` (default ``y[..., 0]``) to ``target``; the
    crossings are searched from the step on (``t[0]``, or given the reference
    ``r``, its last change before the 90 % crossing) and interpolated between
    samples. It is a difference of times, so a later step gives the same
    value. NaN for a zero step or if ``y`` never reaches 90 %.
    """
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    target = np.asarray(target, dtype=float)
    y0 = y[..., 0] if y0 is None else np.asarray(y0, dtype=float)
    h = target - y0
    sign = np.where(h < 0, -1.0, 1.0)
    x = (y - y0[..., None]) * sign[..., None]                # the step made upward
    size = np.abs(h)
    start = np.full(size.shape, t[0]) if t.size else np.full(size.shape, np.nan)
    if r is not None:
        hi0 = _first_reach(t, x, limits[1] * size, start)
        start = np.asarray(step_time(t, r, np.where(np.isnan(hi0), t[-1], hi0)), dtype=float)
        start = np.broadcast_to(start, size.shape)
    lo = _first_reach(t, x, limits[0] * size, start)
    hi = _first_reach(t, x, limits[1] * size, start)
    return _out(np.where(size == 0.0, np.nan, hi - lo), y)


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

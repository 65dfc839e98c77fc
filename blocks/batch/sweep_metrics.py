"""The metrics of a sweep, one value per variant, by :mod:`blocks.batch.measures`.

With ``y`` the output, ``r`` the reference and ``u`` the control (see
:func:`~blocks.batch.signals.metric_signals`), for each variant:

* ``ise``, ``iae``: of the tracking error ``e = r - y``;
* ``overshoot``: percent of the step from ``y[0]`` to the final reference
  ``r[-1]`` (NaN for a step of zero height);
* ``settling_time``: the 2 % settling time to ``r[-1]`` (NaN if not settled
  at the last sample);
* ``max_abs``: ``max |u|``;  ``total_variation``: the total variation of ``u``.

A block library may give a metric its own name in the sweeps' results and
files (:func:`rename`, e.g. for what its control is). All are computed on the
logged samples (every ``log_every``-th step) by the functions of
:mod:`blocks.batch.measures`, which a library's single-run metrics may also
use, so a sweep's numbers are those of the same functions applied to a
single run's CSV.
"""
from __future__ import annotations

import numpy as np

from . import measures as _m

#: (metric, unit) of every metric, in CSV column order; Y is the output's unit, U the control's.
GENERIC: tuple[tuple[str, str], ...] = (
    ("ise", "Y^2 s"), ("iae", "Y s"), ("overshoot", "%"),
    ("settling_time", "s"), ("max_abs", "U"), ("total_variation", "U"))
#: metric -> its name in results and files (itself unless a library renamed it)
NAME = {metric: metric for metric, _ in GENERIC}
#: (name, unit) of every metric as named, in CSV column order
METRICS: tuple[tuple[str, str], ...] = GENERIC
NAMES = tuple(m for m, _ in METRICS)
SETTLING_BAND = 0.02


def rename(metric: str, name: str) -> None:
    """Call ``metric`` (one of :data:`GENERIC`) ``name`` in every sweep's results and files."""
    global METRICS, NAMES
    if metric not in NAME:
        raise KeyError(f"no sweep metric {metric!r}")
    NAME[metric] = name
    METRICS = tuple((NAME[m], unit) for m, unit in GENERIC)
    NAMES = tuple(n for n, _ in METRICS)


def units(y_unit: str = "", u_unit: str = "") -> dict[str, str]:
    """Each metric's unit for an output in ``y_unit`` and a control in ``u_unit``."""
    def sub(text):
        return text.replace("Y", y_unit or "1").replace("U", u_unit or "1")
    return {name: sub(unit) for name, unit in METRICS}


def one(t, y, r, u) -> dict[str, float]:
    """The metrics of one run (1-D signals sampled at ``t``)."""
    t = np.asarray(t, dtype=float)
    y, r, u = (np.asarray(v, dtype=float) for v in (y, r, u))
    e = r - y
    target = float(r[-1])
    with np.errstate(all="ignore"):
        values = {"ise": _m.ise(t, e), "iae": _m.iae(t, e),
                  "overshoot": _m.overshoot(t, y, target),
                  "settling_time": _m.settling_time(t, y, target, band=SETTLING_BAND),
                  "max_abs": _m.max_abs(t, u), "total_variation": _m.total_variation(t, u)}
    return {NAME[m]: v for m, v in values.items()}


def compute(t, y, r, u) -> dict[str, np.ndarray]:
    """Every metric of :data:`METRICS` by name: arrays of one value per variant.

    ``y``, ``r`` and ``u`` are (T,) for one run or (N, T) for N variants.
    A variant whose signals are not all finite gets NaN everywhere.
    """
    y = np.atleast_2d(np.asarray(y, dtype=float))
    r = np.broadcast_to(np.asarray(r, dtype=float), y.shape)
    u = np.broadcast_to(np.asarray(u, dtype=float), y.shape)
    out = {name: np.full(y.shape[0], np.nan) for name in NAMES}
    for i in range(y.shape[0]):
        if not (np.isfinite(y[i]).all() and np.isfinite(r[i]).all() and np.isfinite(u[i]).all()):
            continue
        for name, value in one(t, y[i], r[i], u[i]).items():
            out[name][i] = value
    return out

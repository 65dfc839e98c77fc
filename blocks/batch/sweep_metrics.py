"""The metrics of a sweep, one value per variant, by :mod:`blocks.batch.measures`.

With ``y`` the output, ``r`` the reference and ``u`` the control (see
:func:`~blocks.batch.signals.metric_signals`), for each variant:

* ``ise``, ``iae``: of the tracking error ``e = r - y``;
* ``overshoot``: percent of the step from ``y[0]`` to the final reference
  ``r[-1]`` (NaN for a step of zero height);
* ``settling_time``: the 2 % settling time to ``r[-1]``, from the step (the
  last change of ``r`` before ``y`` settles; NaN if not settled at the last
  sample);
* ``max_abs``: ``max |u|``;  ``total_variation``: the total variation of ``u``.

Results are keyed by these names (:data:`NAMES`); the files name each
column after the signal it measures (:func:`columns`), e.g. ``ise(plant.z)``
or ``max_abs(motor.u)``. All are computed on the logged samples (every
``log_every``-th step) by the functions of :mod:`blocks.batch.measures`,
which the single-run metrics (:mod:`blocks.batch.run_metrics`) also use, so
a sweep's numbers are those of the same functions applied to a single run's
CSV.
"""
from __future__ import annotations

import numpy as np

from . import measures as _m

__all__ = ["GENERIC", "NAMES", "SETTLING_BAND", "columns", "units", "one", "compute"]

#: (metric, unit, signal) of every metric, in CSV column order; in the unit, Y is the
#: output's unit and U the control's; the signal is the one it is named after
GENERIC: tuple[tuple[str, str, str], ...] = (
    ("ise", "Y^2 s", "output"), ("iae", "Y s", "output"), ("overshoot", "%", "output"),
    ("settling_time", "s", "output"), ("max_abs", "U", "control"),
    ("total_variation", "U", "control"))
NAMES = tuple(m for m, _, _ in GENERIC)
SETTLING_BAND = 0.02


def columns(signals) -> dict[str, str]:
    """Each metric's column name in the files, ``METRIC(SIGNAL)``, for the
    ``(output, reference, control)`` signals."""
    by_role = dict(zip(("output", "reference", "control"), signals))
    return {m: f"{m}({by_role[role]})" for m, _, role in GENERIC}


def units(y_unit: str = "", u_unit: str = "") -> dict[str, str]:
    """Each metric's unit for an output in ``y_unit`` and a control in ``u_unit``
    ("" where it depends on an unknown unit)."""
    def sub(text):
        if ("Y" in text and not y_unit) or ("U" in text and not u_unit):
            return ""
        return text.replace("Y", y_unit).replace("U", u_unit)
    return {m: sub(unit) for m, unit, _ in GENERIC}


def one(t, y, r, u) -> dict[str, float]:
    """The metrics of one run (1-D signals sampled at ``t``)."""
    t = np.asarray(t, dtype=float)
    y, r, u = (np.asarray(v, dtype=float) for v in (y, r, u))
    e = r - y
    target = float(r[-1])
    with np.errstate(all="ignore"):
        return {"ise": _m.ise(t, e), "iae": _m.iae(t, e),
                "overshoot": _m.overshoot(t, y, target),
                "settling_time": _m.settling_time(t, y, target, band=SETTLING_BAND, r=r),
                "max_abs": _m.max_abs(t, u), "total_variation": _m.total_variation(t, u)}


def compute(t, y, r, u) -> dict[str, np.ndarray]:
    """Every metric of :data:`NAMES`: arrays of one value per variant.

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

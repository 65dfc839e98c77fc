"""What ``divesim run`` tells the reader: final values and a diagram's metrics.

A diagram asks for metrics in ``outputs.metrics``, a list of
``{metric: NAME, signal: BLOCK.PORT[, reference: BLOCK.PORT][, name: KEY]}``.
Metric functions are contributed by libraries through :func:`register_metric`
(the core knows none of them); ``name`` is the key in the summary and the
JSON, by default the metric's name (``NAME:SIGNAL`` if it appears twice).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

__all__ = ["Metric", "METRICS", "register_metric", "metric_keys", "compute_metrics",
           "metric_units", "summary_lines"]


@dataclass(frozen=True)
class Metric:
    """``fn(t, y, r)``: ``r`` is the reference signal, or None if the metric takes none."""
    fn: Callable
    reference: str  # "required", "optional" or "none"
    doc: str
    unit: str = ""  # "Y" stands for the signal's unit ("Y^2 s"), "" for none known


#: name -> Metric, filled by block libraries.
METRICS: dict[str, Metric] = {}


def register_metric(name: str, fn: Callable, reference: str, doc: str, unit: str = "") -> None:
    """Make ``name`` usable in ``outputs.metrics``.

    Parameters
    ----------
    fn : callable
        ``fn(t, y, r) -> float`` on the logged samples.
    reference : {"required", "optional", "none"}
        Whether the entry must, may or must not name a ``reference``.
    doc : str
        One line for the error messages and the docs.
    unit : str
        The value's unit, ``Y`` standing for the signal's (``"Y^2 s"``, ``"%"``).
    """
    METRICS[name] = Metric(fn, reference, doc, unit)


def metric_units(entries: list[dict], signal_unit: Callable[[str], str]) -> dict[str, str]:
    """The unit of every entry by key: its metric's, ``Y`` replaced by ``signal_unit(signal)``
    ("" where that is unknown)."""
    out = {}
    for key, e in zip(metric_keys(entries), entries):
        unit = METRICS[e["metric"]].unit
        if "Y" in unit:
            y = signal_unit(e["signal"])
            unit = unit.replace("Y", y) if y else ""
        out[key] = unit
    return out


def metric_keys(entries: list[dict]) -> list[str]:
    """The summary key of each ``outputs.metrics`` entry."""
    counts: dict[str, int] = {}
    for e in entries:
        counts[e["metric"]] = counts.get(e["metric"], 0) + 1
    return [e.get("name") or (e["metric"] if counts[e["metric"]] == 1
                              else f"{e['metric']}:{e['signal']}") for e in entries]


def compute_metrics(entries: list[dict], t, signals: dict) -> dict[str, float]:
    """The value of every metric entry (already validated) on the logged samples."""
    out = {}
    for key, e in zip(metric_keys(entries), entries):
        r = signals[e["reference"]] if e.get("reference") else None
        with np.errstate(all="ignore"):
            out[key] = float(METRICS[e["metric"]].fn(t, signals[e["signal"]], r))
    return out


def summary_lines(finals: list[tuple[str, str]], t, signals: dict,
                  metrics: dict[str, float], units: dict[str, str] | None = None) -> list[str]:
    """``final LABEL = V`` for each ``(name, label)``, then ``KEY = V UNIT`` for each metric."""
    lines = [f"  final {label if label == name else f'{label} ({name})'} = "
             f"{float(np.asarray(signals[name])[-1]):.6g}" for name, label in finals]
    units = units or {}
    lines += [f"  {key} = {value:.6g}" + (f" {units[key]}" if units.get(key) else "")
              for key, value in metrics.items()]
    return lines

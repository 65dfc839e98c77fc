"""A finished sweep's results, as :func:`~blocks.batch.batch.run_sweep` returns them."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import sweep_metrics
from .variants import Plan


@dataclass
class SweepResult:
    """A finished sweep: the per-variant table, the output's band and the files written.

    ``metrics`` and ``units`` are keyed by the metric (``ise``, ``max_abs``, ...);
    the files name them by :attr:`columns`.
    """
    plan: Plan
    signals: tuple[str, str, str]
    seeds: np.ndarray
    metrics: dict[str, np.ndarray]
    diverged_t: np.ndarray
    band: dict[str, np.ndarray]
    units: dict[str, str] = field(default_factory=dict)          # metric -> unit
    signal_units: dict[str, str] = field(default_factory=dict)   # signal -> unit
    paths: dict[str, Path] = field(default_factory=dict)
    ran: list[int] = field(default_factory=list)       # chunks run now
    resumed: list[int] = field(default_factory=list)   # chunks found on disk
    scheduler: str = "none"

    @property
    def columns(self) -> dict[str, str]:
        """Each metric's name in the files: ``METRIC(SIGNAL)``, e.g. ``max_abs(motor.u)``."""
        return sweep_metrics.columns(self.signals)

    def label(self, name: str) -> str:
        """A metric's column name with its unit, ``ise(plant.z) [m^2 s]`` (no unit: none)."""
        unit = self.units.get(name, "")
        return f"{self.columns[name]} [{unit}]" if unit else self.columns[name]

    @property
    def diverged(self) -> np.ndarray:
        return ~np.isnan(self.diverged_t)

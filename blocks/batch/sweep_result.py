"""A finished sweep's results, as :func:`~blocks.batch.batch.run_sweep` returns them."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .variants import Plan


@dataclass
class SweepResult:
    """A finished sweep: the per-variant table, the output's band and the files written."""
    plan: Plan
    signals: tuple[str, str, str]
    seeds: np.ndarray
    metrics: dict[str, np.ndarray]
    diverged_t: np.ndarray
    band: dict[str, np.ndarray]
    units: dict[str, str] = field(default_factory=dict)
    paths: dict[str, Path] = field(default_factory=dict)
    ran: list[int] = field(default_factory=list)       # chunks run now
    resumed: list[int] = field(default_factory=list)   # chunks found on disk
    scheduler: str = "none"

    @property
    def diverged(self) -> np.ndarray:
        return ~np.isnan(self.diverged_t)

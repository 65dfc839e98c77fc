"""The logged signals of a run (:class:`Result`) and their CSV, DataFrame and plot forms."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import did_you_mean

__all__ = ["Result"]


@dataclass
class Result:
    """Logged signals by name ("block.port"), sampled at ``t``."""
    t: np.ndarray
    signals: dict[str, np.ndarray]
    solver: str
    dt: float
    seed: int
    diverged: np.ndarray | None = None  # batch runs: first bad time per variant, or NaN
    meta: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        """A logged signal; a vector's name (``block.port`` for ``block.port[1]``, ...)
        gives its elements stacked on a last axis (time x width)."""
        try:
            return self.signals[name]
        except KeyError:
            elements = self._elements(name)
            if elements:
                return np.stack([self.signals[e] for e in elements], axis=-1)
            raise KeyError(f"no logged signal '{name}'{did_you_mean(name, self.signals)}") from None

    def _elements(self, name: str) -> list[str]:
        out = []
        while f"{name}[{len(out) + 1}]" in self.signals:
            out.append(f"{name}[{len(out) + 1}]")
        return out

    def __contains__(self, name: str) -> bool:
        return name in self.signals or bool(self._elements(name))

    @property
    def names(self) -> list[str]:
        """The logged signals' names, in logging order."""
        return list(self.signals)

    def to_csv(self, path=None) -> str:
        """The CSV text of ``divesim run`` (``t`` then one column per signal); also
        written to ``path`` if given. Batch results have no CSV form."""
        from ..io.results import csv_text, write_bytes
        self._single("to_csv")
        text = csv_text(self.t, self.signals)
        if path is not None:
            write_bytes(path, text.encode())
        return text

    def to_dataframe(self):
        """A pandas DataFrame indexed by ``t``, one column per signal (needs pandas)."""
        from ..util.extras import require
        pd = require("pandas", "pandas", "Result.to_dataframe")
        self._single("to_dataframe")
        return pd.DataFrame(self.signals, index=pd.Index(self.t, name="t"))

    def plot(self, panels=None, path=None, title: str = "") -> bytes:
        """PNG bytes of ``panels`` (as in a diagram's ``outputs.plot``; default one panel
        per signal, at most 6); also written to ``path`` if given."""
        from ..io.plot import default_panels, figure_png, panel_signals
        from ..io.results import write_bytes
        panels = panels or default_panels(self.names)
        for panel in panels:
            for name, _ in panel_signals(panel):
                self[name]  # a clear KeyError for an unknown signal
        png = figure_png(self.t, self.signals, panels, title)
        if path is not None:
            write_bytes(path, png)
        return png

    def _single(self, what: str) -> None:
        if any(np.ndim(v) != 1 for v in self.signals.values()):
            raise ValueError(f"Result.{what}: a batch result (one row per variant); "
                             "take one variant's signals first")

"""The batch library's check: a diagram's ``sweep:`` section is validated by
``divesim check`` (and before ``run``), so that a mistake in it exits 2 before
``divesim sweep`` is ever started."""
from __future__ import annotations

from ..core.analysis.check_table import CHECKS


def check_sweep(df, report) -> None:
    """`divesim check` validates a diagram's sweep: section too (mistakes exit 2)."""
    if df.sweep is None:
        return
    from .variants import check_axes, spec_from_file
    spec = spec_from_file(df)
    check_axes(df, spec.axes, spec.locs)
    report.notes.append("sweep: " + ", ".join(a.target for a in spec.axes)
                        + f" ({spec.combine})" if spec.axes else "sweep: no parameters")


CHECKS.append(check_sweep)

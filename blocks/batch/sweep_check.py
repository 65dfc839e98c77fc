"""The batch library's section and check: a diagram may carry a ``sweep:``
section, validated by ``divesim check`` (and before ``run``), so that a
mistake in it exits 2 before ``divesim sweep`` is ever started."""
from __future__ import annotations

from ..core.analysis.check_table import CHECKS
from ..core.load.sections import SECTIONS

SECTIONS["sweep"] = {"type": "object"}


def check_sweep(df, report) -> None:
    """`divesim check` validates a diagram's sweep: section too (mistakes exit 2)."""
    if "sweep" not in df.sections:
        return
    from .variants import check_axes, spec_from_file
    spec = spec_from_file(df)
    check_axes(df, spec.axes, spec.locs)
    report.notes.append("sweep: " + ", ".join(a.target for a in spec.axes)
                        + f" ({spec.combine})" if spec.axes else "sweep: no parameters")


CHECKS.append(check_sweep)

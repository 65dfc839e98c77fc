"""Batch runs: many variants of one diagram at once, as numpy arrays of variants.

``variants`` reads sweep specifications and builds the variants (one array
value per swept float parameter, one seed per variant), ``batch`` runs them
in chunks (in-process or on dask.distributed) and writes the results,
``sweep_metrics`` computes the step-response metrics, ``run_metrics`` registers the
generic single-run metrics of ``outputs.metrics`` (any diagram has them), and ``sweep_check``
registers a diagram's ``sweep:`` section and its check (``divesim sweep``
itself is ``blocks/app/sweep_command.py``).
"""
import importlib

from . import run_metrics  # noqa: F401  (registers the generic metrics of outputs.metrics)
from . import sweep_check  # noqa: F401  (registers the sweep: section check)

#: exported name -> its module; imported on first use, so that a library importing
#: one submodule (``blocks.batch.measures``) does not load the batch runner
_EXPORTS = {"SweepResult": "sweep_result", "batch_run": "batch", "metric_signals": "signals",
            "run_sweep": "batch", "Axis": "variants", "Plan": "variants",
            "SweepSpec": "variants", "make_plan": "variants", "parse_arg": "variants",
            "spec_from_file": "variants", "variant_seed": "variants"}

__all__ = ["Axis", "Plan", "SweepSpec", "SweepResult", "batch_run", "make_plan",
           "metric_signals", "parse_arg", "run_sweep", "spec_from_file", "variant_seed"]


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value

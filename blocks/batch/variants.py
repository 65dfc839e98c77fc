"""Sweep specifications: which block parameters vary, and the variants they make.

A sweep is a list of :class:`Axis` (one swept ``BLOCK.PARAM``, or a named
parameter ``params.NAME`` of the diagram's ``parameters:``, each) plus how
the axes combine. Axes come from the diagram's ``sweep:`` section or from
``--sweep`` arguments, written in one syntax::

    plant.u0=1.2:1.8:7          grid: start:stop:count (np.linspace)
    plant.k_Mds=[0.8,1,1.2]     list
    plant.k_Mq=uniform(0.8,1.2) random draws (needs samples)
    plant.k_B=normal(1,0.1)     random draws (mean, standard deviation)

Numbers may be arithmetic (``-25*deg``, ``pi/6``). All random axes together
form one *sample axis* of ``samples`` points (each axis drawn independently
from its own seeded stream). ``combine: grid`` (default) takes the
Cartesian product of the list/grid axes and the sample axis, first axis
slowest; ``combine: zip`` pairs them element by element (equal lengths).
``samples`` without any random axis makes a sample axis of that many
replicas, which differ only in their seed (Monte Carlo over the noise).

Every variant ``i`` has its own simulation seed, :func:`variant_seed`
``(simulation.seed, i)``, a function of the base seed and ``i`` only, so a
variant's numbers do not depend on how many variants there are, nor on the
chunk it ran in, and ``divesim run --set simulation.seed=S`` reproduces it.

The axes are parsed in :mod:`blocks.batch.axes`, combined into a plan in
:mod:`blocks.batch.plan`; this module builds the diagram of one chunk (the
swept parameters as arrays) and re-exports the names of both.
"""
from __future__ import annotations

import copy

import numpy as np

from ..core.errors import DiagramError, UserError
from ..core.model.parameters import PREFIX as PARAMS
# the axes and the plan, re-exported: callers import every sweep name from here
from .axes import (COMBINE, KINDS, MAX_VARIANTS, SYNTAX, Axis,  # noqa: F401
                   parse_arg, parse_value)
from .plan import (Plan, SweepSpec, check_axes, default_chunk, make_plan,  # noqa: F401
                   spec_from_file, variant_seed, variant_seeds)

# ---------------------------------------------------------------- diagrams of a chunk
def chunk_data(data: dict, values: dict[str, np.ndarray]) -> dict:
    """A copy of a diagram's data with array values for the swept parameters."""
    out = dict(data)
    out["blocks"] = copy.deepcopy(data["blocks"])
    out["parameters"] = dict(data.get("parameters") or {})
    for target, v in values.items():
        block, param = target.split(".")
        section = out["parameters"] if block == PARAMS else out["blocks"][block]
        section[param] = np.asarray(v, dtype=float)
    return out


def build_chunk(data: dict, file: str, values: dict[str, np.ndarray]):
    """The :class:`Diagram` whose blocks hold one value per variant of a chunk."""
    from ..core.load.loader import build
    try:
        return build(chunk_data(data, values), {}, file)
    except UserError as exc:
        raise UserError(f"sweep: {exc.message}") from None
    except (TypeError, ValueError) as exc:
        names = ", ".join(values)
        raise UserError(f"sweep: a swept parameter ({names}) cannot vary between variants: "
                        f"{exc}") from None


def check_buildable(df, plan: Plan, log: list[str], label: str = "sweep") -> None:
    """Build and compile the diagram with two distinct variants of every swept parameter.

    Range errors of any variant are reported with the parameter; a float parameter
    that must be one number (e.g. a sample period) gives a clear error here,
    before anything runs.
    """
    from ..core.run.simulator import Simulator
    blocks = df.diagram.blocks
    if any(t.split(".")[0] == PARAMS for t in plan.values):
        # a named parameter flows into expressions: build every variant to check their ranges
        build_chunk(df.data, df.path, plan.values)
    for target, v in plan.values.items():
        block, param = target.split(".")
        if block == PARAMS:
            continue
        spec = type(blocks[block]).params[param]
        try:
            spec.coerce(v, f"parameter '{param}' of block '{block}'")
        except ValueError as exc:
            raise UserError(f"{label} '{target}': {exc}", None) from None
    if not plan.values:
        return
    # two lanes, the extremes of each parameter (equal values still make arrays of 2)
    pick = {t: v[[int(np.argmin(v)), int(np.argmax(v))]] for t, v in plan.values.items()}
    try:
        diagram = build_chunk(df.data, df.path, pick)
        sim = df.simulation
        Simulator(diagram, sim["dt"], sim["t_end"], sim["solver"], log, sim["log_every"],
                  lanes=2)
    except UserError as exc:
        if exc.message.startswith("sweep:"):
            if label == "sweep":
                raise
            raise UserError(label + exc.message[len("sweep"):], exc.loc) from None
        raise UserError(f"{label}: {exc.message}") from None
    except (TypeError, ValueError, DiagramError) as exc:
        what = "a swept parameter" if label == "sweep" else "a parameter"
        raise UserError(f"{label}: {what} ({', '.join(plan.values)}) cannot vary "
                        f"between variants (it must be one number, e.g. a sample period): "
                        f"{exc}") from None


__all__ = ["Axis", "SweepSpec", "Plan", "parse_arg", "parse_value", "spec_from_file",
           "make_plan", "variant_seed", "variant_seeds", "check_axes", "build_chunk",
           "check_buildable", "default_chunk", "KINDS", "COMBINE"]

"""What loop to build: the :class:`LoopSpec` both loop generators take, and the solvers.

A simulator builds one spec and derives the variants it needs (checked at every
block call, not rewritten, ...) with :func:`dataclasses.replace`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

__all__ = ["Tableau", "SOLVERS", "VARIABLE_SOLVERS", "LoopSpec", "stage_blocks", "FINITE_GROUP", "finite_sum"]


@dataclass(frozen=True)
class Tableau:
    """An explicit Runge-Kutta method. ``b`` is ``b_num / b_den``."""
    name: str
    order: int
    c: tuple[float, ...]
    a: tuple[tuple[float, ...], ...]
    b_num: tuple[float, ...]
    b_den: float


SOLVERS = {
    "euler": Tableau("euler", 1, (0.0,), ((),), (1.0,), 1.0),
    "heun": Tableau("heun", 2, (0.0, 1.0), ((), (1.0,)), (1.0, 1.0), 2.0),
    "rk4": Tableau("rk4", 4, (0.0, 0.5, 0.5, 1.0),
                   ((), (0.5,), (0.0, 0.5), (0.0, 0.0, 1.0)), (1.0, 2.0, 2.0, 1.0), 6.0),
}

#: The variable-step solvers (blocks.core.run.variable_step), by scipy.integrate class.
VARIABLE_SOLVERS = {"rk45": "RK45", "dop853": "DOP853", "bdf": "BDF"}


@dataclass(frozen=True)
class LoopSpec:
    """The fixed-step loop of a schedule to generate (Python or C).

    Attributes
    ----------
    schedule : the compiled diagram (:class:`~blocks.core.model.diagram.Schedule`).
    tableau : the Runge-Kutta method (one of :data:`SOLVERS`).
    dt : the base step in seconds.
    ratios : each discrete block's sample period in base steps.
    log_signals : the signal indices logged, in order.
    log_every : log every ``log_every``-th step.
    last_step : the last step (its outputs are computed, its integration is not).
    lanes : the number of variants of a batch run, None in a single run.
    checked : Python: check every block call's values (names the block that diverged).
    check_chunks : Python: check finiteness only at the end of each chunk (see
        :func:`blocks.core.compile.python_loop.generate`).
    optimize : Python: rewrite the loop (same values, less work).
    trace_discrete : Python batch: trace discrete blocks into numpy lines.
    """
    schedule: Any
    tableau: Tableau
    dt: float
    ratios: Mapping[int, int] = field(default_factory=dict)
    log_signals: tuple[int, ...] = ()
    log_every: int = 1
    last_step: int = 0
    lanes: int | None = None
    checked: bool = False
    check_chunks: bool = False
    optimize: bool = True
    trace_discrete: bool = False

    @property
    def batch(self) -> bool:
        """True for a batch run (every value an array of variants)."""
        return self.lanes is not None


def stage_blocks(s, blocks, continuous: list[int]) -> tuple[list[int], set[int]]:
    """The blocks evaluated at the Runge-Kutta stages, in schedule order, and the constant ones.

    A stage evaluates the non-discrete, non-constant blocks with outputs that feed a
    derivative, directly or through other non-discrete blocks (both backends use this).
    """
    needed: set[int] = set()
    todo = [s.producer(j)[0] for b in continuous for j in s.input_signals[b]] + continuous
    while todo:
        b = todo.pop()
        if b in needed or blocks[b].is_discrete:
            continue
        needed.add(b)
        todo.extend(s.producer(j)[0] for j in s.input_signals[b])
    constant = {b for b in range(len(blocks)) if blocks[b].is_constant}
    minor = [b for b in s.order if b in needed and blocks[b].outputs and b not in constant]
    return minor, constant


#: most terms of one sum a finiteness test adds: Python's compiler (and gcc) nest a
#: sum one level per term, so a large diagram's test is split into sums of this size
FINITE_GROUP = 64


def finite_sum(names: list[str], group: int = FINITE_GROUP) -> str:
    """An expression (Python or C) that is not finite where one of ``names`` is not.

    Up to ``group`` names it is their sum (a NaN or inf in a term makes it NaN or
    inf), as the loop always wrote it. Beyond, sums of ``group`` terms are each
    multiplied by 0.0 (0 if finite, NaN if not) and those summed the same way, so
    the nesting grows with the logarithm of the count, not the count. (A sum can
    also overflow: that too reads as not finite, as it always did.)
    """
    terms = list(names)
    while len(terms) > group:
        terms = [f"0.0 * ({' + '.join(terms[i:i + group])})" for i in range(0, len(terms), group)]
    return " + ".join(terms)

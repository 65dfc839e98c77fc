"""The dead-band tuning of Sect. 4.1 with batch runs (speculative, same result).

The printed algorithm (:func:`blocks.auv.tuning.tune`) is sequential: the
next trial ``d * 1.25`` or ``d * 0.8`` depends on the costs of the current
one. :func:`speculative` turns a batch evaluator ``run_batch(ds) -> (IAF,
ITAF)`` (one value per candidate) into the ``run(d)`` that ``tune`` calls:
on a ``d`` it has not evaluated it runs, as one batch, ``d`` together with
every ``d`` the algorithm can reach from it in ``lookahead`` more trials
(``lookahead=1``: the x1.25 and x0.8 candidates), and answers the next
calls from that cache. ``tune`` itself is unchanged, so the trials, the
saved ``d`` and the history are exactly those of the sequential algorithm
given the same costs; only fewer, wider runs happen (lookahead ``L``
evaluates up to ``2^(L+1) - 1`` candidates per batch, ``2L + 1`` distinct
points on the reciprocal lattice, and saves up to ``L`` sequential runs).
Costs of a batch lane equal a single run's to ~1e-15, so a decision
between two costs closer than that could differ from a run-by-run tuning.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .tuning import TuneResult, integral_costs, tune


@dataclass
class SpeculativeStats:
    batches: int = 0     # batch runs made
    evaluated: int = 0   # candidates evaluated (lanes)
    calls: int = 0       # run(d) calls made by tune


class speculative:
    """``run(d)`` for :func:`tune`, evaluating candidates ``lookahead`` trials ahead in one batch.

    ``increase``, ``decrease``, ``d_min`` and ``d_max`` must be the ones
    given to ``tune`` (they decide which ``d`` it can ask for next).
    """

    def __init__(self, run_batch: Callable[[np.ndarray], tuple], *, increase: float = 1.25,
                 decrease: float = 0.8, d_min: float = 1e-6, d_max: float = math.inf,
                 lookahead: int = 1):
        if lookahead < 0:
            raise ValueError("lookahead must be >= 0")
        self.run_batch, self.lookahead = run_batch, int(lookahead)
        self.increase, self.decrease, self.d_min, self.d_max = increase, decrease, d_min, d_max
        self.cache: dict[float, tuple[float, float]] = {}
        self.stats = SpeculativeStats()

    def _next(self, d: float, factor: float) -> float:
        # exactly the expression tune() uses, so the cache keys match bit for bit
        return min(max(d * factor, self.d_min), self.d_max)

    def candidates(self, d: float) -> list[float]:
        level, out = [d], [d]
        for _ in range(self.lookahead):
            level = [self._next(x, f) for x in level for f in (self.increase, self.decrease)]
            out.extend(level)
        return list(dict.fromkeys(out))

    def __call__(self, d: float) -> tuple[float, float]:
        self.stats.calls += 1
        if d not in self.cache:
            todo = [c for c in self.candidates(d) if c not in self.cache]
            iaf, itaf = self.run_batch(np.asarray(todo, dtype=float))
            iaf, itaf = np.broadcast_to(iaf, len(todo)), np.broadcast_to(itaf, len(todo))
            for c, a, b in zip(todo, iaf, itaf):
                self.cache[c] = (float(a), float(b))
            self.stats.batches += 1
            self.stats.evaluated += len(todo)
        return self.cache[d]


def tune_batched(run_batch: Callable[[np.ndarray], tuple], d0: float, *, lookahead: int = 1,
                 **tune_kwargs) -> tuple[TuneResult, SpeculativeStats]:
    """:func:`tune` (same keywords) with its trials evaluated as speculative batches."""
    keys = ("increase", "decrease", "d_min", "d_max")
    spec = speculative(run_batch, lookahead=lookahead,
                       **{k: tune_kwargs[k] for k in keys if k in tune_kwargs})
    return tune(spec, d0, **tune_kwargs), spec.stats


class _Lane:
    """One variant of a batch result, indexable like a single run's Result."""

    def __init__(self, result, lane: int):
        self.result, self.lane, self.t = result, lane, result.t

    def __getitem__(self, name):
        return np.broadcast_to(self.result[name], (self.result.diverged.size, self.t.size))[
            self.lane]


def dead_band_costs(df, block: str = "ctrl", param: str = "d", signal: str = "plant.theta",
                    cost: Callable | None = None, log: list[str] | None = None,
                    seed: int | None = None) -> Callable[[np.ndarray], tuple]:
    """``run_batch(ds) -> (IAF, ITAF)`` for a loaded diagram: one lane per candidate ``d``.

    The costs are :func:`integral_costs` of ``signal`` (pitch by default, the
    paper's choice), or of ``cost(run)`` where ``run[name]`` is a logged
    signal of one lane (e.g. ``lambda r: r["ref.y"] - r["plant.z"]``; then
    ``log`` should name those signals, default all). Every lane runs with the
    diagram's seed, as a single run does. A lane that diverges costs ``inf``.
    """
    from ..batch.batch import batch_run
    data = {k: v for k, v in df.data.items() if k != "sweep"}
    base = int(df.simulation["seed"] if seed is None else seed)
    target = f"{block}.{param}"
    if cost is None:
        log = [signal] if log is None else log
        cost = (lambda r: r[signal])

    def run_batch(ds):
        ds = np.asarray(ds, dtype=float)
        res = batch_run(data, df.path, df.simulation, {target: ds}, [base] * ds.size,
                        log, base)
        costs = np.array([integral_costs(res.t, cost(_Lane(res, i))) for i in range(ds.size)])
        costs[~np.isnan(res.diverged)] = np.inf
        return costs[:, 0], costs[:, 1]
    return run_batch

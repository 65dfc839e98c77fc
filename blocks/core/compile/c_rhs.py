"""The C form of the derivative function of :mod:`blocks.core.compile.rhs`.

For a variable-step run on the C backend: the same blocks a Runge-Kutta stage of the
fixed-step loop evaluates (:func:`~blocks.core.compile.loop_spec.stage_blocks`), in the
same order, traced (:mod:`blocks.core.compile.trace`) into one C function::

    void dv_rhs(double t, double tk, const double *X, const double *S, double *K,
                const double *const *T, const int64_t *TN)

``X`` the continuous states, ``S`` every signal's latest value (the held outputs of
discrete blocks and constants are read from it, as the Python function reads its list),
``K`` the derivatives it writes, ``T``/``TN`` the run-time tables and their row counts.
Moded blocks (zero crossings) have no C form here: the Python function serves them.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import c_extern
from .c_emit import PRELUDE, CEmitter
from .trace import BoundTrace, Graph, TraceError, trace_block

__all__ = ["RhsSource", "rhs_source"]


@dataclass
class RhsSource:
    """The C of ``dv_rhs`` and the tables it reads (``why`` set: no C form, and why)."""
    source: str = ""
    tables: list[np.ndarray] | None = None
    table_rows: list[int] | None = None
    why: str = ""


def _refusal(blocks, group) -> str:
    probe = Graph(None)
    for b in group:
        blk = blocks[b]
        ext = c_extern.extern_of(blk)
        why = ("it has C functions of its own" if ext is not None and not isinstance(ext, str)
               else ext if ext is not None else trace_block(blk, probe))
        if why:
            return f"block '{blk.name}' ({blk.type_name}) has no C form ({why})"
    return ""


def rhs_source(schedule, minor: list[int], continuous: list[int]) -> RhsSource:
    """``dv_rhs`` for ``schedule`` (blocks initialized), or why it has none."""
    blocks = schedule.blocks
    group = list(dict.fromkeys(minor + continuous))
    why = _refusal(blocks, group)
    if why:
        return RhsSource(why=why)
    g = Graph(None)
    em = CEmitter()
    bound = {b: BoundTrace(blocks[b]) for b in group}
    t, tk = g.leaf("t"), g.leaf("tk")
    X = [g.leaf(f"X[{i}]") for i in range(schedule.n_states)]
    sig: dict = {}

    def args(b):
        off = schedule.state_offset[b]
        x = tuple(X[off:off + len(blocks[b].continuous.names)])
        return x, tuple(sig[j] if j in sig else g.leaf(f"S[{j}]") for j in schedule.input_signals[b])

    try:
        for b in minor:
            x, u = args(b)
            for o, n in enumerate(bound[b].call("output", t, x, u, tk=tk)):
                sig[schedule.signal_of[(b, o)]] = g.lift(n)
        for b in continuous:
            x, u = args(b)
            off = schedule.state_offset[b]
            for m, n in enumerate(bound[b].call("derivatives", t, x, u, tk=tk)):
                em.line(f"K[{off + m}] = {em.expr(g.lift(n))};")
    except TraceError as exc:
        return RhsSource(why=f"a stage block does not trace in place ({exc})")
    finally:
        for bt in bound.values():
            bt.restore()
    if g.lane_consts:
        return RhsSource(why="per-variant constants in a single run")
    lines = [PRELUDE, "void dv_rhs(double t, double tk, const double *X, const double *S, "
             "double *K, const double *const *T, const int64_t *TN)\n{",
             "  (void)t; (void)tk; (void)X; (void)S; (void)T; (void)TN;", *em.lines, "}"]
    return RhsSource("\n".join(lines) + "\n", list(g.tables), list(g.table_rows))

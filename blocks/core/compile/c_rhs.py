"""The C form of the derivative function of :mod:`blocks.core.compile.rhs`.

For a variable-step run on the C backend: the same blocks a Runge-Kutta stage of the
fixed-step loop evaluates (:func:`~blocks.core.compile.loop_spec.stage_blocks`), in the
same order, traced (:mod:`blocks.core.compile.trace`) into one C function::

    void dv_rhs(const double *A, double *K, const double *const *T, const int64_t *TN)

``A`` holds ``t``, ``tk``, the continuous states and the signals the stage reads but does
not compute (``RhsSource.read``: held outputs of discrete blocks, constants, read from the
plan's latest values as the Python function reads its list), ``K`` gets the derivatives,
``T``/``TN`` are the run-time tables and their row counts.
A moded block (zero crossings) computes in its mode, held between events, as in the
Python function: one ``dv_rhs`` per combination of the modes, compiled when it first occurs.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import c_extern
from .c_emit import PRELUDE, CEmitter
from .trace import BoundTrace, Graph, TraceError, trace_block

__all__ = ["RhsSource", "rhs_source", "rhs_refusal"]


@dataclass
class RhsSource:
    """The C of ``dv_rhs`` and the tables it reads (``why`` set: no C form, and why)."""
    source: str = ""
    tables: list[np.ndarray] | None = None
    table_rows: list[int] | None = None
    why: str = ""
    read: list[int] | None = None  # the signals in A after the states, in order


def rhs_refusal(blocks, group) -> str:
    """Why one of ``blocks[b]`` for b in ``group`` has no C form ("" if all have)."""
    probe = Graph(None)
    for b in group:
        blk = blocks[b]
        ext = c_extern.extern_of(blk)
        why = ("it has C functions of its own" if ext is not None and not isinstance(ext, str)
               else ext if ext is not None else trace_block(blk, probe))
        if why:
            return f"block '{blk.name}' ({blk.type_name}) has no C form ({why})"
    return ""


def _call(blk, bt, method, args, modes, b):
    t, x, u, tk = args
    if b in modes:  # a moded block in one mode: that mode's arithmetic only
        name = "output_in_mode" if method == "output" else "derivatives_in_mode"
        return tuple(getattr(blk, name)(t, x, u, modes[b]))
    return bt.call(method, t, x, u, tk=tk)


def rhs_source(schedule, minor: list[int], continuous: list[int],
               modes: dict | None = None) -> RhsSource:
    """``dv_rhs`` for ``schedule`` (blocks initialized), or why it has none; the blocks in
    ``modes`` (block index -> mode) compute in that mode (one function per combination)."""
    modes = modes or {}
    blocks = schedule.blocks
    group = list(dict.fromkeys(minor + continuous))
    why = rhs_refusal(blocks, group)
    if why:
        return RhsSource(why=why)
    g = Graph(None)
    em = CEmitter()
    bound = {b: BoundTrace(blocks[b]) for b in group}
    t, tk = g.leaf("t"), g.leaf("tk")
    nx = schedule.n_states
    X = [g.leaf(f"A[{2 + i}]") for i in range(nx)]
    sig: dict = {}
    read: dict[int, object] = {}

    def held(j):
        if j not in read:
            read[j] = g.leaf(f"A[{2 + nx + len(read)}]")
        return read[j]

    def args(b):
        off = schedule.state_offset[b]
        x = tuple(X[off:off + len(blocks[b].continuous.names)])
        return x, tuple(sig[j] if j in sig else held(j) for j in schedule.input_signals[b])

    try:
        for b in minor:
            x, u = args(b)
            for o, n in enumerate(_call(blocks[b], bound[b], "output", (t, x, u, tk), modes, b)):
                sig[schedule.signal_of[(b, o)]] = g.lift(n)
        for b in continuous:
            x, u = args(b)
            off = schedule.state_offset[b]
            for m, n in enumerate(_call(blocks[b], bound[b], "derivatives", (t, x, u, tk),
                                        modes, b)):
                em.line(f"K[{off + m}] = {em.expr(g.lift(n))};")
    except TraceError as exc:
        return RhsSource(why=f"a stage block does not trace in place ({exc})")
    finally:
        for bt in bound.values():
            bt.restore()
    if g.lane_consts:
        return RhsSource(why="per-variant constants in a single run")
    lines = [PRELUDE, "void dv_rhs(const double *A, double *K, const double *const *T, "
             "const int64_t *TN)\n{", "  const double t = A[0], tk = A[1];",
             "  (void)t; (void)tk; (void)T; (void)TN;", *em.lines, "}"]
    return RhsSource("\n".join(lines) + "\n", list(g.tables), list(g.table_rows),
                     read=list(read))

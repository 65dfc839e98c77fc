"""Generate the derivative function of a schedule, for the variable-step solvers.

``deriv(t, X) -> list`` evaluates the blocks a Runge-Kutta stage of the fixed-step
loop evaluates (:func:`~blocks.core.compile.loop_spec.stage_blocks`), in the same
order and with the same inlined expressions (:func:`~blocks.core.model.expressions.inline`)
or block calls, then every continuous block's derivatives. Signals it does not compute
(held outputs of discrete blocks, constants, moded blocks held between events) are
read from the list ``S`` the caller keeps up to date. A block in ``moded`` computes
through ``output_in_mode`` / ``derivatives_in_mode`` with its mode from ``MODE``. An
expression's ``tk`` (the time a source decides its mode on) is ``TK[0]``, the time the
solver last started from: the sources' switching times are breakpoints (time events).
"""
from __future__ import annotations

from typing import Callable

from ..model import expressions
from . import loop_names as names

__all__ = ["derivative_function"]


def _tuple(items: list[str]) -> str:
    if not items:
        return "()"
    return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"


def _source(s, minor: list[int], continuous: list[int], moded: set[int]):
    """The source of ``make(S, MODE, TK, ops, V, C)`` and the values and callables it binds."""
    blocks, sig = s.blocks, [names.signal(j) for j in range(len(s.signal_names))]
    values: dict = {}
    calls: dict[str, Callable] = {}

    def states(b):
        off = s.state_offset[b]
        return [f"x{off + i}" for i in range(len(blocks[b].continuous.names))]

    def exprs_of(b, kind):
        return None if b in moded else getattr(blocks[b], kind)

    body = [f"        {', '.join(f'x{i}' for i in range(s.n_states))}, = X.tolist()"] if s.n_states else []
    # every input is first read from S: a block without feedthrough may be called before
    # the block feeding it (its output does not read that input)
    read = sorted({j for b in minor + continuous for j in s.input_signals[b]})
    body += [f"        {sig[j]} = S[{j}]" for j in read]
    for kind, group in (("output_expr", minor), ("derivative_expr", continuous)):
        for b in group:
            blk = blocks[b]
            u = _tuple([sig[j] for j in s.input_signals[b]])
            x = _tuple(states(b))
            targets = ([sig[s.signal_of[(b, o)]] for o in range(len(blk.outputs))]
                       if kind == "output_expr" else [f"k{v[1:]}" for v in states(b)])
            exprs = exprs_of(b, kind)
            if exprs:
                m = {"t": "t", "tk": "TK[0]"}
                m.update({p.name: sig[j] for p, j in zip(blk.inputs, s.input_signals[b])})
                m.update(zip(blk.continuous.names, states(b)))
                body += [f"        {v} = {expressions.inline(blk, e, m, values)}"
                         for v, e in zip(targets, exprs.values())]
                continue
            fn = f"c{b}_{kind[0]}"
            if b in moded:
                calls[fn] = blk.output_in_mode if kind == "output_expr" else blk.derivatives_in_mode
                call = f"{fn}(t, {x}, {u}, MODE.get({b}))"
            else:
                calls[fn] = blk.output if kind == "output_expr" else blk.derivatives
                call = f"{fn}(t, {x}, {u})"
            body.append(f"        {', '.join(targets)}, = {call}")
    ks = [f"k{i}" for i in range(s.n_states)]
    lines = ["def make(S, MODE, TK, ops, V, C):"]
    lines += [f"    F_{n} = ops.{n}" for n in expressions.FUNCTIONS]
    lines += [f"    {key} = V['{key}']" for key in values]
    lines += [f"    {fn} = C['{fn}']" for fn in calls]
    lines += ["    def deriv(t, X):"] + body + [f"        return [{', '.join(ks)}]", "    return deriv"]
    return "\n".join(lines) + "\n", values, calls


def derivative_function(schedule, minor: list[int], continuous: list[int], moded: set[int],
                        shared: tuple, ops) -> tuple[Callable, str]:
    """``deriv(t, X)`` for ``schedule`` (see the module) and its source; ``shared`` is
    ``(S, MODE, TK)``, the lists and dict it reads."""
    source, values, calls = _source(schedule, minor, continuous, moded)
    namespace: dict = {}
    exec(compile(source, "<divesim derivatives>", "exec"), namespace)  # noqa: S102 (our own code)
    return namespace["make"](*shared, ops, values, calls), source

"""Generate the fixed-step loop of a compiled diagram as one C function.

The same schedule and semantics as :mod:`blocks.core.compile.python_loop` (read its
docstring): outputs in sorted order at ``t_k`` with zero-order holds for
discrete blocks, logging every ``log_every``-th step, discrete updates at
their hits, then the Runge-Kutta stages. Every block's C comes from tracing
its own ``output``/``derivatives``/``update`` (:mod:`blocks.core.compile.trace`),
called at each place of the schedule with the symbols of that place, so the
whole step is one expression graph and shared subexpressions (``sin(theta)``
of the plant and of the controller, say) are computed once.

The generated function::

    int64_t dv_run(int64_t k0, int64_t k1, int64_t lanes, double *X, double *D,
                   double *Lh, double *LOG, int64_t rows, const double *const *T,
                   const int64_t *TN, const double *LC, int64_t *KBAD, dv_cb cb)

advances every variant (``lanes``; 1 in a single run) over steps
``k0 <= k < k1``. ``X``, ``D``, ``Lh`` hold per variant the continuous states,
the discrete states and the held outputs of discrete blocks; ``LOG`` the
logged series, ``LOG[(j * lanes + lane) * rows + row]`` for column ``j``
(``t``, then the signals); ``T``/``TN`` the
run-time tables and their row counts; ``LC`` the per-variant parameters
(one row per lane constant). A single run returns at the first step whose
states are not finite (its index), a batch run records that step per
variant in ``KBAD`` and goes on. -2 means a Python callback raised.

Blocks whose code does not trace are *Python-only* (see
:func:`blocks.core.compile.trace.trace_block`). In a single run they are called back
through ``cb`` (their discrete state stays in Python); a batch run refuses
them.
"""
from __future__ import annotations

import gc
from contextlib import contextmanager
from dataclasses import dataclass, field

from .c_emit import PRELUDE, CEmitter, literal
from .python_loop import stage_blocks
from ..errors import DiagramError
from .trace import BoundTrace, Graph, TraceError, trace_block


@dataclass
class Generated:
    """C source of one schedule and what the caller passes at run time."""
    source: str
    graph: Graph
    python_only: dict[int, str]          # block index -> why it has no C form
    d_layout: list[tuple[int, int]]      # (block, state count) of discrete states in D
    held: list[int]                      # signal indices held in Lh
    n_states: int
    log_width: int
    notes: list[str] = field(default_factory=list)
    params: dict[int, dict[str, str]] = field(default_factory=dict)  # run-time parameters used


def _trace(b, call, bound, *args, tk=None):
    try:
        return bound.call(call, *args, tk=tk)
    except TraceError as exc:
        raise _Untraceable(b, str(exc)) from None


class _Untraceable(Exception):
    def __init__(self, b, why):
        super().__init__(why)
        self.b, self.why = b, why


def generate(schedule, tableau, h: float, ratios: dict[int, int], log_signals: list[int],
             log_every: int, last_step: int, lanes: int | None = None,
             inputs: dict[int, str] | None = None, outputs: list[int] | None = None,
             refuse_python_only: str | None = None,
             params: dict[int, dict[str, str]] | None = None, time: str | None = None,
             derivatives: str | None = None) -> Generated:
    """C source of the loop (see the module docstring); blocks must be initialized.

    ``inputs`` maps signals to C expressions read instead of their producing
    block (an FMU's inputs, ``U[i]``); ``outputs`` lists signals written to
    ``Y`` at every step (an FMU's outputs). ``refuse_python_only`` (what is
    being done, e.g. "exporting an FMU") refuses Python-only blocks as batch
    runs do. ``params`` maps a block index to ``{attribute: C expression}``:
    those scalar attributes are read at run time (an FMU's tunable
    parameters, ``LC[i]``) instead of being folded as constants. A block
    whose code cannot take a symbol there (Python branching on it) keeps its
    values as constants; ``Generated.params`` says what was used and
    ``Generated.notes`` why a block's were dropped. ``time`` is the C
    expression of the major step's time (default ``(double)k * H``; an FMU's
    Model Exchange interface reads it from its variables), ``derivatives``
    a C array the first Runge-Kutta stage's state derivatives are written to
    (the derivatives at the major step, for Model Exchange).
    """
    inputs = inputs or {}
    params = dict(params or {})
    notes: list[str] = []
    python_only: dict[int, str] = {}
    probe = Graph(lanes)
    feeders = {schedule.producer(j)[0] for j in inputs}
    for b, blk in enumerate(schedule.blocks):
        why = None if b in feeders else trace_block(blk, probe)
        if why is not None:
            python_only[b] = why
    refuse = refuse_python_only or ("batch runs on the C backend" if lanes is not None
                                    else None)
    if refuse and python_only:
        b, why = next(iter(python_only.items()))
        blk = schedule.blocks[b]
        raise DiagramError(f"backend c: block '{blk.name}' ({blk.type_name}) has no C form "
                           f"({why}); {refuse} needs C forms for every block"
                           + ("; run this batch with backend python" if refuse_python_only is None
                              else ""))
    while True:
        try:
            with _no_gc():  # a large graph is many small objects: no cycles to collect
                gen = _generate(schedule, tableau, h, ratios, log_signals, log_every, last_step,
                                lanes, python_only, inputs, outputs or [], params,
                                time or "(double)k * H", derivatives)
            gen.notes += notes
            gen.params = params
            return gen
        except _Untraceable as exc:  # traced alone but not in place: call it back
            if exc.b in params:  # its run-time parameters are the reason: fold them
                blk = schedule.blocks[exc.b]
                notes.append(f"block '{blk.name}': parameters {', '.join(params.pop(exc.b))} "
                             f"compiled as constants ({exc.why})")
                continue
            if refuse or exc.b in python_only:
                blk = schedule.blocks[exc.b]
                raise DiagramError(f"backend c: block '{blk.name}' ({blk.type_name}) has no "
                                   f"C form ({exc.why})") from None
            python_only[exc.b] = exc.why


@contextmanager
def _no_gc():
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def _generate(schedule, tableau, h, ratios, log_signals, log_every, last_step, lanes,
              python_only, inputs, outputs, params, time, derivatives) -> Generated:
    s = schedule
    blocks = s.blocks
    g = Graph(lanes)
    em = CEmitter(batch=lanes is not None)
    nb = len(blocks)
    discrete = [b for b in range(nb) if blocks[b].is_discrete]
    continuous = [b for b in range(nb) if blocks[b].continuous.names]
    held = [s.signal_of[(b, o)] for b in discrete for o in range(len(blocks[b].outputs))]
    held_var = {j: f"L{i}" for i, j in enumerate(held)}
    d_layout = [(b, len(blocks[b].discrete.initial)) for b in discrete if b not in python_only]
    d_var: dict[int, list[str]] = {}
    pos = 0
    for b, n in d_layout:
        d_var[b] = [f"d{pos + i}" for i in range(n)]
        pos += n
    nx = s.n_states
    feeders = {s.producer(j)[0] for j in inputs}
    bound = {b: BoundTrace(blocks[b]) for b in range(nb)
             if b not in python_only and b not in feeders}
    for b, attrs in params.items():  # after BoundTrace saved them: restored after
        for attr, c in (attrs.items() if b in bound else ()):
            setattr(blocks[b], attr, g.leaf(c))
    try:
        return _emit(s, g, em, tableau, h, ratios, log_signals, log_every, last_step, lanes,
                     python_only, discrete, continuous, held, held_var, d_layout, d_var, nx,
                     bound, inputs, outputs, time, derivatives)
    finally:
        for bt in bound.values():
            bt.restore()


def _emit(s, g, em, tab, h, ratios, log_signals, log_every, last_step, lanes, python_only,
          discrete, continuous, held, held_var, d_layout, d_var, nx, bound, inputs,
          out_signals, time, derivatives) -> Generated:
    blocks = s.blocks
    sig: dict[int, object] = {}                 # signal index -> node of its current value
    fed = {s.producer(j)[0]: g.leaf(c) for j, c in inputs.items()}  # block -> input leaf
    poison = g.leaf("DV_UNAVAILABLE")           # an input not computed yet at this point
    for j, v in held_var.items():
        sig[j] = g.leaf(v)
    x_leaf = [g.leaf(f"x{n}") for n in range(nx)]
    d_tuple = {b: tuple(g.leaf(v) for v in d_var[b]) for b in d_var}
    n_cb = [0]

    def states(b, xs):
        off = s.state_offset[b]
        return tuple(xs[off:off + len(blocks[b].continuous.names)])

    def inputs(b):
        return tuple(sig.get(j, poison) for j in s.input_signals[b])

    def check_poison(b, nodes):
        if poison not in inputs(b):
            return
        stack, seen = list(nodes), set()
        while stack:
            n = stack.pop()
            if n is poison:
                raise _Untraceable(b, "an output uses an input it does not declare as "
                                   "direct feedthrough")
            if id(n) not in seen:
                seen.add(id(n))
                stack.extend(n.args)

    def callback(b, kind, tvar, xs):
        """C lines calling block b back; returns the C names of its results."""
        blk = blocks[b]
        i = n_cb[0]
        n_cb[0] += 1
        nout = len(blk.outputs) if kind == 0 else (len(blk.continuous.names) if kind == 1 else 0)
        us = [em.expr(n) if n is not poison else "0.0" for n in inputs(b)]
        em.line(f"double cbu{i}[{max(1, len(us))}] = {{{', '.join(us) or '0.0'}}};")
        xv = [em.expr(n) for n in states(b, xs)] if blk.continuous.names else []
        em.line(f"double cbx{i}[{max(1, len(xv))}] = {{{', '.join(xv) or '0.0'}}};")
        em.line(f"double cbo{i}[{max(1, nout)}];")
        em.line(f"if (cb({b}, {kind}, {tvar}, cbx{i}, cbu{i}, cbo{i})) return -2;")
        return [f"cbo{i}[{o}]" for o in range(nout)]

    def outputs(b, tnode, xs, tvar):
        blk = blocks[b]
        if b in fed:
            return [fed[b]]
        if b in python_only:
            return [g.leaf(c) for c in callback(b, 0, tvar, xs)]
        x = d_tuple[b] if blk.is_discrete else states(b, xs)
        nodes = _trace(b, "output", bound[b], tnode, x, inputs(b), tk=t_major)
        check_poison(b, nodes)
        return list(nodes)

    L = [PRELUDE]
    L.append("typedef int (*dv_cb)(int64_t b, int64_t kind, double t, const double *x, "
             "const double *u, double *out);")
    L.append("int64_t dv_run(int64_t k0, int64_t k1, int64_t lanes, double *X, double *D, "
             "double *Lh, double *LOG, int64_t rows, const double *const *T, "
             "const int64_t *TN, const double *LC, int64_t *KBAD, dv_cb cb, const double *U, "
             "double *Y, int64_t klast)\n{")
    L.append(f"  const double H = {literal(h)};")
    L.append("  (void)T; (void)TN; (void)LC; (void)KBAD; (void)cb; (void)rows; (void)LOG; "
             "(void)U; (void)Y;")
    L.append("  for (int64_t lane = 0; lane < lanes; lane++) {")
    head_at = len(L)
    nd = sum(n for _, n in d_layout)
    nl = len(held)
    width = 1 + len(log_signals)

    em.indent = "      "
    em.line(f"const double t = {time};")
    t_major = g.leaf("t")
    # -- major step: outputs in sorted order
    for b in s.order:
        blk = blocks[b]
        if not blk.outputs:
            continue
        if blk.is_discrete:
            hit = ratios[b] > 1
            if hit:
                em.line(f"if (k % {ratios[b]} == 0) {{")
                em.push()
                em.indent += "  "
            outs = outputs(b, t_major, x_leaf, "t")
            cs = [em.expr(n) for n in outs]
            for o, c in enumerate(cs):
                em.line(f"{held_var[s.signal_of[(b, o)]]} = {c};")
            if hit:
                em.indent = em.indent[:-2]
                em.pop()
                em.line("}")
        else:
            for o, n in enumerate(outputs(b, t_major, x_leaf, "t")):
                sig[s.signal_of[(b, o)]] = n
    major_sig = dict(sig)
    # -- outputs (FMU) and log
    if out_signals:
        em.line("if (Y) {")
        em.push()
        for i, j in enumerate(out_signals):
            em.line(f"  Y[{i}] = {em.expr(sig[j])};")
        em.pop()
        em.line("}")
    if log_every == 1:
        em.line("if (LOG) {")
    else:
        em.line(f"if (LOG && k % {log_every} == 0) {{")
    em.push()
    em.indent += "  "
    em.line(f"double *r = LOG + lane * rows + k / {log_every};")
    em.line("r[0] = t;")
    for i, j in enumerate(log_signals):
        em.line(f"r[{i + 1} * lanes * rows] = {em.expr(sig[j])};")
    em.indent = em.indent[:-2]
    em.pop()
    em.line("}")
    # -- finite check of the states and held outputs
    watch = [f"x{n}" for n in range(nx)] + [held_var[j] for j in held]
    if watch:
        em.line(f"if (!isfinite({' + '.join(watch)})) {{")
        if lanes is None:
            em.line("  return k;")
        else:
            em.line("  if (KBAD[lane] < 0) KBAD[lane] = k;")
        em.line("}")
    em.line("if (k == klast) break;")
    # -- discrete updates
    for b in discrete:
        blk = blocks[b]
        hit = ratios[b] > 1
        if hit:
            em.line(f"if (k % {ratios[b]} == 0) {{")
        else:
            em.line("{")
        em.push()
        em.indent += "  "
        if b in python_only:
            callback(b, 2, "t", x_leaf)
        else:
            new = _trace(b, "update", bound[b], t_major, d_tuple[b], inputs(b))
            check_poison(b, new)
            cs = [em.expr(n) for n in new]
            for v, c in zip(d_var[b], cs):
                em.line(f"{v} = {c};")
        em.indent = em.indent[:-2]
        em.pop()
        em.line("}")
    # -- Runge-Kutta stages
    minor, constant = stage_blocks(s, blocks, continuous)
    sig = dict(major_sig)
    for i in range(len(tab.c)):
        if i == 0:
            tnode, xs, tvar = t_major, x_leaf, "t"
        else:
            tvar = f"ts{i}"
            em.line(f"const double {tvar} = t + {literal(tab.c[i] * h)};")
            tnode = g.leaf(tvar)
            names = []
            for n in range(nx):
                terms = [f"{literal(a * h)} * k{j}_{n}" for j, a in enumerate(tab.a[i])
                         if a != 0.0]
                em.line(f"const double xs{i}_{n} = x{n} + {' + '.join(terms)};")
                names.append(f"xs{i}_{n}")
            xs = [g.leaf(v) for v in names]
            for b in minor:
                for o, n in enumerate(outputs(b, tnode, xs, tvar)):
                    sig[s.signal_of[(b, o)]] = n
        for b in continuous:
            blk = blocks[b]
            if b in python_only:
                cs = callback(b, 1, tvar, xs)
            else:
                x = states(b, xs)
                nodes = _trace(b, "derivatives", bound[b], tnode, x, inputs(b), tk=t_major)
                check_poison(b, nodes)
                cs = [em.expr(n) for n in nodes]
            off = s.state_offset[b]
            for m, c in enumerate(cs):
                em.line(f"const double k{i}_{off + m} = {c};")
                if derivatives and i == 0:
                    em.line(f"{derivatives}[{off + m}] = k0_{off + m};")
    for n in range(nx):
        terms = " + ".join((f"{literal(w)} * " if w != 1.0 else "") + f"k{i}_{n}"
                           for i, w in enumerate(tab.b_num))
        em.line(f"x{n} = x{n} + {literal(h / tab.b_den)} * ({terms});")

    # per-variant loads and stores around the step loop
    head = []
    for n in range(nx):
        head.append(f"    double x{n} = X[lane * {nx} + {n}];")
    for i in range(nd):
        head.append(f"    double d{i} = D[lane * {nd} + {i}];")
    for i in range(nl):
        head.append(f"    double L{i} = Lh[lane * {nl} + {i}];")
    for c in range(len(g.lane_consts)):
        head.append(f"    const double c{c} = LC[{c} * lanes + lane];")
    head.append("    int64_t k;")
    head.append("    for (k = k0; k < k1; k++) {")
    L[head_at:head_at] = head
    L.extend(em.lines)
    L.append("    }")
    for n in range(nx):
        L.append(f"    X[lane * {nx} + {n}] = x{n};")
    for i in range(nd):
        L.append(f"    D[lane * {nd} + {i}] = d{i};")
    for i in range(nl):
        L.append(f"    Lh[lane * {nl} + {i}] = L{i};")
    L.append("  }")
    L.append("  return -1;")
    L.append("}")
    return Generated("\n".join(L) + "\n", g, python_only, d_layout, held, nx, width)

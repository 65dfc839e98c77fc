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

    int64_t dv_run(int64_t k0, int64_t k1, const dv_args *a)

with ``a`` (:data:`RUN_TYPES`) advances every variant (``lanes``; 1 in a single
run) over steps ``k0 <= k < k1``. ``X``, ``D``, ``Lh`` hold per variant the
continuous states, the discrete states and the held outputs of discrete
blocks; ``LOG`` the logged series, ``LOG[(j * lanes + lane) * rows + row]``
for column ``j`` (``t``, then the signals); ``T``/``TN`` the run-time tables
and their row counts; ``LC`` the per-variant parameters (one row per lane
constant); ``EXF``/``EXC`` blocks' own C functions (:mod:`.c_extern`). A
single run returns at the first step whose states are not finite (its
index), a batch run records that step per variant in ``KBAD`` and goes on.
-2 means a Python callback raised, -4 a block's own C function failed.

Blocks whose code does not trace are *Python-only* (see
:func:`blocks.core.compile.trace.trace_block`): a single run calls them back
through ``cb`` (their discrete state stays in Python); a batch run refuses them.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from . import c_extern, c_split
from .c_emit import PRELUDE, CEmitter, literal
from .loop_spec import LoopSpec, finite_sum, stage_blocks
from .run_params import run_time_params
from ..errors import DiagramError
from ..util.gcpause import gc_paused
from .trace import BoundTrace, Graph, TraceError, trace_block

__all__ = ["Generated", "RUN_TYPES", "generate"]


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
    # (block, attribute) of each P[j]; attribute None: not read (the block's values folded)
    run_params: list[tuple[int, str | None]] = field(default_factory=list)
    externs: list[int] = field(default_factory=list)  # blocks with a C update (EXF[i], EXC[i])
    buckets: list[int] = field(default_factory=list)  # interp tables with a bucket table (.c_split)


def _trace(b, call, bound, *args, tk=None):
    try:
        return bound.call(call, *args, tk=tk)
    except TraceError as exc:
        raise _Untraceable(b, str(exc)) from None


class _Untraceable(Exception):
    def __init__(self, b, why):
        super().__init__(why)
        self.b, self.why = b, why


#: the C types of ``dv_run``'s arguments (an FMU's Model Exchange copy of the loop,
#: in the same file, leaves them out)
RUN_TYPES = """typedef int (*dv_cb)(int64_t b, int64_t kind, double t, const double *x, \
const double *u, double *out);
typedef int (*dv_ext)(void *, int64_t, double, const double *, const double *, double *);
typedef struct dv_args {
  int64_t lanes; double *X; double *D; double *Lh; double *LOG; int64_t rows;
  const double *const *T; const int64_t *TN; const double *LC; int64_t *KBAD; dv_cb cb;
  const double *U; double *Y; int64_t klast; const double *P;
  const dv_ext *EXF; void *const *EXC;
} dv_args;
"""
#: ``dv_args``' members, unpacked into locals of the same names at the top of ``dv_run``
_ARGS = ("const int64_t lanes = a->lanes; double *X = a->X; double *D = a->D; "
         "double *Lh = a->Lh; double *LOG = a->LOG; const int64_t rows = a->rows;\n  "
         "const double *const *T = a->T; const int64_t *TN = a->TN; const double *LC = a->LC; "
         "int64_t *KBAD = a->KBAD; dv_cb cb = a->cb;\n  "
         "const double *U = a->U; double *Y = a->Y; const int64_t klast = a->klast; "
         "const double *P = a->P; const dv_ext *EXF = a->EXF; void *const *EXC = a->EXC;")


def generate(spec: LoopSpec, *, inputs: dict[int, str] | None = None,
             outputs: list[int] | None = None, refuse_python_only: str | None = None,
             params: dict[int, dict[str, str]] | None = None, time: str | None = None,
             derivatives: str | None = None, run_params: bool = False) -> Generated:
    """C source of the loop of ``spec`` (see the module docstring); blocks must be initialized.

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

    ``run_params``: every float attribute of a block is read from ``P`` at run time
    (:mod:`.run_params`; ``Generated.run_params`` lists them), so new values reuse the
    compiled loop. Blocks with C functions of their own (:mod:`.c_extern`) call them,
    except with ``inputs`` or ``refuse_python_only``."""
    schedule = spec.schedule
    inputs = inputs or {}
    params = dict(params or {})
    notes: list[str] = []
    externs: dict[int, c_extern.CExtern] = {}
    python_only = _python_only(schedule, spec.lanes, inputs,
                               None if refuse_python_only or inputs else externs)
    order: list[tuple[int, str]] = []
    if run_params:
        skip = (set(python_only) | set(params) | set(externs)
                | {schedule.producer(j)[0] for j in inputs})
        extra, order = run_time_params(schedule.blocks, skip, spec.lanes)
        quiet = set(extra)
        params.update(extra)
    else:
        quiet = set()
    refuse = refuse_python_only or ("batch runs on the C backend" if spec.batch else None)
    if refuse and python_only:
        b, why = next(iter(python_only.items()))
        blk = schedule.blocks[b]
        raise DiagramError(f"backend c: block '{blk.name}' ({blk.type_name}) has no C form "
                           f"({why}); {refuse} needs C forms for every block"
                           + ("; run this batch with backend python" if refuse_python_only is None
                              else ""))
    ports = _Ports(inputs, outputs or [], time or "(double)k * H", derivatives)
    while True:
        try:
            gen = _generate(spec, python_only, ports, params, list(externs))
            gen.notes += notes
            gen.params = params
            # a block whose values were folded after all keeps its places in P, unread
            gen.run_params = [(b, a if b in quiet else None) for b, a in order]
            return gen
        except _Untraceable as exc:  # traced alone but not in place: call it back
            if exc.b in quiet:  # traced alone with symbols, not in place: fold its values
                quiet.discard(exc.b)
                params.pop(exc.b)
                continue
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
            externs.pop(exc.b, None)  # called back instead: no C functions of its own to pass


def _python_only(schedule, lanes, inputs, externs: dict | None) -> dict[int, str]:
    """The blocks whose code does not trace alone, and why (an input's feeder is not traced);
    the blocks with a C update of their own go into ``externs`` (None: none are wanted)."""
    probe = Graph(lanes)
    feeders = {schedule.producer(j)[0] for j in inputs}
    python_only: dict[int, str] = {}
    for b, blk in enumerate(schedule.blocks):
        ext = None if externs is None or b in feeders else c_extern.extern_of(blk)
        if isinstance(ext, c_extern.CExtern):
            externs[b] = ext
            continue
        why = ext if ext is not None else None if b in feeders else trace_block(blk, probe)
        if why is not None:
            python_only[b] = why
    return python_only


@dataclass(frozen=True)
class _Ports:
    """What the loop reads and writes besides its states and log (an FMU's interface)."""
    inputs: dict[int, str]
    outputs: list[int]
    time: str
    derivatives: str | None


@gc_paused  # a large graph is many small objects: no cycles to collect
def _generate(spec: LoopSpec, python_only, ports: _Ports, params, externs) -> Generated:
    blocks = spec.schedule.blocks
    g = Graph(spec.lanes)
    feeders = {spec.schedule.producer(j)[0] for j in ports.inputs}
    bound = {b: BoundTrace(blocks[b]) for b in range(len(blocks))
             if b not in python_only and b not in feeders and b not in externs}
    for b, attrs in params.items():  # after BoundTrace saved them: restored after
        for attr, c in (attrs.items() if b in bound else ()):
            setattr(blocks[b], attr, g.leaf(c))
    try:
        return _CLoopWriter(spec, g, python_only, bound, ports, externs).write()
    finally:
        for bt in bound.values():
            bt.restore()


class _CLoopWriter:
    """The C of one loop, traced block by block into ``self.em`` (see :func:`generate`)."""

    def __init__(self, spec: LoopSpec, g: Graph, python_only, bound, ports: _Ports, externs):
        self.spec, self.g, self.ports, self.python_only = spec, g, ports, python_only
        self.externs, self.bound = {b: i for i, b in enumerate(externs)}, bound
        self.s = s = spec.schedule
        self.blocks = blocks = s.blocks
        self.em = CEmitter(batch=spec.batch, hoist="P[")
        self.plain = (not python_only and not externs
                      and ports == _Ports({}, [], "(double)k * H", None))
        self.kernel = spec.batch and self.plain and c_split.vector_libm()
        # a lane kernel's update at a hit reuses what the outputs there computed (c_split)
        self.at_hits: dict[int, dict] = {}
        self.discrete = [b for b in range(len(blocks)) if blocks[b].is_discrete]
        self.continuous = [b for b in range(len(blocks)) if blocks[b].continuous.names]
        self.held = [s.signal_of[(b, o)] for b in self.discrete
                     for o in range(len(blocks[b].outputs))]
        self.held_var = {j: f"L{i}" for i, j in enumerate(self.held)}
        self.d_layout = [(b, len(blocks[b].discrete.initial)) for b in self.discrete
                         if b not in python_only]
        self.d_var: dict[int, list[str]] = {}
        pos = 0
        for b, n in self.d_layout:
            self.d_var[b] = [f"d{pos + i}" for i in range(n)]
            pos += n
        self.nx = s.n_states
        self.sig: dict[int, object] = {}                 # signal index -> node of its value
        self.fed = {s.producer(j)[0]: g.leaf(c) for j, c in ports.inputs.items()}  # block -> leaf
        self.poison = g.leaf("DV_UNAVAILABLE")           # an input not computed yet here
        for j, v in self.held_var.items():
            self.sig[j] = g.leaf(v)
        self.x_leaf = [g.leaf(f"x{n}") for n in range(self.nx)]
        self.d_tuple = {b: tuple(g.leaf(v) for v in self.d_var[b]) for b in self.d_var}
        self.n_cb = 0
        self.t_major = g.leaf("t")

    # -- one block's values
    def states(self, b, xs):
        off = self.s.state_offset[b]
        return tuple(xs[off:off + len(self.blocks[b].continuous.names)])

    def inputs(self, b):
        return tuple(self.sig.get(j, self.poison) for j in self.s.input_signals[b])

    def check_poison(self, b, nodes):
        if not any(v is self.poison for v in self.inputs(b)):
            return
        stack, seen = list(nodes), set()
        while stack:
            n = stack.pop()
            if n is self.poison:
                raise _Untraceable(b, "an output uses an input it does not declare as "
                                   "direct feedthrough")
            if id(n) not in seen:
                seen.add(id(n))
                stack.extend(n.args)

    def callback(self, b, kind, tvar, xs):
        """C lines calling block b back; returns the C names of its results."""
        blk, em = self.blocks[b], self.em
        i = self.n_cb
        self.n_cb += 1
        nout = len(blk.outputs) if kind == 0 else (len(blk.continuous.names) if kind == 1 else 0)
        us = [em.expr(n) if n is not self.poison else "0.0" for n in self.inputs(b)]
        em.line(f"double cbu{i}[{max(1, len(us))}] = {{{', '.join(us) or '0.0'}}};")
        xv = [em.expr(n) for n in self.states(b, xs)] if blk.continuous.names else []
        em.line(f"double cbx{i}[{max(1, len(xv))}] = {{{', '.join(xv) or '0.0'}}};")
        em.line(f"double cbo{i}[{max(1, nout)}];")
        em.line(f"if (cb({b}, {kind}, {tvar}, cbx{i}, cbu{i}, cbo{i})) return -2;")
        return [f"cbo{i}[{o}]" for o in range(nout)]

    def extern(self, b, which, tvar, xs, n):
        """C lines calling block b's own C function (c_extern); the C names of its results."""
        self.n_cb += 1
        us = [None if v is self.poison else self.em.expr(v) for v in self.inputs(b)]
        if None in us and any(p.feedthrough for p in self.blocks[b].outputs):  # else u NULL
            raise _Untraceable(b, "some of its inputs are not computed where its outputs are")
        return c_extern.emit_call(self.em.line, 2 * self.externs[b] + which, self.externs[b],
                                  self.n_cb, tvar, [self.em.expr(v) for v in self.states(b, xs)],
                                  None if None in us else us, n)

    def outputs(self, b, tnode, xs, tvar):
        blk = self.blocks[b]
        if b in self.fed:
            return [self.fed[b]]
        if b in self.python_only:
            return [self.g.leaf(c) for c in self.callback(b, 0, tvar, xs)]
        if b in self.externs:  # a discrete one's outputs are its state (c_extern)
            return (list(self.d_tuple[b]) if blk.is_discrete else
                    [self.g.leaf(c) for c in self.extern(b, 1, tvar, xs, len(blk.outputs))])
        x = self.d_tuple[b] if blk.is_discrete else self.states(b, xs)
        nodes = _trace(b, "output", self.bound[b], tnode, x, self.inputs(b), tk=self.t_major)
        self.check_poison(b, nodes)
        return list(nodes)

    # -- the step, part by part
    def write(self) -> Generated:
        self.em.indent = "      "
        self.em.line(f"const double t = {self.ports.time};")
        self._major_outputs()
        major_sig = dict(self.sig)
        self._fmu_outputs_and_log()
        self._finite_check()
        self.em.line("if (k == klast) break;")
        self._discrete_updates()
        self.sig = dict(major_sig)
        self._stages()
        nd = sum(n for _, n in self.d_layout)
        source = self._function(nd, len(self.held))
        return Generated(source, self.g, self.python_only, self.d_layout, self.held, self.nx,
                         1 + len(self.spec.log_signals), externs=list(self.externs),
                         buckets=c_split.bucketed(source))

    def _at_hit(self, b, always: str | None = None, reuse: bool = False):
        """Open the block at its sample hits (``always``: what opens it at every step)."""
        ratio = self.spec.ratios[b]
        if ratio > 1:
            self.em.line(f"if (k % {ratio} == 0) {{")
        elif always is not None:
            self.em.line(always)
        else:
            return False
        self.em.push(self.at_hits.get(ratio) if reuse and self.kernel else None)
        self.em.indent += "  "
        return True

    def _close(self, keep: int = 0) -> None:
        self.em.indent = self.em.indent[:-2]
        known = self.em.pop()
        if keep > 1 and self.kernel:
            self.at_hits.setdefault(keep, {}).update(known)
        self.em.line("}")

    def _major_outputs(self) -> None:
        """Outputs in sorted order at the major step (discrete ones into held variables)."""
        s, em = self.s, self.em
        for b in s.order:
            blk = self.blocks[b]
            if not blk.outputs:
                continue
            if blk.is_discrete:
                opened = self._at_hit(b)
                outs = self.outputs(b, self.t_major, self.x_leaf, "t")
                cs = [em.expr(n) for n in outs]
                for o, c in enumerate(cs):
                    em.line(f"{self.held_var[s.signal_of[(b, o)]]} = {c};")
                if opened:
                    self._close(keep=self.spec.ratios[b])
            else:
                for o, n in enumerate(self.outputs(b, self.t_major, self.x_leaf, "t")):
                    self.sig[s.signal_of[(b, o)]] = n

    def _fmu_outputs_and_log(self) -> None:
        em, sig, every = self.em, self.sig, self.spec.log_every
        if self.ports.outputs:
            em.line("if (Y) {")
            em.push()
            for i, j in enumerate(self.ports.outputs):
                em.line(f"  Y[{i}] = {em.expr(sig[j])};")
            em.pop()
            em.line("}")
        em.line("if (LOG) {" if every == 1 else f"if (LOG && k % {every} == 0) {{")
        em.push()
        em.indent += "  "
        em.line(f"double *r = LOG + lane * rows + k / {every};")
        em.line("r[0] = t;")
        for i, j in enumerate(self.spec.log_signals):
            em.line(f"r[{i + 1} * lanes * rows] = {em.expr(sig[j])};")
        self._close()

    def _finite_check(self) -> None:
        """The test of the states and held outputs: a single run returns, a batch marks."""
        watch = [f"x{n}" for n in range(self.nx)] + [self.held_var[j] for j in self.held]
        if watch:
            self.em.line(f"if (!isfinite({finite_sum(watch)})) {{")
            self.em.line("  if (KBAD[lane] < 0) KBAD[lane] = k;" if self.spec.batch
                         else "  return k;")
            self.em.line("}")

    def _discrete_updates(self) -> None:
        em = self.em
        for b in self.discrete:
            self._at_hit(b, always="{", reuse=True)
            if b in self.python_only:
                self.callback(b, 2, "t", self.x_leaf)
            elif b in self.externs:
                for v, c in zip(self.d_var[b], self.extern(b, 0, "t", (), len(self.d_var[b]))):
                    em.line(f"{v} = {c};")
            else:
                new = _trace(b, "update", self.bound[b], self.t_major, self.d_tuple[b],
                             self.inputs(b))
                self.check_poison(b, new)
                cs = [em.expr(n) for n in new]
                own = set(self.d_var[b])
                if any(c in own and c != v for v, c in zip(self.d_var[b], cs)):
                    # a state moves to another (a shift register): read all before writing
                    for i, c in enumerate(cs):
                        em.line(f"const double dnew{b}_{i} = {c};")
                    cs = [f"dnew{b}_{i}" for i in range(len(cs))]
                for v, c in zip(self.d_var[b], cs):
                    em.line(f"{v} = {c};")
            self._close()

    def _stages(self) -> None:
        """The Runge-Kutta stages and the step of the states."""
        em, tab, h, nx = self.em, self.spec.tableau, self.spec.dt, self.nx
        minor, _ = stage_blocks(self.s, self.blocks, self.continuous)
        for i in range(len(tab.c)):
            if i == 0:
                tnode, xs, tvar = self.t_major, self.x_leaf, "t"
            else:
                tvar = f"ts{i}"
                em.line(f"const double {tvar} = t + {literal(tab.c[i] * h)};")
                tnode = self.g.leaf(tvar)
                names = []
                for n in range(nx):
                    terms = [f"{literal(a * h)} * k{j}_{n}" for j, a in enumerate(tab.a[i])
                             if a != 0.0]
                    em.line(f"const double xs{i}_{n} = x{n} + {' + '.join(terms)};")
                    names.append(f"xs{i}_{n}")
                xs = [self.g.leaf(v) for v in names]
                for b in minor:
                    for o, n in enumerate(self.outputs(b, tnode, xs, tvar)):
                        self.sig[self.s.signal_of[(b, o)]] = n
            for b in self.continuous:
                self._derivatives(b, i, tnode, xs, tvar)
        for n in range(nx):
            terms = " + ".join((f"{literal(w)} * " if w != 1.0 else "") + f"k{i}_{n}"
                               for i, w in enumerate(tab.b_num))
            em.line(f"x{n} = x{n} + {literal(h / tab.b_den)} * ({terms});")

    def _derivatives(self, b, stage, tnode, xs, tvar) -> None:
        em, derivatives = self.em, self.ports.derivatives
        if b in self.python_only:
            cs = self.callback(b, 1, tvar, xs)
        elif b in self.externs:
            cs = self.extern(b, 0, tvar, xs, len(self.blocks[b].continuous.names))
        else:
            nodes = _trace(b, "derivatives", self.bound[b], tnode, self.states(b, xs),
                           self.inputs(b), tk=self.t_major)
            self.check_poison(b, nodes)
            cs = [em.expr(n) for n in nodes]
        off = self.s.state_offset[b]
        for m, c in enumerate(cs):
            em.line(f"const double k{stage}_{off + m} = {c};")
            if derivatives and stage == 0:
                em.line(f"{derivatives}[{off + m}] = k0_{off + m};")

    def _function(self, nd: int, nl: int) -> str:
        """``dv_run``: per-variant loads and stores around the step loop (a large step in
        parts: :mod:`blocks.core.compile.c_split`)."""
        nx = self.nx
        head, sizes = [PRELUDE, "#include <stdlib.h>", RUN_TYPES], (nx, nd, nl)
        if self.kernel:
            return c_split.lane_kernel(head, _ARGS, literal(self.spec.dt), self.em.lines, sizes,
                                       len(self.g.lane_consts), True, self.em.hoisted,
                                       n_tables=len(self.g.tables))
        if len(self.em.lines) > c_split.SPLIT_LINES and self.plain:
            return c_split.split_function(head, _ARGS, literal(self.spec.dt), self.em.lines,
                                          sizes, len(self.g.lane_consts), self.em.hoisted)
        L = [PRELUDE, RUN_TYPES + "int64_t dv_run(int64_t k0, int64_t k1, const dv_args *a)\n{",
             "  " + _ARGS,
             f"  const double H = {literal(self.spec.dt)};",
             "  (void)X; (void)D; (void)Lh; (void)T; (void)TN; (void)LC; (void)KBAD; (void)cb; "
             "(void)rows; (void)LOG; (void)U; (void)Y; (void)P; (void)EXF; (void)EXC;",
             *self.em.hoisted,
             "  for (int64_t lane = 0; lane < lanes; lane++) {"]
        L += [f"    double {v}{i} = {a}[lane * {m} + {i}];"
              for v, a, m in (("x", "X", nx), ("d", "D", nd), ("L", "Lh", nl)) for i in range(m)]
        L += [f"    const double c{c} = LC[{c} * lanes + lane];"
              for c in range(len(self.g.lane_consts))]
        L += ["    int64_t k;", "    for (k = k0; k < k1; k++) {"]
        L += self.em.lines
        L.append("    }")
        L += [f"    {a}[lane * {m} + {i}] = {v}{i};"
              for v, a, m in (("x", "X", nx), ("d", "D", nd), ("L", "Lh", nl)) for i in range(m)]
        L += ["  }", "  return -1;", "}"]
        return "\n".join(L) + "\n"

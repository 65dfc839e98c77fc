"""Generate the fixed-step simulation loop of a compiled diagram as Python code.

The schedule is known before the run, so it is turned once into a flat
function: every signal is a local variable, every block method a closure
variable, and the Runge-Kutta stages are unrolled over the states. The hot
path has no dictionary look-ups, no loops over blocks and no allocations
beyond the small argument tuples of the block calls.

Semantics (as Simulink's fixed-step ode1/ode2/ode4):

1. at ``t_k = k*h`` all outputs are evaluated in sorted order; a discrete
   block at a sample hit computes its outputs from its inputs, otherwise the
   value held since its last hit is used (zero-order hold);
2. the signals are logged (every ``log_every``-th step);
3. discrete blocks at a hit update their state from the inputs at ``t_k``;
4. all continuous states are integrated together over ``[t_k, t_k + h]``,
   with the continuous part of the diagram evaluated afresh at each stage.
"""
from __future__ import annotations

import hashlib
import importlib.util
import itertools
import linecache
import re
import sys
from typing import NamedTuple

from ..model import expressions, ops
from . import loop_names as names
from .loop_spec import SOLVERS, Tableau  # noqa: F401 (re-exported)
from .loop_spec import LoopSpec, finite_sum, stage_blocks

__all__ = ["GeneratedLoop", "generate", "MAX_OPTIMIZED_LINES", "MAX_NESTING", "build"]


class GeneratedLoop(NamedTuple):
    """The output of :func:`generate`: the source of ``make``, the values it binds and the
    :func:`~blocks.core.compile.batch_trace.fingerprint` of each discrete block traced."""
    source: str
    values: dict
    traced: dict


def _tuple(names: list[str]) -> str:
    if not names:
        return "E"
    return "(" + ", ".join(names) + ("," if len(names) == 1 else "") + ")"


def _targets(names: list[str]) -> str:
    return ", ".join(names) + ("," if len(names) == 1 else "")


def generate(spec: LoopSpec) -> GeneratedLoop:
    """Source of ``make(**functions) -> run_chunk``, and the values it binds.

    ``run_chunk(k0, k1, X, D, L, append)`` advances steps ``k0 <= k < k1``
    (the output pass of ``spec.last_step`` is done, its integration is not) and
    returns ``(k_bad, X, D, L)``; ``k_bad`` is -1, or in a single run the
    step whose signals were not finite. ``X`` holds the continuous states,
    ``D`` the discrete state tuples, ``L`` the held outputs of discrete
    blocks.

    A single run that is not ``checked`` is rewritten by :mod:`blocks.core.compile.python_passes`
    (same values, less work). A batch run (``optimize``, ``check_chunks``) checks its
    states only at the end of the chunk and returns ``k1 - 1`` if one is not finite
    (the caller re-runs the chunk checked at every step). With ``check_chunks`` a
    single run checks the states only
    at the end of the chunk (a NaN or inf in a state stays one) and the held
    outputs at their sample hits, and ``k_bad`` is then only some step of the
    chunk: the caller re-runs the chunk checked at every step to find it.
    ``optimize=False`` leaves out the rewriting: each block's values keep a
    statement of their own, so an exception's line names its block.

    A batch run's discrete blocks without expressions are traced into numpy lines
    (:mod:`blocks.core.compile.batch_trace`) with ``trace_discrete``.
    """
    return _LoopWriter(spec).write()


class _LoopWriter:
    """The lines of one loop (:func:`generate`), written step by step into ``self.L``."""

    def __init__(self, spec: LoopSpec):
        self.spec = spec
        self.s = s = spec.schedule
        self.blocks = blocks = s.blocks
        self.sig = [names.signal(j) for j in range(len(s.signal_names))]
        self.discrete = [b for b in range(len(blocks)) if blocks[b].is_discrete]
        self.continuous = [b for b in range(len(blocks)) if blocks[b].continuous.names]
        self.held = [s.signal_of[(b, o)] for b in self.discrete
                     for o in range(len(blocks[b].outputs))]
        self.xs = [f"x{i}" for i in range(s.n_states)]
        # Batch runs (arrays of variants) skip work that cannot change a value: an
        # inlined output nothing reads, a block recomputed at a Runge-Kutta stage
        # from inputs that are held over the step, and a repeated call of a
        # function on one state variable. The values are the same bits.
        self.lean = spec.batch and not spec.checked
        self.single = not spec.batch and not spec.checked  # rewritten by the passes at the end
        # a batch checks its states at the chunk's end (a NaN or inf in a state stays one)
        # and returns k1 - 1 when one is not finite: the caller re-runs the chunk checked
        self.lane_chunks = self.lean and spec.check_chunks and spec.optimize
        self.check_chunks = self.single and spec.check_chunks
        self.used = {self.sig[j] for j in spec.log_signals} | {
            self.sig[j] for b in range(len(blocks)) for j in s.input_signals[b]}
        self.values: dict = {}
        # a single run reads the blocks' float attributes of its inlined expressions at
        # the start of each chunk (``Q_i = BK_j.name``): a new value needs no new loop
        self.live: dict | None = None if spec.batch else {}
        self.traced: dict = {}
        self.minor, self.constant = stage_blocks(s, blocks, self.continuous)
        self.hits: dict = {}  # traced discrete blocks: batch_trace.Traced
        if self.lean and spec.optimize and spec.trace_discrete and spec.lanes:
            self._trace_discrete(spec.lanes)
        if self.lean:
            self._drop_invariant_stage_blocks()
        self.L: list[str] = []

    # -- names of one block's values
    def states(self, b: int, prefix: str) -> list[str]:
        off = self.s.state_offset[b]
        return [f"{prefix}{off + i}" for i in range(len(self.blocks[b].continuous.names))]

    def block_x(self, b: int, prefix: str) -> str:
        return f"d{b}" if self.blocks[b].is_discrete else _tuple(self.states(b, prefix))

    def block_u(self, b: int) -> str:
        return _tuple([self.sig[j] for j in self.s.input_signals[b]])

    def outputs(self, b: int) -> list[str]:
        return [self.sig[self.s.signal_of[(b, o)]] for o in range(len(self.blocks[b].outputs))]

    def expression_names(self, b: int, prefix: str, tvar: str) -> dict[str, str]:
        blk = self.blocks[b]
        m = {"t": tvar, "tk": "t"}
        m.update({p.name: self.sig[j] for p, j in zip(blk.inputs, self.s.input_signals[b])})
        m.update(zip(blk.continuous.names, self.states(b, prefix)))
        return m

    # -- what the batch loop leaves out or traces
    def _trace_discrete(self, lanes: int) -> None:
        from . import batch_trace as lanetrace  # batch runs only: ``import blocks`` skips it
        s, sig = self.s, self.sig
        at = {b: i for i, b in enumerate(s.order)}
        for b in self.discrete:
            blk = self.blocks[b]
            # its update is computed with its outputs: its inputs must be known there
            ready = all(p in self.constant or at[p] < at[b]
                        for p in (s.producer(j)[0] for j in s.input_signals[b]))
            if blk.outputs and not blk.output_expr and ready:
                got = lanetrace.trace_discrete(
                    blk, b, lanes, [sig[j] for j in s.input_signals[b]],
                    [f"d{b}_{i}" for i in range(len(blk.discrete.initial))], self.values)
                if got is not None:
                    self.hits[b] = got
                    self.traced[b] = lanetrace.fingerprint(blk)

    def _drop_invariant_stage_blocks(self) -> None:
        """Leave out of the stages the blocks whose inputs are held over the step."""
        s, blocks = self.s, self.blocks
        invariant = set(self.held)  # signals that keep their major-step value over the stages
        for b in s.order:
            blk = blocks[b]
            outs = [s.signal_of[(b, o)] for o in range(len(blk.outputs))]
            pure = (blk.output_expr and not blk.is_discrete and not blk.continuous.names
                    and all("t" not in expressions.names_in(blk, e)
                            for e in blk.output_expr.values()))
            if b in self.constant or (pure and all(j in invariant for j in s.input_signals[b])):
                invariant.update(outs)
        self.minor = [b for b in self.minor if not all(s.signal_of[(b, o)] in invariant
                                                       for o in range(len(blocks[b].outputs)))]

    # -- block calls
    def call(self, b: int, kind: str, targets: list[str], prefix: str, tvar: str,
             ind: str) -> list[str]:
        """Lines computing a block's outputs or derivatives into ``targets``."""
        blk = self.blocks[b]
        if kind == "output" and b in self.hits:  # its update is computed here too
            n = len(blk.discrete.initial)
            lines = [f"{ind}{_targets([f'd{b}_{i}' for i in range(n)])} = d{b}"] if n else []
            lines += [ind + line for line in self.hits[b].lines]
            return lines + [f"{ind}{v} = {e}" for v, e in zip(targets, self.hits[b].outputs)]
        exprs, fn = ((blk.output_expr, names.output_call(b)) if kind == "output"
                     else (blk.derivative_expr, names.derivatives_call(b)))
        if exprs:
            m = self.expression_names(b, prefix, tvar)
            lines = [f"{ind}{v} = {expressions.inline(blk, e, m, self.values, self.live)}"
                     for v, e in zip(targets, exprs.values())
                     if not (self.lean and kind == "output" and v not in self.used)]
        else:
            lines = [f"{ind}{_targets(targets)} = {fn}({tvar}, {self.block_x(b, prefix)}, "
                     f"{self.block_u(b)})"]
        if self.spec.checked:
            lines.append(f"{ind}chk(k, {tvar}, {b}, '{kind}', {_tuple(targets)})")
        return lines

    def call_output(self, b: int, prefix: str, tvar: str, ind: str) -> list[str]:
        return self.call(b, "output", self.outputs(b), prefix, tvar, ind)

    def call_derivs(self, b: int, prefix: str, tvar: str, stage: int) -> list[str]:
        ks = [names.derivative(stage, int(x[1:])) for x in self.states(b, "x")]
        return self.call(b, "derivative", ks, prefix, tvar, "        ")

    # -- the loop, part by part
    def write(self) -> GeneratedLoop:
        L = self.L
        values_at = self._head()
        major_at = len(L)
        self._major_outputs()
        self._log()
        self._finite_check()
        last_pass = L[major_at:]
        if not self.single:
            L.append(f"            if k == {self.spec.last_step}:")
            L.append("                break")
        self._discrete_updates()
        L.extend("    " + line for line in self._stages(major_at))
        self._tail(last_pass)
        L[self.chunk_at:self.chunk_at] = expressions.live_reads(self.live, self.values, " " * 8)
        L[values_at:values_at] = [f"    {key} = V['{key}']" for key in self.values]
        source = "\n".join(L) + "\n"
        values = self.values
        if self.spec.optimize and len(L) <= MAX_OPTIMIZED_LINES:
            if self.single:
                source = _optimize(source)
            elif self.lean:
                source, values = _optimize_lanes(source, values)
        return GeneratedLoop(source, values, self.traced)

    def _head(self) -> int:
        """``make``'s and ``run_chunk``'s first lines up to the loop; where the values go."""
        L, sig, blocks, h = self.L, self.sig, self.blocks, self.spec.dt
        L.append("def make(" + ", ".join(
            [names.output_call(b) for b in range(len(blocks))]
            + [names.derivatives_call(b) for b in self.continuous]
            + [names.update_call(b) for b in self.discrete]
            + ["isfinite", "chk", "bad", "ops", "V"]) + "):")
        L.append("    E = ()")
        L.extend(f"    F_{n} = ops.{n}" for n in expressions.FUNCTIONS)
        if self.hits:
            L.extend(["    F_asin = ops.asin", "    F_interp = ops.interp"])
        values_at = len(L)
        L.append(f"    H = {h!r}")
        L.append("    def run_chunk(k0, k1, X, D, L, append):")
        self.chunk_at = len(L)
        if self.xs:
            L.append(f"        {_targets(self.xs)} = X")
        if self.discrete:
            L.append(f"        {_targets([f'd{b}' for b in self.discrete])} = D")
        if self.held:
            L.append(f"        {_targets([sig[j] for j in self.held])} = L")
        others = [sig[j] for j in range(len(sig)) if j not in set(self.held)]
        if others:
            L.append(f"        {' = '.join(others)} = 0.0")
        L.append("        k = k0")
        for b in sorted(self.constant):
            L.extend(self.call_output(b, "x", "k0 * H", "        "))
        if self.check_chunks and self.held:
            L.append("        bad = False")
        if self.single:  # the last step (outputs only) after the loop: no test in every step
            L.append(f"        for k in range(k0, min(k1, {self.spec.last_step})):")
        else:
            L.append("        for k in range(k0, k1):")
        L.append(f"            t = k * {h!r}")
        return values_at

    def _returned(self) -> str:
        return (f"{_tuple(self.xs)}, {_tuple([f'd{b}' for b in self.discrete])}, "
                f"{_tuple([self.sig[j] for j in self.held])}")

    def _major_outputs(self) -> None:
        """Every block's outputs at ``t_k``, in sorted order (discrete ones at their hits)."""
        L, blocks = self.L, self.blocks
        for b in self.s.order:
            if not blocks[b].outputs or b in self.constant:
                continue
            ind = "            "
            if blocks[b].is_discrete and self.spec.ratios[b] > 1:
                L.append(f"{ind}if k % {self.spec.ratios[b]} == 0:")
                ind += "    "
            L.extend(self.call_output(b, "x", "t", ind))
            if self.lean and blocks[b].is_discrete:  # held outputs change only here
                L.append(f"{ind}fin = isfinite({finite_sum(self.outputs(b))})")
                L.append(f"{ind}if not fin.all():")
                L.append(f"{ind}    bad(k, fin)")
            if self.check_chunks and blocks[b].is_discrete and blocks[b].outputs:
                L.append(f"{ind}if not isfinite({finite_sum(self.outputs(b))}):")
                L.append(f"{ind}    bad = True")

    def _log(self) -> None:
        logged = _tuple(["t"] + [self.sig[j] for j in self.spec.log_signals])
        if self.spec.log_every == 1:
            self.L.append(f"            append({logged})")
        else:
            self.L.append(f"            if k % {self.spec.log_every} == 0:")
            self.L.append(f"                append({logged})")

    def _finite_check(self) -> None:
        """The every-step test of the states (and held outputs) of a loop checking each step."""
        watch = self.xs + ([] if self.lean else [self.sig[j] for j in self.held])
        if not watch or self.spec.checked or self.check_chunks or self.lane_chunks:
            return
        expr = finite_sum(watch)
        if self.spec.batch:
            self.L.append(f"            fin = isfinite({expr})")
            self.L.append("            if not fin.all():")
            self.L.append("                bad(k, fin)")
        else:
            self.L.append(f"            if not isfinite({expr}):")
            self.L.append(f"                return k, {self._returned()}")

    def _discrete_updates(self) -> None:
        L = self.L
        for b in self.discrete:
            ind = "            "
            if self.spec.ratios[b] > 1:
                L.append(f"{ind}if k % {self.spec.ratios[b]} == 0:")
                ind += "    "
            if b in self.hits:
                L.append(f"{ind}d{b} = {_tuple(self.hits[b].update)}")
            else:
                L.append(f"{ind}d{b} = {names.update_call(b)}(t, d{b}, {self.block_u(b)})")
            if self.spec.checked:
                L.append(f"{ind}chk(k, t, {b}, 'state', d{b})")

    def _stages(self, major_at: int) -> list[str]:
        """The Runge-Kutta stages, unrolled, indented 8 spaces (shifted into the loop)."""
        body: list[str] = []
        tab, h, n_states = self.spec.tableau, self.spec.dt, self.s.n_states
        for i in range(len(tab.c)):
            stage: list[str] = []
            if i == 0:
                prefix, tvar = "x", "t"
            else:
                prefix, tvar = "xs", "ts"
                body.append(f"        ts = t + {tab.c[i] * h!r}")
                for n in range(n_states):
                    terms = [f"{a * h!r} * {names.derivative(j, n)}"
                             for j, a in enumerate(tab.a[i]) if a != 0.0]
                    body.append(f"        xs{n} = x{n} + " + " + ".join(terms))
                for b in self.minor:
                    stage.extend(self.call_output(b, prefix, tvar, "        "))
            for b in self.continuous:
                stage.extend(self.call_derivs(b, prefix, tvar, i))
            if self.lean and i == 0:  # the major-step outputs and the first stage share x
                major = self.L[major_at:]
                hoist, lines = _share_calls(major + stage, "x", " " * 12)
                self.L[major_at:] = hoist + lines[:len(major)]
                stage = lines[len(major):]
            elif self.lean:
                hoist, stage = _share_calls(stage, "xs", " " * 8)
                stage = hoist + stage
            body.extend(stage)
        for n in range(n_states):
            terms = " + ".join((f"{w!r} * " if w != 1.0 else "") + names.derivative(i, n)
                               for i, w in enumerate(tab.b_num))
            body.append(f"        x{n} = x{n} + {h / tab.b_den!r} * ({terms})")
        return body

    def _tail(self, last_pass: list[str]) -> None:
        """After the loop: a single run's last step, the end-of-chunk checks, the return."""
        L, xs, held, ret = self.L, self.xs, self.held, self._returned()
        if self.single:
            L.append(f"        if k1 > {self.spec.last_step}:")
            L.append(f"            k = {self.spec.last_step}")
            L.append(f"            t = k * {self.spec.dt!r}")
            L.extend(last_pass)
        if self.check_chunks and (xs or held):
            tests = (["bad"] if held else []) + ([f"not isfinite({finite_sum(xs)})"] if xs else [])
            L.append(f"        if {' or '.join(tests)}:")
            L.append(f"            return k1 - 1, {ret}")
        if self.lane_chunks and xs:
            L.append(f"        if not isfinite({finite_sum(xs)}).all():")
            L.append(f"            return k1 - 1, {ret}")
        L.append(f"        return -1, {ret}")
        L.append("    return run_chunk")


#: Longest generated loop (lines) the passes rewrite: they take about 0.3 ms a line
#: and grow a little faster than linearly, so a very large diagram keeps the plain
#: loop rather than waiting seconds for it (same values either way).
MAX_OPTIMIZED_LINES = 2000
#: deepest bracket nesting of a rewritten loop that is kept: Python's parser stops at
#: 200 (a safety net: the passes forward values at most 8 deep)
MAX_NESTING = 100


#: the code a rewritten loop depends on besides its source (a change there rewrites again)
# the passes' modules located, not imported (``import blocks`` skips them)
_REWRITE_SOURCES = (__file__, *(importlib.util.find_spec(f"{__package__}.{name}").origin
                                for name in ("python_passes", "value_numbering", "dead_stores",
                                             "ast_facts", "loop_names")),
                    expressions.__file__,
                    ops.__file__)


def _optimize(source: str) -> str:
    """:func:`_rewrite`, kept in the user cache (``loops`` folder) keyed by the loop's
    source, the Python version and the rewriting code: a rerun of the same diagram
    reads the same text instead of running the passes again (10-20 ms)."""
    from ..util import usercache
    name = usercache.key(sys.version, source, usercache.source_stamp(*_REWRITE_SOURCES))
    raw = usercache.read("loops", name + ".py")
    if raw is not None:
        digest, _, text = raw.partition(b"\n")
        if digest.decode("ascii", "replace") == hashlib.sha256(text).hexdigest():
            return text.decode()
    out = _rewrite(source)
    data = out.encode()
    usercache.write("loops", name + ".py", hashlib.sha256(data).hexdigest().encode() + b"\n" + data)
    return out


def _rewrite(source: str) -> str:
    """The single-run loop rewritten by :mod:`blocks.core.compile.python_passes` (floats: inline forms),
    or the plain loop (the same values) when the rewrite nests too deep to compile."""
    local = {f"F_{n}": n for n in expressions.FUNCTIONS}
    fold = {name: getattr(ops.SCALAR, n) for name, n in local.items()}
    from . import python_passes as passes  # only single runs are rewritten: ``import blocks`` skips it
    try:
        out = passes.optimize(source, "run_chunk", set(local) | {"isfinite"}, local, fold)
    except RecursionError:
        return source
    return out if _nesting(out) <= MAX_NESTING else source


def _optimize_lanes(source: str, values: dict) -> tuple[str, dict]:
    """The batch loop rewritten by :mod:`blocks.core.compile.batch_passes`, or as it is (the same
    values) when the rewrite nests too deep to compile."""
    from . import batch_passes as lanepasses  # only batch runs: ``import blocks`` skips it
    try:
        out = lanepasses.optimize(source, values)
    except RecursionError:
        return source, values
    return out if _nesting(out[0]) <= MAX_NESTING else (source, values)


def _nesting(text: str) -> int:
    """The deepest nesting of brackets in ``text`` (generated code: no brackets in strings)."""
    depth = deepest = 0
    for m in _BRACKET.finditer(text):
        depth += 1 if m.group() in "([{" else -1
        deepest = max(deepest, depth)
    return deepest


_BRACKET = re.compile(r"[()\[\]{}]")


_SHARED = re.compile(r"F_(sin|cos|tan|tanh|exp|sqrt|abs|sign|floor|bipolar_sigmoid)"
                     r"\((xs?\d+)\)")


def _share_calls(lines: list[str], prefix: str, indent: str) -> tuple[list[str], list[str]]:
    """Lines computing once each call ``F_f(v)`` that ``lines`` make more than once on a
    state variable ``v`` (``prefix`` + digits), and ``lines`` using them instead."""
    counts: dict[str, int] = {}
    for line in lines:
        for m in _SHARED.finditer(line):
            if re.fullmatch(prefix + r"\d+", m.group(2)):
                counts[m.group(0)] = counts.get(m.group(0), 0) + 1
    shared = [c for c, n in counts.items() if n > 1]
    names = {c: "C_" + c[2:].replace("(", "_").rstrip(")") for c in shared}
    out = []
    for line in lines:
        for c in shared:
            line = line.replace(c, names[c])
        out.append(line)
    return [f"{indent}{names[c]} = {c}" for c in shared], out


_BUILDS = itertools.count()


def build(generated: GeneratedLoop, schedule, ops, chk, bad):
    """Compile the output of :func:`generate` and bind it to the schedule's blocks."""
    source, values = generated.source, generated.values
    namespace: dict = {}
    # a unique name in linecache: tracebacks (and run.failures) can read the lines
    filename = names.loop_file(schedule.diagram.name, next(_BUILDS))
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    code = compile(source, filename, "exec")
    exec(code, namespace)  # our own generated source, not user input
    fns = {}
    for b, block in enumerate(schedule.blocks):
        fns[names.output_call(b)] = block.output
        if block.continuous.names:
            fns[names.derivatives_call(b)] = block.derivatives
        if block.is_discrete:
            fns[names.update_call(b)] = block.update
    fns.update(isfinite=ops.isfinite, chk=chk, bad=bad, ops=ops, V=values)
    make = namespace["make"]
    # positionally: CPython matches each keyword against every parameter name, which
    # is quadratic in the 20,000 arguments of a 10,000-block diagram
    params = make.__code__.co_varnames[:make.__code__.co_argcount]
    return make(*[fns[p] for p in params])

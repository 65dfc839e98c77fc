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
from dataclasses import dataclass
from pathlib import Path

from ..model import expressions, ops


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


def _tuple(names: list[str]) -> str:
    if not names:
        return "E"
    return "(" + ", ".join(names) + ("," if len(names) == 1 else "") + ")"


def _targets(names: list[str]) -> str:
    return ", ".join(names) + ("," if len(names) == 1 else "")


def generate(schedule, tableau: Tableau, h: float, ratios: dict[int, int], log_signals: list[int],
             log_every: int, last_step: int, batch: bool = False, checked: bool = False,
             check_chunks: bool = False, optimize: bool = True,
             traced: dict | None = None, lanes: int | None = None) -> str:
    """Source of ``make(**functions) -> run_chunk``, and the values it binds.

    ``run_chunk(k0, k1, X, D, L, append)`` advances steps ``k0 <= k < k1``
    (the output pass of ``last_step`` is done, its integration is not) and
    returns ``(k_bad, X, D, L)``; ``k_bad`` is -1, or in a single run the
    step whose signals were not finite. ``X`` holds the continuous states,
    ``D`` the discrete state tuples, ``L`` the held outputs of discrete
    blocks. ``ratios`` maps each discrete block to its period in steps.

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
    (:mod:`blocks.core.compile.batch_trace`) when ``traced`` is a dict (and ``lanes`` the number
    of variants); it receives the :func:`lanetrace.fingerprint` of each block traced.
    """
    s = schedule
    blocks = s.blocks
    sig = [f"s{j}" for j in range(len(s.signal_names))]
    discrete = [b for b in range(len(blocks)) if blocks[b].is_discrete]
    continuous = [b for b in range(len(blocks)) if blocks[b].continuous.names]
    held = [s.signal_of[(b, o)] for b in discrete for o in range(len(blocks[b].outputs))]
    xs = [f"x{i}" for i in range(s.n_states)]
    # Batch runs (arrays of variants) skip work that cannot change a value: an
    # inlined output nothing reads, a block recomputed at a Runge-Kutta stage
    # from inputs that are held over the step, and a repeated call of a
    # function on one state variable. The values are the same bits.
    lean = batch and not checked
    single = not batch and not checked  # rewritten by the passes at the end
    # a batch checks its states at the chunk's end (a NaN or inf in a state stays one)
    # and returns k1 - 1 when one is not finite: the caller re-runs the chunk checked
    lane_chunks = lean and check_chunks and optimize
    check_chunks = single and check_chunks
    used = {sig[j] for j in log_signals} | {sig[j] for b in range(len(blocks))
                                            for j in s.input_signals[b]}

    def states(b: int, prefix: str) -> list[str]:
        off = s.state_offset[b]
        return [f"{prefix}{off + i}" for i in range(len(blocks[b].continuous.names))]

    def block_x(b: int, prefix: str) -> str:
        return f"d{b}" if blocks[b].is_discrete else _tuple(states(b, prefix))

    def block_u(b: int) -> str:
        return _tuple([sig[j] for j in s.input_signals[b]])

    def outputs(b: int) -> list[str]:
        return [sig[s.signal_of[(b, o)]] for o in range(len(blocks[b].outputs))]

    values: dict = {}

    def names(b: int, prefix: str, tvar: str) -> dict[str, str]:
        m = {"t": tvar, "tk": "t"}
        m.update({p.name: sig[j] for p, j in zip(blocks[b].inputs, s.input_signals[b])})
        m.update(zip(blocks[b].continuous.names, states(b, prefix)))
        return m

    minor, constant = stage_blocks(s, blocks, continuous)
    hits: dict[int, lanetrace.Traced] = {}  # traced discrete blocks
    if lean and optimize and traced is not None and lanes:
        from . import batch_trace as lanetrace  # batch runs only: ``import blocks`` skips it
        at = {b: i for i, b in enumerate(s.order)}
        for b in discrete:
            blk = blocks[b]
            # its update is computed with its outputs: its inputs must be known there
            ready = all(p in constant or at[p] < at[b]
                        for p in (s.producer(j)[0] for j in s.input_signals[b]))
            if blk.outputs and not blk.output_expr and ready:
                got = lanetrace.trace_discrete(
                    blk, b, lanes, [sig[j] for j in s.input_signals[b]],
                    [f"d{b}_{i}" for i in range(len(blk.discrete.initial))], values)
                if got is not None:
                    hits[b] = got
                    traced[b] = lanetrace.fingerprint(blk)

    def call(b: int, kind: str, targets: list[str], prefix: str, tvar: str,
             ind: str) -> list[str]:
        """Lines computing a block's outputs or derivatives into ``targets``."""
        blk = blocks[b]
        if kind == "output" and b in hits:  # its update is computed here too
            n = len(blk.discrete.initial)
            lines = [f"{ind}{_targets([f'd{b}_{i}' for i in range(n)])} = d{b}"] if n else []
            lines += [ind + line for line in hits[b].lines]
            return lines + [f"{ind}{v} = {e}" for v, e in zip(targets, hits[b].outputs)]
        exprs, fn = ((blk.output_expr, f"o{b}") if kind == "output"
                     else (blk.derivative_expr, f"f{b}"))
        if exprs:
            m = names(b, prefix, tvar)
            lines = [f"{ind}{v} = {expressions.inline(blk, e, m, values)}"
                     for v, e in zip(targets, exprs.values())
                     if not (lean and kind == "output" and v not in used)]
        else:
            lines = [f"{ind}{_targets(targets)} = {fn}({tvar}, {block_x(b, prefix)}, "
                     f"{block_u(b)})"]
        if checked:
            lines.append(f"{ind}chk(k, {tvar}, {b}, '{kind}', {_tuple(targets)})")
        return lines

    def call_output(b: int, prefix: str, tvar: str, ind: str) -> list[str]:
        return call(b, "output", outputs(b), prefix, tvar, ind)

    def call_derivs(b: int, prefix: str, tvar: str, stage: int) -> list[str]:
        ks = [f"k{stage}_{name[1:]}" for name in states(b, "x")]
        return call(b, "derivative", ks, prefix, tvar, "        ")

    if lean:
        invariant = set(held)  # signals that keep their major-step value over the stages
        for b in s.order:
            blk = blocks[b]
            outs = [s.signal_of[(b, o)] for o in range(len(blk.outputs))]
            pure = (blk.output_expr and not blk.is_discrete and not blk.continuous.names
                    and all("t" not in expressions.names_in(blk, e)
                            for e in blk.output_expr.values()))
            if b in constant or (pure and all(j in invariant for j in s.input_signals[b])):
                invariant.update(outs)
        minor = [b for b in minor if not all(s.signal_of[(b, o)] in invariant
                                             for o in range(len(blocks[b].outputs)))]

    L = []
    L.append("def make(" + ", ".join(
        [f"o{b}" for b in range(len(blocks))] + [f"f{b}" for b in continuous]
        + [f"u{b}" for b in discrete] + ["isfinite", "chk", "bad", "ops", "V"]) + "):")
    L.append("    E = ()")
    L.extend(f"    F_{n} = ops.{n}" for n in expressions.FUNCTIONS)
    if hits:
        L.extend(["    F_asin = ops.asin", "    F_interp = ops.interp"])
    values_at = len(L)
    L.append(f"    H = {h!r}")
    L.append("    def run_chunk(k0, k1, X, D, L, append):")
    if xs:
        L.append(f"        {_targets(xs)} = X")
    if discrete:
        L.append(f"        {_targets([f'd{b}' for b in discrete])} = D")
    if held:
        L.append(f"        {_targets([sig[j] for j in held])} = L")
    others = [sig[j] for j in range(len(sig)) if j not in set(held)]
    if others:
        L.append(f"        {' = '.join(others)} = 0.0")
    L.append("        k = k0")
    for b in sorted(constant):
        L.extend(call_output(b, "x", "k0 * H", "        "))
    ret = (f"{_tuple(xs)}, {_tuple([f'd{b}' for b in discrete])}, "
           f"{_tuple([sig[j] for j in held])}")
    if check_chunks and held:
        L.append("        bad = False")
    if single:  # the last step (outputs only) after the loop: no test in every step
        L.append(f"        for k in range(k0, min(k1, {last_step})):")
    else:
        L.append("        for k in range(k0, k1):")
    L.append(f"            t = k * {h!r}")
    major_at = len(L)
    for b in s.order:
        if not blocks[b].outputs or b in constant:
            continue
        ind = "            "
        if blocks[b].is_discrete and ratios[b] > 1:
            L.append(f"{ind}if k % {ratios[b]} == 0:")
            ind += "    "
        L.extend(call_output(b, "x", "t", ind))
        if lean and blocks[b].is_discrete:  # held outputs change only here
            L.append(f"{ind}fin = isfinite({' + '.join(outputs(b))})")
            L.append(f"{ind}if not fin.all():")
            L.append(f"{ind}    bad(k, fin)")
        if check_chunks and blocks[b].is_discrete and blocks[b].outputs:
            L.append(f"{ind}if not isfinite({' + '.join(outputs(b))}):")
            L.append(f"{ind}    bad = True")
    logged = ["t"] + [sig[j] for j in log_signals]
    if log_every == 1:
        L.append(f"            append({_tuple(logged)})")
    else:
        L.append(f"            if k % {log_every} == 0:")
        L.append(f"                append({_tuple(logged)})")
    watch = xs + ([] if lean else [sig[j] for j in held])
    if watch and not checked and not check_chunks and not lane_chunks:
        expr = " + ".join(watch)
        if batch:
            L.append(f"            fin = isfinite({expr})")
            L.append("            if not fin.all():")
            L.append("                bad(k, fin)")
        else:
            L.append(f"            if not isfinite({expr}):")
            L.append(f"                return k, {ret}")
    last_pass = L[major_at:]
    if not single:
        L.append(f"            if k == {last_step}:")
        L.append("                break")
    for b in discrete:
        ind = "            "
        if ratios[b] > 1:
            L.append(f"{ind}if k % {ratios[b]} == 0:")
            ind += "    "
        if b in hits:
            L.append(f"{ind}d{b} = {_tuple(hits[b].update)}")
        else:
            L.append(f"{ind}d{b} = u{b}(t, d{b}, {block_u(b)})")
        if checked:
            L.append(f"{ind}chk(k, t, {b}, 'state', d{b})")
    # Runge-Kutta stages, unrolled. Body lines below are indented 8 spaces and
    # shifted into the loop at the end.
    body: list[str] = []
    tab = tableau
    for i in range(len(tab.c)):
        stage: list[str] = []
        if i == 0:
            prefix, tvar = "x", "t"
        else:
            prefix, tvar = "xs", "ts"
            body.append(f"        ts = t + {tab.c[i] * h!r}")
            for n in range(s.n_states):
                terms = [f"{a * h!r} * k{j}_{n}" for j, a in enumerate(tab.a[i]) if a != 0.0]
                body.append(f"        xs{n} = x{n} + " + " + ".join(terms))
            for b in minor:
                stage.extend(call_output(b, prefix, tvar, "        "))
        for b in continuous:
            stage.extend(call_derivs(b, prefix, tvar, i))
        if lean and i == 0:  # the major-step outputs and the first stage share x
            major = L[major_at:]
            hoist, lines = _share_calls(major + stage, "x", " " * 12)
            L[major_at:] = hoist + lines[:len(major)]
            stage = lines[len(major):]
        elif lean:
            hoist, stage = _share_calls(stage, "xs", " " * 8)
            stage = hoist + stage
        body.extend(stage)
    for n in range(s.n_states):
        terms = " + ".join((f"{w!r} * " if w != 1.0 else "") + f"k{i}_{n}"
                           for i, w in enumerate(tab.b_num))
        body.append(f"        x{n} = x{n} + {h / tab.b_den!r} * ({terms})")
    L.extend("    " + line for line in body)
    if single:
        L.append(f"        if k1 > {last_step}:")
        L.append(f"            k = {last_step}")
        L.append(f"            t = k * {h!r}")
        L.extend(last_pass)
    if check_chunks and (xs or held):
        tests = (["bad"] if held else []) + ([f"not isfinite({' + '.join(xs)})"] if xs else [])
        L.append(f"        if {' or '.join(tests)}:")
        L.append(f"            return k1 - 1, {ret}")
    if lane_chunks and xs:
        L.append(f"        if not isfinite({' + '.join(xs)}).all():")
        L.append(f"            return k1 - 1, {ret}")
    L.append(f"        return -1, {ret}")
    L.append("    return run_chunk")
    L[values_at:values_at] = [f"    {key} = V['{key}']" for key in values]
    source = "\n".join(L) + "\n"
    if single and optimize and len(L) <= MAX_OPTIMIZED_LINES:
        source = _optimize(source)
    elif lean and optimize and len(L) <= MAX_OPTIMIZED_LINES:
        source, values = _optimize_lanes(source, values)
    return source, values


#: Longest generated loop (lines) the passes rewrite: they take about 0.3 ms a line
#: and grow a little faster than linearly, so a very large diagram keeps the plain
#: loop rather than waiting seconds for it (same values either way).
MAX_OPTIMIZED_LINES = 2000
#: deepest bracket nesting of a rewritten loop that is kept: Python's parser stops at
#: 200 (a safety net: the passes forward values at most 8 deep)
MAX_NESTING = 100


#: the code a rewritten loop depends on besides its source (a change there rewrites again)
# the passes module located, not imported (``import blocks`` skips it)
_REWRITE_SOURCES = (__file__, importlib.util.find_spec(f"{__package__}.python_passes").origin,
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


def build(generated: tuple[str, dict], schedule, ops, chk, bad):
    """Compile the output of :func:`generate` and bind it to the schedule's blocks."""
    source, values = generated
    namespace: dict = {}
    # a unique name in linecache: tracebacks (and plugins.run_failure) can read the lines
    filename = f"<divesim schedule of {schedule.diagram.name} #{next(_BUILDS)}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    code = compile(source, filename, "exec")
    exec(code, namespace)  # our own generated source, not user input
    fns = {}
    for b, block in enumerate(schedule.blocks):
        fns[f"o{b}"] = block.output
        if block.continuous.names:
            fns[f"f{b}"] = block.derivatives
        if block.is_discrete:
            fns[f"u{b}"] = block.update
    fns.update(isfinite=ops.isfinite, chk=chk, bad=bad, ops=ops, V=values)
    make = namespace["make"]
    # positionally: CPython matches each keyword against every parameter name, which
    # is quadratic in the 20,000 arguments of a 10,000-block diagram
    params = make.__code__.co_varnames[:make.__code__.co_argcount]
    return make(*[fns[p] for p in params])

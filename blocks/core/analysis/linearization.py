"""Trim and linearisation of blocks and diagrams (python-control systems, imported
when one is built: the loop check of ``divesim run`` uses the plain matrices).

For analysis a diagram is read as a continuous system: its continuous states
are the states, and a discrete block is evaluated as its output function with
its discrete state frozen at the initial value (the "frozen-gain" linear
picture of a sampled or adaptive controller at the start of a run).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from ..model import ops as _ops
from ..model.block import Block
from ..model.diagram import Diagram
from ..errors import UserError, did_you_mean
from ..run.simulator import RunContext

__all__ = ["EPS", "block_jacobian", "linearize_block", "trim_block", "resolve_point",
           "diagram_function", "trim_diagram", "linearize_diagram", "loop_gain",
           "loop_gain_matrices", "closed_loop_poles", "operating_value", "block_point",
           "nonsmooth", "label", "describe"]

EPS = 1e-6  # relative central-difference step


def _central(f, z0: np.ndarray) -> np.ndarray:
    z0 = np.asarray(z0, dtype=float)
    f0 = np.asarray(f(z0), dtype=float)
    J = np.zeros((f0.size, z0.size))
    for i in range(z0.size):
        h = EPS * max(1.0, abs(z0[i]))
        zp, zm = z0.copy(), z0.copy()
        zp[i] += h
        zm[i] -= h
        J[:, i] = (np.asarray(f(zp)) - np.asarray(f(zm))) / (2 * h)
    return J


def block_jacobian(block: Block, x, u, t: float = 0.0, numeric: bool = False):
    """(A, B, C, D) of a block at (x, u): analytic if the block has one."""
    x = np.asarray(x, dtype=float)
    u = np.asarray(u, dtype=float)
    if block.jacobian is not None and not numeric:
        return tuple(np.asarray(m, dtype=float) for m in block.jacobian(t, tuple(x), tuple(u)))
    n, m = x.size, u.size

    def fx(z):
        return block.derivatives(t, tuple(z[:n]), tuple(z[n:])) if n else ()

    def gx(z):
        return block.output(t, tuple(z[:n]), tuple(z[n:]))

    z0 = np.concatenate([x, u])
    F = _central(fx, z0) if n else np.zeros((0, n + m))
    G = _central(gx, z0)
    return F[:, :n], F[:, n:], G[:, :n], G[:, n:]


def linearize_block(block: Block, x=None, u=None, t: float = 0.0,
                    numeric: bool = False) -> control.StateSpace:
    """The block linearised at (x, u) as a named ``control.StateSpace``."""
    x = np.asarray(block.continuous.initial if x is None else x, dtype=float)
    u = np.zeros(len(block.inputs)) if u is None else np.asarray(u, dtype=float)
    A, B, C, D = block_jacobian(block, x, u, t, numeric)
    import control
    return control.ss(A, B, C, D, name=block.name,
                      states=list(block.continuous.names) or None,
                      inputs=[p.name for p in block.inputs],
                      outputs=[p.name for p in block.outputs])


def trim_block(block: Block, fixed_x: dict[str, float] | None = None,
               fixed_u: dict[str, float] | None = None,
               target_dx: dict[str, float] | None = None, t: float = 0.0):
    """An operating point: states and inputs where the derivatives equal ``target_dx``.

    Names in ``fixed_x``/``fixed_u`` are held; the rest are solved for (least
    squares). Raises :class:`UserError` when no exact trim exists.
    """
    xs = list(block.continuous.names)
    us = [p.name for p in block.inputs]
    fixed_x, fixed_u, target_dx = dict(fixed_x or {}), dict(fixed_u or {}), dict(target_dx or {})
    for name in fixed_x:
        if name not in xs:
            raise UserError(f"block '{block.name}' has no state '{name}'{did_you_mean(name, xs)}")
    for name in fixed_u:
        if name not in us:
            raise UserError(f"block '{block.name}' has no input '{name}'{did_you_mean(name, us)}")
    x0 = np.array([fixed_x.get(n, 0.0) for n in xs])
    u0 = np.array([fixed_u.get(n, 0.0) for n in us])
    free = [("x", i) for i, n in enumerate(xs) if n not in fixed_x] + \
           [("u", i) for i, n in enumerate(us) if n not in fixed_u]
    target = np.array([target_dx.get(n, 0.0) for n in xs])

    def unpack(z):
        x, u = x0.copy(), u0.copy()
        for (kind, i), v in zip(free, z):
            (x if kind == "x" else u)[i] = v
        return x, u

    def residual(z):
        x, u = unpack(z)
        return np.asarray(block.derivatives(t, tuple(x), tuple(u)), dtype=float) - target

    if free:
        from scipy import optimize  # 0.2-0.5 s to import: only when a trim is solved
        sol = optimize.least_squares(residual, np.zeros(len(free)), xtol=1e-15, ftol=1e-15,
                                     gtol=1e-15)
        z = sol.x
    else:
        z = np.zeros(0)
    x, u = unpack(z)
    res = float(np.max(np.abs(residual(z)))) if xs else 0.0
    if res > 1e-8:
        raise UserError(f"no trim of block '{block.name}' with {fixed_x or ''} {fixed_u or ''} "
                        f"and derivatives {target_dx or 'zero'}: the best point leaves a "
                        f"residual of {res:.3g} (e.g. a rate above what the block can reach)")
    return dict(zip(xs, x)), dict(zip(us, u))


def resolve_point(sched, ref: str) -> tuple[list[tuple[int, int]], int]:
    """A linearisation point "block.port": the input ports it stands for, as
    (block index, input index), and the signal arriving there.

    An input port is that one branch; an output port is its signal, i.e. every
    input it is wired to.
    """
    index = {b.name: i for i, b in enumerate(sched.blocks[:sched.n_diagram_blocks])}
    name, _, port = ref.rpartition(".")
    if not name or not port:
        hint = next((f" (e.g. {b.name}.{b.inputs[0].name})" for b in sched.blocks if b.inputs), "")
        raise UserError(f"point '{ref}': write BLOCK.PORT{hint}, a block's input or output port")
    if name not in index:
        ports = sorted(a for a in sched.diagram.aliases if a.rpartition(".")[0] == name)
        if ports:  # a subsystem's declared port that it does not have
            raise UserError(f"point '{ref}': subsystem '{name}' has no port '{port}' "
                            f"(its ports: {', '.join(ports)})")
        raise UserError(f"point '{ref}': no block '{name}'{did_you_mean(name, index)}")
    b = index[name]
    ins = [p.name for p in sched.blocks[b].inputs]
    outs = [p.name for p in sched.blocks[b].outputs]
    if port in ins:
        i = ins.index(port)
        return [(b, i)], sched.input_signals[b][i]
    if port in outs:
        sig = sched.signal_of[(b, outs.index(port))]
        ports = [(db, di) for db, sigs in enumerate(sched.input_signals)
                 for di, s in enumerate(sigs) if s == sig]
        return ports, sig
    raise UserError(f"point '{ref}': block '{name}' has no port '{port}'"
                    f"{did_you_mean(port, ins + outs)}")


def diagram_function(diagram: Diagram, inject: Sequence[str] = (), open_at: str | None = None,
                     open_value: float = 0.0):
    """f(x, w) -> (xdot, signals, inputs) of a diagram read as a continuous system.

    ``inject`` names points (see :func:`resolve_point`); the values ``w`` are
    added to the signals arriving there (as Simulink's linearisation input
    points). ``open_at`` names one more point where the loop is opened: the
    ports there read ``open_value`` plus the last entry of ``w`` instead of
    their signal. ``inputs(b)`` gives the values block ``b``'s inputs saw.
    """
    sched = diagram.compile()
    blocks = sched.blocks
    points = [resolve_point(sched, ref)[0] for ref in inject]
    opened = resolve_point(sched, open_at)[0] if open_at else []
    added: dict[tuple[int, int], list[int]] = {}
    for k, ports in enumerate(points):
        for key in ports:
            added.setdefault(key, []).append(k)
    for blk in blocks:
        blk.bind_ops(_ops.SCALAR)

    for blk in blocks:
        blk.initialize(RunContext(1e-3, 1.0, 0, blk.name))
    frozen = {b: tuple(blk.discrete.initial) for b, blk in enumerate(blocks) if blk.is_discrete}

    def inputs(b, sig, w):
        u = [sig[j] for j in sched.input_signals[b]]
        for i in range(len(u)):
            if (b, i) in opened:
                u[i] = open_value + w[len(points)]
            for k in added.get((b, i), ()):
                u[i] += w[k]
        return tuple(u)

    def states(b, x):
        off = sched.state_offset[b]
        return tuple(x[off:off + len(blocks[b].continuous.names)])

    sources = {b for b, blk in enumerate(blocks) if not blk.inputs and not blk.continuous.names}

    def f(x, w=(), t=0.0, lam=1.0):
        w = tuple(w) + (0.0,) * (len(points) + bool(opened) - len(w))
        sig = [0.0] * len(sched.signal_names)
        for b in sched.order:
            blk = blocks[b]
            if blk.outputs:
                xb = frozen[b] if blk.is_discrete else states(b, x)
                scale = lam if b in sources else 1.0
                for o, v in enumerate(blk.output(t, xb, inputs(b, sig, w))):
                    sig[sched.signal_of[(b, o)]] = scale * v
        xdot = np.zeros(sched.n_states)
        for b, blk in enumerate(blocks):
            if blk.continuous.names:
                off = sched.state_offset[b]
                xdot[off:off + len(blk.continuous.names)] = blk.derivatives(
                    t, states(b, x), inputs(b, sig, w))
        return xdot, sig, (lambda b: inputs(b, sig, w))

    return f, sched


#: Largest |derivative| a trim may leave.
TRIM_TOL = 1e-8


def trim_diagram(diagram: Diagram, t: float = 0.0, fixed: dict[str, float] | None = None,
                 guess: Sequence[float] | None = None, continuation: int = 0):
    """Continuous states where the diagram's derivatives vanish (at time ``t``).

    ``fixed`` holds named states ("block.state") at given values. Starts from
    ``guess`` (or the initial state); raises :class:`UserError` when no trim exists.
    With ``continuation = N`` the sources (blocks without inputs or states) are
    scaled by 0, 1/N, ..., 1 and each trim starts from the previous one: this
    follows the operating point that grows out of the state at rest, where a
    saturated initial guess would be a flat spot (and a far guess another
    equilibrium).
    """
    f, sched = diagram_function(diagram)
    names = sched.state_names
    fixed = dict(fixed or {})
    for n in fixed:
        if n not in names:
            raise UserError(f"no state '{n}'{did_you_mean(n, names)}")
    x0 = np.array([v for b in sched.blocks for v in b.continuous.initial], float) \
        if guess is None else np.array(guess, float)
    for n, v in fixed.items():
        x0[names.index(n)] = v
    free = [i for i, n in enumerate(names) if n not in fixed]

    def residual(z, lam=1.0):
        x = x0.copy()
        x[free] = z
        return f(x, (), t, lam)[0]

    if not free:
        return dict(zip(names, x0))

    z = x0[free]
    for lam in (np.linspace(0.0, 1.0, continuation + 1) if continuation else [1.0]):
        # a continuation follows its path by Newton steps only: where they stall (a
        # saturated input is a flat spot) the path is lost, said at once
        z = _root(residual, z, lam, fallback=not continuation)
        res = float(np.max(np.abs(residual(z, lam)))) if names else 0.0
        if res > TRIM_TOL:
            at = f" at source scale {lam:.3g}" if continuation else ""
            raise UserError(f"no trim of diagram '{diagram.name}'{at} (residual {res:.3g})")
    x = x0.copy()
    x[free] = z
    return dict(zip(names, x))


def _root(residual, z0: np.ndarray, lam: float, fallback: bool = True) -> np.ndarray:
    """A zero of ``residual(z, lam)`` near ``z0``: damped Newton steps on a forward-difference
    Jacobian while they converge (no scipy import: a first run's checks start faster); where
    they stall, their last iterate if it is within :data:`TRIM_TOL`, else scipy's
    ``least_squares`` from ``z0`` (with ``fallback``; without it, the last iterate)."""
    z = np.array(z0, dtype=float)
    r = np.asarray(residual(z, lam), dtype=float)
    for _ in range(60):
        size = float(np.max(np.abs(r))) if r.size else 0.0
        if not np.isfinite(size):
            break
        if size <= 1e-14:
            return z
        h = np.sqrt(np.finfo(float).eps) * np.maximum(1.0, np.abs(z))
        J = np.empty((r.size, z.size))
        for i in range(z.size):
            zi = z.copy()
            zi[i] += h[i]
            J[:, i] = (np.asarray(residual(zi, lam), dtype=float) - r) / h[i]
        step = np.linalg.lstsq(J, -r, rcond=None)[0]
        for scale in 0.5 ** np.arange(12):  # halve the step until the residual shrinks
            zn = z + scale * step
            rn = np.asarray(residual(zn, lam), dtype=float)
            if np.max(np.abs(rn)) < size:
                break
        else:
            break
        z, r = zn, rn
    if not fallback or (np.all(np.isfinite(r)) and float(np.max(np.abs(r), initial=0.0)) <= TRIM_TOL):
        return z  # stalled at round-off, inside the trim's tolerance: no search from z0
    from scipy import optimize  # 0.2-0.5 s to import: only when Newton does not converge
    return optimize.least_squares(residual, z0, xtol=1e-15, ftol=1e-15, gtol=1e-15,
                                  args=(lam,)).x


def _measure(sched, ref: str):
    """g(signals, inputs) -> the value at point ``ref``: what an input port sees
    (its signal plus any injection there), or an output port's signal."""
    ports, sig = resolve_point(sched, ref)
    name, _, port = ref.rpartition(".")
    block = next(b for b in sched.blocks if b.name == name)
    if port in [p.name for p in block.inputs]:
        b, i = ports[0]
        return lambda signals, inputs: inputs(b)[i]
    return lambda signals, inputs: signals[sig]


def _jacobian(f, sched, x0, m, measures, t, lam=1.0):
    n = sched.n_states

    def full(z):
        xdot, sig, inputs = f(z[:n], z[n:], t, lam)
        return np.concatenate([xdot, [g(sig, inputs) for g in measures]])

    J = _central(full, np.concatenate([x0, np.zeros(m)]))
    return J[:n, :n], J[:n, n:], J[n:, :n], J[n:, n:]


def _x0(sched, x):
    if x is None:
        return np.array([v for b in sched.blocks for v in b.continuous.initial], float)
    return np.asarray(x, float)


def linearize_diagram(diagram: Diagram, inputs: Sequence[str], outputs: Sequence[str],
                      x=None, t: float = 0.0) -> control.StateSpace:
    """Linearise a diagram from input points to output points, by central differences.

    Points are "block.port" (:func:`resolve_point`): an input is added to the
    signal arriving there; an output reads an output port's signal, or what an
    input port sees.
    """
    f, sched = diagram_function(diagram, inputs)
    measures = [_measure(sched, o) for o in outputs]
    A, B, C, D = _jacobian(f, sched, _x0(sched, x), len(inputs), measures, t)
    import control
    return control.ss(A, B, C, D, name=diagram.name,
                      states=[label(n) for n in sched.state_names] or None,
                      inputs=[label(n) for n in inputs], outputs=[label(n) for n in outputs])


def loop_gain(diagram: Diagram, point: str, x=None, t: float = 0.0) -> control.StateSpace:
    """The loop gain L at ``point``, the loop opened there (negative-feedback sign).

    The ports at ``point`` read an external ``w`` instead of their signal, and
    ``L = -dv/dw`` where ``v`` is the signal that would arrive there: with the
    loop closed, the sensitivity at ``point`` is ``1/(1 + L)``.
    """
    A, B, C, D, sched = loop_gain_matrices(diagram, point, x, t)
    import control
    return control.ss(A, B, C, D, name=f"L_{label(point)}",
                      states=[label(n) for n in sched.state_names] or None,
                      inputs=[label(point) + "_in"], outputs=[label(point) + "_back"])


def loop_gain_matrices(diagram: Diagram, point: str, x=None, t: float = 0.0):
    """``(A, B, C, D, schedule)`` of :func:`loop_gain` (the signs already negated).

    The opened ports carry the value the closed loop has there at ``x``
    (:func:`operating_value`), so every block is linearised where the closed
    loop operates, as Simulink does.
    """
    v0 = operating_value(diagram, point, x, t)
    f, sched = diagram_function(diagram, (), open_at=point, open_value=v0)
    _, sig = resolve_point(sched, point)
    A, B, C, D = _jacobian(f, sched, _x0(sched, x), 1, [lambda s, _i: s[sig]], t)
    return A, B, -C, -D, sched


def closed_loop_poles(diagram: Diagram, x=None, t: float = 0.0,
                      lam: float = 1.0) -> tuple[np.ndarray, object]:
    """Eigenvalues and eigenvectors of the whole diagram's Jacobian d xdot / dx at ``x``
    (the sources scaled by ``lam``, as in :func:`trim_diagram`)."""
    f, sched = diagram_function(diagram)
    A = _jacobian(f, sched, _x0(sched, x), 0, [], t, lam)[0]
    if A.size == 0:
        return np.zeros(0), np.zeros((0, 0))
    return np.linalg.eig(A)


def operating_value(diagram: Diagram, point: str, x=None, t: float = 0.0) -> float:
    """The value arriving at ``point`` (an input port's signal, or an output port's)
    with the loop closed, at the states ``x``."""
    f, sched = diagram_function(diagram)
    _, sig = resolve_point(sched, point)
    return float(f(_x0(sched, x), (), t)[1][sig])


def block_point(diagram: Diagram, name: str, x=None, t: float = 0.0):
    """(states, inputs) of block ``name`` at the diagram's states ``x``: where the
    block operates in the closed loop (a discrete block's frozen initial state)."""
    f, sched = diagram_function(diagram)
    b = next(i for i, blk in enumerate(sched.blocks) if blk.name == name)
    x = _x0(sched, x)
    inputs = f(x, (), t)[2]
    blk = sched.blocks[b]
    if blk.is_discrete:
        xb = tuple(blk.discrete.initial)
    else:
        off = sched.state_offset[b]
        xb = tuple(x[off:off + len(blk.continuous.names)])
    return xb, tuple(inputs(b))


def nonsmooth(diagram: Diagram, x=None, t: float = 0.0, names=None) -> list[str]:
    """Blocks (of ``names``, default all) that sit on a non-smooth point at the states
    ``x``: "block 'sat' is at its upper limit 24 (input 35)".

    A block tells through an optional method ``kink(t, x, u)`` returning a short
    text (where it is, which side) or None; its slope read by differences there
    is one side's, often 0, so a margin computed from it means nothing.
    """
    f, sched = diagram_function(diagram)
    x = _x0(sched, x)
    inputs = f(x, (), t)[2]
    wanted = set(diagram.blocks if names is None else names)
    out = []
    for b, blk in enumerate(sched.blocks[:sched.n_diagram_blocks]):
        kink = getattr(blk, "kink", None)
        if blk.name not in wanted or not callable(kink):
            continue
        if blk.is_discrete:
            xb = tuple(blk.discrete.initial)
        else:
            off = sched.state_offset[b]
            xb = tuple(x[off:off + len(blk.continuous.names)])
        text = kink(t, xb, tuple(inputs(b)))
        if text:
            out.append(f"block '{blk.name}' {text}")
    return out


def label(name: str) -> str:
    """A python-control signal name for "block.port" (dots are not allowed there)."""
    return name.replace(".", "_")


def describe(sys: control.StateSpace) -> str:
    """A text report: A, B, C, D, poles (damping, natural frequency), zeros, ranks."""
    import control
    np.set_printoptions(precision=5, suppress=True, linewidth=110)
    lines = [f"states:  {', '.join(sys.state_labels)}",
             f"inputs:  {', '.join(sys.input_labels)}",
             f"outputs: {', '.join(sys.output_labels)}",
             f"A =\n{sys.A}", f"B =\n{sys.B}", f"C =\n{sys.C}", f"D =\n{sys.D}", "poles:"]
    for p in sys.poles():
        wn = abs(p)
        zeta = -p.real / wn if wn > 0 else float("nan")
        lines.append(f"  {p.real:+.5f}{p.imag:+.5f}j   damping {zeta:.4f}   wn {wn:.5f} rad/s")
    try:
        zeros = control.zeros(sys)
    except Exception:  # python-control needs slycot for some MIMO systems
        zeros = np.array([])
    lines.append("transmission zeros: " + (", ".join(f"{z:.5g}" for z in zeros) or "none"))
    ctrb = np.linalg.matrix_rank(control.ctrb(sys.A, sys.B)) if sys.nstates else 0
    obsv = np.linalg.matrix_rank(control.obsv(sys.A, sys.C)) if sys.nstates else 0
    lines.append(f"controllability rank {ctrb} of {sys.nstates}; observability rank {obsv} "
                 f"of {sys.nstates}")
    return "\n".join(lines)

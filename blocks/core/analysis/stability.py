"""The generic closed-loop check, run by ``divesim check`` (and before ``run``) on
every diagram with a feedback loop and continuous states, whatever its blocks
(native, or an FMU through its directional derivatives: see
:mod:`blocks.core.analysis.surrogate`).

The diagram is trimmed with its sources at their values at ``t_end``
(following the operating point from rest as the sources grow, else from
where a coarse run ends), linearised as a whole (discrete
blocks read as their output functions with the state frozen at its initial
value), and the eigenvalues of d xdot/dx are its closed-loop poles. An
unstable pole is a warning that names its loop. Each loop is also opened at
one point (:func:`opening_point`) for its gain and phase margins; a sampled
block in the loop is counted as a delay of half its period (2nd-order Padé).
A loop through a block on a non-smooth point at trim (``kink``), or cut by a
discrete block without feedthrough, gets a note naming it instead of margins.
Without a trim, the poles about the initial state with the sources at 0
decide (:func:`at_rest`).
"""
from __future__ import annotations

import numpy as np

from ..errors import DiagramError, UserError
from .loops import feedback_loops, frozen_cut, loop_path

__all__ = ["UNSTABLE", "PADE_ORDER", "CONTINUATION", "opening_point", "sampled_delay",
           "with_delay", "margins", "settled_state", "analyse", "unstable_by_loop",
           "at_rest", "check_loops"]

UNSTABLE = 1e-7  # a pole with a larger real part is unstable
PADE_ORDER = 2
CONTINUATION = 20  # source-scaling steps of the trim


def opening_point(diagram, loop: list[str]) -> str:
    """Where to open ``loop``: the first input, fed from inside the loop, of the loop's
    block with the most continuous states (the plant, typically)."""
    members = set(loop)
    ranked = sorted(loop, key=lambda b: -len(diagram.blocks[b].continuous.names))
    for name in ranked:
        for w in diagram.wires:
            if w.dst[0] == name and w.src[0] in members:
                return f"{w.dst[0]}.{w.dst[1]}"
    raise ValueError(f"loop {loop} has no internal wire")  # pragma: no cover


def sampled_delay(diagram, loop: list[str]) -> tuple[float, list[str]]:
    """Half the longest sample period of the loop's discrete blocks (the mean delay of a
    zero-order hold), and their names; (0, []) for a continuous loop."""
    dt = None
    blocks = [diagram.blocks[b] for b in loop if diagram.blocks[b].is_discrete]
    periods = [b.discrete.period for b in blocks]
    if not blocks:
        return 0.0, []
    dt = max((p for p in periods if p), default=0.0)
    return 0.5 * dt, [b.name for b in blocks]


def with_delay(L, delay: float):
    """``L`` in series with a 2nd-order Padé approximation of ``exp(-delay s)``."""
    import control
    if delay <= 0:
        return L
    num, den = control.pade(delay, PADE_ORDER)
    return L * control.ss(control.tf(num, den))


def margins(L) -> dict:
    """Gain margin (dB, inf without a -180 deg crossing), phase margin (deg) and the
    crossover frequencies (rad/s) of a SISO loop gain ``L``."""
    import control
    gm, pm, _, wpc, wgc, _ = control.stability_margins(L)
    if gm is None or not np.isfinite(gm) or not 1e-6 < gm < 1e6:
        gm_db = float("inf")  # python-control reports gm ~ 1e-15 when the phase grazes -180
    else:
        gm_db = 20 * np.log10(gm)
    return {"gain_margin_db": gm_db, "phase_margin_deg": float(pm),
            "phase_crossover": float(wpc), "gain_crossover": float(wgc)}


def settled_state(diagram, t_end: float, dt: float):
    """Where a coarse run ends: a starting guess for the trim (saturations may make the
    plain initial state a flat spot for the solver)."""
    from ..run.simulator import Simulator
    for step in (max(dt, 0.01), dt):
        try:
            n = max(1, round(t_end / step))
            return list(Simulator(diagram, step, step * n, "rk4", log=[]).final_state())
        except DiagramError:  # a sample period that is not a multiple of the coarse step
            continue
    return None


def _fmt(poles) -> str:
    return ", ".join(f"{p.real:.4g}" if abs(p.imag) < 1e-12 else f"{p.real:.4g}{p.imag:+.4g}j"
                     for p in np.asarray(poles, complex))


def analyse(diagram, t: float, dt: float, margins_too: bool = True) -> dict:
    """Trim, closed-loop poles and per-loop margins; raises UserError if no trim exists.

    ``margins_too=False`` (``divesim run``, which prints only the warnings) leaves
    the margins out and finds the poles with the sampling delay in numpy
    (:mod:`~blocks.core.analysis.siso`), so python-control is not imported.
    """
    from . import linearization as lin
    try:  # the operating point that grows out of rest, else where a coarse run ends
        trim = lin.trim_diagram(diagram, t, continuation=CONTINUATION)
    except UserError:
        trim = lin.trim_diagram(diagram, t, guess=settled_state(diagram, t, dt))
    x = list(trim.values())
    poles, unstable = unstable_by_loop(diagram, x, t)
    loops = feedback_loops(diagram)
    out = {"trim": trim, "poles": poles, "loops": []}
    for i, loop in enumerate(loops):
        point = opening_point(diagram, loop)
        delay, sampled = sampled_delay(diagram, loop)
        entry = {"blocks": loop, "path": loop_path(diagram, loop, point.split(".")[0]),
                 "point": point, "delay": delay, "sampled": sampled,
                 "unstable": unstable.get(i, []),
                 "nonsmooth": lin.nonsmooth(diagram, x, t, loop),
                 "cut": frozen_cut(diagram, loop)}
        if margins_too:
            L = entry["L"] = lin.loop_gain(diagram, point, x, t)
            if not entry["nonsmooth"] and not entry["cut"]:
                entry.update(margins(with_delay(L, delay)))
        if delay and not entry["unstable"] and not entry["cut"]:
            if margins_too:
                import control
                closed = control.feedback(with_delay(L, delay), 1).poles()
            else:
                from . import siso
                L = siso.ss(*lin.loop_gain_matrices(diagram, point, x, t)[:4])
                closed = siso.feedback_poles(siso.series(L, siso.pade(delay)))
            entry["unstable_with_delay"] = [p for p in closed if p.real > UNSTABLE]
        out["loops"].append(entry)
    out["unstable_outside"] = unstable.get(-1, [])
    return out


def unstable_by_loop(diagram, x, t: float, lam: float = 1.0):
    """The closed-loop poles at the states ``x`` (sources scaled by ``lam``) and the
    unstable ones by loop: {index in feedback_loops (-1: outside), [poles]}; a pole
    belongs to the loop of the state its eigenvector moves most."""
    from . import linearization as lin
    poles, vectors = lin.closed_loop_poles(diagram, x, t, lam)
    sched = diagram.compile()
    owner = [b.name for b in sched.blocks for _ in b.continuous.names]
    loops = feedback_loops(diagram)
    unstable: dict[int, list] = {}
    for k, p in enumerate(poles):
        if p.real > UNSTABLE:
            block = owner[int(np.argmax(np.abs(vectors[:, k])))]
            where = next((i for i, lp in enumerate(loops) if block in lp), -1)
            unstable.setdefault(where, []).append(p)
    return poles, unstable


def at_rest(diagram, report, reason: str) -> None:
    """No trim: decide stability about the initial state with the sources at 0 (the
    loop at rest, where a saturation is still linear), and name any unstable loop."""
    try:
        poles, unstable = unstable_by_loop(diagram, None, 0.0, 0.0)
    except (UserError, ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:
        report.warnings.append(f"could not linearise the loop at trim ({reason}) nor about "
                               f"its initial state ({exc})")
        return
    loops = feedback_loops(diagram)
    found = False
    for i, p in sorted(unstable.items()):
        found = True
        if i < 0:
            report.warnings.append("the diagram is UNSTABLE about its initial state (sources "
                                   f"at 0) outside its feedback loops: poles {_fmt(p)}")
            continue
        path = loop_path(diagram, loops[i], opening_point(diagram, loops[i]).split(".")[0])
        report.warnings.append(
            f"the feedback loop {', '.join(loops[i])} (one cycle: {path}) is UNSTABLE about "
            f"its initial state (sources at 0; no trim: {reason}): closed-loop poles "
            f"{_fmt(p)}; check the signs and sizes of its gains")
    if not found:
        report.warnings.append(f"could not linearise the loop at trim ({reason}); about its "
                               "initial state (sources at 0) its poles are stable, so the "
                               "loop may not settle within t_end (a limit reached, say)")
    report.notes.append("closed-loop poles about the initial state (sources at 0): "
                        + _fmt(poles))


def check_loops(df, report) -> None:
    """The generic closed-loop check (see the module docstring); without the margins
    when ``report.full`` is False."""
    from .surrogate import for_analysis
    if not feedback_loops(df.diagram):
        return
    try:
        diagram, swapped = for_analysis(df.diagram)
    except UserError as exc:
        report.warnings.append(f"could not linearise a block for the loop check ({exc})")
        return
    if not any(b.continuous.names for b in diagram.blocks.values()):
        return
    report.notes.extend(swapped)
    t = float(df.simulation["t_end"])
    full = getattr(report, "full", True)
    try:
        result = analyse(diagram, t, float(df.simulation["dt"]), margins_too=full)
    except UserError as exc:
        at_rest(diagram, report, str(exc))
        return
    report.notes.append("trim at t_end: " + ", ".join(f"{k} = {v:.4g}"
                                                      for k, v in result["trim"].items()))
    for loop in result["loops"]:
        name = f"the feedback loop {', '.join(loop['blocks'])} (one cycle: {loop['path']})"
        if loop["unstable"]:
            report.warnings.append(
                f"{name} is UNSTABLE at trim: closed-loop poles {_fmt(loop['unstable'])}; "
                "check the signs and sizes of its gains")
        elif loop.get("unstable_with_delay"):
            report.warnings.append(
                f"{name} is UNSTABLE once the sampling delay of {', '.join(loop['sampled'])} "
                f"(T/2 = {loop['delay']:g} s) is counted: poles "
                f"{_fmt(loop['unstable_with_delay'])}")
        if loop["cut"] and full:
            report.notes.append(
                f"loop {', '.join(loop['blocks'])}: no margins and no poles of its own, "
                f"{', '.join(loop['cut'])} (discrete, no direct feedthrough) cut every cycle "
                "in the frozen-gain picture, which holds their output at its initial value")
        elif loop["nonsmooth"] and full:
            report.notes.append(f"loop {', '.join(loop['blocks'])} opened at {loop['point']}: "
                                "no margins, it sits on a non-smooth point at trim: "
                                + "; ".join(loop["nonsmooth"]))
        if "gain_margin_db" not in loop:
            continue  # divesim run: no margins (it prints only the warnings)
        gm = loop["gain_margin_db"]
        delay = (f"; sampled {', '.join(loop['sampled'])} counted as a delay of "
                 f"{loop['delay']:g} s (Padé)" if loop["sampled"] else "")
        report.notes.append(
            f"loop {', '.join(loop['blocks'])} opened at {loop['point']}: gain margin "
            f"{'inf (no -180 deg crossing)' if not np.isfinite(gm) else f'{gm:.3g} dB'}, "
            f"phase margin {loop['phase_margin_deg']:.3g} deg{delay}")
    if result["unstable_outside"]:
        report.warnings.append(f"the diagram is UNSTABLE at trim outside its feedback loops: "
                               f"poles {_fmt(result['unstable_outside'])}")
    report.notes.append("closed-loop poles at trim: " + _fmt(result["poles"]))

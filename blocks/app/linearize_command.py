"""``divesim linearize``: trim and linearise a diagram between two points, a block or an FMU.

For a diagram, ``--input`` and ``--output`` are linearisation points
(``BLOCK.PORT``, as Simulink's linearisation I/O points): the closed loop T
from a signal added at the input point to the value at the output point, and
the loop gain L with the loop opened at ``--open`` (default the input point),
with its gain and phase margins.
"""
from __future__ import annotations

import argparse
import json

import numpy as np

from .commands import add_diagram_args, command, load_diagram
from ..core.errors import UserError, did_you_mean


def _parse_at(text: str) -> dict[str, float]:
    from ..core.model.arithmetic import ExpressionError, evaluate
    at = {}
    for item in filter(None, (s.strip() for s in text.split(","))):
        key, eq, value = item.partition("=")
        if not eq:
            raise UserError(f"--at '{item}': write NAME=VALUE, e.g. --at z=5,theta=0")
        try:
            at[key.strip()] = evaluate(value)
        except ExpressionError as exc:
            raise UserError(f"--at '{item}': {exc}") from None
        if not np.isfinite(at[key.strip()]):
            raise UserError(f"--at '{item}': the value must be finite")
    return at


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="divesim linearize",
        description="Trim and linearise a diagram between two points, one block, or an FMU.")
    add_diagram_args(p, required=False)
    p.add_argument("--input", metavar="BLOCK.PORT",
                   help="input point: a signal added at this input port (or at every input an "
                   "output port feeds); default: where check opens the first feedback loop. "
                   "With --block or --fmu: the input channel to plot")
    p.add_argument("--output", metavar="BLOCK.PORT",
                   help="output point: an output port's signal, or what an input port sees; "
                   "default: the signal arriving at --input. With --block or --fmu: the "
                   "output channel to plot")
    p.add_argument("--open", metavar="BLOCK.PORT",
                   help="open the loop here for the loop gain L (default: --input)")
    p.add_argument("--t", type=float, default=None, metavar="T",
                   help="time at which sources are read for the trim (default t_end)")
    p.add_argument("--no-trim", action="store_true",
                   help="linearise at the initial state (with --at) instead of a trim")
    p.add_argument("--block", help="linearise this block alone")
    p.add_argument("--fmu", metavar="PATH", help="linearise this FMU instead of a diagram, "
                   "through its directional derivatives (Model Exchange), at --at (states and "
                   "inputs not named keep their start values; no trim)")
    p.add_argument("--start-values", default="", metavar="NAME=V,...",
                   help="with --fmu: FMU parameters, e.g. u0=1.8,C_Mq=-3.4533")
    p.add_argument("--at", default="", metavar="NAME=V,...",
                   help="hold these states (and, with --block/--fmu, inputs), e.g. "
                   "plant.z=5 for a diagram or z=5,theta=0 for a block; the rest are trimmed")
    p.add_argument("--json", help="write the result as JSON to this file")
    p.add_argument("--bode", help="write a Bode plot PNG to this file (of L for a diagram)")
    p.add_argument("--step", help="write a step-response PNG of the chosen channel")
    return p


@command("linearize", "trim and linearise a diagram between two points (loop gain, margins), "
         "a block or an FMU")
def cmd_linearize(argv) -> int:
    args = _parser().parse_args(argv)
    if (args.fmu is None) == (args.diagram is None):
        raise UserError("divesim linearize: give a diagram file or --fmu PATH (one of them)")
    if args.fmu and (args.block or args.overrides):
        raise UserError("divesim linearize: --block and --set apply to a diagram, not to --fmu")
    at = _parse_at(args.at)
    import warnings
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            return _linearize(args, at)
    except (ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:
        # strange values (overflow, a singular or non-finite matrix) are not a crash
        raise UserError(f"cannot linearise at this point: {type(exc).__name__}: {exc}; check "
                        "the parameter values and --at") from None


def _linearize(args, at) -> int:
    if args.fmu:
        sys_, trim_text = _fmu(args, at)
    elif args.block:
        sys_, trim_text = _block(load_diagram(args), args, at)
    else:
        return _diagram(load_diagram(args), args, at)
    from ..core.analysis.linearization import describe
    print(f"{'operating point (not trimmed)' if args.fmu else 'trim'}: {trim_text}")
    print(describe(sys_))
    i, o = _channel(sys_, args.input, args.output)
    channel = sys_[o, i]
    name = f"{sys_.input_labels[i]} -> {sys_.output_labels[o]}"
    what = f"FMU {args.fmu}" if args.fmu else f"block {args.block}"
    _write(args, {"trim": trim_text, **_matrices(sys_)}, channel, f"Bode: {name} ({what})",
           name, None, f"Step response: {name} ({what})", sys_.output_labels[o])
    return 0


def _channel(sys_, inp, out) -> tuple[int, int]:
    def pick(name, labels, what):
        if name is None:
            return 0
        if name not in labels:
            raise UserError(f"--{what}: no {what} '{name}'{did_you_mean(name, labels)}")
        return labels.index(name)
    return pick(inp, sys_.input_labels, "input"), pick(out, sys_.output_labels, "output")


def _fmu(args, at):
    from fmu.linearize import linearization, signals
    states, inputs, _ = signals(args.fmu)
    for key in at:
        if key not in states + inputs:
            raise UserError(f"--at: the FMU has no state or input '{key}'"
                            f"{did_you_mean(key, states + inputs)}")
    lin = linearization(args.fmu, {k: v for k, v in at.items() if k in states},
                        {k: v for k, v in at.items() if k in inputs}, args.start_values)
    text = ", ".join(f"{k} = {v:.6g}" for k, v in {**lin.x, **lin.u}.items())
    return lin.statespace(), text


def _block(df, args, at):
    from ..core.analysis.linearization import linearize_block, trim_block
    if args.block not in df.diagram.blocks:
        raise UserError(f"no block '{args.block}'{did_you_mean(args.block, df.diagram.blocks)}")
    blk = df.diagram.blocks[args.block]
    if not blk.continuous.names:
        raise UserError(f"block '{blk.name}' has no continuous states to linearise")
    states = set(blk.continuous.names)
    inputs = {q.name for q in blk.inputs}
    for key in at:
        if key not in states | inputs:
            raise UserError(f"--at: block '{blk.name}' has no state or input '{key}'"
                            f"{did_you_mean(key, states | inputs)}")
    fx = {k: v for k, v in at.items() if k in states}
    fu = {k: v for k, v in at.items() if k in inputs}
    xb, ub, how = _block_operating_point(df, args, blk)
    fu = {**dict(zip([q.name for q in blk.inputs], ub)), **fu}
    if fx or at:  # held names: the block trimmed alone, its other inputs at the loop's values
        x, u = trim_block(blk, fx, fu)
        how += "; the block trimmed alone with --at held"
    else:
        x, u = dict(zip(blk.continuous.names, xb)), fu
    print(f"operating point: {how}")
    for kink in _nonsmooth_of(df, args, blk, xb, ub):
        print(f"non-smooth at this operating point: {kink}")
    sys_ = linearize_block(blk, list(x.values()), list(u.values()))
    return sys_, ", ".join(f"{k} = {v:.6g}" for k, v in {**x, **u}.items())


def _block_operating_point(df, args, blk):
    """(states, inputs, how) of ``blk`` where the diagram operates: its trim (the closed
    loop's), or its initial state with --no-trim or without continuous states."""
    from ..core.analysis import linearization as lin
    from ..core.analysis.surrogate import for_analysis
    diagram, _ = for_analysis(df.diagram)
    t = float(df.simulation["t_end"] if args.t is None else args.t)
    if args.no_trim or not diagram.compile().n_states:
        xb, ub = lin.block_point(diagram, blk.name, None, t)
        return xb, ub, f"the diagram's initial state (sources at t = {t:g} s)"
    try:
        x = list(_trim(diagram, df, t, {}).values())
    except UserError as exc:
        xb, ub = lin.block_point(diagram, blk.name, None, t)
        return xb, ub, f"the diagram's initial state (sources at t = {t:g} s; {exc})"
    xb, ub = lin.block_point(diagram, blk.name, x, t)
    return xb, ub, f"the diagram's trim (sources at t = {t:g} s)"


def _nonsmooth_of(df, args, blk, xb, ub) -> list[str]:
    """The block's own non-smooth point (see linearization.nonsmooth), if it declares one."""
    kink = getattr(blk, "kink", None)
    t = float(df.simulation["t_end"] if args.t is None else args.t)
    text = kink(t, xb, ub) if callable(kink) else None
    return [f"block '{blk.name}' {text}"] if text else []


def _trim(diagram, df, t, at):
    """The closed loop's trim, from rest as the sources grow, else from a coarse run's end."""
    from ..core.analysis import linearization as lin
    from ..core.analysis import stability
    try:
        return lin.trim_diagram(diagram, t, fixed=at, continuation=stability.CONTINUATION)
    except UserError:
        guess = stability.settled_state(diagram, t, float(df.simulation["dt"]))
        return lin.trim_diagram(diagram, t, fixed=at, guess=guess)


def _diagram(df, args, at) -> int:
    from ..core.analysis import linearization as lin
    from ..core.analysis import stability
    from ..core.analysis.loops import feedback_loops, loop_of
    from ..core.analysis.surrogate import for_analysis
    args.input, args.output, args.open = (_point(df.diagram, n)
                                          for n in (args.input, args.output, args.open))
    diagram, swapped = for_analysis(df.diagram)
    for note in swapped:
        print(note)
    sched = diagram.compile()
    if not sched.n_states:
        raise UserError(f"diagram '{diagram.name}' has no continuous states to linearise")
    loops = feedback_loops(diagram)
    point = args.input
    if point is None:
        if not loops:
            raise UserError("the diagram has no feedback loop: name the points, e.g. "
                            "--input BLOCK.PORT --output BLOCK.PORT")
        point = stability.opening_point(diagram, loops[0])
    _, arriving = lin.resolve_point(sched, point)
    output = args.output or sched.signal_names[arriving]
    lin.resolve_point(sched, output)  # a clear error for a bad name
    opening = args.open or point
    t = float(df.simulation["t_end"] if args.t is None else args.t)
    for key in at:
        if key not in sched.state_names:
            raise UserError(f"--at: no state '{key}' (states are BLOCK.STATE)"
                            f"{did_you_mean(key, sched.state_names)}")
    if args.no_trim:
        x0 = [v for b in sched.blocks for v in b.continuous.initial]
        trim = dict(zip(sched.state_names, x0))
        trim.update(at)
        how = "operating point (not trimmed)"
    else:
        trim = _trim(diagram, df, t, at)
        how = f"trim (sources at t = {t:g} s)"
    x = list(trim.values())
    print(f"{how}: " + ", ".join(f"{k} = {v:.6g}" for k, v in trim.items()))
    print("operating point: " + ("the states above (not trimmed)" if args.no_trim else
                                 "the closed loop's trim above") + "; T and L are linearised there")
    T = lin.linearize_diagram(diagram, [point], [output], x, t)
    print(f"closed loop T from {point} (added) to {output}:")
    print(lin.describe(T))
    data = {"trim": trim, "input": point, "output": output, "closed_loop": _matrices(T)}
    kinks = lin.nonsmooth(diagram, x, t)
    if kinks:
        print("non-smooth at this operating point (T above and any L read one side's slope "
              "there): " + "; ".join(kinks))
        data["nonsmooth"] = kinks
    L, margins = _loop_gain(diagram, sched, opening, x, t, data)
    if L is None and not data.get("loop_gain"):
        print(f"no feedback loop passes through {opening}: no loop gain"
              + ("; the Bode plot is of T" if args.bode else ""))
    name = f"{point} -> {output}"
    if L is not None:
        bode_sys, bode_title = L, f"Loop gain L at {opening} ({diagram.name})"
        bode_channel = f"L: {opening} opened"
    else:
        bode_sys, bode_title, bode_channel = T, f"Bode: {name} ({diagram.name})", name
    _write(args, data, T, bode_title, bode_channel, margins,
           f"Closed-loop step response: {name} ({diagram.name})", output, bode_sys)
    return 0


def _loop_gain(diagram, sched, opening, x, t, data):
    """Print the loop gain at ``opening`` and its margins (or why there are none) and
    put them in ``data``; (L with the sampling delay, margins), or (None, None)."""
    from ..core.analysis import linearization as lin
    from ..core.analysis import stability
    from ..core.analysis.loops import loop_of
    loop = loop_of(diagram, opening.rpartition(".")[0])
    _, src = lin.resolve_point(sched, opening)
    if loop is None or sched.blocks[sched.producer(src)[0]].name not in loop:
        return None, None
    v0 = lin.operating_value(diagram, opening, x, t)
    print(f"loop {', '.join(loop)} opened at {opening}, the opened signal at its operating "
          f"value {v0:.6g} (the closed loop's at this operating point)")
    L0 = lin.loop_gain(diagram, opening, x, t)
    delay, sampled = stability.sampled_delay(diagram, loop)
    entry = data["loop_gain"] = {"open": opening, "blocks": loop, "operating_value": v0,
                                 "delay": delay, "sampled": sampled, **_matrices(L0)}
    from ..core.analysis.loops import frozen_cut
    cut = frozen_cut(diagram, loop)
    if cut:
        print(f"no margins for the loop opened at {opening}: {', '.join(cut)} (discrete, no "
              "direct feedthrough) cut every cycle in the frozen-gain picture, which holds "
              "their output at its initial value (L is 0)")
        entry["cut"] = cut
        return None, None
    kinks = lin.nonsmooth(diagram, x, t, loop)
    if kinks:
        print(f"no margins for the loop opened at {opening}: " + "; ".join(kinks)
              + " (a margin from that slope would be meaningless)")
        entry["nonsmooth"] = kinks
        return None, None
    L = stability.with_delay(L0, delay)
    margins = stability.margins(L)
    gm = margins["gain_margin_db"]
    gm_text = ("inf (no -180 deg crossing)" if not np.isfinite(gm) else
               f"{gm:.4g} dB at {margins['phase_crossover']:.4g} rad/s")
    pm = margins["phase_margin_deg"]
    pm_text = (f"{pm:.4g} deg at {margins['gain_crossover']:.4g} rad/s" if np.isfinite(pm)
               else "inf (|L| never crosses 1)")
    print(f"loop gain L with the loop {', '.join(loop)} opened at {opening}: "
          f"gain margin {gm_text}, phase margin {pm_text}")
    if sampled:
        print(f"  sampled blocks in the loop ({', '.join(sampled)}): L and its margins count "
              f"their zero-order hold as a delay of T/2 = {delay:g} s (2nd-order Padé); "
              "T above ignores it (frozen-gain picture)")
    entry.update(margins)
    return L, margins


def _matrices(sys_) -> dict:
    return {"A": sys_.A.tolist(), "B": sys_.B.tolist(), "C": sys_.C.tolist(),
            "D": sys_.D.tolist(), "poles": [[p.real, p.imag] for p in sys_.poles()],
            "states": sys_.state_labels, "inputs": sys_.input_labels,
            "outputs": sys_.output_labels}


def _write(args, data, channel, bode_title, bode_channel, margins, step_title, ylabel,
           bode_sys=None) -> None:
    from ..core.io.results import write_bytes
    from .linplots import bode_png, step_png
    if args.json:
        write_bytes(args.json, (json.dumps(data, indent=2, default=float) + "\n").encode())
    if args.bode:
        write_bytes(args.bode, bode_png(bode_sys if bode_sys is not None else channel,
                                        bode_title, bode_channel, margins))
    if args.step:
        write_bytes(args.step, step_png(channel, step_title, ylabel))


def _point(diagram, name: str | None) -> str | None:
    """A linearisation point, a subsystem's port (``speed.r``, ``speed.u``) as the leaf port
    it stands for: the one leaf input an inport feeds, the leaf output of an outport."""
    if name is None:
        return None
    path, _, port = name.strip().rpartition(".")
    sub = diagram.subsystems.get(path)
    targets = getattr(sub, "inputs", {}).get(port, [])
    if len(targets) == 1:
        return targets[0][0]
    block = diagram.blocks.get(path)
    for groups in ((block.input_groups, block.output_groups) if block is not None else ()):
        group = groups.get(port)
        if group is not None and group.width > 1:
            raise UserError(f"point '{name.strip()}' is a vector of width {group.width}; a "
                            f"linearisation point is one element: {path}.{group.names[0]} ... "
                            f"{path}.{group.names[-1]}")
    return diagram.signal(name)

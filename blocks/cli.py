"""The ``divesim`` command line.

Exit codes: 0 success, 1 a failed run (e.g. a NaN blow-up), 2 a user error
(bad diagram, option or value). User errors print a message, never a traceback.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from .core.errors import SimulationError, UserError

COMMANDS = {}


def command(name: str, help: str):
    def deco(fn):
        COMMANDS[name] = (fn, help)
        return fn
    return deco


class Progress:
    """A one-line progress bar on stderr, shown only on a terminal after 2 s."""

    def __init__(self, enabled: bool, label: str = "run"):
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.monotonic()
        self.label = label
        self.shown = False

    def __call__(self, fraction: float, note: str = "") -> None:
        if not self.enabled or time.monotonic() - self.start < 2.0:
            return
        n = int(30 * fraction)
        note = f" {note}" if note else ""
        sys.stderr.write(f"\r{self.label} [{'#' * n}{'.' * (30 - n)}] {100 * fraction:5.1f}%"
                         f"{note}\033[K")
        sys.stderr.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")


def _add_diagram_args(p: argparse.ArgumentParser, required: bool = True) -> None:
    p.add_argument("diagram", nargs=None if required else "?", help="YAML diagram file")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V",
                   help="override a parameter, e.g. --set plant.u0=1.8 or --set simulation.dt=0.01")


def load_diagram(args):
    import blocks  # noqa: F401  (registers the block libraries)
    from .core.loader import load
    return load(args.diagram, args.overrides)


@command("run", "run a diagram and write CSV, NPZ, metadata JSON (and a PNG with --plot)")
def cmd_run(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim run", description="Run a YAML diagram.")
    _add_diagram_args(p)
    p.add_argument("--out", default=None, help="output folder (default results/<diagram name>)")
    p.add_argument("--plot", action="store_true", help="also write a PNG of the plotted signals")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--strict", action="store_true", help="treat check warnings as errors")
    p.add_argument("--backend", choices=("python", "c"), default=None,
                   help="python (default) or c: compile the loop to C (needs a C compiler; "
                        "same results, see docs/c-backend.md); overrides simulation.backend")
    args = p.parse_args(argv)
    from .core.runner import run_file
    df = load_diagram(args)
    if args.backend:
        df.simulation["backend"] = args.backend
    out = Path(args.out) if args.out else Path("results") / df.name
    progress = Progress(not args.no_progress)
    try:
        summary = run_file(df, out, plot=args.plot, progress=progress, strict=args.strict)
    finally:
        progress.close()
    print(summary)
    return 0


@command("check", "validate and compile a diagram without running it")
def cmd_check(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim check", description="Validate a diagram.")
    _add_diagram_args(p)
    p.add_argument("--strict", action="store_true", help="exit 2 if there are warnings")
    args = p.parse_args(argv)
    from .core.runner import check_file
    df = load_diagram(args)
    text, warnings = check_file(df)
    print(text)
    return 2 if (warnings and args.strict) else 0


@command("blocks", "list every block type with its ports and parameters")
def cmd_blocks(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim blocks", description="List block types.")
    p.add_argument("type", nargs="?", help="show one block type only")
    args = p.parse_args(argv)
    import blocks  # noqa: F401
    from .core.block import REGISTRY
    from .core.errors import did_you_mean
    names = sorted(REGISTRY)
    if args.type:
        if args.type not in REGISTRY:
            raise UserError(f"unknown block type '{args.type}'{did_you_mean(args.type, names)}")
        names = [args.type]
    for name in names:
        print(describe_block(REGISTRY[name]))
    return 0


def describe_block(cls) -> str:
    lines = [f"{cls.type_name}: {(cls.__doc__ or '').strip().splitlines()[0]}"]
    try:
        inst = cls("example")
        ins = ", ".join(p.name if p.default is None else f"{p.name}={p.default:g}"
                        for p in inst.inputs) or "-"
        outs = ", ".join(p.name for p in inst.outputs) or "-"
        lines.append(f"  inputs: {ins}   outputs: {outs}"
                     + ("  (with the defaults)" if cls.ports_note else ""))
        if any(p.default is not None for p in inst.inputs):
            lines.append("  (NAME=V: an optional input, reads V when left unwired)")
    except UserError:  # a block that needs parameters to be built (e.g. an FMU path)
        lines.append("  ports: set by its parameters")
    if cls.ports_note:
        lines.append(f"  ports: {cls.ports_note}")
    for key, spec in cls.params.items():
        lines.append(f"  {key}: {spec.describe()}")
    return "\n".join(lines)


@command("linearize", "trim and linearise a block or a whole diagram (python-control)")
def cmd_linearize(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim linearize",
                                description="Trim and linearise a block or a diagram.")
    _add_diagram_args(p, required=False)
    p.add_argument("--block", help="linearise this block alone (default: the whole diagram "
                   "from the plant's stern-plane input to its outputs)")
    p.add_argument("--fmu", metavar="PATH", help="linearise this FMU instead of a diagram, "
                   "through its directional derivatives (Model Exchange), at --at (states and "
                   "inputs not named keep their start values; no trim)")
    p.add_argument("--start-values", default="", metavar="NAME=V,...",
                   help="with --fmu: FMU parameters, e.g. u0=1.8,C_Mq=-3.4533")
    p.add_argument("--at", default="", metavar="NAME=V,...",
                   help="hold these states/inputs of the block, e.g. z=5,theta=0 "
                   "(the rest are trimmed so that the derivatives vanish)")
    p.add_argument("--json", help="write the result as JSON to this file")
    p.add_argument("--bode", help="write a Bode plot PNG to this file")
    p.add_argument("--step", help="write a step-response PNG to this file")
    args = p.parse_args(argv)
    from .core.linearize import linearize_block, trim_block, describe
    if (args.fmu is None) == (args.diagram is None):
        raise UserError("divesim linearize: give a diagram file or --fmu PATH (one of them)")
    if args.fmu and (args.block or args.overrides):
        raise UserError("divesim linearize: --block and --set apply to a diagram, not to --fmu")
    df = load_diagram(args) if args.diagram else None
    at = {}
    for item in filter(None, (s.strip() for s in args.at.split(","))):
        key, eq, value = item.partition("=")
        if not eq:
            raise UserError(f"--at '{item}': write NAME=VALUE, e.g. --at z=5,theta=0")
        from .core.expr import ExpressionError, evaluate
        try:
            at[key.strip()] = evaluate(value)
        except ExpressionError as exc:
            raise UserError(f"--at '{item}': {exc}") from None
    if args.fmu:
        from fmu.linearize import linearization, signals
        states, inputs, _ = signals(args.fmu)
        from .core.errors import did_you_mean
        for key in at:
            if key not in states + inputs:
                raise UserError(f"--at: the FMU has no state or input '{key}'"
                                f"{did_you_mean(key, states + inputs)}")
        lin = linearization(args.fmu, {k: v for k, v in at.items() if k in states},
                            {k: v for k, v in at.items() if k in inputs}, args.start_values)
        sys_ = lin.statespace()
        trim_text = ", ".join(f"{k} = {v:.6g}" for k, v in {**lin.x, **lin.u}.items())
    elif args.block:
        from .core.errors import did_you_mean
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
        # inputs not named are held at 0 unless a state is free to balance them
        for q in blk.inputs:
            fu.setdefault(q.name, 0.0)
        x, u = trim_block(blk, fx, fu)
        sys_ = linearize_block(blk, list(x.values()), list(u.values()))
        trim_text = ", ".join(f"{k} = {v:.6g}" for k, v in {**x, **u}.items())
    else:
        from .auv.checks import loop_system
        sys_, trim = loop_system(df)
        trim_text = ", ".join(f"{k} = {v:.6g}" for k, v in trim.items())
    print(f"{'operating point (not trimmed)' if args.fmu else 'trim'}: {trim_text}")
    print(describe(sys_))
    if args.json:
        import json
        from .core.results import write_bytes
        data = {"trim": trim_text, "A": sys_.A.tolist(), "B": sys_.B.tolist(),
                "C": sys_.C.tolist(), "D": sys_.D.tolist(),
                "poles": [[p.real, p.imag] for p in sys_.poles()],
                "states": sys_.state_labels, "inputs": sys_.input_labels,
                "outputs": sys_.output_labels}
        write_bytes(args.json, (json.dumps(data, indent=2) + "\n").encode())
    if args.bode or args.step:
        _linear_plots(sys_, args.bode, args.step)
    return 0


def _linear_plots(sys_, bode, step) -> None:
    import io
    import control
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from .core.results import write_bytes
    if bode:
        plt.figure(figsize=(7, 5))
        control.bode_plot(sys_[0, 0] if sys_.ninputs * sys_.noutputs > 1 else sys_)
        buf = io.BytesIO()
        plt.savefig(buf, format="png", dpi=100)
        plt.close("all")
        write_bytes(bode, buf.getvalue())
    if step:
        t, y = control.step_response(sys_[0, 0] if sys_.ninputs * sys_.noutputs > 1 else sys_,
                                     T=20.0)
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.plot(t, y.squeeze())
        ax.set_xlabel("t [s]")
        ax.grid(True, alpha=0.3)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=100)
        plt.close(fig)
        write_bytes(step, buf.getvalue())


@command("fmu", "build the AUV plant FMU: divesim fmu build [--out DIR]")
def cmd_fmu(argv) -> int:
    if not argv or argv[0] != "build":
        raise UserError("usage: divesim fmu build [--out DIR] [--fmi-version 2.0]")
    from fmu.build import main as build_main
    return build_main(argv[1:])


#: Modules of the application layer that register commands with :func:`command`.
#: Add a module here to add its commands; the libraries below never import this file.
COMMAND_MODULES = ("blocks.app.compare", "blocks.app.sweep", "blocks.app.optimize")


def _extra_commands() -> None:
    import importlib
    for module in COMMAND_MODULES:
        importlib.import_module(module)


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    _extra_commands()
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: divesim COMMAND [options]\n\ncommands:")
        for name, (_, help) in COMMANDS.items():
            print(f"  {name:10s} {help}")
        return 0 if argv else 2
    if argv[0] in ("-V", "--version"):
        from . import __version__
        print(f"divesim {__version__}")
        return 0
    name = argv[0]
    if name not in COMMANDS:
        from .core.errors import did_you_mean
        print(f"divesim: unknown command '{name}'{did_you_mean(name, COMMANDS)}; "
              "see divesim --help", file=sys.stderr)
        return 2
    try:
        return COMMANDS[name][0](argv[1:])
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except SimulationError as exc:
        print(f"run failed: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted: nothing was written for the unfinished run", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())

"""The ``divesim`` command line.

Exit codes: 0 success, 1 a failed run (e.g. a NaN blow-up), 2 a user error
(bad diagram, option or value). User errors print a message, never a traceback.
"""
from __future__ import annotations

import argparse
import os
import signal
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


def positive_float(text: str, unit: str = "") -> float:
    """An argparse ``type``: a positive number, arithmetic allowed (``1/50``)."""
    from .core.model.arithmetic import ExpressionError, evaluate
    try:
        v = evaluate(text)
    except ExpressionError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be > 0{' ' + unit if unit else ''}, got {text}")
    return v


def _add_diagram_args(p: argparse.ArgumentParser, required: bool = True) -> None:
    p.add_argument("diagram", nargs=None if required else "?", help="YAML diagram file")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V",
                   help="override a parameter, e.g. --set plant.u0=1.8 or --set simulation.dt=0.01")
    p.add_argument("--set-file", dest="set_files", action="append", default=[], metavar="FILE",
                   help="apply a YAML fragment 'blocks: {B: {P: V}}' (e.g. divesim optimize's "
                   "optimize_best.yaml) as --set options, before the --set options")


def overrides(args) -> list[str]:
    """The ``--set-file`` fragments' overrides, then the ``--set`` options."""
    from .core.load.loader import fragment_overrides
    files = getattr(args, "set_files", None) or []
    return [o for f in files for o in fragment_overrides(f)] + list(args.overrides)


def load_diagram(args):
    import blocks  # noqa: F401  (registers the block libraries)
    from .core.load.loader import load
    return load(args.diagram, overrides(args))


@command("run", "run a diagram and write CSV, NPZ, metadata JSON (and a PNG with --plot)")
def cmd_run(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim run", description="Run a YAML diagram.")
    _add_diagram_args(p)
    p.add_argument("--out", default=None, help="output folder (default results/<diagram name>)")
    p.add_argument("--plot", action="store_true", help="also write a PNG of the plotted signals")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--strict", action="store_true", help="treat check warnings as errors")
    p.add_argument("--stream", action="store_true",
                   help="write the log to the NPZ chunk by chunk while the run goes on "
                        "(memory stays small for long runs; the same files)")
    p.add_argument("--backend", choices=("python", "c"), default=None,
                   help="python (default) or c: compile the loop to C (needs a C compiler; "
                        "same results, see docs/c-backend.md); overrides simulation.backend")
    args = p.parse_args(argv)
    from .core.util.phases import phase
    from .app.runner import run_file
    with phase("parse"):
        df = load_diagram(args)
    if args.backend:
        df.simulation["backend"] = args.backend
    out = Path(args.out) if args.out else Path("results") / df.name
    progress = Progress(not args.no_progress)
    try:
        summary = run_file(df, out, plot=args.plot, progress=progress, strict=args.strict,
                           stream=args.stream)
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
    from .app.runner import check_file
    df = load_diagram(args)
    text, warnings = check_file(df)
    print(text)
    return 2 if (warnings and args.strict) else 0


@command("blocks", "list every block type with its ports and parameters")
def cmd_blocks(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim blocks", description="List block types.")
    p.add_argument("type", nargs="?", help="show one block type only")
    p.add_argument("--diagram", metavar="FILE",
                   help="also the block types of this diagram's imports: (user blocks)")
    args = p.parse_args(argv)
    import blocks  # noqa: F401
    from .core.load import user_blocks as plugins
    from .core.model.block import REGISTRY
    from .core.errors import did_you_mean
    plugins.load_entry_points()   # user blocks of installed packages
    if args.diagram:
        from .core.load.loader import read
        data, locs = read(args.diagram)
        imports = data.get("imports") or []
        if not isinstance(imports, list):
            raise UserError(f"{args.diagram}: imports: must be a list of modules or .py files")
        plugins.import_all(imports, locs, args.diagram)
    names = sorted(REGISTRY)
    if args.type:
        if args.type not in REGISTRY:
            raise UserError(f"unknown block type '{args.type}'{did_you_mean(args.type, names)}")
        names = [args.type]
    for name in names:
        print(describe_block(REGISTRY[name]))
    return 0


def describe_block(cls) -> str:
    from .core.load import user_blocks as plugins
    doc = (cls.__doc__ or "").strip().splitlines()
    lines = [f"{cls.type_name}: {doc[0] if doc else '(no description)'}"]
    source = plugins.source(cls)
    if source:
        lines.append(f"  from: {source}")
    try:
        with plugins.guard(cls, "example", None):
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


@command("fmu", "build the AUV plant FMU (divesim fmu build [--out DIR]) or export a "
                "diagram as an FMU (divesim fmu export DIAGRAM ...)")
def cmd_fmu(argv) -> int:
    if argv and argv[0] == "export":
        from fmu.export import main as export_main
        return export_main(argv[1:])
    if not argv or argv[0] != "build":
        raise UserError("usage: divesim fmu build [--out DIR] [--fmi-version 2.0|3.0] | "
                        "divesim fmu export DIAGRAM [--subsystem NAME] [--inputs B.P,...] "
                        "[--outputs B.P,...] [--fmi-version 2.0|3.0] [--out DIR]")
    from fmu.build import main as build_main
    return build_main(argv[1:])


#: Modules of the application layer that register commands with :func:`command`.
#: Add a module here to add its commands; the libraries below never import this file.
#: They are imported only for a command not defined in this file, or for the help.
COMMAND_MODULES = ("blocks.app.compare", "blocks.app.tune", "blocks.app.sweep",
                   "blocks.app.optimize", "blocks.app.linearize", "blocks.app.draw",
                   "blocks.app.robustness", "blocks.app.ablation", "blocks.app.bound",
                   "blocks.app.verify", "blocks.app.ssp")


def _extra_commands() -> None:
    import importlib
    for module in COMMAND_MODULES:
        importlib.import_module(module)


def _dispatch(argv: list[str]) -> int:
    if not argv or argv[0] not in COMMANDS:
        _extra_commands()  # the commands defined above (run, check...) start without them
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
    from .core.util import phases
    phases.begin_command()
    return COMMANDS[name][0](argv[1:])


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    from .core.util import interrupts as cleanup, phases
    previous = cleanup.install_signal_handlers()  # before the command modules are imported
    try:
        try:
            code = _dispatch(argv)
            cleanup.check_interrupted()  # a signal whose exception a library swallowed
            phases.report()
            sys.stdout.flush()  # a closed pipe shows here, not at interpreter exit
            return code
        finally:
            cleanup.remove_all()
            cleanup.restore_signal_handlers(previous)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except SimulationError as exc:
        print(f"run failed: {exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # the reader went away (e.g. `divesim blocks | head -1`): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    except KeyboardInterrupt as exc:
        print(f"interrupted ({cleanup.signal_name(exc)}): nothing was written for the "
              "unfinished run", file=sys.stderr)
        return cleanup.exit_code(exc)
    except OSError as exc:  # the file system refused something (full, read-only...)
        where = f" ({exc.filename})" if exc.filename else ""
        print(f"error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())

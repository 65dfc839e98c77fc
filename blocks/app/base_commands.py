"""``divesim run``, ``check``, ``blocks`` and ``fmu``: the commands that start quickly.

:mod:`blocks.cli` imports this module at start; the other command modules
(:data:`~blocks.app.commands.COMMAND_MODULES`) are imported only when needed.
"""
from __future__ import annotations

import argparse
from pathlib import Path

from ..core.errors import UserError
from .commands import Progress, add_diagram_args, add_trust_arg, command, load_diagram


@command("run", "run a diagram and write CSV, NPZ, metadata JSON (and a PNG with --plot)")
def cmd_run(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim run", description="Run a YAML diagram.")
    add_diagram_args(p)
    p.add_argument("--out", default=None, help="output folder (default results/<diagram name>)")
    p.add_argument("--plot", action="store_true", help="also write a PNG of the plotted signals")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--strict", action="store_true", help="treat check warnings as errors")
    p.add_argument("--stream", action="store_true",
                   help="write the log to the NPZ chunk by chunk while the run goes on "
                        "(memory stays small for long runs; the same files)")
    p.add_argument("--no-csv", action="store_true",
                   help="write the log as NPZ only, no CSV (the same arrays; formatting "
                        "the CSV text is most of the writing time of a long run)")
    p.add_argument("--backend", choices=("python", "c"), default=None,
                   help="python (default) or c: compile the loop to C (needs a C compiler; "
                        "same results, see docs/c-backend.md); overrides simulation.backend")
    args = p.parse_args(argv)
    from ..core.util.phases import phase
    from .runner import run_file
    with phase("parse"):
        df = load_diagram(args)
    if args.backend:
        df.simulation["backend"] = args.backend
    out = Path(args.out) if args.out else Path("results") / df.name
    progress = Progress(not args.no_progress)
    try:
        summary = run_file(df, out, plot=args.plot, progress=progress, strict=args.strict,
                           stream=args.stream, csv=not args.no_csv)
    finally:
        progress.close()
    print(summary)
    return 0


@command("check", "validate and compile a diagram without running it")
def cmd_check(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim check", description="Validate a diagram.")
    add_diagram_args(p)
    p.add_argument("--strict", action="store_true", help="exit 2 if there are warnings")
    args = p.parse_args(argv)
    from .runner import check_file
    df = load_diagram(args)
    text, warnings = check_file(df)
    print(text)
    return 2 if (warnings and args.strict) else 0


@command("blocks", "list every block type with its ports and parameters")
def cmd_blocks(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim blocks", description="List block types.")
    p.add_argument("type", nargs="?", help="show one block type only")
    p.add_argument("--diagram", metavar="FILE",
                   help="also the block types of this diagram's imports: (user blocks; "
                   "with --allow-imports)")
    add_trust_arg(p)
    args = p.parse_args(argv)
    import blocks  # noqa: F401
    from ..core.load import user_blocks as plugins
    from ..core.model.block import REGISTRY
    from ..core.errors import did_you_mean
    plugins.load_entry_points()   # user blocks of installed packages
    if args.diagram:
        from ..core.load.loader import read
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
        print(describe_block(REGISTRY[name], full=bool(args.type)))
    return 0


def describe_block(cls, full: bool = False) -> str:
    """``divesim blocks``' entry of a block type; ``full``: with its whole docstring."""
    import inspect
    from ..core.load import user_blocks as plugins
    doc = inspect.cleandoc(cls.__doc__ or "").splitlines()
    lines = [f"{cls.type_name}: {doc[0] if doc else '(no description)'}"]
    if full and len(doc) > 1:
        lines.extend([f"  {line}".rstrip() for line in doc[1:]] + [""])
    source = plugins.source(cls)
    if source:
        lines.append(f"  from: {source}")
    try:
        with plugins.guard(cls, "example", None):
            inst = cls("example")
        ins = _ports(inst, inst.inputs, inst.input_groups)
        outs = _ports(inst, inst.outputs, inst.output_groups)
        lines.append(f"  inputs: {ins}   outputs: {outs}"
                     + ("  (with the defaults)" if cls.ports_note else ""))
        if any(p.default is not None for p in inst.inputs):
            lines.append("  (NAME=V: an optional input, reads V when left unwired)")
        groups = [*inst.input_groups.values(), *inst.output_groups.values()]
        if any(g.inherited or g.width > 1 for g in groups):
            lines.append("  (NAME[1..n]: a vector of width n; NAME[*]: its width is that of "
                         "the signal wired to it)")
    except UserError:  # a block that needs parameters to be built (e.g. an FMU path)
        lines.append("  ports: set by its parameters")
    if cls.ports_note:
        lines.append(f"  ports: {cls.ports_note}")
    for key, spec in cls.params.items():
        lines.append(f"  {key}: {spec.describe()}")
    return "\n".join(lines)


def _ports(inst, ports, groups) -> str:
    """Ports as ``divesim blocks`` lists them: a vector once, as ``NAME[1..n]`` (inherited
    width: ``NAME[*]``); a scalar input with a default as ``NAME=V``."""
    out, seen = [], set()
    by_element = {e: g for g in groups.values() for e in g.names}
    for p in ports:
        g = by_element.get(p.name)
        if g is not None and (g.width > 1 or g.inherited):
            if g.name not in seen:
                seen.add(g.name)
                out.append(f"{g.name}[{'*' if g.inherited else f'1..{g.width}'}]")
            continue
        out.append(p.name if p.default is None else f"{p.name}={p.default:g}")
    return ", ".join(out) or "-"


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
    from ..auv.plant_fmu import main as build_main
    return build_main(argv[1:])

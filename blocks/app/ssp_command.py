"""``divesim ssp DIAGRAM -o loop.ssp``: the diagram as an SSP 1.0 archive of exported FMUs."""
from __future__ import annotations

import argparse
import sys

from .commands import add_diagram_args, command, load_diagram


@command("ssp", "write a diagram as an SSP archive: one FMU per part, connections, "
                "parameter values (divesim ssp DIAGRAM -o loop.ssp [--part NAME=PATTERN])")
def cmd_ssp(argv) -> int:
    p = argparse.ArgumentParser(
        prog="divesim ssp",
        description="Write DIAGRAM as an SSP 1.0 archive (SystemStructure.ssd, one exported "
                    "Co-Simulation FMU per part, a .ssv of each part's tunable parameters). "
                    "Default parts: each top-level subsystem, and the other blocks as 'rest'. "
                    "See docs/ssp.md.")
    add_diagram_args(p)
    p.add_argument("-o", "--out", required=True, metavar="FILE.ssp")
    p.add_argument("--part", action="append", default=[], metavar="NAME=PATTERN[,PATTERN]",
                   help="the blocks matching a pattern (fnmatch; a subsystem's name takes its "
                        "blocks) form part NAME; repeat for more parts; the blocks no part "
                        "takes are the part 'rest'")
    p.add_argument("--outputs", default="", metavar="B.P,...",
                   help="signals to expose as outputs besides those another part reads")
    p.add_argument("--fmi-version", choices=("2.0", "3.0"), default="2.0")
    args = p.parse_args(argv)
    from fmu.package import FmuBuildError
    from fmu.ssp import parse_part, write_ssp

    parts = [parse_part(t) for t in args.part]
    df = load_diagram(args)
    outputs = [x.strip() for x in args.outputs.split(",") if x.strip()]
    notes: list[str] = []
    try:
        path = write_ssp(df, args.out, parts, outputs, args.fmi_version, notes)
    except FmuBuildError as exc:
        print(f"divesim ssp: error: {exc}", file=sys.stderr)
        return 1
    for note in notes:
        print(f"divesim ssp: note: {note}", file=sys.stderr)
    print(path)
    return 0

"""``divesim verify DIR``: check a result folder against the SHA-256s in its JSON."""
from __future__ import annotations

import argparse
import sys

from .commands import command


@command("verify", "check a result folder's files against the SHA-256s in its JSON")
def cmd_verify(argv) -> int:
    p = argparse.ArgumentParser(
        prog="divesim verify",
        description="Check every file of every result set in DIR against the SHA-256 and size "
                    "its JSON records. Exit 0: all match; 1: a file is missing or differs "
                    "(named); 2: DIR is not a result folder.")
    p.add_argument("folder", metavar="DIR", help="a result folder (e.g. results/NAME)")
    args = p.parse_args(argv)
    from ..core.io.resultset import verify
    code, lines = verify(args.folder)
    for line in lines:
        print(line, file=sys.stdout if line.startswith("ok") else sys.stderr)
    return code

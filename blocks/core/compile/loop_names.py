"""The names of the generated Python loop's variables, made and read in one place.

:mod:`~blocks.core.compile.python_loop` writes them; a failure report
(:mod:`blocks.core.run.failures`) reads a line of the loop back to the block it
computes.
"""
from __future__ import annotations

import re

__all__ = ["SIGNAL", "DERIVATIVE", "OUTPUT_CALL", "DERIVATIVES_CALL", "UPDATE_CALL",
           "TEMPORARY", "LOOP_FILE", "loop_file", "signal", "derivative", "output_call",
           "derivatives_call", "update_call", "temporary", "called_block", "first_target",
           "signal_index", "derivative_state"]

SIGNAL = "s"            # s<j>: signal j
DERIVATIVE = "k"        # k<stage>_<n>: the derivative of state n at a Runge-Kutta stage
OUTPUT_CALL = "o"       # o<b>(...): block b's outputs
DERIVATIVES_CALL = "f"  # f<b>(...): block b's derivatives
UPDATE_CALL = "u"       # u<b>(...): block b's discrete update
TEMPORARY = "__"        # <target>__<n>: a value the rewrite took out of target's line
LOOP_FILE = "<divesim schedule"  # how a generated loop's file name (in linecache) begins


def loop_file(diagram: str, n: int) -> str:
    """The file name of the ``n``-th loop built, of diagram ``diagram``."""
    return f"{LOOP_FILE} of {diagram} #{n}>"


def signal(j: int) -> str:
    return f"{SIGNAL}{j}"


def derivative(stage: int, state: int) -> str:
    return f"{DERIVATIVE}{stage}_{state}"


def output_call(b: int) -> str:
    return f"{OUTPUT_CALL}{b}"


def derivatives_call(b: int) -> str:
    return f"{DERIVATIVES_CALL}{b}"


def update_call(b: int) -> str:
    return f"{UPDATE_CALL}{b}"


def temporary(target: str, n: int) -> str:
    return f"{target}{TEMPORARY}{n}"


_CALL = re.compile(rf"\b[{OUTPUT_CALL}{DERIVATIVES_CALL}{UPDATE_CALL}](\d+)\(")
_TARGET = re.compile(r"^\s*([\w, ]+?)\s*=[^=]")
_SIGNAL = re.compile(rf"{SIGNAL}(\d+)")
_DERIVATIVE = re.compile(rf"{DERIVATIVE}\d+_(\d+)")
_TEMPORARY = re.compile(rf"{TEMPORARY}\d+$")


def called_block(line: str) -> int | None:
    """The block whose function ``line`` calls, or None."""
    m = _CALL.search(line)
    return int(m.group(1)) if m else None


def first_target(line: str) -> str | None:
    """The first variable ``line`` assigns, a temporary read as the target it came from."""
    m = _TARGET.match(line)
    return _TEMPORARY.sub("", m.group(1).split(",")[0].strip()) if m else None


def signal_index(name: str) -> int | None:
    """j of a signal's name ``s<j>``, or None."""
    m = _SIGNAL.fullmatch(name)
    return int(m.group(1)) if m else None


def derivative_state(name: str) -> int | None:
    """The state index of a derivative's name ``k<stage>_<n>``, or None."""
    m = _DERIVATIVE.fullmatch(name)
    return int(m.group(1)) if m else None

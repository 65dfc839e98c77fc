"""Blocks that bring their own C functions, called from the generated loop.

A block may define ``c_extern()``. Called after ``initialize`` (on the C
backend only), it returns a :class:`CExtern`, or a string saying why not
(then the block is called back in Python, as any Python-only block). The
functions have one signature::

    int fn(void *ctx, int64_t lane, double t, const double *x, const double *u, double *out)

with ``ctx``, the variant's index ``lane`` (0 in a single run), the time,
the block's continuous states ``x`` at that place, its inputs ``u`` (NULL
where none is computed yet: an output without direct feedthrough) and room
for the results. A nonzero result stops the loop (``dv_run`` returns -4) and
:meth:`CExtern.error` gives the exception to raise (it names the block, the
call that failed and the time).

* A discrete block: its outputs are its discrete state (held between its
  sample hits, no direct feedthrough), read without any call; at each sample
  hit ``fn`` writes its new discrete state.
* A continuous block: ``output`` writes its outputs wherever the schedule
  needs them (the major step and the Runge-Kutta stages), ``fn`` its state
  derivatives at each stage.

The generated C holds only the calls, not the addresses: they are passed at
run time (``EXF[2 i]`` = ``fn``, ``EXF[2 i + 1]`` = ``output``, ``EXC[i]`` = ``ctx``
in ``dv_args``), so the compiled loop stays valid when the block is
initialized again.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

__all__ = ["CExtern", "extern_of", "emit_call"]


@dataclass
class CExtern:
    """A block's C functions' and context's addresses, and its error after a failed call."""
    fn: int
    ctx: int
    error: Callable[[], BaseException | None]
    keep: object = None  # what the addresses point into (kept alive while the run lasts)
    output: int | None = None  # a continuous block's output function


def extern_of(block) -> CExtern | str | None:
    """The block's :class:`CExtern`, why it has none (a string), or None (no such method)."""
    method = getattr(block, "c_extern", None)
    if method is None:
        return None
    ext = method()
    if isinstance(ext, CExtern) and (ext.output is None) != block.is_discrete:
        return ("its C functions do not fit the block (a discrete block has an update, a "
                "continuous one derivatives and outputs)")
    return ext


def emit_call(line, slot: int, ext: int, tag: int, t: str, xs: list[str], us: list[str] | None,
              n_out: int) -> list[str]:
    """Write (through ``line``) the call of ``EXF[slot]`` with extern ``ext``'s context;
    return the C names of its results. ``tag`` makes the temporaries' names unique."""
    line(f"double exx{tag}[{max(1, len(xs))}] = {{{', '.join(xs) or '0.0'}}};")
    if us is not None:
        line(f"double exu{tag}[{max(1, len(us))}] = {{{', '.join(us) or '0.0'}}};")
    line(f"double exo{tag}[{max(1, n_out)}];")
    u = f"exu{tag}" if us is not None else "(const double *)0"
    line(f"if (EXF[{slot}](EXC[{ext}], lane, {t}, exx{tag}, {u}, exo{tag})) return -4;")
    return [f"exo{tag}[{j}]" for j in range(n_out)]

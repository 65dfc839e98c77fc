"""Discrete blocks that bring their own C update, called from the generated loop.

A discrete block may define ``c_extern()``. Called after ``initialize`` (on
the C backend only), it returns a :class:`CExtern`, or a string saying why
not (then the block is called back in Python, as any Python-only block). A
block with a :class:`CExtern`:

* has as outputs its discrete state (held between its sample hits, no direct
  feedthrough): the loop reads them from its state without running Python;
* at each sample hit, its update is one call of the C function at ``fn``::

      int fn(void *ctx, int64_t lane, double t, const double *u, double *x_new)

  with ``ctx``, the variant's index ``lane`` (0 in a single run), the time,
  the block's inputs and room for its new discrete state. A nonzero result
  stops the loop (``dv_run`` returns -4) and :meth:`CExtern.error` gives the
  exception to raise (it names the block, the call that failed and the time).

The generated C holds only the call, not ``fn`` or ``ctx``: their addresses
are passed at run time (``EXF``, ``EXC`` in ``dv_args``), so the compiled
loop stays valid when the block is initialized again.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

__all__ = ["CExtern", "extern_of", "call_lines"]


@dataclass
class CExtern:
    """A block's C update: the function's and its context's addresses, and its error."""
    fn: int
    ctx: int
    error: Callable[[], BaseException | None]
    keep: object = None  # what the addresses point into (kept alive while the run lasts)


def extern_of(block) -> CExtern | str | None:
    """The block's :class:`CExtern`, why it has none (a string), or None (no such method)."""
    method = getattr(block, "c_extern", None)
    if method is None:
        return None
    ext = method()
    if isinstance(ext, CExtern) and not block.is_discrete:
        return "its C update is for a discrete block, and it has continuous states"
    return ext


def call_lines(i: int, inputs: list[str], n_state: int) -> tuple[list[str], list[str]]:
    """C lines calling extern ``i`` with the C expressions ``inputs``, and the names of the
    new discrete state's values."""
    lines = [f"double exu{i}[{max(1, len(inputs))}] = {{{', '.join(inputs) or '0.0'}}};",
             f"double exo{i}[{max(1, n_state)}];",
             f"if (EXF[{i}](EXC[{i}], lane, t, exu{i}, exo{i})) return -4;"]
    return lines, [f"exo{i}[{j}]" for j in range(n_state)]

"""Continuous affine stand-ins for blocks that linear analysis cannot read directly.

A block may define ``analysis_surrogate()`` returning a block with the same
name and ports whose continuous dynamics are its linearisation (an FMU
stepped in co-simulation, for instance). :func:`for_analysis` swaps them in.
"""
from __future__ import annotations

import numpy as np

from ..model.block import Block
from ..model.diagram import Diagram

__all__ = ["LinearSurrogate", "for_analysis"]


class LinearSurrogate(Block):
    """dx/dt = dx0 + A (x - x0) + B (u - u0), y = y0 + C (x - x0) + D (u - u0)."""
    type_name = "linear_surrogate"

    def __init__(self, name, A, B, C, D, x0, u0, dx0, y0, states, inputs, outputs,
                 note: str = ""):
        self._m = [np.atleast_2d(np.asarray(m, float)) for m in (A, B, C, D)]
        self._x0, self._u0 = np.asarray(x0, float), np.asarray(u0, float)
        self._dx0 = np.asarray(dx0, float) if len(dx0) else np.zeros(len(states))
        self._y0 = np.asarray(y0, float) if len(y0) else self._m[2] @ self._x0
        self._names = (list(states), list(inputs), list(outputs))
        self.note = note
        super().__init__(name)

    def setup(self):
        states, inputs, outputs = self._names
        D = self._m[3]
        for n in inputs:
            self.declare_input(n)
        for i, n in enumerate(outputs):
            self.declare_output(n, feedthrough=bool(np.any(D[i] != 0.0)) if D.size else False)
        self.declare_continuous_state(states, tuple(self._x0))

    def _dev(self, x, u):
        return np.asarray(x, float) - self._x0, np.asarray(u, float) - self._u0

    def output(self, t, x, u):
        dx, du = self._dev(x, u)
        return tuple(self._y0 + self._m[2] @ dx + self._m[3] @ du)

    def derivatives(self, t, x, u):
        dx, du = self._dev(x, u)
        return tuple(self._dx0 + self._m[0] @ dx + self._m[1] @ du)


def for_analysis(diagram: Diagram) -> tuple[Diagram, list[str]]:
    """``diagram`` with every block that has an ``analysis_surrogate`` replaced by it,
    and one note per replacement (the same diagram if there is none)."""
    swaps = {name: blk.analysis_surrogate() for name, blk in diagram.blocks.items()
             if callable(getattr(blk, "analysis_surrogate", None))}
    if not swaps:
        return diagram, []
    out = Diagram(diagram.name)
    for name, blk in diagram.blocks.items():
        out.add(swaps.get(name, blk), diagram.block_locs.get(name))
    out.wires = list(diagram.wires)
    return out, [f"block '{n}': {b.note}" for n, b in swaps.items()]

"""Vector blocks: build a vector from signals, split it, pick elements from it.

Elements are numbered from 1, as in Simulink and in wires (``mux.y[2]``).
"""
from __future__ import annotations

from ..core.errors import DiagramError
from ..core.model.block import Block, Param, register


@register
class Mux(Block):
    """y = (u1, u2, ..., un) as one vector: the inputs' elements in order."""
    type_name = "mux"
    ports_note = "inputs u1 ... un (inherited widths), one per n; y of their total width"
    params = {"n": Param(2, "number of inputs", kind="int", min=1)}

    def setup(self):
        for i in range(self.n):
            self.declare_input(f"u{i + 1}", width=None)
        self.declare_output("y", width=sum(g.width for g in self.input_groups.values()))

    def output(self, t, x, u):
        return tuple(u)


@register
class Demux(Block):
    """Splits the vector u into outputs y1 ... yk of the widths ``widths``."""
    type_name = "demux"
    ports_note = "input u of the total of widths; outputs y1 ... yk, one per entry of widths"
    params = {"widths": Param(None, "the outputs' widths, e.g. [2, 1] (default: n scalars)",
                              kind="floats", min=1),
              "n": Param(2, "number of scalar outputs, if widths is not given", kind="int",
                         min=1)}

    def setup(self):
        widths = self.widths if self.widths is not None else (1,) * self.n
        if not widths or any(w != int(w) for w in widths):
            raise DiagramError(f"block '{self.name}': widths must be whole numbers >= 1, "
                               f"got {list(widths)}")
        self.declare_input("u", width=int(sum(widths)))
        for i, w in enumerate(widths):
            self.declare_output(f"y{i + 1}", width=int(w))

    def output(self, t, x, u):
        return tuple(u)


@register
class Selector(Block):
    """y = the elements of u at ``indices`` (1-based, as in Simulink), in that order."""
    type_name = "selector"
    ports_note = "input u of inherited width; output y of one element per index"
    params = {"indices": Param((1,), "the elements to pick, numbered from 1 (repeats allowed)",
                               kind="floats", min=1)}

    def setup(self):
        if not self.indices or any(i != int(i) for i in self.indices):
            raise DiagramError(f"block '{self.name}': indices must be whole numbers >= 1 "
                               f"(the first element is 1), got {list(self.indices)}")
        self.declare_input("u", width=None)
        width = self.input_width("u")
        self._pick = [int(i) - 1 for i in self.indices]
        bad = [i + 1 for i in self._pick if i >= width]
        if bad:
            self.width_error(f"indices {bad} are beyond the width {width} of its input u "
                             "(elements are numbered from 1)")
            self._pick = [min(i, width - 1) for i in self._pick]
        self.declare_output("y", width=len(self._pick))

    def output(self, t, x, u):
        return tuple(u[i] for i in self._pick)

"""Static math and nonlinear blocks."""
from __future__ import annotations

import numpy as np

from ..core.model.block import Block, Param, register
from ..core.errors import DiagramError
from .elementwise import VectorParam, as_array, common_width, per_element, split_inputs


@register
class Sum(Block):
    """y = sum of the inputs u1, u2, ... each with the sign given in ``signs``.

    Element-wise on vectors: each input has the output's width or is a scalar."""
    type_name = "sum"
    ports_note = "inputs u1 ... un, one per character of signs (inherited widths)"
    params = {"signs": Param("+-", "one + or - per input, e.g. '+-'", kind="str")}

    def setup(self):
        if not self.signs or set(self.signs) - {"+", "-"}:
            raise DiagramError(f"block '{self.name}': signs must be a string of + and -, "
                               f"e.g. '+-', got '{self.signs}'")
        names = [f"u{i + 1}" for i in range(len(self.signs))]
        for name in names:
            self.declare_input(name, width=None)
        self.n = common_width(self, names)
        self.declare_output("y", width=self.n)
        if self.n == 1:
            terms = "".join(f" {c} u{i + 1}" for i, c in enumerate(self.signs))
            self.output_expr = {"y": terms.lstrip(" +")}

    def output(self, t, x, u):
        parts = split_inputs(self, u, self.n)
        out = []
        for j in range(self.n):
            acc = parts[0][j] if self.signs[0] == "+" else -parts[0][j]
            for sign, part in zip(self.signs[1:], parts[1:]):
                acc = acc + part[j] if sign == "+" else acc - part[j]
            out.append(acc)
        return tuple(out)


@register
class Gain(Block):
    """y = k u.

    Element-wise for a number or a list k (one gain per element); y = K u for a
    matrix K (a list of rows)."""
    type_name = "gain"
    ports_note = ("u and y of inherited width (a number k); of k's length (a list k); "
                  "u of K's columns and y of its rows (a matrix K)")
    params = {"k": VectorParam(1.0, "gain", matrix=True)}

    def setup(self):
        k = self.k
        if isinstance(k, tuple) and isinstance(k[0], tuple):  # a matrix
            self._rows = k
            self.declare_input("u", width=len(k[0]))
            self.declare_output("y", width=len(k))
            return
        self._rows = None
        self.declare_input("u", width=None)
        self.n = common_width(self, ["u"], len(k) if isinstance(k, tuple) else 1)
        self.declare_output("y", width=self.n)
        if self.n == 1 and not isinstance(k, tuple):
            self.output_expr = {"y": "k * u"}  # as before vectors (k stays tunable in an FMU)
        else:
            self._k = per_element(k, self.n, "k", self)

    def output(self, t, x, u):
        if self._rows is not None:
            out = []
            for row in self._rows:
                acc = 0.0
                for c, v in zip(row, u):
                    acc = acc + c * v
                out.append(acc)
            return tuple(out)
        if len(u) == 1:
            return tuple(k * u[0] for k in self._k)
        return tuple(k * v for k, v in zip(self._k, u))


@register
class Product(Block):
    """y = u1 u2 ... (``n`` inputs), element-wise on vectors."""
    type_name = "product"
    ports_note = "inputs u1 ... un, one per n (inherited widths)"
    params = {"n": Param(2, "number of inputs", kind="int", min=1)}

    def setup(self):
        names = [f"u{i + 1}" for i in range(self.n)]
        for name in names:
            self.declare_input(name, width=None)
        self.width = common_width(self, names)
        self.declare_output("y", width=self.width)
        if self.width == 1:
            self.output_expr = {"y": " * ".join(names)}

    def output(self, t, x, u):
        parts = split_inputs(self, u, self.width)
        out = []
        for j in range(self.width):
            acc = parts[0][j]
            for part in parts[1:]:
                acc = acc * part[j]
            out.append(acc)
        return tuple(out)


def _side_events():
    """``zero_crossings`` and ``mode_after`` of a block with limits ``lower`` and ``upper``:
    the mode is -1 below the lower one, 1 above the upper one, else 0 (for events)."""
    def zero_crossings(self, t, x, u, mode):
        return (u[0] - self.lower, u[0] - self.upper)

    def mode_after(self, t, x, u, mode):
        return 1 if u[0] > self.upper else -1 if u[0] < self.lower else 0
    return zero_crossings, mode_after


@register
class Saturation(Block):
    """y = u limited to [lower, upper], element-wise (a list gives one limit per element)."""
    type_name = "saturation"
    params = {"lower": VectorParam(-1.0, "lower limit (-inf: none)", allow_inf=True),
              "upper": VectorParam(1.0, "upper limit (inf: none)", allow_inf=True)}

    def setup(self):
        lists = [len(v) for v in (self.lower, self.upper) if isinstance(v, tuple)]
        self.declare_input("u", width=None)
        self.n = common_width(self, ["u"], max(lists, default=1))
        lo = per_element(self.lower, self.n, "lower", self)
        hi = per_element(self.upper, self.n, "upper", self)
        if any(np.any(as_array(a) > as_array(b)) for a, b in zip(lo, hi)):
            def shown(v):
                return f"[{', '.join(f'{x:g}' for x in v)}]" if isinstance(v, tuple) else f"({v})"
            raise DiagramError(f"block '{self.name}': lower {shown(self.lower)} must not exceed "
                               f"upper {shown(self.upper)}")
        self.declare_output("y", width=self.n)
        if self.n == 1 and not lists:  # as before vectors (the limits stay tunable in an FMU)
            self.output_expr = {"y": "clip(u, lower, upper)"}
            self.declare_zero_crossings(("lower", "upper"))  # events: _side_events below
        else:  # a vector: no modes (its kinks are left to the error control)
            self._lo, self._hi = lo, hi

    zero_crossings, mode_after = _side_events()

    def output_in_mode(self, t, x, u, mode):
        if mode is None:
            return self.output(t, x, u)
        return ((self.lower, u[0], self.upper)[mode + 1],)

    def output(self, t, x, u):
        clip = self.ops.clip
        if len(u) == 1:
            return tuple(clip(u[0], lo, hi) for lo, hi in zip(self._lo, self._hi))
        return tuple(clip(v, lo, hi) for v, lo, hi in zip(u, self._lo, self._hi))

    def kink(self, t, x, u):
        """Where the input sits on a limit (saturated, slope 0), else None."""
        lo = per_element(self.lower, self.n, "lower", self)
        hi = per_element(self.upper, self.n, "upper", self)
        for j in range(self.n):
            v = u[0] if len(u) == 1 else u[j]
            where = "" if self.n == 1 else f"element {j + 1} "
            note = _limit_side(v, lo[j], hi[j], where + "is saturated at its {} "
                               "limit {:g} (input {:.6g}): its slope there is 0")
            if note:
                return note
        return None


@register
class DeadZone(Block):
    """y = 0 inside [lower, upper], u - upper above it, u - lower below it."""
    type_name = "dead_zone"
    params = {"lower": Param(-0.5, "start of the dead zone"),
              "upper": Param(0.5, "end of the dead zone")}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")
        self.output_expr = {"y": "u - clip(u, lower, upper)"}
        self.declare_zero_crossings(("lower", "upper"))  # events: _side_events below

    zero_crossings, mode_after = _side_events()

    def output_in_mode(self, t, x, u, mode):
        if mode is None:
            return (u[0] - self.ops.clip(u[0], self.lower, self.upper),)
        return ((u[0] - self.lower, 0.0, u[0] - self.upper)[mode + 1],)

    def kink(self, t, x, u):
        """Where the input is inside the dead zone (slope 0) or on its edge, else None."""
        e = float(u[0])
        if self.lower < e < self.upper and not _near(e, self.lower) and not _near(e, self.upper):
            return (f"is inside its dead zone [{self.lower:g}, {self.upper:g}] (input {e:.6g}): "
                    "its slope there is 0")
        for side, edge in (("lower", self.lower), ("upper", self.upper)):
            if _near(e, edge):
                return f"is at the {side} edge {edge:g} of its dead zone (input {e:.6g})"
        return None


@register
class RateLimiter(Block):
    """Limits the rate of change of u to [falling, rising] per second.

    Discrete, sampled every ``period`` s (default: the base step); the first
    sample is limited against ``initial``.
    """
    type_name = "rate_limiter"
    params = {"rising": Param(1.0, "largest rising rate (inf: none)", "1/s", min=0.0,
                              allow_inf=True),
              "falling": Param(-1.0, "largest falling rate (<= 0; -inf: none)", "1/s", max=0.0,
                               allow_inf=True),
              "initial": Param(0.0, "output before the first sample"),
              "period": Param(None, "sample period (default: base step dt)", "s",
                              min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")
        self.declare_discrete_state((self.initial,), self.period, names=("y",))
        self._ts = None

    def initialize(self, context):
        self._ts = self.period if self.period is not None else context.dt

    def output(self, t, x, u):
        prev = x[0]
        return (self.ops.clip(u[0], prev + self.falling * self._ts, prev + self.rising * self._ts),)

    def update(self, t, x, u):
        return self.output(t, x, u)

    def kink(self, t, x, u):
        """Where the input moves faster than the limit allows (slope 0), else None."""
        prev, ts = float(x[0]), self._ts or 0.0
        return _limit_side(u[0], prev + self.falling * ts, prev + self.rising * ts,
                           "is rate-limited on its {} side (band edge {:g}, input {:.6g}): "
                           "its slope there is 0")


def _near(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-6 * max(1.0, abs(b))


def _limit_side(u, lower, upper, text: str) -> str | None:
    """``text`` with the side, the limit and ``u`` when ``u`` is at or beyond a limit."""
    u = float(u)
    for side, limit in (("upper", float(upper)), ("lower", float(lower))):
        beyond = u > limit if side == "upper" else u < limit
        if np.isfinite(limit) and (beyond or _near(u, limit)):
            return text.format(side, limit, u)
    return None

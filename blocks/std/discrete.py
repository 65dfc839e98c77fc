"""Discrete linear blocks and the discrete PID controller.

Each is sampled every ``period`` seconds (default: the base step ``dt``). At a
sample hit ``k`` the output is computed from the state and the input at that
time and held until the next hit; then the state moves on (Simulink's
fixed-step semantics, as ``unit_delay`` and ``zoh``).
"""
from __future__ import annotations

import math

import numpy as np

from ..core.errors import DiagramError, ParamError
from ..core.model.block import Block, Param, register
from .dynamic import canonical_form, sparse_dot, sparse_rows

__all__ = ["DiscreteStateSpace", "DiscreteTransferFcn", "DiscretePID"]

_PERIOD = Param(None, "sample period (default: base step dt)", "s", min=0.0, open_min=True)


class _DiscreteLinear(Block):
    """x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], sampled every ``period``."""

    def _declare(self, A, B, C, D, x0=None):
        A, B, C, D = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C, D))
        n = A.shape[0] if A.size else 0
        if n and A.shape[1] != n:
            raise ParamError(f"block '{self.name}': A must be square (n x n, n states), got "
                             f"{A.shape[0]}x{A.shape[1]}", "A")
        m = B.shape[1] if n else D.shape[1]
        p = C.shape[0] if n else D.shape[0]
        shapes = {"A": (n, n), "B": (n, m), "C": (p, n), "D": (p, m)}
        for name, M in zip("ABCD", (A, B, C, D)):
            if (n or name == "D") and M.shape != shapes[name]:
                raise ParamError(f"block '{self.name}': {name} must be {shapes[name][0]}x"
                                 f"{shapes[name][1]} (A is {n}x{n}, B has {m} columns, C "
                                 f"{p} rows), got {M.shape[0]}x{M.shape[1]}", name)
        self.A, self.B, self.C, self.D = A, B, C, D
        self._A, self._B = (sparse_rows(A), sparse_rows(B)) if n else ((), ())
        self._C = sparse_rows(C) if n else tuple(() for _ in range(p))
        self._D = sparse_rows(D)
        for name in ([f"u{i + 1}" for i in range(m)] if m > 1 else ["u"]):
            self.declare_input(name)
        feed = bool(np.any(D != 0.0))
        for name in ([f"y{i + 1}" for i in range(p)] if p > 1 else ["y"]):
            self.declare_output(name, feedthrough=feed)
        x0 = (0.0,) * n if x0 is None else tuple(x0)
        if len(x0) != n:
            raise ParamError(f"block '{self.name}': x0 has {len(x0)} entries, A is {n}x{n}",
                             "x0")
        self.declare_discrete_state(x0, self.period, names=[f"x{i + 1}" for i in range(n)])

    def output(self, t, x, u):
        return tuple(sparse_dot(c, x, 0.0) + sparse_dot(d, u, 0.0)
                     for c, d in zip(self._C, self._D))

    def update(self, t, x, u):
        return tuple(sparse_dot(a, x, 0.0) + sparse_dot(b, u, 0.0)
                     for a, b in zip(self._A, self._B))


@register
class DiscreteStateSpace(_DiscreteLinear):
    """x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], sampled every ``period`` s.

    Matrices are lists of rows, as for ``state_space``.
    """
    type_name = "discrete_state_space"
    ports_note = ("one input u, or u1 ... um for m > 1 columns of B (and D); "
                  "one output y, or y1 ... yp for p > 1 rows of C (and D)")
    params = {"A": Param(((0.0,),), "state matrix (n x n)", kind="matrix"),
              "B": Param(((1.0,),), "input matrix (n x m)", kind="matrix"),
              "C": Param(((1.0,),), "output matrix (p x n)", kind="matrix"),
              "D": Param(((0.0,),), "feedthrough matrix (p x m)", kind="matrix"),
              "x0": Param(None, "initial state (default zeros)", kind="floats"),
              "period": _PERIOD}

    def setup(self):
        self._declare(self.A, self.B, self.C, self.D, self.x0)


@register
class DiscreteTransferFcn(_DiscreteLinear):
    """Discrete transfer function num(z)/den(z), coefficients in DESCENDING powers of z.

    As ``scipy.signal.dlti`` and Simulink's Discrete Transfer Fcn: ``num: [1]``,
    ``den: [1, -0.5]`` is 1/(z - 0.5), a one-sample lag. (Coefficients in powers
    of z^-1, as ``scipy.signal.lfilter``'s b and a, are the same lists when num
    is padded with leading zeros to the length of den.) Must be proper; starts
    at rest; sampled every ``period`` s.
    """
    type_name = "discrete_transfer_fcn"
    params = {"num": Param((1.0,), "numerator coefficients, descending powers of z",
                           kind="floats"),
              "den": Param((1.0, -0.5), "denominator coefficients, descending powers of z",
                           kind="floats"),
              "period": _PERIOD}

    def setup(self):
        num = np.trim_zeros(np.asarray(self.num, float), "f")
        den = np.trim_zeros(np.asarray(self.den, float), "f")
        if den.size == 0:
            raise ParamError(f"block '{self.name}': den must not be all zeros", "den")
        if num.size > den.size:
            raise ParamError(f"block '{self.name}': improper transfer function (numerator "
                             f"degree {num.size - 1} above denominator degree "
                             f"{den.size - 1}); it would need future inputs", "num")
        self._declare(*canonical_form(num, den))


@register
class DiscretePID(Block):
    """Discrete PID, parallel form: y = clip(kp e + I + D, lower, upper).

    With sample period Ts, ``method`` integrates both the integral and the
    derivative filter: ``forward_euler`` (I(z) = ki Ts/(z - 1), D(z) = kd N (z - 1)/
    (z - 1 + N Ts), needs N Ts < 2) or ``trapezoidal`` (I(z) = ki Ts/2 (z + 1)/(z - 1),
    the Tustin map of kd N s/(s + N)). Anti-windup while the output is limited:
    ``clamping`` stops the integral when its increment would push further into
    the limit; ``back_calculation`` adds kb Ts (y - v) to it (v the unlimited
    output). Sampled every ``period`` s (default: the base step).
    """
    type_name = "discrete_pid"
    params = {"kp": Param(1.0, "proportional gain"),
              "ki": Param(0.0, "integral gain", "1/s"),
              "kd": Param(0.0, "derivative gain", "s"),
              "n": Param(100.0, "derivative filter coefficient N", "1/s", min=0.0,
                         open_min=True),
              "method": Param("forward_euler", "integration of the integral and the filter",
                              kind="str", choices=("forward_euler", "trapezoidal")),
              "lower": Param(-math.inf, "lower output limit (-inf: none)", allow_inf=True),
              "upper": Param(math.inf, "upper output limit (inf: none)", allow_inf=True),
              "anti_windup": Param("none", "integral anti-windup while the output is limited",
                                   kind="str", choices=("none", "clamping", "back_calculation")),
              "kb": Param(1.0, "back-calculation gain", "1/s", min=0.0),
              "initial_integral": Param(0.0, "initial value of the integral term I"),
              "period": _PERIOD}

    def setup(self):
        if np.any(np.asarray(self.lower) > np.asarray(self.upper)):
            raise ParamError(f"block '{self.name}': lower ({self.lower}) must not exceed "
                             f"upper ({self.upper})", "lower")
        self.declare_input("e")
        self.declare_output("y")
        self.declare_discrete_state((self.initial_integral, 0.0), self.period,
                                    names=("integral", "filter"))
        self._ts = None
        if self.period is not None:
            self._coefficients(self.period)

    def initialize(self, context):
        self._coefficients(self.period if self.period is not None else context.dt)

    def _coefficients(self, ts: float) -> None:
        trap = self.method == "trapezoidal"
        if not trap and np.any(np.asarray(self.n) * ts >= 2.0):
            raise DiagramError(f"block '{self.name}': the forward-Euler derivative filter is "
                               f"unstable for n * Ts >= 2 (n = {self.n}, Ts = {ts:g} s); "
                               "lower n, shorten the period or use method: trapezoidal")
        self._ts = ts
        self._half = 0.5 * self.ki * ts if trap else 0.0
        self._den = 1.0 + 0.5 * self.n * ts if trap else 1.0

    def _terms(self, x, e):
        """(v, y, raw derivative): the unlimited and the limited output."""
        d_raw = self.n * (e - x[1]) / self._den
        v = self.kp * e + x[0] + self._half * e + self.kd * d_raw
        return v, self.ops.clip(v, self.lower, self.upper), d_raw

    def output(self, t, x, u):
        return (self._terms(x, u[0])[1],)

    def update(self, t, x, u):
        e = u[0]
        v, y, d_raw = self._terms(x, e)
        inc = self.ki * self._ts * e
        if self.anti_windup == "clamping":
            inc = self.ops.where((v - y) * inc > 0.0, 0.0, inc)
        elif self.anti_windup == "back_calculation":
            inc = inc + self.kb * self._ts * (y - v)
        return (x[0] + inc, x[1] + self._ts * d_raw)

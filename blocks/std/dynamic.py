"""Dynamic blocks: continuous and discrete state."""
from __future__ import annotations

import numpy as np

from ..core.model.block import Block, Param, register
from ..core.errors import DiagramError
from .elementwise import VectorParam, common_width, per_element


class _Linear(Block):
    """dx/dt = A x + B u, y = C x + D u, with matrices as nested tuples."""

    lane_lists = True
    #: u's width is inherited (transfer_fcn: one copy per element)
    inherit_u = False

    def _set_matrices(self, A, B, C, D):
        """Declare the ports of A, B, C, D: 2-D, or (a batch) ``(lanes, rows, cols)`` stacks."""
        stacked = [_stacked(m) for m in (A, B, C, D)]
        if any(m.ndim == 3 for m in stacked):
            lanes = max(m.shape[0] for m in stacked if m.ndim == 3)
            A, B, C, D = (m if m.ndim == 3 else np.broadcast_to(m, (lanes,) + m.shape)
                          for m in stacked)
            rows = _lane_rows
        else:
            A, B, C, D = stacked
            rows = sparse_rows
        n = A.shape[-2]
        if A.size == 0:
            n = 0
        self.n_in = B.shape[-1] if n else D.shape[-1]
        self.n_out = C.shape[-2] if n else D.shape[-2]
        shapes = {"A": (n, n), "B": (n, self.n_in), "C": (self.n_out, n),
                  "D": (self.n_out, self.n_in)}
        for name, m in zip("ABCD", (A, B, C, D)):
            if n == 0 and name != "D":
                continue
            if m.shape[-2:] != shapes[name]:
                raise DiagramError(f"block '{self.name}': {name} must be "
                                   f"{shapes[name][0]}x{shapes[name][1]}, got "
                                   f"{m.shape[-2]}x{m.shape[-1]}")
        self.A, self.B, self.C, self.D = A, B, C, D
        self._A, self._B = rows(A) if n else (), rows(B) if n else ()
        self._C = rows(C) if n else tuple(() for _ in range(self.n_out))
        self._D = rows(D)
        feed = bool(np.any(D != 0.0))
        if getattr(self, "vector_ports", False):
            self.declare_input("u", width=None if self.inherit_u else self.n_in)
            self.declare_output("y", feedthrough=feed, width=self.n_out)
            return n
        names = [f"u{i + 1}" for i in range(self.n_in)] if self.n_in > 1 else ["u"]
        for nm in names:
            self.declare_input(nm, width=None if self.inherit_u else 1)
        outs = [f"y{i + 1}" for i in range(self.n_out)] if self.n_out > 1 else ["y"]
        for nm in outs:
            self.declare_output(nm, feedthrough=feed)
        return n

    def output(self, t, x, u):
        return tuple(sparse_dot(c, x, 0.0) + sparse_dot(d, u, 0.0)
                     for c, d in zip(self._C, self._D))

    def derivatives(self, t, x, u):
        return tuple(sparse_dot(a, x, 0.0) + sparse_dot(b, u, 0.0)
                     for a, b in zip(self._A, self._B))

    def jacobian(self, t, x, u):
        return self.A, self.B, self.C, self.D


def sparse_rows(M):
    """Sparse rows as (index, coefficient) lists: they keep the per-step cost small."""
    return tuple(tuple((j, float(v)) for j, v in enumerate(r) if v != 0.0) for r in M)


def _lane_rows(M):
    """:func:`sparse_rows` of a ``(lanes, rows, cols)`` stack: a coefficient that differs
    between variants is an array of them, kept if it is nonzero in any (adding
    the exact 0 of the others leaves their sums as in their single runs)."""
    out = []
    for i in range(M.shape[1]):
        row = []
        for j in range(M.shape[2]):
            col = M[:, i, j]
            if np.all(col == col[0]):
                if col[0] != 0.0:
                    row.append((j, float(col[0])))
            else:
                row.append((j, np.ascontiguousarray(col)))
        out.append(tuple(row))
    return tuple(out)


def _stacked(value) -> np.ndarray:
    """A matrix as a 2-D array, or as ``(lanes, rows, cols)`` if an entry is an
    array of variants (the others are repeated in every lane)."""
    if isinstance(value, np.ndarray):
        return value if value.ndim == 3 else np.atleast_2d(value.astype(float))
    lanes = {np.size(v) for r in value for v in r if isinstance(v, np.ndarray)}
    if not lanes:
        return np.atleast_2d(np.asarray(value, dtype=float))
    n = max(lanes)
    return np.stack([np.stack([np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in r],
                              axis=-1) for r in value], axis=-2)


def sparse_dot(row, v, acc):
    for j, c in row:
        acc = acc + c * v[j]
    return acc


def _matrix(value, what):
    try:
        m = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise DiagramError(f"{what} must be a matrix: a list of rows of numbers") from None
    if m.ndim == 1 and m.size:
        m = m[None, :]
    return m


@register
class StateSpace(_Linear):
    """dx/dt = A x + B u, y = C x + D u. Matrices are lists of rows."""
    type_name = "state_space"
    ports_note = ("one input u, or u1 ... um for m > 1 columns of B (and D); "
                  "one output y, or y1 ... yp for p > 1 rows of C (and D); with "
                  "vector_ports: true, one input u of width m and one output y of width p")
    params = {"A": Param(((0.0,),), "state matrix (n x n)", kind="matrix"),
              "B": Param(((1.0,),), "input matrix (n x m)", kind="matrix"),
              "C": Param(((1.0,),), "output matrix (p x n)", kind="matrix"),
              "D": Param(((0.0,),), "feedthrough matrix (p x m)", kind="matrix"),
              "x0": Param(None, "initial state (default zeros)", kind="floats"),
              "vector_ports": Param(False, "one vector input u (width m) and one vector "
                                    "output y (width p) instead of u1 ... um, y1 ... yp",
                                    kind="bool")}

    def setup(self):
        n = self._set_matrices(self.A, self.B, self.C, self.D)
        x0 = self.x0 if self.x0 is not None else (0.0,) * n
        if len(x0) != n:
            raise DiagramError(f"block '{self.name}': x0 has {len(x0)} entries, A is {n}x{n}")
        self.declare_continuous_state([f"x{i + 1}" for i in range(n)], x0)


@register
class TransferFcn(_Linear):
    """Continuous transfer function num(s)/den(s), coefficients in descending powers of s.

    Realised in controllable canonical form, initially at rest. Must be proper.
    """
    type_name = "transfer_fcn"
    params = {"num": Param((1.0,), "numerator coefficients", kind="floats"),
              "den": Param((1.0, 1.0), "denominator coefficients", kind="floats")}

    ports_note = ("u and y of inherited width: a vector input is filtered element by "
                  "element (one copy of the transfer function per element)")
    inherit_u = True

    def setup(self):
        self.copies = self.input_width("u")
        self.vector_ports = self.copies > 1
        lanes = {np.size(v) for v in self.num + self.den if isinstance(v, np.ndarray)}
        if not lanes:
            A, B, C, D = self._canonical(self.num, self.den)
        else:  # each variant's realisation, as in its single run
            each = [self._canonical(*([v[k] if isinstance(v, np.ndarray) else v for v in p]
                                      for p in (self.num, self.den)))
                    for k in range(max(lanes))]
            if len({m[0].shape for m in each}) > 1:
                raise DiagramError(f"block '{self.name}': the order of the transfer function "
                                   "differs between variants (a leading coefficient is 0 in "
                                   "some); it must be the same in all")
            A, B, C, D = (np.stack([np.atleast_2d(np.asarray(m[i], dtype=float)) for m in each])
                          for i in range(4))
        if self.copies > 1:
            A, B, C, D = (_block_diagonal(np.asarray(m, dtype=float), self.copies)
                          for m in (A, B, C, D))
        n = A.shape[-1]
        self._set_matrices(A, B, C, D)
        self.declare_continuous_state([f"x{i + 1}" for i in range(n)], (0.0,) * n)

    def _canonical(self, num, den):
        num = np.trim_zeros(np.asarray(num, float), "f")
        den = np.trim_zeros(np.asarray(den, float), "f")
        if den.size == 0:
            raise DiagramError(f"block '{self.name}': den must not be all zeros")
        if num.size > den.size:
            raise DiagramError(f"block '{self.name}': improper transfer function "
                               "(numerator order above denominator order)")
        return canonical_form(num, den)


def canonical_form(num, den):
    """``(A, B, C, D)`` of num/den in controllable canonical form (continuous or
    discrete: the same matrices), coefficients in descending powers; ``den[0] != 0``
    and ``num`` no longer than ``den`` (checked by the caller)."""
    num, den = num / den[0], den / den[0]
    n = den.size - 1
    num = np.concatenate([np.zeros(n + 1 - num.size), num])
    d = num[0]
    A = np.zeros((n, n))
    if n:
        A[:-1, 1:] = np.eye(n - 1)
        A[-1, :] = -den[1:][::-1]
    B = np.zeros((n, 1))
    if n:
        B[-1, 0] = 1.0
    C = (num[1:] - d * den[1:])[::-1][None, :] if n else np.zeros((1, 0))
    return A, B, C, [[d]]


def _block_diagonal(M, copies: int):
    """``copies`` of matrix ``M`` (2-D, or a batch's ``(lanes, rows, cols)`` stack)
    on the diagonal of a larger one."""
    r, c = M.shape[-2:]
    out = np.zeros(M.shape[:-2] + (copies * r, copies * c))
    for i in range(copies):
        out[..., i * r:(i + 1) * r, i * c:(i + 1) * c] = M
    return out


@register
class Integrator(Block):
    """dy/dt = u, y(0) = initial; element-wise on a vector (a list initial sets its width)."""
    type_name = "integrator"
    ports_note = "u and y of inherited width (or of the length of a list initial)"
    params = {"initial": VectorParam(0.0, "initial output")}

    def setup(self):
        self.declare_input("u", width=None)
        init = self.initial
        self.n = common_width(self, ["u"], len(init) if isinstance(init, tuple) else 1)
        self.declare_output("y", feedthrough=False, width=self.n)
        if self.n == 1 and not isinstance(init, tuple):
            self.declare_continuous_state(("x",), (init,))
        else:
            self.declare_continuous_state([f"x{i + 1}" for i in range(self.n)],
                                          per_element(init, self.n, "initial", self))

    def output(self, t, x, u):
        return (x[0],) if self.n == 1 else tuple(x[i] for i in range(self.n))

    def derivatives(self, t, x, u):
        if self.n == 1:
            return (u[0],)
        return tuple(u[i] if len(u) > 1 else u[0] for i in range(self.n))

    def jacobian(self, t, x, u):
        n, m = self.n, len(u)
        B = np.eye(n) if m == n else np.ones((n, 1))
        return np.zeros((n, n)), B, np.eye(n), np.zeros((n, m))


@register
class PID(Block):
    """y = kp e + ki integral(e) + kd N s/(s + N) e  (parallel form, filtered derivative)."""
    type_name = "pid"
    params = {"kp": Param(1.0, "proportional gain"),
              "ki": Param(0.0, "integral gain", "1/s"),
              "kd": Param(0.0, "derivative gain", "s"),
              "n": Param(100.0, "derivative filter coefficient", "1/s", min=0.0, open_min=True),
              "initial_integral": Param(0.0, "initial value of the integral")}

    def setup(self):
        self.declare_input("e")
        self.declare_output("y")
        self.declare_continuous_state(("integral", "filter"), (self.initial_integral, 0.0))

    def output(self, t, x, u):
        e = u[0]
        # derivative part: kd N (e - filter state)
        return (self.kp * e + self.ki * x[0] + self.kd * self.n * (e - x[1]),)

    def derivatives(self, t, x, u):
        e = u[0]
        return (e, self.n * (e - x[1]))

    def jacobian(self, t, x, u):
        kdn = self.kd * self.n
        A = np.array([[0.0, 0.0], [0.0, -self.n]])
        B = np.array([[1.0], [self.n]])
        C = np.array([[self.ki, -kdn]])
        D = np.array([[self.kp + kdn]])
        return A, B, C, D


@register
class UnitDelay(Block):
    """y[k] = u[k-1]: holds its input for one sample period."""
    type_name = "unit_delay"
    params = {"initial": Param(0.0, "output before the first sample"),
              "period": Param(None, "sample period (default: base step dt)", "s",
                              min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y", feedthrough=False)
        self.declare_discrete_state((self.initial,), self.period, names=("x",))

    def output(self, t, x, u):
        return (x[0],)

    def update(self, t, x, u):
        return (u[0],)


@register
class ZeroOrderHold(Block):
    """Samples u every ``period`` s and holds it."""
    type_name = "zoh"
    params = {"period": Param(None, "sample period (default: base step dt)", "s",
                              min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")
        self.declare_discrete_state((), self.period)

    def output(self, t, x, u):
        return (u[0],)

    def update(self, t, x, u):
        return ()


@register
class Scope(Block):
    """A sink: the signals wired to it are always logged (and may be plotted)."""
    type_name = "scope"
    ports_note = "inputs u1 ... un, one per n, each of inherited width"
    is_sink = True
    params = {"n": Param(1, "number of inputs", kind="int", min=1)}

    def setup(self):
        for i in range(self.n):
            self.declare_input(f"u{i + 1}", width=None)

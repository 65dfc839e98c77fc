"""Cost expressions over the signals of a batch run: one number per lane.

A cost is an arithmetic expression (Python syntax, evaluated by walking its
syntax tree; nothing is passed to :func:`eval`) of

* numbers, ``+ - * / **``, parentheses, the constants ``pi e deg inf`` and
  names given with ``defines`` (one value per scenario);
* signals ``BLOCK.PORT`` (a value per lane and sample) and arithmetic on
  them, e.g. ``ref.y - plant.z``;
* metric functions of a signal, each with an optional time window
  ``[t0, t1]`` (seconds; a negative time counts back from the end, so
  ``rms(e, -20)`` is the RMS of ``e`` over the last 20 s):
  ``ise iae itae rms energy tv maxabs mean final`` (``final(x)`` is the
  last sample), and of a response ``y`` and its reference ``r``:
  ``overshoot(y, r)`` (percent of the step from ``y[0]`` to ``r[-1]``) and
  ``settling(y, r[, band])`` (2 % by default; the run's length if ``y``
  has not settled at the end, so that a cost stays finite);
* the bare metric names, which apply to the default signals: ``Y`` the
  tracked output, ``R`` its reference (``--track Y:R``) and ``U`` the
  actuator (``--actuator U``): ``ISE IAE ITAE RMS`` of ``R - Y``,
  ``overshoot settling`` of ``Y`` against ``R``, ``TV energy maxu`` of
  ``U``, ``maxe`` = ``maxabs(R - Y)``;
* the scalar functions ``max(a, b, ...)``, ``min(a, b, ...)``, ``abs sqrt
  exp log`` (on numbers or element-wise on signals).

Metric and function names are case-insensitive (``ISE`` = ``ise``).
"""
from __future__ import annotations

import ast
from dataclasses import dataclass, field

import numpy as np

from ..core.errors import UserError, did_you_mean
from ..core.model.arithmetic import CONSTANTS
from . import measures as _m

MAX_LENGTH = 2000

_SIGNAL_METRICS = {           # name -> f(t, x) on a window
    "ise": _m.ise, "iae": _m.iae, "itae": _m.itae, "rms": _m.rms,
    "energy": _m.control_energy, "tv": _m.total_variation, "maxabs": _m.max_abs,
    "mean": lambda t, x: (np.asarray(_m.trapezoid(t, x)) / (t[-1] - t[0]) if t.size > 1
                          else x[..., 0]),
    "final": lambda t, x: x[..., -1],
}
_PAIR_METRICS = ("overshoot", "settling")
METRIC_FUNCTIONS = tuple(_SIGNAL_METRICS) + _PAIR_METRICS
_ELEMENTWISE = {"abs": np.abs, "sqrt": np.sqrt, "exp": np.exp, "log": np.log}
_REDUCE = {"max": np.maximum, "min": np.minimum}
FUNCTIONS = METRIC_FUNCTIONS + tuple(_ELEMENTWISE) + tuple(_REDUCE)

#: bare metric names -> (function, default signals it applies to)
BARE = {"ise": ("ise", "E"), "iae": ("iae", "E"), "itae": ("itae", "E"),
        "rms": ("rms", "E"), "overshoot": ("overshoot", "YR"), "settling": ("settling", "YR"),
        "tv": ("tv", "U"), "energy": ("energy", "U"), "maxu": ("maxabs", "U"),
        "maxe": ("maxabs", "E")}
BARE_SPELLING = {"ise": "ISE", "iae": "IAE", "itae": "ITAE", "rms": "RMS",
                 "overshoot": "overshoot", "settling": "settling", "tv": "TV",
                 "energy": "energy", "maxu": "maxu", "maxe": "maxe"}

_BINARY = {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply,
           ast.Div: np.divide, ast.Pow: np.power}


class Signal:
    """A signal of a batch run: ``(N, T)`` values (one row per lane)."""
    __slots__ = ("v",)

    def __init__(self, v):
        self.v = v


def _value(x):
    return x.v if isinstance(x, Signal) else x


def _lift(x):
    """A per-lane number as a column against signals; signals as they are."""
    if isinstance(x, Signal):
        return x.v
    x = np.asarray(x, dtype=float)
    return x[..., None] if x.ndim else x


@dataclass
class Cost:
    """A parsed cost expression (plain data: it crosses to dask workers as it is)."""
    text: str
    defines: tuple[str, ...] = ()
    tree: ast.Expression = field(default=None, repr=False)

    def __post_init__(self):
        if self.tree is None:
            self.tree = parse(self.text, self.defines)

    # -------------------------------------------------------------- what it needs
    def signals(self) -> list[str]:
        """The ``BLOCK.PORT`` signals named in the expression, in order."""
        out = []
        for node in ast.walk(self.tree):
            name = _signal_name(node)
            if name:
                out.append(name)
        return list(dict.fromkeys(out))

    def _metrics(self):
        found = [n for n in ast.walk(self.tree) if _is_metric(n, self.defines, self.tree)]
        return sorted(found, key=lambda n: n.col_offset)  # in the order written

    def defaults(self) -> set[str]:
        """Which default signals (``Y``, ``R``, ``U``) the bare metric names use."""
        out = set()
        for node in self._metrics():
            if isinstance(node, ast.Name):
                out |= set(BARE[node.id.lower()][1].replace("E", "YR"))
        return out

    def terms(self) -> list[str]:
        """The metrics of the expression (bare names and metric calls), as written."""
        return list(dict.fromkeys(ast.unparse(n) for n in self._metrics()))

    # -------------------------------------------------------------- evaluating
    def evaluate(self, t, signals: dict, defaults: dict | None = None,
                 constants: dict | None = None) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """The cost of every lane and the value of every term of :meth:`terms`.

        ``signals`` maps ``BLOCK.PORT`` to ``(N, T)`` arrays sampled at ``t``;
        ``defaults`` maps ``Y``, ``R``, ``U`` to signal names; ``constants``
        the names of ``defines`` to numbers.
        """
        env = _Env(np.asarray(t, dtype=float), signals, defaults or {}, constants or {},
                   self.defines)
        with np.errstate(all="ignore"):
            value = env.eval(self.tree.body)
        if isinstance(value, Signal):
            raise UserError(f"--cost '{self.text}': the cost is a signal over time, not a "
                            "number per run; wrap it in a metric, e.g. maxabs(...) or ise(...)")
        n = next(iter(signals.values())).shape[0] if signals else 1
        cost = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
        terms = {k: np.broadcast_to(np.asarray(v, dtype=float), (n,)).copy()
                 for k, v in env.terms.items()}
        return cost, terms

    def check(self, defaults: dict | None = None) -> None:
        """Evaluate once on made-up signals: misuse (a signal where a number goes) is an
        error before anything runs."""
        names = set(self.signals()) | set((defaults or {}).values())
        t = np.linspace(0.0, 1.0, 5)
        sig = {n: np.ones((1, t.size)) for n in names}
        self.evaluate(t, sig, defaults, {k: 1.0 for k in self.defines})


def _signal_name(node) -> str | None:
    if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
        return f"{node.value.id}.{node.attr}"
    return None


def _not_names(tree) -> set[int]:
    """ids of the Name nodes that are a function or the block of a BLOCK.PORT."""
    out = set()
    for a in ast.walk(tree):
        if isinstance(a, ast.Call):
            out.add(id(a.func))
        elif isinstance(a, ast.Attribute):
            out.add(id(a.value))
    return out


def _is_metric(node, defines, tree) -> bool:
    if isinstance(node, ast.Name):
        return (node.id.lower() in BARE and node.id not in defines
                and id(node) not in _not_names(tree))
    return (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
            and node.func.id.lower() in METRIC_FUNCTIONS)


def parse(text: str, defines=()) -> ast.Expression:
    """The checked syntax tree of a cost (unknown names and functions are errors)."""
    what = f"--cost '{text}'"
    if not text.strip():
        raise UserError("--cost is empty; write e.g. --cost \"ISE + 10*max(0, overshoot - 2)\"")
    if len(text) > MAX_LENGTH:
        raise UserError(f"{what}: longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise UserError(f"{what}: not an expression ({exc.msg} at column {exc.offset})") \
            from None
    known = sorted(set(BARE_SPELLING.values()) | set(CONSTANTS) | set(defines))
    skip = _not_names(tree)
    for node in ast.walk(tree):
        if isinstance(node, (ast.Expression, ast.Load, ast.operator, ast.unaryop)):
            continue
        if isinstance(node, ast.Constant):
            if type(node.value) not in (int, float):
                raise UserError(f"{what}: {node.value!r} is not a number")
        elif isinstance(node, ast.BinOp):
            if type(node.op) not in _BINARY:
                raise UserError(f"{what}: only + - * / ** are allowed between terms")
        elif isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, (ast.UAdd, ast.USub)):
                raise UserError(f"{what}: only unary + and - are allowed")
        elif isinstance(node, ast.Attribute):
            if not isinstance(node.value, ast.Name):
                raise UserError(f"{what}: '{ast.unparse(node)}' is not a signal BLOCK.PORT")
        elif isinstance(node, ast.Name):
            if id(node) in skip:
                continue  # a function's name or the block of BLOCK.PORT
            if node.id in defines or node.id in CONSTANTS or node.id.lower() in BARE:
                continue
            raise UserError(f"{what}: unknown metric or name '{node.id}'"
                            f"{did_you_mean(node.id, known)}; metrics: "
                            f"{', '.join(BARE_SPELLING.values())}; signals are BLOCK.PORT")
        elif isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.keywords:
                raise UserError(f"{what}: '{ast.unparse(node)}': call functions by name with "
                                "positional arguments, e.g. rms(ref.y - plant.z, -20)")
            name = node.func.id.lower()
            if name not in FUNCTIONS:
                raise UserError(f"{what}: unknown function '{node.func.id}'"
                                f"{did_you_mean(node.func.id, FUNCTIONS)}")
            _check_arity(name, len(node.args), what)
        else:
            raise UserError(f"{what}: '{ast.unparse(node)}' is not allowed; write arithmetic "
                            "of numbers, metrics, signals BLOCK.PORT and functions")
    return tree


def _check_arity(name: str, n: int, what: str) -> None:
    if name in _SIGNAL_METRICS:
        ok, usage = 1 <= n <= 3, f"{name}(SIGNAL[, T0[, T1]])"
    elif name == "overshoot":
        ok, usage = n == 2, "overshoot(Y, R)"
    elif name == "settling":
        ok, usage = n in (2, 3), "settling(Y, R[, BAND])"
    elif name in _ELEMENTWISE:
        ok, usage = n == 1, f"{name}(X)"
    else:
        ok, usage = n >= 2, f"{name}(A, B, ...)"
    if not ok:
        raise UserError(f"{what}: {name}() takes {usage}, got {n} argument(s)")


class _Env:
    def __init__(self, t, signals, defaults, constants, defines):
        self.t, self.signals, self.defaults = t, signals, defaults
        self.constants, self.defines = constants, defines
        self.terms: dict[str, np.ndarray] = {}

    def signal(self, name: str) -> Signal:
        return Signal(np.asarray(self.signals[name], dtype=float))

    def default(self, key: str) -> Signal:
        if key == "E":
            return Signal(self.default("R").v - self.default("Y").v)
        return self.signal(self.defaults[key])

    def scalar(self, node, what: str) -> float:
        value = self.eval(node)
        if isinstance(value, Signal) or np.ndim(value) > 0:
            raise UserError(f"{what}: '{ast.unparse(node)}' must be one number (a time in s "
                            "or a band), not a signal or a metric")
        return float(value)

    def need_signal(self, node, fn: str) -> Signal:
        value = self.eval(node)
        if not isinstance(value, Signal):
            raise UserError(f"--cost: {fn}() takes a signal (BLOCK.PORT or arithmetic of "
                            f"signals), got '{ast.unparse(node)}'")
        return value

    def metric(self, name: str, args: list, node) -> np.ndarray:
        t = self.t
        if name in _SIGNAL_METRICS:
            x = args[0].v
            bounds = [self.scalar(a, f"--cost: {name}()") for a in args[1:]]
            s = _m.window(t, *bounds)
            if s.stop - s.start < 1:
                raise UserError(f"--cost: {ast.unparse(node)}: the window holds no sample "
                                f"of the run (0 to {t[-1]:g} s)")
            return np.asarray(_SIGNAL_METRICS[name](t[s], x[..., s]), dtype=float)
        y, r = args[0].v, args[1].v
        target = r[..., -1]
        if name == "overshoot":
            return np.asarray(_m.overshoot(t, y, target), dtype=float)
        band = self.scalar(args[2], "--cost: settling()") if len(args) > 2 else 0.02
        ts = np.asarray(_m.settling_time(t, y, target, band=band), dtype=float)
        # not settled at the end: the run's length (a zero step stays NaN)
        unsettled = np.isnan(ts) & (np.abs(target - y[..., 0]) > 0)
        return np.where(unsettled, t[-1] - t[0], ts)

    def eval(self, node):
        if isinstance(node, ast.Constant):
            return float(node.value)
        if isinstance(node, ast.BinOp):
            a, b = self.eval(node.left), self.eval(node.right)
            out = _BINARY[type(node.op)](_lift(a), _lift(b))
            if isinstance(a, Signal) or isinstance(b, Signal):
                return Signal(out)
            return out[..., 0] if np.ndim(out) else out
        if isinstance(node, ast.UnaryOp):
            v = self.eval(node.operand)
            if isinstance(node.op, ast.USub):
                return Signal(-v.v) if isinstance(v, Signal) else -v
            return v
        if isinstance(node, ast.Attribute):
            return self.signal(_signal_name(node))
        if isinstance(node, ast.Name):
            if node.id in self.defines:   # a number, or one per lane (NOMINAL)
                value = self.constants[node.id]
                return value if isinstance(value, np.ndarray) else float(value)
            if node.id in CONSTANTS:
                return CONSTANTS[node.id]
            fn, keys = BARE[node.id.lower()]
            args = ([self.default("Y"), self.default("R")] if keys == "YR"
                    else [self.default(keys)])
            value = self.metric(fn, args, node)
            self.terms[ast.unparse(node)] = value
            return value
        # a call
        name = node.func.id.lower()
        if name in _SIGNAL_METRICS:
            args = [self.need_signal(node.args[0], name)] + node.args[1:]
            value = self.metric(name, args, node)
            self.terms[ast.unparse(node)] = value
            return value
        if name in _PAIR_METRICS:
            args = [self.need_signal(a, name) for a in node.args[:2]] + node.args[2:]
            value = self.metric(name, args, node)
            self.terms[ast.unparse(node)] = value
            return value
        values = [self.eval(a) for a in node.args]
        if name in _ELEMENTWISE:
            v = values[0]
            return Signal(_ELEMENTWISE[name](v.v)) if isinstance(v, Signal) else \
                _ELEMENTWISE[name](v)
        if any(isinstance(v, Signal) for v in values):
            raise UserError(f"--cost: {name}() compares numbers per run; for the largest "
                            f"value of a signal use maxabs(...) (got '{ast.unparse(node)}')")
        out = values[0]
        for v in values[1:]:
            out = _REDUCE[name](out, v)
        return out


def default_hint(keys: set[str]) -> str:
    return ("--track Y:R (e.g. --track plant.z:ref.y)" if keys & {"Y", "R"} else "") + \
        (" and " if keys & {"Y", "R"} and "U" in keys else "") + \
        ("--actuator U (e.g. --actuator stern.y)" if "U" in keys else "")


__all__ = ["Cost", "parse", "BARE", "FUNCTIONS", "METRIC_FUNCTIONS", "default_hint"]

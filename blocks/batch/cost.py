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
  ``settling(y, r[, band])`` (2 % by default, from the step: the last
  change of ``r`` before ``y`` settles; the run's length if ``y`` has not
  settled at the end, so that a cost stays finite);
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

from ..core.errors import UserError, did_you_mean, shorten
from ..core.model.arithmetic import CONSTANTS
from . import measures as _m

MAX_LENGTH = 2000
#: Most levels a cost may nest (parentheses, calls, unary signs, powers); a chain
#: of binary operators such as a long sum ``a + b + c + ...`` is one level.
MAX_NESTING = 100
#: Deepest term that is shown as ``ast.unparse`` writes it (deeper: as written).
_UNPARSE_DEPTH = 100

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

    def __reduce__(self):
        # the text, parsed again: pickle recurses into a syntax tree, as deep as a long sum
        return (Cost, (self.text, self.defines))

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
        skip = _not_names(self.tree)
        found = [n for n in ast.walk(self.tree) if _is_metric(n, self.defines, skip)]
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
        return list(dict.fromkeys(_shown(n, self.text) for n in self._metrics()))

    # -------------------------------------------------------------- evaluating
    def evaluate(self, t, signals: dict, defaults: dict | None = None,
                 constants: dict | None = None) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """The cost of every lane and the value of every term of :meth:`terms`.

        ``signals`` maps ``BLOCK.PORT`` to ``(N, T)`` arrays sampled at ``t``;
        ``defaults`` maps ``Y``, ``R``, ``U`` to signal names; ``constants``
        the names of ``defines`` to numbers.
        """
        env = _Env(np.asarray(t, dtype=float), signals, defaults or {}, constants or {},
                   self.defines, self.text)
        with np.errstate(all="ignore"):
            value = env.eval(self.tree.body)
        if isinstance(value, Signal):
            raise UserError(f"--cost '{shorten(self.text)}': the cost is a signal over time, not a "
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


def _is_metric(node, defines, skip: set[int]) -> bool:
    """Whether ``node`` is a metric (``skip``: the ids of :func:`_not_names`)."""
    if isinstance(node, ast.Name):
        return (node.id.lower() in BARE and node.id not in defines
                and id(node) not in skip)
    return (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
            and node.func.id.lower() in METRIC_FUNCTIONS)


def _nesting(tree) -> int:
    """How many levels ``tree`` nests; the left operand of a binary operator is on its
    level, so that a chain ``a + b - c + ...`` is one level however long."""
    deepest, stack = 0, [(tree.body, 1)]
    while stack:
        node, level = stack.pop()
        deepest = max(deepest, level)
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.expr):
                same = isinstance(node, ast.BinOp) and child is node.left
                stack.append((child, level if same else level + 1))
    return deepest


def _depth(node) -> int:
    deepest, stack = 0, [(node, 1)]
    while stack:
        node, level = stack.pop()
        deepest = max(deepest, level)
        stack.extend((c, level + 1) for c in ast.iter_child_nodes(node) if isinstance(c, ast.expr))
    return deepest


def _shown(node, text: str) -> str:
    """``node`` as ``ast.unparse`` writes it (it recurses: a node too deep for it, as
    written in ``text``, the stripped cost)."""
    if _depth(node) <= _UNPARSE_DEPTH:
        return ast.unparse(node)
    return " ".join((ast.get_source_segment(text.strip(), node) or "").split())


def parse(text: str, defines=()) -> ast.Expression:
    """The checked syntax tree of a cost (unknown names and functions are errors)."""
    what = f"--cost '{shorten(text)}'"
    if not text.strip():
        raise UserError("--cost is empty; write e.g. --cost \"ISE + 10*max(0, overshoot - 2)\"")
    if len(text) > MAX_LENGTH:
        raise UserError(f"{what}: longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise UserError(f"{what}: not an expression ({exc.msg} at column {exc.offset})") \
            from None
    except (RecursionError, MemoryError):
        raise UserError(f"{what}: nested too deeply to parse") from None
    levels = _nesting(tree)
    if levels > MAX_NESTING:
        raise UserError(f"{what}: nested {levels} levels deep; a cost may nest at most "
                        f"{MAX_NESTING} levels (parentheses, function calls, unary signs, "
                        "powers; a long sum or product is one level)")
    known = sorted(set(BARE_SPELLING.values()) | set(CONSTANTS) | set(defines))
    skip = _not_names(tree)

    def show(node) -> str:
        return shorten(_shown(node, text))

    for node in ast.walk(tree):
        if isinstance(node, (ast.Expression, ast.Load, ast.operator, ast.unaryop)):
            continue
        if isinstance(node, ast.Constant):
            if type(node.value) not in (int, float):
                raise UserError(f"{what}: {shorten(repr(node.value))} is not a number")
        elif isinstance(node, ast.BinOp):
            if type(node.op) not in _BINARY:
                raise UserError(f"{what}: only + - * / ** are allowed between terms")
        elif isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, (ast.UAdd, ast.USub)):
                raise UserError(f"{what}: only unary + and - are allowed")
        elif isinstance(node, ast.Attribute):
            if not isinstance(node.value, ast.Name):
                raise UserError(f"{what}: '{show(node)}' is not a signal BLOCK.PORT")
        elif isinstance(node, ast.Name):
            if id(node) in skip:
                continue  # a function's name or the block of BLOCK.PORT
            if node.id in defines or node.id in CONSTANTS or node.id.lower() in BARE:
                continue
            raise UserError(f"{what}: unknown metric or name '{shorten(node.id)}'"
                            f"{did_you_mean(node.id, known)}; metrics: "
                            f"{', '.join(BARE_SPELLING.values())}; signals are BLOCK.PORT")
        elif isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.keywords:
                raise UserError(f"{what}: '{show(node)}': call functions by name with "
                                "positional arguments, e.g. rms(ref.y - plant.z, -20)")
            name = node.func.id.lower()
            if name not in FUNCTIONS:
                raise UserError(f"{what}: unknown function '{shorten(node.func.id)}'"
                                f"{did_you_mean(node.func.id, FUNCTIONS)}")
            _check_arity(name, len(node.args), what)
        else:
            raise UserError(f"{what}: '{show(node)}' is not allowed; write arithmetic "
                            "of numbers, metrics, signals BLOCK.PORT and functions")
    if not any(_signal_name(n) or _is_metric(n, defines, skip) for n in ast.walk(tree)):
        raise UserError(f"{what} names no signal or measure, so it is the same for every "
                        "candidate: name a metric of the default signals "
                        f"({', '.join(BARE_SPELLING.values())}), a metric function of a signal "
                        "(e.g. ise(ref.y - plant.z)) or a signal BLOCK.PORT inside one")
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
    def __init__(self, t, signals, defaults, constants, defines, text=""):
        self.t, self.signals, self.defaults = t, signals, defaults
        self.constants, self.defines, self.text = constants, defines, text
        self.terms: dict[str, np.ndarray] = {}

    def show(self, node) -> str:
        return shorten(_shown(node, self.text))

    def signal(self, name: str) -> Signal:
        return Signal(np.asarray(self.signals[name], dtype=float))

    def default(self, key: str) -> Signal:
        if key == "E":
            return Signal(self.default("R").v - self.default("Y").v)
        return self.signal(self.defaults[key])

    def scalar(self, value, node, what: str) -> float:
        if isinstance(value, Signal) or np.ndim(value) > 0:
            raise UserError(f"{what}: '{self.show(node)}' must be one number (a time in s "
                            "or a band), not a signal or a metric")
        return float(value)

    def need_signal(self, value, node, fn: str) -> Signal:
        if not isinstance(value, Signal):
            raise UserError(f"--cost: {fn}() takes a signal (BLOCK.PORT or arithmetic of "
                            f"signals), got '{self.show(node)}'")
        return value

    def metric(self, name: str, args: list, nodes: list, node) -> np.ndarray:
        """Metric ``name`` of the evaluated ``args`` (``nodes``: their syntax, for messages)."""
        t = self.t
        if name in _SIGNAL_METRICS:
            x = args[0].v
            bounds = [self.scalar(a, n, f"--cost: {name}()") for a, n in zip(args[1:], nodes[1:])]
            s = _m.window(t, *bounds)
            if s.stop - s.start < 1:
                raise UserError(f"--cost: {self.show(node)}: the window holds no sample "
                                f"of the run (0 to {t[-1]:g} s)")
            return np.asarray(_SIGNAL_METRICS[name](t[s], x[..., s]), dtype=float)
        y, r = args[0].v, args[1].v
        target = r[..., -1]
        if name == "overshoot":
            return np.asarray(_m.overshoot(t, y, target), dtype=float)
        band = self.scalar(args[2], nodes[2], "--cost: settling()") if len(args) > 2 else 0.02
        ts = np.asarray(_m.settling_time(t, y, target, band=band, r=r), dtype=float)
        # not settled at the end: the run's length (a zero step stays NaN)
        unsettled = np.isnan(ts) & (np.abs(target - y[..., 0]) > 0)
        return np.where(unsettled, t[-1] - t[0], ts)

    def eval(self, root):
        """The value of ``root``: its operands first, left to right, with a stack of its
        own (a sum of a thousand terms is a tree a thousand levels deep)."""
        values: dict[int, object] = {}
        stack = [(root, False)]
        while stack:
            node, ready = stack.pop()
            operands = _operands(node)
            if ready or not operands:
                values[id(node)] = self.apply(node, [values.pop(id(n)) for n in operands])
            else:
                stack.append((node, True))
                stack.extend((n, False) for n in reversed(operands))
        return values[id(root)]

    def apply(self, node, args: list):
        """The value of ``node`` from the values ``args`` of its operands."""
        if isinstance(node, ast.Constant):
            return float(node.value)
        if isinstance(node, ast.BinOp):
            a, b = args
            out = _BINARY[type(node.op)](_lift(a), _lift(b))
            if isinstance(a, Signal) or isinstance(b, Signal):
                return Signal(out)
            return out[..., 0] if np.ndim(out) else out
        if isinstance(node, ast.UnaryOp):
            v = args[0]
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
            value = self.metric(fn, args, [node] * len(args), node)
            self.terms[_shown(node, self.text)] = value
            return value
        # a call
        name = node.func.id.lower()
        if name in METRIC_FUNCTIONS:
            k = 1 if name in _SIGNAL_METRICS else 2
            args = [self.need_signal(a, n, name) for a, n in zip(args[:k], node.args)] + args[k:]
            value = self.metric(name, args, node.args, node)
            self.terms[_shown(node, self.text)] = value
            return value
        if name in _ELEMENTWISE:
            v = args[0]
            return Signal(_ELEMENTWISE[name](v.v)) if isinstance(v, Signal) else \
                _ELEMENTWISE[name](v)
        if any(isinstance(v, Signal) for v in args):
            raise UserError(f"--cost: {name}() compares numbers per run; for the largest "
                            f"value of a signal use maxabs(...) (got '{self.show(node)}')")
        out = args[0]
        for v in args[1:]:
            out = _REDUCE[name](out, v)
        return out


def _operands(node) -> list:
    """The operands of ``node`` evaluated before it (a bare metric or a signal has none)."""
    if isinstance(node, ast.BinOp):
        return [node.left, node.right]
    if isinstance(node, ast.UnaryOp):
        return [node.operand]
    if isinstance(node, ast.Call):
        return node.args
    return []


def default_hint(keys: set[str]) -> str:
    return ("--track Y:R (e.g. --track plant.z:ref.y)" if keys & {"Y", "R"} else "") + \
        (" and " if keys & {"Y", "R"} and "U" in keys else "") + \
        ("--actuator U (e.g. --actuator stern.y)" if "U" in keys else "")


__all__ = ["Cost", "parse", "BARE", "FUNCTIONS", "METRIC_FUNCTIONS", "default_hint"]

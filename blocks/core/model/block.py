"""The leaf block: declared ports, parameters and state, and its computations.

A block subclass declares, in :meth:`Block.setup`, its input and output ports,
which outputs depend directly on which inputs (direct feedthrough), and its
continuous or discrete state. It computes

* ``output(t, x, u) -> tuple`` of output values,
* ``derivatives(t, x, u) -> tuple`` for continuous states,
* ``update(t, x, u) -> tuple`` (the next discrete state) at its sample hits,

where ``x`` is the block's own state tuple (continuous, or discrete) and ``u``
the tuple of its input values in declaration order. Blocks never see each
other: the framework owns wiring, ordering, integration and logging.

A block computes with ``self.ops`` (see :mod:`blocks.core.model.ops`) so that the
same code runs on floats and on batches of variants.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from . import expressions
from . import ops as _ops
from ..errors import DiagramError, ParamError, did_you_mean, shorten
from .arithmetic import ExpressionError, evaluate
from .zero_crossings import EventMethods
from .ports import Port, PortGroup, element_names
from .registry import REGISTRY, Registry, register

__all__ = ["KINDS", "MAX_INT", "Param", "Port", "PortGroup", "StateDeclaration", "Block",
           "Registry", "REGISTRY", "register", "element_names"]

KINDS = ("float", "int", "bool", "str", "floats", "matrix")
MAX_INT = 2 ** 63 - 1  # integer parameters (counts, seeds) fit in an int64


@dataclass(frozen=True)
class Param:
    """A typed block parameter with a default.

    ``kind`` is one of ``float``, ``int``, ``bool``, ``str`` (with optional
    ``choices``), ``floats`` (a list of numbers) or ``matrix`` (a list of
    rows of numbers). Numbers may be written as
    arithmetic (``pi/6``). ``min``/``max`` bound numeric values (inclusive,
    or exclusive with ``open_min``/``open_max``). A ``float`` parameter may
    hold a numpy array of variants in a batch run, and so may each entry of
    a ``floats`` or ``matrix`` one (see ``Block.lane_lists``). Every number must be
    finite (NaN is never accepted) unless ``allow_inf`` declares that the
    parameter is a bound that may be absent (``inf``, e.g. a saturation limit).
    """
    default: Any
    doc: str = ""
    unit: str = ""
    kind: str = "float"
    min: float | None = None
    max: float | None = None
    open_min: bool = False
    open_max: bool = False
    choices: tuple[str, ...] | None = None
    allow_inf: bool = False

    def coerce(self, value: Any, what: str) -> Any:
        """``value`` checked and converted, or a :class:`ValueError` naming ``what``."""
        kind = self.kind
        if kind == "float":
            if isinstance(value, np.ndarray) and value.ndim == 1:
                value = value.astype(float)
                for v in value:
                    self._check_finite(float(v), what)
                    self._check_range(float(v), what)
                return value
            value = _number(value, what)
            self._check_finite(value, what)
            self._check_range(value, what)
            return value
        if kind == "int":
            if isinstance(value, bool) or not isinstance(value, (int, float, str)):
                raise ValueError(f"{what} must be an integer, got {_show(value)}")
            number = _number(value, what)
            if not math.isfinite(number) or abs(number) > MAX_INT:
                raise ValueError(f"{what} must be an integer of at most {MAX_INT:.3g} in "
                                 f"magnitude, got {_show(value)}")
            if number != int(number):
                raise ValueError(f"{what} must be an integer, got {_show(value)}")
            self._check_range(number, what)
            return int(value) if isinstance(value, int) else int(number)
        if kind == "bool":
            if not isinstance(value, bool):
                raise ValueError(f"{what} must be true or false, got {_show(value)}")
            return value
        if kind == "str":
            if not isinstance(value, str):
                raise ValueError(f"{what} must be a string, got {_show(value)}")
            if self.choices is not None and value not in self.choices:
                raise ValueError(f"{what} must be one of {', '.join(self.choices)}, "
                                 f"got '{value}'{did_you_mean(value, self.choices)}")
            return value
        if kind == "floats":
            if isinstance(value, (int, float, str)) and not isinstance(value, bool):
                raise ValueError(f"{what} must be a list of numbers, got {_show(value)}")
            try:
                items = list(value)
            except TypeError:
                raise ValueError(f"{what} must be a list of numbers, got {_show(value)}") from None
            return tuple(self._entry(v, f"{what} (entry {i + 1})", what)
                         for i, v in enumerate(items))
        if kind == "matrix":
            if not isinstance(value, (list, tuple)) or not all(
                    isinstance(r, (list, tuple)) for r in value):
                raise ValueError(f"{what} must be a matrix: a list of rows, e.g. "
                                 f"[[0, 1], [-2, -3]], got {_show(value)}")
            rows = tuple(tuple(self._entry(v, f"{what} (row {i + 1}, column {j + 1})")
                               for j, v in enumerate(r)) for i, r in enumerate(value))
            if len({len(r) for r in rows}) > 1:
                raise ValueError(f"{what}: rows have different lengths")
            return rows
        raise AssertionError(kind)

    def _entry(self, v: Any, what: str, ranged: str | None = None):
        """One entry of a list or matrix: a float, or (a batch) a 1-D array of variants."""
        if isinstance(v, np.ndarray) and v.ndim == 1:
            v = v.astype(float)
            for x in v:
                x = _number(float(x), what)
                self._check_finite(x, what)
                if ranged is not None:
                    self._check_range(x, ranged)
            return v
        x = _number(v, what)
        self._check_finite(x, what)
        if ranged is not None:
            self._check_range(x, ranged)
        return x

    def _check_finite(self, v: float, what: str) -> None:
        if math.isinf(v) and not self.allow_inf:
            raise ValueError(f"{what} must be finite, got {v:g}; inf is accepted only for "
                             "a bound that may be absent (`divesim blocks` marks them)")

    def _check_range(self, v: float, what: str) -> None:
        lo, hi = self.min, self.max
        if lo is not None and (v < lo or (self.open_min and v == lo)):
            raise ValueError(f"{what} must be {'>' if self.open_min else '>='} {lo}, got {v:g}")
        if hi is not None and (v > hi or (self.open_max and v == hi)):
            raise ValueError(f"{what} must be {'<' if self.open_max else '<='} {hi}, got {v:g}")

    def describe(self) -> str:
        """One line for ``divesim blocks``."""
        bits = [self.kind]
        if self.unit:
            bits.append(self.unit)
        if self.choices:
            bits.append("|".join(self.choices))
        if self.allow_inf:
            bits.append("inf allowed")
        return f"[{', '.join(bits)}] default {self.default!r}. {self.doc}".strip()


def _per_lane(value: Any) -> bool:
    if isinstance(value, (list, tuple)):
        return any(_per_lane(v) for v in value)
    return isinstance(value, np.ndarray)


def _show(value: Any) -> str:
    return shorten(repr(value), 60)


def _number(value: Any, what: str) -> float:
    if isinstance(value, bool):
        raise ValueError(f"{what} must be a number, got {_show(value)}")
    if isinstance(value, (int, float, np.floating, np.integer)):
        try:
            number = float(value)
        except OverflowError:  # a YAML integer with hundreds of digits
            raise ValueError(f"{what} is too large, got {_show(value)}") from None
    elif isinstance(value, str):
        try:
            number = evaluate(value)
        except ExpressionError as exc:
            raise ValueError(f"{what}: {exc}") from None
    else:
        raise ValueError(f"{what} must be a number, got {_show(value)}")
    if math.isnan(number):
        raise ValueError(f"{what} must be a number, got NaN")
    return number


@dataclass
class StateDeclaration:
    names: tuple[str, ...] = ()
    initial: tuple = ()
    period: float | None = None  # None for continuous state


class Block(EventMethods):
    """Base class of every block type (the analogue of Drake's LeafSystem).

    Its zero-crossing events (variable-step runs) come from :class:`EventMethods`."""

    #: Name used in YAML diagrams (``type: gain``).
    type_name: ClassVar[str] = ""
    #: Parameters by name.
    params: ClassVar[dict[str, Param]] = {}
    #: How the ports follow from the parameters, for ``divesim blocks`` ("" if fixed).
    ports_note: ClassVar[str] = ""

    def __init__(self, name: str = "", **values: Any):
        self.name = name or self.type_name
        self.ops = _ops.SCALAR
        self.inputs: list[Port] = []
        self.outputs: list[Port] = []
        #: every declared port as a whole (its width), by name
        self.input_groups: dict[str, PortGroup] = {}
        self.output_groups: dict[str, PortGroup] = {}
        self.continuous = StateDeclaration()
        self.discrete: StateDeclaration | None = None
        for key in values:
            if key not in self.params:
                raise ParamError(f"block '{self.name}' ({self.type_name}) has no parameter "
                                 f"'{shorten(key)}'{did_you_mean(key, self.params)}", key)
        for key, spec in self.params.items():
            raw = values.get(key, spec.default)
            try:
                value = spec.coerce(raw, f"parameter '{key}' of block '{self.name}'") \
                    if (key in values or raw is not None) else None
            except ValueError as exc:
                raise ParamError(str(exc), key) from None
            if spec.kind in ("floats", "matrix") and not self.lane_lists and _per_lane(value):
                raise ParamError(f"parameter '{key}' of block '{self.name}' ({self.type_name}) "
                                 f"cannot vary between variants: the block takes one {spec.kind} "
                                 "for all of them (state_space and transfer_fcn take "
                                 "per-variant matrices and lists)", key)
            setattr(self, key, value)
        self.param_values = {key: getattr(self, key) for key in self.params}
        #: the values given (checked); the others are defaults, or filled in by ``setup``
        self.given_values = {key: self.param_values[key] for key in values}
        try:
            self.setup()
        except (ArithmeticError, FloatingPointError) as exc:
            # e.g. u0 = 1e300 overflows u0**2: a bad value, not a program error
            raise DiagramError(f"block '{self.name}': its parameters give an arithmetic error "
                               f"({exc}); check their values") from None
        expressions.check(self)
        self.bind_ops(_ops.SCALAR)

    def bind_ops(self, ops) -> None:
        """Compute with ``ops`` from now on (a Simulator binds its own before each run)."""
        self.ops = ops
        if self.output_expr:
            self.output = expressions.method(self, "output_expr")
        if self.derivative_expr:
            self.derivatives = expressions.method(self, "derivative_expr")

    # ------------------------------------------------------------ declaring
    def setup(self) -> None:
        """Declare ports and state (override)."""

    def declare_input(self, name: str, unit: str = "", doc: str = "",
                      default: float | None = None, width: int | None = 1) -> None:
        """Declare an input; with a ``default`` it may be left unwired and then reads it.

        ``width`` n > 1 makes it a vector: n scalar inputs ``name[1]`` ...
        ``name[n]``. ``width=None``: its width is that of the signal wired to it
        (1 until the diagram is compiled; :meth:`input_width` tells it in ``setup``).
        """
        if default is not None:
            default = float(default)
            if not math.isfinite(default):
                raise DiagramError(f"block '{self.name}': the default of input '{name}' "
                                   f"must be a finite number, got {default}")
        group = PortGroup(name, self._width(name, width), width is None)
        self.input_groups[name] = group
        self.inputs.extend(Port(n, unit, doc, default=default) for n in group.names)

    def declare_output(self, name: str, unit: str = "", doc: str = "",
                       feedthrough: bool | tuple[str, ...] = True, width: int = 1) -> None:
        """Declare an output; ``feedthrough`` is True (all inputs), False or input names
        (a vector input's name stands for all its elements). ``width`` n > 1 makes
        it a vector of n scalar outputs ``name[1]`` ... ``name[n]``."""
        if feedthrough is True:
            deps = tuple(p.name for p in self.inputs)
        elif feedthrough is False:
            deps = ()
        else:
            groups = self.input_groups
            deps = tuple(e for n in feedthrough
                         for e in (groups[n].names if n in groups else (n,)))
        group = PortGroup(name, self._width(name, width), False)
        self.output_groups[name] = group
        self.outputs.extend(Port(n, unit, doc, deps) for n in group.names)

    def input_width(self, name: str) -> int:
        """The width of input ``name``: as declared, or (an inherited one, also before it
        is declared) the width of the signal wired to it, 1 until that is known."""
        group = self.input_groups.get(name)
        return group.width if group is not None else self._inherited.get(name, 1)

    #: inherited input widths the diagram found (set before ``setup`` by :meth:`rebuilt`)
    _inherited: ClassVar[dict[str, int]] = {}
    #: False while the widths may still change: :meth:`width_error` then waits
    _final: ClassVar[bool] = False
    _deferred: ClassVar[str | None] = None

    def width_error(self, message: str) -> None:
        """Report widths that do not fit (in ``setup``): an error once the diagram's
        widths are settled; before, recorded (a width may still grow) and setup goes on."""
        if self._final:
            raise DiagramError(f"block '{self.name}': {message}")
        self._deferred = message

    def _width(self, name: str, width: int | None) -> int:
        if width is None:
            return self._inherited.get(name, 1)
        if isinstance(width, bool) or not isinstance(width, (int, np.integer)) or width < 1:
            raise DiagramError(f"block '{self.name}': port '{name}' must have a width of at "
                               f"least 1, got {width!r}")
        return int(width)

    def rebuilt(self, values: dict | None = None, widths: dict[str, int] | None = None,
                final: bool | None = None) -> "Block":
        """A new block of this type and name, built from the values this one was given
        updated by ``values`` (None: not given), so that ``setup`` fills in the others
        again, and its inherited input widths (or ``widths``; ``final``: they are
        settled, see :meth:`width_error`)."""
        cls = type(self)
        given = dict(getattr(self, "given_values", self.param_values))
        given.update(values or {})
        given = {k: v for k, v in given.items() if v is not None}
        if cls.__init__ is not Block.__init__:
            if widths is None:
                return cls(self.name, **given)
            raise DiagramError(f"block '{self.name}' ({self.type_name}) has an input of "
                               "inherited width but its own __init__; only blocks built "
                               "from their parameters can inherit widths")
        new = cls.__new__(cls)
        new._inherited = dict(self._inherited if widths is None else widths)
        new._final = self._final if final is None else final
        Block.__init__(new, self.name, **given)
        return new

    def declare_continuous_state(self, names, initial) -> None:
        self.continuous = StateDeclaration(tuple(names), tuple(initial))

    def declare_discrete_state(self, initial, period: float | None, names=()) -> None:
        """Discrete state updated every ``period`` seconds (None: every base step).

        The block's outputs are computed at its sample hits and held between them.
        """
        if period is not None and not (period > 0 and math.isfinite(period)):
            raise DiagramError(f"block '{self.name}': sample period must be a finite number "
                               f"> 0 s, got {period}")
        self.discrete = StateDeclaration(tuple(names), tuple(initial),
                                         None if period is None else float(period))

    # ------------------------------------------------------------ computing
    def initialize(self, context) -> None:
        """Prepare for a run (override, e.g. to draw a seeded noise sequence).

        ``context`` has ``dt``, ``t_end``, ``rng()`` (this block's generator)
        and ``lanes`` (None in a single run, else the number of variants).
        """

    def output(self, t, x, u) -> tuple:
        return ()

    def derivatives(self, t, x, u) -> tuple:
        raise NotImplementedError

    def update(self, t, x, u) -> tuple:
        raise NotImplementedError

    #: Optional math as expressions, by output port / state name, in order
    #: (see :mod:`blocks.core.model.expressions`); set in ``setup``. The framework
    #: builds ``output``/``derivatives`` from them and inlines them.
    output_expr: ClassVar[dict[str, str] | None] = None
    derivative_expr: ClassVar[dict[str, str] | None] = None
    #: True if the outputs never change during a run (no inputs, no state, no
    #: time dependence): they are then computed once, before the loop.
    is_constant: ClassVar[bool] = False
    #: A sink (scope) has only inputs; the signals it is wired to are always logged.
    is_sink: ClassVar[bool] = False
    #: False for blocks with state outside their declared state (e.g. an FMU):
    #: the framework then cannot re-run a step to diagnose a blow-up.
    rerunnable: ClassVar[bool] = True
    #: False for blocks the C backend must call back in Python even if their
    #: code traces (see docs/c-backend.md); True: try to generate their C.
    c_form: ClassVar[bool] = True

    #: True for blocks whose code takes ``floats``/``matrix`` parameters with
    #: per-variant entries (1-D arrays, in a batch); others refuse them.
    lane_lists: ClassVar[bool] = False

    #: Optional analytic Jacobian: ``jacobian(t, x, u) -> (A, B, C, D)``
    #: as numpy arrays, for linearisation. None means "use finite differences".
    jacobian = None

    # ------------------------------------------------------------ queries
    def missing_port_hint(self, kind: str, port: str) -> str | None:
        """Why this block has no ``kind`` ("input"/"output") port ``port``, for the
        error of a wire naming it (None: the usual "did you mean"). Override."""
        return None

    @property
    def is_discrete(self) -> bool:
        return self.discrete is not None

    def input_index(self, name: str) -> int:
        for i, port in enumerate(self.inputs):
            if port.name == name:
                return i
        raise KeyError(name)

    def output_index(self, name: str) -> int:
        for i, port in enumerate(self.outputs):
            if port.name == name:
                return i
        raise KeyError(name)

    def feedthrough_inputs(self) -> set[int]:
        """Indices of inputs that some output depends on directly."""
        names = {n for port in self.outputs for n in port.feedthrough}
        return {i for i, p in enumerate(self.inputs) if p.name in names}

    def __repr__(self) -> str:
        return f"<{type(self).__name__} '{self.name}'>"

"""FMI 2.0 and 3.0 variables as float signals, and the instances the ``fmu`` block drives.

The ``fmu`` block (fmu/block.py) passes floats. This module maps the FMU's
variable types onto them and wraps fmpy's thin classes (``FMU2Slave``,
``FMU2Model``, ``FMU3Slave``, ``FMU3Model``) into one small interface, with
the C functions fmpy resolved called directly on the hot path.

Conversion rules (documented in fmu/README.md):

* Real, Float64, Float32: the float itself (Float32 rounded to nearest).
* Integer, Enumeration, Int8 ... UInt64: rounded half away from zero
  (2.5 -> 3, -2.5 -> -3, 2.4999 -> 2); a value outside the type's range, or
  not finite, is an error.
* Boolean: true if the value is not 0 (as in C); NaN is an error.
* Outputs come back as floats; a Boolean output is 0.0 or 1.0.
* String, Binary and Clock variables have no ports (left unwired they do no
  harm); parameters of every type are set through ``start_values``.
"""
from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass
from functools import partial

#: FMI type -> (C type, name of the get/set function suffix, kind); kind is
#: "real", "int" or "bool". Types not listed (String, Binary, Clock) have no ports.
TYPES2 = {
    "Real": (ctypes.c_double, "Real", "real"),
    "Integer": (ctypes.c_int32, "Integer", "int"),
    "Enumeration": (ctypes.c_int32, "Integer", "int"),
    "Boolean": (ctypes.c_int32, "Boolean", "bool"),
}
TYPES3 = {
    "Float64": (ctypes.c_double, "Float64", "real"),
    "Float32": (ctypes.c_float, "Float32", "real"),
    "Int8": (ctypes.c_int8, "Int8", "int"),
    "UInt8": (ctypes.c_uint8, "UInt8", "int"),
    "Int16": (ctypes.c_int16, "Int16", "int"),
    "UInt16": (ctypes.c_uint16, "UInt16", "int"),
    "Int32": (ctypes.c_int32, "Int32", "int"),
    "UInt32": (ctypes.c_uint32, "UInt32", "int"),
    "Int64": (ctypes.c_int64, "Int64", "int"),
    "UInt64": (ctypes.c_uint64, "UInt64", "int"),
    "Enumeration": (ctypes.c_int64, "Int64", "int"),
    "Boolean": (ctypes.c_bool, "Boolean", "bool"),
}


def types_of(fmi_version: str) -> dict:
    return TYPES3 if fmi_version.startswith("3.") else TYPES2


def int_range(ctype) -> tuple[int, int]:
    """The smallest and largest value of a C integer type."""
    bits = 8 * ctypes.sizeof(ctype)
    if ctype(-1).value < 0:
        return -(1 << (bits - 1)), (1 << (bits - 1)) - 1
    return 0, (1 << bits) - 1


def round_half_away(value: float) -> int:
    """``value`` rounded to the nearest integer, halves away from zero (2.5 -> 3, -2.5 -> -3)."""
    if not math.isfinite(value):
        raise ValueError(f"{value} is not a finite number")
    return int(math.floor(abs(value) + 0.5)) * (1 if value >= 0 else -1)


def to_integer(value: float, ctype) -> int:
    """An input value for an integer variable of C type ``ctype`` (rounded, range-checked)."""
    n = round_half_away(float(value))
    lo, hi = int_range(ctype)
    if not lo <= n <= hi:
        raise ValueError(f"{value:g} rounds to {n}, outside the range {lo} .. {hi} of the type")
    return n


def to_boolean(value: float) -> bool:
    """An input value for a Boolean variable: true if not 0."""
    value = float(value)
    if math.isnan(value):
        raise ValueError("NaN is neither true nor false")
    return value != 0.0


def port_problem(v, fmi_version: str) -> str | None:
    """Why variable ``v`` cannot be a port (None: it can)."""
    if v.type not in types_of(fmi_version):
        return f"of type {v.type}, which a float signal cannot carry"
    if getattr(v, "dimensions", None):
        return "an array, which the fmu block does not pass"
    return None


def start_value(v, value, fmi_version: str):
    """``value`` (a number, bool or text from ``start_values``) for parameter ``v``,
    checked against its type, or a :class:`ValueError` saying why not."""
    kind = types_of(fmi_version).get(v.type)
    what = f"'{v.name}' is {'an' if v.type[0] in 'AEIOU' else 'a'} {v.type}"
    if v.type == "String":
        if not isinstance(value, str):
            raise ValueError(f"{what}, give its value as text, got {value!r}")
        return value
    if v.type == "Binary":
        text = value if isinstance(value, str) else ""
        try:
            return bytes.fromhex(text.removeprefix("0x"))
        except ValueError:
            raise ValueError(f"{what}, give its value as hexadecimal digits "
                             f"(e.g. 0a1bff), got {value!r}") from None
    if kind is None:
        raise ValueError(f"{what}, which the fmu block cannot set")
    if isinstance(value, str):
        raise ValueError(f"{what}, got the text {value!r}")
    if kind[2] == "bool":
        if not isinstance(value, bool) and value not in (0, 1):
            raise ValueError(f"{what}, give true or false, got {value!r}")
        return bool(value)
    if isinstance(value, bool):
        raise ValueError(f"{what}, got {value!r}")
    if kind[2] == "int":
        if value != int(value):
            raise ValueError(f"{what}, got {value!r}")
        lo, hi = int_range(kind[0])
        if not lo <= int(value) <= hi:
            raise ValueError(f"{what} ({lo} .. {hi}), got {value!r}")
        return int(value)
    return float(value)


@dataclass
class Channel:
    """The variables of one FMI type in one direction: value references, a buffer,
    the C function, and the ports' positions among the block's inputs or outputs."""
    kind: str
    ctype: type
    suffix: str
    positions: list[int]
    vrs: object
    buf: object
    v3: bool
    fn_name: str

    @classmethod
    def group(cls, variables: list, fmi_version: str, direction: str) -> list["Channel"]:
        """One channel per type, in the order the types first appear."""
        table = types_of(fmi_version)
        v3 = fmi_version.startswith("3.")
        by_suffix: dict[str, list] = {}
        for i, v in enumerate(variables):
            by_suffix.setdefault(table[v.type][1], []).append((i, v))
        out = []
        for suffix, items in by_suffix.items():
            ctype, _, kind = table[items[0][1].type]
            n = len(items)
            vrs = (ctypes.c_uint32 * n)(*[v.valueReference for _, v in items])
            prefix = "fmi3" if v3 else "fmi2"
            out.append(cls(kind, ctype, suffix, [i for i, _ in items], vrs, (ctype * n)(), v3,
                           f"{prefix}{direction}{suffix}"))
        return out

    def convert(self, value):
        """A float signal as this channel's C value (ValueError if it cannot be)."""
        if self.kind == "real":
            return float(value)
        if self.kind == "int":
            return to_integer(value, self.ctype)
        return to_boolean(value)

    def bind(self, dll, component):
        """A function ``call() -> status`` moving ``buf`` to or from the FMU."""
        fn, vrs, n, buf = getattr(dll, self.fn_name), self.vrs, len(self.positions), self.buf
        if self.v3:
            return partial(fn, component, vrs, n, buf, n)
        return partial(fn, component, vrs, n, buf)

    def floats(self) -> list[float]:
        """The buffer as floats (a Boolean as 0.0 or 1.0)."""
        if self.kind == "bool":
            return [1.0 if b else 0.0 for b in self.buf]
        return [float(b) for b in self.buf]


class Instance:
    """One FMU instance: fmpy's object plus its hot-path C calls.

    ``interface`` is "co-simulation" or "model-exchange". Set ``inputs`` and
    read ``outputs`` with :meth:`set_inputs` and :meth:`get_outputs`; in
    Co-Simulation, ``do_step(t, h)`` and ``terminated()`` (FMI 3.0: the last
    step asked to terminate); in Model Exchange, ``set_time(t)``,
    ``set_states()`` (from ``x``), ``derivatives()`` (into ``dx``), :meth:`set_time`,
    :meth:`completed_step` and :meth:`event_update`. The hot-path methods return the FMI status (> 1 is
    a failure) so that the block can name the call that failed.
    """

    def __init__(self, fmu, interface: str, v3: bool, in_channels, out_channels,
                 n_states: int):
        self.fmu, self.interface, self.v3 = fmu, interface, v3
        dll, comp = fmu.dll, fmu.component
        self.comp = comp
        self._set = [(c, c.bind(dll, comp)) for c in in_channels]
        self._get = [(c, c.bind(dll, comp)) for c in out_channels]
        self.n_out = sum(len(c.positions) for c in out_channels)
        self._only_real_out = len(out_channels) == 1 and out_channels[0].kind == "real"
        self.n = n_states
        if interface == "co-simulation":
            if v3:
                self._flags = [ctypes.c_bool() for _ in range(3)]
                self._last = ctypes.c_double()
                step, refs = dll.fmi3DoStep, [ctypes.byref(f) for f in self._flags]
                last = ctypes.byref(self._last)
                self.do_step = lambda t, h: step(comp, t, h, True, *refs, last)
                self.terminated = lambda: self._flags[1].value
            else:
                step = dll.fmi2DoStep
                self.do_step = lambda t, h: step(comp, t, h, 1)
                self.terminated = lambda: False
        else:
            pre = "fmi3" if v3 else "fmi2"
            self.x = (ctypes.c_double * max(1, n_states))()
            self.dx = (ctypes.c_double * max(1, n_states))()
            set_time, set_x = getattr(dll, f"{pre}SetTime"), getattr(dll, f"{pre}SetContinuousStates")
            get_dx = dll.fmi3GetContinuousStateDerivatives if v3 else dll.fmi2GetDerivatives
            x, dx, n = self.x, self.dx, n_states
            self.set_time = partial(set_time, comp)
            self.set_states = partial(set_x, comp, x, n)
            self.derivatives = partial(get_dx, comp, dx, n)
            flag = ctypes.c_bool if v3 else ctypes.c_int
            self._event, self._stop = flag(), flag()
            self._completed = partial((dll.fmi3CompletedIntegratorStep if v3 else
                                       dll.fmi2CompletedIntegratorStep), comp, True,
                                      ctypes.byref(self._event), ctypes.byref(self._stop))

    def set_inputs(self, u) -> str | None:
        """Convert and set the inputs (tuple in port order); the failing C call's name, or None."""
        for ch, call in self._set:
            buf = ch.buf
            if ch.kind == "real":
                buf[:] = [u[p] for p in ch.positions]
            else:
                for i, p in enumerate(ch.positions):
                    buf[i] = ch.convert(u[p])
            if call() > 1:
                return ch.fn_name
        return None

    def get_outputs(self):
        """The outputs as a list of floats in port order, or the failing C call's name."""
        if self._only_real_out:
            ch, call = self._get[0]
            return ch.fn_name if call() > 1 else ch.buf[:]
        out = [0.0] * self.n_out
        for ch, call in self._get:
            if call() > 1:
                return ch.fn_name
            for p, value in zip(ch.positions, ch.floats()):
                out[p] = value
        return out

    def initial_states(self) -> list[float]:
        fmu, x, n = self.fmu, self.x, self.n
        if n:
            fmu.getContinuousStates(x, n)
        return list(x[:n])

    def completed_step(self) -> tuple[bool, bool] | None:
        """``completedIntegratorStep``: (enter event mode, terminate), or None if it failed."""
        if self._completed() > 1:
            return None
        return bool(self._event.value), bool(self._stop.value)

    def event_update(self) -> tuple[bool, bool, float | None]:
        """Event Mode: iterate the discrete states, back to Continuous-Time Mode.

        Returns (continuous states changed, terminate, next event time or None).
        """
        fmu = self.fmu
        fmu.enterEventMode()
        return self.settle()

    def settle(self) -> tuple[bool, bool, float | None]:
        """The event iteration from Event Mode (also after initialization)."""
        fmu = self.fmu
        changed = False
        for _ in range(1000):
            if self.v3:
                more, stop, _, values, defined, t_next = fmu.updateDiscreteStates()
            else:
                more, stop, _, values, defined, t_next = fmu.newDiscreteStates()
            changed = changed or bool(values)
            if stop:
                return changed, True, None
            if not more:
                break
        else:
            raise RuntimeError("the event iteration did not settle in 1000 rounds")
        fmu.enterContinuousTimeMode()
        return changed, False, (float(t_next) if defined else None)


class MessageLog:
    """fmi2 callbacks (and the fmi3 logger) keeping the FMU's last messages for error reports."""

    def __init__(self):
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        self.messages: list[str] = []

        def logger(env, instance, status, category, message):
            if status >= 1:  # warnings and errors
                text = message.decode("utf-8", "replace") if message else ""
                self.messages.append(text)
                del self.messages[:-20]

        def log_message(env, status, category, message):  # the FMI 3.0 logger
            logger(env, None, status, category, message)

        self.log_message = log_message
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def take(self) -> str:
        text = "; ".join(self.messages)
        self.messages.clear()
        return f": {text}" if text else ""

"""Linearise an FMU through its directional derivatives (Model Exchange).

::

    from fmu.linearize import linearize_fmu
    sys = linearize_fmu("build/Plant.fmu", x={"x1": 0.2}, u={"u": 0.05},
                        start_values={"k": 1.8})
    sys.A, sys.state_labels            # control.StateSpace, named states/inputs/outputs

The FMU (FMI 2.0 or 3.0, with a Model Exchange interface that provides
directional derivatives) is instantiated, its parameters are set from
``start_values`` in Initialization Mode, and in Continuous-Time Mode its
states and inputs are set to the operating point. Column ``j`` of
``[A B; C D]`` is then ``getDirectionalDerivative(unknowns = derivatives and
outputs, known = state or input j, seed = 1)``: the FMU's own (here analytic)
partial derivatives, no finite differences.

States are named after the state variables and ordered as the FMU's
continuous-state vector (the order of ``ModelStructure/Derivatives``);
inputs and outputs are its Real (Float64) variables of causality input and
output, in the order of the model description. Dots in names become ``_``
(python-control does not allow them).
"""
from __future__ import annotations

import ctypes
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from blocks.core.util import interrupts as cleanup
from blocks.core.errors import UserError, did_you_mean

from . import fmi
from .start_values import parse_start_values, start_variable

_REAL = ("Real", "Float64")


@dataclass
class FmuLinearization:
    """The Jacobians of an FMU at an operating point, and the point itself."""
    name: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    x: dict[str, float]  # the operating point: every state ...
    u: dict[str, float]  # ... and every input
    dx: tuple = ()  # the derivatives there (in the order of ``states``)
    y: tuple = ()  # the outputs there (in the order of ``outputs``)

    def statespace(self):
        """As a named ``control.StateSpace``."""
        import control
        from blocks.core.analysis.linearization import label
        return control.ss(self.A, self.B, self.C, self.D, name=label(self.name),
                          states=[label(n) for n in self.states] or None,
                          inputs=[label(n) for n in self.inputs],
                          outputs=[label(n) for n in self.outputs])


def _read(path):
    from blocks.core.util.extras import require
    require("fmpy", None, "linearising an FMU")
    from .archive import open_fmu
    from .hints import build_hint
    path = Path(path)
    archive = open_fmu(path, hint=build_hint(path))  # limits, names and modelDescription.xml checked
    md = archive.md
    me = md.modelExchange
    if me is None:
        raise UserError(f"FMU '{path}': no Model Exchange interface; linearising needs it")
    if not _provides_directional_derivatives(archive):
        raise UserError(f"FMU '{path}': its Model Exchange interface provides no directional "
                        "derivatives")
    archive.require_binary(me.modelIdentifier)
    return archive


def _provides_directional_derivatives(archive) -> bool:
    md = archive.md
    if md.modelExchange.providesDirectionalDerivative:
        return True
    if md.fmiVersion != "3.0":
        return False
    # fmpy (0.3.x) reads FMI 3.0's providesDirectionalDerivatives under the FMI 2.0
    # name providesDirectionalDerivative and so never sets it (FMPy issue #878):
    # read the attribute from modelDescription.xml (as the archive check parsed it).
    me = archive.root.find("ModelExchange")
    return me is not None and me.get("providesDirectionalDerivatives") in ("true", "1")


def signals(path) -> tuple[list[str], list[str], list[str]]:
    """The FMU's (states, Real inputs, Real outputs) by variable name, in order."""
    return _signals(_read(path).md)


def _signals(md):
    states = [d.variable.derivative.name for d in md.derivatives]
    inputs = [v.name for v in md.modelVariables if v.causality == "input" and v.type in _REAL]
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type in _REAL]
    return states, inputs, outputs


def _values(given, names: list[str], what: str, path) -> dict[int, float]:
    """Positions and values of an operating point given by name or in order."""
    if given is None:
        return {}
    if isinstance(given, Mapping):
        out = {}
        for key, value in given.items():
            if key not in names:
                raise UserError(f"FMU '{path}' has no {what} '{key}'{did_you_mean(key, names)}"
                                f" (its {what}s: {', '.join(names) or 'none'})")
            out[names.index(key)] = float(value)
        return out
    values = [float(v) for v in np.atleast_1d(np.asarray(given, dtype=float))]
    if len(values) != len(names):
        raise UserError(f"FMU '{path}': {len(values)} {what} values given, it has "
                        f"{len(names)} ({', '.join(names)})")
    return dict(enumerate(values))


class _Session:
    """An FMI 2.0 or 3.0 Model Exchange instance, version differences hidden."""

    def __init__(self, path: Path, md, unzipdir: str):
        self.md, self.path, self.v3 = md, path, md.fmiVersion == "3.0"
        self.messages: list[str] = []
        kwargs = dict(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.modelExchange.modelIdentifier, instanceName="linearize")
        if self.v3:
            from fmpy.fmi3 import FMU3Model

            def log(env, status, category, message):
                self.messages.append(message.decode("utf-8", "replace"))

            self.fmu = FMU3Model(**kwargs)
            self.call("instantiation", self.fmu.instantiate, logMessage=log)
        else:
            self._log = fmi.MessageLog()
            self.messages = self._log.messages
            from fmpy.fmi2 import FMU2Model
            self.fmu = FMU2Model(**kwargs)
            self.call("instantiation", self.fmu.instantiate, callbacks=self._log.callbacks)

    def call(self, what: str, fn, *args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except Exception as exc:
            detail = "; ".join(self.messages[-5:]) or str(exc)
            raise UserError(f"FMU '{self.path}': {what} failed: {detail}") from None

    def initialize(self, starts: dict, t: float) -> None:
        fmu = self.fmu
        by_name = {v.name: v for v in self.md.modelVariables}
        if self.v3:
            self.call("fmi3EnterInitializationMode", fmu.enterInitializationMode, startTime=t)
        else:
            self.call("fmi2SetupExperiment", fmu.setupExperiment, None, t, None)
            self.call("fmi2EnterInitializationMode", fmu.enterInitializationMode)
        for name, value in starts.items():
            try:
                v = start_variable(by_name, name, value, "give it in u")
            except ValueError as exc:
                raise UserError(f"FMU '{self.path}': start_values: {exc}") from None
            setter = self._setter(v.type)
            if setter is None:
                raise UserError(f"FMU '{self.path}': start_values: '{name}' is of type {v.type}")
            cast = bool if v.type == "Boolean" else (float if v.type in _REAL else int)
            self.call(f"setting {name} = {value!r}", setter, [v.valueReference], [cast(value)])
        self.call("exitInitializationMode", fmu.exitInitializationMode)
        for _ in range(100):  # event iteration, then continuous-time mode
            more = self.call("the event iteration", fmu.updateDiscreteStates if self.v3
                             else fmu.newDiscreteStates)[0]
            if not more:
                break
        self.call("enterContinuousTimeMode", fmu.enterContinuousTimeMode)
        self.call("setTime", fmu.setTime, t)

    def _setter(self, kind: str):
        fmu = self.fmu
        if self.v3:
            return {"Float64": fmu.setFloat64, "Int32": fmu.setInt32, "Int64": fmu.setInt64,
                    "Boolean": fmu.setBoolean, "Enumeration": fmu.setInt64}.get(kind)
        return {"Real": fmu.setReal, "Integer": fmu.setInteger, "Enumeration": fmu.setInteger,
                "Boolean": fmu.setBoolean}.get(kind)

    def get_real(self, vrs: list[int]) -> list[float]:
        get = self.fmu.getFloat64 if self.v3 else self.fmu.getReal
        return list(self.call("reading values", get, vrs)) if vrs else []

    def set_real(self, vrs: list[int], values: list[float]) -> None:
        if vrs:
            self.call("setting the inputs", self.fmu.setFloat64 if self.v3 else self.fmu.setReal,
                      vrs, values)

    def states(self, n: int) -> list[float]:
        buf = (ctypes.c_double * max(1, n))()
        if n:
            self.call("getContinuousStates", self.fmu.getContinuousStates, buf, n)
        return list(buf[:n])

    def set_states(self, x: list[float]) -> None:
        if x:
            self.call("setContinuousStates", self.fmu.setContinuousStates,
                      (ctypes.c_double * len(x))(*x), len(x))

    def directional(self, unknowns: list[int], known: int) -> list[float]:
        fn = self.fmu.getDirectionalDerivative
        args = (unknowns, [known], [1.0]) + ((len(unknowns),) if self.v3 else ())
        return list(self.call("getDirectionalDerivative", fn, *args))

    def close(self) -> None:
        try:
            self.fmu.terminate()
        except Exception:
            pass
        try:
            self.fmu.freeInstance()
        except Exception:
            pass


def linearization(path, x=None, u=None, start_values=None, t: float = 0.0) -> FmuLinearization:
    """The Jacobians of the FMU at (x, u) and the operating point used.

    ``x`` and ``u`` are sequences in the FMU's order, or mappings by name
    (states or inputs not named keep their values after initialization: the
    start values). ``start_values`` sets parameters (a mapping or
    ``"name=value, ..."``) before initialization, as the ``fmu`` block does.
    """
    archive = _read(path)
    path, md = archive.path, archive.md
    states, inputs, outputs = _signals(md)
    try:
        starts = parse_start_values(start_values)
    except ValueError as exc:
        raise UserError(f"FMU '{path}': start_values: {exc}") from None
    xs = _values(x, states, "state", path)
    us = _values(u, inputs, "input", path)
    by_name = {v.name: v for v in md.modelVariables}
    vr_x = [by_name[n].valueReference for n in states]
    vr_dx = [d.variable.valueReference for d in md.derivatives]
    vr_u = [by_name[n].valueReference for n in inputs]
    vr_y = [by_name[n].valueReference for n in outputs]
    unzipdir = tempfile.mkdtemp(prefix="divesim-linearize-")
    cleanup.register(unzipdir)  # removed on SIGINT/SIGTERM/SIGHUP too
    session = None
    try:
        try:
            archive.extract(unzipdir)  # only what is needed, bounded
        except OSError as exc:  # e.g. a full temporary folder
            raise UserError(f"FMU '{path}': cannot extract it into {tempfile.gettempdir()}: "
                            f"{exc}") from None
        session = _Session(path, md, unzipdir)
        session.initialize(starts, float(t))
        x0 = session.states(len(states))
        for i, v in xs.items():
            x0[i] = v
        u0 = session.get_real(vr_u)
        for i, v in us.items():
            u0[i] = v
        session.set_states(x0)
        session.set_real(vr_u, u0)
        n = len(states)
        unknowns = vr_dx + vr_y
        J = np.array([session.directional(unknowns, k) for k in vr_x + vr_u],
                     dtype=float).reshape(len(vr_x) + len(vr_u), len(unknowns)).T
        dx0, y0 = session.get_real(vr_dx), session.get_real(vr_y)
    finally:
        if session is not None:
            session.close()
        shutil.rmtree(unzipdir, ignore_errors=True)
        cleanup.unregister(unzipdir)
    return FmuLinearization(md.modelName, J[:n, :n], J[:n, n:], J[n:, :n], J[n:, n:],
                            states, inputs, outputs, dict(zip(states, x0)), dict(zip(inputs, u0)),
                            tuple(dx0), tuple(y0))


def linearize_fmu(path, x=None, u=None, start_values=None, t: float = 0.0):
    """The FMU linearised at (x, u) as a named ``control.StateSpace``.

    See :func:`linearization` for the arguments; this is its
    :meth:`FmuLinearization.statespace`.
    """
    return linearization(path, x, u, start_values, t).statespace()

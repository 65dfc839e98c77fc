"""The ``fmu`` block: an FMI 2.0 Co-Simulation FMU inside a divesim diagram.

YAML::

    plant:
      type: fmu
      path: ../build/AUVDiving.fmu    # relative to the diagram file's folder
      step: 0.01                      # communication step, s (default: the base step dt)
      start_values: "u0=1.8, z0=1"    # parameters of the FMU, name=value pairs

The FMU's Real inputs and outputs become the block's ports (same names). The
block is discrete with period ``step``: at each sample hit ``t`` its outputs
are the FMU outputs held since the previous hit (no direct feedthrough), then
the block sets the FMU inputs to its input values, calls ``doStep(t, step)``
and stores the new outputs as its next state. This is the usual
co-simulation (Jacobi) scheme: an FMU output at ``t`` reflects the inputs up
to ``t - step``.

In a YAML diagram a relative ``path`` is relative to the diagram file's folder
(the loader resolves the parameters a block lists in ``file_params``); from
Python it is relative to the working directory.

The hot path calls the FMU's C functions (fmi2SetReal, fmi2DoStep,
fmi2GetReal) through the ctypes function pointers fmpy resolved, with
preallocated value-reference and value arrays, and checks the status codes
itself; the inputs are set only when they change (an FMU keeps its inputs).
Every problem a user can fix (missing file, a hostile or malformed archive,
no binary for this platform, GUID mismatch, unknown variable) is a
:class:`~blocks.core.errors.DiagramError` naming the block and the file. The
archive is checked and extracted (only what is needed, within limits) by
:mod:`fmu.archive`.
"""
from __future__ import annotations

import math
import os
import re
import shlex
import shutil
import tempfile
import weakref
from pathlib import Path

from blocks.core import cleanup
from blocks.core.block import Block, Param, StateDeclaration, register
from blocks.core.errors import DiagramError, SimulationError, did_you_mean
from blocks.core.expr import ExpressionError, evaluate


def start_variable(by_name: dict, name: str, value, input_hint: str):
    """The model variable a start value ``name = value`` sets, or a ValueError saying why not."""
    if name not in by_name:
        params = [n for n, v in by_name.items() if v.causality == "parameter"]
        raise ValueError(f"no variable '{name}'{did_you_mean(name, params)}")
    v = by_name[name]
    if v.causality != "parameter":
        raise ValueError(f"'{name}' is {'an' if v.causality[0] in 'aeiou' else 'a'} "
                         f"{v.causality}, not a parameter"
                         + (f"; {input_hint}" if v.causality == "input" else ""))
    if v.type in ("Integer", "Enumeration") and value != int(value):
        raise ValueError(f"'{name}' is an Integer, got {value!r}")
    return v


def parse_start_values(text: str | dict | None) -> dict[str, float | int | bool]:
    """``"u0=1.8, h_int=5e-4"`` (or a mapping) as ``{"u0": 1.8, "h_int": 0.0005}``.

    Values may be arithmetic (``pi/6``) or ``true``/``false``. Raises
    :class:`ValueError` with a message naming the bad item.
    """
    if text is None:
        return {}
    if isinstance(text, dict):
        items = list(text.items())
    else:
        items = []
        for part in (p.strip() for p in str(text).replace(";", ",").split(",")):
            if not part:
                continue
            name, eq, value = part.partition("=")
            if not eq or not name.strip():
                raise ValueError(f"'{part}' is not name=value")
            items.append((name.strip(), value.strip()))
    out: dict[str, float | int | bool] = {}
    for name, value in items:
        if isinstance(value, bool):
            out[name] = value
        elif isinstance(value, (int, float)):
            out[name] = value
        elif isinstance(value, str) and value.lower() in ("true", "false"):
            out[name] = value.lower() == "true"
        else:
            try:
                out[name] = evaluate(str(value))
            except ExpressionError as exc:
                raise ValueError(f"value of '{name}': {exc}") from None
        v = out[name]
        if isinstance(v, (int, float)) and not isinstance(v, bool) and not math.isfinite(v):
            raise ValueError(f"value of '{name}' must be finite, got {v}")
    return out


def _port_name(variable_name: str) -> str:
    """A diagram port name for an FMU variable (non-identifier characters as _)."""
    name = re.sub(r"\W", "_", variable_name)
    return name if name.isidentifier() else f"_{name}"


def _build_hint(path: Path) -> str:
    """How to make a missing ``AUVDiving.fmu``: the build command for its folder."""
    if path.name != "AUVDiving.fmu":
        return ""
    folder = os.path.normpath(path.parent)
    try:
        rel = os.path.relpath(folder)
        folder = rel if not rel.startswith(os.pardir) else os.path.abspath(folder)
    except ValueError:  # another drive
        pass
    return f"; build it with: divesim fmu build --out {shlex.quote(folder)}"


class _Log:
    """fmi2 callbacks collecting the FMU's log messages (for error reports)."""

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

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def take(self) -> str:
        text = "; ".join(self.messages)
        self.messages.clear()
        return f": {text}" if text else ""


def _release(instances: list, unzipdir: str | None, log=None) -> None:
    # ``log`` is only held so that its callbacks outlive the instances
    for fmu in instances:
        try:
            fmu.freeInstance()
        except Exception:  # the process may be exiting; nothing useful to do
            pass
    instances.clear()
    if unzipdir:
        shutil.rmtree(unzipdir, ignore_errors=True)
        cleanup.unregister(unzipdir)


@register
class FmuBlock(Block):
    """An FMI 2.0 Co-Simulation FMU as a discrete block.

    Ports are the FMU's Real inputs and outputs. ``step`` is the
    communication step (default: the diagram's base step ``dt``); it must be
    a whole multiple of ``dt``. ``start_values`` sets FMU parameters, as
    ``"name=value, name=value"``.
    """
    type_name = "fmu"
    params = {
        "path": Param("", "path of the .fmu file (FMI 2.0 Co-Simulation); in a diagram, "
                          "relative to the diagram's folder", kind="str"),
        "step": Param(None, "communication step (default: the base step dt)", "s",
                      min=0.0, open_min=True),
        "start_values": Param("", "FMU parameters as 'name=value, ...' (e.g. 'u0=1.8, "
                                  "h_int=5e-4')", kind="str"),
    }
    rerunnable = False  # the FMU holds state the framework cannot replay
    #: In a YAML diagram a relative ``path`` is relative to the diagram's folder
    #: (the loader resolves it); from Python it is relative to the working directory.
    file_params = ("path",)

    def __init__(self, name: str = "", **values):
        # YAML may give start_values as a mapping: {u0: 1.8, h_int: 5e-4}
        starts = values.get("start_values")
        if isinstance(starts, dict):
            values["start_values"] = ", ".join(f"{k}={v}" for k, v in starts.items())
        super().__init__(name, **values)

    def setup(self):
        from blocks.core.extras import require
        require("fmpy", None, f"fmu block '{self.name}'")
        from .archive import open_fmu

        self._instances: list = []
        self._unzipdir: str | None = None
        self._log = _Log()
        path = Path(os.path.expanduser(self.path or ""))
        self._where = f"block '{self.name}' (fmu '{self.path}')"
        if not self.path:
            raise DiagramError(f"block '{self.name}' (fmu): parameter 'path' is required "
                               "(the .fmu file)")
        # the archive is checked (limits, names, modelDescription.xml) before anything is used
        archive = open_fmu(path, where=self._where, error=DiagramError, hint=_build_hint(path))
        md = archive.md
        if md.fmiVersion != "2.0":
            raise DiagramError(f"{self._where}: FMI {md.fmiVersion} is not supported; "
                               "the fmu block runs FMI 2.0 Co-Simulation FMUs")
        if md.coSimulation is None:
            raise DiagramError(f"{self._where}: the FMU has no Co-Simulation interface "
                               "(Model Exchange only)")
        archive.require_binary(md.coSimulation.modelIdentifier)
        self._archive = archive
        self._md = md
        self._fmu_path = path
        by_name = {v.name: v for v in md.modelVariables}

        inputs = [v for v in md.modelVariables if v.causality == "input"]
        outputs = [v for v in md.modelVariables if v.causality == "output"]
        for v in inputs + outputs:
            if v.type != "Real":
                raise DiagramError(f"{self._where}: {v.causality} '{v.name}' is of type "
                                   f"{v.type}; the fmu block supports Real inputs and outputs")
        if not outputs:
            raise DiagramError(f"{self._where}: the FMU has no outputs")
        ports = [_port_name(v.name) for v in inputs + outputs]
        if len(set(ports)) != len(ports):
            raise DiagramError(f"{self._where}: variable names collide as port names: {ports}")
        for v in inputs:
            self.declare_input(_port_name(v.name), v.unit or "", v.description or "")
        for v in outputs:
            self.declare_output(_port_name(v.name), v.unit or "", v.description or "",
                                feedthrough=False)

        try:
            starts = parse_start_values(self.start_values)
        except ValueError as exc:
            raise DiagramError(f"{self._where}: parameter 'start_values': {exc}") from None
        self._starts = []
        for name, value in starts.items():
            try:
                v = start_variable(by_name, name, value, "wire its port instead")
            except ValueError as exc:
                raise DiagramError(f"{self._where}: start_values: {exc}") from None
            self._starts.append((v, value))

        from fmpy.fmi2 import fmi2Real, fmi2ValueReference
        self._n_in, self._n_out = len(inputs), len(outputs)
        self._vr_in = (fmi2ValueReference * max(1, self._n_in))(*[v.valueReference for v in inputs])
        self._vr_out = (fmi2ValueReference * self._n_out)(*[v.valueReference for v in outputs])
        self._u_buf = (fmi2Real * max(1, self._n_in))()
        self._y_buf = (fmi2Real * self._n_out)()
        self._input_names = [v.name for v in inputs]
        self._output_names = [v.name for v in outputs]
        self._H = self.step
        # The outputs at t = 0 are only known once the FMU is initialized
        # (initialize() replaces this placeholder).
        self.declare_discrete_state((0.0,) * self._n_out, self.step,
                                    names=tuple(_port_name(n) for n in self._output_names))
        self._finalizer = weakref.finalize(self, _release, self._instances, None, self._log)

    # ---------------------------------------------------------------- running
    def _extract(self) -> str:
        if self._unzipdir is None:
            target = tempfile.mkdtemp(prefix=f"divesim-fmu-{self.name}-")
            cleanup.register(target)  # removed on SIGINT/SIGTERM/SIGHUP too
            try:
                self._archive.extract(target)  # only what is needed, bounded
            except BaseException as exc:
                shutil.rmtree(target, ignore_errors=True)
                cleanup.unregister(target)
                if isinstance(exc, OSError):  # e.g. a full temporary folder
                    raise DiagramError(f"{self._where}: cannot extract the FMU into "
                                       f"{tempfile.gettempdir()}: {exc}") from None
                raise
            self._unzipdir = target
            self._finalizer.detach()
            self._finalizer = weakref.finalize(self, _release, self._instances, target,
                                               self._log)
        return self._unzipdir

    def _new_instance(self, lane: int | None):
        from fmpy.fmi2 import FMU2Slave
        unzipdir = self._extract()
        name = self.name if lane is None else f"{self.name}[{lane}]"
        try:
            fmu = FMU2Slave(guid=self._md.guid, unzipDirectory=unzipdir,
                            modelIdentifier=self._md.coSimulation.modelIdentifier,
                            instanceName=name)
        except Exception as exc:
            raise DiagramError(f"{self._where}: cannot load the FMU's binary: {exc}") from None
        try:
            fmu.instantiate(callbacks=self._log.callbacks)
        except Exception:
            detail = self._log.take()
            if "guid" in detail.lower():
                raise DiagramError(f"{self._where}: the FMU refused to instantiate (GUID "
                                   f"mismatch between modelDescription.xml and its binary; "
                                   f"rebuild the FMU){detail}") from None
            raise DiagramError(f"{self._where}: the FMU failed to instantiate{detail}") from None
        return fmu

    def _call(self, what: str, fn, *args):
        try:
            return fn(*args)
        except Exception as exc:
            raise DiagramError(f"{self._where}: {what} failed{self._log.take() or ': ' + str(exc)}") \
                from None

    def analysis_surrogate(self):
        """The FMU's Model Exchange linearisation at its start values (directional
        derivatives), as a continuous affine block for linear analysis (``check``,
        ``linearize``): the co-simulation block itself has no continuous states."""
        from blocks.core.surrogate import LinearSurrogate

        from .linearize import linearization
        lin = linearization(self._fmu_path, start_values=self.start_values)
        return LinearSurrogate(
            self.name, lin.A, lin.B, lin.C, lin.D, list(lin.x.values()), list(lin.u.values()),
            lin.dx, lin.y, [_port_name(n) for n in lin.states],
            [_port_name(n) for n in lin.inputs], [_port_name(n) for n in lin.outputs],
            f"FMU {self.path} linearised at its start values")

    def initialize(self, context) -> None:
        """(Re)instantiate or reset the FMU, set its parameters and initialize it."""
        lanes = getattr(context, "lanes", None)
        count = 1 if lanes is None else int(lanes)
        self._H = float(self.step) if self.step is not None else float(context.dt)
        while len(self._instances) > count:
            self._instances.pop().freeInstance()
        for i, fmu in enumerate(self._instances):
            try:
                fmu.reset()
            except Exception:  # an FMU that cannot reset: start afresh
                self._log.take()
                _release([fmu], None)
                self._instances[i] = self._new_instance(None if lanes is None else i)
        while len(self._instances) < count:
            self._instances.append(self._new_instance(None if lanes is None else
                                                      len(self._instances)))
        initial = []
        for fmu in self._instances:
            self._call("fmi2SetupExperiment", fmu.setupExperiment, None, 0.0, None)
            self._call("fmi2EnterInitializationMode", fmu.enterInitializationMode)
            for v, value in self._starts:
                setter = {"Real": fmu.setReal, "Integer": fmu.setInteger,
                          "Enumeration": fmu.setInteger, "Boolean": fmu.setBoolean}.get(v.type)
                if setter is None:
                    raise DiagramError(f"{self._where}: start_values: '{v.name}' is of type "
                                       f"{v.type}, which the fmu block cannot set")
                cast = float if v.type == "Real" else (bool if v.type == "Boolean" else int)
                self._call(f"setting {v.name} = {value!r}", setter, [v.valueReference],
                           [cast(value)])
            self._call("fmi2ExitInitializationMode", fmu.exitInitializationMode)
            initial.append(self._call("reading the outputs", fmu.getReal, list(self._vr_out)))
        # The hot path calls the C functions fmpy resolved (argtypes set) directly,
        # with the preallocated arrays, and checks the status itself.
        self._hot = [(f.component, f.dll.fmi2SetReal, f.dll.fmi2DoStep, f.dll.fmi2GetReal)
                     for f in self._instances]
        self._u_last = None  # inputs last given to the FMU(s): set again only on change
        if lanes is None:
            values = tuple(float(v) for v in initial[0])
        else:
            import numpy as np
            values = tuple(np.array([row[i] for row in initial]) for i in range(self._n_out))
        self.discrete = StateDeclaration(self.discrete.names, values, self.discrete.period)

    def output(self, t, x, u):
        return x  # a tuple: the FMU outputs at the end of the previous step

    def update(self, t, x, u):
        if len(self._hot) > 1:
            return self._update_lanes(t, u)
        comp, set_real, do_step, get_real = self._hot[0]
        n_in = self._n_in
        if n_in and u != self._u_last:  # an FMU keeps its inputs until they are set again
            self._u_buf[0:n_in] = u
            if set_real(comp, self._vr_in, n_in, self._u_buf) > 1:
                raise self._step_error(t, "fmi2SetReal")
            self._u_last = u
        yb = self._y_buf
        if do_step(comp, t, self._H, 1) > 1:
            self._u_last = None
            raise self._step_error(t, "doStep")
        if get_real(comp, self._vr_out, self._n_out, yb) > 1:
            raise self._step_error(t, "fmi2GetReal")
        return tuple(yb[:])

    def _update_lanes(self, t, u):
        import numpy as np
        n_in, n_out, ub, yb = self._n_in, self._n_out, self._u_buf, self._y_buf
        lanes = len(self._hot)
        columns = [np.broadcast_to(np.asarray(v, dtype=float), (lanes,)) for v in u]
        rows = []
        for lane, (comp, set_real, do_step, get_real) in enumerate(self._hot):
            for i in range(n_in):
                ub[i] = float(columns[i][lane])
            if n_in and set_real(comp, self._vr_in, n_in, ub) > 1:
                raise self._step_error(t, "fmi2SetReal", lane)
            if do_step(comp, t, self._H, 1) > 1:
                raise self._step_error(t, "doStep", lane)
            if get_real(comp, self._vr_out, n_out, yb) > 1:
                raise self._step_error(t, "fmi2GetReal", lane)
            rows.append(yb[:])
        return tuple(np.array(col) for col in zip(*rows))

    def _step_error(self, t, what, lane=None) -> SimulationError:
        where = self._where if lane is None else f"{self._where}, variant {lane}"
        detail = self._log.take() or " (the FMU logged no message)"
        return SimulationError(f"{where}: {what} at t = {t:.6g} s (step {self._H:g} s) "
                               f"failed{detail}")

    def close(self) -> None:
        """Free the FMU instances and the extracted files now (also done on garbage collection)."""
        self._finalizer()

    # ---------------------------------------------------------------- queries
    @property
    def model_description(self):
        """fmpy's ModelDescription of the FMU."""
        return self._md

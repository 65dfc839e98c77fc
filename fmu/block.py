"""The ``fmu`` block: an FMI 2.0 or 3.0 FMU inside a divesim diagram.

YAML::

    plant:
      type: fmu
      path: ../build/Plant.fmu        # relative to the diagram file's folder
      interface: co-simulation        # or model-exchange; default auto (CS if there)
      step: 0.01                      # CS communication step, s (default: the base step dt)
      start_values: "k=1.8, x0=1"     # parameters of the FMU, name=value pairs

The FMU's inputs and outputs become the block's ports (same names); Integer
and Boolean variables become float signals (rules in :mod:`fmu.fmi`), String
and Binary ones have no port.

Co-Simulation: the block is discrete with period ``step``: at each sample
hit ``t`` its outputs are the FMU outputs held since the previous hit (no
direct feedthrough), then the block sets the FMU inputs to its input values,
calls ``doStep(t, step)`` and stores the new outputs as its next state. This
is the usual co-simulation (Jacobi) scheme: an FMU output at ``t`` reflects
the inputs up to ``t - step``.

Model Exchange: the FMU's continuous states are the block's continuous
states, integrated by the diagram's solver; each ``derivatives`` and
``output`` call sets time, states and inputs (those that changed) and reads
the derivatives or outputs. The block counts the solver's stages to know a
step boundary (the first ``output`` call after the last stage), where it
calls ``completedIntegratorStep`` and handles step and time events.

In a YAML diagram a relative ``path`` is relative to the diagram file's folder
(the loader resolves the parameters a block lists in ``file_params``); from
Python it is relative to the working directory.

The hot path calls the FMU's C functions through the ctypes function
pointers fmpy resolved, with preallocated value-reference and value arrays
(:class:`fmu.fmi.Instance`), and checks the status codes itself; in
Co-Simulation the inputs are set only when they change (an FMU keeps its
inputs). Every problem a user can fix (missing file, a hostile or malformed
archive, no binary for this platform, GUID mismatch, unknown variable, wrong
interface or type) is a :class:`~blocks.core.errors.DiagramError` naming the
block and the file. The archive is checked and extracted (only what is
needed, within limits) by :mod:`fmu.archive`.
"""
from __future__ import annotations

import ctypes
import os
import re
import shutil
import tempfile
import weakref
from pathlib import Path

from blocks.core.util import interrupts as cleanup
from blocks.core.model.block import Block, Param, StateDeclaration, register
from blocks.core.errors import DiagramError, SimulationError

from . import fmi
from .hints import build_hint
from .start_values import parse_start_items, start_number, start_variable


def _port_name(variable_name: str) -> str:
    """A diagram port name for an FMU variable (non-identifier characters as _)."""
    name = re.sub(r"\W", "_", variable_name)
    return name if name.isidentifier() else f"_{name}"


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
    """An FMI 2.0 or 3.0 FMU: discrete in Co-Simulation, continuous in Model Exchange.

    Ports are the FMU's Real, Integer and Boolean inputs and outputs.
    ``interface`` picks Co-Simulation or Model Exchange (``auto``:
    Co-Simulation if the FMU has it). ``step`` is the Co-Simulation
    communication step (default: the diagram's base step ``dt``); it must be
    a whole multiple of ``dt``. ``start_values`` sets FMU parameters, as
    ``"name=value, name=value"``.
    """
    type_name = "fmu"
    params = {
        "path": Param("", "path of the .fmu file (FMI 2.0 or 3.0); in a diagram, "
                          "relative to the diagram's folder", kind="str"),
        "step": Param(None, "communication step (default: the base step dt)", "s",
                      min=0.0, open_min=True),
        "start_values": Param("", "FMU parameters as 'name=value, ...' (e.g. 'u0=1.8, "
                                  "h_int=5e-4')", kind="str"),
        "interface": Param("auto", "co-simulation or model-exchange; auto: co-simulation "
                                   "if the FMU has it", kind="str",
                           choices=("auto", "co-simulation", "model-exchange")),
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
        from blocks.core.util.extras import require
        require("fmpy", None, f"fmu block '{self.name}'")
        from .archive import open_fmu

        self._instances: list = []
        self._unzipdir: str | None = None
        self._log = fmi.MessageLog()
        path = Path(os.path.expanduser(self.path or ""))
        self._where = f"block '{self.name}' (fmu '{self.path}')"
        if not self.path:
            raise DiagramError(f"block '{self.name}' (fmu): parameter 'path' is required "
                               "(the .fmu file)")
        # the archive is checked (limits, names, modelDescription.xml) before anything is used
        archive = open_fmu(path, where=self._where, error=DiagramError, hint=build_hint(path))
        md = archive.md
        version = md.fmiVersion  # "2.0" or "3.0" (fmu.archive refuses others)
        self._interface = self._pick_interface(md)
        archive.require_binary((md.modelExchange if self._interface == "model-exchange"
                                else md.coSimulation).modelIdentifier)
        self._archive = archive
        self._md = md
        self._fmu_path = path
        self._v3 = version.startswith("3.")
        me = self._interface == "model-exchange"
        by_name = {v.name: v for v in md.modelVariables}

        inputs, outputs = [], []
        self._unported: dict[tuple[str, str], str] = {}  # (kind, port) -> why it has no port
        for v in md.modelVariables:
            if v.causality not in ("input", "output"):
                continue
            problem = fmi.port_problem(v, version)
            if problem is not None:
                self._unported[(v.causality, _port_name(v.name))] = (
                    f"{v.causality} '{v.name}' of FMU {path.name} is {problem}; leave it "
                    "unwired (the FMU keeps its start value)")
                continue
            (inputs if v.causality == "input" else outputs).append(v)
        if not outputs:
            raise DiagramError(f"{self._where}: the FMU has no outputs"
                               + (" a float signal can carry (Real, Integer, Boolean)"
                                  if self._unported else ""))
        ports = [_port_name(v.name) for v in inputs + outputs]
        if len(set(ports)) != len(ports):
            raise DiagramError(f"{self._where}: variable names collide as port names: {ports}")
        for v in inputs:
            self.declare_input(_port_name(v.name), v.unit or "", v.description or "")
        depends = {u.variable.name: u.dependencies for u in md.outputs}
        input_names = {v.name for v in inputs}
        for v in outputs:
            deps = depends.get(v.name)
            if not me:
                through = False  # co-simulation: outputs held over a step
            elif deps is None:  # no dependencies given: all inputs
                through = True
            else:
                through = tuple(_port_name(d.name) for d in deps if d.name in input_names)
            self.declare_output(_port_name(v.name), v.unit or "", v.description or "",
                                feedthrough=through)

        try:
            items = parse_start_items(self.start_values)
        except ValueError as exc:
            raise DiagramError(f"{self._where}: parameter 'start_values': {exc}") from None
        self._starts = []
        for name, raw in items:
            try:
                v = start_variable(by_name, name, None, "wire its port instead")
                if v.type in ("String", "Binary"):
                    value = raw.strip().strip("\"'") if isinstance(raw, str) else raw
                else:
                    value = start_number(name, raw)
                value = fmi.start_value(v, value, version)
            except ValueError as exc:
                raise DiagramError(f"{self._where}: start_values: {exc}") from None
            self._starts.append((v, value))

        self._in_channels = fmi.Channel.group(inputs, version, "Set")
        self._out_channels = fmi.Channel.group(outputs, version, "Get")
        self._n_in, self._n_out = len(inputs), len(outputs)
        self._input_names = [v.name for v in inputs]
        self._output_names = [v.name for v in outputs]
        self._H = self.step
        if me:
            self._setup_states(md)
        else:
            # The outputs at t = 0 are only known once the FMU is initialized
            # (initialize() replaces this placeholder).
            self.declare_discrete_state((0.0,) * self._n_out, self.step,
                                        names=tuple(_port_name(n) for n in self._output_names))
        self._finalizer = weakref.finalize(self, _release, self._instances, None, self._log)

    def _pick_interface(self, md) -> str:
        """The interface the block runs: the ``interface`` parameter, checked, or the default."""
        has = {"co-simulation": md.coSimulation is not None,
               "model-exchange": md.modelExchange is not None}
        wanted = self.interface if self.interface != "auto" else ("co-simulation" if has["co-simulation"] else
                                    "model-exchange")
        if not has[wanted]:
            other = "model-exchange" if wanted == "co-simulation" else "co-simulation"
            hint = (f"; set interface: {other}" if has[other]
                    else "; it has neither interface")
            raise DiagramError(f"{self._where}: the FMU has no "
                               f"{'Co-Simulation' if wanted == 'co-simulation' else 'Model Exchange'}"
                               f" interface (it is {'Model Exchange' if has['model-exchange'] else 'Co-Simulation'}"
                               f" only){hint}")
        if wanted == "model-exchange":
            if self.step is not None:
                raise DiagramError(f"{self._where}: parameter 'step' is the co-simulation "
                                   "communication step; in Model Exchange the diagram's solver "
                                   "integrates the FMU at its dt (remove 'step')")
            # event indicators (state events) are zero-crossing functions: a variable-step
            # run locates them (zero_crossings, reset below); fixed-step solvers refuse
            # the block (needs_events) rather than step through the events
            self.needs_events = bool(md.numberOfEventIndicators)
        return wanted

    def _setup_states(self, md) -> None:
        """Model Exchange: the FMU's continuous states become the block's."""
        states = [d.variable.derivative for d in md.derivatives]
        if not states:
            # the step boundaries (completedIntegratorStep, time events) are found by
            # counting derivative calls, which a block without states never gets
            raise DiagramError(f"{self._where}: FMU {Path(self.path).name} has no continuous "
                               "states; the fmu block runs Model Exchange FMUs with at least "
                               "one (use interface: co-simulation)")
        if any(s is None for s in states):
            raise DiagramError(f"{self._where}: modelDescription.xml lists a derivative "
                               "without its state")
        names = [_port_name(s.name) for s in states]
        if len(set(names)) != len(names):
            raise DiagramError(f"{self._where}: state names collide: {names}")
        initial = []
        for s in states:
            try:
                initial.append(float(s.start) if s.start is not None else 0.0)
            except (TypeError, ValueError):
                initial.append(0.0)
        # the values after initialization replace these start values (initialize())
        self.declare_continuous_state(names, initial)
        self._n_states = len(states)
        self._nz = int(md.numberOfEventIndicators or 0)
        self.declare_zero_crossings([f"indicator{i + 1}" for i in range(self._nz)])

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
        if self._v3:
            from fmpy.fmi3 import FMU3Model as Model, FMU3Slave as Slave
        else:
            from fmpy.fmi2 import FMU2Model as Model, FMU2Slave as Slave
        me = self._interface == "model-exchange"
        unzipdir = self._extract()
        name = self.name if lane is None else f"{self.name}[{lane}]"
        kind = self._md.modelExchange if me else self._md.coSimulation
        try:
            fmu = (Model if me else Slave)(guid=self._md.guid, unzipDirectory=unzipdir,
                                           modelIdentifier=kind.modelIdentifier,
                                           instanceName=name)
        except Exception as exc:
            raise DiagramError(f"{self._where}: cannot load the FMU's binary: {exc}") from None
        try:
            if self._v3:
                fmu.instantiate(logMessage=self._log.log_message)
            else:
                fmu.instantiate(callbacks=self._log.callbacks)
        except Exception:
            detail = self._log.take()
            if "guid" in detail.lower() or "token" in detail.lower():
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

    @property
    def analysis_surrogate(self):
        """Co-Simulation: a method giving the FMU's Model Exchange linearisation at its
        start values (directional derivatives) as a continuous affine block for linear
        analysis (``check``, ``linearize``), since the co-simulation block has no
        continuous states. None in Model Exchange: the block is linearised itself."""
        if self._interface == "model-exchange":
            return None
        return self._surrogate

    def _surrogate(self):
        from blocks.core.analysis.surrogate import LinearSurrogate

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
        me = self._interface == "model-exchange"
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
        pre = "fmi3" if self._v3 else "fmi2"
        self._hot, initial = [], []
        self._next_event: list = []
        for fmu in self._instances:
            if self._v3:
                self._call("fmi3EnterInitializationMode", fmu.enterInitializationMode,
                           None, 0.0, None)
            else:
                self._call("fmi2SetupExperiment", fmu.setupExperiment, None, 0.0, None)
                self._call("fmi2EnterInitializationMode", fmu.enterInitializationMode)
            for v, value in self._starts:
                self._call(f"setting {v.name} = {value!r}", self._setter(fmu, v.type),
                           [v.valueReference], [value])
            self._call(f"{pre}ExitInitializationMode", fmu.exitInitializationMode)
            # The hot path calls the C functions fmpy resolved (argtypes set) directly,
            # with preallocated arrays, and checks the status itself.
            inst = fmi.Instance(fmu, self._interface, self._v3, self._in_channels,
                                self._out_channels, getattr(self, "_n_states", 0))
            if me:
                changed, stop, t_next = self._call("the event iteration after initialization",
                                                   inst.settle)
                if stop:
                    raise DiagramError(f"{self._where}: the FMU asked to terminate during "
                                       "initialization")
                self._next_event.append(t_next)
                initial.append(self._call(f"{pre}GetContinuousStates", inst.initial_states))
            else:
                y = inst.get_outputs()
                if isinstance(y, str):
                    raise DiagramError(f"{self._where}: reading the outputs ({y}) failed"
                                       f"{self._log.take()}")
                initial.append(y)
            self._hot.append(inst)
        self._u_last = None  # inputs last given to the FMU(s): set again only on change
        self._fast_step = None  # Co-Simulation: fmu.c_driver.python_step, made at the first step
        self._at = None  # ME: the (t, x, u) last set in the FMU
        n_stages = None
        solver = getattr(context, "solver", None)
        from blocks.core.compile.loop_spec import SOLVERS
        if me and solver in SOLVERS:  # a variable-step run calls zero_crossings, reset
            n_stages = len(SOLVERS[solver].c)
        self._n_stages, self._stage_calls = n_stages, 0
        self._dt = float(context.dt)
        if lanes is None:
            values = tuple(float(v) for v in initial[0])
        else:
            import numpy as np
            values = tuple(np.array([row[i] for row in initial])
                           for i in range(len(initial[0])))
        if me:
            self.continuous = StateDeclaration(self.continuous.names, values)
        else:
            self.discrete = StateDeclaration(self.discrete.names, values, self.discrete.period)

    def _setter(self, fmu, fmi_type: str):
        """fmpy's setter of an FMI type (String and Binary included)."""
        if fmi_type in ("String", "Binary"):
            return getattr(fmu, f"set{fmi_type}")
        suffix = fmi.types_of(self._md.fmiVersion)[fmi_type][1]
        return getattr(fmu, f"set{suffix}")

    # ------------------------------------------------------- co-simulation
    def output(self, t, x, u):
        if self._interface == "model-exchange":
            return self._me_output(t, x, u)
        return x  # a tuple: the FMU outputs at the end of the previous step

    def update(self, t, x, u):
        if len(self._hot) > 1:
            return self._update_lanes(t, u)
        if self._fast_step is None:  # one foreign call per step where it applies
            from .c_driver import python_step
            self._fast_step = python_step(self) or False
        if self._fast_step:
            return self._fast_step(t, u)
        inst = self._hot[0]
        if self._n_in and u != self._u_last:  # an FMU keeps its inputs until they are set again
            self._set_inputs(inst, t, u)
            self._u_last = u
        if inst.do_step(t, self._H) > 1:
            self._u_last = None
            raise self._step_error(t, "doStep")
        if inst.terminated():
            raise self._step_error(t, "doStep (the FMU asked to terminate)")
        y = inst.get_outputs()
        if isinstance(y, str):
            raise self._step_error(t, y)
        return tuple(y)

    def _set_inputs(self, inst, t, u, lane=None) -> None:
        try:
            failed = inst.set_inputs(u)
        except ValueError as exc:
            raise self._input_error(t, u, exc, lane) from None
        if failed:
            raise self._step_error(t, failed, lane)

    def _input_error(self, t, u, exc, lane) -> SimulationError:
        """Which input could not be converted (an integer or Boolean port), and why."""
        where = self._where if lane is None else f"{self._where}, variant {lane}"
        for ch in self._in_channels:
            for p in ch.positions:
                try:
                    ch.convert(u[p])
                except ValueError as bad:
                    rule = (" (an integer input is the signal rounded half away from zero)"
                            if ch.kind == "int" else "")
                    return SimulationError(f"{where}: input '{self.inputs[p].name}' "
                                           f"({ch.suffix}) at t = {t:.6g} s: {bad}{rule}")
        return SimulationError(f"{where}: at t = {t:.6g} s: {exc}")

    def _update_lanes(self, t, u):
        import numpy as np
        lanes = len(self._hot)
        columns = [np.broadcast_to(np.asarray(v, dtype=float), (lanes,)) for v in u]
        rows = []
        for lane, inst in enumerate(self._hot):
            if self._n_in:
                self._set_inputs(inst, t, [float(c[lane]) for c in columns], lane)
            if inst.do_step(t, self._H) > 1:
                raise self._step_error(t, "doStep", lane)
            y = inst.get_outputs()
            if isinstance(y, str):
                raise self._step_error(t, y, lane)
            rows.append(y)
        return tuple(np.array(col) for col in zip(*rows))

    def _step_error(self, t, what, lane=None) -> SimulationError:
        where = self._where if lane is None else f"{self._where}, variant {lane}"
        detail = self._log.take() or " (the FMU logged no message)"
        step = (f"step {self._H:g} s" if self._interface == "co-simulation"
                else "Model Exchange")
        return SimulationError(f"{where}: {what} at t = {t:.6g} s ({step}) failed{detail}")

    # ------------------------------------------------------- model exchange
    def _me_set(self, inst, t, x, u, lane=None) -> None:
        """Give the FMU time, states and inputs (each only if it changed)."""
        at = self._at if lane is None else None
        if at is not None and at[0] == t and at[1] == x and at[2] == u:
            return  # e.g. the derivatives right after the outputs at a stage
        if at is None or at[0] != t:
            if inst.set_time(t) > 1:
                raise self._step_error(t, "setTime", lane)
        if at is None or at[1] != x:
            inst.x[:inst.n] = x
            if inst.n and inst.set_states() > 1:
                raise self._step_error(t, "setContinuousStates", lane)
        if self._n_in and (at is None or at[2] != u):
            self._set_inputs(inst, t, u, lane)
        if lane is None:
            self._at = (t, x, u)

    def _me_output(self, t, x, u):
        if len(self._hot) > 1:
            return self._me_lanes(t, x, u, "output")
        inst = self._hot[0]
        self._me_set(inst, t, x, u)
        if self._n_stages is not None and self._stage_calls >= self._n_stages:
            self._stage_calls = 0  # a major step: the integrator step to t is complete
            self._step_done(inst, t, 0)
        y = inst.get_outputs()
        if isinstance(y, str):
            raise self._step_error(t, y)
        return tuple(y)

    def derivatives(self, t, x, u):
        if len(self._hot) > 1:
            return self._me_lanes(t, x, u, "derivatives")
        inst = self._hot[0]
        self._me_set(inst, t, x, u)
        self._stage_calls += 1
        if inst.derivatives() > 1:
            raise self._step_error(t, "getDerivatives")
        return tuple(inst.dx[:inst.n])

    def _me_lanes(self, t, x, u, what):
        import numpy as np
        lanes = len(self._hot)
        xs = [np.broadcast_to(np.asarray(v, dtype=float), (lanes,)) for v in x]
        us = [np.broadcast_to(np.asarray(v, dtype=float), (lanes,)) for v in u]
        major = what == "output" and self._n_stages is not None \
            and self._stage_calls >= self._n_stages
        if what == "output" and major:
            self._stage_calls = 0
        elif what == "derivatives":
            self._stage_calls += 1
        rows = []
        for lane, inst in enumerate(self._hot):
            self._me_set(inst, t, tuple(float(c[lane]) for c in xs),
                         tuple(float(c[lane]) for c in us), lane)
            if what == "output":
                if major:
                    self._step_done(inst, t, lane)
                y = inst.get_outputs()
                if isinstance(y, str):
                    raise self._step_error(t, y, lane)
                rows.append(list(y))
            else:
                if inst.derivatives() > 1:
                    raise self._step_error(t, "getDerivatives", lane)
                rows.append(inst.dx[:inst.n])
        return tuple(np.array(col) for col in zip(*rows))

    def _step_done(self, inst, t, lane: int) -> None:
        """At a step boundary: completedIntegratorStep, then a due time or step event."""
        one = None if len(self._hot) == 1 else lane
        done = inst.completed_step()
        if done is None:
            raise self._step_error(t, "completedIntegratorStep", one)
        enter, stop = done
        if stop:
            raise self._event_error(t, "stop", one)
        t_next = self._next_event[lane]
        due = t_next is not None and t >= t_next - 1e-9 * self._dt
        if not (enter or due):
            return
        try:
            changed, stop, t_next = inst.event_update()
        except Exception:
            raise self._step_error(t, "the event iteration", one) from None
        if stop:
            raise self._event_error(t, "stop at an event", one)
        if changed:
            raise self._event_error(t, "states changed", one)
        self._next_event[lane] = t_next
        self._at = None  # the event may have changed what the FMU computes

    def _event_error(self, t, kind: str, lane=None) -> SimulationError:
        """A fixed-step run's stop at a step boundary: the FMU asked to terminate ("stop",
        "stop at an event") or an event changed its continuous states ("states changed")."""
        where = self._where if lane is None else f"{self._where}, variant {lane}"
        if kind == "states changed":
            return SimulationError(
                f"{where}: at an event at t = {t:.6g} s the FMU changed the values of its "
                "continuous states, which the diagram's solver owns; the fmu block cannot "
                "apply that in Model Exchange (use interface: co-simulation)")
        at = "an event at " if kind == "stop at an event" else ""
        return SimulationError(f"{where}: the FMU asked to terminate the simulation at "
                               f"{at}t = {t:.6g} s{self._log.take()}")

    def c_extern(self):
        """C backend: the Co-Simulation step as C called from the generated loop
        (:mod:`fmu.c_driver`), or why not (then the loop calls the block back)."""
        from .c_driver import cs_extern
        return cs_extern(self)

    # --------------------------------------- model exchange events (variable step)
    def zero_crossings(self, t, x, u, mode):
        """The FMU's event indicators (state events)."""
        if not self._nz:
            return ()
        inst = self._hot[0]
        self._me_set(inst, t, x, u)
        buf = (ctypes.c_double * self._nz)()
        self._call("getEventIndicators", inst.fmu.getEventIndicators, buf, self._nz)
        return tuple(buf)

    def completed_step(self, t, x, u):
        """``completedIntegratorStep`` after a variable-step run's step: True for a step event."""
        inst = self._hot[0]
        self._me_set(inst, t, x, u)
        done = inst.completed_step()
        if done is None:
            raise self._step_error(t, "completedIntegratorStep")
        enter, stop = done
        if stop:
            raise self._event_error(t, "stop")
        return enter

    def next_time_event(self, t):
        """The FMU's nextEventTime (time events), or None."""
        return self._next_event[0] if self._next_event else None

    def reset(self, t, x, u, mode, crossed):
        """enterEventMode, newDiscreteStates until settled: the FMU's states if it changed them."""
        inst = self._hot[0]
        self._me_set(inst, t, x, u)
        try:
            changed, stop, t_next = inst.event_update()
        except Exception:
            raise self._step_error(t, "the event iteration") from None
        if stop:
            raise self._event_error(t, "stop at an event")
        self._next_event[0] = t_next
        self._at = None  # the event may have changed what the FMU computes
        return tuple(inst.initial_states()) if changed else None

    def missing_port_hint(self, kind: str, port: str) -> str | None:
        """Why a wire to ``port`` finds no port (a String or Binary variable), or None."""
        return self._unported.get((kind, port))

    def close(self) -> None:
        """Free the FMU instances and the extracted files now (also done on garbage collection)."""
        self._finalizer()

    # ---------------------------------------------------------------- queries
    @property
    def model_description(self):
        """fmpy's ModelDescription of the FMU."""
        return self._md

"""Variable-step runs: scipy's error-controlled solvers between sample hits, with events.

``solver: rk45 | dop853 | bdf`` integrates the continuous states with scipy's
``RK45`` (Dormand-Prince 5(4)), ``DOP853`` (8(5,3)) or ``BDF`` (orders 1-5, for stiff
plants), one accepted step at a time. The sample hits of the discrete blocks (every
multiple of their period) are breakpoints: the solver stops there, the discrete blocks
compute their outputs and update as in the fixed-step loop, and it starts afresh. The
log grid (``dt * log_every``) is filled from each step's dense interpolant.

With ``events`` on, a sign change of a zero-crossing function (see
:mod:`blocks.core.run.events`) is located by bisection on the step's interpolant to
within ``event_tol`` seconds; the blocks' resets and mode changes are applied there
and the solver starts afresh. With ``events: false`` a crossing is applied at the end
of the step that saw it (not located).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from ..compile.loop_spec import SOLVERS, VARIABLE_SOLVERS
from ..errors import DiagramError, SimulationError, did_you_mean
from ..model.diagram import Diagram
from ..util.interrupts import check_interrupted
from .c_derivatives import c_derivatives
from .events import ModalPlan, crossed, locate
from .result import Result
from .simulator import RunContext, initialize_block, resolve_log
from .time_grid import steps_per_period, time_grid

__all__ = ["VARIABLE_SOLVERS", "StepOptions", "step_options", "VariableStepSimulator",
           "MAX_EVENTS_AT_ONCE"]

MAX_EVENTS_AT_ONCE = 100  # events at one instant before the run stops (chattering)
FIXED_STEP = tuple(SOLVERS)


@dataclass(frozen=True)
class StepOptions:
    """The options of a variable-step run (``simulation:`` keys of the same names)."""
    rtol: float = 1e-6
    atol: float = 1e-9
    max_step: float = math.inf
    events: bool = True
    event_tol: float = 1e-10


def step_options(solver: str, **given) -> StepOptions:
    """:class:`StepOptions` from ``simulation:`` values, or a :class:`DiagramError` naming
    the key and what it must be."""
    if solver in FIXED_STEP:
        if given:
            raise DiagramError(f"simulation.{next(iter(given))}: an option of the "
                               f"variable-step solvers ({', '.join(VARIABLE_SOLVERS)}); "
                               f"solver {solver} takes the fixed step dt")
        raise DiagramError(f"solver {solver} is fixed-step: run it with "
                           "blocks.core.run.simulator.Simulator (this is for "
                           f"{', '.join(VARIABLE_SOLVERS)})")
    if solver not in VARIABLE_SOLVERS:
        raise DiagramError(f"simulation.solver: unknown solver '{solver}'"
                           f"{did_you_mean(solver, (*FIXED_STEP, *VARIABLE_SOLVERS))}")
    for key in given:
        if key not in StepOptions.__dataclass_fields__:
            raise DiagramError(f"simulation.{key}: not an option of solver {solver}"
                               f"{did_you_mean(key, StepOptions.__dataclass_fields__)}")
    out = {}
    for key, value in given.items():
        if key == "events":
            if not isinstance(value, bool):
                raise DiagramError(f"simulation.events must be true or false, got {value!r}")
            out[key] = value
            continue
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise DiagramError(f"simulation.{key} must be a number, got {value!r}") from None
        if not number > 0 or math.isnan(number) or (key != "max_step" and math.isinf(number)):
            raise DiagramError(f"simulation.{key} must be a number > 0"
                               f"{' (inf: no limit)' if key == 'max_step' else ''}, "
                               f"got {value!r}")
        out[key] = number
    if out.get("rtol", 1.0) < 100 * np.finfo(float).eps:
        raise DiagramError(f"simulation.rtol = {out['rtol']:g} is below the float precision "
                           f"(at least {100 * np.finfo(float).eps:.2g})")
    return StepOptions(**out)


class VariableStepSimulator:
    """A diagram ready to run with a variable-step solver (the Simulator's interface:
    ``run``, ``final_state``, ``schedule``, ``log_names``, ``n_steps``)."""

    def __init__(self, diagram: Diagram, dt: float, t_end: float, solver: str = "rk45",
                 log: Sequence[str] | None = None, log_every: int = 1,
                 lanes: int | None = None, backend: str = "python",
                 max_abs: float = math.inf, options: StepOptions | None = None):
        if solver not in VARIABLE_SOLVERS:
            step_options(solver)  # the error
        self.options = options or StepOptions()
        if lanes is not None:
            raise DiagramError(f"solver {solver} runs one variant at a time: batches "
                               "(sweeps, Monte Carlo) need a fixed-step solver (rk4)")
        if backend not in ("python", "c"):
            raise DiagramError(f"unknown backend '{backend}'{did_you_mean(backend, ('python', 'c'))}")
        #: what of ``backend: c`` does not apply (set by a run: the derivative function
        #: is compiled, the rest of the variable-step run is Python)
        self.backend_note = ""
        n = time_grid(dt, t_end, log_every, " (the log grid)")
        self.diagram, self.dt, self.t_end, self.n_steps = diagram, dt, t_end, n
        self.solver, self.log_every, self.lanes, self.backend = solver, log_every, None, backend
        self.max_abs = max_abs
        self.c_timing: dict = {}
        self.c_python_only: dict[str, str] = {}
        self.c_rhs_sources: list[str] = []
        self.schedule = schedule = diagram.compile()
        self.plan = ModalPlan(schedule)
        self.ratios = {b: steps_per_period(schedule.blocks[b].discrete.period, dt,
                                           f"block '{schedule.blocks[b].name}'",
                                           diagram.block_locs.get(schedule.blocks[b].name))
                       for b in self.plan.sampled}
        self.log_signals = resolve_log(schedule, log)
        self.stats: dict = {}

    @property
    def log_names(self) -> list[str]:
        return [self.schedule.signal_names[j] for j in self.log_signals]

    def _breakpoints(self) -> np.ndarray:
        """The steps (of dt) where a discrete block has a sample hit, with 0 and the last."""
        n = self.n_steps
        parts = [np.arange(0, n + 1, r, dtype=np.int64) for r in set(self.ratios.values())]
        return np.unique(np.concatenate([np.array([0, n], dtype=np.int64), *parts]))

    def run(self, seed: int = 0, seeds=None, progress: Callable[[float], None] | None = None,
            stream=None) -> Result:
        """Run from 0 to t_end; the log at every ``dt * log_every``."""
        if stream is not None:
            raise DiagramError(f"solver {self.solver}: streaming the log is not supported; "
                               "leave out --stream / simulation.stream")
        run = _Run(self, seed)
        with np.errstate(all="ignore"):
            run.go(progress)
        table = np.array(run.rows, dtype=float).reshape(len(run.rows), -1)
        t = table[:, 0].copy()
        signals = {name: table[:, i + 1].copy() for i, name in enumerate(self.log_names)}
        for name, values in signals.items():
            if not np.isfinite(values).all():
                i = int(np.argmax(~np.isfinite(values)))
                raise SimulationError(f"signal blew up: '{name}' is {values[i]} at "
                                      f"t = {t[i]:.6g} s ({self.solver})")
        self.stats = run.stats()
        if run.c_deriv is not None:
            #: the C of the compiled derivative functions (one per mode combination)
            self.c_rhs_sources = list(run.c_deriv.sources)
            if run.c_deriv.notes:
                self.backend_note = "backend c: " + "; ".join(run.c_deriv.notes)
        return Result(t, signals, self.solver, self.dt, seed, None,
                      {"solver_stats": self.stats, "events": run.events[:1000]})

    def final_state(self, seed: int = 0) -> tuple:
        run = _Run(self, seed)
        with np.errstate(all="ignore"):
            run.go(None)
        return tuple(run.X)


class _Run:
    """One run of a :class:`VariableStepSimulator`."""

    def __init__(self, sim: VariableStepSimulator, seed: int):
        from scipy import integrate  # here: ``import blocks`` need not load scipy
        self.sim, self.plan, self.opt = sim, sim.plan, sim.options
        self.cls = getattr(integrate, VARIABLE_SOLVERS[sim.solver])
        blocks = sim.schedule.blocks
        for block in blocks:
            block.bind_ops(block.ops)
            initialize_block(block, RunContext(sim.dt, sim.t_end, seed, block.name, None, None,
                                               sim.solver), sim.diagram)
        self.X = [float(v) for blk in blocks for v in blk.continuous.initial]
        self.c_deriv = None
        if sim.backend == "c":
            self.c_deriv, info = c_derivatives(self.plan)
            if self.c_deriv is not None:
                self.plan.use_derivatives(self.c_deriv, "")
            else:
                sim.backend_note = (f"backend c: solver {sim.solver} evaluates the derivatives "
                                    f"in Python ({info}; docs/events-and-solvers.md)")
        self.rows: list[tuple] = []
        self.events: list[dict] = []
        self.steps = self.restarts = 0
        self.njev = self.nlu = 0
        self.h_next: float | None = None
        self.k_log = 0  # the next log step (of dt) to write

    def stats(self) -> dict:
        p = self.plan
        return {"solver": self.sim.solver, "rtol": self.opt.rtol, "atol": self.opt.atol,
                "events_located": self.opt.events, "derivative_evaluations": p.nfev,
                "steps": self.steps, "restarts": self.restarts, "jacobians": self.njev,
                "lu_decompositions": self.nlu, "output_passes": p.passes,
                "events": len(self.events)}

    def _log(self, t: float) -> None:
        S = self.plan.S
        self.rows.append((t, *(S[j] for j in self.sim.log_signals)))

    def go(self, progress) -> None:
        sim, plan = self.sim, self.plan
        dt, every = sim.dt, sim.log_every
        plan.start(0.0)
        points = sim._breakpoints()
        for i, k in enumerate(points):
            k = int(k)
            t = k * dt
            hits = [b for b, r in sim.ratios.items() if k % r == 0]
            plan.full(t, self.X, hits)
            plan.settle(t, self.X)
            if k % every == 0 and k >= self.k_log:
                self._log(t)
                self.k_log = k + every
            elif self.k_log <= k:
                self.k_log = (k // every + 1) * every
            if k == sim.n_steps:
                break
            plan.update(t, hits)
            self._segment(t, int(points[i + 1]))
            check_interrupted()
            if progress is not None and i % 100 == 0:
                progress(k / max(1, sim.n_steps))
        if progress is not None:
            progress(1.0)

    def _log_until(self, sol, t_stop: float, k_end: int, inclusive: bool) -> None:
        """Log the grid points before ``t_stop`` (and at it if ``inclusive``), before the
        step ``k_end`` (logged by its own pass), from the interpolant ``sol``."""
        sim, plan = self.sim, self.plan
        while self.k_log < k_end:
            t = self.k_log * sim.dt
            if t > t_stop or (t == t_stop and not inclusive):
                return
            plan.full(t, list(sol(t)))
            self._log(t)
            self.k_log += sim.log_every

    def _segment(self, t0: float, k1: int) -> None:
        """Integrate from ``t0`` to step ``k1`` (a breakpoint), events included."""
        sim, plan, opt = self.sim, self.plan, self.opt
        t1 = k1 * sim.dt
        at_once = 0
        while t0 < t1:
            t_time, timed = plan.next_time_event(t0)
            t_stop = min(t1, t_time)  # a time event is a breakpoint too
            if t_stop < t1 and t_stop == t0:
                raise SimulationError(f"blocks {', '.join(self.plan.blocks[b].name for b in timed)}"
                                      f": a time event at t = {t0:.9g} s does not move on")
            plan.tk[0] = t0  # the sources' modes are held from here (see compile.rhs)
            if not self.X:
                solver = _NoStates(t0, t_stop, opt.max_step)
            else:
                # a restart at a breakpoint tries the step size the last step proposed
                first = min(self.h_next, t_stop - t0) if self.h_next else None
                solver = self.cls(plan.derivatives, t0, np.array(self.X), t_stop, rtol=opt.rtol,
                                  atol=opt.atol, max_step=opt.max_step, first_step=first)
                self.restarts += 1
            g = plan.zero_crossings
            gl = plan.zero_crossings(t0, self.X) if plan.moded else []
            event = None
            while solver.status == "running":
                message = solver.step()
                if solver.status == "failed":
                    raise SimulationError(f"solver {sim.solver} failed at t = {solver.t:.9g} s:"
                                          f" {message}")
                self.steps += 1
                sol = solver.dense_output()
                ta, tb = solver.t_old, solver.t
                y = [float(v) for v in solver.y]
                if not all(math.isfinite(v) for v in y) or (
                        max(map(abs, y), default=0.0) > sim.max_abs):
                    raise SimulationError(f"a continuous state blew up (NaN, inf or past "
                                          f"max_abs) near t = {tb:.9g} s ({sim.solver})")
                gr = plan.zero_crossings(tb, y) if plan.moded else []
                which = crossed(gl, gr)
                if which:
                    if opt.events:
                        _, tb, g_left, gr = locate(lambda t: g(t, list(sol(t))), ta, tb, gl,
                                                   gr, opt.event_tol)
                        which = crossed(g_left, gr) or which
                        y = [float(v) for v in sol(tb)]
                    event = (tb, y, which)
                    break
                # the zero-crossing pass at (tb, y) has just computed the outputs
                asking = plan.steps_done(tb, y, fresh=bool(plan.moded)) if plan.stepped else []
                if asking:  # a step event: at the end of this step
                    event = (tb, y, [])
                    timed = sorted(set(asking) | set(timed if tb == t_stop else ()))
                    t_stop = tb
                    break
                self._log_until(sol, tb, k1, inclusive=tb < t_stop or t_stop == t1)
                gl = gr
            self._note_solver(solver)
            if event is None:
                self.X = [float(v) for v in solver.y] if self.X else []
                if t_stop == t1:
                    return
                event = (t_stop, self.X, [])  # the time event
            tb, y, which = event
            self.h_next = None  # after an event the solver picks its first step afresh
            self._log_until(sol, tb, k1, inclusive=False)
            self.X, names = plan.apply(tb, y, which, timed if tb == t_stop else ())
            self.events.append({"t": tb, "blocks": names})
            at_once = at_once + 1 if tb == t0 else 0
            if at_once > MAX_EVENTS_AT_ONCE:
                raise SimulationError(f"blocks {', '.join(names)}: more than "
                                      f"{MAX_EVENTS_AT_ONCE} events at t = {tb:.9g} s (they "
                                      "chatter); give the switching a hysteresis")
            t0 = tb

    def _note_solver(self, solver) -> None:
        h = getattr(solver, "h_abs", None)  # scipy's proposal for its next step
        self.h_next = float(h) if h is not None and math.isfinite(h) and h > 0 else None
        self.njev += getattr(solver, "njev", 0)
        self.nlu += getattr(solver, "nlu", 0)


class _NoStates:
    """A "solver" for a diagram without continuous states: steps of at most ``max_step``
    so that the zero-crossing functions (of time, through the inputs) are watched."""

    def __init__(self, t0: float, t1: float, max_step: float):
        self.t, self.t_old, self.t1, self.h = t0, t0, t1, max_step
        self.y = np.zeros(0)
        self.status = "running"

    def step(self):
        self.t_old = self.t
        self.t = min(self.t1, self.t + self.h)
        if self.t >= self.t1:
            self.status = "finished"
        return None

    def dense_output(self):
        return lambda t: np.zeros(0)

"""Run a diagram with a fixed-step solver and return the logged signals."""
from __future__ import annotations

import math
import zlib
import os
from contextlib import contextmanager, suppress
from dataclasses import dataclass, replace
from typing import Callable, Sequence

import numpy as np

from ..util.interrupts import check_interrupted
from ..model import ops as _ops
from ..model.diagram import Diagram, Schedule
from ..errors import DiagramError, SimulationError, UserError, did_you_mean
from ..util.gcpause import gc_paused
from .failures import (beyond, first_beyond, raise_beyond,
                       Divergence, check_types, check_values, raise_from_state, run_failure,
                       show_bad)
from .result import Result
from .time_grid import steps_per_period, time_grid

__all__ = ["Simulator", "simulate", "RunContext", "Result", "Divergence",
           "resolve_log", "initialize_block"]

CHUNK = 2000  # most steps between progress reports (fewer if the logged rows are large)
BACKENDS = ("python", "c")


@dataclass
class RunContext:
    """What a block may know about the run it is in (see Block.initialize)."""
    dt: float
    t_end: float
    seed: int
    block_name: str
    lanes: int | None = None
    seeds: tuple[int, ...] | None = None  # one per variant in a batch run
    solver: str | None = None  # the fixed-step solver of the run (None outside a run)

    def rng(self, lane: int | None = None) -> np.random.Generator:
        """This block's own generator: depends only on the seed and block name."""
        seed = self.seed if lane is None or self.seeds is None else self.seeds[lane]
        return np.random.default_rng([seed, zlib.crc32(self.block_name.encode())])


def _resolve_log(schedule: Schedule, log: Sequence[str] | None) -> list[int]:
    if log is None:  # every output port of the diagram's blocks (not the input defaults)
        hidden = set(schedule.defaults)
        return [j for j in range(len(schedule.signal_names)) if j not in hidden]
    index = {n: i for i, n in enumerate(schedule.signal_names)}
    out = [j for b, blk in enumerate(schedule.blocks) if blk.is_sink
           for j in schedule.input_signals[b]]
    for name in log:
        if name not in index:
            raise DiagramError(f"cannot log '{name}': no such output port"
                               f"{did_you_mean(name, index)}")
        out.append(index[name])
    return list(dict.fromkeys(out))


class Simulator:
    """A diagram compiled for one solver and step, ready to run repeatedly.

    Simulators of one diagram share its blocks; each binds its own operations
    (scalar, or arrays of variants) before each of its runs, so they may run in
    turn, not at the same time (from threads).
    """

    @gc_paused
    def __init__(self, diagram: Diagram, dt: float, t_end: float, solver: str = "rk4",
                 log: Sequence[str] | None = None, log_every: int = 1,
                 lanes: int | None = None, backend: str = "python", max_abs: float = math.inf):
        from ..compile import python_loop as codegen  # here, not at the top: ``import blocks`` need not load it
        from ..compile.loop_spec import SOLVERS, VARIABLE_SOLVERS, LoopSpec
        if backend not in BACKENDS:
            raise DiagramError(f"unknown backend '{backend}'{did_you_mean(backend, BACKENDS)}")
        if solver in VARIABLE_SOLVERS:
            raise DiagramError(f"solver '{solver}' is variable-step, and this needs a fixed-step "
                               f"one ({', '.join(SOLVERS)}; batches, sweeps and optimisation "
                               "run with them): set simulation.solver, e.g. --set "
                               "simulation.solver=rk4 (a single variable-step run is "
                               "blocks.core.run.variable_step.VariableStepSimulator)")
        if solver not in SOLVERS:
            raise DiagramError(f"unknown solver '{solver}'"
                               f"{did_you_mean(solver, (*SOLVERS, *VARIABLE_SOLVERS))}")
        n = time_grid(dt, t_end, log_every)
        self.diagram, self.dt, self.t_end, self.n_steps = diagram, dt, t_end, n
        self.solver, self.log_every, self.lanes = solver, log_every, lanes
        self._log_request = log  # for rebuild()
        self.backend = backend
        if not max_abs > 0:
            raise DiagramError(f"max_abs must be > 0 (inf: no bound), got {max_abs}")
        self.max_abs = max_abs  # a single run stops when a state grows past it (diagrams:
        # simulation.max_abs, default failures.MAX_ABS)
        self.c_timing: dict = {}
        self._c_prepared = None
        self.c_python_only: dict[str, str] = {}  # C backend: blocks called back, and why
        self.schedule = schedule = diagram.compile()
        for blk in schedule.blocks:
            if blk.needs_events:  # see blocks.core.run.variable_step
                raise DiagramError(f"block '{blk.name}' ({blk.type_name}) needs events: use a "
                                   f"variable-step solver (solver: rk45), not {solver}",
                                   diagram.block_locs.get(blk.name))
        self.ratios = {b: steps_per_period(blk.discrete.period, dt, f"block '{blk.name}'",
                                           diagram.block_locs.get(blk.name))
                       for b, blk in enumerate(schedule.blocks) if blk.is_discrete}
        self.log_signals = _resolve_log(schedule, log)
        self.ops = _ops.ARRAY if lanes is not None else _ops.SCALAR
        self._bind_ops()
        # a single run is rewritten, and checks finiteness once per chunk, if a failed
        # chunk can be re-run as written (whose lines name the block that raised)
        rerun = all(getattr(b, "rerunnable", True) for b in schedule.blocks)
        chunks = lanes is None and rerun
        lean = lanes is not None and backend == "python"
        self.spec = LoopSpec(schedule, SOLVERS[solver], dt, self.ratios,
                             log_signals=tuple(self.log_signals), log_every=log_every,
                             last_step=n, lanes=lanes)
        fast = replace(self.spec, check_chunks=chunks or (lean and rerun),
                       optimize=chunks or lean, trace_discrete=lean)
        self.generated = codegen.generate(fast)
        self._traced = self.generated.traced  # batch: fingerprints of the blocks traced
        self._bad_first: np.ndarray | None = None
        self._fast = codegen.build(self.generated, schedule, self.ops, self._chk, self._bad)
        self._steps = None  # the loop checked at every step (built when a chunk fails)
        if chunks:
            self._fast = self._chunk_checked(self._fast)
        elif lean and rerun:
            self._fast = self._lanes_checked(self._fast)

    def set_parameters(self, values) -> dict[str, list[str]]:
        """Change block parameters (``{"BLOCK.PARAM": value}`` or ``--set`` texts) for the
        next runs, as a load with ``--set`` would: :mod:`blocks.core.run.parameter_updates`."""
        from .parameter_updates import set_parameters
        return set_parameters(self, values)

    def rebuild(self) -> None:
        """Build the schedule and loops again from the diagram's (changed) blocks."""
        Simulator.__init__(self, self.diagram, self.dt, self.t_end, self.solver,
                           self._log_request, self.log_every, lanes=self.lanes,
                           backend=self.backend, max_abs=self.max_abs)

    # -- failure handling --------------------------------------------------
    def _chk(self, k, t, b, what, values):
        check_values(self.schedule.blocks[b], k, t, what, values)

    def _bad(self, k, finite):
        newly = (~finite) & np.isnan(self._bad_first)
        self._bad_first[newly] = k * self.dt

    def _chunk_checked(self, fast):
        """``fast`` (checking a chunk's finiteness at its end), re-run checked at every
        step when the chunk fails: ``k_bad`` and the errors are those of a loop that
        stops at the first step with a NaN or inf."""
        def run_chunk(k0, k1, X, D, L, append):
            try:
                k_bad, *end = fast(k0, k1, X, D, L, append)
            except Exception:  # it ran on past a NaN, maybe into an error
                k_bad, *_ = self._stepwise()(k0, k1, X, D, L, _discard)
                if k_bad < 0:
                    raise
                return k_bad, X, D, L
            if k_bad >= 0:  # some step of the chunk: find it
                k_bad, *_ = self._stepwise()(k0, k1, X, D, L, _discard)
            # k_bad < 0 now: the states turned at the chunk's end, the next chunk's first step
            return (k_bad, *end)
        return run_chunk

    def _lanes_checked(self, fast):
        """``fast`` (a batch checking its states at the chunk's end), re-run checked at
        every step when a variant not yet known to have diverged did in the chunk:
        ``Result.diverged`` is that of a loop checking every step."""
        def run_chunk(k0, k1, X, D, L, append):
            rows: list = []
            if self._bad_first is None:
                self._bad_first = np.full(self.lanes, np.nan)
            known = self._bad_first.copy()  # the held outputs' checks may mark variants
            k_bad, *end = fast(k0, k1, X, D, L, rows.append)
            if k_bad >= 0:
                total = end[0][0]
                for x in end[0][1:]:  # the sum the loop tested
                    total = total + x
                if np.any(~np.isfinite(total) & np.isnan(known)):
                    self._bad_first[:] = known
                    return self._stepwise()(k0, k1, X, D, L, append)
            for row in rows:
                append(row)
            return (-1, *end)
        return run_chunk

    def _stepwise(self):
        """The loop checked at every step, built on first use: a batch's plain lane loop,
        or a single run's loop not rewritten by the passes (an exception's line then
        names its block)."""
        if self._steps is None:
            from ..compile import python_loop as codegen
            # a batch's lane loop is rewritten (its rows name no block), a single run's not
            spec = replace(self.spec, optimize=self.lanes is not None)
            src = codegen.generate(spec)
            self._steps = codegen.build(src, self.schedule, self.ops, self._chk, self._bad)
        return self._steps

    # -- running -----------------------------------------------------------
    def _bind_ops(self) -> None:
        """Make the blocks compute with this simulator's operations (scalar or arrays of
        variants): another simulator of the same diagram may have bound its own since."""
        for block in self.schedule.blocks:
            if block.ops is not self.ops:
                block.bind_ops(self.ops)

    def _initial(self, seed: int, seeds):
        self._bind_ops()  # every run starts here
        sched = self.schedule
        for block in sched.blocks:
            initialize_block(block, RunContext(self.dt, self.t_end, seed, block.name, self.lanes,
                                               seeds, self.solver), self.diagram)
        X, D, L = [], [], []
        for block in sched.blocks:
            X.extend(self._lane(v) for v in block.continuous.initial)
            if block.is_discrete:
                D.append(tuple(self._lane(v) for v in block.discrete.initial))
                L.extend(self._lane(0.0) for _ in block.outputs)
        if self._traced:
            self._untraced_if_changed()
        return tuple(X), tuple(D), tuple(L)

    def _untraced_if_changed(self) -> None:
        """The batch loop without traced blocks if ``initialize`` changed one of them."""
        from ..compile import python_loop as codegen, batch_trace as lanetrace  # batch runs only
        blocks = self.schedule.blocks
        if all(lanetrace.fingerprint(blocks[b]) == fp for b, fp in self._traced.items()):
            return
        self._traced = {}
        self.generated = codegen.generate(self.spec)
        self._fast = codegen.build(self.generated, self.schedule, self.ops, self._chk, self._bad)

    def _lane(self, value):
        if self.lanes is None:
            return float(value)
        return np.array(np.broadcast_to(np.asarray(value, dtype=float), (self.lanes,)))

    def run(self, seed: int = 0, seeds: Sequence[int] | None = None,
            progress: Callable[[float], None] | None = None, stream=None) -> Result:
        """Run from t = 0 to t_end; ``progress`` gets the fraction done.

        ``stream``: a path; the log is written there chunk by chunk as an NPZ
        (``t`` and one array per signal, as :func:`numpy.savez`) and the result's
        arrays are read-only memory maps of it (see :mod:`blocks.core.run.log_buffers`).
        """
        with self._user_errors():
            return self._run(seed, seeds, progress, stream)

    @contextmanager
    def _user_errors(self):
        """An exception raised by a user block is a failed run naming it (no traceback)."""
        try:
            yield
        except (SimulationError, KeyboardInterrupt):
            raise
        except (Exception, SystemExit) as exc:  # SystemExit: a user block's sys.exit()
            failure = run_failure(exc, self.schedule, self.lanes)
            if failure is None:
                raise
            raise failure from None

    @property
    def log_names(self) -> list[str]:
        """The logged signals' names, in logging order."""
        return [self.schedule.signal_names[j] for j in self.log_signals]

    def _log(self, stream):
        from . import log_buffers as logbuf
        samples = self.n_steps // self.log_every + 1
        if stream is None:
            return logbuf.MemoryLog(self.log_names, samples, self.lanes)
        return logbuf.StreamLog(self.log_names, samples, self.lanes, stream)

    def _run(self, seed, seeds, progress, stream=None) -> Result:
        from . import log_buffers as logbuf
        X, D, L = self._initial(seed, seeds)
        if self.backend == "c":
            return self._run_c(X, D, L, seed, seeds, progress, stream)
        rows: list = []  # one chunk's logged rows, copied into the log after the chunk
        if self.lanes is not None:
            self._bad_first = np.full(self.lanes, np.nan)
        last = self.n_steps
        step = logbuf.chunk_steps(CHUNK, len(self.log_signals), self.lanes, self.log_every)
        k = 0
        with logbuf.opened(self._log(stream)) as log, np.errstate(all="ignore"):
            while k <= last:
                k1 = min(k + step, last + 1)
                start = (X, D, L, 0)
                try:
                    k_bad, X, D, L = self._fast(k, k1, X, D, L, rows.append)
                    if k_bad >= 0:
                        self._diagnose(start, k, k1, k_bad)
                    if self.lanes is None and beyond(self.max_abs, X):
                        self._past_bound(start[:3], X, k, k1)
                    log.add(rows)
                except (TypeError, ValueError):  # maybe a block gave something not a number
                    self._diagnose_types(start, k, k1)
                    raise
                rows.clear()
                k = k1
                check_interrupted()  # an interrupt some library swallowed
                if progress is not None:
                    progress(min(1.0, k / (last + 1)))
            t, signals = log.finish()
        result = Result(t, signals, self.solver, self.dt, seed, self._bad_first)
        if not log.finite:
            self._checked_log(result, seed, seeds, stream)
        return result

    def _checked_log(self, result, seed, seeds, stream) -> None:
        """:meth:`_check_log`; a streamed NPZ of a run that fails there is removed."""
        try:
            self._check_log(result, seed, seeds)
        except BaseException:
            if stream is not None:
                result.signals.clear()
                with suppress(FileNotFoundError):
                    os.unlink(stream)
            raise

    def _run_c(self, X, D, L, seed, seeds, progress, stream=None) -> Result:
        """The run on the C backend (see blocks.core.run.c_runtime); same results, same errors."""
        from . import c_runtime as cbackend, log_buffers as logbuf
        crun = cbackend.CRun(self, X, D, L, self._c_prepared)
        self._c_prepared = crun.prepared
        self.c_timing = crun.timing
        self.c_python_only = {self.schedule.blocks[b].name: why
                              for b, why in crun.gen.python_only.items()}
        single = self.lanes is None
        last = self.n_steps
        k = 0
        with np.errstate(all="ignore"):
            while k <= last:
                k1 = min(k + cbackend.CHUNK, last + 1)
                snap = crun.snapshot() if single else None
                try:
                    k_bad = crun.chunk(k, k1)
                except (TypeError, ValueError):  # a block called back gave something not a number
                    X, D, L = self._initial(seed, seeds)
                    self._diagnose_types((X, D, L, 0), 0, k1)
                    raise
                if k_bad >= 0:  # re-run the chunk in Python, checked, to name the culprit
                    self._diagnose((*crun.python_state(snap), 0), k, k1, k_bad)
                if single and beyond(self.max_abs, crun.X[0]):
                    self._past_bound(crun.python_state(snap), tuple(crun.X[0]), k, k1)
                k = k1
                check_interrupted()  # an interrupt some library swallowed
                if progress is not None:
                    progress(min(1.0, k / (last + 1)))
        names = self.log_names
        log = crun.log  # (t + signals, lanes, samples): each signal's series is contiguous
        t = log[0, 0]
        if single:
            signals = {n: log[i + 1, 0] for i, n in enumerate(names)}
            result = Result(t, signals, self.solver, self.dt, seed, None)
        else:
            signals = {n: log[i + 1] for i, n in enumerate(names)}
            bad = np.where(crun.KBAD >= 0, crun.KBAD * self.dt, np.nan)
            result = Result(t, signals, self.solver, self.dt, seed, bad)
        finite = bool(np.isfinite(log).all())
        if stream is not None:  # the C loop logs into memory; the NPZ is written after it
            with logbuf.opened(logbuf.StreamLog(names, len(t), self.lanes, stream)) as out:
                out.add_arrays(result.t, result.signals)
                result.t, result.signals = out.finish()
            del log
        if not finite:
            self._checked_log(result, seed, seeds, stream)
        return result

    def final_state(self, seed: int = 0) -> tuple:
        """The continuous states at t_end, without logging anything."""
        with self._user_errors():
            X, D, L = self._initial(seed, None)
            with np.errstate(all="ignore"):
                _, X, _, _ = self._fast(0, self.n_steps + 1, X, D, L, lambda row: None)
        return X

    def _check_log(self, result: Result, seed, seeds) -> None:
        """A NaN in a logged signal the states did not see also stops the run.

        In a batch run it marks the variant as diverged (its first bad logged
        time joins ``Result.diverged``) and the other variants go on.
        """
        if self.lanes is not None:
            for values in result.signals.values():
                bad = ~np.isfinite(values)
                if bad.any():
                    first = np.where(bad.any(axis=1), result.t[np.argmax(bad, axis=1)], np.nan)
                    result.diverged = np.fmin(result.diverged, first)
            return
        for name, values in result.signals.items():
            bad = ~np.isfinite(values)
            if bad.any():
                i = int(np.argmax(bad))
                k = int(round(result.t[i] / self.dt))
                X, D, L = self._initial(seed, seeds)
                # re-run from the start with checks: it names the first bad block
                self._diagnose((X, D, L, 0), 0, k + 1, k)
                raise Divergence(f"signal blew up: '{name}' is {show_bad(values[i])} at "
                                 f"t = {result.t[i]:.6g} s", *name.rsplit(".", 1), result.t[i])

    def _checked_loop(self, chk):
        """The loop with ``chk(k, t, block, what, values)`` after every block call."""
        from ..compile import python_loop as codegen
        src = codegen.generate(replace(self.spec, checked=True))
        return codegen.build(src, self.schedule, self.ops, chk, self._bad)

    def _diagnose(self, start, k0, k1, k_bad) -> None:
        """Re-run the failed chunk with a check after every block call."""
        X, D, L, _ = start
        if any(not getattr(b, "rerunnable", True) for b in self.schedule.blocks):
            self._raise_from_state(k_bad, X, L)
        _, X, _, L = self._checked_loop(self._chk)(k0, min(k1, k_bad + 1), X, D, L, [].append)
        self._raise_from_state(k_bad, X, L)

    def _diagnose_types(self, start, k0, k1) -> None:
        """Re-run a chunk that raised, the values of every block call checked for their type:
        a block that gave a string (say) is named with its port (else nothing is raised)."""
        if any(not getattr(b, "rerunnable", True) for b in self.schedule.blocks):
            return
        def chk(k, t, b, what, values):
            check_types(self.schedule.blocks[b], k, t, what, values, self.lanes)

        X, D, L, _ = start
        checked = self._checked_loop(chk)
        try:
            checked(k0, k1, X, D, L, _discard)
        except SimulationError:
            raise
        except Exception:  # the same error again, from a block's own code: reported as it is
            pass

    def _past_bound(self, start, end, k0, k1) -> None:
        """A state grew past ``max_abs`` in the chunk [k0, k1) (from ``start`` =
        (X, D, L) to the states ``end``): re-run it a step at a time to name the first step."""
        k, X = k1 - 1, end
        if all(getattr(b, "rerunnable", True) for b in self.schedule.blocks):
            k, X = first_beyond(self._fast, self.max_abs, k0, k1, start)
        raise_beyond(self.schedule, self.max_abs, (k + 1) * self.dt, k + 1, X)

    def _raise_from_state(self, k_bad, X, L=()):
        raise_from_state(self.schedule, k_bad * self.dt, k_bad, X, L)


resolve_log = _resolve_log  # the logged signals' indices (also for variable-step runs)


def _discard(row) -> None:
    pass


def initialize_block(block, ctx: RunContext, diagram) -> None:
    """``block.initialize(ctx)``; a mistake it finds without a place is put at the block's
    line of the diagram file."""
    try:
        block.initialize(ctx)
    except UserError as exc:
        if exc.loc is None:
            exc.loc = diagram.block_locs.get(block.name)
        raise


def simulate(diagram: Diagram, t_end: float, dt: float, solver: str = "rk4",
             log: Sequence[str] | None = None, log_every: int = 1, seed: int = 0,
             progress: Callable[[float], None] | None = None,
             backend: str = "python", stream=None) -> Result:
    """Simulate ``diagram`` from 0 to ``t_end`` with a fixed step ``dt``.

    Parameters
    ----------
    diagram : Diagram
    t_end, dt : float
        End time and base step in seconds; ``t_end`` must be a multiple of ``dt``.
    solver : {"rk4", "heun", "euler"}
        (variable-step ones: :class:`blocks.core.run.variable_step.VariableStepSimulator`)
    log : list of "block.port", optional
        Signals to log; all output ports by default.
    log_every : int
        Log every k-th step.
    seed : int
        Seed for every random block (each block draws from its own stream).
    backend : {"python", "c"}
        ``c`` compiles the loop to C (see docs/c-backend.md); same results.
    stream : path, optional
        Write the log to this NPZ chunk by chunk (memory stays bounded); the
        result's arrays are then read-only memory maps of it.

    Returns
    -------
    Result
    """
    sim = Simulator(diagram, dt, t_end, solver, log, log_every, backend=backend)
    return sim.run(seed=seed, progress=progress, stream=stream)

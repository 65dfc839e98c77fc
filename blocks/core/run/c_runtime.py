"""Run a :class:`~blocks.core.run.simulator.Simulator` on the C backend.

Per run: the blocks are initialized by the simulator (as on the Python
backend), the schedule is traced into C (:mod:`blocks.core.compile.c_loop`; a few ms),
the library is loaded from the cache or compiled (:mod:`blocks.core.compile.c_compiler`)
and called once per chunk of steps with the states, the log array and the
run-time tables (interpolation tables, pre-drawn noise) as numpy arrays.
Python-only blocks of a single run are called back from C.
"""
from __future__ import annotations

import ctypes
import time

import numpy as np

from ..compile import c_extern, c_loop as cgen, interp_buckets, run_params as cparams
from .parameter_updates import expression_methods

__all__ = ["CHUNK", "CALLBACK", "RunArgs", "CRun", "Prepared"]

CHUNK = 20000  # steps per call into C (progress is reported between calls)

_P = ctypes.POINTER(ctypes.c_double)
CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_int64, ctypes.c_int64, ctypes.c_double,
                            _P, _P, _P)


class RunArgs(ctypes.Structure):
    """``dv_args`` of :data:`blocks.core.compile.c_loop.RUN_TYPES`: what ``dv_run`` reads
    besides the steps (the arrays stay owned by the :class:`CRun`)."""
    _fields_ = [("lanes", ctypes.c_int64), ("X", ctypes.c_void_p), ("D", ctypes.c_void_p),
                ("Lh", ctypes.c_void_p), ("LOG", ctypes.c_void_p), ("rows", ctypes.c_int64),
                ("T", ctypes.c_void_p), ("TN", ctypes.c_void_p), ("LC", ctypes.c_void_p),
                ("KBAD", ctypes.c_void_p), ("cb", CALLBACK), ("U", ctypes.c_void_p),
                ("Y", ctypes.c_void_p), ("klast", ctypes.c_int64), ("P", ctypes.c_void_p),
                ("EXF", ctypes.c_void_p), ("EXC", ctypes.c_void_p)]


_ARGS = [ctypes.c_int64, ctypes.c_int64, ctypes.POINTER(RunArgs)]


def _ptr(a: np.ndarray):
    return a.ctypes.data_as(ctypes.c_void_p)


def _rows(values, lanes: int) -> np.ndarray:
    """Values (floats, or arrays of variants) as the columns of a (lanes, n) C array."""
    if lanes == 1 and all(type(v) is float for v in values):  # a single run: no broadcasting
        return np.array([values], dtype=float).reshape(1, len(values))
    if not values:
        return np.zeros((lanes, 0))
    return np.ascontiguousarray(np.stack([np.broadcast_to(np.asarray(v, dtype=float), (lanes,))
                                          for v in values], 1), dtype=float)


class CRun:
    """One run's compiled loop and its arrays (the simulator drives it chunk by chunk)."""

    def __init__(self, sim, X, D, L, previous: "Prepared | None" = None):
        self.sim = sim
        t0 = time.perf_counter()
        prep = previous if previous is not None and previous.still_valid(sim) else None
        if prep is None:
            prep = Prepared(sim)
        self.prepared = prep
        gen = prep.gen
        self.fn = prep.fn
        self.compiled = prep.compiled and prep is not previous
        self.timing = {"trace": prep.trace_time if prep is not previous else 0.0,
                       "compile_cpu": prep.compile_cpu if prep is not previous else 0.0,
                       "compile": prep.compile_time if prep is not previous else 0.0,
                       "compiled": self.compiled, "reused": prep is previous,
                       "prepare": time.perf_counter() - t0}
        self.gen = gen
        sched = sim.schedule
        lanes = sim.lanes or 1
        self.lanes = lanes
        blocks = sched.blocks
        discrete = [b for b in range(len(blocks)) if blocks[b].is_discrete]
        self.discrete = discrete
        # state arrays, one row per variant
        self.X = _rows(X, lanes)
        dcols = []
        self.pystate = {}
        for b, d in zip(discrete, D):
            if b in gen.python_only:
                self.pystate[b] = d
            else:
                dcols.extend(d)
        self.D = _rows(dcols, lanes)
        self.L = _rows(L, lanes)
        self.rows = sim.n_steps // sim.log_every + 1
        self.log = np.empty((gen.log_width, lanes, self.rows))  # every entry is written
        g = gen.graph
        self.tables = prep.current_tables(sim)
        for ix in gen.buckets:  # a lane kernel's bucket tables (compile.interp_buckets)
            self.tables.extend(prep.buckets(self.tables[ix]))
        self.T = (ctypes.c_void_p * max(1, len(self.tables)))(
            *[t.ctypes.data for t in self.tables])
        self.TN = np.array(g.table_rows or [0], dtype=np.int64)
        self.LC = np.ascontiguousarray(np.stack(g.lane_consts) if g.lane_consts
                                       else np.zeros((1, lanes)), dtype=float)
        self.KBAD = np.full(lanes, -1, dtype=np.int64)
        self.P = cparams.values_of(blocks, gen.run_params)  # this run's parameter values
        self.error = None
        self.cb = CALLBACK(self._callback)
        self.externs = [self._extern(blocks[b]) for b in gen.externs]  # their C updates
        n_ext = max(1, len(self.externs))
        self.EXF = (ctypes.c_void_p * (2 * n_ext))(*[f for e in self.externs
                                                     for f in (e.fn, e.output)])
        self.EXC = (ctypes.c_void_p * n_ext)(*[e.ctx for e in self.externs])
        self.args = RunArgs(lanes=lanes, X=_ptr(self.X), D=_ptr(self.D), Lh=_ptr(self.L),
                            LOG=_ptr(self.log), rows=self.rows,
                            T=ctypes.cast(self.T, ctypes.c_void_p), TN=_ptr(self.TN),
                            LC=_ptr(self.LC), KBAD=_ptr(self.KBAD), cb=self.cb,
                            klast=sim.n_steps, P=_ptr(self.P),
                            EXF=ctypes.cast(self.EXF, ctypes.c_void_p),
                            EXC=ctypes.cast(self.EXC, ctypes.c_void_p))

    @staticmethod
    def _extern(blk) -> c_extern.CExtern:
        ext = c_extern.extern_of(blk)
        if not isinstance(ext, c_extern.CExtern):  # it had one when the loop was traced
            raise RuntimeError(f"block '{blk.name}' no longer offers its C update ({ext})")
        return ext

    def _callback(self, b, kind, t, xp, up, outp):
        try:
            blk = self.sim.schedule.blocks[b]
            u = tuple(up[i] for i in range(len(blk.inputs)))
            if kind == 2:
                self.pystate[b] = blk.update(t, self.pystate[b], u)
                return 0
            x = (self.pystate[b] if blk.is_discrete
                 else tuple(xp[i] for i in range(len(blk.continuous.names))))
            out = blk.output(t, x, u) if kind == 0 else blk.derivatives(t, x, u)
            for i, v in enumerate(out):
                outp[i] = float(v)
            return 0
        except BaseException as exc:  # raised again in Python after C returns
            self.error = exc
            return 1

    def snapshot(self):
        return (self.X.copy(), self.D.copy(), self.L.copy(), dict(self.pystate))

    def python_state(self, snap):
        """A snapshot as the Python backend's (X, D, L) tuples (single runs)."""
        X, D, L, py = snap
        xs = tuple(float(v) for v in X[0])
        ds, pos = [], 0
        for b, n in ((b, len(self.sim.schedule.blocks[b].discrete.initial))
                     for b in self.discrete):
            if b in py:
                ds.append(py[b])
            else:
                ds.append(tuple(float(v) for v in D[0, pos:pos + n]))
                pos += n
        return xs, tuple(ds), tuple(float(v) for v in L[0])

    def chunk(self, k0: int, k1: int) -> int:
        k = self.fn(k0, k1, ctypes.byref(self.args))
        if k == -2:
            err, self.error = self.error, None
            raise err
        if k == -3:
            raise MemoryError("the C loop could not allocate its work array")
        if k == -4:  # a block's own C update failed: it says how
            for ext in self.externs:
                err = ext.error()
                if err is not None:
                    raise err
            raise RuntimeError("a block's C update failed without saying why")
        return int(k)


class Prepared:
    """A traced and loaded schedule, reusable by later runs while the blocks are unchanged.

    Tracing happens after ``initialize``; a later run reuses the C when every
    block's attributes (numbers and strings by value, other objects by
    identity) are as they were, and re-reads the run-time tables that are
    block attributes (e.g. the noise block's pre-drawn sequence). The float
    attributes read from ``P`` (:mod:`blocks.core.compile.run_params`) may change:
    each run passes their current values.
    """

    def __init__(self, sim):
        from ..compile import c_compiler as ccompile
        t0 = time.perf_counter()
        self.gen = cgen.generate(sim.spec, run_params=True)
        t1 = time.perf_counter()
        lib, self.compiled = ccompile.load(self.gen.source)
        self.compile_cpu = ccompile.last_compile_cpu if self.compiled else 0.0
        self.fn = lib.dv_run
        self.fn.restype = ctypes.c_int64
        self.fn.argtypes = _ARGS
        self.trace_time, self.compile_time = t1 - t0, time.perf_counter() - t1
        blocks = sim.schedule.blocks
        self.paths: dict[int, tuple[int, str]] = {}
        for i, obj in enumerate(self.gen.graph.table_objects):
            for b, blk in enumerate(blocks):
                attr = next((k for k, v in vars(blk).items() if v is obj), None)
                if attr is not None:
                    self.paths[i] = (b, attr)
                    break
        self.fingerprint = self._fingerprint(sim)
        self._buckets: dict[bytes, tuple] = {}

    def buckets(self, xp: np.ndarray) -> tuple:
        """The bucket tables of ``xp`` (:func:`.interp_buckets.build`), kept for later runs."""
        key = xp.tobytes()
        if key not in self._buckets:
            if len(self._buckets) >= 8:
                self._buckets.clear()
            self._buckets[key] = interp_buckets.build(xp)
        return self._buckets[key]

    def _fingerprint(self, sim):
        refreshed = set(self.paths.values())
        run_time = {p for p in self.gen.run_params if p[1] is not None}  # read from P: type only
        items = []
        externs = set(self.gen.externs)
        for b, blk in enumerate(sim.schedule.blocks):
            if b in externs:  # its C is one call: only its sizes matter (it is asked again)
                items.append((b, len(blk.inputs), len(blk.outputs), blk.is_discrete,
                              len(blk.discrete.initial if blk.is_discrete
                                  else blk.continuous.names)))
                continue
            # the trace reads the expressions (and a callback looks its method up when called)
            built = expression_methods(blk)
            for k, v in vars(blk).items():
                if k in built:
                    continue
                if (b, k) in run_time:
                    items.append((b, k, cparams.is_tunable(v)))
                elif (b, k) in refreshed:
                    items.append((b, k, np.shape(v)))
                elif v is None or isinstance(v, (bool, int, float, str)):
                    items.append((b, k, v))
                elif isinstance(v, np.ndarray) and v.size <= 256:
                    items.append((b, k, v.dtype.str, v.shape, v.tobytes()))
                else:
                    items.append((b, k, id(v)))
        return tuple(items)

    def still_valid(self, sim) -> bool:
        blocks = sim.schedule.blocks
        return (self._fingerprint(sim) == self.fingerprint
                and all(isinstance(c_extern.extern_of(blocks[b]), c_extern.CExtern)
                        for b in self.gen.externs))  # e.g. DIVESIM_FMU_C=0 set since

    def current_tables(self, sim) -> list[np.ndarray]:
        out = []
        blocks = sim.schedule.blocks
        for i, t in enumerate(self.gen.graph.tables):
            if i in self.paths:
                b, attr = self.paths[i]
                t = np.asarray(getattr(blocks[b], attr), dtype=float).ravel()
            out.append(np.ascontiguousarray(t, dtype=float))
        return out


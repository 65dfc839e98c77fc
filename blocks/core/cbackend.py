"""Run a :class:`~blocks.core.simulate.Simulator` on the C backend.

Per run: the blocks are initialized by the simulator (as on the Python
backend), the schedule is traced into C (:mod:`blocks.core.cgen`; a few ms),
the library is loaded from the cache or compiled (:mod:`blocks.core.ccompile`)
and called once per chunk of steps with the states, the log array and the
run-time tables (interpolation tables, pre-drawn noise) as numpy arrays.
Python-only blocks of a single run are called back from C.
"""
from __future__ import annotations

import ctypes
import time

import numpy as np

from . import cgen

CHUNK = 20000  # steps per call into C (progress is reported between calls)

_P = ctypes.POINTER(ctypes.c_double)
CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_int64, ctypes.c_int64, ctypes.c_double,
                            _P, _P, _P)
_ARGS = [ctypes.c_int64, ctypes.c_int64, ctypes.c_int64, ctypes.c_void_p, ctypes.c_void_p,
         ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p, ctypes.c_void_p,
         ctypes.c_void_p, ctypes.c_void_p, CALLBACK]


def _ptr(a: np.ndarray):
    return a.ctypes.data_as(ctypes.c_void_p)


class CRun:
    """One run's compiled loop and its arrays (the simulator drives it chunk by chunk)."""

    def __init__(self, sim, X, D, L):
        from .ccompile import load
        self.sim = sim
        sched = sim.schedule
        tab = cgen_solver(sim.solver)
        t0 = time.perf_counter()
        gen = cgen.generate(sched, tab, sim.dt, sim.ratios, sim.log_signals, sim.log_every,
                            sim.n_steps, sim.lanes)
        t1 = time.perf_counter()
        self.lib, self.compiled = load(gen.source)
        self.fn = self.lib.dv_run
        self.fn.restype = ctypes.c_int64
        self.fn.argtypes = _ARGS
        t2 = time.perf_counter()
        self.timing = {"trace": t1 - t0, "compile": t2 - t1, "compiled": self.compiled}
        self.gen = gen
        lanes = sim.lanes or 1
        self.lanes = lanes
        blocks = sched.blocks
        discrete = [b for b in range(len(blocks)) if blocks[b].is_discrete]
        self.discrete = discrete
        # state arrays, one row per variant
        self.X = np.ascontiguousarray(np.stack([np.broadcast_to(v, (lanes,)) for v in X], 1)
                                      if X else np.zeros((lanes, 0)), dtype=float)
        dcols = []
        self.pystate = {}
        for b, d in zip(discrete, D):
            if b in gen.python_only:
                self.pystate[b] = d
            else:
                dcols.extend(np.broadcast_to(np.asarray(v, dtype=float), (lanes,)) for v in d)
        self.D = np.ascontiguousarray(np.stack(dcols, 1) if dcols else np.zeros((lanes, 0)),
                                      dtype=float)
        self.L = np.ascontiguousarray(np.stack([np.broadcast_to(v, (lanes,)) for v in L], 1)
                                      if L else np.zeros((lanes, 0)), dtype=float)
        self.rows = sim.n_steps // sim.log_every + 1
        self.log = np.zeros((lanes, self.rows, gen.log_width))
        g = gen.graph
        self.tables = [np.ascontiguousarray(t, dtype=float) for t in g.tables]
        self.T = (ctypes.c_void_p * max(1, len(self.tables)))(
            *[t.ctypes.data for t in self.tables])
        self.TN = np.array(g.table_rows or [0], dtype=np.int64)
        self.LC = np.ascontiguousarray(np.stack(g.lane_consts) if g.lane_consts
                                       else np.zeros((1, lanes)), dtype=float)
        self.KBAD = np.full(lanes, -1, dtype=np.int64)
        self.error = None
        self.cb = CALLBACK(self._callback)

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
        k = self.fn(k0, k1, self.lanes, _ptr(self.X), _ptr(self.D), _ptr(self.L),
                    _ptr(self.log), self.rows, ctypes.cast(self.T, ctypes.c_void_p),
                    _ptr(self.TN), _ptr(self.LC), _ptr(self.KBAD), self.cb)
        if k == -2:
            err, self.error = self.error, None
            raise err
        return int(k)


def cgen_solver(name):
    from .codegen import SOLVERS
    return SOLVERS[name]

"""The ``fmu`` block's FMI calls as C, for the C backend.

On the C backend the generated loop calls a block's own C functions where
it has them (:mod:`blocks.core.compile.c_extern`). For an FMU they are in
:data:`SOURCE`:

* Co-Simulation, ``dv_fmu_cs_update``: per sample hit and variant, set the
  inputs (only when they changed, as the Python path does), call
  ``doStep(t, step)`` and read the outputs into the block's discrete state,
  through the FMU's own ``fmi2SetReal``/``fmi2DoStep``/``fmi2GetReal``
  (FMI 3.0: ``fmi3SetFloat64``/``fmi3DoStep``/``fmi3GetFloat64``).
* Model Exchange, ``dv_fmu_me_output`` and ``dv_fmu_me_derivatives``: set
  time, states and inputs where they changed, read the outputs or the
  derivatives, and call ``completedIntegratorStep`` at the first output
  call after the solver's last stage, as ``FmuBlock`` does in Python.

Python keeps everything else: it loads the binary (fmpy), instantiates one
instance per variant, sets the start values and initializes them in
``FmuBlock.initialize`` exactly as on the Python backend, then passes the
instances' pointers and the C functions' addresses to the loop in a
context structure; the block frees them as before. So the two backends
call the FMU with the same values in the same order and give the same bits.

Only FMUs whose ports are all Real (FMI 3.0: Float64) are driven from C,
and in Model Exchange only those without time or state events; the others,
and any FMU when ``DIVESIM_FMU_C=0``, are called back in Python (the C
backend says so once). A step event asked for at ``completedIntegratorStep``
is an error naming ``DIVESIM_FMU_C=0``.
"""
from __future__ import annotations

import ctypes
import os

__all__ = ["SOURCE", "cs_extern"]

SOURCE = r"""/* divesim: an FMU's Co-Simulation step driven from the C backend's loop */
#include <stdint.h>
#include <stddef.h>
#include <stdbool.h>

typedef int (*set2_t)(void *, const uint32_t *, size_t, const double *);
typedef int (*get2_t)(void *, const uint32_t *, size_t, double *);
typedef int (*step2_t)(void *, double, double, int);
typedef int (*set3_t)(void *, const uint32_t *, size_t, const double *, size_t);
typedef int (*get3_t)(void *, const uint32_t *, size_t, double *, size_t);
typedef int (*step3_t)(void *, double, double, bool, bool *, bool *, bool *, double *);
typedef void (*any_t)(void);

typedef struct {
  int64_t v3, n_in, n_out;
  any_t set, get, step;
  void *const *comp;                 /* one instance per variant */
  const uint32_t *vr_in, *vr_out;
  double h;
  double *u_last;                    /* n_in per variant: the inputs last set */
  int64_t *fresh;                    /* per variant: set the inputs at the next step */
  int64_t bad_lane, bad_what, bad_status;  /* what: 1 set, 2 doStep, 3 terminate, 4 get */
  double bad_t;
  const double *u_py; double *y_py;  /* the inputs and outputs of dv_fmu_cs_py */
} dv_fmu_cs;

static int dv_fail(dv_fmu_cs *c, int64_t lane, int64_t what, int status, double t) {
  c->bad_lane = lane; c->bad_what = what; c->bad_status = status; c->bad_t = t;
  c->fresh[lane] = 1;
  return 1;
}

int dv_fmu_cs_update(void *ctx, int64_t lane, double t, const double *x, const double *u,
                     double *y) {
  dv_fmu_cs *c = (dv_fmu_cs *)ctx;
  (void)x;
  void *comp = c->comp[lane];
  const size_t ni = (size_t)c->n_in, no = (size_t)c->n_out;
  int s;
  if (ni) {
    double *last = c->u_last + (size_t)lane * ni;
    int changed = c->fresh[lane] != 0;
    for (size_t i = 0; i < ni && !changed; i++) changed = u[i] != last[i];
    if (changed) {
      s = c->v3 ? ((set3_t)c->set)(comp, c->vr_in, ni, u, ni)
                : ((set2_t)c->set)(comp, c->vr_in, ni, u);
      if (s > 1) return dv_fail(c, lane, 1, s, t);
      for (size_t i = 0; i < ni; i++) last[i] = u[i];
      c->fresh[lane] = 0;
    }
  }
  if (c->v3) {
    bool event = false, stop = false, early = false;
    double reached = t;
    s = ((step3_t)c->step)(comp, t, c->h, true, &event, &stop, &early, &reached);
    if (s > 1) return dv_fail(c, lane, 2, s, t);
    if (stop) return dv_fail(c, lane, 3, s, t);
    s = ((get3_t)c->get)(comp, c->vr_out, no, y, no);
  } else {
    s = ((step2_t)c->step)(comp, t, c->h, 1);
    if (s > 1) return dv_fail(c, lane, 2, s, t);
    s = ((get2_t)c->get)(comp, c->vr_out, no, y);
  }
  if (s > 1) return dv_fail(c, lane, 4, s, t);
  return 0;
}

/* ------------------------------------------------------------ Model Exchange */
typedef int (*time_t2)(void *, double);
typedef int (*states_t)(void *, const double *, size_t);
typedef int (*deriv_t)(void *, double *, size_t);
typedef int (*done2_t)(void *, int, int *, int *);
typedef int (*done3_t)(void *, bool, bool *, bool *);

typedef struct {
  int64_t v3, n_in, n_out, n_x, n_stages;
  any_t set, get, set_time, set_x, get_dx, done;
  void *const *comp;
  const uint32_t *vr_in, *vr_out;
  double *last;                      /* per variant: t, x[n_x], u[n_in] last set */
  int64_t *fresh;                    /* per variant: 1 time and states, 2 inputs not set yet */
  int64_t *calls;                    /* per variant: derivative calls since the last step */
  int64_t bad_lane, bad_what, bad_status;  /* what: 1 set inputs, 4 get outputs, 5 setTime, */
  double bad_t;                      /* 6 setContinuousStates, 7 derivatives, 8 completed, */
} dv_fmu_me;                         /* 9 terminate, 10 a step event */

static int dv_me_fail(dv_fmu_me *c, int64_t lane, int64_t what, int status, double t) {
  c->bad_lane = lane; c->bad_what = what; c->bad_status = status; c->bad_t = t;
  c->fresh[lane] = 3;
  return 1;
}

/* time, states and inputs (u NULL: not known here) into the FMU, each only if it changed */
static int dv_me_set(dv_fmu_me *c, int64_t lane, double t, const double *x, const double *u) {
  void *comp = c->comp[lane];
  const size_t nx = (size_t)c->n_x, ni = (size_t)c->n_in;
  double *last = c->last + (size_t)lane * (1 + nx + ni);
  const int64_t fresh = c->fresh[lane];
  int s, changed;
  if ((fresh & 1) || t != last[0]) {
    s = ((time_t2)c->set_time)(comp, t);
    if (s > 1) return dv_me_fail(c, lane, 5, s, t);
    last[0] = t;
  }
  changed = (fresh & 1) != 0;
  for (size_t i = 0; i < nx && !changed; i++) changed = x[i] != last[1 + i];
  if (changed) {
    s = ((states_t)c->set_x)(comp, x, nx);
    if (s > 1) return dv_me_fail(c, lane, 6, s, t);
    for (size_t i = 0; i < nx; i++) last[1 + i] = x[i];
  }
  c->fresh[lane] = fresh & 2;
  if (u && ni) {
    changed = (fresh & 2) != 0;
    for (size_t i = 0; i < ni && !changed; i++) changed = u[i] != last[1 + nx + i];
    if (changed) {
      s = c->v3 ? ((set3_t)c->set)(comp, c->vr_in, ni, u, ni)
                : ((set2_t)c->set)(comp, c->vr_in, ni, u);
      if (s > 1) return dv_me_fail(c, lane, 1, s, t);
      for (size_t i = 0; i < ni; i++) last[1 + nx + i] = u[i];
    }
    c->fresh[lane] = 0;
  }
  return 0;
}

int dv_fmu_me_output(void *ctx, int64_t lane, double t, const double *x, const double *u,
                     double *y) {
  dv_fmu_me *c = (dv_fmu_me *)ctx;
  void *comp = c->comp[lane];
  const size_t no = (size_t)c->n_out;
  int s;
  if (dv_me_set(c, lane, t, x, u)) return 1;
  if (c->calls[lane] >= c->n_stages) {  /* the first output after the last stage: a step */
    c->calls[lane] = 0;
    int enter, stop;
    if (c->v3) {
      bool e = false, st = false;
      s = ((done3_t)c->done)(comp, true, &e, &st);
      enter = e; stop = st;
    } else {
      enter = 0; stop = 0;
      s = ((done2_t)c->done)(comp, 1, &enter, &stop);
    }
    if (s > 1) return dv_me_fail(c, lane, 8, s, t);
    if (stop) return dv_me_fail(c, lane, 9, s, t);
    if (enter) return dv_me_fail(c, lane, 10, s, t);
  }
  s = c->v3 ? ((get3_t)c->get)(comp, c->vr_out, no, y, no)
            : ((get2_t)c->get)(comp, c->vr_out, no, y);
  if (s > 1) return dv_me_fail(c, lane, 4, s, t);
  return 0;
}

int dv_fmu_me_derivatives(void *ctx, int64_t lane, double t, const double *x, const double *u,
                          double *dx) {
  dv_fmu_me *c = (dv_fmu_me *)ctx;
  if (dv_me_set(c, lane, t, x, u)) return 1;
  c->calls[lane]++;
  const int s = ((deriv_t)c->get_dx)(c->comp[lane], dx, (size_t)c->n_x);
  if (s > 1) return dv_me_fail(c, lane, 7, s, t);
  return 0;
}

/* the Python backend's single run: inputs and outputs in the context's buffers */
int dv_fmu_cs_py(void *ctx, double t) {
  dv_fmu_cs *c = (dv_fmu_cs *)ctx;
  return dv_fmu_cs_update(ctx, 0, t, (const double *)0, c->u_py, c->y_py);
}
"""


_LIB: list = []


class _Context(ctypes.Structure):
    """``dv_fmu_cs`` of :data:`SOURCE`."""
    _fields_ = [("v3", ctypes.c_int64), ("n_in", ctypes.c_int64), ("n_out", ctypes.c_int64),
                ("set", ctypes.c_void_p), ("get", ctypes.c_void_p), ("step", ctypes.c_void_p),
                ("comp", ctypes.c_void_p), ("vr_in", ctypes.c_void_p),
                ("vr_out", ctypes.c_void_p), ("h", ctypes.c_double),
                ("u_last", ctypes.c_void_p), ("fresh", ctypes.c_void_p),
                ("bad_lane", ctypes.c_int64), ("bad_what", ctypes.c_int64),
                ("bad_status", ctypes.c_int64), ("bad_t", ctypes.c_double),
                ("u_py", ctypes.c_void_p), ("y_py", ctypes.c_void_p)]


class _MeContext(ctypes.Structure):
    """``dv_fmu_me`` of :data:`SOURCE`."""
    _fields_ = [(n, ctypes.c_int64) for n in ("v3", "n_in", "n_out", "n_x", "n_stages")] + [
        (n, ctypes.c_void_p) for n in ("set", "get", "set_time", "set_x", "get_dx", "done",
                                       "comp", "vr_in", "vr_out", "last", "fresh", "calls")] + [
        ("bad_lane", ctypes.c_int64), ("bad_what", ctypes.c_int64),
        ("bad_status", ctypes.c_int64), ("bad_t", ctypes.c_double)]


def _why_not(block) -> str | None:
    """Why ``block`` cannot run its FMU calls from C (None: it can)."""
    if os.environ.get("DIVESIM_FMU_C", "1") == "0":
        return "DIVESIM_FMU_C=0 asks for the Python callback"
    if block._interface != "co-simulation":
        me = "a Model Exchange FMU with "
        if block._md.numberOfEventIndicators:
            return me + "state events: they are handled in Python"
        if any(t is not None for t in block._next_event):
            return me + "time events: they are handled in Python"
        if getattr(block, "_n_stages", None) is None:
            return me + "no solver given to initialize"
    for ch in block._in_channels + block._out_channels:
        if ch.kind != "real" or ch.ctype is not ctypes.c_double:
            return (f"its {ch.suffix} ports are passed by Python; only Real (Float64) ports "
                    "are passed from C")
    if len(block._in_channels) > 1 or len(block._out_channels) != 1:
        return "its ports are not one Real channel each way"
    return None


def cs_extern(block):
    """The block's :class:`~blocks.core.compile.c_extern.CExtern` for the instances of its
    last ``initialize``, or why it has none (a string)."""
    from blocks.core.compile import c_compiler
    from blocks.core.compile.c_extern import CExtern

    why = _why_not(block)
    if why is not None:
        return why
    hot = block._hot
    cached = getattr(block, "_c_driver", None)
    if cached is not None and cached[0] is hot:
        return cached[1]
    if not _LIB:  # compiled once per machine (divesim's C cache), loaded once per process
        _LIB.append(c_compiler.load(SOURCE)[0])
    lib = _LIB[0]
    if block._interface != "co-simulation":
        ext = _me_extern(block, lib)
        block._c_driver = (hot, ext)
        return ext
    fn = ctypes.cast(lib.dv_fmu_cs_update, ctypes.c_void_p).value
    lanes = len(hot)
    dll = hot[0].fmu.dll
    pre, kind = ("fmi3", "Float64") if block._v3 else ("fmi2", "Real")
    address = [ctypes.cast(getattr(dll, f"{pre}{what}"), ctypes.c_void_p).value
               for what in (f"Set{kind}", f"Get{kind}", "DoStep")]
    comps = (ctypes.c_void_p * lanes)(*[inst.comp for inst in hot])
    n_in = block._n_in
    vr_in = block._in_channels[0].vrs if n_in else (ctypes.c_uint32 * 1)()
    vr_out = block._out_channels[0].vrs
    u_last = (ctypes.c_double * max(1, lanes * n_in))()
    fresh = (ctypes.c_int64 * lanes)(*([1] * lanes))
    ctx = _Context(v3=int(block._v3), n_in=n_in, n_out=block._n_out, set=address[0],
                   get=address[1], step=address[2], comp=ctypes.addressof(comps),
                   vr_in=ctypes.addressof(vr_in), vr_out=ctypes.addressof(vr_out),
                   h=block._H, u_last=ctypes.addressof(u_last), fresh=ctypes.addressof(fresh),
                   bad_lane=-1)

    def error():
        if ctx.bad_lane < 0:
            return None
        pre = "fmi3" if block._v3 else "fmi2"
        what = {1: f"{pre}Set{kind}", 2: "doStep",
                3: "doStep (the FMU asked to terminate)", 4: f"{pre}Get{kind}"}[ctx.bad_what]
        lane = None if lanes == 1 else int(ctx.bad_lane)
        t = ctx.bad_t
        ctx.bad_lane = -1
        return block._step_error(t, what, lane)

    ext = CExtern(fn, ctypes.addressof(ctx), error, keep=(lib, ctx, comps, vr_in, u_last, fresh))
    block._c_driver = (hot, ext)
    return ext


def python_step(block):
    """The Python backend's Co-Simulation update of a single run in one ctypes call.

    ``step(t, u) -> outputs`` does what ``FmuBlock.update`` does (inputs set
    when changed, ``doStep``, outputs read, the same errors) through
    ``dv_fmu_cs_update``: one foreign call per step instead of two or three
    through fmpy's functions, the same FMU calls with the same values. None
    where the C update does not apply (see :func:`cs_extern`) or no C
    compiler is found: the block then calls the FMU through fmpy's functions.
    """
    if len(block._hot) != 1 or block._interface != "co-simulation":
        return None
    try:
        ext = cs_extern(block)
    except Exception:  # no C compiler (or it failed): the ctypes path does the same
        return None
    if isinstance(ext, str):
        return None
    import struct
    fn = _LIB[0].dv_fmu_cs_py
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_void_p, ctypes.c_double]
    n_in, n_out = block._n_in, block._n_out
    u_buf = (ctypes.c_double * max(1, n_in))()
    y_buf = (ctypes.c_double * n_out)()
    context = ext.keep[1]
    context.u_py, context.y_py = ctypes.addressof(u_buf), ctypes.addressof(y_buf)
    ctx = ext.ctx
    pack = struct.Struct(f"{n_in}d").pack_into
    unpack = struct.Struct(f"{n_out}d").unpack_from
    last = [None]

    def step(t, u):
        if n_in and u != last[0]:  # the C compares again (as the Python path does, once)
            pack(u_buf, 0, *u)
            last[0] = u
        if fn(ctx, t):
            raise ext.error()
        return unpack(y_buf)

    step.buffers = (u_buf, y_buf)
    step.keep = ext  # the context lives as long as the function
    return step


def _me_extern(block, lib):
    """Model Exchange: the derivatives and output functions and their context."""
    from blocks.core.compile.c_extern import CExtern

    hot, v3 = block._hot, block._v3
    lanes, n_x, n_in = len(hot), block._n_states, block._n_in
    dll = hot[0].fmu.dll
    pre, kind = ("fmi3", "Float64") if v3 else ("fmi2", "Real")
    names = (f"Set{kind}", f"Get{kind}", "SetTime", "SetContinuousStates",
             "GetContinuousStateDerivatives" if v3 else "GetDerivatives",
             "CompletedIntegratorStep")
    address = [ctypes.cast(getattr(dll, pre + n), ctypes.c_void_p).value for n in names]
    comps = (ctypes.c_void_p * lanes)(*[inst.comp for inst in hot])
    vr_in = block._in_channels[0].vrs if n_in else (ctypes.c_uint32 * 1)()
    vr_out = block._out_channels[0].vrs
    last = (ctypes.c_double * (lanes * (1 + n_x + n_in)))()
    fresh = (ctypes.c_int64 * lanes)(*([3] * lanes))
    calls = (ctypes.c_int64 * lanes)()
    ctx = _MeContext(v3=int(v3), n_in=n_in, n_out=block._n_out, n_x=n_x,
                     n_stages=block._n_stages, comp=ctypes.addressof(comps),
                     vr_in=ctypes.addressof(vr_in), vr_out=ctypes.addressof(vr_out),
                     last=ctypes.addressof(last), fresh=ctypes.addressof(fresh),
                     calls=ctypes.addressof(calls), bad_lane=-1)
    for field, a in zip(("set", "get", "set_time", "set_x", "get_dx", "done"), address):
        setattr(ctx, field, a)

    def error():
        if ctx.bad_lane < 0:
            return None
        from blocks.core.errors import SimulationError
        lane = None if lanes == 1 else int(ctx.bad_lane)
        t, what = ctx.bad_t, int(ctx.bad_what)
        ctx.bad_lane = -1
        where = block._where if lane is None else f"{block._where}, variant {lane}"
        if what == 9:
            return SimulationError(f"{where}: the FMU asked to terminate the simulation at "
                                   f"t = {t:.6g} s{block._log.take()}")
        if what == 10:
            return SimulationError(
                f"{where}: at t = {t:.6g} s the FMU asked for an event "
                "(completedIntegratorStep), which the C backend's Model Exchange calls do not "
                "handle; set DIVESIM_FMU_C=0 to have the block called back in Python")
        name = {1: f"{pre}Set{kind}", 4: f"{pre}Get{kind}", 5: "setTime",
                6: "setContinuousStates", 7: "getDerivatives",
                8: "completedIntegratorStep"}[what]
        return block._step_error(t, name, lane)

    fn = ctypes.cast(lib.dv_fmu_me_derivatives, ctypes.c_void_p).value
    out = ctypes.cast(lib.dv_fmu_me_output, ctypes.c_void_p).value
    return CExtern(fn, ctypes.addressof(ctx), error, keep=(lib, ctx, comps, vr_in, last, fresh,
                                                             calls), output=out)

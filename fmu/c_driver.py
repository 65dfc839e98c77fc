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
  call after the solver's last stage, as ``FmuBlock`` does in Python. If it
  asks for an event, or the FMU's next time event is due, ``dv_me_event``
  runs the event iteration as ``FmuBlock._step_done`` does:
  ``enterEventMode``, ``newDiscreteStates`` (FMI 3.0:
  ``updateDiscreteStates``) until settled, ``enterContinuousTimeMode``; it
  keeps the next time event and sets time, states and inputs again at the
  next call.

Python keeps everything else: it loads the binary (fmpy), instantiates one
instance per variant, sets the start values and initializes them in
``FmuBlock.initialize`` exactly as on the Python backend, then passes the
instances' pointers, the C functions' addresses and the time events the
FMU announced at initialization to the loop in a context structure; the
block frees them as before. So the two backends call the FMU with the same
values in the same order and give the same bits, and a failure (a status
worse than warning, a request to terminate, an event that changes the
continuous states, which a fixed-step run cannot hand to its solver on
either backend) is the Python backend's error.

Only FMUs whose ports are all Real (FMI 3.0: Float64) are driven from C,
and in Model Exchange only those without state events (event indicators);
the others, and any FMU when ``DIVESIM_FMU_C=0``, are called back in Python
(the C backend says so once). The C source is ``fmu/c_driver.c``.
"""
from __future__ import annotations

import ctypes
import math
import os
from pathlib import Path

__all__ = ["SOURCE", "cs_extern"]

#: The C functions (fmu/c_driver.c), compiled once per machine into divesim's C cache.
SOURCE = (Path(__file__).resolve().parent / "c_driver.c").read_text()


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
                                       "enter", "update", "resume", "comp", "vr_in", "vr_out",
                                       "last", "fresh", "calls", "next")] + [
        ("due", ctypes.c_double), ("bad_lane", ctypes.c_int64), ("bad_what", ctypes.c_int64),
        ("bad_status", ctypes.c_int64), ("bad_t", ctypes.c_double)]


def _why_not(block) -> str | None:
    """Why ``block`` cannot run its FMU calls from C (None: it can)."""
    if os.environ.get("DIVESIM_FMU_C", "1") == "0":
        return "DIVESIM_FMU_C=0 asks for the Python callback"
    if block._interface != "co-simulation":
        me = "a Model Exchange FMU with "
        if block._md.numberOfEventIndicators:
            return me + "state events: they are handled in Python"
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
             "CompletedIntegratorStep", "EnterEventMode",
             "UpdateDiscreteStates" if v3 else "NewDiscreteStates", "EnterContinuousTimeMode")
    address = [ctypes.cast(getattr(dll, pre + n), ctypes.c_void_p).value for n in names]
    comps = (ctypes.c_void_p * lanes)(*[inst.comp for inst in hot])
    vr_in = block._in_channels[0].vrs if n_in else (ctypes.c_uint32 * 1)()
    vr_out = block._out_channels[0].vrs
    last = (ctypes.c_double * (lanes * (1 + n_x + n_in)))()
    fresh = (ctypes.c_int64 * lanes)(*([3] * lanes))
    calls = (ctypes.c_int64 * lanes)()
    # the time events the FMU announced at initialization (NAN: none), due as in Python
    nxt = (ctypes.c_double * lanes)(*[math.nan if t is None else t for t in block._next_event])
    ctx = _MeContext(v3=int(v3), n_in=n_in, n_out=block._n_out, n_x=n_x,
                     n_stages=block._n_stages, comp=ctypes.addressof(comps),
                     vr_in=ctypes.addressof(vr_in), vr_out=ctypes.addressof(vr_out),
                     last=ctypes.addressof(last), fresh=ctypes.addressof(fresh),
                     calls=ctypes.addressof(calls), next=ctypes.addressof(nxt),
                     due=1e-9 * block._dt, bad_lane=-1)
    for field, a in zip(("set", "get", "set_time", "set_x", "get_dx", "done", "enter",
                         "update", "resume"), address):
        setattr(ctx, field, a)

    def error():
        if ctx.bad_lane < 0:
            return None
        lane = None if lanes == 1 else int(ctx.bad_lane)
        t, what = ctx.bad_t, int(ctx.bad_what)
        ctx.bad_lane = -1
        if what in (9, 12, 13):
            return block._event_error(t, {9: "stop", 12: "stop at an event",
                                          13: "states changed"}[what], lane)
        name = {1: f"{pre}Set{kind}", 4: f"{pre}Get{kind}", 5: "setTime",
                6: "setContinuousStates", 7: "getDerivatives",
                8: "completedIntegratorStep", 11: "the event iteration"}[what]
        return block._step_error(t, name, lane)

    fn = ctypes.cast(lib.dv_fmu_me_derivatives, ctypes.c_void_p).value
    out = ctypes.cast(lib.dv_fmu_me_output, ctypes.c_void_p).value
    return CExtern(fn, ctypes.addressof(ctx), error,
                   keep=(lib, ctx, comps, vr_in, last, fresh, calls, nxt), output=out)

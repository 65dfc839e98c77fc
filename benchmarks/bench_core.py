"""Benchmark: divesim's compiled loop against a hand-written plain-Python RK4 loop.

The loop is step -> sum -> gain -> saturation -> AUV plant, 20 s at dt = 1 ms
with RK4, the same signals (t, reference, z, theta, q, stern angle) logged at
every step in both (``--log-all`` logs every output port in divesim). Both
are timed in this process, interleaved, and the ratio of medians is printed
(machines here are shared and noisy: only the ratio means anything), with
the ratio of the fastest runs beside it.

    python benchmarks/bench_core.py [--repeat 5]
    python benchmarks/bench_core.py --backend c [--repeat 20]

With ``--backend c`` divesim's C backend (the same diagram, logging the same
signals as the hand loop) is timed against the same loop hand-written in C,
compiled with the same compiler and flags and called the same way (once,
through ctypes, logging into a numpy array), both in this process.
"""
from __future__ import annotations

import argparse
import math
import statistics
import time

import blocks  # noqa: F401
from blocks.auv.plant_table import defaults
from blocks.core import Diagram, Simulator
from blocks.std.math import Gain, Saturation, Sum
from blocks.std.sources import Constant, Step
from blocks.auv.plant import AUVPlant

T_END, DT, K, LIMIT, DEPTH = 20.0, 1e-3, 0.5, 0.4363, 5.0
LOG = ["ref.y", "plant.z", "plant.theta", "plant.q", "sat.y"]  # what the hand loops log


def divesim_diagram() -> Diagram:
    d = Diagram("bench")
    d.add(Step("ref", final=DEPTH))
    d.add(Sum("err", signs="+-"))
    d.add(Gain("k", k=K))
    d.add(Saturation("sat", lower=-LIMIT, upper=LIMIT))
    d.add(Constant("dq", value=0.0))
    d.add(AUVPlant("plant"))
    for a, b in [("ref.y", "err.u1"), ("plant.z", "err.u2"), ("err.y", "k.u"),
                 ("k.y", "sat.u"), ("sat.y", "plant.delta"), ("dq.y", "plant.d_q")]:
        d.connect(a, b)
    return d


def hand_written() -> list:
    """The same loop written by hand: floats, math, one derivative function."""
    p = defaults()
    m = p["I_y"] - p["C_Mqdot"]
    u0 = p["u0"]
    a, b, c = p["B_zCB"] / m, p["C_Mq"] * u0 / m, p["C_Mds"] * u0 * u0 / m
    sin = math.sin

    def f(t, z, th, q):
        ref = DEPTH if t >= 0.0 else 0.0
        delta = K * (ref - z)
        delta = -LIMIT if delta < -LIMIT else (LIMIT if delta > LIMIT else delta)
        s = sin(th)
        return -u0 * s, q, a * s + b * q + c * delta, ref, delta

    h = DT
    z = th = q = 0.0
    rows = []
    n = round(T_END / DT)
    for k in range(n + 1):
        t = k * h
        k1z, k1t, k1q, ref, delta = f(t, z, th, q)
        rows.append((t, ref, z, th, q, delta))
        if k == n:
            break
        k2z, k2t, k2q, _, _ = f(t + h / 2, z + h / 2 * k1z, th + h / 2 * k1t, q + h / 2 * k1q)
        k3z, k3t, k3q, _, _ = f(t + h / 2, z + h / 2 * k2z, th + h / 2 * k2t, q + h / 2 * k2q)
        k4z, k4t, k4q, _, _ = f(t + h, z + h * k3z, th + h * k3t, q + h * k3q)
        z += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z)
        th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t)
        q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
    return rows


HAND_C = r"""
#include <math.h>
#include <stdint.h>
/* the benchmark loop by hand: RK4, one derivative function, rows of t, ref, z, theta, q, delta */
static void f(double t, double z, double th, double q, double *dz, double *dth, double *dq,
              double *ref, double *delta, double u0, double a, double b, double c) {
    double r = t >= 0.0 ? %(depth)r : 0.0;
    double d = %(k)r * (r - z);
    d = d < -%(limit)r ? -%(limit)r : (d > %(limit)r ? %(limit)r : d);
    double s = sin(th);
    *dz = -u0 * s; *dth = q; *dq = a * s + b * q + c * d; *ref = r; *delta = d;
}
void hand(int64_t n, double h, double u0, double a, double b, double c, double *rows) {
    double z = 0.0, th = 0.0, q = 0.0, r, d, x;
    double k1z, k1t, k1q, k2z, k2t, k2q, k3z, k3t, k3q, k4z, k4t, k4q;
    for (int64_t k = 0; k <= n; k++) {
        double t = (double)k * h;
        f(t, z, th, q, &k1z, &k1t, &k1q, &r, &d, u0, a, b, c);
        double *row = rows + 6 * k;
        row[0] = t; row[1] = r; row[2] = z; row[3] = th; row[4] = q; row[5] = d;
        if (k == n) break;
        f(t + h / 2, z + h / 2 * k1z, th + h / 2 * k1t, q + h / 2 * k1q, &k2z, &k2t, &k2q, &x, &x, u0, a, b, c);
        f(t + h / 2, z + h / 2 * k2z, th + h / 2 * k2t, q + h / 2 * k2q, &k3z, &k3t, &k3q, &x, &x, u0, a, b, c);
        f(t + h, z + h * k3z, th + h * k3t, q + h * k3q, &k4z, &k4t, &k4q, &x, &x, u0, a, b, c);
        z += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
        th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
        q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    }
}
""" % {"depth": DEPTH, "k": K, "limit": LIMIT}


def hand_written_c():
    """The hand C loop, compiled (cached like divesim's) and bound: ``run() -> rows``."""
    import ctypes

    import numpy as np

    from blocks.core.compile.c_compiler import load
    lib, _ = load(HAND_C)
    fn = lib.hand
    fn.argtypes = [ctypes.c_int64] + [ctypes.c_double] * 5 + [ctypes.c_void_p]
    p = defaults()
    m = p["I_y"] - p["C_Mqdot"]
    u0 = p["u0"]
    coef = (u0, p["B_zCB"] / m, p["C_Mq"] * u0 / m, p["C_Mds"] * u0 * u0 / m)
    n = round(T_END / DT)

    def run():
        rows = np.empty((n + 1, 6))
        fn(n, DT, *coef, rows.ctypes.data_as(ctypes.c_void_p))
        return rows
    return run


def main_c(repeat: int) -> int:
    sim = Simulator(divesim_diagram(), DT, T_END, log=LOG, backend="c")
    hand = hand_written_c()
    res, rows = sim.run(), hand()  # compile (or load from the cache) outside the timing
    ours, base = [], []
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = sim.run()
        ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        rows = hand()
        base.append(time.perf_counter() - t0)
    err = abs(res["plant.z"][-1] - rows[-1][2])
    mo, mb = statistics.median(ours), statistics.median(base)
    print(f"hand-written C RK4 loop    : {mb * 1e3:8.3f} ms (median of {repeat})")
    print(f"divesim C backend, run()   : {mo * 1e3:8.3f} ms (median of {repeat})")
    print(f"ratio divesim C / hand-written C = {mo / mb:.2f}  (target <= 1.5); "
          f"final depth difference {err:.1e} m")
    # on a shared, loaded machine the medians swing; the fastest runs show the code's cost
    print(f"fastest runs: divesim C {min(ours) * 1e3:.3f} ms, hand-written C "
          f"{min(base) * 1e3:.3f} ms, ratio {min(ours) / min(base):.2f}")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--backend", choices=("python", "c"), default="python")
    ap.add_argument("--log-all", action="store_true", help="log every output port in divesim")
    args = ap.parse_args(argv)
    if args.backend == "c":
        return main_c(max(args.repeat, 20))
    sim = Simulator(divesim_diagram(), DT, T_END, log=None if args.log_all else LOG)
    ours, base = [], []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        res = sim.run()
        ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        rows = hand_written()
        base.append(time.perf_counter() - t0)
    err = abs(res["plant.z"][-1] - rows[-1][2])
    mo, mb = statistics.median(ours), statistics.median(base)
    print(f"hand-written RK4 loop : {mb * 1e3:8.1f} ms (median of {args.repeat})")
    print(f"divesim Simulator.run : {mo * 1e3:8.1f} ms (median of {args.repeat})")
    print(f"ratio divesim / hand-written = {mo / mb:.2f}  (target <= 0.6); "
          f"final depth difference {err:.1e} m")
    print(f"fastest runs: divesim {min(ours) * 1e3:.1f} ms, hand-written {min(base) * 1e3:.1f} ms, "
          f"ratio {min(ours) / min(base):.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

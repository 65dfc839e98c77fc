"""Stage 3 of the envelope design: the shallow-step re-tune of each controller (issue 24).

Nelder-Mead on the logarithms of --names (default Kp, Ki, Kd, e_knee, k1) of ONE
controller, from --start, initial simplex 10 % along each. Each evaluation runs, as
C-backend batches at dt = 0.01 s: the 0.5, 1, 2, 5 and 20 m steps at the nominal plant,
the 32 corners of the five plant factors at +-30 % on the 2 m and 5 m steps, the shaped
staircase, and with --sine the slow sinusoid. The cost is hinges only, plus a small
tie-break on the shallow ratios:

  100 max(0, ISE/ISE0 - 1.027) + 100 max(0, IAE/IAE0 - 1.065)   (0.5, 1, 2 m)
  + 10 max(0, TV - 1.95) + max(0, overshoot - --overshoot)      (every step)
  + 10 max(0, TV_staircase - 1.9) + max(0, worst corner overshoot - --corner) (2 m, 5 m)
  + 10 (diverged corners) [+ max(0, TV_sine - --sine)]
  + 0.01 (sum of the 0.5-2 m ISE and IAE ratios)

ISE0/IAE0 are the optima inside the envelope at cells of 0.1 s (tools/envelope_report.py):
0.5 m 0.2590/0.6582, 1 m 1.3496/1.7092, 2 m 7.1663/4.524. Every improvement is printed
with its evaluation number and figures. Usage (the runs of docs/controllers.md):

  python tools/design_envelope_stage3.py fsmc --start 65.1319,44.4095,14.2329,0.0905446,0.977786,1.6819 \\
      --names Kp,Ki,Kd,e_knee,k1,p --overshoot 2.95 --corner 9.9 --maxfev 120
  python tools/design_envelope_stage3.py anfsmc --start 74.716,47.6348,13.566,0.0703977,0.701295 \\
      --sine 2.2 --maxfev 110
"""
from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import envelope_report as E  # noqa: E402

OPT = {0.5: (0.2590, 0.6582), 1.0: (1.3496, 1.7092), 2.0: (7.1663, 4.524)}
H = (0.5, 1.0, 2.0, 5.0, 20.0)
CORNERS = np.array(list(itertools.product((0.7, 1.3), repeat=5)))


def one(path, ov):
    res = E.lanes(path, {"plant.z0": [0.0]}, ov)
    return E.M.total_variation(res.t, E.lane(res, "stern.y", 0))


def evaluate(ctrl, ov, sine=False):
    """Step figures (ratio or value, overshoot, TV) by height, worst corner overshoots."""
    n = len(H) + 2 * len(CORNERS)
    vals = {f: np.ones(n) for f in E.FACTORS}
    vals["ref.final"] = np.array(list(H) + [2.0] * 32 + [5.0] * 32)
    for j, f in enumerate(E.FACTORS):
        vals[f][len(H):] = np.concatenate([CORNERS[:, j], CORNERS[:, j]])
    res = E.lanes(E.ROOT / "diagrams" / f"{ctrl}_dive_5m.yaml", vals, ov)
    steps, over = {}, []
    for i in range(n):
        z, r = E.lane(res, "plant.z", i), E.lane(res, "ref.y", i)
        e = E.M.tracking_error(r, z)
        os_ = E.M.overshoot(res.t, z, float(r[-1]))
        if i < len(H):
            o = OPT.get(H[i], (1.0, 1.0))
            steps[H[i]] = (E.M.ise(res.t, e) / o[0], E.M.iae(res.t, e) / o[1], os_,
                           E.M.total_variation(res.t, E.lane(res, "stern.y", i)))
        else:
            over.append(os_)
    out = {"steps": steps, "c2": max(over[:32]), "c5": max(over[32:]),
           "diverged": int(np.sum(np.isfinite(res.diverged))),
           "stair_tv": one(E.ROOT / "diagrams" / f"{ctrl}_staircase.yaml", ov)}
    if sine:
        # from the level start the shipped preset was designed against (the diagram now
        # starts in the desired state, where the TV is far below the hinge)
        out["sine_tv"] = one(E.ROOT / "diagrams" / f"{ctrl}_sine_slow.yaml",
                             list(ov) + ["plant.theta0=0"])
    return out


def cost(r, a):
    s, pen = r["steps"], 0.0
    for h in (0.5, 1.0, 2.0):
        pen += 100 * max(0, s[h][0] - 1.027) + 100 * max(0, s[h][1] - 1.065)
        pen += 0.01 * (s[h][0] + s[h][1])
    for h in H:
        pen += 10 * max(0, s[h][3] - 1.95) + max(0, s[h][2] - a.overshoot)
    pen += 10 * max(0, r["stair_tv"] - 1.9) + 10 * r["diverged"]
    pen += max(0, r["c2"] - a.corner) + max(0, r["c5"] - a.corner)
    if a.sine:
        pen += max(0, r["sine_tv"] - a.sine)
    return pen


def main(argv=None):
    from scipy.optimize import minimize
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ctrl", choices=("anfsmc", "fsmc"))
    ap.add_argument("--start", required=True, help="start values of --names, comma-separated")
    ap.add_argument("--names", default="Kp,Ki,Kd,e_knee,k1")
    ap.add_argument("--overshoot", type=float, default=2.8, help="step overshoot hinge, %%")
    ap.add_argument("--corner", type=float, default=9.5, help="corner overshoot hinge, %%")
    ap.add_argument("--sine", type=float, default=0.0, help="slow-sinusoid TV hinge (0: off)")
    ap.add_argument("--maxfev", type=int, default=100)
    a = ap.parse_args(argv)
    names = a.names.split(",")
    x0 = np.array([float(v) for v in a.start.split(",")])
    best, count = [np.inf], [0]

    def f(u):
        count[0] += 1
        ov = [f"ctrl.{k}={v:.6g}" for k, v in zip(names, x0 * np.exp(u))]
        r = evaluate(a.ctrl, ov, bool(a.sine))
        c = cost(r, a)
        if c < best[0]:
            best[0] = c
            st = " ".join(f"{h:g}:{v[0]:.4f}/{v[1]:.4f}/os{v[2]:.2f}/tv{v[3]:.2f}"
                          for h, v in r["steps"].items())
            print(f"#{count[0]} {c:.4f} {' '.join(ov)} | {st} | stair TV {r['stair_tv']:.3f}"
                  f"{' sine TV %.3f' % r['sine_tv'] if a.sine else ''} | corners 2 m "
                  f"{r['c2']:.2f} 5 m {r['c5']:.2f} diverged {r['diverged']}", flush=True)
        return c
    k = len(names)
    minimize(f, np.zeros(k), method="Nelder-Mead",
             options={"maxfev": a.maxfev, "xatol": 1e-3, "fatol": 1e-5,
                      "initial_simplex": np.vstack([np.zeros(k), 0.1 * np.eye(k)])})
    print(f"{count[0]} evaluations")


if __name__ == "__main__":
    main()

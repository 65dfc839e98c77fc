"""How far libcosim and fmpy's SSP master are from divesim's native run of the 5 m dive.

    python examples/ssp_masters.py [--out DIR]

Writes the SSP of three shipped diagrams (``divesim ssp``, default parts) and
prints the largest |difference| of ``plant.z`` (m) and of the stern-plane
angle (rad) between each master's run (10 ms steps, 30 s) and the native run
of the same diagram, at the 3000 communication points:

* ``anfsmc_dive_5m_delay``: the autopilot applies its command one sample
  late (no algebraic feedthrough);
* ``anfsmc_dive_5m_sub``: the shipped loop, depth -> stern plane within the
  same sample (direct feedthrough); both masters are Jacobi, so the
  controller FMU's output is computed from the previous step's depth;
* ``anfsmc_dive_5m``: the whole loop as one FMU (part ``loop``).

For the two-part archives it also runs ``fmu.ssp.simulate_sequential``, a
small sequential (Gauss-Seidel) master ("seq."): at each point the plant's
outputs go to the controller, the controller's output at the same point
goes to the plant (its stern-plane input is what is compared), then both
step.

docs/ssp.md has the figures and the reason.
"""
from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
from fmpy.ssp.simulation import simulate_ssp
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from blocks import Simulator, load
from fmu.ssp import simulate_sequential, write_ssp

REPO = Path(__file__).resolve().parents[1]
CASES = (("anfsmc_dive_5m_delay", ("rest", "plant.z"), ("auto", "auto.stern.y")),
         ("anfsmc_dive_5m_sub", ("rest", "plant.z"), ("auto", "auto.stern.y")),
         ("anfsmc_dive_5m", ("loop", "plant.z"), ("loop", "stern.y")))
STEP_NS = 10_000_000


def libcosim(ssp, signals, n):
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=STEP_NS)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    refs = [(index[c], {v.name.decode(): v.reference
                        for v in ex.slave_variables(index[c])}[v]) for c, v in signals]
    rows = []
    for k in range(1, n + 1):
        ex.simulate_until(target_time=k * STEP_NS)
        rows.append([obs.last_real_values(i, [r])[0] for i, r in refs])
    return np.array(rows)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=None, help="keep the .ssp files here")
    args = p.parse_args()
    out = Path(args.out or tempfile.mkdtemp(prefix="ssp-masters-"))
    print(f"{'diagram':24s} {'master':9s} {'max|dz| (m)':>12s} {'max|d delta| (rad)':>19s}")
    for name, z, delta in CASES:
        df = load(REPO / "diagrams" / f"{name}.yaml")
        s = df.simulation
        n = int(round(s["t_end"] / 0.01))
        native = Simulator(df.diagram, s["dt"], s["t_end"], s["solver"], log_every=10).run()
        want = np.array([native[z[1]][1:n + 1],
                         native[delta[1]][1:n + 1]]).T
        ssp = write_ssp(df, out / f"{name}.ssp")
        got = libcosim(ssp, [z, delta], n)
        dev = np.max(np.abs(got - want), axis=0)
        print(f"{name:24s} {'libcosim':9s} {dev[0]:12.3g} {dev[1]:19.3g}")
        r = simulate_ssp(str(ssp), stop_time=s["t_end"], step_size=0.01)
        got = np.array([r[f"{z[0]}.{z[1]}"][:n], r[f"{delta[0]}.{delta[1]}"][:n]]).T
        dev = np.max(np.abs(got - want), axis=0)
        print(f"{name:24s} {'fmpy':9s} {dev[0]:12.3g} {dev[1]:19.3g}")
        if z[0] == "rest":
            seq = simulate_sequential(ssp, s["t_end"], 0.01, ["auto", "rest"],
                                      [("rest", "plant.z"), ("rest", "plant.delta")])
            dev = np.max(np.abs(seq - want), axis=0)
            print(f"{name:24s} {'seq.':9s} {dev[0]:12.3g} {dev[1]:19.3g}")


if __name__ == "__main__":
    main()

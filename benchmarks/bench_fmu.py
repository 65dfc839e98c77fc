"""Benchmark: the plant FMU (``fmu`` block) against the native ``auv_plant`` block.

The loop is the 5 m ANFSMC dive (diagrams/anfsmc_dive_5m.yaml: step -> ANFSMC
every 10 ms -> saturation -> plant), 30 s at dt = 1 ms with RK4, logging as in
the diagram. It runs in three versions, timed in this process, interleaved:

* native: the ``auv_plant`` block (inlined into the generated RK4 loop);
* fmu:    AUVDiving.fmu, communication step = h_int = dt (one FMU RK4 step per
          base step; the two loops agree to rounding);
* fmu_me: the same FMU in Model Exchange (``interface: model-exchange``): the
          diagram's RK4 integrates its states, four derivative calls per step;
* rest:   the plant replaced by constants (the cost of everything else);
* c_native, c_fmu, c_fmu_me: native, fmu and fmu_me on the C backend (the
          FMU's functions called from the generated C, fmu/c_driver.py).

It prints per-step CPU times (median of ``--repeat`` whole ``run()`` calls), the
whole-loop ratios fmu / native on both backends (targets: <= 1.5 on Python,
<= 3 on C) and the plant's own cost ratio (fmu - rest) / (native - rest).
Machines here are shared and noisy: only the ratios measured in one run mean
anything.

    python benchmarks/bench_fmu.py [--repeat 5] [--fmu build/AUVDiving.fmu]
"""
from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import blocks  # noqa: F401  (registers every block type)
from blocks.core import Diagram, Simulator
from blocks.core.load.loader import load
from blocks.std.sources import Constant

DIAGRAM = Path(__file__).resolve().parents[1] / "diagrams" / "anfsmc_dive_5m.yaml"
TARGET_C = 3.0    # FMU dive / native dive on the C backend (issue 23)
TARGET_PY = 1.5   # the same on the Python backend


def diagrams(fmu_path: str) -> dict:
    native = load(DIAGRAM)
    # the shipped FMU diagram, with the FMU given by an absolute path
    fmu = load(DIAGRAM.parent / "anfsmc_dive_5m_fmu.yaml",
               [f"plant.path={Path(fmu_path).resolve()}"])
    rest = Diagram("rest")
    for name, block in native.diagram.blocks.items():
        if name != "plant":
            rest.add(type(block)(name, **_given(native.data["blocks"][name])))
    for port, value in (("z", 0.5), ("theta", 0.01), ("q", 0.0)):
        rest.add(Constant(f"plant_{port}", value=value))
        rest.connect(f"plant_{port}.y", f"ctrl.{port}")
    for w in native.diagram.wires:
        if "plant" not in (w.src[0], w.dst[0]):
            rest.connect(".".join(w.src), ".".join(w.dst))
    fmu_me = load(DIAGRAM.parent / "anfsmc_dive_5m_fmu.yaml",
                  [f"plant.path={Path(fmu_path).resolve()}", "plant.interface=model-exchange",
                   "plant.start_values="])
    return {"native": native.diagram, "fmu": fmu.diagram, "fmu_me": fmu_me.diagram,
            "rest": rest}


def _given(spec: dict) -> dict:
    return {k: v for k, v in spec.items() if k != "type"}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--fmu", help="AUVDiving.fmu to use (default: build one in a temporary folder)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="bench-fmu-") as tmp:
        fmu_path = args.fmu
        if fmu_path is None:
            from blocks.auv.plant_fmu import build_fmu
            fmu_path = str(build_fmu(tmp))
        return run(fmu_path, args.repeat)


def run(fmu_path: str, repeat: int) -> int:
    sim = load(DIAGRAM).simulation
    made = diagrams(fmu_path)
    sims = {name: Simulator(d, sim["dt"], sim["t_end"], sim["solver"], log_every=sim["log_every"])
            for name, d in made.items()}
    for name in ("native", "fmu", "fmu_me"):  # the C backend: FMU calls from the generated C
        sims[f"c_{name}"] = Simulator(made[name], sim["dt"], sim["t_end"], sim["solver"],
                                      log_every=sim["log_every"], backend="c")
    times: dict[str, list[float]] = {name: [] for name in sims}
    results = {name: s.run() for name, s in sims.items()}  # warm: compiled, loaded
    for name in ("c_fmu", "c_fmu_me"):
        if sims[name].c_python_only:
            print(f"note: {name}: the C backend called the FMU back in Python: "
                  f"{sims[name].c_python_only}")
    for _ in range(repeat):  # interleaved: a slow spell hits every version alike
        for name, s in sims.items():
            t0 = time.process_time()  # CPU time: a shared machine's waits are not counted
            results[name] = s.run()
            times[name].append(time.process_time() - t0)
    steps = sims["native"].n_steps + 1
    per = {name: statistics.median(ts) / steps * 1e6 for name, ts in times.items()}
    err, err_me, err_c = (max(float(np.max(np.abs(results[ref][f"plant.{p}"]
                                                  - results[name][f"plant.{p}"])))
                              for p in ("z", "theta", "q"))
                          for ref, name in (("native", "fmu"), ("native", "fmu_me"),
                                            ("fmu", "c_fmu")))
    loop_ratio = per["fmu"] / per["native"]
    own_native, own_fmu = per["native"] - per["rest"], per["fmu"] - per["rest"]
    print(f"{steps} steps of dt = {sim['dt']:g} s, median of {repeat} interleaved runs "
          "(CPU time of whole run() calls)")
    for name, label in (("native", "native auv_plant loop"), ("fmu", "FMU plant loop"),
                        ("fmu_me", "FMU plant loop, ME"), ("rest", "loop without plant"),
                        ("c_native", "C: native loop"), ("c_fmu", "C: FMU plant loop"),
                        ("c_fmu_me", "C: FMU plant loop, ME")):
        print(f"  {label:22s}: {per[name]:6.3f} us/step")
    print(f"  plant's own cost      : native {own_native:.2f} us/step, FMU {own_fmu:.2f} us/step")
    own_me = per["fmu_me"] - per["rest"]
    print(f"Model Exchange: plant cost {own_me:.2f} us/step, ratio ME / native = "
          f"{own_me / own_native:.2f}, ME / co-simulation = {own_me / own_fmu:.2f}; "
          f"states within {err_me:.1e} of the native loop")
    print(f"Python backend: whole-loop ratio FMU / native = {loop_ratio:.2f}  "
          f"(target <= {TARGET_PY:g})")
    print(f"C backend:      whole-loop ratio FMU / native = "
          f"{per['c_fmu'] / per['c_native']:.2f}  (target <= {TARGET_C:g}); "
          f"C FMU loop vs Python FMU loop: states within {err_c:.1e}")
    print(f"C backend, Model Exchange: ratio FMU / native = "
          f"{per['c_fmu_me'] / per['c_native']:.2f}")
    print(f"plant cost ratio FMU / native = {own_fmu / own_native:.2f}; "
          f"largest state difference {err:.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

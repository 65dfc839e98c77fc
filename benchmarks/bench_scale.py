"""Benchmark: compile cost against diagram size, on a chain of N blocks
(step -> N-2 gains -> transfer_fcn), for N = 1k, 2k, 5k, 10k; with ``--states``
on a chain with states (step -> integrator -> (gain -> integrator) repeated:
half the blocks are integrators), for N = 1k, 4k, 10k, run for 1,000 steps.

For each N, in a new process (so caches and memory of one size do not help
the next), the CPU time of each phase of getting to a runnable simulator:

* ``parse``: read the YAML and check it against the schema (``loader.read`` +
  ``check_schema``; the user cache is off);
* ``build``: build the blocks and the diagram (``loader.build``);
* ``sort``: ``Diagram.compile()`` (wiring and the topological sort; the loader
  and the simulator each compile once);
* ``codegen``: generate the Python loop's source (``python_loop.generate``);
* ``pycompile``: Python's ``compile()`` of it and binding (``python_loop.build``);
* ``c``: with ``--c``, trace + generate C (``c_loop.generate``) + the C compiler's
  CPU time (an empty cache folder); its wall time is printed beside it.

``total`` is ``loader.load`` plus the ``Simulator`` (everything above but C),
read from the wrappers this script puts around those functions.

It prints each phase's microseconds per block and the growth factor from
the smallest N (1.0 per block = linear). Target (issue 12): 10,000 blocks
compile (Python backend) in <= 5 s with cost linear in the block count.

With ``--states`` the C backend's step is split into functions of bounded size
(blocks.core.compile.c_split), so the compiler's time should grow linearly too:
the growth factors of ``c`` say whether it does. The run of 1,000 steps is
printed beside (``run``, wall seconds; not per block).

    python benchmarks/bench_scale.py [--sizes 1000,2000,5000,10000] [--c]
    python benchmarks/bench_scale.py --states --c [--sizes 1000,4000,10000]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PHASES = ("parse", "build", "sort", "codegen", "pycompile", "c")


def chain_yaml(n: int) -> str:
    lines = [f"name: chain{n}", "blocks:", "  src: {type: step, final: 1.0}"]
    lines += [f"  g{i}: {{type: gain, k: 1.0001}}" for i in range(n - 2)]
    lines += ["  lag: {type: transfer_fcn, num: [1.0], den: [1.0, 1.0]}", "wires:"]
    prev = "src"
    for i in range(n - 2):
        lines.append(f"  - {prev}.y -> g{i}.u")
        prev = f"g{i}"
    lines += [f"  - {prev}.y -> lag.u", "simulation: {t_end: 0.01, dt: 0.001}"]
    return "\n".join(lines) + "\n"


def state_chain_yaml(n: int) -> str:
    """step -> integrator -> (gain -> integrator) repeated: n / 2 integrators, the last ``lag``."""
    m = n // 2
    ints = [f"i{i}" for i in range(m - 1)] + ["lag"]
    lines = [f"name: states{n}", "blocks:", "  src: {type: step, final: 1.0}"]
    lines += [f"  {name}: {{type: integrator}}" for name in ints]
    lines += [f"  g{i}: {{type: gain, k: 0.5}}" for i in range(m - 1)]
    lines += ["wires:", f"  - src.y -> {ints[0]}.u"]
    for i in range(m - 1):
        lines += [f"  - {ints[i]}.y -> g{i}.u", f"  - g{i}.y -> {ints[i + 1]}.u"]
    lines.append("simulation: {t_end: 1.0, dt: 0.001}")
    return "\n".join(lines) + "\n"


CHILD = r"""
import json, sys, time
import blocks
from blocks.core.compile import python_loop as codegen
from blocks.core.load import loader
from blocks.core.model import diagram
from blocks.core.run.simulator import Simulator
path, with_c, t_end = sys.argv[1], sys.argv[2] == "1", float(sys.argv[3])
out = {}
def timed(owner, attr, phase):
    fn = getattr(owner, attr)
    def wrapper(*a, **k):
        t0 = time.process_time()
        try:
            return fn(*a, **k)
        finally:
            out[phase] = out.get(phase, 0.0) + time.process_time() - t0
    setattr(owner, attr, wrapper)
timed(loader, "read", "parse"); timed(loader, "check_schema", "parse")
timed(loader, "build", "build"); timed(diagram.Diagram, "compile", "sort")
timed(codegen, "generate", "codegen"); timed(codegen, "build", "pycompile")
t0 = time.process_time()
df = loader.load(path)
sim = Simulator(df.diagram, 0.001, t_end, "rk4", ["lag.y"])
out["total"] = time.process_time() - t0
w0 = time.perf_counter()
sim.run()
out["run"] = time.perf_counter() - w0
if with_c:
    from blocks.core.compile import c_loop as cgen
    timed(cgen, "generate", "c")       # trace + C source, CPU
    csim = Simulator(df.diagram, 0.001, t_end, "rk4", ["lag.y"], backend="c")
    w0 = time.perf_counter()
    csim.run()
    out["c_run"] = time.perf_counter() - w0 - csim.c_timing["prepare"]
    ct = csim.c_timing
    out["c_trace"] = out["c"]
    out["c"] += ct["compile_cpu"]      # + the compiler's CPU time (cc1, as, ld)
    out["c_wall"] = ct["trace"] + ct["compile"]
print(json.dumps(out))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1000,2000,5000,10000")
    ap.add_argument("--c", action="store_true", help="also trace and compile the C backend")
    ap.add_argument("--states", action="store_true",
                    help="a chain whose every other block is an integrator (1,000 steps)")
    args = ap.parse_args()
    if args.states and args.sizes == ap.get_default("sizes"):
        args.sizes = "1000,4000,10000"
    sizes = [int(s) for s in args.sizes.split(",")]
    make, t_end = (state_chain_yaml, "1.0") if args.states else (chain_yaml, "0.01")
    print(f"chain of N blocks: CPU seconds per phase (us per block; growth per block "
          f"against N = {sizes[0]}); load {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    base = None
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, DIVESIM_CACHE="off", DIVESIM_CACHE_DIR=str(Path(tmp) / "cache"),
                   PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
        for n in sizes:
            path = Path(tmp) / f"chain{n}.yaml"
            path.write_text(make(n))
            proc = subprocess.run([sys.executable, "-c", CHILD, str(path), "1" if args.c else "0",
                                   t_end],
                                  env=env, capture_output=True, text=True, cwd=ROOT)
            if proc.returncode != 0:
                raise SystemExit(proc.stderr)
            res = json.loads(proc.stdout.splitlines()[-1])
            per = {k: 1e6 * v / n for k, v in res.items() if k in PHASES}
            base = base or per
            total = res["total"]
            cells = "  ".join(f"{k} {res[k]:6.3f} s ({per[k]:5.0f} us, x{per[k] / base[k]:4.2f})"
                              for k in PHASES if k in res)
            extra = (f"  [C: trace {res['c_trace']:.3f} s + cc {res['c'] - res['c_trace']:.3f} s "
                     f"cpu, {res['c_wall']:.3f} s wall; run {res['c_run']:.3f} s]"
                     if "c_wall" in res else "")
            extra = f"  run {res['run']:.3f} s" + extra
            print(f"N = {n:6d}: python total {total:6.3f} s  | {cells}{extra}")
    print("target: N = 10000 python total <= 5 s, growth per block ~1 (linear)"
          + ("; with states: c growth per block ~1 (issue 23)" if args.states else ""))


if __name__ == "__main__":
    main()

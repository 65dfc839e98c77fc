"""Benchmark: the main job, ``divesim run diagrams/anfsmc_dive_5m.yaml``, as a user
starts it: the real CLI in a new process each time.

Each run sets ``DIVESIM_PROFILE=1`` and reads the phase split the CLI prints
to stderr (import, parse, compile, checks, simulate, write; see
``blocks/core/util/phases.py``); the Python start-up is the wall time left over.
A fresh cache folder is used, so the first run pays for everything (fuzzy
table, schema validation, the full checks) and the others read the user
cache as a rerun would. Also timed: ``python -c "import blocks"`` against
``python -c "import numpy"`` and a bare ``python -c pass`` in the same run.
Wall times on a busy machine include waiting for a core, so the CPU time
(user + system) of each process is printed too.

Targets (issue 12): run <= 0.6 s wall from a warm cache, import <= 0.2 s.

    python benchmarks/bench_main.py [--repeat 5] [--diagram FILE] [--backend c]
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PHASES = ("import", "parse", "compile", "checks", "simulate", "write")


def timed(cmd: list[str], env: dict) -> tuple[float, float, str]:
    """(wall, cpu, stderr) of one process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, proc.stderr


def profile_of(stderr: str) -> dict:
    for line in stderr.splitlines():
        if line.startswith("divesim-profile: "):
            return json.loads(line.split(": ", 1)[1])
    raise SystemExit("no divesim-profile line on stderr (DIVESIM_PROFILE not honoured?)")


def row(label: str, wall: float, cpu: float, prof: dict | None) -> str:
    parts = f"{label:<22s} wall {wall:6.3f} s  cpu {cpu:6.3f} s"
    if prof:
        start = wall - prof["total"]
        parts += f"  | python start {start:5.3f}" + "".join(
            f"  {k} {prof.get(k, 0.0):5.3f}" for k in PHASES)
    return parts


def median_rows(runs):
    walls = [w for w, _, _ in runs]
    cpus = [c for _, c, _ in runs]
    prof = {k: statistics.median(p.get(k, 0.0) for _, _, p in runs) for k in PHASES + ("total",)}
    return statistics.median(walls), statistics.median(cpus), prof


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--diagram", default="diagrams/anfsmc_dive_5m.yaml")
    ap.add_argument("--backend", choices=("python", "c"), default=None)
    args = ap.parse_args()
    py = sys.executable
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, DIVESIM_PROFILE="1", DIVESIM_CACHE_DIR=str(Path(tmp) / "cache"),
                   PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
        env.pop("DIVESIM_CACHE", None)
        cmd = [py, "-m", "blocks", "run", args.diagram, "--out", str(Path(tmp) / "out"),
               "--no-progress"] + (["--backend", args.backend] if args.backend else [])
        pyc = "off (PYTHONDONTWRITEBYTECODE: every start compiles divesim's source)" \
            if env.get("PYTHONDONTWRITEBYTECODE") else "on"
        print(f"divesim run {args.diagram}{' --backend ' + args.backend if args.backend else ''}"
              f"  ({py}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}, bytecode cache {pyc})")
        w, c, err = timed(cmd, env)
        print(row("first (empty cache)", w, c, profile_of(err)))
        runs = []
        for _ in range(args.repeat):
            w, c, err = timed(cmd, env)
            runs.append((w, c, profile_of(err)))
        w, c, prof = median_rows(runs)
        print(row(f"rerun (median of {args.repeat})", w, c, prof))
        print(f"  target <= 0.6 s wall: {w / 0.6:.2f}x of the target "
              f"({'met' if w <= 0.6 else 'NOT met'}; cpu {c:.3f} s)")
        base = {}
        for label, code in (("python -c pass", "pass"), ("import numpy", "import numpy"),
                            ("import blocks", "import blocks")):
            samples = [timed([py, "-c", code], env)[:2] for _ in range(args.repeat)]
            base[label] = (statistics.median(s[0] for s in samples),
                           statistics.median(s[1] for s in samples))
            print(row(label, *base[label], None))
        wall = base["import blocks"][0] - base["python -c pass"][0]
        print(f"  import blocks beyond the bare interpreter: {wall:.3f} s wall "
              f"(numpy alone {base['import numpy'][0] - base['python -c pass'][0]:.3f} s); "
              f"with start-up {base['import blocks'][0]:.3f} s: target <= 0.2 s "
              f"{'met' if base['import blocks'][0] <= 0.2 else 'NOT met'}")
        own = [b - n for b, n in zip(*(base[k] for k in ("import blocks", "import numpy")))]
        print(f"  divesim's own share (import blocks - import numpy): {own[0]:.3f} s wall, "
              f"{own[1]:.3f} s cpu")


if __name__ == "__main__":
    main()

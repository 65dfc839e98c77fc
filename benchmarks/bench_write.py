"""Benchmark: writing a long run's results against simulating it (issue 23).

``divesim run diagrams/anfsmc_dive_5m.yaml`` for 1,000 s with every signal
logged at every step (``--set simulation.t_end=1000 --set simulation.log_every=1``),
in a new process each, with ``DIVESIM_PROFILE=1``: the CLI's own phase split
gives ``simulate`` (the loop) and ``write`` (metrics, CSV, NPZ, JSON, the swap into
place). Printed: both, and write / simulate, for

* the full set (CSV + NPZ + JSON), and
* ``--no-csv`` (NPZ + JSON).

Target (issue 23): write <= 1x simulate. Both are measured in the same process,
so a busy machine slows both.

    python benchmarks/bench_write.py [--t-end 1000] [--backend python|c]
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


def run(out: Path, t_end: float, backend: str, extra: list[str], env: dict) -> dict:
    cmd = [sys.executable, "-m", "blocks.cli", "run", "diagrams/anfsmc_dive_5m.yaml",
           "--out", str(out), "--no-progress", "--backend", backend,
           "--set", f"simulation.t_end={t_end:g}", "--set", "simulation.log_every=1", *extra]
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{proc.stderr}")
    for line in proc.stderr.splitlines():
        if line.startswith("divesim-profile: "):
            return json.loads(line.split(": ", 1)[1])
    raise SystemExit("no divesim-profile line in the output")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=1000.0)
    ap.add_argument("--backend", default="python", choices=("python", "c"))
    args = ap.parse_args()
    env = dict(os.environ, DIVESIM_PROFILE="1",
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    print(f"anfsmc dive, {args.t_end:g} s, every signal at every step, backend {args.backend}; "
          f"load {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    writes = []
    with tempfile.TemporaryDirectory() as tmp:
        for label, extra in (("CSV + NPZ", []), ("--no-csv", ["--no-csv"])):
            prof = run(Path(tmp) / label.replace(" ", ""), args.t_end, args.backend, extra, env)
            sim, write = prof["simulate"], prof["write"]
            writes.append((sim, write))
            size = sum(p.stat().st_size for p in (Path(tmp) / label.replace(" ", "")).iterdir())
            print(f"{label:10s}: simulate {sim:7.3f} s  write {write:7.3f} s  "
                  f"write/simulate {write / sim:5.2f}  ({size / 1e6:.0f} MB)")
    csv = writes[0][1] - writes[1][1]
    print(f"the CSV alone (the difference of the writes): {csv:.3f} s, "
          f"{csv / writes[0][0]:.2f} x simulate")
    print(f"target: write/simulate <= 1; load now {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()

"""How long a Ctrl-C takes to end a run, by where in the start-up it lands.

Starts ``python -m blocks run diagrams/anfsmc_dive_5m.yaml --set
simulation.t_end=2000`` (a long run; the check cache off, so that the checks
import python-control and scipy after the lock), waits until it holds its output lock,
sleeps ``delay`` seconds, sends SIGINT and times the exit. A signal that lands
while the run's checks import python-control and scipy is held until that
import is done (see blocks/core/util/interrupts.py), so it takes longer than one that
lands in the simulation. The baseline in the same run is a late delay
(``--baseline``, default 8 s, well into the simulation). Printed: the exit
codes seen (all must be 130), the median and the largest signal-to-exit time
per delay, and the ratio of the medians to the baseline's.

Not a test: run it by hand::

    python benchmarks/bench_signals.py [--trials 5] [--delays 0.2,0.6,1.2] [--baseline 8]
"""
from __future__ import annotations

import argparse
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_5m.yaml"


def trial(delay: float) -> tuple[int, float]:
    folder = Path(tempfile.mkdtemp(prefix="bench-signals-"))
    try:
        env = dict(os.environ, PYTHONPATH=str(REPO), TMPDIR=str(folder), DIVESIM_CACHE="off")
        proc = subprocess.Popen(
            [sys.executable, "-m", "blocks", "run", str(DIVE), "--set", "simulation.t_end=2000",
             "--out", str(folder / "out"), "--no-progress"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        while not (folder / ".out.lock").exists() and proc.poll() is None:
            time.sleep(0.005)
        time.sleep(delay)
        t0 = time.monotonic()
        proc.send_signal(signal.SIGINT)
        proc.wait()
        return proc.returncode, time.monotonic() - t0
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--trials", type=int, default=5)
    p.add_argument("--delays", default="0.2,0.6,1.2")
    p.add_argument("--baseline", type=float, default=8.0)
    args = p.parse_args()
    delays = [float(d) for d in args.delays.split(",")] + [args.baseline]
    times: dict[float, list[float]] = {d: [] for d in delays}
    codes: set[int] = set()
    for _ in range(args.trials):  # interleaved, so that the load is shared alike
        for d in delays:
            code, took = trial(d)
            codes.add(code)
            times[d].append(took)
    base = statistics.median(times[args.baseline])
    print(f"exit codes seen: {sorted(codes)} (expected [130])")
    for d in delays:
        med = statistics.median(times[d])
        tag = " (baseline)" if d == args.baseline else ""
        print(f"delay {d:g} s{tag}: signal-to-exit median {med:.2f} s, max {max(times[d]):.2f} s, "
              f"{med / base:.1f}x the baseline")


if __name__ == "__main__":
    main()

"""The figures and numbers of docs/events-and-solvers.md: the bouncing ball (native and as
a Model Exchange FMU) with events on and off, the relay thermostat and the stiff loop.

Run from the repository root: ``python examples/events/make_figures.py`` (needs gcc and
fmpy for the FMU). Writes docs/img/events_*.png and prints the tables of the guide.
"""
from __future__ import annotations

import math
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from blocks.app.runner import simulator_for  # noqa: E402
from blocks.core.load.loader import load  # noqa: E402

HERE = Path(__file__).resolve().parent
IMG = HERE.parents[1] / "docs" / "img"


def bounce_times(h0, g, e, n):
    t = math.sqrt(2 * h0 / g)
    v, out = g * t, [t]
    for _ in range(n - 1):
        v *= e
        t += 2 * v / g
        out.append(t)
    return np.array(out)


def run(path, *overrides):
    return simulator_for(load(path, overrides=list(overrides))).run()


def impacts(result, block):
    return np.array([e["t"] for e in result.meta["events"] if block in e["blocks"]])


def ball() -> None:
    path = HERE / "bouncing_ball.yaml"
    exact = bounce_times(10.0, 9.81, 0.8, 5)
    on = run(path)
    print("native bouncing ball, first five bounce times (s); error against the closed form")
    print(f"  closed form           {' '.join(f'{t:.9f}' for t in exact)}")
    rows = [("events on (rk45)", on, [])]
    for step in ("0.01", "0.001"):
        rows.append((f"events off, max_step {step}", None,
                     ["simulation.events=false", f"simulation.max_step={step}"]))
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for label, result, over in rows:
        result = result if result is not None else run(path, *over)
        got = impacts(result, "ball")[:5]
        err = got - exact[:got.size]
        stats = result.meta["solver_stats"]
        print(f"  {label:<26} max |error| {np.max(np.abs(err)):.3g} s, "
              f"derivative evaluations {stats['derivative_evaluations']}")
        ax.plot(result.t, result["ball.h"], label=label)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("height (m)")
    ax.set_title("Bouncing ball: events located (on) or at the step's end (off)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(IMG / "events_bouncing_ball.png", dpi=90)
    plt.close(fig)


def ball_fmu() -> None:
    if shutil.which("gcc") is None:
        print("bouncing ball FMU: gcc not found, skipped")
        return
    from blocks.core.model.diagram import Diagram
    from blocks.core.run.variable_step import VariableStepSimulator, step_options
    from fmu import package
    from fmu.block import FmuBlock
    src = HERE / "bouncing_ball_fmu"
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "tree"
        (tree / "binaries" / "linux64").mkdir(parents=True)
        shutil.copy(src / "modelDescription.xml", tree)
        subprocess.run(["gcc", "-std=c99", "-O2", "-fPIC", "-shared",
                        f"-I{package.fmi_headers_dir()}", str(src / "bouncing_ball.c"), "-o",
                        str(tree / "binaries" / "linux64" / "bouncing_ball.so"), "-lm"],
                       check=True)
        fmu = Path(tmp) / "BouncingBall.fmu"
        with zipfile.ZipFile(fmu, "w") as zf:
            for f in sorted(tree.rglob("*")):
                if f.is_file():
                    zf.write(f, f.relative_to(tree).as_posix())
        d = Diagram()
        d.add(FmuBlock("ball", path=str(fmu), interface="model-exchange"))
        r = VariableStepSimulator(d, 0.001, 2.5, "rk45", options=step_options(
            "rk45", rtol=1e-10, atol=1e-12)).run()
        del d
    got = impacts(r, "ball")[:5]
    err = got - bounce_times(1.0, 9.81, 0.7, 5)
    print(f"bouncing ball FMU (Model Exchange, rk45, events on): max |bounce time error| "
          f"{np.max(np.abs(err)):.3g} s over {got.size} bounces")


def thermostat() -> None:
    r = run(HERE / "thermostat.yaml")
    got = impacts(r, "relay")
    want = 100 * math.log(20 / 9.5) + 100 * math.log(10.5 / 9.5) * np.arange(got.size)
    print(f"thermostat: {got.size} switchings, max |error| against the closed form "
          f"{np.max(np.abs(got - want)):.3g} s")
    fig, ax = plt.subplots(2, 1, figsize=(8, 4.5), sharex=True)
    ax[0].plot(r.t, r["room.y"], label="room above ambient")
    ax[0].axhspan(9.5, 10.5, color="0.9", label="hysteresis band")
    ax[0].set_ylabel("K")
    ax[0].legend()
    ax[1].plot(r.t, r["relay.y"], drawstyle="steps-post")
    ax[1].set_ylabel("heater")
    ax[1].set_xlabel("t (s)")
    fig.suptitle("Relay thermostat with hysteresis (rk45, events on)")
    fig.tight_layout()
    fig.savefig(IMG / "events_thermostat.png", dpi=90)
    plt.close(fig)


def stiff() -> None:
    r = run(HERE / "stiff_actuator.yaml")
    print(f"stiff loop with bdf: {r.meta['solver_stats']}")
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(r.t, r["plant.y"], label="plant (10 s)")
    ax.plot(r.t, r["act.y"], label="actuator (0.1 ms)", ls="--")
    ax.set_xlabel("t (s)")
    ax.legend()
    ax.set_title("Stiff actuator loop (bdf)")
    fig.tight_layout()
    fig.savefig(IMG / "events_stiff_actuator.png", dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    ball()
    ball_fmu()
    thermostat()
    stiff()
    sys.exit(0)

"""Model Exchange FMUs with events in variable-step runs: a bouncing ball FMU (state
events, built here from tests/data/fmu_bouncing_ball with gcc) against the closed form
and fmpy's CVode, and the time events of tests/data/fmu_types (``jump``: x += 1 at each)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("fmpy")

import blocks.std  # noqa: F401
from blocks.core.errors import DiagramError
from blocks.core.model.diagram import Diagram
from blocks.core.run.simulator import Simulator
from blocks.core.run.variable_step import VariableStepSimulator, step_options
from fmu.block import FmuBlock

DATA = Path(__file__).parent / "data"
BALL_SRC = Path(__file__).parents[1] / "examples" / "events" / "bouncing_ball_fmu"


def build(root: Path, folder: Path, source: str, name: str) -> Path:
    from test_fmu_import import compile_fmu
    return compile_fmu(root, "modelDescription.xml", source, "linux64", name, folder)


@pytest.fixture(scope="module")
def ball_fmu(tmp_path_factory) -> Path:
    return build(tmp_path_factory.mktemp("ball"), BALL_SRC, "bouncing_ball.c",
                 "bouncing_ball")


@pytest.fixture(scope="module")
def types_fmu(tmp_path_factory) -> Path:
    return build(tmp_path_factory.mktemp("types"), DATA / "fmu_types", "types.c", "types")


def ball_run(path, solver="rk45", **opts):
    d = Diagram()
    d.add(FmuBlock("ball", path=str(path), interface="model-exchange"))
    options = step_options(solver, **({"rtol": 1e-10, "atol": 1e-12} | opts))
    return VariableStepSimulator(d, 0.001, 2.5, solver, options=options).run()


def closed_form(n, h0=1.0, g=9.81, e=0.7):
    t = math.sqrt(2 * h0 / g)
    v, out = g * t, [t]
    for _ in range(n - 1):
        v *= e
        t += 2 * v / g
        out.append(t)
    return np.array(out)


def test_ball_fmu_passes_fmpys_validation(ball_fmu):
    from fmpy.validation import validate_fmu
    assert validate_fmu(str(ball_fmu)) == []


@pytest.mark.parametrize("solver", ["rk45", "bdf"])
def test_ball_fmu_bounce_times_match_closed_form(ball_fmu, solver):
    r = ball_run(ball_fmu, solver)
    got = np.array([e["t"] for e in r.meta["events"]])[:5]
    assert got.size == 5
    assert np.max(np.abs(got - closed_form(5))) < 1e-6
    assert r["ball.h"].min() > -1e-9


def test_ball_fmu_matches_fmpy_cvode(ball_fmu):
    import fmpy
    ref = fmpy.simulate_fmu(str(ball_fmu), stop_time=2.5, relative_tolerance=1e-10,
                            output_interval=1e-3)
    r = ball_run(ball_fmu)
    # between bounces both are the same parabola; around a bounce CVode's output
    # grid point may sit on either side of it (1 ms of 1.4 m/s)
    h = np.interp(r.t, ref["time"], ref["h"])
    assert np.median(np.abs(r["ball.h"] - h)) < 1e-6


def test_fixed_step_refuses_an_fmu_with_event_indicators(ball_fmu):
    d = Diagram()
    d.add(FmuBlock("ball", path=str(ball_fmu), interface="model-exchange"))
    with pytest.raises(DiagramError, match="needs events"):
        Simulator(d, 0.001, 1.0)


def test_time_events_of_a_model_exchange_fmu(types_fmu):
    """tests/data/fmu_types with jump: x += 1 at every time event (every 0.25 s)."""
    d = Diagram()
    d.add(FmuBlock("f", path=str(types_fmu), interface="model-exchange",
                   start_values="jump=true"))
    from blocks.core.model.block import REGISTRY
    d.add(REGISTRY["constant"]("zero", value=0.0))
    for port in ("u", "n", "b"):
        d.connect("zero.y", f"f.{port}")
    r = VariableStepSimulator(d, 0.01, 1.2, "rk45").run()
    got = [e["t"] for e in r.meta["events"]]
    assert np.allclose(got, [0.25, 0.5, 0.75, 1.0], atol=1e-9)
    tk = r.t
    expected = 0.5 + np.floor(tk / 0.25 + 1e-9)
    assert np.max(np.abs(r["f.y"] - expected)) < 1e-12


def test_completed_steps_and_step_events_of_a_model_exchange_fmu(types_fmu):
    """tests/data/fmu_types counts completedIntegratorStep calls (steps) and asks for a
    step event every `every` of them (counted in stepev at the event iteration)."""
    from blocks.core.model.block import REGISTRY
    d = Diagram()
    d.add(FmuBlock("f", path=str(types_fmu), interface="model-exchange",
                   start_values="every=3"))
    d.add(REGISTRY["sine"]("u"))
    d.add(REGISTRY["constant"]("zero", value=0.0))
    d.connect("u.y", "f.u")
    for port in ("n", "b"):
        d.connect("zero.y", f"f.{port}")
    r = VariableStepSimulator(d, 0.01, 1.0, "rk45").run()
    stats = r.meta["solver_stats"]
    steps, stepev = int(r["f.steps"][-1]), int(r["f.stepev"][-1])
    assert steps == stats["steps"] > 6
    assert stepev == steps // 3

"""Zero-crossing events in variable-step runs, against closed forms."""
import math
from pathlib import Path

import numpy as np
import pytest

import blocks.std  # noqa: F401 (registers the std blocks)
from blocks.core.errors import DiagramError
from blocks.core.model.block import REGISTRY
from blocks.core.model.diagram import Diagram
from blocks.core.run.simulator import Simulator
from blocks.core.run.variable_step import VariableStepSimulator, step_options

H0, G, E = 10.0, 9.81, 0.8


def ball_diagram():
    d = Diagram()
    d.add(REGISTRY["bouncing_ball"]("ball", h0=H0, g=G, e=E))
    return d


def closed_form_bounces(n):
    t = math.sqrt(2 * H0 / G)
    v = G * t
    out = [t]
    for _ in range(n - 1):
        v *= E
        t += 2 * v / G
        out.append(t)
    return np.array(out)


def impacts(result, name="ball"):
    return np.array([e["t"] for e in result.meta["events"] if name in e["blocks"]])


@pytest.mark.parametrize("solver", ["rk45", "dop853", "bdf"])
def test_bouncing_ball_bounce_times_match_closed_form(solver):
    sim = VariableStepSimulator(ball_diagram(), 0.01, 9.0, solver,
                                options=step_options(solver, rtol=1e-10, atol=1e-12))
    r = sim.run()
    got = impacts(r)[:5]
    assert got.size == 5
    assert np.max(np.abs(got - closed_form_bounces(5))) < 1e-6
    assert r["ball.h"].min() >= -1e-9  # never through the floor on the log grid


def test_bouncing_ball_without_located_events_is_late():
    """events: false applies the impact at the end of the step that saw it."""
    sim = VariableStepSimulator(ball_diagram(), 0.01, 9.0, "rk45",
                                options=step_options("rk45", events=False, max_step=0.01))
    got = impacts(sim.run())[:5]
    err = got - closed_form_bounces(5)
    assert np.all(err >= 0) and err.max() > 1e-4  # up to a step late, and it adds up


def test_fixed_step_refuses_a_block_that_needs_events():
    with pytest.raises(DiagramError, match="needs events"):
        Simulator(ball_diagram(), 0.01, 1.0)


def thermostat():
    """x = room temperature above ambient; heater 20 K/100 s; thermostat at 10 K +- 0.5."""
    d = Diagram()
    d.add(REGISTRY["constant"]("set", value=10.0))
    d.add(REGISTRY["sum"]("err", signs="+-"))
    d.add(REGISTRY["relay"]("relay", on_point=0.5, off_point=-0.5))
    d.add(REGISTRY["transfer_fcn"]("room", num=[20.0], den=[100.0, 1.0]))
    for a, b in (("set.y", "err.u1"), ("room.y", "err.u2"), ("err.y", "relay.u"),
                 ("relay.y", "room.u")):
        d.connect(a, b)
    return d


@pytest.mark.parametrize("solver, rtol", [("dop853", 1e-13), ("rk45", 1e-10)])
def test_relay_thermostat_switching_times_match_closed_form(solver, rtol):
    tol = 1e-9
    opts = step_options(solver, rtol=rtol, atol=1e-13, event_tol=tol)
    r = VariableStepSimulator(thermostat(), 0.1, 140.0, solver, options=opts).run()
    got = impacts(r, "relay")
    first = 100 * math.log(20 / 9.5)  # 0 -> 10.5 K towards 20 K
    period = 100 * math.log(10.5 / 9.5)  # 10.5 -> 9.5 towards 0, and 9.5 -> 10.5 towards 20
    want = first + period * np.arange(got.size)
    assert got.size >= 6
    if solver == "dop853":  # integration error far below the event tolerance:
        # each switching is within event_tol of the closed form from the one before
        assert abs(got[0] - first) < tol
        assert np.max(np.abs(np.diff(got) - period)) < tol
        assert np.max(np.abs(got - want)) < got.size * tol  # the lateness adds up
        # absolute times too: the secant step after the bisection applies each event a
        # few ulps past its crossing, so the lateness no longer carries into later ones
        err = got - want
        assert np.all(err > -1e-11)
        assert np.all(np.abs(err) < tol)
    else:  # rk45: the temperature's integration error / its slope dominates
        assert np.max(np.abs(got - want)) < 1e-7
    on = r["relay.y"]
    assert on[0] == 1.0 and set(np.unique(on)) == {0.0, 1.0}


@pytest.mark.parametrize("backend", ["python", "c"])
def test_relay_fixed_step_switches_at_the_step_after_the_crossing(backend):
    r = Simulator(thermostat(), 0.1, 140.0, backend=backend).run()
    y, x = r["relay.y"], r["room.y"]
    k = int(np.argmax(y == 0.0))  # first step off: the first step with x >= 10.5
    assert x[k] >= 10.5 and x[k - 1] < 10.5
    # every later sample: on below 9.5, off above 10.5, else as the sample before (numpy)
    e = 10.0 - x
    want = np.empty_like(y)
    was = 1.0
    for i, ei in enumerate(e):
        was = 1.0 if ei >= 0.5 else 0.0 if ei <= -0.5 else was
        want[i] = was
    np.testing.assert_array_equal(y, want)


def test_saturation_in_a_loop_switches_mode_at_the_limit():
    """integrator fed by saturation(sine): the integral of the clipped sine, exactly."""
    d = Diagram()
    d.add(REGISTRY["sine"]("s", amplitude=2.0, frequency=1 / (2 * math.pi)))
    d.add(REGISTRY["saturation"]("sat", lower=-1.0, upper=1.0))
    d.add(REGISTRY["integrator"]("i"))
    d.connect("s.y", "sat.u")
    d.connect("sat.y", "i.u")
    opts = step_options("rk45", rtol=1e-10, atol=1e-12)
    r = VariableStepSimulator(d, 0.01, 3.0, "rk45", options=opts).run()
    ts = math.asin(0.5)  # 2 sin t = 1
    t = r.t
    exact = np.where(t < ts, 2 * (1 - np.cos(t)),
                     np.where(t < math.pi - ts, 2 * (1 - math.cos(ts)) + (t - ts),
                              2 * (1 - math.cos(ts)) + (math.pi - 2 * ts)
                              + 2 * (math.cos(math.pi - ts) - np.cos(t))))
    assert np.max(np.abs(r["i.y"] - exact)) < 1e-8
    assert [round(e["t"], 9) for e in r.meta["events"]] == [round(ts, 9), round(math.pi - ts, 9)]


def test_switch_and_compare_switch_where_the_control_crosses():
    """switch(u1 = 1, u2 = sine, u3 = -1) and compare_to_constant(sine >= 0.5) into
    integrators: the integrals of the exact square waves (crossings at asin(0.5))."""
    d = Diagram()
    d.add(REGISTRY["sine"]("s", frequency=1 / (2 * math.pi)))
    d.add(REGISTRY["constant"]("one", value=1.0))
    d.add(REGISTRY["constant"]("minus", value=-1.0))
    d.add(REGISTRY["switch"]("sw", threshold=0.5))
    d.add(REGISTRY["compare_to_constant"]("cmp", operator=">=", constant=0.5))
    d.add(REGISTRY["integrator"]("i"))
    d.add(REGISTRY["integrator"]("j"))
    for a, b in (("one.y", "sw.u1"), ("s.y", "sw.u2"), ("minus.y", "sw.u3"), ("sw.y", "i.u"),
                 ("s.y", "cmp.u"), ("cmp.y", "j.u")):
        d.connect(a, b)
    opts = step_options("rk45", rtol=1e-10, atol=1e-12)
    r = VariableStepSimulator(d, 0.01, 4.0, "rk45", options=opts).run()
    a, b = math.asin(0.5), math.pi - math.asin(0.5)
    inside = np.clip(r.t, a, b) - a  # time spent with sin t >= 0.5
    assert np.max(np.abs(r["j.y"] - inside)) < 1e-8
    assert np.max(np.abs(r["i.y"] - (2 * inside - r.t))) < 1e-8
    assert len(r.meta["events"]) == 2


@pytest.mark.parametrize("command", [["fmu", "export"], ["ssp"], ["optimize"]])
def test_a_variable_step_diagram_where_a_fixed_step_is_needed_is_a_message(cli, tmp_path,
                                                                             command):
    """An exported FMU, an SSP part and a batch step with a fixed-step solver: a
    variable-step diagram gets a message saying so and what to set, not a traceback."""
    path = Path(__file__).parents[1] / "examples" / "events" / "thermostat.yaml"
    args = {"fmu": ["--out", tmp_path], "ssp": ["-o", tmp_path / "t.ssp"],
            "optimize": ["--param", "relay.on_point=0.1:1", "--cost", "ise(room.y)",
                         "--out", tmp_path]}[command[0]]
    code, out, err = cli(*command, path, *args)
    assert code == 2, err
    assert "variable-step" in err and "simulation.solver=rk4" in err
    assert "Traceback" not in err

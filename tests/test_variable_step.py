"""Variable-step solvers (rk45, dop853, bdf) against closed forms and scipy's Radau."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import blocks.std  # noqa: F401 (registers the std blocks)
from blocks.app.runner import simulator_for
from blocks.core.errors import DiagramError, UserError
from blocks.core.load.loader import load
from blocks.core.model.block import REGISTRY
from blocks.core.model.diagram import Diagram
from blocks.core.run.variable_step import VariableStepSimulator, step_options


def lag():
    d = Diagram()
    d.add(REGISTRY["step"]("r", t_step=0.0, initial=0.0, final=1.0))
    d.add(REGISTRY["transfer_fcn"]("p", num=[1.0], den=[2.0, 1.0]))
    d.connect("r.y", "p.u")
    return d


@pytest.mark.parametrize("solver", ["rk45", "dop853", "bdf"])
def test_first_order_lag_matches_closed_form(solver):
    sim = VariableStepSimulator(lag(), 0.01, 5.0, solver, options=step_options(
        solver, rtol=1e-9, atol=1e-12))
    r = sim.run()
    assert r.t.size == 501 and r.t[-1] == pytest.approx(5.0)
    assert np.max(np.abs(r["p.y"] - (1 - np.exp(-r.t / 2)))) < 1e-7
    stats = r.meta["solver_stats"]
    assert stats["derivative_evaluations"] > 0 and stats["steps"] < 500


def stiff_loop():
    """u = 2 (1 - y); actuator 1/(1e-4 s + 1); plant 1/(10 s + 1)."""
    d = Diagram()
    d.add(REGISTRY["step"]("r", t_step=0.0, initial=0.0, final=1.0))
    d.add(REGISTRY["sum"]("e", signs="+-"))
    d.add(REGISTRY["gain"]("k", k=2.0))
    d.add(REGISTRY["transfer_fcn"]("act", num=[1.0], den=[1e-4, 1.0]))
    d.add(REGISTRY["transfer_fcn"]("plant", num=[1.0], den=[10.0, 1.0]))
    for w in ("r.y -> e.u1", "plant.y -> e.u2", "e.y -> k.u", "k.y -> act.u",
              "act.y -> plant.u"):
        d.connect(*(s.strip() for s in w.split("->")))
    return d


def test_stiff_loop_with_bdf_matches_radau():
    sim = VariableStepSimulator(stiff_loop(), 0.1, 100.0, "bdf",
                                options=step_options("bdf", rtol=1e-8, atol=1e-10))
    r = sim.run()
    def f(t, x):
        u = 2.0 * (1.0 - x[1])
        return [(u - x[0]) / 1e-4, (x[0] - x[1]) / 10.0]
    ref = solve_ivp(f, (0, 100), [0.0, 0.0], method="Radau", rtol=1e-10, atol=1e-12,
                    t_eval=r.t, dense_output=True)
    assert np.max(np.abs(r["plant.y"] - ref.y[1])) < 1e-6
    assert np.max(np.abs(r["act.y"] - ref.y[0])) < 1e-6
    # an explicit pair would need ~1e6 evaluations (stability bound 1e-4 s over 100 s)
    assert r.meta["solver_stats"]["derivative_evaluations"] < 20000


def test_discrete_hits_are_breakpoints():
    """A zoh sampling a ramp every 0.25 s feeds an integrator: exact staircase integral."""
    d = Diagram()
    d.add(REGISTRY["clock"]("c"))
    d.add(REGISTRY["zoh"]("h", period=0.25))
    d.add(REGISTRY["integrator"]("i"))
    d.connect("c.y", "h.u")
    d.connect("h.y", "i.u")
    r = VariableStepSimulator(d, 0.05, 2.0, "rk45").run()
    held = np.floor(r.t / 0.25 + 1e-9) * 0.25
    exact = np.array([sum(0.25 * 0.25 * k for k in range(int(np.floor(t / 0.25 + 1e-9))))
                      for t in r.t]) + held * (r.t - held)
    assert np.max(np.abs(r["i.y"] - exact)) < 1e-9


def test_bad_solver_options_are_named():
    with pytest.raises(DiagramError, match="did you mean"):
        step_options("rk46")
    with pytest.raises(DiagramError, match="simulation.rtol must be a number > 0"):
        step_options("rk45", rtol=0)
    with pytest.raises(DiagramError, match="simulation.atol must be a number > 0"):
        step_options("rk45", atol=-1e-3)
    with pytest.raises(DiagramError, match="simulation.max_step"):
        step_options("bdf", max_step="x")
    with pytest.raises(DiagramError, match="solver rk4 takes the fixed step"):
        step_options("rk4", rtol=1e-6)
    with pytest.raises(DiagramError, match="batches"):
        VariableStepSimulator(lag(), 0.01, 1.0, "rk45", lanes=3)
    with pytest.raises(DiagramError, match="solver rk4 is fixed-step: run it with .*Simulator"):
        VariableStepSimulator(lag(), 0.01, 1.0, "rk4")


def test_diagram_option_errors_name_the_key(tmp_path):
    text = open("diagrams/anfsmc_dive_5m.yaml").read()
    path = tmp_path / "d.yaml"
    path.write_text(text)
    df = load(path, overrides=["simulation.solver=rk45", "simulation.rtol=-1"])
    with pytest.raises(UserError, match="simulation.rtol must be a number > 0"):
        simulator_for(df)


def test_rk45_dive_matches_rk4_with_fewer_evaluations():
    over = ["simulation.t_end=8"]
    ref = simulator_for(load("diagrams/anfsmc_dive_5m.yaml", overrides=over)).run()
    df = load("diagrams/anfsmc_dive_5m.yaml", overrides=over + [
        "simulation.solver=rk45", "simulation.rtol=1e-8", "simulation.atol=1e-10"])
    r = simulator_for(df).run()
    assert np.max(np.abs(r["plant.z"] - ref["plant.z"])) < 1e-6
    assert r.meta["solver_stats"]["derivative_evaluations"] < 4 * 8000  # rk4: 4 per step


def test_counts_are_per_run():
    sim = VariableStepSimulator(lag(), 0.01, 1.0, "rk45")
    first = sim.run().meta["solver_stats"]["derivative_evaluations"]
    assert sim.run().meta["solver_stats"]["derivative_evaluations"] == first


def test_run_writes_the_counts_into_the_json(tmp_path):
    import json
    from blocks.app.runner import check_file, run_file
    df = load("examples/events/stiff_actuator.yaml", overrides=["simulation.t_end=5"])
    summary = run_file(df, tmp_path)
    assert "derivative evaluations" in summary
    meta = json.loads((tmp_path / "stiff_actuator.json").read_text())
    assert meta["solver_stats"]["solver"] == "bdf"
    assert meta["solver_stats"]["derivative_evaluations"] > 0
    text, _ = check_file(df)
    assert "variable step: rtol 1e-08" in text


def test_a_step_between_log_points_is_a_breakpoint():
    """integrator of a step at 1.2345 s (not on the grid): exactly max(t - 1.2345, 0)."""
    d = Diagram()
    d.add(REGISTRY["step"]("s", t_step=1.2345, initial=0.0, final=1.0))
    d.add(REGISTRY["staircase"]("st", times=[0.0, 0.77], values=[0.0, 2.0]))
    d.add(REGISTRY["integrator"]("i"))
    d.add(REGISTRY["integrator"]("j"))
    d.connect("s.y", "i.u")
    d.connect("st.y", "j.u")
    r = VariableStepSimulator(d, 0.1, 3.0, "rk45").run()
    # the sources switch 1e-9 * t early (blocks.std.sources.switch_time: a switch written
    # as a multiple of dt stays on its step); without the breakpoint: ~rtol
    assert np.max(np.abs(r["i.y"] - np.maximum(r.t - 1.2345, 0.0))) < 1.3e-9
    assert np.max(np.abs(r["j.y"] - 2 * np.maximum(r.t - 0.77, 0.0))) < 2.5e-9


def test_an_unknown_solver_in_a_diagram_gets_a_suggestion(tmp_path):
    with pytest.raises(UserError, match=r"'dop835' is not one of .*did you mean 'dop853'"):
        load("examples/events/thermostat.yaml", overrides=["simulation.solver=dop835"])


from hypothesis import given, strategies as st  # noqa: E402


@given(st.floats(allow_nan=True, allow_infinity=True))
def test_tolerances_are_accepted_exactly_when_positive_and_finite(value):
    ok = value > 0 and np.isfinite(value) and value >= 100 * np.finfo(float).eps
    try:
        opts = step_options("rk45", rtol=value, atol=value)
    except DiagramError as exc:
        assert not ok and "simulation." in str(exc)
    else:
        assert ok and opts.rtol == value and opts.atol == value

"""Variable-step runs on the C backend: the compiled derivative function."""
import math

import numpy as np
import pytest

import blocks.std  # noqa: F401 (registers the std blocks)
from blocks.core.model.block import REGISTRY, Block
from blocks.core.model.diagram import Diagram
from blocks.core.run.variable_step import VariableStepSimulator, step_options

K = 2.0


def loop(extra=None):
    """y' = K (r - y), r a unit step at 0.5 s (closed form 1 - exp(-K (t - 0.5)))."""
    d = Diagram()
    d.add(REGISTRY["step"]("r", t_step=0.5, initial=0.0, final=1.0))
    d.add(REGISTRY["sum"]("e", signs="+-"))
    d.add(extra("k") if extra else REGISTRY["gain"]("k", k=K))
    d.add(REGISTRY["integrator"]("i"))
    for a, b in (("r.y", "e.u1"), ("i.y", "e.u2"), ("e.y", "k.u"), ("k.y", "i.u")):
        d.connect(a, b)
    return d


def run(d, backend, solver="rk45"):
    sim = VariableStepSimulator(d, 0.01, 3.0, solver, backend=backend,
                                options=step_options(solver, rtol=1e-10, atol=1e-12))
    return sim, sim.run()


@pytest.mark.parametrize("solver", ["rk45", "dop853", "bdf"])
def test_linear_loop_on_c_equals_python_and_the_closed_form(solver):
    sim_c, c = run(loop(), "c", solver)
    _, p = run(loop(), "python", solver)
    assert sim_c.backend_note == "" and len(sim_c.c_rhs_sources) == 1
    for name in p.signals:  # the same arithmetic in C: equal to round-off
        np.testing.assert_allclose(c[name], p[name], rtol=1e-12, atol=1e-15)
    assert c.meta["solver_stats"]["steps"] == p.meta["solver_stats"]["steps"]
    want = np.where(c.t > 0.5, 1 - np.exp(-K * np.clip(c.t - 0.5, 0, None)), 0.0)
    assert np.max(np.abs(c["i.y"] - want)) < 1e-8


class PyGain(Block):
    """y = K u through float(): no C form."""
    type_name = "test_rhs_python_gain"
    params = {}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")

    def output(self, t, x, u):
        return (K * math.fsum([float(u[0])]),)


def test_a_block_without_c_form_falls_back_to_python_and_says_so():
    sim, c = run(loop(PyGain), "c")
    assert "'k'" in sim.backend_note and "no C form" in sim.backend_note
    _, p = run(loop(PyGain), "python")
    np.testing.assert_array_equal(c["i.y"], p["i.y"])


def switching_runs(diagram, solver, t_end, **opts):
    out = []
    for backend in ("python", "c"):
        sim = VariableStepSimulator(diagram(), 0.1, t_end, solver, backend=backend,
                                    options=step_options(solver, **opts))
        out.append((sim, sim.run()))
    return out


@pytest.mark.parametrize("solver", ["rk45", "dop853"])
def test_moded_blocks_on_c_equal_python_with_one_function_per_mode(solver):
    """The bouncing ball (derivatives in a mode) and the thermostat (a relay held in S)."""
    import test_events as ev
    for diagram, name, t_end in ((ev.ball_diagram, "ball", 9.0), (ev.thermostat, "relay", 140.0)):
        (_, p), (sim, c) = switching_runs(diagram, solver, t_end, rtol=1e-10, atol=1e-12)
        assert sim.backend_note == "" and len(sim.c_rhs_sources) >= 1
        np.testing.assert_allclose(ev.impacts(c, name), ev.impacts(p, name), rtol=1e-12)
        for s in p.signals:
            np.testing.assert_allclose(c[s], p[s], rtol=1e-12, atol=1e-12)


def test_dive_rk45_on_c_equals_python():
    """The shipped 5 m dive (a moded saturation in the loop) with rk45 on both backends."""
    from blocks.app.runner import simulator_for
    from blocks.core.load.loader import load
    over = ["simulation.solver=rk45", "simulation.rtol=1e-8", "simulation.atol=1e-10",
            "simulation.t_end=10"]
    sims = [simulator_for(load("diagrams/anfsmc_dive_5m.yaml",
                               overrides=over + [f"simulation.backend={b}"]))
            for b in ("python", "c")]
    p, c = (s.run() for s in sims)
    assert sims[1].backend_note == "" and sims[1].c_rhs_sources
    assert c.meta["solver_stats"]["steps"] == p.meta["solver_stats"]["steps"]
    for s in p.signals:
        scale = max(1.0, float(np.max(np.abs(p[s]))))
        assert np.max(np.abs(c[s] - p[s])) <= 1e-12 * scale, s


def clipped_sine():
    d = Diagram()
    d.add(REGISTRY["sine"]("s", amplitude=2.0, frequency=1 / (2 * math.pi)))
    d.add(REGISTRY["saturation"]("sat", lower=-1.0, upper=1.0))
    d.add(REGISTRY["integrator"]("i"))
    d.connect("s.y", "sat.u")
    d.connect("sat.y", "i.u")
    return d


def test_saturation_modes_each_get_a_compiled_function_and_the_exact_integral():
    """Linear, upper, linear again: two mode combinations, two C functions."""
    sim, c = run(clipped_sine(), "c")
    assert sim.backend_note == "" and len(sim.c_rhs_sources) == 2
    ts = math.asin(0.5)  # 2 sin t = 1
    t = c.t
    exact = np.where(t < ts, 2 * (1 - np.cos(t)),
                     np.where(t < math.pi - ts, 2 * (1 - math.cos(ts)) + (t - ts),
                              2 * (1 - math.cos(ts)) + (math.pi - 2 * ts)
                              + 2 * (math.cos(math.pi - ts) - np.cos(t))))
    assert np.max(np.abs(c["i.y"] - exact)) < 1e-8
    _, p = run(clipped_sine(), "python")
    np.testing.assert_allclose(c["i.y"], p["i.y"], rtol=1e-12, atol=1e-15)

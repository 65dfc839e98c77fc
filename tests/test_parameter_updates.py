"""Simulator.set_parameters: a change between runs gives what a new load with --set gives."""
from __future__ import annotations

import numpy as np
import pytest

import blocks  # noqa: F401
from blocks.app.runner import simulator_for
from blocks.core.errors import UserError
from blocks.core.load.loader import load

SMALL = "tests/data/small.yaml"
DIVE = "diagrams/anfsmc_dive_5m.yaml"
SHORT = ["simulation.t_end=2"]


def _sim(path, overrides, backend):
    df = load(path, overrides)
    df.simulation["backend"] = backend
    return simulator_for(df), int(df.simulation["seed"])


def _equal(a, b) -> bool:
    return a.signals.keys() == b.signals.keys() and all(
        np.array_equal(a.signals[n], b.signals[n]) for n in a.signals)


CASES = [
    (SMALL, [], "g.num=[2.5]", "rebuilt"),          # transfer_fcn: matrices derived in setup
    (SMALL, [], "k.k=3.5", "in_place"),             # a plain gain
    (DIVE, SHORT, "ctrl.d=0.3", "rebuilt"),         # the fuzzy switch, derived in setup
    (DIVE, SHORT, "ctrl.Kp=8", "in_place"),         # a float and an initial state
    (DIVE, SHORT, "ctrl.Kp=6", "in_place"),         # and Kp_min, which setup fills in
    (DIVE, SHORT, "plant.u0=1.7", "in_place"),      # an expression block's attribute
]


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("path,base,change,how", CASES)
def test_same_as_a_new_load(path, base, change, how, backend):
    sim, seed = _sim(path, base, backend)
    before = sim.run(seed=seed)
    done = sim.set_parameters([change])
    assert done[how] == [change.split(".")[0]]
    after = sim.run(seed=seed)
    ref_sim, ref_seed = _sim(path, base + [change], backend)  # the independent reference
    ref = ref_sim.run(seed=ref_seed)
    assert _equal(after, ref)
    assert not _equal(before, ref)  # the change matters: the check can fail
    if backend == "c":
        # a float set in place reuses the traced and compiled loop; a rebuilt block traces
        assert sim.c_timing["reused"] is (how == "in_place")


def test_mapping_and_back_again():
    sim, seed = _sim(SMALL, [], "python")
    first = sim.run(seed=seed)
    sim.set_parameters({"g.num": [2.5], "k.k": "3.5/2"})
    ref, _ = _sim(SMALL, ["g.num=[2.5]", "k.k=1.75"], "python")
    assert _equal(sim.run(seed=seed), ref.run(seed=seed))
    sim.set_parameters({"g.num": [1.0], "k.k": 2.0})
    assert _equal(sim.run(seed=seed), first)


def test_plain_float_does_not_recompile():
    sim, seed = _sim(SMALL, [], "c")
    sim.run(seed=seed)
    prepared = sim._c_prepared
    for k in (1.5, 2.5, 3.0):
        sim.set_parameters({"k.k": k})
        sim.run(seed=seed)
        assert sim.c_timing["reused"] and sim.c_timing["trace"] == 0.0
        assert not sim.c_timing["compiled"] and sim._c_prepared is prepared


def test_named_parameters_in_expressions(tmp_path):
    f = tmp_path / "named.yaml"
    f.write_text("parameters: {K: 2.0}\n"
                 "blocks:\n  c: {type: constant, value: 1.0}\n  k: {type: gain, k: K}\n"
                 "wires: [c.y -> k.u]\nsimulation: {t_end: 0.1, dt: 0.01}\n")
    sim, _ = _sim(f, [], "python")
    sim.set_parameters(["k.k=K*3"])
    assert np.all(sim.run().signals["k.y"] == 6.0)
    with pytest.raises(UserError, match="params.K is not a block parameter"):
        sim.set_parameters(["params.K=3"])


def test_structural_change_is_refused():
    sim, seed = _sim(SMALL, [], "python")
    first = sim.run(seed=seed)
    with pytest.raises(UserError) as err:
        sim.set_parameters(["k.k=5", "g.den=[1, 2, 1]"])
    text = str(err.value)
    assert "continuous states of block 'g'" in text and "new Simulator" in text
    assert _equal(sim.run(seed=seed), first)  # nothing changed, the gain neither
    with pytest.raises(UserError, match="type of block 'k' cannot change"):
        sim.set_parameters(["k.type=constant"])


@pytest.mark.parametrize("change", ["k.k=fast", "k.k=[1, 2", "sat.lower=nan", "k.kk=2",
                                    "kk.k=2", "g.den=[0, 0]"])
def test_messages_are_the_loaders(change):
    with pytest.raises(UserError) as loaded:
        load(SMALL, [change])
    sim, _ = _sim(SMALL, [], "python")
    with pytest.raises(UserError) as changed:
        sim.set_parameters([change])
    if change.startswith("kk."):  # the loader names the file; a Simulator its diagram
        assert "no block named 'kk'" in str(changed.value)
        assert str(changed.value).startswith(f"--set '{change}'")
    elif change.startswith("g.den"):  # an error of the whole block: at its line
        assert changed.value.message == loaded.value.message
        assert (changed.value.loc.file, changed.value.loc.line) == \
            (loaded.value.loc.file, loaded.value.loc.line)
    else:
        assert str(changed.value) == str(loaded.value)


VECTOR = """\
blocks:
  c: {type: constant, value: [2.0, -3.0, 0.5]}
  sat: {type: saturation, lower: [-1, -2, -1], upper: [1, 2, 0.25]}
  g: {type: gain, k: 2.0}
wires: [c.y -> sat.u, sat.y -> g.u]
simulation: {t_end: 0.05, dt: 0.01}
"""


@pytest.mark.parametrize("backend", ["python", "c"])
def test_vector_limits_derived_in_setup(tmp_path, backend):
    f = tmp_path / "vector.yaml"
    f.write_text(VECTOR)
    sim, _ = _sim(f, [], backend)
    first = sim.run()
    change = "sat.upper=[1.5, 2.5, 0.4]"
    sim.set_parameters([change])
    ref, _ = _sim(f, [change], backend)
    got, want = sim.run(), ref.run()
    assert _equal(got, want) and not _equal(first, want)
    np.testing.assert_array_equal(got["g.y[1]"], 3.0)  # 2 * min(2, 1.5): the new limit
    with pytest.raises(UserError, match="widths of block 'sat'|width"):
        sim.set_parameters(["sat.upper=[1, 2]"])


def test_a_block_inside_a_subsystem_and_a_batch(tmp_path):
    """A block inside a subsystem, by its path; its expressions see the subsystem's
    parameters. Reference: the subsystem's file with the values written in it."""
    import shutil
    shutil.copytree("diagrams/subsystems", tmp_path / "subsystems")
    shutil.copy("diagrams/anfsmc_dive_5m_sub.yaml", tmp_path)
    top = tmp_path / "anfsmc_dive_5m_sub.yaml"
    sim, _ = _sim(top, SHORT, "python")
    sim.set_parameters({"auto.ctrl.d": 0.3, "auto.stern.upper": "limit/2"})
    sub = tmp_path / "subsystems" / "anfsmc_autopilot.yaml"
    text = sub.read_text()
    text = text.replace("ctrl:  {type: anfsmc, period: period}",
                        "ctrl:  {type: anfsmc, period: period, d: 0.3}")
    text = text.replace("upper: limit}", "upper: limit/2}")
    sub.write_text(text)
    ref, _ = _sim(top, SHORT, "python")
    assert _equal(sim.run(), ref.run())
    df = load(SMALL, [])
    batch = simulator_for(df, lanes=3)
    batch.set_parameters({"k.k": 3.5})  # a batch's loop holds floats as constants: built again
    single, _ = _sim(SMALL, ["k.k=3.5"], "python")
    np.testing.assert_array_equal(batch.run(seeds=[0, 0, 0])["k.y"][1], single.run()["k.y"])


def test_a_value_given_then_taken_back_follows_setup_again():
    """Kp_max given (even equal to what setup derives), then not given: it follows Kp."""
    sim, seed = _sim(DIVE, SHORT, "python")
    derived = sim.diagram.blocks["ctrl"].param_values["Kp_max"]
    sim.set_parameters({"ctrl.Kp_max": derived})
    sim.set_parameters({"ctrl.Kp_max": None, "ctrl.Kp": 20.0})
    assert sim.diagram.blocks["ctrl"].Kp_max == 40.0
    ref, _ = _sim(DIVE, SHORT + ["ctrl.Kp=20"], "python")
    assert _equal(sim.run(seed=seed), ref.run(seed=seed))


@pytest.mark.parametrize("key", ["k", "", "k..k", ".k"])
def test_a_key_without_block_and_parameter_says_so(key):
    sim, _ = _sim(SMALL, [], "python")
    with pytest.raises(UserError, match="names no block parameter: write BLOCK.PARAM") as err:
        sim.set_parameters({key: 1.0})
    if key == "k":  # a block's name alone: its parameters are named
        assert "block 'k' has parameters k" in str(err.value)

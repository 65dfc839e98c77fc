"""Step and time events of a Model Exchange FMU driven from the C backend's loop.

tests/data/fmu_relay (built here with gcc, FMI 2.0 and 3.0 from one source)
is a relay: x' = s u with s = +1 or -1; at completedIntegratorStep it asks
for an event once x reaches hi (rising) or lo (falling), and the event flips
s. With u, hi, lo and dt powers of two x lands exactly on hi and lo, so the
run is the closed-form triangle wave tri(u t) with no round-off. References:
that closed form, and the same diagram on the Python backend through fmpy's
functions (``DIVESIM_FMU_C=0``), which the C loop must equal bit for bit.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("fmpy")

import blocks  # noqa: F401  (registers the block types)
from blocks.app.runner import c_callback_notes
from blocks.batch.variants import build_chunk
from blocks.core import Simulator
from blocks.core.errors import SimulationError
from blocks.core.load.loader import load

RELAY = Path(__file__).parent / "data" / "fmu_relay"
DT = 1.0 / 64


pytestmark = pytest.mark.usefixtures("private_c_cache")


@pytest.fixture(scope="module")
def relays(tmp_path_factory) -> dict[str, Path]:
    from test_fmu_import import compile_fmu
    return {"2.0": compile_fmu(tmp_path_factory.mktemp("r2"), "modelDescription.xml",
                               "relay.c", "linux64", "relay", RELAY),
            "3.0": compile_fmu(tmp_path_factory.mktemp("r3"), "modelDescription3.xml",
                               "relay.c", "x86_64-linux", "relay", RELAY)}


def diagram_file(tmp_path, fmu, u=1.0, starts="{}", dt=DT, t_end=5.0) -> Path:
    path = tmp_path / "relay.yaml"
    path.write_text(
        "blocks:\n"
        f"  u: {{type: constant, value: {u}}}\n"
        f"  relay: {{type: fmu, path: '{fmu}', interface: model-exchange, "
        f"start_values: {starts}}}\n"
        "wires:\n  - u.y -> relay.u\n"
        f"simulation: {{t_end: {t_end}, dt: {dt}, solver: rk4}}\n")
    return path


def run(diagram, backend, driver="1", lanes=None, dt=DT, t_end=5.0):
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("DIVESIM_FMU_C", driver)
        sim = Simulator(diagram, dt, t_end, "rk4", log_every=1, lanes=lanes, backend=backend)
        return sim.run(), sim


def tri(phase):
    """The triangle wave between 0 and 1 rising from 0 at phase 0, period 2."""
    p = np.mod(phase, 2.0)
    return np.where(p <= 1.0, p, 2.0 - p)


def test_the_relay_fmus_pass_fmpys_validation(relays):
    from fmpy.validation import validate_fmu
    for fmu in relays.values():
        assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_step_events_from_c_equal_the_python_backend_and_the_closed_form(version, relays,
                                                                          tmp_path):
    d = load(diagram_file(tmp_path, relays[version])).diagram
    ref, _ = run(d, "python", driver="0")  # through fmpy's functions
    c, sim = run(d, "c")
    assert sim.c_python_only == {} and c_callback_notes(sim) == []  # no fallback
    for name in ref.names:
        np.testing.assert_array_equal(c[name], ref[name], err_msg=name)
    t = c.t
    np.testing.assert_array_equal(c["relay.x"], tri(t))  # exact: every value is k/64
    # s flips at each integer t (the output after the event at that step)
    np.testing.assert_array_equal(c["relay.s"], np.where(np.mod(np.floor(t), 2) == 0, 1, -1))
    np.testing.assert_array_equal(c["relay.switches"], np.floor(t))
    assert c["relay.switches"][-1] == 5


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_time_events_after_and_before_step_events(version, relays, tmp_path):
    # tick 0.25: the first step event (t = 1) starts time events every 0.25 s;
    # tick -0.25: they run from the start (announced at initialization)
    for tick, start in ((0.25, 1.0), (-0.25, 0.0)):
        d = load(diagram_file(tmp_path, relays[version], starts=f"{{tick: {tick}}}")).diagram
        ref, _ = run(d, "python", driver="0")
        c, sim = run(d, "c")
        assert sim.c_python_only == {}
        for name in ref.names:
            np.testing.assert_array_equal(c[name], ref[name], err_msg=name)
        expected = np.where(c.t >= start, np.floor((c.t - start) / 0.25), 0.0)
        np.testing.assert_array_equal(c["relay.ticks"], expected)
        np.testing.assert_array_equal(c["relay.x"], tri(c.t))  # time events change no x


def test_a_batch_has_one_instance_per_lane(relays, tmp_path):
    path = diagram_file(tmp_path, relays["2.0"])
    df = load(path)
    us = np.array([1.0, 0.5, 2.0])
    diagram = build_chunk(df.data, df.path, {"u.value": us})
    batch, sim = run(diagram, "c", lanes=3)
    assert sim.c_python_only == {}
    python, _ = run(diagram, "python", driver="0", lanes=3)  # FmuBlock's per-lane loop
    for lane, u in enumerate(us):
        single, _ = run(load(path, [f"u.value={u}"]).diagram, "python", driver="0")
        for port in ("x", "s", "switches"):
            np.testing.assert_array_equal(batch[f"relay.{port}"][lane], single[f"relay.{port}"])
            np.testing.assert_array_equal(python[f"relay.{port}"][lane],
                                          single[f"relay.{port}"])
        np.testing.assert_array_equal(batch["relay.x"][lane], tri(u * batch.t))
        assert batch["relay.switches"][lane][-1] == math.floor(u * 5.0)


def test_the_closed_form_to_the_steps_resolution(relays, tmp_path):
    # u = 0.3, dt = 0.01: x crosses hi and lo between steps; each event comes at the
    # first step past the threshold, so each switch is late by less than one step
    u, dt, t_end = 0.3, 0.01, 12.0
    d = load(diagram_file(tmp_path, relays["3.0"], u=u, dt=dt, t_end=t_end)).diagram
    ref, _ = run(d, "python", driver="0", dt=dt, t_end=t_end)
    c, _ = run(d, "c", dt=dt, t_end=t_end)
    np.testing.assert_array_equal(c["relay.x"], ref["relay.x"])
    x, n = c["relay.x"], c["relay.switches"]
    assert n[-1] == 3  # 1/0.3 = 3.33 s per half-period: switches near 3.3, 6.7 and 10 s
    assert x.max() < 1.0 + u * dt and x.min() > -u * dt
    switch_times = c.t[np.flatnonzero(np.diff(n)) + 1]
    ideal = np.arange(1, 4) / u
    assert np.all(switch_times >= ideal - 1e-9)
    assert np.all(switch_times - ideal < np.arange(1, 4) * dt + 1e-9)  # a step per switch
    # so x trails tri(u t) by under a step per switch so far
    assert np.all(np.abs(x - tri(u * c.t)) <= u * dt * (n + 1) + 1e-12)


def failures(diagram):
    messages = []
    for backend, driver in (("python", "0"), ("c", "1")):
        with pytest.raises(SimulationError) as err:
            run(diagram, backend, driver=driver)
        messages.append(str(err.value))
    assert messages[0] == messages[1], messages  # the C driver says what Python says
    return messages[1]


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_an_event_that_resets_the_state_or_terminates_stops_the_run(version, relays, tmp_path):
    fmu = relays[version]
    # reset: the event sets x = lo; the fixed-step loop owns the states and cannot apply it
    msg = failures(load(diagram_file(tmp_path, fmu, starts="{reset: 1}")).diagram)
    assert msg.startswith("block 'relay' (fmu '") and "at an event at t = 1 s" in msg
    assert "changed the values of its continuous states" in msg
    msg = failures(load(diagram_file(tmp_path, fmu, starts="{stop_after: 2}")).diagram)
    assert "asked to terminate the simulation at an event at t = 2 s" in msg


def test_the_cli_announces_no_fallback(relays, tmp_path, cli):
    path = diagram_file(tmp_path, relays["2.0"], t_end=2.0)
    code, out, err = cli("run", path, "--backend", "c", "--no-progress", "--no-csv",
                         "--out", tmp_path / "out")
    assert code == 0, err
    assert "no C form" not in err + out and "calls it back" not in err + out

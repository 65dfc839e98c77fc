"""Discrete transfer function and state space against scipy.signal and python-control,
the discrete PID against python-control's c2d (and its anti-windup against the
recurrences its docs state), the transport delay against numpy.interp; both backends."""
from __future__ import annotations

import control
import numpy as np
import pytest
from scipy import signal

from blocks.core import Diagram, DiagramError, Simulator
from blocks.core.errors import ParamError
from blocks.std.delays import TransportDelay
from blocks.std.discrete import DiscretePID, DiscreteStateSpace, DiscreteTransferFcn
from blocks.std.sources import Sine, Step

BACKENDS = ("python", "c")
DT = 0.01


def run(blocks, wires, backend, t_end=3.0, dt=DT):
    d = Diagram("discrete")
    d.add(Sine("a", amplitude=2.0, frequency=0.7, phase=0.3, offset=0.5))
    d.add(Sine("b", amplitude=1.0, frequency=1.3))
    for blk in blocks:
        d.add(blk)
    for w in wires:
        d.connect(*w.split(" -> "))
    sim = Simulator(d, dt, t_end, backend=backend)
    r = sim.run()
    if backend == "c":
        assert sim.c_python_only == {}
    return r


@pytest.mark.parametrize("backend", BACKENDS)
def test_discrete_transfer_fcn_equals_scipy_dlsim_and_lfilter(backend):
    num, den, ts = [0.5, -0.2, 0.1], [1.0, -1.1, 0.3], 0.05  # (z^2 ...)/(z^2 ...): feedthrough
    r = run([DiscreteTransferFcn("h", num=num, den=den, period=ts),
             DiscreteTransferFcn("lag", num=[0.2], den=[1.0, -0.8])],
            ["a.y -> h.u", "a.y -> lag.u"], backend)
    ratio = round(ts / DT)
    u = r["a.y"][::ratio]  # the input at the sample hits
    _, y = signal.dlsim((num, den, ts), u)
    np.testing.assert_allclose(r["h.y"][::ratio], y[:, 0], rtol=0, atol=1e-12)
    held = np.repeat(y[:, 0], ratio)[:r.t.size]
    np.testing.assert_allclose(r["h.y"], held, rtol=0, atol=1e-12)
    # 0.2/(z - 0.8) = 0.2 z^-1/(1 - 0.8 z^-1): lfilter's b, a in powers of z^-1
    np.testing.assert_allclose(r["lag.y"], signal.lfilter([0.0, 0.2], [1.0, -0.8], r["a.y"]),
                               rtol=0, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_discrete_state_space_equals_control_forced_response(backend):
    A = [[0.9, 0.1], [-0.2, 0.7]]
    B = [[1.0, 0.0], [0.5, 1.0]]
    C = [[1.0, 0.0], [0.3, -1.0]]
    D = [[0.0, 0.2], [0.0, 0.0]]
    ts = 0.02
    r = run([DiscreteStateSpace("ss", A=A, B=B, C=C, D=D, x0=[0.4, -0.1], period=ts)],
            ["a.y -> ss.u1", "b.y -> ss.u2"], backend)
    k = round(ts / DT)
    u = np.vstack([r["a.y"][::k], r["b.y"][::k]])
    sys = control.ss(A, B, C, D, ts)
    resp = control.forced_response(sys, T=np.arange(u.shape[1]) * ts, U=u, X0=[0.4, -0.1])
    for i in range(2):
        np.testing.assert_allclose(r[f"ss.y{i + 1}"][::k], resp.outputs[i], rtol=0, atol=1e-12)


def _pid_tf(kp, ki, kd, n, ts, method):
    s = control.tf("s")
    pid = kp + ki / s + kd * n * s / (s + n)
    return control.c2d(pid, ts, "euler" if method == "forward_euler" else "tustin")


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("method", ["forward_euler", "trapezoidal"])
def test_discrete_pid_equals_c2d_of_the_continuous_pid(method, backend):
    kp, ki, kd, n, ts = 1.5, 2.0, 0.3, 20.0, 0.02
    r = run([DiscretePID("pid", kp=kp, ki=ki, kd=kd, n=n, method=method, period=ts)],
            ["a.y -> pid.e"], backend)
    k = round(ts / DT)
    e = r["a.y"][::k]
    resp = control.forced_response(_pid_tf(kp, ki, kd, n, ts, method),
                                   T=np.arange(e.size) * ts, U=e)
    np.testing.assert_allclose(r["pid.y"][::k], resp.outputs, rtol=0, atol=1e-10)


def _limited_pid(e, kp, ki, ts, lo, hi, mode, kb=0.0):
    """A PI with output limits, written from the docstring's equations (forward Euler)."""
    s, out = 0.0, []
    for ek in e:
        v = kp * ek + s
        y = min(max(v, lo), hi)
        inc = ki * ts * ek
        if mode == "clamping" and (v - y) * inc > 0:
            inc = 0.0
        if mode == "back_calculation":
            inc += kb * ts * (y - v)
        s += inc
        out.append(y)
    return np.array(out)


@pytest.mark.parametrize("backend", BACKENDS)
def test_discrete_pid_anti_windup(backend):
    kp, ki, lo, hi, kb = 0.5, 3.0, -0.6, 0.8, 4.0
    blocks = [DiscretePID(f"p_{m}", kp=kp, ki=ki, lower=lo, upper=hi, anti_windup=m, kb=kb)
              for m in ("none", "clamping", "back_calculation")]
    blocks.append(Sine("w", amplitude=2.0, frequency=0.2, phase=np.pi / 2))
    r = run(blocks, [f"w.y -> p_{m}.e" for m in ("none", "clamping", "back_calculation")],
            backend, t_end=8.0)
    e = r["w.y"]
    for m in ("none", "clamping", "back_calculation"):
        np.testing.assert_allclose(r[f"p_{m}.y"], _limited_pid(e, kp, ki, DT, lo, hi, m, kb),
                                   rtol=0, atol=1e-12)
    assert r["p_none.y"].max() == hi and r["p_none.y"].min() == lo
    # winding up keeps the plain PI at its limit longer than the clamped one
    assert np.sum(r["p_none.y"] == hi) > np.sum(r["p_clamping.y"] == hi)


def test_forward_euler_filter_stability_is_checked():
    with pytest.raises(DiagramError, match=r"'pid'.*unstable for n \* Ts >= 2"):
        DiscretePID("pid", kd=1.0, n=250.0, period=0.01)
    DiscretePID("pid", kd=1.0, n=250.0, period=0.01, method="trapezoidal")


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("delay", [0.3, 0.237, 0.01])
def test_transport_delay_interpolates_past_inputs(delay, backend):
    r = run([TransportDelay("td", delay=delay, initial=-1.0)], ["a.y -> td.u"], backend)
    t, u = r.t, r["a.y"]
    before = t < delay - 1e-12
    np.testing.assert_array_equal(r["td.y"][before], -1.0)
    np.testing.assert_allclose(r["td.y"][~before], np.interp(t[~before] - delay, t, u),
                               rtol=0, atol=1e-12)
    # and close to the delayed sine itself (linear interpolation error, dt = 0.01)
    exact = 0.5 + 2.0 * np.sin(2 * np.pi * 0.7 * (t - delay) + 0.3)
    assert np.max(np.abs(r["td.y"][~before] - exact[~before])) < 2e-3


def test_transport_delay_with_a_period_sizes_its_buffer():
    td = TransportDelay("td", delay=0.25, period=0.1)
    assert len(td.discrete.initial) == 3  # 2.5 periods: the samples 2 and 3 back
    d = Diagram("d")
    d.add(Step("s", t_step=0.0, initial=0.0, final=1.0))
    d.add(td)
    d.connect("s.y", "td.u")
    r = Simulator(d, DT, 1.0).run()
    # at t = 0.3 the output interpolates u(0.05) between the samples at 0 and 0.1
    np.testing.assert_allclose(r["td.y"][[20, 29, 30, 40]], [0.0, 0.0, 1.0, 1.0])


@pytest.mark.parametrize("kwargs, dt, words", [
    (dict(delay=0.005), 0.01, ["'td'", "shorter than the sample period 0.01"]),
    (dict(delay=2.0, buffer=50), 0.01, ["needs 200 samples", "set buffer: 200"]),
])
def test_transport_delay_checks_delay_against_dt_and_buffer(kwargs, dt, words):
    d = Diagram("d")
    d.add(Sine("a"))
    d.add(TransportDelay("td", **kwargs))
    d.connect("a.y", "td.u")
    with pytest.raises(DiagramError) as info:
        Simulator(d, dt, 1.0).run()
    assert all(w in str(info.value) for w in words), str(info.value)


@pytest.mark.parametrize("solver", ["rk4", "rk45"])
def test_a_mistake_found_at_initialize_names_the_diagram_line(tmp_path, cli, solver):
    """The delay is checked against dt when the run starts (initialize), after the
    loader: the message still names the file and the block's line, on both runners."""
    path = tmp_path / "td.yaml"
    path.write_text("name: td\nblocks:\n  s: {type: sine}\n  td: {type: transport_delay, "
                    "delay: 0.0001}\nwires:\n  - s.y -> td.u\n"
                    f"simulation: {{t_end: 1, dt: 0.01, solver: {solver}}}\n")
    code, _, err = cli("run", path, "--out", tmp_path / "o")
    assert code == 2 and f"{path}:4:3: block 'td'" in err and "Traceback" not in err


def test_discrete_parameter_errors():
    with pytest.raises(ParamError, match="improper transfer function"):
        DiscreteTransferFcn("h", num=[1, 0, 0], den=[1, 0.5])
    with pytest.raises(ParamError, match="'ss'.*B must be 2x1"):
        DiscreteStateSpace("ss", A=[[1, 0], [0, 1]], B=[[1], [0], [1]])
    with pytest.raises(ParamError, match="lower .* must not exceed upper"):
        DiscretePID("p", lower=1.0, upper=0.0)


def test_a_non_square_state_matrix_is_named_as_such():
    with pytest.raises(ParamError, match=r"'ss': A must be square .*got 1x2$"):
        DiscreteStateSpace("ss", A=[[0.5, 0.1]], B=[[1]], C=[[1]], D=[[0]])


def test_discrete_pid_and_delay_in_a_batch_match_their_single_runs():
    kp = np.array([0.5, 1.0, 2.0])
    d = Diagram("b")
    d.add(Sine("a", amplitude=2.0, frequency=0.3))
    d.add(DiscretePID("pid", kp=kp, ki=1.5, kd=0.05, n=30.0, upper=1.0, lower=-1.0,
                      anti_windup="clamping", method="trapezoidal"))
    delays = np.array([0.155, 0.1, 0.3])  # a delay per variant: each its own taps
    d.add(TransportDelay("td", delay=delays, initial=np.array([-1.0, 0.0, 1.0])))
    d.connect("a.y", "pid.e")
    d.connect("a.y", "td.u")
    for backend in BACKENDS:
        sim = Simulator(d, DT, 2.0, lanes=3, backend=backend)
        batch = sim.run()
        assert backend == "python" or sim.c_python_only == {}
        for i in range(3):
            one = Diagram("one")
            one.add(Sine("a", amplitude=2.0, frequency=0.3))
            one.add(DiscretePID("pid", kp=float(kp[i]), ki=1.5, kd=0.05, n=30.0, upper=1.0,
                                lower=-1.0, anti_windup="clamping", method="trapezoidal"))
            one.add(TransportDelay("td", delay=float(delays[i]), initial=[-1.0, 0.0, 1.0][i]))
            one.connect("a.y", "pid.e")
            one.connect("a.y", "td.u")
            r = Simulator(one, DT, 2.0, backend=backend).run()
            for name in ("pid.y", "td.y"):
                np.testing.assert_allclose(np.asarray(batch[name])[i], r[name], rtol=1e-12,
                                           atol=1e-14, err_msg=f"{backend} {name} {i}")


def test_divesim_blocks_type_shows_the_whole_docstring(cli):
    code, out, err = cli("blocks", "discrete_pid")
    assert code == 0, err
    assert out.startswith("discrete_pid: Discrete PID, parallel form")
    assert "back_calculation" in out and "Tustin map" in out
    code, out, err = cli("blocks")
    assert code == 0 and "Tustin map" not in out  # the list keeps one line per type

"""A NaN or inf stops the run with a Divergence naming the block, port and time."""
from __future__ import annotations

import math
import textwrap

import pytest

from blocks.core import Block, Diagram, simulate
from blocks.core.run.simulator import Divergence
from blocks.std.dynamic import Integrator, UnitDelay
from blocks.std.math import Gain
from blocks.std.sources import Constant, Ramp


class Sqrt(Block):
    """A test-only block: y = sqrt(u), NaN for u < 0 (not registered)."""
    type_name = "test_sqrt"
    params = {}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")

    def output(self, t, x, u):
        return (math.sqrt(u[0]) if u[0] >= 0 else math.nan,)


def divergence(d: Diagram, t_end: float, dt: float, **kw) -> Divergence:
    with pytest.raises(Divergence) as info:
        simulate(d, t_end, dt, **kw)
    e = info.value
    assert e.block and e.port and math.isfinite(e.t), str(e)
    assert f"'{e.block}.{e.port}'" in str(e) and "t = " in str(e)
    return e


def test_sqrt_of_negative_in_a_stateless_diagram():
    d = Diagram()
    d.add(Ramp("r", slope=-1.0, initial=1.0))  # 1 - t: negative from t > 1
    d.add(Sqrt("s"))
    d.connect("r.y", "s.u")
    e = divergence(d, 3.0, 0.01)
    assert (e.block, e.port) == ("s", "y")
    assert e.t == pytest.approx(1.01, abs=1e-9)  # the first sample time with 1 - t < 0
    assert "NaN" in str(e)


def test_sqrt_of_negative_feeding_a_state():
    d = Diagram()
    d.add(Ramp("r", slope=-1.0, initial=1.0))
    d.add(Sqrt("s"))
    d.add(Integrator("i"))
    d.connect("r.y", "s.u")
    d.connect("s.y", "i.u")
    e = divergence(d, 3.0, 0.01)
    assert (e.block, e.port) == ("s", "y")
    assert 1.0 < e.t <= 1.01 + 1e-9  # a Runge-Kutta stage of the step from t = 1


def test_positive_feedback_blows_up():
    """y' = 1000 y, y(0) = 1: RK4 multiplies y by R = sum_j (1000 dt)^j / j! per step."""
    dt = 0.01
    d = Diagram()
    d.add(Integrator("i", initial=1.0))
    d.add(Gain("g", k=1e3))
    d.connect("i.y", "g.u")
    d.connect("g.y", "i.u")
    e = divergence(d, 10.0, dt)
    assert e.block in ("g", "i")
    z = 1e3 * dt
    R = 1 + z + z ** 2 / 2 + z ** 3 / 6 + z ** 4 / 24
    # overflow of 1e3 * (stage value <= R y_k) happens within a step of this
    k_overflow = (math.log(1.7976931348623157e308) - math.log(1e3 * R)) / math.log(R)
    assert (k_overflow - 1) * dt <= e.t <= (k_overflow + 2) * dt


def test_gain_overflow_at_start():
    d = Diagram()
    d.add(Constant("c", value=1e308))
    d.add(Gain("g", k=10.0))
    d.add(Integrator("i"))
    d.connect("c.y", "g.u")
    d.connect("g.y", "i.u")
    e = divergence(d, 1.0, 0.1)
    assert (e.block, e.port, e.t) == ("g", "y", 0.0)
    assert "inf" in str(e)


def test_discrete_loop_names_the_first_bad_block():
    """z[k+1] = 1e10 z[k]: the gain output 1e10^(k+1) overflows at step 30."""
    d = Diagram()
    d.add(UnitDelay("z", initial=1.0))
    d.add(Gain("g", k=1e10))
    d.connect("z.y", "g.u")
    d.connect("g.y", "z.u")
    e = divergence(d, 1.0, 0.01)
    assert (e.block, e.port) == ("g", "y")
    assert e.t == pytest.approx(0.30, abs=1e-9)


BLOWUP = textwrap.dedent("""\
    name: blowup
    blocks:
      x: {type: integrator, initial: 1.0}
      fb: {type: gain, k: 1000.0}
    wires:
      - x.y -> fb.u
      - fb.y -> x.u
    simulation: {t_end: 10, dt: 0.01, solver: rk4}
    """)


def test_cli_exit_code_1_and_no_result_files(tmp_path, cli):
    path = tmp_path / "blowup.yaml"
    path.write_text(BLOWUP)
    out = tmp_path / "out"
    code, stdout, stderr = cli("run", path, "--out", out, "--plot")
    assert code == 1, stderr
    assert "Traceback" not in stderr
    assert "fb.y" in stderr or "x.y" in stderr
    assert "t = " in stderr
    assert not out.exists() or not any(out.iterdir())


def test_blow_up_late_in_a_long_run_is_timed_right():
    """The NaN appears after several internal chunks of steps (t > 25 s at dt = 0.01)."""
    d = Diagram()
    d.add(Ramp("r", slope=-1.0, initial=25.0))
    d.add(Sqrt("s"))
    d.add(Integrator("i"))
    d.connect("r.y", "s.u")
    d.connect("s.y", "i.u")
    e = divergence(d, 60.0, 0.01)
    assert (e.block, e.port) == ("s", "y")
    assert 25.0 < e.t <= 25.01 + 1e-9

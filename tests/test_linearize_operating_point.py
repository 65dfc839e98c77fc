"""Linearisation at the closed loop's operating point (issue 19, items 1 and 2).

A DC motor (J dw/dt = Kt i - b w, L di/dt = V - R i - Ke w) behind a PI and a
+-24 V saturation, and a speed/current cascade: the loop opened anywhere gives
python-control's margins of the hand-written linear loop; a saturation at its
limit is named instead of a margin; a wrong-sign loop is named by ``check``
even without a trim, and a run that blows up stops.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import control
import numpy as np
import pytest

# python-control's margins on the cascade's non-minimal reference loops
pytestmark = pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")

J, B, KT, KE, R, L = 0.01, 0.1, 0.05, 0.05, 1.0, 0.05
A_M = [[-B / J, KT / J], [-KE / L, -R / L]]
B_M = [[0.0], [1.0 / L]]
MOTOR = control.ss(A_M, B_M, [[1.0, 0.0], [0.0, 1.0]], [[0.0], [0.0]])
G_W, G_I = MOTOR[0, 0], MOTOR[1, 0]  # V -> speed, V -> current

PARAMS = f"""\
parameters: {{J: {J}, b: {B}, Kt: {KT}, Ke: {KE}, R: {R}, L: {L}, Vmax: 24}}
"""
PLANT = ("  motor: {type: state_space, A: [[-b/J, Kt/J], [-Ke/L, -R/L]], B: [[0], [1/L]], "
         "C: [[1, 0], [0, 1]], D: [[0], [0]]}\n")

# speed loop: the PI gives 35 V at the trim's integral with the feedback read as 0,
# so an opening linearised at 0 would sit on the saturation (the old answer: inf)
SPEED = PARAMS + """\
name: motor_pid
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  err:   {type: sum, signs: "+-"}
  pid:   {type: pid, kp: KP, ki: 50.0}
  sat:   {type: saturation, lower: -Vmax, upper: Vmax}
""" + PLANT + """\
wires:
  - ref.y -> err.u1
  - motor.y1 -> err.u2
  - err.y -> pid.e
  - pid.y -> sat.u
  - sat.y -> motor.u
simulation: {t_end: 5, dt: 0.001}
outputs:
  final: [motor.y1]
"""

CASCADE = PARAMS + """\
name: motor_cascade
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  err:   {type: sum, signs: "+-"}
  pid:   {type: pid, kp: 2.0, ki: 20.0}
  ilim:  {type: saturation, lower: -20, upper: 20}
  cerr:  {type: sum, signs: "+-"}
  cpid:  {type: pid, kp: 5.0, ki: 100.0}
  sat:   {type: saturation, lower: -Vmax, upper: Vmax}
""" + PLANT + """\
wires:
  - ref.y -> err.u1
  - motor.y1 -> err.u2
  - err.y -> pid.e
  - pid.y -> ilim.u
  - ilim.y -> cerr.u1
  - motor.y2 -> cerr.u2
  - cerr.y -> cpid.e
  - cpid.y -> sat.u
  - sat.y -> motor.u
simulation: {t_end: 5, dt: 0.001}
"""


def pi(kp, ki):
    return control.tf([kp, ki], [1.0, 0.0])


def write(tmp_path, text, name):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    return path


def loop_margins(cli, path, point, tmp_path, *more):
    out_json = tmp_path / f"{point}.json"
    code, out, err = cli("linearize", path, "--open", point, "--json", out_json, *more)
    assert code == 0, err
    return json.loads(out_json.read_text())["loop_gain"], out


def assert_margins(lg, ref):
    gm, pm, _, wpc, wgc, _ = control.stability_margins(ref)
    assert lg["phase_margin_deg"] == pytest.approx(pm, rel=1e-3)
    assert lg["gain_crossover"] == pytest.approx(wgc, rel=1e-3)
    if np.isfinite(gm) and 1e-6 < gm < 1e6:
        assert lg["gain_margin_db"] == pytest.approx(20 * np.log10(gm), rel=1e-3)
    else:
        assert lg["gain_margin_db"] == float("inf")


@pytest.mark.parametrize("point", ["err.u2", "pid.e", "sat.u", "motor.y1"])
def test_speed_loop_margins_at_every_opening(tmp_path, cli, point):
    path = write(tmp_path, SPEED.replace("KP", "5.0"), "speed")
    lg, out = loop_margins(cli, path, point, tmp_path)
    assert_margins(lg, pi(5.0, 50.0) * G_W)
    assert "operating point: the closed loop's trim" in out
    assert "opened signal at its operating value" in out
    if point == "err.u2":  # the speed at trim, not 0
        assert lg["operating_value"] == pytest.approx(5.0, rel=1e-6)
    # the saturation out of the way gives the same loop
    lg_inf, _ = loop_margins(cli, path, point, tmp_path, "--set", "params.Vmax=inf")
    assert lg_inf["phase_margin_deg"] == pytest.approx(lg["phase_margin_deg"], rel=1e-6)


@pytest.mark.parametrize("point", ["err.u2", "pid.e"])
def test_cascade_outer_loop_margins(tmp_path, cli, point):
    path = write(tmp_path, CASCADE, "cascade")
    lg, _ = loop_margins(cli, path, point, tmp_path)
    co, ci = pi(2.0, 20.0), pi(5.0, 100.0)
    assert_margins(lg, co * ci * G_W * control.feedback(1, ci * G_I))


def test_cascade_inner_loop_margins(tmp_path, cli):
    path = write(tmp_path, CASCADE, "cascade")
    co, ci = pi(2.0, 20.0), pi(5.0, 100.0)
    # the current feedback opened, the speed loop closed around it
    lg, _ = loop_margins(cli, path, "cerr.u2", tmp_path)
    assert_margins(lg, ci * G_I * control.feedback(1, ci * co * G_W))
    # opened at the current controller's input both paths come back: Ci (Gi + Co Gw)
    lg, _ = loop_margins(cli, path, "cpid.e", tmp_path)
    assert_margins(lg, ci * (G_I + co * G_W))


def test_block_is_linearised_at_the_loops_operating_point(tmp_path, cli):
    path = write(tmp_path, SPEED.replace("KP", "5.0"), "speed")
    code, out, err = cli("linearize", path, "--block", "motor")
    assert code == 0, err
    assert "operating point: the diagram's trim" in out
    # the motor's input at trim: V = (R b / Kt + Ke) w for w = 5 rad/s
    assert f"u = {(R * B / KT + KE) * 5.0:.6g}" in out


def test_saturated_opening_is_named_not_given_a_margin(tmp_path, cli):
    # P only (a gain: a pid's integral state would never settle), asking for more speed
    # than 24 V gives: the trim sits on the upper limit
    text = SPEED.replace("{type: pid, kp: KP, ki: 50.0}", "{type: gain, k: 5.0}").replace(
        "pid.e", "pid.u").replace("final: 5.0", "final: 20.0")
    path = write(tmp_path, text, "speed_sat")
    lg, out = loop_margins(cli, path, "err.u2", tmp_path)
    assert "no margins for the loop opened at err.u2" in out
    assert "block 'sat' is saturated at its upper limit 24" in out
    assert "phase_margin_deg" not in lg and lg["nonsmooth"]
    code, out, err = cli("check", path)
    assert code == 0, err
    assert "no margins, it sits on a non-smooth point at trim: block 'sat' is saturated at " \
           "its upper limit 24" in out


def test_wrong_sign_loop_without_trim_is_named_by_check(tmp_path, cli):
    # the reference asks for more than 24 V: no trim; the wrong sign makes the loop unstable
    text = SPEED.replace("KP", "-100.0").replace("final: 5.0", "final: 20.0")
    path = write(tmp_path, text, "speed_bad")
    code, out, err = cli("check", path)
    assert code == 0, err
    line = next(w for w in out.splitlines() if "UNSTABLE" in w)
    assert "the feedback loop err, pid, sat, motor" in line
    assert "about its initial state" in line
    poles = [complex(p.replace("j", "j").strip()) for p in
             line.split("closed-loop poles ")[1].split(";")[0].split(",")]
    # the linear loop at rest: PI(-100, 50) on the motor's speed
    ref = control.feedback(pi(-100.0, 50.0) * G_W, 1).poles()
    unstable = [p for p in ref if p.real > 0]
    assert unstable and all(p.real > 0 for p in poles)
    for p in unstable:
        assert min(abs(q - p) for q in poles) < 1e-3 * abs(p)
    code, _, _ = cli("check", path, "--strict")
    assert code == 2
    # the right sign, same reference: stable at rest, only "may not settle"
    code, out, _ = cli("check", write(tmp_path, SPEED.replace("KP", "5.0").replace(
        "final: 5.0", "final: 20.0"), "speed_windup"))
    assert code == 0 and "UNSTABLE" not in out and "its poles are stable" in out


@pytest.mark.parametrize("backend", ["python", "c"])
def test_unsaturated_wrong_sign_run_stops(tmp_path, cli, backend):
    text = SPEED.replace("KP", "-100.0").replace("  - pid.y -> sat.u\n  - sat.y -> motor.u",
                                                   "  - pid.y -> motor.u\n  - pid.y -> sat.u")
    path = write(tmp_path, text, "speed_bad_nosat")
    code, out, err = cli("run", path, "--out", tmp_path / "out", "--no-progress",
                         "--backend", backend)
    assert code == 1
    assert "state 'motor.x2'" in err and "past simulation.max_abs = 1e+12" in err
    t = float(err.split(" at t = ")[1].split(" s")[0])
    assert 0.1 < t < 1.0
    # the bound is a setting: inf lets it run on (and exit 0)
    code, out, err = cli("run", path, "--out", tmp_path / "out2", "--no-progress",
                         "--backend", backend, "--set", "simulation.max_abs=inf")
    assert code == 0, err


def test_loop_cut_by_a_unit_delay_gets_no_margins(cli):
    # the frozen-gain picture holds auto.hold's output: the loop gain is 0, not "inf margins"
    path = Path(__file__).resolve().parents[1] / "diagrams" / "anfsmc_dive_5m_delay.yaml"
    code, out, err = cli("check", path)
    assert code == 0, err
    assert "auto.hold (discrete, no direct feedthrough) cut every cycle" in out
    assert "phase margin inf" not in out
    code, out, err = cli("linearize", path)
    assert code == 0, err
    assert "no margins for the loop opened at plant.delta: auto.hold" in out


def fresh_python(code: str, cwd) -> str:
    """What ``code`` prints in a new interpreter (after ``import sys``): so that which
    modules it imports can be seen."""
    import subprocess
    import sys
    return subprocess.run([sys.executable, "-c", "import sys\n" + code], capture_output=True,
                          text=True, cwd=cwd, check=True).stdout


def test_a_continuation_that_stalls_on_a_saturated_input_is_lost_at_once(repo):
    """From rest, the 5 m dive's stern plane saturates at the first source step: the
    continuation's Newton steps stall on that flat spot, and trim_diagram says where
    (without scipy's slower search at each of the 20 steps); from a coarse run's end the
    trim is the set point at level trim (z = z_d = 5, theta = q = 0)."""
    code = (
        "from blocks import load\n"
        "from blocks.core.errors import UserError\n"
        "from blocks.core.analysis import linearization as lin, stability\n"
        f"df = load({str(repo / 'diagrams' / 'anfsmc_dive_5m.yaml')!r})\n"
        "d = df.diagram\n"
        "try:\n"
        "    lin.trim_diagram(d, 30.0, continuation=stability.CONTINUATION)\n"
        "except UserError as exc:\n"
        "    print(exc)\n"
        "print('scipy.optimize' in sys.modules)\n"
        "trim = lin.trim_diagram(d, 30.0, guess=stability.settled_state(d, 30.0, 0.001))\n"
        "print(trim['plant.z'], trim['plant.theta'], trim['plant.q'])\n")
    out = fresh_python(code, repo).splitlines()
    assert "no trim of diagram" in out[0] and "at source scale 0.05" in out[0]
    assert out[1] == "False"
    z, theta, q = map(float, out[2].split())
    assert z == pytest.approx(5.0, abs=1e-9) and abs(theta) < 1e-12 and abs(q) < 1e-12


def test_newton_stalled_at_round_off_is_the_trim_without_scipy(repo):
    """x' = k (c - x^2) with k = 1e6: Newton's residual stalls at ~1e-10 (k times the
    rounding of x^2), inside the trim's tolerance, so that iterate is the trim (sqrt(c))
    and scipy's search is neither imported nor run from the start again."""
    code = (
        "import blocks.std\n"
        "from blocks.core import Diagram\n"
        "from blocks.core.model.block import REGISTRY\n"
        "from blocks.core.analysis import linearization as lin\n"
        "d = Diagram('r')\n"
        "d.add(REGISTRY['constant']('c', value=0.7))\n"
        "d.add(REGISTRY['product']('p'))\n"
        "d.add(REGISTRY['sum']('e', signs='+-'))\n"
        "d.add(REGISTRY['gain']('g', k=1e6))\n"
        "d.add(REGISTRY['integrator']('x', initial=1.0))\n"
        "for a, b in [('x.y', 'p.u1'), ('x.y', 'p.u2'), ('c.y', 'e.u1'), ('p.y', 'e.u2'),\n"
        "             ('e.y', 'g.u'), ('g.y', 'x.u')]:\n"
        "    d.connect(a, b)\n"
        "print(repr(float(lin.trim_diagram(d)['x.x'])), 'scipy.optimize' in sys.modules)\n")
    out = fresh_python(code, repo).split()
    assert float(out[0]) == pytest.approx(math.sqrt(0.7), rel=1e-14)
    assert out[1] == "False"

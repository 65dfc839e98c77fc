"""divesim linearize between two points of any diagram, the loop gain and its margins,
and the generic closed-loop check, against python-control on the same systems."""
from __future__ import annotations

import json
from pathlib import Path

import control
import numpy as np
import pytest

from blocks.core.analysis import linearization as lin
from blocks.core.analysis import stability
from blocks.core.load.loader import load
from blocks.core.analysis.loops import feedback_loops, loop_path

REPO = Path(__file__).resolve().parents[1]
W = np.logspace(-2, 2, 60)

# err = ref - y; ctrl K(s) = (2s + 1)/(s + 3); plant G = ss(A, B, C, 0); no AUV anywhere
LTI = """\
name: lti_loop
blocks:
  ref:   {type: step, final: 1.0}
  err:   {type: sum, signs: "+-"}
  ctrl:  {type: transfer_fcn, num: [2.0, 1.0], den: [1.0, 3.0]}
  plant: {type: state_space, A: [[0, 1], [-2, -0.5]], B: [[0], [1]], C: [[1, 0]], D: [[0]]}
wires:
  - ref.y -> err.u1
  - plant.y -> err.u2
  - err.y -> ctrl.u
  - ctrl.y -> plant.u
simulation: {t_end: 20, dt: 0.01}
"""
G = control.ss([[0, 1], [-2, -0.5]], [[0], [1]], [[1, 0]], [[0]])
K = control.tf([2, 1], [1, 3])


def reference_closed_loop():
    """The same loop as python-control I/O systems, interconnected and linearised."""
    plant = control.nlsys(lambda t, x, u, p: G.A @ x + G.B @ u, lambda t, x, u, p: G.C @ x,
                          states=2, inputs="u", outputs="y", name="plant")
    k = control.ss(K)
    ctrl = control.nlsys(lambda t, x, u, p: k.A @ x + k.B @ u,
                         lambda t, x, u, p: k.C @ x + k.D @ u,
                         states=k.nstates, inputs="e", outputs="u", name="ctrl")
    # w is added at the controller's input: e = (r - y) + w, with r held at 0
    err = control.summing_junction(["w", "-y"], "e", name="err")
    loop = control.interconnect([plant, ctrl, err], inputs="w", outputs="y")
    return control.linearize(loop, np.zeros(loop.nstates), [0.0])


def write(tmp_path, text, name="loop.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_input_output_points_match_python_control(tmp_path, cli):
    path = write(tmp_path, LTI)
    code, out, err = cli("linearize", path, "--input", "ctrl.u", "--output", "plant.y",
                         "--json", tmp_path / "l.json")
    assert code == 0, err
    data = json.loads((tmp_path / "l.json").read_text())
    cl = data["closed_loop"]
    ours = control.ss(cl["A"], cl["B"], cl["C"], cl["D"])
    by_feedback = control.feedback(G * K, 1)
    by_linearize = reference_closed_loop()
    for ref in (by_feedback, by_linearize):
        np.testing.assert_allclose(ours(1j * W), ref(1j * W).reshape(-1), rtol=0, atol=1e-8)
    np.testing.assert_allclose(np.sort_complex(ours.poles()),
                               np.sort_complex(by_feedback.poles()), atol=1e-8)
    # the loop gain opened at the controller input is K G
    lg = data["loop_gain"]
    L = control.ss(lg["A"], lg["B"], lg["C"], lg["D"])
    np.testing.assert_allclose(L(1j * W), (G * K)(1j * W).reshape(-1), rtol=0, atol=1e-8)
    gm, pm, _, _, wgc, _ = control.stability_margins(G * K)
    assert lg["phase_margin_deg"] == pytest.approx(pm, abs=1e-6)
    assert lg["gain_crossover"] == pytest.approx(wgc, rel=1e-6)
    assert "loop gain L with the loop err, ctrl, plant opened at ctrl.u" in out


def test_loop_opened_on_an_output_signal_and_plots(tmp_path, cli):
    path = write(tmp_path, LTI)
    d = load(path).diagram
    L = lin.loop_gain(d, "plant.y")  # the whole signal y opened
    np.testing.assert_allclose(L(1j * W), (G * K)(1j * W).reshape(-1), rtol=0, atol=1e-8)
    code, out, err = cli("linearize", path, "--input", "plant.y", "--output", "err.y",
                         "--bode", tmp_path / "b.png", "--step", tmp_path / "s.png")
    assert code == 0, err
    for png in ("b.png", "s.png"):
        assert (tmp_path / png).read_bytes()[:4] == b"\x89PNG"


def test_a_point_off_the_loop_has_no_loop_gain_and_bad_points_are_user_errors(tmp_path, cli):
    path = write(tmp_path, LTI)
    code, out, _ = cli("linearize", path, "--input", "err.u1", "--output", "plant.y")
    assert code == 0 and "no feedback loop passes through err.u1" in out
    # from the reference to y: the complementary sensitivity G K / (1 + G K)
    T = lin.linearize_diagram(load(path).diagram, ["err.u1"], ["plant.y"])
    ref = control.feedback(G * K, 1)
    np.testing.assert_allclose(T(1j * W), ref(1j * W).reshape(-1), rtol=0, atol=1e-8)
    for args, words in ((["--input", "ctrl.uu"], "did you mean 'u'"),
                        (["--input", "nope.u"], "no block 'nope'"),
                        (["--input", "plant"], "write BLOCK.PORT (e.g. "),
                        (["--at", "plant.x9=1"], "no state 'plant.x9'")):
        code, _, err = cli("linearize", path, *args)
        assert code == 2 and words in err and "Traceback" not in err


def test_loops_are_found_and_named():
    df = load(REPO / "diagrams" / "pid_dive_5m.yaml")
    loops = feedback_loops(df.diagram)
    assert len(loops) == 1 and {"plant", "stern", "depth_err"} <= set(loops[0])
    assert "ref" not in loops[0] and "dq" not in loops[0]
    path = loop_path(df.diagram, loops[0], "plant")
    assert path.startswith("plant.") and path.endswith("-> plant.delta")


def doc_example(sign=+1):
    text = (REPO / "docs" / "diagram-format.md").read_text()
    example = text.split("```yaml\n")[1].split("```")[0]
    assert example.count("\n  k: 0.3\n") == 1  # the depth gain, a parameter
    return example if sign > 0 else example.replace("\n  k: 0.3\n", "\n  k: -0.3\n")


def test_docs_example_with_the_wrong_sign_is_flagged_unstable(tmp_path, cli):
    wrong = write(tmp_path, doc_example(-1), "wrong.yaml")
    code, out, err = cli("check", wrong)
    assert code == 0
    unstable = [line for line in out.splitlines() if "UNSTABLE" in line]
    assert unstable and "the feedback loop err, kz, kth, cmd, sat, plant" in unstable[0]
    assert "rises" in out and "above the surface" in out  # the AUV library's check
    assert cli("check", wrong, "--strict")[0] == 2
    right = write(tmp_path, doc_example(+1), "right.yaml")
    code, out, err = cli("check", right, "--strict")
    assert code == 0, out


def test_closed_loop_poles_of_the_docs_example_match_the_analytic_polynomial(tmp_path):
    # linearised at z = 5, theta = 0: s^3 + (-b) s^2 + (-a - c kth) s - u0 c kz
    # with q' = a theta + b q + c delta (printed coefficients) and u0 = 1.5
    df = load(write(tmp_path, doc_example(-1), "wrong.yaml"))
    result = stability.analyse(df.diagram, 10.0, 0.001)
    plant = df.diagram.blocks["plant"]
    A = lin.linearize_block(plant, x=(5.0, 0.0, 0.0), u=(0.0, 0.0)).A
    a, b, c = A[2, 1], A[2, 2], lin.linearize_block(plant, x=(5.0, 0, 0), u=(0, 0)).B[2, 0]
    kz, kth, u0 = -0.3, 1.0, 1.5
    expected = np.roots([1, -b, -a - c * kth, -u0 * c * kz])
    np.testing.assert_allclose(np.sort_complex(result["poles"]), np.sort_complex(expected),
                               atol=1e-6)
    assert result["trim"]["plant.z"] == pytest.approx(5.0, abs=1e-9)


def test_a_sampled_controller_counts_as_half_a_period_of_delay():
    df = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml")
    result = stability.analyse(df.diagram, 30.0, 0.001)
    (loop,) = result["loops"]
    assert loop["sampled"] == ["ctrl"] and loop["delay"] == pytest.approx(0.005)
    plain = stability.margins(loop["L"])
    wc = plain["gain_crossover"]
    # a pure delay tau shifts the phase at the crossover by -wc tau (Padé is close there)
    assert loop["gain_crossover"] == pytest.approx(wc, rel=1e-6)
    assert plain["phase_margin_deg"] - loop["phase_margin_deg"] == pytest.approx(
        np.degrees(wc * 0.005), abs=1e-3)


def test_the_loop_check_reads_an_fmu_plant_through_its_directional_derivatives(tmp_path, cli):
    from blocks.auv import plant_fmu
    fmu = plant_fmu.build_fmu(tmp_path / "fmu")
    text = (REPO / "diagrams" / "anfsmc_dive_5m_fmu.yaml").read_text()
    text = text.replace("path: ../build/AUVDiving.fmu", f"path: {fmu}")
    fmu_df = load(write(tmp_path, text, "fmu_loop.yaml"))
    native = load(REPO / "diagrams" / "anfsmc_dive_5m.yaml")
    from blocks.app.runner import CheckReport
    reports = []
    for df in (fmu_df, native):
        report = CheckReport()
        stability.check_loops(df, report)
        reports.append(report)
    fmu_notes, native_notes = reports[0].notes, reports[1].notes
    assert any("linearised at its start values" in n for n in fmu_notes)
    # the same loop, margins and poles as with the native plant block
    pick = lambda notes, key: next(n for n in notes if n.startswith(key))  # noqa: E731
    for key in ("loop ctrl, stern, plant opened at plant.delta", "closed-loop poles"):
        assert pick(fmu_notes, key) == pick(native_notes, key)
    assert reports[0].warnings == []

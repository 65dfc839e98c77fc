"""Vector signals: width inference, element wires, and the vector blocks against numpy."""
from __future__ import annotations

import numpy as np
import pytest

from blocks.core import Diagram, Simulator, simulate
from blocks.core.errors import DiagramError, UserError
from blocks.core.load.loader import load
from blocks.std.dynamic import Integrator, Scope, StateSpace, TransferFcn
from blocks.std.math import Gain, Product, Saturation, Sum
from blocks.std.sources import Clock, Constant, Sine
from blocks.std.vector import Demux, Mux, Selector


pytestmark = pytest.mark.usefixtures("private_c_cache")


def _diagram(blocks, wires):
    d = Diagram("v")
    for b in blocks:
        d.add(b)
    for w in wires:
        d.connect(*w.split(" -> "))
    return d


def _both(make, t_end=1.0, dt=0.01, lanes=None):
    out = []
    for backend in ("python", "c"):
        sim = Simulator(make(), dt, t_end, lanes=lanes, backend=backend)
        out.append(sim.run())
        if backend == "c":
            assert not sim.c_python_only, sim.c_python_only
    return out


def test_static_vector_blocks_against_numpy():
    v = np.array([1.5, -2.0, 0.25])
    K = np.array([[1.0, 2.0, -1.0], [0.5, 0.0, 3.0]])

    def make():
        return _diagram(
            [Constant("c", value=list(v)), Sine("w", amplitude=2.0, frequency=0.5),
             Gain("g", k=-3.0), Gain("gl", k=[1.0, 2.0, 3.0]), Gain("K", k=K.tolist()),
             Sum("s", signs="+-"), Product("p", n=2),
             Saturation("sat", lower=-1.0, upper=[1.0, 0.5, 2.0]),
             Mux("m", n=3), Demux("dm", widths=[2, 1, 3]), Selector("sel", indices=[3, 1, 1])],
            ["c.y -> g.u", "c.y -> gl.u", "c.y -> K.u", "c.y -> s.u1", "w.y -> s.u2",
             "c.y -> p.u1", "w.y -> p.u2", "s.y -> sat.u",
             "w.y -> m.u1", "c.y -> m.u2", "K.y -> m.u3", "m.y[1] -> dm.u[1]", "m.y[2] -> dm.u[2]",
             "m.y[3] -> dm.u[3]", "m.y[4] -> dm.u[4]", "m.y[5] -> dm.u[5]", "m.y[6] -> dm.u[6]",
             "c.y -> sel.u"])
    for r in _both(make):
        w = 2.0 * np.sin(np.pi * r.t)[:, None]
        np.testing.assert_allclose(r["g.y"], -3.0 * np.tile(v, (r.t.size, 1)), atol=1e-14)
        np.testing.assert_allclose(r["gl.y"][0], v * [1, 2, 3], atol=1e-14)
        np.testing.assert_allclose(r["K.y"][0], K @ v, atol=1e-14)
        np.testing.assert_allclose(r["s.y"], v - w, atol=1e-14)
        np.testing.assert_allclose(r["p.y"], v * w, atol=1e-14)
        np.testing.assert_allclose(r["sat.y"], np.clip(v - w, -1.0, [1.0, 0.5, 2.0]), atol=1e-14)
        mux = np.column_stack([w[:, 0], np.tile(v, (r.t.size, 1)), np.tile(K @ v, (r.t.size, 1))])
        np.testing.assert_allclose(r["m.y"], mux, atol=1e-14)
        np.testing.assert_allclose(r["dm.y1"], mux[:, :2], atol=1e-14)
        np.testing.assert_allclose(r["dm.y2"], mux[:, 2], atol=1e-14)
        np.testing.assert_allclose(r["dm.y3"], mux[:, 3:6], atol=1e-14)
        np.testing.assert_array_equal(r["sel.y"][0], v[[2, 0, 0]])


def test_width_inferred_along_a_chain_and_around_a_loop():
    """c (width 3) -> sum -> integrator -> gain -> back into the sum: widths settle at 3,
    and x' = c - 2 x element-wise, x = c/2 (1 - exp(-2 t))."""
    c = np.array([1.0, -2.0, 4.0])

    def make():
        return _diagram([Constant("c", value=list(c)), Sum("s", signs="+-"), Integrator("i"),
                         Gain("g", k=2.0), Scope("sc", n=1)],
                        ["c.y -> s.u1", "g.y -> s.u2", "s.y -> i.u", "i.y -> g.u",
                         "i.y -> sc.u1"])
    for r in _both(make, t_end=2.0, dt=0.01):
        assert r["i.y"].shape == (201, 3)
        exact = c / 2 * (1 - np.exp(-2 * r.t))[:, None]
        np.testing.assert_allclose(r["i.y"], exact, atol=1e-9)


def test_vector_integrator_initial_and_transfer_fcn_per_element():
    """A list initial sets the integrator's width; 1/(s+1) filters each element."""
    def make():
        return _diagram([Constant("c", value=[2.0, -1.0]), Integrator("i", initial=[1.0, 0.5]),
                         TransferFcn("tf", num=[1.0], den=[1.0, 1.0])],
                        ["c.y -> i.u", "c.y -> tf.u"])
    for r in _both(make):
        t = r.t[:, None]
        np.testing.assert_allclose(r["i.y"], [1.0, 0.5] + t * [2.0, -1.0], atol=1e-12)
        np.testing.assert_allclose(r["tf.y"], [2.0, -1.0] * (1 - np.exp(-t)), atol=1e-9)


def test_state_space_vector_ports_against_numpy():
    A = [[-1.0, 0.5], [0.0, -2.0]]
    B = [[1.0, 0.0], [0.0, 1.0]]
    C = [[1.0, 1.0], [1.0, -1.0], [0.0, 2.0]]
    D = [[0.0, 1.0], [0.0, 0.0], [1.0, 0.0]]

    def make():
        return _diagram([Constant("c", value=[1.0, 2.0]),
                         StateSpace("p", A=A, B=B, C=C, D=D, vector_ports=True)],
                        ["c.y -> p.u"])
    for r in _both(make, t_end=20.0, dt=0.01):
        u = np.array([1.0, 2.0])
        x_ss = -np.linalg.solve(np.array(A), np.array(B) @ u)
        np.testing.assert_allclose(r["p.y"][-1], np.array(C) @ x_ss + np.array(D) @ u,
                                   atol=1e-6)
    assert [p.name for p in make().blocks["p"].inputs] == ["u[1]", "u[2]"]
    # the default keeps the scalar ports u1 ... um, y1 ... yp of existing diagrams
    assert [p.name for p in StateSpace("q", A=A, B=B, C=C, D=D).inputs] == ["u1", "u2"]


def test_vector_gain_in_a_batch_of_variants():
    def make():
        return _diagram([Constant("c", value=[1.0, -2.0]), Gain("g", k=np.array([1.0, 3.0]))],
                        ["c.y -> g.u"])
    for r in _both(make, lanes=2):
        np.testing.assert_allclose(r["g.y[2]"][:, -1], [-2.0, -6.0])


def test_element_wires_and_scalars_stay_scalars():
    d = _diagram([Clock("t"), Mux("m", n=2), Gain("g", k=2.0)],
                 ["t.y -> m.u1", "t.y -> m.u2", "m.y[2] -> g.u"])
    r = simulate(d, 1.0, 0.1)
    np.testing.assert_allclose(r["g.y"], 2 * r.t)
    assert [p.name for p in d.blocks["g"].inputs] == ["u"]  # width 1: the plain name


def _yaml(tmp_path, blocks, wires):
    text = "blocks:\n" + "".join(f"  {b}\n" for b in blocks) + "wires:\n" + "".join(
        f"  - {w}\n" for w in wires) + "simulation: {t_end: 1, dt: 0.1}\n"
    path = tmp_path / "d.yaml"
    path.write_text(text)
    return path


def test_width_mismatch_names_the_wire_ports_widths_and_line(tmp_path):
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2, 3]}",
                            "p: {type: state_space, vector_ports: true, B: [[1, 0]], D: [[0, 0]]}"],
                 ["c.y -> p.u"])
    with pytest.raises(UserError) as exc:
        load(path)
    text = str(exc.value)
    assert "c.y -> p.u" in text and "width 3" in text and "width 2" in text
    assert exc.value.loc.line == 5


def test_element_out_of_range_and_elementwise_mismatch(tmp_path):
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2]}", "g: {type: gain}"],
                 ["c.y[3] -> g.u"])
    with pytest.raises(UserError, match=r"index 3 is out of range.*1 to 2") as exc:
        load(path)
    assert exc.value.loc.line == 5
    path = _yaml(tmp_path, ["a: {type: constant, value: [1, 2]}",
                            "b: {type: constant, value: [1, 2, 3]}", "s: {type: sum}"],
                 ["a.y -> s.u1", "b.y -> s.u2"])
    with pytest.raises(UserError, match=r"block 's'.*u1 has width 2.*another 3"):
        load(path)
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2]}",
                            "sel: {type: selector, indices: [4]}"], ["c.y -> sel.u"])
    with pytest.raises(UserError, match=r"indices \[4\] are beyond the width 2"):
        load(path)


def test_element_out_of_range_into_a_block_that_checks_widths_names_the_wire(tmp_path):
    # the selector would otherwise report its own indices against a width never wired
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2, 3, 4]}",
                            "sel: {type: selector, indices: [1, 3]}"], ["c.y[5] -> sel.u"])
    with pytest.raises(UserError, match=r"wire 'c.y\[5\] -> sel.u'.*width 4; index 5 is "
                       r"out of range") as exc:
        load(path)
    assert exc.value.loc.line == 5


def test_a_wrong_port_name_next_to_a_vector_is_reported_as_such(tmp_path):
    # a wrong output feeding a width-checking block: the name, not the selector's width
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2, 3, 4]}",
                            "sel: {type: selector, indices: [1, 3]}"], ["c.yy -> sel.u"])
    with pytest.raises(UserError, match=r"block 'c' \(constant\) has no output port 'yy' "
                       r"\(did you mean 'y'\?\)") as exc:
        load(path)
    assert exc.value.loc.line == 5
    # a whole vector output wired to a wrong input: the input is named, not the output
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2, 3, 4]}",
                            "sel: {type: selector, indices: [1, 3]}"], ["c.y -> sel.uu"])
    with pytest.raises(UserError, match=r"block 'sel' \(selector\) has no input port 'uu' "
                       r"\(did you mean 'u'\?\)"):
        load(path)


def test_a_wrong_list_or_matrix_entry_is_named_by_position(tmp_path):
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2]}",
                            "sel: {type: selector, indices: [1, [2]]}"], ["c.y -> sel.u"])
    with pytest.raises(UserError, match=r"parameter 'indices' of block 'sel' \(entry 2\) "
                       r"must be a number, got \[2\]"):
        load(path)
    path = _yaml(tmp_path, ["c: {type: constant, value: [1, 2]}",
                            "K: {type: gain, k: [[1, 2], [3, [4]]]}"], ["c.y -> K.u"])
    with pytest.raises(UserError, match=r"parameter 'k' of block 'K' \(row 2, column 2\) "
                       r"must be a number"):
        load(path)


def test_matrix_gain_checks_its_input_width():
    d = _diagram([Constant("c", value=[1.0, 2.0]), Gain("K", k=[[1, 2, 3]])], ["c.y -> K.u"])
    with pytest.raises(DiagramError, match=r"width 2 but input 'K.u' has width 3"):
        d.compile()


def test_mimo_linearisation_at_vector_elements_equals_the_closed_loop():
    """Points at single elements (N.u[1], N.u[2] -> pos.y[1], pos.y[2]) give the MIMO
    closed loop (A - B K, B N, C_pos, 0) of the example, built here from its matrices."""
    from pathlib import Path
    from blocks.core.analysis.linearization import linearize_diagram
    df = load(Path(__file__).resolve().parents[1] / "examples" / "mimo_state_feedback.yaml")
    b = df.data["blocks"]
    A, B = np.array(b["plant"]["A"], float), np.array(b["plant"]["B"], float)
    K, N = np.array(b["K"]["k"], float), np.array(b["N"]["k"], float)
    T = linearize_diagram(df.diagram, ["N.u[1]", "N.u[2]"], ["pos.y[1]", "pos.y[2]"],
                          [0.0] * 4, 0.0)
    np.testing.assert_allclose(T.A, A - B @ K, atol=1e-6)
    np.testing.assert_allclose(T.B, B @ N, atol=1e-6)
    np.testing.assert_allclose(T.C, [[1, 0, 0, 0], [0, 0, 1, 0]], atol=1e-6)
    np.testing.assert_allclose(T.D, np.zeros((2, 2)), atol=1e-6)


def test_linearize_names_a_vector_point_as_needing_one_element(cli):
    from pathlib import Path
    example = Path(__file__).resolve().parents[1] / "examples" / "mimo_state_feedback.yaml"
    code, out, err = cli("linearize", str(example), "--open", "plant.u")
    assert code != 0
    assert "is a vector of width 2" in err + out and "plant.u[1]" in err + out


def test_vectors_through_a_subsystem_and_named_outputs(tmp_path, cli):
    (tmp_path / "sub.yaml").write_text("inports: [r]\noutports: {y: g.y}\nblocks:\n"
                                       "  g: {type: gain, k: 3}\nwires:\n  - in.r -> g.u\n")
    top = ("blocks:\n  c: {type: constant, value: [1, 2]}\n"
           "  s: {type: subsystem, file: sub.yaml}\n  sc: {type: scope}\n"
           "wires:\n  - c.y -> s.r\n  - s.y -> sc.u1\nsimulation: {t_end: 0.1, dt: 0.1}\n"
           "outputs:\n  final: [FINAL]\n")
    (tmp_path / "top.yaml").write_text(top.replace("FINAL", '"s.y[2]"'))
    code, out, err = cli("run", str(tmp_path / "top.yaml"), "--out", str(tmp_path / "r"),
                         "--no-progress")
    assert code == 0, err
    assert "final s.y[2] = 6" in out
    header = (tmp_path / "r" / "top.csv").read_text().splitlines()[0]
    assert header == "t,c.y[1],c.y[2],s.g.y[1],s.g.y[2]"
    with np.load(tmp_path / "r" / "top.npz") as npz:
        np.testing.assert_array_equal(npz["s.g.y[2]"], [6.0, 6.0])
    (tmp_path / "top.yaml").write_text(top.replace("FINAL", "s.y"))
    code, out, err = cli("run", str(tmp_path / "top.yaml"), "--out", str(tmp_path / "r"),
                         "--no-progress")
    assert code != 0 and "'s.y' is a vector of width 2" in err + out


def test_check_and_blocks_print_widths(cli):
    from pathlib import Path
    example = Path(__file__).resolve().parents[1] / "examples" / "mimo_state_feedback.yaml"
    code, out, err = cli("check", str(example))
    assert code == 0, err
    assert "vector signals (width): ref.y [2], N.y [2], K.y [2], ctrl.y [2], plant.y [4]" in out
    code, out, err = cli("blocks", "gain")
    assert code == 0 and "inputs: u[*]   outputs: y " in out
    code, out, err = cli("blocks", "demux")
    assert code == 0 and "inputs: u[1..2]   outputs: y1, y2" in out


def test_matrix_gain_and_limits_with_per_variant_entries():
    """A batch: K[0][0] and upper[0] differ between 3 variants, as numpy computes them."""
    k11, up = np.array([1.0, 2.0, 3.0]), np.array([1.0, 3.0, 5.0])

    def make():
        return _diagram([Constant("c", value=[1.0, 2.0]), Gain("K", k=[[k11, 1.0], [0.0, 2.0]]),
                         Saturation("s", lower=-1.0, upper=[up, 3.0])],
                        ["c.y -> K.u", "K.y -> s.u"])
    for r in _both(make, t_end=0.2, dt=0.1, lanes=3):
        np.testing.assert_array_equal(r["K.y[1]"][:, -1], k11 * 1.0 + 2.0)
        np.testing.assert_array_equal(r["s.y[1]"][:, -1], np.clip(k11 + 2.0, -1.0, up))
        np.testing.assert_array_equal(r["s.y[2]"][:, -1], np.clip(4.0, -1.0, 3.0) * np.ones(3))


def test_list_parameters_use_named_parameters(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("parameters: {a: 2.0}\nblocks:\n  c: {type: constant, value: [1, a]}\n"
                    "  K: {type: gain, k: [[a, 1], [0, 2*a]]}\nwires:\n  - c.y -> K.u\n"
                    "simulation: {t_end: 0.1, dt: 0.1}\n")
    df = load(path, ["params.a=3"])
    r = simulate(df.diagram, 0.1, 0.1)
    np.testing.assert_array_equal(r["K.y"][-1], np.array([[3, 1], [0, 6]]) @ [1, 3])


def test_draw_shows_a_vector_wire_once_and_an_element_wire_as_an_element():
    from blocks.app.draw_command import graph
    d = _diagram([Constant("c", value=[1.0, 2.0, 3.0]), Gain("g", k=2.0), Gain("e", k=1.0)],
                 ["c.y -> g.u", "c.y[2] -> e.u"])
    d.compile()
    nodes, edges, _ = graph(d)
    got = sorted((e.src, e.sport, e.dst, e.dport) for e in edges)
    assert got == [("c", "y[1..3]", "g", "u[1..3]"), ("c", "y[2]", "e", "u")]
    boxes = {n.name: (n.inputs, n.outputs) for n in nodes}
    assert boxes["c"] == ([], ["y[1..3]", "y[2]"]) and boxes["g"] == (["u[1..3]"], ["y[1..3]"])


def test_per_element_limits_out_of_order_are_shown_as_lists():
    with pytest.raises(DiagramError, match=r"lower \[1, 2\] must not exceed upper \[0, 3\]$"):
        Saturation("sat", lower=[1.0, 2.0], upper=[0.0, 3.0])

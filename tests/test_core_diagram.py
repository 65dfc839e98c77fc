"""Diagram compilation errors: each names what is wrong and where."""
from __future__ import annotations

import re

import pytest

from blocks.core import Diagram, DiagramError, simulate
from blocks.std.dynamic import Integrator, TransferFcn, UnitDelay
from blocks.std.math import Gain, Sum
from blocks.std.sources import Constant


def compile_error(d: Diagram) -> str:
    with pytest.raises(DiagramError) as info:
        d.compile()
    return info.value.message


def loop_wires(msg: str) -> list[tuple[str, str]]:
    m = re.match(r"algebraic loop: (.*?) \(blocks ([^)]*)\)", msg)
    assert m, msg
    wires = [tuple(w.split(" -> ")) for w in m.group(1).split("; ")]
    return wires, m.group(2).split(", ")


def test_algebraic_loop_names_its_blocks_and_ports_only():
    d = Diagram()
    d.add(Gain("out"))
    d.add(Constant("c"))
    d.add(Sum("s", signs="++"))
    d.add(Gain("a"))
    d.add(Gain("b"))
    for w in ("c.y -> s.u1", "b.y -> s.u2", "s.y -> a.u", "a.y -> b.u", "b.y -> out.u"):
        d.connect(*w.split(" -> "))
    msg = compile_error(d)
    wires, names = loop_wires(msg)
    assert set(wires) == {("b.y", "s.u2"), ("s.y", "a.u"), ("a.y", "b.u")}
    assert sorted(names) == ["a", "b", "s"]
    # the wires are listed in the order of the cycle
    for (src, _), (_, dst) in zip(wires[1:] + wires[:1], wires):
        assert src.split(".")[0] == dst.split(".")[0]
    assert "unit_delay" in msg  # says how to fix it


def test_self_loop():
    d = Diagram()
    d.add(Gain("g"))
    d.connect("g.y", "g.u")
    wires, names = loop_wires(compile_error(d))
    assert wires == [("g.y", "g.u")] and names == ["g"]


def test_biproper_transfer_function_closes_an_algebraic_loop():
    d = Diagram()
    d.add(TransferFcn("tf", num=[1.0, 1.0], den=[1.0, 2.0]))  # D = 1: feedthrough
    d.add(Gain("k"))
    d.connect("tf.y", "k.u")
    d.connect("k.y", "tf.u")
    _, names = loop_wires(compile_error(d))
    assert sorted(names) == ["k", "tf"]


@pytest.mark.parametrize("breaker", [lambda: Integrator("x"), lambda: UnitDelay("x"),
                                     lambda: TransferFcn("x", num=[1.0], den=[1.0, 1.0])])
def test_a_stateful_block_breaks_the_loop(breaker):
    d = Diagram()
    d.add(Gain("k", k=-1.0))
    d.add(breaker())
    d.connect("k.y", "x.u")
    d.connect("x.y", "k.u")
    sched = d.compile()
    order = [sched.blocks[b].name for b in sched.order]
    assert order.index("x") < order.index("k")


def test_unwired_input_names_block_and_port():
    d = Diagram()
    d.add(Constant("c"))
    d.add(Sum("s", signs="+-"))
    d.connect("c.y", "s.u1")
    msg = compile_error(d)
    assert "'s.u2'" in msg and "not connected" in msg


def test_input_wired_twice_names_both_wires():
    d = Diagram()
    d.add(Constant("a"))
    d.add(Constant("b"))
    d.add(Gain("g"))
    d.connect("a.y", "g.u")
    d.connect("b.y", "g.u")
    msg = compile_error(d)
    assert "'g.u'" in msg and "a.y -> g.u" in msg and "b.y -> g.u" in msg


def test_unknown_block_in_wire_suggests_nearest():
    d = Diagram()
    d.add(Constant("source"))
    d.add(Gain("gain1"))
    d.connect("sourse.y", "gain1.u")
    msg = compile_error(d)
    assert "'sourse'" in msg and "did you mean 'source'" in msg


def test_unknown_port_in_wire_suggests_nearest():
    d = Diagram()
    d.add(Constant("c"))
    d.add(Sum("s", signs="++"))
    d.connect("c.y", "s.u1")
    d.connect("c.y", "s.u3")
    msg = compile_error(d)
    assert "no input port 'u3'" in msg and "did you mean 'u" in msg
    d2 = Diagram()
    d2.add(Constant("c"))
    d2.add(Gain("g"))
    d2.connect("c.why", "g.u")
    assert "no output port 'why'" in compile_error(d2)


def test_wire_from_an_input_says_so():
    d = Diagram()
    d.add(Gain("a"))
    d.add(Gain("b"))
    d.connect("a.u", "b.u")
    assert "'u' is an input" in compile_error(d)


def test_bad_port_reference_and_names():
    d = Diagram()
    with pytest.raises(DiagramError, match="BLOCK.PORT"):
        d.connect("plant", "g.u")
    d.add(Gain("g"))
    with pytest.raises(DiagramError, match="two blocks are named 'g'"):
        d.add(Gain("g"))
    with pytest.raises(DiagramError, match="identifier"):
        d.add(Gain("1g"))


def test_simulation_settings_errors():
    d = Diagram()
    d.add(Constant("c"))
    with pytest.raises(DiagramError, match="did you mean 'rk4"):  # rk4 or rk45
        simulate(d, 1.0, 0.1, solver="rk5")
    with pytest.raises(DiagramError, match="whole number of steps"):
        simulate(d, 1.0, 0.3)
    with pytest.raises(DiagramError, match="dt"):
        simulate(d, 1.0, 0.0)
    with pytest.raises(DiagramError, match="did you mean 'c.y'"):
        simulate(d, 1.0, 0.1, log=["c.z"])
    r = simulate(d, 1.0, 0.1)
    with pytest.raises(KeyError, match="did you mean 'c.y'"):
        r["c.x"]

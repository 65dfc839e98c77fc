"""divesim draw: every shipped diagram draws to SVG and PNG, boxes never overlap, wires
start and end at their ports, feedback runs back below the boxes, subsystems collapse."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from blocks.app.draw_command import draw
from blocks.app.layout import overlaps
from blocks.core.load.loader import load

REPO = Path(__file__).resolve().parents[1]
SHIPPED = sorted((REPO / "diagrams").glob("*.yaml"))


@pytest.fixture(scope="module")
def fmu_file(tmp_path_factory):
    from blocks.auv import plant_fmu
    return plant_fmu.build_fmu(tmp_path_factory.mktemp("draw_fmu"))


def shipped(path, fmu_file, tmp_path):
    """A shipped diagram; the FMU one pointed at a freshly built FMU."""
    if "fmu" not in path.name:
        return path
    copy = tmp_path / path.name
    copy.write_text(path.read_text().replace("path: ../build/AUVDiving.fmu", f"path: {fmu_file}"))
    return copy


def check_geometry(lay, diagram):
    assert overlaps(lay) == []
    bottom = max(n.y + n.h for n in lay.nodes.values())
    for e in lay.edges:
        assert e.points[0] == lay.nodes[e.src].out_port(e.sport)
        assert e.points[-1] == lay.nodes[e.dst].in_port(e.dport)
        if e.feedback:  # it runs back (leftwards) along a lane below every box
            runs = [(a, b) for a, b in zip(e.points, e.points[1:]) if a[1] == b[1] > bottom]
            assert any(b[0] < a[0] for a, b in runs), e
    # every wire is drawn, except those inside a collapsed subsystem (one box)
    box = lambda name: name if name in lay.nodes else name.split(".")[0]  # noqa: E731
    assert len(lay.edges) == sum(1 for w in diagram.wires
                                 if box(w.src[0]) != box(w.dst[0]) or w.src[0] in lay.nodes)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_shipped_diagram_draws_to_svg_and_png(path, cli, tmp_path, fmu_file):
    path = shipped(path, fmu_file, tmp_path)
    diagram = load(path).diagram
    lay, _ = draw(diagram)
    check_geometry(lay, diagram)
    assert any(e.feedback for e in lay.edges)  # every shipped diagram is a closed loop
    for suffix in ("svg", "png"):
        out = tmp_path / f"d.{suffix}"
        code, stdout, err = cli("draw", path, "-o", out)
        assert code == 0, err
    root = ET.parse(tmp_path / "d.svg").getroot()
    texts = {t.text for t in root.iter("{http://www.w3.org/2000/svg}text")}
    for name, node in lay.nodes.items():   # the blocks, a subsystem as one box
        assert name in texts and node.kind in texts
        assert set(node.inputs + node.outputs) <= texts
    rects = [r for r in root.iter("{http://www.w3.org/2000/svg}rect")]
    assert len(rects) == len(lay.nodes)
    assert (tmp_path / "d.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


SUB = """\
inports: [r, y]
outports: {u: k.y}
parameters: {gain: 2.0}
blocks:
  e: {type: sum, signs: "+-"}
  k: {type: gain, k: gain}
wires:
  - in.r -> e.u1
  - in.y -> e.u2
  - e.y -> k.u
"""
TOP = """\
name: top
blocks:
  ref: {type: step, final: 1.0}
  auto: {type: subsystem, file: loop.yaml, params: {gain: 3.0}}
  g: {type: transfer_fcn, num: [1.0], den: [1.0, 1.0]}
wires:
  - ref.y -> auto.r
  - g.y -> auto.y
  - auto.u -> g.u
simulation: {t_end: 1.0, dt: 0.01}
"""


def test_a_subsystem_is_one_box_or_expanded_in_a_frame(tmp_path, cli):
    (tmp_path / "loop.yaml").write_text(SUB)
    (tmp_path / "top.yaml").write_text(TOP)
    diagram = load(tmp_path / "top.yaml").diagram
    lay, frames = draw(diagram)
    assert set(lay.nodes) == {"ref", "auto", "g"} and frames == {}
    assert lay.nodes["auto"].kind == "subsystem"
    # the subsystem's ports carry its declared names
    assert lay.nodes["auto"].inputs == ["r", "y"] and lay.nodes["auto"].outputs == ["u"]
    assert overlaps(lay) == [] and len(lay.edges) == 3
    lay, frames = draw(diagram, expand=True)
    check_geometry(lay, diagram)
    x, y, w, h = frames["auto"]
    for name in ("auto.e", "auto.k"):
        n = lay.nodes[name]
        assert x < n.x and n.x + n.w < x + w and y < n.y and n.y + n.h < y + h
    code, out, err = cli("draw", tmp_path / "top.yaml", "--expand", "-o", tmp_path / "t.svg")
    assert code == 0 and "4 boxes" in out


def test_draw_rejects_an_unknown_format(cli, tmp_path):
    code, _, err = cli("draw", SHIPPED[0], "-o", tmp_path / "d.pdf")
    assert code == 2 and ".svg or a .png" in err

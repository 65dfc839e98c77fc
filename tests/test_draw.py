"""divesim draw: every shipped diagram draws to SVG and PNG, boxes never overlap, wires
start and end at their ports, feedback runs back below the boxes, subsystems collapse."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from blocks.app.draw_command import draw, label_boxes
from blocks.app.layout import CHAR_W, overlaps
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
    for e in lay.edges:
        assert e.points[0] == lay.nodes[e.src].out_port(e.sport)
        assert e.points[-1] == lay.nodes[e.dst].in_port(e.dport)
        if e.feedback:  # it runs back (leftwards) along a lane below every box of its row
            row = [n for n in lay.nodes.values() if n.row == lay.nodes[e.src].row]
            bottom = max(n.y + n.h for n in row)
            runs = [(a, b) for a, b in zip(e.points, e.points[1:]) if a[1] == b[1] > bottom]
            assert any(b[0] < a[0] for a, b in runs), e
    assert shared_runs(lay) == []
    # every wire is drawn, except those inside a collapsed subsystem (one box)
    box = lambda name: name if name in lay.nodes else name.split(".")[0]  # noqa: E731
    assert len(lay.edges) == sum(1 for w in diagram.wires
                                 if box(w.src[0]) != box(w.dst[0]) or w.src[0] in lay.nodes)


def shared_runs(lay):
    """Pairs of wires of different signals that run along the same line segment."""
    runs = []
    for e in lay.edges:
        for (x0, y0), (x1, y1) in zip(e.points, e.points[1:]):
            if (x0, y0) != (x1, y1):
                runs.append(((e.src, e.sport), x0 == x1, (x0, y0), (x1, y1)))
    out = []
    for i, (sa, va, a0, a1) in enumerate(runs):
        for sb, vb, b0, b1 in runs[i + 1:]:
            if sa == sb or va != vb:
                continue
            k = 0 if va else 1  # the common coordinate
            if abs(a0[k] - b0[k]) > 0.5:
                continue
            lo_a, hi_a = sorted((a0[1 - k], a1[1 - k]))
            lo_b, hi_b = sorted((b0[1 - k], b1[1 - k]))
            if min(hi_a, hi_b) - max(lo_a, lo_b) > 0.5:
                out.append((sa, sb))
    return out


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_shipped_diagram_draws_to_svg_and_png(path, cli, tmp_path, fmu_file):
    path = shipped(path, fmu_file, tmp_path)
    diagram = load(path).diagram
    lay, _ = draw(diagram)
    check_geometry(lay, diagram)
    check_geometry(draw(diagram, expand=True)[0], diagram)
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


# ---------------------------------------------------------------- 10 to 100 blocks
def cascade_yaml():
    """13 blocks: two nested loops around a chain of lags."""
    lag = "{type: transfer_fcn, num: [1.0], den: [0.2, 1.0]}"
    blocks = {"ref": "{type: step, final: 1.0}", "e1": '{type: sum, signs: "+-"}',
              "k1": "{type: gain, k: 2.0}", "e2": '{type: sum, signs: "+-"}',
              "k2": "{type: gain, k: 3.0}", **{f"p{i}": lag for i in range(1, 9)}}
    wires = ["ref.y -> e1.u1", "e1.y -> k1.u", "k1.y -> p1.u", "p1.y -> p2.u", "p2.y -> p3.u",
             "p3.y -> e2.u1", "e2.y -> k2.u", "k2.y -> p4.u", "p8.y -> e1.u2", "p5.y -> e2.u2"]
    wires += [f"p{i}.y -> p{i + 1}.u" for i in range(4, 8)]
    return blocks, wires


def wide_yaml():
    """60 blocks: four loops of 14 blocks side by side, summed into one output."""
    lag = "{type: transfer_fcn, num: [1.0], den: [0.2, 1.0]}"
    blocks, wires = {"ref": "{type: step, final: 1.0}"}, []
    for c in range(4):
        blocks.update({f"e{c}": '{type: sum, signs: "+-"}', f"k{c}": "{type: gain, k: 2.0}"})
        blocks.update({f"p{c}_{i}": lag for i in range(1, 13)})
        wires += [f"ref.y -> e{c}.u1", f"e{c}.y -> k{c}.u", f"k{c}.y -> p{c}_1.u",
                  f"p{c}_12.y -> e{c}.u2", f"p{c}_12.y -> total.u{c + 1}"]
        wires += [f"p{c}_{i - 1}.y -> p{c}_{i}.u" for i in range(2, 13)]
    blocks.update({"total": '{type: sum, signs: "++++"}', "g": "{type: gain, k: 0.25}",
                   "g2": "{type: gain, k: 1.0}"})
    return blocks, wires + ["total.y -> g.u", "g.y -> g2.u"]


def write_diagram(path, blocks, wires):
    lines = [f"name: {path.stem}", "blocks:"] + [f"  {k}: {v}" for k, v in blocks.items()]
    lines += ["wires:"] + [f"  - {w}" for w in wires] + ["simulation: {t_end: 1.0, dt: 0.01}"]
    path.write_text("\n".join(lines) + "\n")
    return path


def check_readable(lay, frames):
    assert overlaps(lay) == [] and shared_runs(lay) == []
    assert 1 / 3 <= lay.width / lay.height <= 3, (lay.width, lay.height)
    every = [p for e in lay.edges for p in e.points]
    every += [c for n in lay.nodes.values() for c in ((n.x, n.y), (n.x + n.w, n.y + n.h))]
    # everything is inside the picture, below the title's band (y < 0)
    assert all(0 <= x <= lay.width and 0 <= y <= lay.height for x, y in every)
    for label, (x, y, w, h) in label_boxes(lay, frames):
        assert y >= 0
        for n in lay.nodes.values():
            assert not (x < n.x + n.w and n.x < x + w and y < n.y + n.h and n.y < y + h), \
                (label, n.name)
    for n in lay.nodes.values():  # a box's own texts fit in it
        assert CHAR_W * max(len(n.name), len(n.kind)) <= n.w


@pytest.mark.parametrize("make,boxes", [(cascade_yaml, 13), (wide_yaml, 60)],
                         ids=["cascade13", "wide60"])
def test_a_large_diagram_is_a_readable_picture(make, boxes, tmp_path, cli):
    path = write_diagram(tmp_path / f"{make.__name__}.yaml", *make())
    diagram = load(path).diagram
    lay, frames = draw(diagram)
    assert len(lay.nodes) == boxes and lay.rows > 1   # wrapped, not one long strip
    check_geometry(lay, diagram)
    check_readable(lay, frames)
    for suffix in ("svg", "png"):
        code, out, err = cli("draw", path, "-o", tmp_path / f"d.{suffix}")
        assert code == 0 and f"{boxes} boxes" in out, err


def test_an_expanded_subsystem_split_over_rows_keeps_its_frames_clear(tmp_path):
    blocks, wires = cascade_yaml()
    (tmp_path / "inner.yaml").write_text(
        "inports: [r, y]\noutports: {u: k.y}\nblocks:\n  e: {type: sum, signs: \"+-\"}\n"
        "  k: {type: gain, k: 2.0}\n  p: {type: transfer_fcn, num: [1.0], den: [0.2, 1.0]}\n"
        "  q: {type: transfer_fcn, num: [1.0], den: [0.2, 1.0]}\n"
        "wires:\n  - in.r -> e.u1\n  - in.y -> e.u2\n  - e.y -> p.u\n  - p.y -> q.u\n"
        "  - q.y -> k.u\n")
    blocks["e2"] = "{type: subsystem, file: inner.yaml}"
    del blocks["k2"]
    wires = [w.replace("e2.y -> k2.u", "").replace("k2.y -> p4.u", "e2.u -> p4.u")
             .replace("e2.u1", "e2.r").replace("e2.u2", "e2.y") for w in wires]
    path = write_diagram(tmp_path / "nested.yaml", blocks, [w for w in wires if w])
    diagram = load(path).diagram
    for expand in (False, True):
        lay, frames = draw(diagram, expand)
        check_geometry(lay, diagram)
        check_readable(lay, frames)
        for label, (x, y, w, h) in frames.items():  # a frame holds only its own boxes
            for n in lay.nodes.values():
                inside = x < n.x and n.x + n.w < x + w and y < n.y and n.y + n.h < y + h
                assert inside == n.name.startswith(label.split(" ")[0] + "."), (label, n.name)

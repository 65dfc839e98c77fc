"""``divesim draw FILE [-o out.svg|png] [--expand]``: a picture of a block diagram.

Blocks are boxes with their name, type and port names; wires are arrows
(feedback runs back below its row); a subsystem (its leaves are named
``SUB.BLOCK`` once flattened) is one box with the ports its wires cross,
or, with ``--expand``, its blocks inside a dashed frame. The layout is
:mod:`blocks.app.layout`; SVG is written directly, PNG through matplotlib.
"""
from __future__ import annotations

import argparse
from html import escape as _html_escape
from pathlib import Path

from .commands import add_diagram_args, command, load_diagram
from ..core.errors import UserError
from ..core.io.plot import plain
from .layout import CHAR_W, MARGIN, Edge, Layout, Node, layout


def escape(text: str) -> str:
    """&, < and > as XML entities (as xml.sax.saxutils.escape, which imports urllib)."""
    return _html_escape(text, quote=False)


FONT = 12


def graph(diagram, expand: bool = False) -> tuple[list[Node], list[Edge], dict[str, list[str]]]:
    """Nodes and edges of ``diagram``; subsystems collapsed unless ``expand``.

    Returns also the groups: subsystem path -> names of its (drawn) leaf boxes.
    """
    def owner(name: str) -> str:
        return name if expand or "." not in name else name.split(".", 1)[0]

    groups: dict[str, list[str]] = {}
    for name in diagram.blocks:
        parts = name.split(".")
        for k in range(1, len(parts)):
            groups.setdefault(".".join(parts[:k]), []).append(name)
    wires = vector_edges(diagram)
    nodes: dict[str, Node] = {}
    for name, blk in diagram.blocks.items():
        o = owner(name)
        if o == name:
            nodes[name] = Node(name, blk.type_name, ports(blk.inputs, blk.input_groups),
                               ports(blk.outputs, blk.output_groups))
        elif o not in nodes:
            nodes[o] = Node(o, "subsystem", [], [])
    edges = []
    for w in wires:
        src, dst = owner(w.src[0]), owner(w.dst[0])
        if src == dst and src != w.src[0]:
            continue  # inside a collapsed subsystem
        sport = w.src[1] if src == w.src[0] else port_label(diagram, src, w.src, "out")
        dport = w.dst[1] if dst == w.dst[0] else port_label(diagram, dst, w.dst, "in")
        if sport not in nodes[src].outputs:
            nodes[src].outputs.append(sport)
        if dport not in nodes[dst].inputs:
            nodes[dst].inputs.append(dport)
        edges.append(Edge(src, sport, dst, dport))
    return list(nodes.values()), edges, (groups if expand else {})


def _group_of(groups) -> dict:
    """Element port name -> (vector port label ``NAME[1..n]``, its element names)."""
    return {e: (f"{g.name}[1..{g.width}]", g.names) for g in groups.values() if g.width > 1
            for e in g.names}


def ports(scalars, groups) -> list[str]:
    """A box's port labels: a vector once, as ``NAME[1..n]``."""
    by = _group_of(groups)
    return list(dict.fromkeys(by[p.name][0] if p.name in by else p.name for p in scalars))


def vector_edges(diagram):
    """The wires to draw: the element wires of a whole vector (every element of an
    output to the same element of an input) as one wire between ``NAME[1..n]`` labels;
    wires of single elements as they are (then the box lists that element too)."""
    sets: dict[tuple, list] = {}
    for w in diagram.wires:
        sg = _group_of(diagram.blocks[w.src[0]].output_groups).get(w.src[1]) \
            if w.src[0] in diagram.blocks else None
        dg = _group_of(diagram.blocks[w.dst[0]].input_groups).get(w.dst[1]) \
            if w.dst[0] in diagram.blocks else None
        key = (w.src[0], sg and sg[0], w.dst[0], dg and dg[0])
        sets.setdefault(key, []).append((w, sg, dg))
    out = []
    for (sb, sl, db, dl), items in sets.items():
        sg, dg = items[0][1], items[0][2]
        pairs = [(w.src[1], w.dst[1]) for w, _, _ in items]
        if sg and dg and pairs == list(zip(sg[1], dg[1])):
            out.append(type(items[0][0])((sb, sl), (db, dl), items[0][0].loc))
        else:
            out.extend(w for w, _, _ in items)
    return out


def port_label(diagram, sub: str, leaf: tuple[str, str], kind: str) -> str:
    """The name a collapsed subsystem ``sub`` declares for the leaf port ``leaf`` (its
    inport or outport), else the leaf's path inside it."""
    ports = diagram.subsystems.get(sub)
    ref = f"{leaf[0]}.{leaf[1]}"
    if kind == "out":
        names = [p for p, r in getattr(ports, "outputs", {}).items() if r == ref]
    else:
        names = [p for p, ts in getattr(ports, "inputs", {}).items()
                 if any(t == ref for t, _ in ts)]
    return names[0] if names else ref[len(sub) + 1:]


def frames(lay: Layout, groups: dict[str, list[str]], pad: float = 10.0) -> dict:
    """The dashed frame (x, y, w, h) around each expanded subsystem's boxes, by its label:
    the path, or ``PATH (1/2)``... when its boxes are in more than one row."""
    out = {}
    for path, members in sorted(groups.items(), key=lambda kv: -kv[0].count(".")):
        boxes = [lay.nodes[m] for m in members if m in lay.nodes]
        rows = sorted({b.row for b in boxes})
        depth = 1 + max(0, 2 - path.count("."))
        for k, r in enumerate(rows):
            part = [b for b in boxes if b.row == r]
            x0 = min(b.x for b in part) - pad * depth
            y0 = min(b.y for b in part) - pad * depth - FONT
            x1 = max(b.x + b.w for b in part) + pad * depth
            y1 = max(b.y + b.h for b in part) + pad * depth
            label = path if len(rows) == 1 else f"{path} ({k + 1}/{len(rows)})"
            out[label] = (x0, y0, x1 - x0, y1 - y0)
    return out


TITLE_H = 24.0  # the band above the picture that holds the title


def title_width(title: str) -> float:
    """The width the title takes (bold 14 px)."""
    return 20 + 8.6 * len(title)


def label_boxes(lay: Layout, boxes: dict) -> list[tuple[str, tuple]]:
    """The (text, (x, y, w, h)) of every frame label, as drawn (for tests)."""
    return [(p, (x + 4, y + 1, 4 + CHAR_W * len(p), FONT + 2)) for p, (x, y, _, _) in
            boxes.items()]


def svg(lay: Layout, title: str, boxes: dict | None = None) -> str:
    """The layout as an SVG document."""
    boxes = boxes or {}
    width = max(lay.width, title_width(title))
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" '
           f'height="{lay.height + TITLE_H:.0f}" viewBox="0 -{TITLE_H:.0f} {width:.0f} '
           f'{lay.height + TITLE_H:.0f}" font-family="DejaVu Sans, Arial, sans-serif" '
           f'font-size="{FONT}">',
           '<defs><marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" '
           'markerHeight="7" orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" '
           'fill="#333"/></marker></defs>',
           f'<text x="10" y="-6" font-size="14" font-weight="bold">{escape(title)}</text>']
    for path, (x, y, w, h) in boxes.items():
        out.append(f'<rect x="{x:.1f}" y="{y:.1f}" width="{w:.1f}" height="{h:.1f}" fill="none" '
                   f'stroke="#777" stroke-dasharray="6 4"/>')
        out.append(f'<text x="{x + 4:.1f}" y="{y + FONT:.1f}" fill="#555">{escape(path)}</text>')
    for e in lay.edges:
        pts = " ".join(f"{x:.1f},{y:.1f}" for x, y in e.points)
        colour = "#b03020" if e.feedback else "#333"
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="1.3" '
                   f'marker-end="url(#arrow)"><title>{escape(e.src)}.{escape(e.sport)} -&gt; '
                   f'{escape(e.dst)}.{escape(e.dport)}</title></polyline>')
    for n in lay.nodes.values():
        fill = "#eef3fb" if n.kind != "subsystem" else "#f6f0e0"
        out.append(f'<rect x="{n.x:.1f}" y="{n.y:.1f}" width="{n.w:.1f}" height="{n.h:.1f}" '
                   f'rx="4" fill="{fill}" stroke="#335"/>')
        cx = n.x + n.w / 2
        out.append(f'<text x="{cx:.1f}" y="{n.y + 15:.1f}" text-anchor="middle" '
                   f'font-weight="bold">{escape(n.name)}</text>')
        out.append(f'<text x="{cx:.1f}" y="{n.y + n.h - 6:.1f}" text-anchor="middle" '
                   f'fill="#555" font-style="italic">{escape(n.kind)}</text>')
        for p in n.inputs:
            x, y = n.in_port(p)
            out.append(f'<text x="{x + 3:.1f}" y="{y + 4:.1f}" font-size="10">{escape(p)}</text>')
        for p in n.outputs:
            x, y = n.out_port(p)
            out.append(f'<text x="{x - 3:.1f}" y="{y + 4:.1f}" font-size="10" '
                       f'text-anchor="end">{escape(p)}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def png(lay: Layout, title: str, boxes: dict | None = None, dpi: int = 100) -> bytes:
    """The layout drawn with matplotlib, as PNG bytes (same geometry as :func:`svg`)."""
    import io

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch, Rectangle
    width = max(lay.width, title_width(title))
    fig = plt.figure(figsize=(width / dpi, (lay.height + TITLE_H) / dpi), dpi=dpi)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(0, width)
    ax.set_ylim(lay.height, -TITLE_H)
    ax.axis("off")
    pt = 72.0 / dpi  # font sizes in points for pixel sizes
    ax.text(10, -6, plain(title), fontsize=14 * pt, fontweight="bold")
    for path, (x, y, w, h) in (boxes or {}).items():
        ax.add_patch(Rectangle((x, y), w, h, fill=False, ec="#777", ls="--"))
        ax.text(x + 4, y + FONT, plain(path), fontsize=FONT * pt, color="#555")
    for e in lay.edges:
        colour = "#b03020" if e.feedback else "#333"
        xs, ys = zip(*e.points)
        ax.plot(xs[:-1] + (xs[-1] - 6,), ys, color=colour, lw=1.2)
        ax.annotate("", xy=e.points[-1], xytext=(xs[-1] - 8, ys[-1]),
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.2))
    for n in lay.nodes.values():
        fill = "#eef3fb" if n.kind != "subsystem" else "#f6f0e0"
        ax.add_patch(FancyBboxPatch((n.x, n.y), n.w, n.h, boxstyle="round,pad=0,rounding_size=4",
                                    fc=fill, ec="#335"))
        cx = n.x + n.w / 2
        ax.text(cx, n.y + 15, plain(n.name), ha="center", fontsize=FONT * pt, fontweight="bold")
        ax.text(cx, n.y + n.h - 6, plain(n.kind), ha="center", fontsize=FONT * pt, color="#555",
                style="italic")
        for p in n.inputs:
            x, y = n.in_port(p)
            ax.text(x + 3, y + 4, plain(p), fontsize=10 * pt)
        for p in n.outputs:
            x, y = n.out_port(p)
            ax.text(x - 3, y + 4, plain(p), fontsize=10 * pt, ha="right")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    return buf.getvalue()


def draw(diagram, expand: bool = False) -> tuple[Layout, dict]:
    """The layout of ``diagram`` and its subsystem frames, all inside the picture."""
    nodes, edges, groups = graph(diagram, expand)
    lay = layout(nodes, edges)
    boxes = frames(lay, groups)
    if boxes:
        x0 = min(x for x, _, _, _ in boxes.values())
        y0 = min(y for _, y, _, _ in boxes.values())
        lay.shift(max(0.0, MARGIN / 2 - x0), max(0.0, MARGIN / 2 - y0))
        boxes = frames(lay, groups)
        lay.width = max([lay.width] + [x + w + MARGIN / 2 for x, _, w, _ in boxes.values()])
        lay.height = max([lay.height] + [y + h + MARGIN / 2 for _, y, _, h in boxes.values()])
    return lay, boxes


@command("draw", "draw a diagram as SVG or PNG: blocks, ports and wires (feedback runs back)")
def cmd_draw(argv) -> int:
    p = argparse.ArgumentParser(prog="divesim draw", description="Draw a block diagram.")
    add_diagram_args(p)
    p.add_argument("-o", "--out", help="output file, .svg or .png (default: NAME.svg here)")
    p.add_argument("--expand", action="store_true",
                   help="draw the blocks inside subsystems (in dashed frames)")
    args = p.parse_args(argv)
    df = load_diagram(args)
    name = getattr(df, "name", None) or Path(df.path).stem
    out = Path(args.out) if args.out else Path(f"{name}.svg")
    if out.suffix.lower() not in (".svg", ".png"):
        raise UserError(f"-o {out}: write a .svg or a .png file")
    lay, boxes = draw(df.diagram, args.expand)
    from ..core.io.results import write_bytes
    title = f"{name} ({Path(df.path).name})"
    data = svg(lay, title, boxes).encode() if out.suffix.lower() == ".svg" else \
        png(lay, title, boxes)
    write_bytes(out, data)
    print(f"wrote {out} ({len(lay.nodes)} boxes, {len(lay.edges)} wires, "
          f"{sum(e.feedback for e in lay.edges)} feedback)")
    return 0

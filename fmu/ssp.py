"""A diagram as an SSP 1.0 archive: one exported FMU per part, their connections and parameters.

``divesim ssp DIAGRAM -o loop.ssp [--part NAME=PATTERN,... ...]``
(:mod:`blocks.app.ssp_command`) writes a zip with

* ``SystemStructure.ssd``: one ``Component`` per part, ``resources/NAME.fmu``
  (:mod:`fmu.export`, the part's blocks with every wire from another part cut
  into an FMU input named by the input port it fed), a ``Connection`` for
  every wire between parts, and the diagram's ``t_end`` as its
  ``DefaultExperiment``;
* ``resources/NAME.fmu``;
* ``resources/NAME.ssv``: the part's tunable and fixed parameters and values,
  bound to the component by a ``ParameterBinding``.

**Parts.** ``--part NAME=PATTERN[,PATTERN]`` takes the blocks whose
flattened name matches a pattern (``fnmatch``; ``auto`` also takes
``auto.*``, a whole subsystem). The blocks no part took form one more part,
``rest``. Without ``--part`` every top-level subsystem is a part (named as
the subsystem), a source block (no inputs) that only that part reads joins
it (the depth reference goes with the autopilot), and the other blocks are
``rest``; a diagram without subsystems is one part, ``loop``.

Connectors are declared for the inputs fed by another part, the outputs
read by another part and the parameters; FMU inputs left unconnected (for
example an input port with a default) keep their start value.
"""
from __future__ import annotations

import fnmatch
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from blocks.core.errors import UserError, did_you_mean
from blocks.core.io.results import atomic_path

from . import package
from .export import Export, model_identifier
from .package import base_unit

NS = ('xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
      'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
      'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"')
REST = "rest"
LOOP = "loop"  # the one part of a diagram without subsystems


@dataclass
class Part:
    name: str
    blocks: list[str]


def parse_part(text: str) -> tuple[str, list[str]]:
    """``NAME=PATTERN[,PATTERN]`` -> (NAME, patterns); a user error if malformed."""
    name, sep, patterns = text.partition("=")
    name = name.strip()
    pats = [p.strip() for p in patterns.split(",") if p.strip()]
    if not sep or not name or not pats:
        raise UserError(f"--part '{text}': write NAME=PATTERN[,PATTERN], e.g. ctrl=auto.*")
    if not name.isidentifier():
        raise UserError(f"--part '{text}': the name '{name}' must be an identifier")
    return name, pats


def _matches(block: str, pattern: str) -> bool:
    return fnmatch.fnmatchcase(block, pattern) or block.startswith(pattern + ".")


def partition(diagram, parts: list[tuple[str, list[str]]] | None = None) -> list[Part]:
    """The diagram's blocks split into parts (see the module docstring)."""
    names = list(diagram.blocks)
    default = not parts
    if default:
        top = sorted({s for s in diagram.subsystems if "." not in s})
        parts = [(s, [s]) for s in top]
    out, owner = [], {}
    for name, pats in parts:
        if name == REST or name in (p.name for p in out):
            raise UserError(f"--part {name}: "
                            + ("'rest' names the blocks no part takes; choose another name"
                               if name == REST else "two parts have this name"))
        took = []
        for pat in pats:
            hit = [b for b in names if _matches(b, pat)]
            if not hit:
                raise UserError(f"--part {name}={','.join(pats)}: '{pat}' matches no block"
                                f"{did_you_mean(pat, names)}")
            for b in hit:
                if b in owner and owner[b] != name:
                    raise UserError(f"--part: block '{b}' is in two parts, '{owner[b]}' and "
                                    f"'{name}'")
                if b not in owner:
                    owner[b] = name
                    took.append(b)
        out.append(Part(name, took))
    if default:  # a source (no inputs) read by one part only belongs to that part
        readers: dict[str, set[str]] = {}
        for w in diagram.wires:
            if w.dst[0] in owner:
                readers.setdefault(w.src[0], set()).add(owner[w.dst[0]])
        for b in names:
            if b not in owner and not diagram.blocks[b].inputs and len(readers.get(b, ())) == 1:
                owner[b] = next(iter(readers[b]))
                next(p for p in out if p.name == owner[b]).blocks.append(b)
    rest = [b for b in names if b not in owner]
    if rest:
        out.append(Part(REST if out else LOOP, rest))
    return out


@dataclass
class Component:
    part: Part
    export: Export
    inputs: dict[str, tuple[str, str]]  # FMU input -> (component, FMU output) feeding it


def plan(df, parts=None, outputs=None) -> list[Component]:
    """Export every part (not yet written); ``outputs`` are extra signals to expose."""
    diagram = df.diagram
    ps = partition(diagram, parts)
    owner = {b: p.name for p in ps for b in p.blocks}
    signals = {f"{b}.{q.name}" for b, blk in diagram.blocks.items() for q in blk.outputs}
    for ref in outputs or []:
        if ref not in signals:
            raise UserError(f"--outputs: no output port '{ref}'{did_you_mean(ref, signals)}")
    crossing: dict[str, list[str]] = {p.name: [] for p in ps}   # part -> its outputs
    feeds: dict[str, dict[str, tuple[str, str]]] = {p.name: {} for p in ps}
    for w in diagram.wires:
        a, b = owner[w.src[0]], owner[w.dst[0]]
        if a == b:
            continue
        ref = f"{w.src[0]}.{w.src[1]}"
        if ref not in crossing[a]:
            crossing[a].append(ref)
        feeds[b][f"{w.dst[0]}.{w.dst[1]}"] = (a, ref)
    for ref in outputs or []:
        part = owner[ref.rsplit(".", 1)[0]]
        if ref not in crossing[part]:
            crossing[part].append(ref)
    comps = []
    for p in ps:
        ex = Export(df, outputs=crossing[p.name] or None, keep=p.blocks,
                    name=model_identifier(f"{Path(df.path).stem}_{p.name}"))
        comps.append(Component(p, ex, feeds[p.name]))
    return comps


def feedthrough(diagram, comp: Component) -> list[tuple[str, str]]:
    """(input, output) pairs of a part where the output read by another part depends on
    an input fed by another part at the same instant (through direct feedthrough)."""
    blocks = set(comp.part.blocks)
    reads: dict[tuple[str, str], list[tuple[str, str]]] = {}   # output port -> inputs fed
    for w in diagram.wires:
        if w.src[0] in blocks and w.dst[0] in blocks:
            reads.setdefault(w.src, []).append(w.dst)
    outputs = set(comp.export.outputs)
    found = []
    for dst in comp.inputs:
        b, p = dst.rsplit(".", 1)
        stack, seen = [(b, p)], set()
        while stack:
            blk, port = stack.pop()
            if (blk, port) in seen:
                continue
            seen.add((blk, port))
            for o in diagram.blocks[blk].outputs:
                if port in o.feedthrough:
                    ref = f"{blk}.{o.name}"
                    if ref in outputs and (dst, ref) not in found:
                        found.append((dst, ref))
                    stack.extend(reads.get((blk, o.name), []))
    return found


def _connector(name: str, kind: str, unit: str) -> str:
    u = f" unit={quoteattr(unit)}" if unit and base_unit(unit) is not None else ""
    return f'        <ssd:Connector name={quoteattr(name)} kind="{kind}"><ssc:Real{u}/></ssd:Connector>'


def ssd_xml(name: str, comps: list[Component], t_end: float) -> str:
    units = set()
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription {NS} version="1.0" name={quoteattr(name)} '
             'generationTool="divesim ssp">',
             f'  <ssd:System name={quoteattr(name)}>', '    <ssd:Elements>']
    for c in comps:
        ex = c.export
        lines.append(f'      <ssd:Component name={quoteattr(c.part.name)} '
                     'type="application/x-fmu-sharedlibrary" '
                     f'source="resources/{c.part.name}.fmu">')
        lines.append('        <ssd:Connectors>')
        body = []
        for n in ex.inputs:
            if n in c.inputs:
                body.append(_connector(n, "input", ex.units[n]))
                units.add(ex.units[n])
        for n in ex.outputs:
            body.append(_connector(n, "output", ex.units[n]))
            units.add(ex.units[n])
        for p in ex.parameters:
            body.append(_connector(ex.param_name(p), "parameter", p.unit))
            units.add(p.unit)
        lines += [b.replace("        <ssd:Connector", "          <ssd:Connector") for b in body]
        lines.append('        </ssd:Connectors>')
        if ex.parameters:
            lines += ['        <ssd:ParameterBindings>',
                      f'          <ssd:ParameterBinding source="resources/{c.part.name}.ssv"/>',
                      '        </ssd:ParameterBindings>']
        lines.append('      </ssd:Component>')
    lines.append('    </ssd:Elements>')
    links = [f'      <ssd:Connection startElement={quoteattr(src_comp)} '
             f'startConnector={quoteattr(src)} endElement={quoteattr(c.part.name)} '
             f'endConnector={quoteattr(dst)}/>'
             for c in comps for dst, (src_comp, src) in c.inputs.items()]
    if links:  # the schema wants at least one Connection in Connections
        lines += ['    <ssd:Connections>', *links, '    </ssd:Connections>']
    lines.append('  </ssd:System>')
    units = {u for u in units if u and base_unit(u) is not None}
    if units:
        lines.append('  <ssd:Units>')
        for u in sorted(units):
            exps = "".join(f' {k}="{e}"' for k, e in base_unit(u).items())
            lines.append(f'    <ssc:Unit name={quoteattr(u)}><ssc:BaseUnit{exps}/></ssc:Unit>')
        lines.append('  </ssd:Units>')
    lines += [f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{t_end!r}"/>',
              '</ssd:SystemStructureDescription>', '']
    return "\n".join(lines)


def ssv_xml(c: Component) -> str:
    ex = c.export
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssv:ParameterSet {NS} version="1.0" name={quoteattr(c.part.name)}>',
             '  <ssv:Parameters>']
    for p in ex.parameters:
        lines.append(f'    <ssv:Parameter name={quoteattr(ex.param_name(p))}>'
                     f'<ssv:Real value="{package.exact_number(p.value)}"/></ssv:Parameter>')
    lines += ['  </ssv:Parameters>', '</ssv:ParameterSet>', '']
    return "\n".join(lines)


def write_ssp(df, out: str | Path, parts=None, outputs=None, fmi_version: str = "2.0",
              notes: list[str] | None = None) -> Path:
    """Write the SSP of loaded diagram file ``df`` to ``out`` (a file, written atomically).

    ``notes`` (a list) receives the exports' notes (parameters kept constant, and why).
    """
    out = Path(out)
    if out.suffix.lower() != ".ssp":
        raise UserError(f"-o {out}: an SSP archive's name ends in .ssp")
    comps = plan(df, parts, outputs)
    if notes is not None:
        notes += [f"part {c.part.name}: {n}" for c in comps for n in c.export.notes]
        for c in comps:
            pairs = feedthrough(df.diagram, c)
            if pairs:
                shown = ", ".join(f"{i} -> {o}" for i, o in pairs[:3])
                notes.append(f"part {c.part.name}: direct feedthrough from an input another "
                             f"part feeds to an output another part reads ({shown}"
                             f"{', ...' if len(pairs) > 3 else ''}): a master that steps "
                             "every FMU before passing values on (Jacobi: libcosim, fmpy) "
                             "delivers it one step late; see docs/ssp.md")
    name = df.diagram.name
    with tempfile.TemporaryDirectory(prefix="dvssp-") as tmp:
        files = {"SystemStructure.ssd": ssd_xml(name, comps, float(df.simulation["t_end"]))
                 .encode()}
        for c in comps:
            fmu = c.export.write(Path(tmp) / f"{c.part.name}.fmu", fmi_version)
            files[f"resources/{c.part.name}.fmu"] = fmu.read_bytes()
            if c.export.parameters:
                files[f"resources/{c.part.name}.ssv"] = ssv_xml(c).encode()
        with atomic_path(out, 0o644) as partial, zipfile.ZipFile(partial, "w") as zf:
            for n, data in files.items():
                package.zip_write(zf, n, data)
    return out


def simulate_sequential(ssp, stop_time: float, step_size: float, order: list[str],
                        record: list[tuple[str, str]]):
    """Run an SSP of FMI 2.0 Co-Simulation FMUs with a sequential (Gauss-Seidel) master.

    At each communication point the components' inputs are set in ``order``
    (each from the current outputs of the components feeding it, so a
    component with direct feedthrough passes on the value computed from its
    new inputs), then every component steps. Returns an array: for each
    point t_1 .. t_n, the ``record`` values (component, variable) after the
    transfers at that point. Parameter bindings are not applied (the FMUs'
    start values are the exported values). For comparison with libcosim's
    and fmpy's Jacobi masters (docs/ssp.md); fmpy is required. The archive is
    read through :func:`fmu.archive.extract_ssp` (checked, only the FMUs
    extracted, into a temporary folder removed on every exit).
    """
    import shutil

    import numpy as np
    from fmpy.fmi2 import FMU2Slave

    from .archive import extract_ssp
    tmp = Path(tempfile.mkdtemp(prefix="dvssp-"))
    fmus, vrs = {}, {}
    try:
        ssd, found = extract_ssp(ssp, tmp)
        for name, (folder, md) in found.items():
            f = FMU2Slave(guid=md.guid, unzipDirectory=str(folder),
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
            fmus[name], vrs[name] = f, {v.name: v.valueReference for v in md.modelVariables}
            f.instantiate()
            f.setupExperiment(startTime=0.0)
            f.enterInitializationMode()
            f.exitInitializationMode()
        links = [(c.startElement, c.startConnector, c.endElement, c.endConnector)
                 for c in ssd.system.connections]
        n = int(round(stop_time / step_size))
        rows = []
        for k in range(n + 1):
            for name in order:
                for a, out, b, inp in links:
                    if b == name:
                        fmus[b].setReal([vrs[b][inp]], fmus[a].getReal([vrs[a][out]]))
            if k:
                rows.append([fmus[c].getReal([vrs[c][v]])[0] for c, v in record])
            if k < n:
                for f in fmus.values():
                    f.doStep(k * step_size, step_size)
        for f in fmus.values():
            f.terminate()
            f.freeInstance()
        return np.array(rows)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

"""modelDescription.xml and buildDescription.xml of an exported FMU (:mod:`fmu.export`)."""
from __future__ import annotations

from xml.sax.saxutils import quoteattr

from . import build as _build

_BASE = {"kg": {"kg": 1}, "m": {"m": 1}, "s": {"s": 1}, "A": {"A": 1}, "K": {"K": 1},
         "mol": {"mol": 1}, "cd": {"cd": 1}, "rad": {"rad": 1},
         "N": {"kg": 1, "m": 1, "s": -2}}


def base_unit(unit: str) -> dict[str, int] | None:
    """SI base-unit exponents of a unit written like ``kg.m2``, ``1/m``, ``N.m``, ``m/s2``.

    None for a unit this cannot read (it is then declared without a BaseUnit).
    """
    num, _, den = unit.partition("/")
    out: dict[str, int] = {}
    for sign, text in ((1, num), (-1, den)):
        for factor in filter(None, text.split(".")):
            if factor == "1":
                continue
            sym = factor.rstrip("0123456789-")
            power = int(factor[len(sym):] or 1)
            if sym not in _BASE:
                return None
            for k, e in _BASE[sym].items():
                out[k] = out.get(k, 0) + sign * power * e
    return {k: e for k, e in out.items() if e}



def _units(vs) -> list[str]:
    units = sorted({v.unit for v in vs if v.unit and v.kind != "local"})
    if not units:
        return []
    lines = ["  <UnitDefinitions>"]
    for u in units:
        exps = base_unit(u)
        base = "" if exps is None else \
            "<BaseUnit" + "".join(f' {k}="{e}"' for k, e in exps.items()) + "/>"
        lines.append(f"    <Unit name={quoteattr(u)}>{base}</Unit>")
    return lines + ["  </UnitDefinitions>"]


def model_description(ex, token: str, version: str) -> str:
    """The text of ``modelDescription.xml`` of Export ``ex`` (FMI 2.0 or 3.0)."""
    num = _build._number
    vs = ex.variables()
    desc = quoteattr(f"divesim diagram {ex.schedule.diagram.name}: {ex.solver}, "
                     f"dt = {ex.dt:g} s; a doStep takes H/dt steps")
    exp = f'<DefaultExperiment startTime="0" stopTime="{ex.t_end!r}" stepSize="{ex.dt!r}"/>'
    shown = [(vr, v) for vr, v in enumerate(vs) if v.kind != "local"]

    def attrs(v):
        text = f"name={quoteattr(v.name)}"
        if v.doc:
            text += f" description={quoteattr(v.doc)}"
        return text

    def unit(v):
        return f" unit={quoteattr(v.unit)}" if v.unit else ""

    cs_caps = ('canHandleVariableCommunicationStepSize="true" ')
    index = {vr: i + 1 for i, (vr, _) in enumerate(shown)}
    state_vr = {v.name: vr for vr, v in shown if v.kind == "state"}
    if version == "2.0":
        sources = ['    <SourceFiles>',
                   *[f'      <File name="{f}"/>' for f in _build.c_sources("2.0")],
                   '    </SourceFiles>']
        lines = ['<?xml version="1.0" encoding="UTF-8"?>',
                 f'<fmiModelDescription fmiVersion="2.0" modelName="{ex.name}" '
                 f'guid="{token}" description={desc} generationTool="divesim fmu export" '
                 'variableNamingConvention="structured" numberOfEventIndicators="0">',
                 *([f'  <ModelExchange modelIdentifier="{ex.name}" '
                    'completedIntegratorStepNotNeeded="true" '
                    'canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" '
                    'canSerializeFMUstate="true">', *sources, '  </ModelExchange>']
                   if ex.model_exchange else []),
                 f'  <CoSimulation modelIdentifier="{ex.name}" {cs_caps}'
                 'canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" '
                 'canSerializeFMUstate="true">',
                 *sources, '  </CoSimulation>', *_units(vs), f'  {exp}',
                 '  <ModelVariables>']
        for vr, v in shown:
            head = f'    <ScalarVariable {attrs(v)} valueReference="{vr}" '
            if v.kind == "input":
                lines.append(head + 'causality="input" variability="continuous">'
                             f'<Real start="{num(v.start)}"{unit(v)}/></ScalarVariable>')
            elif v.kind == "output":
                lines.append(head + 'causality="output" variability="continuous" '
                             f'initial="calculated"><Real{unit(v)}/></ScalarVariable>')
            elif v.kind in ("tunable", "fixed"):
                lines.append(head + f'causality="parameter" variability="{v.kind}" '
                             f'initial="exact"><Real start="{num(v.start)}"{unit(v)}/>'
                             '</ScalarVariable>')
            elif v.kind == "state":
                lines.append(head + 'causality="local" variability="continuous" '
                             'initial="calculated"><Real/></ScalarVariable>')
            elif v.kind == "der":
                of = index[state_vr[v.name[4:-1]]]
                lines.append(head + 'causality="local" variability="continuous" '
                             f'initial="calculated"><Real derivative="{of}"/>'
                             '</ScalarVariable>')
            else:
                lines.append(head + 'causality="local" variability="constant" '
                             f'initial="exact"><Real start="{num(v.start)}"{unit(v)}/>'
                             '</ScalarVariable>')
        lines.append('  </ModelVariables>')
        outs = [index[vr] for vr, v in shown if v.kind == "output"]
        ders = [index[vr] for vr, v in shown if v.kind == "der"]
        initial = sorted(outs + ders + [index[vr] for vr, v in shown if v.kind == "state"])
        lines += ['  <ModelStructure>', '    <Outputs>',
                  *[f'      <Unknown index="{i}"/>' for i in outs], '    </Outputs>',
                  *(['    <Derivatives>', *[f'      <Unknown index="{i}"/>' for i in ders],
                     '    </Derivatives>'] if ders else []),
                  '    <InitialUnknowns>',
                  *[f'      <Unknown index="{i}"/>' for i in initial],
                  '    </InitialUnknowns>', '  </ModelStructure>', '</fmiModelDescription>',
                  '']
        return "\n".join(lines)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<fmiModelDescription fmiVersion="3.0" modelName="{ex.name}" '
             f'instantiationToken="{token}" description={desc} '
             'generationTool="divesim fmu export" variableNamingConvention="structured">',
             *([f'  <ModelExchange modelIdentifier="{ex.name}" '
                'needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" '
                'canSerializeFMUState="true"/>'] if ex.model_exchange else []),
             f'  <CoSimulation modelIdentifier="{ex.name}" {cs_caps}hasEventMode="false" '
             'canGetAndSetFMUState="true" canSerializeFMUState="true"/>',
             *_units(vs), f'  {exp}', '  <ModelVariables>',
             f'    <Float64 name="time" valueReference="{len(vs)}" causality="independent" '
             'variability="continuous"/>']
    for vr, v in shown:
        head = f'    <Float64 {attrs(v)} valueReference="{vr}" '
        if v.kind == "input":
            lines.append(head + 'causality="input" variability="continuous" '
                         f'start="{num(v.start)}"{unit(v)}/>')
        elif v.kind == "output":
            lines.append(head + 'causality="output" variability="continuous" '
                         f'initial="calculated"{unit(v)}/>')
        elif v.kind in ("tunable", "fixed"):
            lines.append(head + f'causality="parameter" variability="{v.kind}" '
                         f'start="{num(v.start)}"{unit(v)}/>')
        elif v.kind == "state":
            lines.append(head + 'causality="local" variability="continuous" '
                         'initial="calculated"/>')
        elif v.kind == "der":
            lines.append(head + 'causality="local" variability="continuous" '
                         f'initial="calculated" derivative="{state_vr[v.name[4:-1]]}"/>')
        else:
            lines.append(head + 'causality="local" variability="constant" '
                         f'start="{num(v.start)}"{unit(v)}/>')
    lines.append('  </ModelVariables>')
    outs = [vr for vr, v in shown if v.kind == "output"]
    ders = [vr for vr, v in shown if v.kind == "der"]
    initial = sorted(outs + ders + list(state_vr.values()))
    lines += ['  <ModelStructure>',
              *[f'    <Output valueReference="{vr}"/>' for vr in outs],
              *[f'    <ContinuousStateDerivative valueReference="{vr}"/>' for vr in ders],
              *[f'    <InitialUnknown valueReference="{vr}"/>' for vr in initial],
              '  </ModelStructure>', '</fmiModelDescription>', '']
    return "\n".join(lines)

def build_description(name: str, version: str) -> str:
    """``sources/buildDescription.xml``: the C files of the binary."""
    files = "\n".join(f'      <SourceFile name="{f}"/>' for f in _build.c_sources(version))
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<fmiBuildDescription fmiVersion="3.0">\n'
            f'  <BuildConfiguration modelIdentifier="{name}">\n'
            '    <SourceFileSet language="C99">\n'
            f'{files}\n    </SourceFileSet>\n  </BuildConfiguration>\n'
            '</fmiBuildDescription>\n')

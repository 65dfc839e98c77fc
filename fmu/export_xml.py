"""modelDescription.xml and buildDescription.xml of an exported FMU (:mod:`fmu.export`)."""
from __future__ import annotations

from xml.sax.saxutils import quoteattr

from .package import base_unit, c_sources, exact_number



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


#: kind of an exported variable -> (causality, variability, initial, has a start)
_ROLES = {"input": ("input", "continuous", None, True),
          "output": ("output", "continuous", "calculated", False),
          "state": ("local", "continuous", "calculated", False),
          "der": ("local", "continuous", "calculated", False),
          "tunable": ("parameter", "tunable", "exact", True),
          "fixed": ("parameter", "fixed", "exact", True)}
_CONSTANT = ("local", "constant", "exact", True)


def _variable(v, vr: int, v3: bool, derivative_of, attrs: str, unit: str, num) -> str:
    """One variable's element: FMI 2.0 ``<ScalarVariable><Real/>``, 3.0 ``<Float64/>``."""
    causality, variability, initial, has_start = _ROLES.get(v.kind, _CONSTANT)
    if v3 and initial == "exact":
        initial = None  # FMI 3.0's default for parameters and constants
    role = f'causality="{causality}" variability="{variability}"' + \
        (f' initial="{initial}"' if initial else "")
    typed = (f' start="{num(v.start)}"' if has_start else "") + \
        ("" if v.kind in ("state", "der") else unit) + \
        (f' derivative="{derivative_of}"' if derivative_of is not None else "")
    head = f"{attrs} valueReference=\"{vr}\" {role}"
    if v3:
        return f"    <Float64 {head}{typed}/>"
    return f"    <ScalarVariable {head}><Real{typed}/></ScalarVariable>"


def model_description(ex, token: str, version: str) -> str:
    """The text of ``modelDescription.xml`` of Export ``ex`` (FMI 2.0 or 3.0)."""
    num = exact_number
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
                   *[f'      <File name="{f}"/>' for f in c_sources("2.0")],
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
            of = index[state_vr[v.name[4:-1]]] if v.kind == "der" else None
            lines.append(_variable(v, vr, False, of, attrs(v), unit(v), num))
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
        of = state_vr[v.name[4:-1]] if v.kind == "der" else None
        lines.append(_variable(v, vr, True, of, attrs(v), unit(v), num))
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

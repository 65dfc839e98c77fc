"""Build ``AUVDiving.fmu``, the AUV diving plant as a Functional Mock-up Unit.

The FMU is generated from :mod:`blocks.auv.plant_table`, the one table of the
plant's parameters, states, inputs and outputs: this module writes both the
``modelDescription.xml`` and the C header ``params.h`` (value references,
start values, names) from it, so the FMU and the native ``auv_plant`` block
cannot drift apart. The equations themselves are in ``fmu_src/model.c``
(beside this module, with its ``config.h``); :mod:`fmu.package` adds the
shared sources (the FMI-version-independent instance logic
``fmu/src/cosimulation.c`` and the adapters ``fmi2Functions.c`` /
``fmi3Functions.c``), compiles and zips.

FMI 2.0: one binary ``binaries/linux64/AUVDiving.so`` serves Co-Simulation
(fixed-step classic RK4 with parameter ``h_int``) and Model Exchange; the
``sources/`` folder lets ``fmpy compile`` rebuild it.

Usage::

    from blocks.auv.plant_fmu import build_fmu
    path = build_fmu("out")          # -> out/AUVDiving.fmu

or ``divesim fmu build --out DIR`` (see :func:`main`).
"""
from __future__ import annotations

import argparse
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from fmu import package
from fmu.package import FMI_VERSIONS, FmuBuildError, c_sources, exact_number

from . import plant_table

MODEL_IDENTIFIER = "AUVDiving"
MODEL_NAME = "AUVDiving"
#: The plant's own C sources: its equations (model.c) and its config.h.
SOURCE_DIR = Path(__file__).resolve().parent / "fmu_src"
MODEL_SOURCES = ("config.h", "model.c")
#: Every hand-written source, in the order the instantiation token hashes them.
HASHED_SOURCES = ("config.h", "model.h", "model.c", "cosimulation.h", "cosimulation.c")

#: Parameters of the FMU that are not plant parameters (name, default, unit, description).
FMU_PARAMETERS = (
    ("h_int", 1e-3, "s", "internal fixed step of the Co-Simulation RK4: a doStep of H "
                         "takes n = ceil(H/h_int) classic RK4 substeps of H/n (must be > 0)"),
)

DISPLAY_UNITS = {"rad": ("deg", 57.29577951308232), "rad/s": ("deg/s", 57.29577951308232)}
DERIVATIVE_UNIT = {"m": "m/s", "rad": "rad/s", "rad/s": "rad/s2"}

#: Sparsity of the model (what model.c computes), by variable name, with the
#: FMI dependenciesKind of each entry. Checked against the analytic Jacobian
#: in tests/test_fmu_build.py.
#:   der(z)     = -u0 sin(theta)
#:   der(theta) = q
#:   der(q)     = (k_B B_zCB sin(theta) + k_Mq C_Mq u0 q + k_Mds C_Mds u0^2 delta + d_q) / J
DERIVATIVE_DEPENDENCIES: dict[str, dict[str, str]] = {
    "z": {"theta": "dependent"},
    "theta": {"q": "constant"},
    "q": {"theta": "dependent", "q": "fixed", "delta": "fixed", "d_q": "fixed"},
}
#: ... and of the initial unknowns on parameters and inputs (Initialization Mode).
INITIAL_DEPENDENCIES: dict[str, dict[str, str]] = {
    "z": {"z0": "constant"},
    "theta": {"theta0": "constant"},
    "q": {"q0": "constant"},
    "der(z)": {"u0": "dependent", "theta0": "dependent"},
    "der(theta)": {"q0": "constant"},
    "der(q)": {name: "dependent" for name in (
        "u0", "I_y", "B_zCB", "C_Mq", "C_Mqdot", "C_Mds", "k_B", "k_Mq", "k_Mqdot",
        "k_Mds", "k_Iy", "theta0", "q0", "delta", "d_q")},
}

DEFAULT_EXPERIMENT = {"startTime": "0", "stopTime": "20", "stepSize": "0.001"}
LOG_CATEGORIES = (("logStatusError", "errors (always logged)"),
                  ("logStatusWarning", "warnings (always logged)"),
                  ("logAll", "every FMI call, when debug logging is on"))


@dataclass(frozen=True)
class Variable:
    """One real variable of the FMU, in value-reference order."""
    name: str            # FMI name, e.g. "der(z)"
    cname: str           # C identifier, e.g. "der_z"
    vr: int
    kind: str            # "state", "derivative", "input" or "parameter"
    unit: str
    description: str
    start: float | None  # None for calculated variables
    derivative_of: int | None = None  # 1-based index of the state

    @property
    def index(self) -> int:
        """1-based index in ModelVariables (as ModelStructure refers to it)."""
        return self.vr + 1


def variables() -> list[Variable]:
    """All real variables of the FMU, in value-reference (and index) order.

    States ``z, theta, q`` (outputs), their derivatives, the inputs, every
    plant parameter of :data:`blocks.auv.plant_table.PARAMETERS` (including
    the initial state ``z0, theta0, q0``) and ``h_int``.
    """
    out: list[Variable] = []

    def add(name, cname, kind, unit, description, start, derivative_of=None):
        if not cname.isidentifier():
            raise FmuBuildError(f"plant_table name '{name}' is not a C identifier")
        if package.base_unit(unit) is None:
            raise FmuBuildError(f"unit '{unit}' of '{name}' is not made of SI units "
                                "(fmu.package.base_unit)")
        out.append(Variable(name, cname, len(out), kind, unit, description,
                            None if start is None else float(start), derivative_of))

    for name, unit, doc in plant_table.STATES:
        add(name, name, "state", unit, doc, None)
    for i, (name, unit, doc) in enumerate(plant_table.STATES):
        add(f"der({name})", f"der_{name}", "derivative", DERIVATIVE_UNIT[unit],
            f"time derivative of {name}", None, derivative_of=i + 1)
    for name, unit, doc in plant_table.INPUTS:
        add(name, name, "input", unit, doc, 0.0)
    for p in plant_table.PARAMETERS:
        add(p.name, p.name, "parameter", p.unit, p.description, p.default)
    for name, default, unit, doc in FMU_PARAMETERS:
        add(name, name, "parameter", unit, doc, default)
    names = [v.name for v in out]
    if len(set(names)) != len(names):
        raise FmuBuildError(f"duplicate variable names in plant_table: {names}")
    return out


def _unknown(by_name: dict[str, Variable], name: str, deps: dict[str, str],
             kinds: bool = True) -> str:
    items = sorted((by_name[d].index, kind) for d, kind in deps.items())
    text = f'<Unknown index="{by_name[name].index}" dependencies="{" ".join(str(i) for i, _ in items)}"'
    if kinds:
        text += f' dependenciesKind="{" ".join(k for _, k in items)}"'
    return text + "/>"


def model_description_xml(guid: str = "@GUID@", fmi_version: str = "2.0") -> str:
    """The text of ``modelDescription.xml`` (FMI 2.0 or 3.0) with the given GUID."""
    if fmi_version == "3.0":
        return _model_description_xml3(guid)
    if fmi_version != "2.0":
        raise FmuBuildError(f"unsupported FMI version '{fmi_version}' (use 2.0 or 3.0)")
    vs = variables()
    by_name = {v.name: v for v in vs}
    source_files = "\n".join(f'      <File name="{f}"/>' for f in c_sources("2.0"))
    caps = ('canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true"\n'
            '    canSerializeFMUstate="true" providesDirectionalDerivative="true"')
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<fmiModelDescription',
        '  fmiVersion="2.0"',
        f'  modelName="{MODEL_NAME}"',
        f'  guid="{guid}"',
        '  description="AUV diving plane: depth z, pitch theta, pitch rate q driven by the '
        'stern plane delta and a disturbance moment d_q (Lakhekar et al. eqs 55-57)"',
        '  generationTool="divesim fmu build"',
        '  variableNamingConvention="structured"',
        '  numberOfEventIndicators="0">',
        '',
        f'  <ModelExchange modelIdentifier="{MODEL_IDENTIFIER}" completedIntegratorStepNotNeeded="true"',
        f'    {caps}>',
        '    <SourceFiles>', source_files, '    </SourceFiles>',
        '  </ModelExchange>',
        '',
        f'  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" canHandleVariableCommunicationStepSize="true"',
        f'    {caps}>',
        '    <SourceFiles>', source_files, '    </SourceFiles>',
        '  </CoSimulation>',
        '',
        *_units_xml(vs),
        '  <LogCategories>',
    ]
    lines += [f'    <Category name="{n}" description="{d}"/>' for n, d in LOG_CATEGORIES]
    lines += ['  </LogCategories>', '',
              '  <DefaultExperiment ' + " ".join(f'{k}="{v}"' for k, v in DEFAULT_EXPERIMENT.items())
              + '/>', '', '  <ModelVariables>']
    attrs = {"state": 'causality="output" variability="continuous" initial="calculated"',
             "derivative": 'causality="local" variability="continuous" initial="calculated"',
             "input": 'causality="input" variability="continuous"',
             "parameter": 'causality="parameter" variability="fixed" initial="exact"'}
    for v in vs:
        lines.append(f'    <!-- index {v.index} -->')
        lines.append(f'    <ScalarVariable name={quoteattr(v.name)} valueReference="{v.vr}" '
                     f'description={quoteattr(v.description)}')
        lines.append(f'      {attrs[v.kind]}>')
        real = f'unit="{v.unit}"'
        if v.start is not None:
            real += f' start="{exact_number(v.start)}"'
        if v.derivative_of is not None:
            real += f' derivative="{v.derivative_of}"'
        lines.append(f'      <Real {real}/>')
        lines.append('    </ScalarVariable>')
    lines += ['  </ModelVariables>', '', '  <ModelStructure>', '    <Outputs>']
    states = [v for v in vs if v.kind == "state"]
    # An output that is a state depends (with constant factor 1) on that state.
    lines += [f'      {_unknown(by_name, v.name, {v.name: "constant"})}' for v in states]
    lines += ['    </Outputs>', '    <Derivatives>']
    lines += [f'      {_unknown(by_name, f"der({v.name})", DERIVATIVE_DEPENDENCIES[v.name])}'
              for v in states]
    lines += ['    </Derivatives>', '    <InitialUnknowns>']
    initial = [v for v in vs if v.kind in ("state", "derivative")]
    lines += [f'      {_unknown(by_name, v.name, INITIAL_DEPENDENCIES[v.name])}' for v in initial]
    lines += ['    </InitialUnknowns>', '  </ModelStructure>', '', '</fmiModelDescription>', '']
    return "\n".join(lines)


def _units_xml(vs: list[Variable]) -> list[str]:
    lines = ['  <UnitDefinitions>']
    for unit in sorted({v.unit for v in vs}):
        exps = " ".join(f'{k}="{e}"' for k, e in package.base_unit(unit).items())
        lines.append(f'    <Unit name="{unit}">')
        lines.append(f'      <BaseUnit {exps}/>' if exps else '      <BaseUnit/>')
        if unit in DISPLAY_UNITS:
            dname, factor = DISPLAY_UNITS[unit]
            lines.append(f'      <DisplayUnit name="{dname}" factor="{exact_number(factor)}"/>')
        lines.append('    </Unit>')
    return lines + ['  </UnitDefinitions>', '']


def _model_description_xml3(guid: str) -> str:
    """FMI 3.0: the same variables (value references as in FMI 2.0) plus ``time``."""
    vs = variables()
    by_name = {v.name: v for v in vs}
    time_vr = len(vs)
    caps = ('canGetAndSetFMUState="true" canSerializeFMUState="true"\n'
            '    providesDirectionalDerivatives="true" providesAdjointDerivatives="true"')
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<fmiModelDescription',
        '  fmiVersion="3.0"',
        f'  modelName="{MODEL_NAME}"',
        f'  instantiationToken="{guid}"',
        '  description="AUV diving plane: depth z, pitch theta, pitch rate q driven by the '
        'stern plane delta and a disturbance moment d_q (Lakhekar et al. eqs 55-57)"',
        '  generationTool="divesim fmu build"',
        '  variableNamingConvention="structured">',
        '',
        f'  <ModelExchange modelIdentifier="{MODEL_IDENTIFIER}" needsCompletedIntegratorStep="false"',
        f'    {caps}/>',
        '',
        f'  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" canHandleVariableCommunicationStepSize="true"',
        f'    hasEventMode="false" {caps}/>',
        '',
        *_units_xml(vs),
        '  <LogCategories>',
    ]
    lines += [f'    <Category name="{n}" description="{d}"/>' for n, d in LOG_CATEGORIES]
    lines += ['  </LogCategories>', '',
              '  <DefaultExperiment ' + " ".join(f'{k}="{v}"' for k, v in DEFAULT_EXPERIMENT.items())
              + '/>', '', '  <ModelVariables>',
              f'    <Float64 name="time" valueReference="{time_vr}" causality="independent" '
              'variability="continuous" unit="s" description="simulation time"/>']
    attrs = {"state": 'causality="output" variability="continuous" initial="calculated"',
             "derivative": 'causality="local" variability="continuous" initial="calculated"',
             "input": 'causality="input" variability="continuous"',
             "parameter": 'causality="parameter" variability="fixed" initial="exact"'}
    for v in vs:
        extra = f' unit="{v.unit}"'
        if v.start is not None:
            extra += f' start="{exact_number(v.start)}"'
        if v.derivative_of is not None:
            extra += f' derivative="{v.derivative_of - 1}"'  # the state's value reference
        lines.append(f'    <Float64 name={quoteattr(v.name)} valueReference="{v.vr}" '
                     f'description={quoteattr(v.description)}')
        lines.append(f'      {attrs[v.kind]}{extra}/>')
    lines += ['  </ModelVariables>', '', '  <ModelStructure>']

    def unknown(tag: str, name: str, deps: dict[str, str]) -> str:
        items = sorted((by_name[d].vr, kind) for d, kind in deps.items())
        return (f'    <{tag} valueReference="{by_name[name].vr}" '
                f'dependencies="{" ".join(str(i) for i, _ in items)}" '
                f'dependenciesKind="{" ".join(k for _, k in items)}"/>')

    states = [v for v in vs if v.kind == "state"]
    lines += [unknown("Output", v.name, {v.name: "constant"}) for v in states]
    lines += [unknown("ContinuousStateDerivative", f"der({v.name})",
                      DERIVATIVE_DEPENDENCIES[v.name]) for v in states]
    lines += [unknown("InitialUnknown", v.name, INITIAL_DEPENDENCIES[v.name])
              for v in vs if v.kind in ("state", "derivative")]
    lines += ['  </ModelStructure>', '', '</fmiModelDescription>', '']
    return "\n".join(lines)


def params_header(guid: str) -> str:
    """The text of ``params.h``: value references, start values, names, kinds, GUID."""
    vs = variables()
    kinds = {"state": "KIND_STATE", "derivative": "KIND_DERIVATIVE",
             "input": "KIND_INPUT", "parameter": "KIND_PARAMETER"}
    out = [
        "/* params.h -- GENERATED by blocks/auv/plant_fmu.py from blocks/auv/plant_table.py.",
        " * Do not edit: change the table and rebuild. */",
        "#ifndef AUV_PARAMS_H",
        "#define AUV_PARAMS_H",
        "",
        "/* must equal the guid / instantiationToken of modelDescription.xml */",
        f'#define INSTANTIATION_TOKEN "{guid}"',
        "",
        f"#define N_REAL {len(vs)}",
        "",
        "/* value references: the index of each variable in ModelInstance.r */",
    ]
    out += [f"#define VR_{v.cname} {v.vr}  /* {v.name} [{v.unit}] {v.kind} */" for v in vs]
    out += ["", "#define REAL_START_VALUES { \\"]
    out += [f"    {exact_number(v.start or 0.0)}, /* {v.name} */ \\" for v in vs]
    out += ["}", "", "#define REAL_NAMES { \\"]
    out += [f'    "{v.name}", \\' for v in vs]
    out += ["}", "", "#define REAL_KINDS { \\"]
    out += [f"    {kinds[v.kind]}, \\" for v in vs]
    out += ["}", "", "#endif /* AUV_PARAMS_H */", ""]
    return "\n".join(out)


def instantiation_token(fmi_version: str = "2.0") -> str:
    """The GUID: a hash of the model description (without GUID) and the C sources."""
    files = {**_model_sources(), **package.shared_sources(fmi_version)}
    hashed = (*HASHED_SOURCES, package.WRAPPERS[fmi_version])
    return package.content_token(model_description_xml("@GUID@", fmi_version),
                                 ((name, files[name].encode()) for name in hashed))


def _model_sources() -> dict[str, str]:
    return {name: (SOURCE_DIR / name).read_text() for name in MODEL_SOURCES}


def build_fmu(out_path: str | Path, fmi_version: str = "2.0") -> Path:
    """Build ``AUVDiving.fmu`` and return its path.

    ``out_path`` is a directory (created if needed; the FMU is written as
    ``out_path/AUVDiving.fmu``) or a file name ending in ``.fmu``. The file
    is written atomically (a temporary file, then :func:`os.replace`).
    Raises :class:`FmuBuildError` if the compiler is missing or fails.
    """
    if fmi_version not in FMI_VERSIONS:
        raise FmuBuildError(f"unsupported FMI version '{fmi_version}' (use 2.0 or 3.0)")
    out_path = Path(out_path)
    target = out_path if out_path.suffix.lower() == ".fmu" else out_path / f"{MODEL_IDENTIFIER}.fmu"
    target.parent.mkdir(parents=True, exist_ok=True)
    guid = instantiation_token(fmi_version)
    files = {**_model_sources(), **package.shared_sources(fmi_version),
             "params.h": params_header(guid),
             "buildDescription.xml": package.build_description(MODEL_IDENTIFIER, fmi_version)}
    return package.package(target, MODEL_IDENTIFIER, fmi_version,
                           model_description_xml(guid, fmi_version), files)


def main(argv: list[str] | None = None) -> int:
    """CLI: ``divesim fmu build [--out DIR] [--fmi-version 2.0|3.0]``.

    ``argv`` holds the arguments after ``divesim fmu`` (a leading ``build``
    is optional). Prints the FMU's path and returns 0, or prints an error
    and returns 1 (2 for bad arguments, as argparse does).
    """
    parser = argparse.ArgumentParser(
        prog="divesim fmu build",
        description="Build AUVDiving.fmu (the AUV diving plant) from blocks/auv/plant_table.py.")
    parser.add_argument("command", nargs="?", choices=["build"], default="build",
                        help=argparse.SUPPRESS)
    parser.add_argument("--out", default="build", metavar="DIR",
                        help="directory to write AUVDiving.fmu into, or a path ending in .fmu "
                             "(default: %(default)s)")
    parser.add_argument("--fmi-version", choices=FMI_VERSIONS, default="2.0",
                        help="FMI version of the FMU (default: %(default)s)")
    try:
        args = parser.parse_args(sys.argv[1:] if argv is None else list(argv))
    except SystemExit as exc:  # argparse has printed the message
        return int(exc.code or 0)
    from blocks.core.errors import UserError
    from blocks.core.io.resultset import ResultSet, inside
    out = Path(args.out)
    folder, name = ((out.parent, out.name) if out.suffix.lower() == ".fmu"
                    else (out, f"{MODEL_IDENTIFIER}.fmu"))
    try:
        if inside(Path(os.path.realpath(folder))):
            # a bare file name: the one file is replaced atomically, no set folder
            path = build_fmu(folder / name, args.fmi_version)
        else:
            # the FMU and its JSON (SHA-256) as a result set: locked, swapped in as a unit
            with ResultSet(folder, f"{Path(name).stem}.json", expected_bytes=2_000_000) as rs:
                build_fmu(rs.path(name), args.fmi_version)
                rs.commit({"model": MODEL_IDENTIFIER, "fmi_version": args.fmi_version,
                           "guid": instantiation_token(args.fmi_version), "files": [name]})
            path = folder / name
    except FmuBuildError as exc:
        print(f"divesim fmu build: error: {exc}", file=sys.stderr)
        return 1
    except UserError as exc:
        print(f"divesim fmu build: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"divesim fmu build: error: cannot write the FMU: {exc}", file=sys.stderr)
        return 2  # an output fault, as every one
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())

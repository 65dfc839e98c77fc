"""Build ``AUVDiving.fmu``, the AUV diving plant as a Functional Mock-up Unit.

The FMU is generated from :mod:`blocks.auv.plant_table`, the one table of the
plant's parameters, states, inputs and outputs: this module writes both the
``modelDescription.xml`` and the C header ``params.h`` (value references,
start values, names) from it, so the FMU and the native ``auv_plant`` block
cannot drift apart. The equations themselves are in ``fmu/src/model.c``,
the FMI-version-independent instance logic in ``fmu/src/cosimulation.c``, and
``fmi2Functions.c`` / ``fmi3Functions.c`` adapt it to each FMI API.

FMI 2.0: one binary ``binaries/linux64/AUVDiving.so`` serves Co-Simulation
(fixed-step classic RK4 with parameter ``h_int``) and Model Exchange; the
``sources/`` folder lets ``fmpy compile`` rebuild it.

Usage::

    from fmu.build import build_fmu
    path = build_fmu("out")          # -> out/AUVDiving.fmu

or ``divesim fmu build --out DIR`` (see :func:`main`).
"""
from __future__ import annotations

import argparse
import hashlib
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import uuid
import zipfile
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from blocks.auv import plant_table
from blocks.core.io.results import atomic_path

MODEL_IDENTIFIER = "AUVDiving"
MODEL_NAME = "AUVDiving"
SOURCE_DIR = Path(__file__).resolve().parent / "src"
FMI_VERSIONS = ("2.0", "3.0")

#: Hand-written C sources shared by every FMI version, and the wrapper of each.
COMMON_SOURCES = ("config.h", "model.h", "model.c", "cosimulation.h", "cosimulation.c")
WRAPPERS = {"2.0": "fmi2Functions.c", "3.0": "fmi3Functions.c"}
#: The C files compiled for every FMI version (with the version's wrapper).
COMMON_C_SOURCES = tuple(name for name in COMMON_SOURCES if name.endswith(".c"))

#: Parameters of the FMU that are not plant parameters (name, default, unit, description).
FMU_PARAMETERS = (
    ("h_int", 1e-3, "s", "internal fixed step of the Co-Simulation RK4: a doStep of H "
                         "takes n = ceil(H/h_int) classic RK4 substeps of H/n (must be > 0)"),
)

#: Base-unit exponents of every unit the table may use (FMI UnitDefinitions).
UNITS: dict[str, dict[str, int]] = {
    "1": {},
    "s": {"s": 1},
    "m": {"m": 1},
    "m/s": {"m": 1, "s": -1},
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "kg": {"kg": 1},
    "kg.m": {"kg": 1, "m": 1},
    "kg.m2": {"kg": 1, "m": 2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
}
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


class FmuBuildError(RuntimeError):
    """The FMU could not be built (no compiler, a compile error, ...)."""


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
        if unit not in UNITS:
            raise FmuBuildError(f"unit '{unit}' of '{name}' has no entry in fmu.build.UNITS")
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


def float_text(x: float) -> str:
    """Shortest text that reads back as exactly ``x`` (in XML and in C)."""
    text = repr(float(x))
    return text if any(ch in text for ch in ".en") else text + ".0"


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
            real += f' start="{float_text(v.start)}"'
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
        exps = " ".join(f'{k}="{e}"' for k, e in UNITS[unit].items())
        lines.append(f'    <Unit name="{unit}">')
        lines.append(f'      <BaseUnit {exps}/>' if exps else '      <BaseUnit/>')
        if unit in DISPLAY_UNITS:
            dname, factor = DISPLAY_UNITS[unit]
            lines.append(f'      <DisplayUnit name="{dname}" factor="{float_text(factor)}"/>')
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
            extra += f' start="{float_text(v.start)}"'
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
        "/* params.h -- GENERATED by fmu/build.py from blocks/auv/plant_table.py.",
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
    out += [f"    {float_text(v.start or 0.0)}, /* {v.name} */ \\" for v in vs]
    out += ["}", "", "#define REAL_NAMES { \\"]
    out += [f'    "{v.name}", \\' for v in vs]
    out += ["}", "", "#define REAL_KINDS { \\"]
    out += [f"    {kinds[v.kind]}, \\" for v in vs]
    out += ["}", "", "#endif /* AUV_PARAMS_H */", ""]
    return "\n".join(out)


def c_sources(fmi_version: str = "2.0") -> tuple[str, ...]:
    """The C files that make the binary of ``fmi_version``, in compile order."""
    return (*COMMON_C_SOURCES, WRAPPERS[fmi_version])


def build_description_xml(fmi_version: str = "2.0") -> str:
    """``sources/buildDescription.xml`` (the FMI 3.0 format, read by tools for both)."""
    files = "\n".join(f'      <SourceFile name="{f}"/>' for f in c_sources(fmi_version))
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<fmiBuildDescription fmiVersion="3.0">\n'
        f'  <BuildConfiguration modelIdentifier="{MODEL_IDENTIFIER}">\n'
        '    <SourceFileSet language="C99">\n'
        f'{files}\n'
        '    </SourceFileSet>\n'
        '  </BuildConfiguration>\n'
        '</fmiBuildDescription>\n')


def instantiation_token(fmi_version: str = "2.0") -> str:
    """The GUID: a hash of the model description (without GUID) and the C sources."""
    digest = hashlib.sha256()
    digest.update(model_description_xml("@GUID@", fmi_version).encode())
    for name in (*COMMON_SOURCES, WRAPPERS[fmi_version]):
        digest.update(name.encode() + b"\0" + (SOURCE_DIR / name).read_bytes())
    return "{" + str(uuid.UUID(bytes=digest.digest()[:16], version=4)) + "}"


def fmi_headers_dir() -> Path:
    """The official FMI headers shipped with fmpy."""
    from blocks.core.util.extras import require
    fmpy = require("fmpy", None, "divesim fmu build (the FMI headers)")
    return Path(os.path.dirname(fmpy.__file__)) / "c-code"


def platform_dir(fmi_version: str) -> str:
    """The FMU's ``binaries/`` folder for this platform (x86_64 Linux only)."""
    if sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64"):
        return "linux64" if fmi_version == "2.0" else "x86_64-linux"
    raise FmuBuildError(f"building the FMU is supported on x86_64 Linux only, "
                        f"not {sys.platform}/{platform.machine()}")


def compile_binary(source_dir: Path, out_file: Path, fmi_version: str = "2.0") -> None:
    """Compile the shared library from ``source_dir`` (which holds params.h) with gcc."""
    cc = os.environ.get("CC", "gcc")
    if shutil.which(cc) is None:
        raise FmuBuildError(f"C compiler '{cc}' not found: install gcc (or set CC)")
    command = [cc, "-std=c99", "-O2", "-fPIC", "-shared", "-fvisibility=hidden",
               "-Wall", "-Wextra", "-Wl,-z,defs",
               f"-I{source_dir}", f"-I{fmi_headers_dir()}",
               *(str(source_dir / name) for name in c_sources(fmi_version)),
               "-o", str(out_file), "-lm"]
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.SubprocessError) as exc:
        raise FmuBuildError(f"could not run {cc}: {exc}") from None
    if result.returncode != 0:
        raise FmuBuildError(f"{cc} failed (exit code {result.returncode}):\n"
                            f"  {' '.join(command)}\n{result.stderr.strip()}")


def zip_write(zf: zipfile.ZipFile, name: str, data: bytes, executable: bool = False) -> None:
    """Add ``name`` to an FMU archive, with a fixed date so that builds are reproducible."""
    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o755 if executable else 0o644) << 16
    zf.writestr(info, data)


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
    xml = model_description_xml(guid, fmi_version)
    binary_dir = platform_dir(fmi_version)
    with tempfile.TemporaryDirectory(prefix="auvfmu-") as tmp:
        sources = Path(tmp) / "sources"
        sources.mkdir()
        files = {name: (SOURCE_DIR / name).read_text() for name in
                 (*COMMON_SOURCES, WRAPPERS[fmi_version])}
        files["params.h"] = params_header(guid)
        files["buildDescription.xml"] = build_description_xml(fmi_version)
        for name, text in files.items():
            (sources / name).write_text(text)
        library = Path(tmp) / f"{MODEL_IDENTIFIER}.so"
        compile_binary(sources, library, fmi_version)
        with atomic_path(target, 0o644) as partial, zipfile.ZipFile(partial, "w") as zf:
            zip_write(zf, "modelDescription.xml", xml.encode())
            zip_write(zf, f"binaries/{binary_dir}/{MODEL_IDENTIFIER}.so",
                       library.read_bytes(), executable=True)
            for name in sorted(files):
                zip_write(zf, f"sources/{name}", files[name].encode())
    return target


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
            folder.mkdir(parents=True, exist_ok=True)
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
        return 1
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Export a diagram as an FMI 2.0 or 3.0 Co-Simulation FMU, from the C backend's generator.

``divesim fmu export DIAGRAM [--inputs B.P,...] [--outputs B.P,...]
[--fmi-version 2.0|3.0] [--out DIR] [--name ID]``

The FMU's ``model.c`` is the C backend's loop (:mod:`blocks.core.cgen`) for
the diagram: the same schedule, solver and step, with every block's C traced
from its own Python. It implements the interface of ``fmu/src/model.h``, so
the hand-written FMI wrappers (``cosimulation.c``, ``fmi2Functions.c``,
``fmi3Functions.c``) build it unchanged, as they build the hand-written plant.

* **Inputs**: every input port named in ``--inputs`` (its wire, if any, is
  cut) and every unconnected input port becomes an FMU input (Real,
  start 0), named ``block.port``.
* **Outputs**: the signals named in ``--outputs`` (default: every output
  port of every block), named ``block.port``.
* **Stepping**: a ``doStep`` of ``H`` takes ``H / dt`` steps of the diagram's
  solver (``H`` must be a whole number of steps, else the step fails with a
  message); outputs are those of the diagram at the new communication point.
* **Parameters**: block parameters are compiled in as constants (fixed;
  re-export to change them). Pre-drawn noise is drawn with the diagram's
  seed for ``t_end`` (beyond it, the last draw is held).
* Only Co-Simulation is declared. Python-only blocks (no C form) are refused
  with a message naming them.
"""
from __future__ import annotations

import argparse
import hashlib
import os
import sys
import tempfile
import uuid
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from blocks.core.errors import DiagramError, UserError, did_you_mean

from . import build as _build

SHARED = ("model.h", "cosimulation.h", "cosimulation.c")


def _identifier(name: str) -> str:
    out = "".join(c if c.isalnum() or c == "_" else "_" for c in name)
    return out if out and not out[0].isdigit() else f"m_{out}"


class Export:
    """A diagram prepared for export: the modified diagram, its variables and its C."""

    def __init__(self, df, inputs: list[str] | None = None, outputs: list[str] | None = None,
                 name: str | None = None):
        from blocks.core.codegen import SOLVERS
        from blocks.core.diagram import Diagram, split_port
        from blocks.core.simulate import RunContext, steps_per_period
        from blocks.std.sources import Constant
        from blocks.core import cgen
        src = df.diagram
        self.name = _identifier(name or Path(df.path).stem)
        sim = df.simulation
        self.dt, self.solver = float(sim["dt"]), sim["solver"]
        # which input ports become FMU inputs
        chosen = []
        for ref in inputs or []:
            b, p = split_port(ref)
            if b not in src.blocks:
                raise UserError(f"--inputs: no block '{b}'{did_you_mean(b, src.blocks)}")
            ports = [q.name for q in src.blocks[b].inputs]
            if p not in ports:
                raise UserError(f"--inputs: block '{b}' has no input port '{p}'"
                                f"{did_you_mean(p, ports)}")
            chosen.append((b, p))
        wired = {w.dst for w in src.wires}
        for b, blk in src.blocks.items():
            for q in blk.inputs:
                if (b, q.name) not in wired and (b, q.name) not in chosen:
                    chosen.append((b, q.name))
        d = Diagram(src.name)
        for blk in src.blocks.values():
            d.add(blk, src.block_locs.get(blk.name))
        for w in src.wires:
            if w.dst not in chosen:
                d.wires.append(w)
        self.inputs = [f"{b}.{p}" for b, p in chosen]
        feeders = []
        for i, (b, p) in enumerate(chosen):
            feeder = f"__fmu_input_{i}"
            d.add(Constant(feeder))
            d.connect(f"{feeder}.y", f"{b}.{p}")
            feeders.append(feeder)
        try:
            schedule = d.compile()
        except DiagramError as exc:
            raise UserError(exc.message, exc.loc) from None
        index = {n: j for j, n in enumerate(schedule.signal_names)}
        feeder_signals = {index[f"{f}.y"]: f"U[{i}]" for i, f in enumerate(feeders)}
        if outputs:
            for ref in outputs:
                if ref not in index or ref.startswith("__fmu_input_"):
                    raise UserError(f"--outputs: no output port '{ref}'"
                                    f"{did_you_mean(ref, [n for n in index if '__' not in n])}")
            out_signals = [index[r] for r in outputs]
        else:
            out_signals = [j for j, n in enumerate(schedule.signal_names)
                           if not n.startswith("__fmu_input_")]
        self.outputs = [schedule.signal_names[j] for j in out_signals]
        names = self.inputs + self.outputs
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise UserError(f"FMU variable names must be unique; {sorted(dup)} is both an "
                            "input and an output port name")
        ratios = {b: steps_per_period(blk.discrete.period, self.dt, f"block '{blk.name}'")
                  for b, blk in enumerate(schedule.blocks) if blk.is_discrete}
        for blk in schedule.blocks:
            blk.initialize(RunContext(self.dt, float(sim["t_end"]), int(sim["seed"]), blk.name))
        self.schedule = schedule
        self.gen = cgen.generate(schedule, SOLVERS[self.solver], self.dt, ratios, [], 1, 0,
                                 None, inputs=feeder_signals, outputs=out_signals,
                                 refuse_python_only="exporting an FMU")
        blocks = schedule.blocks
        self.x0 = [float(v) for blk in blocks for v in blk.continuous.initial]
        self.d0 = [float(v) for b, n in self.gen.d_layout for v in blocks[b].discrete.initial]
        self.n_held = len(self.gen.held)

    # ------------------------------------------------------------ variables
    def variables(self) -> list[tuple[str, str, str]]:
        """(name, kind, C name) in value-reference order: inputs, outputs, internal state."""
        out = [(n, "input", f"U{i}") for i, n in enumerate(self.inputs)]
        out += [(n, "output", f"Y{i}") for i, n in enumerate(self.outputs)]
        out += [(f"_x{i}", "local", f"X{i}") for i in range(len(self.x0))]
        out += [(f"_d{i}", "local", f"D{i}") for i in range(len(self.d0))]
        out += [(f"_l{i}", "local", f"L{i}") for i in range(self.n_held)]
        out.append(("_k", "local", "K"))
        return out

    def params_h(self, token: str) -> str:
        vs = self.variables()
        kinds = {"input": "KIND_INPUT", "output": "KIND_STATE", "local": "KIND_DERIVATIVE"}
        first = {}
        for i, (_, kind, c) in enumerate(vs):
            first.setdefault(c.rstrip("0123456789"), i)
        lines = [f"/* params.h -- GENERATED by divesim fmu export: do not edit */",
                 "#ifndef DV_PARAMS_H", "#define DV_PARAMS_H",
                 f'#define INSTANTIATION_TOKEN "{token}"',
                 f"#define N_REAL {len(vs)}",
                 f"#define N_IN {len(self.inputs)}", f"#define N_OUT {len(self.outputs)}",
                 f"#define N_X {len(self.x0)}", f"#define N_D {len(self.d0)}",
                 f"#define N_L {self.n_held}"]
        for prefix in ("U", "Y", "X", "D", "L", "K"):
            lines.append(f"#define VR_{prefix} {first.get(prefix, 0)}")
        lines.append("#define REAL_START_VALUES { \\")
        lines += [f"    0.0, /* {n} */ \\" for n, _, _ in vs]
        lines += ["}", "#define REAL_NAMES { \\"]
        lines += [f'    "{n}", \\' for n, _, _ in vs]
        lines += ["}", "#define REAL_KINDS { \\"]
        lines += [f"    {kinds[k]}, \\" for _, k, _ in vs]
        lines += ["}", "#endif", ""]
        return "\n".join(lines)

    def config_h(self) -> str:
        return "\n".join([
            "/* config.h -- GENERATED by divesim fmu export: do not edit */",
            "#ifndef DV_CONFIG_H", "#define DV_CONFIG_H",
            f"#define MODEL_IDENTIFIER        {self.name}",
            f'#define MODEL_IDENTIFIER_STRING "{self.name}"',
            "#define KIND_STATE      1  /* an output: calculated, cannot be set */",
            "#define KIND_DERIVATIVE 2  /* internal state of the loop: calculated */",
            "#define KIND_INPUT      3",
            "#define KIND_PARAMETER  4",
            '#include "params.h"',
            "/* Co-Simulation only: no continuous states are exposed for Model Exchange */",
            "#define NX 0",
            "#define VR_STATES VR_X",
            "#define VR_DERIVATIVES VR_X",
            "#endif", ""])

    def model_c(self) -> str:
        from blocks.core.cemit import literal
        g = self.gen.graph
        src = self.gen.source.replace("int64_t dv_run(", "static int64_t dv_run(", 1)
        tables = []
        for i, t in enumerate(g.tables):
            body = ", ".join(literal(float(v)) for v in t) or "0.0"
            tables.append(f"static const double TAB{i}[] = {{{body}}};")
        tnames = ", ".join(f"TAB{i}" for i in range(len(g.tables))) or "0"
        trows = ", ".join(str(r) for r in g.table_rows) or "0"
        x0 = ", ".join(literal(v) for v in self.x0) or "0.0"
        d0 = ", ".join(literal(v) for v in self.d0) or "0.0"
        return "\n".join([
            f"/* model.c -- GENERATED by divesim fmu export: the C backend's loop of the",
            f" * diagram, {self.solver} at dt = {self.dt!r} s, behind the interface of model.h. */",
            '#include <stdio.h>', '#include <string.h>', '#include "model.h"',
            src,
            *tables,
            f"static const double *const TABLES[] = {{{tnames}}};",
            f"static const int64_t ROWS[] = {{{trows}}};",
            f"static const double X0[] = {{{x0}}};",
            f"static const double D0[] = {{{d0}}};",
            f"static const double DT = {literal(self.dt)};",
            "static const double START_VALUES[N_REAL] = REAL_START_VALUES;",
            r"""
/* outputs at the current step from the current inputs (a step of length 0) */
static int64_t dv_outputs(double r[N_REAL]) {
    int64_t k = (int64_t)r[VR_K];
    return dv_run(k, k + 1, 1, &r[VR_X], &r[VR_D], &r[VR_L], 0, 0, TABLES, ROWS, 0, 0, 0,
                  &r[VR_U], &r[VR_Y], k);
}

void model_set_start_values(double r[N_REAL]) {
    memcpy(r, START_VALUES, sizeof(START_VALUES));
}

void model_apply_initial_state(double r[N_REAL]) {
    int i;
    for (i = 0; i < N_X; i++) r[VR_X + i] = X0[i];
    for (i = 0; i < N_D; i++) r[VR_D + i] = D0[i];
    for (i = 0; i < N_L; i++) r[VR_L + i] = 0.0;
    r[VR_K] = 0.0;
    dv_outputs(r);
}

ModelStatus model_validate(const double r[N_REAL], char *msg, size_t size) {
    int i;
    for (i = 0; i < N_IN; i++) {
        if (!isfinite(r[VR_U + i])) {
            snprintf(msg, size, "input %d is not finite", i);
            return MODEL_ERROR;
        }
    }
    return MODEL_OK;
}

void model_derivatives(const double r[N_REAL], const double x[NX], double dx[NX]) {
    (void)r; (void)x; (void)dx;  /* Co-Simulation only */
}

void model_update_derivatives(double r[N_REAL]) {
    dv_outputs(r);
}

int model_is_unknown(unsigned int vr) { (void)vr; return 0; }
int model_is_known(unsigned int vr) { (void)vr; return 0; }

void model_partials(const double r[N_REAL], int initial, double P[N_REAL * N_REAL]) {
    (void)r; (void)initial;
    memset(P, 0, sizeof(double) * N_REAL * N_REAL);
}

void model_rk4_step(double r[N_REAL], double h) { (void)r; (void)h; }

long model_substeps(double H, double h_int) {
    double n = floor(H / h_int + 0.5);
    return n < 1.0 ? 1 : (long)n;
}

long model_do_step(double r[N_REAL], double H) {
    const double n = floor(H / DT + 0.5);
    int64_t k = (int64_t)r[VR_K];
    if (fabs(n * DT - H) > 1e-9 * (H > 1.0 ? H : 1.0)) return MODEL_STEP_NOT_MULTIPLE;
    if (dv_run(k, k + (int64_t)n + 1, 1, &r[VR_X], &r[VR_D], &r[VR_L], 0, 0, TABLES, ROWS,
               0, 0, 0, &r[VR_U], &r[VR_Y], k + (int64_t)n) >= 0) return -1;
    r[VR_K] = (double)(k + (int64_t)n);
    return (long)n;
}
"""])

    # ------------------------------------------------------------ XML
    def model_description(self, token: str, version: str) -> str:
        vs = self.variables()
        desc = quoteattr(f"divesim diagram {self.schedule.diagram.name}: {self.solver}, "
                         f"dt = {self.dt:g} s; a doStep takes H/dt steps")
        exp = f'<DefaultExperiment startTime="0" stepSize="{self.dt!r}"/>'
        if version == "2.0":
            lines = ['<?xml version="1.0" encoding="UTF-8"?>',
                     f'<fmiModelDescription fmiVersion="2.0" modelName="{self.name}" '
                     f'guid="{token}" description={desc} generationTool="divesim fmu export" '
                     'variableNamingConvention="structured" numberOfEventIndicators="0">',
                     f'  <CoSimulation modelIdentifier="{self.name}" '
                     'canHandleVariableCommunicationStepSize="true" '
                     'canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" '
                     'canSerializeFMUstate="true">',
                     '    <SourceFiles>',
                     *[f'      <File name="{f}"/>' for f in _build.c_sources("2.0")],
                     '    </SourceFiles>', '  </CoSimulation>', f'  {exp}',
                     '  <ModelVariables>']
            for vr, (n, kind, _) in enumerate(vs):
                if kind == "local":
                    continue
                if kind == "input":
                    lines.append(f'    <ScalarVariable name={quoteattr(n)} valueReference="{vr}" '
                                 'causality="input" variability="continuous">'
                                 '<Real start="0.0"/></ScalarVariable>')
                else:
                    lines.append(f'    <ScalarVariable name={quoteattr(n)} valueReference="{vr}" '
                                 'causality="output" variability="continuous" '
                                 'initial="calculated"><Real/></ScalarVariable>')
            lines.append('  </ModelVariables>')
            outs = [i + 1 for i, (_, k, _) in enumerate(v for v in vs if v[1] != "local")
                    if k == "output"]
            lines += ['  <ModelStructure>', '    <Outputs>',
                      *[f'      <Unknown index="{i}"/>' for i in outs], '    </Outputs>',
                      '    <InitialUnknowns>',
                      *[f'      <Unknown index="{i}"/>' for i in outs],
                      '    </InitialUnknowns>', '  </ModelStructure>', '</fmiModelDescription>',
                      '']
            return "\n".join(lines)
        lines = ['<?xml version="1.0" encoding="UTF-8"?>',
                 f'<fmiModelDescription fmiVersion="3.0" modelName="{self.name}" '
                 f'instantiationToken="{token}" description={desc} '
                 'generationTool="divesim fmu export" variableNamingConvention="structured">',
                 f'  <CoSimulation modelIdentifier="{self.name}" '
                 'canHandleVariableCommunicationStepSize="true" hasEventMode="false" '
                 'canGetAndSetFMUState="true" canSerializeFMUState="true"/>',
                 f'  {exp}', '  <ModelVariables>',
                 f'    <Float64 name="time" valueReference="{len(vs)}" causality="independent" '
                 'variability="continuous"/>']
        for vr, (n, kind, _) in enumerate(vs):
            if kind == "input":
                lines.append(f'    <Float64 name={quoteattr(n)} valueReference="{vr}" '
                             'causality="input" variability="continuous" start="0.0"/>')
            elif kind == "output":
                lines.append(f'    <Float64 name={quoteattr(n)} valueReference="{vr}" '
                             'causality="output" variability="continuous" initial="calculated"/>')
        lines.append('  </ModelVariables>')
        outs = [vr for vr, (_, k, _) in enumerate(vs) if k == "output"]
        lines += ['  <ModelStructure>',
                  *[f'    <Output valueReference="{vr}"/>' for vr in outs],
                  *[f'    <InitialUnknown valueReference="{vr}"/>' for vr in outs],
                  '  </ModelStructure>', '</fmiModelDescription>', '']
        return "\n".join(lines)

    def build_description(self, version: str) -> str:
        files = "\n".join(f'      <SourceFile name="{f}"/>' for f in _build.c_sources(version))
        return ('<?xml version="1.0" encoding="UTF-8"?>\n'
                '<fmiBuildDescription fmiVersion="3.0">\n'
                f'  <BuildConfiguration modelIdentifier="{self.name}">\n'
                '    <SourceFileSet language="C99">\n'
                f'{files}\n    </SourceFileSet>\n  </BuildConfiguration>\n'
                '</fmiBuildDescription>\n')

    # ------------------------------------------------------------ FMU
    def write(self, out: str | Path, version: str = "2.0") -> Path:
        if version not in _build.FMI_VERSIONS:
            raise UserError(f"--fmi-version must be 2.0 or 3.0, got {version}")
        out = Path(out)
        target = out if out.suffix.lower() == ".fmu" else out / f"{self.name}.fmu"
        target.parent.mkdir(parents=True, exist_ok=True)
        files = {n: (_build.SOURCE_DIR / n).read_text() for n in (*SHARED, _build.WRAPPERS[version])}
        files["config.h"] = self.config_h()
        files["model.c"] = self.model_c()
        body = hashlib.sha256()
        body.update(self.model_description("@GUID@", version).encode())
        for n in sorted(files):
            body.update(n.encode() + b"\0" + files[n].encode())
        token = "{" + str(uuid.UUID(bytes=body.digest()[:16], version=4)) + "}"
        files["params.h"] = self.params_h(token)
        files["buildDescription.xml"] = self.build_description(version)
        xml = self.model_description(token, version)
        binary_dir = _build._platform_dir(version)
        with tempfile.TemporaryDirectory(prefix="dvfmu-") as tmp:
            sources = Path(tmp) / "sources"
            sources.mkdir()
            for n, text in files.items():
                (sources / n).write_text(text)
            library = Path(tmp) / f"{self.name}.so"
            _build.compile_binary(sources, library, version)
            partial = target.with_suffix(".fmu.tmp")
            with zipfile.ZipFile(partial, "w") as zf:
                _build._zip_write(zf, "modelDescription.xml", xml.encode())
                _build._zip_write(zf, f"binaries/{binary_dir}/{self.name}.so",
                                  library.read_bytes(), executable=True)
                for n in sorted(files):
                    _build._zip_write(zf, f"sources/{n}", files[n].encode())
            os.replace(partial, target)
        return target


def export_fmu(df, out, inputs=None, outputs=None, fmi_version="2.0", name=None) -> Path:
    """Export a loaded diagram file as an FMU; returns its path (see the module docstring)."""
    return Export(df, inputs, outputs, name).write(out, fmi_version)


def main(argv: list[str]) -> int:
    """``divesim fmu export DIAGRAM [...]``; prints the FMU's path."""
    from blocks.core.loader import load
    p = argparse.ArgumentParser(prog="divesim fmu export",
                                description="Export a diagram as a Co-Simulation FMU.")
    p.add_argument("diagram")
    p.add_argument("--inputs", default="", metavar="B.P,...",
                   help="input ports that become FMU inputs (their wires are cut); "
                        "unconnected input ports are FMU inputs anyway")
    p.add_argument("--outputs", default="", metavar="B.P,...",
                   help="signals that become FMU outputs (default: every output port)")
    p.add_argument("--fmi-version", choices=_build.FMI_VERSIONS, default="2.0")
    p.add_argument("--out", default="build", metavar="DIR", help="folder or .fmu path")
    p.add_argument("--name", default=None, help="model identifier (default: the file name)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V")
    args = p.parse_args(argv)
    df = load(args.diagram, args.overrides, check_wiring=False)
    split = lambda s: [x.strip() for x in s.split(",") if x.strip()]  # noqa: E731
    try:
        path = export_fmu(df, args.out, split(args.inputs) or None, split(args.outputs) or None,
                          args.fmi_version, args.name)
    except _build.FmuBuildError as exc:
        print(f"divesim fmu export: error: {exc}", file=sys.stderr)
        return 1
    print(path)
    return 0

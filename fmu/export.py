"""Export a diagram as an FMI 2.0 or 3.0 Co-Simulation FMU, from the C backend's generator.

``divesim fmu export DIAGRAM [--subsystem NAME] [--inputs B.P,...]
[--outputs B.P,...] [--fmi-version 2.0|3.0] [--out DIR] [--name ID]``

The FMU's ``model.c`` is the C backend's loop (:mod:`blocks.core.compile.c_loop`) for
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
* **Parameters** (:mod:`fmu.params`): the tunable ones are read at run
  time from the variable array; the fixed ones (an initial state) set that
  state at initialisation; the others are compiled in and shown as
  constants. Pre-drawn noise is drawn with the diagram's seed for
  ``t_end`` (beyond it, the last draw is held).
* ``--subsystem NAME``: only that flattened subsystem, its inports and
  outports as the FMU's inputs and outputs.
* Model Exchange is declared too when the part has no discrete block and
  has continuous states (see ``_me_c``). Python-only blocks (no C form) are refused
  with a message naming them.

Which blocks and ports: :mod:`fmu.interface`; which parameters are tunable:
:mod:`fmu.params`; the XML: :mod:`fmu.export_xml`; this module: the
variables, the generated C and the archive.
"""
from __future__ import annotations

import argparse
import hashlib
import sys
from dataclasses import dataclass
from pathlib import Path

from blocks.core.errors import DiagramError, UserError

from . import package
from .export_xml import model_description
from .interface import interface


def prefix_of(subsystem: str | None) -> str:
    return f"{subsystem}." if subsystem else ""


#: Longest FMU model identifier (and so C file stem, FMU file stem) an export writes.
MAX_IDENTIFIER = 64


def model_identifier(name: str) -> str:
    """``name`` (a diagram, subsystem or ``--name``) mangled into an FMU modelIdentifier.

    The result matches ``[A-Za-z_][A-Za-z0-9_]*`` and has at most
    :data:`MAX_IDENTIFIER` characters, so it is a C identifier and a file name
    on every system. A name that already is one is kept. Otherwise every
    character outside ``[A-Za-z0-9_]`` becomes ``_``, a leading digit (or an
    empty name) gets ``m_`` in front, the result is cut to 55 characters and
    ``_`` and the first 8 hex digits of the SHA-256 of the UTF-8 name are
    appended, so that distinct names stay distinct (``ünï日本`` ->
    ``_n____0e0f6653``, ``my-diag`` -> ``my_diag_68173eb7``). See fmu/README.md.
    """
    out = "".join(c if (c.isascii() and c.isalnum()) or c == "_" else "_" for c in name)
    if not out or out[0].isdigit():
        out = f"m_{out}"
    if out == name and len(out) <= MAX_IDENTIFIER:
        return out
    tag = hashlib.sha256(name.encode("utf-8", "surrogatepass")).hexdigest()[:8]
    return f"{out[:MAX_IDENTIFIER - 9]}_{tag}"


@dataclass
class Var:
    """One real variable of the FMU."""
    name: str
    kind: str      # input, output, tunable, constant or local
    c: str         # its C name (prefix and number)
    start: float = 0.0
    unit: str = ""
    doc: str = ""


class Export:
    """A diagram prepared for export: the modified diagram, its variables and its C."""

    def __init__(self, df, inputs: list[str] | None = None, outputs: list[str] | None = None,
                 name: str | None = None, subsystem: str | None = None,
                 keep: list[str] | None = None, tunable: bool = True):
        from blocks.core.compile import c_loop as cgen
        from blocks.core.compile.loop_spec import SOLVERS, LoopSpec
        from blocks.core.model.diagram import Diagram
        from blocks.core.run.simulator import RunContext
        from blocks.core.run.time_grid import steps_per_period
        from blocks.std.sources import Constant

        from .params import block_params
        src = df.diagram
        default = Path(df.path).stem + (f"_{subsystem.replace('.', '_')}" if subsystem else "")
        self.name = model_identifier(name or default)
        sim = df.simulation
        self.dt, self.solver = float(sim["dt"]), sim["solver"]
        if self.solver not in SOLVERS:
            raise DiagramError(f"{df.path}: simulation.solver is {self.solver}, a variable-step "
                               "solver, but an exported FMU steps its diagram with a fixed-step "
                               f"one ({', '.join(SOLVERS)}): export with --set "
                               "simulation.solver=rk4 (blocks that need events, such as "
                               "bouncing_ball, cannot be exported)")
        self.t_end, self.seed = float(sim["t_end"]), int(sim["seed"])
        itf = interface(src, inputs, outputs, subsystem, keep)
        self.interface = itf
        cut = {t for _, targets in itf.inputs for t in targets}
        kept = set(itf.keep)
        d = Diagram(src.name)
        for b in itf.keep:
            d.add(src.blocks[b], src.block_locs.get(b))
        for w in src.wires:
            if w.src[0] in kept and w.dst[0] in kept and w.dst not in cut:
                d.wires.append(w)
        feeders = []
        for i, (_, targets) in enumerate(itf.inputs):
            feeder = f"__fmu_input_{i}"
            d.add(Constant(feeder))
            for b, p in targets:
                d.connect(f"{feeder}.y", f"{b}.{p}")
            feeders.append(feeder)
        try:
            schedule = d.compile()
        except DiagramError as exc:
            raise UserError(exc.message, exc.loc) from None
        index = {n: j for j, n in enumerate(schedule.signal_names)}
        feeder_signals = {index[f"{f}.y"]: f"U[{i}]" for i, f in enumerate(feeders)}
        out_signals = [index[ref] for _, ref in itf.outputs]
        self.inputs = [n for n, _ in itf.inputs]
        self.outputs = [n for n, _ in itf.outputs]
        port_unit, port_default = {}, {}
        for b in itf.keep:
            blk = src.blocks[b]
            port_unit.update({f"{b}.{q.name}": q.unit for q in blk.outputs})
            port_unit.update({(b, q.name): q.unit for q in blk.inputs})
            port_default.update({(b, q.name): q.default or 0.0 for q in blk.inputs})
        self.units = {n: port_unit.get(targets[0], "") for n, targets in itf.inputs}
        self.units.update({n: port_unit.get(ref, "") for n, ref in itf.outputs})
        self.input_start = [float(port_default[targets[0]]) for _, targets in itf.inputs]
        ratios = {b: steps_per_period(blk.discrete.period, self.dt, f"block '{blk.name}'")
                  for b, blk in enumerate(schedule.blocks) if blk.is_discrete}
        contexts = {}
        for blk in schedule.blocks:
            contexts[blk.name] = RunContext(self.dt, self.t_end, self.seed, blk.name)
            blk.initialize(contexts[blk.name])
        # block parameters: tunable ones are read from LC[i] = r[VR_P + i]
        found = []
        for b in itf.keep:
            found += block_params(src.blocks[b], contexts[b]) if tunable else []
        at = {blk.name: i for i, blk in enumerate(schedule.blocks)}
        tun = [p for p in found if p.tunable]
        self.schedule = schedule

        def generate(tun, **kw):
            wanted: dict[int, dict[str, str]] = {}
            for i, p in enumerate(tun):
                wanted.setdefault(at[p.block], {})[p.attr] = f"LC[{i}]"
            spec = LoopSpec(schedule, SOLVERS[self.solver], self.dt, ratios)
            gen = cgen.generate(spec, inputs=feeder_signals, outputs=out_signals,
                                refuse_python_only="exporting an FMU", params=wanted, **kw)
            return gen, gen.params == wanted

        self.gen, complete = generate(tun)
        self.notes = list(self.gen.notes)  # e.g. parameters a block's code could not take
        if not complete:  # a block's code could not take them: number the rest again
            tun = [p for p in tun if at[p.block] in self.gen.params]
            self.gen, _ = generate(tun)
        self.tunable = tun
        used = {(p.block, p.attr) for p in tun}
        # Model Exchange where the part is continuous: the same loop, evaluated at the
        # importer's time (r[VR_T], right after the parameters) with the derivatives of its
        # first stage written after the outputs (r[VR_DX])
        self.model_exchange = (not any(blk.is_discrete for blk in schedule.blocks)
                               and schedule.n_states > 0)
        self.gen_me = None
        if self.model_exchange:
            self.gen_me, _ = generate(tun, time=f"LC[{len(tun)}]", derivatives="(Y + N_OUT)")
        # fixed: an initial state, set from the parameter at initialisation
        self.fixed = [p for p in found if p.initial and (p.block, p.attr) not in used]
        self.parameters = self.tunable + self.fixed  # what an SSP's .ssv binds
        self.constants = [p for p in found if (p.block, p.attr) not in used and not p.initial]
        d_at, pos = {}, 0
        for b, n in self.gen.d_layout:
            d_at[b], pos = pos, pos + n
        self.fixed_target = [("X", schedule.state_offset[at[p.block]] + p.initial[1])
                             if p.initial[0] == "continuous"
                             else ("D", d_at[at[p.block]] + p.initial[1]) for p in self.fixed]
        strip = len(prefix_of(subsystem))

        def param_name(p):
            # "ctrl.eta1"; "ctrl.alpha_param" where the block also has a port "alpha"
            blk = src.blocks[p.block]
            ports = {q.name for q in blk.inputs} | {q.name for q in blk.outputs}
            return f"{p.block[strip:]}.{p.attr}" + ("_param" if p.attr in ports else "")
        self.param_name = param_name
        names = self.inputs + self.outputs + [self.param_name(p) for p in found]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise UserError(f"FMU variable names must be unique; {dup} name a port and a "
                            "parameter")
        blocks = schedule.blocks
        self.state_names = [f"state.{blk.name[strip:]}.{n}" for blk in blocks
                            for n in blk.continuous.names]
        self.x0 = [float(v) for blk in blocks for v in blk.continuous.initial]
        self.d0 = [float(v) for b, n in self.gen.d_layout for v in blocks[b].discrete.initial]
        self.n_held = len(self.gen.held)

    # ------------------------------------------------------------ variables
    def variables(self) -> list[Var]:
        """Every real of the FMU in value-reference order: ports, parameters, internal state."""
        out = [Var(n, "input", f"U{i}", self.input_start[i], self.units[n])
               for i, n in enumerate(self.inputs)]
        out += [Var(n, "output", f"Y{i}", 0.0, self.units[n])
                for i, n in enumerate(self.outputs)]
        if self.model_exchange:
            out += [Var(f"der({n})", "der", f"DX{i}", 0.0, "", f"time derivative of {n}")
                    for i, n in enumerate(self.state_names)]
        out += [Var(self.param_name(p), "tunable", f"P{i}", p.value, p.unit, p.doc)
                for i, p in enumerate(self.tunable)]
        out.append(Var("_t", "local", "T"))
        out += [Var(self.param_name(p), "fixed", f"F{i}", p.value, p.unit,
                    p.doc + " (sets an initial state)") for i, p in enumerate(self.fixed)]
        out += [Var(self.param_name(p), "constant", f"C{i}", p.value, p.unit,
                    p.doc + " (compiled in)") for i, p in enumerate(self.constants)]
        if self.model_exchange:
            out += [Var(n, "state", f"X{i}", self.x0[i], "", "continuous state")
                    for i, n in enumerate(self.state_names)]
        else:
            out += [Var(f"_x{i}", "local", f"X{i}") for i in range(len(self.x0))]
        out += [Var(f"_d{i}", "local", f"D{i}") for i in range(len(self.d0))]
        out += [Var(f"_l{i}", "local", f"L{i}") for i in range(self.n_held)]
        out.append(Var("_k", "local", "K"))
        return out

    def params_h(self, token: str) -> str:
        from blocks.core.compile.c_emit import literal
        vs = self.variables()
        kinds = {"input": "KIND_INPUT", "output": "KIND_STATE", "tunable": "KIND_TUNABLE",
                 "constant": "KIND_DERIVATIVE", "local": "KIND_DERIVATIVE",
                 "state": "KIND_DERIVATIVE", "der": "KIND_DERIVATIVE",
                 "fixed": "KIND_PARAMETER"}
        first = {}
        for i, v in enumerate(vs):
            first.setdefault(v.c.rstrip("0123456789"), i)
        lines = ["/* params.h -- GENERATED by divesim fmu export: do not edit */",
                 "#ifndef DV_PARAMS_H", "#define DV_PARAMS_H",
                 f'#define INSTANTIATION_TOKEN "{token}"',
                 f"#define N_REAL {len(vs)}",
                 f"#define N_IN {len(self.inputs)}", f"#define N_OUT {len(self.outputs)}",
                 f"#define N_P {len(self.tunable)}",
                 f"#define N_X {len(self.x0)}", f"#define N_D {len(self.d0)}",
                 f"#define N_L {self.n_held}"]
        # an empty group starts where the next one does (LC = &r[VR_P] with no tunable
        # parameters must still find the time at LC[0] = r[VR_T])
        order, at, nxt = ("U", "Y", "DX", "P", "T", "F", "C", "X", "D", "L", "K"), {}, len(vs)
        for prefix in reversed(order):
            at[prefix] = nxt = first.get(prefix, nxt)
        for prefix in order:
            if prefix != "C":
                lines.append(f"#define VR_{prefix} {at[prefix]}")
        lines.append("#define REAL_START_VALUES { \\")
        lines += [f"    {literal(v.start)}, /* {v.name} */ \\" for v in vs]
        lines += ["}", "#define REAL_NAMES { \\"]
        lines += [f'    "{v.name}", \\' for v in vs]
        lines += ["}", "#define REAL_KINDS { \\"]
        lines += [f"    {kinds[v.kind]}, \\" for v in vs]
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
            "#define KIND_TUNABLE    5  /* a tunable parameter: settable at any time */",
            '#include "params.h"',
            *(["/* Model Exchange: the loop's continuous states and their derivatives */",
               "#define NX N_X", "#define VR_STATES VR_X", "#define VR_DERIVATIVES VR_DX",
               "#define VR_MODEL_TIME VR_T  /* cosimulation.c keeps it at the ME time */"]
              if self.model_exchange else
              ["/* Co-Simulation only: no continuous states are exposed for Model Exchange */",
               "#define NX 0", "#define VR_STATES VR_X", "#define VR_DERIVATIVES VR_X"]),
            "#endif", ""])

    @staticmethod
    def _tables(g, tag: str) -> list[str]:
        from blocks.core.compile.c_emit import literal
        lines = []
        for i, t in enumerate(g.tables):
            body = ", ".join(literal(float(v)) for v in t) or "0.0"
            lines.append(f"static const double {tag}{i}[] = {{{body}}};")
        names = ", ".join(f"{tag}{i}" for i in range(len(g.tables))) or "0"
        rows = ", ".join(str(r) for r in g.table_rows) or "0"
        return lines + [f"static const double *const {tag}S[] = {{{names}}};",
                        f"static const int64_t {tag}ROWS[] = {{{rows}}};"]

    def _me_c(self) -> str:
        """The Model Exchange evaluation: outputs and derivatives at r[VR_T], r[VR_X]."""
        from blocks.core.compile.c_emit import PRELUDE
        from blocks.core.compile.c_loop import RUN_TYPES
        if not self.model_exchange:
            return r"""
/* Co-Simulation only: outputs at the current step from the current inputs */
void model_update_derivatives(double r[N_REAL]) {
    dv_outputs(r);
}
"""
        src = self.gen_me.source.replace(PRELUDE, "", 1).replace(RUN_TYPES, "", 1)
        src = src.replace("int64_t dv_run(", "static int64_t dv_me(", 1)
        return "\n".join([src, *self._tables(self.gen_me.graph, "METAB"), r"""
/* outputs and state derivatives at time r[VR_T] and state r[VR_X] from the current inputs:
 * the first stage of one step of the loop, on a copy of the state */
void model_update_derivatives(double r[N_REAL]) {
    double x[N_X];
    (void)dv_outputs;  /* Co-Simulation reads its outputs here too (r[VR_T] = k dt) */
    memcpy(x, &r[VR_X], sizeof(x));
    const dv_args a = {.lanes = 1, .X = x, .T = METABS, .TN = METABROWS, .LC = &r[VR_P],
                       .U = &r[VR_U], .Y = &r[VR_Y], .klast = -1};
    dv_me(0, 1, &a);
}
"""])

    def model_c(self) -> str:
        from blocks.core.compile.c_emit import literal
        src = self.gen.source.replace("int64_t dv_run(", "static int64_t dv_run(", 1)
        tables = self._tables(self.gen.graph, "TAB")
        x0 = ", ".join(literal(v) for v in self.x0) or "0.0"
        d0 = ", ".join(literal(v) for v in self.d0) or "0.0"
        return "\n".join([
            "/* model.c -- GENERATED by divesim fmu export: the C backend's loop of the",
            f" * diagram, {self.solver} at dt = {self.dt!r} s, behind the interface of model.h. */",
            '#include <stdio.h>', '#include <string.h>', '#include "model.h"',
            src,
            *tables,
            f"static const double X0[] = {{{x0}}};",
            f"static const double D0[] = {{{d0}}};",
            f"static const double DT = {literal(self.dt)};",
            "static const double START_VALUES[N_REAL] = REAL_START_VALUES;",
            r"""
/* outputs at the current step from the current inputs (a step of length 0) */
static int64_t dv_outputs(double r[N_REAL]) {
    int64_t k = (int64_t)r[VR_K];
    const dv_args a = {.lanes = 1, .X = &r[VR_X], .D = &r[VR_D], .Lh = &r[VR_L], .T = TABS,
                       .TN = TABROWS, .LC = &r[VR_P], .U = &r[VR_U], .Y = &r[VR_Y], .klast = k};
    return dv_run(k, k + 1, &a);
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
""" + "".join(f"    r[VR_{kind} + {i}] = r[VR_F + {j}];  /* {self.param_name(p)} */\n"
              for j, ((kind, i), p) in enumerate(zip(self.fixed_target, self.fixed))) + r"""
    r[VR_T] = 0.0;
    model_update_derivatives(r);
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
    (void)r; (void)x; (void)dx;  /* not used by the wrappers */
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
    const dv_args a = {.lanes = 1, .X = &r[VR_X], .D = &r[VR_D], .Lh = &r[VR_L], .T = TABS,
                       .TN = TABROWS, .LC = &r[VR_P], .U = &r[VR_U], .Y = &r[VR_Y],
                       .klast = k + (int64_t)n};
    if (fabs(n * DT - H) > 1e-9 * (H > 1.0 ? H : 1.0)) return MODEL_STEP_NOT_MULTIPLE;
    if (dv_run(k, k + (int64_t)n + 1, &a) >= 0) return -1;
    r[VR_K] = (double)(k + (int64_t)n);
    r[VR_T] = r[VR_K] * DT;  /* the time Model Exchange evaluates at, kept in step */
    return (long)n;
}
""", self._me_c()])

    # ------------------------------------------------------------ FMU
    def write(self, out: str | Path, version: str = "2.0") -> Path:
        if version not in package.FMI_VERSIONS:
            raise UserError(f"--fmi-version must be 2.0 or 3.0, got {version}")
        out = Path(out)
        target = out if out.suffix.lower() == ".fmu" else out / f"{self.name}.fmu"
        target.parent.mkdir(parents=True, exist_ok=True)
        files = package.shared_sources(version)
        files["config.h"] = self.config_h()
        files["model.c"] = self.model_c()
        token = package.content_token(model_description(self, "@GUID@", version),
                                      ((n, files[n].encode()) for n in sorted(files)))
        files["params.h"] = self.params_h(token)
        files["buildDescription.xml"] = package.build_description(self.name, version)
        return package.package(target, self.name, version,
                               model_description(self, token, version), files)


def export_fmu(df, out, inputs=None, outputs=None, fmi_version="2.0", name=None,
               subsystem=None, tunable=True) -> Path:
    """Export a loaded diagram file as an FMU; returns its path (see the module docstring)."""
    return Export(df, inputs, outputs, name, subsystem, tunable=tunable).write(out, fmi_version)


def main(argv: list[str]) -> int:
    """``divesim fmu export DIAGRAM [...]``; prints the FMU's path."""
    from blocks.core.load.loader import load
    p = argparse.ArgumentParser(prog="divesim fmu export",
                                description="Export a diagram (or one subsystem) as an FMU: Co-Simulation, and Model Exchange too when the part is continuous.")
    p.add_argument("diagram")
    p.add_argument("--inputs", default="", metavar="B.P,...",
                   help="input ports that become FMU inputs (their wires are cut); "
                        "unconnected input ports are FMU inputs anyway")
    p.add_argument("--outputs", default="", metavar="B.P,...",
                   help="signals that become FMU outputs (default: every output port)")
    p.add_argument("--fmi-version", choices=package.FMI_VERSIONS, default="2.0")
    p.add_argument("--out", default="build", metavar="DIR", help="folder or .fmu path")
    p.add_argument("--subsystem", default=None, metavar="NAME",
                   help="export only this subsystem (its inports and outports are the FMU's "
                        "inputs and outputs)")
    p.add_argument("--name", default=None, help="model identifier (default: the file name)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="B.P=V")
    p.add_argument("--set-file", dest="set_files", action="append", default=[], metavar="FILE",
                   help="apply a YAML fragment 'blocks: {B: {P: V}}' (e.g. divesim optimize's "
                   "optimize_best.yaml) as --set options, before the --set options")
    args = p.parse_args(argv)
    from blocks.core.load.loader import fragment_overrides
    overrides = [o for f in args.set_files for o in fragment_overrides(f)] + args.overrides
    df = load(args.diagram, overrides, check_wiring=False)
    split = lambda s: [x.strip() for x in s.split(",") if x.strip()]  # noqa: E731
    try:
        ex = Export(df, split(args.inputs) or None, split(args.outputs) or None, args.name,
                    args.subsystem)
        path = ex.write(args.out, args.fmi_version)
    except package.FmuBuildError as exc:
        print(f"divesim fmu export: error: {exc}", file=sys.stderr)
        return 1
    for note in ex.notes:
        print(f"divesim fmu export: note: {note}", file=sys.stderr)
    print(path)
    return 0

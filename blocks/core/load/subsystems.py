"""Subsystems: a diagram file used as a block, flattened when the diagram is built.

A subsystem file is an ordinary diagram that declares its ports::

    inports: [r, y]                # inside, wires read them as in.r, in.y
    outports: {u: sat.y}           # each outport is an output of one of its blocks
    parameters: {limit: 25*deg}    # the parent may override them

and a parent uses it as ``auto: {type: subsystem, file: loop.yaml, params:
{limit: 20*deg}}``, wiring ``ref.y -> auto.r`` and ``auto.u -> plant.u``.

:func:`embed` reads every subsystem file (recursively, a cycle of files is
an error naming it) into the parent's data when the diagram is loaded, so
that the data alone describes the diagram (a sweep's workers rebuild it
without reading files). :func:`flatten` builds every diagram level, the
top one too: it adds the leaf blocks (:func:`build_block`) under their path
(``auto.ctrl``) and the wires between leaves. Nothing of the subsystem is
left at run time but its interface, ``Diagram.subsystems[path]`` (a
:class:`Ports`: which leaf inputs each inport feeds, which leaf output each
outport is), which ``divesim fmu export --subsystem`` reads. The locations
of a subsystem's keys point into its own file.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from . import user_blocks as plugins
from ..errors import DiagramError, ParamError, UserError, did_you_mean, where
from ..model.arithmetic import ExpressionError
from ..model.block import REGISTRY
from ..model.diagram import Diagram, split_port
from ..model.parameters import evaluate_section, parameter_value, resolve
from .schema import check_schema
from .trust import Trust, real_path
from .yaml_source import read

__all__ = ["TYPE", "INPORT", "EMBED", "FILE", "MAX_NESTING", "embed", "Ports", "flatten",
           "build_block"]

TYPE = "subsystem"
INPORT = "in"          # the pseudo-block whose ports are a subsystem's inports
EMBED = "__diagram__"  # where a subsystem block's spec holds its file's data
FILE = "__file__"      # where that data holds its file name
MAX_NESTING = 50       # subsystem levels; loading recurses once per level


# ---------------------------------------------------------------- loading
def embed(data: dict, locs: dict, file: str, stack: tuple = (),
          trust: Trust | None = None) -> None:
    """Read the files of ``data``'s subsystem blocks into their specs (recursively).

    Each file's ``imports:`` are imported as it is read, if ``trust`` allows that file.
    """
    stack = stack or (str(real_path(file, "diagram file")),)
    plugins.import_all(data.get("imports") or [], locs, file, trust)
    for name, spec in data["blocks"].items():
        if spec.get("type") != TYPE:
            continue
        at = lambda *p: where(locs, ("blocks", name) + p, file)  # noqa: E731
        if len(stack) > MAX_NESTING:
            raise UserError(f"subsystem '{name}': subsystems nested more than {MAX_NESTING} "
                            f"deep (the outermost is {stack[0]}); divesim takes at most "
                            f"{MAX_NESTING} levels", at("file"))
        child = str(Path(file).parent / Path(spec["file"]).expanduser())
        key = str(real_path(child, f"subsystem '{name}': file", at("file")))
        if key in stack:
            chain = " -> ".join(Path(f).name for f in stack[stack.index(key):] + (key,))
            raise UserError(f"subsystem '{name}': recursive inclusion {chain}; a diagram "
                            "cannot contain itself", at("file"))
        if not Path(child).is_file():
            raise UserError(f"subsystem '{name}': no such file '{spec['file']}' (looked for "
                            f"{child}; a subsystem's file is relative to the diagram)",
                            at("file"))
        cdata, clocs = read(child)
        check_schema(cdata, clocs, child)
        embed(cdata, clocs, child, stack + (key,), trust)
        cdata[FILE] = child
        spec[EMBED] = cdata
        base = ("blocks", name, EMBED)
        locs.update({base + path: loc for path, loc in clocs.items()})


# ---------------------------------------------------------------- flattening
@dataclass
class Ports:
    """A built diagram level, seen from outside: where its inports go, where outports come from."""
    file: str
    inputs: dict[str, list] = field(default_factory=dict)   # inport -> [(leaf input, loc)]
    outputs: dict[str, str] = field(default_factory=dict)   # outport -> leaf "block.port"


def flatten(diagram: Diagram, data: dict, locs: dict, file: str, base: tuple = (),
            prefix: str = "", given: dict | None = None) -> Ports:
    """Add the leaf blocks and wires of one diagram level (and its subsystems) to ``diagram``."""
    def at(*path):
        return where(locs, base + path, file)

    env = evaluate_section(data.get("parameters"), lambda p: at("parameters", *p), given)
    diagram.parameters[prefix] = env
    inports = list(data.get("inports") or [])
    if inports and INPORT in data["blocks"]:
        raise UserError(f"a subsystem with inports cannot have a block named '{INPORT}': "
                        f"wires read its inports as {INPORT}.PORT", at("blocks", INPORT, "__key__"))
    subs: dict[str, Ports] = {}
    for name, spec in data["blocks"].items():
        if spec["type"] == TYPE:
            subs[name] = _subsystem(diagram, name, spec, env, locs, file, base, prefix)
        else:
            block, loc = build_block(name, spec, prefix + name, env, locs, file, base)
            diagram.add(block, loc)
    ports = Ports(file, {p: [] for p in inports})
    wired: set[tuple[str, str]] = set()
    for i, line in enumerate(data["wires"]):
        loc = at("wires", i)
        src, _, dsts = line.partition("->")
        sb, sp = split_port(src, loc)
        if sb == INPORT and inports:
            if sp not in inports:
                raise UserError(f"wire '{line.strip()}': no inport '{sp}'"
                                f"{did_you_mean(sp, inports)} (inports: {', '.join(inports)})",
                                loc)
            source = None
        elif sb in subs:
            source = _outport(subs[sb], sb, sp, loc, prefix)
        else:
            source = prefix + src.strip()
        for dst in dsts.split(","):
            db, dp = split_port(dst, loc)
            if db == INPORT and inports:
                raise UserError(f"wire '{line.strip()}': {INPORT}.{dp} is an inport of this "
                                "subsystem; it can only be the source of a wire", loc)
            if db in subs:
                if dp not in subs[db].inputs:
                    raise UserError(f"wire '{line.strip()}': subsystem '{db}' "
                                    f"({subs[db].file}) has no inport '{dp}'"
                                    f"{did_you_mean(dp, subs[db].inputs)}", loc)
                wired.add((db, dp))
                if source is not None:  # the inport names the signal it reads
                    diagram.aliases[f"{prefix}{db}.{dp}"] = source
                targets = [t for t, _ in subs[db].inputs[dp]]
            else:
                targets = [prefix + dst.strip()]
            for target in targets:
                if source is None:
                    ports.inputs[sp].append((target, loc))
                else:
                    diagram.connect(source, target, loc)
    for name, sub in subs.items():
        for port, targets in sub.inputs.items():
            if targets and (name, port) not in wired:
                raise UserError(f"inport '{name}.{port}' of subsystem '{name}' is not "
                                f"connected: add a wire such as 'SOURCE.PORT -> {name}.{port}'",
                                at("blocks", name, "__key__"))
    for port, ref in (data.get("outports") or {}).items():
        loc = at("outports", port)
        ob, op = split_port(ref, loc)
        if ob == INPORT and inports:
            raise UserError(f"outport '{port}': a subsystem's outport must be the output of "
                            f"one of its blocks, not an inport ({ref})", loc)
        if ob in subs:
            ports.outputs[port] = _outport(subs[ob], ob, op, loc, prefix)
            continue
        block = diagram.blocks.get(prefix + ob)
        if block is None:
            names = [n for n, s in data["blocks"].items()]
            raise UserError(f"outport '{port}': no block named '{ob}'{did_you_mean(ob, names)}",
                            loc)
        outs = [p.name for p in block.outputs] + [g for g in block.output_groups
                                                   if g not in block.output_groups[g].names]
        if op not in outs:
            raise UserError(f"outport '{port}': block '{ob}' ({block.type_name}) has no output "
                            f"port '{op}'{did_you_mean(op, outs)}", loc)
        ports.outputs[port] = prefix + ref.strip()
    return ports


def _outport(sub: Ports, name: str, port: str, loc, prefix: str) -> str:
    if port not in sub.outputs:
        raise UserError(f"subsystem '{name}' ({sub.file}) has no outport '{port}'"
                        f"{did_you_mean(port, sub.outputs)}", loc)
    return sub.outputs[port]


def _subsystem(diagram, name, spec, env, locs, file, base, prefix) -> Ports:
    child = spec[EMBED]
    params = child.get("parameters") or {}
    given = {}
    for key, value in (spec.get("params") or {}).items():
        path = base + ("blocks", name, "params", key)
        if key not in params:
            raise UserError(f"subsystem '{name}' ({child[FILE]}) has no parameter '{key}'"
                            f"{did_you_mean(key, params)}", where(locs, path + ("__key__",), file))
        try:
            given[key] = parameter_value(value, env, f"parameter '{key}' of subsystem '{name}'")
        except ExpressionError as exc:
            raise UserError(f"parameter '{key}' of subsystem '{name}': {exc}",
                            where(locs, path, file)) from None
    ports = flatten(diagram, child, locs, child[FILE], base + ("blocks", name, EMBED),
                    f"{prefix}{name}.", given)
    diagram.subsystems[prefix + name] = ports
    for port, ref in ports.outputs.items():  # an outport names its leaf signal
        diagram.aliases[f"{prefix}{name}.{port}"] = ref
    return ports


def build_block(name: str, spec: dict, full_name: str, env: dict, locs: dict, file: str,
                base: tuple = ()):
    """One leaf block from its spec, its parameter expressions evaluated with ``env``.

    ``base`` is the path of the diagram level in ``locs``; ``full_name`` the
    block's name in the flattened diagram.
    """
    def at(*path):
        return where(locs, base + ("blocks", name) + path, file)

    type_name = spec["type"]
    cls = REGISTRY.get(type_name)
    if cls is None:
        cls = plugins.find(type_name)
    if cls is None:
        raise UserError(f"block '{name}': unknown block type '{type_name}'"
                        f"{did_you_mean(type_name, REGISTRY)}; `divesim blocks` lists them",
                        at("type"))
    values = {k: v for k, v in spec.items() if k != "type"}
    for key, value in values.items():
        if key in cls.params:
            try:
                values[key] = resolve(value, cls.params[key].kind, env)
            except ExpressionError as exc:
                raise UserError(f"parameter '{key}' of block '{name}': {exc}", at(key)) from None
    # file names a block declares in ``file_params`` are relative to the diagram's folder
    for key in getattr(cls, "file_params", ()):
        if isinstance(values.get(key), str) and values[key]:
            values[key] = str(Path(file).parent / Path(values[key]).expanduser())
    try:
        with plugins.guard(cls, name, at()):
            block = cls(full_name, **values)
    except ParamError as exc:
        path = (exc.param,) if exc.param in cls.params else (exc.param, "__key__")
        raise UserError(exc.message + plugins.origin(cls), at(*path)) from None
    except DiagramError as exc:
        raise UserError(exc.message + plugins.origin(cls), at()) from None
    return block, at("__key__")

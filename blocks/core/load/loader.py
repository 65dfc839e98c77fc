"""Load a YAML diagram file into a :class:`Diagram` and its run settings.

The YAML is composed into nodes (PyYAML's safe composer: no object is ever
constructed from a tag), turned into plain data with the line and column of
every key and item kept, checked against ``blocks/schema/diagram.schema.json``
and built. Every error names the file, line and column.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from . import user_blocks as plugins
from ..model.block import REGISTRY
from ..model.diagram import Diagram
from ..errors import DiagramError, Loc, ParamError, UserError, did_you_mean
from ..model.arithmetic import ExpressionError, evaluate
from ..util.gcpause import gc_paused
from ..model.parameters import PREFIX as PARAMS, check_target, resolve
from .sections import SECTIONS

SIMULATION_DEFAULTS = {"t_end": 10.0, "dt": 0.001, "solver": "rk4", "log_every": 1, "seed": 0}


@dataclass
class DiagramFile:
    """A loaded diagram with its settings."""
    path: str
    diagram: Diagram
    simulation: dict
    outputs: dict
    data: dict
    sha256: str
    locs: dict = field(default_factory=dict)
    #: the raw data of the sections the upper layers registered (:mod:`.sections`), by name
    sections: dict = field(default_factory=dict)
    overrides: list = field(default_factory=list)
    name: str = ""  # the diagram's name: key, or the file name (names the results)


# ---------------------------------------------------------------- YAML -> data
_CONSTRUCTOR = yaml.constructor.SafeConstructor()


MAX_NODES = 100_000  # a diagram is small; this stops alias bombs ("billion laughs")
_COLLECTION_TAGS = {yaml.MappingNode: "tag:yaml.org,2002:map",
                    yaml.SequenceNode: "tag:yaml.org,2002:seq"}


def _to_data(node, path: tuple, locs: dict, file: str, walk: dict | None = None):
    walk = walk if walk is not None else {"active": set(), "count": 0}
    walk["count"] += 1
    if walk["count"] > MAX_NODES:
        # the file itself is smaller (see _prescan): aliases multiplied it
        raise UserError(f"the diagram expands to more than {MAX_NODES} YAML nodes "
                        "through its aliases (aliases nested too deeply?)", _loc(node, file))
    locs[path] = _loc(node, file)
    kind = type(node)
    if kind in _COLLECTION_TAGS:
        if node.tag != _COLLECTION_TAGS[kind]:
            raise UserError(f"tag '{node.tag}' is not allowed in a diagram", _loc(node, file))
        if id(node) in walk["active"]:
            raise UserError("a YAML alias refers to itself (a recursive structure)",
                            _loc(node, file))
        walk["active"].add(id(node))
        try:
            if kind is yaml.MappingNode:
                out: dict = {}
                for key_node, value_node in node.value:
                    if not isinstance(key_node, yaml.ScalarNode):
                        raise UserError("mapping keys must be plain names", _loc(key_node, file))
                    key = key_node.value  # always a str: no int/None/tagged keys reach the checks
                    if key in out:
                        raise UserError(f"key '{key}' appears twice", _loc(key_node, file))
                    locs[path + (key, "__key__")] = _loc(key_node, file)
                    out[key] = _to_data(value_node, path + (key,), locs, file, walk)
                return out
            return [_to_data(v, path + (i,), locs, file, walk) for i, v in enumerate(node.value)]
        finally:
            walk["active"].discard(id(node))
    if node.tag.startswith("tag:yaml.org,2002:") and node.tag.rsplit(":", 1)[1] in (
            "str", "int", "float", "bool", "null"):
        return _CONSTRUCTOR.construct_object(node)
    raise UserError(f"tag '{node.tag}' is not allowed in a diagram", _loc(node, file))


def _loc(node, file) -> Loc:
    return Loc(file, node.start_mark.line + 1, node.start_mark.column + 1)


MAX_DEPTH = 50  # a diagram nests about 5 levels (blocks > name > matrix > row > value)
MAX_BLOCKS = 10_000  # loading and compiling stays within seconds up to about this size
#: libyaml's parser where PyYAML has it (fast), else PyYAML's own; both safe.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _prescan(text: str, file: str) -> None:
    """Refuse deep nesting and huge files from the event stream, before composing.

    Composing is recursive (deep nesting would exhaust the stack) and slow on
    huge files; the event stream is produced without recursion. A syntax error
    stops the scan: composing reports it. libyaml (newer releases) refuses deep
    nesting itself while it reads ahead, before the events reach the depth
    counted here, so after an error from it the scan runs again with PyYAML's
    own parser, which has no such limit and names the depth as below.
    """
    if _scan(text, file, _LOADER) and _LOADER is not yaml.SafeLoader:
        _scan(text, file, yaml.SafeLoader)


def _scan(text: str, file: str, loader) -> bool:
    """The checks of :func:`_prescan` with one parser; True if it stopped at a YAML error."""
    depth = nodes = 0
    starts = (yaml.MappingStartEvent, yaml.SequenceStartEvent)
    ends = (yaml.MappingEndEvent, yaml.SequenceEndEvent)
    try:
        for event in yaml.parse(text, Loader=loader):
            if isinstance(event, starts):
                depth += 1
                nodes += 1
                if depth > MAX_DEPTH:
                    raise UserError(f"the YAML is nested more than {MAX_DEPTH} levels deep; "
                                    "a diagram needs about 5", _loc(event, file))
            elif isinstance(event, ends):
                depth -= 1
            elif isinstance(event, (yaml.ScalarEvent, yaml.AliasEvent)):
                nodes += 1
            if nodes > MAX_NODES:
                raise UserError(f"the file holds more than {MAX_NODES} YAML values: too large "
                                f"for a diagram (divesim takes at most {MAX_BLOCKS} blocks)",
                                _loc(event, file))
    except yaml.YAMLError:
        return True
    return False


def parse_yaml(text: str, file: str) -> tuple[Any, dict]:
    """Plain data and a map from key paths to locations."""
    _prescan(text, file)
    try:
        node = yaml.compose(text, Loader=_LOADER)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        loc = Loc(file, mark.line + 1, mark.column + 1) if mark else Loc(file)
        raise UserError(f"YAML syntax error: {exc.problem or exc}", loc) from None
    except yaml.YAMLError as exc:
        raise UserError(f"YAML error: {exc}", Loc(file)) from None
    if node is None:
        raise UserError("the file is empty; a diagram needs 'blocks' and 'wires'", Loc(file))
    locs: dict = {}
    return _to_data(node, (), locs, file), locs


def _where(locs: dict, path: tuple, file: str) -> Loc:
    path = tuple(path)
    while path and path not in locs:
        path = path[:-1]
    return locs.get(path, Loc(file))


# ---------------------------------------------------------------- schema
def schema() -> dict:
    """The diagram schema, with the sections the upper layers registered."""
    out = json.loads(resources.files("blocks").joinpath("schema/diagram.schema.json").read_text())
    out["properties"].update(SECTIONS)
    return out


def _schema_key(data: Any) -> str | None:
    """The user-cache name of "this data passed this schema under this jsonschema"."""
    import importlib.util
    from ..util import usercache
    spec = importlib.util.find_spec("jsonschema")
    try:
        stamp = os.stat(spec.origin)
        schema_text = resources.files("blocks").joinpath("schema/diagram.schema.json").read_bytes()
        text = json.dumps(data, sort_keys=True, allow_nan=True)
        sections = json.dumps(SECTIONS, sort_keys=True)
    except (OSError, TypeError, ValueError, AttributeError):
        return None
    return usercache.key(text, schema_text, sections, spec.origin, stamp.st_size,
                         stamp.st_mtime_ns)


def check_schema(data: Any, locs: dict, file: str) -> None:
    """Raise a :class:`UserError` at the first place ``data`` breaks the schema.

    Data that passed before (same data, schema and jsonschema) is not validated
    again: a marker in the user cache (``schema`` folder) records the pass, and
    importing jsonschema alone costs more than the rest of loading a diagram.
    """
    from ..util import usercache
    key = _schema_key(data) if usercache.enabled() else None
    if key is not None and usercache.read("schema", key) is not None:
        return
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(data), key=lambda e: list(map(str, e.path)))
    if not errors:
        if key is not None:
            usercache.write("schema", key, b"")
        return
    err = errors[0]
    path = tuple(err.path)
    if err.validator == "additionalProperties":
        allowed = list(err.schema.get("properties", {}))
        extra = [k for k in (err.instance or {}) if k not in allowed]
        key = extra[0] if extra else "?"
        where = " at the top level" if not path else f" in '{'.'.join(map(str, path))}'"
        raise UserError(f"unknown key '{key}'{where}{did_you_mean(key, allowed)}",
                        _where(locs, path + (key, "__key__"), file))
    if err.validator == "required":
        where = "the file" if not path else f"'{'.'.join(map(str, path))}'"
        raise UserError(f"{where} is missing {err.message.split(' is a required')[0]}",
                        _where(locs, path, file))
    if err.validator == "pattern" and path and path[0] == "wires":
        raise UserError(f"wire {err.instance!r} is not of the form "
                        "'BLOCK.PORT -> BLOCK.PORT[, BLOCK.PORT ...]'", _where(locs, path, file))
    if err.validator == "pattern" and path and path[0] == "blocks":
        raise UserError(f"block name {err.instance!r} must be an identifier", _where(locs, path + (err.instance, "__key__"), file))
    what = ".".join(map(str, path)) or "the file"
    raise UserError(f"{what}: {err.message}", _where(locs, path, file))


# ---------------------------------------------------------------- overrides
def parse_override(text: str) -> tuple[list[str], Any]:
    """``"plant.u0=1.8"`` as (["plant", "u0"], 1.8)."""
    key, eq, value = text.partition("=")
    parts = key.strip().split(".")
    if not eq or len(parts) < 2 or not all(parts):
        raise UserError(f"--set '{text}': write BLOCK.PARAM=VALUE, params.NAME=VALUE or "
                        "simulation.KEY=VALUE, e.g. --set plant.u0=1.8")
    try:
        parsed = yaml.safe_load(value) if value.strip() else ""
    except yaml.YAMLError:
        parsed = value.strip()
    return parts, parsed


def apply_overrides(data: dict, overrides: list[str], file: str, locs: dict | None = None) -> None:
    """Apply ``--set`` overrides to the data.

    The location of every value set is the option itself (``Loc.option``), so
    that a mistake in it is reported as an option error, not at a line of the file.
    """
    for text in overrides:
        parts, value = parse_override(text)
        head = parts[0]
        if head == PARAMS:
            if len(parts) != 2:
                raise UserError(f"--set '{text}': write params.NAME=VALUE")
            check_target(data.get("parameters"), parts[1], f"--set '{text}'")
            data["parameters"][parts[1]] = value
            path = ("parameters", parts[1])
        else:
            if head in ("simulation", "outputs"):
                data.setdefault(head, {})
                target, path = data[head], (head,)
            else:
                blocks = data.get("blocks") or {}
                if head not in blocks:
                    raise UserError(f"--set '{text}': no block named '{head}' in {file}"
                                    f"{did_you_mean(head, list(blocks) + ['simulation', PARAMS])}")
                target, path = blocks[head], ("blocks", head)
            for p in parts[1:-1]:
                if not isinstance(target, dict):
                    break
                target = target.setdefault(p, {})
            if not isinstance(target, dict):
                raise UserError(f"--set '{text}': '{'.'.join(parts[:-1])}' is a value, not a "
                                "section or block; write BLOCK.PARAM=VALUE or simulation.KEY=VALUE")
            target[parts[-1]] = value
            path = path + tuple(parts[1:])
        if locs is not None:
            for key in [k for k in locs if k[:len(path)] == path]:
                del locs[key]  # nothing under the value set is in the file any more
            locs[path] = locs[path + ("__key__",)] = Loc.option(text)


def fragment_overrides(path: str | Path) -> list[str]:
    """``--set`` overrides from a YAML fragment of a diagram (``divesim optimize``'s
    ``optimize_best.yaml``): ``blocks: {BLOCK: {PARAM: VALUE, ...}, ...}``,
    ``parameters: {NAME: VALUE}`` and ``simulation: {KEY: VALUE}``, each optional."""
    file = str(path)
    try:
        text = Path(path).read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"--set-file: cannot read {file}: {exc}") from None
    data, locs = parse_yaml(text, file)
    usage = ("a parameter file is a mapping 'blocks: {BLOCK: {PARAM: VALUE}}' "
             "(and/or 'parameters: {NAME: VALUE}', 'simulation: {KEY: VALUE}')")
    if not isinstance(data, dict) or not data or \
            set(data) - {"blocks", "parameters", "simulation"}:
        raise UserError(usage, Loc(file, 1, 1))
    blocks, sim = data.get("blocks") or {}, data.get("simulation") or {}
    named = data.get("parameters") or {}
    for head, section in (("blocks", blocks), ("parameters", named), ("simulation", sim)):
        if not isinstance(section, dict):
            raise UserError(usage, _where(locs, (head,), file))
    out = []
    for block, params in blocks.items():
        if not isinstance(params, dict):
            raise UserError(f"{usage}; blocks.{block} is not a mapping of parameters",
                            _where(locs, ("blocks", block), file))
        out += [f"{block}.{k}={json.dumps(v)}" for k, v in params.items()]
    return (out + [f"params.{k}={json.dumps(v)}" for k, v in named.items()]
            + [f"simulation.{k}={json.dumps(v)}" for k, v in sim.items()])


# ---------------------------------------------------------------- building
def _number(value, what: str, loc: Loc) -> float:
    if isinstance(value, bool):
        raise UserError(f"{what} must be a number, got {value!r}", loc)
    if isinstance(value, (int, float)):
        return float(value)
    try:
        return evaluate(str(value))
    except ExpressionError as exc:
        raise UserError(f"{what}: {exc}", loc) from None


def diagram_name(data: dict, file: str) -> str:
    """The diagram's ``name:``, or the file name without its suffix."""
    return data.get("name") or Path(file).stem


def build(data: dict, locs: dict, file: str) -> Diagram:
    """The :class:`Diagram` described by checked data (subsystems flattened)."""
    from .subsystems import flatten
    diagram = Diagram(diagram_name(data, file))
    flatten(diagram, data, locs, file)
    return diagram


def build_block(name: str, spec: dict, full_name: str, env: dict, locs: dict, file: str,
                base: tuple = ()):
    """One leaf block from its spec, its parameter expressions evaluated with ``env``.

    ``base`` is the path of the diagram level in ``locs``; ``full_name`` the
    block's name in the flattened diagram.
    """
    def where(*path):
        return _where(locs, base + ("blocks", name) + path, file)

    type_name = spec["type"]
    cls = REGISTRY.get(type_name)
    if cls is None:
        cls = plugins.find(type_name)
    if cls is None:
        raise UserError(f"block '{name}': unknown block type '{type_name}'"
                        f"{did_you_mean(type_name, REGISTRY)}; `divesim blocks` lists them",
                        where("type"))
    values = {k: v for k, v in spec.items() if k != "type"}
    for key, value in values.items():
        if key in cls.params:
            try:
                values[key] = resolve(value, cls.params[key].kind, env)
            except ExpressionError as exc:
                raise UserError(f"parameter '{key}' of block '{name}': {exc}", where(key)) from None
    # file names a block declares in ``file_params`` are relative to the diagram's folder
    for key in getattr(cls, "file_params", ()):
        if isinstance(values.get(key), str) and values[key]:
            values[key] = str(Path(file).parent / Path(values[key]).expanduser())
    try:
        with plugins.guard(cls, name, where()):
            block = cls(full_name, **values)
    except ParamError as exc:
        path = (exc.param,) if exc.param in cls.params else (exc.param, "__key__")
        raise UserError(exc.message + plugins.origin(cls), where(*path)) from None
    except DiagramError as exc:
        raise UserError(exc.message + plugins.origin(cls), where()) from None
    return block, where("__key__")


@gc_paused
def load(path: str | Path, overrides: list[str] | None = None,
         check_wiring: bool = True) -> DiagramFile:
    """Load, check and build a diagram file (``--set`` style ``overrides`` applied).

    ``check_wiring=False`` skips compiling the diagram (``divesim fmu export``
    turns unconnected inputs into FMU inputs).
    """
    file = str(path)
    data, locs = read(file)
    if overrides:
        apply_overrides(data, overrides, file, locs)
    check_schema(data, locs, file)
    if data.get("inports") or data.get("outports"):
        key = "inports" if data.get("inports") else "outports"
        raise UserError(f"{file} declares {key}: it is a subsystem; use it as a block of "
                        "another diagram (type: subsystem, file: ...)",
                        _where(locs, (key, "__key__"), file))
    from .subsystems import embed
    embed(data, locs, file)
    if len(data["blocks"]) > MAX_BLOCKS:
        raise UserError(f"the diagram has {len(data['blocks'])} blocks; divesim takes at most "
                        f"{MAX_BLOCKS} (loading and compiling grow with the size)",
                        _where(locs, ("blocks",), file))
    sim = dict(SIMULATION_DEFAULTS)
    sim.update(data.get("simulation") or {})
    for key in ("t_end", "dt"):
        sim[key] = _number(sim[key], f"simulation.{key}", _where(locs, ("simulation", key), file))
    if not (sim["dt"] > 0 and math.isfinite(sim["dt"])):
        raise UserError(f"simulation.dt must be > 0 s, got {sim['dt']:g}",
                        _where(locs, ("simulation", "dt"), file))
    if not (sim["t_end"] > 0 and math.isfinite(sim["t_end"])):
        raise UserError(f"simulation.t_end must be > 0 s, got {sim['t_end']:g}",
                        _where(locs, ("simulation", "t_end"), file))
    diagram = build(data, locs, file)
    try:
        if check_wiring:
            diagram.compile()
    except DiagramError as exc:
        raise UserError(exc.message, exc.loc or Loc(file)) from None
    outputs = data.get("outputs") or {}
    digest = hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()
    sections = {name: data[name] for name in SECTIONS if name in data}
    return DiagramFile(file, diagram, sim, outputs, data, digest, locs, sections,
                       list(overrides or []), diagram.name)


def read(file: str) -> tuple[dict, dict]:
    """The data and locations of a diagram file (a mapping at the top level)."""
    try:
        text = Path(file).read_text()
    except FileNotFoundError:
        raise UserError(f"no such diagram file: {file}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"cannot read diagram file {file}: {exc}") from None
    data, locs = parse_yaml(text, file)
    if not isinstance(data, dict):
        raise UserError("a diagram is a mapping with 'blocks' and 'wires' at the top level",
                        Loc(file, 1, 1))
    return data, locs

"""YAML text as plain data, with the file, line and column of every key and item.

The YAML is composed into nodes (PyYAML's safe composer: no object is ever
constructed from a tag) and turned into plain data; a map from key paths to
locations (:func:`blocks.core.errors.where` looks them up) is kept beside it.
Deep nesting, huge files and alias bombs are refused before or while composing.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from ..errors import Loc, UserError

__all__ = ["MAX_DEPTH", "MAX_NODES", "MAX_BLOCKS", "read", "parse_yaml"]

MAX_DEPTH = 50  # a diagram nests about 5 levels (blocks > name > matrix > row > value)
MAX_NODES = 100_000  # a diagram is small; this stops alias bombs ("billion laughs")
MAX_BLOCKS = 10_000  # loading and compiling stays within seconds up to about this size
#: libyaml's parser where PyYAML has it (fast), else PyYAML's own; both safe.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_CONSTRUCTOR = yaml.constructor.SafeConstructor()
_COLLECTION_TAGS = {yaml.MappingNode: "tag:yaml.org,2002:map",
                    yaml.SequenceNode: "tag:yaml.org,2002:seq"}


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


def _to_data(node, path: tuple, locs: dict, file: str, walk: dict | None = None):
    """``node`` as plain data; the location of each key and item under ``path`` into ``locs``."""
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

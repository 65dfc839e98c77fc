"""The diagram schema (``blocks/schema/diagram.schema.json``) and the check against it."""
from __future__ import annotations

import json
import os
from importlib import resources
from typing import Any

from ..errors import UserError, did_you_mean, shorten, where
from .sections import SECTIONS

__all__ = ["schema", "check_schema"]


_FILE = "schema/diagram.schema.json"  # in the blocks package


def schema() -> dict:
    """The diagram schema (JSON Schema 2020-12) as data, with the sections the upper
    layers registered (:mod:`.sections`)."""
    out = json.loads(resources.files("blocks").joinpath(_FILE).read_text())
    out["properties"].update(SECTIONS)
    return out


def _schema_key(data: Any) -> str | None:
    """The user-cache name of "this data passed this schema under this jsonschema"."""
    import importlib.util
    from ..util import usercache
    spec = importlib.util.find_spec("jsonschema")
    try:
        stamp = os.stat(spec.origin)
        schema_text = resources.files("blocks").joinpath(_FILE).read_bytes()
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
        within = " at the top level" if not path else f" in '{'.'.join(map(str, path))}'"
        raise UserError(f"unknown key '{shorten(key)}'{within}{did_you_mean(key, allowed)}",
                        where(locs, path + (key, "__key__"), file))
    if err.validator == "required":
        what = "the file" if not path else f"'{'.'.join(map(str, path))}'"
        raise UserError(f"{what} is missing {err.message.split(' is a required')[0]}",
                        where(locs, path, file))
    if err.validator == "pattern" and path and path[0] == "wires":
        raise UserError(f"wire {shorten(repr(err.instance))} is not of the form "
                        "'BLOCK.PORT -> BLOCK.PORT[, BLOCK.PORT ...]' (one element of a vector port: "
                        "BLOCK.PORT[i], i from 1)", where(locs, path, file))
    if err.validator == "pattern" and path and path[0] == "blocks":
        raise UserError(f"block name {shorten(repr(err.instance))} must be an identifier",
                        where(locs, path + (err.instance, "__key__"), file))
    what = ".".join(map(str, path)) or "the file"
    if err.validator == "enum" and isinstance(err.instance, str):  # e.g. simulation.solver
        choices = [str(c) for c in err.validator_value]
        raise UserError(f"{shorten(what)}: '{shorten(err.instance)}' is not one of "
                        f"{', '.join(choices)}{did_you_mean(err.instance, choices)}",
                        where(locs, path, file))
    raise UserError(f"{shorten(what)}: {shorten(err.message, 400)}", where(locs, path, file))

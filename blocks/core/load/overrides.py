"""``--set`` overrides of a diagram's data, and ``--set-file`` fragments turned into them."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml

from ..errors import Loc, UserError, did_you_mean, shorten, where
from ..model.parameters import PREFIX as PARAMS, check_target
from .yaml_source import parse_yaml

__all__ = ["parse_override", "apply_overrides", "fragment_overrides"]


def parse_override(text: str) -> tuple[list[str], Any]:
    """``"plant.u0=1.8"`` as (["plant", "u0"], 1.8)."""
    key, eq, value = text.partition("=")
    parts = key.strip().split(".")
    if not eq or len(parts) < 2 or not all(parts):
        raise UserError(f"--set '{shorten(text)}': write BLOCK.PARAM=VALUE, params.NAME=VALUE or "
                        "simulation.KEY=VALUE, e.g. --set plant.u0=1.8")
    try:
        parsed = yaml.safe_load(value) if value.strip() else ""
    except (yaml.YAMLError, ValueError):  # ValueError: an integer of more than 4300 digits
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
        shown = shorten(text)
        if head == PARAMS:
            if len(parts) != 2:
                raise UserError(f"--set '{shown}': write params.NAME=VALUE")
            check_target(data.get("parameters"), parts[1], f"--set '{shown}'")
            data["parameters"][parts[1]] = value
            path = ("parameters", parts[1])
        else:
            if head in ("simulation", "outputs"):
                data.setdefault(head, {})
                target, path = data[head], (head,)
            else:
                blocks = data.get("blocks") or {}
                if head not in blocks:
                    raise UserError(f"--set '{shown}': no block named '{shorten(head)}' in {file}"
                                    f"{did_you_mean(head, list(blocks) + ['simulation', PARAMS])}")
                target, path = blocks[head], ("blocks", head)
            for p in parts[1:-1]:
                if not isinstance(target, dict):
                    break
                target = target.setdefault(p, {})
            if not isinstance(target, dict):
                raise UserError(f"--set '{shown}': '{shorten('.'.join(parts[:-1]))}' is a value, not a "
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
            raise UserError(usage, where(locs, (head,), file))
    out = []
    for block, params in blocks.items():
        if not isinstance(params, dict):
            raise UserError(f"{usage}; blocks.{block} is not a mapping of parameters",
                            where(locs, ("blocks", block), file))
        out += [f"{block}.{k}={json.dumps(v)}" for k, v in params.items()]
    return (out + [f"params.{k}={json.dumps(v)}" for k, v in named.items()]
            + [f"simulation.{k}={json.dumps(v)}" for k, v in sim.items()])

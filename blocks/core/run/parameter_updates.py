"""Change a simulator's block parameters between runs, as a new load with ``--set`` would.

:func:`set_parameters` (``Simulator.set_parameters``) takes values named as
``--set`` names them (``BLOCK.PARAM``), checks each as the loader does (its
expressions evaluated with the named parameters in scope of the block's
diagram level, the block's own checks, the same messages), and builds each
changed block again from its parameter values (:meth:`Block.rebuilt`), so
what ``setup`` derives (a transfer function's matrices, a lookup object) is
derived again. Then, for each block:

* if the new block differs from one built from the old values only in float
  attributes (and initial states), those are set on the block in place: the
  compiled loops read them at run time (the C backend from ``P``, the Python
  loop at each chunk; initial states at each run), so the next run neither
  traces nor compiles;
* otherwise the new block replaces the old one and the simulator builds its
  loop again (the C backend's check of the blocks then traces again; gcc runs
  only if the C source changed);
* a block whose ports, widths or states would change is refused: that is a
  new diagram, for a new Simulator.

Nothing is changed unless every value is accepted.
"""
from __future__ import annotations

import types
import weakref
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

from ..compile.run_params import is_tunable
from ..errors import DiagramError, Loc, ParamError, UserError, did_you_mean, shorten
from ..model.arithmetic import ExpressionError
from ..model.block import StateDeclaration
from ..model.parameters import PREFIX, resolve

__all__ = ["set_parameters", "same_value", "StructureChange", "expression_methods"]

_MAX_DEPTH = 12  # nesting of objects compared attribute by attribute
_RECORDS = ("param_values", "given_values")  # what a block was built from, not computed with
#: per block changed in place: a block built from its current values, not run
_TWINS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


class StructureChange(UserError):
    """A value that would change a block's ports, widths or states: a new Simulator's."""


def _parsed(values) -> list[tuple[str, Any, str]]:
    """``(key, value, text)`` per value: ``--set`` texts parsed as ``--set`` parses them."""
    from ..load.overrides import parse_override
    if isinstance(values, Mapping):
        return [(str(k), v, f"{k}={v}") for k, v in values.items()]
    if isinstance(values, str):
        values = [values]
    out = []
    for text in values:
        parts, value = parse_override(text)
        out.append((".".join(parts), value, text))
    return out


def _target(diagram, key: str, text: str) -> tuple[str, str]:
    """``(block name, parameter)`` of ``BLOCK.PARAM`` (a block inside a subsystem by its path)."""
    name, _, param = key.rpartition(".")
    loc = Loc.option(text)
    if not name or not all(key.split(".")):
        known = type(diagram.blocks[key]).params if key in diagram.blocks else {}
        hint = (f"; block '{shorten(key)}' has parameters {shorten(', '.join(known))}"
                if known else "")
        raise UserError(f"'{shorten(key)}' names no block parameter: write BLOCK.PARAM "
                        f"(in a subsystem SUB.BLOCK.PARAM){hint}", loc)
    if name.split(".")[0] in (PREFIX, "simulation", "outputs"):
        raise UserError(f"{shorten(key)} is not a block parameter: a Simulator changes block "
                        "parameters only; load the diagram again with it (--set) and build a "
                        "new Simulator", loc)
    if name not in diagram.blocks:
        raise UserError(f"no block named '{shorten(name)}' in {diagram.name}"
                        f"{did_you_mean(name, list(diagram.blocks))}", loc)
    if param == "type":
        raise UserError(f"the type of block '{name}' cannot change in a Simulator: load the "
                        "diagram again with it (--set) and build a new Simulator", loc)
    return name, param


def _resolved(diagram, block, param: str, value, loc: Loc):
    """The value with named parameters substituted, as the loader resolves it."""
    cls = type(block)
    spec = cls.params.get(param)
    if spec is None:
        return value  # refused by the block's constructor, with its message
    scopes = getattr(diagram, "parameters", {}) or {}
    prefix = block.name[:block.name.rfind(".") + 1]
    env = scopes.get(prefix, {})
    local = block.name[len(prefix):]
    try:
        value = resolve(value, spec.kind, env)
    except ExpressionError as exc:
        raise UserError(f"parameter '{param}' of block '{local}': {exc}", loc) from None
    if param in getattr(cls, "file_params", ()) and isinstance(value, str) and value:
        at = diagram.block_locs.get(block.name)
        base = Path(at.file).parent if at is not None and at.file else Path(".")
        value = str(base / Path(value).expanduser())
    return value


def _rebuilt(block, values: dict, locs: dict, at: Loc | None):
    """``block.rebuilt(values)``; its errors as the loader reports them (a parameter's at
    its ``--set``, one of the whole block at the block, ``at``)."""
    from ..load import user_blocks as plugins
    cls = type(block)
    loc = next(iter(locs.values()))
    try:
        with plugins.guard(cls, block.name, loc):
            return block.rebuilt(values)
    except ParamError as exc:
        raise UserError(exc.message + plugins.origin(cls), locs.get(exc.param, loc)) from None
    except DiagramError as exc:
        raise UserError(exc.message + plugins.origin(cls), exc.loc or at or loc) from None


def _structure(block) -> dict:
    d = block.discrete
    return {"inputs": [(p.name, p.default) for p in block.inputs],
            "outputs": [(p.name, p.feedthrough) for p in block.outputs],
            "widths": ({g.name: (g.width, g.inherited) for g in block.input_groups.values()},
                       {g.name: g.width for g in block.output_groups.values()}),
            "continuous states": block.continuous.names,
            "discrete states": None if d is None else (d.names, len(d.initial), d.period),
            "kind": (block.is_constant, block.is_sink, block.rerunnable, block.c_form)}


def _check_structure(old, new, loc: Loc) -> None:
    a, b = _structure(old), _structure(new)
    for what in a:
        if a[what] != b[what]:
            raise StructureChange(f"this changes the {what} of block '{old.name}' ({old.type_name}): "
                            f"{_short(a[what])} -> {_short(b[what])}; a Simulator keeps the "
                            "structure it was built for: load the diagram with the new value "
                            "(--set) and build a new Simulator", loc)


def _short(v) -> str:
    return shorten(repr(v), 120)


# ---------------------------------------------------------------- comparing blocks
def same_value(a, b, _seen=None, _depth=0) -> bool:
    """Whether ``a`` and ``b`` are equal as data, bit for bit (floats by their bits: 0.0
    is not -0.0), objects attribute by attribute; functions equal only if they are the
    same function or the same code over the same values. Conservative: False when unsure."""
    if a is b:
        return True
    if type(a) is not type(b) or _depth > _MAX_DEPTH:
        return False
    if isinstance(a, (float, np.floating)):
        return np.asarray(a).tobytes() == np.asarray(b).tobytes()
    if a is None or isinstance(a, (bool, int, str, bytes, np.integer, np.bool_)):
        return a == b
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    seen = {} if _seen is None else _seen
    pair = (id(a), id(b))
    if pair in seen:  # a cycle (a method bound to the object compared): assume equal so far
        return True
    seen[pair] = (a, b)
    deeper = _depth + 1
    if isinstance(a, (tuple, list)):
        if len(a) != len(b):
            return False
        if a and all(type(x) is float for x in a) and all(type(y) is float for y in b):
            return np.array(a).tobytes() == np.array(b).tobytes()  # long lists of floats: fast
        return all(same_value(x, y, seen, deeper) for x, y in zip(a, b))
    if isinstance(a, dict):
        return list(a) == list(b) and all(same_value(a[k], b[k], seen, deeper) for k in a)
    if isinstance(a, types.FunctionType):  # e.g. built from a block's expressions
        try:
            cells = ([c.cell_contents for c in a.__closure__ or ()],
                     [c.cell_contents for c in b.__closure__ or ()])
        except ValueError:  # an empty cell
            return False
        return (a.__code__ == b.__code__ and same_value(a.__defaults__, b.__defaults__, seen, deeper)
                and same_value(*cells, seen, deeper)
                and same_value(_own_globals(a), _own_globals(b), seen, deeper))
    if isinstance(a, types.MethodType):
        return a.__func__ is b.__func__ and same_value(a.__self__, b.__self__, seen, deeper)
    if isinstance(a, (type, types.ModuleType, types.BuiltinFunctionType)):
        return False  # not the same one
    if hasattr(a, "__dict__"):  # an object: by its attributes
        return same_value(vars(a), vars(b), seen, deeper)
    return False


def _own_globals(fn) -> dict:
    """The globals a function built by ``exec`` (an expression block's method) reads."""
    g = fn.__globals__
    return {k: g[k] for k in fn.__code__.co_names if k in g and not k.startswith("__")}


def _floats_only(before, after) -> list[str] | None:
    """The float attributes in which ``after`` differs from ``before`` (two blocks built
    from parameter values), or None if they differ in anything else."""
    a, b = vars(before), vars(after)
    if list(a) != list(b):
        return None
    derived = expression_methods(before)
    changed = []
    for k in a:
        if k in _RECORDS or k in derived or same_value(a[k], b[k]):
            continue
        if is_tunable(a[k]) and is_tunable(b[k]) or _initial_only(a[k], b[k]):
            changed.append(k)
        else:
            return None
    return changed


def _initial_only(a, b) -> bool:
    """Two state declarations that differ only in their initial values (which every run
    reads afresh; :func:`_check_structure` compared the rest)."""
    return (isinstance(a, StateDeclaration) and isinstance(b, StateDeclaration)
            and a.names == b.names and a.period == b.period and len(a.initial) == len(b.initial))


def expression_methods(block) -> set[str]:
    """The methods ``bind_ops`` builds from the block's expressions (built again)."""
    return ({"output"} if block.output_expr else set()) | \
        ({"derivatives"} if block.derivative_expr else set())


# ---------------------------------------------------------------- the change
def set_parameters(sim, values: Mapping[str, Any] | Iterable[str]) -> dict[str, list[str]]:
    """Set block parameters of ``sim`` (see the module's docstring).

    ``values``: ``{"BLOCK.PARAM": value}`` (a value as ``--set`` gives it after
    parsing: a number, a list, an expression string), or ``--set`` texts
    ``["BLOCK.PARAM=VALUE", ...]``. Returns ``{"in_place": [...], "rebuilt": [...]}``,
    the blocks changed each way. Raises :class:`UserError` (nothing changed).
    """
    diagram = sim.diagram
    changes: dict[str, dict] = {}
    locs: dict[str, dict] = {}
    for key, value, text in _parsed(values):
        name, param = _target(diagram, key, text)
        loc = Loc.option(text)
        block = diagram.blocks[name]
        changes.setdefault(name, {})[param] = _resolved(diagram, block, param, value, loc)
        locs.setdefault(name, {})[param] = loc
    plan = []
    for name, vals in changes.items():
        old = diagram.blocks[name]
        at = diagram.block_locs.get(name)
        new = _rebuilt(old, vals, locs[name], at)
        _check_structure(old, new, next(iter(locs[name].values())))
        if same_value(old.given_values, new.given_values):
            continue  # built from the values it was built from
        twin = _TWINS.get(old)
        if twin is None or not same_value(twin.param_values, old.param_values):
            twin = _rebuilt(old, {}, locs[name], at)  # as built from its values, before any run
        floats = _floats_only(twin, new)
        plan.append((old, new, floats))
    return _apply(sim, plan)


def _apply(sim, plan) -> dict[str, list[str]]:
    done: dict[str, list[str]] = {"in_place": [], "rebuilt": []}
    for old, new, floats in plan:
        if floats is not None:
            for k in floats:
                value = getattr(new, k)
                if isinstance(value, StateDeclaration):  # the same object: the C check keeps it
                    getattr(old, k).initial = value.initial
                else:
                    setattr(old, k, value)
            for k in _RECORDS:  # the same dicts: the C check keeps them
                getattr(old, k).clear()
                getattr(old, k).update(getattr(new, k))
            if expression_methods(old):
                old.bind_ops(old.ops)  # their methods hold the values as constants
            _TWINS[old] = new  # never run: what ``old`` is built from its values now
            done["in_place"].append(old.name)
        else:
            sim.diagram.blocks[old.name] = new
            done["rebuilt"].append(old.name)
    if done["rebuilt"] or (plan and sim.lanes is not None):
        # a batch loop holds the float values as constants; a new block needs a new loop
        sim.rebuild()
    return done

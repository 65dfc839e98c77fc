"""User blocks: block types from a diagram's ``imports:`` or from installed packages.

* ``imports: [my_blocks, sensors.py]`` in a diagram imports Python modules
  (by name, from ``sys.path``) or ``.py`` files (relative to the diagram)
  before its blocks are built, if the caller's :class:`~.trust.Trust` allows
  the file that names them; a module adds block types with
  :func:`blocks.core.model.block.register`.
* An installed package adds block types to every command through the
  entry-point group ``divesim.blocks``: each entry point names a module
  (imported, so that its ``@register`` classes register) or a
  :class:`~blocks.core.model.block.Block` subclass (registered). They are loaded
  once, the first time a block type is not found, or by ``divesim blocks``.

Importing user code is guarded: an exception, ``sys.exit()`` or a
``KeyboardInterrupt`` it raises is a UserError naming the module and the
line; a signal (:class:`~blocks.core.util.interrupts.Interrupted`) stops it and
is told which module it stopped.

A mistake in user code (a bad import, a syntax error, an exception in
``setup``, ``initialize``, ``output``, ``derivatives`` or ``update``) is
reported with the block, its type and the file and line it came from, never
with a traceback: a :class:`UserError` before a run, a
:class:`SimulationError` during one (see :func:`blocks.core.run.failures.run_failure`).
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.util
import re
from importlib import resources
import sys
import traceback
import types
from contextlib import contextmanager
from pathlib import Path

from ..model.block import REGISTRY, Block, register
from ..errors import Loc, UserError, shorten, where
from ..util import interrupts
from .trust import Trust, current_trust, real_path, refuse

__all__ = ["GROUP", "is_user", "source", "origin", "describe", "batch_hint", "import_all",
           "import_one", "load_entry_points", "find", "guard"]

GROUP = "divesim.blocks"
_PACKAGE_DIRS = tuple(str(resources.files(name)) for name in ("blocks", "fmu"))  # divesim's own code
_SOURCES: dict[str, str] = {}      # user block type -> where it came from
_IMPORTED: dict[str, object] = {}  # resolved .py path -> its module
_entry_points_loaded = False


# ---------------------------------------------------------------- where a block comes from
def is_user(cls) -> bool:
    """True for a block type that is not part of divesim."""
    module = cls.__module__
    return not (module.split(".")[0] in ("blocks", "fmu"))


def _file_of(cls) -> str | None:
    module = sys.modules.get(cls.__module__)
    return getattr(module, "__file__", None)


def source(cls) -> str | None:
    """Where a user block type comes from (file, module or entry point); None if shipped."""
    if not is_user(cls):
        return None
    return _SOURCES.get(cls.type_name) or _file_of(cls) or cls.__module__


def origin(cls) -> str:
    """`` (block type 'x' from FILE)`` for a user block type, else ``""``."""
    where = source(cls)
    return f" (block type '{cls.type_name}' from {where})" if where else ""


def _frame_line(tb, files: set[str] | None = None) -> str:
    """``FILE:LINE`` of the innermost frame in ``files`` (or outside divesim and Python)."""
    best = ""
    for frame in traceback.extract_tb(tb):
        name = frame.filename
        if files is not None:
            ok = name in files
        else:
            ok = not name.startswith("<") and not name.startswith(_PACKAGE_DIRS) \
                and "importlib" not in name
        if ok:
            best = f"{name}:{frame.lineno}"
    return best


def describe(exc: BaseException, cls=None) -> str:
    """``exc`` as "Type: message (file:line)", the line in ``cls``'s file if it is there."""
    files = {_file_of(cls)} if cls is not None and _file_of(cls) else None
    at = _frame_line(exc.__traceback__, files) or _frame_line(exc.__traceback__)
    return f"{type(exc).__name__}: {shorten(exc)}" + (f" ({at})" if at else "")


def batch_hint(exc: BaseException) -> str:
    """The fix for a block's plain Python on a value that is an array of variants
    (a batch), or "" if ``exc`` is not such an error."""
    text = str(exc)
    arrays = "; in a batch every signal and swept parameter is an array of variants"
    if isinstance(exc, ValueError) and "truth value of an array" in text:
        return (f"{arrays}, and a Python 'if', 'and', 'or', min() or max() on one is "
                "ambiguous: use ops.where / ops.clip (self.ops.where(cond, a, b), "
                "self.ops.clip(x, lo, hi); docs/writing-blocks.md)")
    if isinstance(exc, TypeError) and "converted to Python scalars" in text:
        return (f"{arrays}, which math.*, float() and int() do not take: use the functions "
                "of self.ops (ops.where / ops.clip for a choice; docs/writing-blocks.md)")
    return ""


# ---------------------------------------------------------------- imports: and entry points
def import_all(items, locs: dict, file: str, trust: Trust | None = None) -> None:
    """Import a diagram's ``imports:`` (module names, or ``.py`` files relative to ``file``).

    An untrusted ``file`` (``trust``, default :func:`current_trust`) imports
    nothing: its first item is refused with a UserError at its line.
    """
    trust = trust or current_trust()
    if items and not trust.allows(file):
        refuse(trust, items[0], file, where(locs, ("imports", 0), file))
    for i, item in enumerate(items):
        import_one(item, Path(file).parent, where(locs, ("imports", i), file))


def import_one(item: str, folder: Path, loc: Loc | None = None) -> None:
    before = set(REGISTRY)
    if item.endswith(".py"):
        path = real_path(folder / Path(item).expanduser(), f"imports: '{item}'", loc)
        if str(path) in _IMPORTED:
            return
        if not path.is_file():
            raise UserError(f"imports: no such file '{item}' (looked for {path}; a .py file is "
                            "relative to the diagram's folder)", loc)
        what = str(path)
        _IMPORTED[what] = _user_import(lambda: _exec_file(path), what, loc, before,
                                       f"imports: importing {path} failed")
    else:
        if not re.fullmatch(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*", item):
            raise UserError(f"imports: '{item}' is neither a module name (my_blocks, pkg.mod) "
                            "nor a .py file", loc)
        module = _user_import(lambda: importlib.import_module(item), f"module {item}", loc,
                              before, f"imports: importing module {item} failed", item)
        what = getattr(module, "__file__", None) or item
    for key in set(REGISTRY) - before:
        _SOURCES.setdefault(key, what)


def _exec_file(path: Path):
    name = "divesim_user_" + re.sub(r"\W", "_", path.stem) + "_" + \
        hashlib.sha256(str(path).encode()).hexdigest()[:8]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[name]
        raise
    return module


def _user_import(run, what: str, loc: Loc | None, before: set, failed: str,
                 name: str | None = None, advice: str = ""):
    """``run()`` (an import of user code), its failure a UserError ``failed: problem``.

    Whatever the code raises is caught: SystemExit and a KeyboardInterrupt it
    raised itself too. A signal (:class:`Interrupted`) goes on, told what it stopped.
    """
    try:
        with interrupts.user_code():
            return run()
    except BaseException as exc:
        for key in set(REGISTRY) - before:
            del REGISTRY[key]   # a half-imported module leaves nothing behind
        at = _frame_line(exc.__traceback__)
        if isinstance(exc, interrupts.Interrupted) or (
                isinstance(exc, KeyboardInterrupt) and not interrupts.handling()):
            notes = [f"at {at}"] * bool(at) + [f"imports: at {loc}"] * bool(loc)
            exc.during = f" while importing {what}" + (f" ({'; '.join(notes)})" if notes else "")
            raise
        if isinstance(exc, ModuleNotFoundError) and name and exc.name and \
                name.startswith(exc.name):
            raise UserError(f"imports: no module named '{name}': install it or put its "
                            "folder on PYTHONPATH (a file beside the diagram is written "
                            f"with its suffix: {name.split('.')[-1]}.py)", loc) from None
        raise UserError(f"{failed}: {_import_problem(exc)}{advice}", loc) from None


def _import_problem(exc: BaseException) -> str:
    if isinstance(exc, SyntaxError):
        return f"syntax error at {exc.filename}:{exc.lineno}: {exc.msg}"
    if isinstance(exc, SystemExit):
        at = _frame_line(exc.__traceback__)
        return f"it called sys.exit({exc.code!r})" + (f" ({at})" if at else "")
    return describe(exc)


def load_entry_points() -> None:
    """Load the ``divesim.blocks`` entry points of installed packages (once)."""
    global _entry_points_loaded
    if _entry_points_loaded:
        return
    _entry_points_loaded = True
    from importlib.metadata import entry_points
    for ep in entry_points(group=GROUP):
        dist = ep.dist.name if getattr(ep, "dist", None) is not None else "an installed package"
        what = f"entry point '{ep.name} = {ep.value}' of {dist}"
        before = set(REGISTRY)
        failed = f"the {GROUP} {what} failed to load"
        advice = f"; fix the package or uninstall it (pip uninstall {dist})"
        obj = _user_import(ep.load, what, None, before, failed, advice=advice)
        if isinstance(obj, type) and issubclass(obj, Block):
            if REGISTRY.get(obj.type_name) is not obj:
                _user_import(lambda: register(obj), what, None, before, failed, advice=advice)
        elif not isinstance(obj, types.ModuleType):
            raise UserError(f"the {GROUP} {what} names {obj!r} ({type(obj).__name__}), "
                            "neither a module nor a Block subclass; fix the package or "
                            f"uninstall it (pip uninstall {dist})")
        for key in set(REGISTRY) - before:
            _SOURCES[key] = f"{what}, {_file_of(REGISTRY[key]) or REGISTRY[key].__module__}"


def find(type_name: str):
    """The block class of ``type_name`` after loading the entry points, or None."""
    load_entry_points()
    return REGISTRY.get(type_name)


# ---------------------------------------------------------------- errors in user code
@contextmanager
def guard(cls, name: str, loc: Loc | None):
    """Turn an exception in a user block's construction (``setup``) into a UserError."""
    try:
        yield
    except UserError:
        raise
    except (Exception, SystemExit) as exc:  # SystemExit: sys.exit() in setup
        if not is_user(cls):
            raise
        raise UserError(f"block '{name}' ({cls.type_name}, from {source(cls)}) failed in "
                        f"setup: {describe(exc, cls)}", loc) from None

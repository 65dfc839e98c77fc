"""The shape of the code: layers, cycles, the public surface and the core's size limits.

The layer contracts are in ``pyproject.toml`` (``[tool.importlinter]``) and are
checked by import-linter, which reads every import, function-level ones too.
The rest is read from the source with :mod:`ast` and grimp (import-linter's
graph), so the checks see what Python would import, not what a grep finds.
"""
from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import grimp
import pytest

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ("blocks", "fmu", "divesim")
CORE = REPO / "blocks" / "core"
MAX_MODULE_LINES, MAX_FUNCTION_LINES, MAX_POSITIONAL = 500, 100, 8


def _sources(root: Path = REPO, packages=PACKAGES):
    for package in packages:
        yield from sorted((root / package).rglob("*.py"))


def _module(path: Path) -> str:
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@pytest.fixture(scope="module")
def graph():
    sys.path.insert(0, str(REPO))
    try:
        return grimp.build_graph(*PACKAGES)
    finally:
        sys.path.remove(str(REPO))


def test_the_import_contracts_hold():
    """import-linter with the contracts of pyproject.toml (the layers, in order)."""
    proc = subprocess.run([sys.executable, "-c", "import sys; from importlinter.cli import "
                           "lint_imports_command; sys.exit(lint_imports_command())"],
                          cwd=REPO, capture_output=True, text=True,
                          env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert "broken" not in proc.stdout.split("Contracts:")[-1].replace("0 broken", "")


def test_no_module_imports_itself_through_others(graph):
    """No cycle between modules, function-level imports included."""
    cycles = set()
    for module in graph.modules:
        for imported in graph.find_modules_directly_imported_by(module):
            if graph.chain_exists(importer=imported, imported=module):
                cycles.add(" -> ".join(graph.find_shortest_chain(imported, module) + (imported,)))
    assert not cycles, "\n".join(sorted(cycles))


def _private_imports(path: Path, modules: set[str]) -> list[str]:
    """``from X import _name`` and ``module._name`` where the module is one of ours."""
    tree = ast.parse(path.read_text())
    here = _module(path)
    package = here if path.name == "__init__.py" else here.rpartition(".")[0]
    found, aliases = [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module != "__future__":
            base = node.module or ""
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[:len(parts) - node.level + 1] + ([base] if base else []))
            for alias in node.names:
                full = f"{base}.{alias.name}"
                if full in modules:
                    aliases[alias.asname or alias.name] = full
                elif alias.name.startswith("_") and not alias.name.startswith("__"):
                    found.append(f"{path.relative_to(REPO)}:{node.lineno} imports {base}.{alias.name}")
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in modules and alias.asname:
                    aliases[alias.asname] = alias.name
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in aliases and node.attr.startswith("_")
                and not node.attr.startswith("__") and aliases[node.value.id] != here):
            found.append(f"{path.relative_to(REPO)}:{node.lineno} reads "
                         f"{aliases[node.value.id]}.{node.attr}")
    return found


def test_no_private_name_is_imported_across_modules():
    modules = {_module(p) for p in _sources()}
    found = [f for p in _sources() for f in _private_imports(p, modules)]
    assert not found, "\n".join(found)


def _core_sizes():
    for path in sorted(CORE.rglob("*.py")):
        text = path.read_text()
        where = path.relative_to(REPO)
        lines = text.count("\n")
        if lines > MAX_MODULE_LINES:
            yield f"{where}: {lines} lines"
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_FUNCTION_LINES:
                    yield f"{where}:{node.lineno} {node.name}() has {n} lines"
            elif isinstance(node, ast.Call):
                n = sum(not isinstance(a, ast.Starred) for a in node.args)
                if n > MAX_POSITIONAL:
                    yield f"{where}:{node.lineno} {ast.unparse(node.func)}() with {n} positional arguments"


def test_the_core_stays_small():
    """No module over 500 lines, no function over 100, no call with over 8 positional arguments."""
    found = list(_core_sizes())
    assert not found, "\n".join(found)


def test_the_core_knows_nothing_of_the_auv():
    words = re.compile(r"\b(auvs?|dives?|diving|stern|pitch|vehicles?|anfsmc|fsmc|"
                       r"hydrodynamic\w*)\b", re.IGNORECASE)
    found = [f"{p.relative_to(REPO)}:{i}: {line.strip()}"
             for p in sorted(CORE.rglob("*.py"))
             for i, line in enumerate(p.read_text().splitlines(), 1) if words.search(line)]
    assert not found, "\n".join(found)


def test_the_public_surface():
    proc = subprocess.run([sys.executable, "-c", "import blocks; print(blocks.__all__)"],
                          cwd=REPO, capture_output=True, text=True, check=True,
                          env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    names = ast.literal_eval(proc.stdout.strip())
    for name in ("load", "Simulator", "Diagram", "Block", "Param", "ops", "register", "Result"):
        assert name in names
    import blocks
    assert all(getattr(blocks, name) is not None for name in names)
    assert blocks.Block.__module__.startswith("blocks.core.")


def _core_modules():
    return [p for p in sorted(CORE.rglob("*.py")) if p.name != "__init__.py"]


def test_every_core_module_says_what_it_exports():
    """Each module of the core has an ``__all__``, and every name in it exists."""
    import importlib
    missing = [str(p.relative_to(REPO)) for p in _core_modules() if "__all__" not in p.read_text()]
    assert not missing, missing
    for path in _core_modules():
        module = importlib.import_module(_module(path))
        assert [n for n in module.__all__ if not hasattr(module, n)] == [], path


def test_other_modules_import_only_what_a_core_module_exports():
    """``from blocks.core.X.y import name`` anywhere in the packages: name is in y.__all__."""
    import importlib
    exported = {_module(p): set(importlib.import_module(_module(p)).__all__)
                for p in _core_modules()}
    found = []
    for path in _sources():
        here = _module(path)
        package = here if path.name == "__init__.py" else here.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.ImportFrom) or node.module == "__future__":
                continue
            base = node.module or ""
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[:len(parts) - node.level + 1] + ([base] if base else []))
            if base in exported and base != here:
                found += [f"{path.relative_to(REPO)}:{node.lineno} {base}.{a.name}"
                          for a in node.names if a.name not in exported[base]]
    assert not found, "\n".join(found)

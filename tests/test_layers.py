"""The package layers: lower layers never import higher ones, and modules import no
private names of other modules."""
from __future__ import annotations

import ast
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
#: where no module may import another's private name
SCANNED = ("blocks/app", "blocks/batch", "blocks/cli.py", "fmu/package.py", "fmu/export.py",
           "fmu/ssp.py", "blocks/auv/plant_fmu.py")
#: private names still imported, until their owners make them public
PENDING = {"blocks.core.load.loader._where"}


def _private_imports(path: Path) -> list[str]:
    """``from X import _name`` and ``module._name`` of an imported module, as dotted names."""
    tree = ast.parse(path.read_text())
    modules, found = {}, []
    package = ".".join(path.relative_to(REPO).with_suffix("").parts[:-1])
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = package.split(".")[:len(package.split(".")) - node.level + 1] \
                if node.level else []
            source = ".".join(base + ([node.module] if node.module else []))
            for alias in node.names:
                if alias.name.startswith("_") and not alias.name.startswith("__"):
                    found.append(f"{source}.{alias.name}")
                else:
                    modules[alias.asname or alias.name] = f"{source}.{alias.name}"
        elif isinstance(node, ast.Import):
            for alias in node.names:
                modules[alias.asname or alias.name.split(".")[0]] = alias.name
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and node.attr.startswith("_")
                and not node.attr.startswith("__") and isinstance(node.value, ast.Name)
                and node.value.id in modules):
            found.append(f"{modules[node.value.id]}.{node.attr}")
    return found


def test_no_private_name_is_imported_across_modules():
    files = [p for name in SCANNED for p in ((REPO / name).rglob("*.py")
                                             if (REPO / name).is_dir() else [REPO / name])]
    found = {f"{p.relative_to(REPO)}: {name}" for p in files for name in _private_imports(p)
             if name not in PENDING}
    assert not found


@pytest.mark.skipif(shutil.which("lint-imports") is None, reason="import-linter not installed")
def test_the_import_contracts_are_kept():
    proc = subprocess.run(["lint-imports"], cwd=REPO, capture_output=True, text=True,
                          env={"PYTHONPATH": str(REPO), "PATH": str(Path(shutil.which(
                              "lint-imports")).parent) + ":/usr/bin:/bin"})
    assert proc.returncode == 0, proc.stdout + proc.stderr

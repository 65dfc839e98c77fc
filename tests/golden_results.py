"""Fingerprints of every shipped diagram's results, for refactoring without a bit changed.

``python tests/golden_results.py write`` runs every diagram under ``diagrams/``
and ``examples/`` (the FMU diagram with ``AUVDiving.fmu`` built into a
temporary folder) on the Python and the C backend, and writes the SHA-256 of
each logged array's bytes (and the ``repr`` of its last value) to
``tests/data/golden/results.json``. ``tests/test_golden_results.py`` runs
them again and compares. Regenerate only for a change that is meant to move
results, and say so in the commit.
"""
from __future__ import annotations

import hashlib
import json
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "data" / "golden" / "results.json"
BACKENDS = ("python", "c")


def diagram_files() -> list[Path]:
    """Every runnable shipped diagram (subsystem files are embedded, not run)."""
    files = sorted((ROOT / "diagrams").glob("*.yaml")) + sorted((ROOT / "diagrams" / "paper").glob("*.yaml"))
    files += sorted((ROOT / "examples").rglob("*.yaml"))
    return files


def _copy_with_fmu(path: Path, folder: Path) -> Path:
    """The FMU diagram beside a freshly built AUVDiving.fmu (its ../build/ path)."""
    from blocks.auv.plant_fmu import build_fmu as build_plant_fmu
    (folder / "build").mkdir(exist_ok=True)
    build_plant_fmu(folder / "build")
    (folder / "d").mkdir(exist_ok=True)
    target = folder / "d" / path.name
    shutil.copy(path, target)
    return target


def fingerprint(path: Path, backend: str, folder: Path) -> dict:
    from blocks.core.load.loader import load
    from blocks.app.runner import simulator_for
    overrides = [f"simulation.backend={backend}"]
    file = _copy_with_fmu(path, folder) if "fmu" in path.stem else path
    df = load(file, overrides)
    result = simulator_for(df).run(seed=int(df.simulation["seed"]))
    out = {"t": hashlib.sha256(result.t.tobytes()).hexdigest()}
    for name in result.names:
        values = result[name]
        out[name] = [hashlib.sha256(values.tobytes()).hexdigest(), repr(float(values[-1]))]
    return out


def compute() -> dict:
    table = {}
    with tempfile.TemporaryDirectory() as tmp:
        for path in diagram_files():
            key = str(path.relative_to(ROOT))
            table[key] = {b: fingerprint(path, b, Path(tmp)) for b in BACKENDS}
    return table


if __name__ == "__main__":
    if sys.argv[1:] != ["write"]:
        sys.exit("usage: python tests/golden_results.py write")
    GOLDEN.write_text(json.dumps(compute(), indent=1, sort_keys=True) + "\n")
    print(f"wrote {GOLDEN}")

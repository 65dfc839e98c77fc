"""What starting divesim costs: heavy libraries are imported only when used."""
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
HEAVY = ("matplotlib", "control", "scipy", "fmpy", "dask", "jsonschema", "skfuzzy")


def _imported_after(code: str) -> list[str]:
    probe = (f"import sys\n{code}\nimport json\n"
             f"print(json.dumps(sorted({{m.split('.')[0] for m in sys.modules}})))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         cwd=REPO, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
                         check=True).stdout
    return [m for m in json.loads(out.splitlines()[-1]) if m in HEAVY]


def test_import_blocks_imports_no_heavy_library():
    assert _imported_after("import blocks") == []


def test_the_cli_and_its_commands_import_no_heavy_library():
    assert _imported_after("import blocks.cli as c; c._extra_commands()") == []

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


def test_divesim_profile_prints_the_phase_split(cli, tmp_path, monkeypatch, repo):
    monkeypatch.setenv("DIVESIM_PROFILE", "1")
    for _ in range(2):  # a second in-process command starts its own split
        code, out, err = cli("run", repo / "tests" / "data" / "small.yaml", "--out",
                             tmp_path / "o", "--no-progress")
        assert code == 0 and "ran small" in out
        line = [x for x in err.splitlines() if x.startswith("divesim-profile: ")]
        assert len(line) == 1
        split = json.loads(line[0].split(": ", 1)[1])
        phases = ("import", "parse", "compile", "checks", "simulate", "write")
        assert set(split) == set(phases) | {"total"}
        assert all(v >= 0 for v in split.values())
        assert sum(split[p] for p in phases) <= split["total"] + 1e-5
    assert split["import"] == 0.0
    monkeypatch.delenv("DIVESIM_PROFILE")
    assert "divesim-profile" not in cli("run", repo / "tests" / "data" / "small.yaml", "--out",
                                        tmp_path / "o", "--no-progress")[2]

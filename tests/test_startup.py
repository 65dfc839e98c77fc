"""What starting divesim costs: heavy libraries are imported only when used."""
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
HEAVY = ("matplotlib", "control", "scipy", "fmpy", "dask", "jsonschema", "skfuzzy",
         "pyarrow", "pandas")


def _imported_after(code: str) -> list[str]:
    probe = (f"import sys\n{code}\nimport json\n"
             f"print(json.dumps(sorted({{m.split('.')[0] for m in sys.modules}})))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         cwd=REPO, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"},
                         check=True).stdout
    return [m for m in json.loads(out.splitlines()[-1]) if m in HEAVY]


def _last_line(probe: str) -> str:
    """The last line ``python -c PROBE`` prints in a new process."""
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=REPO,
                         env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"}, check=True)
    return out.stdout.splitlines()[-1]


def test_import_blocks_imports_no_heavy_library():
    assert _imported_after("import blocks") == []


def test_import_blocks_leaves_what_only_a_run_needs():
    probe = ("import sys, blocks\nprint(sorted(m for m in ('blocks.core.compile.python_loop', "
             "'blocks.core.compile.python_passes', 'blocks.core.run.log_buffers', 'blocks.core.load.user_blocks', 'fmu.block', "
             "'blocks.app', 'difflib') if m in sys.modules))")
    assert _last_line(probe) == "[]"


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


def _fresh(*argv, cwd=REPO) -> subprocess.CompletedProcess:
    """``python -m blocks ARGV`` in a new process (the commands as a user starts them)."""
    return subprocess.run([sys.executable, "-m", "blocks", *map(str, argv)], capture_output=True,
                          text=True, cwd=cwd, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin",
                                                   "DIVESIM_CACHE": "0"})


def test_run_and_check_start_without_the_command_modules(tmp_path):
    probe = ("import sys, blocks.cli as c\n"
             "c.main(['check', 'tests/data/small.yaml'])\n"
             "print(sorted(m for m in c.COMMAND_MODULES if m in sys.modules))")
    assert _last_line(probe) == "[]"
    # ... and still validate a sweep: section (a library check, not divesim sweep's)
    noisy = (REPO / "tests" / "data" / "noisy_dive.yaml").read_text()
    bad = tmp_path / "sw.yaml"
    bad.write_text(noisy + "sweep:\n  params:\n    k.kk: '0.2:0.6:3'\n")
    for cmd in ("check", "run"):
        proc = _fresh(cmd, bad, *(["--out", tmp_path / "o"] if cmd == "run" else []))
        assert proc.returncode == 2, proc.stderr
        assert f"{bad}:" in proc.stderr and "did you mean 'k'" in proc.stderr
        assert "Traceback" not in proc.stderr
    # the help still lists every command
    assert all(f"  {name} " in _fresh("--help").stdout for name in ("run", "sweep", "tune", "draw"))


def test_the_fmu_block_type_is_registered_by_name_and_imported_on_first_use():
    probe = ("import sys, blocks, blocks.core.load.loader\nfrom blocks.core.model.block import REGISTRY\n"
             "seen = ['fmu.block' in sys.modules, 'fmu' in REGISTRY, 'fmu.block' in sys.modules]\n"
             "seen.append(REGISTRY.get('fmu').__module__)\n"
             "print(seen, 'fmu' in sorted(REGISTRY), REGISTRY.get('nope'))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=REPO,
                         env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"}, check=True)
    assert out.stdout.split("\n")[-2] == "[False, True, False, 'fmu.block'] True None"
    proc = _fresh("blocks", "fmu")
    assert proc.returncode == 0 and proc.stdout.startswith("fmu: "), proc.stderr


def test_the_library_type_tables_name_exactly_what_their_modules_register():
    """blocks.std and blocks.auv register their block types by name (TYPES): importing
    every module of the two packages registers those types, from those modules, and
    no other; a plain ``import blocks`` imports none of the block modules."""
    probe = ("import sys, json, pkgutil, importlib, blocks\n"
             "from blocks import std, auv\n"
             "from blocks.core.model.block import REGISTRY\n"
             "before = sorted(m for m in sys.modules if m.startswith('blocks.') and m.split('.')[-1] in "
             "('dynamic', 'math', 'reference', 'sources', 'controllers', 'observer'))\n"
             "out = {}\n"
             "for pkg in (std, auv):\n"
             "    for info in pkgutil.iter_modules(pkg.__path__):\n"
             "        importlib.import_module(f'{pkg.__name__}.{info.name}')\n"
             "    table = {f'{pkg.__name__}.{m}': sorted(v) for m, v in pkg.TYPES.items()}\n"
             "    found = {}\n"
             "    for name, cls in dict.items(REGISTRY):\n"
             "        if cls.__module__.startswith(pkg.__name__ + '.'):\n"
             "            found.setdefault(cls.__module__, []).append(name)\n"
             "    out[pkg.__name__] = [table, {m: sorted(v) for m, v in found.items()}]\n"
             "print(json.dumps([before, out, REGISTRY._lazy]))")
    proc = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=REPO,
                          env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"}, check=True)
    before, out, lazy = json.loads(proc.stdout.splitlines()[-1])
    assert before == []
    for table, found in out.values():
        assert table == found
    assert set(lazy) <= {"fmu"}  # every std and auv name was resolved by importing its module

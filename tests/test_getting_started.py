"""docs/getting-started.md works as written: its files are written and its commands run,
in order, in an empty folder (so the guide and this test cannot drift apart)."""
from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
GUIDE = REPO / "docs" / "getting-started.md"


def steps(text: str) -> list[tuple[str, str]]:
    """The guide's code blocks, in order: ("file", name and text) or ("bash", a command)."""
    out = []
    for lang, body in re.findall(r"^```(\w+)\n(.*?)^```", text, re.S | re.M):
        if lang == "yaml":
            first = body.splitlines()[0]
            assert first.startswith("# ") and first.endswith(".yaml"), first
            out.append(("file", body))
        elif lang == "bash":
            out += [("bash", line) for line in body.splitlines() if line.strip()]
        else:
            raise AssertionError(f"a {lang} block: the test runs only yaml and bash blocks")
    return out


def run(line: str, cwd: Path) -> tuple[Path, str]:
    """One line of a bash block: mkdir, cd and divesim commands joined by &&."""
    env = {**os.environ, "PYTHONPATH": str(REPO), "MPLBACKEND": "Agg"}
    out = ""
    for part in line.split("&&"):
        argv = shlex.split(part)
        if argv[0] == "mkdir":
            (cwd / argv[1]).mkdir()
        elif argv[0] == "cd":
            cwd = cwd / argv[1]
        else:
            assert argv[0] == "divesim", f"the guide runs only mkdir, cd and divesim: {part}"
            proc = subprocess.run([sys.executable, "-m", "blocks", *argv[1:]], cwd=cwd,
                                  env=env, capture_output=True, text=True, timeout=300)
            assert proc.returncode == 0, f"{part}\n{proc.stdout}\n{proc.stderr}"
            out += proc.stdout
    return cwd, out


def printed(out: str) -> dict[str, float]:
    """The metrics a ``divesim run`` printed (``  NAME = VALUE`` lines)."""
    return {m: float(v) for m, v in re.findall(r"^  (\w+) = (\S+)(?: \S+)?$", out, re.M)}


def test_the_getting_started_guide_runs_as_written(tmp_path):
    cwd, outputs = tmp_path, {}
    for kind, body in steps(GUIDE.read_text()):
        if kind == "file":
            (cwd / body.splitlines()[0][2:]).write_text(body)
        else:
            cwd, outputs[body] = run(body, cwd)
    assert cwd == tmp_path / "dc-motor"
    commands = list(outputs)
    assert [c.split()[1] for c in commands[1:]] == [
        "check", "run", "linearize", "optimize", "run", "linearize", "fmu", "run"]
    # what the guide says the reader will see
    check, first = outputs[commands[1]], outputs[commands[2]]
    assert "no warnings" in check
    assert re.search(r"phase margin (6[5-9]|7[0-5])\.\d deg", check)
    assert (cwd / "results" / "motor" / "motor.png").is_file()
    metrics = printed(first)
    assert 3 < metrics["overshoot"] < 8 and 0.8 < metrics["settling_time"] < 1.2
    assert (cwd / "bode.png").is_file()
    best = cwd / "results" / "motor_optimize" / "optimize_best.yaml"
    assert best.is_file()
    tuned = json.loads((cwd / "results" / "motor" / "motor.json").read_text())["metrics"]
    assert tuned == pytest.approx(printed(outputs[commands[5]]), rel=1e-5)
    assert tuned["overshoot"] < 1 and tuned["ise"] < metrics["ise"]
    margin = float(re.search(r"phase margin ([\d.]+) deg", outputs[commands[6]]).group(1))
    assert 75 < margin < 85
    assert (cwd / "build" / "motor.fmu").is_file()
    speed = re.search(r"final drive.motor_y = ([\d.]+)", outputs[commands[8]]).group(1)
    assert speed == re.search(r"final speed \(motor.y\) = ([\d.]+)", outputs[commands[5]]).group(1)


def test_the_readme_links_the_guide_first():
    readme = (REPO / "README.md").read_text()
    links = re.findall(r"\]\((docs/[\w.-]+\.md)\)", readme)
    assert links and links[0] == "docs/getting-started.md"

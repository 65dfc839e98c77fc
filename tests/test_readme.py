"""The README's Python example runs and does what it says."""
from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_python_api_example_runs_and_settles(capsys):
    code = re.search(r"## Python API\n.*?```python\n(.*?)```", README.read_text(), re.S).group(1)
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)
    res = namespace["res"]
    assert res.t[-1] == 30.0
    assert abs(res["plant.z"][-1] - 5.0) < 0.01 * 5.0
    assert capsys.readouterr().out.startswith("30.0 5.0")


def test_the_readme_commands_are_the_ci_commands():
    lines = README.read_text().splitlines()
    first = lines[lines.index("```bash") + 1: lines.index("```bash") + 4]
    assert first[0] == "python3 -m venv .venv && . .venv/bin/activate"
    assert first[1].startswith("pip install -e . && divesim run diagrams/")
    ci = (README.parent / ".ci" / "run").read_text().splitlines()
    assert first[0] in ci and first[2] in ci

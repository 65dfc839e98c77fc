"""Fault suite, property: mutated diagrams and command lines.

Whatever hypothesis throws at the command line, the exit code is 0, 1 or 2,
nothing escapes as a traceback, a failed command leaves no result JSON, and a
successful run leaves a set that ``divesim verify`` accepts.
"""
from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from blocks.cli import main

REPO = Path(__file__).resolve().parents[1]
SMALL = (REPO / "tests" / "data" / "small.yaml").read_text()
LINES = SMALL.splitlines()
HOSTILE = [".nan", ".inf", "-.inf", "1e400", "-1e400", "1e308", "-1e308", "0", "-1", "1e-320",
           "abc", "[]", "{}", "null", "true", "[1, [2, [3]]]", "'" + "x" * 300 + "'", "&a [*a]",
           "!!python/object:os.system ls", "pi/0", "2**5000", "0x10", "-0.0", "1e13",
           "[1.0, -3000.0]", "[1.0, 1.0]", "0.5", "2.0", "euler"]
KEYS = ["k.k", "sat.lower", "sat.upper", "g.num", "g.den", "n.std", "n.period", "ref.final",
        "simulation.t_end", "simulation.dt", "simulation.seed", "simulation.log_every",
        "simulation.solver", "nosuch.k", "k", "k.nosuch", "simulation"]


@st.composite
def mutated(draw) -> str:
    lines = list(LINES)
    for _ in range(draw(st.integers(0, 3))):
        i = draw(st.integers(0, len(lines) - 1))
        kind = draw(st.sampled_from(["value", "delete", "duplicate", "truncate", "garble"]))
        if kind == "value" and ":" in lines[i]:
            head = lines[i].rsplit(":", 1)[0]
            lines[i] = f"{head}: {draw(st.sampled_from(HOSTILE))}" + \
                ("}" if lines[i].rstrip().endswith("}") else "")
        elif kind == "delete":
            del lines[i]
        elif kind == "duplicate":
            lines.insert(i, lines[i])
        elif kind == "truncate":
            lines[i] = lines[i][: draw(st.integers(0, len(lines[i])))]
        else:
            j = draw(st.integers(0, max(0, len(lines[i]) - 1)))
            lines[i] = lines[i][:j] + draw(st.sampled_from(list("{}[]:,&*!|>'\"#-\t"))) + \
                lines[i][j:]
        if not lines:
            break
    return "\n".join(lines) + "\n"


@st.composite
def command_line(draw) -> list[str]:
    cmd = draw(st.sampled_from(["run", "run", "run", "check", "linearize", "verify", "blocks"]))
    args = [cmd]
    if cmd in ("run", "check", "linearize"):
        args.append("{diagram}")
    elif cmd == "verify":
        args.append(draw(st.sampled_from(["{out}", "{diagram}", "{tmp}"])))
    elif draw(st.booleans()):
        args.append(draw(st.sampled_from(["gain", "nosuch", ""])))
    for _ in range(draw(st.integers(0, 3))):
        opt = draw(st.sampled_from(["--set", "--set", "--strict", "--plot", "--bogus",
                                    "--out", "--block", "--at"]))
        if opt == "--set":
            args += ["--set", f"{draw(st.sampled_from(KEYS))}={draw(st.sampled_from(HOSTILE))}"]
        elif opt == "--out":
            args += ["--out", draw(st.sampled_from(["{out}", "{diagram}", "{out}/deeper"]))]
        elif opt == "--block":
            args += ["--block", draw(st.sampled_from(["g", "k", "nosuch"]))]
        elif opt == "--at":
            args += ["--at", f"x={draw(st.sampled_from(HOSTILE))}"]
        else:
            args.append(opt)
    if cmd == "run" and "--out" not in args:
        args += ["--out", "{out}"]
    return args + (["--no-progress"] if cmd == "run" else [])


COUNT = {"examples": 0, "codes": {}}


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
@given(text=mutated(), argv=command_line())
@example(text=SMALL, argv=["run", "{diagram}", "--set", "g.den=[1.0, -3000.0]", "--out", "{out}",
                           "--no-progress"])  # a blow-up: exit 1, no JSON
@example(text=SMALL, argv=["run", "{diagram}", "--out", "{out}", "--plot", "--no-progress"])
def test_any_diagram_any_command_line(capsys, text, argv):
    tmp = Path(tempfile.mkdtemp(prefix="divesim-prop-"))
    try:
        diagram = tmp / "d" / "small.yaml"
        diagram.parent.mkdir()
        diagram.write_text(text)
        out = tmp / "out"
        full = [a.replace("{diagram}", str(diagram)).replace("{out}", str(out))
                .replace("{tmp}", str(tmp)) for a in argv]
        try:
            code = main(full)
        except SystemExit as exc:  # argparse: usage errors exit 2
            code = exc.code
        captured = capsys.readouterr()
        COUNT["examples"] += 1
        COUNT["codes"][code] = COUNT["codes"].get(code, 0) + 1
        assert code in (0, 1, 2), (full, captured.err)
        assert "Traceback" not in captured.err + captured.out, (full, captured.err)
        if code != 0 and out.exists():
            assert not list(out.rglob("*.json")), (full, captured.err)
        if code == 0 and argv[0] == "run":  # argparse takes the last --out
            last = len(argv) - 1 - argv[::-1].index("--out")
            assert main(["verify", full[last + 1]]) == 0, full
            capsys.readouterr()
        assert not [p for p in tmp.rglob(".*") if p.name.startswith((".out.", ".deeper."))]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def test_report_the_property_trials():
    """Runs after the property test (file order): how many examples, which exit codes."""
    print(f"property test: {COUNT['examples']} examples, exit codes {COUNT['codes']}")
    assert COUNT["examples"] == 0 or len(COUNT["codes"]) >= 2

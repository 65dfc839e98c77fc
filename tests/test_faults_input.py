"""Fault suite, input sizes: deep YAML, long feedthrough chains, huge diagrams, closed pipes."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from blocks.core.model.diagram import Diagram
from blocks.core.load.loader import MAX_BLOCKS, MAX_DEPTH
from blocks.core.load.subsystems import MAX_NESTING
from blocks.std.math import Gain
from blocks.std.sources import Constant

REPO = Path(__file__).resolve().parents[1]


def chain_yaml(n: int) -> str:
    lines = ["name: chain", "blocks:", "  c: {type: constant, value: 1.0}"]
    lines += [f"  g{i}: {{type: gain, k: 1.0}}" for i in range(n)]
    lines += ["wires:", "  - c.y -> g0.u"] + [f"  - g{i}.y -> g{i + 1}.u" for i in range(n - 1)]
    return "\n".join(lines + ["simulation: {t_end: 0.01, dt: 0.01}"]) + "\n"


@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 1000, 100_000])
@pytest.mark.parametrize("style", ["flow", "block", "mixed"])
def test_deep_yaml_is_refused_before_composing(cli, tmp_path, depth, style):
    if style == "flow":
        text = "blocks: " + "[" * depth + "]" * depth + "\n"
    elif style == "block":
        depth = min(depth, 1000)  # indentation grows with the square of the depth
        text = "".join("  " * i + f"k{i}:\n" for i in range(depth)) + "  " * depth + "x: 1\n"
    else:
        text = "blocks:\n  a: " + "{b: [" * (depth // 2) + "1" + "]}" * (depth // 2) + "\n"
    f = tmp_path / "deep.yaml"
    f.write_text(text)
    code, _, err = cli("check", f)
    assert code == 2 and "Traceback" not in err and "RecursionError" not in err
    assert f"{f}:" in err and f"nested more than {MAX_DEPTH} levels deep" in err


def test_a_long_feedthrough_chain_sorts_without_recursion():
    """5000 gains in a chain (the recursive sort failed at about 1000)."""
    d = Diagram("chain")
    d.add(Constant("c", value=1.0))
    prev = "c.y"
    for i in range(5000):
        d.add(Gain(f"g{i}", k=1.0))
        d.connect(prev, f"g{i}.u")
        prev = f"g{i}.y"
    sched = d.compile()
    names = [sched.blocks[b].name for b in sched.order]
    assert names == ["c"] + [f"g{i}" for i in range(5000)]


def test_an_algebraic_loop_in_a_long_chain_is_still_named():
    d = Diagram("loop")
    for i in range(3000):
        d.add(Gain(f"g{i}", k=1.0))
    for i in range(3000):
        d.connect(f"g{i}.y", f"g{(i + 1) % 3000}.u")
    with pytest.raises(Exception, match="algebraic loop: g"):
        d.compile()


def test_a_chain_of_1000_loads_and_runs(cli, tmp_path):
    f = tmp_path / "chain.yaml"
    f.write_text(chain_yaml(1000))
    code, out, err = cli("run", f, "--out", tmp_path / "o", "--no-progress")
    assert code == 0, err


@pytest.mark.parametrize("n", [MAX_BLOCKS + 1, 100_000])
def test_a_huge_diagram_is_refused_for_its_size_not_for_aliases(cli, tmp_path, n):
    f = tmp_path / "huge.yaml"
    f.write_text(chain_yaml(n))
    code, _, err = cli("check", f)
    assert code == 2 and "Traceback" not in err
    assert "alias" not in err
    assert f"at most {MAX_BLOCKS} blocks" in err or f"takes at most {MAX_BLOCKS}" in err


def test_an_alias_bomb_still_blames_the_aliases(cli, tmp_path):
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [*a{i-1}, *a{i-1}, *a{i-1}, *a{i-1}, *a{i-1}, *a{i-1}, *a{i-1}, "
              f"*a{i-1}, *a{i-1}, *a{i-1}]" for i in range(1, 9)]
    f = tmp_path / "bomb.yaml"
    f.write_text("\n".join(lines) + "\nblocks: {}\nwires: []\n")
    code, _, err = cli("check", f)
    assert code == 2 and "aliases" in err and "Traceback" not in err


def test_a_closed_pipe_is_not_a_traceback():
    """`divesim blocks | head -1`: the reader goes away after one line."""
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen([sys.executable, "-m", "blocks", "blocks"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=env)
    first = proc.stdout.readline()
    proc.stdout.close()  # what head does after its line
    err = proc.stderr.read().decode()
    code = proc.wait(60)
    assert first and "Traceback" not in err and "BrokenPipeError" not in err, err
    assert code in (0, 141)


# ---------------------------------------------------------------- subsystems from user input
SUB = """\
inports: [u]
outports: {{y: {inner}.y}}
blocks:
  {inner}: {{type: {kind}{file}}}
wires:
  - in.u -> {inner}.u
"""
TOP = """\
imports: [{imports}]
blocks:
  src: {{type: step}}
  a: {{type: subsystem, file: {file}}}
wires:
  - src.y -> a.u
simulation: {{t_end: 0.1, dt: 0.01}}
"""


def fresh(*args, cwd):
    """``python -m blocks ARGS`` in a new process (its own recursion limit and stack)."""
    env = dict(os.environ, PYTHONPATH=str(REPO), DIVESIM_ALLOW_IMPORTS="1")
    return subprocess.run([sys.executable, "-m", "blocks", *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=120)


def _nest(folder, depth: int) -> None:
    """top.yaml holding s1.yaml holding ... s{depth}.yaml, whose block is a gain."""
    (folder / "top.yaml").write_text(TOP.format(imports="", file="s1.yaml"))
    for i in range(1, depth):
        (folder / f"s{i}.yaml").write_text(SUB.format(inner="s", kind="subsystem",
                                                      file=f", file: s{i + 1}.yaml"))
    (folder / f"s{depth}.yaml").write_text(SUB.format(inner="g", kind="gain", file=""))


@pytest.mark.parametrize("depth", [MAX_NESTING + 1, 500])
def test_subsystems_nested_too_deep_are_refused_at_the_limit(tmp_path, depth):
    """500 levels ended in a RecursionError and 3,000 lines of traceback."""
    _nest(tmp_path, depth)
    r = fresh("check", "top.yaml", cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert r.stderr.startswith(f"error: s{MAX_NESTING}.yaml:4:30: subsystem 's': subsystems "
                               f"nested more than {MAX_NESTING} deep"), r.stderr
    assert r.stderr.strip().count("\n") == 0


def test_subsystems_nested_to_the_limit_load(tmp_path):
    _nest(tmp_path, MAX_NESTING)
    r = fresh("check", "top.yaml", cwd=tmp_path)
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("what", ["file", "imports"])
def test_a_symlink_loop_is_a_clear_error(tmp_path, what):
    """``Path.resolve`` raised ``RuntimeError: Symlink loop``, a traceback."""
    link = "loop.yaml" if what == "file" else "loop.py"
    os.symlink(link, tmp_path / link)
    (tmp_path / "s.yaml").write_text(SUB.format(inner="g", kind="gain", file=""))
    (tmp_path / "top.yaml").write_text(TOP.format(
        imports=link if what == "imports" else "", file=link if what == "file" else "s.yaml"))
    r = fresh("run", "top.yaml", "--out", "out", cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    line = 4 if what == "file" else 1
    assert r.stderr.startswith(f"error: top.yaml:{line}:"), r.stderr
    assert f"{link} is a symlink loop" in r.stderr and not (tmp_path / "out").exists()

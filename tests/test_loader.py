"""YAML diagram loading: every mistake is a UserError that points at file:line:col."""
from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from blocks.core.errors import UserError
from blocks.core.load.loader import load, parse_override

BASE = (Path(__file__).parent / "data" / "small.yaml").read_text()
LINE = {key: i + 1 for i, text in enumerate(BASE.splitlines())
        for key in [text.split(":")[0].strip(" -")]}  # "k" -> 5, "simulation" -> 18, ...


def mutate(old: str, new: str) -> str:
    assert BASE.count(old) == 1, old
    return BASE.replace(old, new)


# (id, text, expected line(s), substrings of the message)
CASES = [
    ("syntax", mutate("k: {type: gain, k: 2.0}", "k: {type: gain, k: 2.0"), (5, 6),
     ["YAML syntax error"]),
    ("unknown-type", mutate("type: gain", "type: gian"), 5, ["'gian'", "did you mean 'gain'"]),
    ("unknown-param", mutate("k: 2.0}", "kk: 2.0}"), 5, ["'kk'", "did you mean 'k'"]),
    ("unknown-port", mutate("k.y -> sat.u", "k.y -> sat.uu"), 14, ["'uu'", "did you mean 'u'"]),
    ("unknown-block", mutate("k.y -> sat.u", "kay.y -> sat.u"), 14, ["'kay'", "did you mean 'k'"]),
    ("string-for-float", mutate("k: 2.0}", "k: hello}"), 5, ["'k'", "hello"]),
    ("bad-expression", mutate("k: 2.0}", 'k: "pi/"}'), 5, ["'k'", "pi/"]),
    # (a gain's k may be a list now: one gain per element of a vector)
    ("list-for-float", mutate("final: 1.0}", "final: [1, 2]}"), 3, ["must be a number"]),
    ("bool-for-float", mutate("k: 2.0}", "k: true}"), 5, ["must be a number"]),
    ("nan", mutate("k: 2.0}", "k: .nan}"), 5, ["NaN"]),
    ("saturation-order", mutate("lower: -1, upper: 1", "lower: 1, upper: -1"), 6,
     ["lower", "upper"]),
    ("noise-std", mutate("std: 0.1", "std: -0.1"), 8, ["std", ">= 0"]),
    ("noise-period", mutate("period: 0.1", "period: 0"), 8, ["period", "> 0"]),
    ("signs", mutate('signs: "++"', 'signs: "+*"'), 9, ["signs"]),
    ("unknown-top-key", BASE + "wire: []\n", 19, ["'wire'", "did you mean 'wires'"]),
    ("unknown-sim-key", mutate("dt: 0.01", "dtt: 0.01"), 18, ["'dtt'", "did you mean 'dt'"]),
    ("bad-solver", mutate("solver: rk4", "solver: rk5"), 18, ["rk5"]),
    ("bad-dt", mutate("dt: 0.01", "dt: 1/0"), 18, ["dt"]),
    ("negative-dt", mutate("dt: 0.01", "dt: -0.01"), 18, ["dt"]),
    ("duplicate-param", mutate('signs: "+-"}', 'signs: "+-", signs: "++"}'), 4,
     ["'signs' appears twice"]),
    ("duplicate-top-key", BASE + "simulation: {t_end: 2}\n", 19, ["'simulation' appears twice"]),
    ("duplicate-block", mutate("  s: {", "  k: {type: gain}\n  s: {"), 9, ["'k' appears twice"]),
    ("unwired", mutate("  - n.y -> s.u2\n", ""), 9, ["'s.u2'", "not connected"]),
    ("wired-twice", mutate("  - s.y -> g.u\n", "  - s.y -> g.u\n  - ref.y -> g.u\n"), 18,
     ["'g.u'", "two wires"]),
    ("algebraic-loop", mutate("type: transfer_fcn, num: [1.0], den: [1.0, 1.0]", "type: gain"),
     range(11, 18), ["algebraic loop", "err", "k", "sat", "g"]),
    ("wire-syntax", mutate("k.y -> sat.u", "k.y => sat.u"), 14, ["BLOCK.PORT"]),
    ("block-name", mutate("  s: {", "  2s: {"), 9, ["identifier"]),
    ("python-tag", mutate("k: 2.0}", "k: !!python/name:os.system x}"), 5, ["not allowed"]),
    ("huge-number", mutate("k: 2.0}", 'k: "10**400"}'), 5, ["'k'"]),
    ("complex-number", mutate("k: 2.0}", 'k: "(-8)**(1/3)"}'), 5, ["'k'"]),
    ("bad-type-value", mutate("type: gain", "type: 5"), 5, ["type"]),
    ("block-not-mapping", mutate("k: {type: gain, k: 2.0}", "k: gain"), 5, ["blocks.k"]),
]


def load_text(tmp_path: Path, text: str, name="d.yaml", overrides=None):
    path = tmp_path / name
    path.write_text(text)
    return load(path, overrides), path


@pytest.mark.parametrize("text,lines,words", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_diagram_is_a_user_error_at_file_line(tmp_path, text, lines, words):
    with pytest.raises(UserError) as info:
        load_text(tmp_path, text)
    msg = str(info.value)
    m = re.match(rf"{re.escape(str(tmp_path / 'd.yaml'))}:(\d+):(\d+): ", msg)
    assert m, msg
    lines = (lines,) if isinstance(lines, int) else tuple(lines)
    assert int(m.group(1)) in lines, msg
    for w in words:
        assert w in msg, msg


def test_base_diagram_loads(tmp_path):
    df, path = load_text(tmp_path, BASE)
    assert sorted(df.diagram.blocks) == ["err", "g", "k", "n", "ref", "s", "sat"]
    assert df.simulation == {"t_end": 1.0, "dt": 0.01, "solver": "rk4", "log_every": 1,
                             "seed": 0}
    assert LINE["k"] == 5 and LINE["simulation"] == 18


def test_missing_and_empty_files(tmp_path):
    with pytest.raises(UserError, match="no such diagram file"):
        load(tmp_path / "nope.yaml")
    with pytest.raises(UserError, match="empty"):
        load_text(tmp_path, "")
    with pytest.raises(UserError, match="mapping"):
        load_text(tmp_path, "- a\n- b\n")
    with pytest.raises(UserError, match="cannot read"):
        load(tmp_path)


def test_overrides_apply(tmp_path):
    df, _ = load_text(tmp_path, BASE, overrides=["k.k=pi/2", "simulation.dt=0.005"])
    assert df.diagram.blocks["k"].k == pytest.approx(1.5707963267948966)
    assert df.simulation["dt"] == 0.005
    assert parse_override("plant.u0=1.8") == (["plant", "u0"], 1.8)


@pytest.mark.parametrize("override,words", [
    ("k", ["--set 'k'", "BLOCK.PARAM=VALUE"]),
    ("=3", ["BLOCK.PARAM=VALUE"]),
    ("kay.k=3", ["no block named 'kay'", "did you mean 'k'"]),
    ("k.kk=3", ["'kk'", "did you mean 'k'"]),
    ("k.k=abc", ["abc"]),
    ("simulation.dtt=1", ["'dtt'"]),
    ("k.k.x=3", ["k.k.x"]),            # k.k is a number, not a mapping
    ("simulation.dt.x=3", ["dt"]),
])
def test_bad_override_is_a_user_error(tmp_path, override, words):
    with pytest.raises(UserError) as info:
        load_text(tmp_path, BASE, overrides=[override])
    for w in words:
        assert w in str(info.value)


@pytest.mark.parametrize("text", [
    "blocks: &a\n  x: *a\nwires: []\n",                    # a recursive alias
    BASE.replace("  k: {type: gain, k: 2.0}", "  k: {type: gain, 1: 2.0}"),   # an int key
    BASE.replace("  k: {type: gain, k: 2.0}", "  k: {type: gain, null: 2.0}"),
    BASE.replace("  k: {type: gain, k: 2.0}", "  k: {type: gain, !k: 2.0}"),  # a tagged key
    BASE + "3: x\n",
], ids=["recursive-alias", "int-key", "null-key", "tagged-key", "int-top-key"])
def test_odd_yaml_is_a_user_error(tmp_path, text):
    with pytest.raises(UserError):
        load_text(tmp_path, text)


@pytest.mark.parametrize("tagged", ["!!python/tuple [1.0]", "!custom [1.0]", "!!set {1.0: null}"])
def test_tags_on_collections_are_rejected_like_tags_on_scalars(tmp_path, tagged):
    """A tag is never honoured; it must not be silently dropped either."""
    text = mutate("num: [1.0]", f"num: {tagged}")
    with pytest.raises(UserError, match="not allowed"):
        load_text(tmp_path, text)


# ---------------------------------------------------------------- fuzzing
DIAGRAM = (Path(__file__).resolve().parents[1] / "diagrams" / "pid_dive_5m.yaml").read_text()
PUNCTUATION = list(":{}[],-#'\"!&*|>%@` \t\n.0123456789abxyz_=+")


@st.composite
def mutated(draw):
    text = DIAGRAM
    for _ in range(draw(st.integers(1, 3))):
        if draw(st.booleans()):
            lines = text.splitlines(keepends=True)
            del lines[draw(st.integers(0, len(lines) - 1))]
            text = "".join(lines)
        else:
            i = draw(st.integers(0, len(text) - 1))
            text = text[:i] + draw(st.sampled_from(PUNCTUATION)) + text[i + 1:]
    return text


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=mutated())
def test_loader_raises_only_user_errors_on_mutated_diagrams(tmp_path, text):
    path = tmp_path / "fuzz.yaml"
    path.write_text(text)
    try:
        load(path)
    except UserError as exc:
        assert str(path) in str(exc)

"""The safe arithmetic evaluator for parameter values (blocks/core/model/arithmetic.py)."""
from __future__ import annotations

import math
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from blocks.core.model.arithmetic import MAX_LENGTH, ExpressionError, evaluate

numbers = st.one_of(st.integers(0, 1000),
                    st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False))


def render(tree) -> str:
    if isinstance(tree, tuple):
        op, a, b = tree
        return f"({render(a)} {op} {render(b)})"
    return repr(tree)


def python_value(tree):
    """Python's own arithmetic on the tree (the reference)."""
    if isinstance(tree, tuple):
        op, a, b = tree
        x, y = python_value(a), python_value(b)
        return {"+": x + y, "-": x - y, "*": x * y}[op] if op != "/" else x / y
    return tree


trees = st.recursive(numbers, lambda sub: st.tuples(st.sampled_from("+-*/"), sub, sub),
                     max_leaves=8)


@settings(max_examples=200, deadline=None)
@given(trees)
def test_matches_python_arithmetic(tree):
    text = render(tree)
    try:
        expected = python_value(tree)
    except ZeroDivisionError:
        with pytest.raises(ExpressionError):
            evaluate(text)
        return
    if len(text) > MAX_LENGTH:
        with pytest.raises(ExpressionError):
            evaluate(text)
        return
    got = evaluate(text)
    assert isinstance(got, float)
    if math.isnan(expected):
        assert math.isnan(got)
    else:
        assert got == float(expected), text
    # also the same text without the outer parentheses and with unary minus
    assert evaluate(f"-{text}") == -got or math.isnan(got)


@pytest.mark.parametrize("text,value", [
    ("pi/6", math.pi / 6), ("-25*deg", -25 * math.pi / 180), ("2**10", 1024.0),
    ("sqrt(2)", math.sqrt(2)), ("7 % 3", 1.0), ("+3", 3.0), ("1e-3", 1e-3),
    ("abs(-2)", 2.0), ("radians(180)", math.pi), (" 4 ", 4.0), ("--1", 1.0),
    ("asin(1)", math.pi / 2), ("sin(-asin(0.2*pi/1.5))", -0.2 * math.pi / 1.5), ("acos(-1)", math.pi),
    ("atan(1)", math.pi / 4),
])
def test_known_values(text, value):
    assert evaluate(text) == pytest.approx(value, rel=1e-15)


REJECTED = [
    "x", "os", "__import__('os')", "().__class__", "(1).real", "pi.real", "open('f')",
    "lambda: 1", "[1, 2]", "(1, 2)", "{1: 2}", "'a'", "True", "None", "1 if 1 else 2",
    "sin(1, 2)", "sin(x=1)", "sin", "sqrt(-1)", "asin(2)", "acos(-1.5)", "log(0)", "exp(1000)", "1/0", "5 % 0",
    "0 ** -1", "2 ** 5000", "1 < 2", "1 and 2", "not 1", "~1", "1 << 2", "1 // 2",
    "f'{1}'", "x := 1", "import os", "eval('1')", "getattr(1, 'real')", "[x for x in ()]",
    "1; 2", "", "   ", "pi/", "1e", "9" * (MAX_LENGTH + 1),
    "10**400", "(-8)**(1/3)", "((9**999)**999)**999",
]


@pytest.mark.parametrize("text", REJECTED)
def test_rejects_everything_but_arithmetic(text):
    start = time.perf_counter()
    with pytest.raises(ExpressionError):
        evaluate(text)
    assert time.perf_counter() - start < 1.0  # no arithmetic bombs


@given(st.text(max_size=40))
@settings(max_examples=200, deadline=None)
def test_any_text_is_a_float_or_an_expression_error(text):
    try:
        assert isinstance(evaluate(text), float)
    except ExpressionError:
        pass

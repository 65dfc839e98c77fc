"""Inlining block expressions by splicing text gives the same expression as
rewriting the syntax tree (ast + unparse, the reference kept for multi-line text)."""
import ast

from hypothesis import given, settings, strategies as st

from blocks.core.model import expressions
from blocks.core.model.block import REGISTRY

NAMES = ("u", "x", "k", "lower", "upper", "t", "sin", "clip", "a_b")
REPLACEMENTS = ("u[0]", "x[12]", "t", "tk", "F_sin", "P_3", "-1.5", "1e-05", "2.0", "True",
                "(a + b)", "s1 * 2")


class _Block:
    name = "b"


def _reference(expr, mapping):
    tree = expressions._Rename(mapping).visit(ast.parse(expr, mode="eval").body)
    return "(" + ast.unparse(tree) + ")"


def _spliced(expr, mapping):
    assert expressions._template(expr)[1] is not None
    return expressions.inline(_Block(), expr, mapping, {})


def _same(a, b):
    return ast.dump(ast.parse(a, mode="eval")) == ast.dump(ast.parse(b, mode="eval"))


# compound parts are parenthesised (valid syntax); the precedence at stake is that of
# the replacements (a literal -1.5 for k in k ** 2 must stay (-1.5) ** 2)
leaf = st.sampled_from(NAMES) | st.sampled_from(("1", "2.5", "0.5e3"))


def _combine(children):
    binop = st.tuples(children, st.sampled_from(("+", "-", "*", "/", "**", "<", ">=", "and")),
                      children).map(lambda p: f"({p[0]} {p[1]} {p[2]})")
    unary = children.map(lambda c: f"(-{c})")
    call = st.tuples(st.sampled_from(("sin", "clip", "abs")), st.lists(children, min_size=1,
                     max_size=3)).map(lambda p: f"{p[0]}({', '.join(p[1])})")
    paren = children.map(lambda c: f"({c})")
    cond = st.tuples(children, children, children).map(lambda p: f"({p[0]} if {p[1]} else {p[2]})")
    attr = children.map(lambda c: f"({c}).real")
    return binop | unary | call | paren | cond | attr


expression = st.recursive(leaf, _combine, max_leaves=8)


@settings(max_examples=150, deadline=None)
@given(expression, st.lists(st.sampled_from(REPLACEMENTS), min_size=len(NAMES),
                            max_size=len(NAMES)))
def test_splicing_matches_the_tree_rewrite(expr, reps):
    mapping = dict(zip(NAMES, reps))
    mapping.update({n: f"F_{n}" for n in ("abs", "clip", "sin")})
    assert _same(_spliced(expr, mapping), _reference(expr, mapping))


def test_every_shipped_expression_block_inlines_the_same():
    checked = 0
    for cls in REGISTRY.values():
        try:
            blk = cls("b")
        except Exception:  # a block that needs parameters (an FMU path...)
            continue
        for kind in ("output_expr", "derivative_expr"):
            for expr in (getattr(blk, kind) or {}).values():
                names, _ = expressions._template(expr)
                sig = {n: f"u[{i}]" for i, n in enumerate(p.name for p in blk.inputs)}
                sig.update({n: f"x[{i}]" for i, n in enumerate(blk.continuous.names)})
                sig.update({"t": "t", "tk": "tk"})
                values = {}
                got = expressions.inline(blk, expr, sig, values)
                mapping = {}
                ref_values = {}
                for n in names:
                    mapping[n] = sig.get(n) or (f"F_{n}" if n in expressions.FUNCTIONS else
                                                expressions._value_name(blk, n, ref_values))
                assert _same(got, _reference(expr, mapping)), (cls.type_name, expr)
                checked += 1
    assert checked > 10


def test_multiline_and_commented_expressions_take_the_tree_path():
    blk = _Block()
    assert expressions._template("(u +\n 1)")[1] is None
    assert expressions._template("u + 1  # one more")[1] is None
    assert _same(expressions.inline(blk, "(u +\n 1)", {"u": "x[0]"}, {}), "x[0] + 1")

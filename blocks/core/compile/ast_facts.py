"""What the passes ask of a node of the generated loop: the names it reads, the functions
it calls (None if it is not pure) and the names it assigns, memoised by node."""
from __future__ import annotations

import ast

__all__ = ["assigned", "reads", "facts", "is_pure", "forget", "clear"]


def assigned(stmts) -> set[str]:
    """Every name ``stmts`` assign (loop targets included), however deep."""
    out = set()
    for stmt in stmts:
        if isinstance(stmt, ast.Assign) and all(isinstance(t, ast.Name) for t in stmt.targets):
            out.update(t.id for t in stmt.targets)  # the common case, without a walk
        else:
            out |= facts(stmt)[2]
    return out


def reads(node) -> set[str]:
    """The names ``node`` reads."""
    return facts(node)[0]


#: the expression fields of the nodes the generated loop is made of
_FIELDS = {ast.BinOp: ("left", "right"), ast.UnaryOp: ("operand",),
           ast.Compare: ("left", "comparators"), ast.IfExp: ("test", "body", "orelse"),
           ast.Tuple: ("elts",), ast.Call: ("func", "args"), ast.BoolOp: ("values",),
           ast.Assign: ("targets", "value"), ast.Expr: ("value",), ast.Return: ("value",),
           ast.If: ("test", "body", "orelse"), ast.For: ("target", "iter", "body")}
#: nodes that are pure when their parts are (calls: when the function is)
_PURE_FIELDS = {ast.BinOp, ast.UnaryOp, ast.Compare, ast.IfExp, ast.Tuple, ast.BoolOp}
_FACTS: dict = {}


def facts(node) -> tuple[frozenset, frozenset | None, frozenset]:
    """(names read, functions called or None if something else is not pure, names
    assigned), memoised by node (a node is not changed once the passes have built
    it, except by the forwarding of :mod:`.dead_stores`, which forgets what it changes
    with :func:`forget`)."""
    got = _FACTS.get(id(node))
    if got is not None and got[0] is node:
        return got[1]
    names, calls, stores = set(), set(), set()
    stack = [node]
    while stack:  # ast.walk, but only through the fields that hold expressions
        n = stack.pop()
        kind = type(n)
        if kind is ast.Name:
            (names if isinstance(n.ctx, ast.Load) else stores).add(n.id)
            continue
        if kind is ast.Constant:
            continue
        if kind is ast.Call:
            if isinstance(n.func, ast.Name) and not n.keywords and calls is not None:
                calls.add(n.func.id)
            else:
                calls = None
        elif kind not in _PURE_FIELDS:
            calls = None
        fields = _FIELDS.get(kind)
        if fields is None:
            stack.extend(ast.iter_child_nodes(n))
            continue
        for f in fields:
            v = getattr(n, f)
            if isinstance(v, list):
                stack.extend(v)
            elif v is not None:
                stack.append(v)
    found = (frozenset(names), None if calls is None else frozenset(calls), frozenset(stores))
    _FACTS[id(node)] = (node, found)
    return found


def is_pure(node, pure: set[str]) -> bool:
    """True if ``node`` calls only the functions named in ``pure``."""
    calls = facts(node)[1]
    return calls is not None and calls <= pure


def forget(node) -> None:
    """Forget the facts of ``node`` and of every node in it (it is being changed)."""
    for n in ast.walk(node):
        _FACTS.pop(id(n), None)


def clear() -> None:
    """Forget every node's facts (a rewrite is done)."""
    _FACTS.clear()

"""Dead-store elimination and forwarding over a generated loop function's body.

An assignment of a pure expression whose value nothing reads later is dropped (an
output no block reads and nothing logs), and a pure value read once by a later
statement is moved into it (one store and load less). See :mod:`.python_passes`.
"""
from __future__ import annotations

import ast

from .ast_facts import assigned, forget, is_pure, reads

__all__ = ["without_dead_stores", "MAX_DEPTH"]


def without_dead_stores(stmts, live: set[str], pure: set[str],
                        after_loop: set[str] | None = None, forward: bool = False):
    """``stmts`` without assignments of pure values nothing reads; and what is live before.

    ``live`` is what is read after ``stmts``, ``after_loop`` what is read after the
    enclosing loop (where a ``break`` goes). With ``forward``, a value read once
    is also moved into the statement that reads it (:func:`_forward`).
    """
    out, afters = [], []
    live = set(live)
    for stmt in reversed(stmts):
        # what _forward asks: which names this statement reads are read after it
        after = (live & reads(stmt) if forward and isinstance(stmt, _SIMPLE) else None)
        if isinstance(stmt, ast.Assign):
            targets = assigned([stmt])
            if is_pure(stmt.value, pure):
                if not targets & live:
                    continue
                if len(stmt.targets) > 1 and all(isinstance(t, ast.Name) for t in stmt.targets):
                    stmt = ast.Assign(targets=[t for t in stmt.targets if t.id in live],
                                      value=stmt.value)
            live -= targets
            live |= reads(stmt.value)
        elif isinstance(stmt, ast.If):
            body, lb = without_dead_stores(stmt.body, live, pure, after_loop, forward)
            orelse, lo = without_dead_stores(stmt.orelse, live, pure, after_loop, forward)
            if not body and not orelse and is_pure(stmt.test, pure):
                continue
            stmt = ast.If(test=stmt.test, body=body or [ast.Pass()], orelse=orelse)
            live = lb | lo | reads(stmt.test)
        elif isinstance(stmt, ast.For):
            target = assigned([stmt.target])
            inside = set()
            while True:  # what the body reads before writing, round the loop
                body, lin = without_dead_stores(stmt.body, live | inside, pure, live)
                lin -= target
                if lin <= inside:
                    break
                inside |= lin
            if forward:
                body, _ = without_dead_stores(stmt.body, live | inside, pure, live, forward)
            stmt = ast.For(target=stmt.target, iter=stmt.iter, body=body or [ast.Pass()],
                           orelse=[])
            live = live | inside | reads(stmt.iter)
        elif isinstance(stmt, ast.Return):
            live = reads(stmt) if stmt.value is not None else set()
        elif isinstance(stmt, ast.Break):
            live = set(after_loop or ())
        elif isinstance(stmt, ast.Pass):
            continue
        else:
            live |= reads(stmt)
        out.append(stmt)
        afters.append(after)
    out.reverse()
    afters.reverse()
    return (_forward(out, afters, pure) if forward else out), live


_SIMPLE = (ast.Assign, ast.Expr, ast.Return)


def _forward(stmts, afters, pure: set[str]) -> list:
    """``stmts`` with each pure ``v = e`` that one later statement reads once, and
    nothing after it, moved into that read (one store and load less).

    Only pure assignments of other names may stand between them, and none of them
    may change a name ``e`` reads; ``afters[i]`` is what of the names ``stmts[i]`` reads
    is live after it.
    """
    stmts = list(stmts)
    gone = set()
    for i, stmt in enumerate(stmts):
        if not (isinstance(stmt, ast.Assign) and len(stmt.targets) == 1
                and isinstance(stmt.targets[0], ast.Name) and is_pure(stmt.value, pure)
                and _depth(stmt.value) <= MAX_DEPTH):
            continue
        v, operands = stmt.targets[0].id, reads(stmt.value)
        for j in range(i + 1, len(stmts)):
            if j in gone:
                continue
            other = stmts[j]
            uses = v in reads(other) and sum(
                1 for n in ast.walk(other)
                if isinstance(n, ast.Name) and n.id == v and isinstance(n.ctx, ast.Load))
            if uses or v in assigned([other]):
                if (uses == 1 and isinstance(other, _SIMPLE)
                        and (v not in afters[j] or v in assigned([other]))):
                    forget(other)  # changed in place: what was known of it is not
                    stmts[j] = _Substitute(v, stmt.value).visit(other)
                    gone.add(i)
                break
            if not (isinstance(other, ast.Assign) and is_pure(other.value, pure)
                    and not assigned([other]) & operands):
                break
    return [s for i, s in enumerate(stmts) if i not in gone]


#: Deepest expression moved by :func:`_forward` (a chain of gains must not become one
#: expression nested thousands deep, too deep for the compiler).
MAX_DEPTH = 8


def _depth(node) -> int:
    children = [c for c in ast.iter_child_nodes(node) if isinstance(c, ast.expr)]
    return 1 + max((_depth(c) for c in children), default=0)


class _Substitute(ast.NodeTransformer):
    def __init__(self, name: str, value: ast.expr):
        self.name, self.value = name, value

    def visit_Name(self, node):
        if node.id == self.name and isinstance(node.ctx, ast.Load):
            return self.value
        return node

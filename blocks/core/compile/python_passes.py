"""Optimisation passes over a generated loop function (its Python AST).

The single-run loop of :mod:`blocks.core.compile.python_loop` is written plainly: every
block's outputs at every stage, one assignment per signal. These passes
rewrite it without changing a value:

* **value numbering** (:class:`~blocks.core.compile.value_numbering.ValueNumbering`)
  follows straight-line code and gives equal values one number: a copy
  (``s7 = x0``) makes ``s7`` another name of ``x0``'s value, a constant is
  propagated and folded with Python's own arithmetic, an expression computed
  again while its value is still held by a variable is read from it (a source
  that depends on the major step's time is computed once per step, one on the
  stage time once per stage time), and a subexpression computed more than once
  (``sin(theta)``) goes into a temporary ``<target>__<n>`` before its first use;
* functions given as **inline** (``clip``, ``where``, ``minimum``, ``maximum``,
  ``sign``, ``bipolar_sigmoid``) become conditional expressions with the
  semantics of :mod:`blocks.core.model.ops`, which saves a Python call each;
* **dead-store elimination** (:func:`~blocks.core.compile.dead_stores.without_dead_stores`)
  drops assignments of pure expressions whose value nothing reads later (an
  output that no block reads and nothing logs), and moves a value read once
  into the statement that reads it.

Pure means built from names, numbers, arithmetic, comparisons and the calls
named in ``pure``; every other call (a block method, ``append``) is kept
where it is, with its arguments rewritten. A pure expression whose value is
not used is not computed, so an error it would raise (``sqrt`` of a
negative number) does not happen either.

The C generator (:mod:`blocks.core.compile.c_loop`) needs none of this: its trace
graph is hash-consed and constant-folded, and only what a statement needs
is emitted, which gives it the same sharing, folding and dead-code removal.
"""
from __future__ import annotations

import ast

from . import ast_facts
from .dead_stores import without_dead_stores
from .value_numbering import ValueNumbering

__all__ = ["optimize"]


def optimize(source: str, function: str, pure: set[str], inline: dict[str, str] | None = None,
             fold: dict | None = None) -> str:
    """``source`` with the body of the (nested) function ``function`` optimised.

    ``pure`` names the functions without side effects. ``inline`` maps some names
    (pure too) to the :mod:`blocks.core.model.ops` function of plain floats they are
    (``{"F_clip": "clip"}``): clip, where, minimum, maximum and sign are written as
    conditional expressions, bipolar_sigmoid as tanh (if ``inline`` names it). Give
    it only for a single run: on arrays (numpy's functions) nothing may be inlined.
    ``fold`` maps pure names to callables that compute them on constants.
    """
    inline = inline or {}
    fold = fold or {}
    tree = ast.parse(source)
    fn = next(n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name == function)
    body, _ = without_dead_stores(fn.body, set(), pure)
    counting = ValueNumbering(pure, inline, fold)
    counting.block(body)
    body = ValueNumbering(pure, inline, fold, counting.reused).block(body)
    body, _ = without_dead_stores(body, set(), pure, forward=True)
    ast_facts.clear()
    fn.body = body or [ast.Pass()]
    return ast.unparse(ast.fix_missing_locations(tree)) + "\n"

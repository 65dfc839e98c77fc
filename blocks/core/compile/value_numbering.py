"""Value numbering over a generated loop function's body (its Python AST).

It follows straight-line code and gives equal values one number: a copy
(``s7 = x0``) makes ``s7`` another name of ``x0``'s value, a constant is
propagated and folded with Python's own arithmetic, an expression computed
again while its value is still held by a variable is read from it, and a
subexpression computed more than once goes into a temporary
``<target>__<n>`` (:func:`blocks.core.compile.loop_names.temporary`) before its
first use. Functions given as *inline* become conditional expressions with the
semantics of :mod:`blocks.core.model.ops`. See :mod:`.python_passes`.
"""
from __future__ import annotations

import ast
import copy
import math
import operator

from . import loop_names
from .ast_facts import assigned

__all__ = ["number_literal", "ValueNumbering"]

_BIN = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
        ast.Div: operator.truediv, ast.Pow: operator.pow, ast.Mod: operator.mod,
        ast.FloorDiv: operator.floordiv}
_UN = {ast.USub: operator.neg, ast.UAdd: operator.pos, ast.Not: operator.not_}
_CMP = {ast.Lt: operator.lt, ast.LtE: operator.le, ast.Gt: operator.gt, ast.GtE: operator.ge,
        ast.Eq: operator.eq, ast.NotEq: operator.ne}
#: inline forms: ops function name -> (arity, leading arguments that must be atoms, builder)
_INLINE = {
    # _clip(x, lo, hi): lo if x < lo else (hi if x > hi else x)
    "clip": (3, 3, lambda x, lo, hi: _ifexp(_cmp(x, ast.Lt(), lo), lo,
                                         _ifexp(_cmp(x, ast.Gt(), hi), hi, x))),
    # _where(c, a, b): a if c else b
    "where": (3, 0, lambda c, a, b: _ifexp(c, a, b)),
    # builtin min(a, b) keeps a unless b < a; max(a, b) unless b > a
    "minimum": (2, 2, lambda a, b: _ifexp(_cmp(b, ast.Lt(), a), b, a)),
    "maximum": (2, 2, lambda a, b: _ifexp(_cmp(b, ast.Gt(), a), b, a)),
    # _sign(x): 1.0 if x > 0 else (-1.0 if x < 0 else x)
    "sign": (1, 1, lambda x: _ifexp(_cmp(x, ast.Gt(), ast.Constant(0)), ast.Constant(1.0),
                                 _ifexp(_cmp(x, ast.Lt(), ast.Constant(0)), _const(-1.0), x))),
}


def _ifexp(test, a, b):
    return ast.IfExp(test=test, body=a, orelse=b)


def _cmp(a, op, b):
    return ast.Compare(left=a, ops=[op], comparators=[b])


def _const(value) -> ast.expr:
    """A literal for ``value`` (a negative number as a unary minus, so precedence holds)."""
    if isinstance(value, float) and math.copysign(1.0, value) < 0:
        return ast.UnaryOp(op=ast.USub(), operand=ast.Constant(-value))
    if isinstance(value, int) and not isinstance(value, bool) and value < 0:
        return ast.UnaryOp(op=ast.USub(), operand=ast.Constant(-value))
    return ast.Constant(value)


def _foldable(value) -> bool:
    return (isinstance(value, (bool, int)) and abs(value) < 2 ** 53
            or isinstance(value, float) and math.isfinite(value))


def number_literal(node):
    """``(value,)`` if ``node`` is a number literal (``-1.5`` included), else None."""
    if isinstance(node, ast.Constant) and _foldable(node.value):
        return (node.value,)
    if (isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub)
            and isinstance(node.operand, ast.Constant) and _foldable(node.operand.value)
            and not isinstance(node.operand.value, bool)):
        return (-node.operand.value,)
    return None


def _const_key(value):
    return ("const", type(value).__name__, value.hex() if isinstance(value, float) else value)


class ValueNumbering:
    """One value-numbering walk over a function body.

    The first walk (``reused`` None) only finds the subexpressions whose value is
    needed again after it is first computed; the second emits the rewritten
    statements, with a temporary for each of those. Both walks number values
    identically.
    """

    def __init__(self, pure: set[str], inline: dict[str, str], fold: dict, reused=None):
        self.pure, self.inline, self.fold = pure, inline, fold
        self.tanh = next((n for n, f in inline.items() if f == "tanh"), None)
        self.emitting = reused is not None
        self.reused = reused if self.emitting else set()  # sites whose value is reused
        self.sites = 0
        self.keys: dict = {}        # structural key -> value number
        self.consts: dict = {}      # value number -> Python number
        self.var: dict = {}         # name -> value number it holds
        self.homes: dict = {}       # value number -> names holding it (a dict: oldest first)
        self.seen: dict = {}        # counting walk: value number -> site that computed it
        self.journal: list = []     # inside a branch: changes to undo after it
        self.memo: dict = {}
        self.depth = 0              # branches entered
        self.n = 0
        self.temps = 0
        self.out: list = []
        self.owner = "c"            # target of the statement being rewritten (names temps)

    # -- value numbers -------------------------------------------------
    def _new(self) -> int:
        self.n += 1
        return self.n

    def _number(self, key) -> int:
        vn = self.keys.get(key)
        if vn is None:
            vn = self.keys[key] = self._new()
            if key[0] == "const":
                self.consts[vn] = key[3]
        return vn

    def _const_vn(self, value) -> int:
        key = _const_key(value)
        return self._number(key + (value,))

    def _bind(self, name: str, vn: int | None) -> None:
        """``name`` holds ``vn`` from here on (None: nothing it is known to hold)."""
        old = self.var.get(name)
        if self.depth:
            self.journal.append((name, old))
        if old is not None:
            self.homes[old].pop(name, None)
        if vn is None:
            self.var.pop(name, None)
            return
        self.var[name] = vn
        self.homes.setdefault(vn, {})[name] = None

    def _forget(self, names) -> None:
        """``names`` hold values unknown from here on (assigned in a branch or a loop)."""
        for name in names:
            self._bind(name, self._new())

    def _name_vn(self, name: str) -> int:
        vn = self.var.get(name)
        if vn is None:  # a value from before the function's code (an argument, a closure)
            vn = self._number(("leaf", name))
            self._bind(name, vn)
        return vn

    def vn(self, node):
        """The value number of a pure expression, or None (an impure or unknown one)."""
        key = id(node)
        if key in self.memo:
            return self.memo[key]
        vn = self.memo[key] = self._vn(node)
        return vn

    def _vn(self, node):
        lit = number_literal(node)
        if lit is not None:
            return self._const_vn(lit[0])
        if isinstance(node, ast.Name):
            return self._name_vn(node.id)
        if isinstance(node, ast.BinOp) and type(node.op) in _BIN:
            args = (self.vn(node.left), self.vn(node.right))
            return self._op(("bin", type(node.op).__name__), args, _BIN[type(node.op)])
        if isinstance(node, ast.UnaryOp) and type(node.op) in _UN:
            return self._op(("un", type(node.op).__name__), (self.vn(node.operand),),
                            _UN[type(node.op)])
        if (isinstance(node, ast.Compare) and len(node.ops) == 1
                and type(node.ops[0]) in _CMP):
            args = (self.vn(node.left), self.vn(node.comparators[0]))
            return self._op(("cmp", type(node.ops[0]).__name__), args, _CMP[type(node.ops[0])])
        if isinstance(node, ast.IfExp):
            return self._select(self.vn(node.test), self.vn(node.body), self.vn(node.orelse))
        if isinstance(node, ast.Tuple) and isinstance(node.ctx, ast.Load):
            args = tuple(self.vn(e) for e in node.elts)
            return None if None in args else self._number(("tuple",) + args)
        if self._pure_call(node):
            name = node.func.id
            args = tuple(self.vn(a) for a in node.args)
            if self.inline.get(name) == "where":
                return self._select(*args)
            return self._op(("call", name), args, self.fold.get(name))
        return None

    def _op(self, head, args, fn):
        if None in args:
            return None
        if fn is not None and all(a in self.consts for a in args):
            try:
                value = fn(*(self.consts[a] for a in args))
            except (ArithmeticError, ValueError, TypeError):
                value = None
            if value is not None and _foldable(value):
                return self._const_vn(value)
        return self._number(head + args)

    def _select(self, c, a, b):
        if None in (c, a, b):
            return None
        if c in self.consts:
            return a if self.consts[c] else b
        return self._number(("select", c, a, b))

    def _pure_call(self, node) -> bool:
        return (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in self.pure and not node.keywords
                and not any(isinstance(a, ast.Starred) for a in node.args))

    # -- rewriting -----------------------------------------------------
    def expr(self, node, top: bool = False):
        """``node`` rewritten: held values read from their variable, repeats shared.

        Each first evaluation of a subexpression is a *site* (numbered alike in
        both walks); the counting walk notes the sites whose value is needed
        again, and the emitting walk puts those into a temporary.
        """
        vn = self.vn(node)
        site = None
        if vn is not None:
            if vn in self.consts:
                return _const(self.consts[vn])
            homes = self.homes.get(vn)
            if homes:
                return ast.Name(id=next(iter(homes)), ctx=ast.Load())
            if not self.emitting and vn in self.seen:
                self.reused.add(self.seen[vn])
                return node
            if not top:
                self.sites += 1
                site = self.sites
                if not self.emitting:
                    self.seen[vn] = site
                    if self.depth:
                        self.journal.append((None, vn))
        new = self._rebuild(node, vn)
        if (site in self.reused and self.emitting
                and not isinstance(new, (ast.Name, ast.Constant))):
            return self._temp(new, vn)
        return new

    def _temp(self, value, vn=None) -> ast.Name:
        self.temps += 1
        name = loop_names.temporary(self.owner, self.temps)
        self.out.append(ast.Assign(targets=[ast.Name(id=name, ctx=ast.Store())], value=value))
        if vn is not None:  # (no new value numbers here: both walks must number alike)
            self._bind(name, vn)
        return ast.Name(id=name, ctx=ast.Load())

    def _unbind(self, names) -> None:
        for name in names:
            self._bind(name, None)

    def _atom(self, node):
        new = self.expr(node)
        if isinstance(new, ast.Name) or number_literal(new) is not None:
            return new
        if not self.emitting:
            return new
        return self._temp(new, self.vn(node))

    def _rebuild(self, node, vn):
        if isinstance(node, ast.Name) or number_literal(node) is not None:
            return node
        if isinstance(node, ast.BinOp):
            return ast.BinOp(left=self.expr(node.left), op=node.op, right=self.expr(node.right))
        if isinstance(node, ast.UnaryOp):
            return ast.UnaryOp(op=node.op, operand=self.expr(node.operand))
        if isinstance(node, ast.Compare) and vn is not None:
            return _cmp(self.expr(node.left), node.ops[0], self.expr(node.comparators[0]))
        if isinstance(node, ast.IfExp) and vn is not None:
            test = self.vn(node.test)
            if test in self.consts:
                return self.expr(node.body if self.consts[test] else node.orelse)
            return _ifexp(self.expr(node.test), self.expr(node.body), self.expr(node.orelse))
        if isinstance(node, ast.Tuple) and isinstance(node.ctx, ast.Load):
            return ast.Tuple(elts=[self.expr(e) for e in node.elts], ctx=ast.Load())
        if isinstance(node, ast.Call) and self._pure_call(node) and vn is not None:
            kind = self.inline.get(node.func.id)
            if kind == "where":
                c = self.vn(node.args[0])
                if c in self.consts:
                    return self.expr(node.args[1] if self.consts[c] else node.args[2])
            if kind in _INLINE and len(node.args) == _INLINE[kind][0]:
                _, n_atoms, build = _INLINE[kind]
                args = [self._atom(a) if i < n_atoms else self.expr(a)
                        for i, a in enumerate(node.args)]
                return build(*args)
            if kind == "bipolar_sigmoid" and len(node.args) == 1 and self.tanh:
                # _bipolar_sigmoid(x) is tanh(0.5 * x)
                half = ast.BinOp(left=ast.Constant(0.5), op=ast.Mult(), right=self.expr(node.args[0]))
                return ast.Call(func=ast.Name(id=self.tanh, ctx=ast.Load()), args=[half],
                                keywords=[])
            return ast.Call(func=node.func, args=[self.expr(a) for a in node.args], keywords=[])
        # anything else: kept as it is, its variables read where their values are held
        return _Reads(self).visit(node)

    # -- statements ----------------------------------------------------
    def block(self, stmts) -> list:
        saved, self.out = self.out, []
        for stmt in stmts:
            self.statement(stmt)
        out, self.out = self.out, saved
        return out

    def statement(self, stmt) -> None:
        self.memo = {}  # value numbers of this statement's nodes (the bindings change after it)
        if isinstance(stmt, ast.Assign):
            names = [t.id for t in stmt.targets if isinstance(t, ast.Name)]
            if len(names) == len(stmt.targets):
                self.owner = names[0]
                value = self.expr(stmt.value, top=True)
                vn = self.vn(stmt.value)
                if vn is None:
                    vn = self._new()
                keep = [n for n in names if self.var.get(n) != vn]
                for n in keep:  # (a name that holds vn keeps its place among its homes)
                    self._bind(n, vn)
                if keep:
                    self.out.append(ast.Assign(
                        targets=[ast.Name(id=n, ctx=ast.Store()) for n in keep], value=value))
                return
            self.owner = _first_name(stmt.targets[0])
            value = self.expr(stmt.value)
            self._forget(assigned([stmt]))
            self.out.append(ast.Assign(targets=stmt.targets, value=value))
        elif isinstance(stmt, ast.Expr):
            self.owner = "c"
            self.out.append(ast.Expr(value=self.expr(stmt.value)))
        elif isinstance(stmt, ast.Return):
            self.owner = "c"
            self.out.append(ast.Return(value=None if stmt.value is None
                                       else self.expr(stmt.value)))
        elif isinstance(stmt, ast.If):
            self.owner = "c"
            test = self.expr(stmt.test)
            body, orelse = self._branch(stmt.body), self._branch(stmt.orelse)
            self._forget(assigned(stmt.body + stmt.orelse))
            self.out.append(ast.If(test=test, body=body or [ast.Pass()], orelse=orelse))
        elif isinstance(stmt, ast.For) and isinstance(stmt.target, ast.Name) and not stmt.orelse:
            self.owner = "c"
            it = self.expr(stmt.iter)
            changed = assigned([stmt])
            self._forget(changed)
            body = self.block(stmt.body)
            self._unbind(assigned(body) - changed)  # temporaries: unset if the loop never ran
            self._forget(changed)
            self.out.append(ast.For(target=stmt.target, iter=it, body=body, orelse=[]))
        else:  # break, pass, anything else: kept, its assignments forgotten
            self._forget(assigned([stmt]))
            self.out.append(_Reads(self).visit(stmt))

    def _branch(self, stmts) -> list:
        """A branch's statements; what it computes is not known after it."""
        mark = len(self.journal)
        self.depth += 1
        out = self.block(stmts)
        self.depth -= 1
        undo = self.journal[mark:]
        del self.journal[mark:]
        saved, self.depth = self.depth, 0
        for name, old in reversed(undo):
            if name is None:
                del self.seen[old]
            else:
                self._bind(name, old)
        self.depth = saved
        return out


def _store_names(stmt):
    return [n for n in ast.walk(stmt) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store)]


def _first_name(target) -> str:
    names = _store_names(ast.Assign(targets=[target], value=ast.Constant(0)))
    return names[0].id if names else "c"


class _Reads(ast.NodeTransformer):
    """Variables read in an expression the numbering does not model, rewritten to the
    variable or literal that holds their value.

    The result is a copy: the statement given is left as it is, since the counting walk
    and the emitting walk must both read the same code, and the facts of its nodes
    (:func:`.ast_facts.facts`, memoised by node) must stay true.
    """

    def __init__(self, numbering: ValueNumbering):
        self.numbering = numbering

    def generic_visit(self, node):
        new = copy.copy(node)
        for field, value in ast.iter_fields(node):
            if isinstance(value, list):  # rewritten in place by generic_visit
                setattr(new, field, list(value))
        return super().generic_visit(new)

    def visit_Name(self, node):
        if isinstance(node.ctx, ast.Load):
            return self.numbering.expr(node)
        return node

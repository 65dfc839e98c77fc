"""Switching, comparison and logic blocks.

Logic signals are numbers: a block's 0/1 outputs are 0.0 and 1.0, and an input
reads as true when it is nonzero (NaN reads as true). Every block here is a
static map written as an expression, so it runs the same on both backends and
in batches.
"""
from __future__ import annotations

from ..core.errors import ParamError
from ..core.model.block import Block, Param, register

__all__ = ["Switch", "CompareToConstant", "RelationalOperator", "Logic"]

OPERATORS = ("==", "!=", "<", "<=", ">", ">=")


@register
class Switch(Block):
    """y = u1 if the control input u2 passes the criterion, else u3.

    ``criterion``: ``u2 >= threshold``, ``u2 > threshold`` or ``u2 != 0``
    (Simulink's three choices). A NaN control input passes only ``u2 != 0``.
    """
    type_name = "switch"
    ports_note = "inputs u1 (passed when true), u2 (control), u3 (passed when false); output y"
    params = {"criterion": Param("u2 >= threshold", "when u1 is passed", kind="str",
                                 choices=("u2 >= threshold", "u2 > threshold", "u2 != 0")),
              "threshold": Param(0.0, "threshold of the control input u2")}

    def setup(self):
        for name in ("u1", "u2", "u3"):
            self.declare_input(name)
        self.declare_output("y")
        self.output_expr = {"y": f"where({self.criterion}, u1, u3)"}
        self.declare_zero_crossings(("control",))  # events (variable step): the mode is
        # whether u2 passes, held between events

    def zero_crossings(self, t, x, u, mode):
        return (u[1] if self.criterion == "u2 != 0" else u[1] - self.threshold,)

    def mode_after(self, t, x, u, mode):
        c = u[1]
        return bool(c >= self.threshold if self.criterion == "u2 >= threshold" else
                    c > self.threshold if self.criterion == "u2 > threshold" else c != 0)

    def output_in_mode(self, t, x, u, mode):
        if mode is None:
            return self.output(t, x, u)
        return (u[0] if mode else u[2],)


@register
class CompareToConstant(Block):
    """y = 1 if ``u <operator> constant`` holds, else 0."""
    type_name = "compare_to_constant"
    params = {"operator": Param(">=", "relation", kind="str", choices=OPERATORS),
              "constant": Param(0.0, "value u is compared with")}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y")
        self.output_expr = {"y": f"where(u {self.operator} constant, 1.0, 0.0)"}
        self.declare_zero_crossings(("u - constant",))  # events (variable step)

    def zero_crossings(self, t, x, u, mode):
        return (u[0] - self.constant,)

    def mode_after(self, t, x, u, mode):
        return _holds(self.operator, u[0], self.constant)

    def output_in_mode(self, t, x, u, mode):
        if mode is None:
            return self.output(t, x, u)
        return (1.0 if mode else 0.0,)


@register
class RelationalOperator(Block):
    """y = 1 if ``u1 <operator> u2`` holds, else 0."""
    type_name = "relational_operator"
    params = {"operator": Param("<=", "relation", kind="str", choices=OPERATORS)}

    def setup(self):
        self.declare_input("u1")
        self.declare_input("u2")
        self.declare_output("y")
        self.output_expr = {"y": _RELATIONS.get(self.operator,
                                                f"where(u1 {self.operator} u2, 1.0, 0.0)")}


def _holds(op: str, a: float, b: float) -> bool:
    """``a op b`` for a comparison operator of :data:`OPERATORS`."""
    return {"==": a == b, "!=": a != b, "<": a < b, "<=": a <= b, ">": a > b,
            ">=": a >= b}[op]


# == and != of two signals through <= and >= (the same for every pair, NaN included):
# the C tracer compares two signal symbols by identity under == and !=
_RELATIONS = {"==": "where(u1 <= u2, where(u1 >= u2, 1.0, 0.0), 0.0)",
              "!=": "where(u1 <= u2, where(u1 >= u2, 0.0, 1.0), 1.0)"}


_GATES = ("and", "or", "not", "xor", "nand", "nor")


@register
class Logic(Block):
    """y = 1 or 0: the logic ``operator`` over n inputs, each true when nonzero.

    ``and``, ``or``, ``nand``, ``nor``; ``xor`` is true for an odd number of
    true inputs; ``not`` has one input.
    """
    type_name = "logic"
    ports_note = "inputs u1 ... un, one per n (one input u for not); output y"
    params = {"operator": Param("and", "logic operation", kind="str", choices=_GATES),
              "n": Param(None, "number of inputs (default 2; not takes 1)", kind="int", min=1)}

    def setup(self):
        op = self.operator
        n = self.n if self.n is not None else (1 if op == "not" else 2)
        if op == "not":
            if n != 1:
                raise ParamError(f"block '{self.name}': operator not takes one input, "
                                 f"got n = {n}", "n")
            self.declare_input("u")
            self.declare_output("y")
            self.output_expr = {"y": "where(u != 0.0, 0.0, 1.0)"}
            return
        if n < 2:
            raise ParamError(f"block '{self.name}': operator {op} needs n >= 2 inputs, "
                             f"got {n}", "n")
        names = [f"u{i + 1}" for i in range(n)]
        for name in names:
            self.declare_input(name)
        self.declare_output("y")
        self.output_expr = {"y": _gate(op, names)}


def _gate(op: str, names: list[str]) -> str:
    """The expression of a gate: nested ``where`` (no products, so tiny values stay true)."""
    if op in ("and", "nand"):
        hit, miss = ("1.0", "0.0") if op == "and" else ("0.0", "1.0")
        expr = hit
        for n in reversed(names):
            expr = f"where({n} != 0.0, {expr}, {miss})"
        return expr
    if op in ("or", "nor"):
        hit, miss = ("1.0", "0.0") if op == "or" else ("0.0", "1.0")
        expr = miss
        for n in reversed(names):
            expr = f"where({n} != 0.0, {hit}, {expr})"
        return expr
    count = " + ".join(f"where({n} != 0.0, 1.0, 0.0)" for n in names)
    return f"({count}) - 2.0 * floor(0.5 * ({count}))"  # xor: the count's parity

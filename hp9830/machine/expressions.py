"""Expressions compiled to Python closures over the machine state.

Every node becomes a zero-argument function returning a Decimal (or a str for string
values); names, operators and functions are resolved here, once, so running a program
does no dispatch on names.  Closures are built from the AST only: program text is never
handed to eval/exec.
"""
from __future__ import annotations

import operator
from decimal import Decimal
from typing import Callable

from ..language import ast
from .errors import BasicError
from ..numbers import ONE, PI, PLAIN_FUNCTIONS, ZERO
from ..numbers import arithmetic
from ..numbers.arithmetic import compare
from ..numbers.errors import Recoverable
from ..numbers import functions
from ..numbers.functions import whole_power
from ..numbers.logarithms import POWER_BY_PRODUCTS

from . import operations
from .storage import element_reader
from .state import MachineState

Num = Callable[[], Decimal]
Text = Callable[[], str]

#: the plug-in ROMs' numeric functions of one or two arguments, by name (OCT, ROT ...):
#: ``f(machine, x)`` or ``f(machine, x, y)`` -> Decimal (``hp9830.roms`` fills it)
ROM_FUNCTIONS: dict[str, Callable[..., Decimal]] = {}
#: compile functions for the ROMs' own expression nodes, by AST class (FC"NAME" ...)
ROM_EXPRESSIONS: dict[type, Callable[["ExpressionCompiler", object], Num]] = {}
#: ... for the string values of the String ROM (A$, A$[i,j]), by AST class
ROM_TEXTS: dict[type, Callable[["ExpressionCompiler", object], Text]] = {}
#: ... for conditions that are not numbers (the String ROM's A$<B$), by AST class
ROM_CONDITIONS: dict[type, Callable[["ExpressionCompiler", object], Callable[[], bool]]] = {}


class ExpressionCompiler:
    def __init__(self, machine: MachineState) -> None:
        self.m = machine
        #: the parameter of the DEF FN body being compiled: its name and the cell that
        #: holds the argument (``function_body``)
        self.parameter: tuple[str, list[Decimal]] | None = None

    # -- numeric --------------------------------------------------------------------
    def number(self, node) -> Num:
        method = getattr(self, "_" + type(node).__name__.lower(), None)
        if method is None:
            rom = ROM_EXPRESSIONS.get(type(node))
            if rom is None:
                raise BasicError(6)
            return rom(self, node)
        return method(node)

    def _num(self, node: ast.Num) -> Num:
        value = node.value
        return lambda: value

    def _pi(self, node: ast.Pi) -> Num:
        return lambda: PI

    def _paren(self, node: ast.Paren) -> Num:
        return self.number(node.inner)

    def function_body(self, param: str, body) -> tuple[list[Decimal], Num]:
        """A DEF FN body: its parameter reads the argument cell returned beside it, so only
        this body sees the argument; a function it calls sees the variable of that name
        (FNB(Y)=Y+FNA(Y) with FNA(X)=X*2+Y: FNA's Y is the program's Y)."""
        cell = [ZERO]
        outer, self.parameter = self.parameter, (param, cell)
        try:
            return cell, self.number(body)
        finally:
            self.parameter = outer

    def operand(self, node) -> operations.Operand:
        """An operator's operand: a simple variable (not a DEF FN parameter) or a constant
        as itself, anything else compiled to its closure."""
        while isinstance(node, ast.Paren):
            node = node.inner
        if isinstance(node, ast.Var) and (self.parameter is None or self.parameter[0] != node.name):
            return ("var", node.name)
        if isinstance(node, ast.Num):
            return ("const", node.value)
        return ("expr", self.number(node))

    def _var(self, node: ast.Var) -> Num:
        scalars, name = self.m.scalars, node.name
        if self.parameter is not None and self.parameter[0] == name:
            cell = self.parameter[1]
            return lambda: cell[0]
        return operations.reader(scalars, ("var", name))

    def _element(self, node: ast.Element) -> Num:
        array = self.m.array_getter(node.name, len(node.subscripts))
        return element_reader(array, [self.operand(s) for s in node.subscripts],
                              self.m.scalars, self.m.arrays, node.name)

    def _unary(self, node: ast.Unary) -> Num:
        operand = self.number(node.operand)
        if node.op == "-":
            neg = self.m.arith.neg
            return lambda: neg(operand())
        if node.op == "+":
            return operand
        return lambda: ONE if operand() == 0 else ZERO

    def _binary(self, node: ast.Binary) -> Num:
        a = self.m.arith
        op = node.op
        if op in OPERATIONS:
            return operations.operation(OPERATIONS[op], op == "-", self.operand(node.left),
                                        self.operand(node.right), self.m.scalars, a.recover)
        if op in RELATION_TESTS:
            holds = self.relation(node)
            return lambda: ONE if holds() else ZERO
        if op == "^":
            exponent = node.right.value if isinstance(node.right, ast.Num) else None
            if exponent is not None and exponent == exponent.to_integral_value() \
                    and 1 <= exponent <= POWER_BY_PRODUCTS:
                n = int(exponent)
                if n == 2:                      # A^2 is the one product A*A
                    return operations.square(self.operand(node.left), self.m.scalars, a.recover)
                return _whole_power(self.number(node.left), n, a.recover)
        left, right = self.number(node.left), self.number(node.right)
        if op == "^":
            power = a.power
            return lambda: power(left(), right())
        if op == "AND":
            return lambda: ONE if (left() != 0) & (right() != 0) else ZERO
        if op == "OR":
            return lambda: ONE if (left() != 0) | (right() != 0) else ZERO
        raise BasicError(6)

    def relation(self, node: ast.Binary) -> Callable[[], bool]:
        """A relation (=, #, <, >, <=, >=) as a test: the sign of the firmware's difference."""
        test = RELATION_TESTS[node.op]
        right_operand = self.operand(node.right)
        if right_operand[0] == "const" and not right_operand[1]:
            # against zero the firmware's difference is the left operand itself
            left = operations.reader(self.m.scalars, self.operand(node.left))
            return lambda: test(left(), ZERO)
        left, right = self.number(node.left), self.number(node.right)
        return lambda: test(compare(left(), right()), 0)

    def _call(self, node: ast.Call) -> Num:
        m = self.m
        a = self.m.arith
        plain = PLAIN_FUNCTIONS.get(node.func)
        if plain is not None and node.func not in ROM_FUNCTIONS:
            # no angle mode, no state: called directly
            return operations.function(plain, self.operand(node.arg), m.scalars, a.recover)
        if node.func in ROM_FUNCTIONS:
            rom = ROM_FUNCTIONS[node.func]
            arg = self.number(node.arg)
            return lambda: rom(m, arg())
        if node.func in ANGLE_FUNCTIONS:
            # in the angle mode of the moment (RAD, DEG or GRAD)
            g = ANGLE_FUNCTIONS[node.func]
            return operations.function(lambda x: g(x, a.angle), self.operand(node.arg),
                                       m.scalars, a.recover)
        if node.func != "RND":
            raise BasicError(6)
        rnd, arg = a.rnd, self.number(node.arg)
        return lambda: rnd(arg())

    def _call2(self, node: ast.Call2) -> Num:
        left, right = self.number(node.left), self.number(node.right)
        m, f = self.m, ROM_FUNCTIONS[node.func]
        return lambda: f(m, left(), right())

    def _res(self, node: ast.Res) -> Num:
        m = self.m
        return lambda: m.res

    def _fncall(self, node: ast.FnCall) -> Num:
        arg = self.number(node.arg)
        return lambda: self.m.call_fn(node.letter, arg())

    # -- strings ----------------------------------------------------------------------------
    def text(self, node) -> Text:
        if isinstance(node, ast.Str):
            value = node.text
            return lambda: value
        rom = ROM_TEXTS.get(type(node))
        if rom is None:
            raise BasicError(6)
        return rom(self, node)

    def condition(self, node) -> Callable[[], bool]:
        """A number or comparison as a test (IF): relations, AND, OR and NOT as Python
        truth values, both operands of AND and OR evaluated, the left one first."""
        while isinstance(node, ast.Paren):
            node = node.inner
        rom = ROM_CONDITIONS.get(type(node))
        if rom is not None:
            return rom(self, node)
        if isinstance(node, ast.Binary) and node.op in RELATION_TESTS:
            return self.relation(node)
        if isinstance(node, ast.Binary) and node.op in ("AND", "OR"):
            left, right = self.condition(node.left), self.condition(node.right)
            if node.op == "AND":
                return lambda: left() & right()
            return lambda: left() | right()
        if isinstance(node, ast.Unary) and node.op == "NOT":
            operand = self.condition(node.operand)
            return lambda: not operand()
        value = self.number(node)
        return lambda: value() != 0


#: the functions of the angle mode, as pure functions of the argument and the mode
ANGLE_FUNCTIONS = {"SIN": functions.sin, "COS": functions.cos, "TAN": functions.tan,
                   "ATN": functions.atn}

#: the operators, computed by the arithmetic unit's own functions (a difference is the
#: sum with the subtrahend's sign changed)
OPERATIONS = {"+": arithmetic.add, "-": arithmetic.add, "*": arithmetic.mul, "/": arithmetic.div}


def _whole_power(left: Num, n: int, recover) -> Num:
    """A↑n for a constant whole n the power forms by repeated products."""
    def power() -> Decimal:
        try:
            return whole_power(left(), n)
        except Recoverable as r:
            return recover(r.code, r.value)
    return power


#: how each relation reads the firmware's comparison c (the sign of the difference): test(c, 0)
RELATION_TESTS = {"=": operator.eq, "#": operator.ne, "<": operator.lt, ">": operator.gt,
                  "<=": operator.le, ">=": operator.ge}

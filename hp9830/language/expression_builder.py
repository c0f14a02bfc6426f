"""Parse tree -> AST for expressions: numbers, variables, operators, the mainframe's
functions, and the String ROM's string references and relations.

Mixed into ``StatementBuilder`` (lark callbacks, ``v_args(inline=True)``).
"""
from __future__ import annotations

from lark import Token, Transformer, v_args

from ..numbers.errors import BasicError
from . import ast
from .literals import number_literal


class NotAnArray(BasicError):
    """A subscript after a simple variable of a letter and a digit (``A1[2]``, ``A1(2)``):
    the machine reads the variable whole, and the bracket is what cannot follow it.
    ``position`` is the bracket's place in the statement's text."""

    def __init__(self, position: int | None) -> None:
        super().__init__(5)
        self.position = position


@v_args(inline=True)
class ExpressionBuilder(Transformer):
    """Builder methods for expressions."""

    def number(self, token):
        return number_literal(str(token))

    def simple_var(self, name):
        return ast.Var(str(name))

    def element(self, name, *subs):
        if len(str(name)) > 1:
            raise NotAnArray(getattr(name, "end_pos", None))
        return ast.Element(str(name), tuple(subs))

    def paren(self, inner):
        return ast.Paren(inner)

    def pi(self, _):
        return ast.Pi()

    def call(self, func, arg):
        return ast.Call(str(func), arg)

    def rnd(self, _, arg):
        return ast.Call("RND", arg)

    def fn_call(self, _, name, arg):
        if len(str(name)) == 2 and str(name)[1].isdigit():
            raise BasicError(7)     # Y=FNA0(3): FNA of the constant 0, then more
        if len(str(name)) != 1:
            raise BasicError(21)
        return ast.FnCall(str(name), arg)

    def det(self, _, name):
        return ast.Det(str(name))

    def len_call(self, _, ref):
        return ast.StrLen(ref)

    def pos_call(self, _, ref, pattern):
        return ast.StrPos(ref, string_value(pattern))

    def val_call(self, _, ref):
        return ast.StrVal(ref)

    def sign(self, op, operand):
        return ast.Unary(str(op), operand)

    def logical_not(self, _, operand):
        return ast.Unary("NOT", operand)

    def _chain(self, *parts):
        node = parts[0]
        for op, right in zip(parts[1::2], parts[2::2]):
            text = str(op)
            node = ast.Binary("#" if text == "<>" else ("^" if text == "\u2191" else text), node, right)
        return node

    or_expr = and_expr = rel_expr = add_expr = mul_expr = power = _chain

    def strref(self, name, start=None, end=None):
        return ast.StrRef(str(name), start, end)

    strtarget = strref

    def string_relation(self, left, op, right):
        text = str(op)
        return ast.StrRelation("#" if text == "<>" else text, left, string_value(right))


def string_value(node):
    """A STRING token as a string literal; any other node as it is."""
    if isinstance(node, Token) and node.type == "STRING":
        return ast.Str(str(node)[1:-1])
    return node

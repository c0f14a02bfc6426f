"""The 11274B String Variables ROM: string variables in expressions, assignments and
comparisons, substrings ``A$[i]`` / ``A$[i,j]``, and the functions LEN, POS and VAL.

The variables themselves live in the machine's memory (``machine/storage.StrVar``, sized
by ``DIM A$[n]``); this module compiles what a program does with them and registers
itself with the machine's compilers when it is imported.  A substring outside the
declared length is ERROR 42, a value longer than the variable ERROR 74.
"""
from __future__ import annotations

from decimal import Decimal
from typing import Callable

from ..language import ast
from ..machine.compiler import ROM_TARGETS, Compiler
from ..machine.errors import BasicError
from ..machine.expressions import (ROM_CONDITIONS, ROM_EXPRESSIONS, ROM_TEXTS, ExpressionCompiler,
                                   Num, Text)
from ..machine.storage import subscript
from ..numbers import ZERO, scan_number

#: the string relations: the machine compares character codes, left to right
RELATIONS: dict[str, Callable[[str, str], bool]] = {
    "=": lambda x, y: x == y, "#": lambda x, y: x != y, "<": lambda x, y: x < y,
    ">": lambda x, y: x > y, "<=": lambda x, y: x <= y, ">=": lambda x, y: x >= y,
}


#: VAL of a string that does not begin with a number (``E5``, ``PI``, blanks, the empty one)
NO_NUMBER = 76


def leading_number(text: str) -> Decimal:
    """VAL: the number at the start of a string, read as an INPUT answer is
    (``numbers.scan_number``: '542X' -> 542, ERROR 11, 12 or 13 for a malformed number);
    ERROR 76 if the string does not begin with one (firmware probe ``scanning/val_scan``)."""
    value = scan_number(text)
    if value is None:
        raise BasicError(NO_NUMBER)
    return value


def position(hay: str, pattern: str) -> Decimal:
    """POS: where pattern first starts in hay (1-based); 0 when it is not there or empty."""
    return Decimal(hay.find(pattern) + 1) if pattern else ZERO


# -- values -------------------------------------------------------------------------------
def _string_value(x: ExpressionCompiler, node: ast.StrRef) -> Text:
    var = x.m.string_var(node.name)
    if node.start is None:
        return lambda: var().text()
    start = x.number(node.start)
    if node.end is None:
        return lambda: var().substring(subscript(start()), None)
    end = x.number(node.end)
    return lambda: var().substring(subscript(start()), subscript(end()))


def _relation(x: ExpressionCompiler, node: ast.StrRelation) -> Callable[[], bool]:
    left, right = x.text(node.left), x.text(node.right)
    relation = RELATIONS[node.op]
    return lambda: relation(left(), right())


def _len(x: ExpressionCompiler, node: ast.StrLen) -> Num:
    text = x.text(node.var)
    return lambda: Decimal(len(text()))


def _pos(x: ExpressionCompiler, node: ast.StrPos) -> Num:
    hay, needle = x.text(node.var), x.text(node.pattern)
    return lambda: position(hay(), needle())


def _val(x: ExpressionCompiler, node: ast.StrVal) -> Num:
    text = x.text(node.var)
    return lambda: leading_number(text())


# -- assignment -----------------------------------------------------------------------------
def _target(compiler: Compiler, target: ast.StrRef) -> Callable[[str], None]:
    var = compiler.m.string_var(target.name)
    if target.start is None:
        return lambda value: var().assign(value)
    start = compiler.x.number(target.start)
    if target.end is None:
        return lambda value: var().assign(value, subscript(start()), None)
    end = compiler.x.number(target.end)
    return lambda value: var().assign(value, subscript(start()), subscript(end()))


ROM_TEXTS[ast.StrRef] = _string_value
ROM_CONDITIONS[ast.StrRelation] = _relation
ROM_EXPRESSIONS.update({ast.StrLen: _len, ast.StrPos: _pos, ast.StrVal: _val})
ROM_TARGETS[ast.StrRef] = _target

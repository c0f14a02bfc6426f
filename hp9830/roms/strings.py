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
from ..machine.compiler import ROM_TARGETS, TEXT_LET, Compiler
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


#: a string operand in two steps: its subscripts evaluated and checked (ERROR 42 for one
#: below 1), which gives the step that reads the characters (ERROR 72 there)
Staged = Callable[[], Text]


def _staged(x: ExpressionCompiler, node) -> Staged:
    """The String ROM works out the subscripts of every string operand of a comparison, a
    POS or an assignment before it reads any of them: ``IF A$[6,3]>C$[0,1]``,
    ``C$[0]=B$[5]`` and ``POS(B$[3,1],B$[0,1])`` are ERROR 42, the index below 1, not
    the 72 of the first operand (firmware probe tests/firmware/control/string_order);
    a PRINT list or LEN in an expression reads its operands one after the other."""
    if not isinstance(node, ast.StrRef) or node.start is None:
        text = x.text(node)
        return lambda: text
    var = x.m.string_var(node.name)
    start = x.number(node.start)
    end = x.number(node.end) if node.end is not None else None

    def subscripts() -> Text:
        s = subscript(start())
        e = subscript(end()) if end is not None else None
        if s < 1 or (e is not None and e < 1):
            raise BasicError(42)
        return lambda: var().substring(s, e)
    return subscripts


def _relation(x: ExpressionCompiler, node: ast.StrRelation) -> Callable[[], bool]:
    left, right = _staged(x, node.left), _staged(x, node.right)
    relation = RELATIONS[node.op]

    def compare() -> bool:
        read_left, read_right = left(), right()
        return relation(read_left(), read_right())
    return compare


def _len(x: ExpressionCompiler, node: ast.StrLen) -> Num:
    text = x.text(node.var)
    return lambda: Decimal(len(text()))


def _pos(x: ExpressionCompiler, node: ast.StrPos) -> Num:
    hay, needle = _staged(x, node.var), _staged(x, node.pattern)

    def pos() -> Decimal:
        read_hay, read_needle = hay(), needle()
        return position(read_hay(), read_needle())
    return pos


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


def _text_let(compiler: Compiler, st: ast.Let) -> Callable[[], None] | None:
    """A$[s,e]=B$[i,j]: the target's subscripts are checked first, then the value's, then
    the value is read and stored (``_staged``); None for a line of several targets."""
    if len(st.targets) != 1 or not isinstance(st.targets[0], ast.StrRef):
        return None
    target = st.targets[0]
    value = _staged(compiler.x, st.value)
    if target.start is None:
        var = compiler.m.string_var(target.name)

        def let_string() -> None:
            read = value()
            var().assign(read())
        return let_string
    var = compiler.m.string_var(target.name)
    start = compiler.x.number(target.start)
    end = compiler.x.number(target.end) if target.end is not None else None

    def let_substring() -> None:
        s = subscript(start())
        e = subscript(end()) if end is not None else None
        if s < 1 or (e is not None and e < 1):
            raise BasicError(42)
        read = value()
        var().assign(read(), s, e)
    return let_substring


ROM_TEXTS[ast.StrRef] = _string_value
TEXT_LET.append(_text_let)
ROM_CONDITIONS[ast.StrRelation] = _relation
ROM_EXPRESSIONS.update({ast.StrLen: _len, ast.StrPos: _pos, ast.StrVal: _val})
ROM_TARGETS[ast.StrRef] = _target

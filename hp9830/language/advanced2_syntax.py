"""The 11289B Advanced Programming II ROM's statements at entry and in LIST: SORT, SEARCH,
STRING, SFLAG, CFLAG, SERROR, MAW, RELOCATE (the FLAG function is in the grammar).

The ROM reads a line left to right and reports the first thing it cannot take, so these
statements are read here by hand, as the firmware reads them, rather than by the lark
grammar; their operands are the grammar's expressions (``operand``).  Entry errors, all
from firmware probes (``tests/firmware/advanced2``):

* ``SORT A,R,k[,k...]`` / ``SORT A,C,k[,k...]``: no array name ERROR 26, a string ERROR 18,
  no comma after the name or after R/C ERROR 14, another word than R or C ERROR 21, an
  operand followed by anything but a comma ERROR 14.
* ``SEARCH A,R,k,v,X``: the header as SORT's; a missing comma ERROR 14; the last operand
  must be a simple variable (ERROR 26); more after it ERROR 7.
* ``STRING v,A$,k``: no comma after an operand ERROR 14, no string variable in the middle
  ERROR 26, a string where a number belongs ERROR 18.
* ``SERROR X,n``: no numeric variable ERROR 26 (a string ERROR 18), no comma ERROR 14, n not
  a line number 1-9999 ERROR 4, more after it ERROR 7.
* ``SFLAG f``, ``CFLAG f``, ``MAW n``: one expression (none: ERROR 6; more: ERROR 7).
* ``RELOCATE X``: a simple variable (none: ERROR 26, a string ERROR 18, more: ERROR 7).

LIST shows the keyword, a blank, the operands as stored (``SORT D,R,1,2``, ``SERROR E,100``).
"""
from __future__ import annotations

import re
from typing import Any, Callable

from .nodes import dataclass
from ..numbers.errors import BasicError
from . import ast
from .operands import split_operands

KEYWORDS = ("RELOCATE", "SERROR", "SEARCH", "STRING", "SFLAG", "CFLAG", "SORT", "MAW")

#: ``operand(text)`` -> an expression node; BasicError(7) when a whole expression is followed
#: by more characters, the expression's own entry error otherwise
Operand = Callable[[str], Any]

#: SORT takes at most this many keys (6 were accepted, 9 refused with ERROR 7)
MAX_SORT_KEYS = 6
_NUMVAR = re.compile(r"[A-Z][0-9]?")
_SIMPLE = re.compile(r"[A-Z][0-9]?$")
_STRREF = re.compile(r"[A-Z]\$")


@dataclass(frozen=True)
class Advanced2Statement:
    """The common form: the keyword, then the operands separated by commas."""

    def operands(self) -> tuple:
        raise NotImplementedError

    @property
    def keyword(self) -> str:
        raise NotImplementedError

    def listed(self, expr: Callable[[Any], str]) -> str:
        items = [o if isinstance(o, str) else expr(o) for o in self.operands()]
        return f"{self.keyword} " + ",".join(items)


@dataclass(frozen=True)
class Sort(Advanced2Statement):
    """SORT A,R,k... / SORT A,C,k...: the array, R (rows) or C (columns), the keys."""
    array: ast.MatRef
    by: str
    keys: tuple

    keyword = "SORT"

    def operands(self) -> tuple:
        return (self.array.name, self.by, *self.keys)


@dataclass(frozen=True)
class Search(Advanced2Statement):
    """SEARCH A,R,k,v,X: the array, R or C, which row/column, the value, the result."""
    array: ast.MatRef
    by: str
    index: Any
    value: Any
    target: ast.Var

    keyword = "SEARCH"

    def operands(self) -> tuple:
        return (self.array.name, self.by, self.index, self.value, self.target)


@dataclass(frozen=True)
class StringStatement(Advanced2Statement):
    """STRING v,A$,k."""
    value: Any
    string: ast.StrRef
    count: Any

    keyword = "STRING"

    def operands(self) -> tuple:
        return (self.value, self.string, self.count)


@dataclass(frozen=True)
class FlagStatement(Advanced2Statement):
    """SFLAG f (set flag f) / CFLAG f (clear it)."""
    word: str
    flag: Any

    @property
    def keyword(self) -> str:          # type: ignore[override]
        return self.word

    def operands(self) -> tuple:
        return (self.flag,)


@dataclass(frozen=True)
class ErrorTrap(Advanced2Statement):
    """SERROR X,n."""
    target: Any
    line: int

    keyword = "SERROR"

    def operands(self) -> tuple:
        return (self.target, str(self.line))


@dataclass(frozen=True)
class Maw(Advanced2Statement):
    """MAW n."""
    arg: Any

    keyword = "MAW"

    def operands(self) -> tuple:
        return (self.arg,)


@dataclass(frozen=True)
class Relocate(Advanced2Statement):
    """RELOCATE X."""
    target: Any

    keyword = "RELOCATE"

    def operands(self) -> tuple:
        return (self.target,)


def is_advanced2_statement(text: str) -> bool:
    return text.startswith(KEYWORDS)


def parse_advanced2(text: str, operand: Operand) -> Advanced2Statement:
    """A blank-free statement text -> the statement (BasicError with the entry error)."""
    keyword = next(k for k in KEYWORDS if text.startswith(k))
    rest = text[len(keyword):]
    if keyword in ("SFLAG", "CFLAG"):
        return FlagStatement(keyword, _expression(rest, operand, trailing=7))
    if keyword == "MAW":
        return Maw(_expression(rest, operand, trailing=7))
    if keyword == "SORT":
        array, by, rest = _array_header(rest)
        keys = split_operands(rest)
        if len(keys) > MAX_SORT_KEYS:
            raise BasicError(7)
        return Sort(array, by, tuple(_expression(p, operand, trailing=14) for p in keys))
    if keyword == "SEARCH":
        array, by, rest = _array_header(rest)
        parts = split_operands(rest)
        index = _expression(parts[0], operand, trailing=14)
        if len(parts) < 2:
            raise BasicError(14)
        value = _expression(parts[1], operand, trailing=14)
        if len(parts) < 3:
            raise BasicError(14)
        if not _SIMPLE.match(parts[2]):
            raise BasicError(18 if parts[2][1:2] == "$" else 26)
        if len(parts) > 3:
            raise BasicError(7)
        return Search(array, by, index, value, ast.Var(parts[2]))
    if keyword == "STRING":
        parts = split_operands(rest)
        value = _expression(parts[0] if parts else "", operand, trailing=14)
        if len(parts) < 2:
            raise BasicError(14)
        string = _string_ref(parts[1], operand)
        if len(parts) < 3:
            raise BasicError(14)
        count = _expression(parts[2], operand, trailing=7)
        if len(parts) > 3:
            raise BasicError(7)
        return StringStatement(value, string, count)
    if keyword == "SERROR":
        target, rest = _numeric_variable(rest, operand)
        if not rest.startswith(","):
            raise BasicError(14)
        number = rest[1:]
        digits = re.match(r"[0-9]+", number)
        if digits is None or not 1 <= int(digits.group()) <= 9999:
            raise BasicError(4)
        if digits.end() < len(number):
            raise BasicError(7)
        return ErrorTrap(target, int(digits.group()))
    m = _NUMVAR.match(rest)
    if m is None:
        raise BasicError(26)
    if rest[m.end():m.end() + 1] == "$":
        raise BasicError(18)
    if m.end() < len(rest):
        raise BasicError(7)
    return Relocate(ast.Var(m.group()))


def _expression(text: str, operand: Operand, trailing: int):
    """One operand; ``trailing`` is the error for characters after a whole expression."""
    try:
        return operand(text)
    except BasicError as err:
        if err.code == 7:
            raise BasicError(trailing) from None
        raise


def _array_header(rest: str) -> tuple[ast.MatRef, str, str]:
    """``A,R,`` at the start of SORT's and SEARCH's operands: the array, R or C, the rest."""
    m = _NUMVAR.match(rest)
    if m is None:
        raise BasicError(26)
    end = m.end()
    if rest[end:end + 1] == "$":
        raise BasicError(18)
    if rest[end:end + 1] != ",":
        raise BasicError(14)
    by = rest[end + 1:end + 2]
    if by not in ("R", "C"):
        raise BasicError(21)
    if rest[end + 2:end + 3] != ",":
        raise BasicError(14)
    return ast.MatRef(m.group(), ()), by, rest[end + 3:]


def _numeric_variable(rest: str, operand: Operand) -> tuple[Any, str]:
    """A simple variable or an array element at the start of rest, and what follows it."""
    m = _NUMVAR.match(rest)
    if m is None:
        raise BasicError(26)
    end = m.end()
    if rest[end:end + 1] == "$":
        raise BasicError(18)
    if rest[end:end + 1] in ("[", "("):
        close = _closing(rest, end)
        node = operand(rest[:close + 1])
        return node, rest[close + 1:]
    return ast.Var(m.group()), rest[end:]


def _string_ref(text: str, operand: Operand) -> ast.StrRef:
    """A string variable or a substring (``B$``, ``B$[1,3]``); anything else is ERROR 26."""
    if not _STRREF.match(text):
        raise BasicError(26)
    name, subs = text[:2], text[2:]
    if not subs:
        return ast.StrRef(name)
    if subs[0] not in "[(" or _closing(text, 2) != len(text) - 1:
        raise BasicError(14)
    bounds = split_operands(subs[1:-1])
    if len(bounds) > 2:
        raise BasicError(16)
    values = [_expression(b, operand, trailing=16) for b in bounds]
    return ast.StrRef(name, values[0], values[1] if len(values) > 1 else None)


def _closing(text: str, start: int) -> int:
    """The position of the bracket that closes the one at ``start`` (the end if none)."""
    depth = 0
    for i in range(start, len(text)):
        if text[i] in "([":
            depth += 1
        elif text[i] in ")]":
            depth -= 1
            if depth == 0:
                return i
    return len(text) - 1



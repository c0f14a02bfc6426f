"""The cassette statements at entry and in LIST: STORE, LOAD, MARK, FIND, REWIND, TLIST,
LINK, MERGE (STORE DATA / LOAD DATA, STORE KEY / LOAD KEY, STORE BIN / LOAD BIN).

Entry checks as the firmware makes them: ``MARK 3`` is ERROR 14 (missing comma),
``FIND`` alone ERROR 6, anything after the logical end ERROR 7 (``STORE DATA 1,A,B``,
a string variable in ``STORE DATA``).  LIST shows the secondary word with a blank on
each side after the keyword's own (``STORE  DATA 2,A``), and REWIND / TLIST with a
trailing blank, like END.
"""
from __future__ import annotations

import re
from typing import Any, Callable

from .nodes import dataclass
from ..numbers.errors import BasicError
from .operands import split_operands

KEYWORDS = ("REWIND", "TLIST", "STORE", "LOAD", "MARK", "FIND", "LINK", "MERGE")
SECONDARY = ("DATA", "KEY", "BIN")


@dataclass(frozen=True)
class CassetteStatement:
    keyword: str                     # STORE LOAD MARK FIND REWIND TLIST LINK MERGE
    kind: str = ""                   # "" (a program), "DATA", "KEY", "BIN"
    args: tuple[Any, ...] = ()       # file number, then size (MARK) or a line number
    arrays: tuple[str, ...] = ()     # STORE DATA / LOAD DATA: the variable after the file

    def listed(self, expr: Callable[[Any], str]) -> str:
        head = self.keyword + " " + (f" {self.kind} " if self.kind else "")
        items = [a if isinstance(a, str) else expr(a) for a in (*self.args, *self.arrays)]
        return head + ",".join(items)


def is_cassette_statement(text: str) -> bool:
    return text.startswith(KEYWORDS)


def parse_cassette(text: str, expression: Callable[[str], Any]) -> CassetteStatement:
    """A blank-free statement text -> the statement; ``expression`` parses an operand."""
    keyword = next(k for k in KEYWORDS if text.startswith(k))
    rest = text[len(keyword):]
    if keyword in ("REWIND", "TLIST"):
        if rest:
            raise BasicError(7)
        return CassetteStatement(keyword)
    kind = next((s for s in SECONDARY if rest.startswith(s)), "")
    if kind and keyword not in ("STORE", "LOAD"):
        raise BasicError(55)
    rest = rest[len(kind):]
    parts = split_operands(rest)
    if not rest:
        # STORE BIN alone is ERROR 55 from the keyboard (tests/tape/binary)
        raise BasicError(55 if (keyword, kind) == ("STORE", "BIN") else 6)
    if kind == "DATA":
        if len(parts) > 2:
            raise BasicError(7)
        arrays: tuple[str, ...] = ()
        if len(parts) == 2:
            if not re.fullmatch(r"[A-Z]\d?", parts[1]):
                raise BasicError(7)
            arrays = (parts[1],)
        return CassetteStatement(keyword, kind, (expression(parts[0]),), arrays)
    if keyword == "MARK" and len(parts) < 2:
        raise BasicError(14)
    most = {"MARK": 2, "LOAD": 3, "MERGE": 2, "LINK": 3}.get(keyword, 1) if not kind else 1
    if len(parts) > most:
        raise BasicError(7)
    args = [expression(parts[0])]
    for part in parts[1:]:
        if keyword == "MARK":
            args.append(expression(part))
        else:
            if not part.isdigit():
                raise BasicError(4)
            args.append(part)
    return CassetteStatement(keyword, kind, tuple(args))

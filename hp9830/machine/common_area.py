"""RUN's check of the COM statement's place in the program.

A COM line can only be typed into an empty program memory (``language/parser``,
``check_storable``), but lines of lower number may be typed after it, and a program
loaded from tape may hold it anywhere.  When RUN prepares the program, a COM line after
any line that is not a COM line is ERROR 33 in the COM line, before anything runs
(firmware probe ``tests/firmware/entry/com_rules_run``: ``20 COM A,B`` typed first, then
``10 PRINT "TEN";A``, and RUN shows ERROR 33 IN LINE 20 without printing).
"""
from __future__ import annotations

from collections.abc import Iterable

from ..language import ast
from .errors import BasicError

COM_NOT_FIRST = 33


def is_com(statement: ast.Statement) -> bool:
    return isinstance(statement, ast.Dim) and statement.keyword == "COM"


def com_out_of_place(lines: Iterable[ast.Line]) -> BasicError | None:
    """ERROR 33 in the first COM line that follows a line of another statement."""
    other_before = False
    for line in lines:
        if is_com(line.statement):
            if other_before:
                return BasicError(COM_NOT_FIRST, line.number)
        else:
            other_before = True
    return None

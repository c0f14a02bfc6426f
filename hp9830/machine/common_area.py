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


# -- the common area: COM values kept by position from one program to the next ----------------
# The variables a COM line names live in a common area that RUN and LOAD leave in place
# (firmware probe tests/tape/com: a main program's ``COM A,B`` with A=7, B=8; LOAD 0 of a
# program with ``COM A,B`` prints 7 8 when RUN, and again after RUN; ``COM B,A`` takes B
# from the first place and A from the second; ``COM A`` alone leaves the second place as
# it was; a program without COM has no A (ERROR 40) and leaves the area as it was; a COM
# item of another kind than the value in its place, ``COM A[3],B$[4]`` over two simple
# variables, is ERROR 34 in the COM line, before anything runs, and the area stays).
COM_MISMATCH = 34


def com_items(lines: Iterable[ast.Line]) -> list[tuple[int, ast.DimItem]]:
    """The COM lines' items in order, with the line that names each."""
    return [(line.number, item) for line in lines if is_com(line.statement)
            for item in line.statement.items]


def _kind(item: ast.DimItem) -> tuple:
    if item.name.endswith("$"):
        return ("string", tuple(item.bounds))
    if item.bounds:
        return ("array", tuple(item.bounds))
    return ("simple",)


def keep_common(machine) -> None:
    """Copy the values of the variables the last RUN bound to the common area into it
    (before LOAD or RUN clears the variables); a place whose variable is gone stays."""
    for place, (name, kind) in enumerate(machine.common_names):
        if kind[0] == "simple":
            value = machine.scalars.get(name)
        elif kind[0] == "string":
            var = machine.strings.get(name)
            value = None if var is None else var.value
        else:
            var = machine.arrays.get(name)
            value = None if var is None else (var.work_rows, var.work_cols, list(var.cells))
        if place < len(machine.common):
            machine.common[place] = (kind, value)
    machine.common_names = []


def check_common(machine, lines: Iterable[ast.Line]) -> BasicError | None:
    """ERROR 34 in the first COM line whose item is of another kind than its place holds."""
    for place, (number, item) in enumerate(com_items(lines)):
        if place < len(machine.common) and machine.common[place][0] != _kind(item):
            return BasicError(COM_MISMATCH, number)
    return None


def bind_common(machine, lines: Iterable[ast.Line]) -> None:
    """RUN: the COM variables take the values of their places (a new place is added, with
    no value); the variables were declared already."""
    names = []
    for place, (_number, item) in enumerate(com_items(lines)):
        kind = _kind(item)
        if place >= len(machine.common):
            machine.common.append((kind, None))
        value = machine.common[place][1]
        names.append((item.name, kind))
        if value is None:
            continue
        if kind[0] == "simple":
            machine.scalars[item.name] = value
            machine.unset_scalars.discard(item.name)
        elif kind[0] == "string":
            machine.strings[item.name].value = value
        else:
            var = machine.arrays[item.name]
            var.work_rows, var.work_cols, cells = value
            var.cells[:] = cells
    machine.common_names = names

"""RUN's check of the COM statement's place in the program.

A COM line can only be typed into an empty program memory (``language/parser``,
``check_storable``), but lines of lower number may be typed after it, and a program
loaded from tape may hold it anywhere.  When RUN prepares the program, a COM line after
any line that is not a COM line is ERROR 33 in the COM line, before anything runs
(firmware probe ``tests/firmware/entry/com_rules_run``: ``20 COM A,B`` typed first, then
``10 PRINT "TEN";A``, and RUN shows ERROR 33 IN LINE 20 without printing).
"""
from __future__ import annotations

import math
from collections.abc import Iterable

from ..language import ast
from .errors import BasicError
from .memory import stored_variable_words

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


# -- the common area: COM values kept by place from one program to the next ----------------
# The COM line typed into the empty memory lays out a common area (``Program.common_area``)
# that RUN, LOAD and other programs leave in place; SCRATCH empties it.  A program's COM
# items take the values of the area's places in order (firmware probes tests/tape/com:
# after a main program's ``COM A,B`` with A=7, B=8, LOAD 0 of a program with ``COM A,B``
# prints 7 8 when RUN, and again after RUN; ``COM B,A`` takes B from the first place and A
# from the second; ``COM A`` alone leaves the second place as it was; a program without COM
# has no A (ERROR 40) and leaves the area alone).  A program whose COM items take more words
# than the area holds is ERROR 34 in the COM line when RUN prepares it, and the area stays
# (``COM A[3],B$[4]`` over two simple variables; ``A[4]`` or ``B$[5]`` over ``A[3],B$[4],C``;
# any COM of a program loaded after SCRATCH); a COM string is empty when the run starts.
COM_MISMATCH = 34


def com_items(lines: Iterable[ast.Line]) -> list[tuple[int, ast.DimItem]]:
    """The COM lines' items in order, with the line that names each."""
    return [(line.number, item) for line in lines if is_com(line.statement)
            for item in line.statement.items]


def _kind(item: ast.DimItem) -> tuple:
    """The family of an item and the number of its cells (an array's shape aside)."""
    if item.name.endswith("$"):
        return ("string", item.bounds[0])
    if item.bounds:
        return ("array", math.prod(item.bounds))
    return ("simple", 1)


def item_words(item: ast.DimItem) -> int:
    """What a COM item takes in memory (a simple variable 6, an array 4 + 4 a cell, a
    string 3 + 1 for two characters: ``memory.stored_variable_words``)."""
    family, cells = _kind(item)
    if family == "simple":
        return stored_variable_words(1)
    if family == "array":
        return stored_variable_words(0, [cells])
    return stored_variable_words(0, (), [cells])


def keep_common(machine) -> None:
    """Copy the values of the variables the last RUN bound to the common area into it
    (before LOAD or RUN clears the variables); a place whose variable is gone stays."""
    for place, (name, kind) in enumerate(machine.common_names):
        if kind[0] == "simple":
            value = machine.scalars.get(name)
        elif kind[0] == "array":
            var = machine.arrays.get(name)
            value = None if var is None else list(var.cells)
        else:
            value = None
        if place < len(machine.common):
            machine.common[place] = (kind, value)
    machine.common_names = []


def check_common(machine, lines: Iterable[ast.Line]) -> BasicError | None:
    """ERROR 34 in the COM line whose items run past the words of the common area."""
    room = sum(item_words(item) for item in machine.program.common_area)
    used = 0
    for number, item in com_items(lines):
        used += item_words(item)
        if used > room:
            return BasicError(COM_MISMATCH, number)
    return None


def bind_common(machine, lines: Iterable[ast.Line]) -> None:
    """RUN: the COM variables take the values of their places (a value of another family
    or size is not taken; a new place is added, with no value); the variables were
    declared already."""
    names = []
    for place, (_number, item) in enumerate(com_items(lines)):
        kind = _kind(item)
        if place >= len(machine.common):
            machine.common.append((kind, None))
        held, value = machine.common[place]
        names.append((item.name, kind))
        if value is None or held != kind:
            continue
        if kind[0] == "simple":
            machine.scalars[item.name] = value
            machine.unset_scalars.discard(item.name)
        elif kind[0] == "array":
            machine.arrays[item.name].cells[:] = value
    machine.common_names = names

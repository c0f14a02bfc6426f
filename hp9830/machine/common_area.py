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
# has no A (ERROR 40) and leaves the area alone); a COM string is empty when the run starts.
#
# The area is a block of data words: a variable's value words without the two words that
# name it (a simple variable 4, an array 2 + 4 a cell, a string 1 + 1 for two characters;
# the names are made by each RUN).  From the first RUN that binds it the block stays
# taken, after LOAD, after an error, while a later program's COM items use less of it
# (firmware probe tests/tape/com/c3: the free words LIST shows after LOAD are the
# program's and the 25 data words of ``A[3],B$[4],C,D``; after RUN of ``COM X,Y,Z,W,V``
# the 25 words and two a name).  A program whose COM items take more data words than the
# block is ERROR 34 in the COM line when RUN prepares it, and the area stays: ``E[7]``
# (30 data words, 32 with its name) over ``A[3],B$[4],C,D`` (25, 33 with names) is
# ERROR 34; ``A[4]`` or ``B$[5]`` over ``A[3],B$[4],C``; any COM after SCRATCH.
COM_MISMATCH = 34
#: the words of a variable's name, made by RUN beside the area's data words
NAME_WORDS = 2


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


def item_data_words(item: ast.DimItem) -> int:
    """The data words a COM item takes in the common area (its words but its name's)."""
    return item_words(item) - NAME_WORDS


def area_words(machine) -> int:
    """The data words of the common area the typed COM line laid out."""
    return sum(item_data_words(item) for item in machine.program.common_area)


def update_held_words(machine) -> None:
    """What the common area holds beyond the variables bound to it now
    (``machine.common_held_words``, taken off the free words): the whole block once a
    RUN has bound it, less the data words of the COM variables the run made."""
    if not machine.common:
        machine.common_held_words = 0
        return
    bound = 0
    for name, (family, cells) in machine.common_names:
        if family == "simple":
            bound += stored_variable_words(1) - NAME_WORDS
        elif family == "array" and name in machine.arrays:
            bound += stored_variable_words(0, [cells]) - NAME_WORDS
        elif family == "string" and name in machine.strings:
            bound += stored_variable_words(0, (), [cells]) - NAME_WORDS
    machine.common_held_words = max(0, area_words(machine) - bound)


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
        unset = value is None or (kind[0] == "array" and all(v is None for v in value))
        if place < len(machine.common) and unset and machine.common[place][0] != kind:
            continue                        # read as another layout, never written: the
        if place < len(machine.common):     # area's words are as they were (tape/com/c3)
            machine.common[place] = (kind, value)
    machine.common_names = []
    update_held_words(machine)


def check_common(machine, lines: Iterable[ast.Line]) -> BasicError | None:
    """ERROR 34 in the COM line whose items run past the data words of the common area."""
    room = area_words(machine)
    used = 0
    for number, item in com_items(lines):
        used += item_data_words(item)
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
    update_held_words(machine)

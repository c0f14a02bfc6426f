"""RUN's pass over the program for arrays used with different numbers of subscripts.

The first DIM or subscripted reference of an array fixes how many subscripts it takes;
a later line that uses it with the other number is ERROR 37 (inconsistent dimensions) in
that line, found when RUN prepares the program, before anything runs (firmware probes
``tests/firmware/advanced2/e37*``: ``DIM A[5]`` then ``A[1,2]``; ``A[1]`` then ``A[1,1]``;
``DIM A[2,2]`` then ``A[1]``; a ``MAT A=ZER`` names the array without fixing it).
"""
from __future__ import annotations

from collections.abc import Iterable, Iterator

from ..language import ast
from .errors import BasicError


def subscripted(node) -> Iterator[tuple[str, int]]:
    """(array name, number of subscripts) of each DIM item and element in a statement."""
    if isinstance(node, ast.Element):
        yield node.name, len(node.subscripts)
        for sub in node.subscripts:
            yield from subscripted(sub)
    elif isinstance(node, ast.DimItem):
        if node.bounds and not node.name.endswith("$"):
            yield node.name, len(node.bounds)
    elif isinstance(node, ast.MatAssign) and node.dims:
        # MAT A=IDN[3,3] after PLOT A[1]: ERROR 37 (firmware probe entry/ee_random3)
        yield node.target, len(node.dims)
        for sub in node.dims:
            yield from subscripted(sub)
    elif isinstance(node, (tuple, list)):
        for item in node:
            yield from subscripted(item)
    elif not isinstance(node, (ast.Format, ast.Rem, ast.Str)):
        for name in ast.field_names(node) or ():
            value = getattr(node, name)
            if not isinstance(value, (str, int, float)):
                yield from subscripted(value)


def dimension_conflict(lines: Iterable[ast.Line]) -> BasicError | None:
    """ERROR 37 in the first line that uses an array with other subscripts than before;
    ERROR 35 (array doubly defined) in the second DIM or COM line of an array
    (``DIM A[1]`` then ``DIM A[2]``: firmware probe tests/firmware/entry/ee_random2)."""
    seen: dict[str, int] = {}
    declared: set[str] = set()
    for line in lines:
        statement = line.statement
        if isinstance(statement, ast.Dim):
            for item in statement.items:
                if item.bounds:             # DIM A$[5] then DIM A$[6] too (probe prerun/dim_twice_a)
                    if item.name in declared:
                        return BasicError(35, line.number)
                    declared.add(item.name)
        for name, count in subscripted(statement):
            if seen.setdefault(name, count) != count:
                return BasicError(37, line.number)
    return None

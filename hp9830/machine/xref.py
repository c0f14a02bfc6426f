"""XREF (Advanced Programming I): each variable of the program with the lines it appears in.

The table lists the variables in the order of their first appearance; a simple variable
prints as ``X``, an array as ``B[]``, a string as ``A$``; every appearance counts (``Z``
three times for ``DFC "SQ"(Z)=Z*Z+1``); a DEF FN function is listed as ``FNA``, a
function called by name (``FC"SQ"``) and line numbers are not.  The printout: two empty lines, then for each
variable a line (two blanks, the name in six columns, the line numbers in six-column
fields, the last one four wide) followed by an empty line.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Iterator

from ..language import ast

#: line numbers on one printed line of the table (8 + 6 * 11 - 2 = 72 columns); the
#: next ones continue on a line that begins with eight blanks
PER_LINE = 11


def names_in(node) -> Iterator[str]:
    """The variable names a statement or expression mentions, in the order typed."""
    if isinstance(node, ast.Var):
        yield node.name
    elif isinstance(node, ast.Element):
        yield node.name + "[]"
        for sub in node.subscripts:
            yield from names_in(sub)
    elif isinstance(node, ast.StrRef):
        yield node.name
        yield from names_in(node.start)
        yield from names_in(node.end)
    elif isinstance(node, ast.DimItem):
        yield node.name if node.name.endswith("$") or not node.bounds else node.name + "[]"
    elif isinstance(node, ast.MatRef):
        yield node.name + "[]"
        for d in node.dims:
            yield from names_in(d)
    elif isinstance(node, ast.For):
        yield node.var
        for part in (node.start, node.limit, node.step):
            yield from names_in(part)
    elif isinstance(node, ast.Next):
        yield node.var
    elif isinstance(node, ast.Def):
        yield "FN" + node.letter
        yield node.param
        yield from names_in(node.body)
    elif isinstance(node, ast.FnCall):
        yield "FN" + node.letter
        yield from names_in(node.arg)
    elif isinstance(node, ast.DefName):
        yield node.param
        yield from names_in(node.body)
    elif isinstance(node, ast.MatAssign):
        yield node.target + "[]"
        yield from names_in(node.scalar)
        for name in node.operands:
            yield name + "[]"
        for d in node.dims:
            yield from names_in(d)
    elif isinstance(node, ast.MatPrint):
        for name, _ in node.items:
            yield name + "[]"
    elif isinstance(node, ast.Transfer):
        first, second = (node.string, node.array) if node.to_array else (node.array, node.string)
        yield from names_in(first)
        yield from names_in(second)
    elif isinstance(node, ast.Det):
        yield node.matrix + "[]"
    elif isinstance(node, (tuple, list)):
        for item in node:
            yield from names_in(item)
    elif dataclasses.is_dataclass(node) and not isinstance(node, (ast.Format, ast.Rem, ast.Str)):
        for field in dataclasses.fields(node):
            value = getattr(node, field.name)
            if not isinstance(value, (str, int)) or isinstance(value, bool):
                yield from names_in(value)


def cross_reference(lines: list[ast.Line]) -> list[str]:
    """The printer lines of XREF for the stored program."""
    table: dict[str, list[int]] = {}
    for line in lines:
        for name in names_in(line.statement):
            table.setdefault(name, []).append(line.number)
    out = ["", ""]
    for name, numbers in table.items():
        for k in range(0, len(numbers), PER_LINE):
            chunk = numbers[k:k + PER_LINE]
            head = "  " + (name if k == 0 else "").ljust(6)
            out.append(head + "  ".join(str(n).ljust(4) for n in chunk))
        out.append("")
    return out

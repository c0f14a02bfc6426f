"""The simple variables a statement that failed had already made.

The 9830A makes a simple variable's six words when a statement first names it, before it
looks at the value: a read of a variable that holds nothing is ERROR 40 with the variable
made, and a READ that finds no DATA for a target has made that target (firmware probe
``tests/firmware/memory/mem_references``: LIST after ``PRINT Z`` shows Z's six words taken,
after ``X=Y+1`` X's and Y's, after ``READ V,P`` with one DATA item P's; memory/fn_made: a variable a DEF FN's body
reads with no value is made too).  The statements'
closures read the variables in place; when one fails, the run loop asks this module which
names the statement had reached.
"""
from __future__ import annotations

from ..language import ast
from .errors import BasicError

UNDEFINED = 40


def note_made(scalars: dict, unset: set, statement, err: BasicError) -> None:
    """Add to ``unset`` the simple variables ``statement`` made before it failed with ``err``:
    for ERROR 40 its targets and the first variable read that holds nothing (the one that
    failed; the reads are in the order the statement evaluates them); READ makes its
    targets itself (``compiler``)."""
    if err.code == UNDEFINED and not getattr(err, "noted", False):
        targets = {id(t) for t in getattr(statement, "targets", ())}
        for node in ast.walk(statement):
            if isinstance(node, ast.Var) and node.name not in scalars:
                unset.add(node.name)
                if id(node) not in targets:
                    return


def note_made_in_body(scalars: dict, unset: set, definition: ast.Def, err: BasicError) -> None:
    """A DEF FN's body failed with ERROR 40: the first variable it reads with no value
    (not its parameter) is made; the statement that called it adds nothing more."""
    if err.code != UNDEFINED or getattr(err, "noted", False):
        return
    err.noted = True
    for node in ast.walk(definition.body):
        if isinstance(node, ast.Var) and node.name != definition.param and node.name not in scalars:
            unset.add(node.name)
            return

"""What the keyboard does to a program line before the syntax check.

The 9830A's entry buffer holds 80 characters (the rest of a longer line is lost);
blanks outside quotes are dropped (``X=3 4`` is stored as ``X=34``, ``GO TO`` as
``GOTO``), and letters outside quotes become upper case.  A REM keeps its text.
The line number is read from the blank-free text, so ``290 3=X`` is line 2903.
"""
from __future__ import annotations

from .nodes import dataclass

BUFFER = 80
DIGITS_OR_BLANK = set("0123456789 ")
MAX_LINE = 9999


@dataclass(frozen=True)
class TypedLine:
    number: int | None         # None when there was no line number at all
    text: str                  # the statement, blank-free, upper case outside quotes
    typed: str                 # the line as typed (after the 80-character cut)


def squeeze(text: str) -> str:
    """Drop blanks and fold letters to upper case outside quotes (REM text is kept)."""
    kept = 0
    for i, ch in enumerate(text):         # a REM: its first three characters kept
        if ch in " \t":
            continue
        if ch == '"' or ch.upper() != "REM"[kept]:
            break
        kept += 1
        if kept == 3:
            return "REM" + text[i + 1:]     # the text as typed, its blanks too
    parts = text.split('"')
    # the even parts are outside quotes (an unclosed quote runs to the end)
    for k in range(0, len(parts), 2):
        parts[k] = parts[k].replace(" ", "").replace("\t", "").upper()
    return '"'.join(parts)


def split_line(typed: str) -> TypedLine:
    """Cut the line to the entry buffer and separate the line number from the statement."""
    typed = typed[:BUFFER]
    body = typed.lstrip(" ")
    digits = ""
    i = 0
    while i < len(body) and body[i] in DIGITS_OR_BLANK:
        if body[i] != " ":
            digits += body[i]
        i += 1
    # the statement begins right after the digits (blanks before it are not part of it)
    number = int(digits) if digits else None
    return TypedLine(number, squeeze(body[i:]), typed)

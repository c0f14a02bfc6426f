"""The left-to-right reading of targets and of the String ROM's functions at entry.

The 9830A's line scanner reads a statement from its first character and reports the
first thing it cannot take.  Where the grammar reads further than the machine would
before failing (it has more alternatives open), these readers find the machine's own
point of failure:

* an assignment's target is a variable with its subscript; what follows it must be ``=``
  (or an operator, then the target is read as an expression);
* ``LEN(`` and ``VAL(`` take one string variable and then ``)``; ``POS(`` a string
  variable, ``,``, a string variable or a quoted string, then ``)``.

Each reader gives the error number and the position where the machine found it, so the
caller can tell whether it lies before the point where the grammar stopped.
"""
from __future__ import annotations

import re

_STRING_FUNCTION = re.compile(r"(LEN|POS|VAL)\(")


def subscript_end(text: str, i: int) -> int | None:
    """The index after the bracket or parenthesis opened at ``text[i]`` (None: it is not
    closed on the line).  Brackets and parentheses are one kind: ``A$[L)`` is closed."""
    depth = 0
    quoted = False
    for j in range(i, len(text)):
        ch = text[j]
        if ch == '"':
            quoted = not quoted
        elif quoted:
            continue
        elif ch in "[(":
            depth += 1
        elif ch in "])":
            depth -= 1
            if depth == 0:
                return j + 1
    return None


def target_end(text: str, i: int) -> int | None:
    """The end of the variable (letter, digit, ``$``) and its subscript at ``text[i]``;
    None when no variable begins there or its subscript is not closed."""
    m = re.compile(r"[A-Z][0-9]?\$?").match(text, i)
    if m is None:
        return None
    end = m.end()
    if text[end:end + 1] in ("[", "("):
        return subscript_end(text, end)
    return end


def depth_at(text: str, i: int) -> int:
    """How many brackets and parentheses are open before ``text[i]`` (outside quotes)."""
    depth = 0
    quoted = False
    for ch in text[:i]:
        if ch == '"':
            quoted = not quoted
        elif not quoted and ch in "[(":
            depth += 1
        elif not quoted and ch in "])":
            depth -= 1
    return depth


def _string_variable_end(text: str, i: int) -> int | None:
    """The end of ``A$`` or ``A$[...]`` at ``text[i]``; None when no string variable
    begins there (or its subscript is not closed: the grammar reports that)."""
    if not re.compile(r"[A-Z]\$").match(text, i):
        return None
    end = i + 2
    if text[end:end + 1] == "[":
        return subscript_end(text, end)
    return end


def _function_error(text: str, name: str, i: int) -> tuple[int, int] | None:
    """(error, position) of the function whose operands begin at ``text[i]``."""
    end = _string_variable_end(text, i)
    if end is None:
        if re.compile(r"[A-Z]\$\[").match(text, i):
            return None                 # an open subscript: the grammar's error
        return 71, i                    # LEN(5), LEN(X), LEN("A"), POS(AB,B): no string variable
    if name != "POS":
        return (None if text[end:end + 1] == ")" else (16, end))
    if text[end:end + 1] != ",":
        return 14, end                  # POS(A$), POS(A$B$), POS(A$-B$)
    i = end + 1
    ch = text[i:i + 1]
    if ch == '"':
        close = text.find('"', i + 1)
        if close < 0:
            return None
        end = close + 1
    elif ch.isalpha():
        end = _string_variable_end(text, i)
        if end is None:
            if re.compile(r"[A-Z]\$\[").match(text, i):
                return None
            return 16, i + 1            # POS(A$,B), POS(A$,BB): no '$', no ')'
    else:
        return (71 if ch == ")" else 19), i     # POS(A$,) 71, POS(A$,5), POS(A$,,B) 19
    return None if text[end:end + 1] == ")" else (16, end)


def string_function_error(text: str, pos: int) -> int | None:
    """The error of the first LEN/POS/VAL whose operands the machine refuses at or before
    ``pos`` (where the grammar stopped); None when there is none."""
    outside = "".join(ch if k % 2 == 0 else " " * len(ch)
                      for k, ch in enumerate(re.split(r'("[^"]*")', text)))
    for m in _STRING_FUNCTION.finditer(outside):
        if m.start() > pos:
            break
        found = _function_error(text, m.group(1), m.end())
        if found is not None and found[1] <= pos:
            return found[0]
    return None

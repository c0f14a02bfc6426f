"""What the operator types to answer INPUT: the values, and how the firmware reads a number.

Firmware probe ``tests/firmware/input/input_answers``: blanks are dropped (``1E-5 3`` is
1E-53); a number is read from the start of the answer and whatever follows it is ignored
(``3X`` and ``3/4`` give 3, ``2+3*4`` gives 2, extra values after the last variable are
dropped); ``.`` is 0; an answer that does not begin with a number (``PI``, ``E5``, ``A*2``,
an empty value) is asked for again with ``?``; a malformed number is reported without a
line number and asked for again (``ERROR 11  ?``): ``1E`` and ``1E100`` ERROR 11, ``1.2.3``
ERROR 12, ``-`` and ``--5`` ERROR 13.  The rules are VAL's (``numbers.scan_number``, firmware
probes ``tests/firmware/scanning``).
"""
from __future__ import annotations

from decimal import Decimal

from ..numbers import scan_number


def split_answer(text: str) -> list[str]:
    """The values typed for INPUT, separated by commas (quotes protect commas)."""
    parts, current, quoted = [], "", False
    for ch in text:
        if ch == '"':
            quoted = not quoted
        if ch == "," and not quoted:
            parts.append(current)
            current = ""
        else:
            current += ch
    parts.append(current)
    return parts


def answer_number(piece: str) -> Decimal | None:
    """The number at the start of one typed value; None if it does not begin with one.

    The firmware reads it as it reads a VAL string (``numbers.scan_number``); a malformed
    number raises ``BasicError`` 11, 12 or 13 (see the module docstring).
    """
    return scan_number(piece)

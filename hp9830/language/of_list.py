"""The line list of ``GOTO x OF l1,l2,...`` / ``GOSUB x OF ...`` as the entry reads it.

The firmware reads the list item by item (firmware probes tests/firmware/entry/of_empty*):

* an item is a run of digits, a line number 1 to 9999; after it comes a comma (the next item) or the end of the line, anything
  else is ERROR 14 (``10)0``, ``1.5``, ``100;200``);
* where an item is wanted but no digit stands, or a number out of range (``0``,
  ``10000``), the line is refused with ERROR 4 -- unless
  the selector was typed beginning with a line number (its leading digits 1 to 9999:
  ``GOTO 2 OF``, ``GOTO 2*X OF``, ``GOTO 1.5E3 OF``, not ``GOTO 0 OF``, ``GOTO .5 OF``,
  ``GOTO 12345 OF``, ``GOTO X OF``, ``GOTO (2) OF``).  Then, once, the missing item is
  taken (a number out of range is passed over; one beyond a word, ``99999``, is ERROR
  14): the entry stores the word ``EMPTY_ITEM`` (10294) in its place, and a comma must
  follow (else ERROR 14: ``GOTO 2 OF``, ``GOTO 2 OF A``); the item after that comma is
  stored without its operator word, so LIST reads its value as an expression word
  (``GOTO 2 OF 100,,200`` lists ``GOTO 2 OF 100,10294FI``: 200 is operand 6 << 5 | 8, the
  letter F of another precision).  A second missing item is ERROR 4 (``,,100``,
  ``100,,200,,300``, a missing item at the end: ``100,,``).

``read_of_list`` applies these rules; ``ast.Goto.bare`` holds the item stored without
its operator word.
"""
from __future__ import annotations

import re

from ..numbers.errors import BasicError

#: the word the entry stores for a missing item (measured on the firmware's tapes)
EMPTY_ITEM = 0x2836
FIRST_LINE, LAST_LINE = 1, 9999
_DIGITS = re.compile(r"[0-9]+")


def selector_allows_empty_item(selector: str) -> bool:
    """Whether the selector text begins with a line number (1 to 9999)."""
    m = _DIGITS.match(selector)
    return bool(m) and FIRST_LINE <= int(m.group()) <= LAST_LINE


def read_of_list(selector: str, items: str) -> tuple[tuple[int, ...], int | None]:
    """The blank-free list text after OF -> (the line numbers stored with their operator
    words, ``EMPTY_ITEM`` where an item was missing; the item stored bare after it, or
    None).  BasicError 4 or 14 as the firmware refuses the list."""
    empty_allowed = selector_allows_empty_item(selector)
    lines: list[int] = []
    bare: int | None = None
    after_empty = False
    i = 0
    while True:
        m = _DIGITS.match(items, i)
        number = int(m.group()) if m else None
        if number is not None and not FIRST_LINE <= number <= LAST_LINE:
            if not empty_allowed:
                raise BasicError(4)
            if number > 0xFFFF:
                raise BasicError(14)        # 99999: more than a word holds
            i = m.end()                     # 0, 10000: taken as a missing item
            m = None
        if m:
            if after_empty:
                bare, after_empty = number, False
            else:
                lines.append(number)
            i = m.end()
            if i == len(items):
                return tuple(lines), bare
            if items[i] != ",":
                raise BasicError(14)
            i += 1
        elif empty_allowed:
            empty_allowed = False
            lines.append(EMPTY_ITEM)
            if items[i:i + 1] != ",":
                raise BasicError(14)
            i += 1
            after_empty = True
        else:
            raise BasicError(4)

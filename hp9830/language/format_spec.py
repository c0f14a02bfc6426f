"""FORMAT lines of the 11272B Extended I/O ROM, checked and parsed when the line is stored.

``parse_format`` turns the text after the keyword FORMAT into a ``FormatSpec``; the
entry-time checks raise ``BasicError`` with the firmware's error number.  How a WRITE
lays values out through a spec is the machine's business (``machine/format_spec.py``).
"""
from __future__ import annotations

import re
from typing import Union

from .nodes import dataclass
from ..numbers.errors import BasicError

IMPROPER_FORMAT = 32  # improper FORMAT specification (entry)
MISSING_INTEGER = 4
MISSING_COMMA = 14
NO_CLOSING_QUOTE = 20
#: the largest repeat count, width or decimal count accepted: F9999.2, 9999X, 9999"A" and
#: F5.9999 are taken, F10000.2, 10000X, F5.10000 ERROR 4 (firmware probes
#: tests/firmware/entry/ee_limits, ee_format_limits)
MAX_FORMAT_INTEGER = 9999


@dataclass(frozen=True)
class NumericField:
    """``Fw.d`` (kind "F"), ``Ew.d`` (kind "E") or ``B`` (one byte, kind "B")."""

    kind: str
    width: int = 0
    decimals: int = 0


@dataclass(frozen=True)
class Literal:
    """Text sent as it stands: ``"text"``, ``n"text"`` and ``nX`` (n blanks)."""

    text: str


@dataclass(frozen=True)
class NewLine:
    """``/``: end the current printer line."""


FormatItem = Union[NumericField, Literal, NewLine]


@dataclass(frozen=True)
class FormatSpec:
    """A parsed FORMAT line: ``items`` with repeat counts expanded, ``text`` as stored."""

    items: tuple[FormatItem, ...]
    text: str

    @property
    def has_field(self) -> bool:
        return any(isinstance(item, NumericField) for item in self.items)


class _Scanner:
    """Reads FORMAT text; blanks outside quotes are ignored, letters upper-cased."""

    def __init__(self, text: str) -> None:
        self.chars: list[str] = []
        quoted = False
        for ch in text:
            if ch == '"':
                quoted = not quoted
            if quoted or ch == '"':
                self.chars.append(ch)
            elif not ch.isspace():
                self.chars.append(ch.upper())
        self.pos = 0

    def peek(self) -> str:
        return self.chars[self.pos] if self.pos < len(self.chars) else ""

    def take(self) -> str:
        ch = self.peek()
        self.pos += 1
        return ch

    def integer(self) -> int | None:
        start = self.pos
        while self.peek() in "0123456789" and self.peek():
            self.pos += 1
        if self.pos == start:
            return None
        # the digits are gathered in a 16-bit word: a product by ten past 32767 is ERROR 4,
        # but the digit added after it is not checked, so 32768 and 32769 are read as
        # negative numbers (F5.32768 is then ERROR 14, F32768.2 ERROR 4: a width must be 1
        # or more; probe tests/firmware/entry/ee_format_limits)
        value = 0
        for digit in self.chars[start:self.pos]:
            if value * 10 > 32767:
                raise BasicError(MISSING_INTEGER)
            value = value * 10 + int(digit)
        if value > 32767:
            value -= 65536
        if value > MAX_FORMAT_INTEGER:
            raise BasicError(MISSING_INTEGER)    # ERROR 4: integer out of range
        return value


def parse_format(text: str) -> FormatSpec:
    """Parse the text after FORMAT, e.g. ``4X,F10.5,4X,F10.5`` or ``45"*"``.

    Errors (as the firmware reports them at entry): 32 for an unknown or
    incomplete specification, an empty FORMAT, a trailing comma or parentheses;
    14 for two specifications without a comma; 4 for a missing field width or
    decimal count (``F.2``); 20 for an unclosed literal.
    """
    scan = _Scanner(text)
    items: list[FormatItem] = []
    while True:
        items.extend(_parse_item(scan))
        if scan.peek() == "":
            break
        if scan.take() != ",":
            raise BasicError(MISSING_COMMA)
        if scan.peek() == "":
            raise BasicError(IMPROPER_FORMAT)
    return FormatSpec(tuple(items), _stored_text("".join(scan.chars)))


def _stored_text(text: str) -> str:
    """The FORMAT as LIST shows it: its counts are stored as numbers, so leading zeros
    go (``F01.0`` lists as ``F1.0``, ``001X`` as ``1X``: probe entry/ee_format_limits)."""
    parts = text.split('"')
    parts[0::2] = [re.sub(r"\d+", lambda m: str(int(m.group())), part) for part in parts[0::2]]
    return '"'.join(parts)


def _parse_item(scan: _Scanner) -> list[FormatItem]:
    count = scan.integer()
    repeat = 1 if count is None else count
    if repeat < 1:
        raise BasicError(MISSING_INTEGER)   # 0F5.1, 0X (probe entry/ee_random2)
    ch = scan.take()
    if ch in ("F", "E"):
        width = scan.integer()
        if width is None or width < 1:
            raise BasicError(MISSING_INTEGER)   # F.2, F0.0, E0.0
        if scan.take() != ".":
            raise BasicError(IMPROPER_FORMAT)
        decimals = scan.integer()
        if decimals is None:
            raise BasicError(MISSING_INTEGER)
        if decimals < 0:
            raise BasicError(MISSING_COMMA)
        return [NumericField(ch, width, decimals)] * repeat
    if ch == "X":
        return [Literal(" " * repeat)]
    if ch == '"':
        body: list[str] = []
        while scan.peek() != '"':
            if scan.peek() == "":
                raise BasicError(NO_CLOSING_QUOTE)
            body.append(scan.take())
        scan.take()
        return [Literal("".join(body) * repeat)]
    if ch == "/":
        return [NewLine()] * repeat
    if ch == "B":
        return [NumericField("B")] * repeat
    raise BasicError(IMPROPER_FORMAT)

"""Number output and PRINT line layout of the HP 9830A mainframe.

``format_number`` renders a value the way PRINT, DISP, MAT PRINT and keyboard
results show it (STANDARD, FIXED n, FLOAT n).  ``PrintLayout`` builds printed
lines item by item: the 15-column comma zones, the semicolon field rule for
numbers, TAB, and the 72-column line of the firmware.
"""
from __future__ import annotations

from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Context, Decimal
from typing import Callable

from ..numbers import TRUNCATE

#: Enough precision for quantizing any 12-digit value of exponent -99..+99.
QUANTIZE = Context(prec=300, rounding=ROUND_HALF_UP)
_E_MAX = 99


@dataclass(frozen=True)
class NumberFormat:
    """A number output mode: ``kind`` is "STANDARD", "FIXED" or "FLOAT"; ``digits`` is n."""

    kind: str
    digits: int = 0


STANDARD = NumberFormat("STANDARD")


def format_number(x: Decimal, fmt: NumberFormat = STANDARD) -> str:
    """The text of ``x`` as PRINT/DISP shows it: sign position (blank or '-') and digits."""
    x = TRUNCATE.plus(Decimal(x))
    if fmt.kind == "FIXED":
        return _fixed_text(x, fmt.digits)
    if fmt.kind == "FLOAT":
        return _sign(x) + e_body(abs(x), fmt.digits)
    if fmt.kind == "STANDARD":
        return _standard_text(x)
    raise ValueError(f"unknown number format {fmt.kind!r}")


def _sign(x: Decimal) -> str:
    return "-" if x < 0 else " "


def e_body(a: Decimal, decimals: int) -> str:
    """``a`` (>= 0) as mantissa with ``decimals`` decimals, 'E', sign, two exponent digits.

    A result that rounds past E+99 is held at the largest printable mantissa
    (9.99999E+99), as the firmware prints 9.99999999999E99.
    """
    quantum = Decimal(1).scaleb(-decimals)
    if a == 0:
        mantissa, exp = Decimal(0).quantize(quantum), 0
    else:
        exp = a.adjusted()
        mantissa = QUANTIZE.quantize(a.scaleb(-exp), quantum)
        if mantissa >= 10:
            exp += 1
            mantissa = QUANTIZE.quantize(a.scaleb(-exp), quantum)
        if exp > _E_MAX:
            exp = _E_MAX
            mantissa = Decimal(10) - quantum
    sign = "-" if exp < 0 else "+"
    return f"{mantissa:f}E{sign}{abs(exp):02d}"


def _fixed_text(x: Decimal, n: int) -> str:
    """FIXED n: n decimals, half away from zero; from 1E12 up the FLOAT n form."""
    a = abs(x)
    if a >= Decimal("1E12"):
        return _sign(x) + e_body(a, n)
    return _sign(x) + format(QUANTIZE.quantize(a, Decimal(1).scaleb(-n)), "f")


def _standard_text(x: Decimal) -> str:
    """STANDARD: fixed notation for 0.01 <= |x| with at most 10 integer digits, else E.

    How many digits are shown is read off the first 10 digits m1..m10 of the 12-digit
    mantissa alone: their trailing zeros are dropped (7595.51038068 -> 7595.51038,
    0.500000000006 -> 0.5, 100.0000009 -> 100.0000009; firmware probe
    tests/firmware/numbers/fmt_standard_digits).  The value is then
    rounded half away from zero at that digit, within at most 9 decimals and 10
    digit positions (a leading '0.' takes one); zeros produced by the rounding
    stay (0.499999999999 -> 0.500000000), unless the carry adds an integer digit:
    the rounded value, a power of ten, is then printed afresh (9.99999999999 -> 10).
    """
    if x == 0:
        return " 0"
    a = abs(x)
    exp = a.adjusted()
    if a < Decimal("0.01") or exp >= 10:
        return _sign(x) + e_body(a, 5)
    head = "".join(map(str, a.as_tuple().digits))[:10]
    significant = len(head.rstrip("0")) or 1
    needed = max(0, significant - 1 - exp)
    available = 9 - max(exp, 0)
    decimals = min(needed, available)
    rounded = QUANTIZE.quantize(a, Decimal(1).scaleb(-decimals))
    if rounded.adjusted() > exp and (exp >= 0 or rounded >= 1):
        return format_number(rounded.copy_sign(x).normalize())
    return _sign(x) + format(rounded, "f")


def semicolon_field(length: int) -> int:
    """Width of a number's field before ';': the smallest multiple of 3 >= length + 2."""
    return 3 * -(-(length + 2) // 3)


class PrintLayout:
    """Builds PRINT lines (also DISP, MAT PRINT rows and LABEL (*) text).

    Feed the items of a statement in order: ``number``/``string``/``tab`` for
    items, ``separator`` for ',' ';' or '' (juxtaposition), then ``end``.
    A separator pads the item before it; an item that would run past ``width``
    starts a new line (items are never split).  Padding may reach one column
    past ``width`` (73 characters, as the firmware sends).  Each finished line
    goes to ``emit`` without its line end.
    """

    ZONE = 15

    def __init__(self, width: int = 72, emit: Callable[[str], None] | None = None,
                 raw: Callable[[int, str], None] | None = None,
                 sink: Callable[[str], None] | None = None) -> None:
        self.width = width
        self._emit = emit if emit is not None else (lambda line: None)
        #: where bytes that take no column go (``Printer.raw_at``; None: nowhere)
        self._raw = raw
        #: receives every character added to the line as it is added (PRINT sends the
        #: characters it builds in the display buffer to the printer)
        self.sink = sink
        self._line = ""
        #: where column 0 is in ``_line``: LIN 0 returns the carriage with the line kept
        #: (the origin moves to its end), a negative LIN feeds lines with the carriage
        #: where it stands (the origin goes below 0)
        self._origin = 0
        self._number_start: int | None = None
        self._number_length = 0
        self._held = False
        self._after_tab = False

    @property
    def pending(self) -> str:
        """The text of the line being built, as the display shows it: from the last
        carriage return on (``DISP "ABC";LIN 0;"DEF"`` shows DEF; probe lin_carriage)."""
        return self._line[self._origin:] if self._origin > 0 else self._line

    @property
    def column(self) -> int:
        """The next print column (0-based): the carriage's, which LIN may have moved
        apart from the length of the line."""
        return len(self._line) - self._origin

    def _place(self, text: str) -> int:
        self._held = self._after_tab = False
        if self.column > 0 and self.column + len(text) > self.width:
            self._emit(self._line)
            self._line = ""
            self._origin = 0
        start = self.column
        self._line += text
        if self.sink is not None:
            self.sink(text)
        return start

    def _pad_to(self, column: int) -> None:
        column = min(column, self.width + 1)
        if column > self.column:
            blanks = " " * (column - self.column)
            if self.sink is not None:
                self.sink(blanks)
            self._line += blanks

    def route(self, width: int, emit: Callable[[str], None],
              sink: Callable[[str], None] | None) -> None:
        """Where the line goes from now on (the display buffer serves PRINT and DISP)."""
        self.width, self._emit, self.sink = width, emit, sink

    def send(self, text: str) -> None:
        """Characters put on the line as they are, with no layout rule (the printer's line
        receiving what a PRINT built in the display buffer)."""
        self._line += text

    def overlay(self, text: str) -> None:
        """The line becomes ``text``, which the printer does not get (an error message the
        firmware writes into the display buffer in the middle of a PRINT)."""
        self._line = text
        self._origin = 0
        self._number_start = None

    def take(self) -> str:
        """The line so far, which is then empty (WRITE goes on from it)."""
        text, self._line = self._line, ""
        self._origin = 0
        self._number_start = None
        return text

    def number(self, text: str) -> None:
        """A number as ``format_number`` gives it."""
        self._number_start = self._place(text)
        self._number_length = len(text)

    def string(self, text: str) -> None:
        """A string: no sign position, no padding after it."""
        self._place(text)
        self._number_start = None

    def tab(self, column: int) -> None:
        """TAB(column): move right to ``column``; a column already passed does nothing.

        A column beyond the line's width ends the line as it stands (no blanks added) and
        the next item starts the new line at column 0 (firmware probe ``tab_beyond``:
        ``TAB(72);"X"`` pads to 72 and X wraps, ``TAB(73);"X"`` prints an empty line).
        A ',' or ';' right after a TAB does not move (``TAB(5),"X"`` puts X in column 5,
        probe ``tab_separators``).
        """
        self._number_start = None
        self._after_tab = True
        if column > self.width or self.column > self.width:
            # so does any TAB once a separator has padded the line past the width
            # (TAB(33) there ends the line, a TAB(79) after it prints an empty line:
            # firmware probes printing/print_past_width, layout_random)
            self._emit(self._line)
            self._line = ""
            self._origin = 0
            return
        self._pad_to(column)

    def send_raw(self, data: str) -> None:
        """Bytes sent to the device as they are (WBYTE): no column, no padding."""
        if self._raw is not None:
            self._raw(self.column, data)

    def hold_separator(self) -> None:
        """The separator after this item does not move the carriage (SPA, LIN)."""
        self._held = True

    def separator(self, sep: str) -> None:
        """';' or '' pads a number's field; ',' pads it too, then moves to the next
        15-column zone start."""
        if self._held or self._after_tab:
            self._held = self._after_tab = False
            self._number_start = None
            return
        if sep == ",":
            # a number's field (the ';' padding) is laid down first, then the zone is
            # the next one after it: a 14-character FIXED 11 number takes two zones
            # (firmware probe tests/firmware/printing/std_fixed_zones)
            if self._number_start is not None:
                self._pad_to(self._number_start + semicolon_field(self._number_length))
            self._pad_to(-(-self.column // self.ZONE) * self.ZONE)
        elif sep in (";", ""):
            if self._number_start is not None:
                self._pad_to(self._number_start + semicolon_field(self._number_length))
        else:
            raise ValueError(f"unknown PRINT separator {sep!r}")
        self._number_start = None

    def end(self, open_: bool) -> None:
        """End of the statement: emit the line unless it ended with a separator (``open_``)."""
        self._number_start = None
        self._held = self._after_tab = False
        if not open_:
            self._emit(self._line)
            self._line = ""
            self._origin = 0

    def flush(self) -> None:
        """Emit the pending line if it holds any characters."""
        if self._line:
            self.terminate()

    def terminate(self) -> None:
        """End the line now, even an empty one: what an error inside a PRINT list does.

        The firmware sends CR LF first (``rt_err_in_print`` prints ``A``;
        ``print_std_negzero`` prints an empty line for an error before any item).
        """
        self._emit(self._line)
        self._line = ""
        self._origin = 0
        self._number_start = None

    def carriage_return(self) -> None:
        """The carriage goes back to column 0; the line is not printed and goes on
        (LIN 0: ``"ABC";LIN 0;TAB 2;"Z"`` prints ``ABC  Z``; firmware probe lin_carriage)."""
        self._origin = len(self._line)
        self._number_start = None

    def line_feed(self) -> None:
        """The line is printed and the paper moves on; the carriage stays in its column
        and the display keeps its line, going on from there (a negative LIN:
        ``"N";LIN -1,SPA 2;"O","P"`` prints O in column 2 but P in 14, the zone the
        carriage reaches from column 4; ``DISP A$,C$,LIN -3;1/3`` shows the number in
        column 30 of the line; firmware probes lin_carriage, print_strings_4)."""
        self._emit(self._line)          # the printer's line; the display keeps showing it
        self._number_start = None

    def mat_print(self, rows: list[list[str | None]], packed: bool) -> bool:
        """MAT PRINT of one matrix: see ``mat_print_lines``; lines go to ``emit``.  An
        element never set (None) stops it there, the elements before it printed, and
        False is returned (the caller's ERROR 40)."""
        sep = ";" if packed else ","
        for row in rows:
            for text in row:
                if text is None:
                    return False
                self.number(text)
                self.separator(sep)
            self.end(False)
            self._emit("")
        self._emit("")
        return True


def mat_print_lines(rows: list[list[str]], packed: bool) -> list[str]:
    """The printer lines of ``MAT PRINT A`` (``packed=False``) or ``MAT PRINT A;`` (True).

    ``rows`` holds the formatted numbers (``format_number``) row by row; a
    column vector or a 1-dimensional array is passed as one element per row.
    Every element is followed by the comma (or semicolon) padding, each row by
    an empty line, and the matrix by one more empty line; rows wider than the
    line wrap as in PRINT.
    """
    lines: list[str] = []
    PrintLayout(emit=lines.append).mat_print(rows, packed)
    return lines

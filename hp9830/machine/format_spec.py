"""WRITE (select code, line) output through a FORMAT line (11272B Extended I/O ROM).

``write_lines`` lays a WRITE list out through a ``FormatSpec`` (parsed when the FORMAT
line was stored, ``language/format_spec.py``); ``format_label`` gives the text LABEL (n)
draws.
"""
from __future__ import annotations

from decimal import Decimal

from ..language.format_spec import FormatItem, FormatSpec, Literal, NewLine, NumericField
from .formatting import QUANTIZE, e_body, format_number
from ..numbers import TRUNCATE



def format_field(field: NumericField, value: Decimal) -> str:
    """One numeric field's text: exactly ``field.width`` characters for F and E.

    F: fixed point rounded half away from zero, right-justified, a sign
    position always reserved (a negative value rounding to zero keeps '-');
    if the fixed form does not fit but the E form with the same decimals does,
    the E form; otherwise the field is filled with '$'.  E: sign position,
    mantissa with ``decimals`` decimals, E, sign, two digits; '$' if too wide.
    B: the character whose code is the value rounded to an integer, modulo 256
    (66.7 sends C, 321 and -191 send A: firmware probe tests/firmware/writing/write_forms);
    a value beyond a 16-bit integer (60337, -5.8E4, 5E6) sends code 0 (write_forms_random).
    """
    value = TRUNCATE.plus(Decimal(value))
    sign = "-" if value < 0 else " "
    if field.kind == "B":
        code = int(QUANTIZE.quantize(value, Decimal(1)))
        return chr(code % 256 if -32768 <= code <= 32767 else 0)
    if field.decimals + 2 > field.width:        # not even "0." and the decimals fit
        return "$" * field.width
    candidates = [sign + e_body(abs(value), field.decimals)]
    if field.kind == "F":
        fixed = QUANTIZE.quantize(abs(value), Decimal(1).scaleb(-field.decimals))
        candidates.insert(0, sign + format(fixed, "f"))
    for text in candidates:
        if len(text) <= field.width:
            if text is candidates[-1] and _mantissa_carries(abs(value), field.decimals):
                # the rounding carries into a new digit (9.99995 -> 1.0000E+01): the
                # firmware sends the field's leading blanks twice, so the field is wider
                # by them (E12.4 gives 13 characters, E13.4 15, E11.4 11; firmware probe
                # tests/firmware/writing/write_e_carry); so does an F field that fell
                # back to the E form (999999999.995 in F12.2: 15 characters, write_forms)
                return " " * (field.width - len(text)) + text.rjust(field.width)
            return text.rjust(field.width)
    return "$" * field.width


def _mantissa_carries(a: Decimal, decimals: int) -> bool:
    """Whether ``a``'s mantissa rounded to ``decimals`` decimals reaches 10."""
    if a == 0:
        return False
    quantum = Decimal(1).scaleb(-decimals)
    return QUANTIZE.quantize(a.scaleb(-a.adjusted()), quantum) >= 10


def write_lines(
    spec: FormatSpec,
    values: list[Decimal | str],
    *,
    pending: str = "",
) -> list[str]:
    """The printer lines ``WRITE (15,n) values`` sends through ``spec``.

    Fields and literals are used left to right; literals and X reached on the
    way are emitted; '/' ends a line.  After the last value the scan goes on
    emitting literals up to the next numeric field or the end of the FORMAT.
    A list longer than the FORMAT ends the line and uses the FORMAT again from
    its start.  A string value is copied once the literals up to the next
    field are sent, and uses no field.  ``pending`` is text an earlier
    ``WRITE ...;`` left on the line.  The last element returned is the current
    line: print it, or, when the WRITE ends with ';', keep it and pass it back
    as ``pending`` next time.  A FORMAT with no numeric field sends its literals
    once, then the values as they stand.
    """
    lines: list[str] = []
    line = pending
    pos = 0
    items = spec.items
    for value in values:
        if not spec.has_field:
            # no numeric field: the literals are sent once, then each value as it
            # stands, a number in the STANDARD form (FORMAT "A",/,"B" and WRITE 1:
            # "A" and "B 1"; firmware probe tests/firmware/writing/write_forms)
            while pos < len(items):
                line = _apply(items[pos], line, lines)
                pos += 1
            line += value if isinstance(value, str) else format_number(value)
            continue
        if isinstance(value, str):
            # the literals up to the next field are sent, then the string, which uses
            # no field (FORMAT "[",F6.2,"]" and "AB",1,"CD": [AB  1.00] and [CD)
            while True:
                if pos == len(items):
                    lines.append(line)
                    line, pos = "", 0
                if isinstance(items[pos], NumericField):
                    break
                line = _apply(items[pos], line, lines)
                pos += 1
            line += value
            continue
        while True:
            if pos == len(items):
                lines.append(line)
                line, pos = "", 0
            item = items[pos]
            pos += 1
            if isinstance(item, NumericField):
                line += format_field(item, value)
                break
            line = _apply(item, line, lines)
    while pos < len(items) and not isinstance(items[pos], NumericField):
        line = _apply(items[pos], line, lines)
        pos += 1
    lines.append(line)
    return lines


def _apply(item: FormatItem, line: str, lines: list[str]) -> str:
    """Emit a literal or '/' at the end of ``line``; returns the new current line."""
    if isinstance(item, NewLine):
        lines.append(line)
        return ""
    assert isinstance(item, Literal)
    return line + item.text


def format_label(spec: FormatSpec, values: list[Decimal | str]) -> str:
    """The text ``LABEL (n) values`` draws: exactly what WRITE would print.

    Lines (from '/' or a reused FORMAT) are joined with "\\n"; blanks of the
    fields are part of the text (they move the pen one character space).
    """
    return "\n".join(write_lines(spec, values))

"""Numbers typed by the user: program constants, DATA items, INPUT answers, VAL strings."""
from __future__ import annotations

import re
from decimal import Decimal

from .errors import BasicError
from .value import MAX_EXPONENT, MIN_EXPONENT, ZERO, truncate

#: the machine's number syntax (typed constants, INPUT answers, DATA, VAL)
NUMBER_SYNTAX = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:E[+-]?[0-9]+)?")


def constant(text: str) -> Decimal:
    """The value of a number written in the machine's syntax: 12 significant digits kept,
    the rest dropped.  ValueError if it is not such a number, OverflowError if its
    exponent is outside -99..+99 where its leading digit stands -- for a zero too, as
    the number reader takes it (``DATA 0E100`` is taken, ``0E-99``, ``0.0E-98`` and
    ``0E101`` are ERROR 11: firmware probe tests/firmware/entry/ee_zeros_subscripts1)."""
    text = text.strip().upper()
    if not NUMBER_SYNTAX.fullmatch(text):
        raise ValueError(f"not a number: {text!r}")
    mantissa, _, exponent = text.lstrip("+-").partition("E")
    whole, _, fraction = mantissa.partition(".")
    if not MIN_EXPONENT <= int(exponent or 0) + _leading_place(whole.lstrip("0"), fraction) <= MAX_EXPONENT:
        raise OverflowError(text)
    exact = Decimal(text)
    return truncate(exact) if exact else ZERO


def _leading_place(whole: str, fraction: str) -> int:
    """Where a number's leading digit stands, as a power of ten before its exponent: the
    whole part's digits (leading zeros dropped), else the point less the fraction's
    leading zeros -- all of them, for a zero (0.00 stands at -3)."""
    if whole:
        return len(whole) - 1
    return -1 - (len(fraction) - len(fraction.lstrip("0")) if fraction.strip("0") else len(fraction))


#: the errors of a malformed number: its exponent (none after the E, or its value outside
#: -99..99), a second decimal point, a sign not followed by a number
EXPONENT_ERROR, TWO_POINTS, SIGN_ERROR = 11, 12, 13
_DIGITS = frozenset("0123456789")


def scan_number(text: str) -> Decimal | None:
    """The number at the start of ``text`` as the firmware's number reader takes it: an
    INPUT answer and a VAL string alike (firmware probes ``tests/firmware/scanning``).

    Blanks anywhere are dropped (``1 2`` is 12, ``1E- 2`` 1E-2); a sign, digits with at
    most one point (``.`` alone, ``-.`` and ``.E5`` are 0), an optional exponent; what
    follows is ignored (``5X`` and ``1+2`` are 5 and 1, ``1E2E3`` 100, ``1.5E2.5`` 150).
    Twelve digits are kept, the rest dropped.  None when the text does not begin with a
    number (``E5``, ``X5``, ``PI``, the empty text).  ``BasicError`` 11 for an E without
    digits (``1E``, ``5E+X``) or an exponent outside -99..99 -- taken where the leading
    digit stands, for a zero too, whose digits after the point count as leading zeros
    (``0E100`` is 0, ``0E200``, ``0E-99`` and ``0.00E-98`` are ERROR 11) --, 12 for a
    second point (``1.2.3``), 13 for a sign without a number (``-``, ``--1``, ``+-1``).
    """
    text = "".join(text.split()).upper()
    i = 1 if text[:1] in ("+", "-") else 0
    negative = text[:1] == "-"
    if not (text[i:i + 1] in _DIGITS or text[i:i + 1] == "."):
        if i:
            raise BasicError(SIGN_ERROR)
        return None
    whole_start = i
    while text[i:i + 1] in _DIGITS:
        i += 1
    whole = text[whole_start:i].lstrip("0")
    fraction = ""
    if text[i:i + 1] == ".":
        i += 1
        start = i
        while text[i:i + 1] in _DIGITS:
            i += 1
        fraction = text[start:i]
        if text[i:i + 1] == ".":
            raise BasicError(TWO_POINTS)
    written = 0
    if text[i:i + 1] == "E":
        j = i + 1
        exponent_sign = -1 if text[j:j + 1] == "-" else 1
        if text[j:j + 1] in ("+", "-"):
            j += 1
        start = j
        while text[j:j + 1] in _DIGITS:
            j += 1
        if j == start:
            raise BasicError(EXPONENT_ERROR)
        written = exponent_sign * int(text[start:j])
    if not MIN_EXPONENT <= written + _leading_place(whole, fraction) <= MAX_EXPONENT:
        raise BasicError(EXPONENT_ERROR)
    digits = (whole + fraction).lstrip("0")
    if not digits:
        return ZERO
    exact = Decimal(f"{'-' if negative else ''}{whole or '0'}.{fraction or '0'}E{written}")
    return truncate(exact)

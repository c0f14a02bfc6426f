"""Numbers typed by the user: program constants, DATA items, INPUT answers, VAL strings."""
from __future__ import annotations

import re
from decimal import Decimal

from .value import MAX_EXPONENT, MIN_EXPONENT, ZERO, truncate

#: the machine's number syntax (typed constants, INPUT answers, DATA, VAL)
NUMBER_SYNTAX = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:E[+-]?[0-9]+)?")


def constant(text: str) -> Decimal:
    """The value of a number written in the machine's syntax: 12 significant digits kept,
    the rest dropped.  ValueError if it is not such a number, OverflowError if its
    exponent is outside -99..+99."""
    text = text.strip().upper()
    if not NUMBER_SYNTAX.fullmatch(text):
        raise ValueError(f"not a number: {text!r}")
    exact = Decimal(text)
    if not exact:
        return ZERO
    if not MIN_EXPONENT <= exact.adjusted() <= MAX_EXPONENT:
        raise OverflowError(text)
    return truncate(exact)


def leading_constant(text: str) -> Decimal:
    """VAL: the number at the start of a string ('542X' -> 542); ValueError if none."""
    match = NUMBER_SYNTAX.match(text.strip().upper())
    if match is None:
        raise ValueError(f"no number at the start of {text!r}")
    return constant(match.group())

"""A machine value seen as the arithmetic unit holds it: sign, 12-digit mantissa, exponent.

The function routines of the firmware work on the mantissa digits as a fixed-point
register (12 decimal digits, ``R`` standing for R/10^12); Python integers hold such a
register exactly.  ``parts`` and ``value`` convert between a machine value and
(negative, M, e) with 10^11 <= M < 10^12 and value = +-M * 10^(e-11).
"""
from __future__ import annotations

from decimal import Context, Decimal

from .value import QUANTUM

#: one register: 12 digits; ``UNIT`` is the mantissa of 1 (1.00000000000)
FULL = 10 ** 12
UNIT = 10 ** 11
_EXACT = Context(prec=40, Emax=999999, Emin=-999999, traps=[])
_scaleb = _EXACT.scaleb
#: x * 10^k, exactly
scaleb = _scaleb
#: below this a mantissa times a power of ten is exact in any context of 25 digits or
#: more (the thread's context the arithmetic unit needs, see ``arithmetic``)
_SHORT = 10 ** 24

# Decimal's operators are several times cheaper than its methods and its constructor from
# an int: a conversion multiplies by a power of ten from ``QUANTUM``.  The product of a
# value of at most 12 digits (or of a Python int below 10^24) by 10^k is exact in the
# thread's context of 25 or more digits, so it is the same number scaleb gives.


def parts(x: Decimal) -> tuple[bool, int, int]:
    """(negative, mantissa, exponent) of a non-zero value of at most 12 digits."""
    e = x.adjusted()
    power = QUANTUM.get(11 - e)
    m = int(x * power) if power is not None else int(_scaleb(x, 11 - e))
    return (m < 0, -m if m < 0 else m, e)


def value(negative: bool, mantissa: int, exponent: int) -> Decimal:
    """The value +-mantissa * 10^(exponent-11) (the mantissa may have any length)."""
    if not mantissa:
        return Decimal(0)
    if -_SHORT < mantissa < _SHORT and -249 < exponent < 260:
        return QUANTUM[exponent - 11] * (-mantissa if negative else mantissa)
    return _scaleb(Decimal(-mantissa if negative else mantissa), exponent - 11)

"""SQR as the firmware computes it: the digit-by-digit square root in 12-digit registers.

The ROM routine is the "times five" method of HP's calculators.  The radicand's mantissa
times five, shifted right one digit (odd exponent) or two (even exponent) and rounded on
the last digit shifted out, is the remainder register R.  The root is built in a second
register as digits followed by a marker 5; for each root digit the routine subtracts
``root digits, counting digit, 5`` from R while that leaves R positive, counting up, then
shifts R left one digit and moves the 5 one place right.  A remainder that becomes exactly
zero ends the root at once (so exact squares come out exact).

The root register has 12 digits, the first one zero, and the last two root digits lie
beyond it: while they are found the subtrahend loses its 5 and then its counting digit,
so the 11th and 12th digits of a long root are only approximately right
(SQR(1.0003913919E-26) = 1.00019567685E-13 where the true root is 1.000195676...E-13
...7684...).  The first ten digits are those of the exact integer square root, found
here with ``math.isqrt``; the last two are computed as the registers do.
"""
from __future__ import annotations

from decimal import Decimal
from math import isqrt

from .errors import BasicError
from .registers import FULL, scaleb as _scaleb
from .value import QUANTUM, ZERO

#: the register's capacity as a float (the last digits are worked out in floats)
_FULL = float(FULL)

# The conversions multiply by powers of ten (``QUANTUM``): exact for these short values in
# the thread's context (see ``registers``) and several times cheaper than scaleb.


def square_root(x: Decimal) -> Decimal:
    """SQR(x) as the firmware's digits come out: 0 for 0, ERROR 52 for x < 0."""
    if not x:
        return ZERO
    if x.is_signed():
        raise BasicError(52)
    e = x.adjusted()
    exponent = e >> 1
    if -199 <= e <= 199:                # any product of two machine values
        m = int(x * QUANTUM[11 - e])
    else:
        m = int(_scaleb(x, 11 - e))
    # the radicand times five, shifted one digit (odd exponent) or two, rounded: R0 =
    # (5m + 5) // 10 = (m + 1) // 2, or (5m + 50) // 100 = (m + 10) // 20
    t = ((m + 1) >> 1 if e & 1 else (m + 10) // 20) * 200000000
    # the first ten root digits (register positions 2-11): exact
    q = isqrt(t)
    r = t - q * q
    if not r:                                   # exact: the routine stopped early
        root = q * 100
    else:
        # the last two digits in floats: every quantity below is a whole number under
        # 2^53 (r <= 100q < 10^12, b < 10^11), so each float operation is exact
        r = float(r * 50)
        b = float(q * 10)
        # 11th digit: the marker 5 has left the register; the subtrahend is q*10 + count,
        # so c subtractions take c*b + c(c-1)/2, each allowed while it leaves the rest
        # positive
        c = (r - 1.0) // b
        if c > 9.0:
            c = 9.0
        taken = c * b + c * (c - 1.0) * 0.5
        while c and taken >= r:
            c -= 1.0
            taken = c * b + c * (c - 1.0) * 0.5
        r -= taken
        x = b + c
        if x == r:
            root = int(x) * 10
        else:
            r *= 10.0                           # the shift out of the 12-digit register
            if r >= _FULL:
                r -= _FULL
            # 12th digit: the counting digit is outside the register as well: subtrahend x
            c = (r - 1.0) // x
            if c > 9.0:
                c = 9.0
            root = int(x * 10.0 if r - c * x == x else x * 10.0 + c)
    if -199 <= e <= 199:
        return QUANTUM[exponent - 11] * root
    return _scaleb(Decimal(root), exponent - 11)

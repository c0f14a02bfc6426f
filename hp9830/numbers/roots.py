"""SQR as the firmware computes it: the digit-by-digit square root in 12-digit registers.

The ROM routine is the "times five" method of HP's calculators.  The radicand's mantissa
times five, shifted right one digit (odd exponent) or two (even exponent) and rounded on
the last digit shifted out, is the remainder register R.  The root is built in a second
register as digits followed by a marker 5; for each root digit the routine subtracts
``root digits, counting digit, 5`` from R while that leaves R positive, counting up, then
shifts R left one digit and moves the 5 one place right.  A remainder that becomes exactly
zero ends the root at once (so exact squares come out exact).

The root register has 12 digits, the first one zero, and the last two root digits lie
beyond it: while they are found the subtrahend loses its 5 and then its counting digit.
The first ten digits are those of the exact integer square root of the rounded radicand;
the last two are computed as the registers do (``_register_tail``).

The registers' shortened subtrahends take less than the exact ones, by at most c/2 units
for the 11th digit (c <= 9 its count) and d^2/20 + 5c for the 12th, so their digits differ
from the exact root's only where the exact remainder lies within a thousand units of the
next square: with T the rounded radicand scaled to 12 root digits and Q = isqrt(T), the
routine's root is Q whenever (Q+1)^2 - T > 1000 (``square_root``'s one-step case; the
tests check it against the register routine near every kind of boundary).  The long root
of 1.0003913919E-26 is 1.00019567685E-13 where the true root is 1.000195676...84...: the
radicand was rounded first.
"""
from __future__ import annotations

from decimal import Decimal
from math import isqrt, sqrt

from .errors import BasicError
from .registers import FULL, scaleb as _scaleb
from .value import QUANTUM, ZERO

#: within this many units of the next square the registers' last digits may differ from
#: the exact root's (the bound is 9^2 + 100*9 = 981, see the module's docstring)
_NEAR_SQUARE = 1000

# The conversions multiply by powers of ten (``QUANTUM``): exact for these short values in
# the thread's context (see ``registers``) and several times cheaper than scaleb.


def square_root(x: Decimal) -> Decimal:
    """SQR(x) as the firmware's digits come out: 0 for 0, ERROR 52 for x < 0."""
    e = x.adjusted()
    try:
        m = int(x * QUANTUM[11 - e])        # any product of two machine values
    except KeyError:
        m = int(_scaleb(x, 11 - e))
    if m <= 0:                              # zero (of any exponent), or negative
        if not m:
            return ZERO
        raise BasicError(52)
    # the radicand times five, shifted one digit (odd exponent) or two, rounded: R0 =
    # (5m + 5) // 10 = (m + 1) // 2, or (5m + 50) // 100 = (m + 10) // 20; its root scaled
    # to the routine's 12 digits is that of R0 * 2 * 10^12
    r0 = (m + 1) >> 1 if e & 1 else (m + 10) // 20
    # in floats the root is off by less than 3E-4 (r0 * 2E12 < 2^81, two roundings of
    # 2^-53): a fraction between 0.001 and 0.999 makes int(root) the integer root and puts
    # the next square more than a million units away
    root = sqrt(r0 * 2E12)
    whole = int(root)
    if not 0.001 < root - whole < 0.999:     # next to a square: decided in integers
        t = r0 * 2000000000000
        whole = isqrt(t)
        if t - whole * whole >= (whole << 1) + 1 - _NEAR_SQUARE:
            whole = _register_tail(t // 10000)
    try:
        return QUANTUM[(e >> 1) - 11] * whole
    except KeyError:
        return _scaleb(Decimal(whole), (e >> 1) - 11)


def _register_tail(t: int) -> int:
    """The 12 root digits of the remainder register t as the routine finds them: the first
    ten exact, the 11th with the marker 5 gone from the subtrahend, the 12th with its
    counting digit gone too."""
    q = isqrt(t)
    r = (t - q * q) * 50
    if not r:                                   # exact: the routine stopped early
        return q * 100
    b = q * 10
    # 11th digit: the subtrahend is q*10 + count, so c subtractions take c*b + c(c-1)/2,
    # each allowed while it leaves the rest positive
    c = min((r - 1) // b, 9)
    taken = c * b + (c * (c - 1) >> 1)
    while c and taken >= r:
        c -= 1
        taken = c * b + (c * (c - 1) >> 1)
    r -= taken
    x = b + c
    if x == r:
        return x * 10
    r = r * 10 % FULL                           # the shift out of the 12-digit register
    # 12th digit: the counting digit is outside the register as well: subtrahend x
    c = min((r - 1) // x, 9)
    if r - c * x == x:
        return x * 10
    return x * 10 + c

"""The four operations as the 9830A's firmware performs them, digit for digit.

Read off some 540 firmware sums, differences, products and quotients (``ar_*``) and the
chained cases of ``ar_guard``; each function returns a value of at most 12 digits with
no exponent limit (the caller checks the range).

* **Sum and difference.**  The operand of smaller magnitude is aligned to the larger's
  exponent; one 12 or more places down is dropped whole (``1.5+5E-12`` is 1.5).  The
  exact result is rounded *at the larger operand's last digit* and only then normalised,
  so a cancellation shifts in zeros (``1-0.999999999999`` is 0) and a carry out of the
  top digit truncates the rounded sum (``-7.76337973891E22-2.38773273748E22`` is
  -1.01511124763E23, ``99999999999.4+1.5707963268`` is 100000000001).  A sum rounds half up; a difference rounds a tie towards
  zero (``2-1.5E-11`` is 1.99999999998), as nine's-complement subtraction does.
* **Product.**  The mantissa product (two 12-digit mantissas) is rounded half up on its
  13th digit when it reaches 10, and truncated to 12 digits when it is below 10:
  ``0.0019*272.830048171`` = 0.518377091524, ``4*-0.00879847804489`` = -0.0351939121796.
* **Quotient.**  Truncated to 12 digits: ``1/3`` = 0.333333333333, ``2/3`` = 0.666666666666.
  The divide routine forms 13 quotient digits, the first 0 when the dividend's mantissa is
  the smaller; when the division comes out exact at the 13th digit, that digit is lost
  while the routine pads its last word: ``1.73205080757/2`` = 0.866025403780.

A result beyond the exponent range raises :class:`Recoverable` with the firmware's
substitute (ERROR 100 with +-9.99999999999E99, ERROR 101 with 0); a division by zero is
ERROR 103 with +-9.99999999999E99.
"""
from __future__ import annotations

from decimal import ROUND_DOWN, ROUND_HALF_DOWN, ROUND_HALF_UP, Context, Decimal
from typing import Callable

from .errors import Recoverable
from .registers import parts
from .value import EXACT as _EXACT, HUGE, QUANTUM, ZERO

# The operators below run Decimal's own +, * and quantize in the thread's context, which
# must hold at least 25 digits with no rounding traps: Python's default context (28
# digits) does, and the machine runs inside ``value.WORKING`` (see ``working_context``).


#: 12-digit contexts for the common case, where the firmware's rounding position is the
#: twelfth digit of the exact result: one context operation then does the whole work
_SUM = Context(prec=12, rounding=ROUND_HALF_UP, Emax=999999, Emin=-999999, traps=[])
_DIFFERENCE = Context(prec=12, rounding=ROUND_HALF_DOWN, Emax=999999, Emin=-999999, traps=[])
_CUT = Context(prec=12, rounding=ROUND_DOWN, Emax=999999, Emin=-999999, traps=[])
_ROUNDED = _SUM
# their operations, bound once (a bound method looked up on every call costs a good part
# of a one-step operation)
_sum_add = _SUM.add
_difference_add = _DIFFERENCE.add
_cut_multiply = _CUT.multiply
_rounded_multiply = _ROUNDED.multiply
_cut_divide = _CUT.divide


def _out_of_range(value: Decimal) -> Decimal:
    """``value`` if its exponent is within -99..+99, else the recoverable error."""
    e = value.adjusted()
    if e > 99:
        raise Recoverable(100, -HUGE if value.is_signed() else HUGE)
    if e < -99 and value:
        raise Recoverable(101, ZERO)
    return value


def add(a: Decimal, b: Decimal) -> Decimal:
    """a + b as the firmware adds.

    When the exact sum keeps the larger operand's exponent, rounding at that operand's last
    digit is rounding to 12 digits, which the 12-digit contexts do in one step; a carry,
    a cancellation and the ends of the range take the general way (``aligned_sum``)."""
    if not b:
        return a
    if not a:
        return b
    ea = a.adjusted()
    eb = b.adjusted()
    if ea < eb:
        a, b, ea, eb = b, a, eb, ea
    if ea - eb >= 12:
        return a
    r = _sum_add(a, b) if a.is_signed() == b.is_signed() else _difference_add(a, b)
    if r.adjusted() == ea and -88 <= ea <= 98 and r:
        return r
    return _aligned(a, b, ea, eb)


def aligned_sum(a: Decimal, b: Decimal) -> Decimal:
    """a + b the general way: the smaller operand aligned to the larger's exponent, the
    exact sum rounded at the larger operand's last digit, then normalised."""
    if not b:
        return a
    if not a:
        return b
    ea = a.adjusted()
    eb = b.adjusted()
    if ea < eb:
        a, b, ea, eb = b, a, eb, ea
    return _aligned(a, b, ea, eb)


def _aligned(a: Decimal, b: Decimal, ea: int, eb: int) -> Decimal:
    """``aligned_sum`` of two non-zero operands, a the larger (exponents ea >= eb)."""
    if ea == eb:
        s = a + b
        if not s:
            return ZERO
        if s.adjusted() > ea:
            s = s.quantize(QUANTUM[ea - 10], ROUND_DOWN)
            return _out_of_range(s) if ea > 98 else s
        return _out_of_range(s) if ea < -88 else s
    if ea - eb >= 12:
        return a
    s = a + b
    r = s.quantize(QUANTUM[ea - 11], ROUND_HALF_UP if a.is_signed() == b.is_signed() else ROUND_HALF_DOWN)
    if not r:
        return ZERO
    if r.adjusted() > ea:
        r = r.quantize(QUANTUM[ea - 10], ROUND_DOWN)
    return _out_of_range(r) if ea > 98 or ea < -88 else r


def sub(a: Decimal, b: Decimal) -> Decimal:
    """a - b: the sum with b's sign changed."""
    return add(a, -b)


def mul(a: Decimal, b: Decimal) -> Decimal:
    """a * b as the firmware multiplies.

    The product cut to 12 digits has the exact product's exponent, which tells whether the
    mantissa product reached 10 (then it is formed again, rounded)."""
    r = _cut_multiply(a, b)
    if not r:                       # a factor is zero (a product of others never is)
        return ZERO
    e = r.adjusted()
    if not -98 <= e <= 98:
        return scaled_product(a, b)
    if e > a.adjusted() + b.adjusted():
        return _rounded_multiply(a, b)
    return r


def multiplier(b: Decimal) -> Callable[[Decimal], Decimal]:
    """``a -> mul(a, b)`` for a fixed factor b (a constant of the program), its exponent
    looked at once."""
    if not b:
        return lambda a: ZERO
    eb = b.adjusted()

    def times(a: Decimal) -> Decimal:
        if not a:
            return ZERO
        r = _cut_multiply(a, b)
        e = r.adjusted()
        if not -98 <= e <= 98:
            return scaled_product(a, b)
        if e > a.adjusted() + eb:
            return _rounded_multiply(a, b)
        return r
    return times


def scaled_product(a: Decimal, b: Decimal) -> Decimal:
    """a * b the general way: the exact product rounded or cut at its 12th digit, the
    exponent range checked."""
    if not a or not b:
        return ZERO
    p = a * b
    e = p.adjusted()
    if e > a.adjusted() + b.adjusted():
        r = p.quantize(QUANTUM[e - 11], ROUND_HALF_UP)
        if r.adjusted() > e:
            r = r.quantize(QUANTUM[e - 10], ROUND_DOWN)
    else:
        r = p.quantize(QUANTUM[e - 11], ROUND_DOWN)
    return _out_of_range(r) if e > 98 or e < -98 else r


def div(a: Decimal, b: Decimal) -> Decimal:
    """a / b as the firmware divides: the quotient truncated to 12 digits.

    A quotient whose mantissa is below 1 (the dividend's mantissa the smaller) that is
    exact in 12 digits was exact at the routine's 13th digit, which is lost."""
    if not b:
        raise Recoverable(103, -HUGE if a.is_signed() != b.is_signed() else HUGE)
    if not a:
        return ZERO
    q = _cut_divide(a, b)
    e = q.adjusted()
    if not -98 <= e <= 98:
        return _out_of_range(unranged_quotient(a, b))
    if e < a.adjusted() - b.adjusted() and _EXACT.multiply(q, b) == a:
        return q.quantize(QUANTUM[e - 10], ROUND_DOWN)
    return q


def unranged_quotient(a: Decimal, b: Decimal) -> Decimal:
    """a / b (both non-zero) the general way: 13 quotient digits, 12 kept, no range check
    (the function routines' own quotients, whose results come back into the range)."""
    q = a / b
    e = q.adjusted()
    q = q.quantize(QUANTUM[e - 11], ROUND_DOWN)
    if q.as_tuple().digits[-1]:
        _, ma, _ = parts(a)
        _, mb, _ = parts(b)
        if ma < mb and ma * 10 ** 12 % mb == 0:       # exact at the 13th digit: lost
            q = q.quantize(QUANTUM[e - 10], ROUND_DOWN)
    return q


def compare(a: Decimal, b: Decimal) -> int:
    """-1, 0 or 1 as a is below, equal to or above b: the sign of the firmware's a-b, so
    values closer than the larger one's last digit are equal (1 = 0.999999999999)."""
    if a == b:
        return 0
    if not a or not b or a.is_signed() != b.is_signed() or a.adjusted() == b.adjusted():
        # the difference cannot vanish: one operand is zero, the two add up in magnitude,
        # or they differ by at least one unit of their common last digit
        return 1 if a > b else -1
    try:
        d = add(a, -b)
    except Recoverable:             # beyond the range: the difference's sign is plain
        return 1 if a > b else -1
    return 1 if d > 0 else (-1 if d < 0 else 0)

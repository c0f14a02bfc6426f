"""The four operations as the 9830A's firmware performs them, digit for digit.

Read off some 540 firmware sums, differences, products and quotients (``ar_*``) and the
chained cases of ``ar_guard``; each function returns a value of at most 12 digits with
no exponent limit (the caller checks the range).

* **Sum and difference.**  The operand of smaller magnitude is aligned to the larger's
  exponent; one 12 or more places down is dropped whole (``1.5+5E-12`` is 1.5).  A carry
  out of the top digit is truncated (``-7.76337973891E22-2.38773273748E22`` is
  -1.01511124763E23).  Otherwise the exact result is rounded *at the larger operand's
  last digit* and only then normalised, so a cancellation shifts in zeros
  (``1-0.999999999999`` is 0).  A sum rounds half up; a difference rounds a tie towards
  zero (``2-1.5E-11`` is 1.99999999998), as nine's-complement subtraction does.
* **Product.**  The mantissa product (two 12-digit mantissas) is rounded half up on its
  13th digit when it reaches 10, and truncated to 12 digits when it is below 10:
  ``0.0019*272.830048171`` = 0.518377091524, ``4*-0.00879847804489`` = -0.0351939121796.
* **Quotient.**  Truncated to 12 digits: ``1/3`` = 0.333333333333, ``2/3`` = 0.666666666666.
  The divide routine forms 13 quotient digits, the first 0 when the dividend's mantissa is
  the smaller; when the division comes out exact at the 13th digit, that digit is lost
  while the routine pads its last word: ``1.73205080757/2`` = 0.866025403780.
"""
from __future__ import annotations

from decimal import ROUND_HALF_DOWN, ROUND_HALF_UP, Context, Decimal

from .registers import parts
from .value import EXACT, QUANTUM, ROUND, TRUNCATE, ZERO

#: rounding at a given digit, with room for the carry it may cause
_HALF_UP = Context(prec=250, rounding=ROUND_HALF_UP, Emax=999999, Emin=-999999, traps=[])
_HALF_DOWN = Context(prec=250, rounding=ROUND_HALF_DOWN, Emax=999999, Emin=-999999, traps=[])
_exact_add = EXACT.add
_exact_multiply = EXACT.multiply
_half_up = _HALF_UP.quantize
_half_down = _HALF_DOWN.quantize
_truncate = TRUNCATE.plus
_round = ROUND.plus


def add(a: Decimal, b: Decimal) -> Decimal:
    """a + b as the firmware adds."""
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
    s = _exact_add(a, b)
    if not s:
        return ZERO
    if s.adjusted() > ea:
        return _truncate(s)
    if ea == eb:
        return s
    q = QUANTUM[ea - 11]
    r = _half_up(s, q) if (a < 0) == (b < 0) else _half_down(s, q)
    if not r:
        return ZERO
    return _truncate(r) if r.adjusted() > ea else r


def sub(a: Decimal, b: Decimal) -> Decimal:
    """a - b: the sum with b's sign changed."""
    return add(a, -b)


def mul(a: Decimal, b: Decimal) -> Decimal:
    """a * b as the firmware multiplies."""
    if not a or not b:
        return ZERO
    p = _exact_multiply(a, b)
    if p.adjusted() > a.adjusted() + b.adjusted():
        return _round(p)
    return _truncate(p)


def div(a: Decimal, b: Decimal) -> Decimal:
    """a / b, b not zero: the quotient truncated to 12 digits."""
    if not a:
        return ZERO
    q = TRUNCATE.divide(a, b)
    last = q.as_tuple().digits
    if len(last) == 12 and last[-1]:
        _, ma, _ = parts(a)
        _, mb, _ = parts(b)
        if ma < mb and ma * 10 ** 12 % mb == 0:
            return _truncate_last(q)
    return q


def _truncate_last(q: Decimal) -> Decimal:
    """q with its 12th digit set to 0 (the exact quotient that loses its last digit)."""
    sign, digits, exponent = q.as_tuple()
    return Decimal((sign, digits[:-1] + (0,), exponent))


def compare(a: Decimal, b: Decimal) -> int:
    """-1, 0 or 1 as a is below, equal to or above b: the sign of the firmware's a-b, so
    values closer than the larger one's last digit are equal (1 = 0.999999999999)."""
    if a == b:
        return 0
    d = add(a, -b)
    return 1 if d > 0 else (-1 if d < 0 else 0)

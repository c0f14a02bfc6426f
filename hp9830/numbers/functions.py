"""The mainframe's functions: SQR, EXP, LOG, LGT, SIN, COS, TAN, ATN and the power.

Each is a pure function of Decimal machine values.  A recoverable error (overflow,
underflow, LOG(0)) raises :class:`Recoverable` with the firmware's substitute value; the
other errors raise :class:`BasicError`.  The values come from the firmware's own
register algorithms: :mod:`.roots` (SQR), :mod:`.logarithms` (EXP, LOG, LGT, the power)
and :mod:`.trigonometry` (SIN, COS, TAN, ATN).

Being pure, the functions whose routines take many register steps (EXP, LOG, LGT, the
trigonometric functions) remember their values for the last few thousand arguments, and a
whole power those of its last base: programs such as BODE take the logarithm of one
frequency, or raise it to the same powers, several times over.  An error is not
remembered; it is raised each time.
"""
from __future__ import annotations

from decimal import Decimal
from functools import wraps
from typing import Callable

from . import logarithms, trigonometry
from .roots import square_root
from .arithmetic import div, mul
from .errors import BasicError, Recoverable
from .value import HUGE, MAX_EXPONENT, MIN_EXPONENT, ONE, ZERO


def huge(negative: bool) -> Decimal:
    """The substitute value of an overflow, with its sign."""
    return -HUGE if negative else HUGE


def power(a: Decimal, b: Decimal) -> Decimal:
    """A↑B: repeated products for a whole B, 0 < |B| < 32768 (the reciprocal of the product
    for a negative B, of its substitute value when the product is out of range), else
    EXP(B*LOG(ABS(A)))."""
    if a == 0:
        if b == 0:
            raise BasicError(53)
        if b < 0:
            raise Recoverable(104, HUGE)
        return ZERO
    integral = b == b.to_integral_value()
    if a < 0 and not integral:
        raise BasicError(54)
    if integral and 1 <= abs(b) <= logarithms.POWER_BY_PRODUCTS:
        if b > 0:
            return _products(a, int(b))
        try:
            product = _products(a, int(-b))
        except Recoverable as first:
            # the product's error shows and its substitute is inverted: 10↑(-100) is
            # ERROR 100, then ERROR 101 and 0 (firmware probe numbers2/e_rec)
            try:
                return ranged(div(ONE, first.value))
            except Recoverable as second:
                raise Recoverable(second.code, second.value, (first.code,)) from None
        return ranged(div(ONE, product))
    negative = a < 0 and integral and int(b) % 2 == 1
    try:
        result = exp(mul(b, logarithms.natural_log(abs(a))))
    except Recoverable as r:
        raise Recoverable(r.code, -r.value if negative else r.value) from None
    return -result if negative else result


def whole_power(a: Decimal, n: int) -> Decimal:
    """A↑n for a whole n, 1 <= n <= 32767 (``power`` with such a B): repeated products."""
    if not a:
        return ZERO
    return _products(a, n)


#: the values remembered by each function (its last arguments)
REMEMBERED = 4096


def remembered(f: Callable[..., Decimal]) -> Callable[..., Decimal]:
    """``f(x)`` or ``f(x, unit)`` (x and an angle unit) remembered for up to
    ``REMEMBERED`` arguments at a time, found by x's text (a fresh value's hash costs four
    times its text; an equal value written otherwise is computed again, to the same
    result).  An error is raised each time."""
    memo: dict = {}

    @wraps(f)
    def remembering(x: Decimal, *unit) -> Decimal:
        key = (str(x), unit[0]) if unit else str(x)
        value = memo.get(key)
        if value is None:
            value = f(x, *unit)
            if len(memo) >= REMEMBERED:         # full: it starts again
                memo.clear()
            memo[key] = value
        return value
    return remembering


def _products(a: Decimal, n: int) -> Decimal:
    """a^n by repeated products, range-checked: an overflow's substitute has the sign of
    the power, wherever in the products it happened ((-70.6545906430)↑241 is
    -9.99999999999E99, firmware probe numbers2/p_pow).  The powers of the last base are
    remembered by the value object itself (BODE raises one frequency to the same powers
    in four polynomials); a base met afresh costs no more than its products."""
    base, powers = _last_base
    if a is base:
        known = powers.get(n)
        if known is not None:
            return known
    else:
        powers = {}
        _last_base[:] = a, powers
    try:
        result = logarithms.whole_power(a, n)   # each product is range-checked by ``mul``
    except Recoverable as r:
        if r.code == 100:
            raise Recoverable(100, huge(a < 0 and n % 2 == 1)) from None
        raise
    powers[n] = result
    return result


#: the last base raised (looked at by identity) and its powers, by exponent
_last_base: list = [None, {}]


def ranged(v: Decimal) -> Decimal:
    """A 12-digit result brought into the exponent range, overflow and underflow recovered."""
    if not v:
        return ZERO
    exp = v.adjusted()
    if exp > MAX_EXPONENT:
        raise Recoverable(100, huge(v < 0))
    if exp < MIN_EXPONENT:
        raise Recoverable(101, ZERO)
    return v


#: SQR: 0 for 0, ERROR 52 for a negative x
sqr = square_root


@remembered
def exp(x: Decimal) -> Decimal:
    if x > 1000:
        raise Recoverable(100, HUGE)
    if x < -1000:
        raise Recoverable(101, ZERO)
    mantissa, tens = logarithms.exponential(x)
    return ranged(mantissa.scaleb(tens))


@remembered
def log(x: Decimal) -> Decimal:
    if x < 0:
        raise BasicError(51)
    if x == 0:
        raise Recoverable(102, -HUGE)
    return logarithms.natural_log(x)


@remembered
def lgt(x: Decimal) -> Decimal:
    if x < 0:
        raise BasicError(51)
    if x == 0:
        raise Recoverable(102, -HUGE)
    return logarithms.common_log(x)


# -- trigonometry (angle unit "RAD", "DEG" or "GRAD") -----------------------------------
@remembered
def sin(x: Decimal, unit: str) -> Decimal:
    return trigonometry.sine(x, unit)


@remembered
def cos(x: Decimal, unit: str) -> Decimal:
    return trigonometry.cosine(x, unit)


@remembered
def tan(x: Decimal, unit: str) -> Decimal:
    """TAN; at a pole the firmware gives its largest number, with no error (ar_limits)."""
    return trigonometry.tangent(x, unit)


@remembered
def atn(x: Decimal, unit: str) -> Decimal:
    return trigonometry.arctangent(x, unit)

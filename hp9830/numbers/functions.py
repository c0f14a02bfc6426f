"""The mainframe's functions: SQR, EXP, LOG, LGT, SIN, COS, TAN, ATN and the power.

Each is a pure function of Decimal machine values.  A recoverable error (overflow,
underflow, LOG(0), TAN at a pole) raises :class:`Recoverable` with the firmware's
substitute value; the other errors raise :class:`BasicError`.

SQR, EXP, LOG, LGT and the power follow the firmware's own register algorithms
(:mod:`.roots`, :mod:`.logarithms`).  The trigonometric functions are still computed in
wide decimal arithmetic and cut to 12 digits (truncated), after the firmware's argument
reduction.
"""
from __future__ import annotations

import math
from decimal import ROUND_HALF_EVEN, Context, Decimal, localcontext

from . import logarithms, roots
from .arithmetic import div, mul
from .errors import BasicError
from .value import HUGE, MAX_EXPONENT, MIN_EXPONENT, ONE, PI, ROUND, TRUNCATE, ZERO

WIDE = Context(prec=30, rounding=ROUND_HALF_EVEN, Emax=999, Emin=-999, traps=[])
PI_TRUE = Decimal("3.14159265358979323846264338327950288")
QUARTER_TURN = {"DEG": Decimal(90), "GRAD": Decimal(100), "RAD": Decimal("1.5707963268")}
HALF_TURN = {"DEG": Decimal(180), "GRAD": Decimal(200), "RAD": PI}


class Recoverable(Exception):
    """A recoverable error: the statement goes on with ``value``, then the machine halts."""

    def __init__(self, code: int, value: Decimal) -> None:
        super().__init__(code, value)
        self.code = code
        self.value = value


def huge(negative: bool) -> Decimal:
    """The substitute value of an overflow, with its sign."""
    return -HUGE if negative else HUGE


def in_range(exact: Decimal) -> Decimal:
    """A wide result cut to 12 digits (truncated), overflow and underflow recovered."""
    if not exact:
        return ZERO
    value = TRUNCATE.plus(exact)
    exp = value.adjusted()
    if exp > MAX_EXPONENT:
        raise Recoverable(100, huge(value < 0))
    if exp < MIN_EXPONENT:
        raise Recoverable(101, ZERO)
    return value


def power(a: Decimal, b: Decimal) -> Decimal:
    """A↑B: repeated products for a whole B, 0 < |B| < 32768 (the reciprocal of the product
    for a negative B), else EXP(B*LOG(ABS(A)))."""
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
        product = ranged(logarithms.whole_power(a, int(abs(b))))
        return product if b > 0 else ranged(div(ONE, product))
    negative = a < 0 and integral and int(b) % 2 == 1
    try:
        result = exp(mul(b, logarithms.natural_log(abs(a))))
    except Recoverable as r:
        raise Recoverable(r.code, -r.value if negative else r.value) from None
    return -result if negative else result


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


def sqr(x: Decimal) -> Decimal:
    if x < 0:
        raise BasicError(52)
    return roots.square_root(x) if x else ZERO


def exp(x: Decimal) -> Decimal:
    if x > 1000:
        raise Recoverable(100, HUGE)
    if x < -1000:
        raise Recoverable(101, ZERO)
    mantissa, tens = logarithms.exponential(x)
    return ranged(mantissa.scaleb(tens))


def log(x: Decimal) -> Decimal:
    if x < 0:
        raise BasicError(51)
    if x == 0:
        raise Recoverable(102, -HUGE)
    return logarithms.natural_log(x)


def lgt(x: Decimal) -> Decimal:
    if x < 0:
        raise BasicError(51)
    if x == 0:
        raise Recoverable(102, -HUGE)
    return logarithms.common_log(x)


# -- trigonometry ----------------------------------------------------------------------
# The argument is first reduced by whole half turns of the current unit (in RAD by the
# machine's own PI, so RAD TAN(45) = 1.619775190); the rest becomes a fraction of a
# quarter turn (truncated); COS(x) is SIN(quarter turn - x), so COS(90) = 0.
def _reduced(x: Decimal, unit: str) -> tuple[Decimal | None, int, Decimal]:
    """(angle in true radians or None if exactly a multiple of a quarter, sign, quarters)."""
    half = HALF_TURN[unit]
    k = int(WIDE.divide(x, half).to_integral_value(rounding=ROUND_HALF_EVEN))
    r = WIDE.subtract(x, WIDE.multiply(Decimal(k), half))
    sign = -1 if k % 2 else 1
    q = TRUNCATE.divide(r, QUARTER_TURN[unit])
    if q == q.to_integral_value():
        return None, sign, q
    return WIDE.multiply(q, PI_TRUE / 2), sign, q


def sin(x: Decimal, unit: str) -> Decimal:
    theta, sign, quarters = _reduced(x, unit)
    if theta is None:
        return ZERO if quarters == 0 else (ONE if quarters * sign > 0 else -ONE)
    value = _series(theta, sine=True)
    return in_range(value if sign > 0 else -value)


def cos(x: Decimal, unit: str, subtract) -> Decimal:
    """COS(x) = SIN(quarter turn - x), the difference formed by the machine's ``subtract``."""
    return sin(subtract(QUARTER_TURN[unit], x), unit)


def tan(x: Decimal, unit: str) -> Decimal:
    theta, sign, quarters = _reduced(x, unit)
    if theta is None:
        # at a pole the firmware gives its largest number, with no error (ar_limits)
        return ZERO if quarters == 0 else HUGE
    c = _series(theta, sine=False)
    if c == 0:
        return HUGE
    return in_range(WIDE.divide(_series(theta, sine=True), c))


def atn(x: Decimal, unit: str) -> Decimal:
    """Arc tangent, formed as a fraction of a quarter turn, then in the current unit."""
    with localcontext(WIDE):
        q = Decimal(repr(math.atan(float(x)) * 2 / math.pi)) if abs(x) < Decimal("1e15") \
            else (ONE if x > 0 else -ONE)
    q = ROUND.plus(q)
    return in_range(WIDE.multiply(q, QUARTER_TURN[unit]))


def _series(x: Decimal, sine: bool) -> Decimal:
    """sin or cos of x (radians) to about 25 digits by argument reduction and Taylor series."""
    with localcontext(WIDE) as ctx:
        ctx.prec = 34
        two_pi = 2 * PI_TRUE
        x = x % two_pi
        x2 = x * x
        term = x if sine else Decimal(1)
        total = term
        n = 1 if sine else 0
        while True:
            term = -term * x2 / ((n + 1) * (n + 2))
            n += 2
            if abs(term) < Decimal("1e-32"):
                break
            total += term
        return +total

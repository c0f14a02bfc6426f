"""SIN, COS, TAN and ATN as the firmware computes them: pseudo-division over atan(10^-j)
and a vector rotation in 12-digit registers.

* **Argument.**  DEG and GRAD are first turned into radians with the machine's quotient
  (by 57.2957795128 and 63.6619772365).  An angle of 1 or more is reduced: q = x / 2PI
  (2PI = 6.2831853072), its fraction times 2PI again (machine quotient and product).  A
  result below 1 is used as it is; otherwise the routine counts the quarter turns
  (1.5707963268) it holds and keeps the distance b to the next quarter, so that the sine
  of the angle is +-sin b or +-cos b.  An angle below 1 is used directly.
* **Pseudo-division.**  The angle register (b/10, rounded on its 12th digit, started at
  the table entry matching b's size) gives up atan(10^-j) (eleven significant digits) as
  long as it stays above it, j = 0..5, shifting left one digit per j; what is left is
  the starting y of the rotation.
* **Rotation.**  From x = 1 the pair is turned by atan(10^-j) as often as counted, j = 5
  down to 0: y + x goes to y (y held scaled by 10^j), x - y/10^2j (rounded) to x; the
  carry of that difference leaks into the next y sum of the same j, as in the ROM.
  tan b = y / x with the machine's quotient; an angle below 1E-6 is its own tangent.
* **Results.**  TAN is that ratio (or its reciprocal) with the quadrant's sign; SIN is
  t / SQR(t*t + 1) with the machine's operations (clipped to +-1); COS(x) is SIN(x + 1.5707963268) with x in
  radians (the sum rounded as the machine adds), but 1 for a radian angle of 1E11 or
  more in magnitude, whose twelve digits hold no fraction (COS(99999999999.9) is
  SIN(100000000001.5), COS(1E11) and COS(-1E13) are 1, also after DEG or GRAD); TAN at a pole gives 9.99999999999E99 with the sign the quadrant gives
  (TAN(90) and TAN(270) in DEG are positive, TAN(-90) negative), and no error.
* **ATN** runs the rotation the other way (vectoring): from x = 1 and y = the argument
  (its reciprocal above 1, the result then taken from the quarter turn), y loses x as
  long as it stays non-negative while x gains y/10^2j, for twelve steps from the argument's
  size on; the counts add up the table (the digits themselves beyond j = 5).  DEG and
  GRAD multiply by 57.2957795129 and 63.6619772366.
"""
from __future__ import annotations

from decimal import Decimal
from functools import lru_cache

from .arithmetic import add, div, mul, sub, unranged_quotient
from .errors import Recoverable
from .registers import FULL, UNIT, parts, value
from .roots import square_root
from .value import HUGE, ONE, ZERO

TWO_PI = Decimal("6.2831853072")
QUARTER = Decimal("1.5707963268")
_QUARTER = 157079632680
#: angle units into radians (divisor) and back (factor)
TO_RADIANS = {"DEG": Decimal("57.2957795128"), "GRAD": Decimal("63.6619772365")}
FROM_RADIANS = {"DEG": Decimal("57.2957795129"), "GRAD": Decimal("63.6619772366")}
#: register images of atan(10^-j) * 10^j (as fractions of 10), eleven digits each
ATAN_TABLE = (78539816340, 99668652491, 99996666867, 99999966667, 99999999667, 99999999997)


def _round_shift(v: int, k: int) -> int:
    """v shifted right k digits, rounded on the last digit shifted out."""
    if k <= 0:
        return v
    if k > 12:
        return 0
    return (v + 5 * 10 ** (k - 1)) // 10 ** k


def _fixed(a: Decimal) -> int:
    """The register a/10 of a value 0 < a < 10 (rounded on the last digit shifted out)."""
    _, m, e = parts(a)
    if e >= 0:
        return m
    return 0 if e <= -12 else _round_shift(m, -e)


def _reduce(x: Decimal, unit: str) -> tuple[bool, Decimal, int, bool]:
    """(negative, angle b, quarter count k, direct): direct means b is the angle itself."""
    negative = x < 0
    angle = -x if negative else x
    if unit in TO_RADIANS:
        angle = div(angle, TO_RADIANS[unit])
    if angle.adjusted() < 0:
        return negative, angle, 0, True
    q = div(angle, TWO_PI)
    whole = int(q)
    fraction = sub(q, Decimal(whole)) if whole else q
    angle = mul(fraction, TWO_PI) if fraction else fraction
    if not angle or angle.adjusted() < 0:
        return negative, angle, 0, True
    r = _fixed(angle)
    n = -(-r // _QUARTER)           # quarters reached: the first n with n*Q >= r
    return negative, value(False, n * _QUARTER - r, 0), n - 1, False


def _rotate(r: int, j0: int) -> tuple[int, int]:
    """The (x, y) registers after pseudo-division of the angle register r from table
    entry j0 and the rotation back; y is scaled by 10^j0."""
    counts = [0] * 6
    for j in range(j0, 6):
        t = ATAN_TABLE[j]
        c = 0
        while r > t:
            r -= t
            c += 1
        counts[j] = c
        r = r * 10 % FULL
    x = UNIT
    y = r
    for j in range(5, j0 - 1, -1):
        y = _round_shift(y, 1)
        carry = 0
        for _ in range(counts[j]):
            s = _round_shift(y, 2 * j)
            y, x = (y + x + carry) % FULL, x - s
            carry = 1 if s else 0
    return x, y


def _ratio(b: Decimal, sine_form: bool) -> Decimal:
    """tan b (sine form) or 1/tan b for 0 < b < 1.6, as the rotation yields it."""
    _, m, e = parts(b)
    if e >= 0:
        r, j0 = m, 0
    else:
        r, j0 = (m + 5) // 10, -e - 1
    if j0 >= 6:                       # the angle is its own tangent (11 digits kept)
        small = value(False, r * 10 if r < UNIT else r, e)
        return small if sine_form else div(ONE, small)
    x, y = _rotate(r, j0)
    ys = value(False, y, -j0)
    xs = value(False, x, 0)
    return div(ys, xs) if sine_form else div(xs, ys)


def _circular(x: Decimal, unit: str, tangent: bool) -> Decimal:
    if not x:
        return ZERO
    negative, b, k, direct = _reduce(x, unit)
    sine_form = direct or k % 2 == 1
    if not direct:
        negative ^= (k % 2 == 1) if tangent else (k >= 2)
    if not b:
        if sine_form:
            return ZERO
        if tangent:                   # a pole: the largest number, with the sign
            return -HUGE if negative else HUGE
        return -ONE if negative else ONE
    t = _ratio(b, sine_form)
    if negative:
        t = -t
    if tangent:
        return t
    try:
        square = mul(t, t)
    except Recoverable:             # the routine's own square is not range-checked: a tiny
        square = ZERO               # t's vanishes (SIN(4.4E-60) is 4.4E-60, no ERROR 101)
    s = div(t, square_root(add(square, ONE)))
    if abs(s) > ONE:                  # the firmware clips a sine beyond 1
        return -ONE if s < 0 else ONE
    return s


def sine(x: Decimal, unit: str) -> Decimal:
    """SIN(x) in the angle unit ("RAD", "DEG" or "GRAD")."""
    return _circular(x, unit, tangent=False)


def cosine(x: Decimal, unit: str) -> Decimal:
    """COS(x): the sine of x (in radians) plus a quarter turn."""
    if unit in TO_RADIANS:
        try:
            radians = div(x, TO_RADIANS[unit])
        except Recoverable as r:    # the conversion underflows: ERROR 101, and the cosine
            # of its substitute 0 is the value (COS(6.7E-99) in DEG is 1)
            raise Recoverable(r.code, _circular(add(r.value, QUARTER), "RAD", tangent=False)) from None
    else:
        radians = x
    if radians.adjusted() >= 11:      # an angle with no fraction digits: the quarter turn
        return ONE                    # is not added, the cosine is that of 0
    return _circular(add(radians, QUARTER), "RAD", tangent=False)


def tangent(x: Decimal, unit: str) -> Decimal:
    """TAN(x); at a pole the largest number."""
    return _circular(x, unit, tangent=True)


@lru_cache(maxsize=4096)
def _vectoring(t: Decimal) -> Decimal:
    """atan t for 0 < t <= 1 by the vectoring rotation (a pure function of t's value,
    remembered for the last few thousand arguments)."""
    _, m, e = parts(t)
    j0 = -e
    x = UNIT
    y = m
    counts = []
    for j in range(j0, j0 + 12):
        c = 0
        k = 2 * j
        if k < 12:                  # x gains y shifted right 2j digits, rounded
            half, d = (5 * 10 ** (k - 1), 10 ** k) if k else (0, 1)
            while y >= x:
                s = (y + half) // d
                y -= x
                x += s
                c += 1
        elif y >= x:                # the shifted y is nothing: x stays
            c = y // x
            y -= c * x
        counts.append(c)
        if y >= UNIT:
            x //= 10
        else:
            y *= 10
    total = 0
    for c, angle in zip(counts, _vectoring_angles(j0)):
        if c:
            total += c * angle
    return value(False, total, -j0)


@lru_cache(maxsize=128)
def _vectoring_angles(j0: int) -> tuple[int, ...]:
    """The angles the twelve steps of a vectoring from j0 on add up, in units of the first
    step's last digit: the table's atan(10^-j) shifted (rounded) for j <= 5, 10^-j after."""
    return tuple(_round_shift(ATAN_TABLE[j], j - j0) if j <= 5 else 10 ** (11 + j0 - j)
                 for j in range(j0, j0 + 12))


def arctangent(x: Decimal, unit: str) -> Decimal:
    """ATN(x) in the angle unit."""
    if not x:
        return ZERO
    t = -x if x < 0 else x
    # the reciprocal of a large argument is not range-checked: ATN(9.99999999999E99) is
    # the quarter turn, no underflow
    theta = sub(QUARTER, _vectoring(unranged_quotient(ONE, t))) if t > 1 else _vectoring(t)
    if unit in FROM_RADIANS:
        theta = mul(theta, FROM_RADIANS[unit])
    return -theta if x < 0 else theta

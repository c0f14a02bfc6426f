"""EXP, LOG, LGT and the power as the firmware computes them.

Both directions use one table: the 12-digit register images of ln(1+10^-j), j = 0..5,
each with eleven significant digits (0.69314718056, 0.095310179804, ...).

* **LOG.**  The mantissa register (x's digits as a fraction 0.1 <= F < 1) is multiplied
  by 1+10^-j (the register plus itself shifted right j digits, truncated) as often as it
  stays below 1, for j = 0..11 (at most nine times each).  The counts c_j give
  -ln F = sum c_j ln(1+10^-j), with ln(1+10^-j) taken as 10^-j for j >= 6; the table
  values enter shifted right j digits (truncated).  Then
  LOG(x) = (e+1) * LN10 - sum, with the machine's own product and difference, and
  LN10 = 2.302585093 (10 digits: ``PRINT LOG(10)`` shows 2.30258509300).
* **EXP.**  q = x / LN10 (the machine's quotient), split into its integer part n and
  fraction f; r = f * LN10 (machine product), as a register rounded at its 12th place
  (r/10).  Pseudo-division: each table value is subtracted from r as long as r stays
  above it (count c_j), r shifting left one digit per j; the six leading digits of what
  is left are the counts for j = 6..11.  Pseudo-multiplication then forms
  e^r = prod (1+10^-j)^c_j from 1.00000000000, each step adding the register shifted
  right j digits and rounded on the last digit shifted out.  EXP(x) = e^r * 10^n, or for
  x < 0, (1 / e^r) * 10^-n with the machine's quotient.
* **LGT** is LOG(x) / LN10.  **A↑B** is a square-and-multiply product (machine
  products) for a whole B with 0 < |B| < 32768, its reciprocal for a negative B, and
  EXP(B * LOG(ABS(A))) otherwise (the sign restored for an odd whole B).
"""
from __future__ import annotations

from decimal import Decimal
from functools import lru_cache

from .arithmetic import div, mul, sub
from .registers import FULL, UNIT, parts, value

LN10 = Decimal("2.302585093")
#: register images of ln(1+10^-j) * 10^j (as fractions of 10), eleven digits each
LN_TABLE = (69314718056, 95310179804, 99503308532, 99950033308, 99995000333, 99999500003)
#: the same values aligned for the sum of LOG: ln(1+10^-j) in units of 1E-11
_LN_ALIGNED = tuple(k // 10 ** j for j, k in enumerate(LN_TABLE)) + tuple(
    10 ** (11 - j) for j in range(6, 12))
_ONE = Decimal(1)
#: largest whole exponent the power forms by repeated products
POWER_BY_PRODUCTS = 32767


#: the pseudo-division's steps: the shift 10^j and the table value of each j
_STAGES = tuple((10 ** j, _LN_ALIGNED[j]) for j in range(12))
#: from j = 7 on, a register at least this close to 1 grows by the same amount at every
#: step of a j, 10^(12-j) - 1 (its shifted copy y // 10^j cannot change below 1)
_NEAR_ONE = FULL - 10 ** 7
_LAST_STEPS = tuple((10 ** (12 - j) - 1, _LN_ALIGNED[j]) for j in range(7, 12))


@lru_cache(maxsize=4096)
def ln_mantissa(m: int) -> int:
    """-ln(m / 10^12) in units of 1E-11, for a mantissa 10^11 <= m < 10^12.

    A pure function of the mantissa, remembered for the last few thousand: a program
    takes the logarithm of the same values again and again (BODE's four diagrams share
    their frequencies), and the pseudo-division takes some fifty steps.  The last five
    j, where each step adds the same amount, are counted in one division each."""
    y = m
    total = 0
    for j, (d, t) in enumerate(_STAGES):
        if j == 7 and y >= _NEAR_ONE:   # (a count held at nine could leave it lower)
            break
        count = 0
        while count < 9:            # y times 1 + 10^-j (truncated) while it stays below 1
            z = y + y // d
            if z >= FULL:
                break
            y = z
            count += 1
        total += count * t
    else:
        return total
    for step, t in _LAST_STEPS:
        count = (FULL - 1 - y) // step
        if count > 9:
            count = 9
        y += count * step
        total += count * t
    return total


def natural_log(x: Decimal) -> Decimal:
    """LOG(x) for x > 0."""
    _, m, e = parts(x)
    s = value(False, ln_mantissa(m), 0)
    if e == -1:
        return -s
    return sub(mul(Decimal(e + 1), LN10), s)


def common_log(x: Decimal) -> Decimal:
    """LGT(x) for x > 0."""
    return div(natural_log(x), LN10)


def exp_register(r: Decimal) -> int:
    """The mantissa register of e^r (1.0 = 10^11) for 0 <= r < LN10."""
    if not r:
        return UNIT
    _, m, e = parts(r)
    k = -e
    if k <= 0:
        acc = m
    elif k >= 12:
        acc = 0
    else:
        acc = (m + 5 * 10 ** (k - 1)) // 10 ** k
    counts = []
    for t in LN_TABLE:
        c = 0
        while acc > t:
            acc -= t
            c += 1
        counts.append(c)
        acc = acc * 10 % FULL
    for _ in range(6):
        counts.append(acc // UNIT)
        acc = acc * 10 % FULL
    y = UNIT
    for j, c in enumerate(counts):
        if j == 0:
            y <<= c
            continue
        d = 10 ** j
        half = d // 2
        for _ in range(c):
            y += (y + half) // d
    return y


def exponential(x: Decimal) -> tuple[Decimal, int]:
    """EXP(x) as (mantissa value in [0.1, 10), power of ten to apply); the caller checks
    the range.  |x| must be below 1000 * LN10."""
    q = div(x, LN10)
    negative = q < 0
    q = abs(q)
    n = int(q)
    f = sub(q, Decimal(n)) if n else q
    y = exp_register(mul(f, LN10) if f else f)
    e = 0
    while y >= FULL:
        y //= 10
        e += 1
    result = value(False, y, e)
    if negative:
        return div(_ONE, result), -n
    return result, n


def whole_power(a: Decimal, n: int) -> Decimal:
    """a^n for a whole n >= 1 by squaring and multiplying with the machine's product."""
    result = None
    square = a
    while True:
        if n & 1:
            result = square if result is None else mul(result, square)
        n >>= 1
        if not n:
            return result
        square = mul(square, square)

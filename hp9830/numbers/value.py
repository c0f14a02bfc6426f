"""The machine's number: a 12-digit decimal mantissa and an exponent -99..+99.

Values are held as :class:`decimal.Decimal` numbers of at most 12 significant digits,
which represent every machine number exactly; the contexts below are the exact tools
the arithmetic unit uses to cut wider intermediate results back to 12 digits.
"""
from __future__ import annotations

from decimal import ROUND_DOWN, ROUND_HALF_UP, Context, Decimal, localcontext

DIGITS = 12
MAX_EXPONENT = 99
MIN_EXPONENT = -99

#: exact work space: wide enough for any sum, product or aligned operand of two values
EXACT = Context(prec=250, rounding=ROUND_DOWN, Emax=999999, Emin=-999999, traps=[])
#: 12 digits, truncated / rounded half up (no exponent limit: range is checked apart)
TRUNCATE = Context(prec=DIGITS, rounding=ROUND_DOWN, Emax=999999, Emin=-999999, traps=[])
ROUND = Context(prec=DIGITS, rounding=ROUND_HALF_UP, Emax=999999, Emin=-999999, traps=[])

ZERO = Decimal(0)
ONE = Decimal(1)
#: the largest magnitude: the substitute value of an overflow
HUGE = Decimal("9.99999999999E99")
#: the machine's PI, stored with 11 significant digits (PRINT PI*1 shows 3.14159265360)
PI = Decimal("3.1415926536")

#: quanta 10^k, made once: ``QUANTUM[k]`` is Decimal('1E<k>')
QUANTUM = {k: Decimal(1).scaleb(k) for k in range(-260, 260)}


def truncate(value: Decimal) -> Decimal:
    """A wider value cut to the machine's 12 digits (towards zero)."""
    return TRUNCATE.plus(value) if value else ZERO

#: the thread context the machine's operators run in: exact for every sum and product
#: of two values, no traps (the arithmetic unit checks the range itself)
WORKING = Context(prec=40, rounding=ROUND_DOWN, Emax=999999, Emin=-999999, traps=[])


def working_context():
    """``with working_context():`` -- the context the arithmetic unit's operators need."""
    return localcontext(WORKING)

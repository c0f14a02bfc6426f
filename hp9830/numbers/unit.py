"""The arithmetic unit: operators and functions with the machine's error behaviour.

A recoverable error (overflow ERROR 100, underflow 101, LOG(0) 102, division by zero
and TAN at a pole 103, zero to a negative power 104) does not stop the statement: the
firmware's substitute value is used, the statement finishes, then the machine halts.
``pending`` holds the last such error of the statement for the run loop to raise (the
machine halts with it); ``superseded`` the earlier ones, which the display showed on the
way (``PRINT EXP(-300);EXP(231)``: ERROR 101, then ERROR 100 and the halt).
"""
from __future__ import annotations

from decimal import ROUND_FLOOR, Decimal

from . import functions
from .arithmetic import add as _add, div as _div, mul as _mul
from .errors import BasicError, Recoverable
from .value import ONE, ZERO

#: frac(PI/2): the power-on state of RND
RND_SEED = Decimal("0.5707963268")
#: the generator multiplies by 29 twice (841 = 29 * 29)
_RND_ROOT = Decimal(29)


class ArithmeticUnit:
    """The 9830A's arithmetic: values are Decimals of at most 12 digits."""

    def __init__(self) -> None:
        self.pending: BasicError | None = None
        self.superseded: list[BasicError] = []
        self.angle = "RAD"
        self.rnd_state = RND_SEED

    # -- recoverable errors -------------------------------------------------------
    def recover(self, code: int, value: Decimal) -> Decimal:
        """Note a recoverable error of the statement and go on with ``value``."""
        if self.pending is not None:
            self.superseded.append(self.pending)
        self.pending = BasicError(code)
        return value

    # -- operators ---------------------------------------------------------------
    def add(self, a: Decimal, b: Decimal) -> Decimal:
        try:
            return _add(a, b)
        except Recoverable as r:
            return self.recover(r.code, r.value)

    def sub(self, a: Decimal, b: Decimal) -> Decimal:
        try:
            return _add(a, -b)
        except Recoverable as r:
            return self.recover(r.code, r.value)

    def mul(self, a: Decimal, b: Decimal) -> Decimal:
        try:
            return _mul(a, b)
        except Recoverable as r:
            return self.recover(r.code, r.value)

    def div(self, a: Decimal, b: Decimal) -> Decimal:
        try:
            return _div(a, b)
        except Recoverable as r:
            return self.recover(r.code, r.value)

    @staticmethod
    def neg(a: Decimal) -> Decimal:
        return -a if a else ZERO

    def power(self, a: Decimal, b: Decimal) -> Decimal:
        try:
            return functions.power(a, b)
        except Recoverable as r:
            for code in r.earlier:
                self.recover(code, r.value)
            return self.recover(r.code, r.value)

    # -- mainframe functions -----------------------------------------------------
    def _call(self, f, *args) -> Decimal:
        try:
            return f(*args)
        except Recoverable as r:
            return self.recover(r.code, r.value)

    def sqr(self, x: Decimal) -> Decimal:
        return self._call(functions.sqr, x)

    def exp(self, x: Decimal) -> Decimal:
        return self._call(functions.exp, x)

    def log(self, x: Decimal) -> Decimal:
        return self._call(functions.log, x)

    def lgt(self, x: Decimal) -> Decimal:
        return self._call(functions.lgt, x)

    def sin(self, x: Decimal) -> Decimal:
        return self._call(functions.sin, x, self.angle)

    def cos(self, x: Decimal) -> Decimal:
        return self._call(functions.cos, x, self.angle)

    def tan(self, x: Decimal) -> Decimal:
        return self._call(functions.tan, x, self.angle)

    def atn(self, x: Decimal) -> Decimal:
        return self._call(functions.atn, x, self.angle)

    @staticmethod
    def abs_(x: Decimal) -> Decimal:
        return abs(x)

    @staticmethod
    def int_(x: Decimal) -> Decimal:
        return x.to_integral_value(rounding=ROUND_FLOOR) if x else ZERO

    @staticmethod
    def sgn(x: Decimal) -> Decimal:
        return ZERO if x == 0 else (ONE if x > 0 else -ONE)

    # -- RND ---------------------------------------------------------------------------
    def rnd(self, x: Decimal) -> Decimal:
        """x <- frac(29 frac(29 x)) from the power-on seed frac(PI/2).

        Each step is the machine's own product (12 digits: rounded from 10 up, else
        truncated) and the machine's difference y - INT(y), rounded at INT(y)'s last
        digit; a state of ten decimals stays exact, so the sequence is frac(841 x).
        RND(-s) starts again from s itself, negative: the fraction is taken downwards, so
        RND(-0.3) is 0.7 and RND(-123.456) 0.504 (firmware probe ``numbers2/r_seeds``); a
        seed of eleven or twelve digits loses its low digits in the two 12-digit products
        (RND(-0.333333333333) is 0.6666666657; RND(-0.999999999999) is 0, 29 times it
        rounding to 29, and so is RND(-1E-13), whose first fraction rounds to 1; probes
        ``numbers3/r_rnd2``, ``numbers3/r_seeds2``).  A product past
        the range is ERROR 100 and its substitute becomes the state
        (RND(-9.99999999999E99) is -9.99999999999E99, and so is each RND after it)."""
        if x < 0:
            self.rnd_state = x
        state = self.rnd_state
        for _ in range(2):
            try:
                y = _mul(_RND_ROOT, state)
            except Recoverable as r:
                self.rnd_state = r.value
                return self.recover(r.code, r.value)
            state = _add(y, -y.to_integral_value(rounding=ROUND_FLOOR)) if y else ZERO
        self.rnd_state = state
        return state


#: the name the rest of the machine knows the unit by
Arithmetic = ArithmeticUnit

#: the functions of one argument that do not depend on the angle mode, as pure functions
#: (a recoverable error raises :class:`Recoverable`; the caller notes it with ``recover``)
PLAIN_FUNCTIONS = {"SQR": functions.sqr, "EXP": functions.exp, "LOG": functions.log,
                   "LGT": functions.lgt, "ABS": ArithmeticUnit.abs_,
                   "INT": ArithmeticUnit.int_, "SGN": ArithmeticUnit.sgn}

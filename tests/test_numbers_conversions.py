"""The register conversions by powers of ten agree with the context's scaleb.

``registers.parts`` and ``registers.value`` and the conversions inside ``roots.square_root``
multiply by a power of ten from ``value.QUANTUM`` instead of calling the context's scaleb;
these properties hold them to the scaleb forms (the square root to the register routine
written with scaleb, digit for digit), in the machine's working context and in Python's
default one, across the exponent range and beyond it.
"""
from __future__ import annotations

from decimal import Context, Decimal, localcontext
from math import isqrt

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hp9830.numbers.errors import BasicError
from hp9830.numbers.registers import FULL, parts, value
from hp9830.numbers.roots import square_root
from hp9830.numbers.value import WORKING

_EXACT = Context(prec=40, Emax=999999, Emin=-999999, traps=[])


def scaleb_parts(x: Decimal) -> tuple[bool, int, int]:
    e = x.adjusted()
    m = int(_EXACT.scaleb(x, 11 - e))
    return (m < 0, -m if m < 0 else m, e)


def scaleb_value(negative: bool, mantissa: int, exponent: int) -> Decimal:
    if not mantissa:
        return Decimal(0)
    return _EXACT.scaleb(Decimal(-mantissa if negative else mantissa), exponent - 11)


def scaleb_square_root(x: Decimal) -> Decimal:
    """The register routine with every conversion done by scaleb."""
    e = x.adjusted()
    m = int(_EXACT.scaleb(x, 11 - e))
    exponent = e >> 1
    t = ((m + 1) >> 1 if e & 1 else (m + 10) // 20) * 200000000
    q = isqrt(t)
    r = (t - q * q) * 50
    if not r:
        return _EXACT.scaleb(Decimal(q * 100), exponent - 11)
    b = q * 10
    c = min((r - 1) // b, 9)
    taken = c * b + (c * (c - 1) >> 1)
    while c and taken >= r:
        c -= 1
        taken = c * b + (c * (c - 1) >> 1)
    r -= taken
    x = b + c
    if x == r:
        return _EXACT.scaleb(Decimal(x * 10), exponent - 11)
    r = r * 10 % FULL
    c = min((r - 1) // x, 9)
    if r - c * x == x:
        return _EXACT.scaleb(Decimal(x * 10), exponent - 11)
    return _EXACT.scaleb(Decimal(x * 10 + c), exponent - 11)


def machine_value(m: int, digits: int, e: int) -> Decimal:
    return Decimal(m % 10 ** digits or 1).scaleb(e - digits + 1)


positive = st.builds(machine_value, st.integers(1, 10 ** 12 - 1), st.integers(1, 12),
                     st.integers(-99, 99) | st.integers(-260, 260)
                     | st.sampled_from([-99, -98, 0, 1, 98, 99, -199, -200, 199, 200]))
contexts = st.sampled_from([WORKING, Context()])


@settings(max_examples=1500, deadline=None)
@given(positive, st.booleans(), contexts)
def test_parts_and_value_agree_with_scaleb(x: Decimal, negative: bool, context: Context) -> None:
    x = -x if negative else x
    with localcontext(context):
        assert parts(x) == scaleb_parts(x)
        sign, m, e = parts(x)
        for mantissa in (m, m * 10 ** 13 + 7, 10 ** 24 - 1, 10 ** 24, 10 ** 30 + 1):
            for exponent in (e, e - 200, e + 200):
                got = value(sign, mantissa, exponent)
                want = scaleb_value(sign, mantissa, exponent)
                assert got == want and str(got) == str(want)


@settings(max_examples=1500, deadline=None)
@given(positive, contexts)
def test_square_root_agrees_with_the_scaleb_routine(x: Decimal, context: Context) -> None:
    with localcontext(context):
        assert square_root(x) == scaleb_square_root(x)


def near_square(s: int, gap: int, odd: bool, low: int, e: int) -> Decimal:
    """A radicand whose rounded, scaled register value lies ``gap`` below the square of
    the 12-digit root s (a gap under 1000 is where the registers' last digits may leave
    the exact root's)."""
    r0 = max((s * s - gap) // (2 * 10 ** 12), 1)
    m = 2 * r0 - low % 2 if odd else 20 * r0 - 10 + low % 20
    m = min(max(m, 10 ** 11), 10 ** 12 - 1)
    exponent = 2 * e + 1 if odd else 2 * e
    return Decimal(m).scaleb(exponent - 11)


roots = (st.integers(447213595500, 1414213562373)
         | st.sampled_from([10 ** 12, 5 * 10 ** 11, 8 * 10 ** 11, 2 * 10 ** 11, 10 ** 12 + 2 * 10 ** 11])
         .flatmap(lambda base: st.integers(base - 3000, base + 3000)))


@settings(max_examples=3000, deadline=None)
@given(roots, st.integers(-5, 3000) | st.integers(0, 10 ** 12), st.booleans(),
       st.integers(0, 19), st.integers(-49, 49))
def test_square_root_next_to_a_square_agrees_with_the_registers(s, gap, odd, low, e) -> None:
    """Next to a square the one-step root gives way to the register routine."""
    x = near_square(s, gap, odd, low, e)
    with localcontext(WORKING):
        assert square_root(x) == scaleb_square_root(x)


@pytest.mark.parametrize("x", ["999999999998", "640000000008", "64.0000000008", "99.9999999996",
                               "2.49999999998E-39"])
def test_square_root_where_the_registers_leave_the_exact_root(x: str) -> None:
    """Cases where the routine's last digits are not the exact root's of the rounded
    radicand (found by the register routine; 640000000008 is 800000000000, where the
    rounded radicand's root is 800000000004.99...)."""
    with localcontext(WORKING):
        got = square_root(Decimal(x))
        assert got == scaleb_square_root(Decimal(x))
        assert got != _exact_root_of_rounded(Decimal(x))


def _exact_root_of_rounded(x: Decimal) -> Decimal:
    e = x.adjusted()
    m = int(_EXACT.scaleb(x, 11 - e))
    t = ((m + 1) >> 1 if e & 1 else (m + 10) // 20) * 2 * 10 ** 12
    return _EXACT.scaleb(Decimal(isqrt(t)), (e >> 1) - 11)


@pytest.mark.parametrize("x", ["1", "4", "16", "1E-98", "1E99", "9.99999999999E99",
                               "1.0003913919E-26", "0.999999999999", "2", "1E200", "3E-201"])
def test_square_root_edges(x: str) -> None:
    assert square_root(Decimal(x)) == scaleb_square_root(Decimal(x))


def test_square_root_of_zero_and_of_a_negative() -> None:
    assert square_root(Decimal(0)) == 0
    assert square_root(Decimal("-0")) == 0
    with pytest.raises(BasicError) as err:
        square_root(Decimal(-2))
    assert err.value.code == 52

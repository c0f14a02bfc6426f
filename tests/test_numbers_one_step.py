"""The one-step forms of the sum, product and quotient agree with the general way.

``add``, ``mul`` and ``div`` round in a 12-digit context where the firmware's rounding
position is the twelfth digit of the exact result and hand everything else to the general
forms (``aligned_sum``, ``scaled_product``, the 13-digit quotient); these properties hold
the two ways to the same value or the same recoverable error, near ties, carries,
cancellations and the ends of the exponent range included.
"""
from __future__ import annotations

from decimal import Decimal

from hypothesis import given, settings
from hypothesis import strategies as st

from hp9830.numbers.arithmetic import (_out_of_range, unranged_quotient as _quotient, add, aligned_sum, compare, div, mul,
                                      scaled_product)
from hp9830.numbers.errors import Recoverable


def outcome(f, *args):
    try:
        return ("value", f(*args))
    except Recoverable as r:
        return ("recoverable", r.code, r.value)


def machine_value(m: int, digits: int, e: int, negative: bool) -> Decimal:
    v = Decimal(m % 10 ** digits or 1).scaleb(e - digits + 1)
    return -v if negative else v


mantissas = st.integers(1, 10 ** 12 - 1) | st.sampled_from(
    [1, 5, 9, 10 ** 12 - 1, 10 ** 11, 5 * 10 ** 11, 10 ** 12 - 5, 999999999995])
values = st.builds(machine_value, mantissas, st.integers(1, 12),
                   st.integers(-99, 99) | st.sampled_from([-99, -98, -89, -88, 0, 98, 99]),
                   st.booleans())
#: a second operand near the first one's size, or its negative (cancellation)
shifts = st.integers(-13, 13)


def general_quotient(a: Decimal, b: Decimal) -> Decimal:
    if not b or not a:
        return div(a, b)
    q = _quotient(a, b)
    e = q.adjusted()
    return _out_of_range(q) if e > 98 or e < -98 else q


@settings(max_examples=1000, deadline=None)
@given(values, values, shifts, st.booleans())
def test_one_step_agrees_with_the_general_way(a, b, shift, opposite) -> None:
    near = b.scaleb(a.adjusted() - b.adjusted() - shift) if b else b
    if near and not -99 <= near.adjusted() <= 99:
        near = b
    if opposite:
        near = -near
    for y in (b, near, -a):
        assert outcome(add, a, y) == outcome(aligned_sum, a, y)
        assert outcome(mul, a, y) == outcome(scaled_product, a, y)
        if y:
            assert outcome(div, a, y) == outcome(general_quotient, a, y)


def compare_by_difference(a: Decimal, b: Decimal) -> int:
    """The comparison the general way: the sign of the firmware's difference."""
    if a == b:
        return 0
    try:
        d = add(a, -b)
    except Recoverable:
        return 1 if a > b else -1
    return 1 if d > 0 else (-1 if d < 0 else 0)


@settings(max_examples=1000, deadline=None)
@given(values, values, shifts, st.booleans())
def test_the_quick_comparisons_agree_with_the_difference(a, b, shift, opposite) -> None:
    near = b.scaleb(a.adjusted() - b.adjusted() - shift) if b else b
    if near and not -99 <= near.adjusted() <= 99:
        near = b
    if opposite:
        near = -near
    one_unit = a + a.copy_sign(1).scaleb(a.adjusted() - 11) if a else a
    for y in (b, near, -a, a, one_unit, -one_unit, Decimal(0)):
        assert compare(a, y) == compare_by_difference(a, y)
        assert compare(y, a) == compare_by_difference(y, a)


# -- LOG's pseudo-division: the last five j counted in one division each -------------------
def ln_mantissa_step_by_step(m: int) -> int:
    """The register routine as the module doc states it: every step of every j taken."""
    from hp9830.numbers.logarithms import _LN_ALIGNED
    y, total = m, 0
    for j in range(12):
        count = 0
        while count < 9 and y + y // 10 ** j < 10 ** 12:
            y += y // 10 ** j
            count += 1
        total += count * _LN_ALIGNED[j]
    return total


@settings(max_examples=3000, deadline=None)
@given(st.integers(10 ** 11, 10 ** 12 - 1) | st.sampled_from(
    [10 ** 11, 10 ** 12 - 1, 5 * 10 ** 11, 5 * 10 ** 11 - 1, 10 ** 12 - 10 ** 7, 25 * 10 ** 10]))
def test_ln_mantissa_is_the_step_by_step_routine(m):
    from hp9830.numbers.logarithms import ln_mantissa
    assert ln_mantissa.__wrapped__(m) == ln_mantissa_step_by_step(m)


def test_ln_mantissa_next_to_one_and_to_a_tenth():
    from hp9830.numbers.logarithms import ln_mantissa
    for m in [*range(10 ** 12 - 2000, 10 ** 12), *range(10 ** 11, 10 ** 11 + 2000)]:
        assert ln_mantissa.__wrapped__(m) == ln_mantissa_step_by_step(m)

"""ATN's vectoring rotation with the shifts worked out per step agrees with the step-by-step form."""
from __future__ import annotations

from decimal import Decimal

from hypothesis import given, settings
from hypothesis import strategies as st

from hp9830.numbers import trigonometry as T
from hp9830.numbers.registers import UNIT, parts, value


def stepwise_vectoring(t: Decimal) -> Decimal:
    """The rotation as the routine steps it, one rounded shift per subtraction."""
    _, m, e = parts(t)
    j0 = -e
    x = UNIT
    y = m
    counts = []
    for j in range(j0, j0 + 12):
        c = 0
        while y >= x:
            s = T._round_shift(y, 2 * j) if 2 * j < 12 else 0
            y -= x
            x += s
            c += 1
        counts.append(c)
        if y >= UNIT:
            x //= 10
        else:
            y *= 10
    total = 0
    for i, c in enumerate(counts):
        j = j0 + i
        if c:
            total += c * (T._round_shift(T.ATAN_TABLE[j], j - j0) if j <= 5 else 10 ** (11 + j0 - j))
    return value(False, total, -j0)


ratios = st.builds(lambda m, e: Decimal(m).scaleb(e - 11), st.integers(10 ** 11, 10 ** 12 - 1),
                   st.integers(-99, -1)) | st.sampled_from([Decimal(1), Decimal("0.5"), Decimal("1E-99")])


@settings(max_examples=1500, deadline=None)
@given(ratios)
def test_vectoring_agrees_with_the_stepwise_rotation(t: Decimal) -> None:
    assert T._vectoring(t) == stepwise_vectoring(t)

"""The four operations and the comparison against the genuine firmware, pair by pair.

The expected values are firmware outputs: the ``ar_addsub_*`` and ``ar_muldiv_*`` runs of
the third oracle corpus (``tests/oracle3``) READ pairs A, B from DATA and print A+B, A-B
or A*B, A/B with FLOAT 11 (all 12 digits); ``tests/firmware/numbers`` holds the probes of
rounding ties and comparisons.  The property tests check facts the machine guarantees.
"""
from __future__ import annotations

import re
from decimal import Decimal, localcontext
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from hp9830.numbers import Arithmetic
from hp9830.numbers.arithmetic import add, compare, div, mul, sub
from hp9830.numbers.errors import Recoverable

ORACLE3 = Path(__file__).parent / "oracle3"
DATA = re.compile(r"\d+ DATA (.*)")


def corpus(kind: str) -> list[tuple[Decimal, Decimal, Decimal, Decimal]]:
    """(A, B, first result, second result) of every pair in the ``ar_<kind>_*`` runs."""
    rows = []
    for bas in sorted(ORACLE3.glob(f"ar_{kind}_*.bas")):
        values = [Decimal(v) for line in bas.read_text(encoding="utf-8").splitlines()
                  if (m := DATA.match(line)) for v in m.group(1).split(",")]
        printed = bas.with_suffix(".printer.txt").read_text(encoding="utf-8").splitlines()
        pairs = zip(values[0::2], values[1::2])
        for (a, b), line in zip(pairs, printed):
            first, second = line.split()
            rows.append((a, b, Decimal(first), Decimal(second)))
    return rows


ADDSUB = corpus("addsub")
MULDIV = corpus("muldiv")


def test_the_corpus_is_complete() -> None:
    assert len(ADDSUB) == 135 and len(MULDIV) == 135


@pytest.mark.parametrize("a, b, total, difference", ADDSUB, ids=lambda v: str(v))
def test_sum_and_difference_as_the_firmware(a, b, total, difference) -> None:
    assert add(a, b) == total
    assert sub(a, b) == difference


@pytest.mark.parametrize("a, b, product, quotient", MULDIV, ids=lambda v: str(v))
def test_product_and_quotient_as_the_firmware(a, b, product, quotient) -> None:
    assert mul(a, b) == product
    assert div(a, b) == quotient


@pytest.mark.parametrize("a, b, want", [
    ("1", "0.999999999999", "0"),              # rounded at 1's last digit, then normalised
    ("1E12", "999999999999", "0"),
    ("1.5", "-5E-12", "1.5"),                  # 12 places down: dropped whole
    ("2", "1.5E-11", "1.99999999998"),         # a tie in a difference goes towards zero
    ("2", "2.5E-11", "1.99999999997"),
    ("2", "1.50000000001E-11", "1.99999999998"),
    ("1", "-1.5E-11", "1.00000000002"),        # a tie in a sum goes up
    ("1", "-2.5E-11", "1.00000000003"),
])
def test_differences_and_ties(a, b, want) -> None:
    """tests/firmware/numbers/ar_compare_ties and ar_ties_limits_matrix."""
    assert sub(Decimal(a), Decimal(b)) == Decimal(want)


def test_a_carry_is_truncated() -> None:
    assert add(Decimal("9.99999999999"), Decimal("5E-11")) == Decimal(10)
    assert add(Decimal("-7.76337973891E22"), Decimal("-2.38773273748E22")) == Decimal("-1.01511124763E23")
    # rounded at the larger operand's last digit first (firmware probe numbers3/a_carry)
    assert add(Decimal("99999999999.4"), Decimal("1.5707963268")) == Decimal("100000000001")
    assert add(Decimal("9.09226312099E6"), Decimal("9.07736880005E5")) == Decimal("1.00000000010E7")
    assert sub(Decimal("-9.99999999435E52"), Decimal("5.84516411040E43")) == Decimal("-1.00000000002E53")


def test_a_product_below_ten_is_truncated_one_from_ten_up_is_rounded() -> None:
    assert mul(Decimal("0.0019"), Decimal("272.830048171")) == Decimal("0.518377091524")
    assert mul(Decimal(4), Decimal("-0.00879847804489")) == Decimal("-0.0351939121796")
    assert mul(Decimal("1.5"), Decimal("1.00000000001")) == Decimal("1.50000000001")
    assert mul(Decimal("5.00000000005"), Decimal(2)) == Decimal("10.0000000001")


def test_chains_through_a_third() -> None:
    """ar_guard: 1/3 is 0.333333333333, and 1-1/3*3 is 0 only through the subtraction."""
    third = div(Decimal(1), Decimal(3))
    assert third == Decimal("0.333333333333")
    assert mul(third, Decimal(3)) == Decimal("0.999999999999")
    assert sub(Decimal(1), mul(third, Decimal(3))) == 0
    assert mul(Decimal(2), third) == Decimal("0.666666666666")


def test_comparison_is_the_sign_of_the_firmware_difference() -> None:
    assert compare(Decimal(1), Decimal("0.999999999999")) == 0
    assert compare(Decimal("1E12"), Decimal("999999999999")) == 0
    assert compare(Decimal(1), Decimal("1.00000000001")) == -1
    assert compare(Decimal(0), Decimal("1E-99")) == -1
    assert compare(Decimal("9E99"), Decimal("-9E99")) == 1     # beyond the range: still ordered


def test_range_errors_carry_the_substitute() -> None:
    with pytest.raises(Recoverable) as err:
        mul(Decimal("9.99999999999E99"), Decimal(10))
    assert (err.value.code, err.value.value) == (100, Decimal("9.99999999999E99"))
    with pytest.raises(Recoverable) as err:
        sub(Decimal("1E-99"), Decimal("1.1E-99"))
    assert (err.value.code, err.value.value) == (101, 0)
    with pytest.raises(Recoverable) as err:
        div(Decimal(-1), Decimal(0))
    assert (err.value.code, err.value.value) == (103, Decimal("-9.99999999999E99"))


def test_the_unit_substitutes_and_halts_on_the_last_error_of_the_statement() -> None:
    """PRINT EXP(-300);EXP(231) on the firmware: ERROR 101 shown, then ERROR 100 and the
    halt (tests/firmware/control/string_and_stack_errors)."""
    unit = Arithmetic()
    assert unit.mul(Decimal("1E50"), Decimal("1E50")) == Decimal("9.99999999999E99")
    assert unit.div(Decimal("1E-99"), Decimal(10)) == 0
    assert unit.pending is not None and unit.pending.code == 101
    assert [e.code for e in unit.superseded] == [100]


# -- properties the machine guarantees ----------------------------------------------------------
def machine_values():
    """Values of the machine: up to 12 significant digits, exponent -99..99."""
    return st.builds(lambda m, e, s: Decimal(s * m).scaleb(e - 11),
                     st.integers(10 ** 11, 10 ** 12 - 1), st.integers(-99, 99), st.sampled_from([1, -1])) \
        | st.integers(-10 ** 6, 10 ** 6).map(Decimal)


values = machine_values()


@given(values)
def test_zero_and_one_are_neutral(x) -> None:
    assert add(x, Decimal(0)) == x and mul(x, Decimal(1)) == x and div(x, Decimal(1)) == x


@given(values, values)
def test_sum_and_product_are_commutative(x, y) -> None:
    try:
        assert add(x, y) == add(y, x)
        assert mul(x, y) == mul(y, x)
    except Recoverable:
        pass


@given(values, values)
def test_results_have_at_most_twelve_digits(x, y) -> None:
    for f in (add, sub, mul, div):
        try:
            r = f(x, y)
        except Recoverable:
            continue
        assert len(r.normalize().as_tuple().digits) <= 12
        assert r == 0 or -99 <= r.adjusted() <= 99


@given(values)
def test_a_value_minus_itself_is_zero_and_equal_to_itself(x) -> None:
    assert sub(x, x) == 0 and compare(x, x) == 0


@given(values, values)
def test_comparison_agrees_with_the_difference_and_is_antisymmetric(x, y) -> None:
    c = compare(x, y)
    assert c == -compare(y, x)
    if c < 0:
        assert x < y
    elif c > 0:
        assert x > y


@given(values)
def test_int_is_at_most_x_and_sgn_is_the_sign(x) -> None:
    unit = Arithmetic()
    i = unit.int_(x)
    with localcontext() as exact:
        exact.prec = 300
        assert i <= x and x - i < 1 and i == i.to_integral_value()
    assert unit.sgn(x) == (0 if x == 0 else (1 if x > 0 else -1))
    assert unit.neg(unit.neg(x)) == x and unit.abs_(x) >= 0

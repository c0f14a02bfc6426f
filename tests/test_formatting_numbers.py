"""STANDARD, FIXED n and FLOAT n number text, pinned with the firmware's own examples."""
from __future__ import annotations

import re
from decimal import ROUND_HALF_UP, Decimal

import pytest
from hypothesis import given
from hypothesis import strategies as st

from hp9830.machine.formatting import STANDARD, NumberFormat, format_number

from oracle_corpus import ORACLE
_LITERAL_PRINT = re.compile(r"^\d+ PRINT (-?[0-9.]+(?:E[+-]?\d+)?)$")


def literal_prints(case: str) -> list[tuple[str, str]]:
    """(literal, printed line) for each ``PRINT <numeric literal>`` line of a one-line-per-PRINT case."""
    bas = ORACLE / f"{case}.bas"
    if not bas.exists():
        pytest.fail(f"oracle file {bas} not available")
    statements = bas.read_text(encoding="utf-8").splitlines()
    printed = (ORACLE / f"{case}.printer.txt").read_text(encoding="utf-8").split("\n")[:-1]
    statements = [s for s in statements if " PRINT" in s]
    assert len(statements) == len(printed)
    pairs = []
    for statement, line in zip(statements, printed):
        match = _LITERAL_PRINT.match(statement)
        if match:
            pairs.append((match.group(1), line))
    return pairs


@pytest.mark.parametrize(
    "case",
    ["print_std_boundaries", "print_std_digits", "print_std_exponent", "print_std_fractions",
     "print_std_integers", "print_std_trailing_zeros"],
)
def test_standard_literals_print_as_the_firmware_printed_them(case: str) -> None:
    pairs = literal_prints(case)
    assert len(pairs) >= 7
    for literal, line in pairs:
        assert format_number(Decimal(literal)) == line, literal


@pytest.mark.parametrize(
    "value, text",
    [
        ("0.333333333333", " 0.333333333"),  # 1/3
        ("0.666666666666", " 0.666666667"),  # 2/3 (12-digit quotient)
        ("-0.666666666666", "-0.666666667"),
        ("3.14159265359", " 3.141592654"),  # PI
        ("0.142857142857", " 0.142857143"),  # 1/7
        ("1099511627776", " 1.09951E+12"),  # 2^40
        ("33.3333333333", " 33.33333333"),
        ("-0.952412980415", "-0.952412980"),  # COS(60) in RAD: rounding down keeps zeros
        ("4.99999999998", " 5.000000000"),  # 5/3*3
        ("0.999999999999", " 1"),  # 1/3+1/3+1/3
        ("19.9999999999", " 20.00000000"),  # 19.99999999996 as a 12-digit number
        ("0.0999999999996", " 0.100000000"),
        ("-0.005", "-5.00000E-03"),
        ("-1E10", "-1.00000E+10"),
        ("0.000123456789", " 1.23457E-04"),
        ("99999.5", " 99999.5"),
        ("0.500000000001", " 0.5"),  # firmware: only m1..m10 count (fmt_standard_digits)
        ("0.500000000006", " 0.5"),
        ("7595.51038068", " 7595.51038"),
        ("100.0000009", " 100.0000009"),
        ("1.61977518996", " 1.619775190"),  # rounding at m10 keeps the zero it makes
        ("1.00000000006", " 1"),
        ("0.841470984807", " 0.841470985"),  # SIN(1)
    ],
)
def test_standard_computed_values(value: str, text: str) -> None:
    assert format_number(Decimal(value)) == text


def test_rounding_that_adds_an_integer_digit_prints_like_an_exact_number() -> None:
    assert format_number(Decimal("9.99999999999")) == " 10"
    assert format_number(Decimal("99999.9999999")) == " 100000"
    assert format_number(Decimal("999999999.99")) == " 1000000000"
    assert format_number(Decimal("9999999999.5")) == " 1.00000E+10"


def test_rounding_inside_the_field_keeps_its_zeros() -> None:
    assert format_number(Decimal("0.499999999999")) == " 0.500000000"
    assert format_number(Decimal("123.999999999")) == " 124.0000000"
    assert format_number(Decimal("0.099999999999")) == " 0.100000000"


def test_negative_zero_prints_as_zero() -> None:
    assert format_number(Decimal("-0")) == " 0"
    assert format_number(Decimal("-0"), NumberFormat("FIXED", 2)) == " 0.00"


def test_e_form_holds_at_largest_value_instead_of_exponent_100() -> None:
    assert format_number(Decimal("9.99999999999E99")) == " 9.99999E+99"
    assert format_number(Decimal("-9.99999999999E99")) == "-9.99999E+99"


@pytest.mark.parametrize(
    "digits, value, text",
    [
        (2, "1", " 1.00"), (2, "0.333333333333", " 0.33"), (2, "-0.666666666666", "-0.67"),
        (2, "123456.789", " 123456.79"), (2, "0", " 0.00"), (2, "1E15", " 1.00E+15"),
        (0, "2.5", " 3"), (0, "3.5", " 4"), (0, "-0.5", "-1"), (0, "0.4", " 0"),
        (5, "3.14159265359", " 3.14159"), (5, "-3.14159265359", "-3.14159"),
        (9, "123456.789", " 123456.789000000"), (9, "1234567", " 1234567.000000000"),
        (4, "0.333333333333", " 0.3333"), (4, "-0.333333333333", "-0.3333"),
        (2, "12.345", " 12.35"), (2, "0.005", " 0.01"), (2, "99.995", " 100.00"),
        (0, "-2.5", "-3"), (0, "1234567.891", " 1234568"),
        (2, "-1E-5", "-0.00"), (0, "-1E-5", "-0"), (5, "-1E-5", "-0.00001"),
        (2, "999999999999", " 999999999999.00"), (2, "1E11", " 100000000000.00"),
        (5, "1E10", " 10000000000.00000"), (2, "1E12", " 1.00E+12"),
        (2, "1.23456789E15", " 1.23E+15"), (0, "1.23456789E15", " 1E+15"),
        (5, "1.23456789E15", " 1.23457E+15"), (2, "1E-5", " 0.00"),
        (1, "0.05", " 0.1"), (1, "0.15", " 0.2"), (1, "0.25", " 0.3"),
    ],
)
def test_fixed_n(digits: int, value: str, text: str) -> None:
    assert format_number(Decimal(value), NumberFormat("FIXED", digits)) == text


@pytest.mark.parametrize(
    "digits, value, text",
    [
        (3, "1", " 1.000E+00"), (3, "0.333333333333", " 3.333E-01"), (3, "-123456.789", "-1.235E+05"),
        (3, "0", " 0.000E+00"), (0, "12345", " 1E+04"), (9, "3.14159265359", " 3.141592654E+00"),
        (2, "1E-5", " 1.00E-05"), (2, "9.999", " 1.00E+01"), (3, "0.12345", " 1.235E-01"),
        (3, "-2.5", "-2.500E+00"), (3, "1E99", " 1.000E+99"), (9, "1234567.891", " 1.234567891E+06"),
        (11, "3.14159265360", " 3.14159265360E+00"), (0, "0.005", " 5E-03"), (0, "-2.5", "-3E+00"),
        (0, "3.14159265359", " 3E+00"),
    ],
)
def test_float_n(digits: int, value: str, text: str) -> None:
    assert format_number(Decimal(value), NumberFormat("FLOAT", digits)) == text


def test_standard_is_the_default() -> None:
    assert format_number(Decimal("3.14159265359"), STANDARD) == format_number(Decimal("3.14159265359"))


# --- properties over the machine's number range -------------------------------------------

machine_numbers = st.builds(
    lambda sign, digits, exp: Decimal((sign, tuple(int(c) for c in str(digits)), exp - len(str(digits)) + 1)),
    st.integers(0, 1),
    st.integers(1, 999_999_999_999),
    st.integers(-99, 99),
) | st.just(Decimal(0))

formats = st.sampled_from(
    [STANDARD] + [NumberFormat("FIXED", n) for n in range(12)] + [NumberFormat("FLOAT", n) for n in range(12)]
)


@given(machine_numbers, formats)
def test_every_machine_number_formats_with_a_sign_position(x: Decimal, fmt: NumberFormat) -> None:
    text = format_number(x, fmt)
    assert text[0] in " -"
    assert not text.endswith(" ") and not text.startswith("  ")
    assert "E" not in text or re.fullmatch(r"[ -]\d(\.\d+)?E[+-]\d\d", text)


@given(machine_numbers)
def test_standard_text_is_at_most_twelve_characters_and_close_to_the_value(x: Decimal) -> None:
    text = format_number(x)
    assert len(text) <= 12
    shown = Decimal(text.strip())
    if x != 0:
        assert abs(shown - x) <= abs(x) * Decimal("5E-6")


@given(machine_numbers.filter(lambda x: abs(x) < Decimal("1E12")), st.integers(0, 11))
def test_fixed_round_trips_to_the_value_rounded_half_away_from_zero(x: Decimal, n: int) -> None:
    text = format_number(x, NumberFormat("FIXED", n))
    expected = x.quantize(Decimal(1).scaleb(-n), rounding=ROUND_HALF_UP)
    assert Decimal(text.strip()) == expected
    assert len(text.split(".")[1]) == n if n else "." not in text

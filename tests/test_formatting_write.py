"""FORMAT parsing and WRITE (15,n) output, checked against the firmware's printer lines."""
from __future__ import annotations

from decimal import Context, Decimal

import pytest

from hp9830.machine.errors import BasicError
from hp9830.language.format_spec import Literal, NewLine, NumericField, parse_format
from hp9830.machine.format_spec import format_field, format_label, write_lines

from oracle_corpus import oracle_lines

PI = Decimal("3.14159265359")


def D(value: str | int) -> Decimal:
    return Decimal(value)


class S(str):
    """A BASIC string item in a WRITE list (other items are numbers)."""


def writes(fmt: str, *records: list) -> list[str]:
    spec = parse_format(fmt)
    lines: list[str] = []
    for values in records:
        lines += write_lines(spec, [str(v) if isinstance(v, S) else D(v) for v in values])
    return lines


def test_fixed_field_right_justified_with_dollar_fill_on_overflow() -> None:
    values = [PI, -PI, 0, "0.333333333333", "-0.000004", "12345.6789", "123456.789"]
    assert writes("F10.5", *[[v] for v in values]) == oracle_lines("write_f10_5")


def test_fixed_fields_in_a_loop_of_negative_and_positive_values() -> None:
    lines: list[str] = []
    ctx = Context(prec=12)
    for x in range(-10, 11, 5):
        lines += writes("F4.0", [x])
        lines += writes("F8.2", [ctx.divide(D(x), D(3))])
        lines += writes("F8.3", [ctx.divide(D(x), D(7))])
    assert lines == oracle_lines("write_f4_f8")


def test_field_overflow_fills_with_dollars() -> None:
    lines = writes("F5.2", ["12345.678"], ["99.999"], ["-9.99"])
    lines += writes("F4.0", [12345], [-999]) + writes("E8.2", ["123.456"])
    assert lines == oracle_lines("write_field_overflow")


def test_list_longer_than_format_restarts_it_on_a_new_line() -> None:
    lines = writes("F6.1,F6.1", [1, 2, 3, 4, 5]) + writes('"V",F5.1', [1, 2, 3])
    assert lines == oracle_lines("write_list_reuse")


def test_blank_fields_before_numbers_as_in_thesis_root_printout() -> None:
    lines = writes("4X,F10.5,4X,F10.5", ["-1.23456", 0], ["0.5", "2.75"], ["-12.5", "-0.00001"])
    assert lines == oracle_lines("write_mixed_4x")


def test_repeat_count_and_list_shorter_or_longer_than_format() -> None:
    lines = writes(
        "4F15.7", [1, 2, 3, 4], ["1.5", "-2.25"], [1, 2, 3, 4, 5, 6],
        [PI, -PI, "1E-8", "0.333333333333", "0.666666666667"],
    )
    assert lines == oracle_lines("write_repeat_4f15_7")


def test_decimal_rounding_half_away_from_zero() -> None:
    lines = writes("F6.2", ["2.345"], ["2.355"], ["-2.345"], ["0.005"], ["0.004999"], ["1.995"])
    lines += writes("F4.0", ["0.5"], ["1.5"], ["-0.5"], ["2.5"])
    assert lines == oracle_lines("write_rounding")


def test_trailing_literal_after_last_value_and_blanks_before_field() -> None:
    lines = writes('F6.2,"  END"', ["3.14159"]) + writes("10X,F6.2", [-1])
    assert lines == oracle_lines("write_string_list")


def test_empty_list_prints_the_format_literals() -> None:
    assert writes('45"*"', []) == [oracle_lines("thesis_roots")[0]]
    assert writes('22" *"', []) == [" *" * 22]
    assert writes('10X,"*",3X,"#"', []) == ["          *   #"]


def test_thesis_root_printout_lines() -> None:
    expected = oracle_lines("thesis_roots")
    assert writes("4X,F10.5,4X,F10.5", ["-0.5", 0], ["-2.25", 0]) == expected[3:5]
    assert writes("4X, F10.5, 4X, F10.5", ["-0.01", "0.1"], ["-0.01", "-0.1"]) == expected[6:8]


@pytest.mark.parametrize(
    "spec, value, text",
    [
        ("F10.2", PI, "      3.14"),
        ("F6.1", "1.25", "   1.3"),
        ("F6.2", "-1.5", " -1.50"),
        ("F20.15", "0.333333333333", "   0.333333333333000"),
        ("F10.0", "2.5", "         3"),
        ("F10.0", "-3.5", "        -4"),
        ("F4.0", "0.4", "   0"),
        ("F3.0", "-10", "-10"),
        ("F3.0", "999", "$$$"),
        ("F3.1", "-1", "$$$"),
        ("F10.2", "-0.001", "     -0.00"),
        ("F10.2", "1E20", "  1.00E+20"),
        ("F20.2", "1E12", "    1000000000000.00"),
        ("E12.4", PI, "  3.1416E+00"),
        ("E10.3", "12345", " 1.235E+04"),
        ("E8.1", "-123.456", "-1.2E+02"),
        ("E12.4", "-0.000123", " -1.2300E-04"),
        ("E15.6", "1E-50", "   1.000000E-50"),
        ("E9.2", "-1.5", "-1.50E+00"),
        ("E5.1", "5", "$$$$$"),
    ],
)
def test_reference_field_examples(spec: str, value: str | Decimal, text: str) -> None:
    (field,) = parse_format(spec).items
    assert isinstance(field, NumericField)
    assert format_field(field, D(value)) == text


def test_string_item_copied_without_using_a_field() -> None:
    assert writes("F10.2", [S("STR"), 5]) == ["STR      5.00"]


def test_literal_before_field_and_repeat_factor() -> None:
    assert writes('"A",F5.0,"B"', [7]) == ["A    7B"]
    assert writes("3F8.2", [1, 2, 3]) == ["    1.00    2.00    3.00"]
    assert writes("3X,F3.0", [-5]) == ["    -5"]


def test_slash_starts_a_new_line() -> None:
    assert writes("F6.1,/,F6.1", [1, 2]) == ["   1.0", "   2.0"]


def test_trailing_semicolon_continues_the_line() -> None:
    spec = parse_format("F10.2")
    first = write_lines(spec, [D(1)])
    assert write_lines(spec, [D(2)], pending=first[-1]) == ["      1.00      2.00"]


def test_format_without_field_sends_its_literals_then_the_value() -> None:
    # firmware probe tests/firmware/writing/write_forms: FORMAT "A",/,"B" and WRITE 1
    assert write_lines(parse_format('"A",/,"B"'), [D(1)]) == ["A", "B 1"]


def test_string_value_follows_the_literals_before_the_next_field() -> None:
    # firmware probe tests/firmware/writing/write_forms
    assert write_lines(parse_format('"[",F6.2,"]"'), ["AB", D(1), "CD"]) == ["[AB  1.00]", "[CD"]
    assert write_lines(parse_format('"[",F6.2,"]"'), [D(1), "XY", D(2)]) == ["[  1.00]", "[XY  2.00]"]


def test_label_text_is_the_write_record() -> None:
    assert format_label(parse_format("F4.0"), [D(50)]) == "  50"
    assert format_label(parse_format("F8.3"), [PI]) == "   3.142"


def test_parse_expands_repeats_and_drops_blanks() -> None:
    spec = parse_format('2F5.1, 3X, 2"ab", /')
    assert spec.items == (
        NumericField("F", 5, 1), NumericField("F", 5, 1), Literal("   "), Literal("abab"), NewLine()
    )
    assert spec.text == '2F5.1,3X,2"ab",/'


@pytest.mark.parametrize(
    "text, code",
    [
        ("F10.2 E12.4", 14),
        ("Q5", 32),
        ("F.2", 4),
        ("3X,F10", 32),
        ("", 32),
        ("F10.2,", 32),
        ("(F10.2)", 32),
        ("E10", 32),
        ("2(F5.1,X)", 32),
        ("F8.2/F8.2", 14),
        ("I5", 32),
        ('"ABC', 20),
    ],
)
def test_entry_errors_match_the_firmware(text: str, code: int) -> None:
    with pytest.raises(BasicError) as err:
        parse_format(text)
    assert err.value.code == code


@pytest.mark.parametrize("text", ["F10.2", '"ABC",F5.1', "2F10.2", "B,F4.0", '45"*"', '22" *"', "4X, F10.5, 4X, F10.5"])
def test_accepted_formats(text: str) -> None:
    assert parse_format(text).items

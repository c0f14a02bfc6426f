"""Free-memory words after LIST against the twelve oracle cases that end with LIST.

The stored program is read from the end of each ``NAME.printer.txt`` (the LIST
output: an empty line, one line per stored line, an empty line); the expected
number is the last display state.  The variables each run created are read off
its ``.bas``: only list_only (X) and list_listing (A, then DIM B[3,4] before the
ERROR 40 in line 70; the FOR in line 50 is skipped by the IF) create any; every
``ee_*`` program jumps from line 20 to 900 or assigns nothing.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from hp9830.machine.memory import (EMPTY_FREE_WORDS, constant_words, free_words, line_words,
                                   program_words, significant_digits, variable_words)

_LOCAL = Path(__file__).with_name("oracle")
ORACLE = _LOCAL

LIST_CASES = ["ee_def", "ee_dim0", "ee_dimbig", "ee_io", "ee_keywords", "ee_longline",
              "ee_longline2", "ee_misc", "ee_numbers", "ee_plot", "list_listing", "list_only"]
RUN_VARIABLES: dict[str, dict] = {
    "list_only": {"simple": 1},
    "list_listing": {"simple": 1, "arrays": [12]},
}


def stored_listing(name: str) -> list[str]:
    """The lines of the final LIST block of a case's printer output."""
    lines = (ORACLE / f"{name}.printer.txt").read_text(encoding="utf-8").split("\n")
    assert lines[-2:] == ["", ""], "a listing ends with an empty line"
    end = len(lines) - 2
    start = end - 1
    while lines[start] != "":
        start -= 1
    return lines[start + 1:end]


def shown_after_list(name: str) -> int:
    return int((ORACLE / f"{name}.display.txt").read_text(encoding="utf-8").splitlines()[-1])


@pytest.mark.parametrize("name", LIST_CASES)
def test_free_words_match_the_firmware(name: str) -> None:
    assert "@TYPE LIST" in (ORACLE / f"{name}.inputs").read_text(encoding="utf-8")
    listing = stored_listing(name)
    assert listing and listing[-1].endswith("END ")
    assert free_words(listing, **RUN_VARIABLES.get(name, {})) == shown_after_list(name)


def test_line_costs_seen_in_the_differences() -> None:
    assert line_words("20 GOTO 900") == 4                       # ee_longline - ee_dim0
    assert line_words("910 END ") == 3
    assert line_words("280 X=Y=3") == line_words("250 X=3") + 1
    assert line_words("270 X=(3)") == line_words("250 X=3") + 2
    assert line_words("150 LET X=3") == line_words("250 X=3")
    assert line_words('100 PRINT "' + "A" * 68 + '"') == 38
    assert line_words('120 PRINT "' + "C" * 67 + '"') == 38


def test_constants_take_words_by_significant_digits() -> None:
    assert significant_digits("123456789012000") == 12
    assert significant_digits("0.00000000000000000001") == 1
    assert significant_digits("1.5E+01") == 2
    assert significant_digits("0") == 1
    assert [constant_words(c) for c in ("5", "900", "0.5", "1E-99", "15", "12345", "123456", "9.99999999999E+99")] \
        == [1, 1, 1, 1, 1, 1, 3, 4]
    assert constant_words("1.5") == 2


def test_line_costs_measured_by_deleting_lines_one_by_one() -> None:
    """Firmware probe (tests/oracle/lang_mem2): LIST's free words after each DELETE."""
    assert line_words("100 MAT PRINT A,B") == 4                  # MAT PRINT is one word
    assert line_words("220 MAT READ A[2,2]") == 8
    assert line_words("620 RETURN 100") == 5                     # its value is not packed
    assert line_words("630 GOSUB 100 OF 2") == 7
    assert line_words("290 IF A$<B$ THEN 100") == 7              # the second string its own word
    assert line_words("540 WRITE (15,100)WBYTE65") == 10         # small integers: one word
    assert line_words("650 REM ABCDEFGHIJ") == line_words("660 REM ABCDEFGHI") == 8
    assert line_words("670 FORMAT F5.1,F6.2") == 12


def test_fn_is_an_operator_word_only_inside_an_expression() -> None:
    assert line_words("160 DEF FNE(X)") == 5
    assert line_words("10 Y=FNA(X)") == line_words("10 Y=(X)") + 1


def test_variables_and_empty_memory() -> None:
    assert variable_words(1, [], []) == 6
    assert variable_words(0, [12], []) == 52
    assert variable_words(2, [3, 4], [10]) == 12 + 16 + 20 + 8
    assert free_words([]) == EMPTY_FREE_WORDS
    assert program_words(["10 PRINT \"A\"", "20 END "]) == line_words('10 PRINT "A"') + 3


def test_a_line_without_number_is_refused() -> None:
    with pytest.raises(ValueError, match="not a listed program line"):
        line_words("PRINT 3")

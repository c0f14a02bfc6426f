"""The run loop's statement count and the counted loop's short way, against the general
rules they stand for.

The run loop numbers statements from a range up to the next checkpoint (the step limit
or a multiple of 256) and ends at a sentinel past the last statement; NEXT steps a loop
it stepped last without looking at its frame again.  These cases hold both to what the
plain rules give: the step limit stops before the statement that would pass it, in that
statement's line; a run that ends exactly at the limit ends normally; a loop whose body
changes its variable, a loop entered again, loops nested under one NEXT and a loop left
by GOTO step as the general sum does.
"""
from __future__ import annotations

import pytest

import hp9830


def printed(source: str, **limits) -> list[str]:
    result = hp9830.run(source, **limits)
    assert result.error is None, result.error
    return result.printer.split()


@pytest.mark.parametrize("limit, line", [(1, 20), (2, 30), (3, 20), (4, 30), (9, 40)])
def test_the_step_limit_stops_before_the_statement_that_would_pass_it(limit: int, line: int) -> None:
    source = "10 X=0\n20 X=X+1\n30 IF X<4 THEN 20\n40 PRINT X\n50 END\n"
    result = hp9830.run(source, max_steps=limit)
    assert result.error == f"run stopped: step limit of {limit} statements reached in line {line}"


@pytest.mark.parametrize("extra", [0, 1, 2, 300])
def test_a_run_that_ends_at_its_step_limit_ends_normally(extra: int) -> None:
    source = "10 FOR I=1 TO 100\n20 NEXT I\n30 PRINT I\n40 END\n"
    # FOR, 100 NEXTs, PRINT, END: 103 statements
    result = hp9830.run(source, max_steps=103 + extra)
    assert result.error is None and result.printer.split() == ["101"]
    assert hp9830.run(source, max_steps=102).error.endswith("in line 40")


def test_a_run_past_the_last_line_at_a_multiple_of_256_statements() -> None:
    # 1 + 254 NEXTs + 1 PRINT = 256 statements, then the run goes past the last line
    source = "10 FOR I=1 TO 254\n20 NEXT I\n30 PRINT I\n"
    result = hp9830.run(source, max_steps=256)
    assert result.printer.split() == ["255"]
    assert result.error == "ERROR 50 IN LINE 30"


def test_a_body_that_changes_the_variable_steps_from_the_new_value() -> None:
    source = "10 FOR I=1 TO 10\n20 PRINT I;\n30 IF I#3 THEN 50\n40 I=7.5\n50 NEXT I\n60 PRINT I\n70 END\n"
    assert printed(source) == ["1", "2", "3", "8.5", "9.5", "10.5"]


def test_a_loop_begun_again_starts_from_its_new_frame() -> None:
    source = ("10 FOR K=1 TO 2\n20 FOR I=1 TO 3\n30 PRINT I;\n40 NEXT I\n50 NEXT K\n"
              "60 FOR I=5 TO 4 STEP -1\n70 PRINT I;\n80 NEXT I\n90 PRINT I\n99 END\n")
    assert printed(source) == ["1", "2", "3", "1", "2", "3", "5", "4", "3"]


def test_a_loop_left_by_goto_and_its_variable_used_again() -> None:
    source = ("10 FOR I=1 TO 100\n20 IF I=3 THEN 40\n30 NEXT I\n40 PRINT I\n"
              "50 FOR J=1 TO 2\n60 FOR I=1 TO 2\n70 NEXT J\n80 PRINT I;J\n90 NEXT I\n99 END\n")
    # NEXT J drops the I loop begun inside it, so the NEXT I after the J loop has none
    result = hp9830.run(source)
    assert result.printer.split() == ["3", "1", "3"]
    assert result.error == "ERROR 48 IN LINE 90"


def test_a_step_that_leaves_the_exact_integers_takes_the_general_sum() -> None:
    # the limit is beyond 1E11, so the loop is not counted in integers: each sum is the
    # firmware's, rounded at the larger operand's last digit (1.04999999998E12 + 5E10
    # loses its last digit)
    source = "10 FLOAT 11\n20 FOR I=99999999998 TO 1E12 STEP 5E10\n30 NEXT I\n40 PRINT I\n50 END\n"
    assert printed(source) == ["1.04999999999E+12"]


def test_a_counted_loop_that_ends_past_1e11() -> None:
    source = ("10 FLOAT 11\n20 FOR I=99999999990 TO 99999999999 STEP 7\n30 NEXT I\n"
              "40 PRINT I\n50 END\n")
    assert printed(source) == ["1.00000000004E+11"]


def test_a_fraction_step_is_the_firmware_sum_each_time() -> None:
    source = "10 FOR I=0 TO 1 STEP 0.1\n20 NEXT I\n30 PRINT I\n40 END\n"
    assert printed(source) == ["1.1"]

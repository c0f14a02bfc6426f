"""The machine attended from power-on by the keyboard script alone (``--at-keyboard``).

This is what a recorded console session replays: program lines typed with END OF LINE
(``@LINE``), RUN typed, STOP pressed while the program runs after a known number of
statements (``@STOP n``), STEP, STOP at an INPUT, calculator mode.  The expected
printer text is worked out by hand from the programs (each case says how).
"""
from __future__ import annotations

from hp9830.devices.keyboard import Keyboard, parse_action, script_line
from hp9830.runner import run_program

COUNTER = """@LINE 10 X=0
@LINE 20 X=X+1
@LINE 25 PRINT X
@LINE 30 IF X<5 THEN 20
@LINE 40 END
@TYPE RUN
"""


def attend(script: str):
    return run_program("", Keyboard.from_text(script), at_keyboard=True)


def test_typed_lines_are_stored_and_run() -> None:
    result = attend(COUNTER)
    assert result.printer == "".join(f" {n}\n" for n in range(1, 6))
    assert result.exit_code == 0


def test_refused_line_shows_its_error_and_is_not_stored() -> None:
    result = attend("@LINE 10 PRINT 2+\n@LINE 20 END\n@TYPE LIST\n")
    assert result.entry_errors == ["ERROR 6 IN LINE 10"]
    assert "ERROR 6 IN LINE 10" in result.display
    assert result.printer == "\n20 END \n\n"


def test_stop_after_a_statement_count_halts_there_and_cont_goes_on() -> None:
    # the STOP key is looked at every 256 statements; line 10, then three per X: at the
    # look after 255 statements (X=85 printed, line 30 next) STOP halts the loop
    script = COUNTER.replace("X<5", "X<300") + "@STOP 200\n@TYPE PRINT X\n@CONT\n"
    result = attend(script)
    numbers = [int(n) for n in result.printer.split()]
    assert numbers == list(range(1, 86)) + [85] + list(range(86, 301))


def test_step_carries_out_one_line_at_a_time() -> None:
    # after END, STEP starts again at the first line: X=0, then X=X+1, then PRINT X
    result = attend(COUNTER + "@KEY STEP\n@KEY STEP\n@KEY STEP\n")
    assert result.printer.endswith(" 5\n 1\n")


def test_stop_at_input_halts_and_cont_asks_again() -> None:
    script = "@LINE 10 INPUT A\n@LINE 20 PRINT A*2\n@LINE 30 END\n@TYPE RUN\n@KEY STOP\n@CONT\n21\n"
    result = attend(script)
    assert result.printer == " 42\n"
    assert result.exit_code == 0


def test_calculator_at_power_on() -> None:
    result = attend("@TYPE 2+3*4\n")
    assert result.display[-1] == " 14"


def test_every_action_reads_back_from_its_script_line() -> None:
    for line in ["3,4", "@CONT", "@CONT 20", "@TYPE LIST", "@LINE 10 PRINT X", "@CHARS AB",
                 "@KEY LEFT STOP", "@PAPER", "@STOP 1234"]:
        assert script_line(parse_action(line)) == line
    assert parse_action(script_line(parse_action("@TYPE @X"))).text == "@X"

"""Free words the genuine firmware showed while lines were deleted one by one
(``tests/firmware/memory/by_deletion``): each DIM line's words and each string
variable's words, against the emulator's counts."""
from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from hp9830.language.listing import list_line
from hp9830.language.parser import parse_program
from hp9830.machine.memory import _stored_line_words, stored_variable_words

CASE = Path(__file__).parent / "firmware" / "memory" / "by_deletion" / "variables"


def settled(lines: list[str]) -> list[str]:
    return [a for a, b in zip(lines, lines[1:] + [None]) if b is None or not b.startswith(a)]


def listed_free_words() -> list[int]:
    """The number shown after each LIST 9999, in order."""
    states = settled((CASE.with_suffix(".display.txt")).read_text(encoding="utf-8").splitlines())
    return [int(b) for a, b in zip(states, states[1:]) if a == "LIST 9999"]


def program_lines():
    program = parse_program(CASE.with_suffix(".bas").read_text(encoding="utf-8"))
    return program.ordered()


FREE = listed_free_words()
#: (line number, text) of the line deleted at each step, as the probe deleted them
STEPS = [(int(m.group(1)), m.group(2)) for m in
         (re.match(r"(\d+) (.*)", l) for l in CASE.with_suffix(".bas").read_text().splitlines())
         if m and m.group(1) != "9000"]
REFUSED = {140}          # DIM N[1000]: ERROR 4 at entry on the firmware, never stored


def after_delete(k: int) -> int:
    return FREE[2 * k + 1]


def after_run(k: int) -> int:
    return FREE[2 * k + 2]


def test_the_log_holds_the_steps_up_to_line_390() -> None:
    assert len(FREE) >= 2 * 39 + 1
    assert FREE[0] == 14764


@pytest.mark.parametrize("k", range(1, 35))
def test_deleting_a_dim_line_frees_its_stored_words(k: int) -> None:
    number, text = STEPS[k]
    lines = {line.number: line for line in program_lines()}
    if number not in REFUSED and number not in lines:
        pytest.skip(f"line {number} ({text}) is refused at entry here, stored on the firmware")
    words = 0 if number in REFUSED else _stored_line_words(list_line(lines[number]))
    assert after_delete(k) - after_run(k - 1) == words


@pytest.mark.parametrize("k", [k for k, (_, text) in enumerate(STEPS) if "$[" in text])
def test_a_string_variable_takes_three_words_and_one_for_two_characters(k: int) -> None:
    _, text = STEPS[k]
    size = int(re.search(r"\[(\d+)\]", text).group(1))
    assert after_run(k) - after_delete(k) == stored_variable_words(0, (), [size])
    assert stored_variable_words(0, (), [size]) == 3 + math.ceil(size / 2)


def test_a_run_ending_in_error_37_leaves_no_variables_counted() -> None:
    # lines 10..210 deleted one by one, each RUN stopping with ERROR 37 in line 390:
    # the free words after the RUN are those after the DELETE
    for k in range(0, 21):
        assert after_run(k) == after_delete(k)


def test_a_run_holds_its_strings_and_the_default_arrays_and_no_word_for_dfc() -> None:
    """The program as it stood after line 220 was deleted (lines 230 on), RUN (ERROR 74 in
    line 380), LIST: the firmware showed 14031 free words -- the 13 strings, Q1 and Q2, W$
    with its default length, V[3] and U[2,3] at their default sizes, the two DFC lines'
    functions nothing."""
    from hp9830.devices.keyboard import Keyboard
    from hp9830.runner import run_program
    source = "\n".join(l for l in CASE.with_suffix(".bas").read_text().splitlines()
                       if int(l.split()[0]) >= 230)
    result = run_program(source, Keyboard.from_lines(["@TYPE LIST 9999"]))
    assert after_run(21) == 14031
    assert result.display[-1] == str(after_run(21))


RUNAWAY = Path(__file__).parent / "firmware" / "memory" / "runaway"


def test_runaway_gosub_depths_against_the_firmware() -> None:
    """firmware/memory/runaway/rw1: the depth each runaway GOSUB segment reaches and the line
    of its ERROR 2 (a longer expression, a DEF FN call, a GOSUB k OF ...), and ws1, ws2:
    what 22 statements need (README)."""
    from hp9830.devices.keyboard import Keyboard
    from hp9830.runner import run_program

    def errors(states):
        return [s for i, s in enumerate(states) if s.startswith("ERROR") and (i == 0 or states[i - 1] != s)]
    for name, off in (("rw1", ()), ("ws1", ()), ("ws2", ())):
        result = run_program((RUNAWAY / f"{name}.bas").read_text(),
                             Keyboard.from_file(RUNAWAY / f"{name}.inputs"))
        got = result.printer.splitlines()
        want = (RUNAWAY / f"{name}.printer.txt").read_text().splitlines()
        assert len(got) == len(want)
        assert [g for k, g in enumerate(got) if k not in off] == [w for k, w in enumerate(want) if k not in off]
        assert errors(result.display) == errors((RUNAWAY / f"{name}.display.txt").read_text().splitlines())

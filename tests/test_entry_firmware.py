"""Entry rules and stored words against the firmware probes of ``tests/firmware/entry``."""
from __future__ import annotations

import re
from pathlib import Path

from hp9830.language.listing import list_line
from hp9830.language.parser import parse_program
from hp9830.machine.memory import _stored_line_words

HERE = Path(__file__).parent / "firmware" / "entry"


def _freed_by_delete(case: str) -> dict[int, int]:
    """Words each ``DELETE n`` gave back, from the free words shown after each LIST 9999."""
    freed: dict[int, int] = {}
    deleted, before = None, None
    for state in (HERE / f"{case}.display.txt").read_text().splitlines():
        m = re.fullmatch(r"DELETE (\d+)", state)
        if m:
            deleted = int(m.group(1))
        elif re.fullmatch(r"\d{4,5}", state):
            if before is not None and deleted is not None and int(state) != before:
                freed[deleted] = int(state) - before
            before = int(state)
    return freed


def test_every_format_line_takes_the_words_the_firmware_gave_back_when_it_was_deleted():
    freed = _freed_by_delete("format_words")
    listed = [line for line in (HERE / "format_words.printer.txt").read_text().splitlines()
              if re.match(r"\d+ FORMAT", line)]
    assert len(freed) == len(listed) == 27
    for line in listed:
        assert _stored_line_words(line) == freed[int(line.split()[0])], line


def test_a_com_line_is_refused_once_any_line_is_stored():
    program = parse_program("20 PRINT A\n10 COM A\n")
    assert [(e.number, e.code) for e in program.entry_errors] == [(10, 33)]
    program = parse_program("20 COM A\n10 PRINT A\n30 COM B\n")
    assert sorted(program.lines) == [10, 20]
    assert [(e.number, e.code) for e in program.entry_errors] == [(30, 33)]


def test_com_refused_before_its_operands_are_read():
    program = parse_program("10 PRINT\n20 COM\n")
    assert [(e.number, e.code) for e in program.entry_errors] == [(20, 33)]
    program = parse_program("20 COM\n")
    assert [(e.number, e.code) for e in program.entry_errors] == [(20, 26)]


def test_a_bad_of_list_is_error_14_after_a_constant_selector_and_4_after_a_variable():
    errors = (HERE / "of_data.entry_errors.txt").read_text()
    for line, number in (("20 GOTO 2 OF", 14), ("90 GOTO 2 OF 1.5", 14), ("10 GOTO X OF", 4),
                         ("50 GOTO X OF 0", 4), ("70 GOTO X OF 100,0", 4)):
        assert f"{line}\n    => ERROR {number} IN LINE {line.split()[0]}" in errors
    program = parse_program("20 GOTO 2 OF\n50 GOTO X OF 0\n90 GOTO 2 OF 1.5\n99 END\n")
    assert [e.message() for e in program.entry_errors] == [
        "ERROR 14 IN LINE 20", "ERROR 4 IN LINE 50", "ERROR 14 IN LINE 90"]


def test_a_signed_zero_in_data_lists_as_zero():
    assert "160 DATA 0\n170 DATA 0,0\n" in (HERE / "of_data.printer.txt").read_text()
    program = parse_program("160 DATA -0\n170 DATA -0.0,+0,-5\n")
    assert [list_line(line) for line in program.lines.values()] == ["160 DATA 0", "170 DATA 0,0,-5"]

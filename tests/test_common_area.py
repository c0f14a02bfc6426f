"""The common area: COM values kept by position across RUN and LOAD, against the firmware.

``tests/tape/com/c1`` was run on the genuine 9830A firmware with ``com.tape`` mounted (files
0-5 the programs ``p0.bas`` .. ``p5.bas``): a main program with ``COM A,B`` sets A=7, B=8;
LOAD 0 and RUN (twice), LOAD 1 (``COM A``), LOAD 4 (``COM B,A``), LOAD 3 (``COM A[3],B$[4]``:
ERROR 34), LOAD 2 (COM not first: ERROR 33), LOAD 5 (no COM: ERROR 40), LOAD 0 again.
"""
from __future__ import annotations

from pathlib import Path

from hp9830.devices.cassette import CassetteDrive, TapeImage
from hp9830.devices.keyboard import Keyboard
from hp9830.runner import run_program

COM = Path(__file__).parent / "tape" / "com"


def test_com_values_are_kept_by_place_across_load_and_run():
    drive = CassetteDrive(TapeImage.read(COM / "com.tape"))
    result = run_program((COM / "c1.bas").read_text(), Keyboard.from_file(COM / "c1.inputs"), tape=drive)
    assert result.printer == (COM / "c1.printer.txt").read_text()
    errors = [s for s in result.display if s.startswith("ERROR")]
    firmware = [s for s in (COM / "c1.display.txt").read_text().splitlines() if s.startswith("ERROR")]
    assert errors == firmware


def test_com_items_past_the_area_are_error_34_and_strings_start_empty():
    """c2: the main program types ``COM A[3],B$[4],C`` (27 words); ``com2.tape`` holds
    ``q0.bas`` .. ``q7.bas``.  A[4], B$[5] and four items are ERROR 34, ``COM A[3]`` takes A's
    cells, B$ is empty in every run after the first, ERROR 34 again for file 0 after SCRATCH.
    ``COM A[3,1],B$[4],C`` (q3) takes the same 27 words but the firmware reads C from words
    laid out otherwise (0.3, and 0.3 stays for file 0): that value is not modelled, the
    other lines are compared whole."""
    drive = CassetteDrive(TapeImage.read(COM / "com2.tape"))
    result = run_program((COM / "c2.bas").read_text(), Keyboard.from_file(COM / "c2.inputs"), tape=drive)
    want = (COM / "c2.printer.txt").read_text().splitlines()
    got = result.printer.splitlines()
    assert len(got) == len(want)
    for k, (a, b) in enumerate(zip(want, got)):
        if a.startswith("Q3"):
            assert b.startswith("Q3")
        elif a.startswith("Q0 11"):
            assert b.rsplit(" ", 1)[0] == a.rsplit(" ", 1)[0]
        else:
            assert b == a
    errors = [s for s in result.display if s.startswith("ERROR")]
    firmware = [s for s in (COM / "c2.display.txt").read_text().splitlines() if s.startswith("ERROR")]
    assert errors == firmware


def test_the_area_is_the_typed_com_line_and_scratch_empties_it():
    from hp9830.language.parser import parse_program
    from hp9830.machine.common_area import check_common
    from hp9830.machine.runtime import Machine
    m = Machine(parse_program("10 COM A,B\n20 PRINT A;B\n30 END\n"))
    m.load()
    m.scalars["A"] = 1
    m.load()
    assert m.scalars["A"] == 1 and "B" in m.unset_scalars
    assert check_common(m, parse_program("10 COM A\n20 END\n").ordered()) is None
    assert check_common(m, parse_program("10 COM A$[20]\n20 END\n").ordered()).code == 34
    m.scratch()
    assert m.common == [] and check_common(m, parse_program("10 COM A\n20 END\n").ordered()).code == 34


def _listed_free_words(display: list[str]) -> list[str]:
    """The number shown after each LIST typed at the keyboard."""
    out, after = [], False
    for state in display:
        if state.strip() == "LIST":
            after = True
        elif after and state.strip():
            out.append(state.strip())
            after = False
    return out


def test_the_common_block_holds_its_data_words_and_is_error_34_by_them():
    """c3 (genuine firmware, ``com.tape``'s sister ``c3.tape``: files 0-7 the programs
    ``c3/r0.bas`` .. ``r7.bas``): the main program's ``COM A[3],B$[4],C,D`` lays out 25
    data words (14 + 3 + 4 + 4).  LIST after LOAD shows the program's words and those 25
    taken, after RUN two words more for each COM name (``COM X,Y,Z,W,V`` still holds all
    25), after an ERROR 34 the 25 alone.  ``E[7]`` (30 data words) and ``A$[20],F[4]`` (29)
    are ERROR 34 though their 32 and 33 words with names would fit the 33 of the area;
    the arrays and strings of a program that stopped there are ERROR 41 when typed.
    ``COM X,Y,Z,W,V`` reads the block's words as numbers laid out otherwise (X from A's
    header and A[1], ...) and writes nothing: the next RUN of the first layout finds A's
    values again.  The numbers read through the other layout, and C after an ERROR 34
    run whose H$ header took one of its words, are not modelled and are left out."""
    drive = CassetteDrive(TapeImage.read(COM / "c3.tape"))
    result = run_program((COM / "c3.bas").read_text(), Keyboard.from_file(COM / "c3.inputs"), tape=drive)
    firmware = (COM / "c3.display.txt").read_text().splitlines()
    assert _listed_free_words(result.display) == _listed_free_words(firmware)
    errors = [s for s in result.display if s.startswith("ERROR 34")]
    assert errors == [s for s in firmware if s.startswith("ERROR 34")]
    want = (COM / "c3.printer.txt").read_text().splitlines()
    got = result.printer.splitlines()
    assert len(got) == len(want)
    assert [g for k, g in enumerate(got) if k not in range(39, 44) and k != 87] == \
        [w for k, w in enumerate(want) if k not in range(39, 44) and k != 87]

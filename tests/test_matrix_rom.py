"""Matrix ROM arithmetic: INV, DET and MAT * against the firmware's printed round-off.

Sources: the oracle case ``mat_inv_det`` (real 9830A firmware), the reference manual §4
(observed INV/DET printouts and error numbers), and the thesis program STRESP (MAT *
accumulation, see tests/test_thesis_stresp.py).
"""
from __future__ import annotations

from decimal import Decimal
from pathlib import Path

import pytest

from hp9830.devices.keyboard import Keyboard
from hp9830.language import ast
from hp9830.machine.errors import BasicError
from hp9830.machine.formatting import format_number
from hp9830.roms.matrix import MatrixROM
from hp9830.numbers import Arithmetic
from hp9830.machine.storage import NumArray
from hp9830.runner import run_program

ORACLE = Path(__file__).with_name("oracle")


def run(source: str):
    lines = [line.strip() for line in source.strip().splitlines()]
    return run_program("\n".join(lines) + "\n", Keyboard())


def rows(printer: str) -> list[list[str]]:
    """MAT PRINT rows as lists of number texts (empty lines dropped)."""
    return [line.split() for line in printer.splitlines() if line.strip()]


def error_of(result) -> str | None:
    return result.error or (result.entry_errors[0] if result.entry_errors else None)


class _Host:
    def __init__(self) -> None:
        self.arith = Arithmetic()


def rom() -> MatrixROM:
    return MatrixROM(_Host())  # type: ignore[arg-type]


def matrix(values) -> list[list[Decimal]]:
    return [[Decimal(str(v)) for v in row] for row in values]


# -- the oracle case mat_inv_det ---------------------------------------------------------------
MAT_INV_DET = """
10 DIM A[3,3],B[3,3],C[3,3]
20 MAT READ A
30 DATA 2,0,1,1,3,2,1,1,2
40 MAT B=INV(A)
50 MAT PRINT B
60 PRINT DET(A)
70 MAT C=A*B
80 MAT PRINT C
90 END
"""


def test_mat_inv_det_prints_the_firmware_round_off():
    result = run(MAT_INV_DET)
    assert rows(result.printer) == [
        ["0.666666667", "0.166666667", "-0.5"],
        ["1.00000E-12", "0.5", "-0.5"],
        ["-0.333333333", "-0.333333333", "1"],
        ["6"],
        ["1", "1.00000E-12", "0"],
        ["4.00000E-12", "1", "0"],
        ["2.00000E-12", "1.00000E-12", "1"],
    ]


def test_mat_inv_det_byte_for_byte():
    expected = ORACLE / "mat_inv_det.printer.txt"
    if not expected.exists():
        pytest.skip("oracle copy not present")
    assert run((ORACLE / "mat_inv_det.bas").read_text()).printer == expected.read_text()


def test_inverse_digits_behind_the_printout():
    """The 12-digit values that make A*INV(A) print 4E-12 and 2E-12 (checked by hand:
    only B[3,1] = -0.333333333333 with B[1,1] = ...667 and B[2,1] = 1E-12 does it)."""
    inverse = rom()._invert(matrix([[2, 0, 1], [1, 3, 2], [1, 1, 2]]))
    assert inverse == matrix([["0.666666666667", "0.166666666667", "-0.5"],
                              ["1E-12", "0.5", "-0.5"],
                              ["-0.333333333333", "-0.333333333333", "1"]])


# -- reference §4 observations ------------------------------------------------------------------
def test_inverse_of_1234_shows_inexact_digits_and_det_is_exactly_minus_2():
    result = run("""
        10 DIM A[2,2],B[2,2]
        20 MAT READ A
        30 DATA 1,2,3,4
        40 MAT B=INV(A)
        50 MAT PRINT B
        60 PRINT DET(A)
        70 END""")
    assert result.printer.splitlines()[0] == "-2.000000000    1             "
    assert result.printer.splitlines()[2] == " 1.500000000   -0.500000000   "
    assert rows(result.printer)[-1] == ["-2"]


def test_inverse_in_place():
    result = run("""
        10 DIM X[2,2]
        20 MAT READ X
        30 DATA 4,7,2,6
        40 MAT X=INV(X)
        50 MAT PRINT X;
        60 END""")
    assert result.printer.splitlines()[0].rstrip() == " 0.6  -0.7"
    assert result.printer.splitlines()[2].rstrip() == "-0.2   0.4"


def test_exactly_singular_inverse_is_error_68_and_leaves_zeros():
    result = run("""
        10 DIM A[2,2],B[2,2]
        20 MAT READ A,B
        30 DATA 1,2,2,4,9,9,9,9
        40 PRINT DET(A)
        50 MAT B=INV(A)
        60 END""")
    assert rows(result.printer) == [["0"]]
    assert result.error == "ERROR 68 IN LINE 50"
    result = run("""
        10 DIM A[2,2],B[2,2]
        20 MAT A=ZER
        30 MAT B=CON
        40 MAT B=INV(A)
        50 END""")
    assert result.error == "ERROR 68 IN LINE 40"


def test_target_holds_zeros_after_error_68():
    r = rom()
    a, b = NumArray("A", 2, 2, True), NumArray("B", 2, 2, True)
    a.fill(matrix([[1, 2], [2, 4]]))
    b.fill(matrix([[9, 9], [9, 9]]))
    r.m.arrays = {"A": a, "B": b}
    with pytest.raises(BasicError) as err:
        r.assign(ast.MatAssign("B", "inv", ("A",)), None, [])
    assert err.value.code == 68
    assert b.rows_of_values() == matrix([[0, 0], [0, 0]])


def test_singular_3x3_cancels_exactly_det_0_and_inv_refused():
    """[[3,3,3],[2,4,2],[1,5,1]]: the firmware's elimination cancels to an exact zero: DET is
    0 and INV is ERROR 68 (tests/firmware/numbers/ar_ties_limits_matrix, lines 500-510)."""
    a = matrix([[3, 3, 3], [2, 4, 2], [1, 5, 1]])
    assert rom()._determinant(a) == 0
    assert rom()._invert(a) is None


def test_det_of_the_classic_singular_matrix():
    """[[1,2,3],[4,5,6],[7,8,9]]: elimination with INV's pivoting leaves a round-off pivot,
    the firmware prints DET -7.80000E-11 (tests/firmware/matrix/mat_det, line 50)."""
    a = matrix([[1, 2, 3], [4, 5, 6], [7, 8, 9]])
    assert format_number(rom()._determinant(a)).strip() == "-7.80000E-11"


@pytest.mark.parametrize("values, det", [
    ([[5]], "5"), ([[0, 1], [1, 0]], "-1"), ([[0, 0], [0, 0]], "0"),
    ([[2, 0, 1], [1, 3, 2], [1, 1, 2]], "6"), ([[0, 2, 0], [1, 0, 0], [0, 0, 3]], "-6"),
])
def test_det_values(values, det):
    assert format_number(rom()._determinant(matrix(values))).strip() == det


# -- MAT * accumulation -------------------------------------------------------------------------
def test_product_sums_are_rounded_step_by_step():
    """1E12 + 0.5 is rounded to 12 digits before -1E12 is added: the product prints 0, not
    the exact 0.5 a wide accumulator would give."""
    result = run("""
        10 DIM A[1,3],B[3,1],C[1,1]
        20 MAT READ A,B
        30 DATA 1,1,1,1E12,0.5,-1E12
        40 MAT C=A*B
        50 MAT PRINT C
        60 END""")
    assert rows(result.printer) == [["0"]]


def test_products_are_rounded_half_up():
    result = run("""
        10 DIM A[1,1],B[1,1],C[1,1]
        20 MAT READ A,B
        30 DATA 0.5,0.333333333333
        40 MAT C=A*B
        50 PRINT C[1,1]-0.166666666667
        60 END""")
    assert rows(result.printer) == [["0"]]


# -- errors (reference §4) ----------------------------------------------------------------------
@pytest.mark.parametrize("lines, message", [
    ("10 DIM A[2,2]\n20 MAT A=IDN\n30 MAT A=A*A\n40 END", "ERROR 31 IN LINE 30"),
    ("10 DIM A[2,2]\n20 MAT A=IDN\n30 MAT A=TRN(A)\n40 END", "ERROR 31 IN LINE 30"),
    # an operand never set: ERROR 40, as for any value never set (firmware probe
    # tests/firmware/matrix/mat_unset, line 400: MAT C=(2)*B)
    ("10 DIM A[2,2],D[2,2]\n20 MAT A=(3)*D\n30 END", "ERROR 40 IN LINE 20"),
    # an undeclared array in a MAT statement: ERROR 38 when RUN prepares the program, on
    # this machine with the Advanced Programming ROMs (firmware case tests/oracle/lang_prerun)
    ("10 DIM A[2,2]\n20 MAT Z=ZER\n30 END", "ERROR 38"),
    ("10 DIM A[2,2]\n20 MAT PRINT Z\n30 END", "ERROR 38"),
    # INV: the target's shape first (69), then the squareness (66); firmware probe
    # tests/firmware/matrix/mat_inv_shapes, line 100
    ("10 DIM A[2,3],B[2,2]\n20 MAT A=CON\n30 MAT B=INV(A)\n40 END", "ERROR 69 IN LINE 30"),
    ("10 DIM A[2,3]\n20 MAT A=CON\n30 PRINT DET(A)\n40 END", "ERROR 66 IN LINE 30"),
    ("10 DIM A[2,3]\n20 MAT A=IDN\n30 END", "ERROR 66 IN LINE 20"),
    ("10 DIM D[3,3]\n20 MAT D=CON[4,4]\n30 END", "ERROR 67 IN LINE 20"),
    ("10 DIM A[2,2],C[1,2],D[2,2]\n20 MAT A=CON\n30 MAT C=CON\n40 MAT D=A+C\n50 END",
     "ERROR 69 IN LINE 40"),
    ("10 DIM C[2,3],E[3,2],D[3,3]\n20 MAT C=CON\n30 MAT E=CON\n40 MAT D=C*E\n50 END",
     "ERROR 69 IN LINE 40"),
])
def test_matrix_errors(lines, message):
    assert error_of(run(lines)) == message


def test_mat_print_stops_at_the_first_element_never_set():
    """tests/tape/data_files/d1 (genuine firmware): LOAD DATA of six values into E[8], then
    MAT PRINT E prints the six rows and stops with ERROR 40 (the printer up to the LOAD
    DATA of an empty file, which the firmware passes and the emulator stops at)."""
    from hp9830.devices.cassette import CassetteDrive, TapeImage
    from hp9830.devices.keyboard import Keyboard
    from hp9830.runner import run_program
    here = Path(__file__).parent / "tape"
    drive = CassetteDrive(TapeImage.read(here / "blank.tape"))
    d1 = here / "data_files" / "d1"
    result = run_program(d1.with_suffix(".bas").read_text(),
                         Keyboard.from_file(d1.with_suffix(".inputs")), tape=drive)
    want = d1.with_suffix(".printer.txt").read_text().splitlines()
    assert want[-1] == "E" and result.printer.splitlines() == want


def test_load_data_of_a_file_never_written_loads_nothing():
    """tests/tape/data_files/d2 (genuine firmware): LOAD DATA of files marked but never
    written goes on with the arrays as they were; more values than the array ERROR 60;
    after the last file was read the program's REWIND leaves the tape there and its TLIST
    is ERROR 58."""
    from hp9830.devices.cassette import CassetteDrive, TapeImage
    from hp9830.devices.keyboard import Keyboard
    from hp9830.runner import run_program
    here = Path(__file__).parent / "tape"
    drive = CassetteDrive(TapeImage.read(here / "blank.tape"))
    d2 = here / "data_files" / "d2"
    result = run_program(d2.with_suffix(".bas").read_text(),
                         Keyboard.from_file(d2.with_suffix(".inputs")), tape=drive)
    want = d2.with_suffix(".printer.txt").read_text().splitlines()
    k = want.index("K")
    assert result.printer.splitlines()[:k + 1] == want[:k + 1]

    def errors(states):
        return [s for i, s in enumerate(states) if s.startswith("ERROR") and (i == 0 or states[i - 1] != s)]
    firmware = errors(d2.with_suffix(".display.txt").read_text().splitlines())
    assert firmware[-1] == "ERROR 58 IN LINE 920" and errors(result.display) == firmware


def test_a_second_mark_numbers_its_files_on_from_the_first_marks_last():
    """tests/tape/data_files/d3 (genuine firmware): MARK 4,60 then MARK 2,25 without a
    REWIND give files 0-3 of 60 words and 4-5 of 25; STORE DATA 4 of six values fits
    there, and LOAD DATA 0 after STORE DATA 0-2 finds file 0."""
    from hp9830.devices.cassette import CassetteDrive, TapeImage
    from hp9830.devices.keyboard import Keyboard
    from hp9830.runner import run_program
    here = Path(__file__).parent / "tape"
    drive = CassetteDrive(TapeImage.read(here / "blank.tape"))
    d3 = here / "data_files" / "d3"
    result = run_program(d3.with_suffix(".bas").read_text(),
                         Keyboard.from_file(d3.with_suffix(".inputs")), tape=drive)
    assert result.printer == d3.with_suffix(".printer.txt").read_text()
    assert [f.header.size for f in drive.image.files()] == [60, 60, 60, 60, 25, 25, 25]


def _errors(states):
    return [s for i, s in enumerate(states) if s.startswith("ERROR") and (i == 0 or states[i - 1] != s)]


@pytest.mark.parametrize("name", ["d3", "d4", "d5", "d6", "d7"])
def test_tape_statements_in_a_program(name):
    """tests/tape/data_files/d3-d7 (genuine firmware, its README): a REWIND or FIND run by
    the program is cut short by the next tape statement unless 3 s pass (WAIT 3000) before
    it, a TLIST run by it leaves the head past the last
    file (ERROR 58 for the next tape statement), an element never set is stored as such;
    the printer and the errors of each run."""
    from hp9830.devices.cassette import CassetteDrive, TapeImage
    from hp9830.devices.keyboard import Keyboard
    from hp9830.runner import run_program
    here = Path(__file__).parent / "tape"
    drive = CassetteDrive(TapeImage.read(here / "blank.tape"))
    case = here / "data_files" / name
    result = run_program(case.with_suffix(".bas").read_text(),
                         Keyboard.from_file(case.with_suffix(".inputs")), tape=drive)
    assert result.printer == case.with_suffix(".printer.txt").read_text()
    assert _errors(result.display) == _errors(case.with_suffix(".display.txt").read_text().splitlines())

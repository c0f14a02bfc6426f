"""ICRESP (thesis Figure 6-7): the X matrix printout, digit by digit, and the firmware's run."""
import pytest

from test_thesis_fdbk import check_firmware, numbers, run_program

FIGURE_6_7 = [
    ["-0.226584030", "0.062817847", "1.220327219", "20.03436953"],
    ["-21.80429874", "-10.21744129", "-0.014495920", "-0.202251680"],
    ["-0.035259095", "0.133175189", "1.23026E-04", "2.45808E-03"],   # OCR shows "- 2.45808E-03"
    ["-0.023069852", "-0.022561160", "-0.039232660", "-8.61228E-04"],
]


@pytest.fixture(scope="module")
def icresp(tmp_path_factory):
    return run_program("ICRESP", None, tmp_path_factory.mktemp("icresp"))


def test_figure_6_7_heading(icresp):
    lines = icresp["printer.txt"].splitlines()
    assert lines[0].split() == ["EXP(A1*T)", "*", "EXP(A1*T)", "*", "EXP(A2*T)", "*",
                                "EXP(A2*T)", "*"]
    assert lines[1].split() == ["COS(B1*T)", "SIN(B1*T)", "COS(B2*T)", "SIN(B2*T)"]


def test_figure_6_7_x_matrix(icresp):
    rows = [numbers(ln) for ln in icresp["printer.txt"].splitlines()[3:] if ln.strip()]
    assert rows == FIGURE_6_7


def test_icresp_firmware(icresp):
    check_firmware("ICRESP", icresp)

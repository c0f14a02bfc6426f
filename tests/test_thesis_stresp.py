"""STRESP (thesis Figure 6-9): the coefficient vectors, digit by digit, and the firmware's run."""
import pytest
from oracle_corpus import FIRMWARE_THESIS

from test_thesis_fdbk import check_firmware, line_after, numbers, run_program

FIGURE_6_9 = {   # legible OCR digits; see programs/STRESP.md for the two repaired entries
    "EXP(-2.104338)T*COS(3.714744)T": ["0.233872832", "19.04312519", "0.039193618", "0.019483341"],
    "EXP(-2.104338)T*SIN(3.714744)T": ["-0.045144590", "10.41547062", "-0.117841383", "0.021596520"],
    "EXP(-0.004511029)T*SIN(0.06274706)T": ["-13.35349032", "0.075818325", "-2.06386E-03",
                                            "-0.619060577"],
}


@pytest.fixture(scope="module")
def stresp(tmp_path_factory):
    return run_program("STRESP", None, tmp_path_factory.mktemp("stresp"))


def test_figure_6_9_heading(stresp):
    assert stresp["printer.txt"].splitlines()[0] == "THE TIME RESPONSE OF THE STATE, X(T)"


@pytest.mark.parametrize("term", sorted(FIGURE_6_9))
def test_figure_6_9_vectors(stresp, term):
    assert numbers(line_after(stresp["printer.txt"], "VECTOR COEFF OF " + term)) == FIGURE_6_9[term]


def test_phugoid_cosine_vector_not_in_the_ocr(stresp):
    """The OCR copy lost this vector; the genuine firmware's printout stands in for it."""
    heading = "VECTOR COEFF OF EXP(-0.004511029)T*COS(0.06274706)T"
    firmware = (FIRMWARE_THESIS / "STRESP" / "printer.txt").read_text(encoding="utf-8")
    assert numbers(line_after(stresp["printer.txt"], heading)) == numbers(line_after(firmware, heading))


def test_stresp_firmware(stresp):
    check_firmware("STRESP", stresp)

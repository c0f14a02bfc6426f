"""BODE runs (thesis Figure 7-2): Table 7-2, the plotted curves and regression snapshots.

Both answer files are run in-process.  The printed coefficients are checked against
the BODE row of Table 7-2; every plotted point of the magnitude and phase curves
against numpy's N(jw)/D(jw) from the printed coefficients; the text's ~61 dB for
w at low frequency; and the whole output against the genuine firmware's run of the
same program and script (tests/firmware/thesis/BODE*/, oracle-score rules), or, for a
run the firmware has not made, against its regression snapshot in tests/snapshots/
(printer.txt, display.txt, plot-summary.json: output this emulator once gave;
``HP9830_UPDATE_SNAPSHOTS=1`` rewrites it).
"""
import math

import numpy as np
import pytest

from oracle_corpus import firmware_runs
from test_thesis_fdbk import check_firmware, run_program
from test_thesis_graph import SNAPSHOTS, check_snapshot, result_outputs, run_answers

FULL_SCALE = 9999
RUNS = ["BODE", "BODE_fdbk"]
FIRMWARE_RUNS = [run for run in firmware_runs("BODE") if run in RUNS]
#: Table 7-2, BODE row, as the program must print it (the table shows -N, see BODE.md):
#: (J, coefficient index I = power + 1, printed value rounded as in the table)
TABLE_7_2 = {
    "u": [(1, "1144.4512"), (2, "791.5148"), (3, "-0.11168")],
    # w s^0: the table has 79.94357, the program computes -79.94355615 (a table slip)
    "w": [(1, "-79.94356"), (2, "-258.7485"), (3, "-26675.783"), (4, "-69.8")],
    "theta": [(1, "-0.35011"), (2, "-35.93499"), (3, "-26.00926")],
}
DENOMINATOR = ["0.07198", "0.26271", "26.6754", "3.3597", "1"]


def blocks(printer: str) -> list[tuple[list[float], list[float]]]:
    """(numerator, denominator) coefficient lists of each J pass."""
    result, lines = [], printer.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("COEFFICIENTS OF NUMERATOR"):
            num = [float(x) for x in lines[i + 1:i + 8]]
            j = lines.index("COEFFICIENTS OF DENOMINATOR (CHAR EQN)", i)
            den = [float(x) for x in lines[j + 1:j + 8]]
            result.append((num, den))
    return result


@pytest.fixture(scope="module")
def results() -> dict:
    return {name: run_answers("BODE", name) for name in ("BODE", "BODE_fdbk")}


@pytest.fixture(scope="module")
def nofdbk(results) -> str:
    return results["BODE"].printer


def matches(value: float, printed: str) -> bool:
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    return round(value, decimals) == pytest.approx(float(printed), abs=10 ** -decimals * 1.01)


@pytest.mark.parametrize("var,j", [("u", 0), ("w", 1), ("theta", 3)])
def test_numerators_match_table_7_2(nofdbk, var, j):
    num, _ = blocks(nofdbk)[j]
    for index, printed in TABLE_7_2[var]:
        assert matches(num[index - 1], printed), (var, index, num[index - 1], printed)


def test_denominator_matches_table_7_2(nofdbk):
    for num, den in blocks(nofdbk):
        for value, printed in zip(den, DENOMINATOR):
            assert matches(value, printed), (value, printed)


#: the operator's answers: G9 (top of the dB scale) for J = 1..4 and omega minimum
G9 = [100, 80, 20, 60]
O0 = 0.001


def omegas() -> np.ndarray:
    """Lines 1150-1170: 46 points a decade, O0 .. 1E5*O0."""
    out = []
    for decade in range(1, 6):
        x = 10.0 ** (math.log10(O0) + decade)
        out += [x / 10 + k * x / 50 for k in range(46)]
    return np.array(out)


def response(num: list[float], den: list[float], w: np.ndarray) -> np.ndarray:
    s = 1j * w
    return np.polyval(num[::-1], s) / np.polyval(den[::-1], s)


def expected_points(num, den, g9) -> tuple[list, list]:
    """Plotter units of the magnitude (line 1260) and phase (line 1510) curves."""
    w = omegas()
    g = response(num, den, w)
    x = (np.log10(w) - (math.log10(O0) - 0.5)) / 6 * FULL_SCALE
    db = 20 * np.log10(np.abs(g))
    mag = [(a, (d - (g9 - 145)) / 150 * FULL_SCALE) for a, d in zip(x, db) if d >= g9 - 140]
    phase = np.degrees(np.unwrap(np.angle(-g)))   # the program's T1 is arg N - 180
    phase -= 360 * round(phase[0] / 360)
    ph = [(a, (p + 325) / 750 * FULL_SCALE) for a, p in zip(x, phase) if p >= -300]
    return mag, ph


@pytest.mark.parametrize("answers", ["BODE", "BODE_fdbk"])
def test_every_curve_point_is_where_numpy_puts_it(results, answers):
    result = results[answers]
    sheets = [s for s in result.plotter.sheets if s]
    assert len(sheets) == 4
    for j, (sheet, (num, den)) in enumerate(zip(sheets, blocks(result.printer))):
        drawn = np.array([(x, y) for x, y, pen in sheet if pen])
        mag, phase = expected_points(num, den, G9[j])
        assert len(mag) > 100 and len(phase) > 200
        for x, y in mag + phase:
            assert np.min(np.hypot(drawn[:, 0] - x, drawn[:, 1] - y)) <= 1.5, (answers, j, x, y)


def test_w_low_frequency_magnitude_is_61_db(results):
    """The text: 'the results of BODE showed the magnitude of w at low frequency to be ~61'."""
    num, den = blocks(results["BODE"].printer)[1]
    assert 20 * math.log10(abs(response(num, den, np.array([O0]))[0])) == pytest.approx(61, abs=0.5)


@pytest.mark.parametrize("answers", ["BODE", "BODE_fdbk"])
def test_run_ends_at_the_stop_in_line_1640(results, answers):
    result = results[answers]
    assert (result.exit_code, result.notice) == (0, "STOP in line 1640")
    assert not [s for s in result.display if s.startswith("ERROR")]


@pytest.mark.parametrize("answers", FIRMWARE_RUNS)
def test_whole_output_equals_the_firmwares(results, answers):
    check_firmware(answers, result_outputs(results[answers]))


@pytest.mark.parametrize("answers", [run for run in RUNS if run not in FIRMWARE_RUNS])
def test_whole_output_equals_snapshot(results, answers):
    check_snapshot(answers, results[answers])


def test_snapshots_only_where_the_firmware_has_not_run():
    kept = {p.name for p in SNAPSHOTS.iterdir() if p.is_dir() and p.name.startswith("BODE")}
    assert kept == set(RUNS) - set(FIRMWARE_RUNS)


#: firmware runs of other answer files: sessions that end early (wrong answers, errors)
SESSIONS = [run for run in firmware_runs("BODE") if run not in RUNS]


@pytest.mark.parametrize("run", SESSIONS)
def test_sessions_firmware(tmp_path, run):
    check_firmware(run, run_program("BODE", run, tmp_path, check=False))


def test_omega_minimum_zero_is_recoverable(tmp_path):
    """BODE_wrong_answers: omega minimum 0 makes SCALE's x range LGT(0)-0.5 .. LGT(0)+5.5
    empty: ERROR 102 (LGT), 103 (9999/0), 100 (min times the factor), and CONT goes on
    to line 1660, whose PLOT at LGT(0) lands at x = 0 (ERROR 102, 100); a negative
    omega is ERROR 51; feedback mode 4 takes the linear path."""
    out = run_program("BODE", "BODE_wrong_answers", tmp_path, check=False)
    display = out["display.txt"].splitlines()
    at = display.index("ERROR 102 IN LINE 1650")
    assert display[at:at + 6] == ["ERROR 102 IN LINE 1650", "ERROR 103 IN LINE 1650",
                                  "ERROR 100 IN LINE 1650", "CONT",
                                  "CHECK ALIGNMENT OF PLOTTER", "ERROR 102 IN LINE 1670"]
    assert "ERROR 51 IN LINE 1650" in display
    assert "FEEDBACK IS LINEAR" in out["printer.txt"]
    assert "BODE_wrong_answers" in SESSIONS

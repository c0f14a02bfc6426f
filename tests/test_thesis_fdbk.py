"""FDBK (thesis Figure 7-7) against the printout of Figure 7-8 and the genuine firmware.

Every run is compared with the output of the real 9830A firmware for the same program
and keyboard script (``tests/firmware/thesis/RUN/``, see its README): the printer byte
for byte, the display log by the oracle-score rules.  The functions here are shared by
the ICRESP and STRESP tests.
"""
from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from oracle_corpus import (FIRMWARE_THESIS, display_mismatch, firmware_moves, firmware_runs,
                           firmware_sources, plot_mismatch)

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = ROOT / "programs"
NUMBER = re.compile(r"-?\d+\.\d+(?:E[+-]\d\d)?|-?\d+")

def run_program(name: str, answers: str | None, outdir: Path, check: bool = True) -> dict[str, str]:
    """Run programs/NAME.bas through `hp9830 run`; return its output files' text."""
    cmd = [sys.executable, "-m", "hp9830.cli", "run", str(PROGRAMS / f"{name}.bas"),
           "--outdir", str(outdir)]
    if answers:
        cmd += ["--inputs", str(PROGRAMS / "answers" / f"{answers}.txt")]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 or not check, done.stderr
    return {f.name: f.read_text() for f in outdir.iterdir() if f.suffix in (".txt", ".json")}


def numbers(line: str) -> list[str]:
    """The numeric tokens of a printed line, as printed."""
    return NUMBER.findall(line)


def line_after(text: str, heading: str, skip: int = 0) -> str:
    """The first non-empty line after the line containing heading (skip more)."""
    lines = text.splitlines()
    start = next(i for i, ln in enumerate(lines) if heading in ln)
    rest = [ln for ln in lines[start + 1:] if ln.strip()]
    return rest[skip]


def check_firmware(run: str, outputs: dict[str, str]) -> None:
    """Compare a run's output files with the firmware's for the same program and script:
    printer, display log, refused lines and (where the firmware drew) the pen moves."""
    folder = FIRMWARE_THESIS / run
    assert folder.is_dir(), f"no firmware output for {run} in {FIRMWARE_THESIS}"
    for path, digest in firmware_sources(run).items():
        now = hashlib.sha256((ROOT / path).read_bytes()).hexdigest()
        assert now == digest, f"{path} changed since the firmware ran it: run it again"
    assert outputs["printer.txt"] == (folder / "printer.txt").read_text(encoding="utf-8")
    states = outputs["display.txt"].splitlines()
    assert display_mismatch((folder / "display.txt").read_text(encoding="utf-8"), states) is None
    want_errors = folder / "entry_errors.txt"
    assert outputs.get("entry_errors.txt", "") == (
        want_errors.read_text(encoding="utf-8") if want_errors.exists() else "")
    moves = firmware_moves(run)
    if moves is not None:
        got = json.loads(outputs["plot.json"])["moves"] if "plot.json" in outputs else []
        assert plot_mismatch(moves, got) is None


@pytest.fixture(scope="module")
def fig7_8(tmp_path_factory):
    return run_program("FDBK", "FDBK_fig7_8", tmp_path_factory.mktemp("fdbk"))


def test_figure_7_8_headings(fig7_8):
    printer = fig7_8["printer.txt"]
    assert "*" * 45 in printer
    for text in ("FEEDBACK PARAMETER IS PITCH RATE", "GAIN =  0", "FEEDBACK IS NOT APPLIED",
                 "THE COEFFICIENTS OF THE NUMERATOR OF THE CLOSED-LOOP TX FN ARE:",
                 "COEFFICIENTS OF THE DENOMINATOR ARE:", "THE EIGENVALUES ARE"):
        assert text in printer


@pytest.mark.parametrize("i, expected", [
    (1, ["1144.7927540", "809.7138256", "-0.1116800", "0.0000000"]),
    (2, ["-79.9906392", "-168.3869827", "-17360.6610600", "-69.8000000"]),
    (3, ["0.0000000", "-0.3483321", "-35.8048573", "-26.0090000"]),
    (4, ["-0.3483321", "-35.8048573", "-26.0090000", "0.0000000"]),
])
def test_figure_7_8_numerator_coefficients(fig7_8, i, expected):
    line = line_after(fig7_8["printer.txt"], f"COEFFS OF G( {i} ")
    assert numbers(line) == expected
    assert len(line) == 60            # FORMAT 4F15.7


def test_figure_7_8_denominator(fig7_8):
    printer = fig7_8["printer.txt"]
    heading = "COEFFICIENTS OF THE DENOMINATOR ARE:"
    first = line_after(printer, heading, 1)
    second = line_after(printer, heading, 2)
    assert numbers(first) == ["0.0000000", "0.0779700", "0.1932900", "19.5263700"]
    assert numbers(second) == ["4.2197000", "1.0000000", "0.0000000"]


def test_figure_7_8_eigenvalues_and_modes(fig7_8):
    printer = fig7_8["printer.txt"]
    rows = [numbers(line_after(printer, "REAL PART", k)) for k in range(4)]
    assert [r[1] for r in rows[:2]] == ["0.06308", "-0.06308"]
    assert rows[0][0] == rows[1][0] and rows[0][0].startswith("-0.004")
    assert rows[2:] == [["-2.10532", "3.87967"], ["-2.10532", "-3.87967"]]
    flat = " ".join(printer.split())
    for text in ("MODE I FREQUENCY IS 0.0632 RADIANS PER SECOND", "PERIOD IS 99.3505 SECONDS",
                 "DAMPING RATIO IS 0.0716", "MODE II FREQUENCY IS 4.4141 RADIANS PER SECOND",
                 "PERIOD IS 1.4234 SECONDS", "DAMPING RATIO IS 0.4770"):
        assert text in flat


def test_figure_7_8_firmware(fig7_8):
    check_firmware("FDBK_fig7_8", fig7_8)


@pytest.mark.parametrize("run, parameter, gain", [
    ("FDBK_linear_u_0.02", "u", 0.02), ("FDBK_linear_q_-0.1", "q", -0.1)])
def test_linear_feedback_roots_match_rootlocus(tmp_path, run, parameter, gain):
    from hp9830 import rootlocus
    out = run_program("FDBK", run, tmp_path)
    rows = [numbers(line_after(out["printer.txt"], "REAL PART", k)) for k in range(4)]
    printed = np.sort_complex(np.array([float(a) + 1j * float(b) for a, b in rows]))
    data = rootlocus.load_fdbk_data()
    exact = np.sort_complex(rootlocus.roots(
        rootlocus.closed_loop_polynomial(data, parameter, gain)))
    # FDBK stops its Bairstow iteration at |B0|, |B1| < 0.01
    assert np.max(np.abs(printed - exact)) < 0.02
    check_firmware(run, out)


def test_k_over_s_of_u_ends_with_the_listings_error_44(tmp_path):
    out = run_program("FDBK", "FDBK_kovers_u_0.01", tmp_path, check=False)
    assert "ERROR 44 IN LINE 1490" in out["display.txt"]
    assert "FEEDBACK MODE IS K/S" in out["printer.txt"]
    check_firmware("FDBK_kovers_u_0.01", out)


@pytest.mark.parametrize("run", ["FDBK_ks_q_0.1", "FDBK_kovers_q_0.1"])
def test_other_feedback_modes_firmware(tmp_path, run):
    out = run_program("FDBK", run, tmp_path)
    assert "THE EIGENVALUES ARE" in out["printer.txt"]
    check_firmware(run, out)


#: the firmware runs the tests above do not cover: sessions that RUN the program again,
#: answer oddly or CONT after an error
SESSIONS = [run for run in firmware_runs("FDBK") if run not in (
    "FDBK_fig7_8", "FDBK_linear_u_0.02", "FDBK_linear_q_-0.1", "FDBK_kovers_u_0.01",
    "FDBK_ks_q_0.1", "FDBK_kovers_q_0.1")]


@pytest.mark.parametrize("run", SESSIONS)
def test_sessions_firmware(tmp_path, run):
    check_firmware(run, run_program("FDBK", run, tmp_path, check=False))


def test_sessions_cover_the_new_answer_files():
    assert {"FDBK_answer_forms", "FDBK_errors_cont", "FDBK_linear_w_sweep",
            "FDBK_theta_ks_kovers", "FDBK_more_gains"} <= set(SESSIONS)


def test_a_new_run_prints_in_standard_again(tmp_path):
    """The first run ends in FIXED 4 (line 2000); RUN, and CONT after a fatal error,
    start the next in STANDARD: the gain prints as 0.01 and 0, not 0.0100 and 0.0000."""
    printer = run_program("FDBK", "FDBK_errors_cont", tmp_path)["printer.txt"]
    gains = [ln for ln in printer.splitlines() if ln.startswith("GAIN =")]
    assert gains == ["GAIN =  0.1", "GAIN = -1.00000E-04", "GAIN =  0.01", "GAIN =  0"]

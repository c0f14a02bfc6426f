"""GRAPH runs (thesis Figure 6-2): printouts, plotted curves, the genuine firmware's runs.

Every answer file in programs/answers/GRAPH_*.txt is run in-process.  The checks:
the ``ROOTS OF CHAR EQN ARE`` block digit for digit where the thesis prints the roots;
each run ends at line 1070 after exactly the ERROR 101 halts the listing's -225 guard
allows (``underflow_halts``); every plotted point of each curve lies where y(t),
computed with numpy from the typed coefficients, puts it; the thesis's remarks on the
figures; and the whole output against the genuine firmware's run of the same program
and script (tests/firmware/thesis/<run>/: printer, display log, pen moves, by the
oracle-score rules).  A run the firmware has not made is compared with its regression
snapshot in tests/snapshots/<run>/ instead (printer.txt, display.txt, plot-summary.json:
output this emulator once gave, kept only to notice a change, not evidence of
correctness; ``HP9830_UPDATE_SNAPSHOTS=1`` rewrites them).
"""
from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

from oracle_corpus import firmware_runs
from test_thesis_fdbk import check_firmware
from test_thesis_graph_derivation import PHUGOID_T, SHORT_PERIOD_T, evaluate, underflow_halts

from hp9830 import runner

ROOT = Path(__file__).resolve().parents[1]
SNAPSHOTS = ROOT / "tests" / "snapshots"
ANSWERS = ROOT / "programs" / "answers"
#: the answer files of the thesis's figures (the others are sessions: wrong answers, errors)
RUNS = sorted(p.stem for p in ANSWERS.glob("GRAPH_fig*.txt"))
#: the runs the genuine firmware made (tests/firmware/thesis/); the others have snapshots
FIRMWARE_RUNS = [run for run in firmware_runs("GRAPH") if run in RUNS]
FULL_SCALE = 9999


# ---- shared with test_thesis_bode ------------------------------------------------
def run_answers(program: str, answers: str):
    """Run programs/PROGRAM.bas with programs/answers/ANSWERS.txt (hp9830.run)."""
    source = (ROOT / "programs" / f"{program}.bas").read_text()
    return runner.run(source, (ANSWERS / f"{answers}.txt").read_text())


def plot_summary(result) -> list[dict]:
    """Per sheet: move counts, bounding box, pen-down length and a digest of the moves."""
    out = []
    for sheet in (s for s in result.plotter.sheets if s):
        length, down = 0.0, 0
        for (x0, y0, _), (x1, y1, pen) in zip(sheet, sheet[1:]):
            if pen:
                down += 1
                length += math.hypot(x1 - x0, y1 - y0)
        xs, ys = [m[0] for m in sheet], [m[1] for m in sheet]
        out.append({"moves": len(sheet), "pen_down_moves": down,
                    "bbox": [min(xs), min(ys), max(xs), max(ys)],
                    "pen_down_length": round(length, 1),
                    "sha256": hashlib.sha256(json.dumps(sheet).encode()).hexdigest()})
    return out


def snapshot_outputs(result) -> dict[str, str]:
    """The files kept in tests/snapshots/<run>/."""
    return {"printer.txt": result.printer,
            "display.txt": "".join(s + "\n" for s in result.display),
            "plot-summary.json": json.dumps(plot_summary(result), indent=1) + "\n"}


def result_outputs(result) -> dict[str, str]:
    """An in-process run's output files, as `hp9830 run` writes them."""
    return {"printer.txt": result.printer,
            "display.txt": "".join(s + "\n" for s in result.display),
            "entry_errors.txt": result.entry_errors_text,
            "plot.json": json.dumps({"moves": result.plotter.moves if result.plotter else []})}


def check_snapshot(run: str, result) -> None:
    """Compare with the regression snapshot tests/snapshots/RUN/ (HP9830_UPDATE_SNAPSHOTS
    rewrites it)."""
    folder = SNAPSHOTS / run
    for name, text in snapshot_outputs(result).items():
        snapshot = folder / name
        if os.environ.get("HP9830_UPDATE_SNAPSHOTS"):
            folder.mkdir(parents=True, exist_ok=True)
            snapshot.write_text(text)
        assert snapshot.exists(), f"no snapshot {snapshot}; run with HP9830_UPDATE_SNAPSHOTS=1"
        assert text == snapshot.read_text(), f"{run}/{name} differs from its regression snapshot"


# ---- GRAPH's keyboard answers ----------------------------------------------------------
def graphs(answers: str) -> list[tuple[tuple[list, list], float]]:
    """(terms, G9) of each graph, read back from the answer file as GRAPH reads it."""
    values = [ln for ln in (ANSWERS / f"{answers}.txt").read_text().splitlines()
              if not ln.startswith("@")]
    it = iter(values)
    r1, r2 = int(next(it)), int(next(it))
    reals = [float(next(it)) for _ in range(r1)]
    pairs = [tuple(float(v) for v in next(it).split(",")) for _ in range(r2 // 2)]
    out = []
    while True:
        real = [(p, float(next(it))) for p in reals]
        cplx = [(q, r, float(next(it)), float(next(it))) for q, r in pairs]
        g9 = float(next(it))
        out.append(((real, cplx), g9))
        next(it), next(it)  # letter size, no more lettering
        if next(it) != "1":
            return out


@pytest.fixture(scope="module")
def results() -> dict:
    return {name: run_answers("GRAPH", name) for name in RUNS}


# ---- printouts ------------------------------------------------------------------------
def test_figure_6_6_roots_printout(results):
    """a1, b1, a2, b2 of the text, printed by FORMAT 4X,F10.5,4X,F10.5 (lines 200-310)."""
    assert results["GRAPH_fig6_6"].printer.splitlines()[:8] == [
        "*" * 45,
        "ROOTS OF CHAR EQN ARE",
        " REAL PART IMAG PART",
        "",
        "      -2.10434       3.71475",
        "      -2.10434      -3.71475",
        "      -0.00451       0.06275",
        "      -0.00451      -0.06275",
    ]


def test_figure_6_16_roots_match_figure_6_15():
    """Figure 6-15's legible roots -3.1921433 and -1.4039284 +- 3.6146796, to F10.5."""
    lines = run_answers("GRAPH", "GRAPH_fig6_16").printer.splitlines()
    assert lines[3:5] == ["      -3.19214       0.00000", ""]
    assert "      -1.40393       3.61468" in lines
    assert "      -1.40393      -3.61468" in lines


# ---- how each run ends ----------------------------------------------------------------
@pytest.mark.parametrize("answers", RUNS)
def test_run_ends_at_line_1070_after_the_underflow_halts(results, answers):
    result = results[answers]
    assert (result.exit_code, result.notice) == (0, "STOP in line 1070")
    assert result.final_display == "       ---- THE END ----"
    halts = sum(underflow_halts(terms, SHORT_PERIOD_T) + underflow_halts(terms, PHUGOID_T)
                for terms, _ in graphs(answers))
    errors = [s for s in result.display if s.startswith("ERROR")]
    assert errors == [e for e in errors if e in ("ERROR 101 IN LINE 1160", "ERROR 101 IN LINE 1170")]
    assert len(errors) == halts
    assert len(result.plotter.sheets) == 2 * len(graphs(answers))


# ---- the curves -----------------------------------------------------------------------
def sheet_points(xmin: float, xmax: float, g9: float, times: list[float],
                 terms: tuple[list, list]) -> list[tuple[float, float]]:
    """Plotter units of PLOT T,Y after SCALE xmin,xmax,-1.1*G9,1.1*G9, on the paper only."""
    t = np.array(times)
    y = evaluate(terms, t)
    xu = (t - xmin) / (xmax - xmin) * FULL_SCALE
    yu = (y + 1.1 * g9) / (2.2 * g9) * FULL_SCALE
    return [(a, b) for a, b in zip(xu, yu) if 0 <= b <= FULL_SCALE]


@pytest.mark.parametrize("answers", RUNS)
def test_every_curve_point_is_where_numpy_puts_it(results, answers):
    sheets = [s for s in results[answers].plotter.sheets if s]
    for k, (terms, g9) in enumerate(graphs(answers)):
        for sheet, (xmin, xmax, times) in zip(sheets[2 * k:2 * k + 2],
                                              [(-5, 12, SHORT_PERIOD_T), (-15, 215, PHUGOID_T)]):
            drawn = np.array([(x, y) for x, y, pen in sheet if pen])
            for x, y in sheet_points(xmin, xmax, g9, times, terms):
                assert np.min(np.hypot(drawn[:, 0] - x, drawn[:, 1] - y)) <= 1.5, (answers, k, x, y)


def test_figure_6_6_initial_values_are_not_zero():
    """The text: Figure 6-6's magnitudes were in error and 'the initial condition of zero
    pitch rate was not reflected' -- q(0) = -0.52, w(0) = -1.39."""
    (u, _), (w, _), (q, _), (th, _) = graphs("GRAPH_fig6_6")
    at0 = [float(evaluate(terms, np.array([0.0]))[0]) for terms in (u, w, q, th)]
    assert at0 == pytest.approx([-0.599148 + 0.599209, -1.386301 - 0.005406,
                                 -0.520226 + 0.00031, 0.039993 - 0.039189])


def test_figure_6_16_starts_from_rest():
    """The pulse response (Figures 6-15/6-16) starts from zero in every state."""
    for terms, _ in graphs("GRAPH_fig6_16"):
        assert float(evaluate(terms, np.array([0.0]))[0]) == pytest.approx(0, abs=1e-6)


def phugoid_amplitude(answers: str, start: float = 50.0) -> float:
    terms, _ = graphs(answers)[0]
    return float(np.max(np.abs(evaluate(terms, np.arange(start, 200.5, 0.5)))))


def test_figure_7_10_trends_the_text_describes():
    """k_u damps the phugoid (b); k_w changes little (c); k_q leaves the phugoid nearly
    untouched (d); k_theta and k_q + k_theta damp it strongly (e, f)."""
    a = phugoid_amplitude("GRAPH_fig7_10a")
    assert phugoid_amplitude("GRAPH_fig7_10b") < 0.01 * a
    assert phugoid_amplitude("GRAPH_fig7_10c") == pytest.approx(a, rel=0.1)
    assert phugoid_amplitude("GRAPH_fig7_10d") == pytest.approx(a, rel=0.35)
    assert phugoid_amplitude("GRAPH_fig7_10e", 100) < 0.05 * a
    assert phugoid_amplitude("GRAPH_fig7_10f", 100) < 0.05 * a


def test_figure_8_9_orbiter_diverges():
    """'The vehicle is clearly unstable in the open-loop configuration.'"""
    for terms, g9 in graphs("GRAPH_fig8_9"):
        assert abs(float(evaluate(terms, np.array([60.0]))[0])) > 10 * g9


# ---- the genuine firmware, or a regression snapshot where it has not run -----------------
@pytest.mark.parametrize("answers", FIRMWARE_RUNS)
def test_whole_output_equals_the_firmwares(results, answers):
    check_firmware(answers, result_outputs(results[answers]))


@pytest.mark.parametrize("answers", [run for run in RUNS if run not in FIRMWARE_RUNS])
def test_whole_output_equals_snapshot(results, answers):
    check_snapshot(answers, results[answers])


def test_snapshots_only_where_the_firmware_has_not_run():
    kept = {p.name for p in SNAPSHOTS.iterdir() if p.is_dir() and p.name.startswith("GRAPH")}
    assert kept == set(RUNS) - set(FIRMWARE_RUNS)


#: firmware runs of the other answer files (sessions with wrong answers and errors)
SESSIONS = [run for run in firmware_runs("GRAPH") if run not in RUNS]


@pytest.mark.parametrize("answers", SESSIONS)
def test_sessions_equal_the_firmwares(answers):
    check_firmware(answers, result_outputs(run_answers("GRAPH", answers)))


def test_wrong_answers_session():
    """GRAPH_wrong_answers: 11 real roots overrun P[10] when the eleventh answer is stored
    (ERROR 42, shown without the line); -1 real roots make the complex loop start at
    Q[0] (ERROR 42 again); G9 = 0 gives SCALE an empty y range, ERROR 103, CONT goes on
    with XAXIS at y = 0 and YAXIS's tic of 0 stops with ERROR 82 after two tics."""
    result = run_answers("GRAPH", "GRAPH_wrong_answers")
    errors = [s for s in result.display if s.startswith("ERROR")]
    assert errors == ["ERROR 42", "ERROR 42", "ERROR 103 IN LINE 460", "ERROR 82 IN LINE 480"]
    yaxis = result.plotter.moves[-9:]
    assert [m[:2] for m in yaxis] == [[2470, 0], [2470, 0], [2518, 0], [2422, 0], [2470, 0],
                                      [2470, 0], [2518, 0], [2422, 0], [2470, 0]]
    assert "GRAPH_wrong_answers" in SESSIONS

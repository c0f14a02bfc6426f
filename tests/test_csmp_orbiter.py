"""The orbiter deck: its reconstruction, its start conditions and a short run."""
import math
from pathlib import Path

import numpy as np
import pytest

from hp9830.csmp import blocks
from hp9830.csmp.analysis import features
from hp9830.csmp.deck import read_deck
from hp9830.csmp.model import build_model
from hp9830.csmp.orbiter import THESIS_A, linear_plant, orbiter_model, trim
from hp9830.csmp.simulate import simulate

DECK = read_deck(str(Path(__file__).resolve().parents[1] / "programs" / "ORBITER.csmp"))
RHO, U0, S, M, CBAR, IY = 2.0325e-4, 1016.9, 2690.0, 5839.0, 39.56, 5.7833e6


def integral_of(slope: str, anchor_x: float, anchor_y: float, xs: list[float]) -> list[float]:
    """The integral of a slope table (exact for a piecewise-linear slope) through an anchor."""
    table = blocks.FunctionTable(slope, *zip(*DECK.functions[slope]), blocks.EXTRAPOLATE)
    fine = np.linspace(min(xs[0], anchor_x), max(xs[-1], anchor_x), 20001)
    vals = np.array([table(x) for x in fine])
    cum = np.concatenate([[0.0], np.cumsum((vals[1:] + vals[:-1]) / 2 * np.diff(fine))])
    return list(np.interp(xs, fine, cum) - np.interp(anchor_x, fine, cum) + anchor_y)


@pytest.mark.parametrize("table, slope, anchor", [("F8", "F5", 0.544), ("F6", "F9", 0.3055),
                                                  ("F12", "F13", -0.0454)])
def test_lost_coefficient_tables_are_integrals_of_their_slope_tables(table, slope, anchor):
    xs, ys = zip(*DECK.functions[table])
    assert np.allclose(ys, integral_of(slope, 0.1745, anchor, list(xs)), atol=6e-4)


def test_cd_anchor_reproduces_the_thesis_xu():
    a, _ = linear_plant(DECK)
    assert a[0, 0] == pytest.approx(THESIS_A[0, 0], rel=1e-3)


def test_cm_anchor_reproduces_the_thesis_mu():
    """M_u = rho*U*S*cbar/Iy*(U/2*CMu + CM) = -4.725E-4 in the text; M_w*dot term is small."""
    model = build_model(DECK, {"X8IC": 0.0}, blocks.EXTRAPOLATE)
    model.evaluate(0.0, model.y0)
    assert model.value("MU") == pytest.approx(-4.725e-4, rel=2e-3)


def test_x5in_rests_where_the_whole_bracket_vanishes():
    """The OCR's brackets: 3.36*(NZ - COS(THETA1) - GCMD*(1 + 549/U1)), so X5IN = 0 needs
    NZ = cos(theta1) + GCMD*(1 + 549/U1), not cos(theta1) + GCMD*(1 + 549/U1)/3.36."""
    model = build_model(DECK, {"X8IC": 0.0}, blocks.EXTRAPOLATE)
    model.evaluate(0.0, model.y0)
    nz, th, g, u = (model.value(n) for n in ("NZ", "THETA1", "GCMD", "U1"))
    assert model.value("X5IN") == pytest.approx(3.36 * (nz - math.cos(th) - g * (1 + 549.0 / u)))


def test_elevon_column_is_chapter_v_formula_with_per_radian_tables():
    _, b = linear_plant(DECK)
    qs = 0.5 * RHO * U0**2 * S
    assert b[0] == pytest.approx(-qs / M * 0.4584, rel=1e-3)        # CDDE at 0 deg
    mwdot = RHO * S * CBAR**2 * -2.0 / (4 * IY)
    assert b[2] == pytest.approx(qs * CBAR / IY * -0.3839 + mwdot * -qs / M * 0.6188, rel=1e-3)


def test_deck_start_load_factor_is_cl_qhat_s_over_w():
    model = build_model(DECK, out_of_range=blocks.EXTRAPOLATE)
    model.evaluate(0.0, model.y0)
    assert model.value("NZ") == pytest.approx(0.544 * 0.5 * RHO * U0**2 * S / (M * 32.073))


def test_short_run_alpha_leaves_the_tables_early_and_the_elevon_goes_trailing_edge_up():
    model, _ = orbiter_model(DECK, "deck", blocks.EXTRAPOLATE)
    run = simulate(model, "LSODA", fintim=12.0, outdel=0.1)
    ft = features(run)
    assert 1.0 <= ft.first_exit <= 3.0
    assert ft.elevon_limit is not None and ft.elevon_limit < 10.5
    assert run["X8DEG"].min() >= -35.0 - 0.01   # X8 approaches its limit exponentially


def test_rk4_agrees_with_lsoda_over_the_short_period():
    model, _ = orbiter_model(DECK, "deck", blocks.EXTRAPOLATE)
    a = simulate(model, "LSODA", fintim=10.0, outdel=0.1)
    b = simulate(model, "RK4", fintim=10.0, outdel=0.1, delt=0.01)
    assert np.max(np.abs(a["AOADEG"] - b["AOADEG"])) < 0.05


def test_trimmed_start_has_every_derivative_zero():
    t = trim(DECK, blocks.EXTRAPOLATE)
    assert t.success and t.residual < 1e-8
    model, notes = orbiter_model(DECK, "trimmed", blocks.EXTRAPOLATE)
    assert np.max(np.abs(model.rhs(0.0, model.y0))) < 1e-8
    assert "trimmed" in notes[0]


def test_no_trim_exists_when_afgen_clamps_lift():
    assert not trim(DECK, blocks.CLAMP).success


def test_thesis_trim_start_sets_alpha_and_pitch_rate():
    model, _ = orbiter_model(DECK, "thesis-trim", blocks.EXTRAPOLATE)
    model.evaluate(0.0, model.y0)
    assert math.degrees(model.value("ALPHA")) == pytest.approx(13.27, abs=0.01)
    assert model.value("Q0") == pytest.approx(0.0344)


def test_thesis_plant_as_transcribed_has_the_roots_the_text_describes():
    ev = np.linalg.eigvals(THESIS_A)
    real = sorted(e.real for e in ev if abs(e.imag) < 1e-12)
    pair = [e for e in ev if e.imag > 0][0]
    assert len(real) == 2 and real[0] < 0 < real[1]      # "two real roots, one positive"
    assert -pair.real / abs(pair) == pytest.approx(0.4337, abs=0.005)


def test_a_sweep_case_rewrites_only_its_statement():
    from hp9830.csmp.orbiter import Case
    case = Case("x", statements={"X5IN": "3.36*(NZ - COS(THETA1)) - GCMD"})
    patched = case.deck(DECK)
    changed = [a.target for a, b in zip(DECK.segments["DYNAMIC"], patched.segments["DYNAMIC"])
               if a != b]
    assert changed == ["X5IN"]
    assert DECK.segments["DYNAMIC"] != patched.segments["DYNAMIC"]


def test_elevon_held_is_the_start_of_the_last_stay_on_the_stop():
    from hp9830.csmp.simulate import Run
    t = np.arange(8.0)
    x8 = np.array([0.0, -35.0, -35.0, -20.0, -35.0, -35.0, -35.0, -35.0])
    ones = np.ones(8)
    run = Run("x", t, {"X8DEG": x8, "X4DEG": ones, "AOADEG": ones, "U1": ones, "X2": ones,
                       "NZ": ones}, 0, 0.0)
    ft = features(run)
    assert ft.elevon_limit == 1.0 and ft.elevon_held == 4.0


def test_deck_run_ends_on_the_elevon_stop_with_both_airframe_modes_damped():
    from hp9830.csmp.orbiter import end_state_report
    text = end_state_report(DECK)
    assert "elevon -35.00°" in text
    assert "+" not in "".join(line.split(" (")[0] for line in text.splitlines() if line.startswith("- "))

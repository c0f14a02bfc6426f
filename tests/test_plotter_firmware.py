"""The plotter probes and thesis programs against the genuine firmware's pen moves.

``plotter_firmware/probes/*.bas`` (with their keyboard scripts) were run on the HP 9830A
firmware; ``plotter_firmware/firmware`` and ``plotter_firmware/thesis`` hold what it
did (see the README there).  A run matches when it has the same number of pen moves,
each within 1 plotter unit with the same pen state, as the oracle scorer checks; the
printer text and the final display must be the same too (for the thesis programs, the
whole display log by the oracle-score rules).
"""
from __future__ import annotations

import json
from pathlib import Path

import pytest

import hp9830
from oracle_corpus import display_mismatch

HERE = Path(__file__).parent / "plotter_firmware"
PROBES = sorted(p.stem for p in (HERE / "probes").glob("*.bas"))
PROGRAMS = Path(__file__).parent.parent / "programs"
THESIS = sorted(p.name.removesuffix(".plot.json") for p in (HERE / "thesis").glob("*.plot.json"))


def mismatch(want: list, got: list) -> str:
    for i, (a, b) in enumerate(zip(want, got)):
        if abs(a[0] - b[0]) > 1 or abs(a[1] - b[1]) > 1 or a[2] != b[2]:
            return f"move {i + 1}: expected {a}, got {b}"
    if len(want) != len(got):
        return f"{len(got)} moves, expected {len(want)}"
    return ""


def run(source: Path, inputs: Path | None):
    text = inputs.read_text() if inputs and inputs.exists() else None
    return hp9830.run(source.read_text(), text)


def test_every_probe_has_firmware_outputs():
    assert len(PROBES) >= 15 and THESIS
    for name in PROBES:
        assert (HERE / "firmware" / f"{name}.display.txt").exists(), name


#: probes whose pen moves the plotter model does not reproduce yet (what it gets wrong);
#: their printer text and whole display log are still checked
PEN_NOT_MODELLED: dict[str, str] = {}


@pytest.mark.parametrize("name", PROBES)
def test_probe_matches_the_firmware(name):
    result = run(HERE / "probes" / f"{name}.bas", HERE / "probes" / f"{name}.inputs")
    fw = HERE / "firmware"
    plot = fw / f"{name}.plot.json"
    if plot.exists():
        want = json.loads(plot.read_text())["moves"]
        got = result.plot["moves"] if result.plot else []
        # a probe listed as not modelled must still differ: take it off the list when fixed
        assert (mismatch(want, got) != "") == (name in PEN_NOT_MODELLED)
    assert result.printer == (fw / f"{name}.printer.txt").read_text()
    shown = (fw / f"{name}.display.txt").read_text()
    states = [s for s in shown.splitlines() if s.strip()]
    assert result.final_display.rstrip() == states[-1].rstrip()
    if name in PEN_NOT_MODELLED:
        assert display_mismatch(shown, result.display) is None


@pytest.mark.parametrize("name", THESIS)
def test_thesis_program_draws_what_the_firmware_drew(name):
    program = name.split("_")[0]
    answers = HERE / "thesis" / f"{name}.txt"
    if not answers.exists():
        answers = PROGRAMS / "answers" / f"{name}.txt"
    result = run(PROGRAMS / f"{program}.bas", answers)
    want = json.loads((HERE / "thesis" / f"{name}.plot.json").read_text())["moves"]
    assert mismatch(want, result.plot["moves"]) == ""
    assert result.printer == (HERE / "thesis" / f"{name}.printer.txt").read_text()
    shown = (HERE / "thesis" / f"{name}.display.txt").read_text()
    assert display_mismatch(shown, result.display) is None

"""The real-firmware corpus: every case must reproduce the 9830A's output byte for byte.

Each ``NAME.bas`` in ``tests/oracle/`` (the first corpus), ``tests/oracle3/`` (the third:
arithmetic, functions, keywords, font) and ``tests/firmware/<topic>/`` (probes written for
this project) was run on the genuine HP 9830A ROMs; the expected printer lines, display
states, entry errors and pen moves are the files beside it.
The comparison rules are those of ``oracle-score``: printer byte for byte; the final
display state equal and every settled display state present in order; the same entry
errors; the same number of pen moves, each within one plotter unit, same pen state.
"""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from hp9830.devices.keyboard import Keyboard
from hp9830.runner import run_program

TESTS = Path(__file__).parent
CORPORA = [TESTS / "oracle", TESTS / "oracle3", *sorted((TESTS / "firmware").glob("*/"))]
CASES = [f"{folder.relative_to(TESTS)}/{p.stem}" for folder in CORPORA if folder.is_dir()
         for p in sorted(folder.glob("*.bas"))]


def settled(lines: list[str]) -> list[str]:
    return [a for a, b in zip(lines, lines[1:] + [None]) if b is None or not b.startswith(a)]


def run_case(case: str):
    source = (TESTS / f"{case}.bas").read_text(encoding="utf-8")
    inputs = TESTS / f"{case}.inputs"
    keyboard = Keyboard.from_file(inputs) if inputs.exists() else Keyboard()
    return run_program(source, keyboard)


@pytest.mark.parametrize("name", CASES)
def test_oracle_case(name: str) -> None:
    result = run_case(name)
    ORACLE = TESTS / Path(name).parent
    name = Path(name).name
    printer = ORACLE / f"{name}.printer.txt"
    if printer.exists():
        assert result.printer == printer.read_text(encoding="utf-8")
    display = ORACLE / f"{name}.display.txt"
    if display.exists():
        want = [l for l in display.read_text(encoding="utf-8").splitlines() if l.strip()]
        got = [l.rstrip() for l in result.display if l.strip()]
        if want:
            assert got and got[-1] == want[-1], "final display state"
            it = iter(got)
            for state in settled(want):
                assert any(state == g for g in it), f"display state {state!r} missing or out of order"
    errors = ORACLE / f"{name}.entry_errors.txt"
    if errors.exists():
        want_errors = [l.strip() for l in errors.read_text(encoding="utf-8").splitlines() if "ERROR" in l]
        got_errors = [l.strip() for l in result.entry_errors_text.splitlines() if "ERROR" in l]
        assert got_errors == want_errors
    plot = ORACLE / f"{name}.plot.json"
    if plot.exists():
        want_moves = json.loads(plot.read_text())["moves"]
        got_moves = (result.plot or {}).get("moves", [])
        assert len(got_moves) == len(want_moves)
        for i, (a, b) in enumerate(zip(want_moves, got_moves)):
            assert abs(a[0] - b[0]) <= 1 and abs(a[1] - b[1]) <= 1 and a[2] == b[2], f"move {i + 1}"

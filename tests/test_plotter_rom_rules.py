"""The plotter ROM's rules, each probe against the genuine firmware's pen moves exactly.

``plotter_firmware/rom_rules/NAME.bas`` (with ``NAME.inputs``, a keyboard script, where
the run types commands after an error) were run on the HP 9830A firmware; the
``NAME.*.txt`` and ``NAME.plot.json`` beside them are what it did (see the README there).
Every pen move must be the firmware's to the unit, with the same pen state; the printer
text, the lines refused at entry and the final display must be the same, and every
settled display state must appear in order.
"""
from __future__ import annotations

import json
from pathlib import Path

import pytest

import hp9830
from oracle_corpus import display_mismatch

HERE = Path(__file__).parent / "plotter_firmware" / "rom_rules"
PROBES = sorted(p.stem for p in HERE.glob("*.bas"))


def first_difference(want: list, got: list) -> str:
    for i, (a, b) in enumerate(zip(want, got)):
        if a != b:
            return f"move {i + 1}: firmware {a}, emulator {b}"
    if len(want) != len(got):
        return f"{len(got)} moves, the firmware made {len(want)}"
    return ""


def test_the_probes_are_there():
    assert len(PROBES) >= 3
    for name in PROBES:
        assert (HERE / f"{name}.display.txt").exists(), name


@pytest.mark.parametrize("name", PROBES)
def test_probe_draws_exactly_what_the_firmware_drew(name):
    inputs = HERE / f"{name}.inputs"
    result = hp9830.run((HERE / f"{name}.bas").read_text(),
                        inputs.read_text() if inputs.exists() else None)
    plot = HERE / f"{name}.plot.json"
    want = json.loads(plot.read_text())["moves"] if plot.exists() else []
    got = result.plot["moves"] if result.plot else []
    assert first_difference(want, got) == ""
    printer = HERE / f"{name}.printer.txt"
    assert result.printer == (printer.read_text() if printer.exists() else "")
    assert display_mismatch((HERE / f"{name}.display.txt").read_text(), result.display) is None
    refused = HERE / f"{name}.entry_errors.txt"
    assert result.entry_errors_text == (refused.read_text() if refused.exists() else "")

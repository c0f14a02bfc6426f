"""INPUT answers and VAL strings against the firmware, text by text (tests/firmware/scanning).

The probes print each text beside the value the firmware read (FLOAT 11) or the error it
gave; here the one number reader of the emulator (``numbers.scan_number``) is checked on
every text, so a difference names the text.  The whole runs are compared byte for byte by
``test_oracle.py``.
"""
from __future__ import annotations

import re
from decimal import Decimal
from pathlib import Path

import pytest

from hp9830.machine.answers import answer_number
from hp9830.numbers import BasicError
from hp9830.roms.strings import leading_number

SCANNING = Path(__file__).parent / "firmware" / "scanning"
ITEM = re.compile(r"^ (\d+) +\[(.*)\](.*)$")


def data_texts(program: str) -> list[str]:
    """The DATA strings of a probe, in order, up to its END marker."""
    texts = re.findall(r'^\d+ DATA "(.*)"$', program, flags=re.M)
    return texts[:texts.index("END")]


def val_outcomes(name: str) -> list[tuple[str, str]]:
    """(text, what VAL gave: a FLOAT 11 number or 'ERR n') from a probe's printer."""
    out: list[tuple[str, str]] = []
    lines = (SCANNING / f"{name}.printer.txt").read_text(encoding="utf-8").splitlines()
    for k, line in enumerate(lines):
        m = ITEM.match(line)
        if m:
            value = m.group(3).strip() or lines[k + 1].strip()
            out.append((m.group(2), value))
    return out


def emulator_val(text: str) -> str:
    try:
        return float11(leading_number(text))
    except BasicError as err:
        return f"ERR {err.code}"


def float11(value: Decimal) -> str:
    """A value as FLOAT 11 prints it (d.dddddddddddE±ee)."""
    if not value:
        return "0.00000000000E+00"
    mantissa, exponent = f"{value:.11E}".split("E")
    return f"{mantissa}E{int(exponent):+03d}"


@pytest.mark.parametrize("name", ["val_scan", "scan_zero"])
def test_val_of_each_text_is_the_firmwares(name: str) -> None:
    got = val_outcomes(name)
    texts = data_texts((SCANNING / f"{name}.bas").read_text(encoding="utf-8"))
    assert [t for t, _ in got] == texts
    for text, firmware in got:
        assert emulator_val(text) == firmware, text


def input_outcomes(name: str) -> list[tuple[str, list[str]]]:
    """(answer, the values INPUT took before the marker that follows it)."""
    answers = (SCANNING / f"{name}.inputs").read_text(encoding="utf-8").split("\n")[:-1]
    printed = (SCANNING / f"{name}.printer.txt").read_text(encoding="utf-8").splitlines()
    val_part = [i for i, ln in enumerate(printed) if "[" in ln or ln.startswith("ERR")]
    printed = [ln.strip() for ln in printed[val_part[-1] + 1 if val_part else 0:]]
    out, i = [], 0
    for k in range(0, len(answers), 2):
        marker, taken = Decimal(answers[k + 1]), []
        while Decimal(printed[i]) != marker:
            taken.append(printed[i])
            i += 1
        i += 1
        out.append((answers[k], taken))
    return out


def emulator_answer(text: str) -> list[str]:
    try:
        value = answer_number(text)
    except BasicError:
        return []
    return [] if value is None else [float11(value)]


@pytest.mark.parametrize("name", ["input_scan", "scan_zero"])
def test_input_answer_of_each_text_is_the_firmwares(name: str) -> None:
    outcomes = input_outcomes(name)
    assert len(outcomes) > 15
    for text, taken in outcomes:
        assert emulator_answer(text) == taken, text


def test_val_and_input_read_alike() -> None:
    """Where both probes typed the same text, VAL and INPUT took the same number."""
    val = dict(val_outcomes("val_scan"))
    answers = dict(input_outcomes("input_scan"))
    common = set(val) & set(answers)
    assert len(common) > 60
    for text in common:
        assert (answers[text] or ["ERR"])[0] == (val[text] if not val[text].startswith("ERR") else "ERR"), text

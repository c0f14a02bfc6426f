"""The NBS Minimal BASIC test programs as an outside check of the interpreter.

Each ``tests/nbs/PNNN.bas`` runs with its keyboard script ``PNNN.inputs`` (if any). The
recorded outcome is what the real 9830A does, which is not always what Minimal BASIC
wants: ``tests/nbs/EXPECTED.md`` gives, per program, the verdict of every section and
the oracle or reference evidence for each deviation.  Cases where this emulator is known
to differ from the machine are strict xfails, so they flip when the emulator is fixed.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import pytest

from hp9830.devices.keyboard import Keyboard
from hp9830.runner import Result, run_program

NBS = Path(__file__).with_name("nbs")
SECTION = re.compile(r"SECTION (\d+\.\d+)")
VERDICT = re.compile(r"^\s*\*+.*\b(PASSED|FAILED)\b")


@dataclass(frozen=True)
class Outcome:
    """What the 9830A produces for one program."""
    sections: dict[str, str]            # section -> verdict lines in order: "P" passed, "F" failed
    end: str                            # the final display state (a message, or the last line printed)
    entry_errors: tuple[str, ...] = ()  # lines the machine rejects when the program is typed in
    printed: tuple[str, ...] = ()       # printer lines that must appear, in order (firmware's)
    shown: tuple[str, ...] = ()         # display states that must appear, in order (firmware's)
    #: regression snapshot: lines this emulator printed / showed, not yet seen from the firmware
    snapshot_printed: tuple[str, ...] = ()
    snapshot_shown: tuple[str, ...] = ()
    bug: str = ""                       # why this emulator does not match yet (strict xfail)
    entry_bug: str = ""                 # as ``bug``, for the entry-error check only
    notes: list[str] = field(default_factory=list)


def quiet(*numbers: str) -> dict[str, str]:
    """Sections without a self-checking verdict (judged by eye, see EXPECTED.md)."""
    return {n: "" for n in numbers}


E6 = "ERROR 6 IN LINE {}"

EXPECTED: dict[str, Outcome] = {
    "P001": Outcome(quiet("1.1", "2.1", "1.3", "1.4"), "END PROGRAM 1",
                    printed=("                                   +,-/<=>^.",)),
    "P002": Outcome(quiet("2.1"), "END PROGRAM 2"),
    "P005": Outcome({"5.1": "P"}, "  *** TEST PASSED ***"),
    "P006": Outcome(quiet("6.1", "6.2", "6.3", "6.4", "6.5", "6.6", "6.7", "6.8"), "END PROGRAM 6",
                    entry_errors=(E6.format(1980),),
                    printed=("XYZ            XYZ            XYZ", "                        1",
                             "                   Z$ = 18 CHARACTERS LONG",
                             "1              2              3              4")),
    "P009": Outcome(quiet("9.1", "9.2", "9.3", "9.4", "9.5", "9.6", "9.7", "9.8"), "END PROGRAM 9",
                    printed=("   ACTUAL:     * 1    *       *-23   *       * 456  *",
                             "   ACTUAL: 0     0     1    -12    123  -1234     12345   -123456",
                             " .1             0.1           -.1            -0.1")),
    "P010": Outcome(quiet("10.1", "10.2", "10.3", "10.4", "10.5", "10.6", "10.7", "10.8"),
                    "END PROGRAM 10", printed=("1E09            1.E+9          1000000000",
                                               "* 1.23456E+32   *")),
    "P011": Outcome(quiet("11.1", "11.2", "11.3", "11.4"), "END PROGRAM 11",
                    printed=("-0.00           0              0",)),
    "P012": Outcome(quiet("12.1", "12.2", "12.3"), "END PROGRAM 12",
                    printed=("+5.34E-3        .00534         5.34000E-03",
                             "                7.09876E+35    7.09876E+35")),
    "P013": Outcome(quiet("13.1", "13.2"), "END PROGRAM 13",
                    entry_errors=tuple(E6.format(n) for n in range(200, 260, 10)),
                    printed=("     3          767.670E2      76767",
                             "2  .000001234567886            1.23457E-06",
                             "5 -0.09234567886              -0.092345679",
                             "7  .001200000004               1.20000E-03")),
    "P014": Outcome(quiet("14.1", "14.2", "14.3", "14.4"), "END PROGRAM 14",
                    printed=("+1.00001E-38    1.00001E-38    1.00001E-38",)),
    "P015": Outcome(quiet("15.1", "15.2", "15.3"), "END PROGRAM 15",
                    printed=tuple(" " * 68 + str(n) for n in range(1, 9))),
    "P017": Outcome({"17.1": "P"}, "END PROGRAM 17"),
    "P018": Outcome({"18.1": "P"}, "END PROGRAM 18"),
    "P019": Outcome({"19.1": "P"}, "END PROGRAM 19"),
    "P022": Outcome({"22.1": "P"}, "END PROGRAM 22"),
    "P024": Outcome({"24.1": "P", "24.2": "P", "23.3": "P", "24.4": "P"}, "END PROGRAM 24"),
    # 0^0 is ERROR 53, not continuable (oracle err_zero_zero_power)
    "P025": Outcome({"25.1": "P", "25.2": "P", "25.3": ""}, "ERROR 53 IN LINE 2450",
                    printed=("8               1              1             TEST PASSES",)),
    "P026": Outcome({"26.1": "P", "26.2": "P"}, "END PROGRAM 26"),
    "P027": Outcome({"27.1": "P", "27.2": "P", "27.3": "P", "27.4": "P", "27.5": ""},
                    # the firmware's own run finds 11 (the cancellation rule of its subtraction)
                    "END PROGRAM 27", printed=("COMPUTED ACCURACY =  11   DECIMAL DIGITS.",)),
    # ERROR 103 halts; CONT supplies +-9.99999999999E99 (oracle err_div_zero)
    "P028": Outcome({"28.1": "P", "28.2": "P", "28.3": "P"}, "END PROGRAM 28",
                    printed=("VALUE SUPPLIED =  9.99999E+99", "VALUE SUPPLIED = -9.99999E+99",
                             "VALUE SUPPLIED =  9.99999E+99"),
                    shown=("ERROR 103 IN LINE 220", "ERROR 103 IN LINE 1220", "ERROR 103 IN LINE 2220")),
    "P029": Outcome(quiet("29.1", "29.2"), "END PROGRAM 29",
                    printed=("RESULT =  1.88365E+93", "RESULT =  9.99999E+99", "RESULT =  9.99999E+99",
                             "RESULT = -9.99999E+99", "RESULT = -9.99999E+99"),
                    shown=("ERROR 100 IN LINE 260", "ERROR 100 IN LINE 260",
                           "ERROR 100 IN LINE 670", "ERROR 100 IN LINE 670")),
    "P033": Outcome({"33.1": "P", "33.2": "P"}, "END PROGRAM 33",
                    printed=("RESULT = -4.24708E-94",),
                    shown=("ERROR 101 IN LINE 300", "ERROR 101 IN LINE 750")),
    "P039": Outcome({"39.1": "P"}, "END PROGRAM 39"),
    "P041": Outcome({"41.1": "P"}, "END PROGRAM 41"),
    "P042": Outcome({"42.1": "P"}, "END PROGRAM 42"),
    "P043": Outcome({"43.1": ""}, "ERROR 53 IN LINE 340"),
    "P044": Outcome({"44.1": "P"}, "END PROGRAM 44"),
    "P045": Outcome({"45.1": "P"}, "END PROGRAM 45"),
    # a FOR in a GOSUB reusing the caller's variable replaces the loop (oracle rt_for_gosub_reuse)
    "P046": Outcome({"46.1": "P", "46.2": ""}, "ERROR 48 IN LINE 1050"),
    "P047": Outcome({"47.1": "P"}, "END PROGRAM 47"),
    # limit and step are evaluated after the loop variable is set (oracle rt_for_selfref)
    "P048": Outcome({"48.1": "F"}, "END PROGRAM 48",
                    printed=(" 7              18            FAILED",
                             "SHOULD BE:  6         ACTUAL:  1       RESULT: FAILED")),
    "P049": Outcome({"49.1": "P"}, "END PROGRAM 49"),
    "P085": Outcome({"85.1": "P", "85.2": "P", "85.3": "P"}, "END PROGRAM 85"),
    "P086": Outcome({"86.1": ""}, "ERROR 47 IN LINE 320"),
    "P088": Outcome({"88.1": "P", "88.2": "P"}, "END PROGRAM 88"),
    "P092": Outcome({"92.1": "P"}, "END PROGRAM 92",
                    printed=(" 45             123456         OK ",)),
    "P094": Outcome({"94.1": "PP"}, "END PROGRAM 94",
                    entry_errors=tuple(E6.format(n) for n in (320, 460, 490, 500))),
    "P097": Outcome({"97.1": ""}, "ERROR 49 IN LINE 230"),
    # "F" is the fixed warning line 180; every reply is accepted
    "P107": Outcome({"107.1": "FP"}, "END PROGRAM 107",
                    printed=(" 1.23000E-9     1.23000E-09   PASS", " 1.23457E+19    1.23457E+19   PASS")),
    "P114": Outcome({"114.1": "P"}, "END PROGRAM 114"),
    "P115": Outcome({"115.1": "P", "115.2": ""}, "END PROGRAM 115",
                    printed=("-1234567890.1  -1234567891    -1234567891",)),
    "P116": Outcome({"116.1": "P"}, "END PROGRAM 116"),
    "P117": Outcome({"117.1": "P"}, "END PROGRAM 117"),
    "P118": Outcome({"118.1": ""}, "ERROR 52 IN LINE 240"),
    "P119": Outcome({"119.1": "P"}, "END PROGRAM 119"),
    # COS(0) in RAD is 1 (an exact quarter turn), as on the firmware
    "P120": Outcome({"120.1": "P"}, "END PROGRAM 120"),
    "P121": Outcome({"121.1": "P"}, "END PROGRAM 121"),
    "P124": Outcome({"124.1": "P"}, "END PROGRAM 124"),
    # LOG(0) is recoverable ERROR 102 (oracle err_log_zero), so the run goes on
    "P125": Outcome({"125.1": "F"}, "END PROGRAM 125", printed=("RESULT OF LOG IS -9.99999E+99",),
                    shown=("ERROR 102 IN LINE 240",)),
    "P127": Outcome({"127.1": "P"}, "END PROGRAM 127"),
    "P128": Outcome({"128.1": "P"}, "END PROGRAM 128"),
    # DEF FNM=123 is ERROR 15 at entry, X=FNM ERROR 6 (oracle ee_def)
    "P151": Outcome({"151.1": "P", "151.2": "P", "151.3": "P", "151.4": "P", "151.5": "F",
                     "151.6": "P", "151.7": "F"}, "END PROGRAM 151.",
                    entry_errors=("ERROR 15 IN LINE 1150", E6.format(1170), E6.format(1180),
                                  "ERROR 15 IN LINE 1880", E6.format(1940), E6.format(1950))),
    "P152": Outcome({"152.1": "P"}, "END PROGRAM 152."),
    "P165": Outcome(quiet("165.1", "165.2"), "END PROGRAM 165",
                    printed=(" 16.4794255     16.47942554", "   A B" + " " * 62 + "C")),
    "P186": Outcome({"186.1": "P"}, "END PROGRAM 186"),
    "P196": Outcome({"196.1": "P"}, "END PROGRAM 196"),
    # PASSED lines are printed unconditionally; the pairs are judged by eye
    "P203": Outcome({"203.1": "P", "203.2": "P", "203.3": "P"}, "END PROGRAM 203",
                    entry_errors=tuple(E6.format(n) for n in (580, 800, 1170, 1270, 1290)),
                    printed=("A              A              A              A              B",
                             "              GH", "     AB", "     CD", " " * 71 + "G")),
}


@lru_cache(maxsize=None)
def run_nbs(name: str) -> Result:
    """One run of an NBS program with its keyboard script."""
    source = (NBS / f"{name}.bas").read_text(encoding="utf-8")
    inputs = NBS / f"{name}.inputs"
    keyboard = Keyboard.from_file(inputs) if inputs.exists() else Keyboard()
    return run_program(source, keyboard, timeout=20)


def verdicts(printer: str) -> dict[str, str]:
    """Section number -> the PASSED/FAILED verdict lines printed in it, as P/F letters."""
    found: dict[str, str] = {}
    section = "-"
    for line in printer.splitlines():
        if m := SECTION.match(line):
            section = m.group(1)
            found.setdefault(section, "")
        v = VERDICT.match(line)
        if v and " IF " not in line and "OTHERWISE" not in line:
            found[section] = found.get(section, "") + v.group(1)[0]
    return found


def in_order(wanted: tuple[str, ...], lines: list[str]) -> str | None:
    """The first wanted line not found (in order) among lines, or None."""
    it = iter(lines)
    for w in wanted:
        if not any(w == l for l in it):
            return w
    return None


def xfail_if(reason: str):
    return [pytest.mark.xfail(strict=True, reason=reason)] if reason else []


def test_every_program_has_an_expected_outcome() -> None:
    assert sorted(EXPECTED) == sorted(p.stem for p in NBS.glob("P*.bas"))
    assert len(EXPECTED) == 57


@pytest.mark.parametrize("name", [pytest.param(n, marks=xfail_if(o.bug)) for n, o in EXPECTED.items()])
def test_nbs_outcome(name: str) -> None:
    """Section verdicts, how the run ends, and the printed/displayed lines that matter."""
    want = EXPECTED[name]
    result = run_nbs(name)
    assert "run stopped" not in (result.error or ""), result.error
    assert verdicts(result.printer) == want.sections
    assert (result.error or result.final_display) == want.end
    assert in_order(want.printed + want.snapshot_printed, result.printer.splitlines()) is None
    assert in_order(want.shown + want.snapshot_shown, [s.rstrip() for s in result.display]) is None


# ---- the genuine firmware's runs (tests/nbs/firmware/, see its README) -------------------------
FIRMWARE = NBS / "firmware"
FIRMWARE_RUNS = sorted({p.name.split(".")[0] for p in FIRMWARE.glob("P*.printer.txt")})


def firmware(name: str, kind: str) -> str:
    path = FIRMWARE / f"{name}.{kind}.txt"
    return path.read_text(encoding="utf-8") if path.exists() else ""


def test_printed_and_shown_lines_come_from_the_firmware() -> None:
    """Lines an outcome insists on are the firmware's; the emulator's own are snapshots."""
    for name, want in EXPECTED.items():
        if want.printed or want.shown:
            assert name in FIRMWARE_RUNS, f"{name}: printed/shown without a firmware run"
        if name in FIRMWARE_RUNS:
            assert not (want.snapshot_printed or want.snapshot_shown), name


def recorded_sources() -> dict[str, tuple[str, str]]:
    """run -> (sha256 of the program, of the keyboard script or "-") the firmware ran."""
    rows = (ln.split() for ln in (FIRMWARE / "SOURCES.txt").read_text(encoding="utf-8").splitlines()
            if ln.strip() and not ln.startswith("#"))
    return {name: (program, script) for name, program, script in rows}


def sha256(path: Path) -> str:
    import hashlib
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.exists() else "-"


def test_firmware_runs_are_of_the_programs_held_here() -> None:
    """Each recorded run was made from the program and script in tests/nbs, unchanged since."""
    sources = recorded_sources()
    assert set(sources) <= set(FIRMWARE_RUNS)
    for name, (program, script) in sources.items():
        assert sha256(NBS / f"{name}.bas") == program, name
        assert sha256(NBS / f"{name}.inputs") == script, name


@pytest.mark.parametrize("name", FIRMWARE_RUNS)
def test_firmware_run_is_whole(name: str) -> None:
    """Printer, display and timing of a run that ended by itself, and refused lines as typed."""
    timing = firmware(name, "timing")
    assert firmware(name, "display") and timing and "timeout" not in timing, name
    typed = set((NBS / f"{name}.bas").read_text(encoding="utf-8").splitlines())
    refused = [ln for ln in firmware(name, "entry_errors").splitlines() if ln and "=> " not in ln]
    assert all(ln in typed for ln in refused), name


@pytest.mark.parametrize("name", FIRMWARE_RUNS)
def test_expected_outcome_is_what_the_firmware_did(name: str) -> None:
    """The table above against the firmware's own run of the program and script."""
    want = EXPECTED[name]
    printer = firmware(name, "printer")
    display = [s.rstrip() for s in firmware(name, "display").splitlines() if s.strip()]
    assert verdicts(printer) == want.sections
    assert display[-1] == want.end
    assert in_order(want.printed, printer.splitlines()) is None
    assert in_order(want.shown, display) is None
    errors = [ln.split("=> ")[1] for ln in firmware(name, "entry_errors").splitlines() if "=> " in ln]
    assert tuple(errors) == want.entry_errors


@pytest.mark.parametrize("name", FIRMWARE_RUNS)
def test_nbs_run_is_the_firmwares(name: str) -> None:
    """Printer byte for byte; display by the oracle-score rules."""
    from oracle_corpus import display_mismatch
    result = run_nbs(name)
    assert result.printer == firmware(name, "printer")
    assert display_mismatch(firmware(name, "display"), result.display) is None


@pytest.mark.parametrize("name", [pytest.param(n, marks=xfail_if(o.entry_bug)) for n, o in EXPECTED.items()])
def test_nbs_entry_errors(name: str) -> None:
    """The lines the machine rejects when the program is typed in, with their error numbers."""
    assert tuple(run_nbs(name).entry_errors) == EXPECTED[name].entry_errors


def test_nbs_runs_need_no_more_keys_than_scripted() -> None:
    """Every scripted program ends by itself: no run waits for a key the script lacks."""
    for name in EXPECTED:
        assert run_nbs(name).exit_code in (0, 1), name

"""Errors and bad input: HP-style messages, the right exit codes, never a traceback.

Run-time errors must read ``ERROR nn IN LINE mmm`` (numbers from the 9830A error
card and the oracle's "Errors seen" table) and end the run with exit code 1;
usage, file and keyboard-script problems exit with 2 and a plain message.
The command-line cases run the installed ``hp9830`` command in a subprocess.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

import hp9830

_EXE = shutil.which("hp9830")
_CLI = [_EXE] if _EXE else [sys.executable, "-c",
                            "import sys; from hp9830.cli import main; sys.exit(main())"]


def cli(*args: str, cwd: Path, timeout: float = 60) -> subprocess.CompletedProcess:
    """Run ``hp9830 ARGS`` in ``cwd``; the result carries exit code, stdout and stderr."""
    return subprocess.run([*_CLI, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout)


def no_traceback(proc: subprocess.CompletedProcess) -> None:
    assert "Traceback" not in proc.stderr and "Traceback" not in proc.stdout, proc.stderr


def write(path: Path, text: str | bytes) -> Path:
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


# ---- run-time errors through the Python API -----------------------------------------
RUN_ERRORS = {
    "goto_missing": ("10 GOTO 100\n20 END\n", "ERROR 44 IN LINE 10"),
    "gosub_missing": ("10 GOSUB 500\n20 END\n", "ERROR 44 IN LINE 10"),
    "next_without_for": ('10 PRINT "START"\n20 NEXT I\n30 END\n', "ERROR 48 IN LINE 20"),
    "for_without_next": ("10 FOR I=1 TO 3\n20 PRINT I\n30 END\n", "ERROR 48 IN LINE 10"),
    "return_without_gosub": ("10 X=1\n20 RETURN\n30 END\n", "ERROR 47 IN LINE 20"),
    "subscript_high": ("10 DIM A[5]\n20 A[6]=1\n30 END\n", "ERROR 42 IN LINE 20"),
    "subscript_zero": ("10 DIM A[5]\n20 A[0]=1\n30 END\n", "ERROR 42 IN LINE 20"),
    "subscript_2d": ("10 DIM B[2,3]\n20 B[2,4]=1\n30 END\n", "ERROR 42 IN LINE 20"),
    "read_past_data": ("10 DATA 1\n20 READ A,B\n30 END\n", "ERROR 49 IN LINE 20"),
    "sqr_negative": ("10 X=SQR(-4)\n20 END\n", "ERROR 52 IN LINE 10"),
    "log_negative": ("10 X=LOG(-1)\n20 END\n", "ERROR 51 IN LINE 10"),
    "power_negative_base": ("10 X=(-8)^(1/3)\n20 END\n", "ERROR 54 IN LINE 10"),
    "zero_to_zero": ("10 X=0^0\n20 END\n", "ERROR 53 IN LINE 10"),
    "undefined_variable": ("10 PRINT Q\n20 END\n", "ERROR 40 IN LINE 10"),
    "division_by_zero": ("10 X=1/0\n20 END\n", "ERROR 103 IN LINE 10"),
    "overflow": ("10 X=1E99*1E10\n20 END\n", "ERROR 100 IN LINE 10"),
    "underflow": ("10 X=1E-99*1E-10\n20 END\n", "ERROR 101 IN LINE 10"),
}


@pytest.mark.parametrize("name", sorted(RUN_ERRORS))
def test_run_time_error_message(name: str) -> None:
    source, message = RUN_ERRORS[name]
    result = hp9830.run(source, max_steps=20_000)
    assert result.error == message
    assert result.final_display == message
    assert result.exit_code == 1
    assert result.entry_errors == []


@pytest.mark.parametrize("source, value", [
    ('10 X=1/0\n20 PRINT X\n30 END\n', " 9.99999E+99\n"),
    ('10 X=-1/0\n20 PRINT X\n30 END\n', "-9.99999E+99\n"),
    ('10 X=1E99*1E10\n20 PRINT X\n30 END\n', " 9.99999E+99\n"),
    ('10 X=1E-99*1E-10\n20 PRINT X\n30 END\n', " 0\n"),
])
def test_recoverable_error_cont_substitutes(source: str, value: str) -> None:
    """Errors 100-103 halt; CONT goes on with the substitute value (±9.99999999999E99 or 0)."""
    result = hp9830.run(source, inputs=["@CONT"])
    assert result.exit_code == 0 and result.error is None
    assert result.printer == value
    assert any(s.startswith("ERROR 10") for s in result.display)


def test_division_by_zero_substitute_is_full_precision() -> None:
    result = hp9830.run("10 FIXED 0\n20 X=1/0\n30 PRINT X-9.99999999999E99\n40 END\n",
                        inputs=["@CONT"])
    assert result.exit_code == 0
    assert result.printer.split() == ["0"]


def test_non_recoverable_error_is_not_continued() -> None:
    """CONT after a fatal error restarts the program from its first line (oracle rt_*)."""
    result = hp9830.run('10 PRINT "START"\n20 X=SQR(-1)\n30 PRINT "AFTER"\n40 END\n',
                        inputs=["@CONT"])
    assert "AFTER" not in result.printer
    assert result.printer.count("START") == 2
    assert result.exit_code == 1


# ---- bad program text ----------------------------------------------------------------
def test_binary_junk_as_program(tmp_path: Path) -> None:
    prog = write(tmp_path / "junk.bas", bytes(range(256)) * 4 + b"\x00\xff\xfe\n\x89\x90\n")
    proc = cli("run", str(prog), "--outdir", str(tmp_path / "out"), cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2                  # a binary file is refused, not typed in
    assert "binary file" in proc.stderr
    assert not (tmp_path / "out").exists()


def test_binary_junk_api() -> None:
    result = hp9830.run(bytes(range(256)).decode("latin-1") * 3, max_steps=20_000)
    assert result.exit_code == 1
    assert result.entry_errors and all(e.startswith("ERROR ") for e in result.entry_errors)


def test_line_of_200000_characters(tmp_path: Path) -> None:
    """The entry buffer holds 80 characters: an unclosed quote then gives ERROR 20."""
    text = '10 PRINT "' + "A" * 200_000 + '"\n20 PRINT "OK"\n30 END\n'
    prog = write(tmp_path / "long.bas", text)
    started = time.monotonic()
    proc = cli("run", str(prog), "--outdir", str(tmp_path / "out"), cwd=tmp_path)
    assert time.monotonic() - started < 30
    no_traceback(proc)
    assert proc.returncode == 1
    assert "ERROR 20 IN LINE 10" in proc.stderr
    assert proc.stdout == "OK\n"


def test_long_digit_run_is_a_bad_line_number() -> None:
    result = hp9830.run("1" * 200_000 + "\n20 END\n")
    assert result.entry_errors == ["ERROR 4"]
    assert result.exit_code == 1


def test_unicode_digit_in_line_number() -> None:
    """Only the keyboard's digits make a line number; anything else is an entry error."""
    result = hp9830.run("1\u20750 PRINT 1\n20 END\n")  # superscript five
    assert result.entry_errors and result.entry_errors[0].startswith("ERROR ")


@pytest.mark.parametrize("constant", ["1E1000", "1234561E997"])
def test_constant_with_huge_exponent(constant: str) -> None:
    """1E100 already gives ERROR 11; so must constants far beyond the range."""
    result = hp9830.run(f"10 PRINT {constant}\n20 END\n")
    assert result.entry_errors == ["ERROR 11 IN LINE 10"]


def test_constant_with_huge_negative_exponent() -> None:
    result = hp9830.run("10 PRINT 1E-99999\n20 END\n")
    assert result.entry_errors == ["ERROR 11 IN LINE 10"]


@pytest.mark.parametrize("power", ["3^1E6", "1E50^300"])
def test_power_overflow_far_beyond_range(power: str) -> None:
    """3^1E5 already gives ERROR 100; a larger result must too."""
    result = hp9830.run(f"10 X={power}\n20 PRINT X\n30 END\n")
    assert result.error == "ERROR 100 IN LINE 10"


@pytest.mark.parametrize("power", ["0.5^1E6", "1E-50^300"])
def test_power_underflow_far_beyond_range(power: str) -> None:
    """0.5^400 gives ERROR 101; a result further below the range must too, not 0 silently."""
    result = hp9830.run(f"10 X={power}\n20 PRINT X\n30 END\n")
    assert result.error == "ERROR 101 IN LINE 10"


def test_format_field_too_narrow_for_its_decimals_fills_with_dollars() -> None:
    result = hp9830.run("10 FORMAT F6.99\n20 WRITE (15,10)1\n30 END\n")
    assert result.exit_code == 0 and result.printer == "$$$$$$\n"


@pytest.mark.parametrize("spec", ["F32767.2", "99999999X,F5.0", "32768F5.1", "E5.40000"])
def test_format_integers_too_large_are_error_4_at_entry(spec: str) -> None:
    # firmware probe tests/firmware/entry/ee_limits
    result = hp9830.run(f"10 FORMAT {spec}\n20 END\n")
    assert result.entry_errors == ["ERROR 4 IN LINE 10"]


@pytest.mark.parametrize("spec", ["300F5.1", "F999.2", "F1000.2", "999X", "F5.999"])
def test_format_integers_above_255_are_taken(spec: str) -> None:
    result = hp9830.run(f"10 FORMAT {spec}\n20 END\n")
    assert result.entry_errors == []


def test_redim_without_a_size_is_error_17_at_entry() -> None:
    result = hp9830.run("10 DIM A[4]\n20 REDIM A\n30 END\n")
    assert result.entry_errors == ["ERROR 17 IN LINE 20"]


def test_cont_with_a_bad_line_number() -> None:
    assert hp9830.run("10 STOP\n20 END\n", ["@CONT abc"]).exit_code == 2
    result = hp9830.run("10 STOP\n20 PRINT 2\n30 END\n", ["@TYPE CONT X", "@CONT"])
    assert "ERROR 4" in result.display and result.printer == " 2\n"


def test_recoverable_error_typed_at_the_keyboard_shows_the_value_and_is_not_carried_on() -> None:
    result = hp9830.run("10 STOP\n20 PRINT 1\n30 END\n", ["@TYPE 1/0", "@CONT"])
    assert "ERROR 103   9.99999E+99" in result.display
    assert result.error is None and result.printer == " 1\n"


@pytest.mark.parametrize("answer", ["nan", "Infinity", "\u0661", "PI", "E5", ",5"])
def test_input_answers_that_are_not_numbers_are_asked_for_again(answer: str) -> None:
    result = hp9830.run("10 INPUT X\n20 PRINT X\n30 END\n", [answer, "4"])
    assert result.exit_code == 0 and result.printer == " 4\n"
    assert result.display.count("?") == 2


@pytest.mark.parametrize("answer, code", [("1E", 11), ("1E100", 11), ("1.2.3", 12), ("--5", 13)])
def test_malformed_input_answers_show_the_error_and_ask_again(answer: str, code: int) -> None:
    result = hp9830.run("10 INPUT X\n20 PRINT X\n30 END\n", [answer, "4"])
    assert f"ERROR {code}  ?" in result.display and result.printer == " 4\n"


@pytest.mark.parametrize("answer, printed", [("3X", " 3"), ("1_000", " 1"), ("2+3*4", " 2"),
                                             (".", " 0"), ("1E-5 3", " 1.00000E-53")])
def test_input_reads_the_number_at_the_start_of_the_answer(answer: str, printed: str) -> None:
    assert hp9830.run("10 INPUT X\n20 PRINT X\n30 END\n", [answer]).printer == printed + "\n"


def test_val_reads_the_leading_number_only() -> None:
    program = '10 DIM A$[10]\n20 A$="542X"\n30 PRINT VAL(A$)\n40 A$="INF"\n50 PRINT VAL(A$)\n60 END\n'
    result = hp9830.run(program)       # a string without a number: ERROR 76 (firmware/scanning)
    assert result.printer.startswith(" 542\n") and result.error == "ERROR 76 IN LINE 50"


def test_axis_with_a_tic_below_the_12_digit_step_is_error_82() -> None:
    # the position does not move: the third tic repeats the second (the firmware's
    # plotter_firmware/rom_rules/tic_step)
    result = hp9830.run("10 SCALE 1E15,1.000000001E15,0,1\n20 XAXIS 0.5,500\n30 END\n", max_steps=100)
    assert result.error == "ERROR 82 IN LINE 20"


def test_power_overflow_in_range() -> None:
    assert hp9830.run("10 X=3^1E5\n20 END\n").error == "ERROR 100 IN LINE 10"
    assert hp9830.run("10 X=0.5^400\n20 END\n").error == "ERROR 101 IN LINE 10"


# ---- files, keyboard script, limits (command line) ------------------------------------
def test_missing_program_file(tmp_path: Path) -> None:
    proc = cli("run", "nosuch.bas", cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2
    assert "nosuch.bas" in proc.stderr
    assert not (tmp_path / "outputs").exists()


def test_missing_program_file_list(tmp_path: Path) -> None:
    proc = cli("list", "nosuch.bas", cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and "nosuch.bas" in proc.stderr


def test_missing_inputs_file(tmp_path: Path) -> None:
    prog = write(tmp_path / "p.bas", "10 PRINT 1\n20 END\n")
    proc = cli("run", str(prog), "--inputs", "none.inputs", cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and "none.inputs" in proc.stderr


def test_missing_input_answer(tmp_path: Path) -> None:
    prog = write(tmp_path / "p.bas", "10 INPUT A\n20 PRINT A\n30 END\n")
    proc = cli("run", str(prog), cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2
    assert "INPUT" in proc.stderr and "line 10" in proc.stderr


def test_missing_input_answer_names_the_input_line() -> None:
    result = hp9830.run("10 PRINT 1\n20 INPUT A\n30 INPUT B\n40 END\n", inputs=["3"])
    assert result.exit_code == 2
    assert "line 30" in (result.error or "")


def test_unknown_script_action(tmp_path: Path) -> None:
    prog = write(tmp_path / "p.bas", "10 PRINT 1\n20 END\n")
    script = write(tmp_path / "p.inputs", "@FROBNICATE\n")
    proc = cli("run", str(prog), "--inputs", str(script), cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and "@FROBNICATE" in proc.stderr


def test_unknown_script_key(tmp_path: Path) -> None:
    prog = write(tmp_path / "p.bas", "10 PRINT 1\n20 END\n")
    script = write(tmp_path / "p.inputs", "@KEY EXECUTE WIBBLE\n")
    proc = cli("run", str(prog), "--inputs", str(script), cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and "WIBBLE" in proc.stderr


def test_script_action_that_does_not_fit(tmp_path: Path) -> None:
    """INPUT waits for a value; a CONT key is a script error, not a crash."""
    prog = write(tmp_path / "p.bas", "10 INPUT A\n20 END\n")
    script = write(tmp_path / "p.inputs", "@CONT\n")
    proc = cli("run", str(prog), "--inputs", str(script), cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and "keyboard script" in proc.stderr


def test_bad_option_value(tmp_path: Path) -> None:
    prog = write(tmp_path / "p.bas", "10 END\n")
    proc = cli("run", str(prog), "--max-steps", "many", cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and "--max-steps" in proc.stderr


@pytest.mark.parametrize("option", [["--max-steps", "-5"], ["--timeout", "nan"],
                                    ["--timeout", "-1"]])
def test_nonsense_limit_is_a_usage_error(option: list[str], tmp_path: Path) -> None:
    prog = write(tmp_path / "p.bas", "10 PRINT 1\n20 END\n")
    proc = cli("run", str(prog), *option, cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and option[0] in proc.stderr


def test_runaway_loop_max_steps(tmp_path: Path) -> None:
    prog = write(tmp_path / "loop.bas", "10 X=0\n20 X=X+1\n30 GOTO 20\n40 END\n")
    proc = cli("run", str(prog), "--max-steps", "5000", cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 1
    assert "step limit" in proc.stderr and "5000" in proc.stderr


def test_runaway_loop_timeout(tmp_path: Path) -> None:
    prog = write(tmp_path / "loop.bas", "10 GOTO 10\n20 END\n")
    started = time.monotonic()
    proc = cli("run", str(prog), "--timeout", "0.3", cwd=tmp_path)
    assert time.monotonic() - started < 20
    no_traceback(proc)
    assert proc.returncode == 1
    assert "time limit" in proc.stderr


def test_runaway_recursion_api() -> None:
    result = hp9830.run("10 GOSUB 10\n20 END\n", max_steps=20_000)
    assert result.exit_code == 1 and result.error


# ---- output files are written whole ---------------------------------------------------
def stray_files(outdir: Path) -> list[str]:
    return sorted(p.name for p in outdir.iterdir() if p.name.startswith("."))


def test_no_temp_files_after_a_run(tmp_path: Path) -> None:
    prog = write(tmp_path / "plot.bas",
                 "10 SCALE 0,10,0,10\n20 PLOT 1,1\n30 PLOT 5,5\n40 PRINT 1\n50 END\n")
    out = tmp_path / "out"
    proc = cli("run", str(prog), "--outdir", str(out), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert {"printer.txt", "display.txt", "plot.json", "plot.png"} <= {p.name for p in out.iterdir()}
    assert stray_files(out) == []
    assert (out / "printer.txt").read_text() == " 1\n"


def test_no_temp_files_after_a_failing_run(tmp_path: Path) -> None:
    prog = write(tmp_path / "bad.bas", '10 PRINT "A"\n20 X=SQR(-1)\n30 END\n')
    out = tmp_path / "out"
    proc = cli("run", str(prog), "--outdir", str(out), cwd=tmp_path)
    assert proc.returncode == 1
    assert stray_files(out) == []
    assert (out / "printer.txt").read_text() == "A\n"
    assert "ERROR 52 IN LINE 20" in (out / "display.txt").read_text()


def test_unwritable_output_leaves_no_temp_file(tmp_path: Path) -> None:
    """printer.txt cannot be replaced (it is a folder): exit 2, message, no temp file."""
    prog = write(tmp_path / "p.bas", "10 PRINT 1\n20 END\n")
    out = tmp_path / "out"
    (out / "printer.txt").mkdir(parents=True)
    proc = cli("run", str(prog), "--outdir", str(out), cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2 and "cannot write" in proc.stderr
    assert stray_files(out) == []


def test_outdir_is_a_file(tmp_path: Path) -> None:
    prog = write(tmp_path / "p.bas", "10 PRINT 1\n20 END\n")
    write(tmp_path / "out", "not a folder")
    proc = cli("run", str(prog), "--outdir", str(tmp_path / "out"), cwd=tmp_path)
    no_traceback(proc)
    assert proc.returncode == 2

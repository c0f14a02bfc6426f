"""The ``hp9830 run`` and ``hp9830 list`` command line.

``--help`` names every option; ``list`` prints the listing the machine's LIST gives
(checked against the oracle's ``list_listing``); ``run`` writes the printer to stdout
and to ``runs/<program>/`` by default, and the final display, notices and errors
to stderr.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ORACLE = Path(__file__).with_name("oracle")
_EXE = shutil.which("hp9830")
_CLI = [_EXE] if _EXE else [sys.executable, "-c",
                            "import sys; from hp9830.cli import main; sys.exit(main())"]

RUN_OPTIONS = ["--inputs", "--outdir", "--auto-cont", "--max-steps", "--timeout"]


def cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([*_CLI, *args], cwd=cwd, capture_output=True, text=True, timeout=60)


def oracle_listing(name: str) -> str:
    """The lines between the blank lines LIST prints around the program."""
    printed = (ORACLE / f"{name}.printer.txt").read_text(encoding="utf-8").split("\n")
    start = printed.index("") + 1
    end = printed.index("", start)
    return "".join(line + "\n" for line in printed[start:end])


def test_top_level_help_gives_every_command_one_line(tmp_path: Path) -> None:
    from hp9830.cli import SUBCOMMANDS
    proc = cli("--help", cwd=tmp_path)
    assert proc.returncode == 0
    lines = proc.stdout.splitlines()
    for name in SUBCOMMANDS:
        mine = [ln for ln in lines if ln.split()[:1] == [name]]
        assert len(mine) == 1, name
        assert len(mine[0].split()) > 3, mine[0]          # the command and what it does


def test_no_command_is_a_usage_error(tmp_path: Path) -> None:
    proc = cli(cwd=tmp_path)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr


def test_unknown_command(tmp_path: Path) -> None:
    proc = cli("frobnicate", cwd=tmp_path)
    assert proc.returncode == 2 and "frobnicate" in proc.stderr


def test_run_help_documents_every_option(tmp_path: Path) -> None:
    proc = cli("run", "--help", cwd=tmp_path)
    assert proc.returncode == 0
    for option in RUN_OPTIONS:
        assert option in proc.stdout, option
    assert "runs/<program>" in proc.stdout and "never outputs/" in proc.stdout
    for code in ("0", "1", "2", "3", "130"):
        assert code in proc.stdout


def test_list_help(tmp_path: Path) -> None:
    proc = cli("list", "--help", cwd=tmp_path)
    assert proc.returncode == 0 and "program" in proc.stdout


@pytest.mark.parametrize("name", ["list_listing"])
def test_list_prints_the_normalised_listing(name: str, tmp_path: Path) -> None:
    proc = cli("list", str(ORACLE / f"{name}.bas"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == oracle_listing(name)
    assert not (tmp_path / "outputs").exists()


def test_list_orders_lines_and_reports_rejected_ones(tmp_path: Path) -> None:
    prog = tmp_path / "p.bas"
    prog.write_text('30 END\n10 print "a"\n20 X=(1\n', encoding="utf-8")
    proc = cli("list", str(prog), cwd=tmp_path)
    assert proc.returncode == 1
    assert proc.stdout == '10 PRINT "a"\n30 END \n'
    assert "ERROR 16 IN LINE 20" in proc.stderr


def test_default_outdir_is_runs_program(tmp_path: Path) -> None:
    prog = tmp_path / "hello.bas"
    prog.write_text('10 PRINT "HELLO"\n20 DISP "BYE"\n30 END\n', encoding="utf-8")
    proc = cli("run", "hello.bas", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "runs" / "hello"
    assert (out / "printer.txt").read_text(encoding="utf-8") == "HELLO\n"
    assert "BYE" in (out / "display.txt").read_text(encoding="utf-8").splitlines()
    assert (out / "entry_errors.txt").read_text(encoding="utf-8") == ""
    assert sorted(p.name for p in (tmp_path / "runs").iterdir()) == ["hello"]
    assert not (tmp_path / "outputs").exists()


def test_outdir_option(tmp_path: Path) -> None:
    prog = tmp_path / "hello.bas"
    prog.write_text('10 PRINT "HELLO"\n20 END\n', encoding="utf-8")
    proc = cli("run", str(prog), "--outdir", "elsewhere/run1", cwd=tmp_path)
    assert proc.returncode == 0
    assert (tmp_path / "elsewhere" / "run1" / "printer.txt").read_text() == "HELLO\n"
    assert not (tmp_path / "outputs").exists()


def test_stdout_is_the_printer_stderr_the_display(tmp_path: Path) -> None:
    prog = tmp_path / "p.bas"
    prog.write_text('10 PRINT "ONE";2\n20 DISP "SHOWN"\n30 X=SQR(-1)\n40 END\n', encoding="utf-8")
    proc = cli("run", str(prog), cwd=tmp_path)
    assert proc.returncode == 1
    assert proc.stdout == "ONE 2\n"
    assert "ERROR 52 IN LINE 30" in proc.stderr
    assert "SHOWN" not in proc.stdout


def test_entry_errors_go_to_stderr_and_file(tmp_path: Path) -> None:
    prog = tmp_path / "p.bas"
    prog.write_text('10 PRINT "A"\n20 PRINT "B\n30 END\n', encoding="utf-8")
    proc = cli("run", str(prog), cwd=tmp_path)
    assert proc.returncode == 1
    assert proc.stdout == "A\n"
    assert "ERROR 20 IN LINE 20" in proc.stderr
    saved = (tmp_path / "runs" / "p" / "entry_errors.txt").read_text(encoding="utf-8")
    assert "ERROR 20 IN LINE 20" in saved


def test_inputs_answer_input_and_cont(tmp_path: Path) -> None:
    prog = tmp_path / "p.bas"
    prog.write_text("10 INPUT A,B\n20 PRINT A+B\n30 STOP\n40 PRINT A*B\n50 END\n", encoding="utf-8")
    script = tmp_path / "p.inputs"
    script.write_text("3,4\n@CONT\n", encoding="utf-8")
    proc = cli("run", str(prog), "--inputs", str(script), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == " 7\n 12\n"


def test_stop_without_cont_is_a_notice(tmp_path: Path) -> None:
    proc = cli("run", str(ORACLE / "stop_cont.bas"), "--outdir", "o", cwd=tmp_path)
    assert proc.returncode == 0
    assert proc.stdout == "ONE\n"
    assert "STOP" in proc.stderr and "20" in proc.stderr


def test_auto_cont_matches_the_oracle(tmp_path: Path) -> None:
    """--auto-cont presses CONT at each STOP, as stop_cont.inputs does."""
    proc = cli("run", str(ORACLE / "stop_cont.bas"), "--auto-cont", "--outdir", "o", cwd=tmp_path)
    assert proc.returncode == 0
    assert proc.stdout == (ORACLE / "stop_cont.printer.txt").read_text(encoding="utf-8")


def test_oracle_case_through_the_command(tmp_path: Path) -> None:
    name = "err_div_zero"
    proc = cli("run", str(ORACLE / f"{name}.bas"), "--inputs", str(ORACLE / f"{name}.inputs"),
               cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == (ORACLE / f"{name}.printer.txt").read_text(encoding="utf-8")
    saved = (tmp_path / "runs" / name / "printer.txt").read_text(encoding="utf-8")
    assert saved == proc.stdout

"""The command line at its edges, each driven as a user would: the real ``hp9830`` in a
subprocess, started in a scratch folder.

Ctrl-C (SIGINT) stops a run like the STOP key; --timeout and --max-steps hold inside long
statements; byte-order marks, binary and empty files; a closed output pipe; option values
out of range; the default output folder never being the committed archive; the top-level
help and the README's exit codes and examples.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "hp9830.cli"]
MAT_INV_LOOP = ("10 DIM A[30,30],B[30,30]\n20 FOR I=1 TO 30\n30 FOR J=1 TO 30\n"
                "40 A[I,J]=RND(1)\n50 NEXT J\n60 NEXT I\n70 MAT B=INV(A)\n80 GOTO 70\n90 END\n")


def hp9830(*args: str, cwd: Path, timeout: float = 120, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, **kw)


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process so far (Linux /proc)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def interrupt_when_busy(args: list[str], cwd: Path, cpu: float = 2.0):
    """Start ``hp9830 ARGS``, send SIGINT once it has used ``cpu`` s of CPU (past its
    start-up, inside the program); (exit code, stdout, stderr, seconds after SIGINT)."""
    proc = subprocess.Popen([*CLI, *args], cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while cpu_seconds(proc.pid) < cpu and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    sent = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    return proc.returncode, out, err, time.monotonic() - sent


needs_proc = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")


# ---- Ctrl-C --------------------------------------------------------------------------------
@needs_proc
def test_ctrl_c_stops_like_the_stop_key_and_keeps_the_outputs(tmp_path: Path) -> None:
    (tmp_path / "loop.bas").write_text('10 PRINT "BEFORE"\n20 DISP "SHOWN"\n25 X=0\n'
                                       "30 X=X+1\n40 GOTO 30\n50 END\n", encoding="utf-8")
    code, out, err, _ = interrupt_when_busy(["run", "loop.bas", "--max-steps", "999999999",
                                             "--outdir", "o"], tmp_path)
    assert code == 130
    assert "Traceback" not in err and "KeyboardInterrupt" not in err
    assert re.search(r"Ctrl-C.* in line (30|40)\b", err), err
    assert out == "BEFORE\n"
    assert (tmp_path / "o" / "printer.txt").read_text(encoding="utf-8") == "BEFORE\n"
    assert "SHOWN" in (tmp_path / "o" / "display.txt").read_text(encoding="utf-8")


@needs_proc
def test_ctrl_c_inside_a_long_statement(tmp_path: Path) -> None:
    (tmp_path / "inv.bas").write_text(MAT_INV_LOOP, encoding="utf-8")
    code, _, err, after = interrupt_when_busy(["run", "inv.bas", "--max-steps", "999999999",
                                               "--outdir", "o"], tmp_path, cpu=3.0)
    assert code == 130 and "Traceback" not in err
    assert re.search(r"in line (70|80)\b", err), err
    assert after < 10
    assert (tmp_path / "o" / "printer.txt").exists()


# ---- limits inside long statements ---------------------------------------------------------
def test_timeout_holds_inside_long_statements(tmp_path: Path) -> None:
    (tmp_path / "inv.bas").write_text(MAT_INV_LOOP, encoding="utf-8")
    (tmp_path / "end.bas").write_text("10 END\n", encoding="utf-8")
    start = time.monotonic()
    assert hp9830("run", "end.bas", "--outdir", "e", cwd=tmp_path).returncode == 0
    startup = time.monotonic() - start
    start = time.monotonic()
    proc = hp9830("run", "inv.bas", "--timeout", "1", "--outdir", "o", cwd=tmp_path)
    took = time.monotonic() - start
    assert proc.returncode == 1 and "time limit of 1.0 s" in proc.stderr
    # one MAT INV of 30 x 30 takes a good part of a second: checking the clock every
    # 1,024 statements ran for minutes here
    assert took < startup + 1 + 3, (took, startup)
    assert (tmp_path / "o" / "display.txt").exists()


def test_max_steps_counts_a_long_statement_as_one(tmp_path: Path) -> None:
    (tmp_path / "inv.bas").write_text(MAT_INV_LOOP, encoding="utf-8")
    proc = hp9830("run", "inv.bas", "--max-steps", "1880", "--outdir", "o", cwd=tmp_path)
    assert proc.returncode == 1
    assert "step limit of 1880 statements reached in line" in proc.stderr


# ---- input files -------------------------------------------------------------------------------
def test_byte_order_mark_is_ignored(tmp_path: Path) -> None:
    (tmp_path / "bom.bas").write_bytes(b'\xef\xbb\xbf10 INPUT A\r\n20 PRINT "A=";A\r\n30 END\r\n')
    (tmp_path / "bom.txt").write_bytes(b"\xef\xbb\xbf7\n")
    proc = hp9830("run", "bom.bas", "--inputs", "bom.txt", "--outdir", "o", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == "A= 7\n"
    assert "ERROR" not in proc.stderr


def test_binary_file_is_refused(tmp_path: Path) -> None:
    (tmp_path / "pic.bas").write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR" + bytes(range(256)))
    proc = hp9830("run", "pic.bas", cwd=tmp_path)
    assert proc.returncode == 2
    assert "binary file" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "runs").exists()
    (tmp_path / "ok.bas").write_text("10 END\n", encoding="utf-8")
    proc = hp9830("run", "ok.bas", "--inputs", "pic.bas", cwd=tmp_path)
    assert proc.returncode == 2 and "binary file" in proc.stderr
    proc = hp9830("basmat", "pic.bas", cwd=tmp_path)
    assert proc.returncode == 2 and "binary file" in proc.stderr


@pytest.mark.parametrize("text", ["", "\n\n   \n"])
def test_empty_program_is_reported(tmp_path: Path, text: str) -> None:
    (tmp_path / "empty.bas").write_text(text, encoding="utf-8")
    for command in ("run", "list"):
        proc = hp9830(command, "empty.bas", cwd=tmp_path)
        assert proc.returncode == 2
        assert "empty" in proc.stderr and "no program line" in proc.stderr


def test_closed_output_pipe_is_quiet(tmp_path: Path) -> None:
    """``hp9830 basmat FILE --data | head``: the reader has gone before the output comes."""
    proc = subprocess.Popen([*CLI, "basmat", str(ROOT / "programs" / "basmat" / "f89.txt"),
                             "--data"], cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    proc.wait(timeout=60)
    assert "Traceback" not in err and "BrokenPipeError" not in err
    assert proc.returncode == 141


def test_closed_pipe_in_a_shell_pipeline(tmp_path: Path) -> None:
    done = subprocess.run(" ".join([*CLI, "basmat", str(ROOT / "programs/basmat/f89.txt"),
                                    "--data", "|", "head", "-1"]),
                          shell=True, cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert done.stdout.startswith("30 DATA ") and done.stdout.count("\n") == 1
    assert "Traceback" not in done.stderr


@pytest.mark.parametrize("args, option", [
    (["basmat", "programs/basmat/f89.txt", "--data", "--data-step", "0"], "--data-step"),
    (["basmat", "programs/basmat/f89.txt", "--data", "--data-start", "-5"], "--data-start"),
    (["basmat", "programs/basmat/f89.txt", "--root-tol", "-1"], "--root-tol"),
    (["rtresp", "programs/rtresp/f89_step.txt", "--root-tol", "-1"], "--root-tol"),
    (["rtresp", "programs/rtresp/f89_step.txt", "--root-tol", "nan"], "--root-tol"),
])
def test_option_values_out_of_range_are_refused(args: list[str], option: str) -> None:
    proc = hp9830(*args, cwd=ROOT)
    assert proc.returncode == 2
    assert option in proc.stderr and "Traceback" not in proc.stderr
    assert proc.stdout == ""


# ---- where outputs go ------------------------------------------------------------------------
def test_default_folder_leaves_an_archive_alone(tmp_path: Path) -> None:
    """In a checkout, ``hp9830 run programs/X.bas`` must not touch outputs/X/."""
    (tmp_path / "programs").mkdir()
    (tmp_path / "programs" / "X.bas").write_text('10 PRINT "NEW"\n20 END\n', encoding="utf-8")
    archived = tmp_path / "outputs" / "X"
    archived.mkdir(parents=True)
    (archived / "printer.txt").write_text("ARCHIVED\n", encoding="utf-8")
    proc = hp9830("run", "programs/X.bas", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (archived / "printer.txt").read_text(encoding="utf-8") == "ARCHIVED\n"
    assert sorted(p.name for p in archived.iterdir()) == ["printer.txt"]
    assert (tmp_path / "runs" / "X" / "printer.txt").read_text(encoding="utf-8") == "NEW\n"
    help_text = hp9830("run", "--help", cwd=tmp_path).stdout
    assert "runs/<program>/" in help_text and "outputs/" in help_text


def test_csmp_plots_do_not_go_into_the_archive(tmp_path: Path) -> None:
    proc = hp9830("csmp", str(ROOT / "programs" / "ORBITER.csmp"), "--fintim", "1", "--quiet",
                  cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "runs" / "orbiter" / "short_period.png").exists()
    assert not (tmp_path / "outputs").exists()
    assert "runs/<deck>/" in hp9830("csmp", "--help", cwd=tmp_path).stdout


# ---- help, README -------------------------------------------------------------------------------
def test_help_lists_every_command_on_one_line(tmp_path: Path) -> None:
    from hp9830.cli import SUBCOMMANDS
    proc = hp9830("--help", cwd=tmp_path)
    assert proc.returncode == 0
    rows = [ln.split(None, 1) for ln in proc.stdout.splitlines() if ln.startswith("  ")]
    assert [r[0] for r in rows] == list(SUBCOMMANDS)
    assert all(len(r) == 2 and len(r[1]) > 20 for r in rows)
    for name in SUBCOMMANDS:
        sub = hp9830(name, "--help", cwd=tmp_path)
        assert sub.returncode == 0 and "usage" in sub.stdout.lower(), name


def test_readme_documents_exit_codes_and_an_example_per_command() -> None:
    from hp9830.cli import SUBCOMMANDS
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Exit codes"):]
    section = section[:section.index("\n## ", 4)]
    for code, word in (("0", "done"), ("1", "errors"), ("2", "usage"), ("3", "internal"),
                       ("130", "Ctrl-C")):
        assert re.search(rf"^\| {code} \|.*{word}", section, re.M), code
    blocks = "\n".join(re.findall(r"```[a-z]*\n(.*?)```", readme, re.S))
    for name in SUBCOMMANDS:
        assert re.search(rf"^hp9830 {name} \S", blocks, re.M), f"no example of hp9830 {name}"


def test_internal_errors_are_one_line_exit_3(tmp_path: Path) -> None:
    """A defect is reported, not shown as a traceback (forced here with a bad module)."""
    code = ("import sys, hp9830.cli as c; c.SUBCOMMANDS['boom'] = 'hp9830.boom_test'; "
            "import types; m = types.ModuleType('hp9830.boom_test'); "
            "m.main = lambda argv: 1 / 0; sys.modules['hp9830.boom_test'] = m; "
            "sys.exit(c.main(['boom']))")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 3
    assert "internal error" in done.stderr and "Traceback" not in done.stderr


def test_the_suite_collects_from_another_folder(tmp_path: Path) -> None:
    """No test module reads a path relative to the working directory when imported."""
    done = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q",
                           "-p", "no:cacheprovider", str(ROOT / "tests")], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert "error" not in done.stdout.splitlines()[-1].lower()

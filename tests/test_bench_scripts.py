"""The benchmark scripts still run (a smoke test with a tiny workload; no timing is asserted)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[1] / "bench"


def test_interpreter_benchmark_runs_and_agrees_with_the_arithmetic_unit(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, str(BENCH / "bench_interpreter.py"), "--passes", "300"],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    first = done.stdout.splitlines()[0]
    interpreter, python = first.split("X=")[1:3]
    assert interpreter.split()[0] == python.split()[0]
    assert "ratio" in done.stdout


def test_bode_benchmark_runs(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, str(BENCH / "bench_bode.py"), "--passes", "300"],
                          capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "ratio" in done.stdout and "BODE" in done.stdout


def test_csmp_benchmark_help_runs_nothing(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, str(BENCH / "bench_csmp.py"), "--help"],
                          capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "--methods" in done.stdout and "orbiter 180 s run" not in done.stdout


def test_csmp_benchmark_one_method_from_another_folder(tmp_path: Path) -> None:
    """One LSODA run, started outside the repository (the deck is found from the script)."""
    done = subprocess.run([sys.executable, str(BENCH / "bench_csmp.py"), "--methods", "LSODA",
                           "--repeat", "1"], capture_output=True, text=True, timeout=120,
                          cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("orbiter 180 s run") and len(lines) == 2
    assert lines[1].split()[0] == "LSODA" and "ratio to target" in lines[1]

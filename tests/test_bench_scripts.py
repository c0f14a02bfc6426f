"""The benchmark scripts still run (a smoke test with a tiny workload; no timing is asserted)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[1] / "bench"


def test_interpreter_benchmark_runs_and_agrees_with_the_arithmetic_unit() -> None:
    done = subprocess.run([sys.executable, str(BENCH / "bench_interpreter.py"), "--passes", "300"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    first = done.stdout.splitlines()[0]
    interpreter, python = first.split("X=")[1:3]
    assert interpreter.split()[0] == python.split()[0]
    assert "ratio" in done.stdout


def test_bode_benchmark_runs() -> None:
    done = subprocess.run([sys.executable, str(BENCH / "bench_bode.py"), "--passes", "300"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "ratio" in done.stdout and "BODE" in done.stdout


def test_csmp_benchmark_runs() -> None:
    """The 180 s orbiter run with every method (the script ignores its arguments)."""
    done = subprocess.run([sys.executable, str(BENCH / "bench_csmp.py"), "--help"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr

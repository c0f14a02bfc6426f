"""Interpreter speed: a 200 000-pass loop against the same loop in Python, and cold start.

1. ``10 X=0 / 20 FOR I=1 TO 200000 / 30 X=X+SQR(I)*0.5 / 40 NEXT I / 50 PRINT X`` run
   by ``hp9830.run`` (start-up subtracted, CPU time), against the same computation as a
   plain Python ``decimal`` loop with a 12-digit context set once.  The interpreter's
   result must equal the machine's arithmetic unit (``hp9830.numbers``) driven directly.
   Target: interpreter <= 3 x the plain loop.  Each loop runs ``--repeat`` times (3),
   interleaved, and the best time of each is compared.
2. ``hp9830 run`` of a 3-line program in a fresh process, best of 5.  Target <= 0.5 s.

Run: ``python bench/bench_interpreter.py [--passes N] [--repeat K] [--profile]``; ``--profile``
adds the interpreter's top cProfile costs.
"""
from __future__ import annotations

import argparse
import compileall
import cProfile
import decimal
import io
import pstats
import shutil
import subprocess
import sys
import tempfile
import time
from decimal import Decimal
from pathlib import Path

import hp9830
from hp9830.machine.formatting import format_number
from hp9830.numbers import Arithmetic

RATIO_TARGET = 3.0
COLD_TARGET = 0.5


def loop_program(passes: int) -> str:
    return (f"10 X=0\n20 FOR I=1 TO {passes}\n30 X=X+SQR(I)*0.5\n40 NEXT I\n"
            "50 PRINT X\n60 END\n")


def interpreter_loop(passes: int) -> tuple[float, str]:
    """CPU seconds of the loop inside one ``hp9830.run`` (entry, compile and the machine's
    start-up subtracted: a one-pass run is timed too), and what it printed."""
    def timed(n: int) -> tuple[float, object]:
        start = time.process_time()
        result = hp9830.run(loop_program(n), max_steps=10 * n + 100)
        return time.process_time() - start, result
    timed(1)                                  # imports and the parser, once
    overhead, _ = timed(1)
    seconds, result = timed(passes)
    if result.error:
        raise SystemExit(f"the loop program failed: {result.error}")
    return max(seconds - overhead, 1e-9), result.printer.strip()


def python_loop(passes: int) -> float:
    """CPU seconds for the same loop in plain Python ``decimal``, a 12-digit context set once."""
    with decimal.localcontext() as ctx:
        ctx.prec = 12
        start = time.process_time()
        x = Decimal(0)
        half = Decimal("0.5")
        for i in range(1, passes + 1):
            x = x + Decimal(i).sqrt() * half
        return time.process_time() - start


def machine_loop(passes: int) -> str:
    """The loop's result from the arithmetic unit driven directly (no interpreter)."""
    unit = Arithmetic()
    x = Decimal(0)
    half = Decimal("0.5")
    for i in range(1, passes + 1):
        x = unit.add(x, unit.mul(unit.sqr(Decimal(i)), half))
    return format_number(x).strip()


def command() -> list[str]:
    exe = shutil.which("hp9830")
    if exe:
        return [exe]
    return [sys.executable, "-c", "import sys; from hp9830.cli import main; sys.exit(main())"]


def cold_start(tries: int = 5) -> float:
    """Best wall-clock seconds of ``hp9830 run`` on a 3-line program in a new process
    (the package's bytecode written first, as an installed package has it: with
    PYTHONDONTWRITEBYTECODE set, every start would otherwise compile every module)."""
    compileall.compile_dir(str(Path(hp9830.__file__).parent), quiet=1)
    best = float("inf")
    with tempfile.TemporaryDirectory() as tmp:
        prog = Path(tmp) / "three.bas"
        prog.write_text('10 X=2\n20 PRINT "X=";X*3\n30 END\n', encoding="utf-8")
        for _ in range(tries):
            start = time.perf_counter()
            proc = subprocess.run([*command(), "run", str(prog), "--outdir", str(Path(tmp) / "out")],
                                  capture_output=True, text=True)
            best = min(best, time.perf_counter() - start)
            if proc.returncode != 0:
                raise SystemExit(f"hp9830 run failed: {proc.stderr.strip()}")
    return best


def profile(passes: int, top: int = 15) -> str:
    profiler = cProfile.Profile()
    profiler.enable()
    hp9830.run(loop_program(passes), max_steps=10 * passes + 100)
    profiler.disable()
    out = io.StringIO()
    pstats.Stats(profiler, stream=out).sort_stats("tottime").print_stats(top)
    return out.getvalue()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--passes", type=int, default=200_000, help="loop passes (200000)")
    parser.add_argument("--profile", action="store_true", help="print the top cProfile costs")
    parser.add_argument("--repeat", type=int, default=3,
                        help="interleaved runs of each loop; the best of each is compared (3)")
    args = parser.parse_args(argv)

    # interleaved, the best of each: a busy machine slows some runs, never speeds one up
    basic_s = python_s = float("inf")
    for _ in range(max(1, args.repeat)):
        seconds, basic_out = interpreter_loop(args.passes)
        basic_s = min(basic_s, seconds)
        python_s = min(python_s, python_loop(args.passes))
    unit_out = machine_loop(args.passes)
    ratio = basic_s / python_s
    print(f"loop of {args.passes} passes: X={basic_out} (interpreter), X={unit_out} (unit)")
    if basic_out != unit_out:
        print("  the two results differ: the interpreter does not use the arithmetic unit")
    print(f"  interpreter {basic_s:8.3f} s   ({basic_s / args.passes * 1e6:6.2f} us per pass)")
    print(f"  Python      {python_s:8.3f} s   ({python_s / args.passes * 1e6:6.2f} us per pass)")
    print(f"  ratio       {ratio:8.2f} x   target <= {RATIO_TARGET:g} x: "
          f"{'met' if ratio <= RATIO_TARGET else 'NOT met'}")
    cold = cold_start()
    print(f"cold start of 'hp9830 run' (3 lines, best of 5): {cold:.3f} s   target <= "
          f"{COLD_TARGET:g} s: {'met' if cold <= COLD_TARGET else 'NOT met'}")
    if args.profile:
        print(profile(args.passes))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # output piped into head and the like
        sys.exit(0)

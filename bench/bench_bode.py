"""BODE's whole run against the plain decimal loop, CPU time measured in the same run.

``hp9830 run programs/BODE.bas --inputs programs/answers/BODE.txt`` (all four diagrams,
their PNG and SVG files written) in a fresh process, its CPU time read from the child's
resource usage, against 200 000 passes of ``x = x + Decimal(i).sqrt() * half`` in plain
Python ``decimal`` with a 12-digit context (the loop of ``bench_interpreter.py``).
Target: BODE <= 1.5 x the loop.  Each runs ``--repeat`` times (3), interleaved, and the
best time of each is compared.

Run: ``python bench/bench_bode.py [--passes N] [--repeat K]``.
"""
from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

from bench_interpreter import command, python_loop

ROOT = Path(__file__).resolve().parents[1]
RATIO_TARGET = 1.5


def bode_cpu_seconds() -> float:
    """CPU seconds (user + system) of one BODE run in a new process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with tempfile.TemporaryDirectory() as out:
        done = subprocess.run([*command(), "run", str(ROOT / "programs" / "BODE.bas"),
                               "--inputs", str(ROOT / "programs" / "answers" / "BODE.txt"),
                               "--outdir", out], capture_output=True, text=True)
        if not (Path(out) / "plot-4.png").exists():
            raise SystemExit(f"BODE did not draw its four diagrams: {done.stderr.strip()}")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--passes", type=int, default=200_000, help="plain loop passes (200000)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="interleaved runs of each; the best of each is compared (3)")
    args = parser.parse_args(argv)
    # interleaved, the best of each: a busy machine slows some runs, never speeds one up
    loop = bode = float("inf")
    for _ in range(max(1, args.repeat)):
        loop = min(loop, python_loop(args.passes))
        bode = min(bode, bode_cpu_seconds())
    ratio = bode / loop
    print(f"BODE (four diagrams, PNGs written) {bode:8.3f} s CPU")
    print(f"plain loop of {args.passes} passes  {loop:8.3f} s CPU")
    print(f"ratio {ratio:8.2f} x   target <= {RATIO_TARGET:g} x: {'met' if ratio <= RATIO_TARGET else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).parent))
    try:
        sys.exit(main())
    except BrokenPipeError:
        sys.exit(0)

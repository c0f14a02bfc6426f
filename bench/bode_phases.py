"""Where BODE's run spends its CPU time: imports, typing the program in, the run, the files.

Each phase is timed in this process (CPU time), in the order ``hp9830 run`` goes through
them: importing the package (the parser, the machine, its ROMs and devices), typing the
229 lines (the entry checks and the parse), pressing RUN with the answers of
``programs/answers/BODE.txt`` (preparing the program, then the run itself), and writing
plot.json and the four PNG and SVG sheets.  It shows which phase a change to the
interpreter's speed should look at; ``bench_bode.py`` gives the ratio against the plain
loop.

Run: ``python bench/bode_phases.py``.
"""
from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    marks = [("start", time.process_time())]
    from hp9830 import runner  # noqa: F401  (the statements of every ROM are registered)
    from hp9830.devices.cassette import CassetteDrive, TapeImage
    from hp9830.devices.keyboard import Keyboard
    from hp9830.language.parser import Program
    from hp9830.machine.runtime import Machine
    marks.append(("imports", time.process_time()))
    source = (ROOT / "programs" / "BODE.bas").read_text()
    answers = (ROOT / "programs" / "answers" / "BODE.txt").read_text().splitlines()
    machine = Machine(Program(), Keyboard.from_lines(answers))
    machine.cassette = CassetteDrive(TapeImage())
    for line in source.splitlines():
        machine.type_line(line)
    marks.append(("typing the program in", time.process_time()))
    machine.run()                   # RUN prepares the program, then runs it
    marks.append(("RUN (answers typed)", time.process_time()))
    with tempfile.TemporaryDirectory() as out:
        machine.plotter.write(Path(out))
    marks.append(("plot.json, PNG and SVG", time.process_time()))
    total = marks[-1][1] - marks[0][1]
    for (_, before), (name, after) in zip(marks, marks[1:]):
        print(f"{name:26s} {after - before:7.3f} s  {100 * (after - before) / total:5.1f} %")
    print(f"{'total':26s} {total:7.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""A person at ``hp9830 console``: a pseudo-terminal (pexpect) and the screen it shows (pyte).

``Terminal.type(text)`` presses keys; ``Terminal.wait_for(test)`` reads what the console
sends until the screen passes the test (or fails with the screen in the message).  The
waits are generous so a loaded CI machine does not make them flaky; a passing run takes
a few seconds.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path
from typing import Callable

import pexpect
import pyte

ROWS, COLS = 32, 100
WAIT = 60.0          # seconds a screen may take to appear on a loaded machine


class Terminal:
    def __init__(self, *args: str, cwd: Path) -> None:
        env = dict(os.environ, TERM="xterm-256color", LC_ALL="C.UTF-8", LANG="C.UTF-8")
        for name in ("KITTY_WINDOW_ID", "TERM_PROGRAM", "ITERM_SESSION_ID"):
            env.pop(name, None)
        self.screen = pyte.Screen(COLS, ROWS)
        self.stream = pyte.ByteStream(self.screen)
        self.raw = b""
        self.child = pexpect.spawn(sys.executable, ["-m", "hp9830.cli", *args], cwd=str(cwd),
                                   env=env, dimensions=(ROWS, COLS), timeout=WAIT)

    # -- keys ------------------------------------------------------------------------------
    def type(self, text: str) -> None:
        self.child.send(text)

    def enter(self, line: str) -> None:
        self.child.send(line + "\r")

    def ctrl(self, letter: str) -> None:
        self.child.sendcontrol(letter)

    # -- the screen --------------------------------------------------------------------------
    def pump(self, seconds: float = 0.05) -> bool:
        """Read what arrived; False once the console has ended."""
        try:
            data = self.child.read_nonblocking(65536, timeout=seconds)
        except pexpect.TIMEOUT:
            return True
        except pexpect.EOF:
            return False
        self.raw += data
        self.stream.feed(data)
        return True

    def lines(self) -> list[str]:
        return [line.rstrip() for line in self.screen.display]

    def text(self) -> str:
        return "\n".join(self.lines())

    def display(self) -> str:
        """The 32 cells between the brackets of the display line."""
        for line in self.lines():
            if line.startswith(" [") and line.endswith("]") and len(line) == 35:
                return line[2:-1]
        return ""

    def status(self) -> str:
        lines = self.lines()
        for i, line in enumerate(lines):
            if line.startswith(" [") and i + 1 < len(lines):
                return lines[i + 1].strip()
        return ""

    def paper(self) -> list[str]:
        """The printer pane's lines without their blanks, blank top margin left out."""
        inside = [l[1:-1].strip() for l in self.lines() if l.startswith("│") and l.endswith("│")]
        while inside and not inside[0]:
            inside.pop(0)
        return inside

    def wait_for(self, test: Callable[["Terminal"], bool], what: str, timeout: float = WAIT) -> None:
        deadline = time.monotonic() + timeout
        while True:
            if test(self):
                return
            if time.monotonic() > deadline or not self.pump(0.1):
                if test(self):
                    return
                raise AssertionError(f"the console never showed {what}; the screen:\n{self.text()}")

    def wait_ready(self) -> None:
        self.wait_for(lambda t: t.status().startswith("ready"), "the keyboard wait (ready)")

    def wait_end(self, timeout: float = WAIT) -> int:
        deadline = time.monotonic() + timeout
        while self.pump(0.1):
            if time.monotonic() > deadline:
                self.child.terminate(force=True)
                raise AssertionError(f"the console did not end; the screen:\n{self.text()}")
        self.child.close()
        return self.child.exitstatus if self.child.exitstatus is not None else -1

    def close(self) -> None:
        if self.child.isalive():
            self.child.terminate(force=True)

"""The keyboard of a live session: a person's keys, handed to the machine as it asks.

The machine thread calls ``next(waiting)`` as it does on a scripted keyboard and blocks
until the terminal presses something.  Every action handed out is recorded in the
keyboard-script language, so the session replays with ``hp9830 run --at-keyboard``;
STOP while a program runs is recorded with the statement count it took effect at
(``@STOP n``), which is what makes the replay stop at the same place.
"""
from __future__ import annotations

import queue
import threading

from ..devices.keyboard import Action, Keyboard, script_line

STOP = Action("keys", keys=("STOP",))


class LiveKeyboard(Keyboard):
    """Actions pressed by the terminal; what the machine waits for is ``waiting``."""

    def __init__(self) -> None:
        super().__init__()
        self._queue: queue.Queue[Action | None] = queue.Queue()
        self._lock = threading.Lock()
        self._idle = threading.Condition(self._lock)
        self._stop = threading.Event()      # STOP pressed, not yet seen (it also ends a WAIT)
        self._closed = False
        #: "halt", "input", "letter" while the machine waits for the keyboard, else None
        self.waiting: str | None = None
        #: what the keys are for: like ``waiting``, but LETTER mode lasts from its first
        #: wait to its STOP (between two keys the machine is drawing, not waiting)
        self.mode: str | None = None
        #: the session so far, one keyboard-script line per action
        self.recorded: list[str] = []

    # -- the machine's side ------------------------------------------------------------
    def next(self, waiting: str = "halt") -> Action | None:
        with self._lock:
            if self._closed:
                return None
            if self._stop.is_set():
                self._stop.clear()
                if waiting != "halt":      # STOP pressed while running reaches INPUT/LETTER
                    self.recorded.append(script_line(STOP))
                    self.mode = None
                    return STOP
            self.waiting = self.mode = waiting
            if self._queue.empty():
                self._idle.notify_all()
        action = self._queue.get()
        with self._lock:
            self.waiting = None
            if waiting != "letter" or action in (None, STOP) or action.kind in ("cont", "stop"):
                self.mode = None
            if action is None:
                self._closed = True
                return None
            self.recorded.append(script_line(action))
        return action

    def pause(self, seconds: float) -> None:
        """WAIT takes its time with a person watching; STOP cuts it short (the program
        halts at the next look at the STOP key)."""
        if seconds > 0:
            self._stop.wait(min(seconds, 32.767))

    def stop_pressed(self, statements: int) -> bool:
        with self._lock:
            if not self._stop.is_set():
                return False
            self._stop.clear()
            self.recorded.append(f"@STOP {statements}")
            return True

    # -- the terminal's side ---------------------------------------------------------------
    def press(self, action: Action) -> None:
        """Hand an action to the machine (it is used when the machine next waits)."""
        self._queue.put(action)

    def press_stop(self) -> None:
        """The STOP key: halts a running program, ends INPUT or LETTER mode."""
        with self._lock:
            if self.waiting in ("input", "letter"):
                self._queue.put(STOP)
            elif self.waiting is None:
                self._stop.set()

    def wait_idle(self, timeout: float) -> bool:
        """Block until the machine waits with no key left to use (False on timeout)."""
        with self._idle:
            return self._idle.wait_for(lambda: self.waiting is not None and self._queue.empty(),
                                       timeout)

    def close(self) -> None:
        """Switch off: the machine's next wait ends its attendance."""
        self._queue.put(None)

    def script(self) -> str:
        return "".join(line + "\n" for line in self.recorded)

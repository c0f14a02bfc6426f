"""The run's time limit, held even inside one long statement (a MAT INV, a deep FN).

The run loop looks at the clock between statements; a single statement can take far
longer than a fraction of a second, so when the run is on the main thread of a process
with ``SIGALRM`` an interval timer also raises :class:`TimeUp` into whatever statement
is running when the limit passes.  ``TimeUp`` derives from ``BaseException`` so that no
``except Exception`` on the way can swallow it; the run loop turns it into ``RunLimit``.
"""
from __future__ import annotations

import contextlib
import signal
import threading
from typing import Iterator


class TimeUp(BaseException):
    """The time limit passed in the middle of a statement."""


def _raise_time_up(signum, frame) -> None:      # signal handler
    raise TimeUp()


@contextlib.contextmanager
def alarm(seconds: float | None) -> Iterator[bool]:
    """Raise ``TimeUp`` after ``seconds`` while the block runs; yields whether it is armed."""
    usable = (seconds is not None and seconds > 0 and hasattr(signal, "setitimer")
              and threading.current_thread() is threading.main_thread())
    if not usable:
        yield False
        return
    previous = signal.signal(signal.SIGALRM, _raise_time_up)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield True
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)

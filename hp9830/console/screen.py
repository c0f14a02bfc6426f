"""What the terminal draws of the machine: the display line and the printer paper.

The 9830A's display is one line of 32 characters.  It shows what the machine put
there (a DISP, a PRINT line's first 32 characters, ``?`` for INPUT, an error) and,
while a line is being typed, the keys typed so far with the cursor after them (beyond
32 characters the display shows the last 31 and the cursor).
"""
from __future__ import annotations

from ..devices.display import WIDTH

CURSOR = "_"


def display_line(machine_text: str, typed: str | None = None, cursor: int | None = None) -> str:
    """The 32 cells of the display: the machine's text, or the line being typed."""
    if typed is None:
        return machine_text[:WIDTH].ljust(WIDTH)
    pos = len(typed) if cursor is None else max(0, min(cursor, len(typed)))
    start = max(0, pos - (WIDTH - 1))
    shown = typed[start:start + WIDTH]
    col = pos - start
    cells = list(shown.ljust(WIDTH))
    if col < WIDTH and (col >= len(shown) or cells[col] == " "):
        cells[col] = CURSOR
    return "".join(cells)


def paper_tail(lines: list[str], height: int, width: int) -> list[str]:
    """The last lines off the printer, as much as the pane shows: the paper comes out at
    the bottom and older lines move up and away."""
    if height <= 0:
        return []
    tail = lines[-height:]
    return [""] * (height - len(tail)) + [line[:width] for line in tail]

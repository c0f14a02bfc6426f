"""The 9866B thermal printer at select code 15."""
from __future__ import annotations

from typing import Callable


class Printer:
    """Collects printed lines.  A line PRINT sends also shows on the display (its first 32
    characters: the firmware builds the line in the display buffer); WRITE and LIST lines
    do not (``echo=False``)."""

    def __init__(self, echo: Callable[[str], None] | None = None) -> None:
        self.lines: list[str] = []
        self._echo = echo
        #: LOWCASE (Advanced Programming I): lower-case letters printed as sent
        self.lower_case = False

    def print_line(self, line: str, echo: bool = True) -> None:
        self.lines.append(line)
        if echo and line and self._echo is not None:
            self._echo(line)

    def text(self) -> str:
        return "".join(line + "\n" for line in self.lines)

"""The exceptions of the machine: an HP 9830A error number, and a recoverable error."""
from __future__ import annotations

from decimal import Decimal


class BasicError(Exception):
    """An HP 9830A error: ``code`` is the number the display shows."""

    def __init__(self, code: int, line: int | None = None) -> None:
        super().__init__(code, line)
        self.code = code
        self.line = line
        #: for a recoverable error inside PRINT: where its echo on the display starts
        self.tail_from: int | None = None
        #: raised while the keyboard's answer to an INPUT is stored: shown without the line
        self.in_answer = False

    def message(self) -> str:
        """The display text: ``ERROR nn IN LINE mmm`` (or ``ERROR nn`` from the keyboard)."""
        if self.line is None or self.in_answer:
            return f"ERROR {self.code}"
        return f"ERROR {self.code} IN LINE {self.line}"

    def __str__(self) -> str:
        return self.message()


class Recoverable(Exception):
    """A recoverable error: the statement goes on with ``value``, then the machine halts."""

    def __init__(self, code: int, value: Decimal, earlier: tuple[int, ...] = ()) -> None:
        super().__init__(code, value)
        self.code = code
        self.value = value
        #: errors the same operation met before this one (shown on the way, as the
        #: earlier errors of a statement are)
        self.earlier = earlier

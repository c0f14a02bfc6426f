"""The commands of the keyboard: LIST, RUN, SCRATCH, DELETE, REN, AUTO, XREF, TRACE ...

Mixed into ``Machine``.  A command is executed when it is typed, with EXECUTE or with
END OF LINE, and also when a line number stands before it (``140 LIST`` lists the
program; the number is not used); commands are never stored.  ``type_line`` is the END
OF LINE key: a program line is checked and stored, a command executed, and whatever
error the display then shows is the line's entry error (as the oracle records it).
"""
from __future__ import annotations

from typing import Optional

from ..language import ast
from ..language.entry import MAX_LINE, split_line
from ..language.listing import list_line
from ..language.parser import EntryError, check_storable, parse_statement
from .errors import BasicError
from .memory import free_words_listed
from .xref import cross_reference


class Commands:
    """Typed commands and program entry."""

    auto_number: Optional[tuple[int, int]] = None      # AUTO: (next line, step)

    # -- END OF LINE --------------------------------------------------------------------
    def type_line(self, raw: str) -> None:
        """END OF LINE on a typed line; a refused line is recorded with the message shown."""
        raw = raw.rstrip("\r\n")
        if not raw.strip():
            return
        if self.auto_number is not None:
            number, step = self.auto_number     # the number is shown; typed keys follow it
            raw = f"{number}{raw.lstrip()}"
        self.display.show("")
        typed = split_line(raw)
        number = typed.number
        stored = False
        try:
            stored = self._store_or_execute(typed)
        except BasicError as err:
            err.line = err.line if err.line is not None else (
                number if number is not None and 1 <= number <= MAX_LINE else None)
            if self.auto_number is not None:
                err.line = self.auto_number[0]
            self.display.show(err.message())
        if self.display.text.startswith("ERROR"):
            code, line = _error_shown(self.display.text)
            self.stored_program().entry_errors.append(EntryError(typed.typed, code, line))
            self.auto_number = None
        elif stored and self.auto_number is not None:
            self.auto_number = (typed.number + self.auto_number[1], self.auto_number[1])

    def _store_or_execute(self, typed) -> bool:
        """True when a program line was stored."""
        if typed.text and typed.number is not None and typed.number > MAX_LINE and self.auto_number:
            raise BasicError(4)
        if typed.number is None:            # END OF LINE wants a line number, even before
            raise BasicError(4)             # a command (firmware probe entry/keys_execute)
        check_storable(typed.text, bool(self.program.lines))
        statement = parse_statement(typed.text) if typed.text else None
        if isinstance(statement, ast.Command):
            self.command_typed(statement, None)
            return False
        if typed.number is None or not 1 <= typed.number <= MAX_LINE:
            raise BasicError(4)
        if statement is None:
            self.program.lines.pop(typed.number, None)
            return False
        self.program.store(ast.Line(typed.number, statement, typed.text))
        self.trace_range = None             # a changed program is no longer traced
        return True

    # -- the commands -----------------------------------------------------------------------
    def command_typed(self, cmd: ast.Command, halt) -> Optional[int]:
        """Carry out a command; a program position when it makes the program go on."""
        word, args = cmd.word, cmd.args
        if word == "SCRATCH":
            self.leave_key_mode()           # in KEY mode too the program goes; keys stay
        if word not in ("LIST", "RUN", "CONT"):
            self.display.show("")           # the command's echo goes; the display is idle
            self.display.idle()
        if word == "LIST":
            self.list_program(*args[:2])
        elif word == "XREF":
            for text in cross_reference(self.program.ordered()):
                self.printer.print_line(text, echo=False)
        elif word in ("SECURE", "SEC"):     # the lines stored so far list as "n *"
            self.program.secured.update(self.program.lines)
        elif word == "SCRATCH":
            self.scratch()
        elif word in ("DELETE", "DEL"):
            self.delete_lines(*args[:2])
        elif word == "REN":
            self.renumber(*args[:2])
        elif word == "AUTO":
            start = args[0] if args else 10
            self.auto_number = (start, args[1] if len(args) > 1 else 10)
        elif word == "TRACE":
            if len(args) > 1 and args[0] > args[1]:
                raise BasicError(4)         # TRACE 370,360 (firmware probe control/trace_ranges)
            self.trace_range = (args[0], args[1] if len(args) > 1 else args[0]) if args else (1, MAX_LINE)
            self.apply_trace()
        elif word == "NORMAL":
            self.trace_range = None
            self.apply_trace()
        elif word == "RUN":
            return self.run_command(args[0] if args else None, halt)
        elif word == "CONT":
            if halt is not None:
                resume = self.cont(halt, cmd.text)
                if resume is not None and not self.display.text.startswith("ERROR"):
                    self.display.show("")   # the program goes on: the echo is gone
                return resume
        # FETCH n shows line n for editing: nothing changes in the program
        return None

    def apply_trace(self) -> None:
        """TRACE [n[,m]]: each line of the range prints ``n:`` on a line of its own just
        before it runs (the display shows it too); NORMAL ends it."""
        span = self.trace_range
        ops = []
        for op, line in zip(self.plain_ops, self.lines):
            if span is not None and span[0] <= line.number <= span[1]:
                op = self._traced(op, line.number)
            ops.append(op)
        self.ops = ops

    def _traced(self, op, number: int):
        """A traced line: an open PRINT line is ended first (``PRINT I;`` then ``30:`` on
        the next line, and the next PRINT starts a new one: firmware probe ``trace_trail``)."""
        printer, layout = self.printer, self.print_layout

        def traced():
            self.end_open_print_line()      # the display buffer's PRINT line ends too
            layout.flush()
            printer.print_line(f"{number}:")
            return op()
        return traced

    def run_command(self, start: Optional[int], halt) -> Optional[int]:
        """RUN [n]: compile, clear the variables and start (at the first line >= n)."""
        resume = self.restart()
        self.leave_key_mode()               # RUN in KEY mode runs the key's lines
        if start is not None:
            resume = next((i for i, line in enumerate(self.lines) if line.number >= start), None)
            if resume is None:
                return None
        if halt is None:                    # typed while entering the program
            self.display.show("RUN")
            self.execute(resume)
            return None
        self.display.show("")
        return resume

    def scratch(self) -> None:
        self.common.clear()
        self.common_names = []
        self.common_held_words = 0
        self.program.common_area = []
        self.program.lines.clear()
        self.lines = []
        self.ops = []
        self.scalars.clear()
        self.unset_scalars.clear()
        self.made_functions.clear()
        self.arrays.clear()
        self.strings.clear()

    def delete_lines(self, first: int | None = None, last: int | None = None) -> None:
        """DELETE n: line n and all after it; DELETE n,m: lines n to m."""
        if first is None:
            raise BasicError(4)
        last = MAX_LINE if last is None else last
        for number in [n for n in self.program.lines if first <= n <= last]:
            del self.program.lines[number]

    def renumber(self, start: int | None = None, step: int | None = None) -> None:
        """REN [start[,step]]: new line numbers, and every line reference follows."""
        from ..language.renumber import renumber_program
        self.program.lines = renumber_program(self.program.lines, start or 10, step or 10)

    def list_program(self, first: int | None = None, last: int | None = None) -> None:
        lines = [line for line in self.program.ordered()
                 if (first is None or line.number >= first) and (last is None or line.number <= last)]
        if lines:                           # nothing to list prints nothing, not even the feeds
            secured = self.program.secured
            listed = [f"{line.number} *" if line.number in secured else list_line(line)
                      for line in lines]
            for text in [""] + listed + [""]:
                self.printer.print_line(text, echo=False)     # the display stays blank
        self.display.show(str(free_words_listed(self)))


def _error_shown(text: str) -> tuple[int, int | None]:
    words = text.split()
    code = int(words[1])
    line = int(words[4]) if len(words) >= 5 and words[2:4] == ["IN", "LINE"] else None
    return code, line

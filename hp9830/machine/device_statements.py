"""Statements that work the devices: PRINT, DISP, WRITE, INPUT (the plotter's: ``roms/plotter``).

Mixed into ``Machine``.  PRINT-style lists are laid out by ``formatting.PrintLayout``;
the printer, display and plotter are the devices attached to the machine.
"""
from __future__ import annotations

import re

from decimal import Decimal
from typing import Callable

from ..devices.keyboard import ScriptError, StopPressed
from .errors import BasicError
from .answers import answer_number, split_answer
from .format_spec import write_lines
from .formatting import PrintLayout, format_number


PRINTER_SELECT_CODE = 15
#: TAB(n) from this value on moves nowhere (firmware probe tab_separators)
TAB_LIMIT = 32768
#: a DISP line is laid out as a printer line, 72 columns (an item past them starts a new
#: line, firmware probe tests/firmware/display/disp_layout_random); the display shows the
#: first 32 characters
DISP_BUFFER = 72

#: PRINT items of the plug-in ROMs (SPA, LIN, WBYTE): ``f(layout, value)`` acts on the line
#: being built (``hp9830.roms.extended_io`` fills it)
PRINT_CONTROLS: dict[str, Callable[[PrintLayout, Decimal], None]] = {}


class KeyboardWait(Exception):
    """The machine waits for the keyboard and the script has nothing more."""

    line: int | None = None        # the program line that waits


class DeviceStatements:
    """The statements of the machine that drive its devices."""

    def _place(self, layout: PrintLayout, items, after_item=None, before_number=None) -> bool:
        """Lay a PRINT-style list out; True when it ended with ',' or ';' (line left open)."""
        fmt = self.number_format
        for kind, value, sep in items:
            if kind == "num":
                v = value()
                # RES is the last number printed, at once (``PRINT 10/7,RES`` prints 1.429
                # twice) and in a program too (firmware probe control/res_items)
                self.last_number = self.res = v
                if before_number is not None:
                    before_number(layout)
                layout.number(format_number(v, fmt))
            elif kind == "str":
                layout.string(value())
            elif kind in PRINT_CONTROLS:
                PRINT_CONTROLS[kind](layout, value())
            else:
                # TAB's column is a 16-bit integer: from 32768 on it is no column at all
                # (TAB(32767) ends the line, TAB(32768) and TAB(1E5) leave it at column 0)
                column = value()
                layout.tab(int(column) if 0 < column < TAB_LIMIT else 0)
            if after_item is not None:
                after_item()
            if sep in (",", ";", ""):
                layout.separator(sep)
        return bool(items) and items[-1][2] in (",", ";")

    place_items = _place        # for the ROMs that lay out PRINT-style lists (LABEL)

    def printing_line(self) -> PrintLayout:
        """The display buffer made ready for a PRINT (or MAT PRINT) statement.

        PRINT builds its line in the buffer DISP uses and sends each character it adds to
        the printer; the columns (zones, TAB, ';' fields, the 72-column break) are those of
        the buffer.  A line a PRINT or DISP left open (';' ',') is continued, so the
        display can show more than the printer got, and a PRINT after a DISP that ended
        its line starts at column 0 of a fresh buffer while the printer's line goes on
        (firmware probes ``display_buffer``, ``display_columns``: ``PRINT "P";``
        ``DISP "Q";`` ``PRINT "R"`` prints PR, shows PQR)."""
        if not self.disp_open:
            self.close_disp_line()
        line = self.disp_layout
        line.route(self.print_layout.width, lambda _: self.print_layout.terminate(),
                   self.print_layout.send)
        return line

    def print_list(self, items, line: int | None = None) -> None:
        """PRINT of ``items`` in program line ``line`` (None: typed at the keyboard)."""
        self.print_line_number = line
        layout = self.printing_line()
        printed = len(self.printer.lines)
        try:
            ends_open = self._place(layout, items, before_number=self._recoverable_in_print)
        except BasicError:
            layout.terminate()
            self.close_disp_line()
            raise
        self.print_error_display = layout.pending      # the display at an error's halt
        if ends_open:
            self.disp_open, self.disp_owner = True, "print"
            self.display.show(layout.pending)
            return
        text = layout.pending
        layout.end(False)
        self.close_disp_line()
        if text or items:
            self.display.show(text)
        elif len(self.printer.lines) > printed and self.printer.lines[-1] == "":
            self.display.show("")   # an empty PRINT line empties the display (MAT PRINT's do not)

    def _recoverable_in_print(self, layout: PrintLayout) -> None:
        """A recoverable error inside PRINT: the part already built is printed at once; the
        rest of the list comes out on a fresh line, which the display then shows after the
        error message (see ``print_tail``).

        The message is written into the display buffer, and the list goes on two columns
        after it: the zones and the 72-column break of the rest of the line are counted
        from there, while the printer gets only what follows (firmware probe
        ``numbers2/e_print``: in line 11, ``PRINT 1/0,1`` with FLOAT 11 prints the 1 in
        column 23, zone 45 of the buffer less the 22 columns of ``ERROR 103 IN LINE 11``
        and its two blanks)."""
        self._error_into_buffer(layout, printing=True)

    def _recoverable_in_disp(self, layout: PrintLayout) -> None:
        """A recoverable error inside DISP: as inside PRINT, without a printer line
        (``numbers2/e_disp``: ``DISP "A",1/0`` shows A, the message, then the message and
        the value)."""
        self._error_into_buffer(layout, printing=False)

    def error_into_buffer(self, layout: PrintLayout) -> None:
        """A recoverable error inside a ROM's display-buffer list (LABEL): as inside DISP."""
        self._error_into_buffer(layout, printing=False)

    def _error_into_buffer(self, layout: PrintLayout, printing: bool) -> None:
        err = self.arith.pending
        if err is None or err.tail_from is not None:
            return
        if printing:
            layout.terminate()
        line = self.print_line_number
        # each message shows as its error comes (the statement's earlier ones first)
        for each in (*self.arith.superseded, err):
            if each.tail_from is None:
                each.tail_from = len(self.printer.lines)
                self.display.show(BasicError(each.code, line).message())
        layout.overlay(BasicError(err.code, line).message() + "  ")

    def print_tail(self, err: BasicError) -> str | None:
        """What the display shows at the halt of a recoverable error inside PRINT or DISP,
        None for another statement's.  The messages have been shown as the errors came,
        and the display holds the buffer as the statement left it: the last message, two
        blanks and the rest of the list, or the line the rest wrapped onto
        (``numbers2/e_print``: ``ERROR 103 IN LINE 2`` and then `` 3``; a keyboard line's
        message is ``ERROR 103``, ``numbers2/e_disp``)."""
        if err.tail_from is None:
            return None
        return self.print_error_display

    def disp_list(self, items, line: int | None = None) -> None:
        """DISP: the line is built with the PRINT rules and shown after each item; a DISP
        ending in ';' leaves it open for the next DISP or PRINT and for INPUT's or
        LETTER's '?'."""
        self.print_line_number = line
        if not self.disp_open:
            self.close_disp_line()
        layout = self.disp_layout
        layout.route(DISP_BUFFER, self.display.show, None)
        self.disp_open = self._place(layout, items, before_number=self._recoverable_in_disp,
                                     after_item=lambda: self.display.show(layout.pending))
        self.print_error_display = layout.pending      # the display at an error's halt
        if self.disp_open:
            self.disp_owner = "disp"
            self.display.show(layout.pending)
        else:
            layout.end(False)

    def close_disp_line(self) -> str:
        """End the DISP line; returns what it held if it was open."""
        held = self.disp_layout.pending if self.disp_open else ""
        self.disp_open = False
        self.disp_layout = self.new_disp_layout()
        return held

    def new_disp_layout(self) -> PrintLayout:
        """An empty display buffer (DISP's line; PRINT builds its lines there too)."""
        return PrintLayout(width=DISP_BUFFER, emit=self.display.show, raw=self.printer_raw)

    def write_select(self, select: Decimal) -> None:
        """WRITE's select code: only the printer (15) is on this machine's bus for it; any
        other code is ERROR 43."""
        if select != PRINTER_SELECT_CODE:
            raise BasicError(43)

    def write(self, select: Decimal, spec, values: list, open_end: bool = False) -> None:
        """WRITE (sc,n): the values through the FORMAT specification, to the printer.

        The printer's line a PRINT left open is where the WRITE output begins (``PRINT
        "L";`` then a WRITE of 7 through F5.1 prints ``L  7.0``).  A list ending in ``;``
        or ``,`` sends no line end: the FORMAT's literals and ``/`` up to its next field
        are sent, and the line stays open for the next WRITE or PRINT, through a STOP
        too (firmware probe tests/firmware/entry/tab_write_runs: ``WRITE (15,900)3.5;``
        ``PRINT "P"`` prints ``  3.5P``)."""
        self.write_select(select)
        lines = write_lines(spec, values, pending=self.print_layout.take())
        for line in lines[:-1] if open_end else lines:
            self.printer.print_line(line, echo=False)
        if open_end:
            self.print_layout.send(lines[-1])
        else:
            # a WRITE that ends its line ends the display buffer's too: the next PRINT or
            # DISP starts a fresh one (PRINT "Q"; WRITE (15,10)3 PRINT "P"; shows P, as
            # after a DISP "D";), while one left open keeps it (firmware probe
            # tests/firmware/display/write_display)
            self.close_disp_line()

    def write_literals(self, select: Decimal, spec) -> None:
        """WRITE (sc,n) through a FORMAT with no numeric field: its literals and '/' are
        sent once, then the list is laid out as a PRINT list from a fresh display buffer,
        so its zones count from where the literals end, in the current number format
        (FORMAT 3X,"A",2X and "S","T","U": S in column 6, T in 21, U in 36; firmware probe
        tests/firmware/writing/write_nofield)."""
        self.write_select(select)
        lines = write_lines(spec, [], pending=self.print_layout.take())
        for line in lines[:-1]:
            self.printer.print_line(line, echo=False)
        self.print_layout.send(lines[-1])

    def end_open_print_line(self, keep_shown: bool = False) -> None:
        """The machine waits for the keyboard (INPUT, STOP, END, an error): a line the last
        PRINT left open (';' ',') is ended on the printer.  A line a DISP continued stays
        open on the printer (firmware probes ``display_buffer``, ``pending_lines``:
        ``PRINT "F";`` ``INPUT Y`` prints F alone, ``PRINT "Y";`` ``END`` ends the line;
        after ``PRINT "P";`` ``DISP "Q"`` the printer still holds P)."""
        if self.disp_open and self.disp_owner == "print":
            self.printer.print_line(self.print_layout.take(), echo=False)
            if not keep_shown:
                self.close_disp_line()

    def input(self, targets, line: int | None = None) -> None:
        """INPUT: the prompt, then the keyboard's answers stored one target after another
        (an INPUT with a string in its list is the String ROM's: ``_string_rom_answer``)."""
        remaining = list(targets)
        self.end_open_print_line(keep_shown=True)
        self.display.show(self.close_disp_line() + "?")
        while remaining:
            action = self.keyboard.next("input")
            while action is not None and action.kind == "paper":
                if self.plotter is not None:
                    self.plotter.new_sheet()
                action = self.keyboard.next("input")
            if action is None:
                raise KeyboardWait("waiting for INPUT, and the keyboard script has no more answers")
            if action.kind == "stop" or (action.kind == "keys" and action.keys[0] == "STOP"):
                raise StopPressed
            if action.kind not in ("value", "type", "cont"):
                raise ScriptError(f"keyboard script line {action.line}: the machine waits for INPUT "
                                  f"but the script gives @{action.kind.upper()}")
            # CONT at an INPUT is the answer CONT, not a number: asked again
            # (tests/plotter_firmware/thesis/GRAPH_zero_magnitude)
            text = "CONT" if action.kind == "cont" else action.text
            self.display.type_keys(text)
            if any(is_text for is_text, _ in remaining):
                prompt = self._string_rom_answer(text, remaining, line)
                if remaining:
                    self.display.show(prompt)
                continue
            pieces = split_answer(text)
            prompt = "?"
            while pieces and remaining:
                is_text, setter = remaining[0]
                piece = pieces.pop(0)
                if is_text:
                    store_answer(setter, self.keyboard.typed(piece.strip('"')))
                else:
                    try:
                        value = answer_number(piece)
                    except BasicError as err:
                        self.display.show(f"ERROR {err.code}")
                        prompt = f"ERROR {err.code}  ?"
                        break
                    if value is None:       # not a number: asked for again
                        break
                    store_answer(setter, value)
                remaining.pop(0)
            if remaining:
                self.display.show(prompt)
        self.display.show("")       # EXECUTE takes the answer off the display


    def _string_rom_answer(self, text: str, remaining: list, line: int | None) -> str:
        """One answer line for an INPUT with a string in its list (the String ROM reads it;
        firmware probes tests/firmware/input/string_answers*): a string target first in
        the line takes the line up to a quote (``A,B`` is A,B; leading blanks kept); a
        quoted string anywhere takes what the quotes hold (``1,"R S"``, ``"AB",5``); an
        unquoted one after a comma is ERROR 19.  A number is the value up to the next comma:
        not a number ERROR 77, anything after the number ERROR 14 (``7X`` stores 7 first),
        malformed ERROR 11-13.  At an error or the line's end the targets left are asked
        for again; a string longer than its DIM is ERROR 74 with the line, asked again.
        Values beyond the last target are ignored.  Returns the prompt shown then."""
        pos, first = 0, True
        while remaining:
            is_text, setter = remaining[0]
            if pos >= len(text) and (first or not is_text):
                return "?"
            try:
                if pos >= len(text):
                    raise BasicError(19)        # 3, and nothing for the string after it
                if is_text:
                    if text[pos] == '"':
                        end = text.find('"', pos + 1)
                        end = len(text) if end < 0 else end
                        value, pos = text[pos + 1:end], end + 1
                    elif first:
                        end = text.find('"', pos)
                        value, pos = text[pos:len(text) if end < 0 else end], len(text)
                    else:
                        raise BasicError(19)
                    try:
                        setter(self.keyboard.typed(value))
                    except BasicError as err:
                        if err.code != 74:
                            err.in_answer = True
                            raise
                        message = BasicError(74, line).message()
                        self.display.show(message)
                        return message + "  ?"
                    remaining.pop(0)
                else:
                    comma = text.find(",", pos)
                    end = len(text) if comma < 0 else comma
                    piece, pos = text[pos:end], end
                    value = answer_number(piece)
                    if value is None:
                        raise BasicError(77)
                    store_answer(setter, value)
                    remaining.pop(0)
                    if not _WHOLE_NUMBER.fullmatch("".join(piece.split()).upper()):
                        raise BasicError(14)
            except BasicError as err:
                if getattr(err, "in_answer", False):
                    raise
                self.display.show(f"ERROR {err.code}")
                return f"ERROR {err.code}  ?"
            if pos < len(text) and text[pos] == ",":
                pos += 1
                first = False
            else:
                pos = len(text)
        return "?"


#: a typed number and nothing else (an INPUT answer read by the String ROM)
_WHOLE_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d*)(E[+-]?\d+)?")


def store_answer(setter, value) -> None:
    """Store one INPUT answer.  An error in doing so (a subscript beyond its bounds) halts
    the program as any error does, but the display shows it as the keyboard's, without
    the line (firmware probe ``input/input_subscript``: ``INPUT A[I]`` with I past the DIM
    shows ``ERROR 42``, and CONT starts the program again)."""
    try:
        setter(value)
    except BasicError as err:
        err.in_answer = True
        raise

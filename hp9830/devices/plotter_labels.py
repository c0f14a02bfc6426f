"""LABEL, CPLOT and LETTER of the 11271B Plotter Control ROM: the character cell, its
size check, the characters' strokes and the carriage return (mixed into
``Plotter9862A``; see ``plotter`` for the rules found on the firmware)."""
from __future__ import annotations

from decimal import Decimal
from typing import Any, Union

from hp9830.devices.lettering import (UNITS_PER_PERCENT, CharacterCell, char_code, glyph_moves,
                                      round_unit, tenth)
from hp9830.devices.plotter_scale import FULL_SCALE, int16
from hp9830.machine.errors import BasicError
from hp9830.numbers import TRUNCATE

Number = Union[Decimal, int, float]

INT16_MAX = 32767
#: the largest part of a character vector LABEL takes, in whole units (the card's 18.4 %
#: of the paper; 18.43 % of 10000/0.6 is 3072 and is taken, 18.5 % is ERROR 81)
PART_LIMIT = 3072


def _dec(v: Any) -> Decimal:
    """A number from the interpreter as a 12-digit Decimal."""
    if isinstance(v, Decimal):
        return TRUNCATE.plus(v)
    if isinstance(v, float):
        return TRUNCATE.create_decimal(repr(v))
    if isinstance(v, int):
        return TRUNCATE.create_decimal(v)
    return TRUNCATE.create_decimal(str(v))


class LabelWriting:
    """The lettering statements; the plotter's pen moves (``_move_by``, ``_set_pen``,
    ``_settle``), its character cell and its arithmetic come from ``Plotter9862A``."""

    cell: CharacterCell

    def label_params(self, height: Number | None = None, aspect: Number | None = None,
                     angle_rad: Number | None = None, distortion: Number | None = None,
                     angle: Number | None = None, unit: str = "RAD") -> None:
        """LABEL (f,height,aspect,angle[,distortion]): set the character cell.

        The angle is ``angle`` in ``unit`` (DEG, RAD or GRAD: the ROM takes the
        mainframe's SIN and COS of it in the current mode), or ``angle_rad``.
        """
        if height is None:
            return
        self._settle()
        self._set_pen(False)        # before the size is checked (rom_rules/run_sections)
        h = _dec(height)
        a = _dec(1 if aspect is None else aspect)
        d = _dec(1 if distortion is None else distortion)
        if angle is None:
            angle, unit = (0 if angle_rad is None else angle_rad), "RAD"
        cell = CharacterCell.from_label(h, a if a != 0 else Decimal(1), _dec(angle), d, unit,
                                        self.arith)
        # the four parts are each checked, then set: line up, space up, then the parts
        # across, where the distortion is: space, line; a part beyond 3072 units (18.43 %
        # is drawn, 18.5 % is not) is ERROR 81, the parts set before it staying in force with the old ones
        # after it: (10, 0.5, 10°) leaves the new line up and space up; a line too wide
        # across (2 % at 90° with distortion 10) leaves the new space; 20 % at 45° is
        # drawn (firmware probes rom_rules/size_error_run, size_limits, fuzz_err_5xx)
        limit = PART_LIMIT
        (sx, sy), (lx, ly) = self.cell.space, self.cell.line
        (ex_sx, ex_sy), (ex_lx, ex_ly) = cell.space_exact, cell.line_exact
        for part, exact in (("ly", ex_ly), ("sy", ex_sy), ("sx", ex_sx), ("lx", ex_lx)):
            if a == 0 and part == "sy":
                # h/0 is the machine's ERROR 103 (the largest number), its product with
                # the units per percent ERROR 100: a space too large but where the sine
                # is 0 (size_error_run)
                self.arith.mul(self.arith.div(h, a), UNITS_PER_PERCENT)
                if exact != 0:
                    raise BasicError(81)
            elif a == 0 and part == "sx":
                raise BasicError(81)
            elif abs(round_unit(exact)) > limit:
                raise BasicError(81)
            if part == "ly":
                ly = cell.line[1]
            elif part == "sy":
                sy = cell.space[1] if a != 0 else 0
            elif part == "sx":
                sx = cell.space[0]
            else:
                lx = cell.line[0]
            self.cell = CharacterCell(space=(sx, sy), line=(lx, ly))

    def label(self, text: str, open_: bool = False, listed: bool = False) -> None:
        """LABEL list: draw ``text`` from the pen position, then CR LF unless ``open_``.

        Empty text is a LABEL without a list: it only sets the size (the
        oracle's ``LABEL (*,2,2,0,1)`` moves nothing); with ``listed`` it is a list
        of nothing to draw, which still ends with CR LF (``LABEL (*)""``:
        ``plot_label_display_e``).
        """
        if not text and not listed:
            return
        self._settle()
        self._set_pen(False)
        for ch in text:
            if ch == "\n":
                self._cr_lf()
            else:
                self._draw_char(ch)
        if not open_:
            self._cr_lf()

    def _draw_char(self, ch: str) -> None:
        code = char_code(ch)
        if code is None:
            return
        moves = glyph_moves(code, self.cell)
        for kind, dx, dy in moves[:-1]:
            self._set_pen(kind != "M")
            if kind != "P":
                self._move_by(dx, dy)
        self._set_pen(False)
        self._move_by(*moves[-1][1:])
        self._line_spaces += 1

    def _cr_lf(self) -> None:
        """Carriage return (n rounded spaces back) and line feed (one rounded line), one
        relative move in the ROM's 16-bit arithmetic.

        n·S beyond 16 bits is ERROR 81, the pen up after the last character (40
        characters of 833 units); the sum with the line wraps in 16 bits without an
        error (55 characters of (-589, 589) at 135° go back 32984 units, sent as
        -32552), and a component from 10000 up is sent as 9999 (the ROM's largest
        plotter unit): 21 spaces of 833 at 180° go forward 9999 (firmware probes
        ``label_cr_columns``, ``label_cr_buffer``)."""
        (sx, sy), (lx, ly) = self.cell.space, self.cell.line
        n = self._line_spaces
        self._set_pen(False)
        if abs(n * sx) > INT16_MAX or abs(n * sy) > INT16_MAX:
            raise BasicError(81)
        dx, dy = (min(int16(-d - n * s), FULL_SCALE) for d, s in ((lx, sx), (ly, sy)))
        self._move_by(dx, dy)
        self._line_spaces = 0

    def cplot(self, cx: Number, cy: Number) -> None:
        """CPLOT: raise the pen, move by character spaces and lines.

        The ROM takes cx and cy in whole tenths and multiplies them by the space and
        line vectors in 16-bit binary: a product over 32767 is ERROR 81, the card's
        "CPLOT move too large" (``plot_cplot_limit_*``: with a space of 167 units
        CPLOT 19 moves, CPLOT 19.9 is ERROR 81; with 667, CPLOT 4 moves and 5 is not).
        """
        a, b = round_unit(_dec(cx) * 10), round_unit(_dec(cy) * 10)
        (sx, sy), (lx, ly) = self.cell.space, self.cell.line
        self._settle()
        self._set_pen(False)        # before the check (rom_rules/run_sections)
        if any(abs(q) > INT16_MAX for q in (a * sx, a * sy, b * lx, b * ly)):
            raise BasicError(81)
        # the sum of the two products wraps in 16 bits, as the carriage return's does
        # (CPLOT 1,1 with S = (2241, 2908), L = (-989, 762): 36700 tenths up are sent as
        # -28836, 2884 units down: firmware probe rom_rules/fuzz_err_532)
        self._move_by(tenth(int16(a * sx + b * lx)), tenth(int16(a * sy + b * ly)))

    def letter_begin(self) -> None:
        """LETTER: typewriter mode; each key is drawn at once."""
        self.lettering = True
        self._settle()
        self._set_pen(False)

    def letter_key(self, key: str) -> None:
        """One key in LETTER mode (a character, or EXECUTE/arrows/SPACE/STOP)."""
        (sx, sy), (lx, ly) = self.cell.space, self.cell.line
        # the arrows move by a space or a line without counting for the carriage return,
        # which goes back over the characters typed (plot_letter_keys)
        steps = {"LEFT": (-sx, -sy), "RIGHT": (sx, sy), "UP": (lx, ly), "DOWN": (-lx, -ly)}
        if key == "STOP":
            self.lettering = False
        elif key == "EXECUTE":
            self._cr_lf()
        elif key in steps:
            self._set_pen(False)
            self._move_by(*steps[key])
        elif key == "SPACE":
            self._draw_char(" ")
        else:
            for ch in key:
                # the keys of codes 96 and 123-126 (` { | } ~) draw nothing in LETTER mode,
                # the lower-case letters draw (as their capitals); LABEL draws them all
                # (firmware probe rom_rules/letter_codes)
                if ch == "`" or "{" <= ch <= "~":
                    continue
                self._draw_char(ch)

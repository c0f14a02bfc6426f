"""The 9862A X-Y plotter at select code 14, driven by the 11271B Plotter Control ROM.

The interpreter evaluates a plotter statement's arguments and calls one method
of ``Plotter9862A``; the device keeps every pen move the ROM sends and writes
them out as ``plot.json`` / ``plot.png`` / ``plot.svg``.  Numbers may be
``Decimal``, ``int`` or ``float``.  Errors are ``BasicError(code)`` without a
line number (the interpreter adds it):

=================================  ===========================================
statement                          call
=================================  ===========================================
``SCALE xmin,xmax,ymin,ymax``      ``scale(xmin, xmax, ymin, ymax)``
``OFFSET x,y``                     ``offset(x, y)``
``XAXIS y[,tic[,start,end]]``      ``xaxis(y, tic=None, start=None, end=None)``
``YAXIS x[,tic[,start,end]]``      ``yaxis(x, tic=None, start=None, end=None)``
``PLOT x,y[,p]``                   ``plot(x, y, pen=None)``
``IPLOT dx,dy[,p]``                ``iplot(dx, dy, pen=None)``
``CPLOT cx,cy``                    ``cplot(cx, cy)``
``LABEL (f,h,a,angle[,d]) list``   ``label_params(h, a, angle_rad, d)`` then,
                                   if there is a list, ``label(text, open_)``
``PEN``                            ``pen()``
``LETTER`` and its keys            ``letter_begin()``; ``letter_key(key)``
``@PAPER`` in the keyboard script  ``new_sheet()``
=================================  ===========================================

``label(text, open_=False)`` takes the already formatted text (``*`` as PRINT
formats it, a FORMAT line as WRITE does); ``"\\n"`` inside it is a new line
(FORMAT ``/``); ``open_=True`` for a list ending in ``;`` or ``,`` (no final
CR LF; the next LABEL continues the line and its CR returns to where the line
began).
``label_params`` with ``height=None`` changes nothing; the interpreter converts
the angle from the current DEG/RAD/GRAD mode to radians.  ``letter_key`` takes
one typed character or ``EXECUTE``, ``LEFT``, ``RIGHT``, ``UP``, ``DOWN``,
``SPACE``, ``STOP``.

Geometry (sources in brackets: reference = shared/reference/hp9830-basic.md):

* Plotting area 0..9999 plotter units on each axis, X to the right, Y up,
  origin lower left [reference 5.1, oracle README]; the sheet is about
  15 in × 10 in, so a unit is 0.0015 in across and 0.001 in up [reference 5.1].
* ``SCALE`` maps user units linearly onto 0..9999: factor = 9999/(max-min) in
  12-digit decimal (truncated, as the mainframe divides), unit = (u-min)·factor
  rounded half up (``plot_axes_4args``: x=100 of -15..215 gives 4999 because
  the factor is 43.4739130434;
  ``plot_axes_basic``: x=1 of -1..11 gives 1667).
* Off the paper [``plot_clip``, ``plot_clip_edges``, ``plot_clip_round``,
  ``plot_iplot_edges`` in tests/plotter_firmware]: a PLOT/IPLOT target below 0
  or from 10000 up (before rounding) is moved to the edge with the pen up, and
  the pen is lowered and raised there (a dot), whatever the pen parameter says;
  the next PLOT starts with the pen up.  A target that only rounds up to 10000
  is drawn to 9999.  IPLOT goes on from the target, not from the edge.
* Pen control [card HP11271B_Instructions1, ``plot_pen_rules``]: no parameter =
  lower after the move if up; positive acts before the move, negative after;
  odd raises, even lowers, 0 leaves it.  A pen change is recorded as an entry
  at the current position with the new state; a change to the state the pen is
  already in is not recorded.
* Axes [``plot_axes_*``]: raise, move to the start, lower, a tic of +48 and
  -48 units across the axis and back at start + k·tic (12-digit decimal) while
  within start..end, a move to the end, raise.  A negative tic therefore gives
  only the tic at the start (``plot_axes_negtic``).  Crossing, start or a given
  end off the paper (as for PLOT), or |tic| under 1/9999 of the scale range:
  ERROR 82 [card] (for the tic, after a tic at the start and one at start + tic,
  ``plot_tic_small``, also for a tic of 0; for the others before anything is drawn,
  ``plot_axis_end_off``).  The
  default end (xmax or ymax plus the OFFSET) is limited to the paper.
* Characters: see ``lettering`` (space and line vectors in whole units, strokes
  in tenths of them, each relative move rounded on its own).  The size from
  LABEL stays in force for LABEL, CPLOT and LETTER.  The carriage return goes
  back over the characters drawn since the last one, whatever moved the pen in
  between (an open LABEL line, LETTER keys, CPLOT); LETTER's arrow keys move
  without counting.  Relative moves are recorded as sent beyond 9999
  (``plot_label_format`` has moves at x = 10667) but stop at 0 on each axis, as
  the plotter (GO9800's 9862A, the oracle's recorder) does; the renderer clips
  the rest at the paper edge.
* ERROR 81 [card]: height or width (height/aspect·distortion) over 18.4 % of
  the area; an aspect of 0 counts as too wide; a CPLOT move too large for the
  ROM's 16-bit arithmetic (see ``cplot``).
* OFFSET also shifts the axes' crossing, start and end, the default start and
  end (xmin..xmax) too; the end is then limited to the paper
  (``plot_scale_offset``: after OFFSET 20,20, XAXIS 0,10 runs from 2000 to 9999).
* IPLOT is relative to the last PLOT/IPLOT target, even one off the paper, not
  to where a LABEL or CPLOT left the pen (``plot_iplot_edges``).
* SCALE works out, per axis, the factor 9999/(max - min) and the product min·factor;
  a plotted value u goes to u·factor - min·factor.  These are the calculator's
  operations with its recoverable errors (firmware thesis runs ``BODE_wrong_answers``,
  ``GRAPH_wrong_answers``, probe ``plot_scale_equal``): min = max is ERROR 103 with the
  factor 9.99999999999E99, a product beyond the range ERROR 100 with +-9.99999999999E99
  (SCALE 5,5 or SCALE LGT(0),LGT(0) also give it for min·factor), and the statement goes
  on with those values, so CONT continues after it; a PLOT whose u·factor overflows the
  same way as min·factor lands at 0 (SCALE 1,1,0,100 then PLOT 2,20: x = 0).
  Not modelled: after a point off the paper by +-9.99999999999E99 (PLOT 0,30 after
  SCALE 1,1,0,100) the firmware leaves the pen down at the edge, where a point just
  off the paper is marked and the pen raised.
"""
from __future__ import annotations

import json
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path
from typing import Any, Callable, Union

from hp9830.devices.lettering import CharacterCell, char_code, glyph_moves, round_unit
from hp9830.machine.errors import BasicError
from hp9830.numbers import TRUNCATE
from hp9830.numbers.value import HUGE
from hp9830.outfiles import write_atomic

Number = Union[Decimal, int, float]

SELECT_CODE = 14
FULL_SCALE = 9999
TIC_UNITS = 48
SIZE_LIMIT_PCT = Decimal("18.4")
SHEET_INCHES = (15.0, 10.0)

#: the mainframe's 12-digit arithmetic truncates (oracle: 2/3-0.666666666667 = -1E-12)


def _dec(v: Any) -> Decimal:
    """A number from the interpreter as a 12-digit Decimal."""
    if isinstance(v, Decimal):
        return TRUNCATE.plus(v)
    if isinstance(v, float):
        return TRUNCATE.create_decimal(repr(v))
    if isinstance(v, int):
        return TRUNCATE.create_decimal(v)
    return TRUNCATE.create_decimal(str(v))


Recover = Callable[[int, Decimal], Decimal]


def _fatal(code: int, value: Decimal) -> Decimal:
    """Without a machine to note it, a recoverable error stops the statement."""
    raise BasicError(code)


class AxisScale:
    """One axis of SCALE: user units -> plotter units (``recover`` notes a recoverable
    error of the statement and gives the value it goes on with)."""

    def __init__(self, lo: Decimal, hi: Decimal, recover: Recover = _fatal) -> None:
        self.lo, self.hi = lo, hi
        self.recover = recover
        span = TRUNCATE.subtract(hi, lo)
        self.factor = (TRUNCATE.divide(Decimal(FULL_SCALE), span) if span
                       else recover(103, HUGE))
        self.base = self._product(lo, self.factor)

    def _product(self, a: Decimal, b: Decimal) -> Decimal:
        v = TRUNCATE.multiply(a, b)
        return self._in_range(v)

    def _in_range(self, v: Decimal) -> Decimal:
        if v and v.adjusted() > 99:
            return self.recover(100, HUGE.copy_sign(v))
        return v

    def exact(self, u: Decimal) -> Decimal:
        """Plotter units for user value ``u`` before rounding."""
        return self._in_range(TRUNCATE.subtract(self._product(u, self.factor), self.base))

    def units(self, u: Decimal) -> int:
        """Plotter unit for user value ``u`` (not clipped)."""
        return rounded_units(self.exact(u))

    def user(self, p: int) -> Decimal:
        """User value at plotter unit ``p``."""
        return TRUNCATE.add(self.lo, TRUNCATE.divide(Decimal(p), self.factor))


def rounded_units(v: Decimal) -> int:
    """Whole plotter units of an exact position (far off the paper: a billion)."""
    if abs(v) > 10 ** 9:
        return 10 ** 9 if v > 0 else -(10 ** 9)
    return int(v.to_integral_value(rounding=ROUND_HALF_UP))


def _edge(axis: AxisScale, u: Decimal) -> tuple[int, bool]:
    """The plotter unit for user value u, and whether it lies off the paper.

    Off the paper means below 0 or from 10000 up before rounding; a value that
    only rounds up to 10000 is drawn at 9999 (``plot_clip_edges``: x = 100.01 of
    0..100 is 9999.9999 and is drawn to the edge; -0.01 is off).
    """
    v = axis.exact(u)
    if v < 0:
        return 0, True
    if v >= 10000:
        return FULL_SCALE, True
    return min(rounded_units(v), FULL_SCALE), False


def _clip(p: int) -> tuple[int, bool]:
    if p < 0:
        return 0, True
    if p > FULL_SCALE:
        return FULL_SCALE, True
    return p, False


class Plotter9862A:
    """The 9862A plotter with the 11271B ROM's statements (see module docstring)."""

    def __init__(self, recover: Recover = _fatal) -> None:
        self.recover = recover
        self.sheets: list[list[list[int]]] = [[]]
        self.x = 0
        self.y = 0
        self.pen_down = False
        self.sx: AxisScale | None = None
        self.sy: AxisScale | None = None
        self.ox = Decimal(0)
        self.oy = Decimal(0)
        self.ux = Decimal(0)
        self.uy = Decimal(0)
        self.cell = CharacterCell()
        self._line_spaces = 0       # characters since the last carriage return
        self.lettering = False

    # ----- recording -------------------------------------------------
    @property
    def moves(self) -> list[list[int]]:
        """All pen moves of all sheets, ``[[x, y, pen], ...]`` (oracle format)."""
        return [m for sheet in self.sheets for m in sheet]

    @property
    def used(self) -> bool:
        return any(self.sheets)

    def _move_to(self, x: int, y: int) -> None:
        self.x, self.y = x, y
        self.sheets[-1].append([x, y, int(self.pen_down)])

    def _set_pen(self, down: bool) -> None:
        if down != self.pen_down:
            self.pen_down = down
            self.sheets[-1].append([self.x, self.y, int(down)])

    def read_strobe(self) -> None:
        """A read from the plotter's select code (RBYTE 14, ENTER 14): the 9862A takes the
        read's strobe for a pen-up maneuver, a point at the pen's position with the pen
        raised (firmware probes ``rbyte_codes``, ``stat_busy``, ``enter_plotter``)."""
        self.pen_down = False
        self.sheets[-1].append([self.x, self.y, 0])

    def _move_by(self, dx: int, dy: int) -> None:
        """A relative move; the plotter stops at the paper's lower and left edges."""
        self._move_to(max(0, self.x + dx), max(0, self.y + dy))

    def _need_scale(self) -> tuple[AxisScale, AxisScale]:
        if self.sx is None or self.sy is None:
            raise BasicError(80)
        return self.sx, self.sy

    # ----- SCALE, OFFSET, PEN ----------------------------------------
    def scale(self, xmin: Number, xmax: Number, ymin: Number, ymax: Number) -> None:
        """SCALE: user range onto 0..9999; the user position follows the pen."""
        sx = AxisScale(_dec(xmin), _dec(xmax), self.recover)
        sy = AxisScale(_dec(ymin), _dec(ymax), self.recover)
        self.sx, self.sy = sx, sy
        self.ox = self.oy = Decimal(0)
        self.ux, self.uy = sx.user(self.x), sy.user(self.y)

    def offset(self, x: Number, y: Number) -> None:
        """OFFSET: (x, y) becomes the origin of later PLOTs."""
        self._need_scale()
        self.ox, self.oy = _dec(x), _dec(y)

    def pen(self) -> None:
        """PEN: raise the pen."""
        self._set_pen(False)

    # ----- PLOT, IPLOT -----------------------------------------------
    def plot(self, x: Number, y: Number, pen: Number | None = None) -> None:
        """PLOT x,y[,pen] in user units relative to the OFFSET origin."""
        self._need_scale()
        self._goto_user(TRUNCATE.add(_dec(x), self.ox), TRUNCATE.add(_dec(y), self.oy), pen)

    def iplot(self, dx: Number, dy: Number, pen: Number | None = None) -> None:
        """IPLOT dx,dy[,pen]: relative to the last PLOT/IPLOT target."""
        self._need_scale()
        self._goto_user(TRUNCATE.add(self.ux, _dec(dx)), TRUNCATE.add(self.uy, _dec(dy)), pen)

    def _goto_user(self, ux: Decimal, uy: Decimal, pen: Number | None) -> None:
        sx, sy = self._need_scale()
        (px, cx), (py, cy) = _edge(sx, ux), _edge(sy, uy)
        self.ux, self.uy = ux, uy
        if cx or cy:
            # off the paper: the pen code is not used; the pen goes up to the edge and
            # marks the point there (plot_clip_edges, plot_clip_round, plot_iplot_edges)
            self._set_pen(False)
            self._move_to(px, py)
            self._set_pen(True)
            self._set_pen(False)
            return
        code = None if pen is None else int(_dec(pen).to_integral_value(ROUND_HALF_UP))
        if code is not None and code > 0:
            self._set_pen(code % 2 == 0)
        self._move_to(px, py)
        if code is None:
            self._set_pen(True)
        elif code < 0:
            self._set_pen(code % 2 == 0)

    # ----- axes ------------------------------------------------------
    def xaxis(self, y: Number, tic: Number | None = None,
              start: Number | None = None, end: Number | None = None) -> None:
        """XAXIS y[,tic[,start,end]]: horizontal axis crossing at y."""
        self._axis(True, y, tic, start, end)

    def yaxis(self, x: Number, tic: Number | None = None,
              start: Number | None = None, end: Number | None = None) -> None:
        """YAXIS x[,tic[,start,end]]: vertical axis crossing at x."""
        self._axis(False, x, tic, start, end)

    def _axis(self, horizontal: bool, cross: Number, tic: Number | None,
              start: Number | None, end: Number | None) -> None:
        sx, sy = self._need_scale()
        along, across = (sx, sy) if horizontal else (sy, sx)
        o_along, o_across = (self.ox, self.oy) if horizontal else (self.oy, self.ox)
        c = TRUNCATE.add(_dec(cross), o_across)
        a0 = TRUNCATE.add(along.lo if start is None else _dec(start), o_along)
        a1 = TRUNCATE.add(along.hi if end is None else _dec(end), o_along)
        if _edge(across, c)[1] or _edge(along, a0)[1] or (end is not None and _edge(along, a1)[1]):
            raise BasicError(82)
        pc = across.units(c)
        a1 = self._clamp_user(along, a1)

        def point(a: Decimal) -> tuple[int, int]:
            p = _clip(along.units(a))[0]
            return (p, pc) if horizontal else (pc, p)

        def tic_mark() -> None:
            # a half tic that would leave the paper is not drawn (plot_axis_edges)
            x, y = self.x, self.y
            for d in (TIC_UNITS, -TIC_UNITS, 0):
                tx, ty = (x, y + d) if horizontal else (x + d, y)
                if 0 <= tx <= FULL_SCALE and 0 <= ty <= FULL_SCALE:
                    self._move_to(tx, ty)

        self._set_pen(False)
        self._move_to(*point(a0))
        self._set_pen(True)
        if tic is not None:
            t = _dec(tic)
            if abs(TRUNCATE.multiply(t, along.factor)) < 1:
                # the ROM finds the tics too close only at the second one: a tic at the
                # start, a move to start + tic, a tic there (probe plot_tic_small)
                tic_mark()
                self._move_to(*point(TRUNCATE.add(a0, t)))
                tic_mark()
                raise BasicError(82)
            sign = 1 if a1 >= a0 else -1
            a = a0
            while (a - a0) * sign >= 0 and (a1 - a) * sign >= 0:
                if a != a0:
                    self._move_to(*point(a))
                tic_mark()
                following = TRUNCATE.add(a, t)
                if following == a:          # the tic is below the 12-digit step of the position
                    break
                a = following
        self._move_to(*point(a1))
        self._set_pen(False)

    @staticmethod
    def _clamp_user(axis: AxisScale, u: Decimal) -> Decimal:
        """``u`` limited to the user values of the paper edges."""
        lo, hi = sorted((axis.lo, axis.hi))
        return min(max(u, lo), hi)

    # ----- lettering -------------------------------------------------
    def label_params(self, height: Number | None = None, aspect: Number | None = None,
                     angle_rad: Number | None = None, distortion: Number | None = None) -> None:
        """LABEL (f,height,aspect,angle[,distortion]): set the character cell."""
        if height is None:
            return
        h = _dec(height)
        a = _dec(1 if aspect is None else aspect)
        d = _dec(1 if distortion is None else distortion)
        if abs(h) > SIZE_LIMIT_PCT or a == 0 or abs(h / a * d) > SIZE_LIMIT_PCT:
            raise BasicError(81)
        angle = float(0 if angle_rad is None else angle_rad)
        self.cell = CharacterCell.from_label(h, a, angle, d)

    def label(self, text: str, open_: bool = False) -> None:
        """LABEL list: draw ``text`` from the pen position, then CR LF unless ``open_``.

        Empty text is a LABEL without a list: it only sets the size (the
        oracle's ``LABEL (*,2,2,0,1)`` moves nothing).
        """
        if not text:
            return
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
        """Carriage return (n rounded spaces back) and line feed (one rounded line)."""
        (sx, sy), (lx, ly) = self.cell.space, self.cell.line
        n = self._line_spaces
        self._set_pen(False)
        self._move_by(-lx - n * sx, -ly - n * sy)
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
        if any(abs(q) > 32767 for q in (a * sx, a * sy, b * lx, b * ly,
                                        a * sx + b * lx, a * sy + b * ly)):
            raise BasicError(81)
        self._set_pen(False)
        self._move_by(*self.cell.step(a, b))

    def letter_begin(self) -> None:
        """LETTER: typewriter mode; each key is drawn at once."""
        self.lettering = True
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
                self._draw_char(ch)

    # ----- paper and output ------------------------------------------
    def new_sheet(self) -> None:
        """The operator put in a new sheet of paper."""
        if self.sheets[-1]:
            self.sheets.append([])

    def write(self, outdir: Path) -> None:
        """Write plot.json and the PNG/SVG renderings (nothing if never used)."""
        if not self.used:
            return
        from hp9830.devices import render
        outdir = Path(outdir)
        outdir.mkdir(parents=True, exist_ok=True)
        sheets = [s for s in self.sheets if s]
        doc = {
            "units": "HP 9862A plotter units, 0..9999 on both axes, origin lower left",
            "format": "[x, y, pen]: pen 1 = down while moving to (x, y), 0 = up; "
                      "a pen raise/lower is an entry at the current position",
            "sheet": {"width_in": SHEET_INCHES[0], "height_in": SHEET_INCHES[1],
                      "full_scale": FULL_SCALE},
            "sheets": [len(s) for s in sheets],
            "moves": [m for s in sheets for m in s],
        }
        write_atomic(outdir / "plot.json", (json.dumps(doc) + "\n").encode())
        names = ["plot"] if len(sheets) == 1 else [f"plot-{i}" for i in range(1, len(sheets) + 1)]
        for name, sheet in zip(names, sheets):
            write_atomic(outdir / f"{name}.png", render.png_bytes(sheet))
            write_atomic(outdir / f"{name}.svg", render.svg_text(sheet).encode())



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
``LABEL (f,h,a,angle[,d]) list``   ``label_params(h, a, angle=, unit=, d)``,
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
``label_params`` with ``height=None`` changes nothing; the interpreter passes
the angle with the current DEG/RAD/GRAD mode.  ``letter_key`` takes
one typed character or ``EXECUTE``, ``LEFT``, ``RIGHT``, ``UP``, ``DOWN``,
``SPACE``, ``STOP``.

Geometry (sources in brackets: reference = shared/reference/hp9830-basic.md):

* Plotting area 0..9999 plotter units on each axis, X to the right, Y up,
  origin lower left [reference 5.1, oracle README]; the sheet is about
  15 in × 10 in, so a unit is 0.0015 in across and 0.001 in up [reference 5.1].
* ``SCALE`` maps user units linearly onto 0..9999: factor = 9999/(max-min),
  base = -min·factor, unit = u·factor + base rounded half up, with the
  machine's arithmetic (``plot_axes_4args``: x=100 of -15..215 gives 4999 because
  the factor is 43.4739130434; ``plot_axes_basic``: x=1 of -1..11 gives 1667).
  Its recoverable errors are the machine's: SCALE 5,5,0,1 is ERROR 103 and 100
  and stays in force (see ``AxisScale``).
* Off the paper [``plot_clip``, ``plot_clip_edges``, ``plot_clip_round``,
  ``plot_iplot_edges`` in tests/plotter_firmware]: a PLOT/IPLOT target below 0
  or from 10000 up (before rounding) is moved to the edge with the pen up, and
  the pen is lowered there (a dot), whatever the pen parameter says; the next pen
  statement (PLOT, IPLOT, an axis, LABEL, CPLOT, PEN, LETTER) raises it first, a
  RUN in between does not (``rom_rules/after_errors``).  A target that only
  rounds up to 10000 is drawn to 9999.  IPLOT goes on from the target, not from
  the edge.
* Pen control [card HP11271B_Instructions1, ``plot_pen_rules``]: no parameter =
  lower after the move if up; positive acts before the move, negative after;
  odd raises, even lowers, 0 leaves it.  A pen change is recorded as an entry
  at the current position with the new state; a change to the state the pen is
  already in is not recorded.
* Axes [``plot_axes_*``, ``rom_rules/axis_*``, ``tic_spacing``]: raise; a
  crossing, a given start or a given end off the paper (as for PLOT) is ERROR 82
  [card] (``plot_axis_end_off``; the pen is up by then).  Move to the start (the
  default start, min plus the OFFSET, is not checked: off the paper it is drawn
  from the edge), lower, a tic of +48 and -48 units across the axis and back at
  start + k·tic, a move to the end, raise.  The default end is max, not shifted
  by the OFFSET: the paper's far edge (``rom_rules/run_sections_more``).  The ROM
  steps as if every scale ran upward: a positive tic goes on while its plotter
  unit p - end <= 0, a negative one while p - end >= 0, the difference in 16
  bits.  So a negative tic on an upward scale, or a positive one from a start
  above the end, gives only the tic at the start (``plot_axes_negtic``); on a
  reversed scale a tic running away from the end goes on off the paper until the
  difference leaves 16 bits (23 tics for XAXIS 50,10 of SCALE 100,0), or,
  running off past 9999, until p itself leaves 16 bits: ERROR 81.  A tic off the
  paper is drawn at the edge and the pen goes up after it, for the rest of the
  axis; off means below 0 or from 10000 up before rounding, and the default start
  is the paper's edge taken back to user units, (0 - base)/factor, which can fall
  just below 0 (then the pen goes up after the first tic: ``plot_mix_5`` .. ``_7``).
  A tic from the third on at the same unit as the one before is ERROR 82
  (spacings of 0.5 to 0.9 units stop there, 0.99 does not; the second tic may
  repeat the first), the pen left down.
* Characters: see ``lettering`` (space and line vectors in whole units, strokes
  in tenths of them, each relative move rounded on its own).  The size from
  LABEL stays in force for LABEL, CPLOT and LETTER.  The carriage return goes
  back over the characters drawn since the last one, whatever moved the pen in
  between (an open LABEL line, LETTER keys, CPLOT); LETTER's arrow keys move
  without counting.  It is one relative move in 16 bits: n·S beyond them is ERROR 81,
  the sum with the line wraps, a component from 10000 up is sent as 9999 (``_cr_lf``).
  A LABEL (*) line is built in the display buffer PRINT and DISP use, so its zones
  count from what an open DISP or PRINT line holds (``roms/plotter.label_line``).  Relative moves are recorded as sent beyond 9999
  (``plot_label_format`` has moves at x = 10667) but stop at 0 on each axis, as
  the plotter (GO9800's 9862A, the oracle's recorder) does; the renderer clips
  the rest at the paper edge.  Not modelled: that plotter's pen-colour escape (a pen-up
  move to x = 9999, y < 16 selects colour y and does not move; colour 0 keeps the pen
  up for good), which no real 9862A has (tests/plotter_firmware/README.md).
* ERROR 81 [card]: a part of the line or space vector (distortion included) over
  3072 units (about 18.4 % of 10000/0.6), each part checked before it is set
  (``label_params``);
  an aspect of 0 is the machine's ERROR 103 and 100, then 81; a CPLOT move too large for the
  ROM's 16-bit arithmetic (see ``cplot``).  LABEL with a size and CPLOT raise
  the pen before they check.
* OFFSET also shifts the axes' crossing, start and a given end
  (``plot_scale_offset``: after OFFSET 20,20, XAXIS 0,10 runs from 2000 to 9999).
* IPLOT is relative to the last PLOT/IPLOT target, even one off the paper, not
  to where a LABEL or CPLOT left the pen (``plot_iplot_edges``); after an axis, to
  its start on the crossing, or with tics to the first tic past its end
  (``plot_axis_iplot``); an axis stopped by an error leaves what it had set
  (``_axis``).  Each OFFSET takes the OFFSET that was in force off the reference
  (``rom_rules/offset_iplot``).
* RUN forgets the scale, the OFFSET, the character size and the carriage
  return's count (``run_reset``); the pen stays where and as it is.
"""
from __future__ import annotations

import json
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path

from hp9830.devices.lettering import CharacterCell
from hp9830.devices.plotter_labels import INT16_MAX, LabelWriting, Number, _dec
from hp9830.devices.plotter_scale import FULL_SCALE, AxisScale, clip, edge, int16
from hp9830.machine.errors import BasicError
from hp9830.numbers import ArithmeticUnit
from hp9830.outfiles import write_atomic


SELECT_CODE = 14
TIC_UNITS = 48
SHEET_INCHES = (15.0, 10.0)

#: the mainframe's 12-digit arithmetic truncates (oracle: 2/3-0.666666666667 = -1E-12)


class Plotter9862A(LabelWriting):
    """The 9862A plotter with the 11271B ROM's statements (see module docstring)."""

    def __init__(self, arith: ArithmeticUnit | None = None) -> None:
        #: the machine's arithmetic (its recoverable errors halt the machine after the
        #: statement); a plotter of its own has one of its own
        self.arith = arith if arith is not None else ArithmeticUnit()
        self.raise_pending = False  # the pen is down on a dot at the edge of the paper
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

    def _settle(self) -> None:
        """A pen statement begins: the pen left down on a dot at the paper's edge goes up
        (a RUN in between forgets it: ``rom_rules/after_errors``)."""
        if self.raise_pending:
            self.raise_pending = False
            self._set_pen(False)

    def _need_scale(self) -> tuple[AxisScale, AxisScale]:
        if self.sx is None or self.sy is None:
            raise BasicError(80)
        return self.sx, self.sy

    # ----- SCALE, OFFSET, PEN ----------------------------------------
    def scale(self, xmin: Number, xmax: Number, ymin: Number, ymax: Number) -> None:
        """SCALE: user range onto 0..9999."""
        sx = AxisScale(_dec(xmin), _dec(xmax), self.arith)
        sy = AxisScale(_dec(ymin), _dec(ymax), self.arith)
        self.sx, self.sy = sx, sy
        self.ox = self.oy = Decimal(0)
        # IPLOT's reference is (xmin, ymin), wherever the pen is; a pen left down on a
        # dot at the edge stays down (rom_rules/tic_limits, scale_mapping)
        self.ux, self.uy = sx.lo, sy.lo
        self.raise_pending = False

    def run_reset(self) -> None:
        """RUN: the scale and OFFSET are gone (PLOT, IPLOT, OFFSET and the axes are
        ERROR 80 until a SCALE), the character size is the power-on one, the carriage
        return counts from here; the pen stays as it is, even down on a dot at the
        edge (``rom_rules/run_sections``, ``after_errors``)."""
        self.sx = self.sy = None
        self.ox = self.oy = Decimal(0)
        self._line_spaces = 0
        self.cell = CharacterCell()
        self.raise_pending = False

    def offset(self, x: Number, y: Number) -> None:
        """OFFSET: (x, y) becomes the origin of later PLOTs."""
        self._need_scale()
        # IPLOT's reference loses the OFFSET that was in force (firmware probe
        # rom_rules/offset_iplot: PLOT 0,12.25 under OFFSET 0,-64, OFFSET 0,-1.2,
        # OFFSET 0,-61.01, IPLOT 0,-79.73 goes to 12.25 + 1.2 - 79.73)
        self.ux, self.uy = self.arith.sub(self.ux, self.ox), self.arith.sub(self.uy, self.oy)
        self.ox, self.oy = _dec(x), _dec(y)

    def pen(self) -> None:
        """PEN: raise the pen."""
        self._settle()
        self._set_pen(False)

    # ----- PLOT, IPLOT -----------------------------------------------
    def plot(self, x: Number, y: Number, pen: Number | None = None) -> None:
        """PLOT x,y[,pen] in user units relative to the OFFSET origin."""
        self._need_scale()
        self._settle()
        self._goto_user(self.arith.add(_dec(x), self.ox), self.arith.add(_dec(y), self.oy), pen)

    def iplot(self, dx: Number, dy: Number, pen: Number | None = None) -> None:
        """IPLOT dx,dy[,pen]: relative to the last PLOT/IPLOT target."""
        self._need_scale()
        self._settle()
        self._goto_user(self.arith.add(self.ux, _dec(dx)), self.arith.add(self.uy, _dec(dy)), pen)

    def _goto_user(self, ux: Decimal, uy: Decimal, pen: Number | None) -> None:
        sx, sy = self._need_scale()
        (px, cx), (py, cy) = edge(sx, ux), edge(sy, uy)
        self.ux, self.uy = ux, uy
        if cx or cy:
            # off the paper: the pen code is not used; the pen goes up to the edge and
            # marks the point there (plot_clip_edges, plot_clip_round, plot_iplot_edges)
            self._set_pen(False)
            self._move_to(px, py)
            self._set_pen(True)
            self.raise_pending = True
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
    def _paper_start(self, along: AxisScale) -> Decimal:
        """An axis's default start: the paper's edge 0 taken back to user units,
        (0 - base)/factor in the machine's arithmetic (a unit's last digit from the
        scale's minimum, which may put it just off the paper: plot_mix_5 .. _7)."""
        return self.arith.div(self.arith.sub(Decimal(0), along.base), along.factor)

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
        self._settle()
        along, across = (sx, sy) if horizontal else (sy, sx)
        o_along, o_across = (self.ox, self.oy) if horizontal else (self.oy, self.ox)
        c = self.arith.add(_dec(cross), o_across)
        a0 = self.arith.add(self._paper_start(along) if start is None else _dec(start), o_along)
        # the default end is the scale's maximum, not shifted by the OFFSET: the paper's
        # far edge (rom_rules/run_sections_more)
        a1 = along.hi if end is None else self.arith.add(_dec(end), o_along)
        # the pen goes up first; then a crossing, a given start or a given end off the
        # paper is ERROR 82 (the default start is not checked: a reversed scale with an
        # OFFSET starts off the paper, drawn from the edge)
        self._set_pen(False)
        # IPLOT's reference takes the start, which is checked, a given end, which is
        # checked, then the crossing, which is checked (firmware probe
        # rom_rules/offset_iplot: after XAXIS 150,10 is ERROR 82 IPLOT goes on from
        # (0, 150); after YAXIS 30,10,-20,50 from the x before and y = -20; after
        # XAXIS 30,10,20,120 from x = 120 and the y before)
        def refer(along_value: Decimal | None = None, across_value: Decimal | None = None) -> None:
            if along_value is not None:
                if horizontal:
                    self.ux = along_value
                else:
                    self.uy = along_value
            if across_value is not None:
                if horizontal:
                    self.uy = across_value
                else:
                    self.ux = across_value

        refer(along_value=a0)
        if start is not None and edge(along, a0)[1]:
            raise BasicError(82)
        if end is not None:
            refer(along_value=a1)
            if edge(along, a1)[1]:
                raise BasicError(82)
        refer(across_value=c)
        if edge(across, c)[1]:
            raise BasicError(82)
        pc = across.units(c)

        def point(a: Decimal) -> tuple[int, int]:
            p = clip(along.units(a))[0]
            return (p, pc) if horizontal else (pc, p)

        def tic_mark(p: int, a: Decimal) -> None:
            # a half tic that would leave the paper is not drawn (plot_axis_edges); after
            # a tic off the paper (drawn at the edge) the pen goes up (rom_rules/axis_*)
            x, y = self.x, self.y
            for d in (TIC_UNITS, -TIC_UNITS, 0):
                tx, ty = (x, y + d) if horizontal else (x + d, y)
                if 0 <= tx <= FULL_SCALE and 0 <= ty <= FULL_SCALE:
                    self._move_to(tx, ty)
            if not 0 <= p <= FULL_SCALE or edge(along, a)[1]:
                self._set_pen(False)

        self._move_to(*point(a0))
        self._set_pen(True)
        # IPLOT goes on from the axis: its start, or, with tics, the first tic past the
        # end (the one the ROM stepped to and stopped at), on the crossing, OFFSET
        # included (firmware probe plot_axis_iplot)
        base = a0
        if tic is not None:
            t = _dec(tic)
            p = along.units(a0)
            tic_mark(p, a0)
            p_end = clip(along.units(a1))[0]
            a, k = a0, 0
            while True:
                a, k, before = self.arith.add(a, t), k + 1, p
                p = along.units(a)
                if abs(p) > INT16_MAX:      # the pen goes up first (rom_rules/tic_limits)
                    self._set_pen(False)
                    refer(along_value=a)
                    raise BasicError(81)
                # the ROM steps toward the end as if the scale ran upward: a positive tic
                # goes on while end - p >= 0, a negative one while p - end >= 0, the
                # difference taken in 16 bits (so a tic running off below the paper of a
                # reversed scale stops when the difference passes 32767)
                if (t > 0 and int16(p_end - p) < 0) or (t < 0 and int16(p - p_end) < 0):
                    base = a
                    break
                # a tic from the third on at the unit of the one before: ERROR 82 (the
                # second may repeat the first: rom_rules/run_sections, tic_spacing)
                if k >= 2 and p == before:
                    refer(along_value=a)    # IPLOT goes on from this tic (offset_iplot)
                    raise BasicError(82)
                self._move_to(*point(a))
                tic_mark(p, a)
        self._move_to(*point(a1))
        self._set_pen(False)
        self.ux, self.uy = (base, c) if horizontal else (c, base)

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
            png, svg = render.sheet_files(sheet)
            write_atomic(outdir / f"{name}.png", png)
            write_atomic(outdir / f"{name}.svg", svg.encode())



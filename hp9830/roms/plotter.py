"""The 11271B Plotter Control ROM: SCALE, XAXIS, YAXIS, PLOT, IPLOT, CPLOT, OFFSET, PEN,
LETTER and LABEL, driving the 9862A plotter at select code 14.

The statements register themselves with the machine's compiler when this module is
imported.  The plotter is switched on by the first plotter statement of a run (a machine
that never plots has no sheet to write).  LABEL lays its list out as PRINT does, in 72
columns, but the plotter's line does not break; LETTER is typewriter mode, driven by the
keyboard until STOP (or CONT) ends it.
"""
from __future__ import annotations

from decimal import Decimal

from ..devices.keyboard import Keyboard
from ..devices.display import display_form
from ..devices.plotter import Plotter9862A
from ..language import ast
from ..machine.compiler import ROM_STATEMENTS, Compiler, Op
from ..machine.device_statements import KeyboardWait
from ..machine.errors import BasicError
from ..machine.format_spec import format_label, write_lines
from ..machine.formatting import PrintLayout


def require_plotter(machine) -> Plotter9862A:
    """The machine's plotter, switched on at its first use."""
    if machine.plotter is None:
        machine.plotter = Plotter9862A(machine.arith)
    return machine.plotter


#: what a plotter statement lets pass on the machine's clock (the pen's travel: an
#: estimate, long enough for the printer to finish a line: ``extio/stat_busy``)
PLOTTER_STATEMENT_MS = 300


def plotter_call(machine, keyword: str, args: list[Decimal]) -> None:
    """SCALE, XAXIS, YAXIS, PLOT, IPLOT, CPLOT, OFFSET, PEN with their evaluated operands;
    LETTER enters typewriter mode."""
    p = require_plotter(machine)
    machine.clock_ms += PLOTTER_STATEMENT_MS
    if keyword == "LETTER":
        letter_mode(machine, p)
        return
    getattr(p, _PLOTTER_METHODS[keyword])(*args)


#: the plotter's method for each statement
_PLOTTER_METHODS = {"SCALE": "scale", "XAXIS": "xaxis", "YAXIS": "yaxis", "PLOT": "plot",
                    "IPLOT": "iplot", "CPLOT": "cplot", "OFFSET": "offset", "PEN": "pen"}


def label(machine, params: list[Decimal], spec, items, line: int | None = None) -> None:
    """LABEL (f,h,a,t,d) list: the character size, aspect, angle and distortion first, then
    the text lettered from the pen's place (``line``: the statement's line number, for the
    message of a recoverable error the display buffer gets)."""
    p = require_plotter(machine)
    machine.print_line_number = line
    if params:
        height, aspect, angle = params[:3]
        distortion = params[3] if len(params) > 3 else None
        p.label_params(height=height, aspect=aspect, distortion=distortion,
                       angle=angle, unit=machine.arith.angle)
    if spec is None:
        text, ends_open = label_line(machine, items, p)
    elif items and not spec.has_field:
        # through a FORMAT with no numeric field: its literals, then the list as PRINT
        # lays it out from a fresh buffer, which the display shows, as WRITE does
        # (plot_label_string_format; tests/firmware/writing/write_no_field)
        lines: list[str] = []
        layout = PrintLayout(width=72, emit=lines.append)
        layout.end(machine.place_items(layout, items))
        text = "".join(lines + ([layout.pending] if layout.pending else []))
        machine.display.show(display_form(text.split("\n")[-1]))
        text = "\n".join(write_lines(spec, [])) + text
        ends_open = False
    else:
        text = format_label(spec, [value() for _, value, _ in items])
        ends_open = False           # a FORMAT LABEL leaves the display as it was
    p.label(text, open_=ends_open, listed=bool(items))


def label_line(machine, items, p: Plotter9862A) -> tuple[str, bool]:
    """LABEL (*) list: the list laid out in the display buffer, the one PRINT and DISP
    build their lines in, from the column a DISP, PRINT or LABEL left open (``;`` ``,``):
    after ``LABEL "AB",`` ``DISP "XY";`` the next LABEL item stands in column 17 of the
    buffer, and its ',' pads to column 30; after ``PRINT 1;`` one stands in column 6
    (firmware probes rom_rules/label_cr_columns, label_cr_buffer).  The plotter gets the
    characters the LABEL adds, padding included, the printer none; where the buffer's
    line passes 72 columns it starts again, but the plotter's line does not break
    (plot_label_long).  A recoverable error of the statement (in its size or an item)
    writes its message and two blanks into the buffer, as in DISP, and the list goes on
    from there: the display shows the message, then the buffer (``ERROR 103 IN LINE 30
    9.99999E+`` for ``LABEL (*)"A";1/0;"B"``); the plotter gets the padding the
    list then makes (``LABEL (*)"C",LGT(0),"D"``: the ',' after the number pads from column 34
    to 45).  The items are drawn as they are laid out: an error that ends the program
    leaves the ones before it on the paper (firmware probe ``label_recoverable``).
    Returns the plotter's text and whether the line stays open."""
    if not items:
        # a LABEL without a list leaves an open line as it is, else shows an empty line
        # (plot_label_display_a, _c, _g)
        if not machine.disp_open:
            machine.close_disp_line()
            machine.display.show("")
        return "", False
    if not machine.disp_open:
        machine.close_disp_line()
    layout = machine.disp_layout
    sent: list[str] = []
    layout.route(72, lambda _: None, sent.append)
    machine.error_into_buffer(layout)               # an error of the size part
    try:
        ends_open = machine.place_items(layout, items, before_number=machine.error_into_buffer)
    except BasicError:
        p.label("".join(sent), open_=True, listed=True)
        raise
    shown = machine.print_error_display = layout.pending
    if ends_open:
        # the line is the LABEL's now: a PRINT line it continued stays open on the
        # printer at END, as after a DISP (``PRINT "T";`` ``LABEL "U";`` ``END``)
        machine.disp_open, machine.disp_owner = True, "label"
    else:
        layout.end(False)
        machine.close_disp_line()
    machine.display.show(shown)
    return "".join(sent), ends_open


def letter_mode(machine, p: Plotter9862A) -> None:
    """LETTER: each key the operator presses is drawn, until STOP or CONT."""
    machine.close_disp_line()
    machine.display.show(machine.display.text + "?")
    p.letter_begin()
    keyboard: Keyboard = machine.keyboard
    while True:
        action = keyboard.next("letter")
        if action is None:
            raise KeyboardWait("waiting in LETTER mode, and the keyboard script has no more keys")
        if action.kind == "paper":
            p.new_sheet()
        elif action.kind == "chars":
            for ch in action.text:
                p.letter_key(ch)
        elif action.kind in ("value", "type"):
            for ch in action.text:
                p.letter_key(ch)
            p.letter_key("EXECUTE")
        elif action.kind == "keys":
            for k in action.keys:
                if k == "STOP":
                    return
                p.letter_key(k)
        elif action.kind == "cont":
            return


# -- the statements, compiled --------------------------------------------------------------
def _plotter_call(compiler: Compiler, index: int, st: ast.PlotterCall) -> Op:
    args = [compiler.x.number(a) for a in st.args]
    m, keyword = compiler.m, st.keyword
    return lambda: plotter_call(m, keyword, [a() for a in args])


def _label(compiler: Compiler, index: int, st: ast.Label) -> Op:
    params = [compiler.x.number(p) for p in st.params]
    items = compiler.print_items(st.items)
    spec = compiler.format_spec(st.format_line)
    m = compiler.m
    number = compiler.line_number(index)
    return lambda: label(m, [p() for p in params], spec(), items, number)


ROM_STATEMENTS.update({ast.PlotterCall: _plotter_call, ast.Label: _label})

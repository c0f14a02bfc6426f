"""The 11272B Extended I/O ROM: ROT, INOR, BIAND (16-bit words), STAT, RBYTE, the PRINT
items SPA, LIN, WBYTE, and the statements ENTER, OUTPUT, CMD.

Values go to 16-bit words as the ROM converts them: rounded to an integer (half away
from zero: ``ROT(3.7,1)`` rotates 4, ``INOR(2.5,1)`` is 3), negative numbers in two's
complement, a number outside -32768..32767 becomes the word 100000 octal (``INOR(65535,1)``
is -32767); results are read back as signed words.  ``ROT(v,n)`` rotates right n places
(a count below 1 leaves the word as it is: ``ROT(6,-1)`` is 6; a count outside -32767..32767,
``ROT(1,32768)``, is ERROR 4).

This machine has the printer (select code 15) and the plotter (14) on its bus and no
HP-IB interface.  Select codes outside 1..15 are ERROR 43.  STAT reads each code's
status (``STATUS``).  RBYTE, ENTER and OUTPUT of a code with nothing on it, and every
CMD, wait for ever (``DeviceHang``: the firmware shows a blank display and never comes
back); RBYTE 15 reads 11 and ENTER 15 reads bytes 0 until ERROR 2 (each read sends the
printer a byte 0); ENTER 14 stops with ERROR 83; OUTPUT 14 is taken without effect.
"""
from __future__ import annotations

from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal

from ..language import ast
from ..machine.compiler import ROM_STATEMENTS, Compiler
from ..machine.device_statements import PRINT_CONTROLS, PRINTER_SELECT_CODE
from ..machine.errors import BasicError, DeviceHang
from ..machine.expressions import ROM_FUNCTIONS
from ..machine.formatting import PrintLayout
from .plotter import require_plotter

WORD = 0x10000
OVERFLOW_WORD = 0x8000


def to_word(value: Decimal) -> int:
    """A number as the ROM's 16-bit word (two's complement)."""
    n = int(value.to_integral_value(rounding=ROUND_HALF_UP))
    if not -0x8000 <= n <= 0x7FFF:
        return OVERFLOW_WORD
    return n % WORD


def from_word(word: int) -> Decimal:
    """A 16-bit word read back as a signed number."""
    return Decimal(word - WORD if word & 0x8000 else word)


def rot(machine, value: Decimal, places: Decimal) -> Decimal:
    """ROT(v,n): the word of v rotated right n places (n taken modulo 16; n < 1 leaves it
    as it is); a count outside -32767..32767 is ERROR 4 (firmware probe ``bit_edges``:
    ``ROT(1,-32768)``, ``ROT(1,32767.5)`` too)."""
    word = to_word(value)
    n = int(places.to_integral_value(rounding=ROUND_HALF_UP))
    if not -0x7FFF <= n <= 0x7FFF:
        raise BasicError(4)
    if n > 0:
        n %= 16
        word = ((word >> n) | (word << (16 - n))) & 0xFFFF
    return from_word(word)


def inor(machine, a: Decimal, b: Decimal) -> Decimal:
    return from_word(to_word(a) | to_word(b))


def biand(machine, a: Decimal, b: Decimal) -> Decimal:
    return from_word(to_word(a) & to_word(b))


# -- the bus: what each select code answers ---------------------------------------------------
PLOTTER_SELECT_CODE = 14
#: STAT of each select code of this machine (firmware probes ``stat_codes``): the printer
#: (15) ready, the plotter (14), and the mainframe's own codes 10 and 12; the other codes
#: from 1 to 13 read 0
STATUS = {10: 11, 12: 1, PLOTTER_SELECT_CODE: 3, PRINTER_SELECT_CODE: 1}
#: the plotter after a PLOT left its pen down (``stat_busy``)
PLOTTER_PEN_DOWN_STATUS = 10
#: RBYTE 15: the printer's data lines read 11 (the read's strobe sends it a byte 0)
PRINTER_BYTE = 11
#: ENTER from the printer: the record never ends; after this many bytes (each read sends
#: a byte 0 to the printer) the record is past the end of memory, ERROR 2 -- measured,
#: the same with 4000 words more in use (``enter_printer``), fewer with a FORMAT
ENTER_PRINTER_BYTES = 30061
ENTER_PRINTER_BYTES_FORMATTED = 30043
#: ENTER from the plotter: ten reads (each reported by the plotter as a point), then
#: ERROR 83 (more than ten blanks in a row)
ENTER_PLOTTER_READS = 10


def select_code(value: Decimal) -> int:
    """A select code: 1 to 15, else ERROR 43."""
    n = int(value.to_integral_value(rounding=ROUND_HALF_UP))
    if not 1 <= n <= 15:
        raise BasicError(43)
    return n


def no_answer(n: int) -> DeviceHang:
    return DeviceHang(f"select code {n} has no device, the firmware waits for it for ever")


#: what one status read lets pass on the machine's clock (a program polling
#: ``IF STAT 15=0 THEN ...`` sees the printer ready again after some 70 reads)
STATUS_READ_MS = 4


def stat(machine, select: Decimal) -> Decimal:
    """STAT sc: the status of the interface at sc; the printer reads 0 while it prints a
    line (``stat_busy``: just after a PRINT, 1 again after WAIT 1000 or a PLOT)."""
    n = select_code(select)
    machine.clock_ms += STATUS_READ_MS
    if n == PRINTER_SELECT_CODE and not machine.printer.ready():
        return Decimal(0)
    if n == PLOTTER_SELECT_CODE and machine.plotter is not None and machine.plotter.pen_down:
        return Decimal(PLOTTER_PEN_DOWN_STATUS)
    return Decimal(STATUS.get(n, 0))


def _plotter_strobe(machine) -> None:
    require_plotter(machine).read_strobe()


def rbyte(machine, select: Decimal) -> Decimal:
    """RBYTE sc: one byte read from the device (the printer answers 11, the plotter 0;
    a code with nothing on it never answers)."""
    n = select_code(select)
    if n == PRINTER_SELECT_CODE:
        machine.printer_raw(0, "\0")
        return Decimal(PRINTER_BYTE)
    if n == PLOTTER_SELECT_CODE:
        _plotter_strobe(machine)
        return Decimal(0)
    raise no_answer(n)


# -- PRINT items -------------------------------------------------------------------------
def _whole(value: Decimal) -> int:
    """The integer part of a PRINT item's count or byte (SPA 2.5 is 2 blanks, LIN 2.5 two
    lines, WBYTE 65.5 the byte 65: firmware probes ``spa_lin_edges``, ``output_forms``),
    unlike the rounding of ROT, INOR and BIAND."""
    return int(value.to_integral_value(rounding=ROUND_DOWN))


def _count(value: Decimal) -> int:
    return max(0, _whole(value))


def spa(layout: PrintLayout, value: Decimal) -> None:
    """SPA n: the carriage moves n blanks on (n < 1: not at all); past the end of the line
    the line is printed and the next item begins a new one.  A ',' or ';' after SPA does
    not move the carriage further (``"X",SPA 2,"Y"`` puts Y in column 17)."""
    n = _count(value)
    if layout.column + n > layout.width:
        layout.terminate()
    else:
        layout.string(" " * n)
    layout.hold_separator()


def lin(layout: PrintLayout, value: Decimal) -> None:
    """LIN n: n > 0 ends the line (carriage return and line feed), then n-1 empty lines;
    LIN 0 is the carriage return alone (the line goes on from column 0); a negative n
    feeds |n| lines with the carriage left in its column (firmware probes
    ``spa_lin_edges``, ``lin_carriage``)."""
    n = _whole(value)
    if n > 0:
        for _ in range(n):
            layout.terminate()
    elif n == 0:
        layout.carriage_return()
    else:
        for _ in range(-n):
            layout.line_feed()
    layout.hold_separator()


def wbyte(layout: PrintLayout, value: Decimal) -> None:
    """WBYTE n: the byte (the low 8 bits of n's integer part) goes to the printer as it is,
    where the carriage stands; it takes no column and is not echoed on the display, and
    from a DISP list it goes to the printer too (firmware probes ``wbyte_codes``,
    ``spa_lin_edges``: ``DISP "T";WBYTE 65`` puts the A before the next printed line)."""
    layout.send_raw(chr(to_word(Decimal(_whole(value))) & 0xFF))
    layout.hold_separator()             # "A";WBYTE 66,"C" prints ABC (wbyte_column)


# -- statements -----------------------------------------------------------------------------
def _output(compiler: Compiler, index: int, st: ast.IoStatement):
    """OUTPUT (15,f)list is WRITE to the printer; ENTER needs a device this machine lacks.
    A conversion table must be a dimensioned array: when RUN prepares the program an
    undeclared one is ERROR 38."""
    if st.table is not None and st.table not in compiler.m.arrays:
        raise BasicError(38)
    m = compiler.m
    select = compiler.x.number(st.select_code)
    if st.keyword == "ENTER":
        formatted = st.format_line is not None

        def enter() -> None:
            n = select_code(select())
            if n == PRINTER_SELECT_CODE:
                count = ENTER_PRINTER_BYTES_FORMATTED if formatted else ENTER_PRINTER_BYTES
                m.printer_raw(0, "\0" * count)
                raise BasicError(2)
            if n == PLOTTER_SELECT_CODE:
                for _ in range(ENTER_PLOTTER_READS):
                    _plotter_strobe(m)
                raise BasicError(83)
            raise no_answer(n)
        return enter
    write = compiler.statement(index, ast.Write(st.select_code, st.format_line, tuple(st.items)))

    def output() -> None:
        n = select_code(select())
        if n == PLOTTER_SELECT_CODE:
            return None                 # the plotter takes the bytes and draws nothing
        if n != PRINTER_SELECT_CODE:
            raise no_answer(n)
        return write()
    return output


def _cmd(compiler: Compiler, index: int, st: ast.Cmd):
    def cmd() -> None:
        # HP-IB commands go to the bus interface, which this machine does not have
        raise DeviceHang("CMD: no HP-IB interface answers, the firmware waits for ever")
    return cmd


ROM_FUNCTIONS.update({"ROT": rot, "INOR": inor, "BIAND": biand, "STAT": stat, "RBYTE": rbyte})
PRINT_CONTROLS.update({"SPA": spa, "LIN": lin, "WBYTE": wbyte})
ROM_STATEMENTS.update({ast.IoStatement: _output, ast.Cmd: _cmd})
__all__ = ["to_word", "from_word", "rot", "inor", "biand", "spa", "lin", "wbyte", "PRINTER_SELECT_CODE"]

"""The 11272B Extended I/O ROM: ROT, INOR, BIAND (16-bit words), STAT, RBYTE, the PRINT
items SPA, LIN, WBYTE, and the statements ENTER, OUTPUT, CMD.

Values go to 16-bit words as the ROM converts them: rounded to an integer (half away
from zero: ``ROT(3.7,1)`` rotates 4, ``INOR(2.5,1)`` is 3), negative numbers in two's
complement, a number outside -32768..32767 becomes the word 100000 octal (``INOR(65535,1)``
is -32767); results are read back as signed words.  ``ROT(v,n)`` rotates right n places
(a count below 1 leaves the word as it is: ``ROT(6,-1)`` is 6).

This machine has the printer (select code 15) and the plotter (14) on its bus and no
HP-IB instrument: ENTER, CMD, STAT and RBYTE of any other select code are ERROR 43.
"""
from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal

from ..language import ast
from ..machine.compiler import ROM_STATEMENTS, Compiler
from ..machine.device_statements import PRINT_CONTROLS, PRINTER_SELECT_CODE
from ..machine.errors import BasicError
from ..machine.expressions import ROM_FUNCTIONS
from ..machine.formatting import PrintLayout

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
    word = to_word(value)
    n = int(places.to_integral_value(rounding=ROUND_HALF_UP))
    if n > 0:
        n %= 16
        word = ((word >> n) | (word << (16 - n))) & 0xFFFF
    return from_word(word)


def inor(machine, a: Decimal, b: Decimal) -> Decimal:
    return from_word(to_word(a) | to_word(b))


def biand(machine, a: Decimal, b: Decimal) -> Decimal:
    return from_word(to_word(a) & to_word(b))


def _no_device(machine, select: Decimal) -> Decimal:
    raise BasicError(43)


# -- PRINT items -------------------------------------------------------------------------
def _count(value: Decimal) -> int:
    return max(0, int(value.to_integral_value(rounding=ROUND_HALF_UP)))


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
    """LIN n: the line ends, then |n|-1 empty lines; the next item starts a fresh line."""
    n = abs(int(value.to_integral_value(rounding=ROUND_HALF_UP)))
    for _ in range(n):
        layout.terminate()
    layout.hold_separator()


def wbyte(layout: PrintLayout, value: Decimal) -> None:
    """WBYTE n: the byte n itself goes into the line."""
    layout.string(chr(to_word(value) & 0xFF))


# -- statements -----------------------------------------------------------------------------
def _output(compiler: Compiler, index: int, st: ast.IoStatement):
    """OUTPUT (15,f)list is WRITE to the printer; ENTER needs a device this machine lacks.
    A conversion table must be a dimensioned array: when RUN prepares the program an
    undeclared one is ERROR 38."""
    if st.table is not None and st.table not in compiler.m.arrays:
        raise BasicError(38)
    if st.keyword == "ENTER":
        select = compiler.x.number(st.select_code)

        def enter() -> None:
            select()
            raise BasicError(43)
        return enter
    write = ast.Write(st.select_code, st.format_line, tuple(st.items))
    return compiler.statement(index, write)


def _cmd(compiler: Compiler, index: int, st: ast.Cmd):
    def cmd() -> None:
        raise BasicError(43)            # no HP-IB interface on this machine's bus
    return cmd


ROM_FUNCTIONS.update({"ROT": rot, "INOR": inor, "BIAND": biand,
                      "STAT": _no_device, "RBYTE": _no_device})
PRINT_CONTROLS.update({"SPA": spa, "LIN": lin, "WBYTE": wbyte})
ROM_STATEMENTS.update({ast.IoStatement: _output, ast.Cmd: _cmd})
__all__ = ["to_word", "from_word", "rot", "inor", "biand", "spa", "lin", "wbyte", "PRINTER_SELECT_CODE"]

"""The cassette statements at run time (programs and keyboard alike).

STORE n / LOAD n: the program as the machine holds it in memory (``program_words``);
STORE DATA n,A / LOAD DATA n,A: a variable's or an array's numbers, four words each,
row by row; MARK, FIND, REWIND, TLIST (its table on the printer, from where the tape
stands).  The drive is ``machine.cassette`` (``None``: no cassette, ERROR 58).
Errors are the firmware's: 56 wrong file / not found, 58 cassette status, 59 checksum,
60 file too small, 62 wrong file type.
"""
from __future__ import annotations

from typing import Callable

from ..devices import cassette as tape
from ..devices.cassette import CassetteDrive, CassetteError
from ..language.cassette_syntax import CassetteStatement
from ..language.listing import list_line
from ..language import ast
from ..language.entry import squeeze
from ..language.parser import parse_program, parse_statement
from ..machine import compiler
from ..machine import program_words as pw
from ..machine.errors import BasicError
from ..machine.storage import NumArray


def drive(machine) -> CassetteDrive:
    d = getattr(machine, "cassette", None)
    if d is None:
        raise BasicError(58)
    return d


def _number(machine, x, expr) -> int:
    value = expr()
    n = int(value)
    if n < 0 or n != value:
        raise BasicError(56)
    return n


def program_file_words(program) -> list[int]:
    """The words of a program held in the emulator (its lines as LIST shows them)."""
    pairs = []
    for line in program.ordered():
        text = list_line(line)
        pairs.append((line.number, text.split(" ", 1)[1] if " " in text else ""))
    return pw.encode_program(pairs)


def load_program_words(words: list[int]):
    """A program file's words -> the program with its decoded lines (those the language
    here knows; a loaded line is not cut to the keyboard's 80 characters)."""
    program = parse_program("")
    for line in pw.split_lines(words):
        stored = loaded_line(line)
        if stored is not None:
            program.lines[line.number] = stored
    return program


def loaded_line(line: "pw.StoredLine"):
    """One stored line as the emulator's program holds it, or None if it cannot."""
    text = pw.decode_line(line)
    statement = text.split(" ", 1)[1] if " " in text else ""
    typed = squeeze(statement)
    try:
        return ast.Line(line.number, parse_statement(typed), typed)
    except BasicError:
        return None


def compile_cassette(comp, index: int, st: CassetteStatement) -> Callable[[], None]:
    """RUN's pass over the program: an array named by STORE DATA / LOAD DATA must be
    dimensioned (ERROR 38, before the program starts)."""
    m = comp.m
    args = [comp.x.number(a) if not isinstance(a, str) else a for a in st.args]
    if st.kind == "DATA" and index >= 0 and any(name not in m.arrays for name in st.arrays):
        if comp is not None and getattr(comp, "keyboard", False) is False and _in_program(m, st):
            raise BasicError(38)

    def run() -> None:
        try:
            execute(m, st, args)
        except CassetteError as err:
            raise BasicError(err.code) from None
        except pw.ProgramWordsError:
            raise BasicError(56) from None
    return run


def _running(m, st) -> bool:
    return any(line.statement is st for line in getattr(m, "lines", []))


def _in_program(m, st) -> bool:
    return any(line.statement is st for line in m.program.lines.values())


def execute(m, st: CassetteStatement, args) -> None:
    d = drive(m)
    kw, kind = st.keyword, st.kind
    number = (lambda: _number(m, None, args[0])) if args else (lambda: 0)
    if kw == "REWIND":
        d.rewind()
    elif kw == "TLIST":
        m.printer.print_line("", echo=False)
        for row in d.tlist():
            m.printer.print_line(row, echo=False)
    elif kw == "FIND":
        d.find(number())
    elif kw == "MARK":
        d.mark(number(), _number(m, None, args[1]))
    elif kw == "STORE" and kind == "DATA":
        n = number()
        d.write(n, tape.DATA_FILE, data_words(m, st.arrays))
    elif kw == "LOAD" and kind == "DATA":
        n = number()
        f = d.read(n, tape.DATA_FILE)
        put_data(m, st.arrays, f.words)
    elif kw == "STORE" and not kind:
        n = number()
        words = program_file_words(m.program)
        lines = m.program.ordered()
        d.write(n, tape.PROGRAM_FILE, words, lines[0].number if lines else 0,
                lines[-1].number if lines else 0)
    elif kw in ("LOAD", "LINK", "MERGE") and not kind:
        n = number()
        f = d.read(n, tape.PROGRAM_FILE)
        loaded = load_program_words(f.words)
        if kw == "LOAD":
            m.program.lines.clear()
            m.scalars.clear()
            m.arrays.clear()
            m.strings.clear()
        m.program.lines.update(loaded.lines)
        if _running(m, st):
            # from a program: the run ends with the new program in memory (starting it
            # at a line, and LINK's keeping of the variables, are not modelled yet)
            raise compiler.Stop(end=True)
    else:
        raise BasicError(62)


def data_words(m, names) -> list[int]:
    out: list[int] = []
    for name in names:
        array = m.arrays.get(name)
        if array is not None:
            values = array.cells
        elif name in m.scalars:
            values = [m.scalars[name]]
        else:
            raise BasicError(40)
        for v in values:
            if v is None:
                raise BasicError(41)
            out += pw.number_words(v)
    if not out:
        raise BasicError(60)
    return out


def put_data(m, names, words: list[int]) -> None:
    values = [pw.words_number(words[i:i + 4]) for i in range(0, len(words) - 3, 4)]
    for name in names:
        array = m.arrays.get(name)
        if array is not None:
            if len(values) > array.capacity:
                raise BasicError(60)
            array.cells[:len(values)] = values
        else:
            if not values:
                raise BasicError(60)
            m.scalars[name] = values[0]


compiler.ROM_STATEMENTS[CassetteStatement] = compile_cassette

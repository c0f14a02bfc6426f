"""The cassette statements at run time (programs and keyboard alike).

STORE n / LOAD n: the program as the machine holds it in memory (``program_words``);
STORE DATA n,A / LOAD DATA n,A: a variable's or an array's numbers, four words each,
row by row; STORE KEY n / LOAD KEY n: the special function keys' programs
(``machine.function_keys``); LOAD BIN n: the binary program, words the emulator keeps
but does not run (STORE BIN is refused when it runs, as the firmware refuses it); MARK, FIND, REWIND, TLIST (its table on the printer,
from where the tape stands).  The drive is ``machine.cassette`` (``None``: no cassette, ERROR 58).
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
from ..machine import program_decoding as pd
from ..machine import program_encoding as pe
from ..machine.common_area import keep_common
from ..machine import program_words as pw
from ..machine.errors import BasicError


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
    return pe.encode_program(pairs)


def key_file_words(keys) -> list[int]:
    """STORE KEY: each defined key as its number, one more than its lines' words, the lines."""
    out: list[int] = []
    for key in keys.defined():
        words = program_file_words(keys.programs[key])
        out += [key_word(key), len(words) + 1] + words
    return out


#: a shifted key's number in a key file: f10 (SHIFT f0) is 0x40, f19 0x49 (keys/k4)
SHIFTED_KEY_WORD = 0x40


def key_word(key: int) -> int:
    return key if key < 10 else SHIFTED_KEY_WORD + key - 10


def file_key(word: int) -> int | None:
    if 0 <= word < 10:
        return word
    if SHIFTED_KEY_WORD <= word < SHIFTED_KEY_WORD + 10:
        return word - SHIFTED_KEY_WORD + 10
    return None


def load_key_words(words: list[int]) -> dict:
    """A key file's words -> key number: its program (ERROR 56 for words that are not keys)."""
    programs = {}
    i = 0
    while i < len(words):
        if i + 1 >= len(words):
            raise pw.ProgramWordsError(f"key file ends inside the key at word {i}")
        key, length = words[i], words[i + 1]
        key = file_key(key)
        if key is None or length < 1 or i + 1 + length > len(words):
            raise pw.ProgramWordsError(f"no key {words[i]:#06x} of {length} words at word {i}")
        programs[key] = load_program_words(words[i + 2:i + 1 + length])
        i += 1 + length
    return programs


def load_program_words(words: list[int]):
    """A program file's words -> the program with its decoded lines (those the language
    here knows; a loaded line is not cut to the keyboard's 80 characters).  The lines of
    a ROM this machine has not are left out; ``missing_rom_line`` is the first of them
    (the firmware's LOAD shows ERROR 1 IN LINE n for it)."""
    program = parse_program("")
    program.missing_rom_line = None
    for line in pd.split_lines(words):
        try:
            stored = loaded_line(line)
        except pw.MissingROMError:
            if program.missing_rom_line is None:
                program.missing_rom_line = line.number
            continue
        if stored is not None:
            program.lines[line.number] = stored
    return program


def loaded_line(line: "pd.StoredLine"):
    """One stored line as the emulator's program holds it, or None if it cannot."""
    text = pd.decode_line(line)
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
    running = _running(m, st)
    d.settle(m.clock_ms if running else None)
    number = (lambda: _number(m, None, args[0])) if args else (lambda: 0)
    if kw == "REWIND":
        # run by a program it starts the tape back (``CassetteDrive.settle``): a TLIST at
        # once lists from where the tape stood, and after a search ran off the end the
        # next tape statement is ERROR 58 (firmware probes tape/data_files/d2, d4-d7)
        if running:
            if d.image is None:
                raise BasicError(58)
            d.begin(d.rewind, m.clock_ms)
        else:
            d.rewind()
    elif kw == "FIND" and running:
        n = number()
        d.find(n, move=False)
        d.begin(lambda: d.find(n), m.clock_ms)
    elif kw == "TLIST":
        rows = d.tlist(to_the_end=running)
        m.printer.print_line("", echo=False)
        for row in rows:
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
        # a file marked but never written holds no words: nothing is loaded and the
        # run goes on (firmware probe tests/tape/data_files/d2)
        f = d.read(n, (tape.DATA_FILE, tape.NULL_FILE))
        put_data(m, st.arrays, f.words)
    elif kw == "STORE" and kind == "KEY":
        n = number()
        words = key_file_words(m.function_keys)
        if not words:
            raise BasicError(60)
        d.write(n, tape.KEY_FILE, words)
    elif kw == "LOAD" and kind == "KEY":
        n = number()
        f = d.read(n, tape.KEY_FILE)
        m.leave_key_mode()
        m.function_keys.replace(load_key_words(f.words))
    elif kw == "STORE" and kind == "BIN":
        # the firmware refuses it when it runs: ERROR 7 with a file number (a binary
        # program in memory or not), ERROR 55 without one (tests/tape/binary)
        raise BasicError(7 if args else 55)
    elif kw == "LOAD" and kind == "BIN":
        n = number()
        f = d.read(n, tape.BINARY_FILE)
        m.binary_program = list(f.words)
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
        at = int(st.args[1]) if len(st.args) > 1 else None
        lines = placed_lines(m.program.lines, loaded.lines, kw, at)
        running = _running(m, st)
        current = next((line.number for line in m.lines if line.statement is st), None)
        m.program.lines.clear()
        m.program.lines.update(lines)
        if kw == "LOAD" and at is None:
            keep_common(m)                  # the COM values stay for the next RUN
            m.scalars.clear()
            m.unset_scalars.clear()
            m.arrays.clear()
            m.strings.clear()
        if loaded.missing_rom_line is not None:
            raise BasicError(1, loaded.missing_rom_line)
        if running:
            raise compiler.ProgramChanged(go_on(m, kw, at, current))
    else:
        raise BasicError(62)


def placed_lines(old: dict, new: dict, keyword: str, at: int | None) -> dict:
    """The program after LOAD / LINK / MERGE n[,line] (``tests/tape/link``): LOAD n and
    LINK n put the file's program in place of the one in memory; with a line number the
    lines from that line on are replaced by the file's, moved so that its first line is
    that line (LINK 1,200 of lines 100, 200, 210 gives 200, 300, 310); MERGE n puts the
    file's lines among those in memory (a line of the same number is replaced)."""
    if at is not None and new:
        shift = at - min(new)
        moved = {number + shift: line for number, line in new.items()}
        new = {number: _renumbered(line, number) for number, line in moved.items()}
    if keyword == "MERGE":
        return {**old, **new}
    if at is None:
        return dict(new)
    return {**{n: line for n, line in old.items() if n < at}, **new}


def _renumbered(line, number: int):
    return line if line.number == number else ast.Line(number, line.statement, line.typed)


def go_on(m, keyword: str, at: int | None, current: int | None) -> int:
    """Prepare the new program for the run and say where it goes on: LOAD n and LINK n
    start it at its first line; with a line number, and MERGE, the run goes on after
    the statement's line.  LINK keeps the variables; LOAD and MERGE clear them."""
    saved = (dict(m.scalars), dict(m.arrays), dict(m.strings)) if keyword == "LINK" else None
    m.load()
    if saved is not None:
        m.scalars.update(saved[0])
        m.arrays.update(saved[1])
        m.strings.update(saved[2])
    if (keyword != "MERGE" and at is None) or current is None:
        return 0
    return next((i for i, line in enumerate(m.lines) if line.number > current), len(m.lines))


#: the four words of a number never set, in a data file as in memory (firmware probe
#: tape/data_files/d5: STORE DATA of A[4] with only A[2] set, LOAD DATA back: B[1] ERROR 40)
UNSET_WORDS = [0x8000] * 4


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
        for v in values:                # an element never set is stored as never set
            out += UNSET_WORDS if v is None else pw.number_words(v)
    if not out:
        raise BasicError(60)
    return out


def put_data(m, names, words: list[int]) -> None:
    values = [None if words[i:i + 4] == UNSET_WORDS else pw.words_number(words[i:i + 4])
              for i in range(0, len(words) - 3, 4)]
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

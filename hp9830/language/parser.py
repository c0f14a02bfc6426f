"""Program text -> AST, with the machine's entry-time checks (``ERROR nn IN LINE mmm``).

The lark grammar (``grammar.lark``) parses a statement; ``statement_builder`` turns the
tree into the AST (expressions in ``expression_builder``, constants in ``literals``, the
ROMs' statements in ``rom_builders`` and ``matrix_plotter_builders``).

``parse_program`` reads a whole program file the way the machine stores typed lines: a
later line with the same number replaces the earlier one, a bare number deletes a line,
and a rejected line is not stored (its error is recorded instead).
"""
from __future__ import annotations

import dataclasses
import re

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from lark import Lark
from lark.exceptions import UnexpectedInput, VisitError

from ..numbers.errors import BasicError
from . import ast
from .advanced2_syntax import is_advanced2_statement, parse_advanced2
from .cassette_syntax import is_cassette_statement, parse_cassette
from .entry import MAX_LINE, split_line
from .expression_builder import NotAnArray
from .rom_builders import parse_command
from .statement_builder import StatementBuilder
from .of_list import read_of_list
from .syntax_errors import diagnose

GRAMMAR = Path(__file__).with_name("grammar.lark")


@lru_cache(maxsize=1)
def lark_parser() -> Lark:
    """The parser that builds trees (``StatementBuilder`` transforms them afterwards)."""
    return _parser(None)


@lru_cache(maxsize=1)
def building_parser() -> Lark:
    """The same parser with ``StatementBuilder`` applied as each rule is reduced: no tree
    is built.  A statement it takes is the one the tree parser and the builder give; for
    a line it refuses, the tree parser finds the error (a builder's error met in an early
    reduction must not hide a syntax error further on)."""
    return _parser(StatementBuilder())


def _parser(transformer) -> Lark:
    return Lark(GRAMMAR.read_text(encoding="utf-8"), parser="lalr", lexer="contextual",
                start=["start", "operand"], cache=True, propagate_positions=False,
                maybe_placeholders=False, transformer=transformer)


@dataclass
class EntryError:
    typed: str
    code: int
    number: int | None

    def message(self) -> str:
        return BasicError(self.code, self.number).message()


@dataclass
class Program:
    lines: dict[int, ast.Line] = field(default_factory=dict)
    entry_errors: list[EntryError] = field(default_factory=list)
    #: lines SECURE has made unlistable (LIST shows their number and ``*``)
    secured: set[int] = field(default_factory=set)
    #: the common area's layout: the items of the COM line typed into the empty memory
    #: (the area is laid out then; LOAD and RUN keep it, SCRATCH empties it)
    common_area: list[ast.DimItem] = field(default_factory=list)

    def store(self, line: ast.Line) -> None:
        """Store a typed line; a COM line into the empty memory lays out the common area."""
        st = line.statement
        if not self.lines and isinstance(st, ast.Dim) and st.keyword == "COM":
            self.common_area = list(st.items)
        self.lines[line.number] = line

    def ordered(self) -> list[ast.Line]:
        return [self.lines[n] for n in sorted(self.lines)]


def parse_program(text: str) -> Program:
    program = Program()
    for raw in text.splitlines():
        enter_line(program, raw)
    return program


#: SECURE typed (with or without a line number; ``SEC`` is taken as the same command)
SECURE_COMMANDS = ("SECURE", "SEC")


def enter_line(program: Program, raw: str) -> None:
    """Store one typed line (END OF LINE), or record why the machine refused it."""
    raw = raw.rstrip("\r\n")
    if not raw.strip():
        return
    typed = split_line(raw)
    if typed.number is None or not 1 <= typed.number <= MAX_LINE:
        program.entry_errors.append(EntryError(typed.typed, 4, None))
        return
    if not typed.text:
        program.lines.pop(typed.number, None)
        return
    if typed.text in SECURE_COMMANDS:       # a command: done at once, the number ignored
        program.secured.update(program.lines)
        return
    try:
        check_storable(typed.text, bool(program.lines))
        statement = parse_statement(typed.text)
    except BasicError as err:
        program.entry_errors.append(EntryError(typed.typed, err.code, typed.number))
        return
    if isinstance(statement, ast.Command):
        return                      # executed when typed (see machine/commands), never stored
    program.store(ast.Line(typed.number, statement, typed.text))


#: a COM line typed while any line is stored (firmware probe tests/firmware/entry/com_rules)
COM_NOT_FIRST = 33


def check_storable(text: str, lines_stored: bool) -> None:
    """The entry rule that depends on what memory holds already: a COM line is taken only
    into an empty program memory (the first line typed after SCRATCH or power-on), else
    ERROR 33 -- a second COM line, one replacing a COM line, one below or above the
    stored lines alike, before its operands are looked at (``COM`` alone is ERROR 33
    then, 26 into an empty memory).  A line of lower number may follow it; RUN then
    finds the COM line not first (``machine/runtime``)."""
    if text.startswith("COM") and lines_stored:
        raise BasicError(COM_NOT_FIRST)


_FRACTION_TARGET = re.compile(r"(GOTO|GOSUB)[0-9]*(\.[0-9]*|E[+-]?[0-9]+)$")


def parse_statement(text: str) -> ast.Statement:
    """Parse one blank-free statement; raise BasicError with the machine's entry error."""
    text = text.replace("\u2191", "^")     # the ↑ key is character 94, in quotes too
    if text.startswith("REM"):
        return ast.Rem(text[3:])
    command = parse_command(text)
    if command is not None:
        return command
    if text.count('"') % 2:
        raise BasicError(20)
    if is_cassette_statement(text):
        return parse_cassette(text, _operand)
    if is_advanced2_statement(text):
        return parse_advanced2(text, parse_operand)
    outside = "".join(text.split('"')[0::2])          # the text outside quotes
    if not outside.isascii() and any(not ch.isascii() and ch != "\u2191" for ch in outside):
        raise BasicError(6 if "=" in text else 5)
    if _FRACTION_TARGET.match(text):
        # GOSUB 20.0: a line number is typed as a whole number, anything else is an
        # expression that wants OF (firmware probe tests/firmware/entry/ee_mutations6)
        raise BasicError(25)
    try:
        return _parse_tree(text)
    except BasicError:
        computed = _computed_jump(text)
        if computed is None:
            raise
        return computed


_COMPUTED = re.compile(r"(GOTO|GOSUB)(.+?)OF(.*)")


def _computed_jump(text: str) -> ast.Statement | None:
    """A GOTO/GOSUB ... OF line whose list the grammar refused, read by the firmware's
    list rules (``of_list``), once its selector is known to be good; None otherwise."""
    m = _COMPUTED.fullmatch(text)
    if m is None:
        return None
    keyword, selector, items = m.groups()
    try:
        statement = _parse_tree(f"{keyword}{selector}OF1")
    except BasicError:
        return None
    lines, bare = read_of_list(selector, items)
    return dataclasses.replace(statement, lines=lines, bare=bare)


def _parse_tree(text: str) -> ast.Statement:
    try:
        return building_parser().parse(text, start="start")
    except (BasicError, UnexpectedInput):
        pass                                # the tree parser names the error
    try:
        tree = lark_parser().parse(text, start="start")
        return StatementBuilder().transform(tree)
    except VisitError as err:
        if isinstance(err.orig_exc, NotAnArray) and err.orig_exc.position is not None:
            raise BasicError(_after_operand_error(text, err.orig_exc.position)) from None
        if isinstance(err.orig_exc, BasicError):
            raise err.orig_exc from None
        raise err.orig_exc
    except UnexpectedInput as err:
        simple = _SIMPLE_BEFORE_BRACKET.search(text)
        if simple is not None and simple.end() < _error_position(err, text) \
                and text[:simple.end()].count('"') % 2 == 0:
            # X=B2(): the simple variable B2 is whole, the bracket after it is no subscript
            raise BasicError(_after_operand_error(text, simple.end())) from None
        raise BasicError(diagnose(text, err, _parses, _prefix_error, _operand_error,
                                  _statement_error)) from None


#: a letter and a digit (a simple variable: no array has such a name) before a bracket
_SIMPLE_BEFORE_BRACKET = re.compile(r"(?<![A-Z])[A-Z][0-9](?=[\[(])")


def _after_operand_error(text: str, position: int) -> int:
    """The entry error of a statement whose complete operand is followed, at
    ``position``, by something no operand may be followed by (the bracket after ``A1``):
    the statement's own error for an unexpected item there, as for a variable name
    (``X=A1[2]`` 7, ``PRINT A1[2]`` 8, ``IF A1[2]=0 THEN 10`` 24, ``X=SIN(A1[2])`` 16;
    firmware probe tests/firmware/entry/ee_zeros_subscripts2)."""
    unexpected = text[:position] + "Q" + text[position + 1:]
    try:
        lark_parser().parse(unexpected, start="start")
    except UnexpectedInput as err:
        return diagnose(unexpected, err, _parses, _prefix_error, _operand_error,
                        _statement_error)
    return 5


def _operand(text: str):
    """One numeric operand of a cassette statement (its entry errors are the expression's)."""
    if not text:
        raise BasicError(6)
    statement = parse_statement("X=" + text)
    if not isinstance(statement, ast.Let) or len(statement.targets) != 1:
        raise BasicError(6)
    return statement.value


def parse_operand(text: str):
    """One expression alone -> its AST.  BasicError 7 when a whole expression is followed
    by more characters; a string where a number belongs is ERROR 18, anything else 6."""
    try:
        return building_parser().parse(text, start="operand")
    except (BasicError, UnexpectedInput):
        pass                                # the tree parser names the error
    try:
        return StatementBuilder().transform(lark_parser().parse(text, start="operand"))
    except VisitError as err:
        if isinstance(err.orig_exc, BasicError):
            raise err.orig_exc from None
        raise err.orig_exc
    except UnexpectedInput as err:
        pos = _error_position(err, text)
        if text[pos:pos + 1] == "$" or text[pos + 1:pos + 2] == "$":
            raise BasicError(18) from None
        if 0 < pos < len(text) and _operand_parses(text[:pos]):
            raise BasicError(7) from None
        raise BasicError(6) from None


def _error_position(err: UnexpectedInput, text: str) -> int:
    token = getattr(err, "token", None)
    if token is not None:
        return len(text) if token.type == "$END" else (token.start_pos or 0)
    return getattr(err, "pos_in_stream", len(text)) or 0


def _operand_parses(text: str) -> bool:
    try:
        StatementBuilder().transform(lark_parser().parse(text, start="operand"))
    except Exception:
        return False
    return True


def _entry_error(parse, text: str) -> int | None:
    """The entry error ``parse`` finds in text (None: it takes it)."""
    try:
        parse(text)
    except BasicError as err:
        return err.code
    return None


def _operand_error(text: str) -> int | None:
    """The entry error of text read as one expression (None: it is one)."""
    return _entry_error(parse_operand, text)


def _statement_error(text: str) -> int | None:
    """The entry error of text typed as a statement (None: it is taken)."""
    return _entry_error(parse_statement, text)


def _parses(text: str) -> bool:
    """Whether text alone would be a complete statement (used to classify errors)."""
    return _prefix_error(text) is None


def _prefix_error(text: str) -> int | None:
    """None when text alone is a complete statement, else the entry error of its own
    (0 when the grammar cannot read it)."""
    try:
        StatementBuilder().transform(lark_parser().parse(text, start="start"))
    except VisitError as err:
        return err.orig_exc.code if isinstance(err.orig_exc, BasicError) else 0
    except Exception:
        return 0
    return None

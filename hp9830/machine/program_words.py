"""A program as the 9830A holds it in memory: 16-bit words, line by line.

This is the form a program file on the cassette holds, word for word, and what the
free-word count after LIST measures (each stored line costs its length word's count).

Line layout
-----------
``[line number] [statement code << 8 | length] [word] ...``: the length counts every
word of the line, the line-number word included.  The statement code is the number
of the statement in the table of the ROM that executes it; the ROM is named by the
operator field of the line's first expression word (``START`` codes below: 5 the
mainframe, 2 the String ROM, 3 the Matrix ROM, 4 the Plotter ROM, 6 the cassette
statements, 9 Advanced Programming I, 11 Extended I/O, 15 Advanced Programming II;
the tables were read off programs the firmware stored, ``tests/tape/probes``).

Expression words
----------------
Each word is ``F << 15 | operator << 10 | operand`` in the order the line is typed:
every operator is held until the operand after it arrives and is stored with it; an
operator followed by another operator (or a parenthesis, a quote, the end) is stored
with an empty operand.  ``F`` is set when the operand is a constant or a function.

Operands (10 bits): a variable is ``letter << 5 | kind`` (kind 0 simple, 16+d the
variable with digit d, 1/2 an array with one/two subscripts, 3 a whole array,
30 a string, 31 FN letter); with ``F`` a function is ``number << 5 | 31`` followed
by a word naming its ROM; a constant is ``digits << 5 | form`` (form 1 decimal,
2 with exponent, 3 integer, 4 line number; bit 9 a sign) followed by its value
words.  A decimal constant's value is its exponent (signed byte) and its first two
digits, then four BCD digits a word, as many digits as were typed (leading zeros
dropped).  A string literal is the word ``1 << 10 | length`` and two characters a
word, the first in the high byte.

This module holds the word format (tables, word fields, constants, variables, numbers);
``program_encoding`` turns program text into words and ``program_decoding`` turns words
back into the text LIST shows.
"""
from __future__ import annotations

import math
import re

# -- ROMs named in the first word of a line -------------------------------------------------
MAINFRAME, STRING_ROM, MATRIX_ROM, PLOTTER_ROM, CASSETTE, IO_ROM, USER_FN = 5, 2, 3, 4, 6, 11, 0
ADVANCED1_ROM, ADVANCED2_ROM = 9, 15

#: (ROM, statement code) -> keyword
STATEMENTS: dict[tuple[int, int], str] = {
    (MAINFRAME, 0x04): "", (MAINFRAME, 0x08): "DIM", (MAINFRAME, 0x0C): "COM", (MAINFRAME, 0x10): "DEF",
    (MAINFRAME, 0x16): "REM", (MAINFRAME, 0x18): "GOTO", (MAINFRAME, 0x1C): "IF",
    (MAINFRAME, 0x20): "FOR", (MAINFRAME, 0x24): "NEXT", (MAINFRAME, 0x28): "GOSUB",
    (MAINFRAME, 0x2C): "RETURN", (MAINFRAME, 0x30): "END", (MAINFRAME, 0x34): "STOP",
    (MAINFRAME, 0x38): "WAIT", (MAINFRAME, 0x40): "READ", (MAINFRAME, 0x44): "PRINT",
    (MAINFRAME, 0x48): "RESTORE", (MAINFRAME, 0x4C): "INPUT", (MAINFRAME, 0x50): "DISP",
    (MAINFRAME, 0x54): "FORMAT", (MAINFRAME, 0x58): "LET", (MAINFRAME, 0x5C): "RAD",
    (MAINFRAME, 0x60): "DEG", (MAINFRAME, 0x64): "GRAD", (MAINFRAME, 0x68): "WRITE",
    (MAINFRAME, 0x6C): "FIXED", (MAINFRAME, 0x70): "FLOAT", (MAINFRAME, 0x74): "STANDARD",
    (STRING_ROM, 0x04): "", (STRING_ROM, 0x08): "PRINT", (STRING_ROM, 0x10): "IF",
    (STRING_ROM, 0x18): "DATA", (STRING_ROM, 0x1C): "INPUT", (STRING_ROM, 0x20): "READ",
    (CASSETTE, 0x08): "MERGE", (CASSETTE, 0x0C): "LOAD", (CASSETTE, 0x10): "MARK",
    (CASSETTE, 0x14): "REWIND", (CASSETTE, 0x18): "TLIST", (CASSETTE, 0x1C): "FIND",
    (CASSETTE, 0x20): "STORE", (CASSETTE, 0x24): "LINK",
    (MAINFRAME, 0x3C): "DATA", (STRING_ROM, 0x14): "DISP",
    (MATRIX_ROM, 0x08): "MAT", (MATRIX_ROM, 0x0C): "REDIM", (MATRIX_ROM, 0x10): "MAT PRINT",
    (MATRIX_ROM, 0x14): "MAT READ",
    (PLOTTER_ROM, 0x08): "IPLOT", (PLOTTER_ROM, 0x0C): "LABEL", (PLOTTER_ROM, 0x10): "PEN",
    (PLOTTER_ROM, 0x14): "OFFSET", (PLOTTER_ROM, 0x18): "PLOT", (PLOTTER_ROM, 0x1C): "XAXIS",
    (PLOTTER_ROM, 0x20): "YAXIS", (PLOTTER_ROM, 0x24): "SCALE", (PLOTTER_ROM, 0x28): "CPLOT",
    (PLOTTER_ROM, 0x2C): "LETTER",
    (IO_ROM, 0x08): "CMD", (IO_ROM, 0x0C): "ENTER", (IO_ROM, 0x10): "OUTPUT",
    (STRING_ROM, 0x0C): "WRITE", (STRING_ROM, 0x24): "LET",
    (ADVANCED1_ROM, 0x08): "BEEP", (ADVANCED1_ROM, 0x0C): "SCROLLL", (ADVANCED1_ROM, 0x10): "SCROLLR",
    (ADVANCED1_ROM, 0x14): "TRANSFER", (ADVANCED1_ROM, 0x18): "LOWCASE",
    (ADVANCED1_ROM, 0x1C): "HIGHCASE", (ADVANCED1_ROM, 0x20): "DFC", (ADVANCED1_ROM, 0x24): "DUP",
    (ADVANCED2_ROM, 0x20): "SFLAG", (ADVANCED2_ROM, 0x24): "CFLAG",
}
STATEMENT_CODES: dict[tuple[str, int], int] = {(k, rom): code for (rom, code), k in STATEMENTS.items()}
#: statements whose text is kept as typed (after the keyword)
TEXT_STATEMENTS = {"REM"}

# -- operators ----------------------------------------------------------------------------
NONE, STRING, COMMA, SEMICOLON, CLOSE, BRACKET_CLOSE, SUB_COMMA, EQUALS = 0, 1, 2, 3, 4, 5, 6, 7
PLUS, MINUS, TIMES, DIVIDE, POWER, GREATER, LESS, NOT_EQUAL = 9, 10, 11, 12, 13, 14, 15, 16
RELATION_EQUALS, NEGATE, POSITIVE, BRACKET_OPEN, OPEN, OR, AND, NOT = 17, 18, 19, 20, 21, 22, 23, 24
GREATER_EQUAL, LESS_EQUAL, STEP, TO, KEYWORD = 25, 26, 29, 30, 31

OPERATOR_TEXT: dict[int, str] = {
    NONE: "", COMMA: ",", SEMICOLON: ";", CLOSE: ")", BRACKET_CLOSE: "]", SUB_COMMA: ",",
    EQUALS: "=", PLUS: "+", MINUS: "-", TIMES: "*", DIVIDE: "/", POWER: "^", GREATER: ">",
    LESS: "<", NOT_EQUAL: "#", RELATION_EQUALS: "=", NEGATE: "-", POSITIVE: "+",
    BRACKET_OPEN: "[", OPEN: "(", OR: " OR ", AND: " AND ", NOT: " NOT ",
    GREATER_EQUAL: " >= ", LESS_EQUAL: " <= ", STEP: " STEP ", TO: " TO ",
}
BINARY = {"+": PLUS, "-": MINUS, "*": TIMES, "/": DIVIDE, "^": POWER, ">": GREATER,
          "<": LESS, "#": NOT_EQUAL, ">=": GREATER_EQUAL, "<=": LESS_EQUAL, "=": EQUALS}

#: secondary words stored as KEYWORD operator words: text -> operand
KEYWORD_OPERANDS = {"DATA": 0x220, "KEY": 0x200, "BIN": 0x280}
#: relations between strings (String ROM), stored as KEYWORD words
STRING_RELATIONS = {"<=": 0x040, ">=": 0x060, "#": 0x080, "=": 0x0A0, "<": 0x0C0, ">": 0x0E0}
#: Matrix ROM words after MAT A= (stored as KEYWORD words)
MATRIX_WORDS = {"TRN": 0x020, "INV": 0x040, "ZER": 0x060, "CON": 0x080, "IDN": 0x0A0}
THEN_OPERAND, OF_OPERAND = 0x204, 0x224
#: FORMAT specifications: letter number -> text (with F: followed by an integer, F10 .2)
FORMAT_LETTERS = {3: "F", 4: "E", 6: "B", 7: "X", 8: "/", 9: "."}
KEYWORD_TEXT: dict[int, str] = {
    **{n << 5: t for n, t in FORMAT_LETTERS.items()},
    **{v: f" {k} " for k, v in KEYWORD_OPERANDS.items()},
    **{v: k for k, v in STRING_RELATIONS.items()},
}

# -- functions: operand (number << 5 | 31) and the ROM named in the word after it --------------
FUNCTIONS: dict[str, tuple[int, int]] = {
    "EXP": (0x05F, MAINFRAME), "LOG": (0x07F, MAINFRAME), "ABS": (0x09F, MAINFRAME),
    "SQR": (0x0BF, MAINFRAME), "INT": (0x0DF, MAINFRAME), "SGN": (0x0FF, MAINFRAME),
    "SIN": (0x11F, MAINFRAME), "COS": (0x13F, MAINFRAME), "TAN": (0x15F, MAINFRAME),
    "ATN": (0x17F, MAINFRAME), "LGT": (0x19F, MAINFRAME), "RND": (0x1BF, MAINFRAME),
    "PI": (0x33F, MAINFRAME), "TAB": (0x37F, MAINFRAME),
    "LEN": (0x31F, STRING_ROM), "POS": (0x33F, STRING_ROM), "VAL": (0x35F, STRING_ROM),
    "DET": (0x3BF, MATRIX_ROM), "RES": (0x31F, MAINFRAME),
    "STAT": (0x2FF, IO_ROM), "RBYTE": (0x2DF, IO_ROM), "INOR": (0x31F, IO_ROM),
    "ROT": (0x33F, IO_ROM), "SPA": (0x35F, IO_ROM), "LIN": (0x37F, IO_ROM),
    "WBYTE": (0x39F, IO_ROM), "BIAND": (0x3BF, IO_ROM),
    "OCT": (0x05F, ADVANCED1_ROM), "FC": (0x31F, ADVANCED1_ROM),
    "FLAG": (0x05F, ADVANCED2_ROM),
}
FUNCTION_NAMES = {v: k for k, v in FUNCTIONS.items()}

DECIMAL, EXPONENT_FORM, INTEGER, LINE_NUMBER = 1, 2, 3, 4
SIGN_BIT = 0x200
CONSTANT_FLAG = 0x8000


class ProgramWordsError(ValueError):
    """Words that are not a stored program line this module knows."""


class MissingROMError(ProgramWordsError):
    """A line of a ROM this machine does not have: the firmware's LOAD takes the program
    with ERROR 1 IN LINE n, and LIST stops before that line."""


#: the ROMs of the machine emulated here, by the number a stored line names them with
MACHINE_ROMS = {MAINFRAME, STRING_ROM, MATRIX_ROM, PLOTTER_ROM, CASSETTE, IO_ROM,
                ADVANCED1_ROM, ADVANCED2_ROM}


def word(op: int, operand: int = 0, flag: bool = False) -> int:
    return (CONSTANT_FLAG if flag else 0) | (op << 10) | (operand & 0x3FF)


def split(w: int) -> tuple[bool, int, int]:
    return bool(w & CONSTANT_FLAG), (w >> 10) & 0x1F, w & 0x3FF


# -- constants -------------------------------------------------------------------------------
_NUMBER = re.compile(r"(\d+\.?\d*|\.\d+)(E[+-]?\d+)?")


def decimal_words(literal: str) -> tuple[int, list[int]]:
    """A typed unsigned constant -> (operand, value words)."""
    mantissa, e_part, exponent = literal.partition("E")
    whole, _, frac = mantissa.partition(".")
    digits = (whole + frac).lstrip("0")
    if not digits:
        digits, exp10 = "0", 0
    else:
        exp10 = len(whole.lstrip("0")) - 1 if whole.lstrip("0") else -(len(frac) - len(frac.lstrip("0")) + 1)
    exp10 += int(exponent) if e_part else 0
    digits = digits[:12]
    padded = digits + "0" * (2 + 4 * max(0, math.ceil((len(digits) - 2) / 4)) - len(digits))
    values = [((exp10 & 0xFF) << 8) | int(padded[:2], 16)]
    values += [int(padded[i:i + 4], 16) for i in range(2, len(padded), 4)]
    return (len(digits) << 5) | (EXPONENT_FORM if e_part else DECIMAL), values


def decimal_text(operand: int, values: list[int]) -> str:
    """Value words -> a constant's text the entry accepts (LIST normalises it)."""
    count = (operand >> 5) & 0xF
    exp10 = values[0] >> 8
    exp10 = exp10 - 256 if exp10 > 127 else exp10
    digits = f"{values[0] & 0xFF:02x}" + "".join(f"{v:04x}" for v in values[1:])
    digits = digits[:max(count, 1)]
    sign = "-" if operand & SIGN_BIT else ""
    if operand & 0x1F == EXPONENT_FORM:
        return f"{sign}{digits[0]}.{digits[1:] or '0'}E{exp10}"
    if exp10 < 0:
        return f"{sign}0.{'0' * (-exp10 - 1)}{digits}"
    if exp10 + 1 >= len(digits):
        return sign + digits + "0" * (exp10 + 1 - len(digits))
    return f"{sign}{digits[:exp10 + 1]}.{digits[exp10 + 1:]}"


def value_word_count(operand: int) -> int:
    form = operand & 0x1F
    if form in (INTEGER, LINE_NUMBER):
        return 1
    count = max(1, (operand >> 5) & 0xF)
    return 1 + max(0, math.ceil((count - 2) / 4))


def string_words(text: str) -> list[int]:
    codes = [ord(c) & 0xFF for c in text] + ([0] if len(text) % 2 else [])
    return [word(STRING, len(text))] + [(codes[i] << 8) | codes[i + 1] for i in range(0, len(codes), 2)]


def chars(words: list[int], count: int) -> str:
    out = []
    for w in words:
        out += [chr(w >> 8), chr(w & 0xFF)]
    return "".join(out[:count])


# -- variables -------------------------------------------------------------------------------
def variable_operand(name: str, kind: str = "simple") -> int:
    letter = ord(name[0]) - ord("A") + 1
    if kind == "string":
        return letter << 5 | 30
    if kind == "fn":
        return letter << 5 | 31
    if kind == "array1":
        return letter << 5 | 1
    if kind == "array2":
        return letter << 5 | 2
    if kind == "whole":
        return letter << 5 | 3
    if len(name) > 1:
        return letter << 5 | 16 | int(name[1])
    return letter << 5


def variable_text(operand: int) -> tuple[str, str]:
    """operand -> (name text, kind)."""
    letter, kind = operand >> 5, operand & 0x1F
    if not 1 <= letter <= 26:
        raise ProgramWordsError(f"no variable has the operand {operand:#05x}")
    name = chr(ord("A") + letter - 1)
    if kind == 0:
        return name, "simple"
    if 16 <= kind <= 25:
        return name + str(kind - 16), "simple"
    if kind in (1, 2):
        return name, "array"
    if kind in (8, 9, 10):
        # a variable of another precision: the firmware lists it with an I after its
        # letter (DIM HI[7],BI[16,256],II on programs stored by another 9830)
        return name + "I", "simple" if kind == 8 else "array"
    if kind == 3:
        return name, "whole"
    if kind == 30:
        return name + "$", "string"
    if kind == 31:
        return "FN" + name, "fn"
    raise ProgramWordsError(f"no variable has the operand {operand:#05x}")



#: what LIST prints for operator 8, which no typed line stores (firmware probe
#: tests/firmware/entry/of_empty2: a word 8 << 10 | operand read as an expression word)
_OPERATOR_8_TEXT = "\u00fe"


def listed_word_text(w: int) -> str:
    """What LIST prints for a word read where an expression word stands, whatever it holds
    (the item the entry stores bare after a missing one in ``GOTO 2 OF 100,,200``; firmware
    probes tests/firmware/entry/of_empty*): its operator's text, then the operand as a
    variable -- the letter (operand >> 5; 0 none at all, 27-31 the characters after Z),
    after it by the kind (operand & 31): 0-3 nothing (a simple variable, an array), 4-7
    and 12-15 ``S``, 8-11 ``I`` (the kinds of other precisions), 16-29 the character
    ``'0' + kind - 16`` (a digit for 16-25), 30 ``$``; kind 31 is ``FN`` before the
    letter.  Operator 1 (a string of that length) has not been measured."""
    op, operand = (w >> 10) & 0x1F, w & 0x3FF
    text = OPERATOR_TEXT.get(op, _OPERATOR_8_TEXT if op == 8 else "")
    letter, kind = operand >> 5, operand & 0x1F
    if letter == 0:
        return text
    name = chr(ord("A") + letter - 1)
    if kind == 31:
        return text + "FN" + name
    if kind == 30:
        return text + name + "$"
    if kind >= 16:
        return text + name + chr(ord("0") + kind - 16)
    return text + name + ("S" if kind & 4 else "I" if kind & 8 else "")


# -- numbers in data files and variables ---------------------------------------------------------
def number_words(value) -> list[int]:
    """A 12-digit value -> its four memory words: exponent (signed byte) and sign, 12 BCD digits."""
    from decimal import Decimal
    d = Decimal(value)
    if d == 0:
        return [0, 0, 0, 0]
    sign, digits, exp = d.as_tuple()
    text = "".join(map(str, digits)).lstrip("0")
    exp10 = exp + len("".join(map(str, digits)).lstrip("0")) - 1
    text = (text + "0" * 12)[:12]
    return [((exp10 & 0xFF) << 8) | (NUMBER_SIGN if sign else 0),
            int(text[0:4], 16), int(text[4:8], 16), int(text[8:12], 16)]


#: the sign of a stored number, in the low byte of its exponent word
NUMBER_SIGN = 0x01


def words_number(words: list[int]):
    """Four memory words -> the Decimal they hold."""
    from decimal import Decimal
    exp10 = words[0] >> 8
    exp10 = exp10 - 256 if exp10 > 127 else exp10
    digits = "".join(f"{w:04x}" for w in words[1:4])
    if not digits.isdigit():
        raise ProgramWordsError(f"not a number: {' '.join(f'{w:04x}' for w in words)}")
    if int(digits) == 0:
        return Decimal(0)
    sign = "-" if words[0] & 0xFF else ""
    return Decimal(f"{sign}{digits[0]}.{digits[1:]}E{exp10}")

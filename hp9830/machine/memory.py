"""User-memory words: what the stored program and the run's variables occupy.

After LIST the 9830A shows the number of free read/write words.  The machine's
internal line format is not documented in the shared material, so this module
reproduces it with a word-count model inferred from the twelve oracle cases
that end with LIST (ee_def ee_dim0 ee_dimbig ee_io ee_keywords ee_longline
ee_longline2 ee_misc ee_numbers ee_plot list_listing list_only).  All twelve
numbers come out exactly.

The model (all costs in 16-bit words)
-------------------------------------
A stored line is a line-number word and a length word (``LINE_HEADER_WORDS``
= 2) followed by *operator words*.  Every operator takes one word: statement
keywords, secondary keywords (THEN TO STEP OF), functions, ``FN`` inside an
expression, arithmetic/relational/logical operators, ``= , ; ( ) [ ]`` and the
``*`` of ``(15,*)``.  An operand (variable, array, string variable, the letter
after ``DEF FN``, the marker of a constant or line number) is packed into the
operator word just before it; an operand with no free operator word before it
(after ``)``, after a string literal, another operand) takes a word of its own.
An assignment without LET gets an implied LET word that carries its target, so
``X=3`` and ``LET X=3`` cost the same.

* numeric constant: after its marker, ``1 + ceil((d - 1) / 4)`` value words,
  d = significant digits of the mantissa (leading and trailing zeros dropped,
  d >= 1): a first word holding exponent, sign and the first digit, then four
  BCD digits per word (``5``, ``900``, ``0.5``, ``1E-99`` -> 1 word;
  ``15``, ``1.5`` -> 2; 12 digits -> 4).
* line number after GOTO / GOSUB / THEN / OF: 1 value word.
* string literal: 1 word (quote operator with the length) + ceil(n/2) words,
  two characters per word.
* REM and FORMAT text: ceil((n + 1) / 2) words for n characters (as if the
  blank after the keyword, or a count byte, were stored with the text).
* variables created by the run: a 2-word header each (``VARIABLE_HEADER_WORDS``)
  plus 4 words per number (``NUMBER_WORDS``): a simple variable 6 words, an
  array of n elements 2 + 4n.  A string variable of declared length L is taken
  as 2 + ceil(L/2) (a guess, see below).
* free words with no program: ``EMPTY_FREE_WORDS`` = 15067 (this machine
  configuration, with all the plug-in ROMs of the oracle).

How well each cost is pinned
----------------------------
* line header 2, string header 1, two characters per word, empty-memory 15067:
  pinned by ee_dim0, ee_longline (a GOTO line = 4 words) and ee_longline2
  (two PRINT lines of 68 and 67 characters = 76 words).
* one word per operator with operand packing: pinned by ee_keywords
  (``X=Y=3`` one word more than ``X=3``), ee_misc (``X=(3)`` two more than
  ``X=3``), ee_plot (eight PLOT/SCALE/LABEL/... lines = 58 words) and ee_def
  (``FN`` inside an expression is its own operator word, after DEF it is not).
* constant value words: ee_numbers (seven ``X=c`` lines = 41 words) fixes
  that 1-digit constants take 1 word and the two 12-digit ones 4 words in all;
  ee_io (three ``(15,...)`` select codes) confirms 2 words for 2 digits.  The
  exact digit thresholds between 2 and 11 digits (4 digits per extra word) are
  inferred, not observed.  A model with every non-integer constant at 2 words
  and integers at 1 also fits ee_numbers but then needs a special case for the
  select codes of ee_io; it was rejected.
* REM/FORMAT text rule: ee_io (three FORMAT lines) and ee_misc, list_listing
  (REM); the "+1" is seen only through those sums.
* variables: simple variable 6 words from list_only alone; array 2 + 4n from
  list_listing alone (B[3,4] = 50 words, with A = 6).  String variables, FOR
  and GOSUB bookkeeping are not in the data and are guesses (strings) or
  ignored (stacks).
* line references as 1 binary word: all observed targets (900, 60) have one
  significant digit, so 1 word agrees with the constant rule as well.

Check by leaving cases out: over a family of 145,800 variants (line header
1-3, string header 0-2, constant = c0 + ceil(max(0, d - f) / g) with c0 0-2,
f in {1,2,4}, g in {2,3,4,6,8}, line reference 0-2, text ceil((n + t) / 2)
with t 0-2, FN in an expression an operator word or not, variable header 0-4
and 2-5 words per number) exactly one variant fits all twelve cases, the one
above (the operand-packing rule itself was held fixed).  Left out, seven of
the eleven distinct cases (eight of the twelve) are predicted exactly by the
only variant that fits the rest; the other four admit other variants whose
predictions include the right number: ee_def (15025 or 15026: the FN word),
ee_io (14981 or 14986: text +1 and digit grouping), ee_numbers (15001-15009:
digits per word) and list_listing (14941-14974: it alone splits array storage
into header and words per element).
"""
from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Iterable, Sequence

from ..language.keywords import (CASSETTE_KEYWORDS, OPERAND_KEYWORDS, ROM_KEYWORDS,
                                 STATEMENT_KEYWORDS, longest_first)
from ..language.listing import list_line
from ..language.of_list import EMPTY_ITEM
from .program_encoding import encode_line
from .program_words import ProgramWordsError

LINE_HEADER_WORDS = 2
STRING_LITERAL_HEADER_WORDS = 1
VARIABLE_HEADER_WORDS = 2
ARRAY_HEADER_WORDS = 4
NUMBER_WORDS = 4
STRING_VARIABLE_HEADER_WORDS = 3
#: a function defined by name (DFC) takes this many words when RUN prepares the program
#: (none: ``named_function_words``)
NAMED_FUNCTION_WORDS = 0
LINE_REFERENCE_WORDS = 1
EMPTY_FREE_WORDS = 15067

# Words the tokeniser knows, longest first so that e.g. GOSUB wins over GO.
KEYWORDS: tuple[str, ...] = longest_first(STATEMENT_KEYWORDS + CASSETTE_KEYWORDS + OPERAND_KEYWORDS)
#: the first of KEYWORDS that starts at a position (alternatives are tried in order)
_KEYWORD = re.compile("|".join(map(re.escape, KEYWORDS)))
_TEXT_STATEMENTS = ("REM", "FORMAT")
_LINE_REFERENCE_AFTER = {"GOTO", "GOSUB", "THEN", "OF"}
_NUMBER = re.compile(r"(\d+\.?\d*|\.\d+)(E[+-]?\d+)?")
_LINE = re.compile(r"\s*(\d+) ?(.*)$", re.S)
_TWO_CHAR_OPERATORS = ("<=", ">=", "<>")


def significant_digits(literal: str) -> int:
    """Mantissa digits of a listed constant, without leading or trailing zeros (at least 1)."""
    mantissa = literal.upper().split("E")[0].replace(".", "").lstrip("+-")
    return max(1, len(mantissa.strip("0")))


def constant_words(literal: str) -> int:
    """Value words of a numeric constant (the marker rides in the operator word before it).
    An integer below 32768 is one word (``15``, ``65``, ``255``: firmware memory probes of
    ``WRITE (15,...)``, ``WBYTE65``, ``DIM C$[255]``)."""
    if literal.isdigit() and int(literal) < 32768:
        return 1
    return 1 + math.ceil((significant_digits(literal) - 1) / 4)


#: statements whose constants are all held in the decimal form: the exponent and two
#: digits in the first word, four more digits a word (the Advanced Programming II ROM's,
#: firmware probe tests/firmware/advanced2/ap2_mem: CFLAG 1.5 4 words, MAW 1.25 5,
#: SFLAG 12345 5, SFLAG 1 4)
DECIMAL_FORM_STATEMENTS = frozenset({"SORT", "SEARCH", "STRING", "SFLAG", "CFLAG", "MAW"})


def decimal_form_words(literal: str) -> int:
    """Value words of a constant held in the decimal form (its digits as listed)."""
    mantissa = literal.upper().split("E")[0].replace(".", "").lstrip("+-").lstrip("0")
    return 1 + math.ceil(max(0, len(mantissa) - 2) / 4)


def _tokens(statement: str) -> list[tuple[str, str]]:
    """Split the listed statement into ('op'|'name'|'num'|'ref'|'str'|'text', text)."""
    out: list[tuple[str, str]] = []
    i, n = 0, len(statement)
    while i < n:
        c = statement[i]
        if c.isspace():
            i += 1
            continue
        if c == '"':
            j = statement.find('"', i + 1)
            j = n if j < 0 else j
            out.append(("str", statement[i + 1:j]))
            i = j + 1
            continue
        found = _KEYWORD.match(statement, i)
        if found is not None:
            word = found.group()
            out.append(("op", word))
            i += len(word)
            if word in _TEXT_STATEMENTS and len(out) == 1:
                text = statement[i:]
                out.append(("text", text[1:] if text.startswith(" ") else text))
                break
            continue
        m = _NUMBER.match(statement, i)
        if m:
            previous = out[-1] if out else ("", "")
            after_ref = previous[0] == "op" and previous[1] in _LINE_REFERENCE_AFTER
            in_of_list = previous == ("op", ",") and any(t == ("op", "OF") for t in out)
            out.append(("ref" if after_ref or in_of_list else "num", m.group(0)))
            i = m.end()
            continue
        if statement.startswith("FN", i) and i + 2 < n and statement[i + 2].isalpha():
            after_def = bool(out) and out[-1] == ("op", "DEF")
            if not after_def:
                out.append(("op", "FN"))
            out.append(("name", "FN" + statement[i + 2] if after_def else statement[i + 2]))
            i += 3
            continue
        if c.isalpha():
            j = i + 1
            if j < n and (statement[j].isdigit() or statement[j] == "$"):
                j += 1
            out.append(("name", statement[i:j]))
            i = j
            continue
        pair = statement[i:i + 2]
        if pair in _TWO_CHAR_OPERATORS:
            out.append(("op", pair))
            i += 2
            continue
        out.append(("op", c))
        i += 1
    return out


_RELATIONS = {"=", "#", "<", ">", "<=", ">=", "<>"}
#: statements whose constant operand takes a word of its own (``RETURN 100`` 5 words,
#: lang_mem2; ``FLOAT 11`` 5 words, lit_parse), unlike WAIT, DUP, SCROLLL (ee3_ap1)
_UNPACKED_VALUE = {"RETURN", "FIXED", "FLOAT"}


def format_words(text: str) -> int:
    """Words of a FORMAT line's specification: four for each field (``F5.1``: a code, the
    width, the point, the decimals; firmware probe ``FORMAT F5.1,F6.2`` = 12 words in all),
    one for each comma, a literal as a string."""
    words = 0
    for item in text.split(","):
        words += STRING_LITERAL_HEADER_WORDS + math.ceil(len(item.strip('"')) / 2) if item.startswith('"') else 4
    return words + text.count(",") if text else 0


def line_words(listed_line: str, stored: bool = False) -> int:
    """Words one stored line occupies, from its LIST text (``'20 X=1.5E+01'``).

    ``stored``: as the machine stores the line, measured on the firmware's tape of 192 lines
    (``tests/firmware/memory/rom_lines``): every constant in the decimal form
    (``decimal_form_words``: ``SCROLLL 150`` two value words, ``SPA 1.5`` one), the selector
    of ``GOTO 2 OF 100`` a constant packed as any other, the FORMAT line of ``ENTER``/
    ``OUTPUT``/``WRITE (sc,n)`` one word, an empty word after the name in ``FC"ABC"(3)``.
    Without it, the listing-only model (``constant_words``) the older probes were fitted to."""
    m = _LINE.match(listed_line)
    if not m:
        raise ValueError(f"not a listed program line: {listed_line!r}")
    tokens = _tokens(m.group(2))
    if tokens[:2] in ([("op", "MAT"), ("op", "READ")], [("op", "MAT"), ("op", "PRINT")]):
        tokens = tokens[1:]                 # MAT READ and MAT PRINT are one word
    words = LINE_HEADER_WORDS
    operand_slot_free = False
    if tokens and tokens[0][0] != "op":
        words += 1                          # the implied LET word
        operand_slot_free = True
    first = tokens[0][1] if tokens else ""
    computed = first in ("GOTO", "GOSUB") and ("op", "OF") in tokens
    for k, (kind, text) in enumerate(tokens):
        if kind == "op":
            words += 1
            if (stored and text == "(" and k >= 2 and tokens[k - 1][0] == "str"
                    and tokens[k - 2] == ("op", "FC")):
                words += 1                  # FC"NAME"(x): an empty word closes the name
            if (stored and k >= 1 and tokens[k - 1][0] == "str" and first in ("PRINT", "DISP")
                    and text in _AFTER_STRING_SEPARATED):
                words += 1                  # PRINT "A"SPA 3, "A"-1: an empty separator word
            # the value of RETURN and the selector of GOTO/GOSUB ... OF, and a string
            # compared in IF, take a word of their own
            unpacked = first in _UNPACKED_VALUE and not (stored and first == "RETURN")
            operand_slot_free = not (k == 0 and (unpacked or (computed and not stored)) and k + 1 < len(tokens)
                                     and tokens[k + 1][0] in ("num", "ref")) and not (
                first == "IF" and text in _RELATIONS and k + 1 < len(tokens)
                and tokens[k + 1][1].endswith("$"))
        elif kind == "str":
            words += STRING_LITERAL_HEADER_WORDS + math.ceil(len(text) / 2)
            operand_slot_free = False
        elif kind == "text":
            words += math.ceil(len(text) / 2) if first == "REM" else format_words(text)
            operand_slot_free = False
        else:
            if not operand_slot_free:
                words += 1
            operand_slot_free = False
            if stored and kind == "ref" and computed and k == 1:
                kind = "num"                # GOTO 2 OF ...: the selector is a constant
            elif stored and kind == "num" and first in ("ENTER", "OUTPUT", "WRITE") and k == 4:
                kind = "ref"                # ENTER (5,100): the FORMAT line's number
            elif stored and kind == "num" and first == "SERROR" and k == len(tokens) - 1:
                kind = "ref"                # SERROR X,100: the line to go to
            if kind == "num":
                words += (decimal_form_words(text) if stored or first in DECIMAL_FORM_STATEMENTS
                          else constant_words(text))
            elif kind == "ref":
                words += LINE_REFERENCE_WORDS
    return words


def program_words(listing_lines: Iterable[str]) -> int:
    """Words the stored program occupies, from the LIST text of each line (the model)."""
    return sum(line_words(line) for line in listing_lines)


#: keywords whose lines are counted by the model (``line_words``), which the firmware's
#: per-line probe pins, rather than by the stored-form encoder: the plug-in ROMs' words,
#: RES, and the computed GOTO/GOSUB (OF)
_MODEL_COUNTED = set(ROM_KEYWORDS) | {"RES", "OF", "MAT"}
#: items that, juxtaposed to a quoted string, are stored behind an empty separator word
#: (firmware probe tests/firmware/entry/words_after_string; ``program_encoding``)
_AFTER_STRING_SEPARATED = {"+", "-", "(", "NOT", "SPA", "LIN"}


def _stored_line_words(listed: str, typed: str = "") -> int:
    """A stored line's words: the length of its stored form (``program_words``, exact
    where that form is known; the constants' digits as typed), else the model's count."""
    number, _, statement = listed.partition(" ")
    if any(kind == "op" and text in _MODEL_COUNTED for kind, text in _tokens(statement)):
        return line_words(listed, stored=True)   # measured on the firmware (rom_lines, lang_mem2)
    try:
        return len(encode_line(int(number), statement, typed))
    except (ProgramWordsError, ValueError):
        return line_words(listed)


def variable_words(simple: int, arrays: Sequence[int] = (), strings: Sequence[int] = ()) -> int:
    """Words taken by the run's variables: count of simple numeric variables,
    element counts of the arrays, declared lengths of the string variables."""
    numeric = simple * (VARIABLE_HEADER_WORDS + NUMBER_WORDS)
    numeric += sum(ARRAY_HEADER_WORDS + NUMBER_WORDS * n for n in arrays)
    text = sum(STRING_VARIABLE_HEADER_WORDS + math.ceil(n / 2) for n in strings)
    return numeric + text


def free_words(listing_lines: Iterable[str], simple: int = 0,
               arrays: Sequence[int] = (), strings: Sequence[int] = ()) -> int:
    """The number the display shows after LIST."""
    return EMPTY_FREE_WORDS - program_words(listing_lines) - variable_words(simple, arrays, strings)


#: words a DEF FN letter holds from its first call on, defined or not (firmware probe
#: memory/fn_made: FNA called twice 2 words, FNE with no DEF 2, no word for a parameter)
FUNCTION_WORDS = 2
#: words a run holds, while it can go on, from the first DEF FN called inside a DEF FN's
#: body on (firmware probe memory/fn_nested: LIST at a STOP after ``Y=FND(4)`` with
#: ``FND(X)=FNA(X)*2`` shows 8 words more taken, at every later STOP too, none after END;
#: ``FNA(FNA(1))``, a call in an argument, holds none)
NESTED_FN_WORDS = 8
#: stack words: a GOSUB return entry, a FOR frame (variable, limit, step, loop line)
GOSUB_ENTRY_WORDS = 1
FOR_FRAME_WORDS = 10
#: free words a statement that evaluates an expression needs when it starts (runaway
#: GOSUB: ``N=N+1`` fails with 25 free, runs with 26 -- rt3_gosub_runaway and probes with
#: two GOSUBs per level and with a longer program); a FOR needs this many free after its
#: frame is pushed (a runaway through FOR I=1 TO 2 / GOSUB stops in the FOR with 26 free)
STATEMENT_WORKSPACE_WORDS = 26
FOR_WORKSPACE_WORDS = 27


def free_words_running(machine, program_words_: int) -> int:
    """Free words while a program runs: the stored program and its DFC functions
    (``program_words_``, counted when RUN prepared it), the variables so far, the GOSUB
    and FOR stacks."""
    arrays = [a.capacity for a in machine.arrays.values()]
    strings = [s.size for s in machine.strings.values()]
    return (EMPTY_FREE_WORDS - program_words_
            - stored_variable_words(scalar_count(machine), arrays, strings)
            - GOSUB_ENTRY_WORDS * len(machine.gosub_stack)
            - FOR_FRAME_WORDS * len(machine.for_stack) - machine.common_held_words
            - FUNCTION_WORDS * len(machine.made_functions) - machine.nested_fn_words)


def free_words_after_run(machine) -> int:
    """What LIST leaves on the display: the free words, given the stored program and the
    variables the run created (``machine`` is a ``runtime.Machine``)."""
    lines = machine.stored_program().ordered()
    arrays = [a.capacity for a in machine.arrays.values()]
    strings = [s.size for s in machine.strings.values()]
    # a binary program (LOAD BIN) is left out: what it takes is not settled (a 6-word
    # one took 2 words beside a program, 5 after SCRATCH, tests/tape/binary)
    return (EMPTY_FREE_WORDS - stored_program_words(lines) - function_key_words(machine)
            - stored_variable_words(scalar_count(machine), arrays, strings) - named_function_words(machine)
            - getattr(machine, "common_held_words", 0)
            - FUNCTION_WORDS * len(getattr(machine, "made_functions", ())))


def scalar_count(machine) -> int:
    """The simple variables that hold room: those with a value, and those an assignment
    made room for before its value failed (``memory/mem_fatal``: ``X=SQR(-1)`` leaves X's
    six words taken after the ERROR 52)."""
    unset = getattr(machine, "unset_scalars", None)
    if not unset:
        return len(machine.scalars)
    return len(machine.scalars) + len(set(unset).difference(machine.scalars))


def function_key_words(machine) -> int:
    """The special function keys' words: two a defined key and the words of its lines
    (``tests/tape/keys``: f1 holding 1 PRINT 77, 2 PRINT 88, 10 PRINT 5, 20 END takes 17)."""
    keys = machine.function_keys
    return sum(2 + stored_program_words(keys.programs[k].ordered()) for k in keys.defined())


def stored_program_words(lines) -> int:
    """The stored program's words (its exact stored form where known, else the model)."""
    return sum(_line_words_stored(line) for line in lines)


def _line_words_stored(line) -> int:
    if getattr(line.statement, "bare", None) is not None:
        # GOTO 2 OF 100,,200: the line with its bare item (language/of_list) as an
        # ordinary one, less that item's operator word (firmware probe
        # tests/firmware/entry/of_empty1: 9 words against 8 for GOSUB 2 OF 100,200)
        return _stored_line_words(list_line(_bare_as_item(line))) - 1
    return _stored_line_words(list_line(line), getattr(line, "typed", ""))


def _bare_as_item(line):
    st = line.statement
    k = list(st.lines).index(EMPTY_ITEM) + 1
    lines = st.lines[:k] + (st.bare,) + st.lines[k:]
    return dataclasses.replace(line, statement=dataclasses.replace(st, lines=lines, bare=None))


def named_function_words(machine) -> int:
    """The words the run's DFC functions take: none (``NAMED_FUNCTION_WORDS``) -- the three
    once fitted to ee3_ap1 were its SCROLLL/SCROLLR constants and an FC"..."( word, counted
    short, as the firmware's tape of those lines shows (``rom_lines``); ``by_deletion``'s
    RUN with two DFC lines holds no word for them."""
    return NAMED_FUNCTION_WORDS * sum(1 for line in getattr(machine, "lines", ())
                                      if type(line.statement).__name__ == "DefName")


#: what the run's variables take beside the exact stored program, measured on the firmware
#: (DIM A[10] / A[1] / B[3,4] / A$[10] / A$[11], each set once, then LIST: 44, 8, 52, 8, 9
#: words): a simple variable 6, an array 4 + 4 per element, a string 3 + 1 per 2 characters
STORED_SIMPLE_WORDS, STORED_ARRAY_HEADER_WORDS, STORED_STRING_HEADER_WORDS = 6, 4, 3


def stored_variable_words(simple: int, arrays: Sequence[int] = (), strings: Sequence[int] = ()) -> int:
    """Words of the run's variables (counted with the exact stored program)."""
    return (simple * STORED_SIMPLE_WORDS
            + sum(STORED_ARRAY_HEADER_WORDS + NUMBER_WORDS * n for n in arrays)
            + sum(STORED_STRING_HEADER_WORDS + math.ceil(n / 2) for n in strings))


#: words a program that can be continued holds while it waits for CONT, beside its GOSUB
#: and FOR stacks: at a STOP and at the halt of a recoverable error (100-107), not after
#: END or a fatal error (firmware probes ``memory/stack_at_stop``: 14 fewer free words at a
#: STOP than after an error, one fewer for each GOSUB level; ``memory/mem_err_halt``: the
#: same 14 at an ERROR 100 halt; ``mem_repeat``, ``mem_long``, ``mem_keyboard``: the same at
#: every STOP, whatever the program's length, and keyboard lines typed at the halt leave them)
HALTED_RUN_WORDS = 14
#: the halts CONT goes on from
CONTINUABLE_HALTS = ("stop", "recoverable")


def free_words_listed(machine) -> int:
    """The free words LIST shows: after the run (``free_words_after_run``), less what a
    program halted where CONT can go on still holds."""
    free = free_words_after_run(machine)
    halt = getattr(machine, "halt", None)
    if halt is not None and halt.kind in CONTINUABLE_HALTS and getattr(machine, "lines", None):
        free -= (HALTED_RUN_WORDS + GOSUB_ENTRY_WORDS * len(machine.gosub_stack)
                 + FOR_FRAME_WORDS * len(machine.for_stack) + getattr(machine, "nested_fn_words", 0))
    return free

"""Program text to the words the machine stores: a line's statement, its expressions,
constants and FORMAT specifications encoded in the word format of ``program_words``."""

from __future__ import annotations

import re

from .program_words import (
    ADVANCED1_ROM, ADVANCED2_ROM, AND, BINARY, BRACKET_CLOSE, BRACKET_OPEN,
    CASSETTE, CLOSE, COMMA, DECIMAL, FORMAT_LETTERS, FUNCTIONS,
    INTEGER, IO_ROM, KEYWORD, KEYWORD_OPERANDS, LINE_NUMBER, MAINFRAME,
    MATRIX_ROM, MATRIX_WORDS, NEGATE, NONE, NOT, OF_OPERAND,
    OPEN, OR, PLOTTER_ROM, POSITIVE, ProgramWordsError, RELATION_EQUALS,
    SEMICOLON, SIGN_BIT, STATEMENTS, STATEMENT_CODES, STEP, STRING_RELATIONS,
    STRING_ROM, SUB_COMMA, THEN_OPERAND, TO, USER_FN, decimal_words,
    string_words, variable_operand, word,
)


# -- encoding --------------------------------------------------------------------------------
_KEYWORDS_INSIDE = ("THEN", "STEP", "TO", "OF", "AND", "OR", "NOT", "DATA", "KEY", "BIN",
                    "ZER", "CON", "IDN", "TRN", "INV")
_FUNCTION_WORDS = tuple(sorted(FUNCTIONS, key=len, reverse=True))


def _by_initial(words: tuple[str, ...]) -> dict[str, tuple[str, ...]]:
    """The words by their first letter, each letter's in the order given."""
    table: dict[str, list[str]] = {}
    for w in words:
        table.setdefault(w[0], []).append(w)
    return {k: tuple(v) for k, v in table.items()}


def _first_at(words: tuple[str, ...] | None, text: str, i: int) -> str | None:
    """The first of ``words`` that starts at ``text[i]`` (they are tried in order)."""
    for w in words or ():
        if text.startswith(w, i):
            return w
    return None


#: the keywords and function words by their first letter (tried in the tuples' order)
_KEYWORD_INSIDE = _by_initial(_KEYWORDS_INSIDE)
_FUNCTION_WORD = _by_initial(_FUNCTION_WORDS)
_STATEMENT_WORDS = tuple(sorted({k for k in STATEMENTS.values() if k}, key=len, reverse=True))
_STATEMENT_WORDS_BY_INITIAL = _by_initial(_STATEMENT_WORDS)
_TOKEN = re.compile(r'\s*(?:(?P<str>"[^"]*")|(?P<num>(?:\d+\.?\d*|\.\d+)(?:E[+-]?\d+)?)'
                    r'|(?P<op>>=|<=|<>|[-+*/^=<>#(),;\[\]↑])|(?P<word>[A-Z][A-Z0-9$]*))')
#: operators stored under another spelling
_OPERATOR_SPELLING = {"<>": "#", "↑": "^"}
_LINE_NUMBER_FIRST = {"GOTO", "GOSUB", "RESTORE"}
_INTEGER_FIRST = {"FIXED", "FLOAT"}
_CASSETTE_WORDS = {k for (rom, _), k in STATEMENTS.items() if rom == CASSETTE}
_STRING_ROM_WORDS = {"PRINT", "IF", "INPUT", "READ", "", "DATA", "DISP", "WRITE", "LET"}
_ROM_OF_WORD = {k: rom for (rom, _), k in STATEMENTS.items()
                if rom in (IO_ROM, ADVANCED1_ROM, ADVANCED2_ROM)}
#: the statements whose first number in parentheses names a line (a FORMAT)
_FORMAT_LINE_IN_PARENS = {"WRITE", "ENTER", "OUTPUT"}
#: a word held as an operator that is stored as an empty word (FC"NAME"(x), below)
_EMPTY_WORD = -1
#: statements whose stored form is read (LOAD) but not yet written (STORE)
_NOT_ENCODED: set[str] = set()
_MATRIX_WORDS = {"MAT", "MAT PRINT", "MAT READ", "REDIM"}
_PLOTTER_WORDS = {k for (rom, _), k in STATEMENTS.items() if rom == PLOTTER_ROM}


def _lex(text: str) -> list[tuple[str, str]]:
    """Statement text -> tokens ('str' 'num' 'op' 'kw' 'func' 'var'), letters split as the
    machine splits them: a keyword where one starts, else a variable letter [digit] [$]."""
    out: list[tuple[str, str]] = []
    i = 0
    text = text.rstrip()
    while i < len(text):
        if text[i] == " ":
            i += 1
            continue
        m = _TOKEN.match(text, i)
        if not m:
            raise ProgramWordsError(f"cannot store {text[i:]!r}")
        kind = m.lastgroup
        if kind == "str":
            out.append(("str", m.group(kind)[1:-1]))
            i = m.end()
        elif kind == "num":
            out.append(("num", m.group(kind)))
            i = m.end()
        elif kind == "op":
            op = m.group(kind)
            out.append(("op", _OPERATOR_SPELLING.get(op, op)))
            i = m.end()
        else:
            # a keyword where one starts, else a function word, FNx, or a variable
            initial = text[i]
            kw = _first_at(_KEYWORD_INSIDE.get(initial), text, i)
            fn = None if kw else _first_at(_FUNCTION_WORD.get(initial), text, i)
            if kw:
                out.append(("kw", kw))
                i += len(kw)
            elif fn:
                out.append(("func", fn))
                i += len(fn)
            elif text.startswith("FN", i) and len(text) > i + 2 and text[i + 2].isalpha():
                out.append(("fn", text[i + 2]))
                i += 3
            else:
                name = text[i]
                j = i + 1
                if j < len(text) and text[j].isdigit():
                    name += text[j]
                    j += 1
                elif j < len(text) and text[j] == "$":
                    name += "$"
                    j += 1
                out.append(("var", name))
                i = j
    return out


class _Encoder:
    """Turns one statement's tokens into words (the held-operator rule of the module doc)."""

    def __init__(self, keyword: str, rom: int, tokens: list[tuple[str, str]]) -> None:
        self.keyword, self.rom, self.tokens = keyword, rom, tokens
        self.words: list[int] = []
        self.pending: int | None = rom
        self.stack: list[str] = []          # 'paren' 'array' 'string' 'func' brackets open
        self.operands = 0                   # operands stored so far (for context rules)
        self.after: str = ""                # the keyword or separator before the next number

    def flush(self) -> None:
        if self.pending == NONE:
            self.pending = None
        if self.pending == _EMPTY_WORD:
            self.pending = NONE
        if self.pending is not None:
            self.words.append(word(self.pending))
            self.pending = None

    def hold(self, op: int) -> None:
        self.flush()
        self.pending = op

    def operand(self, operand: int, flag: bool = False, values: list[int] | None = None) -> None:
        op = self.pending if self.pending is not None and self.pending != _EMPTY_WORD else NONE
        self.words.append(word(op, operand, flag))
        self.pending = None
        self.words.extend(values or [])
        self.operands += 1

    def number_form(self) -> int:
        kw = self.keyword
        if self.after in ("THEN", "OF") or (self.after == "," and "OF" in self._seen):
            return LINE_NUMBER
        if self.operands == 0 and (kw in _LINE_NUMBER_FIRST or kw in _INTEGER_FIRST):
            if kw in _LINE_NUMBER_FIRST and ("kw", "OF") in self.tokens:
                return DECIMAL               # GOSUB 100 OF 2: the selector is a number
            return LINE_NUMBER if kw in _LINE_NUMBER_FIRST else INTEGER
        if kw in ("DIM", "COM") and self.stack:
            return INTEGER
        if kw in ("LOAD", "LINK", "MERGE") and self.operands >= 1 and self.after == ",":
            return LINE_NUMBER
        if kw in _FORMAT_LINE_IN_PARENS and self.stack == ["paren"] and self.operands == 1:
            return LINE_NUMBER
        if kw == "LABEL" and self.after == "(" and self.operands == 0:
            return LINE_NUMBER
        return DECIMAL

    def encode(self) -> list[int]:
        tokens = self.tokens
        self._seen: set[str] = set()
        string_statement = self.rom == STRING_ROM
        negative = False
        i = 0
        prev: tuple[str, str] | None = None
        while i < len(tokens):
            kind, text = tokens[i]
            nxt = tokens[i + 1] if i + 1 < len(tokens) else ("", "")
            unary_place = prev is None or prev[0] in ("kw",) or (prev[0] == "op" and prev[1] not in (")", "]"))
            # an item juxtaposed to a quoted string that begins with an operator (a sign,
            # NOT, '(') is stored behind an empty separator word, its sign a unary one:
            # PRINT "A"-1 takes the words of PRINT "A";-1, "A"-(1) those of "A";-(1)
            # (firmware probe tests/firmware/entry/words_after_string)
            if prev is not None and prev[0] == "str" and self.keyword in ("PRINT", "DISP") \
                    and ((kind == "op" and text in "+-(") or (kind, text) == ("kw", "NOT")):
                self.flush()
                self.words.append(word(NONE))
                unary_place = True
            if kind == "num":
                form = self.number_form()
                if form in (INTEGER, LINE_NUMBER):
                    self.operand(form | (SIGN_BIT if negative else 0), True, [int(float(text))])
                else:
                    operand, values = decimal_words(text)
                    self.operand(operand | (SIGN_BIT if negative else 0), True, values)
                negative = False
            elif kind == "str":
                self.flush()
                self.words.extend(string_words(text))
            elif kind == "func":
                code, rom = FUNCTIONS[text]
                self.operand(code, True)
                self.pending = rom          # held: stored with a bare argument (SPA 5)
                if text == "FC" and nxt[0] == "str" and i + 2 < len(tokens) \
                        and tokens[i + 2] == ("op", "("):
                    self.flush()
                    self.words.extend(string_words(nxt[1]))
                    self.pending = _EMPTY_WORD      # FC"NAME"(3): an empty word before (
                    i += 2
                    prev = ("str", nxt[1])
                    continue
            elif kind == "fn":
                self.operand(variable_operand(text, "fn"))
                if self.keyword != "DEF" or self.operands > 1:
                    # the call's word is held: an operand right after it is stored in it
                    # (PRINT FNAB[1], FNA applied to B[1], takes a word fewer than
                    # PRINT FNA(B[1]); firmware probe tests/firmware/entry/words_entry_forms)
                    self.pending = _EMPTY_WORD if USER_FN == NONE else USER_FN
            elif kind == "var" and self.rom == MATRIX_ROM and not text.endswith("$") \
                    and "paren" not in self.stack:
                dims = self._matrix_dims() if self.operands == 0 else 0
                self.operand(variable_operand(text, {1: "array1", 2: "array2"}.get(dims, "whole")))
            elif kind == "var":
                if text.endswith("$"):
                    self.operand(variable_operand(text, "string"))
                elif prev == ("op", "(") and i >= 2 and tokens[i - 2] == ("func", "DET"):
                    self.operand(variable_operand(text, "whole"))
                elif nxt == ("op", "["):
                    self.operand(variable_operand(text, "array2" if self._two_subscripts(i + 1) else "array1"))
                elif self.keyword in ("STORE", "LOAD") and "DATA" in self._seen and self.operands >= 1:
                    self.operand(variable_operand(text, "whole"))
                elif self.keyword in ("ENTER", "OUTPUT") and self.stack == ["paren"] and self.operands == 2:
                    self.operand(variable_operand(text, "whole"))       # the conversion table
                else:
                    self.operand(variable_operand(text))
            elif kind == "kw":
                self._seen.add(text)
                if text in ("THEN", "OF"):
                    self.flush()
                    n = tokens[i + 1][1] if i + 1 < len(tokens) else "0"
                    self.words += [word(KEYWORD, THEN_OPERAND if text == "THEN" else OF_OPERAND, True), int(n)]
                    self.operands += 1
                    i += 2
                    self.after = ","
                    prev = ("num", n)
                    continue
                if text in KEYWORD_OPERANDS:
                    self.flush()
                    self.words.append(word(KEYWORD, KEYWORD_OPERANDS[text]))
                    self.pending = NONE
                elif text in MATRIX_WORDS:
                    self.flush()
                    self.words.append(word(KEYWORD, MATRIX_WORDS[text]))
                else:
                    self.hold({"TO": TO, "STEP": STEP, "AND": AND, "OR": OR, "NOT": NOT}[text])
            else:  # an operator or a bracket
                if text == "(":
                    self.hold(OPEN)         # TRN(A), INV(A) hold a matrix; (X+1)*B a number
                    self.stack.append("matrix" if prev and prev[0] == "kw" and prev[1] in MATRIX_WORDS
                                      else "paren")
                elif text == "[":
                    self.hold(BRACKET_OPEN)
                    self.stack.append("string" if prev and prev[1].endswith("$") else "array")
                elif text == "]":
                    self.hold(BRACKET_CLOSE)
                    if self.stack:
                        self.stack.pop()
                elif text == ")":
                    self.hold(CLOSE)
                    if self.stack:
                        self.stack.pop()
                elif text == ",":
                    self.hold(SUB_COMMA if self.stack and self.stack[-1] == "array"
                              and self.rom != MATRIX_ROM else COMMA)
                elif text == ";":
                    self.hold(SEMICOLON)
                elif text in "-+" and unary_place:
                    if self.keyword == "DATA" and nxt[0] == "num" and text == "-":
                        negative = True
                    else:
                        self.hold(NEGATE if text == "-" else POSITIVE)
                elif string_statement and text in STRING_RELATIONS and self.keyword == "IF" \
                        and (prev and (prev[1].endswith("$") or prev[1] == "]")):
                    self.flush()
                    self.words.append(word(KEYWORD, STRING_RELATIONS[text]))
                    self.pending = NONE
                elif text == "=" and (self.keyword == "IF" or (string_statement and self.keyword in ("", "LET"))) \
                        and not self.stack:
                    self.hold(RELATION_EQUALS)
                else:
                    self.hold(BINARY[text])
            self.after = text if kind in ("op", "kw") else ""
            prev = (kind, text)
            i += 1
        self.flush()
        return self.words

    def _matrix_dims(self) -> int:
        """MAT A=CON[2,3], REDIM A[2,2]: the target is stored with the new dimensions."""
        for k, (kind, text) in enumerate(self.tokens):
            if text == "[":
                return 2 if self._two_subscripts(k) else 1
        return 0

    def _two_subscripts(self, at: int) -> bool:
        depth = 0
        for kind, text in self.tokens[at:]:
            if text in ("[", "("):
                depth += 1
            elif text in ("]", ")"):
                depth -= 1
                if depth == 0:
                    return False
            elif text == "," and depth == 1:
                return True
        return False


def _format_words(spec: str) -> list[int]:
    """FORMAT F10.2,3X,E12.4 -> words (count, letter with width, decimals): each item
    after the first behind a comma word, a repeat count an integer operand before the
    item (``3F5.1``, ``2B``, ``5"AB"``), a letter a keyword word (``B``, ``X``, ``/``).
    Firmware probe tests/firmware/entry/format_words: ``FORMAT B`` 4 words, ``B,B`` 6,
    ``5"AB"`` 6, ``E10.2,B,B`` 11."""
    out: list[int] = []
    pending: int | None = MAINFRAME
    for item in _split_format(spec):
        repeated = re.fullmatch(r'(\d*)(".*")', item)
        if repeated:                        # "text" or n"text": the count as for a field
            count, text = repeated.groups()
            if count:
                out += [word(pending if pending is not None else NONE, INTEGER, True), int(count)]
            elif pending is not None:
                out.append(word(pending))
            out += string_words(text[1:-1])
            pending = COMMA
            continue
        m = re.fullmatch(r"(\d*)([FEBX/])(\d*)(?:\.(\d+))?", item)
        if not m:
            raise ProgramWordsError(f"FORMAT item {item!r} cannot be stored")
        count, letter, width, decimals = m.groups()
        code = {v: k for k, v in FORMAT_LETTERS.items()}[letter]
        if count:
            out += [word(pending if pending is not None else NONE, INTEGER, True), int(count)]
            pending = None
        if pending is not None:
            out.append(word(pending))
            pending = None
        if width:
            out += [word(KEYWORD, code << 5 | INTEGER, True), int(width)]
        else:
            out.append(word(KEYWORD, code << 5))
        if decimals is not None:
            out += [word(KEYWORD, 9 << 5 | INTEGER, True), int(decimals)]
        pending = COMMA
    return out


def _split_format(spec: str) -> list[str]:
    items, quoted, cur = [], False, ""
    for ch in spec.strip():
        if ch == '"':
            quoted = not quoted
        if ch == "," and not quoted:
            items.append(cur)
            cur = ""
        elif quoted or ch != " ":
            cur += ch
    return items + [cur]


def statement_keyword(text: str) -> tuple[str, str]:
    """Listed statement -> (keyword, the rest); '' for an assignment without LET."""
    for k in _STATEMENT_WORDS_BY_INITIAL.get(text[:1], ()):
        if text.startswith(k):
            return k, text[len(k):]
    return "", text


def statement_rom(keyword: str, tokens: list[tuple[str, str]]) -> int:
    if keyword in _CASSETTE_WORDS:
        return CASSETTE
    if keyword in _ROM_OF_WORD:
        return _ROM_OF_WORD[keyword]
    if keyword in _MATRIX_WORDS:
        return MATRIX_ROM
    if keyword in _STRING_ROM_WORDS:
        if keyword == "":
            return STRING_ROM if tokens and tokens[0][1].endswith("$") else MAINFRAME
        if keyword == "DATA":
            return STRING_ROM if any(k == "str" for k, _ in tokens) else MAINFRAME
        if _string_variable_outside_functions(tokens):
            return STRING_ROM
    if keyword in _PLOTTER_WORDS:
        return PLOTTER_ROM
    return MAINFRAME


def _string_variable_outside_functions(tokens: list[tuple[str, str]]) -> bool:
    depth_in_function = []
    depth = 0
    for k, (kind, text) in enumerate(tokens):
        if kind == "func" and text in ("LEN", "POS", "VAL"):
            depth_in_function.append(depth + 1)
        elif text == "(":
            depth += 1
        elif text == ")":
            if depth_in_function and depth_in_function[-1] == depth:
                depth_in_function.pop()
            depth -= 1
        elif kind == "var" and text.endswith("$") and not depth_in_function:
            return True
    return False


def encode_line(number: int, statement: str, typed: str = "") -> list[int]:
    """A line as LIST shows it (the line number apart) -> its stored words; ``typed``, the
    statement as it was typed, gives the constants' digits as the keyboard stored them."""
    try:
        return _encode_line(number, statement, typed)
    except (ValueError, KeyError, IndexError, StopIteration) as err:
        if isinstance(err, ProgramWordsError):
            raise
        raise ProgramWordsError(f"line {number}: {statement!r} cannot be stored") from None


def _typed_numbers(typed: str) -> list[str]:
    try:
        return [t for k, t in _lex(typed) if k == "num"]
    except ProgramWordsError:
        return []


def _encode_line(number: int, statement: str, typed: str = "") -> list[int]:
    statement = statement.strip()
    keyword, rest = statement_keyword(statement)
    if keyword == "REM":
        text = rest
        body = [word(MAINFRAME) | (ord(text[0]) & 0xFF if text else 0)]
        tail = text[1:]
        codes = [ord(c) & 0xFF for c in tail] + ([0] if len(tail) % 2 else [])
        body += [(codes[k] << 8) | codes[k + 1] for k in range(0, len(codes), 2)]
    elif keyword == "FORMAT":
        body = _format_words(rest)
    elif keyword in _NOT_ENCODED:
        raise ProgramWordsError(f"line {number}: {keyword} statements cannot be stored yet")
    else:
        tokens = _lex(rest)
        rom = statement_rom(keyword, tokens)
        if typed and typed.replace(" ", "") != statement.replace(" ", ""):
            # the constants' digits as typed (LIST shows them in the machine's form)
            typed_numbers = _typed_numbers(typed[len(keyword.replace(" ", "")):])
            listed_numbers = [k for k, (kind, _) in enumerate(tokens) if kind == "num"]
            if len(typed_numbers) == len(listed_numbers):
                for k, literal in zip(listed_numbers, typed_numbers):
                    tokens[k] = ("num", literal)
        body = _Encoder(keyword, rom, tokens).encode()
    if keyword in ("REM", "FORMAT"):
        rom = MAINFRAME
    code = STATEMENT_CODES.get((keyword, rom))
    if code is None:
        raise ProgramWordsError(f"line {number}: {keyword or 'assignment'} cannot be stored")
    length = 2 + len(body)
    if length > 0xFF:
        raise ProgramWordsError(f"line {number} is too long to store")
    return [number, (code << 8) | length] + body


def encode_program(lines: list[tuple[int, str]]) -> list[int]:
    out: list[int] = []
    for number, statement in lines:
        out += encode_line(number, statement)
    return out


def program_words(lines: list[tuple[int, str]]) -> int:
    """The words the lines take in memory (what LIST's free-word count subtracts)."""
    return len(encode_program(lines))

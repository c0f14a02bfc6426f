"""Which entry error the machine reports for a line the grammar cannot read.

The 9830A checks a line left to right and reports the first thing it cannot accept.
From lark's failure (the position, the unexpected token, the terminals it would have
accepted there) this picks the machine's number: 5 no statement recognised, 6 bad
expression, 7 characters after the statement's end, 8 missing punctuation (lists),
14 missing comma, 15 missing '(', 16 missing ')', 18/21/22 DEF FN errors, 23 bad DATA
item, 26 missing variable, 28 missing TO, 31 bad assignment, 4 bad integer.
The rules were fitted to the oracle's ``ee_*`` cases.
"""
from __future__ import annotations

import re

from lark import Token
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from .keywords import STATEMENT_KEYWORDS, longest_first
from .operand_scan import depth_at, string_function_error, subscript_end, target_end
from .target_syntax import (IMPLIED_TARGET, OPERATORS, device_header_error, implied_target_error,
                            string_operand, target_expression_error)

KEYWORD = re.compile("(" + "|".join(longest_first(STATEMENT_KEYWORDS)) + ")")
END = {"$END", "<END-OF-FILE>"}
_CONSTANT = re.compile(r"(\d+\.?\d*|\.\d+)(E[+-]?\d+)?")
OPERAND_START = {"NUMBER", "NAME", "PI", "FUNC", "RND", "FN", "DET", "LEN", "POS", "VAL",
                 "ADDOP", "NOT", "STRING", "STRNAME", "SIGNED_NUMBER"}
LIST_STATEMENTS = {"PRINT", "DISP", "LABEL"}
_NO_ITEM_START = set(")]=<>*/^$")   # not #: PRINT # is ERROR 8
#: a string variable where an operand of a plotter statement begins (not LABEL's list)
_PLOTTER_STRING = re.compile(r"(^(SCALE|XAXIS|YAXIS|PLOT|IPLOT|CPLOT|OFFSET)|^LABEL\(\*(,[^)]*)?,"
                             r"|^(SCALE|XAXIS|YAXIS|PLOT|IPLOT|CPLOT|OFFSET).*,)[A-Z]\$")
_LET_FUNCTION = re.compile(r"(SIN|COS|TAN|ATN|EXP|LOG|LGT|SQR|ABS|INT|SGN|RND|FN[A-Z]?)[^A-Z0-9(]")


def _expected(err: UnexpectedInput) -> set[str]:
    """The terminals the statement could go on with where reading stopped.  The parser's
    states after an operand are shared by every statement (after a variable a PRINT list
    may take a quoted string), so where the parser can say which terminals it would take
    in this statement after its pending reductions, that is the set used."""
    interactive = getattr(err, "interactive_parser", None)
    if isinstance(err, UnexpectedToken) and interactive is not None and err.token.type == "FORMAT_TEXT":
        # no terminal of this state matched the text, so lark's set is that of a state
        # many statements share; the statement's own is where an end of the line would
        # stop it once the operand before is complete
        try:
            interactive.copy().feed_token(Token("$END", ""))
        except UnexpectedToken as rejected:
            return set(rejected.expected or ())
        except Exception:               # pragma: no cover - lark could not simulate
            pass
        else:
            return {"$END"}
    if isinstance(err, UnexpectedCharacters):
        return set(err.allowed or ())
    return set(getattr(err, "expected", ()) or ())


def _position(err: UnexpectedInput, text: str) -> int:
    if isinstance(err, UnexpectedToken):
        if err.token.type == "$END":
            return len(text)
        return err.token.start_pos or 0
    if isinstance(err, UnexpectedEOF):
        return len(text)
    return getattr(err, "pos_in_stream", 0) or 0


def statement_keyword(text: str) -> str | None:
    m = KEYWORD.match(text)
    return m.group(1) if m else None


#: a malformed constant before the point where reading stopped is reported first
#: (``1 END`` typed: the constant 1E has no exponent, ERROR 11)
CONSTANT_ERRORS = {11, 12, 13, 19}   # 19: A$=A"BC", A$=1"ABC": a number for a string


#: a constant with an E and no exponent digits (not a line number's 20E, not B1E)
_OPEN_EXPONENT = re.compile(r"(?<![A-Z0-9.])(\d+\.?\d*|\.\d+)E(?![+-]?[0-9])")
#: where a FORMAT line number stands (WRITE (15,200E)A$: 200 is a line number, ERROR 16)
_FORMAT_LINE = re.compile(r"^(WRITE|OUTPUT|ENTER|LABEL)\([^,()]*,$")
_WORD_AFTER_OPERAND = re.compile(r"(SIN|COS|TAN|ATN|EXP|LOG|LGT|SQR|ABS|INT|SGN|RND|LEN|POS|VAL|PI)")


def diagnose(text: str, err: UnexpectedInput, parses, prefix_error=None,
             operand_error=None, statement_error=None) -> int:
    """The error number; ``parses(prefix)`` tells whether a prefix is a whole statement,
    ``prefix_error(prefix)`` the prefix's own error (None: it is a whole statement),
    ``statement_error(text)`` the error of another statement (None: it is taken)."""
    expected = _expected(err)
    pos = _position(err, text)
    if pos < len(text) and text[pos] not in LEGAL:
        return _stray_character(text, pos, parses)
    keyword = statement_keyword(text)
    before = prefix_error(text[:pos]) if prefix_error is not None and 0 < pos < len(text) else 0
    if before in CONSTANT_ERRORS:
        return before
    for constant in _OPEN_EXPONENT.finditer(text):
        if constant.start() < pos and text[:constant.start()].count('"') % 2 == 0 \
                and not _FORMAT_LINE.search(text[:constant.start()]):
            return 11               # A[I]=[[I]+1E, X=1E-*$5Y: a constant with no exponent
            #                         digits, found as it is read (before the missing ']')
    if keyword is None:
        code = implied_target_error(text, pos, statement_error)
        if code:
            return code
    code = device_header_error(text, pos, statement_error)
    if code:
        return code
    if re.search(r"(^|[^A-Z])D?FC$", text[:pos]) and text[pos:pos + 1] != '"':
        return 19                   # X=FNB(1)+FC2): FC wants a quoted name first
    assigned = re.match(r'(LET)?[A-Z]\$(\[[^]]*\])?=', text)
    if assigned is not None and pos >= assigned.end() and not re.match(r'[A-Z]\$|"', text[assigned.end():]):
        return 19                   # A$=-"ABC", A$=(B+CX)/2, X$=P#S(A$,"B"): the operand
        #                             after a string's '=' is no string, whatever follows
    if _STRING_FUNCTION_OPEN.search(text[:pos]):
        return 71                   # firmware probe control/string_rules (str_entry)
    function = string_function_error(text, pos)
    if function is not None:
        return function             # IF POS(A$B$)>0 ... 14, IF POS(A$,B$>0 ... 16
    tab = _tab_error(text, keyword, pos)
    if tab and not (text.startswith(("TAB", "SPA", "LIN"), pos)
                    and ("EQUAL" in expected or "INT" in expected or (keyword == "IF" and "THEN" in expected))
                    and not expected & OPERAND_START) \
            and not (keyword in LIST_STATEMENTS and before == 6) \
            and not (text.startswith(("TAB", "SPA", "LIN"), pos) and _FORMAT_LINE.search(text[:pos])):
        # (FORMTA BLEN: FOR M, then no '=': ERROR 30; THEN TAB 60: no line number, 4;
        # DISP ;XSPA3): the list is wrong before, 6; ENTER (13,TAB20A): no FORMAT line, 4)
        return tab
    if 0 < pos < len(text) and depth_at(text, pos) > 0 and re.match(_WORD_AFTER_OPERAND, text[pos:]) \
            and re.search(r"[A-Z0-9$\])]$", text[:pos]) and not re.search(r"(FN|[A-Z]{2})$", text[:pos]):
        return 16                   # B$[I,J LEN+1]: after an operand the subscript wants ']'
    written = re.match(r"(WRITE|OUTPUT|ENTER)\([^(),]*,([0-9]+)(?![0-9])", text)
    if written is not None and pos >= written.end() and not 1 <= int(written.group(2)) <= 9999:
        return 4                    # WRITE (15,0)A$,[  ENTER (13,0)EA,B  WRITE (152,00A$: the FORMAT line is read first
    second = _STRING_SECOND.search(text[:pos])
    if second is not None:
        if second.group(1) == "IF" and text[pos:pos + 1].isalpha():
            return 70               # IF A$=B THEN 100: a numeric variable (probe entry/ee_random3)
        return 19
    if keyword == "LABEL" and {"INT", "STAR"} <= expected:
        return 4                    # LABEL (A$)"X": no FORMAT line (ee_plot_strings)
    if string_operand(text, pos):
        return 18                   # a string where a number belongs: PRINT "A"+B$, AND A$=
    plotter_string = _PLOTTER_STRING.search(text)
    if plotter_string is not None and plotter_string.end() - 1 <= pos:
        return 18                   # PLOT 1,A$  SCALE A$,1,2,3  LABEL (*,1,2,A$)"X": a
        #                             string variable where a plotter operand begins
        #                             (firmware probe plotter_firmware/rom_rules/ee_plot_strings)
    if re.match(r'(LET)?[A-Z][0-9]?(\[[^]]*\])?=[A-Z]\$', text) and pos > text.index("$"):
        return 18                   # LET A=B$CC*D: a string variable in a number's place
    if keyword in LIST_STATEMENTS and re.search(r"(^(PRINT|DISP)|[,;])[A-Z][0-9]\[", text[:pos + 1]):
        return 8                    # PRINT A1[,2]: the simple variable A1, then no separator
    if re.match(r'(LET)?[A-Z][0-9]?(\[[^]]*\])?="', text) and pos > text.index('"'):
        return 6                    # X="A"-1: a quoted string is no numeric operand
    if keyword == "RESTORE" and before == 4:
        return 4                    # RESTORE 0, : the line number is wrong first
    if text[:pos].endswith("FN") and pos - 2 >= len(keyword or "") and not text[pos:pos + 1].isalpha():
        return 21                   # PRINT FN(1): no function letter
    if keyword in LIST_STATEMENTS and before == 6:
        return 6                    # DISP ,AB  PRINT A;,CB: the list before is wrong already
    if keyword in LIST_STATEMENTS and 0 < pos < len(text) and text[pos] in _NO_ITEM_START \
            and re.search(r"(^(PRINT|DISP|LABEL\([^)]*\))|[,;])$", text[:pos]):
        return 6                    # PRINT )1E5, DISP A,=B, PRINT $"X": no item begins so
    if keyword in LIST_STATEMENTS and 0 < pos < len(text) and text[pos - 1] == '"' \
            and text[:pos].count('"') % 2 == 0 and text[pos] not in ",;":
        # after a quoted string an item may follow with no separator, so what stands
        # there is read as an expression: PRINT "A"="A" ERROR 6 (probe entry/ee_random1)
        return 6
    if (keyword in LIST_STATEMENTS or text.startswith("MATPRINT")) and before == 8:
        return 8                    # MAT PRINT THEN$: the matrix T, then no separator
    if (keyword in LIST_STATEMENTS or text.startswith("MATPRINT")) and 0 < pos < len(text) \
            and before is None:
        # a whole list, then more: a separator where no item follows is 6, anything else
        # is the missing separator (PRINT 1 PRINT, PRINT A$+B$: ERROR 8)
        return 6 if text[pos] in ",;" else 8
    if keyword == "WRITE" and 0 < pos < len(text) and before is None \
            and re.search(r"\)[^)]*[A-Z]\$", text[:pos]) and text[pos] not in ",;" \
            and re.search(r"[A-Z0-9$\])]$", text[:pos]):
        return 8                    # WRITE (15,10)A$X, A$[1]X, A$,XE: the String ROM's list, PRINT's error
                                    # for a missing separator (probe entry/ee_strings2)
    if keyword in ("WRITE", "OUTPUT") and 0 < pos < len(text) and before is None:
        return 6                    # WRITE (15,900);  WRITE (15,900)X;;  WRITE (15,10)A B
    if keyword in ("WRITE", "OUTPUT", "ENTER", "LABEL") and {"INT", "STAR"} <= expected:
        return 4                    # WRITE (15,)  WRITE (15,X)A  LABEL ()*"AB": no FORMAT line
    if keyword is None:
        target = IMPLIED_TARGET.match(text)
        whole = target_end(text, 0)
        if whole is not None and target is not None and target.end() < whole <= pos:
            target = re.compile(".{%d}" % whole).match(text)    # the subscript is part of it
        if target is None or pos <= target.end():
            return 5
    elif pos < len(keyword):
        return 5
    if keyword in ("DIM", "COM") and text[pos - 1] == "," and depth_at(text, pos) > 0:
        return 4                    # DIM B[3,POS4]: a bound is a whole number
    if keyword in ("DIM", "COM") and (pos == len(keyword) or text[pos - 1] == ","):
        return 26                   # DIM, COM 5, COM A,: no variable where one belongs
    if keyword in ("DIM", "COM"):
        if re.search(r"[A-Z]\$$", text[:pos]) and text[pos:pos + 1] not in "[(":
            return 17               # DIM A$+[20], DIM A$2$[0]: a string without its length
                                    # (firmware probe entry/ee_strings4)
        if "INT" in expected:
            return 4                # DIM A[, DIM A[], DIM A[-1], DIM A[N]: no bound
        if before is None:
            return 14               # DIM A[2];B[3], DIM A[2]B[3]: no comma after an item
    if keyword in ("FOR", "NEXT") and text[pos:pos + 1] in ("(", "[") and statement_error is not None \
            and re.match(r"[A-Z][0-9]?$", text[len(keyword):pos]) and subscript_end(text, pos) is None:
        # FORM(AT F20.1: the subscript is read before the variable is found no simple
        # one (ERROR 27), so an error inside it comes first
        code = statement_error("X=" + text[len(keyword):])
        if code and code != 7:
            return code
    code = _statement_error(keyword, text, pos, expected, before)
    if code:
        return code
    if keyword == "DEF" and re.match(r"DEFFN[A-Z][0-9]", text):
        return 15                   # DEF FNA0(X)=X*2: FNA, then no '('
    if re.search(r"FN[A-Z][0-9]", text[:pos]) and keyword != "DEF":
        return 7                    # Y=FNA3(): FNA of the constant 3, then more
    if keyword == "DEF":
        if before is None and pos > 5:
            # DEF FNF(X)=X, : characters after a whole statement; DEF FNA(X))=X*2: no '='
            return 7 if "=" in text[:pos] else 30
        return _def_error(text, pos, expected)
    if keyword == "TRANSFER":
        return _transfer_error(text[len(keyword):])
    if keyword == "MAT":
        code = _mat_error(text, pos, expected)
        if code:
            return code
    if keyword == "IF" and re.match(r"IF[A-Z]\$(\[[^]]*\])?$", text[:pos]) and text[pos:pos + 1] not in "=#<>":
        return 70                        # a string where IF needs a relation: IF A$ THEN,
                                         # IF A$+=B$, IF A$[1,1]"#X" (probe entry/ee_strings1)
    if keyword == "ENTER" and text.startswith("FOR", pos):
        return 16
    if keyword == "DATA":
        return 7 if pos > 4 and text[pos - 1] not in ",A" and (text[pos - 1].isalnum() or text[pos - 1] in '."') else 23
    if keyword in ("READ", "INPUT") and (pos == len(keyword) or "NAME" in expected) \
            and depth_at(text, pos) == 0:
        return 26
    header = re.match(r"ENTER\([^()]*\)", text)
    if header is not None and pos == header.end() < len(text) and not text[pos].isalpha():
        return 26                   # ENTER (13,20)+,B: no variable (an empty list is taken)
    if header is not None and header.end() < pos < len(text) and text[pos] != "," \
            and depth_at(text, pos) == 0 and re.search(r"[A-Z0-9$\])]$", text[:pos]):
        return 16                   # ENTER (13,20)A;B  ENTER (13,20)A B: an item, then no ','
    if keyword == "ENTER" and "NAME" in expected and text[:pos].count("(") == text[:pos].count(")") > 0:
        return 26                   # ENTER (13,20)A,  ENTER (13,20)+,B: no variable
    if keyword == "IF" and "INT" in expected:
        return 4
    if keyword == "LET":
        # LET reads an operand, then wants it to be a variable: a function wanting its
        # argument where '=' stands is 6 (LET SIN=1, LET RND=1, LET FNA=1), a whole
        # operand that is no variable 31 (LET PI=3, LET 1=A) (probe entry/ee_random1)
        if _LET_FUNCTION.match(text, 3):
            return 6
        if re.match(r"PI|[0-9.]", text[3:]):
            return 31
    if keyword == "LET" and pos >= (whole := target_end(text, 3) or len(text) + 1) \
            and text[whole:whole + 1] != "=":
        # the target, then no '=': a string's is 30 (the String ROM's LET A$B=), a
        # number's 31 (LET AA=2, LET X), unless what follows is an operator and the
        # target read as an expression has an error of its own (LET A-=B$ 6)
        if "$" in text[3:whole]:
            return 30
        if text[whole:whole + 1] in OPERATORS:
            return target_expression_error(text[3:], statement_error) or 31
        return 31
    if keyword == "LET" and "EQUAL" in expected and pos > 3 and "=" not in text[:pos]:
        return 31
    if re.search(r"FN[A-Z]$", text[:pos]):
        return 6
    if expected & END or not expected or before is None:
        if keyword in LIST_STATEMENTS and ("COMMA" in expected or "SEMI" in expected):
            return 6 if text[pos:pos + 1] in (",", ";") else 8
        if keyword == "MAT" and "SEMI" in expected:
            return 8
        return 7
    # a quoted string may follow any PRINT item, so the parser's states after an operand
    # expect one in every statement: it does not make an operand expected
    # and right after an operand + - are operators, not the sign of a new operand
    after_operand = pos > 0 and (text[pos - 1].isalnum() or text[pos - 1] in ')]$."')
    operands = bool(expected & (OPERAND_START - {"STRING"} - ({"ADDOP"} if after_operand else set())))
    if keyword == "FOR" and "TO" in expected:
        return 28
    if ({"RPAR", "RSQB"} & expected) and not operands:
        return 16
    if "LPAR" in expected and not operands:
        return 15
    if "COMMA" in expected and not operands:
        return 14
    if "EQUAL" in expected and not operands:
        return 31
    return 6


#: LEN(, POS( and VAL( take a string variable only: LEN("ABC"), LEN(X), VAL("2") are ERROR 71
_STRING_FUNCTION_OPEN = re.compile(r"(LEN|POS|VAL)\($")
#: POS's second operand, and what a string is compared with, must be a string (POS(A$,5),
#: IF A$=1 THEN 20: ERROR 19)
_STRING_SECOND = re.compile(r"(POS\(|IF)[A-Z]\$(\[[^]]*\])?(,|=|#|<>|<=|>=|<|>)$")


def _statement_error(keyword: str | None, text: str, pos: int, expected: set[str],
                     before: int | None) -> int:
    """The errors particular to one statement's operands (firmware probes
    tests/firmware/entry/entry_forms, entry_misc); 0 when none applies."""
    at = text[pos:pos + 1]
    if keyword in ("FIXED", "FLOAT") and pos == len(keyword):
        return 4                    # FIXED, FIXED N, FIXED (2), FLOAT -1: no digit count
    if keyword in ("GOTO", "GOSUB"):
        if "OF" in expected:
            return 25               # GOTO 100,200: an expression wants OF
        if "OF" in text[:pos]:
            selector = text[len(keyword):text.index("OF")].strip()
            if _CONSTANT.fullmatch(selector):
                return 14           # GOTO 2 OF, GOTO 2 OF 1.5: after a constant selector
            if "INT" in expected:
                return 4            # GOTO X OF: no line number
            if before is None and pos < len(text):
                return 14           # GOTO X OF 10)0,200: no comma after a line number
        elif before in (None, 25) and 0 < pos < len(text):
            return 25               # GOTO 0X10, GOTO X OOF 10: the expression wants OF
    if keyword == "RESTORE" and pos == len(keyword):
        return 4                    # RESTORE X
    if keyword == "IF" and "THEN" in expected and not text.startswith("THEN", pos) \
            and depth_at(text, pos) == 0:
        return 24                   # IF X=1 GOTO 100
    if keyword == "NEXT" and pos == len(keyword):
        return 27                   # NEXT, NEXT 5: no simple variable
    if keyword == "NEXT" and re.match(r"NEXT[A-Z][0-9]?$", text[:pos]) and at in "([":
        return 27                   # NEXT I(1): an array element is no simple variable
    if keyword == "NEXT" and pos == len(keyword) + 1 and at == "$":
        return 18                   # NEXT A$
    if keyword == "FOR":
        if pos == len(keyword) or (pos == len(keyword) + 1 and at in "([=") or (
                pos == len(keyword) + 2 and text[pos - 1].isdigit() and at in "(["):
            return 27               # FOR =1, FOR 5=1, FOR I(1)=1: no simple variable
        if at == "$" and pos <= len(keyword) + 1:
            return 18               # FOR A$=1
        if "EQUAL" in expected and pos <= len(keyword) + 2:
            return 30               # FOR I TO 2
        if before is None and "STEP" not in text[:pos]:
            return 29               # FOR I=1 TO 2 X, FOR I=1 TO 10 BY 2
    if keyword == "DATA" and re.match(r"[+-](?![0-9.])", text[pos:]) and text[pos - 1] in ",A":
        return 13                   # DATA -, DATA +-1: a sign without a number
    if keyword == "MAT" and text[:pos] == "MATREAD":
        return 26                   # MAT READ without a matrix
    return 0


#: where a TAB begins an item: after the keyword, a separator, a string, or the
#: (select code, format) of WRITE / OUTPUT / LABEL
_TAB_ITEM_START = re.compile(r'(PRINT|DISP|(WRITE|OUTPUT|LABEL)\([^)]*\))$|.*[,;"$]$')


def _tab_error(text: str, keyword: str | None, pos: int) -> int:
    """TAB is a keyword wherever it is typed: in an operand's place it is ERROR 6
    (X=TAB(3), PRINT 1+TAB 3, IF TAB 3 THEN 10), and a string after it ERROR 18."""
    for m in re.finditer("TAB|SPA|LIN", text):
        i = m.start()
        if i > pos or i < len(keyword or "") or text[:i].count('"') % 2:
            continue                # not inside the keyword (PRINTABS-1 is PRINT ABS-1)
        if keyword not in LIST_STATEMENTS | {"WRITE", "OUTPUT"} or not _TAB_ITEM_START.match(text[:i]):
            # right after an item it is a second item without a separator (PRINT 1 TAB 3)
            item_end = (text[i - 1].isalnum() or text[i - 1] in ")]$") and not re.search(
                r"(THEN|TO|STEP|OF|AND|OR|NOT|GOTO|GOSUB|IF|FN[A-Z]?)$", text[:i])
            if item_end:
                # after a whole operand: PRINT 1 TAB 3 wants a separator (8), elsewhere
                # the statement has ended (X=.5+2TAB, X=RTABD(1): ERROR 7)
                if depth_at(text, i) > 0:
                    return 16       # INPUT A$[2,5TAB]: the subscript wants its ']'
                if keyword == "IF" and "THEN" not in text[:i]:
                    return 24       # IF X#0TAB THEN 10: the relation is whole, THEN wanted
                return 8 if keyword in LIST_STATEMENTS else 7
            return 6
        if re.match(r"[A-Z]\$", text[i + 3:]):
            return 18
    return 0


def _mat_error(text: str, pos: int, expected: set[str]) -> int | None:
    """MAT X=...: a missing '=' is 30; after '=' a term that is neither a matrix nor a
    function or '(k)' is 15; an operator MAT has no form for is 31."""
    if "EQUAL" in expected and re.match(r"MAT[A-Z][0-9]?$", text[:pos]):
        return 30
    if re.match(r"MAT[A-Z][0-9]", text) and pos > 4:
        return 30                   # MAT A9=B/+C: a matrix is one letter, then '='
    if "NAME" in expected and not expected & {"NUMBER", "LPAR"}:
        return 26                   # MAT A=B+, MAT PRINT, MAT 3=A: no matrix name
    if "STAR" in expected or (re.match(r"MAT[A-Z]=", text) and pos < len(text)
                              and text[pos] in "([" and re.match(r"MAT[A-Z]=[A-Z]$", text[:pos])):
        return 31                   # MAT A=(2), MAT A=(2)B, MAT A=B(1)
    if re.match(r"MAT[A-Z]=$", text[:pos]):
        return 15
    if re.match(r"MAT[A-Z]=[A-Z]$", text[:pos]) and pos < len(text):
        return 31                   # MAT A=B/C, MAT A=BB+C: no operation MAT has
    return None


LEGAL = set("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.\"$()[]+-*/^\u2191=#<>,;")


def _stray_character(text: str, pos: int, parses) -> int:
    keyword = statement_keyword(text)
    if parses(text[:pos]):
        if keyword in LIST_STATEMENTS:
            return 6 if text[:pos] == keyword or text[pos - 1] in ",;" else 8
        return 7
    return 5 if keyword is None and IMPLIED_TARGET.match(text) is None else 6


def _transfer_error(rest: str) -> int:
    """TRANSFER A$ TO B[i,j] / TRANSFER B[i,j] TO A$ (firmware probes ap2_entry1, ap2_entry2):
    no variable first 26, an array without a subscript 17, no TO 28, a string into a
    string 18, an array element into an array 19."""
    string = re.match(r"[A-Z]\$(\[[^]]*\])?", rest)
    numeric = re.match(r"[A-Z][0-9]?(\[[^]]*\]|\([^)]*\))?", rest)
    source = string or numeric
    if source is None:
        return 26
    if string is None and numeric is not None and not numeric.group(1):
        return 17
    after = rest[source.end():]
    if not after.startswith("TO"):
        return 28
    target = after[2:]
    if re.match(r"[A-Z]\$", target):
        return 18 if string else 6
    if re.match(r"[A-Z]", target):
        return 19 if not string else (17 if not re.match(r"[A-Z][0-9]?[[(]", target) else 6)
    return 26


def _def_error(text: str, pos: int, expected: set[str]) -> int:
    if pos <= 5:
        return 21
    if text[pos:pos + 1] == "$":
        return 18
    if text[pos - 1:pos] == "(" and "NAME" in expected and "=" not in text[:pos]:
        return 22
    if expected & OPERAND_START or pos >= len(text):
        return 6
    if "LPAR" in expected:
        return 15
    if "RPAR" in expected:
        return 16
    return 6

"""Entry checks of what a line begins with: an assignment's target, an expression read as
one, the header of WRITE, OUTPUT and ENTER, and a string variable met as an operand.

The firmware reads a line left to right and reports the first thing it cannot take; these
functions find where it stops for the lines the grammar reads further (``syntax_errors``
asks them).  ``statement_error`` is the parser's own diagnosis of a text typed as a
statement (None: taken).
"""
from __future__ import annotations

import re

from .operand_scan import depth_at, target_end

#: a simple variable, as an assignment's target begins
IMPLIED_TARGET = re.compile(r"[A-Z][0-9]?\$?")
#: the operators that may follow an operand
OPERATORS = set("+-*/^<>#\u2191")


#: the functions a line may begin with: it is then read as an expression, the target
#: of an assignment (LENZ=1 ERROR 15: LEN wants '('; SIN(X)=1 ERROR 5)
_FUNCTION_FIRST = re.compile(r"(SIN|COS|TAN|ATN|EXP|LOG|LGT|SQR|ABS|INT|SGN|RND|LEN|POS|VAL|DET|RES|PI|FN)")


def target_expression_error(text: str, statement_error) -> int | None:
    """The error of an assignment's target read as an expression up to its '=' (A-=B$
    6, X/=SIN(Y) 6, R<3ETURN 11, I+A$<="M" 18); None for a whole expression (the
    caller's error: it is no variable)."""
    if statement_error is None:
        return None
    target_text = re.split(r"(?<![<>])=", text)[0]      # A<=C$ is one relation
    code = statement_error("X=" + target_text)
    if code == 7 and re.search(r"[<>]=", target_text) \
            and statement_error("IF" + target_text + "THEN10") == 18:
        code = 18                   # A<=C$: a string in the relation
    if code == 18 and re.match(r"[A-Z][0-9]?\$?(\[[^]]*\])?[-+*/^<>#]\$", target_text):
        return 6                    # A>$B=..., A#$[2,3]=..., A-$FN=: no operand after the
        #                             operator ($ begins none; firmware probe entry/ee_strings1)
    return None if code == 7 else code


def implied_target_error(text: str, pos: int, statement_error) -> int | None:
    """A line with no statement word is an assignment: its target (a variable and its
    subscript) is read first and must be followed by '=' or by an operator (then the
    target is read as an expression: its own error, else 5); anything else is ERROR 5
    (A[2,3]B$, ITABF X#0, A$TAB=B$).  A line beginning with a function is read as an
    expression the same way.  None: the target is whole and followed by '=', or reading
    stopped inside its subscript (the subscript's error)."""
    if _FUNCTION_FIRST.match(text):
        return target_expression_error(text, statement_error) or 5
    if IMPLIED_TARGET.match(text) is None:
        return 5
    whole = target_end(text, 0)
    if whole is None or pos < whole or text[whole:whole + 1] == "=":
        return None
    if text[whole:whole + 1] in OPERATORS and "$" not in text[:whole]:
        return target_expression_error(text, statement_error) or 5
    return 5                        # A$#B$[1,2], A$+=B$: a string target is no operand


def device_header_error(text: str, pos: int, statement_error) -> int | None:
    """WRITE/OUTPUT/ENTER (select code, FORMAT line): after a whole select code anything
    but ',' is ERROR 14 (WRITE (15), ENTER (PI13,20)); after the FORMAT line OUTPUT and
    ENTER may name a conversion table, so anything but ',' or ')' is 14 there too
    (OUTPUT (13,2TAB0)X; WRITE (15,1X00) is 16)."""
    header = re.match(r"(WRITE|OUTPUT|ENTER)\(", text)
    if header is None or pos >= len(text) or depth_at(text, pos) != 1 or statement_error is None:
        return None
    inside = text[header.end():pos]
    if "," not in inside:
        if inside and text[pos] != "," and statement_error("X=" + inside) is None:
            return 14
        return None
    select, _, line = inside.partition(",")
    if header.group(1) != "WRITE" and re.fullmatch(r"[0-9]+|\*", line) and text[pos] not in ",)":
        return 14
    return None


def string_operand(text: str, pos: int) -> bool:
    """Whether reading stopped at a string variable that is an operator's operand."""
    start = pos - 1 if text[pos:pos + 1] == "$" else pos
    if not re.match(r"[A-Z]\$", text[start:]) or start == 0:
        return False
    if text[start - 1] == "," and depth_at(text, start) > 0 and not re.search(r"POS\([^()]*$", text[:start]) \
            and re.search(r"[A-Z]\$?[\[(][^\[\]()]*$", text[:start]):
        return True                 # LET B$[I,J$1]: a string as a subscript
    if text[start - 1] == "=" and (text.startswith("IF") or depth_at(text, start) > 0):
        return True                 # IF 1=A$ THEN 20, A$[2,3=B$: a string after a number's
        #                             relation (inside a subscript '=' is one)
    return text[start - 1] in "+-*/^([<>#" or re.search(r"(AND|OR|NOT|TO|STEP|GOTO|GOSUB)$", text[:start]) is not None \
        or _NUMERIC_FUNCTION.search(text[:start]) is not None
    #                               IF SIN A$<="M": the operand of a numeric function


_NUMERIC_FUNCTION = re.compile(r"(SIN|COS|TAN|ATN|EXP|LOG|LGT|SQR|ABS|INT|SGN)$")

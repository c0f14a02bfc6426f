"""Typed syntax tree of a 9830A program line: one dataclass per expression and statement kind.

Nothing here knows lark; the parser builds these, the compiler and the lister read them.
Numeric constants carry their value (a 12-digit Decimal) and the text LIST prints.
"""
from __future__ import annotations

from dataclasses import field, fields, is_dataclass
from decimal import Decimal
from typing import Optional, Union

from .format_spec import FormatSpec
from .nodes import dataclass


# ---- expressions ---------------------------------------------------------------
@dataclass(frozen=True)
class Num:
    value: Decimal
    text: str                      # as LIST prints it


@dataclass(frozen=True)
class Var:
    name: str                      # "A", "A1"


@dataclass(frozen=True)
class Element:
    name: str
    subscripts: tuple["Expr", ...]


@dataclass(frozen=True)
class Paren:
    inner: "Expr"                  # typed in ( ) or [ ]; LIST shows ( )


@dataclass(frozen=True)
class Pi:
    pass


@dataclass(frozen=True)
class Unary:
    op: str                        # "-", "+", "NOT"
    operand: "Expr"


@dataclass(frozen=True)
class Binary:
    op: str                        # + - * / ^ = # < > <= >= AND OR
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class Call:
    func: str                      # SIN COS ... SGN, RND
    arg: "Expr"


@dataclass(frozen=True)
class FnCall:
    letter: str
    arg: "Expr"


@dataclass(frozen=True)
class Det:
    matrix: str


@dataclass(frozen=True)
class StrLen:
    var: "StrRef"


@dataclass(frozen=True)
class StrPos:
    var: "StrRef"
    pattern: Union["Str", "StrRef"]


@dataclass(frozen=True)
class StrVal:
    var: "StrRef"


@dataclass(frozen=True)
class Res:
    """RES: the last result computed at the keyboard."""


@dataclass(frozen=True)
class Call2:
    func: str                      # ROT INOR BIAND (Extended I/O)
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class FcCall:
    name: str                      # FC"NAME" arg (Advanced Programming I)
    arg: "Expr"


@dataclass(frozen=True)
class PrintControl:
    """SPA n, LIN n, WBYTE n as a PRINT/WRITE/OUTPUT item (Extended I/O)."""
    kind: str
    arg: "Expr"


@dataclass(frozen=True)
class Str:
    text: str                      # without the quotes


@dataclass(frozen=True)
class StrRef:
    name: str                      # "A$"
    start: Optional["Expr"] = None
    end: Optional["Expr"] = None


@dataclass(frozen=True)
class StrRelation:
    op: str
    left: StrRef
    right: Union[Str, StrRef]


@dataclass(frozen=True)
class Tab:
    column: "Expr"


def is_text(node) -> bool:
    """Whether a value node is a string (a literal or a string variable) rather than a number."""
    return isinstance(node, (Str, StrRef))


Expr = Union[Num, Var, Element, Paren, Pi, Unary, Binary, Call, FnCall, Det, StrLen,
             StrPos, StrVal, Res, Call2, FcCall]
Target = Union[Var, Element, StrRef]


# ---- statements ----------------------------------------------------------------
@dataclass(frozen=True)
class Let:
    targets: tuple[Target, ...]
    value: Union[Expr, Str, StrRef]
    keyword: bool = False          # typed with LET


@dataclass(frozen=True)
class PrintItem:
    value: Union[Expr, Str, StrRef, Tab]
    separator: str                 # "," ";" or "" (none / juxtaposition)


@dataclass(frozen=True)
class Print:
    items: tuple[PrintItem, ...]


@dataclass(frozen=True)
class Disp:
    items: tuple[PrintItem, ...]


@dataclass(frozen=True)
class Write:
    select_code: Expr
    format_line: Optional[int]     # None for *
    items: tuple[PrintItem, ...]   # each value with the separator after it, as PRINT's


@dataclass(frozen=True)
class Format:
    text: str
    spec: FormatSpec


@dataclass(frozen=True)
class Input:
    targets: tuple[Target, ...]


@dataclass(frozen=True)
class Read:
    targets: tuple[Target, ...]


@dataclass(frozen=True)
class Data:
    items: tuple[Union[Num, Str], ...]


@dataclass(frozen=True)
class Restore:
    line: Optional[int] = None


@dataclass(frozen=True)
class DimItem:
    name: str
    bounds: tuple[int, ...]        # () for a simple name in COM


@dataclass(frozen=True)
class Dim:
    items: tuple[DimItem, ...]
    keyword: str = "DIM"           # DIM or COM


@dataclass(frozen=True)
class MatRef:
    name: str
    dims: tuple[Expr, ...] = ()


@dataclass(frozen=True)
class Redim:
    refs: tuple[MatRef, ...]


@dataclass(frozen=True)
class Goto:
    target: Expr
    lines: tuple[int, ...] = ()    # computed GOTO ... OF
    bare: Optional[int] = None     # the item after a missing one, stored bare (language/of_list)


@dataclass(frozen=True)
class Gosub:
    target: Expr
    lines: tuple[int, ...] = ()
    bare: Optional[int] = None


@dataclass(frozen=True)
class Return:
    value: Optional[Expr] = None   # RETURN expr ends a multi-line function


@dataclass(frozen=True)
class If:
    condition: Union[Expr, StrRelation]
    line: int


@dataclass(frozen=True)
class For:
    var: str
    start: Expr
    limit: Expr
    step: Optional[Expr] = None


@dataclass(frozen=True)
class Next:
    var: str


@dataclass(frozen=True)
class Stop:
    pass


@dataclass(frozen=True)
class End:
    pass


@dataclass(frozen=True)
class Wait:
    millis: Expr


@dataclass(frozen=True)
class Def:
    letter: str
    param: str
    body: Optional[Expr]


@dataclass(frozen=True)
class Rem:
    text: str


@dataclass(frozen=True)
class NumberMode:
    kind: str                      # FIXED FLOAT STANDARD
    digits: Optional[Expr] = None


@dataclass(frozen=True)
class AngleMode:
    kind: str                      # DEG RAD GRAD


@dataclass(frozen=True)
class MatRead:
    refs: tuple[MatRef, ...]


@dataclass(frozen=True)
class MatPrint:
    items: tuple[tuple[str, str], ...]   # (name, separator)


@dataclass(frozen=True)
class MatAssign:
    target: str
    op: str                        # copy add sub mul scalar trn inv con zer idn
    operands: tuple[str, ...] = ()
    scalar: Optional[Expr] = None
    dims: tuple[Expr, ...] = ()


@dataclass(frozen=True)
class PlotterCall:
    """SCALE XAXIS YAXIS PLOT IPLOT CPLOT OFFSET PEN LETTER with their arguments."""
    keyword: str
    args: tuple[Expr, ...] = ()


@dataclass(frozen=True)
class Label:
    format_line: Optional[int]     # None for *
    params: tuple[Expr, ...]
    items: tuple[PrintItem, ...]


@dataclass(frozen=True)
class RomCall:
    """A ROM statement of a keyword and plain expression operands: BEEP, SCROLLL n,
    SCROLLR n, LOWCASE, HIGHCASE, DUP n[,m]."""
    keyword: str
    args: tuple[Expr, ...] = ()


@dataclass(frozen=True)
class IoStatement:
    """ENTER (sc,f[,table]) list / OUTPUT (sc,f[,table]) list (Extended I/O)."""
    keyword: str
    select_code: Expr
    format_line: Optional[int]     # None for *
    table: Optional[str]
    items: tuple = ()


@dataclass(frozen=True)
class Cmd:
    """CMD "..." [,items]: HP-IB commands (Extended I/O)."""
    items: tuple = ()


@dataclass(frozen=True)
class Transfer:
    """TRANSFER A$ TO B[i,j] or TRANSFER B[i,j] TO A$ (Advanced Programming I)."""
    string: StrRef
    array: Element
    to_array: bool


@dataclass(frozen=True)
class DefName:
    """DFC "NAME"(p)=expr: a function called by name, FC"NAME" (Advanced Programming I)."""
    name: str
    param: str
    body: Optional[Expr]


@dataclass(frozen=True)
class Command:
    """A command (LIST, RUN, XREF, TRACE ...): executed when typed, even with a line number."""
    word: str
    args: tuple[int, ...] = ()
    text: str = ""


Statement = Union[Let, Print, Disp, Write, Format, Input, Read, Data, Restore, Dim, Redim,
                  Goto, Gosub, Return, If, For, Next, Stop, End, Wait, Def, Rem, NumberMode,
                  AngleMode, MatRead, MatPrint, MatAssign, PlotterCall, Label, RomCall,
                  IoStatement, Cmd, Transfer, DefName]


@dataclass(frozen=True)
class Line:
    number: int
    statement: Statement
    #: the statement as typed (blank-free): the stored form keeps the digits typed
    typed: str = field(default="", compare=False)


def walk(node):
    """Every AST node inside ``node`` (itself first), through fields, tuples and lists."""
    stack = [node]
    while stack:
        item = stack.pop()
        if isinstance(item, (tuple, list)):
            stack.extend(reversed(item))
            continue
        names = field_names(item)
        if names is None:                   # a value, not a node
            continue
        yield item
        stack.extend(reversed([getattr(item, name) for name in names]))


def field_names(item) -> tuple[str, ...] | None:
    """The field names of an AST node (looked up once for each class); None for a value
    that is not a node."""
    try:
        return _FIELD_NAMES[type(item)]
    except KeyError:
        names = (tuple(f.name for f in fields(item))
                 if is_dataclass(item) and not isinstance(item, type) else None)
        _FIELD_NAMES[type(item)] = names
        return names


#: each node class's field names, looked up once (``walk``); None for the other types
_FIELD_NAMES: dict[type, tuple[str, ...] | None] = {}

"""Parse tree -> AST for the mainframe's statements, with the entry-time checks the
grammar cannot express (``BasicError`` with the firmware's error number).

``StatementBuilder`` is the one transformer the parser uses: the expression builder and
the ROMs' statement builders are mixed into it.
"""
from __future__ import annotations

from lark import Token, v_args

from ..machine.memory import NUMBER_WORDS
from ..numbers.errors import BasicError
from . import ast
from .expression_builder import ExpressionBuilder, string_value as _string_value
from .format_spec import parse_format
from .literals import number_literal
from .matrix_plotter_builders import MatrixStatements, PlotterStatements
from .rom_builders import RomStatements


def _int(token: Token) -> int:
    return int(str(token))


#: a line number a statement names (GOTO 100, THEN 100, RESTORE 100)
FIRST_LINE, LAST_LINE = 1, 9999


def _line_number(token: Token) -> int:
    """A line number after THEN, OF, RESTORE: 1 to 9999, else ERROR 4 (IF X THEN 0,
    RESTORE 10000: firmware probe tests/firmware/entry/entry_forms)."""
    number = _int(token)
    if not FIRST_LINE <= number <= LAST_LINE:
        raise BasicError(4)
    return number


@v_args(inline=True)
class StatementBuilder(RomStatements, MatrixStatements, PlotterStatements, ExpressionBuilder):
    """Builds the AST from lark's tree; semantic entry checks raise BasicError."""

    def start(self, statement):
        return statement

    def operand(self, expression):
        return expression

    # -- assignment -------------------------------------------------------------
    def let_stmt(self, _, target, value):
        return self._let(target, value, keyword=True)

    def implied_let(self, target, value):
        return self._let(target, value, keyword=False)

    def _let(self, target, value, keyword):
        targets = [target]
        # A=B=C=0: the "=" relations of the right side are further targets
        chain = _eq_chain(value)
        if len(chain) > 1 and all(_assignable(t) for t in chain[:-1]):
            targets.extend(chain[:-1])
            value = chain[-1]
        value = _string_value(value)
        is_string = ast.is_text(targets[0])
        if any(ast.is_text(t) != is_string for t in targets):
            raise BasicError(31)
        if ast.is_text(value) != is_string:
            raise BasicError(19 if is_string else (18 if isinstance(value, ast.StrRef) else 6))
        return ast.Let(tuple(targets), value, keyword)

    # -- output --------------------------------------------------------------------
    def print_stmt(self, _, items=()):
        return ast.Print(tuple(items))

    def disp_stmt(self, _, items=()):
        return ast.Disp(tuple(items))

    def bad_leading_separator(self, *_):
        raise BasicError(6)

    def print_list(self, *parts):
        items: list[ast.PrintItem] = []
        pending = None
        last_sep = True
        for part in parts:
            if isinstance(part, Token) and part.type in ("COMMA", "SEMI"):
                if pending is None:
                    raise BasicError(6)
                items.append(ast.PrintItem(pending, str(part)))
                pending = None
                last_sep = True
                continue
            value = _string_value(part)
            if pending is not None:
                if not (_is_text(pending) or _is_text(value)):
                    raise BasicError(8)
                items.append(ast.PrintItem(pending, ""))
            elif not last_sep:
                raise BasicError(8)
            pending = value
            last_sep = False
        if pending is not None:
            items.append(ast.PrintItem(pending, "\n"))
        return items

    def print_sep(self, token):
        return token

    def tab_item(self, _, column):
        return ast.Tab(column)

    def write_stmt(self, _, select, fmt, items=()):
        return ast.Write(select, fmt, tuple(items))

    def format_ref(self, token):
        # the FORMAT line is a line number: LABEL (0)"AB" is ERROR 4 (probe entry/ee_mutations5)
        return None if str(token) == "*" else _line_number(token)

    def write_list(self, *parts):
        """WRITE / OUTPUT items with their separators, as PRINT's (``;`` and a separator
        at the end are the firmware's too: ``WRITE (15,*)1;2;"B";``)."""
        return self.print_list(*parts)

    def format_stmt(self, _, text=None):
        spec = parse_format(str(text) if text is not None else "")
        return ast.Format(spec.text, spec)

    # -- input and data -------------------------------------------------------------
    def input_stmt(self, _, targets):
        return ast.Input(tuple(targets))

    def read_stmt(self, _, targets):
        return ast.Read(tuple(targets))

    def var_list(self, *targets):
        return list(targets)

    def data_stmt(self, _, *items):
        return ast.Data(tuple(items))

    def data_item(self, token):
        text = str(token)
        if text.startswith('"'):
            return ast.Str(text[1:-1])
        item = number_literal(text)
        if not item.value and item.text.startswith("-"):
            return ast.Num(item.value, item.text[1:])   # DATA -0 lists as 0 (entry/of_data)
        return item

    def restore_stmt(self, _, line=None):
        return ast.Restore(_line_number(line) if line is not None else None)

    # -- declarations -------------------------------------------------------------
    #: the largest subscript bound a numeric DIM takes (``DIM A[256]``, ``DIM K[256,2]``
    #: are stored, ``DIM A[257]`` is ERROR 4: firmware probe ``memory/dim_bounds``)
    MAX_ARRAY_BOUND = 256
    #: the most words an array's elements may take: their count must fit in 15 bits
    #: (``DIM A[90,91]``, 8190 elements, is stored, ``DIM C[128,64]``, 8192, and
    #: ``DIM F[91,91]`` are ERROR 39: firmware probe ``memory/dim_words``); one that does
    #: not fit the memory is ERROR 2 when RUN prepares the program
    MAX_ARRAY_WORDS = 32767

    def dim_numeric(self, name, *bounds):
        if len(str(name)) > 1:
            raise BasicError(14)    # DIM A1[2]: the simple name A1, then no comma
        values = tuple(_int(b) for b in bounds)
        if any(not 1 <= b <= self.MAX_ARRAY_BOUND for b in values):
            raise BasicError(4)
        if _elements(values) * NUMBER_WORDS > self.MAX_ARRAY_WORDS:
            raise BasicError(39)
        return ast.DimItem(str(name), values)

    def dim_string(self, name, bound):
        size = _int(bound)
        if not 1 <= size <= 255:
            raise BasicError(4)
        return ast.DimItem(str(name), (size,))

    def dim_simple(self, name):
        return ast.DimItem(str(name), ())

    def dim_string_unsized(self, name):
        raise BasicError(17)                # DIM A$, COM A$: a string needs its length

    def dim_stmt(self, _, *items):
        # DIM A is stored as typed; it declares nothing (firmware probe entry/entry_forms)
        return ast.Dim(tuple(items))

    def com_stmt(self, _, *items):
        return ast.Dim(tuple(items), "COM")

    def redim_stmt(self, _, *refs):
        if any(not r.dims for r in refs):
            raise BasicError(17)                 # REDIM needs the new size
        return ast.Redim(tuple(refs))

    def mat_ref(self, name, *dims):
        return ast.MatRef(str(name), tuple(dims))

    # -- control --------------------------------------------------------------------
    def goto_stmt(self, _, target, of=None, lines=None):
        return ast.Goto(target, _of_lines(target, lines)) if of else ast.Goto(_line_target(target))

    def gosub_stmt(self, _, target, of=None, lines=None):
        return ast.Gosub(target, _of_lines(target, lines)) if of else ast.Gosub(_line_target(target))

    def line_list(self, *numbers_):
        return [_int(n) for n in numbers_]

    def return_stmt(self, _, value=None):
        return ast.Return(value)

    def if_stmt(self, _, condition, _then, line):
        return ast.If(_string_value(condition), _line_number(line))

    def for_stmt(self, _, name, start, _to, limit, _step=None, step=None):
        return ast.For(str(name), start, limit, step)

    def next_stmt(self, _, name):
        return ast.Next(str(name))

    def stop_stmt(self, _):
        return ast.Stop()

    def end_stmt(self, _):
        return ast.End()

    def wait_stmt(self, _, value):
        return ast.Wait(value)

    def def_stmt(self, _, _fn, name, param, body=None):
        if len(str(name)) != 1:
            raise BasicError(15)     # DEF FNA0(X), DEF FNAB(X): FNA, then no "(" (ee_mutations10)
        if len(str(param)) != 1 and not str(param)[1:].isdigit():
            raise BasicError(22)
        return ast.Def(str(name), str(param), body)

    def fixed_stmt(self, _, digits):
        return ast.NumberMode("FIXED", _mode_digits(number_literal(str(digits))))

    def float_stmt(self, _, digits):
        return ast.NumberMode("FLOAT", _mode_digits(number_literal(str(digits))))

    def standard_stmt(self, _):
        return ast.NumberMode("STANDARD")

    def deg_stmt(self, _):
        return ast.AngleMode("DEG")

    def rad_stmt(self, _):
        return ast.AngleMode("RAD")

    def grad_stmt(self, _):
        return ast.AngleMode("GRAD")


def _is_text(node) -> bool:
    return isinstance(node, (ast.Str, ast.StrRef, ast.Tab))


def _assignable(node) -> bool:
    return isinstance(node, (ast.Var, ast.Element, ast.StrRef))


def _eq_chain(node) -> list:
    if isinstance(node, ast.Binary) and node.op == "=":
        return _eq_chain(node.left) + [node.right]
    return [node]


def _line_target(expr) -> ast.Num:
    """GOTO n / GOSUB n without OF: n is a line number, 1 to 9999 typed as a whole
    number; anything else is an expression that wants OF, ERROR 25 (GOTO X, GOTO 10.5,
    GOTO 1E2, GOTO 0, GOSUB 10000: firmware probe tests/firmware/entry/entry_forms)."""
    if isinstance(expr, ast.Num) and expr.text.isdigit() and FIRST_LINE <= expr.value <= LAST_LINE:
        return expr
    raise BasicError(25)


def of_list_error(target) -> int:
    """The error of a bad line in an OF list: ERROR 14 after a constant selector
    (GOTO 2 OF, GOTO 2 OF 1.5), ERROR 4 after any other (GOTO X OF 100,0): firmware
    probe tests/firmware/entry/of_data."""
    return 14 if isinstance(target, ast.Num) else 4


def _of_lines(target, lines) -> tuple[int, ...]:
    """The line numbers of GOTO/GOSUB ... OF, each 1 to 9999."""
    if any(not FIRST_LINE <= n <= LAST_LINE for n in lines or ()):
        raise BasicError(of_list_error(target))
    return tuple(lines) if lines else ()


def _elements(bounds: tuple[int, ...]) -> int:
    total = 1
    for b in bounds:
        total *= b
    return total


def _mode_digits(expr):
    if isinstance(expr, ast.Num) and not 0 <= expr.value <= 11:
        raise BasicError(4)
    return expr

"""Program text -> AST, with the machine's entry-time checks (``ERROR nn IN LINE mmm``).

``parse_program`` reads a whole program file the way the machine stores typed lines: a
later line with the same number replaces the earlier one, a bare number deletes a line,
and a rejected line is not stored (its error is recorded instead).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedInput, VisitError

from .. import numbers
from ..machine.errors import BasicError
from ..machine.memory import EMPTY_FREE_WORDS, NUMBER_WORDS
from . import ast
from .cassette_syntax import is_cassette_statement, parse_cassette
from .entry import MAX_LINE, split_line
from .format_spec import parse_format
from .rom_builders import RomStatements, parse_command
from .syntax_errors import diagnose

GRAMMAR = Path(__file__).with_name("grammar.lark")


@lru_cache(maxsize=1)
def lark_parser() -> Lark:
    return Lark(GRAMMAR.read_text(encoding="utf-8"), parser="lalr", lexer="contextual",
                cache=True, propagate_positions=False, maybe_placeholders=False)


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
        statement = parse_statement(typed.text)
    except BasicError as err:
        program.entry_errors.append(EntryError(typed.typed, err.code, typed.number))
        return
    if isinstance(statement, ast.Command):
        return                      # executed when typed (see machine/commands), never stored
    program.lines[typed.number] = ast.Line(typed.number, statement, typed.text)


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
    outside = "".join(text.split('"')[0::2])          # the text outside quotes
    if not outside.isascii() and any(not ch.isascii() and ch != "\u2191" for ch in outside):
        raise BasicError(6 if "=" in text else 5)
    try:
        tree = lark_parser().parse(text)
        return StatementBuilder().transform(tree)
    except VisitError as err:
        if isinstance(err.orig_exc, BasicError):
            raise err.orig_exc from None
        raise err.orig_exc
    except UnexpectedInput as err:
        raise BasicError(diagnose(text, err, _parses)) from None


def _operand(text: str):
    """One numeric operand of a cassette statement (its entry errors are the expression's)."""
    if not text:
        raise BasicError(6)
    statement = parse_statement("X=" + text)
    if not isinstance(statement, ast.Let) or len(statement.targets) != 1:
        raise BasicError(6)
    return statement.value


def _parses(text: str) -> bool:
    """Whether text alone would be a complete statement (used to classify errors)."""
    try:
        StatementBuilder().transform(lark_parser().parse(text))
    except Exception:
        return False
    return True


# ---- parse tree -> AST ---------------------------------------------------------
def _int(token: Token) -> int:
    return int(str(token))


def number_literal(text: str) -> ast.Num:
    """A typed constant: its 12-digit value and the text LIST prints (1.50 -> 1.5)."""
    mantissa, _, exponent = text.partition("E")
    sign = ""
    if mantissa[:1] in "+-":
        sign, mantissa = ("-" if mantissa[0] == "-" else ""), mantissa[1:]
    if mantissa.count(".") > 1:
        raise BasicError(12)
    if not mantissa or mantissa == ".":
        raise BasicError(6)
    if "E" in text and not exponent.lstrip("+-").isdigit():
        raise BasicError(11)
    try:
        value = numbers.constant(sign + mantissa + ("E" + exponent if "E" in text else ""))
    except OverflowError:
        raise BasicError(11) from None
    if "E" in text:
        return ast.Num(value, sign + _normalised_e_form(value))
    return ast.Num(value, sign + _listed_mantissa(mantissa))


def _normalised_e_form(value) -> str:
    """How LIST shows a constant typed with an exponent: the stored value, one digit before
    the point (12.3456789012E2 lists as 1.23456789012E+03, 1E0 as 1E+00)."""
    digits = "".join(map(str, abs(value).normalize().as_tuple().digits)) if value else "0"
    exp = abs(value).adjusted() if value else 0
    mantissa = digits[0] + ("." + digits[1:] if len(digits) > 1 else "")
    return f"{mantissa}E{'-' if exp < 0 else '+'}{abs(exp):02d}"


def _listed_mantissa(mantissa: str) -> str:
    whole, _, frac = mantissa.partition(".")
    whole = whole.lstrip("0")
    digits = whole + frac
    significant = digits.lstrip("0")
    lead = len(digits) - len(significant)
    keep = lead + numbers.DIGITS
    if len(significant) > numbers.DIGITS:
        kept = digits[:keep] + "0" * (len(digits) - keep)
        whole, frac = kept[:len(whole)], kept[len(whole):]
    frac = frac.rstrip("0")
    whole = whole or "0"
    return whole + ("." + frac if frac else "")


@v_args(inline=True)
class StatementBuilder(RomStatements):
    """Builds the AST from lark's tree; semantic entry checks raise BasicError."""

    def start(self, statement):
        return statement

    # -- expressions ------------------------------------------------------------
    def number(self, token):
        return number_literal(str(token))

    def simple_var(self, name):
        return ast.Var(str(name))

    def element(self, name, *subs):
        if len(str(name)) > 1:
            raise BasicError(5)
        return ast.Element(str(name), tuple(subs))

    def paren(self, inner):
        return ast.Paren(inner)

    def pi(self, _):
        return ast.Pi()

    def call(self, func, arg):
        return ast.Call(str(func), arg)

    def rnd(self, _, arg):
        return ast.Call("RND", arg)

    def fn_call(self, _, name, arg):
        if len(str(name)) != 1:
            raise BasicError(21)
        return ast.FnCall(str(name), arg)

    def det(self, _, name):
        return ast.Det(str(name))

    def len_call(self, _, ref):
        return ast.StrLen(ref)

    def pos_call(self, _, ref, pattern):
        return ast.StrPos(ref, _string_value(pattern))

    def val_call(self, _, ref):
        return ast.StrVal(ref)

    def sign(self, op, operand):
        return ast.Unary(str(op), operand)

    def logical_not(self, _, operand):
        return ast.Unary("NOT", operand)

    def _chain(self, *parts):
        node = parts[0]
        for op, right in zip(parts[1::2], parts[2::2]):
            text = str(op)
            node = ast.Binary("#" if text == "<>" else ("^" if text == "\u2191" else text), node, right)
        return node

    or_expr = and_expr = rel_expr = add_expr = mul_expr = power = _chain

    def strref(self, name, start=None, end=None):
        return ast.StrRef(str(name), start, end)

    strtarget = strref

    def string_relation(self, left, op, right):
        text = str(op)
        return ast.StrRelation("#" if text == "<>" else text, left, _string_value(right))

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

    def bad_leading_separator(self, _):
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
        return None if str(token) == "*" else _int(token)

    def write_list(self, *items):
        return [_string_value(i) for i in items]

    def format_stmt(self, _, text=None):
        source = str(text) if text is not None else ""
        return ast.Format(source, parse_format(source))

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
        return number_literal(text)

    def restore_stmt(self, _, line=None):
        return ast.Restore(_int(line) if line is not None else None)

    # -- declarations -------------------------------------------------------------
    def dim_numeric(self, name, *bounds):
        if len(str(name)) > 1:
            raise BasicError(5)
        values = tuple(_int(b) for b in bounds)
        if any(not 1 <= b <= 255 for b in values):
            raise BasicError(4)
        if _elements(values) * NUMBER_WORDS > EMPTY_FREE_WORDS:
            raise BasicError(39)
        return ast.DimItem(str(name), values)

    def dim_string(self, name, bound):
        size = _int(bound)
        if not 1 <= size <= 255:
            raise BasicError(4)
        return ast.DimItem(str(name), (size,))

    def dim_simple(self, name):
        return ast.DimItem(str(name), ())

    def dim_stmt(self, _, *items):
        if any(not i.bounds for i in items):
            raise BasicError(17)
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
        return ast.Goto(target, tuple(lines) if lines else ()) if of else ast.Goto(_line_target(target))

    def gosub_stmt(self, _, target, of=None, lines=None):
        return ast.Gosub(target, tuple(lines) if lines else ()) if of else ast.Gosub(_line_target(target))

    def line_list(self, *numbers_):
        return [_int(n) for n in numbers_]

    def return_stmt(self, _, value=None):
        return ast.Return(value)

    def if_stmt(self, _, condition, _then, line):
        return ast.If(_string_value(condition), _int(line))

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
            raise BasicError(21 if str(name)[1:].isdigit() else 15)
        if len(str(param)) != 1 and not str(param)[1:].isdigit():
            raise BasicError(22)
        return ast.Def(str(name), str(param), body)

    def fixed_stmt(self, _, digits):
        return ast.NumberMode("FIXED", _mode_digits(digits))

    def float_stmt(self, _, digits):
        return ast.NumberMode("FLOAT", _mode_digits(digits))

    def standard_stmt(self, _):
        return ast.NumberMode("STANDARD")

    def deg_stmt(self, _):
        return ast.AngleMode("DEG")

    def rad_stmt(self, _):
        return ast.AngleMode("RAD")

    def grad_stmt(self, _):
        return ast.AngleMode("GRAD")

    # -- matrix -------------------------------------------------------------------------
    def mat_read(self, _mat, _read, *refs):
        return ast.MatRead(tuple(refs))

    def mat_print(self, _mat, _print, *items):
        return ast.MatPrint(tuple(items))

    def mat_print_item(self, name, sep=None):
        return (str(name), str(sep) if sep is not None else "")

    def mat_assign(self, _mat, target, rhs):
        op, operands, scalar, dims = rhs
        name = str(target)
        if op in ("mul", "trn") and name in operands:
            raise BasicError(31)
        return ast.MatAssign(name, op, operands, scalar, dims)

    def mat_copy(self, name):
        return ("copy", (str(name),), None, ())

    def mat_addsub(self, a, op, b):
        return ("add" if str(op) == "+" else "sub", (str(a), str(b)), None, ())

    def mat_mul(self, a, b):
        return ("mul", (str(a), str(b)), None, ())

    def mat_scalar(self, scalar, name):
        return ("scalar", (str(name),), scalar, ())

    def mat_trn(self, _, name):
        return ("trn", (str(name),), None, ())

    def mat_inv(self, _, name):
        return ("inv", (str(name),), None, ())

    def mat_dims(self, *dims):
        return tuple(dims)

    def mat_con(self, _, dims=()):
        return ("con", (), None, dims)

    def mat_zer(self, _, dims=()):
        return ("zer", (), None, dims)

    def mat_idn(self, _, dims=()):
        return ("idn", (), None, dims)

    # -- plotter ---------------------------------------------------------------------------
    def _plotter(self, keyword, *args):
        return ast.PlotterCall(str(keyword), tuple(args))

    scale_stmt = xaxis_stmt = yaxis_stmt = plot_stmt = iplot_stmt = cplot_stmt = _plotter
    offset_stmt = letter_stmt = pen_stmt = _plotter

    def label_stmt(self, _, fmt, *rest):
        params = tuple(r for r in rest if not isinstance(r, list))
        items = next((r for r in rest if isinstance(r, list)), [])
        return ast.Label(fmt, params, tuple(items))


def _string_value(node):
    if isinstance(node, Token) and node.type == "STRING":
        return ast.Str(str(node)[1:-1])
    return node


def _is_text(node) -> bool:
    return isinstance(node, (ast.Str, ast.StrRef, ast.Tab))


def _assignable(node) -> bool:
    return isinstance(node, (ast.Var, ast.Element, ast.StrRef))


def _eq_chain(node) -> list:
    if isinstance(node, ast.Binary) and node.op == "=":
        return _eq_chain(node.left) + [node.right]
    return [node]


def _line_target(expr) -> ast.Num:
    if isinstance(expr, ast.Num) and expr.value == expr.value.to_integral_value() and "." not in expr.text \
            and "E" not in expr.text:
        return expr
    raise BasicError(25 if not isinstance(expr, ast.Num) else 4)


def _elements(bounds: tuple[int, ...]) -> int:
    total = 1
    for b in bounds:
        total *= b
    return total


def _mode_digits(expr):
    if isinstance(expr, ast.Num) and not 0 <= expr.value <= 11:
        raise BasicError(4)
    return expr

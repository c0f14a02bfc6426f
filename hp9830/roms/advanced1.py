"""The 11279B Advanced Programming I ROM: OCT, TRANSFER, DFC/FC, BEEP, SCROLLL/SCROLLR,
LOWCASE/HIGHCASE, DUP (XREF is a command: ``machine/xref.py``).

* ``OCT n`` reads the digits of n as an octal number (``OCT 17`` is 15).
* ``DFC "NAME"(p)=expr`` defines a function called as ``FC"NAME" arg``; like DEF FN its
  parameter is local.
* ``TRANSFER A$ TO B[i,j]`` packs the string into row i of B from column j on, two
  characters to an element; ``TRANSFER B[i,j] TO A$`` unpacks it.
* ``LOWCASE``/``HIGHCASE`` switch the printer between lower case as sent and upper case.
* BEEP sounds and SCROLL moves the display: a batch run has neither to show.
"""
from __future__ import annotations

from decimal import ROUND_DOWN, Decimal

from ..language import ast
from ..machine.compiler import ROM_STATEMENTS, Compiler
from ..machine.errors import BasicError
from ..machine.expressions import ROM_EXPRESSIONS, ROM_FUNCTIONS, ExpressionCompiler


def oct_(machine, value: Decimal) -> Decimal:
    """OCT: the decimal digits of the integer part read as octal digits, as a 16-bit word
    (``OCT 177777`` is -1); a digit 8 or 9, or more than 16 bits, is ERROR 4."""
    negative = value < 0
    digits = str(abs(value).to_integral_value(rounding=ROUND_DOWN))
    if any(d in "89" for d in digits) or int(digits, 8) > 0xFFFF:
        raise BasicError(4)                 # not an octal word
    word = int(digits, 8)
    result = Decimal(word - 0x10000 if word & 0x8000 else word)
    return -result if negative else result


# -- DFC / FC ----------------------------------------------------------------------------------
def _fc(x: ExpressionCompiler, node: ast.FcCall):
    arg = x.number(node.arg)
    m = x.m
    definition = next((line.statement for line in m.lines
                       if isinstance(line.statement, ast.DefName) and line.statement.name == node.name
                       and line.statement.body is not None), None)
    if definition is None:
        def undefined():
            raise BasicError(40)
        return undefined
    body = []                                   # compiled on first call (it may call itself)

    def call():
        if not body:
            body.append(x.number(definition.body))
        return m.call_function(definition.param, body[0], arg())
    return call


# -- TRANSFER --------------------------------------------------------------------------------------
def _transfer(compiler: Compiler, index: int, st: ast.Transfer):
    m = compiler.m
    array = m.array_getter(st.array.name, len(st.array.subscripts))
    subs = [compiler.x.number(s) for s in st.array.subscripts]
    var = m.string_var(st.string.name)

    def place():
        a = array()
        values = [s() for s in subs]
        if len(values) == 1:
            values.append(Decimal(1))
        a.index(*values)                         # ERROR 42 outside the array
        row, col = (int(v) for v in values)
        return a, row, col

    if st.to_array:
        text = compiler.x.text(st.string)

        def to_array() -> None:
            a, row, col = place()
            s = text()
            words = [_pack(s[k:k + 2]) for k in range(0, len(s), 2)] + [Decimal(-1)]
            if col - 1 + len(words) > a.work_cols:
                raise BasicError(61)
            for k, w in enumerate(words):
                a.set(w, Decimal(row), Decimal(col + k))
        return to_array

    def to_string() -> None:
        a, row, col = place()
        chars = []
        for c in range(col, a.work_cols + 1):
            value = a.get(Decimal(row), Decimal(c))
            if value < 0:
                break
            chars.append(_unpack(value))
        var().assign("".join(chars).rstrip("\0"))
    return to_string


def _pack(pair: str) -> Decimal:
    codes = [ord(c) & 0xFF for c in pair.ljust(2, "\0")]
    return Decimal(codes[0] * 256 + codes[1])


def _unpack(value: Decimal) -> str:
    n = int(value)
    return chr(n >> 8) + (chr(n & 0xFF) if n & 0xFF else "")


# -- statements without run-time effect here ---------------------------------------------------------
def _rom_call(compiler: Compiler, index: int, st: ast.RomCall):
    m = compiler.m
    args = [compiler.x.number(a) for a in st.args]
    if st.keyword in ("LOWCASE", "HIGHCASE"):
        lower = st.keyword == "LOWCASE"

        def set_case() -> None:
            m.printer.lower_case = lower
        return set_case

    def evaluate() -> None:                     # BEEP, SCROLLL n, SCROLLR n, DUP n[,m]
        for a in args:
            a()
    return evaluate


def _dfc(compiler: Compiler, index: int, st: ast.DefName):
    return lambda: None


ROM_FUNCTIONS["OCT"] = oct_
ROM_EXPRESSIONS[ast.FcCall] = _fc
ROM_STATEMENTS.update({ast.Transfer: _transfer, ast.RomCall: _rom_call, ast.DefName: _dfc})

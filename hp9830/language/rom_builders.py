"""Parse tree -> AST for the plug-in ROMs' statements and functions (Extended I/O,
Advanced Programming I, the String ROM's functions), mixed into ``StatementBuilder``.

Each method raises ``BasicError`` with the firmware's entry error where the grammar
accepts more than the ROM does (``TRANSFER A$ TO B`` without a subscript is ERROR 17).
"""
from __future__ import annotations

from lark import Token, Transformer, v_args

from ..numbers.errors import BasicError
from . import ast

#: commands: typed with or without a line number they are executed at once, never stored
COMMANDS: tuple[str, ...] = ("SCRATCH", "DELETE", "FETCH", "NORMAL", "SECURE", "TRACE", "AUTO",
                             "CONT", "LIST", "XREF", "RUN", "DEL", "REN", "SEC")


def parse_command(text: str) -> ast.Command | None:
    """The command a blank-free line begins with, with its integer arguments."""
    word = next((w for w in COMMANDS if text.startswith(w)), None)
    if word is None:
        return None
    rest = text[len(word):]
    args = tuple(int(a) for a in rest.split(",") if a.isdigit()) if rest else ()
    return ast.Command(word, args, rest)


def _text(node):
    if isinstance(node, Token) and node.type == "STRING":
        return ast.Str(str(node)[1:-1])
    return node


@v_args(inline=True)
class RomStatements(Transformer):
    """Builder methods for the ROM statements (lark callbacks, ``v_args(inline=True)``)."""

    # -- functions ----------------------------------------------------------------------
    def res(self, _):
        return ast.Res()

    def call2(self, func, left, right):
        return ast.Call2(str(func), left, right)

    def fc_call(self, _, name, arg):
        return ast.FcCall(str(name)[1:-1], arg)

    def print_control(self, kind, arg):
        return ast.PrintControl(str(kind), arg)

    # -- Extended I/O -------------------------------------------------------------------
    def enter_stmt(self, _, select, fmt, *rest):
        table = next((str(r) for r in rest if isinstance(r, Token)), None)
        targets = next((r for r in rest if isinstance(r, list)), [])     # ENTER (13,20): none
        return ast.IoStatement("ENTER", select, fmt, table, tuple(targets))

    def output_stmt(self, _, select, fmt, *rest):
        table = next((str(r) for r in rest if isinstance(r, Token)), None)
        items = next((r for r in rest if isinstance(r, list)), [])
        return ast.IoStatement("OUTPUT", select, fmt, table, tuple(items))

    def cmd_stmt(self, _, *items):
        return ast.Cmd(tuple(_text(i) for i in items))

    # -- Advanced Programming I --------------------------------------------------------------
    def beep_stmt(self, keyword):
        return ast.RomCall("BEEP")

    def scroll_stmt(self, keyword, amount):
        return ast.RomCall(str(keyword), (amount,))

    def case_stmt(self, keyword):
        return ast.RomCall(str(keyword))

    def dup_stmt(self, keyword, *args):
        return ast.RomCall("DUP", tuple(args))

    def element_ref(self, name, *subs):
        if len(str(name)) > 1:
            raise BasicError(5)
        return ast.Element(str(name), tuple(subs))

    def whole_array(self, name):
        raise BasicError(17)

    def transfer_to_array(self, _, string, _to, element):
        return ast.Transfer(string, element, to_array=True)

    def transfer_to_string(self, _, element, _to, name):
        return ast.Transfer(ast.StrRef(str(name)), element, to_array=False)

    def dfc_stmt(self, _, name, param, body=None):
        if len(str(param)) != 1 and not str(param)[1:].isdigit():
            raise BasicError(22)
        return ast.DefName(str(name)[1:-1], str(param), body)

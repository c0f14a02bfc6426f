"""AST -> the text LIST prints for a stored line.

The listing is regenerated from the stored form: a blank after the line number, the
keyword, a blank, the operands; operand-less keywords keep a trailing blank
(``END ``); ``<>`` lists as ``#``, ``↑`` as ``^``; constants as normalised at entry;
parenthesised subscripts as brackets; ``NOT`` with a blank before it.
"""
from __future__ import annotations

from . import ast
from .advanced2_syntax import Advanced2Statement
from .cassette_syntax import CassetteStatement
from .of_list import EMPTY_ITEM
from ..machine.program_words import listed_word_text


def list_line(line: ast.Line) -> str:
    return f"{line.number} {statement(line.statement)}"


def expr(node) -> str:
    if isinstance(node, ast.Num):
        return node.text
    if isinstance(node, ast.Var):
        return node.name
    if isinstance(node, ast.Element):
        return f"{node.name}[{','.join(expr(s) for s in node.subscripts)}]"
    if isinstance(node, ast.Paren):
        return f"({expr(node.inner)})"
    if isinstance(node, ast.Pi):
        return "PI"
    if isinstance(node, ast.Unary):
        if node.op == "NOT":
            return f" NOT {expr(node.operand)}"
        return node.op + expr(node.operand)
    if isinstance(node, ast.Binary):
        op = f" {node.op} " if node.op in ("AND", "OR", ">=", "<=") else node.op
        return expr(node.left) + op + expr(node.right)
    if isinstance(node, ast.Call):
        return node.func + expr(node.arg)
    if isinstance(node, ast.FnCall):
        return f"FN{node.letter}{expr(node.arg)}"
    if isinstance(node, ast.Det):
        return f"DET({node.matrix})"
    if isinstance(node, ast.StrLen):
        return f"LEN({expr(node.var)})"
    if isinstance(node, ast.StrPos):
        return f"POS({expr(node.var)},{expr(node.pattern)})"
    if isinstance(node, ast.StrVal):
        return f"VAL({expr(node.var)})"
    if isinstance(node, ast.Res):
        return "RES"
    if isinstance(node, ast.Call2):
        return f"{node.func}({expr(node.left)},{expr(node.right)})"
    if isinstance(node, ast.FcCall):
        return f'FC"{node.name}"{expr(node.arg)}'
    if isinstance(node, ast.PrintControl):
        return node.kind + expr(node.arg)
    if isinstance(node, ast.Str):
        return f'"{node.text}"'
    if isinstance(node, ast.StrRef):
        if node.start is None:
            return node.name
        subs = [expr(node.start)] + ([expr(node.end)] if node.end is not None else [])
        return f"{node.name}[{','.join(subs)}]"
    if isinstance(node, ast.StrRelation):
        return expr(node.left) + node.op + expr(node.right)
    if isinstance(node, ast.Tab):
        return "TAB" + expr(node.column)
    raise TypeError(node)


def print_items(items) -> str:
    out = ""
    for item in items:
        out += expr(item.value)
        if item.separator in (",", ";"):
            out += item.separator
    return out


def _refs(refs) -> str:
    return ",".join(r.name + (f"[{','.join(expr(d) for d in r.dims)}]" if r.dims else "") for r in refs)


def statement(st) -> str:
    if isinstance(st, (CassetteStatement, Advanced2Statement)):
        return st.listed(expr)
    if isinstance(st, ast.Let):
        targets = "=".join(expr(t) for t in st.targets)
        return ("LET " if st.keyword else "") + f"{targets}={expr(st.value)}"
    if isinstance(st, ast.Print):
        return "PRINT " + print_items(st.items)
    if isinstance(st, ast.Disp):
        return "DISP " + print_items(st.items)
    if isinstance(st, ast.Write):
        fmt = "*" if st.format_line is None else str(st.format_line)
        return f"WRITE ({expr(st.select_code)},{fmt})" + print_items(st.items)
    if isinstance(st, ast.Format):
        return "FORMAT " + st.text
    if isinstance(st, ast.Input):
        return "INPUT " + ",".join(expr(t) for t in st.targets)
    if isinstance(st, ast.Read):
        return "READ " + ",".join(expr(t) for t in st.targets)
    if isinstance(st, ast.Data):
        return "DATA " + ",".join(expr(i) for i in st.items)
    if isinstance(st, ast.Restore):
        return "RESTORE " + (str(st.line) if st.line is not None else "")
    if isinstance(st, ast.Dim):
        items = ",".join(i.name + (f"[{','.join(map(str, i.bounds))}]" if i.bounds else "") for i in st.items)
        return f"{st.keyword} {items}"
    if isinstance(st, ast.Redim):
        return "REDIM " + _refs(st.refs)
    if isinstance(st, (ast.Goto, ast.Gosub)):
        word = "GOTO" if isinstance(st, ast.Goto) else "GOSUB"
        if st.lines:
            return f"{word} {expr(st.target)} OF {_of_items(st)}"
        return f"{word} {expr(st.target)}"
    if isinstance(st, ast.If):
        return f"IF {expr(st.condition)} THEN {st.line}"
    if isinstance(st, ast.For):
        text = f"FOR {st.var}={expr(st.start)} TO {expr(st.limit)}"
        return text + (f" STEP {expr(st.step)}" if st.step is not None else "")
    if isinstance(st, ast.Next):
        return f"NEXT {st.var}"
    if isinstance(st, ast.Wait):
        return f"WAIT {expr(st.millis)}"
    if isinstance(st, ast.Def):
        head = f"DEF FN{st.letter}({st.param})"
        return head + (f"={expr(st.body)}" if st.body is not None else "")
    if isinstance(st, ast.Rem):
        return "REM" + st.text           # REM Hello, REMARK, REM  two: as typed
    if isinstance(st, ast.NumberMode):
        return st.kind + " " + (expr(st.digits) if st.digits is not None else "")
    if isinstance(st, ast.AngleMode):
        return st.kind + " "
    if isinstance(st, ast.MatRead):
        return "MAT READ " + _refs(st.refs)
    if isinstance(st, ast.MatPrint):
        return "MAT PRINT " + "".join(name + sep for name, sep in st.items)
    if isinstance(st, ast.MatAssign):
        return f"MAT {st.target}={_mat_rhs(st)}"
    if isinstance(st, ast.PlotterCall):
        return st.keyword + " " + ",".join(expr(a) for a in st.args)
    if isinstance(st, ast.Label):
        spec = "*" if st.format_line is None else str(st.format_line)
        params = "".join("," + expr(p) for p in st.params)
        return f"LABEL ({spec}{params})" + print_items(st.items)
    if isinstance(st, ast.Return) and st.value is not None:
        return "RETURN " + expr(st.value)
    if isinstance(st, ast.RomCall):
        return st.keyword + " " + ",".join(expr(a) for a in st.args)
    if isinstance(st, ast.IoStatement):
        fmt = "*" if st.format_line is None else str(st.format_line)
        table = "," + st.table if st.table else ""
        items = print_items(st.items) if st.keyword == "OUTPUT" else ",".join(expr(i) for i in st.items)
        return f"{st.keyword} ({expr(st.select_code)},{fmt}{table})" + items
    if isinstance(st, ast.Cmd):
        return "CMD " + ",".join(expr(i) for i in st.items)
    if isinstance(st, ast.Transfer):
        if st.to_array:
            return f"TRANSFER {expr(st.string)} TO {expr(st.array)}"
        return f"TRANSFER {expr(st.array)} TO {expr(st.string)}"
    if isinstance(st, ast.DefName):
        head = f'DFC "{st.name}"({st.param})'
        return head + (f"={expr(st.body)}" if st.body is not None else "")
    simple = {ast.Return: "RETURN ", ast.Stop: "STOP ", ast.End: "END "}
    return simple[type(st)]


def _mat_rhs(st: ast.MatAssign) -> str:
    ops = st.operands
    dims = f"[{','.join(expr(d) for d in st.dims)}]" if st.dims else ""
    return {
        "copy": lambda: ops[0],
        "add": lambda: f"{ops[0]}+{ops[1]}",
        "sub": lambda: f"{ops[0]}-{ops[1]}",
        "mul": lambda: f"{ops[0]}*{ops[1]}",
        "scalar": lambda: f"({expr(st.scalar)})*{ops[0]}",
        "trn": lambda: f"TRN({ops[0]})",
        "inv": lambda: f"INV({ops[0]})",
        "con": lambda: "CON" + dims,
        "zer": lambda: "ZER" + dims,
        "idn": lambda: "IDN" + dims,
    }[st.op]()


def _of_items(st) -> str:
    """The line list of GOTO/GOSUB ... OF: a missing item is the word ``EMPTY_ITEM``
    (listed as its value), and the item stored bare after it is listed as the expression
    word its value makes (``language/of_list``)."""
    out = []
    for n in st.lines:
        out.append(str(n))
        if n == EMPTY_ITEM and st.bare is not None:
            out[-1] += listed_word_text(st.bare)
    return ",".join(out)

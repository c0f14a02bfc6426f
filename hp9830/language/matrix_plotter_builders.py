"""Parse tree -> AST for the 11270B Matrix and 11271B Plotter ROMs' statements, mixed
into ``StatementBuilder`` (lark callbacks, ``v_args(inline=True)``).

``MAT A=B*A`` and ``MAT A=TRN(A)`` are ERROR 31 at entry: the target may not be an
operand of a product or a transposition.
"""
from __future__ import annotations

from lark import Transformer, v_args

from ..numbers.errors import BasicError
from . import ast


@v_args(inline=True)
class MatrixStatements(Transformer):
    """Builder methods for MAT READ, MAT PRINT and the MAT assignments."""

    def mat_read(self, _mat, _read, *refs):
        return ast.MatRead(tuple(refs))

    def mat_print(self, _mat, _print, *items):
        if any(sep == "" for _name, sep in items[:-1]):
            raise BasicError(8)     # MAT PRINT A B: no separator between two matrices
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


@v_args(inline=True)
class PlotterStatements(Transformer):
    """Builder methods for the plotter statements and LABEL."""

    def _plotter(self, keyword, *args):
        return ast.PlotterCall(str(keyword), tuple(args))

    scale_stmt = xaxis_stmt = yaxis_stmt = plot_stmt = iplot_stmt = cplot_stmt = _plotter
    offset_stmt = letter_stmt = pen_stmt = _plotter

    def label_stmt(self, _, fmt, *rest):
        params = tuple(r for r in rest if not isinstance(r, list))
        items = next((r for r in rest if isinstance(r, list)), [])
        return ast.Label(fmt, params, tuple(items))

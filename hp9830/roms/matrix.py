"""The 11270B Matrix Operations ROM: MAT READ/PRINT, + - * (k)* TRN INV CON ZER IDN, REDIM, DET.

The ROM's statements (``MatRead``, ``MatPrint``, ``MatAssign``, ``Redim``) and its DET
function register themselves with the machine's compilers when this module is imported.

Arithmetic goes through the machine's 12-digit ``Arithmetic``; errors are the ROM's:
31 target on the right of * or TRN, 40 an operand element never set (41 an array
the run has not made), 66 not square, 67 working
size above the DIM size, 68 singular in INV (the target is left holding zeros), 69 sizes
do not conform.  MAT * sums the rounded products one by one, each sum rounded (the
thesis's STRESP digits, Figure 6-9, need exactly this: a product sum rounded only once
gives -0.045144589 where the machine printed -0.045144590).
"""
from __future__ import annotations

from decimal import Decimal

from ..language import ast
from ..machine.compiler import ROM_STATEMENTS, Compiler, Op
from ..machine.errors import BasicError
from ..machine.expressions import ROM_EXPRESSIONS, ExpressionCompiler, Num
from ..machine.formatting import format_number
from ..machine.state import MachineState
from ..machine.storage import NumArray, subscript
from ..numbers import ONE, ZERO

Matrix = list[list[Decimal]]


class MatrixROM:
    def __init__(self, machine: MachineState) -> None:
        self.m = machine

    def array(self, name: str) -> NumArray:
        array = self.m.arrays.get(name)
        if array is None:
            raise BasicError(41)
        return array

    def values(self, name: str) -> Matrix:
        return self.array(name).rows_of_values(40)

    # -- statements -------------------------------------------------------------------------
    def redim(self, name: str, dims: list[int]) -> None:
        array = self.array(name)
        array.redim(dims[0], dims[1] if len(dims) > 1 else None)

    def read(self, refs) -> None:
        for name, dims in refs:
            array = self.m.arrays.get(name)
            if array is None:
                raise BasicError(41)
            if dims:
                sizes = [subscript(d()) for d in dims]
                array.redim(sizes[0], sizes[1] if len(sizes) > 1 else None)
            for k in range(array.work_rows * array.work_cols):
                array.cells[k] = self.m.next_data(False)

    def print(self, items) -> None:
        fmt = self.m.number_format
        for name, sep in items:
            array = self.array(name)
            cols = array.work_cols
            cells = array.cells[:array.work_rows * cols]
            layout = self.m.printing_line()     # an open PRINT line is continued
            # printed element by element: an element never set is ERROR 40 there, the
            # rows before it on the paper (firmware probe tape/data_files: MAT PRINT of an
            # 8-element E of which LOAD DATA set 6 prints six rows, then ERROR 40)
            texts = [[None if v is None else format_number(v, fmt) for v in cells[r:r + cols]]
                     for r in range(0, len(cells), cols)]
            if not layout.mat_print(texts, packed=(sep == ";")):
                raise BasicError(40)
            self.m.close_disp_line()

    def det(self, name: str) -> Decimal:
        array = self.array(name)
        if array.work_rows != array.work_cols:
            raise BasicError(66)
        return self._determinant(array.rows_of_values(40))

    def assign(self, st: ast.MatAssign, scalar: Decimal | None, dims: list[int]) -> None:
        target = self.m.arrays.get(st.target)
        if target is None:
            raise BasicError(41)
        op = st.op
        if op in ("con", "zer", "idn"):
            if dims:
                target.redim(dims[0], dims[1] if len(dims) > 1 else None)
            rows, cols = target.work_rows, target.work_cols
            if op == "idn" and rows != cols:
                raise BasicError(66)
            fill = ONE if op == "con" else ZERO
            target.fill([[ONE if (op == "idn" and i == j) else (ZERO if op == "idn" else fill)
                          for j in range(cols)] for i in range(rows)])
            return
        # the shapes are checked before any element is read (firmware probe matrix/
        # mat_order: MAT C=B*A of a B never set is ERROR 69, MAT A=INV(B) of a 2x3 B into
        # a 3x3 A ERROR 69, DET of a 2x3 B ERROR 66, not the unset elements' ERROR 40)
        arrays = [self.array(n) for n in st.operands]
        shapes = [(a.work_rows, a.work_cols) for a in arrays]
        target_shape = (target.work_rows, target.work_cols)
        if op in ("add", "sub") and shapes[0] != shapes[1]:
            raise BasicError(69)
        if op == "mul" and (shapes[0][1] != shapes[1][0]
                            or target_shape != (shapes[0][0], shapes[1][1])):
            raise BasicError(69)
        if op == "inv":                 # the shape first (A[2,2]=INV(B) of a 2x3 B is 69
            if target_shape != shapes[0]:   # too), then the squareness (B=INV(B): 66)
                raise BasicError(69)
            if shapes[0][0] != shapes[0][1]:
                raise BasicError(66)
        if op in ("copy", "add", "sub", "scalar") and target_shape != shapes[0]:
            raise BasicError(69)
        if op == "trn" and target_shape != shapes[0][::-1]:
            raise BasicError(69)
        if op == "copy" and arrays[0] is target:
            return                      # MAT D=D reads nothing (an array never set too)
        self._compute(op, target, arrays, scalar)

    def _compute(self, op: str, target: NumArray, arrays: list[NumArray],
                 scalar: Decimal | None) -> None:
        """The result written into the target element by element, row by row, as it is
        worked out: an operand element never set stops it with ERROR 40 and the elements
        written before stay (firmware probe matrix/mat_unset: after MAT C=A*B, which
        clears C first, and MAT C=INV(B) of a B whose last element was never set, C holds
        B's other elements and a zero).  MAT * clears the target, then adds the products
        into each element in turn; INV copies its operand into the target first."""
        ar = self.m.arith
        cells, cols = target.cells, target.work_cols
        rows = target.work_rows
        get = [_reader(a) for a in arrays]
        if op in ("copy", "add", "sub", "scalar"):
            f = {"copy": lambda i, j: get[0](i, j),
                 "add": lambda i, j: ar.add(get[0](i, j), get[1](i, j)),
                 "sub": lambda i, j: ar.sub(get[0](i, j), get[1](i, j)),
                 "scalar": lambda i, j: ar.mul(scalar, get[0](i, j))}[op]
            for i in range(rows):
                for j in range(cols):
                    cells[i * cols + j] = f(i, j)
        elif op == "trn":
            for i in range(rows):
                for j in range(cols):
                    cells[i * cols + j] = get[0](j, i)
        elif op == "mul":
            a, b = arrays
            inner = a.work_cols
            if target is a or target is b:  # (refused at entry: ERROR 31)
                raise BasicError(31)
            cells[:rows * cols] = [ZERO] * (rows * cols)
            for i in range(rows):
                for j in range(cols):
                    for k in range(inner):
                        cells[i * cols + j] = ar.add(cells[i * cols + j],
                                                     ar.mul(get[0](i, k), get[1](k, j)))
        elif op == "inv":
            for i in range(rows):
                for j in range(cols):
                    cells[i * cols + j] = get[0](i, j)
            a = target.rows_of_values(40)
            inverse = self._invert(a)
            if inverse is None:
                target.fill([[ZERO] * len(a) for _ in a])
                raise BasicError(68)
            target.fill(inverse)
        else:
            raise BasicError(31)

    # -- elimination in 12-digit arithmetic -------------------------------------------------
    # Both routines use the machine's own operations (products and sums rounded, quotients
    # truncated).  One elimination step with pivot p in row k clears column k of row i as
    #     f = a[i][k] / p ;  a[i][j] = a[i][j] - f * a[k][j]
    # with the pivot row still unscaled; INV divides the pivot row by p only after the other
    # rows are cleared.  This order is the one that reproduces the firmware's round-off
    # (oracle mat_inv_det: B[2,1] = 1E-12, A*B[2,1] = 4E-12, [3,1] = 2E-12).
    def _clear_column(self, work: Matrix, k: int, rows) -> None:
        ar = self.m.arith
        pivot_row, p = work[k], work[k][k]
        for i in rows:
            if i == k or work[i][k] == 0:
                continue
            f = ar.div(work[i][k], p)
            work[i] = [ar.sub(x, ar.mul(f, y)) for x, y in zip(work[i], pivot_row)]
            work[i][k] = ZERO

    def _invert(self, a: Matrix) -> Matrix | None:
        """Gauss-Jordan on [A | I] with partial pivoting (largest magnitude in the column,
        first such row); None when a pivot is exactly zero (the caller reports ERROR 68)."""
        ar = self.m.arith
        n = len(a)
        work = [row[:] + [ONE if i == j else ZERO for j in range(n)] for i, row in enumerate(a)]
        for k in range(n):
            best = k
            for r in range(k + 1, n):
                if abs(work[r][k]) > abs(work[best][k]):
                    best = r
            if work[best][k] == 0:
                return None
            work[k], work[best] = work[best], work[k]
            self._clear_column(work, k, range(n))
            p = work[k][k]
            work[k] = [ar.div(x, p) for x in work[k]]
        return [row[n:] for row in work]

    def _determinant(self, a: Matrix) -> Decimal:
        """Forward elimination with the pivoting of INV (the largest magnitude in the
        column, the first such row; a row exchange changes the sign), the product of the
        pivots; an exactly zero pivot column gives 0.  Firmware probe matrix/mat_det: DET
        of [1 2 3; 4 5 6; 7 8 9] is -7.8E-11, of the 5x5 Hilbert matrix 3.74929521946E-12."""
        ar = self.m.arith
        n = len(a)
        work = [row[:] for row in a]
        det = ONE
        for k in range(n):
            best = k
            for r in range(k + 1, n):
                if abs(work[r][k]) > abs(work[best][k]):
                    best = r
            if work[best][k] == 0:
                return ZERO
            if best != k:
                work[k], work[best] = work[best], work[k]
                det = ar.neg(det)
            det = ar.mul(det, work[k][k])
            self._clear_column(work, k, range(k + 1, n))
        return det


def _shape(a: Matrix) -> tuple[int, int]:
    return len(a), len(a[0]) if a else 0


def _reader(array: NumArray):
    """(i, j) -> the working element (0-based), ERROR 40 if it was never set."""
    cells, cols = array.cells, array.work_cols

    def get(i: int, j: int) -> Decimal:
        v = cells[i * cols + j]
        if v is None:
            raise BasicError(40)
        return v
    return get


# -- the statements, compiled --------------------------------------------------------------
def declared(compiler: Compiler, *names: str) -> None:
    """A MAT statement's arrays must be dimensioned: RUN reports ERROR 38 otherwise."""
    if any(name not in compiler.m.arrays for name in names):
        raise BasicError(38)


def dimensions_agree(compiler: Compiler, index: int, name: str, dims) -> None:
    """A new working size ``[r,c]`` of a one-dimensional array (or ``[n]`` of a
    two-dimensional one) is ERROR 37 when RUN prepares the program (firmware probe
    ``mat_conform``: ``MAT W=CON[3,3]`` of ``DIM W[9]``, shown with the line's number)."""
    if dims and (len(dims) == 2) != compiler.m.arrays[name].two_dim:
        err = BasicError(37, compiler.lines[index].number)
        err.keeps_line = True
        raise err


def _mat_read(compiler: Compiler, index: int, st: ast.MatRead) -> Op:
    declared(compiler, *(r.name for r in st.refs))
    for r in st.refs:
        dimensions_agree(compiler, index, r.name, r.dims)
    refs = [(r.name, [compiler.x.number(d) for d in r.dims]) for r in st.refs]
    rom = MatrixROM(compiler.m)
    return lambda: rom.read(refs)


def _mat_print(compiler: Compiler, index: int, st: ast.MatPrint) -> Op:
    declared(compiler, *(name for name, _ in st.items))
    rom = MatrixROM(compiler.m)
    return lambda: rom.print(st.items)


def _mat_assign(compiler: Compiler, index: int, st: ast.MatAssign) -> Op:
    declared(compiler, st.target, *st.operands)
    dimensions_agree(compiler, index, st.target, st.dims)
    scalar = compiler.x.number(st.scalar) if st.scalar is not None else None
    dims = [compiler.x.number(d) for d in st.dims]
    rom = MatrixROM(compiler.m)
    return lambda: rom.assign(st, scalar() if scalar else None, [subscript(d()) for d in dims])


def _redim(compiler: Compiler, index: int, st: ast.Redim) -> Op:
    refs = [(r.name, [compiler.x.number(d) for d in r.dims]) for r in st.refs]
    rom = MatrixROM(compiler.m)

    def redim() -> None:
        for name, dims in refs:
            rom.redim(name, [subscript(d()) for d in dims])
    return redim


def _det(x: ExpressionCompiler, node: ast.Det) -> Num:
    rom = MatrixROM(x.m)
    return lambda: rom.det(node.matrix)


ROM_STATEMENTS.update({ast.MatRead: _mat_read, ast.MatPrint: _mat_print,
                       ast.MatAssign: _mat_assign, ast.Redim: _redim})
ROM_EXPRESSIONS[ast.Det] = _det

"""Variables as the 9830A keeps them: simple numbers, arrays, strings.

Nothing is zeroed: an unassigned simple variable or array element reads as ERROR 40.
Arrays have a physical size (DIM) and a working size (REDIM, MAT ... [r,c]); a simple
variable ``A`` and an array ``A[ ]`` are different things.
"""
from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal
from typing import Callable

from .errors import BasicError
from .operations import Operand, reader


#: the whole numbers a subscript usually is, found by value (Decimal("3.0") is 3 too)
_SMALL = {Decimal(i): i for i in range(256)}


def subscript(value: Decimal) -> int:
    """A subscript value as an integer (rounded, as the machine does)."""
    small = _SMALL.get(value)
    return small if small is not None else int(value.to_integral_value(rounding=ROUND_HALF_UP))


def place(array: "NumArray", i: Decimal, j: Decimal | None = None) -> int:
    """The cell of A[i] or A[i,j] in the working size, ERROR 42 outside it."""
    r = _SMALL.get(i) or subscript(i)   # ``subscript``, its common case in place
    c = 1 if j is None else _SMALL.get(j) or subscript(j)
    if not (1 <= r <= array.work_rows and 1 <= c <= array.work_cols):
        raise BasicError(42)
    return (r - 1) * array.work_cols + (c - 1)


class NumArray:
    """A numeric array of one or two dimensions (a 1-D array is a column vector)."""

    def __init__(self, name: str, rows: int, cols: int = 1, two_dim: bool = False) -> None:
        self.name = name
        self.rows, self.cols = rows, cols
        self.two_dim = two_dim
        self.work_rows, self.work_cols = rows, cols
        self.cells: list[Decimal | None] = [None] * (rows * cols)

    @property
    def capacity(self) -> int:
        return self.rows * self.cols

    def index(self, i: Decimal, j: Decimal | None = None) -> int:
        return place(self, i, j)

    def get(self, i: Decimal, j: Decimal | None = None) -> Decimal:
        value = self.cells[place(self, i, j)]
        if value is None:
            raise BasicError(40)
        return value

    def set(self, value: Decimal, i: Decimal, j: Decimal | None = None) -> None:
        self.cells[place(self, i, j)] = value

    def redim(self, rows: int, cols: int | None = None) -> None:
        """A new working size, not larger than the physical one (ERROR 67)."""
        cols = cols if cols is not None else (self.work_cols if self.two_dim else 1)
        if rows < 1 or cols < 1 or rows * cols > self.capacity:
            raise BasicError(67)
        if not self.two_dim and cols != 1:
            raise BasicError(67)
        self.work_rows, self.work_cols = rows, cols

    def rows_of_values(self, unset_error: int = 41) -> list[list[Decimal]]:
        """The working matrix, row by row.  An element never set is ERROR 41 for a MAT
        operand, ERROR 40 for MAT PRINT (``unset_error``), as the oracle shows."""
        out = []
        for r in range(self.work_rows):
            row = self.cells[r * self.work_cols:(r + 1) * self.work_cols]
            if any(v is None for v in row):
                raise BasicError(unset_error)
            out.append(row)  # type: ignore[arg-type]
        return out

    def fill(self, rows: list[list[Decimal]]) -> None:
        self.work_rows, self.work_cols = len(rows), (len(rows[0]) if rows else 1)
        self.cells[: self.work_rows * self.work_cols] = [v for row in rows for v in row]


def element_reader(array: Callable[[], NumArray], subscripts: list[Operand],
                   scalars: dict[str, Decimal], found: dict[str, NumArray],
                   name: str) -> Callable[[], Decimal]:
    """A[I] or A[I,J] as one closure: the array (in place from ``found``, the machine's
    arrays, else ``array()``, which makes it or gives the error), then the subscripts,
    then the element, read with ``NumArray.get``'s errors and order (``place``'s rule
    written out).  A constant subscript is converted once: A[k] and A[k,J] have closures
    of their own (BODE's polynomials read their coefficients so)."""
    if len(subscripts) == 1:
        kind, what = subscripts[0]
        if kind == "const":
            return _element_of_constant(array, found, name, what)
        i = reader(scalars, subscripts[0])

        def element() -> Decimal:
            a = found.get(name)
            if a is None:
                a = array()
            r = i()
            k = _SMALL.get(r) or subscript(r)       # (0 is no subscript either way)
            if not 1 <= k <= a.work_rows or a.work_cols != 1:
                value = a.cells[place(a, r)]            # ERROR 42, or a redimensioned row
            else:
                value = a.cells[k - 1]
            if value is None:
                raise BasicError(40)
            return value
        return element
    (ikind, iwhat), (jkind, jwhat) = subscripts
    if ikind == "const" and jkind == "var":
        return _element_of_row_and_variable(array, scalars, found, name, _SMALL.get(iwhat) or subscript(iwhat), jwhat)
    i, j = (reader(scalars, s) for s in subscripts)

    def element2() -> Decimal:
        a = found.get(name)
        if a is None:
            a = array()
        r, c = i(), j()
        k = _SMALL.get(r) or subscript(r)
        n = _SMALL.get(c) or subscript(c)
        cols = a.work_cols
        if not (1 <= k <= a.work_rows and 1 <= n <= cols):
            raise BasicError(42)
        value = a.cells[(k - 1) * cols + (n - 1)]
        if value is None:
            raise BasicError(40)
        return value
    return element2


def _element_of_constant(array: Callable[[], NumArray], found: dict[str, NumArray], name: str,
                         r: Decimal) -> Callable[[], Decimal]:
    """A[k] for a constant k."""
    k = _SMALL.get(r) or subscript(r)

    def element_of_constant() -> Decimal:
        a = found.get(name)
        if a is None:
            a = array()
        if not 1 <= k <= a.work_rows or a.work_cols != 1:
            value = a.cells[place(a, r)]
        else:
            value = a.cells[k - 1]
        if value is None:
            raise BasicError(40)
        return value
    return element_of_constant


def _element_of_row_and_variable(array: Callable[[], NumArray], scalars: dict[str, Decimal],
                                 found: dict[str, NumArray], name: str, k: int,
                                 var: str) -> Callable[[], Decimal]:
    """A[k,J] for a constant k and a simple variable J."""
    def element_of_row_and_variable() -> Decimal:
        a = found.get(name)
        if a is None:
            a = array()
        try:
            c = scalars[var]
        except KeyError:
            raise BasicError(40) from None
        n = _SMALL.get(c) or subscript(c)
        cols = a.work_cols
        if not (1 <= k <= a.work_rows and 1 <= n <= cols):
            raise BasicError(42)
        value = a.cells[(k - 1) * cols + (n - 1)]
        if value is None:
            raise BasicError(40)
        return value
    return element_of_row_and_variable


def element_writer(array: Callable[[], NumArray],
                   subscripts: list[Callable[[], Decimal]]) -> Callable[[Decimal], None]:
    """A[I]=value or A[I,J]=value as one closure: the array, then the subscripts, then the
    element, written in place as ``NumArray.set`` does."""
    if len(subscripts) == 1:
        i = subscripts[0]

        def set_element(value: Decimal) -> None:
            a = array()
            a.cells[place(a, i())] = value
        return set_element
    i, j = subscripts

    def set_element2(value: Decimal) -> None:
        a = array()
        a.cells[place(a, i(), j())] = value
    return set_element2


class StrVar:
    """A string variable of the 11274B ROM: at most ``size`` characters (DIM A$[n])."""

    def __init__(self, name: str, size: int = 1) -> None:
        self.name = name
        self.size = size
        self.value: str | None = None

    def text(self) -> str:
        return self.value if self.value is not None else ""

    def substring(self, start: int | None, end: int | None) -> str:
        """A$[s] / A$[s,e] read (firmware probes control/string_slices, string_slices2):
        s or e below 1 is ERROR 42; e below s-1 ERROR 72; e = s-1 the empty string;
        A$[s] with s past the string's end + 1 ERROR 72; A$[s,e] reads what the string
        holds of s..e (an e past the end or the DIM reads to the end, an s past it the
        empty string: string_ops)."""
        text = self.text()
        if start is None:
            return text
        if start < 1 or (end is not None and end < 1):
            raise BasicError(42)
        if end is not None:
            if end < start - 1:
                raise BasicError(72)
            if end == start - 1:
                return ""
        if end is not None:             # B$[4,6] of an empty B$ is empty (string_ops)
            return text[start - 1:end]
        if start > len(text) + 1:       # beyond the string as it stands (A$[70] of an empty
            raise BasicError(72)        # A$ of DIM 80, A$[7] of DIM 5)
        return text[start - 1:]

    def assign(self, value: str, start: int | None = None, end: int | None = None) -> None:
        """A$=..., A$[s]=..., A$[s,e]=...: s or e below 1 ERROR 42, e below s-1 ERROR 72,
        s past the end + 1 ERROR 73, else e = s-1 changes nothing, e past the DIM or a result
        longer than the DIM ERROR 74; A$[s,e] is padded with blanks to its e-s+1
        characters, A$[s] ends the string with the value."""
        if start is None:
            if len(value) > self.size:
                raise BasicError(74)
            self.value = value
            return
        if start < 1 or (end is not None and end < 1):
            raise BasicError(42)
        if end is not None and end < start - 1:
            raise BasicError(72)
        if start > len(self.text()) + 1:    # A$[9]="X" of an empty A$: ERROR 73, and
            raise BasicError(73)            # B$[5,4]="X" of "AB" (probe string_far)
        if end == start - 1:
            return
        if end is not None and end > self.size:
            raise BasicError(74)
        text = self.text().ljust(start - 1)
        if end is None:
            new = text[:start - 1] + value
        else:
            piece = value[: end - start + 1].ljust(end - start + 1)
            new = text[:start - 1] + piece + text[end:]
        if len(new) > self.size:
            raise BasicError(74)
        self.value = new

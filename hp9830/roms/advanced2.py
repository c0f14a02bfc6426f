"""The 11289B Advanced Programming II ROM at run time: SFLAG, CFLAG and FLAG, SEARCH, SORT,
STRING, SERROR, MAW, RELOCATE (entry and LIST: ``language/advanced2_syntax.py``).

What each does, as firmware runs show it (``tests/firmware/advanced2``):

* ``SFLAG f`` / ``CFLAG f`` set and clear one of sixteen flags, 0 to 15 (f rounded; any
  other number ERROR 4); ``FLAG f`` is 1 when flag f is set, else 0.  The flags are 0 at
  power-on and RUN does not clear them.
* ``SEARCH A,R,k,v,X`` sets X to the column of the first element of row k that equals v
  (``SEARCH A,C,k,v,X``: the row of the first such element of column k), 0 if there is
  none; k beyond the array's working size is ERROR 42.
* ``SORT A,R,k1,k2...`` puts the columns in the order of row k1 (ties by row k2 ...);
  ``SORT A,C,...`` the rows in the order of column k1, by a Shell sort (equal keys
  far apart can change places).
* ``SERROR X,n`` sends every later error to line n with its number in X.
* ``STRING`` stops with ERROR 72 and ``RELOCATE`` with ERROR 61 on this machine; ``MAW``
  shows nothing.  The details are at each function and in ``docs/keywords.md``.
"""
from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal

from ..language import advanced2_syntax as syntax
from ..machine.compiler import ROM_STATEMENTS, Compiler, Op
from ..machine.errors import BasicError
from ..machine.expressions import ROM_FUNCTIONS
from ..machine.state import MachineState
from ..machine.storage import NumArray

FLAG_COUNT = 16


def _flags(machine: MachineState) -> list[bool]:
    """The sixteen flags, kept from power-on."""
    return machine.rom_state.setdefault("advanced2.flags", [False] * FLAG_COUNT)


def flag_number(value: Decimal) -> int:
    """A flag's number: the value rounded; outside 0-15 ERROR 4."""
    n = int(value.to_integral_value(rounding=ROUND_HALF_UP))
    if not 0 <= n < FLAG_COUNT:
        raise BasicError(4)
    return n


def flag(machine: MachineState, value: Decimal) -> Decimal:
    """FLAG f: 1 when flag f is set, 0 when it is clear."""
    return Decimal(1) if _flags(machine)[flag_number(value)] else Decimal(0)


def _flag_statement(compiler: Compiler, index: int, st: syntax.FlagStatement) -> Op:
    number = compiler.x.number(st.flag)
    state = st.word == "SFLAG"
    m = compiler.m

    def set_flag() -> None:
        _flags(m)[flag_number(number())] = state
    return set_flag


# -- SEARCH ---------------------------------------------------------------------------------
def _array(compiler: Compiler, name: str):
    """The named array when the statement runs (ERROR 41 if no DIM declares it)."""
    arrays = compiler.m.arrays

    def get() -> NumArray:
        array = arrays.get(name)
        if array is None:
            raise BasicError(41)
        return array
    return get


def line_of(array: NumArray, by: str, k: int) -> list[tuple[int, Decimal | None]]:
    """Row k (``by`` R) or column k (C) of the working array: (position, value) pairs."""
    rows, cols = array.work_rows, array.work_cols
    if by == "R":
        if not 1 <= k <= rows:
            raise BasicError(42)
        return [(j + 1, array.cells[(k - 1) * cols + j]) for j in range(cols)]
    if not 1 <= k <= cols:
        raise BasicError(42)
    return [(i + 1, array.cells[i * cols + k - 1]) for i in range(rows)]


def _search(compiler: Compiler, index: int, st: syntax.Search) -> Op:
    array = _array(compiler, st.array.name)
    which, value = compiler.x.number(st.index), compiler.x.number(st.value)
    scalars, target, by = compiler.m.scalars, st.target.name, st.by

    def search() -> None:
        a = array()
        k = int(which().to_integral_value(rounding=ROUND_HALF_UP))
        wanted = value()
        found = 0
        for pos, v in line_of(a, by, k):
            if v is None:
                raise BasicError(40)        # an element never set, read on the way (ap2_search2)
            if v == wanted:
                found = pos
                break
        scalars[target] = Decimal(found)
    return search


# -- SORT ------------------------------------------------------------------------------------
def shell_order(keys: list[list[Decimal]]) -> list[int]:
    """The order SORT leaves: Shell's sort with the gaps n//2, n//4, ... 1, each pass an
    insertion along the gap, a place passed over only by a greater key.  Equal keys far
    apart can change their order (firmware probes advanced2/ap2_sort_shell: 24 lists of
    keys 1-4 with ties, by row and by column; keys -0.39 4 4 -2 come out -2 -0.39 4 4
    with the two 4s exchanged, 2 1 2 1 keep the order of the equal keys)."""
    order = list(range(len(keys)))
    gap = len(order) // 2
    while gap:
        for i in range(gap, len(order)):
            moving, j = order[i], i
            while j >= gap and keys[order[j - gap]] > keys[moving]:
                order[j] = order[j - gap]
                j -= gap
            order[j] = moving
        gap //= 2
    return order


def sort_array(array: NumArray, by: str, keys: list[int]) -> None:
    """SORT A,R,k1,k2...: the columns put in the ascending order of row k1 (ties by row k2
    ...); SORT A,C,...: the rows in the order of column k1 (``shell_order``).
    A key outside the working size is ERROR 42, an element never set ERROR 40."""
    rows, cols = array.work_rows, array.work_cols
    lines = [line_of(array, by, k) for k in keys]          # the keys first (ap2_sort7)
    if any(v is None for v in array.cells[:rows * cols]):
        raise BasicError(40)                # every element moves: all must be set
    if by == "R":
        order = shell_order([[line[j][1] for line in lines] for j in range(cols)])
        old = array.cells[:rows * cols]
        for i in range(rows):
            for new_j, j in enumerate(order):
                array.cells[i * cols + new_j] = old[i * cols + j]
    else:
        order = shell_order([[line[i][1] for line in lines] for i in range(rows)])
        old = array.cells[:rows * cols]
        for new_i, i in enumerate(order):
            array.cells[new_i * cols:(new_i + 1) * cols] = old[i * cols:(i + 1) * cols]


def _sort(compiler: Compiler, index: int, st: syntax.Sort) -> Op:
    array = _array(compiler, st.array.name)
    keys = [compiler.x.number(k) for k in st.keys]
    by = st.by

    def sort() -> None:
        sort_array(array(), by, [int(k().to_integral_value(rounding=ROUND_HALF_UP)) for k in keys])
    return sort


# -- SERROR -----------------------------------------------------------------------------------
def _serror(compiler: Compiler, index: int, st: syntax.ErrorTrap) -> Op:
    """SERROR X,n arms the error trap: from then on an error (a recoverable one too) sets
    X to its number and the program goes on at line n, the display showing the error's
    message; the trap stays armed.  A fatal error's jump empties the GOSUB and FOR stacks
    and sets the DATA pointer back to the first item, as RESTORE does (a RETURN after it is
    ERROR 47, ap2_serror4; a READ reads the first item again, scanning/val_scan); a
    recoverable error's keeps them (ap2_serror_recoverable_*: the RETURN, the NEXT and
    the next READ go on).  With no line n the run ends there."""
    setter = compiler.assigner(st.target)
    position = compiler.position.get(st.line)
    m = compiler.m

    def trap(err: BasicError, recoverable: bool) -> int | None:
        if m.print_layout.pending:
            m.print_layout.terminate()      # the line being printed ends (ap2_serror2)
        if not recoverable:
            m.gosub_stack.clear()
            m.for_stack.clear()
            m.data_pointer = 0
        setter(Decimal(err.code))
        return position

    def serror() -> None:
        m.error_trap = trap
    return serror


# -- STRING, RELOCATE ----------------------------------------------------------------------
def _string(compiler: Compiler, index: int, st: syntax.StringStatement) -> Op:
    """STRING v,A$,k: the numbers are evaluated, a negative one is ERROR 4 (ap2_str11);
    then ERROR 72, as in every other firmware run of it (v and k 0 to 32767 and 1E5,
    fractions, A$ set, empty, full or not dimensioned, a substring, after MAW or SFLAG, from
    the keyboard too: ap2_str*, ap2_str_forms).  No form that succeeds is known."""
    value, count = compiler.x.number(st.value), compiler.x.number(st.count)

    def string() -> None:
        if value() < 0 or count() < 0:
            raise BasicError(4)
        raise BasicError(72)
    return string


def _relocate(compiler: Compiler, index: int, st: syntax.Relocate) -> Op:
    """RELOCATE X names an array: with no array X it is ERROR 41 (ap2_reloc2); an array
    of this machine's numbers is of the wrong precision for it, ERROR 61, its elements
    set or not (ap2_reloc3, ap2_reloc5)."""
    array = _array(compiler, st.target.name)

    def relocate() -> None:
        array()
        raise BasicError(61)
    return relocate


def _maw(compiler: Compiler, index: int, st: syntax.Maw) -> Op:
    arg = compiler.x.number(st.arg)

    def maw() -> None:
        arg()                       # evaluated (it may err); nothing else shows
    return maw


ROM_FUNCTIONS["FLAG"] = flag
ROM_STATEMENTS.update({syntax.FlagStatement: _flag_statement, syntax.Search: _search,
                       syntax.Sort: _sort, syntax.ErrorTrap: _serror, syntax.Maw: _maw,
                       syntax.StringStatement: _string, syntax.Relocate: _relocate})

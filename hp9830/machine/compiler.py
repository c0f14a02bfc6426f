"""Statements compiled to closures, once, when RUN is pressed.

Line numbers become positions, FOR/NEXT pairs and GOTO/GOSUB targets are resolved here;
at run time a statement is just ``op()``, returning ``None`` (go on with the next line)
or the position to continue at.
"""
from __future__ import annotations

from decimal import ROUND_HALF_UP
from typing import Callable, Optional

from ..language import ast

from .errors import BasicError
from . import operations
from .expressions import OPERATIONS, ExpressionCompiler
from .loops import LoopStatements
from .formatting import NumberFormat
from .memory import STATEMENT_WORKSPACE_WORDS
from .workspace import statement_need

from .state import MachineState
from .storage import element_writer

Op = Callable[[], Optional[int]]


def memory_overflow_at(position: int) -> BasicError:
    """ERROR 2 reported in the line at ``position`` (the one that found no workspace)."""
    err = BasicError(2)
    err.position = position
    return err


def _accumulates(name: str, value) -> bool:
    """Whether ``name = value`` is ``name = name op operand`` for one of the four
    operations (the left operand the variable itself, not in parentheses)."""
    return (isinstance(value, ast.Binary) and value.op in OPERATIONS
            and isinstance(value.left, ast.Var) and value.left.name == name)


class Stop(Exception):
    """STOP or END reached (``end`` tells which)."""

    def __init__(self, end: bool) -> None:
        super().__init__()
        self.end = end


class ProgramChanged(Exception):
    """LOAD, LINK or MERGE in a program put another program in memory (already
    prepared): the run goes on in it at ``position`` (past its end: the run ends)."""

    def __init__(self, position: int) -> None:
        super().__init__()
        self.position = position


#: statements of the plug-in ROMs: AST type -> compile(compiler, index, statement) -> Op;
#: each module of ``hp9830.roms`` adds its own when it is imported
ROM_STATEMENTS: dict[type, Callable] = {}
#: assignment targets of the plug-in ROMs (the String ROM's A$, A$[i,j]): AST type ->
#: setter(compiler, target) -> (value -> None)
ROM_TARGETS: dict[type, Callable] = {}
#: the String ROM's own compiler of a string assignment (it orders the subscripts' checks),
#: returning None for the lines it leaves to ``_let``
TEXT_LET: list[Callable] = []


class Compiler(LoopStatements):
    def __init__(self, machine: MachineState, keyboard: bool = False) -> None:
        self.m = machine
        self.x = ExpressionCompiler(machine)
        self.lines = machine.lines
        #: compiling a line typed at the keyboard (it has no line number)
        self.keyboard = keyboard
        self.position = {line.number: i for i, line in enumerate(self.lines)}

    def compile_all(self) -> list[Op]:
        return [self.statement(i, line.statement) for i, line in enumerate(self.lines)]

    def line_number(self, index: int) -> int | None:
        """The number of the program line at ``index``; None for a keyboard line."""
        if self.keyboard or not 0 <= index < len(self.lines):
            return None
        return self.lines[index].number

    def target(self, number: int) -> Callable[[], int]:
        pos = self.position.get(number)
        if pos is None:
            def missing() -> int:
                raise BasicError(44)
            return missing
        return lambda: pos

    def statement(self, index: int, st) -> Op:
        method = getattr(self, "_" + type(st).__name__.lower(), None)
        if method is not None:
            return method(index, st)
        rom = ROM_STATEMENTS.get(type(st))
        if rom is None:
            raise BasicError(5)             # a statement of a ROM this machine lacks
        return rom(self, index, st)

    # -- no-ops at run time -------------------------------------------------------------
    def _noop(self, index, st) -> Op:
        return lambda: None

    _rem = _data = _def = _dim = _format = _noop

    def _wait(self, index, st: ast.Wait) -> Op:
        """WAIT n: n milliseconds pass at the keyboard (a script's keyboard does not spend
        them, a person's does), but n is always evaluated (and may err)."""
        millis = self.x.number(st.millis)
        m, keyboard = self.m, self.m.keyboard

        def wait() -> None:
            ms = float(millis())
            m.clock_ms += max(ms, 0.0)
            keyboard.pause(ms / 1000)
        return wait

    # -- assignment -------------------------------------------------------------------------
    def assigner(self, target) -> Callable[[object], None]:
        if isinstance(target, ast.Var):
            scalars, name = self.m.scalars, target.name

            def set_var(value) -> None:
                scalars[name] = value
            return set_var
        if isinstance(target, ast.Element):
            array = self.m.array_getter(target.name, len(target.subscripts))
            return element_writer(array, [self.x.number(s) for s in target.subscripts])
        rom = ROM_TARGETS.get(type(target))
        if rom is None:
            raise BasicError(6)
        return rom(self, target)

    def _let(self, index, st: ast.Let) -> Op:
        is_text = ast.is_text(st.targets[0])
        if is_text and TEXT_LET:
            op = TEXT_LET[0](self, st)
            if op is not None:
                return op
        value = self.x.text(st.value) if is_text else self.x.number(st.value)
        setters = [self.assigner(t) for t in st.targets]
        if len(setters) == 1:
            target = st.targets[0]
            if isinstance(target, ast.Var) and _accumulates(target.name, st.value):
                # X=X+..., X=X*...: the operation stores its result itself
                return operations.accumulation(
                    OPERATIONS[st.value.op], st.value.op == "-", target.name,
                    self.x.operand(st.value.right), self.m.scalars, self.m.arith.recover,
                    self.m.unset_scalars)
            if isinstance(target, ast.Var):         # the common X=...: no setter call
                scalars, name, unset = self.m.scalars, target.name, self.m.unset_scalars

                def let_var() -> None:
                    try:
                        scalars[name] = value()
                    except BasicError:
                        unset.add(name)             # its room was made before the value
                        raise
                return let_var
            setter = setters[0]
            return lambda: setter(value())
        names = [t.name for t in st.targets if isinstance(t, ast.Var)]
        unset = self.m.unset_scalars

        def multiple() -> None:
            try:
                v = value()
            except BasicError:
                unset.update(names)
                raise
            for s in setters:
                s(v)
        return multiple

    # -- output -------------------------------------------------------------------------------
    def print_items(self, items) -> list[tuple[str, Callable, str]]:
        out = []
        for item in items:
            v = item.value
            if isinstance(v, ast.Tab):
                out.append(("tab", self.x.number(v.column), item.separator))
            elif isinstance(v, ast.PrintControl):
                out.append((v.kind, self.x.number(v.arg), item.separator))
            elif ast.is_text(v):
                out.append(("str", self.x.text(v), item.separator))
            else:
                out.append(("num", self.x.number(v), item.separator))
        return out

    def _print(self, index, st: ast.Print) -> Op:
        items = self.print_items(st.items)
        m = self.m
        number = self.line_number(index)
        return lambda: m.print_list(items, number)

    def _disp(self, index, st: ast.Disp) -> Op:
        items = self.print_items(st.items)
        m = self.m
        number = self.line_number(index)
        return lambda: m.disp_list(items, number)

    def _write(self, index, st: ast.Write) -> Op:
        """WRITE (15,*) is PRINT without the keyword's own line (it shares the printer's
        line, separators and all: firmware probe ``output_forms``); WRITE (15,n) goes
        through the FORMAT line n."""
        select = self.x.number(st.select_code)
        m = self.m
        if st.format_line is None:
            items = self.print_items(st.items)
            number = self.line_number(index)

            def write_free() -> None:
                m.write_select(select())
                m.print_list(items, number)
            return write_free
        # a TAB in the list moves nothing: the FORMAT places the items (firmware probe
        # tests/firmware/entry/tab_write_runs: WRITE (15,900)1;TAB 12;2 as without it)
        values = [self.x.text(i) if ast.is_text(i) else self.write_control(i)
                  if isinstance(i, ast.PrintControl) else self.x.number(i)
                  for i in (item.value for item in st.items) if not isinstance(i, ast.Tab)]
        spec = self.format_spec(st.format_line)
        # a ',' or ';' after the last item leaves the printer's line open
        open_end = bool(st.items) and st.items[-1].separator in (",", ";")
        # through a FORMAT with no numeric field the list is PRINTed after its literals
        # (firmware probe tests/firmware/writing/write_nofield)
        items = self.print_items(st.items) if st.items else None

        def write_formatted() -> None:
            format_ = spec()
            if items is not None and format_ is not None and not format_.has_field:
                m.write_literals(select(), format_)
                m.print_list(items)
            else:
                m.write(select(), format_, [v() for v in values], open_end)
        return write_formatted

    def write_control(self, item: ast.PrintControl) -> Callable[[], str]:
        """WBYTE n (SPA n) in a WRITE list: the byte (the blanks) as text."""
        value = self.x.number(item.arg)
        if item.kind == "WBYTE":
            return lambda: chr(int(value()) & 0xFF)
        return lambda: " " * max(0, int(value()))

    def format_spec(self, line: Optional[int]):
        if line is None:
            return lambda: None
        pos = self.position.get(line)
        if pos is None or not isinstance(self.lines[pos].statement, ast.Format):
            def missing():
                raise BasicError(44 if pos is None else 45)
            return missing
        spec = self.lines[pos].statement.spec
        return lambda: spec

    def _numbermode(self, index, st: ast.NumberMode) -> Op:
        m = self.m
        if st.kind == "STANDARD":
            def standard() -> None:
                m.number_format = NumberFormat("STANDARD")
            return standard
        digits = self.x.number(st.digits)

        def set_mode() -> None:
            n = int(digits().to_integral_value(rounding=ROUND_HALF_UP))
            if not 0 <= n <= 11:
                raise BasicError(4)
            m.number_format = NumberFormat(st.kind, n)
        return set_mode

    def _anglemode(self, index, st: ast.AngleMode) -> Op:
        arith = self.m.arith

        def set_angle() -> None:
            arith.angle = st.kind
        return set_angle

    # -- input and data --------------------------------------------------------------------
    def _input(self, index, st: ast.Input) -> Op:
        targets = [(ast.is_text(t), self.assigner(t)) for t in st.targets]
        m = self.m
        number = self.line_number(index)
        return lambda: m.input(targets, number)

    def _read(self, index, st: ast.Read) -> Op:
        targets = [(ast.is_text(t), self.assigner(t)) for t in st.targets]
        names = [t.name if isinstance(t, ast.Var) else None for t in st.targets]
        m = self.m

        def read() -> None:
            k = 0
            try:
                for is_text, setter in targets:
                    setter(m.next_data(is_text))
                    k += 1
            except BasicError:
                if names[k] is not None:    # the target is made before its item is read:
                    m.unset_scalars.add(names[k])   # out of DATA it keeps its words (mem_references)
                raise
        return read

    def _restore(self, index, st: ast.Restore) -> Op:
        m = self.m
        first = 0
        if st.line is not None:
            first = next((k for k, (pos, _) in enumerate(m.data) if self.lines[pos].number >= st.line),
                         len(m.data))
            if all(line.number != st.line for line in self.lines):
                def missing() -> None:      # RESTORE 9999: ERROR 44 when it runs (probe
                    raise BasicError(44)    # control/read_restore)
                return missing

        def restore() -> None:
            m.data_pointer = first
        return restore

    # -- control ------------------------------------------------------------------------------
    def _goto(self, index, st: ast.Goto) -> Op:
        if not st.lines:
            return self.target(int(st.target.value))
        return self.computed(st, gosub=False, index=index)

    def _gosub(self, index, st: ast.Gosub) -> Op:
        m = self.m
        if not st.lines:
            go = self.target(int(st.target.value))

            # a line that needs no workspace still needs room for the return address:
            # ``900 GOSUB 900`` runs out of memory too (ERROR 2 IN LINE 900, probe
            # string_and_stack_errors)
            room = self.room(int(st.target.value))

            def gosub() -> int:
                dest = go()
                m.gosub_stack.append(index + 1)
                free = m.free_words()
                if free < room:
                    raise memory_overflow_at(dest)
                if free < m.workspace_alarm:    # memory runs low: the deeper statements
                    m.check_workspace()         # look at the free words from now on
                return dest
            return gosub
        return self.computed(st, gosub=True, index=index)

    def room(self, number: int) -> int:
        """The free words the line a GOSUB goes to needs when it starts."""
        if not self.needs_workspace(number):
            return 0
        need = statement_need(self.lines[self.position[number]].statement, self.definition)
        return max(STATEMENT_WORKSPACE_WORDS, need or 0)

    def definition(self, letter: str):
        """The DEF FN a call of the letter runs (the first one in the program)."""
        return next((line.statement for line in self.lines if isinstance(line.statement, ast.Def)
                     and line.statement.letter == letter and line.statement.body is not None), None)

    def workspace_needs(self) -> dict[int, int]:
        """The statements that need more than the 26 words of any statement
        (``workspace``): position -> free words needed."""
        needs = {}
        for i, line in enumerate(self.lines):
            need = statement_need(line.statement, self.definition)
            if need is not None and need > STATEMENT_WORKSPACE_WORDS:
                needs[i] = need
        return needs

    def needs_workspace(self, number: int) -> bool:
        """Whether the line a GOSUB goes to needs expression workspace when it starts."""
        pos = self.position.get(number)
        return pos is not None and not isinstance(
            self.lines[pos].statement, (ast.Gosub, ast.Goto, ast.Return, ast.Rem, ast.End,
                                        ast.Stop, ast.Next, ast.Data, ast.Dim))

    def computed(self, st, gosub: bool, index: int) -> Op:
        selector = self.x.number(st.target)
        targets = [self.target(n) for n in st.lines]
        # GOSUB k OF runs out of memory as GOSUB does (probe tests/firmware/memory/runaway:
        # a runaway through GOSUB 1 OF 710 stops in line 710 at the same depth)
        rooms = [self.room(n) for n in st.lines]
        m = self.m

        def computed_jump() -> Optional[int]:
            k = int(selector().to_integral_value(rounding=ROUND_HALF_UP))
            if not 1 <= k <= len(targets):
                return None
            dest = targets[k - 1]()
            if gosub:
                m.gosub_stack.append(index + 1)
                free = m.free_words()
                if free < rooms[k - 1]:
                    raise memory_overflow_at(dest)
                if free < m.workspace_alarm:
                    m.check_workspace()
            return dest
        return computed_jump

    def _return(self, index, st) -> Op:
        stack = self.m.gosub_stack

        def ret() -> int:
            if not stack:
                raise BasicError(47)
            return stack.pop()
        return ret

    def _if(self, index, st: ast.If) -> Op:
        test = self.x.condition(st.condition)
        pos = self.position.get(st.line)
        if pos is not None:
            return lambda: pos if test() else None
        go = self.target(st.line)
        return lambda: go() if test() else None

    def _stop(self, index, st) -> Op:
        def stop() -> None:
            raise Stop(end=False)
        return stop

    def _end(self, index, st) -> Op:
        def end() -> None:
            raise Stop(end=True)
        return end

"""The mainframe at run time: program state and the run loop.

``Machine.run()`` is pressing RUN: it compiles the stored program, runs it, and each
time the machine waits for the keyboard (INPUT, STOP, END, an error) takes the next
action of the keyboard script (``operator.py``).  Statements that work the devices are
in ``device_statements.py``; the devices themselves in ``hp9830.devices``.
"""
from __future__ import annotations

import time
from decimal import Decimal
from typing import Callable

from ..devices.display import Display
from ..devices.keyboard import Keyboard
from ..devices.printer import Printer
from ..language import ast
from ..language.parser import Program
from .array_shapes import dimension_conflict
from .commands import Commands
from .references import note_made_in_body
from .common_area import bind_common, check_common, com_out_of_place, keep_common
from .compiler import Compiler, memory_overflow_at
from .device_statements import DeviceStatements, KeyboardWait  # noqa: F401  (runner's)
from .errors import BasicError, RunLimit
from .formatting import NumberFormat, PrintLayout
from ..numbers import Arithmetic
from .operator import OperatorPanel
from .run_loop import Interrupted, RunLoop  # noqa: F401  (Interrupted: runner's)
from .function_keys import FunctionKeyPanel, FunctionKeys
from .state import Halt
from .memory import NESTED_FN_WORDS, free_words_running, named_function_words, stored_program_words
from .storage import NumArray, StrVar
from .watchdog import TimeUp, alarm


#: how deeply FN calls may nest before the machine runs out of memory (ERROR 2)
FN_NESTING = 60


class Machine(RunLoop, OperatorPanel, FunctionKeyPanel, DeviceStatements, Commands):
    """The 9830A mainframe with its display, printer, keyboard and (on demand) plotter."""

    def __init__(self, program: Program, keyboard: Keyboard | None = None, plotter=None,
                 max_steps: int = 10_000_000, timeout: float | None = None,
                 auto_cont: bool = False) -> None:
        self.program = program
        self.keyboard = keyboard or Keyboard()
        self.display = Display()
        #: milliseconds the devices have seen pass (WAIT, plotting, status reads): all the
        #: machine knows of time, for the printer's busy status
        self.clock_ms = 0.0
        self.printer = Printer(echo=self.display.show, clock=lambda: self.clock_ms)
        #: the PRINT line being built (72 columns) and the DISP line (the display buffer)
        self.print_layout = PrintLayout(width=72, emit=self.printer.print_line, raw=self.printer.raw_at)
        self.disp_layout = self.new_disp_layout()
        self.disp_open = False
        #: which statement left the display line open: "print" or "disp"
        self.disp_owner = ""
        #: the program line of the PRINT being run (None: a keyboard line) and what the
        #: display shows if a recoverable error inside it halts the machine
        self.print_line_number: int | None = None
        self.print_error_display = ""
        self.plotter = plotter
        #: the cassette drive (hp9830.devices.cassette.CassetteDrive); None: no cassette in it
        self.cassette = None
        #: the special function keys' programs; in KEY mode ``program`` is a key's lines
        #: and ``main_program`` the program
        self.function_keys = FunctionKeys()
        self.main_program = program
        self.key_running: int | None = None
        #: the binary program in memory (LOAD BIN): its words, as the file holds them
        self.binary_program: list[int] = []
        self.max_steps = max_steps
        self.timeout = timeout
        self.deadline: float | None = None
        self.auto_cont = auto_cont
        self.arith = Arithmetic()
        self.number_format = NumberFormat("STANDARD")
        self.scalars: dict[str, Decimal] = {}
        #: simple variables with words but no value yet: an assignment made room for them
        #: before its value failed, a COM line names them (from RUN on: entry/com_rules)
        self.unset_scalars: set[str] = set()
        #: the common area: (kind, value) of each COM place, kept across RUN and LOAD,
        #: and the names the last RUN bound to its places (``common_area``)
        self.common: list[tuple] = []
        #: a run CONT n started after a preparation error: nothing was allocated
        self.unallocated = False
        self.common_names: list[tuple] = []
        #: the common area's data words not held by the variables bound to it now
        self.common_held_words = 0
        self.arrays: dict[str, NumArray] = {}
        self.strings: dict[str, StrVar] = {}
        self.gosub_stack: list[int] = []
        self.for_stack: list[tuple] = []
        self.data: list[tuple[int, object]] = []
        self.data_pointer = 0
        self.steps = 0
        self.single_step = False
        self.running = False                # a program is being carried out (INPUT included)
        self.halt: Halt | None = None       # the last halt, while the operator has the keyboard
        #: TRACE: the range of lines whose execution is reported (None: NORMAL)
        self.trace_range: tuple[int, int] | None = None
        self.auto_number = None
        self.prerun_error: BasicError | None = None
        self.plain_ops: list = []
        self.program_word_count = 0
        #: the last number a PRINT/DISP item showed (RES after a keyboard statement)
        self.last_number: Decimal | None = None
        #: RES: the last result computed at the keyboard (0 at power-on)
        self.res = Decimal(0)
        #: what the plug-in ROMs keep from power-on (RUN and SCRATCH leave it), by ROM
        self.rom_state: dict[str, object] = {}
        #: an armed error trap (SERROR): error -> the position the program goes on at
        #: (None: no such line); RUN disarms it
        self.error_trap: Callable[[BasicError, bool], int | None] | None = None
        self.final_error: BasicError | None = None
        self.lines: list[ast.Line] = []
        self.ops: list = []
        self._fns: dict[str, tuple[list[Decimal], Callable]] = {}
        self._fn_defs: dict[str, ast.Def] = {}
        #: statements that need more free words than any statement (``workspace``), the
        #: most of them, and the ops once they look at the free words (``check_workspace``)
        self.workspace_needs: dict[int, int] = {}
        self.workspace_alarm = 0
        self.checked_ops = None
        self.running_ops: list = []
        #: the DEF FN letters called since RUN: each holds two words (``memory``)
        self.made_functions: set[str] = set()
        self._fn_depth = 0
        #: words held from the first DEF FN called inside a DEF FN's body on, while the
        #: run can go on (``memory.NESTED_FN_WORDS``)
        self.nested_fn_words = 0

    def hang(self) -> None:
        """The machine hangs waiting for a device: what a PRINT line has already sent stays
        on the paper without its line end (``rbyte_no_device``), the display is blank."""
        self.printer.raw_at(0, self.print_layout.take())
        self.display.show("")

    def printer_raw(self, column: int, data: str) -> None:
        """Bytes for select code 15 sent outside PRINT (a WBYTE in DISP, an RBYTE 15): they
        join the printer's stream where its carriage stands."""
        self.printer.raw_at(self.print_layout.column, data)

    # -- program preparation ---------------------------------------------------------------
    def load(self) -> None:
        """RUN: compile the stored program, collect DATA, declare arrays and functions."""
        self.lines = self.program.ordered()
        compiler = Compiler(self)
        self.data = [(i, item) for i, line in enumerate(self.lines)
                     if isinstance(line.statement, ast.Data) for item in line.statement.items]
        self.unallocated = False
        keep_common(self)                   # the COM values stay in their places
        self.scalars.clear()
        self.unset_scalars.clear()
        self.arrays.clear()
        self.strings.clear()
        if self.plotter is not None:        # the plotter ROM's state goes with the variables
            self.plotter.run_reset()
        for line in self.lines:
            st = line.statement
            if isinstance(st, ast.Dim):
                for item in st.items:
                    self.declare(item)
                    if st.keyword == "COM" and not item.bounds:
                        self.unset_scalars.add(item.name)
        self._fns = {}
        self._fn_defs = {}
        self.made_functions.clear()
        self.nested_fn_words = 0
        for line in self.lines:
            st = line.statement
            # the first DEF FN of a letter is the one called (firmware probe control/flow_more)
            if isinstance(st, ast.Def) and st.body is not None and st.letter not in self._fns:
                self._fns[st.letter] = compiler.x.function_body(st.param, st.body)
                self._fn_defs[st.letter] = st
        # ERROR 33 (a COM line not first) and 37 name their line
        self.prerun_error = (com_out_of_place(self.lines) or check_common(self, self.lines)
                             or dimension_conflict(self.lines))
        try:
            if self.prerun_error is not None:
                raise self.prerun_error
            self.plain_ops = compiler.compile_all()
        except BasicError as err:           # found when RUN prepares the program: no line
            if err is not self.prerun_error and not getattr(err, "keeps_line", False):
                err.line = None
            self.prerun_error = err
            self.plain_ops = []
            self.lines = []                 # nothing was allocated for the run: an array
            self.unallocated = True         # or string typed at the keyboard is ERROR 41 (tape/com/c3)
            self.arrays.clear()
            self.strings.clear()
            self.unset_scalars.clear()
        else:
            self.declare_implicit()
            bind_common(self, self.lines)
        self.apply_trace()
        self.program_word_count = (stored_program_words(self.lines)
                                   + named_function_words(self))
        if self.lines and self.free_words() < 0:
            # the arrays and strings do not fit: ERROR 2 with no line, nothing made
            # (firmware probes memory/dim_overflow*: DIM A[62,62], A[61,61],B[40])
            self.prerun_error = BasicError(2)
            self.plain_ops = []
            self.lines = []
            self.unallocated = True
            self.arrays.clear()
            self.strings.clear()
            self.unset_scalars.clear()
            self.program_word_count = stored_program_words(self.program.ordered()) \
                + named_function_words(self)
        self.workspace_needs = compiler.workspace_needs() if self.lines else {}
        self.workspace_alarm = max(self.workspace_needs.values(), default=0)
        self.checked_ops = None
        self.reset_run_state()

    def run_unprepared(self) -> None:
        """CONT n after RUN found an error before the first line (ERROR 35, 38 ...): the
        program runs from line n with no array or string made, each one used is ERROR 41
        (firmware probes matrix/mat_prerun_cont, control/prerun_cont); a line that cannot
        be compiled stops with its error when it is reached."""
        self.prerun_error = None
        self.unallocated = True
        self.lines = self.program.ordered()
        compiler = Compiler(self)
        ops = []
        for i, line in enumerate(self.lines):
            try:
                ops.append(compiler.statement(i, line.statement))
            except BasicError as err:       # an array of unknown size: none was made
                ops.append(_raiser(41 if err.code == 38 else err.code))
        self.plain_ops = ops
        self.apply_trace()
        self.reset_run_state()

    def free_words(self) -> int:
        """Free words now (program, variables, GOSUB and FOR stacks)."""
        return free_words_running(self, self.program_word_count)

    def check_workspace(self) -> None:
        """Memory runs low (a GOSUB found fewer free words than a statement may need):
        from now on each statement that needs more than the 26 words of any statement
        (``workspace``) looks at the free words when it starts, ERROR 2 in its line
        (firmware probe memory/runaway: ``X=SIN(N)+SQR(N)*2`` after ``N=N+1`` in a
        runaway GOSUB stops in its own line).  The ops are replaced once per run."""
        ops = self.ops
        if self.checked_ops is ops:
            return
        running = self.running_ops
        for index, need in self.workspace_needs.items():
            if index < len(ops):
                ops[index] = _with_workspace(self, ops[index], need, index)
                if index < len(running) - 1:
                    running[index] = ops[index]     # the list the run loop is going through
        self.checked_ops = ops

    def reset_run_state(self) -> None:
        self.error_trap = None
        self.gosub_stack.clear()
        self.for_stack.clear()
        self.data_pointer = 0

    def declare(self, item: ast.DimItem) -> None:
        if item.name.endswith("$"):
            self.strings[item.name] = StrVar(item.name, item.bounds[0])
        elif item.bounds:
            rows = item.bounds[0]
            cols = item.bounds[1] if len(item.bounds) > 1 else 1
            self.arrays[item.name] = NumArray(item.name, rows, cols, two_dim=len(item.bounds) > 1)

    def declare_implicit(self) -> None:
        """RUN gives every array and string the program uses without a DIM its default
        size before the first line runs: an array 10 (or 10 by 10) elements, a string one
        character (``memory/by_deletion``: a RUN that stops in its third line already
        holds the 448 words of V[3] and U[2,3] used further on, and W$'s four)."""
        for line in self.lines:
            for node in ast.walk(line.statement):
                if isinstance(node, ast.Element) and node.name not in self.arrays:
                    two = len(node.subscripts) > 1
                    self.arrays[node.name] = NumArray(node.name, 10, 10 if two else 1, two_dim=two)
                elif isinstance(node, ast.StrRef) and node.name not in self.strings:
                    self.strings[node.name] = StrVar(node.name, 1)

    def array_getter(self, name: str, dims: int) -> Callable[[], NumArray]:
        arrays = self.arrays

        def get() -> NumArray:
            array = arrays.get(name)
            if array is None:
                if self.unallocated:
                    raise BasicError(41)
                array = arrays[name] = NumArray(name, 10, 10 if dims == 2 else 1, two_dim=dims == 2)
            return array
        return get

    def string_var(self, name: str) -> Callable[[], StrVar]:
        strings = self.strings

        def get() -> StrVar:
            var = strings.get(name)
            if var is None:
                if self.unallocated:
                    raise BasicError(41)
                var = strings[name] = StrVar(name, 1)
            return var
        return get

    def call_fn(self, letter: str, arg: Decimal) -> Decimal:
        made = self.made_functions
        if letter not in made:              # its two words, made by the first call
            made.add(letter)                # (memory/fn_made), defined or not
        if letter not in self._fns:
            raise BasicError(40)
        cell, body = self._fns[letter]
        saved, cell[0] = cell[0], arg
        try:
            return self._nested(body)
        except BasicError as err:
            note_made_in_body(self.scalars, self.unset_scalars, self._fn_defs[letter], err)
            raise
        finally:
            cell[0] = saved

    def _nested(self, body: Callable[[], Decimal]) -> Decimal:
        """A function body run one level deeper; too deep a nesting is ERROR 2."""
        self._fn_depth += 1
        try:
            if self._fn_depth > 1:
                if self._fn_depth > FN_NESTING:
                    raise BasicError(2)
                self.nested_fn_words = NESTED_FN_WORDS
            return body()
        finally:
            self._fn_depth -= 1

    def call_function(self, param: str, body: Callable[[], Decimal], arg: Decimal) -> Decimal:
        """A one-line function's body with its parameter bound to arg (the variable of the
        same name outside is left as it was)."""
        saved = self.scalars.get(param)
        self.scalars[param] = arg
        try:
            return self._nested(body)
        finally:
            if saved is None:
                self.scalars.pop(param, None)
            else:
                self.scalars[param] = saved

    def run(self) -> Halt:
        """Press RUN, then answer every wait from the keyboard script."""
        return self.supervise(self._run)

    def supervise(self, work: Callable[[], Halt]) -> Halt:
        """``work()`` (``_run``, ``attend``) under the time limit, which covers the whole of
        it, CONTs included, and holds inside long statements (``watchdog``); Ctrl-C
        raises ``Interrupted`` with the line it hit."""
        self.deadline = time.monotonic() + self.timeout if self.timeout else None
        try:
            with alarm(self.timeout):
                return work()
        except TimeUp:
            raise RunLimit(f"time limit of {self.timeout} s reached") from None
        except KeyboardInterrupt:
            raise Interrupted(None) from None

    def _run(self) -> Halt:
        self.display.show("RUN")
        self.display.show("")
        try:
            self.load()
        except BasicError as err:           # RUN's pass over the program found an error
            self.display.show(err.message())
            return self.attend(Halt("error", 0, None, err))
        return self.attend(self.execute(0))

    def attend(self, halt: Halt | None = None) -> Halt:
        """The operator at the keyboard until the keyboard has nothing more; without a
        halt the machine has just been switched on (nothing to CONT)."""
        if halt is None:
            halt = Halt("end", 0)
        while True:
            self.halt = halt                # why the machine waits (a console shows it)
            resume = halt.resume if halt.kind == "chain" else self.operator(halt)
            if resume is None:
                return halt
            self.final_error = None
            halt = self.execute(resume)

    def next_data(self, is_text: bool):
        if self.data_pointer >= len(self.data):
            raise BasicError(49)
        _, item = self.data[self.data_pointer]
        self.data_pointer += 1
        if isinstance(item, ast.Str) != is_text:
            raise BasicError(75)
        return item.text if is_text else item.value


def _with_workspace(machine, op, need: int, index: int):
    """``op`` that first looks for ``need`` free words (ERROR 2 in its line)."""
    def checked():
        if machine.free_words() < need:
            raise memory_overflow_at(index)
        return op()
    return checked


def _raiser(code: int):
    def op():
        raise BasicError(code)
    return op

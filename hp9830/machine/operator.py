"""The operator at the keyboard while the machine waits: CONT, RUN, STEP, LIST, program
lines (END OF LINE), calculator mode.

Mixed into ``Machine``: each time the run halts (STOP, END, an error) the next actions of
the keyboard script are carried out here until one makes the program go on.
"""
from __future__ import annotations

from typing import Optional

from ..language import ast
from ..language.entry import squeeze
from ..language.parser import parse_statement
from ..language.rom_builders import parse_command
from .compiler import ROM_STATEMENTS, Compiler
from .errors import BasicError, DeviceHang, RunLimit
from .formatting import STANDARD, format_number
from ..numbers import RND_SEED
from .state import Halt
from ..devices.keyboard import FUNCTION_KEYS

#: statements the keyboard may execute directly (others are ERROR 3 there)
KEYBOARD_STATEMENTS = (ast.Print, ast.Disp, ast.Let, ast.NumberMode, ast.AngleMode, ast.Write)


class OperatorPanel:
    """CONT, RUN, LIST, SCRATCH and keyboard statements, typed at a halt."""

    def operator(self, halt: Halt) -> Optional[int]:
        """What the operator does while the machine waits; a position to continue at, or None."""
        self.end_open_print_line()
        if halt.kind == "stop" and self.auto_cont:
            return halt.resume
        if self.key_running is not None:
            self.key_ended(error=halt.kind == "error")
        self.display.idle()
        # the keys typed now replace a DISP line left open (``;``) before the halt: the
        # program's next DISP starts a line of its own (BODE's lines 1080-1100)
        self.close_disp_line()
        while True:
            action = self.keyboard.next("halt")
            if action is None:
                if halt.error is not None:
                    self.final_error = halt.error
                return None
            if action.kind == "paper":
                if self.plotter is not None:
                    self.plotter.new_sheet()
                continue
            if action.kind == "cont" or (action.kind == "keys" and action.keys[0] == "CONT"):
                self.display.show("CONT")
                resume = self.cont(halt, action.text)
                if resume is not None:
                    self.display.show("")   # EXECUTE takes the typed line off the display
                    return resume
                continue
            if action.kind == "keys" and action.keys[0] == "RUN":
                resume = self.restart()
                self.leave_key_mode()
                return resume
            if action.kind == "keys" and action.keys[0] in FUNCTION_KEYS + ("FETCH",):
                resume = self.function_key_action(action.keys)
                if resume is not None:
                    return resume
                continue
            if action.kind == "keys" and action.keys[0] == "STEP":
                self.single_step = True
                return self.cont(halt, "")
            if action.kind == "line":
                self.store_line(action.text)
                continue
            if action.kind in ("type", "value"):
                resume = self.command(action.text, halt)
                if resume is not None:
                    return resume
                continue
            # other keys and characters at a halt do nothing useful: ignore them

    def function_key_action(self, keys: tuple[str, ...]) -> Optional[int]:
        """``FETCH Fn`` puts the keyboard in KEY mode for key n; ``Fn`` runs its program."""
        fetching = False
        for key in keys:
            if key == "FETCH":
                fetching = True
            elif key in FUNCTION_KEYS:
                number = FUNCTION_KEYS.index(key)
                if fetching:
                    self.fetch_key(number)
                    fetching = False
                else:
                    return self.press_function_key(number)
        return None

    def cont(self, halt: Halt, target: str) -> Optional[int]:
        """CONT [n]: where the program goes on, or None if the command is refused."""
        target = target.strip()
        if target:
            if not (target.isascii() and target.isdigit()):
                self.display.show(BasicError(4).message())
                return None
            number = int(target)
            if self.prerun_error is not None:
                self.run_unprepared()
            # no such line: the program goes on at the next line after it (flow_err: CONT 600
            # of a refused line 600 runs 610)
            pos = next((i for i, l in enumerate(self.lines) if l.number >= number), None)
            if pos is None:
                self.display.show("ERROR 44")
                return self.restart_position()
            # after a fatal error the GOSUB and FOR stacks are gone (900 GOSUB 900 runs
            # out of memory again only as deep as the first time), after END too, and the
            # DATA pointer is back at the first item (control/read_restore: READ Z,A$ after
            # CONT 300 reads the first two items again; control/data_cont: END, then CONT 50
            # reads the first item again, where a STOP's CONT n reads on)
            if halt.kind in ("error", "end"):
                self.gosub_stack.clear()
                self.for_stack.clear()
                self.data_pointer = 0
            return pos
        if halt.kind in ("stop", "recoverable"):
            return halt.resume
        return self.restart_position()

    def restart_position(self) -> int:
        """CONT after END, a program end or a fatal error starts again at the first line
        (of the program as it stands: one typed since the last RUN is compiled first),
        in STANDARD output as after RUN."""
        if self.lines != self.program.ordered():
            self.load()
        self.reset_run_state()
        self.output_modes_at_start()
        return 0

    def output_modes_at_start(self) -> None:
        """A program started at its first line (RUN, or CONT starting it again) prints in
        STANDARD and reckons angles in RAD, whatever FIXED/FLOAT or DEG/GRAD the last run
        left (firmware: FDBK_answer_forms, FDBK_errors_cont, probe end_format; the keyboard
        keeps them after END or STOP)."""
        self.number_format = STANDARD
        self.arith.angle = "RAD"

    def restart(self) -> int:
        """RUN: the program is compiled again, variables are cleared, RND starts over, the
        output modes are those of a start (STANDARD, RAD)."""
        self.arith.rnd_state = RND_SEED
        self.output_modes_at_start()
        try:
            self.load()
        except BasicError as err:           # RUN's pass over the program found an error
            self.display.show(err.message())
            return None
        return 0

    def command(self, text: str, halt: Halt) -> Optional[int]:
        """A typed command or keyboard-mode statement after EXECUTE."""
        typed = squeeze(text)
        self.display.type_keys(text.rstrip())     # a blank typed first is shown (input/string_answers3)
        command = parse_command(typed)
        if command is not None:
            return self.command_typed(command, halt)
        if typed:
            self.keyboard_statement(typed)
        return None

    def keyboard_statement(self, typed: str) -> None:
        """Calculator mode: a statement runs once; an expression or a list of them shows
        its values on the display in PRINT layout (it is DISP'ed)."""
        try:
            st = parse_statement(typed)
        except BasicError as err:
            try:
                st = parse_statement("DISP" + typed)
                # the values typed are shown on a line of their own: one a calculation left
                # open (3, typed) is not continued (firmware probe input/string_answers3)
                self.close_disp_line()
            except BasicError as shown:
                # no statement and no expression: a line that does not begin with a
                # letter is read as the list of values to show, so its error is that
                # list's (firmware probe entry/keys_execute: 1 PRINT 55 and -5 PRINT ERROR
                # 8, 1 END ERROR 11: a line number does not make EXECUTE store or run a
                # line); else the expression could not be read (text_input, keys_execute:
                # HELLO THERE, ABC, HE typed give ERROR 6)
                code = shown.code if not typed[:1].isalpha() else 6 if err.code == 5 else err.code
                self.display.show(BasicError(code).message())
                return
        if not isinstance(st, KEYBOARD_STATEMENTS) and type(st) not in ROM_STATEMENTS:
            self.display.show(BasicError(3).message())
            return
        # the line read, its simple variables have their words, a value or not (firmware
        # probe entry/keys_execute: Q typed is ERROR 40 and LIST shows 6 words fewer)
        self.unset_scalars.update(node.name for node in ast.walk(st) if isinstance(node, ast.Var))
        self.last_number = None
        try:
            compiler = Compiler(self, keyboard=True)
            compiler.statement(0, st)()
            if isinstance(st, ast.Let) and not ast.is_text(st.targets[0]):
                self.last_number = compiler.x.number(st.targets[0])()
                self.display.show(format_number(self.last_number, self.number_format))
            elif isinstance(st, ast.Let):       # a string assigned: its value is shown
                self.display.show(compiler.x.text(st.targets[0])())
                self.display.idle()
            elif not isinstance(st, (ast.Print, ast.Disp, ast.Write, ast.Label)):
                # (a LABEL leaves its line shown: plotter rom_rules/fuzz_err_530)
                self.display.show("")       # nothing to show: the prompt (CFLAG 1, ap2_serror6)
                self.display.idle()
        except BasicError as e:
            self.display.show(BasicError(e.code, e.line).message())   # a line: LOAD's ERROR 1
        except DeviceHang as hang:
            self.hang()
            raise RunLimit(f"the machine hangs in the statement typed: {hang}") from None
        if self.last_number is not None:    # RES: the last number the keyboard computed
            self.res = self.last_number
        pending, self.arith.pending = self.arith.pending, None
        self.arith.superseded.clear()
        if pending is not None and pending.tail_from is not None:
            pass                     # PRINT or DISP has shown the message and its buffer
        elif pending is not None:    # a recoverable error: the message, then the value used
            shown = isinstance(st, (ast.Let, ast.Print, ast.Disp, ast.Write))
            value = f"  {self.display.text}" if shown else ""     # a PLOT shows no value
            self.display.show(f"{BasicError(pending.code).message()}{value}")

    def store_line(self, text: str) -> None:
        """END OF LINE: a numbered line is stored after the entry check (a bare number
        deletes its line); a refused line shows the machine's error."""
        self.display.type_keys(text.strip())
        self.type_line(text)

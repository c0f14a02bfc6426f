"""The run loop: statement after statement until the machine halts (mixed into ``Machine``).

Each statement is one closure (``compiler``); the loop calls it and goes on at the
position it returns, or the next one.  Statement numbers come from a range up to the next
checkpoint (the step limit, or every 256 statements, when the STOP key and the time limit
are looked at), and a sentinel past the last statement ends the run, so a statement costs
no test of its own.  A recoverable error the arithmetic unit noted halts the machine
after its statement; the exceptions of the statements become the halts the operator sees
(STOP, END, an error and its line, a program changed by LOAD or LINK).
"""
from __future__ import annotations

import time

from ..devices.keyboard import ScriptError, StopPressed
from ..language import ast
from ..numbers.value import working_context
from .compiler import ProgramChanged, Stop
from .device_statements import KeyboardWait
from .errors import BasicError, DeviceHang, RunLimit
from .references import note_made
from .state import Halt
from .watchdog import TimeUp


class Interrupted(Exception):
    """Ctrl-C stopped the run, as the STOP key does; ``line`` is the line it was in."""

    def __init__(self, line: int | None) -> None:
        super().__init__(f"stopped in line {line}" if line is not None else "stopped")
        self.line = line


class RunLoop:
    """``execute``: the run from a position to the next halt, SERROR's jumps included."""

    def execute(self, pc: int) -> Halt:
        """Run from statement ``pc`` until the machine halts (in the arithmetic unit's context)."""
        if self.prerun_error is not None:
            self.display.show(self.prerun_error.message())
            return Halt("error", 0, None, self.prerun_error)
        with working_context():
            while True:
                halt = self._execute(pc)
                trap = self.error_trap
                if trap is None or halt.error is None or halt.kind not in ("error", "recoverable"):
                    return halt
                resume = trap(halt.error, halt.kind == "recoverable")   # SERROR: the program goes on there
                if resume is None:          # ... unless that line is missing: the run ends
                    self.display.show("")
                    return Halt("end", 0, halt.line)
                pc = resume

    def _execute(self, pc: int) -> Halt:
        lines, arith = self.lines, self.arith
        count = len(self.ops)
        # past the last statement a sentinel ends the run, so the loop asks no question
        # of the position; statement numbers come from a range up to the next checkpoint
        ops = self.running_ops = [*self.ops, _program_end]
        started = pc
        deadline = self.deadline
        steps = self.steps
        limit = self.max_steps
        single, self.single_step = self.single_step, False      # the STEP key: one line
        if single:
            limit = min(limit, steps + 1)
        stop_pressed = self.keyboard.stop_pressed   # asked every 256 statements
        # ``n``: the number the next statement will have; ``checkpoint``: the next number
        # that needs a look (the step limit, or a multiple of 256)
        n = steps + 1
        checkpoint = min(limit + 1, (steps | 0xFF) + 1)
        self.running = True
        try:
            while True:
                if n >= checkpoint and pc < count:
                    if n > limit:
                        if single:
                            return Halt("stop", pc, lines[pc].number)
                        raise RunLimit(f"step limit of {self.max_steps} statements reached in line {lines[pc].number}")
                    if not n & 0xFF:
                        if stop_pressed(n - 1):
                            return Halt("stop", pc, lines[pc].number)
                        if deadline is not None and time.monotonic() > deadline:
                            raise RunLimit(f"time limit of {self.timeout} s reached in line {lines[pc].number}")
                    checkpoint = min(limit + 1, (n | 0xFF) + 1)
                # at least one statement: the sentinel, when the run ends at a checkpoint
                for steps in range(n, max(checkpoint, n + 1)):
                    nxt = ops[pc]()
                    if arith.pending is not None:
                        err = arith.pending
                        arith.pending = None
                        err.line = lines[pc].number
                        tail = self.print_tail(err)
                        if tail is None:        # else PRINT or DISP has shown the messages
                            for earlier in arith.superseded:
                                self.display.show(BasicError(earlier.code, err.line).message())
                            self.display.show(err.message())
                        arith.superseded.clear()
                        if tail is not None:
                            self.display.show(tail)
                        return Halt("recoverable", pc + 1 if nxt is None else nxt, err.line, err)
                    pc = pc + 1 if nxt is None else nxt
                n = steps + 1
        except _ProgramEnd:
            steps -= 1                                  # the sentinel is no statement
        except Stop as stop:
            self.steps = steps
            if stop.end:
                return Halt("end", 0, lines[pc].number)
            return Halt("stop", pc + 1, lines[pc].number)
        except BasicError as err:
            self.steps = steps
            err.line = lines[getattr(err, "position", pc)].number
            # recoverable errors of the statement show before the error that stops it
            # (LABEL (*,2,0,0): ERROR 103, 100, then 81; plotter rom_rules/size_error_run)
            for earlier in (*arith.superseded, arith.pending):
                if earlier is not None and earlier.tail_from is None:
                    self.display.show(BasicError(earlier.code, err.line).message())
            arith.pending = None
            arith.superseded.clear()
            note_made(self.scalars, self.unset_scalars, lines[pc].statement, err)
            self.display.show(err.message())
            return Halt("error", 0, err.line, err)
        except ProgramChanged as change:                    # LOAD / LINK / MERGE in the program
            return Halt("chain", change.position, lines[pc].number)
        except StopPressed:
            return Halt("stop", pc, lines[pc].number)      # CONT waits at the same line again
        except (KeyboardWait, ScriptError) as wait:
            wait.line = lines[pc].number
            raise
        except DeviceHang as hang:
            self.hang()
            raise RunLimit(f"the machine hangs in line {lines[pc].number}: {hang}") from None
        except KeyboardInterrupt:
            raise Interrupted(lines[min(pc, count - 1)].number if lines else None) from None
        except TimeUp:
            where = f" in line {lines[min(pc, count - 1)].number}" if lines else ""
            raise RunLimit(f"time limit of {self.timeout} s reached{where}") from None
        finally:
            self.steps = steps
            self.running = False
        if lines and not isinstance(lines[-1].statement, ast.End):
            # the last line carried out names the error; a CONT after a STOP in the last
            # line carries none out: ERROR 50 alone (firmware probe pending_stop_no_end)
            err = BasicError(50, lines[-1].number if started < count else None)
            self.display.show(err.message())
            return Halt("error", 0, err.line, err)
        return Halt("end", 0, lines[-1].number if lines else None)



class _ProgramEnd(Exception):
    """The run went past the last statement."""


def _program_end() -> None:
    raise _ProgramEnd

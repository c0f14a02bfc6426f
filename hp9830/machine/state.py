"""What the compiled statements see of the machine: a Protocol, and the halt record.

The compiler, the expression compiler and the ROM modules build closures over the
running machine; they name it through ``MachineState`` so that none of them imports
``runtime`` (which imports them).  ``Halt`` is what a run returns when the machine
waits for the operator.
"""
from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal
from typing import Any, Callable, Optional, Protocol

from ..language import ast
from .errors import BasicError
from .formatting import NumberFormat, PrintLayout
from .storage import NumArray, StrVar


@dataclass
class Halt:
    kind: str                  # "stop" "end" "error" "recoverable"; "chain": a program
                               # statement put a new program in memory, to go on at resume
    resume: int                # position CONT continues at
    line: Optional[int] = None
    error: Optional[BasicError] = None


class MachineState(Protocol):
    """The run-time state and services of the mainframe that statements use."""

    arith: Any                                  # the arithmetic unit (numbers.Arithmetic)
    number_format: NumberFormat
    print_layout: PrintLayout
    scalars: dict[str, Decimal]
    unset_scalars: set[str]                     # made room for, no value yet
    arrays: dict[str, NumArray]
    strings: dict[str, StrVar]
    gosub_stack: list[int]
    for_stack: list[tuple]
    data: list[tuple[int, object]]
    data_pointer: int
    lines: list[ast.Line]
    plotter: Any                                # the 9862A, once a plotter statement ran
    rom_state: dict[str, Any]                   # the plug-in ROMs' own state, by ROM
    error_trap: Optional[Callable[[BasicError, bool], Optional[int]]]   # SERROR's: where to go on
    display: Any
    keyboard: Any

    def array_getter(self, name: str, dims: int) -> Callable[[], NumArray]: ...

    def string_var(self, name: str) -> Callable[[], StrVar]: ...

    def call_fn(self, letter: str, arg: Decimal) -> Decimal: ...

    def free_words(self) -> int: ...

    def next_data(self, is_text: bool) -> Any: ...

    def print_list(self, items, line: int | None = None) -> None: ...
    def printing_line(self) -> PrintLayout: ...
    def close_disp_line(self) -> str: ...

    def disp_list(self, items, line: int | None = None) -> None: ...

    def write(self, select: Decimal, spec, values: list, open_end: bool = False) -> None: ...

    def input(self, targets) -> None: ...

    def place_items(self, layout: PrintLayout, items, after_item=None, before_number=None) -> bool: ...
    def error_into_buffer(self, layout: PrintLayout) -> None: ...

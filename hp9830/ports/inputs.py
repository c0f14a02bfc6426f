"""Reading the ports' small text input files, with errors that name the line."""
from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np

from .. import infiles

_SEPARATORS = re.compile(r"[\s,]+")


class InputError(ValueError):
    """Malformed input; ``line`` is 1-based (0 when no single line is at fault)."""

    def __init__(self, line: int, message: str) -> None:
        self.line = line
        self.message = message
        where = f"line {line}: " if line else ""
        super().__init__(f"{where}{message}")


def content_lines(text: str) -> list[tuple[int, str]]:
    """(line number, text) of each line with its ``#`` comment removed, blanks dropped."""
    out = []
    for number, raw in enumerate(text.splitlines(), start=1):
        body = raw.split("#", 1)[0].strip()
        if body:
            out.append((number, body))
    return out


def parse_numbers(body: str, line: int) -> list[float]:
    """Numbers separated by blanks or commas; FORTRAN-style ``1.5D-03`` accepted."""
    values = []
    for token in _SEPARATORS.split(body.strip()):
        if not token:
            continue
        try:
            value = float(token.replace("D", "E").replace("d", "e"))
        except ValueError:
            raise InputError(line, f"{token!r} is not a number") from None
        if not np.isfinite(value):
            raise InputError(line, f"{token!r} is not a finite number")
        values.append(value)
    return values


def square_matrix(rows: list[tuple[int, list[float]]], what: str = "the matrix") -> np.ndarray:
    """An n×n array from numbered rows; ragged or non-square rows raise :class:`InputError`."""
    if not rows:
        raise InputError(0, f"{what} has no rows")
    first_line, first = rows[0]
    for line, row in rows[1:]:
        if len(row) != len(first):
            raise InputError(line, f"row of {len(row)} numbers in {what}, "
                             f"but line {first_line} has {len(first)} (ragged rows)")
    if len(rows) != len(first):
        raise InputError(rows[-1][0], f"{what} has {len(rows)} rows of {len(first)} "
                         "numbers; it must be square")
    return np.array([row for _, row in rows], dtype=float)


def read_text(path: str) -> str:
    """The file's text; an unreadable file raises :class:`InputError`."""
    try:
        return infiles.read_text(Path(path))
    except OSError as exc:
        raise InputError(0, f"cannot read {path}: {exc.strerror}") from None
    except infiles.NotText as exc:
        raise InputError(0, str(exc)) from None


def positive_int(text: str) -> int:
    """An argparse type: a whole number of at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {text}")
    return value


def tolerance(text: str) -> float:
    """An argparse type: a finite number of at least 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not 0 <= value < float("inf"):
        raise argparse.ArgumentTypeError(f"must be a finite number of at least 0, not {text}")
    return value

"""Reading the text files the commands are given: programs, keyboard scripts, port inputs.

A UTF-8 byte-order mark (as some editors write) is dropped; a file holding NUL or other
control bytes is a binary file, not a text, and is refused with a clear message instead
of being decoded into garbage lines; stray bytes that are not UTF-8 become U+FFFD.
"""
from __future__ import annotations

from pathlib import Path

BOM = b"\xef\xbb\xbf"
#: control bytes a text file may hold (tab, line feed, form feed, carriage return, ^Z)
_TEXT_CONTROLS = {9, 10, 12, 13, 26}
_BINARY = bytes(b for b in range(32) if b not in _TEXT_CONTROLS) + b"\x7f"


class NotText(ValueError):
    """The file is not a text file."""


def decode_text(data: bytes, name: str = "the file") -> str:
    """The text of a file's bytes (BOM dropped); ``NotText`` for binary data."""
    if data.startswith(BOM):
        data = data[len(BOM):]
    if len(data.translate(None, _BINARY)) != len(data):
        bad = next(i for i, b in enumerate(data) if b in _BINARY)
        raise NotText(f"{name} is a binary file, not a text (byte 0x{data[bad]:02x} "
                      f"at offset {bad}); give a text file")
    return data.decode("utf-8", errors="replace")


def read_text(path: Path) -> str:
    """``decode_text`` of a file (``OSError`` if it cannot be read)."""
    return decode_text(Path(path).read_bytes(), str(path))

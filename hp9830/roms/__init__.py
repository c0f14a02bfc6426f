"""The plug-in ROMs' statements and functions, one module per ROM.

Importing this package registers every ROM with the machine's compiler (the machine of
the oracle has them all): ``extended_io`` (11272B), ``advanced1`` (11279B),
``cassette`` (the mainframe's tape statements).  The Matrix,
Plotter and String ROMs' statements are compiled by the mainframe's compiler.
"""
from __future__ import annotations

from . import advanced1, cassette, extended_io

__all__ = ["advanced1", "cassette", "extended_io"]

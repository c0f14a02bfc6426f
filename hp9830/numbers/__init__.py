"""The HP 9830A's arithmetic unit, alone: 12-digit decimal values, the operators and
functions as the firmware computes them, constant conversion and the machine's
recoverable errors.  Imports nothing else of the project.
"""
from .errors import BasicError
from .literals import NUMBER_SYNTAX, constant, scan_number
from .unit import PLAIN_FUNCTIONS, RND_SEED, Arithmetic, ArithmeticUnit
from .value import DIGITS, HUGE, ONE, PI, ROUND, TRUNCATE, ZERO, truncate

__all__ = ["BasicError", "NUMBER_SYNTAX", "constant", "scan_number", "PLAIN_FUNCTIONS", "RND_SEED",
           "Arithmetic", "ArithmeticUnit", "DIGITS", "HUGE", "ONE", "PI", "ROUND",
           "TRUNCATE", "ZERO", "truncate"]

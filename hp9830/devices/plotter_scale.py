"""The 9862A's SCALE geometry: user units to plotter units with the machine's arithmetic,
rounding to a plotter unit, the paper's edges and the ROM's 16-bit position arithmetic
(the rules and their firmware probes are in ``devices/plotter.py``'s docstring)."""
from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal

from hp9830.numbers import ArithmeticUnit

#: the last plotter unit of the paper on either axis
FULL_SCALE = 9999


class AxisScale:
    """One axis of SCALE: user units -> plotter units, p = u·factor + base.

    factor = 9999/(max - min) and base = -min·factor with the machine's arithmetic, its
    recoverable errors included: SCALE 5,5,0,1 is ERROR 103 (9999/0 gives the largest
    number) and ERROR 100 (the base overflows), and the scale stays in force; a PLOT
    on it then overflows to the largest number, which the base takes back to 0
    (``rom_rules/run_sections``).
    """

    def __init__(self, lo: Decimal, hi: Decimal, arith: ArithmeticUnit) -> None:
        self.lo, self.hi, self.arith = lo, hi, arith
        self.factor = arith.div(Decimal(FULL_SCALE), arith.sub(hi, lo))
        self.base = -arith.mul(lo, self.factor)

    def exact(self, u: Decimal) -> Decimal:
        """Plotter units for user value ``u`` before rounding."""
        return self.arith.add(self.arith.mul(u, self.factor), self.base)

    def units(self, u: Decimal) -> int:
        """Plotter unit for user value ``u`` (not clipped)."""
        return rounded(self.exact(u))


def rounded(v: Decimal) -> int:
    """A plotter unit, rounded half up (beyond 10^9 held at 10^9)."""
    if abs(v) > 10 ** 9:
        return 10 ** 9 if v > 0 else -(10 ** 9)
    return int(v.to_integral_value(rounding=ROUND_HALF_UP))


def edge(axis: AxisScale, u: Decimal) -> tuple[int, bool]:
    """The plotter unit for user value u, and whether it lies off the paper.

    Off the paper means below 0 or from 10000 up before rounding; a value that
    only rounds up to 10000 is drawn at 9999 (``plot_clip_edges``: x = 100.01 of
    0..100 is 9999.9999 and is drawn to the edge; -0.01 is off).
    """
    v = axis.exact(u)
    if v < 0:
        return 0, True
    if v >= 10000:
        return FULL_SCALE, True
    return min(rounded(v), FULL_SCALE), False


def int16(v: int) -> int:
    """``v`` as the ROM's 16-bit two's complement arithmetic leaves it."""
    return (v + 32768) % 65536 - 32768


def clip(p: int) -> tuple[int, bool]:
    """A plotter unit held on the paper, and whether it was off it."""
    if p < 0:
        return 0, True
    if p > FULL_SCALE:
        return FULL_SCALE, True
    return p, False

"""The 11271B ROM's lettering: the character vectors and the stroke font.

Everything here was read from the pen moves of the genuine firmware (see
``font.txt`` and ``tests/plotter_firmware``):

* LABEL (f, h, aspect, angle, distortion) sets up two vectors in whole plotter
  units, each component rounded on its own (half away from zero):

  - the line ``L`` = (−l·sin θ·d, l·cos θ), l = h % of 10000 / 0.6 (not of the
    9999 units of the paper: 12.34 % gives a line of 2057, 18.4 % one of 3067,
    ``plot_sizes``, ``rom_rules/label_angles_sizes``);
  - the character space ``S`` = (l·cos θ·(d·(1/aspect)), l·sin θ·(1/aspect)): the
    line's own parts along and across, before they are rounded, times 1/aspect;

  the products l·cos θ and l·sin θ are cut to 12 digits, every other product and the
  quotient are the mainframe's (``numbers.arithmetic``): a product whose mantissa reaches
  10 is rounded on its 13th digit, else cut, a quotient is cut to 12 digits, so a part
  that falls on half a unit goes either way (``rom_rules/label_half_trig``: 25 LABELs at
  30°, 45°, 135°, 1 and 4 radians ... where rounding l·sin θ would move a part by a unit)
  (``rom_rules/label_half_units``): 1.29 % at aspect 2 is l = 214.999999999, times 0.5
  rounded to a space of 107.5, drawn as 108; 1.83 % gives 304.999999999 · 0.5 =
  152.499999999, drawn as 152; 0.735 % is a line of 7.35 · 1.66666666666 = 12.2499999999|51
  (·10), rounded to 122.5, drawn as 123; 3 % at distortion 0.65 is a space of
  499.999999998 · 0.325 = 162.499999999 across (``fuzz_mix_135``);

  the distortion d stretches the paper's x axis after the rotation
  (``plot_distortion``: at 30° with d = 0.5 the "A" leans half as far).

  Before any LABEL gives a size they are (127, 0) and (0, 255).
* A character is drawn on a grid of tenths of these vectors: a grid step
  (a, b) is the move ((a·Sx + b·Lx)/10, (a·Sy + b·Ly)/10), each move of a glyph
  sent relative to the one before and rounded on its own, so errors add up
  along a line as on paper (``plot_font_all``: 4 % high, aspect 1.5 gives
  S = (444, 0), L = (0, 667); six steps across are 266, five up 334).
* Carriage return goes back n·S (n = characters drawn since the last carriage
  return), line feed goes by −L.  CPLOT x, y takes x and y in whole tenths
  (rounded half away from zero) and moves one grid step of that size
  (``plot_cplot``: CPLOT 0.5,0.25 with L = (0, 500) goes up 150).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal
from functools import lru_cache
from pathlib import Path

from hp9830.numbers import TRUNCATE, ArithmeticUnit
from hp9830.numbers.trigonometry import cosine, sine

FONT_PATH = Path(__file__).with_name("font.txt")

#: characters the interpreter may hand over in Unicode form -> ROM code
UNICODE_CODES = {"↑": 94, "├": 95, "⊢": 95}


#: the line per percent of height: 10000/60 in 12 digits, truncated as the ROM's quotient
UNITS_PER_PERCENT = TRUNCATE.divide(Decimal(10000), Decimal(60))

_COMMAND = re.compile(r"^(?:[MD]\d\d|P)$")


def round_unit(v: float | Decimal) -> int:
    """Round a plotter distance to whole units, half away from zero."""
    d = Decimal(v) if not isinstance(v, Decimal) else v
    units = int(abs(d).to_integral_value(rounding=ROUND_HALF_UP))
    return units if d >= 0 else -units


def tenth(q: int) -> int:
    """An integer number of tenths of a unit, rounded to whole units (half away from zero)."""
    units = (abs(q) + 5) // 10
    return units if q >= 0 else -units


def _trig(angle: Decimal, unit: str) -> tuple[Decimal, Decimal]:
    """cos and sin of the angle as the mainframe's COS and SIN give them."""
    return cosine(angle, unit), sine(angle, unit)


@dataclass(frozen=True)
class CharacterCell:
    """The character space and line vectors, in whole plotter units."""

    space: tuple[int, int] = (127, 0)
    line: tuple[int, int] = (0, 255)
    #: the space's and the line's parts before rounding (what the ROM checks)
    space_exact: tuple[Decimal, Decimal] = (Decimal(127), Decimal(0))
    line_exact: tuple[Decimal, Decimal] = (Decimal(0), Decimal(255))

    @classmethod
    def from_label(cls, height_pct: Decimal, aspect: Decimal, angle: Decimal,
                   distortion: Decimal, unit: str = "RAD",
                   arith: ArithmeticUnit | None = None) -> "CharacterCell":
        """The vectors a LABEL (f, height, aspect, angle, distortion) sets up, in the
        machine's arithmetic ``arith`` (whose recoverable errors, a product beyond the
        number range, the statement reports)."""
        h, aspect, d = (TRUNCATE.plus(Decimal(v)) for v in (height_pct, aspect, distortion))
        unit_ops = arith if arith is not None else ArithmeticUnit()
        mul, div = unit_ops.mul, unit_ops.div
        line = mul(h, UNITS_PER_PERCENT)
        c, s = _trig(TRUNCATE.plus(Decimal(angle)), unit)
        # the products by the cosine and the sine are cut (rom_rules/label_half_trig)
        along, across = TRUNCATE.multiply(line, c), TRUNCATE.multiply(line, s)
        line_x, line_y = -mul(across, d), along
        per_aspect = div(Decimal(1), aspect)
        space_x, space_y = mul(along, mul(d, per_aspect)), mul(across, per_aspect)
        return cls(space=(round_unit(space_x), round_unit(space_y)),
                   line=(round_unit(line_x), round_unit(line_y)),
                   space_exact=(space_x, space_y), line_exact=(line_x, line_y))

    def step(self, a: int, b: int) -> tuple[int, int]:
        """The move for a steps along the line and b up, in tenths of the vectors."""
        (sx, sy), (lx, ly) = self.space, self.line
        return tenth(a * sx + b * lx), tenth(a * sy + b * ly)


Command = tuple[str, int, int]       # ("M" | "D" | "P", x, y) on the 10 x 6 grid


def parse_font(text: str) -> dict[int, list[Command]]:
    """The table of ``font.txt``: code -> commands (aliases resolved)."""
    raw: dict[int, list[str]] = {}
    alias: dict[int, int] = {}
    for line in text.splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        words = line.split()
        code = int(words[0])
        rest = words[2:]
        if rest[:1] == ["="]:
            alias[code] = int(rest[1])
            continue
        raw[code] = [w for w in rest[:next((i for i, w in enumerate(rest)
                                             if not _COMMAND.match(w)), len(rest))]]
    font = {code: [(w[0], int(w[1]) if len(w) > 1 else 0, int(w[2]) if len(w) > 1 else 0)
                   for w in words] for code, words in raw.items()}
    for code, base in alias.items():
        font[code] = font[base]
    return font


@lru_cache(maxsize=1)
def load_font() -> dict[int, list[Command]]:
    """Code -> the ROM's stroke commands."""
    return parse_font(FONT_PATH.read_text(encoding="utf-8"))


def char_code(ch: str) -> int | None:
    """The ROM code a character draws as, or None when it draws nothing."""
    if ch in UNICODE_CODES:
        return UNICODE_CODES[ch]
    code = ord(ch)
    return code if 32 <= code <= 127 else None


def glyph_moves(code: int, cell: CharacterCell) -> list[tuple[str, int, int]]:
    """The ROM's commands for one character, each with its rounded relative move.

    Entries are ("M", dx, dy) pen-up move, ("D", dx, dy) drawing move, ("P", 0, 0)
    lower the pen in place; the last entry is the pen-up move to the next
    character.  The pen is up before and is raised before the last move.
    """
    out: list[tuple[str, int, int]] = []
    gx = gy = 0
    for kind, x, y in load_font().get(code, []):
        if kind == "P":
            out.append(("P", 0, 0))
            continue
        out.append((kind, *cell.step(x - gx, y - gy)))
        gx, gy = x, y
    out.append(("M", *cell.step(10 - gx, -gy)))
    return out

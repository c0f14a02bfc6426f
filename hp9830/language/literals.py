"""Numeric constants as typed: their 12-digit value and the form LIST prints.

The machine keeps 12 significant digits of a typed constant (extra digits are dropped,
not rounded) and lists a constant typed with an exponent in its normalised E form
(``1E5`` lists as ``1E+05``, ``12.3E2`` as ``1.23E+03``).
"""
from __future__ import annotations

from .. import numbers
from ..numbers.errors import BasicError
from . import ast


def number_literal(text: str) -> ast.Num:
    """A typed constant: its 12-digit value and the text LIST prints (1.50 -> 1.5)."""
    mantissa, _, exponent = text.partition("E")
    sign = ""
    if mantissa[:1] in "+-":
        sign, mantissa = ("-" if mantissa[0] == "-" else ""), mantissa[1:]
    if mantissa.count(".") > 1:
        raise BasicError(12)
    if not mantissa:
        raise BasicError(6)
    if mantissa == ".":
        mantissa = "0"              # a point alone is the constant 0 (X=-. lists X=-0)
    if "E" in text and not exponent.lstrip("+-").isdigit():
        raise BasicError(11)
    try:
        value = numbers.constant(sign + mantissa + ("E" + exponent if "E" in text else ""))
    except OverflowError:
        raise BasicError(11) from None
    if "E" in text:
        return ast.Num(value, sign + _normalised_e_form(value))
    return ast.Num(value, sign + _listed_mantissa(mantissa))


def _normalised_e_form(value) -> str:
    """How LIST shows a constant typed with an exponent: the stored value, one digit before
    the point (12.3456789012E2 lists as 1.23456789012E+03, 1E0 as 1E+00)."""
    digits = "".join(map(str, abs(value).normalize().as_tuple().digits)) if value else "0"
    exp = abs(value).adjusted() if value else 0
    mantissa = digits[0] + ("." + digits[1:] if len(digits) > 1 else "")
    return f"{mantissa}E{'-' if exp < 0 else '+'}{abs(exp):02d}"


def _listed_mantissa(mantissa: str) -> str:
    whole, _, frac = mantissa.partition(".")
    whole = whole.lstrip("0")
    digits = whole + frac
    significant = digits.lstrip("0")
    lead = len(digits) - len(significant)
    keep = lead + numbers.DIGITS
    if len(significant) > numbers.DIGITS:
        kept = digits[:keep] + "0" * (len(digits) - keep)
        whole, frac = kept[:len(whole)], kept[len(whole):]
    frac = frac.rstrip("0")
    whole = whole or "0"
    return whole + ("." + frac if frac else "")

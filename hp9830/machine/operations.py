"""Operator and function closures specialised by the kinds of their operands.

An operand is a simple variable (read in place from the machine's scalars, ERROR 40 when
it holds nothing), a constant, or any other expression (a closure, called).  Each
operator then costs one Python call however its operands are written: ``X+SQR(I)*0.5``
runs three closures, not seven.  The left operand is always evaluated before the right
one, as the general form does; a recoverable error of the operation gives the firmware's
substitute value and is noted for the statement's end (``recover``).
"""
from __future__ import annotations

from decimal import Decimal
from typing import Callable, Union

from ..numbers.arithmetic import mul, multiplier
from ..numbers.errors import BasicError, Recoverable

Num = Callable[[], Decimal]
#: an operand: ("var", name), ("const", value) or ("expr", closure)
Operand = tuple[str, Union[str, Decimal, Num]]
Binary = Callable[[Decimal, Decimal], Decimal]
Recover = Callable[[int, Decimal], Decimal]


def reader(scalars: dict[str, Decimal], operand: Operand) -> Num:
    """The operand as a closure of its own (for the places that need one)."""
    kind, what = operand
    if kind == "const":
        return lambda: what
    if kind == "expr":
        return what
    name = what

    def read() -> Decimal:
        try:
            return scalars[name]
        except KeyError:
            raise BasicError(40) from None
    return read


def operation(f: Binary, negate_right: bool, left: Operand, right: Operand,
              scalars: dict[str, Decimal], recover: Recover) -> Num:
    """``f(left, right)`` (``f(left, -right)`` for a difference) as one closure."""
    lkind, rkind = left[0], right[0]
    if lkind == "const":                         # rare: read through a closure
        lkind, left = "expr", ("expr", reader(scalars, left))
    if rkind == "const":
        constant = -right[1] if negate_right else right[1]
        if f is mul:                            # a product by a constant: its factor's
            return function(multiplier(constant), left, scalars, recover)   # exponent once
        if lkind == "var":
            return _var_const(f, left[1], constant, scalars, recover)
        return _expr_const(f, left[1], constant, recover)
    if rkind == "var":
        if lkind == "var":
            return _var_var(f, negate_right, left[1], right[1], scalars, recover)
        return _expr_var(f, negate_right, left[1], right[1], scalars, recover)
    if lkind == "var":
        return _var_expr(f, negate_right, left[1], right[1], scalars, recover)
    return _expr_expr(f, negate_right, left[1], right[1], recover)


def _var_const(f: Binary, name: str, constant: Decimal, scalars, recover: Recover) -> Num:
    def var_const() -> Decimal:
        try:
            a = scalars[name]
        except KeyError:
            raise BasicError(40) from None
        try:
            return f(a, constant)
        except Recoverable as r:
            return recover(r.code, r.value)
    return var_const


def _expr_const(f: Binary, left: Num, constant: Decimal, recover: Recover) -> Num:
    def expr_const() -> Decimal:
        try:
            return f(left(), constant)
        except Recoverable as r:
            return recover(r.code, r.value)
    return expr_const


def _var_var(f: Binary, negate: bool, lname: str, rname: str, scalars, recover: Recover) -> Num:
    def var_var() -> Decimal:
        try:
            a = scalars[lname]
            b = scalars[rname]
        except KeyError:
            raise BasicError(40) from None
        try:
            return f(a, -b if negate else b)
        except Recoverable as r:
            return recover(r.code, r.value)
    return var_var


def _expr_var(f: Binary, negate: bool, left: Num, name: str, scalars, recover: Recover) -> Num:
    def expr_var() -> Decimal:
        try:
            a = left()
            try:
                b = scalars[name]
            except KeyError:
                raise BasicError(40) from None
            return f(a, -b if negate else b)
        except Recoverable as r:
            return recover(r.code, r.value)
    return expr_var


def _var_expr(f: Binary, negate: bool, name: str, right: Num, scalars, recover: Recover) -> Num:
    def var_expr() -> Decimal:
        try:
            a = scalars[name]
        except KeyError:
            raise BasicError(40) from None
        try:
            return f(a, -right() if negate else right())
        except Recoverable as r:
            return recover(r.code, r.value)
    return var_expr


def _expr_expr(f: Binary, negate: bool, left: Num, right: Num, recover: Recover) -> Num:
    if negate:
        def difference() -> Decimal:
            try:
                return f(left(), -right())
            except Recoverable as r:
                return recover(r.code, r.value)
        return difference

    def expr_expr() -> Decimal:
        try:
            return f(left(), right())
        except Recoverable as r:
            return recover(r.code, r.value)
    return expr_expr


def accumulation(f: Binary, negate_right: bool, name: str, right: Operand,
                 scalars: dict[str, Decimal], recover: Recover, unset: set[str]) -> Callable[[], None]:
    """``X = X op right`` as one closure: X read in place (ERROR 40 when it holds
    nothing), then the right operand, the result stored in X.  A BasicError leaves X with
    its words and no new value, as the general assignment does."""
    value = reader(scalars, right)

    def accumulate() -> None:
        try:
            try:
                a = scalars[name]
            except KeyError:
                raise BasicError(40) from None
            try:
                scalars[name] = f(a, -value() if negate_right else value())
            except Recoverable as r:
                scalars[name] = recover(r.code, r.value)
        except BasicError:
            unset.add(name)             # its room was made before the value
            raise
    return accumulate


def function(f: Callable[[Decimal], Decimal], arg: Operand, scalars: dict[str, Decimal],
             recover: Recover) -> Num:
    """A function of one argument with no state (SQR, ABS ...) as one closure."""
    if arg[0] == "var":
        name = arg[1]

        def of_var() -> Decimal:
            try:
                x = scalars[name]
            except KeyError:
                raise BasicError(40) from None
            try:
                return f(x)
            except Recoverable as r:
                return recover(r.code, r.value)
        of_var.function_of_var = (f, name)      # type: ignore[attr-defined]
        return of_var
    inner = getattr(arg[1], "function_of_var", None) if arg[0] == "expr" else None
    if inner is not None:
        return _function_of_function(f, *inner, scalars, recover)
    value = reader(scalars, arg)

    def of_expr() -> Decimal:
        try:
            return f(value())
        except Recoverable as r:
            return recover(r.code, r.value)
    return of_expr


def _function_of_function(f: Callable[[Decimal], Decimal], g: Callable[[Decimal], Decimal],
                          name: str, scalars: dict[str, Decimal], recover: Recover) -> Num:
    """f(g(V)) for a simple variable V (``SQR(I)*0.5``): one closure, each function's
    recoverable error substituted where it happens, as the two closures would."""
    def of_function() -> Decimal:
        try:
            x = scalars[name]
        except KeyError:
            raise BasicError(40) from None
        try:
            x = g(x)
        except Recoverable as r:
            x = recover(r.code, r.value)
        try:
            return f(x)
        except Recoverable as r:
            return recover(r.code, r.value)
    return of_function


def square(arg: Operand, scalars: dict[str, Decimal], recover: Recover) -> Num:
    """A^2: the power's repeated products for a whole 2 are the one product A*A (A
    evaluated once)."""
    if arg[0] == "var":
        name = arg[1]

        def square_var() -> Decimal:
            try:
                x = scalars[name]
            except KeyError:
                raise BasicError(40) from None
            try:
                return mul(x, x)
            except Recoverable as r:
                return recover(r.code, r.value)
        return square_var
    value = reader(scalars, arg)

    def square_expr() -> Decimal:
        try:
            x = value()
            return mul(x, x)
        except Recoverable as r:
            return recover(r.code, r.value)
    return square_expr

"""The operator closures specialised by operand kind agree with the general form.

``operations.operation`` reads a simple variable in place and takes a constant as it is;
whatever the kinds of the two operands, the closure gives what ``f(left(), right())``
gives (``f(left(), -right())`` for a difference), notes the same recoverable error, and
reads an empty variable as ERROR 40, the left operand first.
"""
from __future__ import annotations

from decimal import Decimal

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hp9830.machine import operations
from hp9830.numbers import arithmetic
from hp9830.numbers.errors import BasicError, Recoverable
from hp9830.numbers.functions import exp, sqr, whole_power

KINDS = ("var", "const", "expr")
OPERATORS = [(arithmetic.add, False), (arithmetic.add, True), (arithmetic.mul, False),
             (arithmetic.div, False)]


def operand(kind: str, name: str, v: Decimal, scalars: dict) -> operations.Operand:
    if kind == "var":
        scalars[name] = v
        return ("var", name)
    if kind == "const":
        return ("const", v)
    return ("expr", lambda: v)


def general(f, negate: bool, a: Decimal, b: Decimal):
    """What the general closure gives and which error it notes."""
    noted = []
    try:
        result = f(a, -b if negate else b)
    except Recoverable as r:
        noted.append(r.code)
        result = r.value
    return result, noted


values = st.builds(lambda m, e, s: Decimal(m).scaleb(e) * s, st.integers(0, 10 ** 12 - 1),
                   st.integers(-110, 90), st.sampled_from([1, -1]))


@settings(max_examples=400, deadline=None)
@given(values, values, st.sampled_from(KINDS), st.sampled_from(KINDS), st.sampled_from(OPERATORS))
def test_every_operand_kind_agrees_with_the_general_form(a, b, lkind, rkind, op) -> None:
    f, negate = op
    scalars: dict = {}
    noted: list[int] = []

    def recover(code: int, value: Decimal) -> Decimal:
        noted.append(code)
        return value
    run = operations.operation(f, negate, operand(lkind, "A", a, scalars),
                               operand(rkind, "B", b, scalars), scalars, recover)
    want, want_noted = general(f, negate, a, b)
    got = run()
    assert (got, str(got), noted) == (want, str(want), want_noted)


@pytest.mark.parametrize("lkind,rkind", [(lk, rk) for lk in KINDS for rk in KINDS
                                         if "var" in (lk, rk)])
def test_an_empty_variable_is_error_40_left_first(lkind: str, rkind: str) -> None:
    """The empty variable is A on the left (the right is not evaluated), else B."""
    order = []

    def right() -> Decimal:
        order.append("right")
        return Decimal(1)
    scalars: dict = {}
    left = ("var", "A") if lkind == "var" else operand(lkind, "A", Decimal(2), scalars)
    r = {"var": ("var", "B"), "expr": ("expr", right), "const": ("const", Decimal(3))}[rkind]
    run = operations.operation(arithmetic.add, False, left, r, scalars, lambda c, v: v)
    with pytest.raises(BasicError) as err:
        run()
    assert err.value.code == 40
    assert order == []


@pytest.mark.parametrize("kind", KINDS)
def test_functions_of_every_operand_kind(kind: str) -> None:
    for f, x in ((sqr, Decimal(2)), (exp, Decimal(300)), (sqr, Decimal(-1))):
        scalars: dict = {}
        noted: list[int] = []
        run = operations.function(f, operand(kind, "X", x, scalars), scalars,
                                  lambda c, v: noted.append(c) or v)
        try:
            want, want_noted = f(x), []
        except Recoverable as r:
            want, want_noted = r.value, [r.code]
        except BasicError as e:
            with pytest.raises(BasicError) as err:
                run()
            assert err.value.code == e.code
            continue
        assert (run(), noted) == (want, want_noted)
    with pytest.raises(BasicError) as err:
        operations.function(sqr, ("var", "Y"), {}, lambda c, v: v)()
    assert err.value.code == 40


@settings(max_examples=400, deadline=None)
@given(values, st.sampled_from(["var", "expr"]))
def test_a_square_is_the_whole_power_two(a: Decimal, kind: str) -> None:
    """A^2 as one product gives what the power's repeated products give, errors included."""
    scalars: dict = {}
    noted: list[int] = []
    run = operations.square(operand(kind, "A", a, scalars), scalars,
                            lambda c, v: noted.append(c) or v)
    try:
        want, want_noted = whole_power(a, 2), []
    except Recoverable as r:
        want, want_noted = r.value, [r.code]
    got = run()
    assert (got, str(got), noted) == (want, str(want), want_noted)


def test_a_square_evaluates_its_operand_once() -> None:
    calls = []
    run = operations.square(("expr", lambda: calls.append(1) or Decimal(3)), {}, lambda c, v: v)
    assert run() == 9 and calls == [1]

"""The mainframe functions against the genuine firmware, value by value.

Every expected value below is a firmware output: the ``fn_*`` runs of the third oracle
corpus and the probes in ``tests/firmware/numbers/`` print each argument beside its
result with FLOAT 11 (all 12 digits).  The property tests check facts the machine's
algorithms guarantee.
"""
from __future__ import annotations

from decimal import Decimal
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import hp9830
from hp9830.numbers import functions as F
from hp9830.numbers.value import working_context
from hp9830.numbers.arithmetic import div

TESTS = Path(__file__).parent
GOLDEN = TESTS / "firmware" / "numbers"


def printout(name: str) -> str:
    """A firmware printout: the third corpus's ``fn_*`` runs, or a probe of ours."""
    folder = TESTS / "oracle3" if name.startswith("fn_") else GOLDEN
    return (folder / f"{name}.printer.txt").read_text(encoding="utf-8")


def pairs(name: str) -> list[tuple[Decimal, Decimal]]:
    """(argument, result) lines of a probe that prints ``A, F(A)``."""
    out = []
    for line in printout(name).splitlines():
        fields = line.split()
        if len(fields) == 2:
            out.append((Decimal(fields[0]), Decimal(fields[1])))
    return out


def triples(name: str) -> list[tuple[Decimal, Decimal, Decimal]]:
    """(A, B, A↑B) of a probe that prints ``A, B`` and then ``A↑B`` on the next line."""
    lines = [l.split() for l in printout(name).splitlines()]
    return [(Decimal(lines[i][0]), Decimal(lines[i][1]), Decimal(lines[i + 1][0]))
            for i in range(0, len(lines) - 1, 2) if len(lines[i]) == 2 and len(lines[i + 1]) == 1]


def value_of(f, *args) -> Decimal:
    try:
        return f(*args)
    except F.Recoverable as r:
        return r.value


CASES = {
    "sqr": (F.sqr, ["fn_sqr", "pr_sqr"]),
    "exp": (F.exp, ["fn_exp", "pr_exp"]),
    "log": (F.log, ["fn_log", "pr_log"]),
    "lgt": (F.lgt, ["pr_lgt"]),
}
ANGLES = {
    "sin": (F.sin, [("fn_sin_rad", "RAD"), ("fn_sin_deg", "DEG"), ("pr_sin_rad", "RAD"),
                    ("pr_sin_grad", "GRAD")]),
    "cos": (F.cos, [("fn_cos_rad", "RAD"), ("fn_cos_deg", "DEG"), ("pr_cos_rad", "RAD"),
                    ("pr_cos_grad", "GRAD")]),
    "tan": (F.tan, [("fn_tan_rad", "RAD"), ("fn_tan_deg", "DEG"), ("pr_tan_rad", "RAD"),
                    ("pr_tan_grad", "GRAD")]),
    "atn": (F.atn, [("fn_atn_rad", "RAD"), ("pr_atn_deg", "DEG"), ("pr_atn_grad", "GRAD")]),
}


@pytest.mark.parametrize("function,probe", [(k, p) for k, (_, ps) in CASES.items() for p in ps])
def test_function_values(function: str, probe: str) -> None:
    f = CASES[function][0]
    cases = pairs(probe)
    assert len(cases) > 20
    wrong = [(a, want, value_of(f, a)) for a, want in cases if value_of(f, a) != want]
    assert not wrong


@pytest.mark.parametrize("function,probe,unit",
                         [(k, p, u) for k, (_, ps) in ANGLES.items() for p, u in ps])
def test_angle_function_values(function: str, probe: str, unit: str) -> None:
    f = ANGLES[function][0]
    cases = pairs(probe)
    assert len(cases) > 20
    wrong = [(a, want, f(a, unit)) for a, want in cases if f(a, unit) != want]
    assert not wrong


def test_exact_quotients_that_lose_their_last_digit() -> None:
    """pr_div: a quotient exact at its 13th digit (the first one 0) drops that digit."""
    cases = triples("pr_div")
    assert len(cases) == 14
    assert [(a, b, div(a, b)) for a, b, _ in cases] == cases


@pytest.mark.parametrize("probe", ["fn_power", "pr_pow"])
def test_power_values(probe: str) -> None:
    cases = triples(probe)
    assert len(cases) > 20
    wrong = [(a, b, want, value_of(F.power, a, b)) for a, b, want in cases
             if value_of(F.power, a, b) != want]
    assert not wrong


@pytest.mark.parametrize("x,want", [
    ("2", "1.41421356237"), ("1.0003913919E-26", "1.00019567685E-13"),
    ("0.999999999999", "1"), ("9.99999999999E99", "1E50"), ("16", "4")])
def test_square_root_digits(x: str, want: str) -> None:
    assert F.sqr(Decimal(x)) == Decimal(want)


@pytest.mark.parametrize("f,x,want", [
    (F.exp, "1", "2.71828182848"), (F.exp, "0.69314718056", "1.99999999994"),
    (F.log, "10", "2.302585093"), (F.log, "2.71828182848", "1.00000000003"),
    (F.lgt, "1000", "3")])
def test_named_values(f, x: str, want: str) -> None:
    assert f(Decimal(x)) == Decimal(want)


def test_recoverable_errors() -> None:
    with pytest.raises(F.Recoverable) as big:
        F.exp(Decimal(231))
    assert (big.value.code, big.value.value) == (100, Decimal("9.99999999999E99"))
    with pytest.raises(F.Recoverable) as small:
        F.exp(Decimal(-231))
    assert (small.value.code, small.value.value) == (101, 0)
    with pytest.raises(F.Recoverable) as zero:
        F.log(Decimal(0))
    assert zero.value.code == 102


def test_errors_inside_the_functions() -> None:
    """Firmware probes ``numbers2``: the power with a negative
    whole exponent inverts the substitute of an out-of-range product (10↑-100 shows ERROR
    100, then ERROR 101, and is 0); TAN at a pole keeps its sign; ATN's reciprocal of a
    huge argument is not range-checked."""
    with pytest.raises(F.Recoverable) as both:
        F.power(Decimal(10), Decimal(-100))
    assert (both.value.earlier, both.value.code, both.value.value) == ((100,), 101, 0)
    assert F.tan(Decimal(-90), "DEG") == Decimal("-9.99999999999E99")
    assert F.tan(Decimal(270), "DEG") == Decimal("9.99999999999E99")
    assert F.atn(Decimal("9.99999999999E99"), "RAD") == Decimal("1.5707963268")
    assert F.atn(Decimal("-9.99999999999E99"), "GRAD") == Decimal("-100")


exponents = st.integers(min_value=-49, max_value=49)


@settings(max_examples=300, deadline=None)
@given(st.integers(min_value=10 ** 4, max_value=10 ** 5 - 1), exponents)
def test_sqr_of_short_exact_squares(m: int, e: int) -> None:
    """A root of five digits squares to at most ten: five times the radicand loses no
    digit in the remainder register, so SQR gives the root back exactly.  (With six
    digits it may not: SQR(1.0000200001) is 1.00001000004 on the machine.)"""
    root = Decimal(m).scaleb(e - 4)
    assert F.sqr(root * root) == root


@settings(max_examples=300, deadline=None)
@given(st.integers(min_value=10 ** 5, max_value=10 ** 6 - 2), exponents)
def test_sqr_monotone_on_exact_squares(m: int, e: int) -> None:
    a = Decimal(m).scaleb(e - 5)
    b = Decimal(m + 1).scaleb(e - 5)
    assert F.sqr(a * a) < F.sqr(b * b)


twelve_digits = st.builds(lambda m, e: Decimal(m).scaleb(e - 11),
                          st.integers(min_value=10 ** 11, max_value=10 ** 12 - 1),
                          st.integers(min_value=-99, max_value=99))


@settings(max_examples=300, deadline=None)
@given(twelve_digits)
def test_sqr_within_six_units_of_the_true_root(x: Decimal) -> None:
    """The last two root digits are found with a truncated subtrahend: the root may be off
    by a few units of its 12th digit (up to about 5.4 just above a power of ten)."""
    got = F.sqr(x)
    true = x.sqrt(context=__import__("decimal").Context(prec=30))
    assert abs(got - true) <= Decimal(6).scaleb(got.adjusted() - 11)


@settings(max_examples=200, deadline=None)
@given(twelve_digits)
def test_log_of_a_power_of_ten_step(x: Decimal) -> None:
    """LOG(x*10) - LOG(x) is the machine's LN10 up to the rounding of the two differences
    (e+1)*LN10 - sum, each to its larger operand's last digit."""
    if abs(x.adjusted()) > 90:
        return
    big, small = F.log(x.scaleb(1)), F.log(x)
    frames = [big, small, (x.adjusted() + 2) * Decimal("2.302585093")]
    unit = Decimal(1).scaleb(max(v.adjusted() for v in frames if v) - 11)
    assert abs(big - small - Decimal("2.302585093")) <= 2 * unit


@settings(max_examples=200, deadline=None)
@given(st.decimals(min_value=-200, max_value=200, places=8))
def test_exp_positive_and_monotone(x: Decimal) -> None:
    y = F.exp(x)
    assert y > 0
    assert F.exp(x + 1) > y


@settings(max_examples=200, deadline=None)
@given(st.decimals(min_value=-1000, max_value=1000, places=6), st.sampled_from(["RAD", "DEG", "GRAD"]))
def test_sine_and_cosine_within_one(x: Decimal, unit: str) -> None:
    assert -1 <= F.sin(x, unit) <= 1
    assert -1 <= F.cos(x, unit) <= 1


@settings(max_examples=200, deadline=None)
@given(st.decimals(min_value=-10 ** 6, max_value=10 ** 6, places=4))
def test_arctangent_odd_and_bounded(x: Decimal) -> None:
    a = F.atn(x, "RAD")
    assert F.atn(-x, "RAD") == -a
    assert abs(a) <= Decimal("1.5707963268")


# -- remembered values ---------------------------------------------------------------------
@pytest.mark.parametrize("name, args", [
    ("lgt", ("123.456",)), ("log", ("0.000314",)), ("exp", ("-2.5",)),
    ("sin", ("1.5", "DEG")), ("cos", ("400", "GRAD")), ("tan", ("0.7", "RAD")),
    ("atn", ("-12.5", "DEG"))])
def test_a_remembered_value_is_the_one_computed_afresh(name, args):
    from hp9830.numbers import functions
    f = getattr(functions, name)
    values = [Decimal(a) if isinstance(a, str) and a[0] in "-0123456789" else a for a in args]
    with working_context():
        first = f(*values)
        again = f(*values)
        fresh = f.__wrapped__(*values)
    assert first == again == fresh


def test_the_powers_of_the_last_base_are_the_ones_computed_afresh():
    from hp9830.numbers import functions, logarithms
    with working_context():
        a, b = Decimal("1.00000000001"), Decimal("-3.7")
        for n in (37, 3, 37, 5):
            for base in (a, b, a):
                assert functions.whole_power(base, n) == logarithms.whole_power(base, n)
        # an equal value in another object is computed again, and gives the same
        assert functions.whole_power(Decimal("1.000000000010"), 37) == functions.whole_power(a, 37)
        for _ in range(2):          # an overflow is raised each time, with its sign
            with pytest.raises(F.Recoverable) as err:
                functions.whole_power(Decimal("-70.6545906430"), 241)
            assert err.value.code == 100 and err.value.value < 0


def test_an_error_is_raised_again_each_time():
    from hp9830.numbers import functions
    from hp9830.numbers.errors import BasicError, Recoverable
    with working_context():
        for _ in range(2):
            with pytest.raises(Recoverable):
                functions.log(Decimal(0))
            with pytest.raises(BasicError):
                functions.lgt(Decimal(-1))
            with pytest.raises(Recoverable):
                functions.exp(Decimal(1000.5))
    # and through the machine: a program that stopped at LOG(0) stops there again
    for _ in range(2):
        assert hp9830.run("10 X=LOG(0)\n20 END\n").error == "ERROR 102 IN LINE 10"

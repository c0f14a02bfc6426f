"""The compiled short ways of common forms give what the general rules give.

IF's AND, OR and NOT are Python truth values (both operands evaluated, the left first);
a relation against zero tests the left operand's sign; an array element is read with its
array found in place and the cell rule written out (A[k] and A[k,J] with the constant k
converted once); SIN, COS, TAN and ATN are called in the angle mode of the moment;
``X=X op ...`` stores in one closure; a product by a constant knows its factor's
exponent; a product with a zero factor is the machine's zero.  Each case is checked
against the same value computed through the general form (an expression the short way
does not take) or the arithmetic unit.
"""
from __future__ import annotations

from decimal import Decimal

import pytest

import hp9830
from hp9830.numbers import arithmetic
from hp9830.numbers.value import working_context


def run(source: str):
    return hp9830.run(source)


def printed(source: str) -> list[str]:
    result = run(source)
    assert result.error is None, result.error
    return result.printer.split()


@pytest.mark.parametrize("condition", [
    "A>0 AND B<0", "A>0 OR B<0", "NOT A>0", "(A>0) AND (B<0)", "A AND B", "A OR B",
    "NOT (A=B) AND A", "(A<B) OR (NOT B)", "A=0 OR B=0 AND A#B"])
@pytest.mark.parametrize("a, b", [(1, -1), (0, 2), (-3, 0), (0, 0)])
def test_a_condition_tests_as_its_value_does(condition: str, a: int, b: int) -> None:
    # the same expression as a number (X=...) and as a test (IF ...)
    source = (f"10 A={a}\n20 B={b}\n30 X=({condition})\n40 Y=0\n"
              f"50 IF {condition} THEN 70\n60 GOTO 80\n70 Y=1\n80 PRINT X;Y\n90 END\n")
    x, y = printed(source)
    assert x == y


def test_both_operands_of_and_are_evaluated() -> None:
    # the right operand's error shows although the left one is already false
    result = run("10 A=0\n20 IF A>0 AND Q>0 THEN 40\n30 PRINT 1\n40 END\n")
    assert result.error == "ERROR 40 IN LINE 20"


@pytest.mark.parametrize("read, expected", [
    ("A[2,3]", "23"), ("A[3,1]", "31"), ("B[2]", "2"), ("A[J,K]", "23"), ("A[K-1,K]", "23"),
    ("B[J+0.4]", "2"), ("B[J+0.5]", "3")])
def test_array_elements_read_as_the_cell_rule_says(read: str, expected: str) -> None:
    source = ("10 DIM A[3,3],B[5]\n20 FOR I=1 TO 3\n30 FOR L=1 TO 3\n40 A[I,L]=I*10+L\n"
              "50 NEXT L\n60 NEXT I\n70 FOR I=1 TO 5\n80 B[I]=I\n90 NEXT I\n"
              f"100 J=2\n110 K=3\n120 PRINT {read}\n130 END\n")
    assert printed(source) == [expected]


@pytest.mark.parametrize("read, error", [
    ("A[4,1]", 42), ("A[1,0]", 42), ("B[6]", 42), ("B[0]", 42), ("C[2]", 40), ("D[1,2]", 40),
    ("A[4,J]", 42), ("A[0,J]", 42), ("A[1,Q]", 40), ("D[1,J]", 40), ("C[Q]", 40), ("E[1,J]", 40),
    ("E[1]", 40), ("B[-1]", 42), ("A[3.5,J]", 42), ("B[5.5]", 42)])
def test_array_element_errors(read: str, error: int) -> None:
    source = ("10 DIM A[3,3],B[5],C[4],D[2,2]\n20 MAT A=ZER\n30 MAT B=ZER\n"
              f"40 C[1]=1\n50 D[1,1]=1\n55 J=2\n60 PRINT {read}\n70 END\n")
    assert run(source).error == f"ERROR {error} IN LINE 60"


def test_a_redimensioned_array_reads_its_working_cells() -> None:
    source = ("10 DIM A[3,3],B[6]\n20 MAT A=ZER[2,2]\n30 A[2,1]=5\n40 PRINT A[2,1];A[1,2]\n"
              "50 MAT B=CON[4]\n60 PRINT B[4]\n70 PRINT A[3,1]\n80 END\n")
    result = run(source)
    assert result.printer.split() == ["5", "0", "1"]
    k_j = source.replace("40 PRINT A[2,1];A[1,2]", "35 J=1\n40 PRINT A[2,J];A[1,J+1]")
    assert run(k_j).printer.split() == ["5", "0", "1"]
    assert result.error == "ERROR 42 IN LINE 70"
    assert run(source.replace("70 PRINT A[3,1]", "70 PRINT B[5]")).error == "ERROR 42 IN LINE 70"


@pytest.mark.parametrize("a, b", [("0", "3"), ("3", "0"), ("0", "0"), ("-2.5", "0"),
                                  ("7.12345678901", "0.5"), ("9.99999999999E99", "0.5"),
                                  ("1.5E-98", "0.5"), ("4", "2.5")])
def test_products_by_a_constant_and_with_zero(a: str, b: str) -> None:
    with working_context():
        expected = arithmetic.mul(Decimal(a), Decimal(b))
    source = f"10 FLOAT 11\n20 X={a}\n30 Y=X*{b}\n40 Z=X*({b})\n50 PRINT Y;Z\n60 END\n"
    y, z = printed(source)
    assert y == z
    assert Decimal(y) == expected


def test_an_accumulation_keeps_the_general_assignments_errors() -> None:
    result = run("10 X=X+1\n20 END\n")
    assert result.error == "ERROR 40 IN LINE 10"
    assert printed("10 X=5\n20 X=X-2\n30 X=X*X\n40 X=X/3\n50 PRINT X\n60 END\n") == ["3"]


@pytest.mark.parametrize("expression, variable", [
    ("SQR(V)*0.5", "2"), ("ABS(V)*3", "-2.5"), ("SQR(ABS(V))", "-16"), ("INT(V)*0", "7.5"),
    ("SQR(V)*1E99", "1E10"), ("SQR(V)*1E-99", "1E-10")])
def test_a_function_of_a_function_of_a_variable(expression: str, variable: str) -> None:
    """f(g(V)) in one closure against the same through a parenthesised operand (the
    general way), recoverable errors included."""
    fused = run(f"10 FLOAT 11\n20 V={variable}\n30 X={expression}\n40 PRINT X\n50 END\n")
    general = run(f"10 FLOAT 11\n20 V={variable}\n30 X={expression.replace('V', '(V+0)')}\n"
                  "40 PRINT X\n50 END\n")
    assert (fused.printer, fused.display, fused.error) == (general.printer, general.display, general.error)


def test_a_function_of_a_function_of_an_unset_variable_is_error_40() -> None:
    assert run("10 X=SQR(Q)*0.5\n20 END\n").error == "ERROR 40 IN LINE 10"
    assert run("10 Q=-4\n20 X=SQR(Q)*0.5\n30 END\n").error == "ERROR 52 IN LINE 20"


@pytest.mark.parametrize("x", ["0", "-0", "1E-99", "-1E-99", "9.99999999999E99", "-2.5", "3"])
@pytest.mark.parametrize("relation", ["=", "#", "<", ">", "<=", ">="])
def test_a_relation_against_zero_is_the_general_comparison(x: str, relation: str) -> None:
    # X>0 takes the short way, X>Z with Z=0 the firmware's difference
    source = (f"10 X={x}\n20 Z=0\n30 A=0\n40 B=0\n50 IF X{relation}0 THEN 70\n60 GOTO 80\n"
              f"70 A=1\n80 IF X{relation}Z THEN 100\n90 GOTO 110\n100 B=1\n110 PRINT A;B\n"
              "120 END\n")
    a, b = printed(source)
    assert a == b


@pytest.mark.parametrize("unit", ["RAD", "DEG", "GRAD"])
def test_the_angle_functions_follow_the_mode_of_the_moment(unit: str) -> None:
    # one compiled SIN(X) in a loop that changes the mode between its calls
    source = (f"10 X=0.5\n20 FOR I=1 TO 2\n30 PRINT SIN(X);COS(X);TAN(X);ATN(X)\n"
              f"40 {unit}\n50 NEXT I\n60 END\n")
    first, second = run(source).printer.splitlines()
    plain = run(f"10 {unit}\n20 X=0.5\n30 PRINT SIN(X);COS(X);TAN(X);ATN(X)\n40 END\n")
    assert second == plain.printer.splitlines()[0]
    radians = run("10 X=0.5\n20 PRINT SIN(X);COS(X);TAN(X);ATN(X)\n30 END\n")
    assert first == radians.printer.splitlines()[0]
    assert unit == "RAD" or first != second

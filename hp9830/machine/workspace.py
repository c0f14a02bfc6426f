"""The free words a statement needs while it evaluates its expression.

The 9830A evaluates an expression on a stack that grows into the free words; a statement
that finds too few is ERROR 2 in its line (a runaway GOSUB stops there).  What is pending
while the deepest operand is read decides the need.  Fitted to the firmware probes
``tests/firmware/memory/runaway/rw1`` and ``ws1`` (each loop's depth, with 13 arrays of 256
elements taking most of the memory), counted from ``N=N+1``'s 26 words
(``memory.STATEMENT_WORKSPACE_WORDS``, the assignment and ``N +`` pending):

* an operand and the operator after it (``N+``, ``2*``): 3 words -- ``X=N*N+N*N`` 29;
* a parenthesis: 1 more -- ``X=(N+1)*2`` 27, ``X=1+(2+(3+N))`` 34;
* a function whose argument is being evaluated (``SIN(``): 4 -- ``X=SIN(N)`` 27,
  ``X=SIN(N)+SQR(N)*2`` 30;
* the assignment (``X=``): 3; IF none -- ``IF 1+(2+(3+N))<0 THEN ...`` 31;
* a DEF FN call while its body runs: 14 -- ``N=FNA(N)`` with ``FNA(X)=X+1`` 40,
  ``X=FNB(N)`` with ``FNB(Y)=Y`` 37, ``X=1+FNA(N)`` 43, ``X=FNC(N)`` with
  ``FNC(Z)=1+(2+(3+Z))`` 48; while its argument is evaluated: 6 -- ``X=FNA(FNA(N))`` 46.

* array subscripts: 3 -- ``X=A[N-N+1]`` 28;
* constants waiting for their operator beyond three: 8 words for each two --
  ``X=1+(2+(3+(4+N)))`` 46 and ``X=1+(2+(3+(4+(5+N))))`` 50, where ``X=N+(N+(N+(N+N)))``
  needs the 38 of the count (firmware probe ``ws2``).

Only assignments and IF are counted;
the other statements keep the 26 words of any statement that evaluates an expression.
"""
from __future__ import annotations

from typing import Callable, Optional

from ..language import ast
from .memory import STATEMENT_WORKSPACE_WORDS

OPERAND_AND_OPERATOR = 3
#: an array's subscripts being evaluated (``X=A[N-N+1]`` 28)
SUBSCRIPT = 3
#: constants pending beyond the first three take 8 words for each two
#: (``X=1+(2+(3+(4+N)))`` 46, ``X=1+(2+(3+(4+(5+N))))`` 50, where ``N+(N+(N+(N+N)))``
#: is 38 as counted)
CONSTANT_SLOTS = 3
CONSTANT_BLOCK = 2
CONSTANT_BLOCK_WORDS = 8
PARENTHESIS = 1
FUNCTION = 3
ASSIGNMENT = 3
FN_ARGUMENT = 5
FN_BODY = 14
#: what ``N=N+1`` has pending at its deepest operand (its need is the 26 words)
REFERENCE = ASSIGNMENT + OPERAND_AND_OPERATOR
#: a DEF FN calling DEF FNs is counted to this depth (a recursive one is ERROR 2 anyway)
FN_DEPTH = 8

Definitions = Callable[[str], Optional[ast.Def]]


def _peak(node, pending: int, defs: Definitions, depth: int, constants: int = 0) -> int:
    """The most words pending while ``node`` is evaluated, ``pending`` outside it
    (``constants`` of them constants waiting for their operator)."""
    if isinstance(node, ast.Paren):
        return _peak(node.inner, pending + PARENTHESIS, defs, depth, constants)
    if isinstance(node, ast.Binary):
        waiting = constants + isinstance(node.left, ast.Num)
        return max(_peak(node.left, pending, defs, depth, constants),
                   _peak(node.right, pending + OPERAND_AND_OPERATOR, defs, depth, waiting))
    if isinstance(node, ast.Unary):
        return _peak(node.operand, pending + 1, defs, depth, constants)
    if isinstance(node, (ast.Call, ast.FcCall)):
        return _peak(node.arg, pending + FUNCTION, defs, depth, constants)
    if isinstance(node, ast.Call2):
        return max(_peak(node.left, pending + FUNCTION, defs, depth, constants),
                   _peak(node.right, pending + FUNCTION + OPERAND_AND_OPERATOR, defs, depth, constants))
    if isinstance(node, ast.Element):
        peak = pending
        for k, sub in enumerate(node.subscripts):
            peak = max(peak, _peak(sub, pending + SUBSCRIPT + k * OPERAND_AND_OPERATOR, defs, depth,
                                   constants))
        return peak
    if isinstance(node, ast.FnCall):
        peak = _peak(node.arg, pending + FN_ARGUMENT, defs, depth, constants)
        definition = defs(node.letter)
        if definition is not None and definition.body is not None and depth < FN_DEPTH:
            peak = max(peak, _peak(definition.body, pending + FN_BODY, defs, depth + 1, constants))
        return max(peak, pending + FN_BODY)
    # an operand: a constant, a variable, a string ...
    extra = max(0, constants - CONSTANT_SLOTS)
    return pending + CONSTANT_BLOCK_WORDS * -(-extra // CONSTANT_BLOCK)


def statement_need(statement, defs: Definitions) -> int | None:
    """The free words ``statement`` needs (None: not counted here, see the docstring)."""
    if isinstance(statement, ast.Let) and not ast.is_text(statement.value):
        peak = _peak(statement.value, ASSIGNMENT * len(statement.targets), defs, 0)
    elif isinstance(statement, ast.If) and not isinstance(statement.condition, ast.StrRelation):
        peak = _peak(statement.condition, 0, defs, 0)
    else:
        return None
    return STATEMENT_WORKSPACE_WORDS - REFERENCE + peak

"""FOR and NEXT compiled to closures (mixed into ``Compiler``).

A FOR sets its variable, finds its limit and step, ends the loop at once when the start
is already past the limit, and pushes a frame (replacing the variable's own frame only:
loops begun inside it stay).  NEXT adds the step with the firmware's sum and compares
with its comparison; a loop of whole numbers below 1E11 that the body leaves alone is
stepped the short way, in Python integers, which give the same values and order.
"""
from __future__ import annotations

from decimal import Decimal
from typing import Callable, Optional

from ..language import ast
from ..numbers.arithmetic import add, compare
from ..numbers.errors import Recoverable
from .errors import BasicError
from .memory import FOR_WORKSPACE_WORDS

Op = Callable[[], Optional[int]]

#: below this magnitude integers are exact in 12 digits, and so is their difference
SMALL_INTEGER = Decimal("1E11")
SMALL_INTEGER_N = 10 ** 11
#: a step before any loop ran (never used: ``seen`` is None then)
ZERO_STEP = Decimal(0)


class LoopStatements:
    """``_for``, ``_next`` and the FOR/NEXT pairing; ``self.m`` (the machine), ``self.x``
    (the expression compiler) and ``self.lines`` come from ``Compiler``."""

    def matching_next(self, index: int, var: str) -> Optional[int]:
        for k in range(index + 1, len(self.lines)):
            s = self.lines[k].statement
            if isinstance(s, ast.Next) and s.var == var:
                return k
        return None

    def _for(self, index, st: ast.For) -> Op:
        m = self.m
        scalars, name = m.scalars, st.var
        start, limit = self.x.number(st.start), self.x.number(st.limit)
        step = self.x.number(st.step) if st.step is not None else (lambda: Decimal(1))
        after = self.matching_next(index, name)
        body = index + 1
        frames = m.for_stack

        def for_loop() -> Optional[int]:
            if after is None:               # the variable is made first: its six words
                if name not in scalars:     # stay taken after the error (firmware probe
                    m.unset_scalars.add(name)   # memory/for_no_next)
                raise BasicError(48)
            scalars[name] = start()
            lim, stp = limit(), step()
            for k in range(len(frames) - 1, -1, -1):
                if frames[k][0] == name:    # only the variable's own frame goes; loops
                    del frames[k]           # begun inside it stay (probe control/nesting)
                    break
            if compare(scalars[name], lim) * (1 if stp >= 0 else -1) > 0:
                return after + 1
            start_value = scalars[name]
            counted = all(v == v.to_integral_value() and -SMALL_INTEGER < v < SMALL_INTEGER
                          for v in (start_value, lim, stp))
            if counted:
                frames.append((name, lim, stp, body, True, int(lim), int(stp), stp >= 0))
            else:
                frames.append((name, lim, stp, body, False, None, None, None))
            if m.free_words() < FOR_WORKSPACE_WORDS:
                frames.pop()
                raise BasicError(2)
            return None
        return for_loop

    def _next(self, index, st: ast.Next) -> Op:
        m = self.m
        scalars, name = m.scalars, st.var
        frames = m.for_stack
        unit = m.arith
        # the counted loop this NEXT stepped last: its frame, the value it stored and that
        # value as a Python integer, and the frame's fields (``seen`` is None when the
        # last step was not counted)
        seen: tuple | None = None
        last: Decimal | None = None
        last_n = stp_n = lim_n = 0
        stp = ZERO_STEP
        up = True
        body = 0

        def next_loop() -> Optional[int]:
            nonlocal last, last_n
            try:
                if frames[-1] is seen and scalars[name] is last:
                    # the same integer loop, its variable left alone by the body: below
                    # 1E11 the firmware's sum and comparison are exact, so Decimal's sum
                    # and the integers' order agree (|limit| < 1E11: a value that goes on
                    # is in that range)
                    n = last_n + stp_n
                    if n <= lim_n if up else n >= lim_n:
                        scalars[name] = last = last + stp
                        last_n = n
                        return body
            except IndexError:
                raise BasicError(48) from None
            return general(next_frame())

        def next_frame() -> tuple:
            """The frame of this NEXT's variable, the loops begun inside it dropped."""
            if frames[-1][0] == name:                   # the innermost loop: no search
                return frames[-1]
            for k in range(len(frames) - 1, -1, -1):
                if frames[k][0] == name:
                    del frames[k + 1:]
                    return frames[k]
            raise BasicError(48)

        def general(frame: tuple) -> Optional[int]:
            """One step the general way: the firmware's sum and comparison."""
            nonlocal seen, last, last_n, stp_n, lim_n, stp, up, body
            _, lim, step, target, counted, limit_n, step_n, upward = frame
            current = scalars[name]
            try:
                value = add(current, step)
            except Recoverable as r:
                value = unit.recover(r.code, r.value)
            passed = compare(value, lim) * (1 if step >= 0 else -1) > 0
            scalars[name] = value
            seen = None
            if counted:
                n = int(value)
                if n == value and -SMALL_INTEGER_N < n < SMALL_INTEGER_N:
                    seen, last, last_n = frame, value, n
                    stp, stp_n, lim_n, up, body = step, step_n, limit_n, upward, target
            if passed:
                frames.pop()
                seen = None
                return None
            return target
        return next_loop


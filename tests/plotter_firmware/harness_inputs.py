"""Turn a keyboard script of this project into the firmware harness's ``.inputs`` form.

The harness knows three actions: a value (typed, then EXECUTE), ``@CONT`` (CONT, EXECUTE)
and ``@TYPE text`` (the keys of text, then EXECUTE); it presses each character of a line
as the 9830A key with that code.  The project's scripts also have ``@KEY`` (single keys),
``@CHARS`` (keys without EXECUTE, for LETTER mode) and ``@PAPER`` (a new sheet, which is
no keyboard action).  Keys pressed without EXECUTE are carried into the next action: the
next value becomes ``@TYPE keys+value``, the next ``@CONT`` becomes ``@TYPE keys+CONT``.

    python tests/plotter_firmware/harness_inputs.py programs/answers/BODE.txt > BODE.inputs
"""
from __future__ import annotations

import sys
from pathlib import Path

# 9830A key codes (octal, as the keyboard encoder sends them)
KEY_CODES = {"EXECUTE": 0o13, "CONT": 0o14, "STEP": 0o15, "RUN": 0o17, "DOWN": 0o24,
             "UP": 0o25, "LEFT": 0o26, "RIGHT": 0o27, "SPACE": 0o40, "STOP": 0o177}


def convert(lines: list[str]) -> list[str]:
    out: list[str] = []
    pending = ""
    for raw in lines:
        text = raw.rstrip("\r\n")
        while text.startswith("@NOW"):
            text = text[4:].lstrip(" ")
        word, _, rest = text[1:].partition(" ") if text.startswith("@") else ("", "", text)
        word = word.upper()
        if word == "PAPER":
            continue
        if word == "KEY":
            pending += "".join(chr(KEY_CODES[k.upper()]) for k in rest.split())
        elif word == "CHARS":
            pending += rest
        elif word == "CONT":
            out.append(f"@TYPE {pending}{chr(KEY_CODES['CONT'])}" if pending else "@CONT")
            pending = ""
        elif word == "TYPE" or not word:
            out.append(f"@TYPE {pending}{rest}" if pending or word else rest)
            pending = ""
        else:
            raise SystemExit(f"unknown action {text!r}")
    if pending:
        raise SystemExit("keys left over at the end of the script (they need an EXECUTE)")
    return out


if __name__ == "__main__":
    sys.stdout.write("".join(line + "\n" for line in convert(Path(sys.argv[1]).read_text().splitlines())))

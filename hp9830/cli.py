"""The ``hp9830`` command: one sub-command per job, each with its own ``--help``.

Exit codes shared by every command: 0 done; 1 the work ran but found errors (a BASIC
error, a refused line, a run limit, an archived run not behaving as documented);
2 usage, input-file or keyboard-script problems; 3 an internal error of the emulator
(a message, never a traceback); 130 stopped by Ctrl-C; 141 the output pipe was closed
early (| head), quietly.
"""
from __future__ import annotations

import importlib
import os
import sys

#: sub-command -> module whose ``main(argv) -> int`` runs it
SUBCOMMANDS: dict[str, str] = {
    "console": "hp9830.console.cli",
    "run": "hp9830.runner",
    "list": "hp9830.runner",
    "basmat": "hp9830.ports.basmat",
    "rtresp": "hp9830.ports.rtresp",
    "csmp": "hp9830.csmp.cli",
    "compare": "hp9830.devices.compare",
    "archive": "hp9830.archive",
    "tape": "hp9830.tapes",
}

#: sub-command -> its one line in ``hp9830 --help``
SUMMARIES: dict[str, str] = {
    "console": "sit at a live 9830A in the terminal (plain `hp9830` on a terminal opens it)",
    "run": "type a program in, RUN it, answer it from a keyboard script; outputs to runs/NAME/",
    "list": "print a program as the machine's LIST does",
    "basmat": "BASMAT: det, inverse, eigenvalues, Φ(t) of a matrix (thesis Figures 6-4, 8-8)",
    "rtresp": "RTRESP: a time response by partial fractions (thesis Figures 6-5, 6-15)",
    "csmp": "the CSMP III run of the orbiter's pitch loop (thesis Chapter VIII)",
    "compare": "overlay a scanned thesis figure on an emulator plot sheet",
    "archive": "regenerate every archived run into outputs/ and outputs/README.md",
    "tape": "cassette images: list, extract, add a program, make a blank one",
}

#: modules whose main() takes the sub-command's name as its first argument
_NAMED = {"hp9830.runner"}
EXIT_INTERNAL = 3
EXIT_INTERRUPTED = 130
EXIT_BROKEN_PIPE = 141


def summary(name: str) -> str:
    """The --help line of a sub-command (its module docstring's first line if none is set)."""
    if name in SUMMARIES:
        return SUMMARIES[name]
    doc = (importlib.import_module(SUBCOMMANDS[name]).__doc__ or "").strip()
    return doc.splitlines()[0] if doc else ""


def usage() -> str:
    lines = ["usage: hp9830 COMMAND [ARGS]   ('hp9830 COMMAND --help' for its options)", "",
             "commands:"]
    width = max(map(len, SUBCOMMANDS))
    lines += [f"  {name.ljust(width)}  {summary(name)}" for name in SUBCOMMANDS]
    lines += ["", __doc__.split("\n\n", 1)[1].strip()]
    return "\n".join(lines)


def _quiet_broken_pipe() -> int:
    """The reader went away (``| head``): no traceback, and none at interpreter exit."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    return EXIT_BROKEN_PIPE


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv and sys.stdin.isatty() and sys.stdout.isatty():
        argv = ["console"]
    if not argv or argv[0] in ("-h", "--help"):
        print(usage())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in SUBCOMMANDS:
        print(f"hp9830: unknown command {name!r}; try 'hp9830 --help'", file=sys.stderr)
        return 2
    try:
        module = importlib.import_module(SUBCOMMANDS[name])
        code = module.main([name, *rest] if SUBCOMMANDS[name] in _NAMED else rest)
        sys.stdout.flush()
        return code
    except BrokenPipeError:
        return _quiet_broken_pipe()
    except KeyboardInterrupt:
        print(f"hp9830 {name}: stopped by Ctrl-C", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as err:                # a defect, never the user's fault
        if os.environ.get("HP9830_TRACEBACK"):
            raise
        print(f"hp9830 {name}: internal error ({type(err).__name__}: {err}); please report it "
              "with the input (HP9830_TRACEBACK=1 shows where)", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())

"""The ``hp9830`` command.

Sub-commands::

    hp9830 [console [PROG.bas] [--tape FILE]]   a live 9830A in the terminal (the default)
    hp9830 run PROG.bas [--inputs FILE] [--outdir DIR] [--auto-cont] [--max-steps N] [--timeout S]
    hp9830 list PROG.bas
    hp9830 basmat FILE [--json] [--data]
    hp9830 rtresp FILE [--json]
    hp9830 csmp DECK [options]
    hp9830 compare RUN_DIR --scan FIGURE.png [--corners X0,Y0,X1,Y1]
    hp9830 archive
    hp9830 tape list|extract|add|new TAPE ...

Each sub-command has its own ``--help``.
"""
from __future__ import annotations

import importlib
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


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv and sys.stdin.isatty() and sys.stdout.isatty():
        argv = ["console"]
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in SUBCOMMANDS:
        print(f"hp9830: unknown command {name!r}; try 'hp9830 --help'", file=sys.stderr)
        return 2
    module = importlib.import_module(SUBCOMMANDS[name])
    if SUBCOMMANDS[name] == "hp9830.runner":
        return module.main([name, *rest])
    return module.main(rest)


if __name__ == "__main__":
    sys.exit(main())

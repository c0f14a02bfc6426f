"""Command-line arguments read the way every ``hp9830`` command reads them."""
from __future__ import annotations

import argparse


def parse_arguments(parser: argparse.ArgumentParser, argv: list[str]) -> argparse.Namespace | int:
    """The parsed arguments, or the exit status when argparse ended the command itself:
    0 after --help, 2 for a usage error (argparse has printed the message)."""
    try:
        return parser.parse_args(argv)
    except SystemExit as exit_:
        return 0 if exit_.code == 0 else 2

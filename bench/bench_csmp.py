"""Time the orbiter's 180 s run (deck start, AFGEN extrapolate, deck TIMER) per method.

Prints the best of five wall-clock times (one for the slower methods) for model building
plus integration plus the sampled outputs, and the ratio to the 0.5 s target.

Run: ``python bench/bench_csmp.py [--deck FILE] [--methods M ...] [--repeat N]`` from any
folder (the deck defaults to the repository's ``programs/ORBITER.csmp``).
"""
from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

from hp9830.csmp import blocks
from hp9830.csmp.deck import read_deck
from hp9830.csmp.orbiter import orbiter_model
from hp9830.csmp.simulate import simulate

TARGET = 0.5
DECK = Path(__file__).resolve().parents[1] / "programs" / "ORBITER.csmp"
METHODS = ("LSODA", "BDF", "Radau", "RK4")


def best_of(n: int, method: str, deck) -> tuple[float, int]:
    best, nfev = float("inf"), 0
    for _ in range(n):
        start = time.perf_counter()
        model, _ = orbiter_model(deck, "deck", blocks.EXTRAPOLATE)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run = simulate(model, method)
        best = min(best, time.perf_counter() - start)
        nfev = run.nfev
    return best, nfev


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--deck", type=Path, default=DECK, help=f"CSMP deck ({DECK.name})")
    parser.add_argument("--methods", nargs="+", choices=METHODS, default=list(METHODS),
                        help="integration methods to time (all)")
    parser.add_argument("--repeat", type=int, default=None,
                        help="runs per method, the best counts (5 for LSODA, 1 for the others)")
    args = parser.parse_args(argv)
    deck = read_deck(str(args.deck))
    print(f"orbiter 180 s run, OUTDEL {deck.timer['OUTDEL']} s; target {TARGET} s")
    for method in args.methods:
        repeat = args.repeat or (5 if method == "LSODA" else 1)
        seconds, nfev = best_of(repeat, method, deck)
        print(f"{method:6s} {seconds:7.3f} s  {nfev:6d} evaluations  ratio to target "
              f"{seconds / TARGET:5.2f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # output piped into head and the like
        sys.exit(0)

"""Every table and plot of the orbiter study, written to one directory (outputs/orbiter)."""
from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from ..outfiles import write_atomic
from . import blocks, simulate as sim
from .analysis import features
from .deck import Deck
from .orbiter import (START_CONDITIONS, closed_loop_report, end_state_report, linear_report,
                      orbiter_model, sweep_table, trim)
from .report import plot_history, print_table, write_csv

COMPARED = ("THETA1", "ALPHA", "X8")
#: the parts of the report, each of which can be written by a process of its own
PARTS = ("runs", "methods", "linear", "sweep")


def _quiet_simulate(model, method, **kw) -> sim.Run:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        run = sim.simulate(model, method, **kw)
    run.notes += sorted({str(w.message) for w in caught})
    return run


def method_table(deck: Deck, rule: str = blocks.EXTRAPOLATE, start: str = "deck") -> str:
    """Each integrator against a tight Radau reference (rtol 1e-9): largest differences
    in θ, α and elevon over the common time span, and evaluations (no wall-clock times:
    the committed table must come out the same on every regeneration)."""
    rtol, atol = sim.RTOL, sim.ATOL
    try:
        sim.RTOL, sim.ATOL = 1e-9, 1e-11
        ref = _quiet_simulate(orbiter_model(deck, start, rule)[0], "Radau", outdel=0.1)
    finally:
        sim.RTOL, sim.ATOL = rtol, atol
    rows = ["| method | settings | n eval | max Δθ ° | max Δα ° | max Δδe ° | reached s |",
            "|---|---|---:|---:|---:|---:|---:|"]
    setups = [(m, {}) for m in sim.STIFF_METHODS] + [("RK4", {"delt": 0.01}), ("RK4", {"delt": 0.005})]
    for method, kw in setups:
        run = _quiet_simulate(orbiter_model(deck, start, rule)[0], method, outdel=0.1, **kw)
        n = min(len(run.time), len(ref.time))
        diffs = [math.degrees(float(np.max(np.abs(run[v][:n] - ref[v][:n])))) for v in COMPARED]
        setting = f"DELT {kw['delt']:g} s" if kw else f"rtol {sim.RTOL:g}, atol {sim.ATOL:g}"
        rows.append(f"| {method} | {setting} | {run.nfev} | "
                    + " | ".join(f"{d:.3g}" for d in diffs) + f" | {run.time[-1]:.0f} |")
    return (f"AFGEN {rule}, start {start}; reference: Radau rtol 1e-9 reached "
            f"{ref.time[-1]:.0f} s\n\n" + "\n".join(rows))


def features_table(runs: dict[str, sim.Run]) -> str:
    labels = list(runs)
    feats = {k: features(r).rows() for k, r in runs.items()}
    lines = ["| feature | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for i, (name, _) in enumerate(feats[labels[0]]):
        lines.append(f"| {name} | " + " | ".join(feats[k][i][1] for k in labels) + " |")
    return "\n".join(lines)


def write_report(deck: Deck, outdir: Path, deck_path: str, parts: tuple[str, ...] = PARTS) -> None:
    """The committed study: tables (.md, .txt), CSV and PNG plots in ``outdir``.

    ``parts`` chooses what to write: ``runs`` (table.txt, history.csv, features.md and the
    plots), ``methods`` (methods.md), ``linear`` (linear.md), ``sweep`` (sweep.md).
    """
    outdir.mkdir(parents=True, exist_ok=True)
    if "runs" in parts:
        _write_runs(deck, outdir, deck_path)
    if "methods" in parts:
        write_atomic(outdir / "methods.md",
                     "# Integration methods compared\n\n" + method_table(deck) + "\n\n"
                     + method_table(deck, blocks.CLAMP) + "\n")
    if "linear" in parts:
        _write_linear(deck, outdir)
    if "sweep" in parts:
        write_atomic(outdir / "sweep.md",
                     "# Sensitivity to the reconstruction's unknowns (one change at a time)\n\n"
                     "Deck start, LSODA; 'end' values are means over the last 20 s reached.\n\n"
                     + sweep_table(deck) + "\n")


def _write_runs(deck: Deck, outdir: Path, deck_path: str) -> None:
    prdel = deck.timer.get("PRDEL", 1.0)
    runs: dict[tuple[str, str], sim.Run] = {}
    for rule in blocks.OUT_OF_RANGE_RULES:
        for start in START_CONDITIONS:
            model, notes = orbiter_model(deck, start, rule)
            run = _quiet_simulate(model, "LSODA", outdel=0.05)
            run.notes += notes
            runs[rule, start] = run
    main = runs[blocks.EXTRAPOLATE, "deck"]
    write_atomic(outdir / "table.txt", print_table(main, deck.prints, prdel, deck.title)
                                      + "\n".join(main.notes[1:]) + "\n")
    write_csv(main, outdir / "history.csv", prdel)
    label = "LSODA, AFGEN extrapolate, deck start"
    plot_history({label: main}, outdir / "short_period.png", 10.0,
                 f"Orbiter, Mach 1.05: short period (cf. Figure 8-12) - {label}")
    plot_history({label: main}, outdir / "phugoid.png", 180.0,
                 f"Orbiter, Mach 1.05: phugoid (cf. Figure 8-13) - {label}")
    by_rule = {f"AFGEN {r}": runs[r, "deck"] for r in blocks.OUT_OF_RANGE_RULES}
    plot_history(by_rule, outdir / "afgen_rules.png", 180.0, "AFGEN out-of-range rule, deck start")
    by_start = {f"start {s}": runs[blocks.EXTRAPOLATE, s] for s in START_CONDITIONS}
    plot_history(by_start, outdir / "starts_short_period.png", 10.0,
                 "Start conditions, AFGEN extrapolate: first 10 s")
    plot_history(by_start, outdir / "starts_phugoid.png", 180.0,
                 "Start conditions, AFGEN extrapolate: 180 s")
    feats = features_table({f"{r} / {s}": run for (r, s), run in runs.items()})
    notes = "\n".join(f"- {r} / {s}: " + "; ".join(run.notes) for (r, s), run in runs.items())
    trims = []
    for rule in blocks.OUT_OF_RANGE_RULES:
        t = trim(deck, rule)
        trims.append(f"- AFGEN {rule}: X8(0) = {math.degrees(t.parameters['X8IC']):.4f}°, "
                     f"ALPHA0 = {math.degrees(t.parameters['ALPHA0']):.4f}°, "
                     f"X3(0) = {t.initial['X3']:.3g} rad/s, largest derivative left "
                     f"{t.residual:.3g} → {'trimmed' if t.success else 'no trim exists'}")
    write_atomic(outdir / "features.md", 
        f"# Orbiter run features ({deck_path}), LSODA rtol {sim.RTOL:g}\n\n{feats}\n\n"
        f"## Run notes\n\n{notes}\n\n## Trim (all derivatives zero at t=0)\n\n"
        + "\n".join(trims) + "\n")


def _write_linear(deck: Deck, outdir: Path) -> None:
    write_atomic(outdir / "linear.md", 
        "# Chapter VIII plant against the simulation's linearization\n\n"
        "At α = 10°, U = 1016.9 ft/s, all perturbations and the elevon zero; the"
        " simulation's matrices are the Jacobian of the deck's X1DOT..X4DOT.\n\n"
        + linear_report(deck) + "\n\n## The closed loop at the trimmed start\n\n"
        "Jacobian of all eight states at the numerically trimmed start (AFGEN extrapolate):"
        " the mode with the largest real part, for each GDQ.\n\n"
        + closed_loop_report(deck) + "\n\n## The deck run's end state\n\n"
        "Jacobian of all eight states at the end of the deck run (AFGEN extrapolate, LSODA);"
        " the elevon command is beyond its limiter there, so the loop is open.\n\n"
        + end_state_report(deck) + "\n")

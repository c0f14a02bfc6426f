"""``hp9830 compare``: lay a scanned figure over the emulator's plotter sheet.

    hp9830 compare RUN_DIR --scan FIGURE.png [--corners X0,Y0,X1,Y1] [--sheet N]
                   [--out DIR] [--no-refine]

The scan is registered to the sheet by the plot's two corners: the lower-left
and upper-right corners of the box around everything the pen drew (usually the
axes' ends).  ``--corners`` gives their pixel positions in the scan (X0,Y0 =
lower left, X1,Y1 = upper right); without it they are found as the box around
the scan's ink.  The fit is then refined (an affine map) by minimising the
distance from the emulator's strokes to the nearest ink of the scan.  Writes
``compare-overlay.png`` (emulator strokes in red over the grey scan) and
``compare-side.png`` (registered scan | emulator sheet), and prints the mean
stroke-to-ink distance.
"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image
from scipy import ndimage, optimize

from hp9830.devices import render
from hp9830.outfiles import png_file, write_atomic

FULL = render.FULL


@dataclass
class Registration:
    """Affine map plotter units -> scan pixels: [px, py] = A @ [x, y] + b."""

    matrix: np.ndarray
    offset: np.ndarray
    mean_px: float
    mean_units: float

    def to_scan(self, xy: np.ndarray) -> np.ndarray:
        return xy @ self.matrix.T + self.offset


def stroke_points(moves: list, step: float = 20.0) -> np.ndarray:
    """Points every ``step`` plotter units along the pen-down strokes on the paper."""
    segs, dots = render.segments(moves)
    pts = [np.array(dots, dtype=float).reshape(-1, 2)]
    for x0, y0, x1, y1 in segs:
        n = max(2, int(np.hypot(x1 - x0, y1 - y0) / step) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        pts.append(np.hstack([x0 + t * (x1 - x0), y0 + t * (y1 - y0)]))
    return np.vstack(pts)


def ink_mask(gray: np.ndarray) -> np.ndarray:
    """Dark pixels of a scan: Otsu's threshold over the grey-level histogram, so a clean
    plot with very little ink (under 1 % of the pixels) is still found."""
    hist = np.bincount(np.clip(gray, 0, 255).astype(np.uint8).ravel(), minlength=256).astype(float)
    if hist.sum() == 0 or np.count_nonzero(hist) < 2:
        return np.zeros_like(gray, dtype=bool)
    levels = np.arange(256, dtype=float)
    weight = np.cumsum(hist)
    mean = np.cumsum(hist * levels)
    total_weight, total_mean = weight[-1], mean[-1]
    background = total_weight - weight
    with np.errstate(divide="ignore", invalid="ignore"):
        between = (total_mean * weight - mean * total_weight) ** 2 / (weight * background)
    between[~np.isfinite(between)] = 0.0
    threshold = int(np.argmax(between))
    if levels[hist > 0][-1] - levels[hist > 0][0] <= 10:
        return np.zeros_like(gray, dtype=bool)
    return gray <= threshold


def ink_box(mask: np.ndarray) -> tuple[float, float, float, float]:
    """(left, top, right, bottom) of the ink, ignoring isolated specks."""
    clean = ndimage.binary_opening(mask, iterations=1) if mask.sum() > 1000 else mask
    ys, xs = np.nonzero(clean if clean.any() else mask)
    if xs.size == 0:
        raise ValueError("no ink found in the scan")
    return (float(np.percentile(xs, 0.1)), float(np.percentile(ys, 0.1)),
            float(np.percentile(xs, 99.9)), float(np.percentile(ys, 99.9)))


def initial_map(box: tuple[float, float, float, float],
                corners: tuple[float, float, float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Scale-and-shift map sending the strokes' box onto the scan's corner pixels."""
    bx0, by0, bx1, by1 = box
    x0, y0, x1, y1 = corners
    sx = (x1 - x0) / (bx1 - bx0 or 1.0)
    sy = (y1 - y0) / (by1 - by0 or 1.0)
    a = np.array([[sx, 0.0], [0.0, sy]])
    return a, np.array([x0 - sx * bx0, y0 - sy * by0])


def register(moves: list, gray: np.ndarray,
             corners: tuple[float, float, float, float] | None = None,
             refine: bool = True) -> Registration:
    """Register the sheet's strokes onto a grey scan (array, row 0 at the top)."""
    pts = stroke_points(moves)
    if len(pts) == 0:
        raise ValueError("the plot has no strokes on the paper")
    box = (pts[:, 0].min(), pts[:, 1].min(), pts[:, 0].max(), pts[:, 1].max())
    mask = ink_mask(gray)
    if corners is None:
        left, top, right, bottom = ink_box(mask)
        corners = (left, bottom, right, top)
    a, b = initial_map(box, corners)
    dist = ndimage.distance_transform_edt(~mask) if mask.any() else np.full(gray.shape, 1e3)
    sample = pts[:: max(1, len(pts) // 4000)]

    def cost(p: np.ndarray) -> float:
        m, o = p[:4].reshape(2, 2), p[4:]
        q = sample @ m.T + o
        d = ndimage.map_coordinates(dist, [q[:, 1], q[:, 0]], order=1, mode="constant",
                                    cval=float(max(gray.shape)))
        return float(np.mean(np.minimum(d, 50.0)))

    p0 = np.concatenate([a.ravel(), b])
    if refine and mask.any():
        scale = np.abs(p0) * 0.05 + 1e-9
        res = optimize.minimize(lambda z: cost(p0 + z * scale), np.zeros(6), method="Powell",
                                options={"xtol": 1e-4, "ftol": 1e-5, "maxfev": 6000})
        if res.fun < cost(p0):
            p0 = p0 + res.x * scale
    m, o = p0[:4].reshape(2, 2), p0[4:]
    mean_px = cost(p0)
    px_per_unit = float(np.sqrt(abs(np.linalg.det(m)))) or 1.0
    return Registration(m, o, mean_px, mean_px / px_per_unit)


def warp_scan(gray: np.ndarray, reg: Registration, width: int = render.WIDTH_PX,
              height: int = render.HEIGHT_PX) -> np.ndarray:
    """The scan resampled onto the emulator's sheet image."""
    jj, ii = np.meshgrid(np.arange(width), np.arange(height))
    ux = jj * FULL / (width - 1)
    uy = (height - 1 - ii) * FULL / (height - 1)
    q = reg.to_scan(np.stack([ux.ravel(), uy.ravel()], axis=1))
    out = ndimage.map_coordinates(gray.astype(float), [q[:, 1], q[:, 0]], order=1,
                                  mode="constant", cval=255.0)
    return out.reshape(height, width).clip(0, 255).astype(np.uint8)


def overlay_image(warped: np.ndarray, moves: list) -> Image.Image:
    """Grey scan with the emulator's strokes in red."""
    grey = (70 + warped.astype(float) * 0.72).astype(np.uint8)
    base = Image.fromarray(grey, "L").convert("RGB")
    strokes = render.draw_image(moves, ink=(220, 0, 0), background=None)
    base.paste(strokes, (0, 0), strokes)
    return base


def side_by_side(warped: np.ndarray, moves: list) -> Image.Image:
    """Registered scan on the left, emulator sheet on the right."""
    left = Image.fromarray(warped, "L").convert("RGB")
    right = render.draw_image(moves)
    both = Image.new("RGB", (left.width + right.width + 10, left.height), (160, 160, 160))
    both.paste(left, (0, 0))
    both.paste(right, (left.width + 10, 0))
    return both


def _parse_corners(text: str) -> tuple[float, float, float, float]:
    parts = [float(v) for v in text.split(",")]
    if len(parts) != 4 or parts[0] == parts[2] or parts[1] == parts[3]:
        raise ValueError
    return parts[0], parts[1], parts[2], parts[3]


def main(argv: list[str]) -> int:
    """Run ``hp9830 compare``; 0 on success, 2 on bad input."""
    ap = argparse.ArgumentParser(prog="hp9830 compare", description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--scan", type=Path, required=True)
    ap.add_argument("--corners", help="X0,Y0,X1,Y1: scan pixels of the plot's lower-left and upper-right corners")
    ap.add_argument("--sheet", type=int, default=1, help="sheet number (default 1)")
    ap.add_argument("--out", type=Path, help="output directory (default RUN_DIR)")
    ap.add_argument("--no-refine", action="store_true", help="use the corners only")
    try:
        args = ap.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0) and 2
    try:
        corners = _parse_corners(args.corners) if args.corners else None
    except ValueError:
        print("hp9830 compare: --corners needs X0,Y0,X1,Y1 (four numbers, two distinct corners)",
              file=sys.stderr)
        return 2
    try:
        doc = json.loads((args.run_dir / "plot.json").read_text())
        moves = doc["moves"]
        counts = doc.get("sheets") or [len(moves)]
        if not 1 <= args.sheet <= len(counts):
            raise ValueError(f"there is no sheet {args.sheet} (the run has {len(counts)})")
        start = sum(counts[: args.sheet - 1])
        moves = moves[start: start + counts[args.sheet - 1]]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        print(f"hp9830 compare: cannot read {args.run_dir / 'plot.json'}: {exc}", file=sys.stderr)
        return 2
    try:
        gray = np.asarray(Image.open(args.scan).convert("L"))
    except (OSError, ValueError) as exc:
        print(f"hp9830 compare: cannot read the scan {args.scan}: {exc}", file=sys.stderr)
        return 2
    try:
        reg = register(moves, gray, corners, refine=not args.no_refine)
    except ValueError as exc:
        print(f"hp9830 compare: {exc}", file=sys.stderr)
        return 2
    out = args.out or args.run_dir
    warped = warp_scan(gray, reg)
    try:
        write_atomic(out / "compare-overlay.png", png_file(overlay_image(warped, moves)))
        write_atomic(out / "compare-side.png", png_file(side_by_side(warped, moves)))
    except OSError as exc:
        print(f"hp9830 compare: cannot write to {out}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    print(f"registered: mean distance strokes-to-ink {reg.mean_px:.2f} scan px "
          f"({reg.mean_units:.1f} plotter units)")
    print(f"wrote {out / 'compare-overlay.png'} and {out / 'compare-side.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""Pen moves -> pictures of the 9862A sheet (PNG with pillow, SVG as text).

The sheet is 15 in × 10 in; plotter units 0..9999 on each axis are spread over
it (1500 × 1000 px by default, 100 px per inch, Y up).  Segments are clipped at
the paper edge, where the pen carriage stops.
"""
from __future__ import annotations

import zlib
from typing import Iterable, Sequence

from PIL import Image, ImageDraw

from hp9830.outfiles import png_file

FULL = 9999
WIDTH_PX, HEIGHT_PX = 1500, 1000
INK = (20, 20, 140)

Segment = tuple[float, float, float, float]


def segments(moves: Iterable[Sequence[int]]) -> tuple[list[Segment], list[tuple[float, float]]]:
    """Pen-down segments (clipped to the paper) and dots (pen lowered, no move).

    A segment on the paper keeps the moves' whole plotter units; a clipped one is in
    floats."""
    segs: list[Segment] = []
    dots: list[tuple[float, float]] = []
    x = y = 0
    down = False
    drew = False
    for m in moves:
        if not isinstance(m, (list, tuple)) or len(m) < 3:
            continue
        nx, ny, pen = m[0], m[1], bool(m[2])
        if type(nx) is not int or type(ny) is not int:  # whole plotter units stay ints
            nx, ny = float(nx), float(ny)
        if pen and down and (nx != x or ny != y):
            if 0 <= x <= FULL and 0 <= y <= FULL and 0 <= nx <= FULL and 0 <= ny <= FULL:
                segs.append((x, y, nx, ny))         # on the paper: nothing to clip
            else:
                seg = clip_segment(x, y, nx, ny)
                if seg:
                    segs.append(seg)
            drew = True
        if down and not pen and not drew and 0 <= x <= FULL and 0 <= y <= FULL:
            dots.append((x, y))
        if pen and not down:
            drew = False
        x, y, down = nx, ny, pen
    return segs, dots


def clip_segment(x0: float, y0: float, x1: float, y1: float) -> Segment | None:
    """Liang-Barsky clipping of a segment to the 0..9999 square."""
    t0, t1 = 0.0, 1.0
    dx, dy = x1 - x0, y1 - y0
    for p, q in ((-dx, x0), (dx, FULL - x0), (-dy, y0), (dy, FULL - y0)):
        if p == 0:
            if q < 0:
                return None
            continue
        t = q / p
        if p < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return None
    return (x0 + t0 * dx, y0 + t0 * dy, x0 + t1 * dx, y0 + t1 * dy)


def to_px(x: float, y: float, width: int = WIDTH_PX, height: int = HEIGHT_PX) -> tuple[float, float]:
    """Plotter units -> image pixel (Y down)."""
    return x * (width - 1) / FULL, (height - 1) - y * (height - 1) / FULL


def draw_image(moves: Iterable[Sequence[int]], width: int = WIDTH_PX, height: int = HEIGHT_PX,
               ink: tuple[int, int, int] = INK, line_px: int = 2,
               background: tuple[int, int, int] | None = (255, 255, 255)) -> Image.Image:
    """The sheet as an RGB(A) pillow image."""
    mode = "RGB" if background else "RGBA"
    img = Image.new(mode, (width, height), background or (0, 0, 0, 0))
    _draw(ImageDraw.Draw(img), moves, width, height, ink, line_px)
    return img


def _draw(draw: ImageDraw.ImageDraw, moves: Iterable[Sequence[int]], width: int, height: int,
          ink, line_px: int, drawn: tuple[list[Segment], list[tuple[float, float]]] | None = None
          ) -> None:
    segs, dots = drawn if drawn is not None else segments(moves)
    # segments that join end to start are drawn as one polyline: pillow draws each of its
    # segments as it draws a single one (no joints), in one call
    sx, sy = (width - 1) / FULL, (height - 1) / FULL
    bottom = height - 1
    run: list[tuple[float, float]] = []
    end = None
    for x0, y0, x1, y1 in segs:
        if (x0, y0) != end:
            if run:
                draw.line(run, fill=ink, width=line_px)
            run = [(x0 * sx, bottom - y0 * sy)]
        run.append((x1 * sx, bottom - y1 * sy))
        end = (x1, y1)
    if run:
        draw.line(run, fill=ink, width=line_px)
    r = max(1, line_px // 2)
    for x, y in dots:
        px, py = to_px(x, y, width, height)
        draw.ellipse([px - r, py - r, px + r, py + r], fill=ink)


def sheet_files(moves: Sequence[Sequence[int]]) -> tuple[bytes, str]:
    """The PNG file contents and the SVG document of one sheet (its segments found once)."""
    drawn = segments(moves)
    return png_bytes(moves, drawn), svg_text(moves, drawn)


def png_bytes(moves: Iterable[Sequence[int]],
              drawn: tuple[list[Segment], list[tuple[float, float]]] | None = None) -> bytes:
    """PNG file contents of one sheet.

    The same pixels as ``draw_image`` (the drawing is not antialiased, so a sheet has two
    colours), drawn on a two-entry palette image, which pillow stores with one bit a
    pixel, and compressed with zlib's run-length strategy (long runs of paper: smaller
    files than the default strategy, in half its time).  Pillow writes no time stamp, so
    the bytes depend on the moves alone.
    """
    img = Image.new("P", (WIDTH_PX, HEIGHT_PX), 0)
    img.putpalette([255, 255, 255, *INK])
    _draw(ImageDraw.Draw(img), moves, WIDTH_PX, HEIGHT_PX, 1, 2, drawn)
    return png_file(img, compress_level=6, compress_type=zlib.Z_RLE)


def svg_text(moves: Iterable[Sequence[int]],
             drawn: tuple[list[Segment], list[tuple[float, float]]] | None = None) -> str:
    """SVG document of one sheet, in plotter units (viewBox 0..9999, Y flipped)."""
    segs, dots = drawn if drawn is not None else segments(moves)
    parts = []
    for x0, y0, x1, y1 in segs:
        if type(x0) is int and type(y0) is int and type(x1) is int and type(y1) is int:
            parts.append(f"M{x0} {FULL - y0}L{x1} {FULL - y1}")
        else:
            parts.append(f"M{x0:.0f} {FULL - y0:.0f}L{x1:.0f} {FULL - y1:.0f}")
    path = "".join(parts)
    circles = "".join(f'<circle cx="{x:.0f}" cy="{FULL - y:.0f}" r="10"/>' for x, y in dots)
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<svg xmlns="http://www.w3.org/2000/svg" width="15in" height="10in" '
        f'viewBox="0 0 {FULL} {FULL}" preserveAspectRatio="none">\n'
        f'<rect x="0" y="0" width="{FULL}" height="{FULL}" fill="white"/>\n'
        f'<path d="{path}" fill="none" stroke="rgb{INK}" stroke-width="12" '
        'stroke-linecap="round" stroke-linejoin="round"/>\n'
        f'<g fill="rgb{INK}">{circles}</g>\n'
        "</svg>\n"
    )

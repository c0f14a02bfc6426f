"""The plotter's sheet kept up to date as a PNG, and shown in terminals that show images.

Terminals that take inline images are recognised from the environment they set:
kitty (its graphics protocol) and iTerm2/WezTerm (the iTerm2 ``File=`` sequence).
Anywhere else the terminal shows the PNG's path.
"""
from __future__ import annotations

import base64
import os
from pathlib import Path
from typing import Mapping

from ..devices import render
from ..outfiles import write_atomic


def image_protocol(env: Mapping[str, str] = os.environ) -> str | None:
    """"kitty", "iterm" or None: how this terminal takes an inline image."""
    if env.get("TERM") == "xterm-kitty" or "KITTY_WINDOW_ID" in env:
        return "kitty"
    if env.get("TERM_PROGRAM") in ("iTerm.app", "WezTerm") or "ITERM_SESSION_ID" in env:
        return "iterm"
    return None


def inline_image(png: bytes, protocol: str) -> str:
    """The escape sequence that draws a PNG at the cursor."""
    data = base64.b64encode(png).decode("ascii")
    if protocol == "iterm":
        return f"\033]1337;File=inline=1;size={len(png)};width=80%;preserveAspectRatio=1:{data}\a"
    chunks = [data[i:i + 4096] for i in range(0, len(data), 4096)] or [""]
    out = []
    for n, chunk in enumerate(chunks):
        more = 1 if n < len(chunks) - 1 else 0
        head = "a=T,f=100," if n == 0 else ""
        out.append(f"\033_G{head}m={more};{chunk}\033\\")
    return "".join(out)


class PlotView:
    """Writes the sheet on the plotter to ``path`` whenever its pen moves changed."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.moves_drawn = -1
        self.sheet = 0
        self.png: bytes = b""

    def update(self, moves: list[list[int]], sheet: int = 1) -> bool:
        """Redraw if the sheet (number ``sheet``) changed; True when a new PNG was written."""
        if not moves or (sheet, len(moves)) == (self.sheet, self.moves_drawn):
            return False
        self.png = render.png_bytes(moves)
        write_atomic(self.path, self.png)
        self.sheet, self.moves_drawn = sheet, len(moves)
        return True

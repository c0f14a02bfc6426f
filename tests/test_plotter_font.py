"""The 11271B stroke table (font.txt): coverage, provenance, and the firmware run it was read from."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from hp9830.devices.lettering import FONT_PATH, CharacterCell, glyph_moves, load_font

FIRMWARE = Path(__file__).parent / "plotter_firmware"
ROWS = [" !#$%&'()*+,-./0", "123456789:;<=>?@", "ABCDEFGHIJKLMNOP", "QRSTUVWXYZ[\\]^_`",
        "abcdefghijklmnop", "qrstuvwxyz{|}~"]


def table_rows() -> dict[int, list[str]]:
    rows = {}
    for line in FONT_PATH.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            rows[int(line.split()[0])] = line.split()
    return rows


def test_every_code_32_to_127_has_one_row_with_its_firmware_run():
    rows = table_rows()
    assert sorted(rows) == list(range(32, 128))
    for code, words in rows.items():
        assert "plot_" in " ".join(words) or code == 127, words


def test_codes_96_to_127_draw_the_glyphs_of_64_to_95():
    font = load_font()
    for code in range(96, 128):
        assert table_rows()[code][2:4] == ["=", str(code - 32)]
        assert font[code] == font[code - 32]


def firmware_commands() -> dict[str, list[str]]:
    """Each character of plot_font_all as grid commands, read back from the pen moves.

    S = (444, 0) and L = (0, 667) there, so a grid step is 44.4 across and 66.7 up; the
    positions are summed from the relative moves, then divided by the step.
    """
    moves = json.loads((FIRMWARE / "firmware" / "plot_font_all.plot.json").read_text())["moves"]
    out: dict[str, list[str]] = {}
    i = 1
    for row in ROWS:
        for ch in row:
            ox, oy = moves[i - 1][:2]
            cmds: list[str] = []
            pen = moves[i - 1][2]
            while True:
                x, y, p = moves[i]
                px, py = moves[i - 1][:2]
                i += 1
                gx, gy = round((x - ox) / 44.4), round((y - oy) / 66.7)
                if p != pen and (x, y) == (px, py):        # a pen raise or lower
                    pen = p
                    if p == 1:
                        cmds.append("P")
                    continue
                if p == 0 and (gx, gy) == (10, 0):         # on to the next character
                    break
                if p == 1 and cmds and cmds[-1] == "P":
                    cmds[-1] = f"D{gx}{gy}"
                else:
                    cmds.append(f"{'D' if p else 'M'}{gx}{gy}")
            out[ch] = cmds
        i += 2                                            # CR LF, PLOT to the next row
    return out


def test_table_is_what_plot_font_all_shows():
    font = load_font()
    for ch, cmds in firmware_commands().items():
        want = [c if c == "P" else c for c in cmds]
        got = [k if k == "P" else f"{k}{x}{y}" for k, x, y in font[ord(ch)]]
        assert got == want, ch


def test_quote_comes_from_letter_mode():
    assert "plot_letter_keys" in " ".join(table_rows()[34])
    assert load_font()[34]


@pytest.mark.parametrize("code", range(33, 127))
def test_glyph_stays_in_its_cell_and_ends_at_the_next_character(code):
    for kind, x, y in load_font()[code]:
        assert 0 <= x <= 6 and 0 <= y <= 6
    cell = CharacterCell(space=(444, 0), line=(0, 667))
    moves = glyph_moves(code, cell)
    assert moves[-1][0] == "M"
    total = (sum(m[1] for m in moves), sum(m[2] for m in moves))
    assert abs(total[0] - 444) <= 3 and abs(total[1]) <= 3


def test_each_move_is_rounded_on_its_own():
    # 5 steps up of 66.7 are 333.5 -> 334; the "&" of plot_font_all starts so
    cell = CharacterCell(space=(444, 0), line=(0, 667))
    assert glyph_moves(ord("&"), cell)[:3] == [("M", 266, 0), ("D", -178, 334), ("D", 44, 67)]

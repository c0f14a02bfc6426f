"""Plotter errors, edge behaviour and output files (no interpreter needed)."""
from __future__ import annotations

import json
import math
from decimal import Decimal

import pytest
from PIL import Image

from hp9830.devices.plotter import Plotter9862A
from hp9830.machine.errors import BasicError


def code_of(fn) -> int:
    with pytest.raises(BasicError) as info:
        fn()
    assert info.value.line is None
    return info.value.code


@pytest.mark.parametrize("call", [
    lambda p: p.plot(1, 1), lambda p: p.iplot(1, 1), lambda p: p.offset(1, 1),
    lambda p: p.xaxis(0, 1), lambda p: p.yaxis(0)])
def test_statements_before_scale_are_error_80(call):
    p = Plotter9862A()
    assert code_of(lambda: call(p)) == 80
    assert p.moves == []


def test_label_and_cplot_need_no_scale():
    p = Plotter9862A()
    p.cplot(1, 0)
    p.label("A")
    assert p.moves[0] == [127, 0, 0]


@pytest.mark.parametrize("args", [(20, 2, 0), (18.5, 2, 0), (10, 0.5, 0), (5, 0, 0), (10, 1, 0, 2)])
def test_character_size_over_18_4_percent_is_error_81(args):
    p = Plotter9862A()
    assert code_of(lambda: p.label_params(*args)) == 81


def test_cplot_beyond_16_bit_tenths_is_error_81():
    # tenths of a space times the space vector must fit in 16 bits (plot_cplot_limit_*)
    p = Plotter9862A()
    p.cplot(25.8, 0)                    # 258 x 127 = 32766
    assert p.moves == [[round(25.8 * 127), 0, 0]]
    assert code_of(lambda: p.cplot(25.9, 0)) == 81          # 259 x 127 = 32893
    p.cplot(-25.8, 12.8)                # 128 x 255 = 32640
    assert code_of(lambda: p.cplot(0, 12.9)) == 81          # 129 x 255 = 32895


def test_axis_start_off_the_paper_is_error_82():
    p = Plotter9862A()
    p.scale(0, 10, 0, 10)
    assert code_of(lambda: p.xaxis(11, 1)) == 82
    assert code_of(lambda: p.yaxis(5, 1, -1, 5)) == 82
    assert p.moves == []


def test_tic_below_one_unit_is_error_82_after_the_first_tic():
    p = Plotter9862A()
    p.scale(0, 1, 0, 1)
    assert code_of(lambda: p.xaxis(0, Decimal("0.00001"))) == 82
    assert p.moves[:3] == [[0, 0, 0], [0, 0, 1], [0, 48, 1]]


def test_zero_size_scale_is_a_recoverable_error_and_stays_in_force():
    # SCALE 5,5,0,1: 9999/0 is ERROR 103 (the largest number), its base -5 times that is
    # ERROR 100; a PLOT on it overflows, and the base takes it back to 0 (run_sections)
    p = Plotter9862A()
    p.scale(5, 5, 0, 1)
    assert [e.code for e in p.arith.superseded] == [103] and p.arith.pending.code == 100
    p.plot(3, Decimal("0.5"), 0)
    assert p.moves == [[0, 5000, 0]]


def test_scale_rounds_after_a_truncated_12_digit_factor():
    p = Plotter9862A()
    p.scale(-15, 215, -110, 110)
    p.plot(100, 0, 1)
    p.plot(Decimal(25), Decimal(-100), 1)
    assert p.moves == [[4999, 5000, 0], [1739, 455, 0]]


def test_offset_moves_the_origin():
    p = Plotter9862A()
    p.scale(0, 100, 0, 100)
    p.offset(50, 50)
    p.plot(0, 0, 1)
    p.plot(10, 0, 1)
    assert p.moves == [[5000, 5000, 0], [5999, 5000, 0]]


def test_pen_down_move_to_a_clipped_point_is_not_drawn():
    p = Plotter9862A()
    p.scale(0, 10, 0, 10)
    p.plot(5, 5)
    p.plot(1e9, -1e9)
    assert p.moves == [[5000, 5000, 0], [5000, 5000, 1], [5000, 5000, 0],
                       [9999, 0, 0], [9999, 0, 1]]
    p.pen()                             # the dot's pen goes up at the next pen statement
    assert p.moves[-1] == [9999, 0, 0]


def test_reversed_scale_runs_the_other_way():
    p = Plotter9862A()
    p.scale(10, 0, 0, 10)
    p.plot(10, 0, 1)
    assert p.moves == [[0, 0, 0]]


def at(x: int, y: int) -> Plotter9862A:
    """A plotter whose pen is up at plotter units (x, y) (SCALE 0,9999,0,9999)."""
    p = Plotter9862A()
    p.scale(0, 9999, 0, 9999)
    p.plot(x, y, 1)
    return p


def test_label_semicolon_continues_the_line_and_returns_to_its_start():
    p = at(1000, 1000)
    p.label("A", open_=True)
    p.label("B")
    assert p.moves[-1] == [1000, 1000 - 256, 0]      # back 2 spaces; the B ends 1 unit low


def test_label_newline_character_starts_a_new_line():
    p = at(1000, 1000)
    p.label("A\nB")
    ys = {m[1] for m in p.moves if m[2] == 1}
    assert min(ys) < 1000 - 200 and max(ys) == 1000 + 153


def test_relative_moves_stop_at_the_lower_and_left_edges():
    p = at(100, 100)
    p.label("A")                      # CR LF goes 255 down: the pen stops at y = 0
    assert p.moves[-1] == [100, 0, 0]
    p.cplot(-2, 0)
    assert p.moves[-1] == [0, 0, 0]


def test_rotated_label_runs_upwards_in_radians():
    p = at(5000, 5000)
    p.label_params(2, 2, math.pi / 2, 1)
    p.label("I")
    xs = [m[0] for m in p.moves]
    ys = [m[1] for m in p.moves]
    assert max(ys) > 5150 and min(xs) < 4850


def test_letter_keys_and_arrows():
    p = at(1000, 1000)
    p.letter_begin()
    for key in ["A", "RIGHT", "UP", "LEFT", "DOWN", "SPACE", "EXECUTE", "STOP"]:
        p.letter_key(key)
    assert p.moves[-1][:2] == [1000, 1000 - 255]
    assert not p.lettering


def test_nothing_is_written_when_the_plotter_was_never_used(tmp_path):
    Plotter9862A().write(tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_write_json_png_svg(tmp_path):
    p = Plotter9862A()
    p.scale(0, 10, 0, 10)
    p.xaxis(5, 1)
    p.plot(0, 0, 1)
    p.label("9862A")
    p.write(tmp_path)
    names = sorted(f.name for f in tmp_path.iterdir())
    assert names == ["plot.json", "plot.png", "plot.svg"]
    doc = json.loads((tmp_path / "plot.json").read_text())
    assert doc["moves"] == p.moves
    img = Image.open(tmp_path / "plot.png").convert("RGB")
    assert img.size == (1500, 1000)
    assert img.getpixel((750, 500)) != (255, 255, 255)   # the axis at y = 5
    assert img.getpixel((750, 200)) == (255, 255, 255)
    assert (tmp_path / "plot.svg").read_text().startswith("<?xml")


def test_several_sheets_are_numbered(tmp_path):
    p = Plotter9862A()
    p.scale(0, 10, 0, 10)
    p.plot(1, 1)
    p.plot(2, 2)
    p.new_sheet()
    p.new_sheet()
    p.plot(3, 3)
    p.write(tmp_path)
    names = sorted(f.name for f in tmp_path.iterdir())
    assert names == ["plot-1.png", "plot-1.svg", "plot-2.png", "plot-2.svg", "plot.json"]
    doc = json.loads((tmp_path / "plot.json").read_text())
    assert doc["sheets"] == [3, 1]


def test_far_off_paper_label_renders_without_error(tmp_path):
    p = Plotter9862A()
    p.label_params(10, 0.2, 0, 0.1)
    p.cplot(-1, 1)
    p.label("X" * 200, open_=True)   # no return: 200 spaces are ERROR 81
    p.write(tmp_path)
    assert Image.open(tmp_path / "plot.png").size == (1500, 1000)


def test_label_without_a_list_moves_nothing():
    p = Plotter9862A()
    p.label_params(2, 2, 0, 1)
    p.label("")
    assert p.moves == []

"""Bounding rectangles: axis-aligned (Algorithm 4) and oriented minimum-area."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.messages import OccupancyGrid
from perception.bounding_rect import axis_aligned_rect, mask_rect, min_area_rect


def rotated_box(cx: float, cy: float, sx: float, sy: float, yaw: float, n: int = 200) -> np.ndarray:
    rng = np.random.default_rng(0)
    local = (rng.random((n, 2)) - 0.5) * [sx, sy]
    local = np.vstack([local, [[-sx / 2, -sy / 2], [sx / 2, -sy / 2], [sx / 2, sy / 2], [-sx / 2, sy / 2]]])
    c, s = math.cos(yaw), math.sin(yaw)
    return local @ np.array([[c, -s], [s, c]]).T + [cx, cy]


def test_axis_aligned_rect_spans_the_points() -> None:
    rect = axis_aligned_rect([[0, 0], [2, 1], [1, 3]])
    assert rect.center == (1.0, 1.5) and rect.size == (2.0, 3.0) and rect.yaw == 0.0


@pytest.mark.parametrize("yaw", [0.0, 0.3, -0.6, 1.2])
def test_min_area_rect_recovers_a_rotated_box(yaw: float) -> None:
    rect = min_area_rect(rotated_box(1.0, -2.0, 3.0, 1.0, yaw))
    assert rect.center == pytest.approx((1.0, -2.0), abs=1e-6)
    assert rect.area_m2 == pytest.approx(3.0, rel=1e-6)
    assert -math.pi / 4 < rect.yaw <= math.pi / 4
    # Same rectangle whichever way the yaw was folded.
    assert sorted(rect.size) == pytest.approx([1.0, 3.0], abs=1e-6)
    assert axis_aligned_rect(rotated_box(1.0, -2.0, 3.0, 1.0, yaw)).area_m2 >= rect.area_m2 - 1e-9


def test_axis_aligned_set_gets_yaw_zero_and_world_sizes() -> None:
    rect = min_area_rect([[0, 0], [4, 0], [4, 1], [0, 1], [2, 0.5]])
    assert rect.yaw == 0.0 and rect.size == pytest.approx((4.0, 1.0))


def test_degenerate_sets() -> None:
    assert min_area_rect([[1, 1]]).size == (0.0, 0.0)
    seg = min_area_rect([[0, 0], [1, 1], [2, 2]])
    assert max(seg.size) == pytest.approx(math.sqrt(8)) and min(seg.size) == pytest.approx(0.0)
    with pytest.raises(ValueError):
        min_area_rect(np.zeros((0, 2)))


def test_mask_rect_covers_whole_cells() -> None:
    occ = np.zeros((20, 30), dtype=bool)
    grid = OccupancyGrid(occupied=occ, resolution_m=0.1, origin_m=(1.0, 2.0))
    mask = np.zeros_like(occ)
    mask[5:10, 10:20] = True
    rect = mask_rect(mask, grid)
    assert rect.center == pytest.approx((2.5, 2.75)) and rect.size == pytest.approx((1.0, 0.5))

"""Costmap: inflation by the robot radius, clearance, costs and free-space queries."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.messages import OccupancyGrid
from perception.occupancy.costmap import Costmap

RES = 0.05


def grid_with_wall(*, unknown_block: bool = False) -> OccupancyGrid:
    """A 4 x 3 m grid with a 0.1 m wall along x in [2.0, 2.1]."""
    occ = np.zeros((60, 80), dtype=bool)
    occ[:, 40:42] = True
    unknown = None
    if unknown_block:
        unknown = np.zeros_like(occ)
        unknown[0:10, 0:10] = True
    return OccupancyGrid(occupied=occ, resolution_m=RES, origin_m=(0.0, 0.0), unknown=unknown)


def test_lethal_band_is_robot_radius_each_side_of_the_wall() -> None:
    cm = Costmap.from_grid(grid_with_wall(), robot_radius_m=0.28)
    row = 30
    lethal_cols = np.flatnonzero(cm.lethal[row])
    xs = (lethal_cols + 0.5) * RES
    # The wall's faces are at 2.0 and 2.1; the band reaches about 0.28 m beyond them.
    assert xs.min() == pytest.approx(2.0 - 0.275, abs=RES)
    assert xs.max() == pytest.approx(2.1 + 0.275, abs=RES)
    assert cm.is_free(1.5, 1.5) and not cm.is_free(1.9, 1.5) and not cm.is_free(2.05, 1.5)


def test_clearance_is_distance_to_the_obstacle_edge() -> None:
    cm = Costmap.from_grid(grid_with_wall())
    assert cm.clearance_at(1.0 + 0.025, 1.5) == pytest.approx(2.0 - 1.025, abs=1e-9)
    assert cm.clearance_at(2.05, 1.5) == 0.0
    assert cm.clearance_at(-1.0, 1.5) == 0.0  # outside the map


def test_cost_is_one_in_open_space_rises_near_walls_and_is_inf_when_lethal() -> None:
    cm = Costmap.from_grid(grid_with_wall(), robot_radius_m=0.28)
    row = 30
    far = cm.cost[row, 2]  # 1.9 m from the wall
    near = cm.cost[row, 33]  # just outside the lethal band
    assert far == pytest.approx(1.0, abs=1e-2)
    assert math.isfinite(near) and near > 2.0
    assert np.all(np.isinf(cm.cost[cm.lethal]))
    assert np.all(cm.cost[~cm.lethal] >= 1.0)
    # Monotone: cost never rises moving away from the wall.
    free_left = cm.cost[row, :34]
    assert np.all(np.diff(free_left) >= 0.0)


def test_unknown_cells_count_as_obstacles() -> None:
    cm = Costmap.from_grid(grid_with_wall(unknown_block=True))
    assert cm.obstacle[5, 5]
    assert not cm.is_free(0.2, 0.2)
    assert not cm.is_free(0.6, 0.6)  # within the radius of the unknown block's corner
    assert cm.is_free(1.0, 1.0)


def test_grid_without_obstacles_is_free_everywhere() -> None:
    grid = OccupancyGrid(occupied=np.zeros((10, 10), dtype=bool), resolution_m=0.1)
    cm = Costmap.from_grid(grid)
    assert not cm.lethal.any()
    assert np.all(cm.cost == 1.0)


def test_segment_is_free_across_and_beside_a_wall() -> None:
    cm = Costmap.from_grid(grid_with_wall())
    assert cm.segment_is_free((0.5, 0.5), (1.5, 2.5))
    assert not cm.segment_is_free((0.5, 1.5), (3.5, 1.5))
    assert not cm.segment_is_free((0.5, 1.5), (5.0, 1.5))  # leaves the map
    assert not cm.segment_is_free((1.5, 0.5), (1.5, 2.5), min_clearance_m=0.6)


def test_arrays_are_read_only_and_bad_arguments_are_rejected() -> None:
    cm = Costmap.from_grid(grid_with_wall())
    with pytest.raises(ValueError):
        cm.cost[0, 0] = 5.0
    with pytest.raises(ValueError, match="robot_radius_m"):
        Costmap.from_grid(grid_with_wall(), robot_radius_m=0.0)
    bad = OccupancyGrid(
        occupied=np.zeros((4, 4), dtype=bool), resolution_m=0.1, unknown=np.zeros((3, 3), dtype=bool)
    )
    with pytest.raises(ValueError, match="unknown"):
        Costmap.from_grid(bad)

"""Map-aware DBSCAN: line of sight on the grid decides who is a neighbour."""

from __future__ import annotations

import numpy as np

from executive.messages import OccupancyGrid
from perception.map_dbscan import line_of_sight, map_aware_dbscan

RES = 0.05


def room_grid(*, wall: bool) -> OccupancyGrid:
    occ = np.zeros((80, 80), dtype=bool)  # 4 x 4 m
    if wall:
        occ[:, 39:41] = True  # a wall at x = 1.95 .. 2.05
    return OccupancyGrid(occupied=occ, resolution_m=RES, origin_m=(0.0, 0.0))


def two_clusters() -> np.ndarray:
    rng = np.random.default_rng(3)
    left = np.array([1.7, 2.0]) + rng.normal(0, 0.05, (10, 2))
    right = np.array([2.3, 2.0]) + rng.normal(0, 0.05, (10, 2))
    return np.vstack([left, right])


def test_a_wall_between_two_clusters_splits_them() -> None:
    labels = map_aware_dbscan(two_clusters(), room_grid(wall=True), eps_m=0.8, min_samples=3)
    assert len(set(labels[:10])) == 1 and len(set(labels[10:])) == 1
    assert labels[0] != labels[10] and -1 not in labels


def test_without_the_wall_they_merge() -> None:
    labels = map_aware_dbscan(two_clusters(), room_grid(wall=False), eps_m=0.8, min_samples=3)
    assert set(labels) == {0}


def test_plain_dbscan_noise_and_labels() -> None:
    pts = np.array([[0, 0], [0.1, 0], [0.2, 0], [5, 5]])
    labels = map_aware_dbscan(pts, None, eps_m=0.15, min_samples=2)
    assert list(labels) == [0, 0, 0, -1]


def test_objects_on_the_same_table_see_each_other_but_not_through_a_wall() -> None:
    occ = np.zeros((80, 80), dtype=bool)
    occ[30:50, 10:30] = True  # a table 1 x 1 m at x 0.5..1.5
    occ[30:50, 50:70] = True  # another at x 2.5..3.5
    grid = OccupancyGrid(occupied=occ, resolution_m=RES, origin_m=(0.0, 0.0))
    a = np.array([[0.7, 2.0], [0.7, 2.0], [1.3, 2.0]])
    b = np.array([[1.3, 2.0], [2.7, 2.0], [2.7, 2.0]])
    assert list(line_of_sight(grid, a, b)) == [True, True, True]  # across free floor is fine
    occ2 = occ.copy()
    occ2[:, 39:41] = True
    grid2 = OccupancyGrid(occupied=occ2, resolution_m=RES, origin_m=(0.0, 0.0))
    assert list(line_of_sight(grid2, a, b)) == [True, False, False]
    walls = np.zeros_like(occ)
    walls[30:50, 20] = True
    assert not line_of_sight(grid, a[:1], b[:1], walls=walls)[0]


def test_line_leaving_the_grid_is_blocked() -> None:
    grid = room_grid(wall=False)
    assert not line_of_sight(grid, np.array([[1.0, 1.0]]), np.array([[5.0, 1.0]]))[0]

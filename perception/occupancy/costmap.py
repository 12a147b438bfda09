"""Inflation and traversal costs over an occupancy grid for a circular holonomic base.

Usage: ``cm = Costmap.from_grid(grid, robot_radius_m=0.265); cm.is_free(x, y)``.

A cell is *lethal* when the robot's centre cannot stand there: it lies within ``robot_radius_m``
of an obstacle (occupied or unknown cell). Outside the lethal zone the cost is 1 in open space and
rises smoothly near obstacles, so the cheapest path keeps away from walls instead of grazing them.

``cm.with_obstacle_disc(x, y, r)`` is the same costmap with one more obstacle (a disc of cells)
over the static map: the obstacle layer a planner keeps for what the map does not show.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from executive.messages import OccupancyGrid

# The base's colliding radius is 0.25 m; 1.5 cm more keeps it off walls while letting it through
# 0.65 m passages, the narrowest a world file may have.
DEFAULT_ROBOT_RADIUS_M = 0.265


@dataclass(frozen=True, slots=True, eq=False)
class Costmap:
    grid: OccupancyGrid
    robot_radius_m: float
    obstacle: np.ndarray  # bool (rows, cols): occupied or unknown
    clearance_m: np.ndarray  # float: distance from the cell centre to the nearest obstacle edge
    lethal: np.ndarray  # bool: the robot's centre cannot be here
    cost: np.ndarray  # float: >= 1 where passable, inf where lethal
    clearance_weight: float = 4.0
    clearance_decay_m: float = 0.2

    @classmethod
    def from_grid(
        cls,
        grid: OccupancyGrid,
        *,
        robot_radius_m: float = DEFAULT_ROBOT_RADIUS_M,
        clearance_weight: float = 4.0,
        clearance_decay_m: float = 0.2,
    ) -> Costmap:
        """Inflate ``grid`` by the robot radius and add a decaying near-obstacle penalty.

        ``cost = 1 + clearance_weight * exp(-(clearance - robot_radius) / clearance_decay_m)``
        outside the lethal zone.
        """
        if not robot_radius_m > 0.0:
            raise ValueError(f"robot_radius_m must be > 0, got {robot_radius_m}")
        if clearance_weight < 0.0:
            raise ValueError(f"clearance_weight must be >= 0, got {clearance_weight}")
        if not clearance_decay_m > 0.0:
            raise ValueError(f"clearance_decay_m must be > 0, got {clearance_decay_m}")
        occupied = np.asarray(grid.occupied, dtype=bool)
        if occupied.ndim != 2 or occupied.size == 0:
            raise ValueError(f"grid.occupied must be a non-empty 2-D array, got shape {occupied.shape}")
        obstacle = occupied.copy()
        if grid.unknown is not None:
            unknown = np.asarray(grid.unknown, dtype=bool)
            if unknown.shape != occupied.shape:
                raise ValueError(
                    f"grid.unknown has shape {unknown.shape}, expected {occupied.shape} like occupied"
                )
            obstacle |= unknown

        res = grid.resolution_m
        if obstacle.any():
            # Distance between cell centres, minus half a cell: the obstacle cell's near edge.
            centre_distance = ndimage.distance_transform_edt(~obstacle) * res
            clearance = np.maximum(centre_distance - 0.5 * res, 0.0)
            clearance[obstacle] = 0.0
        else:
            clearance = np.full(obstacle.shape, math.inf)
        lethal = clearance < robot_radius_m
        with np.errstate(over="ignore"):
            penalty = clearance_weight * np.exp(-(clearance - robot_radius_m) / clearance_decay_m)
        cost = np.where(lethal, math.inf, 1.0 + penalty)
        for array in (obstacle, clearance, lethal, cost):
            array.setflags(write=False)
        return cls(
            grid=grid,
            robot_radius_m=robot_radius_m,
            obstacle=obstacle,
            clearance_m=clearance,
            lethal=lethal,
            cost=cost,
            clearance_weight=clearance_weight,
            clearance_decay_m=clearance_decay_m,
        )

    def with_obstacle_disc(self, x_m: float, y_m: float, radius_m: float) -> Costmap:
        """This costmap with the cells whose centres lie within ``radius_m`` of the point (and the
        point's own cell) marked occupied, inflated like the rest; the grid it came from is kept."""
        if not radius_m >= 0.0:
            raise ValueError(f"radius_m must be >= 0, got {radius_m}")
        grid = self.grid
        rows, cols = np.ogrid[: grid.shape[0], : grid.shape[1]]
        xs = grid.origin_m[0] + (cols + 0.5) * grid.resolution_m
        ys = grid.origin_m[1] + (rows + 0.5) * grid.resolution_m
        disc = (xs - x_m) ** 2 + (ys - y_m) ** 2 <= radius_m**2
        cell = self.cell_of(x_m, y_m)
        if cell is not None:
            disc[cell] = True
        occupied = np.asarray(grid.occupied, dtype=bool) | disc
        marked = OccupancyGrid(occupied=occupied, resolution_m=grid.resolution_m, origin_m=grid.origin_m,
                               unknown=grid.unknown)
        return Costmap.from_grid(marked, robot_radius_m=self.robot_radius_m,
                                 clearance_weight=self.clearance_weight, clearance_decay_m=self.clearance_decay_m)

    @property
    def shape(self) -> tuple[int, int]:
        return self.grid.shape

    def cell_of(self, x_m: float, y_m: float) -> tuple[int, int] | None:
        """(row, col) of the cell containing the point, or None outside the map."""
        row, col = self.grid.world_to_cell(x_m, y_m)
        return (row, col) if self.grid.in_bounds(row, col) else None

    def clearance_at(self, x_m: float, y_m: float) -> float:
        """Clearance at the point; 0 outside the map."""
        cell = self.cell_of(x_m, y_m)
        return 0.0 if cell is None else float(self.clearance_m[cell])

    def is_free(self, x_m: float, y_m: float, *, margin_m: float = 0.0) -> bool:
        """The robot's centre may stand at the point (with ``margin_m`` extra clearance)."""
        cell = self.cell_of(x_m, y_m)
        if cell is None:
            return False
        if margin_m == 0.0:
            return not bool(self.lethal[cell])
        return bool(self.clearance_m[cell] >= self.robot_radius_m + margin_m)

    def segment_cells(
        self, p: tuple[float, float], q: tuple[float, float]
    ) -> tuple[np.ndarray, np.ndarray] | None:
        """Rows and cols of the cells crossed by the segment (sampled at least every quarter cell).

        None if any sample lies outside the map.
        """
        length = math.hypot(q[0] - p[0], q[1] - p[1])
        # Midpoints of an even number of sub-intervals, plus the ends: a cell-to-cell diagonal
        # step then never samples the shared corner, which touches the side cells at one point.
        intervals = 2 * max(1, int(math.ceil(length / (0.5 * self.grid.resolution_m))))
        t = np.concatenate(([0.0], (np.arange(intervals) + 0.5) / intervals, [1.0]))
        xs = p[0] + t * (q[0] - p[0])
        ys = p[1] + t * (q[1] - p[1])
        cols = np.floor((xs - self.grid.origin_m[0]) / self.grid.resolution_m).astype(np.int64)
        rows = np.floor((ys - self.grid.origin_m[1]) / self.grid.resolution_m).astype(np.int64)
        n_rows, n_cols = self.shape
        if rows.min() < 0 or cols.min() < 0 or rows.max() >= n_rows or cols.max() >= n_cols:
            return None
        return rows, cols

    def segment_is_free(
        self,
        p: tuple[float, float],
        q: tuple[float, float],
        *,
        min_clearance_m: float | None = None,
    ) -> bool:
        """The robot's centre can travel straight from ``p`` to ``q``.

        By default every crossed cell must be non-lethal; ``min_clearance_m`` demands more.
        """
        cells = self.segment_cells(p, q)
        if cells is None:
            return False
        rows, cols = cells
        if min_clearance_m is None:
            return not bool(self.lethal[rows, cols].any())
        return bool((self.clearance_m[rows, cols] >= min_clearance_m).all())

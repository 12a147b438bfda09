"""The coverage tour of an exploration: viewpoints per room area, ordered greedily by path cost.

Usage::

    tour = coverage_tour(grid, planner, start)       # list[Pose2D], first stop first

The occupancy grid is segmented into room areas (``room_segmentation.segment_rooms``). Each area
gets ``ceil(free area / area_per_viewpoint_m2)`` viewpoints: its reachable free cells are split
into that many clusters (k-means from a farthest-point start, deterministic), and in each cluster
the cell with the best capped clearance near the cluster's centroid is chosen, so a viewpoint is
never inside furniture nor squeezed against a wall. Each faces its area's centroid. Stops are then
visited nearest-first by planned path cost (one cost-field search per stop), which is the
classic greedy approximation to the shortest tour.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from executive.messages import OccupancyGrid, Pose2D
from perception.occupancy.planner import GridPlanner
from perception.room_segmentation import segment_rooms

logger = logging.getLogger(__name__)


def _kmeans(points: np.ndarray, k: int, *, iterations: int = 12) -> np.ndarray:
    """Labels of ``k`` clusters of ``points`` (n, 2); farthest-point initialisation."""
    centres = [points[0]]
    for _ in range(1, k):
        d = np.min(np.linalg.norm(points[:, None, :] - np.asarray(centres)[None], axis=2), axis=1)
        centres.append(points[int(np.argmax(d))])
    c = np.asarray(centres, dtype=float)
    labels = np.zeros(len(points), dtype=int)
    for _ in range(iterations):
        labels = np.argmin(np.linalg.norm(points[:, None, :] - c[None], axis=2), axis=1)
        for j in range(k):
            if (labels == j).any():
                c[j] = points[labels == j].mean(axis=0)
    return labels


def area_viewpoints(
    grid: OccupancyGrid,
    planner: GridPlanner,
    start: Pose2D,
    *,
    area_per_viewpoint_m2: float = 16.0,
    clearance_cap_m: float = 0.6,
    centre_weight_per_m: float = 0.3,
    min_area_m2: float = 1.0,
) -> list[Pose2D]:
    """The viewpoints of every area, in area order (not yet a tour)."""
    if area_per_viewpoint_m2 <= 0:
        raise ValueError(f"area_per_viewpoint_m2 must be > 0, got {area_per_viewpoint_m2}")
    cm = planner.costmap
    reach = planner.reachable_cost(start)
    seg = segment_rooms(grid)
    res = grid.resolution_m
    rows, cols = np.indices(grid.shape)
    xs = grid.origin_m[0] + (cols + 0.5) * res
    ys = grid.origin_m[1] + (rows + 0.5) * res
    viewpoints: list[Pose2D] = []
    for area in seg.areas:
        usable = area.free_mask & ~cm.lethal & np.isfinite(reach)
        free_m2 = float(area.free_mask.sum()) * res * res
        if not usable.any() or free_m2 < min_area_m2:
            logger.debug("area %d: no usable viewpoint cell (%.1f m2 free)", area.index, free_m2)
            continue
        pts = np.stack([xs[usable], ys[usable]], axis=1)
        clearance = np.minimum(cm.clearance_m[usable], clearance_cap_m)
        k = max(1, math.ceil(free_m2 / area_per_viewpoint_m2))
        k = min(k, len(pts))
        labels = _kmeans(pts, k) if k > 1 else np.zeros(len(pts), dtype=int)
        ax, ay = pts.mean(axis=0)
        for j in range(k):
            member = labels == j
            if not member.any():
                continue
            cluster, clear = pts[member], clearance[member]
            centre = cluster.mean(axis=0)
            score = clear - centre_weight_per_m * np.linalg.norm(cluster - centre, axis=1)
            x, y = (float(v) for v in cluster[int(np.argmax(score))])
            yaw = math.atan2(ay - y, ax - x) if math.hypot(ax - x, ay - y) > 0.3 else 0.0
            viewpoints.append(Pose2D(x, y, yaw))
    return viewpoints


def greedy_order(planner: GridPlanner, start: Pose2D, stops: list[Pose2D]) -> list[Pose2D]:
    """Nearest-first by path cost from where the robot would be; unreachable stops dropped."""
    cm = planner.costmap
    left = list(stops)
    tour: list[Pose2D] = []
    here = start
    while left:
        reach = planner.reachable_cost(here)
        costs = []
        for stop in left:
            cell = cm.cell_of(stop.x_m, stop.y_m)
            costs.append(math.inf if cell is None else float(reach[cell]))
        best = int(np.argmin(costs))
        if not math.isfinite(costs[best]):
            logger.info("%d viewpoints unreachable from (%.2f, %.2f)", len(left), here.x_m, here.y_m)
            break
        here = left.pop(best)
        tour.append(here)
    return tour


def coverage_tour(grid: OccupancyGrid, planner: GridPlanner, start: Pose2D, **options: float) -> list[Pose2D]:
    """Viewpoints covering every room area, in greedy path-cost order from ``start``."""
    return greedy_order(planner, start, area_viewpoints(grid, planner, start, **options))

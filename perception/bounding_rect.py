"""Minimum bounding rectangles of 2-D point sets: axis-aligned (the thesis' Algorithm 4) and oriented.

Usage: ``axis_aligned_rect(points)`` or ``min_area_rect(points)`` -> ``BoundingRect``
(``center``, ``size``, ``yaw``); ``mask_rect(mask, grid)`` for the cells of an occupancy grid.

The oriented rectangle uses rotating calipers: the minimum-area enclosing rectangle has a side
collinear with an edge of the convex hull, so each hull edge direction is tried (vectorised).
``yaw`` is normalised to (-pi/4, pi/4], so an axis-aligned set always gets yaw 0 and ``size``
is then its extent along world x and y.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy import ndimage
from scipy.spatial import ConvexHull, QhullError

from executive.messages import OccupancyGrid


class BoundingRect(NamedTuple):
    center: tuple[float, float]
    size: tuple[float, float]  # along the rectangle's own x (rotated by yaw) and y
    yaw: float  # radians, in (-pi/4, pi/4]

    @property
    def area_m2(self) -> float:
        return self.size[0] * self.size[1]

    def corners(self) -> np.ndarray:
        """(4, 2) corners, counter-clockwise."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hx, hy = self.size[0] / 2.0, self.size[1] / 2.0
        local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
        rot = np.array([[c, -s], [s, c]])
        return local @ rot.T + np.asarray(self.center)

    def to_json(self) -> dict[str, object]:
        return {
            "center": [round(self.center[0], 4), round(self.center[1], 4)],
            "size": [round(self.size[0], 4), round(self.size[1], 4)],
            "yaw": round(self.yaw, 4),
        }


def _as_points(points: object) -> np.ndarray:
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] < 2 or len(pts) == 0:
        raise ValueError(f"expected a non-empty (N, 2) array of points, got shape {pts.shape}")
    pts = pts[:, :2]
    if not np.isfinite(pts).all():
        raise ValueError("points must be finite")
    return pts


def axis_aligned_rect(points: object) -> BoundingRect:
    """The smallest rectangle with sides along the world axes that holds every point."""
    pts = _as_points(points)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = (lo + hi) / 2.0
    return BoundingRect((float(centre[0]), float(centre[1])), (float(hi[0] - lo[0]), float(hi[1] - lo[1])), 0.0)


def _normalise(center: np.ndarray, size: np.ndarray, yaw: float) -> BoundingRect:
    # A rectangle is the same after a quarter turn with its sides swapped: fold yaw into (-pi/4, pi/4].
    quarter = math.pi / 2.0
    turns = math.floor((yaw + math.pi / 4.0) / quarter)
    yaw -= turns * quarter
    if yaw <= -math.pi / 4.0 + 1e-12:
        yaw += quarter
        turns -= 1
    sx, sy = float(size[0]), float(size[1])
    if turns % 2:
        sx, sy = sy, sx
    if abs(yaw) < 1e-9:
        yaw = 0.0
    return BoundingRect((float(center[0]), float(center[1])), (sx, sy), float(yaw))


def min_area_rect(points: object) -> BoundingRect:
    """The minimum-area enclosing rectangle at any orientation (rotating calipers on the hull)."""
    pts = _as_points(points)
    if len(pts) < 3 or np.ptp(pts, axis=0).min() == 0.0:
        return _segment_rect(np.unique(pts, axis=0))
    try:
        hull = pts[ConvexHull(pts).vertices]
    except QhullError:  # collinear points
        return _segment_rect(np.unique(pts, axis=0))
    edges = np.roll(hull, -1, axis=0) - hull
    angles = np.unique(np.mod(np.arctan2(edges[:, 1], edges[:, 0]), math.pi / 2.0))
    c, s = np.cos(angles), np.sin(angles)
    # Hull points in each candidate frame (rotated by -angle): shape (angles, points).
    u = hull[:, 0][None, :] * c[:, None] + hull[:, 1][None, :] * s[:, None]
    v = -hull[:, 0][None, :] * s[:, None] + hull[:, 1][None, :] * c[:, None]
    u_lo, u_hi, v_lo, v_hi = u.min(1), u.max(1), v.min(1), v.max(1)
    areas = (u_hi - u_lo) * (v_hi - v_lo)
    # Prefer the axis-aligned answer when it ties (within rounding), so boxes stay yaw 0.
    best = int(np.argmin(areas + 1e-9 * np.minimum(angles, math.pi / 2.0 - angles)))
    uc, vc = (u_lo[best] + u_hi[best]) / 2.0, (v_lo[best] + v_hi[best]) / 2.0
    ca, sa = c[best], s[best]
    center = np.array([uc * ca - vc * sa, uc * sa + vc * ca])
    size = np.array([u_hi[best] - u_lo[best], v_hi[best] - v_lo[best]])
    return _normalise(center, size, float(angles[best]))


def _segment_rect(pts: np.ndarray) -> BoundingRect:
    if len(pts) == 1:
        return BoundingRect((float(pts[0, 0]), float(pts[0, 1])), (0.0, 0.0), 0.0)
    lo_i, hi_i = np.argmin(pts[:, 0] + 1e-9 * pts[:, 1]), np.argmax(pts[:, 0] + 1e-9 * pts[:, 1])
    if np.allclose(pts[lo_i], pts[hi_i]):
        lo_i, hi_i = np.argmin(pts[:, 1]), np.argmax(pts[:, 1])
    a, b = pts[lo_i], pts[hi_i]
    d = b - a
    return _normalise((a + b) / 2.0, np.array([math.hypot(*d), 0.0]), math.atan2(d[1], d[0]))


def cell_corner_points(mask: np.ndarray, grid: OccupancyGrid) -> np.ndarray:
    """World corners of the boundary cells of ``mask`` (cells as squares, not centres)."""
    mask = np.asarray(mask, dtype=bool)
    if mask.shape != grid.shape:
        raise ValueError(f"mask shape {mask.shape} does not match the grid {grid.shape}")
    # Only boundary cells can hold hull corners: drop the interior.
    boundary = mask & ~ndimage.binary_erosion(mask, border_value=0)
    rows, cols = np.nonzero(boundary)
    if len(rows) == 0:
        raise ValueError("mask selects no cells")
    res = grid.resolution_m
    x0, y0 = grid.origin_m
    corners = np.concatenate(
        [np.stack([x0 + (cols + dc) * res, y0 + (rows + dr) * res], axis=1) for dr in (0, 1) for dc in (0, 1)]
    )
    return corners


def mask_rect(mask: np.ndarray, grid: OccupancyGrid, *, oriented: bool = True) -> BoundingRect:
    """The bounding rectangle of a cell mask, covering the cells' full squares."""
    points = cell_corner_points(mask, grid)
    return min_area_rect(points) if oriented else axis_aligned_rect(points)

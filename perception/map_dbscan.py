"""Map-aware DBSCAN (the thesis' Algorithm 2) with a vectorised Bresenham line of sight (Algorithm 3).

Usage: ``labels = map_aware_dbscan(points_xy, grid, eps_m=0.8, min_samples=2)``; -1 is noise.

Two points are neighbours when they lie within ``eps_m`` *and* the grid line between them
crosses no occupied cell. Candidate pairs come from a KD-tree; every pair's line is sampled at
once in numpy (one cell per step along the major axis, rounded: the cells Bresenham visits).

Objects rest on furniture, and furniture is occupied in the grid, so the occupied run a line
starts in (the endpoint's own support) and the run it ends in are excused; any occupied cell
between free stretches blocks. Cells in ``walls`` (optional) always block, so a line from an
object on a counter that stands against a wall still cannot pass through that wall.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from executive.messages import OccupancyGrid

NOISE = -1
_PAIR_CHUNK = 200_000  # pairs per line-of-sight batch: bounds memory at (chunk x steps) cells


def _cells(grid: OccupancyGrid, points_xy: np.ndarray) -> np.ndarray:
    cols = np.floor((points_xy[:, 0] - grid.origin_m[0]) / grid.resolution_m).astype(np.int64)
    rows = np.floor((points_xy[:, 1] - grid.origin_m[1]) / grid.resolution_m).astype(np.int64)
    return np.stack([rows, cols], axis=1)


def line_of_sight(
    grid: OccupancyGrid,
    a_xy: np.ndarray,
    b_xy: np.ndarray,
    *,
    walls: np.ndarray | None = None,
) -> np.ndarray:
    """For each pair (a[i], b[i]): True when the cell line between them is unobstructed.

    A line that leaves the grid is obstructed.
    """
    a_xy = np.atleast_2d(np.asarray(a_xy, dtype=float))[:, :2]
    b_xy = np.atleast_2d(np.asarray(b_xy, dtype=float))[:, :2]
    if a_xy.shape != b_xy.shape:
        raise ValueError(f"a and b must have the same shape, got {a_xy.shape} and {b_xy.shape}")
    if len(a_xy) == 0:
        return np.zeros(0, dtype=bool)
    occupied = np.asarray(grid.occupied, dtype=bool)
    if walls is not None and walls.shape != occupied.shape:
        raise ValueError(f"walls has shape {walls.shape}, expected {occupied.shape}")
    out = np.empty(len(a_xy), dtype=bool)
    for start in range(0, len(a_xy), _PAIR_CHUNK):
        stop = min(start + _PAIR_CHUNK, len(a_xy))
        out[start:stop] = _line_of_sight_cells(
            occupied, walls, _cells(grid, a_xy[start:stop]), _cells(grid, b_xy[start:stop])
        )
    return out


def _line_of_sight_cells(
    occupied: np.ndarray, walls: np.ndarray | None, ca: np.ndarray, cb: np.ndarray
) -> np.ndarray:
    n_rows, n_cols = occupied.shape
    delta = cb - ca
    steps = np.abs(delta).max(axis=1)  # Bresenham visits steps + 1 cells
    width = int(steps.max()) + 1
    j = np.minimum(np.arange(width)[None, :], steps[:, None])  # repeat the end cell past the end
    t = j / np.maximum(steps, 1)[:, None]
    rows = np.rint(ca[:, 0:1] + t * delta[:, 0:1]).astype(np.int64)
    cols = np.rint(ca[:, 1:2] + t * delta[:, 1:2]).astype(np.int64)
    inside = (rows >= 0) & (rows < n_rows) & (cols >= 0) & (cols < n_cols)
    ok = inside.all(axis=1)
    rows = np.clip(rows, 0, n_rows - 1)
    cols = np.clip(cols, 0, n_cols - 1)
    occ = occupied[rows, cols]
    free = ~occ
    any_free = free.any(axis=1)
    first_free = np.argmax(free, axis=1)
    last_free = width - 1 - np.argmax(free[:, ::-1], axis=1)
    idx = np.arange(width)[None, :]
    between = (idx >= first_free[:, None]) & (idx <= last_free[:, None]) & any_free[:, None]
    blocked = (occ & between).any(axis=1)
    if walls is not None:
        blocked |= walls[rows, cols].any(axis=1)
    return ok & ~blocked


def neighbour_pairs(
    points_xy: np.ndarray,
    grid: OccupancyGrid | None,
    *,
    eps_m: float,
    walls: np.ndarray | None = None,
) -> np.ndarray:
    """(P, 2) index pairs i < j within ``eps_m`` that see each other on the grid."""
    pts = np.asarray(points_xy, dtype=float)[:, :2]
    pairs = cKDTree(pts).query_pairs(eps_m, output_type="ndarray")
    if grid is None or len(pairs) == 0:
        return pairs.reshape(-1, 2)
    visible = line_of_sight(grid, pts[pairs[:, 0]], pts[pairs[:, 1]], walls=walls)
    return pairs[visible]


def map_aware_dbscan(
    points_xy: np.ndarray,
    grid: OccupancyGrid | None,
    *,
    eps_m: float = 0.8,
    min_samples: int = 2,
    walls: np.ndarray | None = None,
) -> np.ndarray:
    """Cluster labels 0..K-1 per point (-1 for noise), DBSCAN with line-of-sight neighbours.

    ``min_samples`` counts the point itself, as in the usual DBSCAN. With ``grid`` None this is
    plain DBSCAN. Border points reachable from two clusters join the one with the lower label.
    """
    if not eps_m > 0.0:
        raise ValueError(f"eps_m must be > 0, got {eps_m}")
    if min_samples < 1:
        raise ValueError(f"min_samples must be >= 1, got {min_samples}")
    pts = np.asarray(points_xy, dtype=float)
    if pts.ndim != 2 or pts.shape[1] < 2:
        raise ValueError(f"points must be an (N, 2) array, got shape {pts.shape}")
    n = len(pts)
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    pairs = neighbour_pairs(pts, grid, eps_m=eps_m, walls=walls)
    degree = np.bincount(pairs.ravel(), minlength=n) + 1  # a point is its own neighbour
    core = degree >= min_samples
    labels = np.full(n, NOISE, dtype=np.int64)
    if not core.any():
        return labels
    core_pairs = pairs[core[pairs[:, 0]] & core[pairs[:, 1]]]
    core_index = np.flatnonzero(core)
    remap = np.full(n, -1, dtype=np.int64)
    remap[core_index] = np.arange(len(core_index))
    m = len(core_index)
    graph = coo_matrix(
        (np.ones(len(core_pairs)), (remap[core_pairs[:, 0]], remap[core_pairs[:, 1]])), shape=(m, m)
    )
    _, component = connected_components(graph, directed=False)
    # Number clusters in order of their first core point, so labels are stable.
    _, first = np.unique(component, return_index=True)
    order = np.argsort(np.argsort(first))
    labels[core_index] = order[component]
    # Border points: a non-core point with a core neighbour takes that neighbour's cluster.
    border = np.concatenate([pairs, pairs[:, ::-1]])
    border = border[~core[border[:, 0]] & core[border[:, 1]]]
    if len(border):
        candidate = labels[border[:, 1]]
        best = np.full(n, np.iinfo(np.int64).max)
        np.minimum.at(best, border[:, 0], candidate)
        assigned = best < np.iinfo(np.int64).max
        labels[assigned] = best[assigned]
    return labels

"""A 2-D occupancy grid ray-cast straight down through a MuJoCo scene.

Usage: ``grid = raycast_occupancy(model, data, Rect(0, 0, 20, 15), 0.05)``.

This stands in for the SLAM map: a cell is occupied when something the base could collide with
(not the floor, not the robot) fills any part of the height band ``[min_obstacle_height_m,
max_obstacle_height_m]`` above it. Table tops count, since the base cannot drive under them.
Only cells under some geom's bounding box are ray-cast; each gets ``samples_per_cell**2`` rays
from one ``mj_multiRay`` call. Transparent (alpha 0) collision geoms are made visible to the rays
for the duration of the call; visual-only geoms that are visible count too.
"""

from __future__ import annotations

import logging
import math

import mujoco
import numpy as np

from executive.messages import OccupancyGrid, Rect

logger = logging.getLogger(__name__)

_MAX_RECASTS = 8


def raycast_occupancy(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    bounds: Rect,
    resolution_m: float = 0.05,
    *,
    samples_per_cell: int = 2,
    exclude_geom_groups: tuple[int, ...] = (2,),
    min_obstacle_height_m: float = 0.03,
    max_obstacle_height_m: float = 2.0,
) -> OccupancyGrid:
    """Occupancy of ``bounds`` at ``resolution_m``; ``data`` gets its kinematics recomputed."""
    if not resolution_m > 0.0:
        raise ValueError(f"resolution_m must be > 0, got {resolution_m}")
    if samples_per_cell < 1:
        raise ValueError(f"samples_per_cell must be >= 1, got {samples_per_cell}")
    if not 0.0 <= min_obstacle_height_m < max_obstacle_height_m:
        raise ValueError(
            f"need 0 <= min_obstacle_height_m < max_obstacle_height_m, got "
            f"{min_obstacle_height_m} and {max_obstacle_height_m}"
        )
    if bounds.width_m <= 0.0 or bounds.height_m <= 0.0:
        raise ValueError(f"bounds must have positive width and height, got {bounds}")
    bad_groups = [g for g in exclude_geom_groups if not 0 <= g < 6]
    if bad_groups:
        raise ValueError(f"geom groups are 0..5, got {bad_groups} in exclude_geom_groups")

    cols = int(math.ceil(bounds.width_m / resolution_m - 1e-9))
    rows = int(math.ceil(bounds.height_m / resolution_m - 1e-9))
    origin = (bounds.x_min_m, bounds.y_min_m)
    occupied = np.zeros((rows, cols), dtype=bool)

    mujoco.mj_kinematics(model, data)
    geomgroup = np.ones(6, dtype=np.uint8)
    for g in exclude_geom_groups:
        geomgroup[g] = 0

    aabb_lo, aabb_hi = _world_aabbs(model, data)
    considered = _considered_geoms(model, geomgroup, aabb_lo, aabb_hi, min_obstacle_height_m, max_obstacle_height_m)
    candidates = np.zeros((rows, cols), dtype=bool)
    for g in considered:
        c0 = int(math.floor((aabb_lo[g, 0] - origin[0]) / resolution_m)) - 1
        c1 = int(math.floor((aabb_hi[g, 0] - origin[0]) / resolution_m)) + 1
        r0 = int(math.floor((aabb_lo[g, 1] - origin[1]) / resolution_m)) - 1
        r1 = int(math.floor((aabb_hi[g, 1] - origin[1]) / resolution_m)) + 1
        if c1 < 0 or r1 < 0 or c0 >= cols or r0 >= rows:
            continue
        candidates[max(r0, 0) : min(r1, rows - 1) + 1, max(c0, 0) : min(c1, cols - 1) + 1] = True
    if not considered:
        return OccupancyGrid(occupied=occupied, resolution_m=resolution_m, origin_m=origin)

    top_z = max(float(aabb_hi[considered, 2].max()), max_obstacle_height_m) + 0.1
    k = samples_per_cell
    offsets = ((np.arange(k) + 0.5) / k - 0.5) * resolution_m
    ox, oy = np.meshgrid(offsets, offsets)
    # Fan from above the cell centre to sample points on the floor: the tilt is under half a cell.
    directions = np.stack([ox.ravel(), oy.ravel(), np.full(k * k, -top_z)], axis=1)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    flat_directions = np.ascontiguousarray(directions.ravel())
    n_rays = k * k
    geom_ids = np.zeros(n_rays, dtype=np.int32)
    dists = np.zeros(n_rays, dtype=np.float64)
    point = np.zeros(3, dtype=np.float64)
    one_id = np.zeros(1, dtype=np.int32)
    cutoff = top_z * 1.01 / float(-directions[:, 2].max())
    aabb_zmin = aabb_lo[:, 2]

    # mj_ray ignores geoms with zero alpha; a transparent collision geom still blocks the base.
    hidden = [g for g in considered if model.geom_rgba[g, 3] == 0.0
              and (model.geom_contype[g] or model.geom_conaffinity[g])]
    saved_alpha = model.geom_rgba[hidden, 3].copy()
    model.geom_rgba[hidden, 3] = 1.0
    try:
        for row, col in zip(*np.nonzero(candidates)):
            point[0] = origin[0] + (col + 0.5) * resolution_m
            point[1] = origin[1] + (row + 0.5) * resolution_m
            point[2] = top_z
            mujoco.mj_multiRay(model, data, point, flat_directions, geomgroup, 1, -1,
                               geom_ids, dists, None, n_rays, cutoff)
            hit_z = top_z + dists * directions[:, 2]
            hits = geom_ids >= 0
            if np.any(hits & (hit_z >= min_obstacle_height_m) & (hit_z <= max_obstacle_height_m)):
                occupied[row, col] = True
                continue
            for ray in np.flatnonzero(hits & (hit_z > max_obstacle_height_m)):
                hit = point + dists[ray] * directions[ray]
                if _hit_counts(model, data, hit, directions[ray], int(geom_ids[ray]), geomgroup,
                               aabb_zmin, min_obstacle_height_m, max_obstacle_height_m, one_id):
                    occupied[row, col] = True
                    break
    finally:
        model.geom_rgba[hidden, 3] = saved_alpha
    logger.debug("ray-cast %d of %d cells, %d occupied", int(candidates.sum()), rows * cols, int(occupied.sum()))
    return OccupancyGrid(occupied=occupied, resolution_m=resolution_m, origin_m=origin)


def _hit_counts(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    hit: np.ndarray,
    direction: np.ndarray,
    geom: int,
    geomgroup: np.ndarray,
    aabb_zmin: np.ndarray,
    min_z: float,
    max_z: float,
    one_id: np.ndarray,
) -> bool:
    """Whether the first surface hit (and what lies under overhead geoms) fills the band."""
    for _ in range(_MAX_RECASTS):
        z = float(hit[2])
        if z < min_z:
            return False
        if z <= max_z:
            return True
        # Hit above the band: a tall geom (a wall) reaches down into it; an overhead one
        # (a shelf, a lamp) does not, so look again from just under it.
        if aabb_zmin[geom] <= max_z:
            return True
        below = hit.copy()
        below[2] = aabb_zmin[geom] - 1e-4
        dist = mujoco.mj_ray(model, data, below, direction, geomgroup, 1, -1, one_id)
        geom = int(one_id[0])
        if dist < 0.0 or geom < 0:
            return False
        hit = below + dist * direction
    return False


def _world_aabbs(model: mujoco.MjModel, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned world bounding boxes of every geom, from the local ``geom_aabb``."""
    local = np.asarray(model.geom_aabb).reshape(-1, 6)
    centre_local, half_local = local[:, :3], local[:, 3:]
    rot = np.asarray(data.geom_xmat).reshape(-1, 3, 3)
    centre = np.asarray(data.geom_xpos) + np.einsum("gij,gj->gi", rot, centre_local)
    half = np.einsum("gij,gj->gi", np.abs(rot), half_local)
    return centre - half, centre + half


def _considered_geoms(
    model: mujoco.MjModel,
    geomgroup: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    min_z: float,
    max_z: float,
) -> list[int]:
    out = []
    for g in range(model.ngeom):
        group = int(model.geom_group[g])
        if 0 <= group < 6 and not geomgroup[group]:
            continue
        if int(model.geom_type[g]) == int(mujoco.mjtGeom.mjGEOM_PLANE):
            continue  # the floor; a plane has no finite extent to ray-cast under
        if hi[g, 2] < min_z or not np.all(np.isfinite(lo[g])) or not np.all(np.isfinite(hi[g])):
            continue
        out.append(g)
    return out

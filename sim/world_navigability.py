"""Can the robot get everywhere a command may send it? Checked when a world file is loaded.

A world whose robot starts inside a wall, or with a room the robot's disc can never enter
(no door, or furniture closing the way), is a bad world file: it is reported with the field,
rather than surfacing later as a mission that fails for reasons the user cannot see.

Passages must be at least 0.65 m wide (the robot's 0.55 m footprint and 5 cm either side): the
planner, with its own margins on a 5 cm grid, gets through those, and a robot 0.55 m across
cannot honestly be asked to squeeze through less.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from skimage.draw import polygon as fill_polygon

from executive.messages import Pose2D, Rect
from sim.world_file import (
    ROBOT_RADIUS_M,
    WALL_THICKNESS_M,
    World,
    furniture_corners,
    wall_segments,
)

RESOLUTION_M = 0.025
MIN_PASSAGE_M = 0.65
ROOM_INSET_MARGIN_M = 0.1  # a room counts as reached with the robot this far past its footprint
START_ESCAPE_M = 0.3  # the planner may start from a free cell this close to the robot


@dataclass(frozen=True, slots=True)
class NavigabilityProblem:
    field: str
    message: str


def distance_to_walls_m(world: World, x_m: float, y_m: float) -> float:
    """Distance from a point to the nearest wall face (negative inside a wall)."""
    best = math.inf
    for segment in wall_segments(world):
        (x0, y0), (x1, y1) = segment.start_m, segment.end_m
        dx, dy = x1 - x0, y1 - y0
        length2 = dx * dx + dy * dy
        t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((x_m - x0) * dx + (y_m - y0) * dy) / length2))
        best = min(best, math.hypot(x_m - (x0 + t * dx), y_m - (y0 + t * dy)) - WALL_THICKNESS_M / 2)
    return best


def _raster(world: World, bounds: Rect) -> np.ndarray:
    """Occupied cells (row 0 at the lowest y): walls and furniture footprints."""
    cols = int(math.ceil(bounds.width_m / RESOLUTION_M))
    rows = int(math.ceil(bounds.height_m / RESOLUTION_M))
    occupied = np.zeros((rows, cols), dtype=bool)

    def to_cells(points: list[tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
        xs = np.array([p[0] for p in points])
        ys = np.array([p[1] for p in points])
        return (ys - bounds.y_min_m) / RESOLUTION_M, (xs - bounds.x_min_m) / RESOLUTION_M

    half = WALL_THICKNESS_M / 2
    for segment in wall_segments(world):
        (x0, y0), (x1, y1) = segment.start_m, segment.end_m
        box = [
            (min(x0, x1) - half, min(y0, y1) - half),
            (max(x0, x1) + half, min(y0, y1) - half),
            (max(x0, x1) + half, max(y0, y1) + half),
            (min(x0, x1) - half, max(y0, y1) + half),
        ]
        rr, cc = fill_polygon(*to_cells(box), shape=occupied.shape)
        occupied[rr, cc] = True
    for item in world.furniture:
        rr, cc = fill_polygon(*to_cells(furniture_corners(item)), shape=occupied.shape)
        occupied[rr, cc] = True
    return occupied


def navigability_problems(world: World, *, robot_radius_m: float = ROBOT_RADIUS_M) -> list[NavigabilityProblem]:
    """What stops the robot's disc from reaching each room from its start; empty when all is well."""
    start = world.robot_start
    wall_gap = distance_to_walls_m(world, start.x_m, start.y_m)
    if wall_gap < robot_radius_m:
        where = "inside a wall" if wall_gap < 0 else f"{wall_gap:.2f} m from a wall"
        return [
            NavigabilityProblem(
                "robot.start",
                f"({start.x_m:g}, {start.y_m:g}) is {where}; the robot needs {robot_radius_m} m "
                "of clearance around its centre",
            )
        ]
    outer = world.bounds()
    pad = 0.2
    bounds = Rect(outer.x_min_m - pad, outer.y_min_m - pad, outer.x_max_m + pad, outer.y_max_m + pad)
    occupied = _raster(world, bounds)
    clearance_m = ndimage.distance_transform_edt(~occupied) * RESOLUTION_M
    # Half a cell of tolerance: the raster must not reject what the exact geometry allows.
    fits = clearance_m >= MIN_PASSAGE_M / 2 - RESOLUTION_M / 2
    components, _ = ndimage.label(fits, structure=np.ones((3, 3), dtype=bool))
    xs = bounds.x_min_m + (np.arange(occupied.shape[1]) + 0.5) * RESOLUTION_M
    ys = bounds.y_min_m + (np.arange(occupied.shape[0]) + 0.5) * RESOLUTION_M
    start_component = _start_component(components, xs, ys, start)
    if start_component == 0:
        return [
            NavigabilityProblem(
                "robot.start",
                f"({start.x_m:g}, {start.y_m:g}) is hemmed in: no {MIN_PASSAGE_M} m wide free "
                f"space within {START_ESCAPE_M} m of it",
            )
        ]
    reachable = components == start_component
    problems: list[NavigabilityProblem] = []
    for index, room in enumerate(world.rooms):
        inset = robot_radius_m + ROOM_INSET_MARGIN_M  # well inside, not in a doorway pocket
        col = (xs >= room.rect.x_min_m + inset) & (xs <= room.rect.x_max_m - inset)
        row = (ys >= room.rect.y_min_m + inset) & (ys <= room.rect.y_max_m - inset)
        if reachable[np.ix_(row, col)].any():
            continue
        doors = [d for d in world.doors if room.id in d.rooms]
        if not doors:
            why = "it has no door"
        elif not fits[np.ix_(row, col)].any():
            why = "furniture leaves no free spot for the robot inside it"
        else:
            near = sorted(
                {
                    f.id
                    for f in world.furniture
                    for d in doors
                    if math.dist((f.pose.x_m, f.pose.y_m), d.center_m) < 1.5 + max(f.size_m[:2]) / 2
                }
            )
            blockers = f" (furniture near its doors: {', '.join(near)})" if near else ""
            why = f"every way in is narrower than {MIN_PASSAGE_M} m{blockers}"
        problems.append(
            NavigabilityProblem(
                f"rooms[{index}]",
                f"the robot cannot get into room {room.id!r} from robot.start: {why}",
            )
        )
    return problems


def _start_component(components: np.ndarray, xs: np.ndarray, ys: np.ndarray, start: Pose2D) -> int:
    """The free-space component the robot starts in (or can step into, as the planner does)."""
    near_x = np.flatnonzero(np.abs(xs - start.x_m) <= START_ESCAPE_M)
    near_y = np.flatnonzero(np.abs(ys - start.y_m) <= START_ESCAPE_M)
    if not len(near_x) or not len(near_y):
        return 0
    window = components[np.ix_(near_y, near_x)]
    distance = np.hypot(xs[near_x][None, :] - start.x_m, ys[near_y][:, None] - start.y_m)
    candidates = (window > 0) & (distance <= START_ESCAPE_M)
    if not candidates.any():
        return 0
    i, j = np.unravel_index(int(np.argmin(np.where(candidates, distance, np.inf))), distance.shape)
    return int(window[i, j])

"""Base goal poses that are free, reachable and sensible: inside a room, or beside furniture.

Usage: ``GridGoalPoseSelector(planner).pose_in_room(room_rect, start)``.

One search from the start (``GridPlanner.reachable_cost``) scores every candidate, so choosing
among hundreds of cells costs one planning call. Candidates are never lethal (the robot's
footprint clear of every mapped obstacle) and never inside a furniture footprint.
"""

from __future__ import annotations

import math

import numpy as np

from executive.messages import Place, Pose2D, Rect
from perception.occupancy.costmap import Costmap
from perception.occupancy.planner import GridPlanner
from perception.room_segmentation import thin_walls


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


class GridGoalPoseSelector:
    """Implements ``executive.protocols.GoalPoseSelector`` on a ``GridPlanner``'s costmap."""

    def __init__(
        self,
        planner: GridPlanner,
        *,
        room_edge_margin_m: float = 0.1,
        clearance_cap_m: float = 0.6,
        centre_weight_per_m: float = 0.05,
        cost_weight: float = 0.005,
        standoff_margins_m: tuple[float, ...] = (0.1, 0.2, 0.3),
        offsets_per_side: int = 5,
        side_offset_weight_per_m: float = 0.5,
    ) -> None:
        if offsets_per_side < 1:
            raise ValueError(f"offsets_per_side must be >= 1, got {offsets_per_side}")
        if not standoff_margins_m or min(standoff_margins_m) < 0.0:
            raise ValueError(f"standoff_margins_m must be non-empty and >= 0, got {standoff_margins_m}")
        self.planner = planner
        grid = planner.costmap.grid
        walls_x, walls_y = thin_walls(grid.occupied, grid.resolution_m)
        # Walls block the view of furniture; chairs and low clutter in between do not.
        self.walls = walls_x | walls_y
        self.room_edge_margin_m = room_edge_margin_m
        self.clearance_cap_m = clearance_cap_m
        self.centre_weight_per_m = centre_weight_per_m
        self.cost_weight = cost_weight
        self.standoff_margins_m = tuple(standoff_margins_m)
        self.offsets_per_side = offsets_per_side
        self.side_offset_weight_per_m = side_offset_weight_per_m

    # ------------------------------------------------------------------ rooms

    def pose_in_room(self, room: Rect, start: Pose2D) -> Pose2D | None:
        """The reachable free cell well inside ``room`` with the best clearance/centre/cost score.

        Cells must lie at least robot radius + ``room_edge_margin_m`` inside the room's rectangle,
        falling back to the robot radius (the whole footprint inside the room) when nothing
        reachable is that far in — never to a pose on the door threshold, which would be a
        success in name only. Yaw faces the room
        centre, or the travel direction when the pose is at the centre.
        """
        cm = self.planner.costmap
        reach = self.planner.reachable_cost(start)
        grid = cm.grid
        rows, cols = grid.shape
        xs = grid.origin_m[0] + (np.arange(cols) + 0.5) * grid.resolution_m
        ys = grid.origin_m[1] + (np.arange(rows) + 0.5) * grid.resolution_m
        cx, cy = room.center
        for margin in (cm.robot_radius_m + self.room_edge_margin_m, cm.robot_radius_m):
            col_ok = (xs >= room.x_min_m + margin) & (xs <= room.x_max_m - margin)
            row_ok = (ys >= room.y_min_m + margin) & (ys <= room.y_max_m - margin)
            if not col_ok.any() or not row_ok.any():
                continue
            r_idx = np.flatnonzero(row_ok)
            c_idx = np.flatnonzero(col_ok)
            sub = np.ix_(r_idx, c_idx)
            costs = reach[sub]
            ok = np.isfinite(costs) & ~cm.lethal[sub]
            if not ok.any():
                continue
            clearance = np.minimum(cm.clearance_m[sub], self.clearance_cap_m)
            dx = xs[c_idx][None, :] - cx
            dy = ys[r_idx][:, None] - cy
            score = (
                clearance
                - self.centre_weight_per_m * np.hypot(dx, dy)
                - self.cost_weight * np.where(ok, costs, 0.0)
            )
            score = np.where(ok, score, -math.inf)
            i, j = np.unravel_index(int(np.argmax(score)), score.shape)
            x, y = float(xs[c_idx[j]]), float(ys[r_idx[i]])
            if math.hypot(cx - x, cy - y) > 0.3:
                yaw = math.atan2(cy - y, cx - x)
            elif math.hypot(x - start.x_m, y - start.y_m) > 1e-6:
                yaw = math.atan2(y - start.y_m, x - start.x_m)
            else:
                yaw = start.yaw_rad
            return Pose2D(x, y, yaw)
        return None

    # ------------------------------------------------------------------ furniture

    def pose_beside(self, furniture: Place, start: Pose2D) -> Pose2D | None:
        """A reachable free pose at a standoff from one side of ``furniture``, facing it.

        Standoff = robot radius + the first of ``standoff_margins_m`` that yields any free,
        reachable candidate (further out only when clutter blocks the nearer ring). Chosen by
        path cost, then closeness to the middle of the side.
        """
        cm = self.planner.costmap
        reach = self.planner.reachable_cost(start)
        for margin in self.standoff_margins_m:
            best: tuple[float, Pose2D] | None = None
            for pose, offset_m in self.candidates_beside(furniture, standoff_margin_m=margin):
                cell = cm.cell_of(pose.x_m, pose.y_m)
                if cell is None or cm.lethal[cell] or not math.isfinite(reach[cell]):
                    continue
                if _inside_footprint(furniture, pose.x_m, pose.y_m):
                    continue
                if not _faces_unobstructed(cm, self.walls, furniture, pose):
                    continue  # e.g. beside the furniture but on the far side of a wall
                score = float(reach[cell]) + self.side_offset_weight_per_m * abs(offset_m)
                if best is None or score < best[0]:
                    best = (score, pose)
            if best is not None:
                return best[1]
        return None

    def views_of(self, furniture: Place, start: Pose2D) -> list[Pose2D]:
        """The best free, reachable pose beside each side of ``furniture`` (facing it, no wall in
        between), cheapest path first: the views a local search walks through."""
        cm = self.planner.costmap
        reach = self.planner.reachable_cost(start)
        best_per_side: dict[int, tuple[float, Pose2D]] = {}
        for margin in self.standoff_margins_m:
            found: dict[int, tuple[float, Pose2D]] = {}
            for pose, offset_m in self.candidates_beside(furniture, standoff_margin_m=margin):
                side = round(pose.yaw_rad / (math.pi / 2.0)) % 4  # each side faces its own way
                if side in best_per_side:
                    continue  # a nearer ring already gave this side a view
                cell = cm.cell_of(pose.x_m, pose.y_m)
                if cell is None or cm.lethal[cell] or not math.isfinite(reach[cell]):
                    continue
                if _inside_footprint(furniture, pose.x_m, pose.y_m) or not _faces_unobstructed(cm, self.walls, furniture, pose):
                    continue
                score = float(reach[cell]) + self.side_offset_weight_per_m * abs(offset_m)
                if side not in found or score < found[side][0]:
                    found[side] = (score, pose)
            best_per_side.update(found)
        return [pose for _, pose in sorted(best_per_side.values(), key=lambda item: item[0])]

    def poses_around(
        self, point_xy: tuple[float, float], start: Pose2D, *, radii_m: tuple[float, ...] = (0.5, 0.6, 0.7),
        headings: int = 24,
    ) -> list[tuple[Pose2D, float]]:
        """Free poses reachable from ``start`` on rings around a point, each facing it, with the
        path cost to it, cheapest first; none with a wall between it and the point. For choosing
        where the base stands to reach or see an object (the caller filters by arm and view)."""
        cm = self.planner.costmap
        reach = self.planner.reachable_cost(start)
        px, py = point_xy
        out: list[tuple[Pose2D, float]] = []
        for radius in radii_m:
            for k in range(headings):
                angle = math.tau * k / headings
                x, y = px + radius * math.cos(angle), py + radius * math.sin(angle)
                cell = cm.cell_of(x, y)
                if cell is None or cm.lethal[cell] or not math.isfinite(reach[cell]):
                    continue
                if not self._sees(x, y, px, py):
                    continue
                out.append((Pose2D(x, y, _wrap(angle + math.pi)), float(reach[cell])))
        return sorted(out, key=lambda item: item[1])

    def _sees(self, x0: float, y0: float, x1: float, y1: float) -> bool:
        """No thin wall cell on the straight line between two points (furniture may be between)."""
        cm = self.planner.costmap
        distance = math.hypot(x1 - x0, y1 - y0)
        steps = max(1, int(distance / (cm.grid.resolution_m / 2.0)))
        for i in range(1, steps):
            cell = cm.cell_of(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps)
            if cell is None or self.walls[cell]:
                return False
        return True

    def candidates_beside(
        self, furniture: Place, *, standoff_margin_m: float | None = None
    ) -> list[tuple[Pose2D, float]]:
        """Every candidate pose around the footprint, with its offset from the side's middle."""
        cx, cy, yaw, length, width = _footprint(furniture)
        margin = self.standoff_margins_m[0] if standoff_margin_m is None else standoff_margin_m
        standoff = self.planner.costmap.robot_radius_m + margin
        c, s = math.cos(yaw), math.sin(yaw)
        out: list[tuple[Pose2D, float]] = []
        # (normal in the furniture frame, half extent along the normal, half length of the side)
        sides = (
            ((1.0, 0.0), length / 2.0, width / 2.0),
            ((-1.0, 0.0), length / 2.0, width / 2.0),
            ((0.0, 1.0), width / 2.0, length / 2.0),
            ((0.0, -1.0), width / 2.0, length / 2.0),
        )
        for (nx, ny), half_depth, half_side in sides:
            span = max(0.0, half_side - 0.1)
            n = self.offsets_per_side if span > 0.0 else 1
            for t in np.linspace(-span, span, n) if n > 1 else (0.0,):
                # Local point: along the normal at the standoff, offset t along the side.
                lx = nx * (half_depth + standoff) + (-ny) * t
                ly = ny * (half_depth + standoff) + nx * t
                x = cx + c * lx - s * ly
                y = cy + s * lx + c * ly
                facing = _wrap(yaw + math.atan2(-ny, -nx))
                out.append((Pose2D(x, y, facing), float(t)))
        return out


def _footprint(furniture: Place) -> tuple[float, float, float, float, float]:
    """Centre, yaw, length (along yaw) and width of the furniture's oriented footprint.

    Falls back to the axis-aligned ``rect`` when the pose or size is missing.
    """
    if furniture.pose is not None and furniture.size_m is not None:
        return (furniture.pose.x_m, furniture.pose.y_m, furniture.pose.yaw_rad,
                float(furniture.size_m[0]), float(furniture.size_m[1]))
    cx, cy = furniture.rect.center
    return cx, cy, 0.0, furniture.rect.width_m, furniture.rect.height_m


def _inside_footprint(furniture: Place, x: float, y: float, grow_m: float = 0.0) -> bool:
    cx, cy, yaw, length, width = _footprint(furniture)
    dx, dy = x - cx, y - cy
    c, s = math.cos(yaw), math.sin(yaw)
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return abs(lx) <= length / 2.0 + grow_m and abs(ly) <= width / 2.0 + grow_m


# Cells this close to the furniture are its own (the ray-cast grid rounds footprints outwards).
_OWN_CELLS_M = 0.06


def _faces_unobstructed(cm: Costmap, walls: np.ndarray, furniture: Place, pose: Pose2D) -> bool:
    """No wall lies on the way from the pose to the side of the furniture it faces."""
    cx, cy, yaw, length, width = _footprint(furniture)
    # Walk along the facing direction from the pose until inside the grown footprint.
    dx, dy = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    step = cm.grid.resolution_m / 4.0
    reach = math.hypot(length, width) + 1.0
    for i in range(1, int(reach / step)):
        x, y = pose.x_m + dx * i * step, pose.y_m + dy * i * step
        if _inside_footprint(furniture, x, y, grow_m=_OWN_CELLS_M):
            return True
        cell = cm.cell_of(x, y)
        if cell is None or walls[cell]:
            return False
    return False

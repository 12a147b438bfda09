"""Global path planning on a costmap: a compiled minimum-cost search, then line-of-sight smoothing.

Usage: ``GridPlanner(Costmap.from_grid(grid)).plan(start, goal)`` -> ``PlanResult``.

The search is ``skimage.graph.MCP_Geometric`` over the costmap's cost array (8-connected, step
cost = mean of the two cells' costs times the step length in metres). Lethal cells cost inf, a barrier.
The cell path is then shortcut wherever a straight line keeps at least as much clearance as the
search path had there (up to ``smoothing_margin_m`` beyond the robot radius), and densified so
consecutive waypoints are at most ``max_waypoint_spacing_m`` apart.

``mark_obstacle(x, y, r)`` adds an obstacle the map does not show (where the base got stuck) to an
obstacle layer over the static costmap; every later plan, travel cost and goal pose goes around
it. ``clear_obstacles()`` forgets the layer.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np
from skimage.graph import MCP_Geometric

from executive.messages import NavFailure, Path2D, PlanResult, Pose2D
from perception.occupancy.costmap import Costmap

logger = logging.getLogger(__name__)

Cell = tuple[int, int]


@dataclass(frozen=True, slots=True)
class MarkedObstacle:
    x_m: float
    y_m: float
    radius_m: float


class GridPlanner:
    """Implements ``executive.protocols.PathPlanner`` over a static costmap and its obstacle layer."""

    def __init__(
        self,
        costmap: Costmap,
        *,
        start_escape_m: float = 0.3,
        smoothing_margin_m: float = 0.1,
        max_waypoint_spacing_m: float = 0.5,
    ) -> None:
        if start_escape_m < 0.0:
            raise ValueError(f"start_escape_m must be >= 0, got {start_escape_m}")
        if smoothing_margin_m < 0.0:
            raise ValueError(f"smoothing_margin_m must be >= 0, got {smoothing_margin_m}")
        if not max_waypoint_spacing_m > 0.0:
            raise ValueError(f"max_waypoint_spacing_m must be > 0, got {max_waypoint_spacing_m}")
        self.costmap = costmap
        self.static_costmap = costmap
        self.marked: list[MarkedObstacle] = []
        self.start_escape_m = start_escape_m
        self.smoothing_margin_m = smoothing_margin_m
        self.max_waypoint_spacing_m = max_waypoint_spacing_m
        self._mcp = MCP_Geometric(np.array(costmap.cost), fully_connected=True)

    # ------------------------------------------------------------------ obstacle layer

    def mark_obstacle(self, x_m: float, y_m: float, radius_m: float) -> None:
        """Plan around a disc of obstacle at the point from now on (until ``clear_obstacles``)."""
        self._use(self.costmap.with_obstacle_disc(x_m, y_m, radius_m))
        self.marked.append(MarkedObstacle(float(x_m), float(y_m), float(radius_m)))
        logger.info("obstacle marked at (%.2f, %.2f), radius %.2f m", x_m, y_m, radius_m)

    def clear_obstacles(self) -> None:
        self._use(self.static_costmap)
        self.marked = []

    def _use(self, costmap: Costmap) -> None:
        self.costmap = costmap
        self._mcp = MCP_Geometric(np.array(costmap.cost), fully_connected=True)

    # ------------------------------------------------------------------ public API

    def plan(self, start: Pose2D, goal: Pose2D) -> PlanResult:
        """A smoothed path from the start's xy to the goal's xy (yaws are the caller's business).

        ``cost`` is the search's cost-weighted length in metres (>= the smoothed path length).
        """
        t0 = time.perf_counter()

        def fail(failure: NavFailure, message: str) -> PlanResult:
            logger.debug("plan failed: %s", message)
            return PlanResult(
                path=None, failure=failure, message=message,
                planning_time_s=time.perf_counter() - t0,
            )

        cm = self.costmap
        start_cell = cm.cell_of(start.x_m, start.y_m)
        if start_cell is None:
            return fail(NavFailure.OUT_OF_MAP,
                        f"start ({start.x_m:.2f}, {start.y_m:.2f}) is outside the map {self._extent()}")
        goal_cell = cm.cell_of(goal.x_m, goal.y_m)
        if goal_cell is None:
            return fail(NavFailure.OUT_OF_MAP,
                        f"goal ({goal.x_m:.2f}, {goal.y_m:.2f}) is outside the map {self._extent()}")
        search_start, start_problem = self._search_start(start_cell)
        if search_start is None:
            return fail(NavFailure.START_OCCUPIED,
                        f"start ({start.x_m:.2f}, {start.y_m:.2f}) {start_problem}")
        if cm.lethal[goal_cell]:
            what = "is inside an obstacle" if cm.obstacle[goal_cell] else (
                f"is too close to an obstacle (clearance {cm.clearance_m[goal_cell]:.2f} m "
                f"< robot radius {cm.robot_radius_m:.2f} m)"
            )
            return fail(NavFailure.GOAL_OCCUPIED, f"goal ({goal.x_m:.2f}, {goal.y_m:.2f}) {what}")

        cumulative, _ = self._mcp.find_costs([search_start], [goal_cell])
        total = float(cumulative[goal_cell]) * self.costmap.grid.resolution_m
        if not math.isfinite(total):
            return fail(
                NavFailure.NO_PATH,
                f"no collision-free path from ({start.x_m:.2f}, {start.y_m:.2f}) to "
                f"({goal.x_m:.2f}, {goal.y_m:.2f}): the goal is not connected to the start "
                f"for a robot of radius {cm.robot_radius_m:.2f} m",
            )
        cells = [tuple(int(v) for v in c) for c in self._mcp.traceback(goal_cell)]
        if search_start != start_cell:
            cells.insert(0, start_cell)
        waypoints = self._smooth(cells, start, goal, escaped=search_start != start_cell)
        return PlanResult(
            path=Path2D(waypoints=tuple(waypoints)),
            failure=NavFailure.NONE,
            message="ok" if search_start == start_cell else "ok (start escaped away from an obstacle)",
            cost=total,
            planning_time_s=time.perf_counter() - t0,
        )

    def reachable_cost(self, start: Pose2D) -> np.ndarray:
        """Cumulative cost from ``start`` to every cell; inf where unreachable (or start invalid).

        Costs are cost-weighted metres, the unit of ``PlanResult.cost``: a straight run of
        length L through open space costs L.
        """
        cm = self.costmap
        start_cell = cm.cell_of(start.x_m, start.y_m)
        search_start = None if start_cell is None else self._search_start(start_cell)[0]
        if search_start is None:
            return np.full(cm.shape, math.inf)
        cumulative, _ = self._mcp.find_costs([search_start])
        return np.asarray(cumulative, dtype=float) * cm.grid.resolution_m

    def travel_costs(self, start: Pose2D, goals: list[Pose2D]) -> list[float]:
        """``reachable_cost`` read at each goal's cell (inf off the grid or unreachable)."""
        field = self.reachable_cost(start)
        out = []
        for goal in goals:
            cell = self.costmap.cell_of(goal.x_m, goal.y_m)
            out.append(math.inf if cell is None else float(field[cell]))
        return out

    def search_start_cell(self, start: Pose2D) -> Cell | None:
        """The cell the search starts from (the start's cell, or its escape cell); None if invalid."""
        start_cell = self.costmap.cell_of(start.x_m, start.y_m)
        return None if start_cell is None else self._search_start(start_cell)[0]

    # ------------------------------------------------------------------ internals

    def _extent(self) -> str:
        g = self.costmap.grid
        rows, cols = g.shape
        x0, y0 = g.origin_m
        return f"[{x0:.2f}, {y0:.2f}, {x0 + cols * g.resolution_m:.2f}, {y0 + rows * g.resolution_m:.2f}]"

    def _search_start(self, start_cell: Cell) -> tuple[Cell | None, str]:
        """The start cell, or the nearest non-lethal cell within the escape radius."""
        cm = self.costmap
        if not cm.lethal[start_cell]:
            return start_cell, ""
        if cm.obstacle[start_cell]:
            return None, "is inside an obstacle"
        res = cm.grid.resolution_m
        reach = int(math.ceil(self.start_escape_m / res))
        r0, c0 = start_cell
        rows, cols = cm.shape
        r_lo, r_hi = max(0, r0 - reach), min(rows, r0 + reach + 1)
        c_lo, c_hi = max(0, c0 - reach), min(cols, c0 + reach + 1)
        window = ~cm.lethal[r_lo:r_hi, c_lo:c_hi]
        rr, cc = np.nonzero(window)
        if rr.size:
            d2 = (rr + r_lo - r0) ** 2 + (cc + c_lo - c0) ** 2
            ok = d2 * res * res <= self.start_escape_m ** 2
            if ok.any():
                # Prefer the nearest; among equally near, the one with most clearance.
                clear = cm.clearance_m[rr + r_lo, cc + c_lo]
                order = np.lexsort((-clear[ok], d2[ok]))
                i = np.flatnonzero(ok)[order[0]]
                return (int(rr[i] + r_lo), int(cc[i] + c_lo)), ""
        return None, (
            f"is too close to an obstacle (clearance {cm.clearance_m[start_cell]:.2f} m "
            f"< robot radius {cm.robot_radius_m:.2f} m) and no free cell lies within "
            f"{self.start_escape_m:.2f} m"
        )

    def _smooth(
        self, cells: list[Cell], start: Pose2D, goal: Pose2D, *, escaped: bool
    ) -> list[tuple[float, float]]:
        cm = self.costmap
        grid = cm.grid
        if len(cells) == 1:  # start and goal share a cell
            return _densify([(start.x_m, start.y_m), (goal.x_m, goal.y_m)], self.max_waypoint_spacing_m)
        points = [grid.cell_to_world(r, c) for r, c in cells]
        points[0] = (start.x_m, start.y_m)
        points[-1] = (goal.x_m, goal.y_m)
        rr = np.fromiter((r for r, _ in cells), dtype=np.int64, count=len(cells))
        cc = np.fromiter((c for _, c in cells), dtype=np.int64, count=len(cells))
        path_clearance = np.array(cm.clearance_m[rr, cc], dtype=float)
        wanted = cm.robot_radius_m + self.smoothing_margin_m

        keep = [0]
        i = 0
        first_movable = 1 if escaped else 0  # the escape step from a lethal start stays as is
        n = len(points)
        while i < n - 1:
            if i < first_movable:
                i += 1
                keep.append(i)
                continue
            best = i + 1
            j = i + 2
            while j < n:
                # Never closer to obstacles than the search path was along this stretch.
                needed = max(cm.robot_radius_m, min(wanted, float(path_clearance[i : j + 1].min())))
                # The tolerance may forgive rounding above the radius, never a lethal cell.
                if self._shortcut_is_free(points[i], points[j], max(cm.robot_radius_m, needed - 1e-9)):
                    best = j
                    j += 1
                else:
                    break
            keep.append(best)
            i = best
        smoothed = [points[k] for k in keep]
        return _densify(smoothed, self.max_waypoint_spacing_m)

    def _shortcut_is_free(self, p: tuple[float, float], q: tuple[float, float], clearance_m: float) -> bool:
        """Checked piece by piece as it will be returned (densified), so sampling agrees with users."""
        pieces = _densify([p, q], self.max_waypoint_spacing_m)
        return all(
            self.costmap.segment_is_free(a, b, min_clearance_m=clearance_m) for a, b in zip(pieces, pieces[1:])
        )


def _densify(points: list[tuple[float, float]], spacing_m: float) -> list[tuple[float, float]]:
    out = [points[0]]
    for p, q in zip(points, points[1:]):
        length = math.hypot(q[0] - p[0], q[1] - p[1])
        if length < 1e-9:
            continue
        n = int(math.ceil(length / spacing_m))
        for k in range(1, n):
            t = k / n
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
        out.append(q)
    if len(out) == 1:
        out.append(points[-1])
    return out

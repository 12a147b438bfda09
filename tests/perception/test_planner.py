"""GridPlanner on synthetic houses: doors, walls, failure codes, smoothing, reachability."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from executive.messages import NavFailure, OccupancyGrid, Pose2D, Rect
from executive.protocols import PathPlanner
from perception.occupancy.costmap import Costmap
from perception.occupancy.planner import GridPlanner

RES = 0.05
WIDTH_M, HEIGHT_M = 10.0, 5.0
ROOM_A = Rect(0.0, 0.0, 5.0, 5.0)
ROOM_B = Rect(5.0, 0.0, 10.0, 5.0)
DOOR_Y = 2.5
TABLE = Rect(6.9, 2.1, 8.1, 2.9)  # 1.2 x 0.8 m at the centre of room B


def fill(occ: np.ndarray, x0: float, y0: float, x1: float, y1: float, value: bool = True) -> None:
    """Set cells whose centres lie in the rectangle."""
    rows, cols = occ.shape
    xs = (np.arange(cols) + 0.5) * RES
    ys = (np.arange(rows) + 0.5) * RES
    c = (xs >= x0) & (xs <= x1)
    r = (ys >= y0) & (ys <= y1)
    occ[np.ix_(r, c)] = value


def two_rooms(*, door_width_m: float = 0.9, table: bool = True) -> OccupancyGrid:
    """Rooms A | B joined by a door in a 0.1 m wall at x = 5; outer 0.1 m walls; a table in B."""
    occ = np.zeros((int(round(HEIGHT_M / RES)), int(round(WIDTH_M / RES))), dtype=bool)
    fill(occ, 0.0, 0.0, WIDTH_M, 0.1)
    fill(occ, 0.0, HEIGHT_M - 0.1, WIDTH_M, HEIGHT_M)
    fill(occ, 0.0, 0.0, 0.1, HEIGHT_M)
    fill(occ, WIDTH_M - 0.1, 0.0, WIDTH_M, HEIGHT_M)
    fill(occ, 4.95, 0.0, 5.05, HEIGHT_M)
    if door_width_m > 0.0:
        fill(occ, 4.95, DOOR_Y - door_width_m / 2, 5.05, DOOR_Y + door_width_m / 2, False)
    if table:
        fill(occ, TABLE.x_min_m, TABLE.y_min_m, TABLE.x_max_m, TABLE.y_max_m)
    return OccupancyGrid(occupied=occ, resolution_m=RES, origin_m=(0.0, 0.0))


def planner_for(grid: OccupancyGrid) -> GridPlanner:
    return GridPlanner(Costmap.from_grid(grid, robot_radius_m=0.28))


def assert_path_clear(cm: Costmap, waypoints: tuple[tuple[float, float], ...], skip_first: bool = False) -> None:
    for k, (p, q) in enumerate(zip(waypoints, waypoints[1:])):
        if skip_first and k == 0:
            continue
        assert cm.segment_is_free(p, q), f"segment {k} {p} -> {q} crosses a lethal cell"


def test_planner_satisfies_the_protocol() -> None:
    assert isinstance(planner_for(two_rooms()), PathPlanner)


def test_path_goes_through_the_door_and_avoids_lethal_cells() -> None:
    planner = planner_for(two_rooms())
    start, goal = Pose2D(1.5, 1.0), Pose2D(8.5, 1.0)
    result = planner.plan(start, goal)
    assert result.ok, result.message
    assert result.failure is NavFailure.NONE
    pts = np.asarray(result.path.waypoints)
    assert tuple(pts[0]) == (start.x_m, start.y_m) and tuple(pts[-1]) == (goal.x_m, goal.y_m)
    assert_path_clear(planner.costmap, result.path.waypoints)
    # The crossing of x = 5 happens inside the door opening, near its middle.
    k = int(np.flatnonzero((pts[:-1, 0] < 5.0) & (pts[1:, 0] >= 5.0))[0])
    (x0, y0), (x1, y1) = pts[k], pts[k + 1]
    y_cross = y0 + (5.0 - x0) * (y1 - y0) / (x1 - x0)
    assert abs(y_cross - DOOR_Y) < 0.15
    steps = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    assert steps.max() <= 0.5 + 1e-9
    assert math.isfinite(result.cost) and result.cost >= result.path.length_m
    assert 0.0 < result.planning_time_s < 5.0


def test_smoothing_gives_a_near_straight_line_in_open_space() -> None:
    planner = planner_for(two_rooms())
    result = planner.plan(Pose2D(1.0, 1.0), Pose2D(4.0, 4.0))
    assert result.ok
    assert result.path.length_m == pytest.approx(math.hypot(3.0, 3.0), rel=0.02)


def test_path_keeps_a_margin_from_walls_where_there_is_room() -> None:
    planner = planner_for(two_rooms())
    result = planner.plan(Pose2D(1.5, 1.0), Pose2D(8.5, 1.0))
    cm = planner.costmap
    for p, q in zip(result.path.waypoints, result.path.waypoints[1:]):
        rows, cols = cm.segment_cells(p, q)
        assert cm.clearance_m[rows, cols].min() >= 0.28 + 0.05


def test_start_and_goal_in_the_same_cell_give_a_two_point_path() -> None:
    planner = planner_for(two_rooms())
    result = planner.plan(Pose2D(2.01, 2.01), Pose2D(2.03, 2.04))
    assert result.ok
    assert result.path.waypoints == ((2.01, 2.01), (2.03, 2.04))


def test_narrow_door_gives_no_path() -> None:
    planner = planner_for(two_rooms(door_width_m=0.5))
    result = planner.plan(Pose2D(1.5, 1.0), Pose2D(8.5, 1.0))
    assert not result.ok and result.path is None
    assert result.failure is NavFailure.NO_PATH
    assert "no collision-free path" in result.message


def test_goal_in_a_wall_or_too_close_to_it_is_goal_occupied() -> None:
    planner = planner_for(two_rooms())
    in_wall = planner.plan(Pose2D(1.5, 1.0), Pose2D(5.0, 1.0))
    assert in_wall.failure is NavFailure.GOAL_OCCUPIED and "inside an obstacle" in in_wall.message
    near_wall = planner.plan(Pose2D(1.5, 1.0), Pose2D(4.8, 1.0))
    assert near_wall.failure is NavFailure.GOAL_OCCUPIED and "too close" in near_wall.message


def test_points_outside_the_map_are_out_of_map() -> None:
    planner = planner_for(two_rooms())
    assert planner.plan(Pose2D(1.5, 1.0), Pose2D(12.0, 1.0)).failure is NavFailure.OUT_OF_MAP
    assert planner.plan(Pose2D(-0.5, 1.0), Pose2D(2.0, 1.0)).failure is NavFailure.OUT_OF_MAP


def test_start_hugging_a_wall_escapes_and_still_plans() -> None:
    planner = planner_for(two_rooms())
    start = Pose2D(0.25, 1.0)  # 0.15 m from the wall face: lethal, but not inside the wall
    assert not planner.costmap.is_free(start.x_m, start.y_m)
    result = planner.plan(start, Pose2D(3.0, 3.0))
    assert result.ok, result.message
    assert result.path.waypoints[0] == (0.25, 1.0)
    assert "escaped" in result.message
    assert_path_clear(planner.costmap, result.path.waypoints, skip_first=True)


def test_start_inside_a_wall_is_start_occupied() -> None:
    planner = planner_for(two_rooms())
    result = planner.plan(Pose2D(5.0, 1.0), Pose2D(3.0, 3.0))
    assert result.failure is NavFailure.START_OCCUPIED
    assert "inside an obstacle" in result.message


def test_start_too_far_from_free_space_is_start_occupied() -> None:
    grid = two_rooms()
    occ = grid.occupied.copy()
    fill(occ, 1.0, 1.0, 3.0, 1.1)  # two parallel walls 0.5 m apart: the gap is all lethal
    fill(occ, 1.0, 1.6, 3.0, 1.7)
    planner = planner_for(OccupancyGrid(occupied=occ, resolution_m=RES))
    result = planner.plan(Pose2D(2.0, 1.35), Pose2D(4.0, 4.0))
    assert result.failure is NavFailure.START_OCCUPIED
    assert "no free cell" in result.message


def test_reachable_cost_is_zero_at_start_and_inf_behind_a_closed_wall() -> None:
    planner = planner_for(two_rooms(door_width_m=0.0))
    costs = planner.reachable_cost(Pose2D(2.0, 2.0))
    grid = planner.costmap.grid
    assert costs[grid.world_to_cell(2.0, 2.0)] == 0.0
    assert math.isfinite(costs[grid.world_to_cell(4.0, 4.0)])
    assert math.isinf(costs[grid.world_to_cell(7.0, 1.0)])
    assert np.all(np.isinf(planner.reachable_cost(Pose2D(50.0, 2.0))))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    boxes=st.lists(
        st.tuples(st.floats(0.0, 4.0), st.floats(0.0, 4.0), st.floats(0.1, 1.5), st.floats(0.1, 1.5)),
        max_size=6,
    ),
    ends=st.tuples(*(st.floats(0.05, 3.95) for _ in range(4))),
)
def test_every_plan_found_on_random_clutter_is_collision_free(
    boxes: list[tuple[float, float, float, float]], ends: tuple[float, float, float, float]
) -> None:
    occ = np.zeros((80, 80), dtype=bool)
    for x, y, w, h in boxes:
        fill(occ, x, y, x + w, y + h)
    planner = planner_for(OccupancyGrid(occupied=occ, resolution_m=RES))
    start, goal = Pose2D(ends[0], ends[1]), Pose2D(ends[2], ends[3])
    result = planner.plan(start, goal)
    if result.ok:
        escaped = "escaped" in result.message
        assert_path_clear(planner.costmap, result.path.waypoints, skip_first=escaped)
        assert result.path.waypoints[0] == (start.x_m, start.y_m)
        assert result.path.waypoints[-1] == (goal.x_m, goal.y_m)
    else:
        assert result.failure in {NavFailure.START_OCCUPIED, NavFailure.GOAL_OCCUPIED, NavFailure.NO_PATH}
        assert result.message

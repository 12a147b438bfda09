"""GridGoalPoseSelector: poses inside rooms and beside furniture that are free and reachable."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.messages import OccupancyGrid, Place, Pose2D, Rect
from executive.protocols import GoalPoseSelector
from perception.occupancy.costmap import Costmap
from perception.occupancy.goal_poses import GridGoalPoseSelector, _faces_unobstructed
from perception.occupancy.planner import GridPlanner
from tests.perception.test_planner import RES, ROOM_A, ROOM_B, TABLE, fill, two_rooms

START_A = Pose2D(1.5, 1.0, 0.0)


def selector_for(grid: OccupancyGrid) -> GridGoalPoseSelector:
    return GridGoalPoseSelector(GridPlanner(Costmap.from_grid(grid, robot_radius_m=0.28)))


def table_place(rect: Rect = TABLE, yaw: float = 0.0) -> Place:
    cx, cy = rect.center
    length, width = (rect.width_m, rect.height_m) if yaw == 0.0 else (rect.height_m, rect.width_m)
    return Place(
        kind="furniture", id="table_1", type="table", rect=rect,
        pose=Pose2D(cx, cy, yaw), size_m=(length, width, 0.75), room_id="b",
    )


def wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def test_selector_satisfies_the_protocol() -> None:
    assert isinstance(selector_for(two_rooms()), GoalPoseSelector)


def test_pose_in_an_empty_room_is_near_its_centre() -> None:
    selector = selector_for(two_rooms())
    pose = selector.pose_in_room(ROOM_A, START_A)
    assert pose is not None
    assert math.hypot(pose.x_m - 2.5, pose.y_m - 2.5) < 0.15


def test_pose_in_room_avoids_the_table_at_the_centre_and_stays_well_inside() -> None:
    selector = selector_for(two_rooms())
    cm = selector.planner.costmap
    pose = selector.pose_in_room(ROOM_B, START_A)
    assert pose is not None
    assert ROOM_B.contains(pose.x_m, pose.y_m, margin_m=0.28 + 0.1 - 1e-9)
    assert not TABLE.contains(pose.x_m, pose.y_m)
    assert cm.is_free(pose.x_m, pose.y_m)
    assert cm.clearance_at(pose.x_m, pose.y_m) >= 0.5  # it sought open floor, not a gap
    # Facing into the room: towards the room centre.
    cx, cy = ROOM_B.center
    assert abs(wrap(pose.yaw_rad - math.atan2(cy - pose.y_m, cx - pose.x_m))) < 1e-6
    result = selector.planner.plan(START_A, pose)
    assert result.ok


def test_unreachable_room_and_table_give_none() -> None:
    selector = selector_for(two_rooms(door_width_m=0.5))
    assert selector.pose_in_room(ROOM_B, START_A) is None
    assert selector.pose_beside(table_place(), START_A) is None


def test_pose_beside_faces_the_table_and_is_free_and_outside_it() -> None:
    selector = selector_for(two_rooms())
    cm = selector.planner.costmap
    pose = selector.pose_beside(table_place(), START_A)
    assert pose is not None
    assert cm.is_free(pose.x_m, pose.y_m)
    assert not TABLE.contains(pose.x_m, pose.y_m)
    # The start is west of the table, so the cheapest side is the west one: facing east.
    assert pose.x_m < TABLE.x_min_m
    assert abs(wrap(pose.yaw_rad)) < 1e-6
    assert TABLE.x_min_m - pose.x_m == pytest.approx(0.28 + 0.1, abs=1e-9)
    # A ray along the yaw hits the table.
    ahead = (pose.x_m + 0.5 * math.cos(pose.yaw_rad), pose.y_m + 0.5 * math.sin(pose.yaw_rad))
    assert TABLE.contains(*ahead)


def test_pose_beside_a_rotated_table_is_perpendicular_to_a_side() -> None:
    selector = selector_for(two_rooms())
    cx, cy = TABLE.center
    # The same footprint described as a 0.8 x 1.2 table turned by 90 degrees.
    place = table_place(yaw=math.pi / 2)
    pose = selector.pose_beside(place, START_A)
    assert pose is not None
    assert selector.planner.costmap.is_free(pose.x_m, pose.y_m)
    towards = math.atan2(cy - pose.y_m, cx - pose.x_m)
    side_normals = [wrap(math.pi / 2 + k * math.pi / 2) for k in range(4)]
    assert min(abs(wrap(pose.yaw_rad - n)) for n in side_normals) < 1e-6
    assert abs(wrap(pose.yaw_rad - towards)) < math.pi / 2


def test_pose_beside_a_table_against_a_wall_uses_an_open_side() -> None:
    grid = two_rooms(table=False)
    occ = grid.occupied.copy()
    against = Rect(6.9, 0.1, 8.1, 0.9)  # its south side touches the outer wall
    fill(occ, against.x_min_m, against.y_min_m, against.x_max_m, against.y_max_m)
    selector = selector_for(OccupancyGrid(occupied=occ, resolution_m=RES))
    pose = selector.pose_beside(table_place(against), Pose2D(8.0, 4.0))
    assert pose is not None
    assert pose.y_m > against.y_max_m  # the north side, the only one the start reaches cheaply
    assert abs(wrap(pose.yaw_rad + math.pi / 2)) < 1e-6
    assert selector.planner.costmap.is_free(pose.x_m, pose.y_m)


def test_pose_beside_steps_back_when_chairs_block_the_near_ring() -> None:
    grid = two_rooms()
    occ = grid.occupied.copy()
    # Chair-like blocks 0.15 m off every side: the 0.38 m ring is lethal, 0.58 m is free.
    fill(occ, TABLE.x_min_m - 0.2, TABLE.y_min_m - 0.2, TABLE.x_max_m + 0.2, TABLE.y_max_m + 0.2)
    selector = selector_for(OccupancyGrid(occupied=occ, resolution_m=RES))
    pose = selector.pose_beside(table_place(), START_A)
    assert pose is not None
    assert selector.planner.costmap.is_free(pose.x_m, pose.y_m)
    assert TABLE.x_min_m - pose.x_m == pytest.approx(0.28 + 0.3, abs=1e-9)
    assert abs(wrap(pose.yaw_rad)) < 1e-6


def test_candidates_beside_cover_all_four_sides() -> None:
    selector = selector_for(two_rooms())
    candidates = selector.candidates_beside(table_place())
    cx, cy = TABLE.center
    bearings = {round(wrap(math.atan2(p.y_m - cy, p.x_m - cx)) / (math.pi / 2)) % 4 for p, _ in candidates}
    assert bearings == {0, 1, 2, 3}
    assert all(not TABLE.contains(p.x_m, p.y_m) for p, _ in candidates)
    assert len(candidates) == 4 * selector.offsets_per_side


def test_a_room_filled_with_furniture_gives_none() -> None:
    grid = two_rooms(table=False)
    occ = grid.occupied.copy()
    fill(occ, 5.0, 0.0, 10.0, 5.0)
    occ_open = np.array(occ)
    selector = selector_for(OccupancyGrid(occupied=occ_open, resolution_m=RES))
    assert selector.pose_in_room(ROOM_B, START_A) is None



def test_pose_beside_never_faces_the_furniture_through_a_wall() -> None:
    # A cabinet against the dividing wall, in room B (x > 5).
    cabinet = Rect(5.15, 3.0, 5.75, 3.8)
    grid = two_rooms(table=False)
    occ = grid.occupied.copy()
    fill(occ, cabinet.x_min_m, cabinet.y_min_m, cabinet.x_max_m, cabinet.y_max_m)
    selector = selector_for(OccupancyGrid(occupied=occ, resolution_m=RES))
    cm = selector.planner.costmap
    behind_the_wall = Pose2D(4.5, 3.4, 0.0)  # free, in room A, facing the cabinet
    in_its_room = Pose2D(6.2, 3.4, math.pi)
    assert cm.is_free(behind_the_wall.x_m, behind_the_wall.y_m)
    assert not _faces_unobstructed(cm, selector.walls, table_place(cabinet), behind_the_wall)
    assert _faces_unobstructed(cm, selector.walls, table_place(cabinet), in_its_room)
    pose = selector.pose_beside(table_place(cabinet), START_A)
    assert pose is not None and pose.x_m > 5.05

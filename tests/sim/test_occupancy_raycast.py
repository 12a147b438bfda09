"""Ray-cast occupancy on a small MjSpec scene: walls and tables count; floor and robot do not."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from executive.messages import Rect
from sim.occupancy_raycast import raycast_occupancy

BOUNDS = Rect(0.0, 0.0, 4.0, 3.0)
RES = 0.05
WALL = Rect(1.95, 0.0, 2.05, 3.0)  # 0.1 m thick, 2.5 m tall
TABLE = Rect(2.8, 1.0, 3.6, 2.0)  # top 0.8 x 1.0 m at 0.72-0.75 m on four legs
ROBOT = Rect(0.5, 0.5, 1.0, 1.0)
SHELF = Rect(0.4, 2.0, 1.2, 2.6)  # a shelf at 2.2-2.3 m, above the band
UNDER_SHELF = Rect(0.7, 2.2, 0.9, 2.4)  # a low box under it, hidden from above by the shelf
TILTED_CENTRE = (1.3, 1.8)  # a box rotated 45 degrees about z


def _box(body: mujoco.MjsBody, rect: Rect, z0: float, z1: float, **kwargs: object) -> mujoco.MjsGeom:
    cx, cy = rect.center
    return body.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[rect.width_m / 2, rect.height_m / 2, (z1 - z0) / 2],
        pos=[cx, cy, (z0 + z1) / 2],
        **kwargs,
    )


def build_scene() -> tuple[mujoco.MjModel, mujoco.MjData]:
    spec = mujoco.MjSpec()
    world = spec.worldbody
    world.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[10, 10, 0.1], name="floor")
    _box(world, WALL, 0.0, 2.5, name="wall")
    table = world.add_body(name="table", pos=[0, 0, 0])
    _box(table, TABLE, 0.72, 0.75, name="table_top")
    for x in (TABLE.x_min_m + 0.03, TABLE.x_max_m - 0.03):
        for y in (TABLE.y_min_m + 0.03, TABLE.y_max_m - 0.03):
            _box(table, Rect(x - 0.02, y - 0.02, x + 0.02, y + 0.02), 0.0, 0.72)
    _box(world, SHELF, 2.2, 2.3, name="shelf")
    _box(world, UNDER_SHELF, 0.0, 0.4, name="crate")
    world.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.2, 0.2, 0.2],
        pos=[*TILTED_CENTRE, 0.2], quat=[math.cos(math.pi / 8), 0, 0, math.sin(math.pi / 8)],
    )
    world.add_geom(  # a rug: thinner than the minimum obstacle height
        type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.4, 0.3, 0.005], pos=[1.0, 0.5, 0.005],
    )
    robot = world.add_body(name="robot", pos=[*ROBOT.center, 0.0])
    robot.add_freejoint()
    robot.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.25, 0.25, 0.5], pos=[0, 0, 0.5], group=2)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def cells_in(rect: Rect, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Index arrays of cells whose centres lie strictly inside ``rect``."""
    rows, cols = shape
    xs = (np.arange(cols) + 0.5) * RES
    ys = (np.arange(rows) + 0.5) * RES
    c = np.flatnonzero((xs > rect.x_min_m) & (xs < rect.x_max_m))
    r = np.flatnonzero((ys > rect.y_min_m) & (ys < rect.y_max_m))
    return np.ix_(r, c)


@pytest.fixture(scope="module")
def grid():  # type: ignore[no-untyped-def]
    model, data = build_scene()
    return raycast_occupancy(model, data, BOUNDS, RES)


def test_grid_shape_and_frame(grid) -> None:  # type: ignore[no-untyped-def]
    assert grid.shape == (60, 80)
    assert grid.resolution_m == RES and grid.origin_m == (0.0, 0.0)
    assert grid.occupied.dtype == bool


def test_wall_cells_are_occupied_and_the_floor_is_not(grid) -> None:  # type: ignore[no-untyped-def]
    assert grid.occupied[cells_in(WALL, grid.shape)].all()
    assert grid.occupied[:, 39:41].all()  # x 1.95 .. 2.05
    assert not grid.occupied[:, 37].any() and not grid.occupied[:, 42].any()
    assert not grid.occupied[0:10, 60:80].any()  # open floor in the corner


def test_the_whole_table_footprint_is_occupied(grid) -> None:  # type: ignore[no-untyped-def]
    assert grid.occupied[cells_in(TABLE, grid.shape)].all()
    row, col = grid.world_to_cell(TABLE.x_min_m - 0.1, 1.5)
    assert not grid.occupied[row, col]


def test_the_robot_in_group_2_and_a_thin_rug_do_not_appear(grid) -> None:  # type: ignore[no-untyped-def]
    assert not grid.occupied[cells_in(ROBOT, grid.shape)].any()
    assert not grid.occupied[cells_in(Rect(0.7, 0.3, 1.3, 0.7), grid.shape)].any()


def test_overhead_shelf_is_ignored_but_what_is_under_it_is_seen(grid) -> None:  # type: ignore[no-untyped-def]
    assert grid.occupied[cells_in(UNDER_SHELF, grid.shape)].all()
    row, col = grid.world_to_cell(0.5, 2.1)
    assert not grid.occupied[row, col]


def test_rotated_box_is_a_diamond(grid) -> None:  # type: ignore[no-untyped-def]
    cx, cy = TILTED_CENTRE
    half_diagonal = 0.2 * math.sqrt(2)
    assert grid.occupied[grid.world_to_cell(cx, cy)]
    assert grid.occupied[grid.world_to_cell(cx + half_diagonal - 0.05, cy)]
    assert not grid.occupied[grid.world_to_cell(cx + 0.17, cy + 0.17)]  # a corner of the AABB


def test_including_the_robot_group_shows_the_robot() -> None:
    model, data = build_scene()
    grid = raycast_occupancy(model, data, BOUNDS, RES, exclude_geom_groups=())
    assert grid.occupied[cells_in(ROBOT, grid.shape)].all()


def test_transparent_collision_geoms_count_and_alpha_is_restored() -> None:
    spec = mujoco.MjSpec()
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[5, 5, 0.1])
    ghost = Rect(0.5, 0.5, 1.0, 1.0)
    _box(spec.worldbody, ghost, 0.0, 0.8, rgba=[1, 0, 0, 0])
    model = spec.compile()
    data = mujoco.MjData(model)
    grid = raycast_occupancy(model, data, Rect(0.0, 0.0, 2.0, 2.0), RES)
    assert grid.occupied[cells_in(ghost, grid.shape)].all()
    assert model.geom_rgba[1, 3] == 0.0


def test_bad_arguments_are_rejected() -> None:
    model, data = build_scene()
    with pytest.raises(ValueError, match="resolution_m"):
        raycast_occupancy(model, data, BOUNDS, 0.0)
    with pytest.raises(ValueError, match="geom groups"):
        raycast_occupancy(model, data, BOUNDS, exclude_geom_groups=(7,))
    with pytest.raises(ValueError, match="min_obstacle_height_m"):
        raycast_occupancy(model, data, BOUNDS, min_obstacle_height_m=2.0, max_obstacle_height_m=1.0)

"""The scene builder: every embedded world compiles, steps without warnings and stays put."""

from __future__ import annotations

import functools

import mujoco
import numpy as np
import pytest

from sim.scene_builder import (
    OBJECT_GROUP,
    SCENE_GROUP,
    SceneInfo,
    build_scene,
    build_scene_spec,
)
from sim.world_file import World, load_world, parse_world, wall_segments
from tests.sim.test_world_file import small_world

SETTLE_S = 2.0


@functools.cache
def settled(
    name: str,
) -> tuple[World, mujoco.MjModel, mujoco.MjData, SceneInfo, dict[str, np.ndarray]]:
    world = load_world(name)
    spec, info = build_scene(world)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    start = {name: data.body(name).xpos.copy() for name in info.object_bodies}
    mujoco.mj_step(model, data, nstep=int(round(SETTLE_S / model.opt.timestep)))
    return world, model, data, info, start


def test_options() -> None:
    model = build_scene_spec(parse_world(small_world())).compile()
    assert model.opt.timestep == pytest.approx(0.002)
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert model.opt.enableflags & mujoco.mjtEnableBit.mjENBL_SLEEP
    assert model.vis.quality.shadowsize == 0


def test_names_and_collision_bits() -> None:
    world = parse_world(small_world())
    spec, info = build_scene(world)
    model = spec.compile()
    floor = model.geom("floor")
    assert floor.type == mujoco.mjtGeom.mjGEOM_PLANE
    assert info.wall_geoms == tuple(f"wall_{n}" for n in range(len(wall_segments(world))))
    assert (floor.contype, floor.conaffinity, floor.group) == (1, 1, SCENE_GROUP)
    for name in (*info.wall_geoms, "table_d/top", "table_d/leg_1", "desk_1/top"):
        geom = model.geom(name)
        assert (geom.contype, geom.conaffinity, geom.group) == (1, 3, SCENE_GROUP), name
    for name in ("glass_1/body", "mug_1/handle", "laptop_1/lid"):
        geom = model.geom(name)
        assert (geom.contype, geom.conaffinity, geom.group) == (1, 3, OBJECT_GROUP), name
        assert geom.condim in (3, 4)
    tint = model.geom("floor/kitchen")
    assert (tint.contype, tint.conaffinity) == (0, 0)
    # furniture is static (no joints); each object has one free joint named after it
    assert model.body("table_d").jntnum == 0
    assert model.joint("glass_1").type == mujoco.mjtJoint.mjJNT_FREE
    assert model.body("glass_1").mass == pytest.approx(0.2)
    assert info.object_bodies == ("glass_1", "mug_1", "laptop_1")


def test_walls_cover_the_borders_with_door_gaps() -> None:
    world = parse_world(small_world())
    model = build_scene_spec(world).compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)

    def hits_wall(x: float, y: float) -> bool:
        geomid = np.zeros(1, dtype=np.int32)
        # a horizontal ray at 1 m height, 0.3 m long, across the border at x = 5
        dist = mujoco.mj_ray(model, data, np.array([x - 0.3, y, 1.0]), np.array([1.0, 0, 0]),
                             np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8), 1, -1, geomid)
        return 0 <= dist <= 0.6 and model.geom(geomid[0]).name.startswith("wall_")

    assert hits_wall(5.0, 1.0) and hits_wall(5.0, 3.0) and hits_wall(5.0, 7.0)
    assert not hits_wall(5.0, 2.0)  # door kitchen-hall
    assert not hits_wall(5.0, 6.0)  # door office-hall


def test_furniture_rotates_with_yaw() -> None:
    data = small_world()
    data["furniture"][0]["pose"] = [2.0, 2.0, np.pi / 2]
    model = build_scene_spec(parse_world(data)).compile()
    mjdata = mujoco.MjData(model)
    mujoco.mj_forward(model, mjdata)
    leg = mjdata.geom("table_d/leg_1").xpos  # local (+0.54, +0.344) turned a quarter
    assert leg[:2] == pytest.approx([2.0 - 0.43 * 0.8, 2.0 + 0.45 * 1.2], abs=1e-6)


@pytest.mark.parametrize("name", ["seed_apartment", "large_house"])
def test_embedded_world_settles_without_warnings(name: str) -> None:
    world, model, data, info, start = settled(name)
    assert [int(w.number) for w in data.warning] == [0] * len(data.warning)
    assert np.all(np.isfinite(data.qpos))
    assert len(info.object_bodies) == len(world.objects)
    for obj in world.objects:
        position = data.body(obj.id).xpos
        rest_z = info.object_rest_z_m[obj.id]
        moved_xy = float(np.hypot(*(position[:2] - start[obj.id][:2])))
        assert moved_xy < 0.02, obj.id
        assert abs(position[2] - rest_z) < 0.01, obj.id
        assert position[2] > rest_z - 0.002, obj.id  # not sunk below the support's top


def test_settled_objects_fall_asleep() -> None:
    _, model, data, info, _ = settled("seed_apartment")
    mujoco.mj_step(model, data, nstep=1000)
    awake = [
        n for n in info.object_bodies
        if data.body_awake[model.body(n).id] == mujoco.mjtSleepState.mjS_AWAKE
    ]
    assert len(awake) <= 2, awake

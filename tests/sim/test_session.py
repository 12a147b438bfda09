"""The whole scene with the robot: compiles, steps without warnings, deterministic."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from executive.messages import Path2D
from sim.session import MujocoSession
from sim.world_file import embedded_world_names, load_world


@pytest.mark.parametrize("world_name", embedded_world_names())
def test_world_with_robot_steps_without_warnings(world_name: str) -> None:
    session = MujocoSession(load_world(world_name))
    session.advance(2.0)
    assert session.now_s == pytest.approx(2.0)
    warnings = {mujoco.mjtWarning(i).name: int(w.number) for i, w in enumerate(session.data.warning) if w.number}
    assert warnings == {}
    assert session.robot_contact_steps == 0
    assert session.data.ntree_awake == 1  # only the robot: settled objects sleep


def test_settled_objects_rest_on_their_furniture() -> None:
    world = load_world("seed_apartment")
    session = MujocoSession(world)
    for obj in world.objects:
        z = session.data.body(obj.id).xpos[2]
        support = world.furniture_by_id(obj.support)
        assert z > 0.05 and z < support.size_m[2] + 0.45, obj.id


def drive(session: MujocoSession) -> np.ndarray:
    start = session.base.pose()
    path = Path2D(((start.x_m, start.y_m), (start.x_m, start.y_m + 1.5)))
    goal = session.base.follow(path, start.yaw_rad)
    while not goal.status.done and session.now_s < 30:
        session.advance(0.1)
    return session.data.qpos.copy()


def test_same_world_same_trajectory() -> None:
    world = load_world("seed_apartment")
    assert np.array_equal(drive(MujocoSession(world)), drive(MujocoSession(world)))

"""The robot model compiles into a scene, holds its stow pose and fits its footprint."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from executive.messages import Pose2D
from sim.robot_model import (
    FOOTPRINT_RADIUS_M,
    STOW_POSE,
    RobotNames,
    add_robot,
    add_robot_keyframes,
    base_pose,
    footprint_radius_m,
    stow_ctrl,
)

NAMES = RobotNames()
# A 8 x 4 m room (inner faces at x = -1 and 7, y = -2 and 2) with a free-joint box on the floor.
WALLS: dict[str, tuple[tuple[float, float, float], tuple[float, float, float]]] = {
    "wall_north": ((3.0, 2.05, 0.5), (4.1, 0.05, 0.5)),
    "wall_south": ((3.0, -2.05, 0.5), (4.1, 0.05, 0.5)),
    "wall_west": ((-1.05, 0.0, 0.5), (0.05, 2.0, 0.5)),
    "wall_east": ((7.05, 0.0, 0.5), (0.05, 2.0, 0.5)),
}


def build_test_scene(start: Pose2D = Pose2D(0.0, 0.0, 0.0), *, degree: bool = True) -> mujoco.MjModel:
    spec = mujoco.MjSpec()
    spec.compiler.degree = degree
    spec.option.timestep = 0.002
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    floor = spec.worldbody.add_geom()
    floor.name, floor.type, floor.size = "floor", mujoco.mjtGeom.mjGEOM_PLANE, [10.0, 10.0, 0.1]
    for name, (pos, size) in WALLS.items():
        wall = spec.worldbody.add_geom()
        wall.name, wall.type, wall.pos, wall.size = name, mujoco.mjtGeom.mjGEOM_BOX, list(pos), list(size)
        wall.conaffinity = 1 | 2  # bit 2: the robot collides with it (the floor lacks it)
    box = spec.worldbody.add_body()
    box.name, box.pos = "box", [2.0, 1.5, 0.05]
    box.add_freejoint()
    geom = box.add_geom()
    geom.type, geom.size = mujoco.mjtGeom.mjGEOM_BOX, [0.05, 0.05, 0.05]
    geom.conaffinity = 1 | 2
    add_robot(spec, start)
    add_robot_keyframes(spec)
    return spec.compile()


def reset_to(model: mujoco.MjModel, key: str) -> mujoco.MjData:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(key).id)
    mujoco.mj_forward(model, data)
    return data


def arm_error_rad(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    return max(abs(float(data.joint(j).qpos[0]) - STOW_POSE[j]) for j in NAMES.arm_joints)


def test_compiles_and_steps_five_seconds_without_warnings_holding_stow() -> None:
    model = build_test_scene()
    data = reset_to(model, "stow")
    worst = 0.0
    for step in range(2500):
        # Accelerate the base back and forth; the arm must hold against the inertial load.
        data.actuator("base_x_vel").ctrl[0] = 0.6 if (step // 500) % 2 == 0 else -0.6
        data.actuator("base_yaw_vel").ctrl[0] = 1.0
        mujoco.mj_step(model, data)
        worst = max(worst, arm_error_rad(model, data))
    assert data.time == pytest.approx(5.0)
    assert [int(w.number) for w in data.warning] == [0] * len(data.warning)
    assert worst < 0.05


def test_stow_fits_the_footprint_and_keyframes_exist() -> None:
    model = build_test_scene(Pose2D(1.0, 0.5, 0.7))
    data = reset_to(model, "stow")
    assert footprint_radius_m(model, data) <= FOOTPRINT_RADIUS_M
    assert {model.key(i).name for i in range(model.nkey)} >= {"home", "stow"}
    home = reset_to(model, "home")
    assert footprint_radius_m(model, home) > FOOTPRINT_RADIUS_M  # the ready pose reaches out


def test_footprint_check_catches_an_arm_held_out() -> None:
    model = build_test_scene()
    data = reset_to(model, "stow")
    data.joint("arm_joint_2").qpos[0] = 0.0  # upper arm horizontal, forward
    mujoco.mj_forward(model, data)
    assert footprint_radius_m(model, data) > FOOTPRINT_RADIUS_M


def test_box_geoms_aabb_within_footprint_in_stow() -> None:
    """Axis-aligned boxes in the base frame (round geoms are checked exactly above)."""
    model = build_test_scene(Pose2D(-0.3, 0.4, -2.0))
    data = reset_to(model, "stow")
    base = model.body(NAMES.base_body).id
    base_rot = data.xmat[base].reshape(3, 3)
    for geom_id in range(model.ngeom):
        name = model.geom(geom_id).name
        if not name.startswith("robot/") or model.geom_type[geom_id] != mujoco.mjtGeom.mjGEOM_BOX:
            continue
        rot = np.abs(base_rot.T @ data.geom_xmat[geom_id].reshape(3, 3))
        half = rot @ model.geom_size[geom_id]  # AABB half extents in the base frame
        centre = base_rot.T @ (data.geom_xpos[geom_id] - data.xpos[base])
        lo, hi = centre[:2] - half[:2], centre[:2] + half[:2]
        corners = np.array([[lo[0], lo[1]], [lo[0], hi[1]], [hi[0], lo[1]], [hi[0], hi[1]]])
        assert np.linalg.norm(corners, axis=1).max() <= FOOTPRINT_RADIUS_M, name


@pytest.mark.parametrize("degree", [True, False])
def test_base_joints_read_the_world_pose(degree: bool) -> None:
    start = Pose2D(2.0, -1.0, 2.5)
    model = build_test_scene(start, degree=degree)
    data = reset_to(model, "stow")
    assert base_pose(model, data) == pytest.approx(start)
    base = model.body(NAMES.base_body).id
    forward = data.xmat[base].reshape(3, 3)[:, 0]
    assert math.atan2(forward[1], forward[0]) == pytest.approx(start.yaw_rad)
    assert data.xpos[base][:2] == pytest.approx([start.x_m, start.y_m])
    # Moving the joints moves the body in the world frame by the same amounts.
    data.joint("base_x").qpos[0] += 0.5
    data.joint("base_yaw").qpos[0] = 0.0
    mujoco.mj_forward(model, data)
    assert data.xpos[base][:2] == pytest.approx([2.5, -1.0])
    assert data.xmat[base].reshape(3, 3)[:, 0] == pytest.approx([1.0, 0.0, 0.0])
    assert float(data.joint("arm_joint_3").qpos[0]) == pytest.approx(STOW_POSE["arm_joint_3"])
    assert model.jnt_range[model.joint("arm_joint_3").id] == pytest.approx([-3.0, 3.0])


def test_head_camera_height_and_direction() -> None:
    model = build_test_scene(Pose2D(0.0, 0.0, 1.0))
    data = reset_to(model, "stow")
    cam = model.camera(NAMES.camera).id
    assert 1.2 <= data.cam_xpos[cam][2] <= 1.5
    assert model.cam_fovy[cam] == pytest.approx(58.0)
    look = -data.cam_xmat[cam].reshape(3, 3)[:, 2]
    assert look == pytest.approx([math.cos(1.0), math.sin(1.0), 0.0], abs=1e-9)
    data.joint("head_tilt").qpos[0] = 0.5  # positive tilt looks down
    mujoco.mj_forward(model, data)
    assert (-data.cam_xmat[cam].reshape(3, 3)[:, 2])[2] < -0.4


def test_stow_ctrl_holds_every_position_actuator() -> None:
    model = build_test_scene()
    ctrl = stow_ctrl(model)
    assert ctrl.shape == (model.nu,)
    assert ctrl[model.actuator("arm_joint_2").id] == pytest.approx(STOW_POSE["arm_joint_2"])
    assert all(ctrl[model.actuator(a).id] == 0.0 for a in NAMES.base_actuators)
    data = reset_to(model, "stow")
    assert data.ctrl == pytest.approx(ctrl)


def test_gripper_fingers_move_together() -> None:
    model = build_test_scene()
    data = reset_to(model, "stow")
    data.actuator(NAMES.gripper_actuator).ctrl[0] = 0.04
    for _ in range(500):
        mujoco.mj_step(model, data)
    left = float(data.joint("gripper_left").qpos[0])
    right = float(data.joint("gripper_right").qpos[0])
    assert left == pytest.approx(0.04, abs=3e-3)
    assert right == pytest.approx(left, abs=1e-3)


def test_robot_geoms_collide_with_scene_not_with_themselves() -> None:
    model = build_test_scene()
    for geom_id in range(model.ngeom):
        name = model.geom(geom_id).name
        if name.startswith("robot/"):
            assert model.geom_group[geom_id] == 2, name
            assert (model.geom_contype[geom_id], model.geom_conaffinity[geom_id]) in {(2, 0), (0, 0)}


def test_adding_two_robots_is_an_error() -> None:
    spec = mujoco.MjSpec()
    add_robot(spec, Pose2D(0.0, 0.0))
    with pytest.raises(ValueError, match="already has a body named 'robot'"):
        add_robot(spec, Pose2D(1.0, 0.0))

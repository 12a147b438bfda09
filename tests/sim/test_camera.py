"""The head camera: intrinsics, optical pose, metric depth and class-agnostic instances."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from executive.messages import CameraFrame
from sim.camera import HeadCamera, intrinsics_from_fovy
from sim.robot_model import CAMERA_FOVY_DEG
from sim.session import MujocoSession
from sim.world_file import load_world
from tests.rendered_views import face, place_robot


@pytest.fixture(scope="module")
def session() -> MujocoSession:
    return MujocoSession(load_world("seed_apartment"))


@pytest.fixture(scope="module")
def camera(session: MujocoSession) -> HeadCamera:
    return HeadCamera(session.model, session.data, clock=session)


def test_intrinsics_follow_the_field_of_view() -> None:
    fx, fy, cx, cy = intrinsics_from_fovy(CAMERA_FOVY_DEG, 320, 240)
    assert fy == pytest.approx(120.0 / math.tan(math.radians(29.0)))
    assert fx == fy and (cx, cy) == (159.5, 119.5)


def test_depth_and_pixels_agree_with_ray_casts(session: MujocoSession, camera: HeadCamera) -> None:
    face(session, (8.3, 10.3, 0.75), distance_m=1.3, bearing_rad=math.pi)
    frame = camera.capture()
    assert isinstance(frame, CameraFrame)
    assert frame.rgb.shape == (240, 320, 3) and frame.depth_m.dtype == np.float32
    pose = frame.camera_to_world
    assert np.allclose(pose[:3, :3] @ pose[:3, :3].T, np.eye(3), atol=1e-9)
    geom = np.zeros(1, np.int32)
    not_robot = np.array([1, 1, 0, 1, 1, 1], np.uint8)  # the robot's geoms are group 2
    checked = 0
    for u, v in ((160, 120), (20, 200), (300, 30), (100, 150), (250, 220)):
        ray = pose[:3, :3] @ np.array([(u - frame.cx) / frame.fx, (v - frame.cy) / frame.fy, 1.0])
        hit = mujoco.mj_ray(session.model, session.data, pose[:3, 3], ray, not_robot, 1, -1, geom)
        if hit < 0:
            assert frame.depth_m[v, u] == 0.0
            continue
        # ray has unit optical z, so the ray parameter is the depth along the optical axis
        assert frame.depth_m[v, u] == pytest.approx(hit, abs=2e-3)
        point = pose[:3, 3] + hit * ray
        back = np.linalg.inv(pose) @ np.append(point, 1.0)
        assert frame.fx * back[0] / back[2] + frame.cx == pytest.approx(u, abs=1e-6)
        assert frame.fy * back[1] / back[2] + frame.cy == pytest.approx(v, abs=1e-6)
        checked += 1
    assert checked >= 3


def test_optical_axis_follows_base_yaw_and_tilt(session: MujocoSession, camera: HeadCamera) -> None:
    place_robot(session, 5.0, 4.0, math.pi / 2, 0.0, 0.4)
    pose = camera.capture().camera_to_world
    forward, down = pose[:3, 2], pose[:3, 1]
    assert forward == pytest.approx([0.0, math.cos(0.4), -math.sin(0.4)], abs=1e-6)
    assert down[2] < -0.9  # image rows go down in the world
    assert pose[2, 3] == pytest.approx(1.35, abs=0.03)


def test_instances_are_bodies_not_structure_robot_or_background(
        session: MujocoSession, camera: HeadCamera) -> None:
    face(session, (8.3, 10.3, 0.75), distance_m=1.3, bearing_rad=math.pi)
    frame = camera.capture()
    table = session.model.body("table_a").id
    drill = session.model.body("drill_1").id
    ids = set(np.unique(frame.instances).tolist())
    assert {0, table, drill} <= ids
    assert frame.instances[frame.depth_m == 0.0].max(initial=0) == 0
    # looking steeply down, the robot's own base fills the bottom rows: depth, but instance 0
    place_robot(session, 5.0, 4.0, math.pi / 2, 0.0, 1.3)
    frame = camera.capture()
    bottom = frame.depth_m[-20:, 140:180]
    assert (bottom > 0).all() and (bottom < 1.3).all()
    assert (frame.instances[-20:, 140:180] == 0).all()


def test_nothing_in_view_has_zero_depth(session: MujocoSession, camera: HeadCamera) -> None:
    place_robot(session, 5.0, 4.0, math.pi / 2, 0.0, -0.6)  # up, over the walls: no ceiling
    frame = camera.capture()
    assert (frame.depth_m == 0.0).any()
    assert frame.stamp_s == pytest.approx(session.now_s)


def test_bad_camera_settings_are_rejected(session: MujocoSession) -> None:
    with pytest.raises(ValueError, match="no camera named"):
        HeadCamera(session.model, session.data, camera="nope", clock=session)
    with pytest.raises(ValueError, match="offscreen buffer"):
        HeadCamera(session.model, session.data, width=1280, height=960, clock=session)

"""Pinhole geometry: back-projection, world <-> pixels, point clouds and frustum tests."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.messages import CameraFrame
from perception.camera_geometry import (
    Intrinsics,
    View,
    back_project,
    box_in_view,
    box_view_fraction,
    in_view,
    invert,
    pixel_box,
    pixels_to_world,
    point_cloud,
    project,
    visible_in_depth,
    world_to_pixels,
)

K = Intrinsics(fx=200.0, fy=200.0, cx=159.5, cy=119.5, width=320, height=240)


def looking_north(height_m: float = 1.0) -> np.ndarray:
    """Optical pose of a camera at (0, 0, h) looking along +y: x right = +x, y down = -z."""
    pose = np.eye(4)
    pose[:3, :3] = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
    pose[:3, 3] = (0.0, 0.0, height_m)
    return pose


def flat_frame(depth_m: float = 2.0) -> CameraFrame:
    depth = np.full((240, 320), depth_m, np.float32)
    return CameraFrame(np.zeros((240, 320, 3), np.uint8), depth, None, K.fx, K.fy, K.cx, K.cy,
                       looking_north(), 0.0)


def test_back_projection_is_the_thesis_formula_and_inverts_projection() -> None:
    point = back_project(np.array([259.5]), np.array([19.5]), np.array([2.0]), K)[0]
    assert point == pytest.approx([(259.5 - 159.5) * 2.0 / 200.0, (19.5 - 119.5) * 2.0 / 200.0, 2.0])
    u, v, z = project(point[None], K)
    assert (u[0], v[0], z[0]) == pytest.approx((259.5, 19.5, 2.0))
    assert np.isnan(project(np.array([[0.0, 0.0, -1.0]]), K)[0][0])


def test_pixels_to_world_and_back() -> None:
    frame = flat_frame(2.0)
    world = pixels_to_world(frame, np.array([159, 0]), np.array([119, 239]))
    assert world[0] == pytest.approx([-0.005, 2.0, 1.005])
    u, v, z = world_to_pixels(frame, world)
    assert u == pytest.approx([159, 0]) and v == pytest.approx([119, 239]) and z == pytest.approx(2.0)
    assert np.allclose(invert(frame.camera_to_world) @ frame.camera_to_world, np.eye(4))


def test_point_cloud_stride_mask_and_missing_depth() -> None:
    frame = flat_frame(2.0)
    frame.depth_m[:, :160] = 0.0
    cloud = point_cloud(frame, stride=4)
    assert len(cloud) == (240 // 4) * (160 // 4)
    assert (cloud.pixels[:, 0] >= 160).all() and (cloud.pixels % 4 == 0).all()
    assert cloud.points_m[:, 1] == pytest.approx(2.0)
    mask = np.zeros((240, 320), bool)
    mask[100:110, 200:210] = True
    assert len(point_cloud(frame, mask=mask)) == 100
    with pytest.raises(ValueError):
        point_cloud(frame, stride=0)


def test_frustum() -> None:
    view = View(K, looking_north())
    assert in_view(view, (0.0, 3.0, 1.0))
    assert not in_view(view, (0.0, -3.0, 1.0))  # behind
    half_width = 160 / 200.0 * 3.0
    assert in_view(view, (half_width - 0.05, 3.0, 1.0)) and not in_view(view, (half_width + 0.05, 3.0, 1.0))
    assert not in_view(view, (0.0, 30.0, 1.0), max_depth_m=10.0)
    assert box_in_view(view, (0.0, 3.0, 0.5), (1.0, 1.0, 1.0))
    assert not box_in_view(view, (0.0, -3.0, 0.5), (1.0, 1.0, 1.0))
    straddling = box_view_fraction(view, (half_width, 3.0, 1.0), (1.0, 0.2, 0.2))
    assert 0.2 < straddling < 0.8
    assert box_in_view(view, (half_width, 3.0, 1.0), (1.0, 0.2, 0.2), yaw_rad=math.pi / 2)


def test_occlusion_from_depth_and_pixel_boxes() -> None:
    frame = flat_frame(2.0)
    near, far = (0.0, 1.5, 1.0), (0.0, 3.0, 1.0)
    assert visible_in_depth(frame, np.array([near, far])).tolist() == [True, False]
    assert pixel_box(np.array([[5, 7], [10, 3]]), (320, 240), pad_px=6) == (0, 0, 16, 13)

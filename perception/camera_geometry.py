"""Pinhole geometry for ``CameraFrame``: pixels, depth and the world frame.

Usage::

    cloud = point_cloud(frame, stride=2)              # world points with their pixels
    xyz = pixels_to_world(frame, u, v)                # the thesis' X = (u - cx) Z / fx, ...
    u, v, z = world_to_pixels(frame, points)
    in_view(frame, (2.3, 3.0, 0.75)); box_in_view(frame, center, size, yaw)

Conventions are ``CameraFrame``'s: optical axes (x right, y down, z forward), integer pixel
coordinates at pixel centres, depth along the optical axis (0 = nothing). ``in_view`` and
``box_in_view`` test the frustum only, not occlusion: occlusion needs the depth image, which
``visible_in_depth`` uses.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from executive.messages import CameraFrame


class Intrinsics(NamedTuple):
    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    @staticmethod
    def of(frame: CameraFrame) -> Intrinsics:
        width, height = frame.size
        return Intrinsics(frame.fx, frame.fy, frame.cx, frame.cy, width, height)


class View(NamedTuple):
    """What the frustum tests need: intrinsics and the optical camera-to-world pose."""

    intrinsics: Intrinsics
    camera_to_world: np.ndarray

    @staticmethod
    def of(frame: CameraFrame) -> View:
        return View(Intrinsics.of(frame), frame.camera_to_world)


class PointCloud(NamedTuple):
    """World points (N, 3) and the pixel (u, v) each came from (N, 2, int)."""

    points_m: np.ndarray
    pixels: np.ndarray

    def __len__(self) -> int:
        return int(self.points_m.shape[0])


def _view(view: CameraFrame | View) -> View:
    return View.of(view) if isinstance(view, CameraFrame) else view


# --- camera frame <-> pixels ------------------------------------------------------------------
def back_project(u: np.ndarray, v: np.ndarray, z: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
    """Camera-frame points (N, 3) of pixels (u, v) at depths z."""
    u, v, z = (np.asarray(a, dtype=float) for a in (u, v, z))
    x = (u - intrinsics.cx) * z / intrinsics.fx
    y = (v - intrinsics.cy) * z / intrinsics.fy
    return np.stack(np.broadcast_arrays(x, y, z), axis=-1)


def project(points_cam: np.ndarray, intrinsics: Intrinsics) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(u, v, z) of camera-frame points; u and v are nan where z <= 0 (behind the camera)."""
    pts = np.asarray(points_cam, dtype=float).reshape(-1, 3)
    z = pts[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        safe = np.where(z > 0.0, z, np.nan)
        u = intrinsics.fx * pts[:, 0] / safe + intrinsics.cx
        v = intrinsics.fy * pts[:, 1] / safe + intrinsics.cy
    return u, v, z


# --- frames -----------------------------------------------------------------------------------
def transform(pose: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4x4 rigid transform to points (N, 3)."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    x, y, z = pts[:, 0], pts[:, 1], pts[:, 2]
    out = np.empty_like(pts)
    # Written out per axis: an (N, 3) @ (3, 3) product goes through BLAS and is ~8x slower here.
    for i in range(3):
        out[:, i] = pose[i, 0] * x + pose[i, 1] * y + pose[i, 2] * z + pose[i, 3]
    return out


def invert(pose: np.ndarray) -> np.ndarray:
    """Inverse of a 4x4 rigid transform."""
    inverse = np.eye(4)
    rot_t = pose[:3, :3].T
    inverse[:3, :3] = rot_t
    inverse[:3, 3] = -rot_t @ pose[:3, 3]
    return inverse


def pixels_to_world(frame: CameraFrame, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """World points (N, 3) at integer pixels (u, v) using the frame's depth; nan where no depth."""
    u = np.asarray(u, dtype=int).ravel()
    v = np.asarray(v, dtype=int).ravel()
    z = frame.depth_m[v, u].astype(float)
    points = transform(frame.camera_to_world, back_project(u, v, z, Intrinsics.of(frame)))
    points[z <= 0.0] = np.nan
    return points


def world_to_pixels(view: CameraFrame | View, points_world: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(u, v, depth) of world points (floats; nan u, v behind the camera)."""
    v_ = _view(view)
    return project(transform(invert(v_.camera_to_world), points_world), v_.intrinsics)


def point_cloud(frame: CameraFrame, *, stride: int = 1, mask: np.ndarray | None = None,
                max_depth_m: float | None = None) -> PointCloud:
    """World points of every ``stride``-th pixel (rows and columns) with depth, within ``mask``."""
    if stride < 1:
        raise ValueError(f"point_cloud: stride must be >= 1, got {stride}")
    depth = frame.depth_m[::stride, ::stride]
    valid = depth > 0.0
    if max_depth_m is not None:
        valid &= depth <= max_depth_m
    if mask is not None:
        valid &= mask[::stride, ::stride]
    rows, cols = np.nonzero(valid)
    u, v = cols * stride, rows * stride
    cam = back_project(u, v, depth[rows, cols], Intrinsics.of(frame))
    return PointCloud(transform(frame.camera_to_world, cam), np.stack([u, v], axis=1))


# --- frustum ----------------------------------------------------------------------------------
def in_view_mask(view: CameraFrame | View, points_world: np.ndarray, *, margin_px: float = 0.0,
                 min_depth_m: float = 0.05, max_depth_m: float = np.inf) -> np.ndarray:
    """Per point: inside the image (shrunk by ``margin_px``) and within the depth range."""
    v_ = _view(view)
    u, v, z = world_to_pixels(v_, points_world)
    k = v_.intrinsics
    with np.errstate(invalid="ignore"):
        return ((z >= min_depth_m) & (z <= max_depth_m)
                & (u >= -0.5 + margin_px) & (u <= k.width - 0.5 - margin_px)
                & (v >= -0.5 + margin_px) & (v <= k.height - 0.5 - margin_px))


def in_view(view: CameraFrame | View, point_world: tuple[float, float, float] | np.ndarray, *,
            margin_px: float = 0.0, max_depth_m: float = np.inf) -> bool:
    """Whether a world point lies in the camera's frustum (occlusion is not checked)."""
    return bool(in_view_mask(view, np.asarray(point_world, float).reshape(1, 3),
                             margin_px=margin_px, max_depth_m=max_depth_m)[0])


def box_points(center_m: tuple[float, float, float], size_m: tuple[float, float, float],
               yaw_rad: float = 0.0, *, samples: int = 3) -> np.ndarray:
    """A ``samples``^3 grid of points filling a box yawed about z (corners included)."""
    grid = np.linspace(-0.5, 0.5, max(samples, 2))
    local = np.stack(np.meshgrid(grid, grid, grid, indexing="ij"), axis=-1).reshape(-1, 3)
    local = local * np.asarray(size_m, float)
    c, s = np.cos(yaw_rad), np.sin(yaw_rad)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return local @ rot.T + np.asarray(center_m, float)


def box_view_fraction(view: CameraFrame | View, center_m: tuple[float, float, float],
                      size_m: tuple[float, float, float], yaw_rad: float = 0.0, *,
                      samples: int = 5, max_depth_m: float = np.inf) -> float:
    """The share of a box's sample points inside the frustum (0 = out of view, 1 = all in)."""
    points = box_points(center_m, size_m, yaw_rad, samples=samples)
    return float(in_view_mask(view, points, max_depth_m=max_depth_m).mean())


def box_in_view(view: CameraFrame | View, center_m: tuple[float, float, float],
                size_m: tuple[float, float, float], yaw_rad: float = 0.0, *,
                min_fraction: float = 0.0, max_depth_m: float = np.inf) -> bool:
    """Whether more than ``min_fraction`` of the box is in the frustum (default: any of it)."""
    return box_view_fraction(view, center_m, size_m, yaw_rad, max_depth_m=max_depth_m) > min_fraction


def visible_in_depth(frame: CameraFrame, points_world: np.ndarray, *, tolerance_m: float = 0.05
                     ) -> np.ndarray:
    """Per point: in the frustum and not hidden behind something nearer in the depth image."""
    u, v, z = world_to_pixels(frame, points_world)
    inside = in_view_mask(frame, points_world)
    visible = np.zeros(len(z), dtype=bool)
    if inside.any():
        ui = np.clip(np.round(u[inside]).astype(int), 0, frame.size[0] - 1)
        vi = np.clip(np.round(v[inside]).astype(int), 0, frame.size[1] - 1)
        seen = frame.depth_m[vi, ui]
        visible[inside] = (seen <= 0.0) | (seen + tolerance_m >= z[inside])
    return visible


def pixel_box(pixels: np.ndarray, size: tuple[int, int], *, pad_px: int = 0
              ) -> tuple[int, int, int, int]:
    """(u_min, v_min, u_max, v_max), inclusive, of pixels (N, 2), padded and clipped to the image."""
    width, height = size
    u0, v0 = np.min(pixels, axis=0) - pad_px
    u1, v1 = np.max(pixels, axis=0) + pad_px
    return (int(max(u0, 0)), int(max(v0, 0)), int(min(u1, width - 1)), int(min(v1, height - 1)))

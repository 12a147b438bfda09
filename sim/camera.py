"""The head's RGB-D camera: RGB, metric depth and class-agnostic instances from MuJoCo.

Usage::

    camera = HeadCamera(session.model, session.data, clock=session)
    frame = camera.capture()          # executive.messages.CameraFrame

Each capture updates the scene once and renders twice: a shaded pass for RGB and a flat
segmentation pass whose colour buffer gives the geom per pixel and whose depth buffer gives the
depth (the flat pass is exact for depth and saves a third render). Shadows are off: they are
most of the CPU render cost.

Conventions (``executive.messages.CameraFrame``):

- pixel (u, v) is column u, row v, row 0 at the top; integer coordinates are pixel centres, so
  ``cx = (W - 1) / 2`` and ``cy = (H - 1) / 2``; ``fy = (H / 2) / tan(fovy / 2)``, ``fx = fy``;
- ``depth_m`` is the distance along the optical axis in metres (MuJoCo's depth buffer,
  linearised), 0 where the ray hits nothing;
- ``camera_to_world`` is in the optical convention (x right, y down, z forward), while MuJoCo
  cameras look along their -z with +y up;
- ``instances`` is the MuJoCo body id of what each pixel shows, or 0 for the world body (floor,
  walls, floor tints), the robot itself and the background. Ids are class-agnostic: nothing
  downstream may read a label from them.
"""

from __future__ import annotations

import logging
import math

import mujoco
import numpy as np

from executive.messages import CameraFrame
from executive.protocols import Clock

logger = logging.getLogger(__name__)

# MuJoCo camera axes (x right, y up, z backward) -> optical axes (x right, y down, z forward).
MUJOCO_TO_OPTICAL = np.diag([1.0, -1.0, -1.0])


def intrinsics_from_fovy(fovy_deg: float, width: int, height: int) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) of a MuJoCo perspective camera with square pixels."""
    fy = (height / 2.0) / math.tan(math.radians(fovy_deg) / 2.0)
    return fy, fy, (width - 1) / 2.0, (height - 1) / 2.0


class HeadCamera:
    """Implements ``executive.protocols.Camera`` with one offscreen GL context."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        *,
        camera: str = "head_rgbd",
        width: int = 320,
        height: int = 240,
        clock: Clock,
        robot_root_body: str | None = "robot",
        shadows: bool = False,
        max_geom: int = 4000,
    ) -> None:
        camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if camera_id < 0:
            names = [model.camera(i).name for i in range(model.ncam)]
            raise ValueError(f"HeadCamera: no camera named {camera!r}; the model has {names}")
        if width <= 0 or height <= 0:
            raise ValueError(f"HeadCamera: width and height must be > 0, got {width}x{height}")
        off_w, off_h = int(model.vis.global_.offwidth), int(model.vis.global_.offheight)
        if width > off_w or height > off_h:
            raise ValueError(
                f"HeadCamera: {width}x{height} exceeds the offscreen buffer {off_w}x{off_h}; "
                "raise visual.global_.offwidth/offheight in the scene spec")
        self._model, self._data, self._clock = model, data, clock
        self._camera_id = int(camera_id)
        self.width, self.height = int(width), int(height)
        self.fx, self.fy, self.cx, self.cy = intrinsics_from_fovy(
            float(model.cam_fovy[camera_id]), self.width, self.height)
        self._shadows = shadows

        # Body id -> instance id: 0 for the world body and every body of the robot's tree.
        self._body_instance = np.arange(model.nbody, dtype=np.int32)
        self._body_instance[0] = 0
        if robot_root_body is not None:
            root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, robot_root_body)
            if root < 0:
                raise ValueError(f"HeadCamera: no body named {robot_root_body!r} (the robot root)")
            self._body_instance[model.body_rootid == root] = 0
        self._geom_instance = self._body_instance[model.geom_bodyid]

        self._gl = mujoco.GLContext(self.width, self.height)
        self._gl.make_current()
        self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self._context.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=max_geom)
        self._option = mujoco.MjvOption()
        self._mjv_camera = mujoco.MjvCamera()
        self._mjv_camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._mjv_camera.fixedcamid = self._camera_id
        self._rect = mujoco.MjrRect(0, 0, self.width, self.height)
        self._rgb = np.empty((self.height, self.width, 3), np.uint8)
        self._ids = np.empty((self.height, self.width, 3), np.uint8)
        self._zbuf = np.empty((self.height, self.width), np.float32)
        extent = float(model.stat.extent)
        self._near = float(np.float32(model.vis.map.znear * extent))
        self._far = float(np.float32(model.vis.map.zfar * extent))
        self.frames = 0

    # --- Camera ---------------------------------------------------------------------------
    def capture(self) -> CameraFrame:
        """Render what the head camera sees now; the frame carries its pose and sim time."""
        rgb, depth, instances = self.render()
        return CameraFrame(
            rgb=rgb, depth_m=depth, instances=instances,
            fx=self.fx, fy=self.fy, cx=self.cx, cy=self.cy,
            camera_to_world=self.camera_to_world(), stamp_s=float(self._clock.now_s))

    # --- pieces, public for benchmarks and tests --------------------------------------------
    def camera_to_world(self) -> np.ndarray:
        """4x4 optical-frame pose of the camera in the world, from the last kinematics pass."""
        pose = np.eye(4)
        pose[:3, :3] = self._data.cam_xmat[self._camera_id].reshape(3, 3) @ MUJOCO_TO_OPTICAL
        pose[:3, 3] = self._data.cam_xpos[self._camera_id]
        return pose

    def render(self, *, rgb: bool = True, depth: bool = True, instances: bool = True
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(rgb uint8 HxWx3, depth float32 HxW metres, instances int32 HxW); skipped kinds are empty."""
        self._gl.make_current()
        mujoco.mjv_updateScene(self._model, self._data, self._option, None, self._mjv_camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        flags = self._scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self._shadows
        rgb_out = np.zeros((0, 0, 3), np.uint8)
        depth_out = np.zeros((0, 0), np.float32)
        inst_out = np.zeros((0, 0), np.int32)
        if rgb:
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = False
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = False
            mujoco.mjr_render(self._rect, self._scene, self._context)
            mujoco.mjr_readPixels(self._rgb, None, self._rect, self._context)
            rgb_out = np.flipud(self._rgb).copy()
        if depth or instances:
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = True
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = True
            mujoco.mjr_render(self._rect, self._scene, self._context)
            mujoco.mjr_readPixels(self._ids, self._zbuf, self._rect, self._context)
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = False
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = False
            ids = self._ids.astype(np.int32)
            segid = np.flipud(ids[..., 0] | (ids[..., 1] << 8) | (ids[..., 2] << 16))
            nothing = segid == 0
            if depth:
                depth_out = np.flipud(self._linear_depth(self._zbuf))
                depth_out[nothing] = 0.0
            if instances:
                inst_out = self._segid_to_instance()[segid]
        self.frames += 1
        return rgb_out, depth_out, inst_out

    def close(self) -> None:
        """Free the GL resources; the camera cannot render afterwards."""
        if self._gl is not None:
            self._gl.make_current()
            self._context.free()
            self._gl.free()
            self._gl = None  # type: ignore[assignment]

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown may have torn GL down already
            pass

    # --- internals --------------------------------------------------------------------------
    def _linear_depth(self, zbuf: np.ndarray) -> np.ndarray:
        """Metric depth from MuJoCo's reversed-Z depth buffer (values 1 at near, 0 at far)."""
        near, far = self._near, self._far
        c = -(far + near) / (far - near)
        d = -(2.0 * far * near) / (far - near)
        c, d = -0.5 * c - 0.5, -0.5 * d
        return (d / (zbuf.astype(np.float64) + c)).astype(np.float32)

    def _segid_to_instance(self) -> np.ndarray:
        """Lookup table: segmentation colour id (scene geom index + 1, 0 = nothing) -> instance."""
        scene = self._scene
        table = np.zeros(scene.ngeom + 1, np.int32)
        geom_type = int(mujoco.mjtObj.mjOBJ_GEOM)
        for geom in scene.geoms[: scene.ngeom]:
            if geom.segid >= 0 and geom.objtype == geom_type and 0 <= geom.objid < len(self._geom_instance):
                table[geom.segid + 1] = self._geom_instance[geom.objid]
        return table

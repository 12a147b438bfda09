"""A ground-truth detector: a baseline and a test tool, never the default.

Usage::

    oracle = OracleDetector(session.model, session.data, session.world,
                            noise=OracleNoise(label_flip_prob=0.1), rng=np.random.default_rng(0))
    detections = oracle.detect(camera.capture())

It reads what is really visible from the frame's instance image, which ``sim.camera.HeadCamera``
fills with MuJoCo body ids; a body named by a world-file furniture or object id gets that
entry's type as its label when at least ``min_pixels`` of it are in view. Its position and size
come from its depth points (the centroid and extent of what is visible, like the real route).
The optional noise flips labels to another type of the same kind, jitters positions and drops
detections.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import mujoco
import numpy as np

from executive.messages import CameraFrame, Detection
from sim.catalog_loader import load_catalog
from sim.world_file import World

logger = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class OracleNoise:
    label_flip_prob: float = 0.0  # to a uniformly chosen other type of the same kind
    position_sigma_m: float = 0.0  # isotropic Gaussian jitter of the position
    dropout_prob: float = 0.0  # a visible thing is not reported

    def __post_init__(self) -> None:
        for name in ("label_flip_prob", "dropout_prob"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"OracleNoise.{name} must be in [0, 1], got {value}")
        if self.position_sigma_m < 0.0:
            raise ValueError(f"OracleNoise.position_sigma_m must be >= 0, got {self.position_sigma_m}")


class OracleDetector:
    """Implements ``executive.protocols.Detector`` from the simulator's ground truth."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        world: World,
        *,
        noise: OracleNoise | None = None,
        rng: np.random.Generator,
        min_pixels: int = 30,
        stride: int = 1,
    ) -> None:
        if min_pixels < 1 or stride < 1:
            raise ValueError("OracleDetector: min_pixels and stride must be >= 1")
        self._data = data
        self._noise = noise or OracleNoise()
        self._rng = rng
        self._min_pixels, self._stride = min_pixels, stride
        catalog = load_catalog()
        self._types = {"object": sorted(catalog.object_types),
                       "furniture": sorted(catalog.furniture_types)}
        # body id -> (world id, type, kind)
        self._truth: dict[int, tuple[str, str, str]] = {}
        for kind, items in (("furniture", world.furniture), ("object", world.objects)):
            for item in items:
                body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, item.id)
                if body < 0:
                    raise ValueError(f"OracleDetector: world {kind} {item.id!r} has no body in the model")
                self._truth[int(body)] = (item.id, item.type, kind)
        self.skipped: dict[str, int] = {}
        self.last_ids: list[str] = []  # world ids behind the last call's detections, in order

    def detect(self, frame: CameraFrame) -> list[Detection]:
        self.last_ids = []
        if frame.instances is None:
            self._skip("no_instances")
            return []
        if not (frame.depth_m > 0.0).any():
            self._skip("no_depth")
            return []
        instances = frame.instances
        ids, counts = np.unique(instances[instances > 0], return_counts=True)
        detections = []
        for body, pixels in zip(ids, counts):
            truth = self._truth.get(int(body))
            if truth is None or pixels < self._min_pixels:
                continue
            if self._noise.dropout_prob and self._rng.random() < self._noise.dropout_prob:
                continue
            world_id, label, kind = truth
            mask = instances == body
            vs, us = np.nonzero(mask[::self._stride, ::self._stride])
            vs, us = vs * self._stride, us * self._stride
            z = frame.depth_m[vs, us].astype(float)
            cam = np.stack([(us - frame.cx) * z / frame.fx, (vs - frame.cy) * z / frame.fy, z], axis=1)
            rot, origin = frame.camera_to_world[:3, :3], frame.camera_to_world[:3, 3]
            points = np.einsum("ij,nj->ni", rot, cam) + origin
            position = points.mean(axis=0)
            if self._noise.position_sigma_m:
                position = position + self._rng.normal(0.0, self._noise.position_sigma_m, 3)
            confidence = 1.0 - self._noise.label_flip_prob
            if self._noise.label_flip_prob and self._rng.random() < self._noise.label_flip_prob:
                others = [t for t in self._types[kind] if t != label]
                label = others[int(self._rng.integers(len(others)))]
            size = points.max(axis=0) - points.min(axis=0)
            detections.append(Detection(
                label=label, confidence=confidence, kind=kind,
                position_m=tuple(float(c) for c in position),  # type: ignore[arg-type]
                size_m=tuple(float(s) for s in size),  # type: ignore[arg-type]
                box_center_m=tuple(float(c) for c in (points.max(axis=0) + points.min(axis=0)) / 2.0),  # type: ignore[arg-type]
                pixel_box=(int(us.min()), int(vs.min()), int(us.max()), int(vs.max())),
                stamp_s=frame.stamp_s, scores=((label, confidence),)))
            self.last_ids.append(world_id)
        return detections

    def _skip(self, reason: str) -> None:
        self.skipped[reason] = self.skipped.get(reason, 0) + 1

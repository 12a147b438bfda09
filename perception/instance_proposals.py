"""Furniture proposals from the frame's class-agnostic instance masks.

Usage::

    proposer = InstanceProposer()
    proposals = proposer.propose(frame)      # one Proposal(kind="furniture") per large instance

Per instance id: its pixel mask, the world points under it (every ``stride``-th pixel), their
centroid and extent, and the mask's bounding box as the crop. Small things standing on surfaces
are left to the surface segmentation. The rule, from the catalog's sizes (objects are at most
0.40 m in any dimension and rest 0.4 m or more above the floor; the smallest furniture is
0.40 x 0.45 m and stands on it): an instance is furniture when its points reach within
``floor_contact_m`` of the floor, or its largest extent (horizontal extents taken along the
points' principal axes, so a yawed object is not inflated) is at least ``min_furniture_extent_m``.
"""

from __future__ import annotations

import logging

import numpy as np

from executive.messages import CameraFrame
from perception.camera_geometry import Intrinsics, back_project, pixel_box, transform
from perception.proposal import Proposal

logger = logging.getLogger(__name__)


def principal_extents_xy(points_xy: np.ndarray) -> tuple[float, float]:
    """Extents of points along their two principal axes in the plane, largest first."""
    centred = points_xy - points_xy.mean(axis=0)
    if len(centred) < 3:
        span = np.ptp(points_xy, axis=0) if len(points_xy) else np.zeros(2)
        return float(span.max()), float(span.min())
    _, vectors = np.linalg.eigh(np.cov(centred.T))
    along = centred @ vectors
    spans = np.ptp(along, axis=0)
    return float(spans.max()), float(spans.min())


class InstanceProposer:
    """Turns ``frame.instances`` into furniture proposals; counts skipped frames in ``skipped``."""

    def __init__(
        self,
        *,
        stride: int = 2,
        min_pixels: int = 80,
        min_points: int = 20,
        floor_contact_m: float = 0.2,
        min_furniture_extent_m: float = 0.42,
        max_depth_m: float = 6.0,
        crop_pad_px: int = 2,
    ) -> None:
        if stride < 1 or min_pixels < 1 or min_points < 1:
            raise ValueError("InstanceProposer: stride, min_pixels and min_points must be >= 1")
        self.stride, self._min_pixels, self._min_points = stride, min_pixels, min_points
        self._floor_contact, self._min_extent = floor_contact_m, min_furniture_extent_m
        self._max_depth, self._pad = max_depth_m, crop_pad_px
        self.skipped: dict[str, int] = {}

    def is_furniture(self, points_m: np.ndarray) -> bool:
        """The size/height rule of the module docstring."""
        if float(points_m[:, 2].min()) <= self._floor_contact:
            return True
        major, minor = principal_extents_xy(points_m[:, :2])
        height = float(np.ptp(points_m[:, 2]))
        return max(major, minor, height) >= self._min_extent

    def propose(self, frame: CameraFrame) -> list[Proposal]:
        if frame.instances is None:
            self._skip("no_instances")
            return []
        if not (frame.depth_m > 0.0).any():
            self._skip("no_depth")
            return []
        instances = frame.instances
        ids, counts = np.unique(instances[instances > 0], return_counts=True)
        if len(ids) == 0:
            return []
        sub_ids = instances[::self.stride, ::self.stride]
        sub_depth = frame.depth_m[::self.stride, ::self.stride]
        valid = (sub_depth > 0.0) & (sub_depth <= self._max_depth) & (sub_ids > 0)
        rows, cols = np.nonzero(valid)
        owner = sub_ids[rows, cols]
        cam = back_project(cols * self.stride, rows * self.stride, sub_depth[rows, cols],
                           Intrinsics.of(frame))
        world = transform(frame.camera_to_world, cam)
        order = np.argsort(owner, kind="stable")
        owner, world = owner[order], world[order]
        starts = np.searchsorted(owner, ids)
        ends = np.searchsorted(owner, ids, side="right")

        proposals = []
        for instance_id, pixel_count, start, end in zip(ids, counts, starts, ends):
            if pixel_count < self._min_pixels or end - start < self._min_points:
                continue
            points = world[start:end]
            if not self.is_furniture(points):
                continue
            mask = instances == instance_id
            vs, us = np.nonzero(mask)
            box = pixel_box(np.stack([us, vs], axis=1), frame.size, pad_px=self._pad)
            proposals.append(Proposal.from_points("furniture", points, mask, box,
                                                  instance_id=int(instance_id)))
        return proposals

    def _skip(self, reason: str) -> None:
        self.skipped[reason] = self.skipped.get(reason, 0) + 1

"""A region of one frame that may be one thing: what the classifier is shown, and where it is."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

PROPOSAL_KINDS = ("object", "furniture")


@dataclass(frozen=True, slots=True, eq=False)
class Proposal:
    """A class-agnostic proposal; ``kind`` says which route made it and which classifier head fits.

    ``crop_box`` is (u_min, v_min, u_max, v_max), inclusive; ``mask`` is a full-frame boolean
    image of its pixels; ``points_m`` its world points (N, 3); ``centroid_m`` their mean and
    ``extent_m`` their size along world x, y, z, ``box_center_m`` the middle of that box.
    """

    kind: str  # "object" (surface segmentation) | "furniture" (instance masks)
    crop_box: tuple[int, int, int, int]
    mask: np.ndarray
    points_m: np.ndarray
    centroid_m: tuple[float, float, float]
    extent_m: tuple[float, float, float]
    instance_id: int = 0  # the instance id it came from (furniture), else 0
    support_height_m: float | None = None  # objects: the height of the plane they stand on
    box_center_m: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        if self.kind not in PROPOSAL_KINDS:
            raise ValueError(f"Proposal.kind must be one of {PROPOSAL_KINDS}, got {self.kind!r}")

    def crop(self, rgb: np.ndarray) -> np.ndarray:
        """The crop of ``rgb`` under ``crop_box`` (a view, not a copy)."""
        u0, v0, u1, v1 = self.crop_box
        return rgb[v0:v1 + 1, u0:u1 + 1]

    @staticmethod
    def from_points(kind: str, points_m: np.ndarray, mask: np.ndarray,
                    crop_box: tuple[int, int, int, int], **extra: object) -> Proposal:
        centroid = points_m.mean(axis=0)
        low, high = points_m.min(axis=0), points_m.max(axis=0)
        extent = high - low
        extra.setdefault("box_center_m", tuple(float(c) for c in (low + high) / 2.0))
        return Proposal(kind=kind, crop_box=crop_box, mask=mask, points_m=points_m,
                        centroid_m=tuple(float(c) for c in centroid),  # type: ignore[arg-type]
                        extent_m=tuple(float(e) for e in extent),  # type: ignore[arg-type]
                        **extra)  # type: ignore[arg-type]

"""The default detector: class-agnostic proposals, labelled by an injected classifier.

Usage::

    detector = ProposalDetector(classify, rng=np.random.default_rng(seed),
                                surfaces=lambda: map_surfaces)        # surfaces: optional
    detections = detector.detect(frame)
    detector.stats                                                    # frames, skips, crops

``classify(rgb_crops, kind) -> [[(label, prob), ...] per crop]`` (best first) is the CNN of
``perception.cnn_classifier`` in production and a test double in tests; ``kind`` is "object" or
"furniture", so one network head per kind can be used.

Per frame:
1. furniture proposals from the instance masks (``InstanceProposer``);
2. the surfaces to subtract: the map's surfaces in the frustum when a ``surfaces`` callable is
   given (the 2018 paper's cognitive attention), else the top plane of each furniture proposal
   (found by RANSAC on its points), else the dominant horizontal plane of the frame;
3. object proposals on each surface (``SurfaceSegmenter``), leaving out the furniture masks'
   pixels (a shelf's own posts stand above its boards), de-duplicated across surfaces, without
   those on the robot itself (``on_robot``);
4. every crop classified, one batch per kind -> ``Detection``s in the world frame.
A frame without depth, or a proposal whose crop is empty, is skipped and counted.

The robot's own body is in view whenever the head tilts down, and it is no part of the
instance masks (those are 0 there), so the frame's dominant plane can be the base's top with the
stowed arm "standing" on it. The head camera rides on the mast 0.16 m behind the base centre and
the body stays within 0.275 m of that centre (``sim.robot_model``, DESIGN's 0.55 m footprint), so
whatever the pan, all of the robot lies within 0.435 m of the camera in plan: an object proposal
centred within ``self_radius_m`` of it is the robot. Furniture cannot overlap the base, so no
object on furniture is that close.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import ConvexHull

from executive.messages import CameraFrame, Detection
from perception.instance_proposals import InstanceProposer
from perception.proposal import Proposal
from perception.surface_segmentation import SurfaceHypothesis, SurfaceSegmenter, surface_in_view

logger = logging.getLogger(__name__)

Scores = list[tuple[str, float]]
Classifier = Callable[[list[np.ndarray], str], list[Scores]]


@dataclass(slots=True)
class DetectorStats:
    frames: int = 0
    skipped: dict[str, int] = field(default_factory=dict)  # "no_depth", "empty_crop", ...
    proposals: dict[str, int] = field(default_factory=dict)  # per kind
    rejected: dict[str, int] = field(default_factory=dict)  # object proposals dropped: "on_robot"
    detections: int = 0

    def count(self, table: dict[str, int], key: str, n: int = 1) -> None:
        table[key] = table.get(key, 0) + n


class ProposalDetector:
    """Implements ``executive.protocols.Detector``."""

    def __init__(
        self,
        classifier: Classifier,
        *,
        rng: np.random.Generator,
        segmenter: SurfaceSegmenter | None = None,
        proposer: InstanceProposer | None = None,
        surfaces: Callable[[], Sequence[SurfaceHypothesis]] | None = None,
        surface_height_range_m: tuple[float, float] = (0.3, 1.3),
        duplicate_distance_m: float = 0.05,
        top_k: int = 3,
        min_crop_px: int = 2,
        self_radius_m: float = 0.45,
    ) -> None:
        if top_k < 1:
            raise ValueError(f"ProposalDetector: top_k must be >= 1, got {top_k}")
        if self_radius_m < 0.0:
            raise ValueError(f"ProposalDetector: self_radius_m must be >= 0, got {self_radius_m}")
        self._classify = classifier
        self._segmenter = segmenter or SurfaceSegmenter(rng=rng)
        self._proposer = proposer or InstanceProposer()
        self._surfaces = surfaces
        self._height_range = surface_height_range_m
        self._duplicate = duplicate_distance_m
        self._top_k, self._min_crop = top_k, min_crop_px
        self._self_radius = self_radius_m
        self.stats = DetectorStats()

    # --- Detector ---------------------------------------------------------------------------
    def detect(self, frame: CameraFrame) -> list[Detection]:
        self.stats.frames += 1
        if not (frame.depth_m > 0.0).any():
            self.stats.count(self.stats.skipped, "no_depth")
            return []
        proposals = self.propose(frame)
        detections = []
        for kind in ("furniture", "object"):
            chosen = [p for p in proposals if p.kind == kind]
            detections += self._label(frame, kind, chosen)
        self.stats.detections += len(detections)
        return detections

    # --- pieces -------------------------------------------------------------------------------
    def propose(self, frame: CameraFrame) -> list[Proposal]:
        """Furniture proposals and de-duplicated object proposals of one frame."""
        furniture = self._proposer.propose(frame)
        not_objects = None
        if furniture:
            not_objects = np.logical_or.reduce([p.mask for p in furniture])
        objects: list[Proposal] = []
        for surface in self.surfaces_for(frame, furniture):
            found = self._segmenter.segment(frame, surface, exclude=not_objects).proposals
            objects = _merge(objects, found, self._duplicate)
        kept = [p for p in objects if not self.on_robot(frame, p)]
        if len(kept) < len(objects):
            self.stats.count(self.stats.rejected, "on_robot", len(objects) - len(kept))
        objects = kept
        self.stats.count(self.stats.proposals, "furniture", len(furniture))
        self.stats.count(self.stats.proposals, "object", len(objects))
        return furniture + objects

    def surfaces_for(self, frame: CameraFrame, furniture: list[Proposal]
                     ) -> list[SurfaceHypothesis | None]:
        if self._surfaces is not None:
            in_view = [s for s in self._surfaces() if surface_in_view(frame, s)]
            if in_view:
                return list(in_view)
        tops = [top for p in furniture if (top := self.top_surface(p)) is not None]
        return list(tops) if tops else [None]

    def on_robot(self, frame: CameraFrame, proposal: Proposal) -> bool:
        """Whether the proposal is part of the robot's own body (module docstring)."""
        camera_xy = frame.camera_to_world[:2, 3]
        return float(np.hypot(*(np.asarray(proposal.centroid_m[:2]) - camera_xy))) < self._self_radius

    def top_surface(self, proposal: Proposal) -> SurfaceHypothesis | None:
        """The horizontal top of a furniture proposal, if it has one at a reachable height."""
        plane = self._segmenter.fit_plane(proposal.points_m)
        if plane is None or not self._height_range[0] <= plane.height_m <= self._height_range[1]:
            return None
        on_top = proposal.points_m[np.abs(proposal.points_m @ plane.normal + plane.offset) <= 0.01]
        try:
            hull = on_top[ConvexHull(on_top[:, :2]).vertices, :2]
        except Exception:  # too few or collinear points: no usable top
            return None
        return SurfaceHypothesis(tuple(map(tuple, hull)), plane.height_m,  # type: ignore[arg-type]
                                 id=f"instance_{proposal.instance_id}")

    def _label(self, frame: CameraFrame, kind: str, proposals: list[Proposal]) -> list[Detection]:
        usable, crops = [], []
        for proposal in proposals:
            crop = proposal.crop(frame.rgb)
            if crop.shape[0] < self._min_crop or crop.shape[1] < self._min_crop:
                self.stats.count(self.stats.skipped, "empty_crop")
                continue
            usable.append(proposal)
            crops.append(np.ascontiguousarray(crop))
        if not crops:
            return []
        results = self._classify(crops, kind)
        if len(results) != len(crops):
            raise ValueError(f"classifier returned {len(results)} results for {len(crops)} crops")
        detections = []
        for proposal, scores in zip(usable, results):
            ranked = sorted(scores, key=lambda s: -s[1])[: self._top_k]
            label, prob = ranked[0] if ranked else ("unknown", 0.0)
            detections.append(Detection(
                label=label, confidence=float(prob), kind=kind,
                position_m=proposal.centroid_m, size_m=proposal.extent_m, box_center_m=proposal.box_center_m,
                pixel_box=proposal.crop_box, stamp_s=frame.stamp_s,
                scores=tuple((str(l), float(p)) for l, p in ranked)))
        return detections


def _merge(kept: list[Proposal], new: list[Proposal], distance_m: float) -> list[Proposal]:
    """Add proposals unless one within ``distance_m`` is kept; the one with more points wins."""
    result = list(kept)
    for proposal in new:
        centre = np.asarray(proposal.centroid_m)
        near = [i for i, p in enumerate(result)
                if np.linalg.norm(np.asarray(p.centroid_m) - centre) < distance_m]
        if not near:
            result.append(proposal)
        elif all(len(result[i].points_m) < len(proposal.points_m) for i in near):
            for i in sorted(near, reverse=True):
                result.pop(i)
            result.append(proposal)
    return result

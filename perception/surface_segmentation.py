"""Objects on surfaces from depth: the 2018 paper's cognitive attention and subtraction.

Usage::

    segmenter = SurfaceSegmenter(rng=np.random.default_rng(seed))
    surface = SurfaceHypothesis.from_box((2.3, 3.0), (1.2, 0.8), yaw_rad=0.0, height_m=0.75)
    if surface_in_view(frame, surface):                  # attention: is the surface in the frustum?
        result = segmenter.segment(frame, surface)       # or segment(frame, None): find a plane
        result.plane.height_m, [p.centroid_m for p in result.proposals]
    segmenter.stats                                      # frames seen, skipped and why

Subtraction, step by step: the frame's point cloud (every ``stride``-th pixel) is cut to the
surface footprint and to a band around its expected height; a horizontal plane is fitted by
RANSAC (3-point hypotheses, tilt at most ``max_tilt_rad``, least-squares refit on the inliers);
points between ``min_above_m`` and ``max_above_m`` above the plane inside the footprint are
grouped by Euclidean clustering (KD-tree pairs within a radius, connected components); clusters
of fewer than ``min_cluster_points`` are dropped; each remaining cluster becomes an object
proposal with its image crop (the bounding box of its pixels, padded), unless its shape says it
cannot be a thing standing on the surface (``implausible``, counted in ``stats.rejected``):

- "flush": its top does not rise ``min_rise_m`` above the surface's level (the plane's height
  at the footprint's centre). A plane fitted a little tilted (a top seen at a grazing angle, a
  corner at the image border) lets a patch of the top itself clear ``min_above_m`` on its low
  side; that patch is the surface, not an object on it.
- "floating": its lowest point is more than ``max_gap_m`` above the plane. Objects rest on the
  surface; a cluster hanging that high is the upper fragment of something whose lower part is
  hidden or was subtracted (a part seen over an occluder, things on a higher top inside a lower
  surface's footprint), and its centroid and extent describe no object on this surface.
- "ceiling": its top reaches within ``ceiling_margin_m`` of ``max_above_m``, so it was cut by
  the band: it goes on upwards, taller than any catalog object (at most 0.37 m): a wall above
  a counter, a cupboard's side.
- "sheet": thinner than ``sheet_thickness_m`` across in plan (along its principal axes) yet
  standing ``sheet_min_height_m`` or more: a vertical plane. No catalog object is one; it is
  the wall behind the surface. A real object seen edge-on only looks like one for a frame or
  two and other views show it whole.

Without a hypothesis the dominant horizontal plane above ``min_surface_height_m`` is taken; its
footprint is the convex hull of the largest connected patch of its inliers. A frame without
depth, or with too little of the surface in it, is skipped and counted, never an error.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import ConvexHull, cKDTree

from executive.messages import CameraFrame
from perception.camera_geometry import box_in_view, pixel_box, point_cloud
from perception.instance_proposals import principal_extents_xy
from perception.proposal import Proposal

logger = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class SurfaceHypothesis:
    """Where a surface is expected: its footprint polygon (world x, y) and, if known, its height."""

    polygon_xy: tuple[tuple[float, float], ...]
    height_m: float | None = None
    id: str = ""  # whose surface it is (a map furniture id), for the caller's bookkeeping

    def __post_init__(self) -> None:
        if len(self.polygon_xy) < 3:
            raise ValueError(f"SurfaceHypothesis {self.id!r}: polygon needs >= 3 vertices, "
                             f"got {len(self.polygon_xy)}")

    @staticmethod
    def from_box(center_xy: tuple[float, float], size_xy: tuple[float, float], *,
                 yaw_rad: float = 0.0, height_m: float | None = None, id: str = ""
                 ) -> SurfaceHypothesis:
        """The footprint of a (yawed) rectangle, e.g. a map furniture's pose and size."""
        c, s = math.cos(yaw_rad), math.sin(yaw_rad)
        hx, hy = size_xy[0] / 2, size_xy[1] / 2
        corners = tuple((center_xy[0] + c * dx - s * dy, center_xy[1] + s * dx + c * dy)
                        for dx, dy in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)))
        return SurfaceHypothesis(corners, height_m, id)


class Plane(NamedTuple):
    """n . p + d = 0 with the unit normal n pointing up; ``height_m`` at the footprint's centre."""

    normal: np.ndarray
    offset: float
    height_m: float
    inliers: int


class SegmentationResult(NamedTuple):
    proposals: list[Proposal]
    plane: Plane | None
    footprint_xy: np.ndarray | None  # (K, 2) polygon used for the subtraction
    skipped: str | None  # why the frame was skipped: "no_depth" | "no_surface"; None if used


@dataclass(slots=True)
class SegmentationStats:
    frames: int = 0
    segmented: int = 0
    skipped: dict[str, int] = field(default_factory=dict)
    proposals: int = 0
    rejected: dict[str, int] = field(default_factory=dict)  # clusters dropped, per ``implausible`` reason

    def skip(self, reason: str) -> None:
        self.skipped[reason] = self.skipped.get(reason, 0) + 1

    def reject(self, reason: str) -> None:
        self.rejected[reason] = self.rejected.get(reason, 0) + 1


def points_in_polygon(xy: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Crossing-number test, vectorised over points; polygon (K, 2) in either orientation."""
    lo, hi = polygon.min(axis=0), polygon.max(axis=0)
    candidates = np.flatnonzero(np.all((xy >= lo) & (xy <= hi), axis=1))
    result = np.zeros(len(xy), dtype=bool)
    x, y = xy[candidates, 0], xy[candidates, 1]
    inside = np.zeros(len(candidates), dtype=bool)
    x0, y0 = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    for ax, ay, bx, by in zip(x0, y0, x1, y1):
        crosses = (ay > y) != (by > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            x_at = ax + (y - ay) * (bx - ax) / (by - ay)
        inside ^= crosses & (x < x_at)
    result[candidates] = inside
    return result


def grow_polygon(polygon: np.ndarray, margin_m: float) -> np.ndarray:
    """Move each vertex of a convex polygon ``margin_m`` away from its centroid (approximately)."""
    centre = polygon.mean(axis=0)
    offsets = polygon - centre
    lengths = np.maximum(np.linalg.norm(offsets, axis=1, keepdims=True), 1e-9)
    return polygon + offsets / lengths * margin_m * math.sqrt(2.0)


def euclidean_clusters(points: np.ndarray, radius_m: float) -> np.ndarray:
    """Connected-component labels (N,) of points linked when closer than ``radius_m``."""
    n = len(points)
    if n == 0:
        return np.zeros(0, dtype=int)
    pairs = cKDTree(points).query_pairs(radius_m, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    return labels


def surface_in_view(frame: CameraFrame, surface: SurfaceHypothesis, *, min_fraction: float = 0.1,
                    max_depth_m: float = 4.0) -> bool:
    """Cognitive attention: is enough of the surface's top inside the frustum?"""
    polygon = np.asarray(surface.polygon_xy, float)
    lo, hi = polygon.min(axis=0), polygon.max(axis=0)
    height = surface.height_m if surface.height_m is not None else 0.75
    centre = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, height)
    size = (hi[0] - lo[0], hi[1] - lo[1], 0.0)
    return box_in_view(frame, centre, size, min_fraction=min_fraction, max_depth_m=max_depth_m)


class SurfaceSegmenter:
    """Object proposals on one surface per call; counts what it skipped in ``stats``."""

    def __init__(
        self,
        *,
        rng: np.random.Generator,
        stride: int = 2,
        object_stride: int = 1,
        max_depth_m: float = 4.0,
        ransac_iterations: int = 100,
        ransac_threshold_m: float = 0.01,
        ransac_sample_points: int = 3000,
        max_tilt_rad: float = math.radians(10.0),
        height_band_m: float = 0.15,
        min_surface_height_m: float = 0.2,
        min_surface_points: int = 40,
        footprint_margin_m: float = 0.02,
        min_above_m: float = 0.004,
        max_above_m: float = 0.40,
        cluster_tolerance_m: float = 0.02,
        cluster_spacing_factor: float = 1.2,
        surface_cell_m: float = 0.05,
        merge_margin_m: float = 0.01,
        nest_fraction: float = 0.5,
        nest_gap_m: float = 0.06,
        min_cluster_points: int = 8,
        crop_pad_px: int = 4,
        min_rise_m: float = 0.002,
        max_gap_m: float = 0.10,
        ceiling_margin_m: float = 0.01,
        sheet_thickness_m: float = 0.005,
        sheet_min_height_m: float = 0.04,
    ) -> None:
        if stride < 1 or object_stride < 1:
            raise ValueError(f"SurfaceSegmenter: strides must be >= 1, got {stride}, {object_stride}")
        if not 0.0 <= min_above_m < max_above_m:
            raise ValueError(f"SurfaceSegmenter: need 0 <= min_above_m < max_above_m, got "
                             f"{min_above_m}, {max_above_m}")
        if ransac_iterations < 1 or min_cluster_points < 1:
            raise ValueError("SurfaceSegmenter: ransac_iterations and min_cluster_points must be >= 1")
        self._rng = rng
        self.stride, self.object_stride, self.max_depth_m = stride, object_stride, max_depth_m
        self._iterations, self._threshold = ransac_iterations, ransac_threshold_m
        self._sample_points, self._min_normal_z = ransac_sample_points, math.cos(max_tilt_rad)
        self._band, self._min_surface_height = height_band_m, min_surface_height_m
        self._min_surface_points, self._margin = min_surface_points, footprint_margin_m
        self._min_above, self._max_above = min_above_m, max_above_m
        self._tolerance, self._spacing_factor = cluster_tolerance_m, cluster_spacing_factor
        self._min_cluster, self._pad = min_cluster_points, crop_pad_px
        self._cell, self._merge_margin = surface_cell_m, merge_margin_m
        self._nest_fraction, self._nest_gap = nest_fraction, nest_gap_m
        self._min_rise, self._max_gap, self._ceiling_margin = min_rise_m, max_gap_m, ceiling_margin_m
        self._sheet_thickness, self._sheet_height = sheet_thickness_m, sheet_min_height_m
        self.stats = SegmentationStats()

    # --- the pipeline -------------------------------------------------------------------------
    def segment(self, frame: CameraFrame, surface: SurfaceHypothesis | None, *,
                exclude: np.ndarray | None = None) -> SegmentationResult:
        """Object proposals on ``surface`` (or the dominant plane); ``exclude`` is a boolean
        image of pixels that are no object (e.g. the furniture masks: a shelf's own posts)."""
        self.stats.frames += 1
        cloud = point_cloud(frame, stride=self.stride, max_depth_m=self.max_depth_m)
        if len(cloud) == 0:
            return self._skip("no_depth")
        points = cloud.points_m
        if surface is None:
            found = self._dominant_surface(frame, points)
            if found is None:
                return self._skip("no_surface")
            plane, footprint = found
        else:
            footprint = np.asarray(surface.polygon_xy, float)
            inside = points_in_polygon(points[:, :2], footprint)
            if surface.height_m is not None:
                inside &= np.abs(points[:, 2] - surface.height_m) <= self._band
            else:
                inside &= points[:, 2] >= self._min_surface_height
            plane = self.fit_plane(points[inside], centre_xy=footprint.mean(axis=0))
            if plane is None or (surface.height_m is not None
                                 and abs(plane.height_m - surface.height_m) > self._band):
                return self._skip("no_surface")

        fine = cloud if self.object_stride == self.stride else point_cloud(
            frame, stride=self.object_stride, max_depth_m=self.max_depth_m)
        above = fine.points_m @ plane.normal + plane.offset
        keep = (above >= self._min_above) & (above <= self._max_above)
        keep &= points_in_polygon(fine.points_m[:, :2], grow_polygon(footprint, self._margin))
        if exclude is not None:
            keep &= ~exclude[fine.pixels[:, 1], fine.pixels[:, 0]]
        proposals = self._proposals(frame, fine.points_m[keep], fine.pixels[keep], plane)
        self.stats.segmented += 1
        self.stats.proposals += len(proposals)
        return SegmentationResult(proposals, plane, footprint, None)

    def fit_plane(self, points: np.ndarray, *, centre_xy: np.ndarray | None = None) -> Plane | None:
        """RANSAC for a near-horizontal plane; None if fewer than ``min_surface_points`` agree."""
        if len(points) < max(3, self._min_surface_points):
            return None
        sample = points
        if len(points) > self._sample_points:
            sample = points[self._rng.choice(len(points), self._sample_points, replace=False)]
        triplets = self._rng.integers(0, len(sample), size=(self._iterations, 3))
        a, b, c = sample[triplets[:, 0]], sample[triplets[:, 1]], sample[triplets[:, 2]]
        normals = np.cross(b - a, c - a)
        norms = np.linalg.norm(normals, axis=1)
        ok = norms > 1e-9
        normals[ok] /= norms[ok, None]
        normals *= np.where(normals[:, 2:3] < 0.0, -1.0, 1.0)  # up
        ok &= normals[:, 2] >= self._min_normal_z
        if not ok.any():
            return None
        normals, offsets = normals[ok], -np.einsum("ij,ij->i", normals[ok], a[ok])
        distances = (sample[:, 0:1] * normals[:, 0] + sample[:, 1:2] * normals[:, 1]
                     + sample[:, 2:3] * normals[:, 2] + offsets)  # no BLAS: faster for 3 columns
        counts = (np.abs(distances) <= self._threshold).sum(axis=0)
        best = int(np.argmax(counts))
        inliers = np.abs(points @ normals[best] + offsets[best]) <= self._threshold
        if inliers.sum() < self._min_surface_points:
            return None
        normal, offset = _refit(points[inliers])
        if normal[2] < self._min_normal_z:
            normal, offset = normals[best], float(offsets[best])
        inliers = np.abs(points @ normal + offset) <= self._threshold
        centre = points[inliers, :2].mean(axis=0) if centre_xy is None else np.asarray(centre_xy)
        height = -(normal[0] * centre[0] + normal[1] * centre[1] + offset) / normal[2]
        return Plane(normal, float(offset), float(height), int(inliers.sum()))

    def implausible(self, points: np.ndarray, plane: Plane) -> str | None:
        """Why a cluster on ``plane`` cannot be an object standing on it (module docstring), or None."""
        above = points @ plane.normal + plane.offset
        if float(points[:, 2].max()) - plane.height_m < self._min_rise:
            return "flush"
        if float(above.min()) > self._max_gap:
            return "floating"
        if float(above.max()) >= self._max_above - self._ceiling_margin:
            return "ceiling"
        _, minor = principal_extents_xy(points[:, :2])
        if minor < self._sheet_thickness and float(np.ptp(points[:, 2])) >= self._sheet_height:
            return "sheet"
        return None

    # --- internals ----------------------------------------------------------------------------
    def _dominant_surface(self, frame: CameraFrame, points: np.ndarray
                          ) -> tuple[Plane, np.ndarray] | None:
        raised = points[points[:, 2] >= self._min_surface_height]
        plane = self.fit_plane(raised)
        if plane is None:
            return None
        on_plane = raised[np.abs(raised @ plane.normal + plane.offset) <= self._threshold]
        patch = self._largest_patch(on_plane[:, :2])
        if len(patch) < self._min_surface_points:
            return None
        try:
            hull = patch[ConvexHull(patch).vertices]
        except Exception:  # a degenerate (collinear) patch is no surface
            return None
        centre = hull.mean(axis=0)
        normal, offset = plane.normal, plane.offset
        height = -(normal[0] * centre[0] + normal[1] * centre[1] + offset) / normal[2]
        return plane._replace(height_m=float(height)), hull

    def _largest_patch(self, xy: np.ndarray) -> np.ndarray:
        """The points of the largest 8-connected patch of occupied ``surface_cell_m`` cells.

        A grid, not point neighbours: seen at a grazing angle, a table top's samples lie
        several centimetres apart along the view direction.
        """
        cells = np.floor((xy - xy.min(axis=0)) / self._cell).astype(int)
        grid = np.zeros(cells.max(axis=0) + 1, dtype=bool)
        grid[cells[:, 0], cells[:, 1]] = True
        labels, count = ndimage.label(grid, structure=np.ones((3, 3), dtype=bool))
        if count == 0:
            return xy[:0]
        point_labels = labels[cells[:, 0], cells[:, 1]]
        return xy[point_labels == np.bincount(point_labels)[1:].argmax() + 1]

    def _radius(self, frame: CameraFrame, points: np.ndarray, plane: Plane) -> float:
        """Cluster radius: the tolerance, widened where the sample spacing exceeds it.

        Neighbouring samples are ``object_stride * range / fx`` apart across the view and that
        divided by the sine of the elevation along it on horizontal faces, so a fixed 2 cm would
        split far objects into pieces.
        """
        camera = frame.camera_to_world[:3, 3]
        distance = float(np.median(np.linalg.norm(points - camera, axis=1)))
        elevation_sin = max((camera[2] - plane.height_m) / max(distance, 1e-6), 0.3)
        spacing = self.object_stride * distance / frame.fx / elevation_sin
        return max(self._tolerance, self._spacing_factor * spacing)

    def _proposals(self, frame: CameraFrame, points: np.ndarray, pixels: np.ndarray,
                   plane: Plane) -> list[Proposal]:
        if len(points) < self._min_cluster:
            return []
        labels = euclidean_clusters(points, self._radius(frame, points, plane))
        labels = _merge_overlapping(points, labels, self._merge_margin)
        labels = _merge_nested(points, pixels, labels, self._nest_fraction, self._nest_gap)
        width, height = frame.size
        proposals = []
        for label in np.flatnonzero(np.bincount(labels) >= self._min_cluster):
            members = labels == label
            reason = self.implausible(points[members], plane)
            if reason is not None:
                self.stats.reject(reason)
                continue
            cluster_pixels = pixels[members]
            mask = np.zeros((height, width), dtype=bool)
            for du in range(self.object_stride):
                for dv in range(self.object_stride):
                    mask[np.minimum(cluster_pixels[:, 1] + dv, height - 1),
                         np.minimum(cluster_pixels[:, 0] + du, width - 1)] = True
            box = pixel_box(cluster_pixels, frame.size, pad_px=self._pad + self.object_stride - 1)
            proposals.append(Proposal.from_points("object", points[members], mask, box,
                                                  support_height_m=plane.height_m))
        return proposals

    def _skip(self, reason: str) -> SegmentationResult:
        self.stats.skip(reason)
        logger.debug("surface segmentation skipped a frame: %s", reason)
        return SegmentationResult([], None, None, reason)


def _merge_overlapping(points: np.ndarray, labels: np.ndarray, margin_m: float) -> np.ndarray:
    """Join clusters whose xy bounding rectangles, grown by ``margin_m``, overlap.

    A box's top face seen at a grazing angle is sampled sparsely along the view and can come
    apart from its front face; in plan view the pieces still overlap.
    """
    count = int(labels.max()) + 1 if len(labels) else 0
    if count < 2:
        return labels
    lo = np.full((count, 2), np.inf)
    hi = np.full((count, 2), -np.inf)
    np.minimum.at(lo, labels, points[:, :2])
    np.maximum.at(hi, labels, points[:, :2])
    lo, hi = lo - margin_m, hi + margin_m
    overlap = np.all((lo[:, None, :] <= hi[None, :, :]) & (lo[None, :, :] <= hi[:, None, :]), axis=2)
    _, merged = connected_components(coo_matrix(overlap), directed=False)
    return merged[labels]


def _merge_nested(points: np.ndarray, pixels: np.ndarray, labels: np.ndarray, fraction: float,
                  gap_m: float) -> np.ndarray:
    """Join a cluster to another when its image box lies mostly inside the other's and the two
    come within ``gap_m`` in 3-D: a part seen over its own object's top (a drill's chuck behind
    its body) is separated in depth but not in the picture."""
    count = int(labels.max()) + 1 if len(labels) else 0
    if count < 2:
        return labels
    lo = np.full((count, 2), np.inf)
    hi = np.full((count, 2), -np.inf)
    np.minimum.at(lo, labels, pixels.astype(float))
    np.maximum.at(hi, labels, pixels.astype(float))
    area = np.prod(hi - lo + 1.0, axis=1)
    trees = {}
    rows, cols = [], []
    for a in range(count):
        for b in range(a + 1, count):
            inter = np.clip(np.minimum(hi[a], hi[b]) - np.maximum(lo[a], lo[b]) + 1.0, 0.0, None)
            if np.prod(inter) < fraction * min(area[a], area[b]):
                continue
            for k in (a, b):
                if k not in trees:
                    trees[k] = cKDTree(points[labels == k])
            if trees[a].sparse_distance_matrix(trees[b], gap_m).nnz:
                rows.append(a)
                cols.append(b)
    if not rows:
        return labels
    graph = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(count, count))
    _, merged = connected_components(graph, directed=False)
    return merged[labels]


def _refit(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Least-squares plane through points: (unit normal pointing up, offset)."""
    centre = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points - centre, full_matrices=False)
    normal = vt[-1]
    if normal[2] < 0.0:
        normal = -normal
    return normal, float(-normal @ centre)

"""What the robot has learnt: rooms, furniture and objects, fused frame by frame.

Usage::

    smap = SemanticMap(memory=SurfaceMemory(knowledge))
    smap.integrate(detector.detect(frame), now_s=clock.now_s)     # every frame, while moving
    smap.update_rooms(grid, knowledge)                             # rooms + labels (cheap to repeat)
    doc = smap.to_json()                                           # errand/semantic-map/v1 body

Objects are matched to the nearest mapped object within ``object_eps_m`` of the same label, or
``relabel_eps_m`` of any label (a different label at the same place is a vote, not a new object);
furniture is matched by footprint overlap. A match fuses the sighting: a running position
average weighted by confidence, label votes (the classifier's scores, else its label with its
confidence) and the sighting count. Furniture extents are the union of the sightings' extents,
since a partial view only ever shows less than the whole. An object is ``on`` the furniture
whose footprint holds its xy and whose top is nearest below (or at) its bottom.
Integration costs a hash lookup per object detection and a scan of the furniture list per
furniture detection.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from executive.messages import CameraFrame, Detection, OccupancyGrid, RoomLabel
from executive.protocols import Knowledge
from perception.bounding_rect import BoundingRect
from perception.room_segmentation import RoomSegmentation, label_rooms, segment_rooms
from perception.surface_memory import SurfaceMemory

logger = logging.getLogger(__name__)

SEMANTIC_MAP_SCHEMA = "errand/semantic-map/v1"
KINDS = ("object", "furniture")
MIN_SUPPORT_HEIGHT_M = 0.1
CONTEXT_MAX_CONFIDENCE = 0.5  # objects read less surely than this take the room's type into account
CONTEXT_FLOOR = 0.05  # added to P(label | room), so evidence can still name an unusual thing


# ------------------------------------------------------------------------------ map items


@dataclass(slots=True)
class LabelVotes:
    """Summed classifier probabilities per label over the sightings."""

    votes: dict[str, float] = field(default_factory=dict)
    sightings: float = 0.0

    def add(self, det: Detection) -> None:
        scores = det.scores or ((det.label, det.confidence),)
        for label, p in scores:
            if label:
                self.votes[label] = self.votes.get(label, 0.0) + float(p)
        if det.label and not any(label == det.label for label, _ in scores):
            self.votes[det.label] = self.votes.get(det.label, 0.0) + float(det.confidence)
        self.sightings += 1.0

    @property
    def best(self) -> tuple[str, float]:
        """(label, mean probability given to it per sighting)."""
        if not self.votes:
            return "unknown", 0.0
        label = max(self.votes, key=lambda k: (self.votes[k], k != "unknown", k))
        return label, min(1.0, self.votes[label] / max(self.sightings, 1.0))


@dataclass(slots=True)
class MappedObject:
    id: str
    votes: LabelVotes
    position_m: np.ndarray  # (3,) running weighted mean of centroids
    weight: float
    size_m: np.ndarray  # (3,) running mean of extents
    seen: int
    first_seen_s: float
    last_seen_s: float
    on: str | None = None
    room: str | None = None
    missed: int = 0
    room_prior: dict[str, float] | None = None  # P(label | this room's type), set with the rooms

    @property
    def best(self) -> tuple[str, float]:
        """The votes' best label; when unsure, the room's type breaks the tie among the candidates
        (a "cracker box" read on a workshop bench is far likelier the pliers it half resembles)."""
        label, p = self.votes.best
        if self.room_prior is None or p >= CONTEXT_MAX_CONFIDENCE or len(self.votes.votes) < 2:
            return label, p
        n = max(self.votes.sightings, 1.0)
        label = max(self.votes.votes, key=lambda k: (self.votes.votes[k] * (self.room_prior.get(k, 0.0) + CONTEXT_FLOOR), k))
        return label, min(1.0, self.votes.votes[label] / n)

    @property
    def label(self) -> str:
        return self.best[0]

    @property
    def confidence(self) -> float:
        return self.best[1]

    @property
    def bottom_z_m(self) -> float:
        return float(self.position_m[2] - self.size_m[2] / 2.0)

    def to_json(self) -> dict[str, object]:
        return {
            "id": self.id,
            "label": self.label,
            "confidence": round(self.confidence, 4),
            "on": self.on,
            "room": self.room,
            "position": [round(float(v), 4) for v in self.position_m],
            "size": [round(float(v), 4) for v in self.size_m],
            "first_seen_s": round(self.first_seen_s, 3),
            "last_seen_s": round(self.last_seen_s, 3),
            "seen": self.seen,
        }


@dataclass(slots=True)
class MappedFurniture:
    id: str
    votes: LabelVotes
    lo_m: np.ndarray  # (3,) union of the sightings' extents
    hi_m: np.ndarray
    seen: int
    first_seen_s: float
    last_seen_s: float
    yaw_rad: float = 0.0
    room: str | None = None

    @property
    def label(self) -> str:
        return self.votes.best[0]

    @property
    def confidence(self) -> float:
        return self.votes.best[1]

    @property
    def top_z_m(self) -> float:
        return float(self.hi_m[2])

    @property
    def footprint(self) -> tuple[float, float, float, float]:
        return float(self.lo_m[0]), float(self.lo_m[1]), float(self.hi_m[0]), float(self.hi_m[1])

    @property
    def pose(self) -> tuple[float, float, float]:
        c = (self.lo_m + self.hi_m) / 2.0
        return float(c[0]), float(c[1]), self.yaw_rad

    @property
    def size(self) -> tuple[float, float, float]:
        """Extent along world x and y, and the height of its top."""
        d = self.hi_m - self.lo_m
        return float(d[0]), float(d[1]), float(self.hi_m[2])

    def contains_xy(self, x: float, y: float, margin_m: float = 0.0) -> bool:
        x0, y0, x1, y1 = self.footprint
        return x0 - margin_m <= x <= x1 + margin_m and y0 - margin_m <= y <= y1 + margin_m

    def to_json(self) -> dict[str, object]:
        return {
            "id": self.id,
            "label": self.label,
            "confidence": round(self.confidence, 4),
            "room": self.room,
            "pose": [round(v, 4) for v in self.pose],
            "size": [round(v, 4) for v in self.size],
            "seen": self.seen,
            "first_seen_s": round(self.first_seen_s, 3),
            "last_seen_s": round(self.last_seen_s, 3),
        }


@dataclass(slots=True)
class MappedRoom:
    id: str
    label: str
    confidence: float
    polygon: tuple[tuple[float, float], ...]
    mbr: BoundingRect
    candidates: tuple[tuple[str, float], ...] = ()
    area_index: int | None = None  # index in the current segmentation

    def to_json(self) -> dict[str, object]:
        return {
            "id": self.id,
            "label": self.label,
            "confidence": round(self.confidence, 4),
            "polygon": [[round(x, 3), round(y, 3)] for x, y in self.polygon],
            "mbr": self.mbr.to_json(),
            "candidates": [[name, round(p, 4)] for name, p in self.candidates[:5]],
        }


class IntegrateResult(NamedTuple):
    objects: tuple[str, ...]  # ids updated or created, one per object detection used
    furniture: tuple[str, ...]
    created: tuple[str, ...]
    skipped: int  # detections that could not be used (bad kind, non-finite numbers)


# ------------------------------------------------------------------------------ the map


def _overlap_ratio(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    """Intersection area over the smaller footprint's area."""
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    if w <= 0 or h <= 0:
        return 0.0
    area_a = max((a[2] - a[0]) * (a[3] - a[1]), 1e-6)
    area_b = max((b[2] - b[0]) * (b[3] - b[1]), 1e-6)
    return w * h / min(area_a, area_b)


def _footprints_overlap(a: MappedObject, b: MappedObject) -> bool:
    """Whether the two objects' plan rectangles (position +- half their x, y size) overlap."""
    gap = np.abs(a.position_m[:2] - b.position_m[:2]) - (a.size_m[:2] + b.size_m[:2]) / 2.0
    return bool((gap < 0.0).all())


class SemanticMap:
    def __init__(
        self,
        *,
        object_eps_m: float = 0.15,
        relabel_eps_m: float = 0.09,
        furniture_overlap: float = 0.4,
        support_tolerance_m: float = 0.1,
        memory: SurfaceMemory | None = None,
        objects_need_support: bool = True,
        confirm_seen: int = 1,
        confirm_confidence: float = 1.0,
        confirm_furniture_seen: int = 1,
        confirm_min_confidence: float = 0.0,
        room_context: bool = False,
    ) -> None:
        if not object_eps_m > 0.0:
            raise ValueError(f"object_eps_m must be > 0, got {object_eps_m}")
        if not 0.0 < relabel_eps_m <= object_eps_m:
            raise ValueError(f"relabel_eps_m must be in (0, object_eps_m={object_eps_m}], got {relabel_eps_m}")
        if not 0.0 < furniture_overlap <= 1.0:
            raise ValueError(f"furniture_overlap must be in (0, 1], got {furniture_overlap}")
        self.object_eps_m = object_eps_m
        self.relabel_eps_m = relabel_eps_m
        self.furniture_overlap = furniture_overlap
        self.support_tolerance_m = support_tolerance_m
        # The 2018 paper's cognitive attention: objects are looked for on known surfaces, so a
        # small thing seen where no mapped furniture holds it (a door jamb, a wall's edge) is a
        # proposal error, not an object.
        self.objects_need_support = objects_need_support
        # Confirmation: a one-off proposal (a fragment, a glimpse mislabelled) stays internal until
        # seen ``confirm_seen`` times or once with ``confirm_confidence``; only confirmed objects
        # are written, drawn and used to label rooms.
        if confirm_seen < 1:
            raise ValueError(f"confirm_seen must be >= 1, got {confirm_seen}")
        self.confirm_seen = confirm_seen
        self.confirm_confidence = confirm_confidence
        self.confirm_furniture_seen = confirm_furniture_seen
        self.confirm_min_confidence = confirm_min_confidence  # below it, the label is a guess
        self.room_context = room_context
        self.memory = memory
        self._objects: dict[str, MappedObject] = {}
        # merge_objects' folds, gone id -> host id: a behaviour holding a folded id (the object a
        # search sighted, which a grasp then reaches for) still finds the object it meant
        self._folded: dict[str, str] = {}
        self._furniture: dict[str, MappedFurniture] = {}
        self._rooms: list[MappedRoom] = []
        self._buckets: dict[tuple[int, int], list[str]] = {}
        self._next = {"obj": 0, "furn": 0}
        self._segmentation: RoomSegmentation | None = None

    # ------------------------------------------------------------------ access

    @property
    def objects(self) -> list[MappedObject]:
        return list(self._objects.values())

    def is_confirmed(self, obj: MappedObject) -> bool:
        confidence = obj.confidence
        if confidence < self.confirm_min_confidence:
            return False
        return obj.seen >= self.confirm_seen or confidence >= self.confirm_confidence

    @property
    def confirmed_objects(self) -> list[MappedObject]:
        """The objects seen often enough (or once surely enough) to count as mapped."""
        return [o for o in self._objects.values() if self.is_confirmed(o)]

    @property
    def furniture(self) -> list[MappedFurniture]:
        return list(self._furniture.values())

    @property
    def rooms(self) -> list[MappedRoom]:
        return list(self._rooms)

    @property
    def segmentation(self) -> RoomSegmentation | None:
        return self._segmentation

    def object(self, id: str) -> MappedObject:
        """The object ``id``, or the one it was folded into (``merge_objects``)."""
        for _ in range(len(self._folded) + 1):
            if id not in self._folded or id in self._objects:
                break
            id = self._folded[id]
        try:
            return self._objects[id]
        except KeyError:
            raise KeyError(f"no object {id!r} in the map; known: {', '.join(sorted(self._objects)) or 'none'}") from None

    def furniture_by_id(self, id: str) -> MappedFurniture:
        try:
            return self._furniture[id]
        except KeyError:
            raise KeyError(f"no furniture {id!r} in the map; known: {', '.join(sorted(self._furniture)) or 'none'}") from None

    def room(self, id: str) -> MappedRoom:
        for room in self._rooms:
            if room.id == id:
                return room
        raise KeyError(f"no room {id!r} in the map; known: {', '.join(r.id for r in self._rooms) or 'none'}")

    def objects_on(self, furniture_id: str) -> list[MappedObject]:
        return [o for o in self._objects.values() if o.on == furniture_id]

    def room_at(self, x_m: float, y_m: float) -> str | None:
        if self._segmentation is None:
            return None
        index = self._segmentation.area_at(x_m, y_m)
        return None if index is None else f"area_{index}"

    # ------------------------------------------------------------------ integration

    def _new_id(self, prefix: str) -> str:
        n = self._next[prefix]
        self._next[prefix] = n + 1
        return f"{prefix}_{n}"

    def _bucket(self, position: np.ndarray) -> tuple[int, int]:
        return int(math.floor(position[0] / self.object_eps_m)), int(math.floor(position[1] / self.object_eps_m))

    def integrate(
        self,
        detections: Iterable[Detection],
        *,
        now_s: float,
        surfaces_in_view: Iterable[str] | None = None,
    ) -> IntegrateResult:
        """Fuse one frame's detections; ``surfaces_in_view`` feeds the memory's negative evidence.

        Furniture first, so objects seen in the same frame can rest on new furniture.
        """
        dets = list(detections)
        furniture_ids: list[str] = []
        object_ids: list[str] = []
        created: list[str] = []
        skipped = 0
        good: list[Detection] = []
        for det in dets:
            if det.kind not in KINDS or not (
                all(math.isfinite(v) for v in det.position_m) and all(math.isfinite(v) and v >= 0 for v in det.size_m)
            ):
                skipped += 1
                continue
            good.append(det)
        for det in good:
            if det.kind == "furniture":
                fid, new = self._integrate_furniture(det, now_s)
                furniture_ids.append(fid)
                if new:
                    created.append(fid)
        on_surface: dict[str, list[Detection]] = {}
        for det in good:
            if det.kind == "object":
                if self.objects_need_support and self._unsupported(det):
                    skipped += 1
                    continue
                oid, new = self._integrate_object(det, now_s)
                object_ids.append(oid)
                if new:
                    created.append(oid)
                support = self._objects[oid].on
                if support is not None:
                    on_surface.setdefault(support, []).append(det)
        if created and any(c.startswith("furn_") for c in created):
            self.reattach()
        if self.memory is not None:
            in_view = set(on_surface) if surfaces_in_view is None else set(surfaces_in_view) | set(on_surface)
            for fid in sorted(in_view):
                if fid in self._furniture:
                    self.memory.observe(fid, on_surface.get(fid, ()), now_s)
        if surfaces_in_view is not None:
            seen = set(object_ids)
            for fid in set(surfaces_in_view):
                for obj in self.objects_on(fid):
                    if obj.id not in seen:
                        obj.missed += 1
        return IntegrateResult(tuple(object_ids), tuple(furniture_ids), tuple(created), skipped)

    def _unsupported(self, det: Detection) -> bool:
        position = np.asarray(det.position_m, dtype=float)
        return self.support_for(position, float(position[2] - det.size_m[2] / 2.0)) is None

    def _integrate_object(self, det: Detection, now_s: float) -> tuple[str, bool]:
        position = np.asarray(det.position_m, dtype=float)
        bx, by = self._bucket(position)
        best_id, best_d = None, math.inf
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for oid in self._buckets.get((bx + dx, by + dy), ()):
                    obj = self._objects[oid]
                    d = float(np.linalg.norm(obj.position_m - position))
                    same = obj.label == det.label or det.label in obj.votes.votes
                    limit = self.object_eps_m if same else self.relabel_eps_m
                    # Prefer a same-label match: other labels compete at a penalty.
                    score = d if same else d + self.object_eps_m
                    if d <= limit and score < best_d:
                        best_id, best_d = oid, score
        w = max(float(det.confidence), 1e-3)
        if best_id is None:
            oid = self._new_id("obj")
            votes = LabelVotes()
            votes.add(det)
            obj = MappedObject(
                id=oid, votes=votes, position_m=position, weight=w, size_m=np.asarray(det.size_m, dtype=float),
                seen=1, first_seen_s=now_s, last_seen_s=now_s,
            )
            self._objects[oid] = obj
            self._buckets.setdefault((bx, by), []).append(oid)
            self._attach(obj)
            return oid, True
        obj = self._objects[best_id]
        old_bucket = self._bucket(obj.position_m)
        obj.votes.add(det)
        obj.position_m = (obj.position_m * obj.weight + position * w) / (obj.weight + w)
        obj.size_m = (obj.size_m * obj.seen + np.asarray(det.size_m, dtype=float)) / (obj.seen + 1)
        obj.weight += w
        obj.seen += 1
        obj.missed = 0
        obj.first_seen_s = min(obj.first_seen_s, now_s)
        obj.last_seen_s = max(obj.last_seen_s, now_s)
        new_bucket = self._bucket(obj.position_m)
        if new_bucket != old_bucket:
            self._buckets[old_bucket].remove(best_id)
            self._buckets.setdefault(new_bucket, []).append(best_id)
        self._attach(obj)
        return best_id, False

    def _integrate_furniture(self, det: Detection, now_s: float) -> tuple[str, bool]:
        # the box of what was seen is around its middle, not its centroid (that sits near a table's top)
        c = np.asarray(det.box_center_m if det.box_center_m is not None else det.position_m, dtype=float)
        half = np.asarray(det.size_m, dtype=float) / 2.0
        lo, hi = c - half, c + half
        footprint = (lo[0], lo[1], hi[0], hi[1])
        matches = sorted(
            ((_overlap_ratio(footprint, f.footprint), f.id) for f in self._furniture.values()), reverse=True
        )
        matches = [(r, fid) for r, fid in matches if r >= self.furniture_overlap]
        if not matches:
            fid = self._new_id("furn")
            votes = LabelVotes()
            votes.add(det)
            item = MappedFurniture(fid, votes, lo, hi, 1, now_s, now_s)
            item.room = self.room_at(float(c[0]), float(c[1]))
            self._furniture[fid] = item
            return fid, True
        item = self._furniture[matches[0][1]]
        item.votes.add(det)
        if len(matches) == 1:  # a view spanning two mapped pieces must not grow either
            item.lo_m = np.minimum(item.lo_m, lo)
            item.hi_m = np.maximum(item.hi_m, hi)
        item.seen += 1
        item.first_seen_s = min(item.first_seen_s, now_s)
        item.last_seen_s = max(item.last_seen_s, now_s)
        x, y, _ = item.pose
        item.room = self.room_at(x, y) or item.room
        return item.id, False

    def support_for(self, position_m: Sequence[float], bottom_z_m: float) -> str | None:
        """The furniture an object at this position rests on, or None."""
        x, y = float(position_m[0]), float(position_m[1])
        if bottom_z_m < MIN_SUPPORT_HEIGHT_M:
            return None  # on the floor, even under a table
        best, best_gap = None, math.inf
        for item in self._furniture.values():
            if not item.contains_xy(x, y, margin_m=0.05):
                continue
            if item.lo_m[2] > bottom_z_m or bottom_z_m > item.top_z_m + self.support_tolerance_m:
                continue
            gap = abs(item.top_z_m - bottom_z_m)
            if gap < best_gap:
                best, best_gap = item.id, gap
        return best

    def _attach(self, obj: MappedObject) -> None:
        obj.on = self.support_for(obj.position_m, obj.bottom_z_m)
        if obj.on is not None:
            obj.room = self._furniture[obj.on].room
        else:
            obj.room = self.room_at(float(obj.position_m[0]), float(obj.position_m[1]))

    def reattach(self) -> None:
        """Recompute every object's support and room (after furniture changed)."""
        for obj in self._objects.values():
            self._attach(obj)

    def merge_furniture(self, *, same_label_gap_m: float = 0.05, any_label_overlap: float = 0.5,
                        any_label_height_m: float = 0.1) -> list[str]:
        """Fuse pieces that are one thing seen in parts; returns the ids merged away.

        Partial views of one piece (a fridge's front, then its side) give footprints that barely
        overlap, so ``integrate`` may map them apart. Two pieces are fused when they share their
        best label and their footprints are within ``same_label_gap_m``, or when their footprints
        overlap by ``any_label_overlap`` of the smaller and their tops are within
        ``any_label_height_m``, whatever the labels (a chair tucked under a desk overlaps it but
        stands taller: two things). The most seen piece keeps its id; votes, extents and counts
        are combined and objects re-attached.
        """
        def gap(a: MappedFurniture, b: MappedFurniture) -> float:
            ax0, ay0, ax1, ay1 = a.footprint
            bx0, by0, bx1, by1 = b.footprint
            dx = max(bx0 - ax1, ax0 - bx1, 0.0)
            dy = max(by0 - ay1, ay0 - by1, 0.0)
            return math.hypot(dx, dy)

        gone: list[str] = []
        changed = True
        while changed:
            changed = False
            items = sorted(self._furniture.values(), key=lambda f: (-f.seen, f.id))
            for i, keep in enumerate(items):
                for other in items[i + 1:]:
                    same = keep.label == other.label and gap(keep, other) <= same_label_gap_m
                    if not same and (_overlap_ratio(keep.footprint, other.footprint) < any_label_overlap
                                     or abs(keep.top_z_m - other.top_z_m) > any_label_height_m):
                        continue
                    for label, v in other.votes.votes.items():
                        keep.votes.votes[label] = keep.votes.votes.get(label, 0.0) + v
                    keep.votes.sightings += other.votes.sightings
                    keep.lo_m = np.minimum(keep.lo_m, other.lo_m)
                    keep.hi_m = np.maximum(keep.hi_m, other.hi_m)
                    keep.seen += other.seen
                    keep.first_seen_s = min(keep.first_seen_s, other.first_seen_s)
                    keep.last_seen_s = max(keep.last_seen_s, other.last_seen_s)
                    del self._furniture[other.id]
                    if self.memory is not None:
                        self.memory.forget(other.id)
                    gone.append(other.id)
                    changed = True
                    break
                if changed:
                    break
        if gone:
            for item in self._furniture.values():
                x, y, _ = item.pose
                item.room = self.room_at(x, y) or item.room
            self.reattach()
        return gone

    def merge_objects(self, *, radius_m: float = 0.2, max_seen_ratio: float = 0.3, min_host_seen: int = 5,
                      overlap_seen_ratio: float = 0.5, same_label_radius_m: float = 0.4) -> list[str]:
        """Fold minor duplicates into the object they are a part or a misreading of; returns the ids gone.

        One object split into proposals (a mug's handle, a spoon's ends) or read under another
        label from a few viewpoints becomes a second, rarely seen entry beside the real one. An
        object on the same support within ``radius_m`` of a much more often seen one (at most
        ``max_seen_ratio`` of its sightings, and the host seen ``min_host_seen`` times) is folded
        into it whatever the labels. Its votes are dropped, not added: a fragment's label is noise
        (a mug's handle read as a spoon) and adding it could outvote the whole object's. Two real
        neighbours are seen from the same viewpoints, so their counts are alike and they stay apart.
        A less seen entry whose footprint (position +- half its size in x and y) overlaps the
        host's is folded at up to ``overlap_seen_ratio``: two things cannot stand in the same
        place, so it is a part of the host (a hammer's handle end, seen apart from its head, is
        seen nearly as often as the whole hammer). A rare entry under the host's own label is
        folded from as far as ``same_label_radius_m``, the length of the longest catalog objects
        (a saw's handle and its thin blade come apart and are both read as a saw).
        """
        gone: list[str] = []
        items = sorted(self._objects.values(), key=lambda o: (-o.seen, o.id))
        kept: list[MappedObject] = []
        for obj in items:
            host = None
            for big in kept:
                if big.on != obj.on or big.seen < min_host_seen:
                    continue
                distance = float(np.linalg.norm(big.position_m - obj.position_m))
                reach = same_label_radius_m if obj.label == big.label else radius_m
                if distance <= reach and obj.seen <= max_seen_ratio * big.seen:
                    host = big
                    break
                if obj.seen <= overlap_seen_ratio * big.seen and _footprints_overlap(big, obj):
                    host = big
                    break
            if host is None:
                kept.append(obj)
                continue
            host.first_seen_s = min(host.first_seen_s, obj.first_seen_s)
            host.last_seen_s = max(host.last_seen_s, obj.last_seen_s)
            self._remove_object(obj.id)
            self._folded[obj.id] = host.id
            gone.append(obj.id)
        return gone

    def _remove_object(self, oid: str) -> None:
        obj = self._objects.pop(oid)
        bucket = self._buckets.get(self._bucket(obj.position_m), [])
        if oid in bucket:
            bucket.remove(oid)

    def forget_missing(self, *, after_misses: int = 3) -> list[str]:
        """Drop objects not re-seen on ``after_misses`` views of their surface in a row."""
        gone = [oid for oid, obj in self._objects.items() if obj.missed >= after_misses]
        for oid in gone:
            self._remove_object(oid)
        return gone

    # ------------------------------------------------------------------ views and rooms

    def surfaces_in_view(self, frame: CameraFrame, *, max_range_m: float = 3.5, depth_tolerance_m: float = 0.15) -> list[str]:
        """Furniture whose whole top is inside the image and not hidden (depth check at its centre)."""
        world_to_camera = np.linalg.inv(frame.camera_to_world)
        width, height = frame.size
        visible = []
        for item in self._furniture.values():
            x0, y0, x1, y1 = item.footprint
            z = item.top_z_m
            cx, cy = (x0 + x1) / 2.0, (y0 + y1) / 2.0
            pts = np.array([[x0, y0, z, 1], [x1, y0, z, 1], [x1, y1, z, 1], [x0, y1, z, 1], [cx, cy, z, 1]])
            cam = pts @ world_to_camera.T
            if (cam[:, 2] <= 0.1).any() or (cam[:, 2] > max_range_m).any():
                continue
            u = frame.fx * cam[:, 0] / cam[:, 2] + frame.cx
            v = frame.fy * cam[:, 1] / cam[:, 2] + frame.cy
            if (u < 0).any() or (u >= width).any() or (v < 0).any() or (v >= height).any():
                continue
            depth = float(frame.depth_m[int(v[4]), int(u[4])])
            if depth > 0 and depth < cam[4, 2] - depth_tolerance_m:
                continue  # something stands in front of the surface
            visible.append(item.id)
        return visible

    def update_rooms(self, grid: OccupancyGrid, knowledge: Knowledge | None = None) -> list[MappedRoom]:
        """Segment the grid into rooms (once per grid) and label them from what is mapped in them."""
        if self._segmentation is None or self._segmentation.grid is not grid:
            self._segmentation = segment_rooms(grid)
        seg = self._segmentation
        for item in self._furniture.values():
            x, y, _ = item.pose
            item.room = self.room_at(x, y)
        self.reattach()
        things: list[tuple[str, tuple[float, ...]]] = []
        for item in self._furniture.values():
            if item.seen >= self.confirm_furniture_seen:
                things.append((item.label, item.pose))
        for obj in self.confirmed_objects:
            if obj.on is not None:  # an object's room is its support's, even at the back edge
                things.append((obj.votes.best[0], self._furniture[obj.on].pose))
            else:
                things.append((obj.votes.best[0], tuple(obj.position_m)))
        labels = label_rooms(seg, things, knowledge)
        self._rooms = [
            MappedRoom(f"area_{a.index}", lab.label, lab.confidence, a.polygon, a.mbr, lab.distribution, a.index)
            for a, lab in zip(seg.areas, labels)
        ]
        if self.room_context and knowledge is not None:
            self._apply_room_context(knowledge)
        return self.rooms

    def _apply_room_context(self, knowledge: Knowledge) -> None:
        """Give each object the prior of its room's type over its candidate labels."""
        room_type = {r.id: r.label for r in self._rooms}
        cache: dict[str, dict[str, float]] = {}
        for obj in self._objects.values():
            kind = room_type.get(obj.room or "", "unknown")
            if kind == "unknown":
                obj.room_prior = None
                continue
            prior = {}
            for label in obj.votes.votes:
                if label not in cache:
                    try:
                        cache[label] = knowledge.room_distribution(label)
                    except Exception:  # a label the ontology does not know: no prior
                        cache[label] = {}
                prior[label] = float(cache[label].get(kind, 0.0))
            obj.room_prior = prior

    def set_rooms(self, rooms: Iterable[MappedRoom]) -> None:
        self._rooms = list(rooms)

    # ------------------------------------------------------------------ serialisation

    def to_json(self, *, occupancy: str = "map.yaml") -> dict[str, object]:
        objects = self.confirmed_objects
        holding = {o.on for o in objects if o.on is not None}
        furniture = []
        for item in self._furniture.values():
            if item.seen < self.confirm_furniture_seen and item.id not in holding:
                continue  # a one-off fragment (an edge seen past a door) stays internal
            entry = item.to_json()
            if self.memory is not None:
                entry.update(self.memory.to_json(item.id))
            entry.setdefault("semantic_vector", [])
            furniture.append(entry)
        return {
            "schema": SEMANTIC_MAP_SCHEMA,
            "occupancy": occupancy,
            "rooms": [r.to_json() for r in self._rooms],
            "furniture": furniture,
            "objects": [o.to_json() for o in objects],
        }

    def add_loaded(
        self,
        *,
        rooms: Iterable[MappedRoom],
        furniture: Iterable[MappedFurniture],
        objects: Iterable[MappedObject],
    ) -> None:
        """Used by the loader: put validated items back, keeping their ids and the id counters."""
        self._rooms = list(rooms)
        for item in furniture:
            self._furniture[item.id] = item
            self._bump(item.id)
        for obj in objects:
            self._objects[obj.id] = obj
            self._buckets.setdefault(self._bucket(obj.position_m), []).append(obj.id)
            self._bump(obj.id)

    def _bump(self, id: str) -> None:
        prefix, _, number = id.rpartition("_")
        if prefix in self._next and number.isdigit():
            self._next[prefix] = max(self._next[prefix], int(number) + 1)


def room_label_of(room: MappedRoom) -> RoomLabel:
    return RoomLabel(room.label, room.confidence, room.candidates)

"""Scoring a semantic map against the simulator's ground truth (benchmarks and tests only).

Usage::

    score = score_map(world, doc, object_positions=true_object_positions(session))
    score.object_recall, score.furniture_precision, score.room_iou   # ...

``doc`` is the ``errand/semantic-map/v1`` body (plain JSON types), so this module needs nothing
from perception. A mapped object matches a true one of the same label within ``object_radius_m``
(one-to-one, nearest first); a mapped piece of furniture matches a true one of the same label
whose footprint holds its centre (one-to-one: further pieces on the same true one are duplicates
and count against precision). A room's IoU is that of the mapped polygon with the best overlap
and the true rectangle, rasterised at ``resolution_m``; its label is right when that polygon's
label is the room's type.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from matplotlib.path import Path as MplPath

from sim.world_file import World, furniture_rect


@dataclass(frozen=True, slots=True)
class RoomScore:
    room: str
    type: str
    mapped: str | None  # the mapped area id overlapping best
    label: str | None
    iou: float
    typical_objects: int  # true objects in the room (for "rooms with >= 3 objects are labelled right")

    @property
    def label_right(self) -> bool:
        return self.label == self.type


@dataclass(frozen=True, slots=True)
class MapScore:
    object_recall: float
    object_precision: float
    furniture_recall: float
    furniture_precision: float
    room_label_accuracy: float
    mean_room_iou: float
    min_room_iou: float
    rooms: tuple[RoomScore, ...]
    missed_objects: tuple[str, ...] = ()
    missed_furniture: tuple[str, ...] = ()
    extra: dict[str, Any] = field(default_factory=dict)

    def as_json(self) -> dict[str, Any]:
        return {
            "object_recall": round(self.object_recall, 3), "object_precision": round(self.object_precision, 3),
            "furniture_recall": round(self.furniture_recall, 3),
            "furniture_precision": round(self.furniture_precision, 3),
            "room_label_accuracy": round(self.room_label_accuracy, 3),
            "mean_room_iou": round(self.mean_room_iou, 3), "min_room_iou": round(self.min_room_iou, 3),
            "rooms": [{"room": r.room, "type": r.type, "mapped": r.mapped, "label": r.label,
                       "iou": round(r.iou, 3), "objects": r.typical_objects} for r in self.rooms],
            "missed_objects": list(self.missed_objects), "missed_furniture": list(self.missed_furniture),
        }


def true_object_positions(model: Any, data: Any, world: World) -> dict[str, tuple[float, float, float]]:
    """Where each world object really is now (its body's position)."""
    return {obj.id: tuple(float(v) for v in data.body(obj.id).xpos) for obj in world.objects}  # type: ignore[misc]


def _match_objects(world: World, doc: Mapping[str, Any], truth: Mapping[str, Sequence[float]],
                   radius_m: float) -> tuple[int, int, list[str]]:
    pairs = []
    mapped = doc.get("objects", [])
    for i, m in enumerate(mapped):
        for obj in world.objects:
            if m["label"] != obj.type:
                continue
            d = math.dist(m["position"][:2], truth[obj.id][:2])
            if d <= radius_m:
                pairs.append((d, i, obj.id))
    used_m: set[int] = set()
    used_t: set[str] = set()
    for d, i, oid in sorted(pairs):
        if i not in used_m and oid not in used_t:
            used_m.add(i)
            used_t.add(oid)
    missed = [o.id for o in world.objects if o.id not in used_t]
    return len(used_t), len(mapped), missed


def _match_furniture(world: World, doc: Mapping[str, Any], margin_m: float = 0.15) -> tuple[int, int, list[str]]:
    mapped = doc.get("furniture", [])
    matched: set[str] = set()
    true_positive = 0
    for m in sorted(mapped, key=lambda f: -f.get("seen", 0)):
        x, y = m["pose"][:2]
        for item in world.furniture:
            if item.type == m["label"] and item.id not in matched and furniture_rect(item).contains(
                    x, y, margin_m=-margin_m):
                matched.add(item.id)
                true_positive += 1
                break
    missed = [f.id for f in world.furniture if f.id not in matched]
    return true_positive, len(mapped), missed


def _raster(world: World, resolution_m: float) -> tuple[np.ndarray, np.ndarray]:
    b = world.bounds()
    xs = np.arange(b.x_min_m + resolution_m / 2, b.x_max_m, resolution_m)
    ys = np.arange(b.y_min_m + resolution_m / 2, b.y_max_m, resolution_m)
    gx, gy = np.meshgrid(xs, ys)
    return gx.ravel(), gy.ravel()


def score_map(
    world: World,
    doc: Mapping[str, Any],
    *,
    object_positions: Mapping[str, Sequence[float]],
    object_radius_m: float = 0.3,
    resolution_m: float = 0.05,
) -> MapScore:
    found, n_mapped, missed_objects = _match_objects(world, doc, object_positions, object_radius_m)
    f_found, f_mapped, missed_furniture = _match_furniture(world, doc)
    gx, gy = _raster(world, resolution_m)
    pts = np.stack([gx, gy], axis=1)
    masks = {}
    for room in doc.get("rooms", []):
        poly = room.get("polygon") or []
        masks[room["id"]] = (MplPath(np.asarray(poly, float)).contains_points(pts) if len(poly) >= 3
                             else np.zeros(len(pts), bool), room["label"])
    rooms = []
    object_rooms: dict[str, int] = {}
    for obj in world.objects:
        support = world.furniture_by_id(obj.support)
        object_rooms[support.room] = object_rooms.get(support.room, 0) + 1
    for room in world.rooms:
        r = room.rect
        truth = (gx >= r.x_min_m) & (gx <= r.x_max_m) & (gy >= r.y_min_m) & (gy <= r.y_max_m)
        best = (None, None, 0.0)
        for rid, (mask, label) in masks.items():
            inter = np.count_nonzero(mask & truth)
            if inter:
                iou = inter / np.count_nonzero(mask | truth)
                if iou > best[2]:
                    best = (rid, label, float(iou))
        rooms.append(RoomScore(room.id, room.type, best[0], best[1], best[2], object_rooms.get(room.id, 0)))
    n_obj, n_furn = len(world.objects), len(world.furniture)
    ious = [r.iou for r in rooms] or [0.0]
    return MapScore(
        object_recall=found / n_obj if n_obj else 1.0,
        object_precision=found / n_mapped if n_mapped else (1.0 if not n_obj else 0.0),
        furniture_recall=f_found / n_furn if n_furn else 1.0,
        furniture_precision=f_found / f_mapped if f_mapped else (1.0 if not n_furn else 0.0),
        room_label_accuracy=sum(r.label_right for r in rooms) / len(rooms) if rooms else 1.0,
        mean_room_iou=float(np.mean(ious)), min_room_iou=float(np.min(ious)),
        rooms=tuple(rooms), missed_objects=tuple(missed_objects), missed_furniture=tuple(missed_furniture),
    )

"""The ``errand/semantic-map/v1`` JSON on disk, beside the Nav2 map it refers to.

Usage::

    save_semantic_map(smap, "maps/house.json", grid=grid)   # house.json + house.yaml/.pgm, atomic
    smap, saved_grid = load_semantic_map("maps/house.json", knowledge=k)   # SemanticMapError if bad
    check_same_house(current_grid, saved_grid, where="maps/house.json")   # ForeignMapError if not

Loading validates everything before building anything and names the file and the field path
("house.json: furniture[2].pose: expected 3 numbers, got 2"). The house check compares the
occupied cells of the two grids after aligning their origins: walls and furniture must agree
(within ``tolerance_m``); small objects standing on furniture do not show in the grid, so they may
have moved freely.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np
from scipy import ndimage

from executive.atomic import write_text_atomic
from executive.messages import OccupancyGrid
from perception.bounding_rect import BoundingRect
from perception.occupancy.map_io import MapFileError, load_nav2_map, save_nav2_map
from perception.semantic_map import (
    SEMANTIC_MAP_SCHEMA,
    LabelVotes,
    MappedFurniture,
    MappedObject,
    MappedRoom,
    SemanticMap,
)
from perception.surface_memory import SurfaceMemory


class SemanticMapError(ValueError):
    """A semantic map file that cannot be used; names the file and the field path."""

    def __init__(self, file: str, field: str, message: str) -> None:
        self.file = file
        self.field = field
        self.message = message
        super().__init__(f"{file}: {field}: {message}" if field else f"{file}: {message}")


class ForeignMapError(SemanticMapError):
    """The saved map was made in another house (or the house's walls or furniture changed)."""


# ---------------------------------------------------------------------------------- saving


def save_semantic_map(
    smap: SemanticMap, json_path: str | os.PathLike[str], *, grid: OccupancyGrid | None = None
) -> list[Path]:
    """Write the JSON (and, with ``grid``, the Nav2 map beside it, first). Returns the paths."""
    json_path = Path(json_path)
    yaml_path = json_path.with_suffix(".yaml")
    written: list[Path] = []
    if grid is not None:
        save_nav2_map(grid, yaml_path)
        written += [yaml_path, yaml_path.with_suffix(".pgm")]
    doc = smap.to_json(occupancy=yaml_path.name)
    write_text_atomic(json_path, json.dumps(doc, indent=1) + "\n")
    return [json_path, *written]


# ---------------------------------------------------------------------------------- loading


class _Checker:
    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, field: str, message: str) -> SemanticMapError:
        return SemanticMapError(self.file, field, message)

    def mapping(self, value: Any, field: str, required: tuple[str, ...]) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(field, f"expected an object, got {type(value).__name__}")
        missing = [k for k in required if k not in value]
        if missing:
            raise self.fail(field, f"missing {', '.join(repr(m) for m in missing)} (needs {', '.join(required)})")
        return value

    def items(self, value: Any, field: str) -> list[Any]:
        if not isinstance(value, list):
            raise self.fail(field, f"expected a list, got {type(value).__name__}")
        return value

    def number(self, value: Any, field: str, *, low: float | None = None, high: float | None = None) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise self.fail(field, f"expected a finite number, got {value!r}")
        if (low is not None and value < low) or (high is not None and value > high):
            raise self.fail(field, f"expected a number in [{low}, {high}], got {value!r}")
        return float(value)

    def numbers(self, value: Any, field: str, count: int | None) -> list[float]:
        items = self.items(value, field)
        if count is not None and len(items) != count:
            raise self.fail(field, f"expected {count} numbers, got {len(items)}")
        return [self.number(v, f"{field}[{i}]") for i, v in enumerate(items)]

    def text(self, value: Any, field: str) -> str:
        if not isinstance(value, str) or not value:
            raise self.fail(field, f"expected a non-empty string, got {value!r}")
        return value

    def optional_id(self, value: Any, field: str, known: set[str], what: str) -> str | None:
        if value is None:
            return None
        name = self.text(value, field)
        if name not in known:
            raise self.fail(field, f"unknown {what} {name!r}; known: {', '.join(sorted(known)) or 'none'}")
        return name


def read_semantic_map_json(path: str | os.PathLike[str]) -> dict[str, Any]:
    where = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SemanticMapError(where, "", "semantic map file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SemanticMapError(where, "", f"cannot read the file ({exc})") from None
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise SemanticMapError(where, "", f"not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})") from None
    return doc


def parse_semantic_map(
    doc: Any, *, file: str = "<semantic map>", memory: SurfaceMemory | None = None
) -> SemanticMap:
    """Validate a parsed document completely, then build the map."""
    check = _Checker(file)
    doc = check.mapping(doc, "", ("schema", "occupancy", "rooms", "furniture", "objects"))
    if doc["schema"] != SEMANTIC_MAP_SCHEMA:
        raise check.fail("schema", f"expected {SEMANTIC_MAP_SCHEMA!r}, got {doc['schema']!r}")
    check.text(doc["occupancy"], "occupancy")

    rooms: list[MappedRoom] = []
    room_ids: set[str] = set()
    for i, raw in enumerate(check.items(doc["rooms"], "rooms")):
        f = f"rooms[{i}]"
        raw = check.mapping(raw, f, ("id", "label", "confidence", "polygon", "mbr"))
        rid = check.text(raw["id"], f"{f}.id")
        if rid in room_ids:
            raise check.fail(f"{f}.id", f"duplicate room id {rid!r}")
        room_ids.add(rid)
        polygon = tuple(
            tuple(check.numbers(p, f"{f}.polygon[{j}]", 2)) for j, p in enumerate(check.items(raw["polygon"], f"{f}.polygon"))
        )
        mbr = check.mapping(raw["mbr"], f"{f}.mbr", ("center", "size", "yaw"))
        center = check.numbers(mbr["center"], f"{f}.mbr.center", 2)
        size = check.numbers(mbr["size"], f"{f}.mbr.size", 2)
        if min(size) < 0:
            raise check.fail(f"{f}.mbr.size", f"sizes must be >= 0, got {size}")
        candidates = []
        for j, c in enumerate(check.items(raw.get("candidates", []), f"{f}.candidates")):
            pair = check.items(c, f"{f}.candidates[{j}]")
            if len(pair) != 2:
                raise check.fail(f"{f}.candidates[{j}]", f"expected [label, probability], got {pair!r}")
            candidates.append((check.text(pair[0], f"{f}.candidates[{j}][0]"),
                               check.number(pair[1], f"{f}.candidates[{j}][1]", low=0.0, high=1.0)))
        rooms.append(MappedRoom(
            id=rid,
            label=check.text(raw["label"], f"{f}.label"),
            confidence=check.number(raw["confidence"], f"{f}.confidence", low=0.0, high=1.0),
            polygon=polygon,  # type: ignore[arg-type]
            mbr=BoundingRect((center[0], center[1]), (size[0], size[1]), check.number(mbr["yaw"], f"{f}.mbr.yaw")),
            candidates=tuple(candidates),
        ))

    furniture: list[MappedFurniture] = []
    furniture_ids: set[str] = set()
    memories: list[tuple[str, dict[str, Any]]] = []
    for i, raw in enumerate(check.items(doc["furniture"], "furniture")):
        f = f"furniture[{i}]"
        raw = check.mapping(raw, f, ("id", "label", "confidence", "room", "pose", "size", "seen"))
        fid = check.text(raw["id"], f"{f}.id")
        if fid in furniture_ids:
            raise check.fail(f"{f}.id", f"duplicate furniture id {fid!r}")
        furniture_ids.add(fid)
        label = check.text(raw["label"], f"{f}.label")
        confidence = check.number(raw["confidence"], f"{f}.confidence", low=0.0, high=1.0)
        x, y, yaw = check.numbers(raw["pose"], f"{f}.pose", 3)
        sx, sy, top = check.numbers(raw["size"], f"{f}.size", 3)
        if min(sx, sy, top) < 0:
            raise check.fail(f"{f}.size", f"sizes must be >= 0, got {[sx, sy, top]}")
        seen = _count(check, raw["seen"], f"{f}.seen")
        first = check.number(raw.get("first_seen_s", 0.0), f"{f}.first_seen_s")
        last = check.number(raw.get("last_seen_s", first), f"{f}.last_seen_s")
        check.numbers(raw.get("semantic_vector", []), f"{f}.semantic_vector", None)
        if "memory" in raw:
            memories.append((fid, _memory(check, raw["memory"], f"{f}.memory")))
        item = MappedFurniture(
            id=fid, votes=_votes(label, confidence, seen),
            lo_m=np.array([x - sx / 2, y - sy / 2, 0.0]), hi_m=np.array([x + sx / 2, y + sy / 2, top]),
            seen=seen, first_seen_s=first, last_seen_s=last, yaw_rad=yaw,
        )
        item.room = check.optional_id(raw["room"], f"{f}.room", room_ids, "room")
        furniture.append(item)

    objects: list[MappedObject] = []
    object_ids: set[str] = set()
    for i, raw in enumerate(check.items(doc["objects"], "objects")):
        f = f"objects[{i}]"
        raw = check.mapping(raw, f, ("id", "label", "confidence", "on", "position", "first_seen_s", "last_seen_s", "seen"))
        oid = check.text(raw["id"], f"{f}.id")
        if oid in object_ids:
            raise check.fail(f"{f}.id", f"duplicate object id {oid!r}")
        object_ids.add(oid)
        label = check.text(raw["label"], f"{f}.label")
        confidence = check.number(raw["confidence"], f"{f}.confidence", low=0.0, high=1.0)
        seen = _count(check, raw["seen"], f"{f}.seen")
        size = check.numbers(raw.get("size", [0.0, 0.0, 0.0]), f"{f}.size", 3)
        obj = MappedObject(
            id=oid, votes=_votes(label, confidence, seen),
            position_m=np.array(check.numbers(raw["position"], f"{f}.position", 3)),
            weight=max(confidence * seen, 1e-3), size_m=np.array(size), seen=seen,
            first_seen_s=check.number(raw["first_seen_s"], f"{f}.first_seen_s"),
            last_seen_s=check.number(raw["last_seen_s"], f"{f}.last_seen_s"),
        )
        obj.on = check.optional_id(raw["on"], f"{f}.on", furniture_ids, "furniture")
        obj.room = check.optional_id(raw.get("room"), f"{f}.room", room_ids, "room")
        objects.append(obj)

    smap = SemanticMap(memory=memory)
    smap.add_loaded(rooms=rooms, furniture=furniture, objects=objects)
    if memory is not None:
        for fid, mem in memories:
            memory.restore(fid, mem)
    return smap


def _count(check: _Checker, value: Any, field: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise check.fail(field, f"expected a whole number >= 0, got {value!r}")
    return value


def _votes(label: str, confidence: float, seen: int) -> LabelVotes:
    n = max(seen, 1)
    return LabelVotes({label: confidence * n}, float(n))


def _memory(check: _Checker, raw: Any, field: str) -> dict[str, Any]:
    raw = check.mapping(raw, field, ("views", "weights", "history"))
    _count(check, raw["views"], f"{field}.views")
    if raw.get("last_view_s") is not None:
        check.number(raw["last_view_s"], f"{field}.last_view_s")
    weights = check.mapping(raw["weights"], f"{field}.weights", ())
    for k, v in weights.items():
        check.number(v, f"{field}.weights.{k}", low=0.0)
    if raw.get("totals") is not None:  # optional: maps written before it are read from the history
        for k, v in check.mapping(raw["totals"], f"{field}.totals", ()).items():
            check.number(v, f"{field}.totals.{k}", low=0.0)
    for j, s in enumerate(check.items(raw["history"], f"{field}.history")):
        g = f"{field}.history[{j}]"
        s = check.mapping(s, g, ("label", "confidence", "stamp_s", "position"))
        check.text(s["label"], f"{g}.label")
        check.number(s["confidence"], f"{g}.confidence", low=0.0, high=1.0)
        check.number(s["stamp_s"], f"{g}.stamp_s")
        check.numbers(s["position"], f"{g}.position", 3)
    return raw


def load_semantic_map(
    json_path: str | os.PathLike[str], *, memory: SurfaceMemory | None = None
) -> tuple[SemanticMap, OccupancyGrid]:
    """The map and the Nav2 grid it refers to; ``SemanticMapError`` for anything wrong."""
    where = str(json_path)
    doc = read_semantic_map_json(json_path)
    smap = parse_semantic_map(doc, file=where, memory=memory)
    grid_path = Path(doc["occupancy"])
    if not grid_path.is_absolute():
        grid_path = Path(json_path).parent / grid_path
    try:
        grid = load_nav2_map(grid_path)
    except MapFileError as exc:
        raise SemanticMapError(where, "occupancy", f"the occupancy map it refers to cannot be loaded: {exc}") from None
    return smap, grid


# ------------------------------------------------------------------------------ same house?


def _shift_to(grid: OccupancyGrid, other: OccupancyGrid) -> np.ndarray:
    """``grid.occupied`` resampled on ``other``'s cells (same resolution, origins aligned)."""
    res = other.resolution_m
    dr = int(round((grid.origin_m[1] - other.origin_m[1]) / res))
    dc = int(round((grid.origin_m[0] - other.origin_m[0]) / res))
    out = np.zeros(other.shape, dtype=bool)
    rows, cols = grid.shape
    r0, c0 = max(dr, 0), max(dc, 0)
    r1, c1 = min(dr + rows, other.shape[0]), min(dc + cols, other.shape[1])
    if r1 > r0 and c1 > c0:
        out[r0:r1, c0:c1] = grid.occupied[r0 - dr : r1 - dr, c0 - dc : c1 - dc]
    return out


def check_same_house(
    current: OccupancyGrid,
    saved: OccupancyGrid,
    *,
    where: str = "<semantic map>",
    tolerance_m: float = 0.1,
    max_blob_m2: float = 0.25,
) -> float:
    """Raise ``ForeignMapError`` unless walls and furniture agree; returns the agreement in [0, 1].

    A cell disagrees when it is occupied in one grid and nothing is occupied within
    ``tolerance_m`` of it in the other. Any connected patch of disagreement larger than
    ``max_blob_m2`` (a wall, a piece of furniture moved) refuses the map.
    """
    if abs(current.resolution_m - saved.resolution_m) > 1e-9:
        raise ForeignMapError(where, "occupancy",
                              f"the saved map's resolution {saved.resolution_m} m differs from the current {current.resolution_m} m")
    now = np.asarray(current.occupied, dtype=bool)
    then = _shift_to(saved, current)
    radius = max(1, int(round(tolerance_m / current.resolution_m)))
    disk = ndimage.iterate_structure(ndimage.generate_binary_structure(2, 1), radius)
    only_now = now & ~ndimage.binary_dilation(then, structure=disk)
    only_then = then & ~ndimage.binary_dilation(now, structure=disk)
    union = max(int(np.count_nonzero(now | then)), 1)
    agreement = 1.0 - (np.count_nonzero(only_now) + np.count_nonzero(only_then)) / union
    cell_m2 = current.resolution_m**2
    for mask, what in ((only_then, "occupied in the saved map but free now"), (only_now, "occupied now but free in the saved map")):
        parts, count = ndimage.label(mask, structure=np.ones((3, 3), dtype=bool))
        if count == 0:
            continue
        sizes = np.bincount(parts.ravel())[1:]
        biggest = int(np.argmax(sizes))
        area = float(sizes[biggest]) * cell_m2
        if area > max_blob_m2:
            rows, cols = np.nonzero(parts == biggest + 1)
            x, y = current.cell_to_world(int(rows.mean()), int(cols.mean()))
            raise ForeignMapError(
                where, "occupancy",
                f"this map is from another house or its walls/furniture changed: {area:.2f} m2 near "
                f"({x:.1f}, {y:.1f}) is {what} (structure agreement {agreement:.0%}); "
                "map the house again with `errand map`",
            )
    return agreement

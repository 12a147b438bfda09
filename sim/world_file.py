"""World files (schema ``errand/world/v1``): loading, validation and the derived geometry.

    world = load_world("seed_apartment")          # an embedded world
    world = load_world("house.yaml")              # or a YAML / JSON file
    world.furniture_by_id("table_a").size_m

Everything is validated before a World is returned; the first problem raises WorldFileError,
which names the file, the path of the bad field and what was expected.
"""

from __future__ import annotations

import importlib.resources
import json
import math
import os
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from executive.field_hints import describe as _kind
from executive.field_hints import did_you_mean as _did_you_mean
from executive.messages import Pose2D, Rect
from sim.catalog_loader import Catalog, load_catalog

SCHEMA = "errand/world/v1"
DEFAULT_WORLD = "seed_apartment"
WALL_THICKNESS_M = 0.1
WALL_HEIGHT_M = 2.5
MIN_DOOR_WIDTH_M = 0.7
DOOR_CLEARANCE_M = 0.6  # no furniture footprint within this distance of a door centre
ROBOT_RADIUS_M = 0.275
OBJECT_EDGE_MARGIN_M = 0.03  # auto-arranged objects keep this far from the support's edge
OBJECT_GAP_M = 0.03  # and this far from each other
COMFORT_GAP_M = 0.1  # and prefer this far
MAX_COORDINATE_M = 1000.0
MAX_FURNITURE_SIZE_M = 10.0
_EPS = 1e-6
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when available
_ID_PATTERN = re.compile(r"^[A-Za-z][A-Za-z0-9_\-]*$")
_SPOKEN_SEPARATORS = re.compile(r"[_\-\s]+")
_CLAUSE_WORDS = frozenset({"and", "then"})


class WorldFileError(ValueError):
    """A world file is malformed; ``file``, ``field`` (e.g. "furniture[3].room") and ``message``."""

    def __init__(self, file: str, field: str, message: str) -> None:
        self.file = file
        self.field = field
        self.message = message
        super().__init__(f"{file}: {field}: {message}" if field else f"{file}: {message}")


@dataclass(frozen=True, slots=True)
class RoomSpec:
    id: str
    type: str
    rect: Rect


@dataclass(frozen=True, slots=True)
class DoorSpec:
    rooms: tuple[str, str]
    center_m: tuple[float, float]
    width_m: float


@dataclass(frozen=True, slots=True)
class FurnitureSpec:
    """``size_m`` is length along the furniture's own x axis (rotated by yaw), width, height."""

    id: str
    type: str
    room: str
    pose: Pose2D
    size_m: tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    """``at_m`` is the offset in the support's frame; always resolved after loading."""

    id: str
    type: str
    support: str
    at_m: tuple[float, float]


@dataclass(frozen=True, slots=True)
class WallSegment:
    """The centre line of a wall piece (axis-aligned), already cut at door openings."""

    start_m: tuple[float, float]
    end_m: tuple[float, float]

    @property
    def length_m(self) -> float:
        return math.dist(self.start_m, self.end_m)


@dataclass(frozen=True, slots=True)
class World:
    name: str
    source: str
    rooms: tuple[RoomSpec, ...]
    doors: tuple[DoorSpec, ...]
    furniture: tuple[FurnitureSpec, ...]
    objects: tuple[ObjectSpec, ...]
    robot_start: Pose2D
    user_pose: Pose2D

    def room(self, id: str) -> RoomSpec:
        for room in self.rooms:
            if room.id == id:
                return room
        raise KeyError(_unknown("room", id, [r.id for r in self.rooms]))

    def furniture_by_id(self, id: str) -> FurnitureSpec:
        for item in self.furniture:
            if item.id == id:
                return item
        raise KeyError(_unknown("furniture", id, [f.id for f in self.furniture]))

    def object_by_id(self, id: str) -> ObjectSpec:
        for item in self.objects:
            if item.id == id:
                return item
        raise KeyError(_unknown("object", id, [o.id for o in self.objects]))

    def room_at(self, x_m: float, y_m: float) -> RoomSpec | None:
        """The first room whose rectangle contains the point (borders belong to both rooms)."""
        for room in self.rooms:
            if room.rect.contains(x_m, y_m):
                return room
        return None

    def bounds(self) -> Rect:
        """The bounding rectangle of all rooms."""
        return Rect(
            min(r.rect.x_min_m for r in self.rooms),
            min(r.rect.y_min_m for r in self.rooms),
            max(r.rect.x_max_m for r in self.rooms),
            max(r.rect.y_max_m for r in self.rooms),
        )


# ---------------------------------------------------------------------------------------------
# Geometry shared by validation, the scene builder and the place index.


def footprint_corners(pose: Pose2D, length_m: float, width_m: float) -> list[tuple[float, float]]:
    """Corners (counter-clockwise) of a rectangle centred on ``pose`` and rotated by its yaw."""
    c, s = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    hx, hy = length_m / 2, width_m / 2
    return [
        (pose.x_m + c * dx - s * dy, pose.y_m + s * dx + c * dy)
        for dx, dy in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))
    ]


def furniture_corners(item: FurnitureSpec) -> list[tuple[float, float]]:
    return footprint_corners(item.pose, item.size_m[0], item.size_m[1])


def furniture_rect(item: FurnitureSpec) -> Rect:
    """Axis-aligned bounding rectangle of the (rotated) footprint."""
    xs, ys = zip(*furniture_corners(item))
    return Rect(min(xs), min(ys), max(xs), max(ys))


def support_top_m(item: FurnitureSpec, catalog: Catalog | None = None) -> float:
    """Height of the surface objects rest on."""
    kind = (catalog or load_catalog()).furniture_types[item.type]
    return item.size_m[2] * kind.support_height


def support_surface(item: FurnitureSpec, catalog: Catalog | None = None) -> Rect:
    """The resting surface in the furniture's own frame (metres)."""
    fx0, fy0, fx1, fy1 = (catalog or load_catalog()).furniture_types[item.type].support_rect
    length, width, _ = item.size_m
    return Rect(fx0 * length, fy0 * width, fx1 * length, fy1 * width)


def furniture_to_world(item: FurnitureSpec, local_xy: tuple[float, float]) -> tuple[float, float]:
    c, s = math.cos(item.pose.yaw_rad), math.sin(item.pose.yaw_rad)
    x, y = local_xy
    return (item.pose.x_m + c * x - s * y, item.pose.y_m + s * x + c * y)


def object_rest_position_m(
    world: World, obj: ObjectSpec, catalog: Catalog | None = None
) -> tuple[float, float, float]:
    """Where the object's bottom centre rests in the world frame (x, y, support top)."""
    support = world.furniture_by_id(obj.support)
    x, y = furniture_to_world(support, obj.at_m)
    return (x, y, support_top_m(support, catalog))


def rects_overlap(a: Sequence[tuple[float, float]], b: Sequence[tuple[float, float]]) -> bool:
    """Whether two convex quadrilaterals overlap with positive area (touching is fine)."""
    for poly in (a, b):
        for i in range(len(poly)):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % len(poly)]
            nx, ny = y0 - y1, x1 - x0
            norm = math.hypot(nx, ny)
            if norm < _EPS:
                continue
            pa = [(nx * x + ny * y) / norm for x, y in a]
            pb = [(nx * x + ny * y) / norm for x, y in b]
            if min(pa) >= max(pb) - _EPS or min(pb) >= max(pa) - _EPS:
                return False
    return True


def point_to_polygon_m(point: tuple[float, float], poly: Sequence[tuple[float, float]]) -> float:
    """Distance from a point to a convex polygon (0 inside)."""
    px, py = point
    inside = True
    best = math.inf
    for i in range(len(poly)):
        (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % len(poly)]
        if (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0) < 0:
            inside = False
        best = min(best, _point_to_segment_m(point, (x0, y0), (x1, y1)))
    return 0.0 if inside else best


def _point_to_segment_m(
    p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]
) -> float:
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    length2 = dx * dx + dy * dy
    if length2 < _EPS**2:
        t = 0.0
    else:
        t = max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / length2))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def shared_wall(a: Rect, b: Rect) -> tuple[str, float, float, float] | None:
    """The border two rooms share: ("x", x, y_lo, y_hi) or ("y", y, x_lo, x_hi); None if none."""
    for line_a, line_b in ((a.x_max_m, b.x_min_m), (a.x_min_m, b.x_max_m)):
        if abs(line_a - line_b) < _EPS:
            lo, hi = max(a.y_min_m, b.y_min_m), min(a.y_max_m, b.y_max_m)
            if hi - lo > _EPS:
                return ("x", line_a, lo, hi)
    for line_a, line_b in ((a.y_max_m, b.y_min_m), (a.y_min_m, b.y_max_m)):
        if abs(line_a - line_b) < _EPS:
            lo, hi = max(a.x_min_m, b.x_min_m), min(a.x_max_m, b.x_max_m)
            if hi - lo > _EPS:
                return ("y", line_a, lo, hi)
    return None


def wall_segments(world: World) -> list[WallSegment]:
    """Wall centre lines: every room border once (shared borders merged), doors cut out.

    Pieces are extended by half the wall thickness at the outer ends of a border so corners
    close; they are not extended into door openings.
    """
    lines: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for room in world.rooms:
        r = room.rect
        for key, lo, hi in (
            (("y", r.y_min_m), r.x_min_m, r.x_max_m),
            (("y", r.y_max_m), r.x_min_m, r.x_max_m),
            (("x", r.x_min_m), r.y_min_m, r.y_max_m),
            (("x", r.x_max_m), r.y_min_m, r.y_max_m),
        ):
            lines.setdefault((key[0], round(key[1], 6)), []).append((lo, hi))
    cuts: dict[tuple[str, float], list[tuple[float, float]]] = {}
    rooms = {room.id: room for room in world.rooms}
    for door in world.doors:
        wall = shared_wall(rooms[door.rooms[0]].rect, rooms[door.rooms[1]].rect)
        if wall is None:
            continue
        axis, line, _, _ = wall
        along = door.center_m[1] if axis == "x" else door.center_m[0]
        cuts.setdefault((axis, round(line, 6)), []).append(
            (along - door.width_m / 2, along + door.width_m / 2)
        )
    half = WALL_THICKNESS_M / 2
    segments: list[WallSegment] = []
    for key in sorted(lines):
        axis, line = key
        for lo, hi in _merge(lines[key]):
            pieces = [(lo - half, hi + half)]
            for cut_lo, cut_hi in sorted(cuts.get(key, [])):
                next_pieces = []
                for p_lo, p_hi in pieces:
                    if cut_hi <= p_lo or cut_lo >= p_hi:
                        next_pieces.append((p_lo, p_hi))
                        continue
                    next_pieces.extend(
                        piece
                        for piece in ((p_lo, cut_lo), (cut_hi, p_hi))
                        if piece[1] - piece[0] > 1e-3
                    )
                pieces = next_pieces
            for p_lo, p_hi in pieces:
                if axis == "x":
                    segments.append(WallSegment((line, p_lo), (line, p_hi)))
                else:
                    segments.append(WallSegment((p_lo, line), (p_hi, line)))
    return segments


def _merge(intervals: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
    merged: list[list[float]] = []
    for lo, hi in sorted(intervals):
        if merged and lo <= merged[-1][1] + _EPS:
            merged[-1][1] = max(merged[-1][1], hi)
        else:
            merged.append([lo, hi])
    return [(lo, hi) for lo, hi in merged]


# ---------------------------------------------------------------------------------------------
# Loading.


def embedded_world_names() -> list[str]:
    """Names of the worlds shipped with errand, the default first."""
    folder = importlib.resources.files("sim.worlds")
    names = sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))
    return sorted(names, key=lambda n: n != DEFAULT_WORLD)


def embedded_world_text(name: str) -> str:
    """The YAML source of an embedded world: a starting point for a user's own."""
    return importlib.resources.files("sim.worlds").joinpath(f"{name}.yaml").read_text("utf-8")


def load_world(ref: str | os.PathLike[str]) -> World:
    """A world from a YAML/JSON file path or the name of an embedded world."""
    if isinstance(ref, str) and ref in embedded_world_names():
        text = embedded_world_text(ref)
        return parse_world_text(text, file=f"{ref}.yaml", source=f"embedded:{ref}")
    path = Path(ref)
    label = path.name or str(ref)
    if not path.is_file():
        embedded = embedded_world_names()
        hint = _did_you_mean(str(ref), embedded)
        raise WorldFileError(
            label, "", f"no such world file; embedded worlds are: {', '.join(embedded)}{hint}"
        )
    try:
        text = path.read_text("utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise WorldFileError(label, "", f"cannot read the file: {error}") from error
    return parse_world_text(text, file=label, source=str(path), json_syntax=path.suffix == ".json")


def parse_world_text(text: str, *, file: str, source: str, json_syntax: bool = False) -> World:
    """A world from the text of a YAML (or JSON) document."""
    if json_syntax:
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise WorldFileError(
                file, "", f"JSON syntax error at line {error.lineno}: {error.msg}"
            ) from error
    else:
        try:
            data = yaml.load(text, Loader=_YAML_LOADER)
        except yaml.YAMLError as error:
            mark = getattr(error, "problem_mark", None)
            where = f" at line {mark.line + 1}" if mark is not None else ""
            problem = getattr(error, "problem", None) or str(error)
            raise WorldFileError(file, "", f"YAML syntax error{where}: {problem}") from error
    return parse_world(data, file=file, source=source)


def parse_world(data: object, *, file: str = "<world>", source: str = "") -> World:
    """A world from already-parsed data (a dict as read from YAML/JSON)."""
    return _Parser(file, load_catalog()).world(data, source or file)


# ---------------------------------------------------------------------------------------------
# Validation.


def _unknown(what: str, name: str, options: Sequence[str]) -> str:
    listed = ", ".join(sorted(options)) if len(options) <= 30 else f"{len(options)} known names"
    return f"unknown {what} {name!r}; expected one of: {listed}{_did_you_mean(name, list(options))}"


_TOP_KEYS = ("schema", "name", "rooms", "doors", "furniture", "objects", "robot", "user")


class _Parser:
    def __init__(self, file: str, catalog: Catalog) -> None:
        self.file = file
        self.catalog = catalog

    def fail(self, field: str, message: str) -> WorldFileError:
        return WorldFileError(self.file, field, message)

    # --- typed readers ---------------------------------------------------------------------

    def mapping(
        self, value: object, field: str, keys: Sequence[str], required: Sequence[str]
    ) -> dict[str, Any]:
        if not isinstance(value, dict):
            expected = f"expected a mapping with keys {', '.join(keys)}"
            raise self.fail(field, f"{expected}, got {_kind(value)}")
        for key in value:
            if not isinstance(key, str) or key not in keys:
                name = key if isinstance(key, str) else repr(key)
                prefix = f"{field}." if field else ""
                raise self.fail(f"{prefix}{name}", _unknown("key", str(name), list(keys)))
        for key in required:
            if key not in value:
                prefix = f"{field}." if field else ""
                raise self.fail(f"{prefix}{key}", "missing required field")
        return value

    def items(self, value: object, field: str) -> list[Any]:
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.fail(field, f"expected a list, got {_kind(value)}")
        return value

    def number(self, value: object, field: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(field, f"expected a number, got {_kind(value)}")
        try:
            result = float(value)
        except OverflowError:
            result = math.inf
        if not math.isfinite(result) or abs(result) > MAX_COORDINATE_M:
            limit = f"±{MAX_COORDINATE_M:g}"
            raise self.fail(field, f"expected a finite number within {limit}, got {value!r}")
        return result

    def numbers(
        self, value: object, field: str, lengths: Sequence[int], meaning: str
    ) -> tuple[float, ...]:
        if not isinstance(value, list) or len(value) not in lengths:
            raise self.fail(field, f"expected {meaning}, got {_kind(value)}")
        return tuple(self.number(v, f"{field}[{i}]") for i, v in enumerate(value))

    def identifier(self, value: object, field: str) -> str:
        if not isinstance(value, str) or not _ID_PATTERN.match(value):
            expected = "expected an id (letters, digits, '_' or '-', starting with a letter)"
            raise self.fail(field, f"{expected}, got {_kind(value)}")
        return value

    def choice(self, value: object, field: str, what: str, options: Sequence[str]) -> str:
        if not isinstance(value, str):
            raise self.fail(field, f"expected the name of a {what}, got {_kind(value)}")
        if value not in options:
            raise self.fail(field, _unknown(what, value, options))
        return value

    def pose(self, value: object, field: str) -> Pose2D:
        xs = self.numbers(value, field, (2, 3), "[x, y] or [x, y, yaw] in metres and radians")
        return Pose2D(xs[0], xs[1], xs[2] if len(xs) == 3 else 0.0)

    # --- sections ------------------------------------------------------------------------

    def world(self, data: object, source: str) -> World:
        top = self.mapping(data, "", _TOP_KEYS, ("schema", "rooms", "robot"))
        if top["schema"] != SCHEMA:
            raise self.fail("schema", f"expected {SCHEMA!r}, got {top['schema']!r}")
        name = top.get("name", Path(self.file).stem)
        if not isinstance(name, str) or not name:
            raise self.fail("name", f"expected a non-empty string, got {_kind(name)}")
        self.ids: dict[str, str] = {}
        self.spoken_ids: dict[str, str] = {}
        rooms = self.rooms(top["rooms"])
        doors = self.doors(top.get("doors"), rooms)
        furniture = self.furniture(top.get("furniture"), rooms, doors)
        objects = self.objects(top.get("objects"), furniture)
        robot = self.mapping(top["robot"], "robot", ("start",), ("start",))
        robot_start = self.pose(robot["start"], "robot.start")
        self.free_pose(robot_start, "robot.start", rooms, furniture, ROBOT_RADIUS_M)
        user_pose = robot_start
        if top.get("user") is not None:
            user = self.mapping(top["user"], "user", ("pose",), ("pose",))
            user_pose = self.pose(user["pose"], "user.pose")
            self.free_pose(user_pose, "user.pose", rooms, furniture, 0.0)
        world = World(name, source, rooms, doors, furniture, objects, robot_start, user_pose)
        from sim.world_navigability import navigability_problems  # it needs the World built

        for problem in navigability_problems(world):
            raise self.fail(problem.field, problem.message)
        return world

    def claim_id(self, value: object, field: str) -> str:
        ident = self.identifier(value, field)
        if ident in self.ids:
            raise self.fail(field, f"duplicate id {ident!r} (already used by {self.ids[ident]})")
        # Commands name places in words: ids must stay distinct, and splittable, when spoken.
        spoken = _SPOKEN_SEPARATORS.sub(" ", ident.lower()).strip()
        if _CLAUSE_WORDS & set(spoken.split()):
            raise self.fail(field, f"id {ident!r} contains 'and' or 'then', which split a spoken command")
        if spoken in self.spoken_ids:
            raise self.fail(
                field, f"id {ident!r} sounds the same as {self.spoken_ids[spoken]!r} when spoken ({spoken!r})"
            )
        self.ids[ident] = field.rsplit(".", 1)[0]
        self.spoken_ids[spoken] = ident
        return ident

    def rooms(self, value: object) -> tuple[RoomSpec, ...]:
        entries = self.items(value, "rooms")
        if not entries:
            raise self.fail("rooms", "expected at least one room")
        rooms: list[RoomSpec] = []
        for i, entry in enumerate(entries):
            at = f"rooms[{i}]"
            room = self.mapping(entry, at, ("id", "type", "rect"), ("id", "type", "rect"))
            ident = self.claim_id(room["id"], f"{at}.id")
            room_types = list(self.catalog.room_types)
            kind = self.choice(room["type"], f"{at}.type", "room type", room_types)
            corners = "[x_min, y_min, x_max, y_max]"
            x0, y0, x1, y1 = self.numbers(room["rect"], f"{at}.rect", (4,), corners)
            if x0 >= x1 or y0 >= y1:
                raise self.fail(
                    f"{at}.rect",
                    f"expected x_min < x_max and y_min < y_max, got {[x0, y0, x1, y1]}",
                )
            rect = Rect(x0, y0, x1, y1)
            for other in rooms:
                o = other.rect
                overlap_x = min(x1, o.x_max_m) - max(x0, o.x_min_m)
                overlap_y = min(y1, o.y_max_m) - max(y0, o.y_min_m)
                if overlap_x > _EPS and overlap_y > _EPS:
                    raise self.fail(
                        f"{at}.rect",
                        f"overlaps room {other.id!r} (rooms may share an edge, not area)",
                    )
            rooms.append(RoomSpec(ident, kind, rect))
        return tuple(rooms)

    def doors(self, value: object, rooms: tuple[RoomSpec, ...]) -> tuple[DoorSpec, ...]:
        by_id = {r.id: r for r in rooms}
        doors: list[DoorSpec] = []
        for i, entry in enumerate(self.items(value, "doors")):
            at = f"doors[{i}]"
            fields = ("rooms", "center", "width")
            door = self.mapping(entry, at, fields, fields)
            pair = door["rooms"]
            if not isinstance(pair, list) or len(pair) != 2:
                raise self.fail(f"{at}.rooms", f"expected [room_id, room_id], got {_kind(pair)}")
            a = self.choice(pair[0], f"{at}.rooms[0]", "room", list(by_id))
            b = self.choice(pair[1], f"{at}.rooms[1]", "room", list(by_id))
            if a == b:
                raise self.fail(f"{at}.rooms", "expected two different rooms")
            cx, cy = self.numbers(door["center"], f"{at}.center", (2,), "[x, y]")
            width = self.number(door["width"], f"{at}.width")
            if width < MIN_DOOR_WIDTH_M:
                raise self.fail(
                    f"{at}.width", f"expected at least {MIN_DOOR_WIDTH_M} m, got {width}"
                )
            wall = shared_wall(by_id[a].rect, by_id[b].rect)
            if wall is None:
                raise self.fail(f"{at}.rooms", f"rooms {a!r} and {b!r} share no wall")
            axis, line, lo, hi = wall
            across, along = (cx, cy) if axis == "x" else (cy, cx)
            other = "y" if axis == "x" else "x"
            wall_text = f"{axis} = {line:g}, {other} from {lo:g} to {hi:g}"
            if abs(across - line) > 1e-3 or not lo - _EPS <= along <= hi + _EPS:
                raise self.fail(
                    f"{at}.center",
                    f"({cx:g}, {cy:g}) is not on the wall shared by {a!r} and {b!r} ({wall_text})",
                )
            if along - width / 2 < lo - _EPS or along + width / 2 > hi + _EPS:
                raise self.fail(
                    f"{at}.width",
                    f"a {width:g} m door at {other} = {along:g} does not fit in the shared "
                    f"wall ({wall_text})",
                )
            for j, previous in enumerate(doors):
                if set(previous.rooms) == {a, b}:
                    p_along = previous.center_m[1] if axis == "x" else previous.center_m[0]
                    if abs(p_along - along) < (width + previous.width_m) / 2:
                        raise self.fail(f"{at}.center", f"overlaps doors[{j}]")
            doors.append(DoorSpec((a, b), (cx, cy), width))
        return tuple(doors)

    def furniture(
        self, value: object, rooms: tuple[RoomSpec, ...], doors: tuple[DoorSpec, ...]
    ) -> tuple[FurnitureSpec, ...]:
        by_id = {r.id: r for r in rooms}
        kinds = self.catalog.furniture_types
        result: list[FurnitureSpec] = []
        corners: list[list[tuple[float, float]]] = []
        keys = ("id", "type", "room", "pose", "size")
        for i, entry in enumerate(self.items(value, "furniture")):
            at = f"furniture[{i}]"
            item = self.mapping(entry, at, keys, ("id", "type", "room", "pose"))
            ident = self.claim_id(item["id"], f"{at}.id")
            kind = self.choice(item["type"], f"{at}.type", "furniture type", list(kinds))
            room_id = self.choice(item["room"], f"{at}.room", "room", list(by_id))
            pose = self.pose(item["pose"], f"{at}.pose")
            if "size" in item:
                meaning = "[length, width, height] in metres"
                size = self.numbers(item["size"], f"{at}.size", (3,), meaning)
            else:
                size = kinds[kind].default_size_m
            if not all(0.05 <= s <= MAX_FURNITURE_SIZE_M for s in size) or size[2] > WALL_HEIGHT_M:
                raise self.fail(
                    f"{at}.size",
                    f"expected sizes from 0.05 to {MAX_FURNITURE_SIZE_M:g} m and a height below "
                    f"the "
                    f"{WALL_HEIGHT_M} m walls, got {list(size)}",
                )
            spec = FurnitureSpec(ident, kind, room_id, pose, (size[0], size[1], size[2]))
            quad = furniture_corners(spec)
            room = by_id[room_id].rect
            inset = WALL_THICKNESS_M / 2
            if not all(room.contains(x, y, margin_m=inset - _EPS) for x, y in quad):
                raise self.fail(
                    f"{at}.pose",
                    f"footprint of {ident!r} is not inside room {room_id!r} "
                    f"(keep it {inset} m inside the border for the wall)",
                )
            for j, other in enumerate(corners):
                if rects_overlap(quad, other):
                    raise self.fail(f"{at}.pose", f"{ident!r} overlaps furniture {result[j].id!r}")
            for j, door in enumerate(doors):
                gap = point_to_polygon_m(door.center_m, quad)
                if gap < DOOR_CLEARANCE_M - _EPS:
                    raise self.fail(
                        f"{at}.pose",
                        f"{ident!r} blocks doors[{j}] ({door.rooms[0]}-{door.rooms[1]}): footprint "
                        f"{gap:.2f} m from the door centre, expected at least {DOOR_CLEARANCE_M} m",
                    )
            result.append(spec)
            corners.append(quad)
        return tuple(result)

    def objects(
        self, value: object, furniture: tuple[FurnitureSpec, ...]
    ) -> tuple[ObjectSpec, ...]:
        by_id = {f.id: f for f in furniture}
        kinds = self.catalog.object_types
        parsed: list[tuple[str, str, str, tuple[float, float] | None]] = []
        placed: dict[str, list[tuple[Rect, int]]] = {}
        for i, entry in enumerate(self.items(value, "objects")):
            at = f"objects[{i}]"
            keys = ("id", "type", "support", "at")
            item = self.mapping(entry, at, keys, keys[:3])
            ident = self.claim_id(item["id"], f"{at}.id")
            kind = self.choice(item["type"], f"{at}.type", "object type", list(kinds))
            support = self.choice(item["support"], f"{at}.support", "furniture", list(by_id))
            offset: tuple[float, float] | None = None
            if item.get("at") is not None:
                ox, oy = self.numbers(item["at"], f"{at}.at", (2,), "[x, y] in the support's frame")
                offset = (ox, oy)
                surface = support_surface(by_id[support], self.catalog)
                box = _object_box(kinds[kind].footprint_m, offset)
                if not _rect_inside(box, surface):
                    raise self.fail(
                        f"{at}.at",
                        f"a {kind!r} at {list(offset)} does not fit on the top of {support!r} "
                        f"(surface x {surface.x_min_m:.2f}..{surface.x_max_m:.2f}, "
                        f"y {surface.y_min_m:.2f}..{surface.y_max_m:.2f} m in its frame)",
                    )
                for other, j in placed.get(support, []):
                    if _rect_gap(box, other) < -_EPS:
                        raise self.fail(
                            f"{at}.at", f"overlaps objects[{j}] ({parsed[j][0]!r}) on {support!r}"
                        )
                placed.setdefault(support, []).append((box, i))
            parsed.append((ident, kind, support, offset))
        # Objects without `at` are arranged largest first (so small ones fill the gaps), each
        # in the free spot _free_spot picks; the result keeps the file's order.
        def area(i: int) -> float:
            x0, y0, x1, y1 = kinds[parsed[i][1]].footprint_m
            return (x1 - x0) * (y1 - y0)

        unplaced = (i for i, p in enumerate(parsed) if p[3] is None)
        auto = sorted(unplaced, key=lambda i: (-area(i), i))
        offsets = {i: p[3] for i, p in enumerate(parsed) if p[3] is not None}
        for i in auto:
            _, kind, support, _ = parsed[i]
            footprint = kinds[kind].footprint_m
            surface = support_surface(by_id[support], self.catalog)
            boxes = [box for box, _ in placed.get(support, [])]
            offset = _free_spot(footprint, surface, boxes)
            if offset is None:
                raise self.fail(
                    f"objects[{i}]",
                    f"no free spot left for a {kind!r} on {support!r} "
                    f"({surface.width_m:.2f} x {surface.height_m:.2f} m); give `at` or use a "
                    "larger support",
                )
            placed.setdefault(support, []).append((_object_box(footprint, offset), i))
            offsets[i] = offset
        return tuple(
            ObjectSpec(ident, kind, support, offsets[i])
            for i, (ident, kind, support, _) in enumerate(parsed)
        )

    def free_pose(
        self,
        pose: Pose2D,
        field: str,
        rooms: tuple[RoomSpec, ...],
        furniture: tuple[FurnitureSpec, ...],
        radius_m: float,
    ) -> None:
        if not any(r.rect.contains(pose.x_m, pose.y_m) for r in rooms):
            raise self.fail(field, f"({pose.x_m:g}, {pose.y_m:g}) is outside every room")
        for item in furniture:
            if point_to_polygon_m((pose.x_m, pose.y_m), furniture_corners(item)) <= radius_m:
                what = f"within {radius_m} m of" if radius_m else "inside"
                where = f"({pose.x_m:g}, {pose.y_m:g})"
                raise self.fail(field, f"{where} is {what} furniture {item.id!r}")


def _object_box(footprint: tuple[float, float, float, float], at: tuple[float, float]) -> Rect:
    x0, y0, x1, y1 = footprint
    return Rect(x0 + at[0], y0 + at[1], x1 + at[0], y1 + at[1])


def _rect_inside(inner: Rect, outer: Rect) -> bool:
    return (
        inner.x_min_m >= outer.x_min_m - _EPS
        and inner.y_min_m >= outer.y_min_m - _EPS
        and inner.x_max_m <= outer.x_max_m + _EPS
        and inner.y_max_m <= outer.y_max_m + _EPS
    )


def _rect_gap(a: Rect, b: Rect) -> float:
    """Separation of two axis-aligned rectangles: negative when they overlap."""
    dx = max(a.x_min_m - b.x_max_m, b.x_min_m - a.x_max_m)
    dy = max(a.y_min_m - b.y_max_m, b.y_min_m - a.y_max_m)
    if dx < 0 and dy < 0:
        return max(dx, dy)
    return math.hypot(max(dx, 0.0), max(dy, 0.0))


def _free_spot(
    footprint: tuple[float, float, float, float], surface: Rect, taken: list[Rect]
) -> tuple[float, float] | None:
    """A deterministic free offset on ``surface`` for an object with ``footprint``.

    The candidate nearest the centre that keeps COMFORT_GAP_M from other objects (or, failing
    that, the one with the widest gap, at least OBJECT_GAP_M); candidates lie on a grid and
    keep OBJECT_EDGE_MARGIN_M from the edge (less if the surface is too small). With the
    support empty, the centre.
    """
    fx0, fy0, fx1, fy1 = footprint
    axes = []
    for lo_s, hi_s, lo_f, hi_f in (
        (surface.x_min_m, surface.x_max_m, fx0, fx1),
        (surface.y_min_m, surface.y_max_m, fy0, fy1),
    ):
        lo, hi = lo_s - lo_f, hi_s - hi_f
        if hi < lo - _EPS:
            return None
        margin = min(OBJECT_EDGE_MARGIN_M, max(0.0, (hi - lo) / 2))
        lo, hi = lo + margin, hi - margin
        count = min(60, max(1, int((hi - lo) / 0.02) + 1))
        axes.append(np.linspace(lo, hi, count) if count > 1 else np.array([(lo + hi) / 2]))
    cx, cy = np.meshgrid(axes[0], axes[1], indexing="xy")
    cx, cy = cx.ravel(), cy.ravel()
    if not taken:
        centre = np.hypot(cx - surface.center[0], cy - surface.center[1])
        k = int(np.argmin(centre))
        return (round(float(cx[k]), 4), round(float(cy[k]), 4))
    clearance = np.full(cx.shape, np.inf)
    for box in taken:
        dx = np.maximum(box.x_min_m - (cx + fx1), (cx + fx0) - box.x_max_m)
        dy = np.maximum(box.y_min_m - (cy + fy1), (cy + fy0) - box.y_max_m)
        gap = np.where(
            (dx < 0) & (dy < 0), np.maximum(dx, dy), np.hypot(np.maximum(dx, 0), np.maximum(dy, 0))
        )
        clearance = np.minimum(clearance, gap)
    if float(clearance.max()) < OBJECT_GAP_M:
        return None
    # Past a comfortable gap, more distance does not matter: stay near the centre instead, so
    # later objects still find room.
    centre = np.hypot(cx - surface.center[0], cy - surface.center[1])
    score = np.where(clearance >= OBJECT_GAP_M, np.minimum(clearance, COMFORT_GAP_M), -np.inf)
    k = int(np.argmax(score - 1e-3 * centre))
    return (round(float(cx[k]), 4), round(float(cy[k]), 4))

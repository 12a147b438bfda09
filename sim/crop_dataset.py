"""Labelled RGB crops rendered in errand's own simulator, for training the CNN classifier.

    sets = render_crop_sets(seed=0, objects_per_class=300, furniture_per_class=300)
    sets["object"].images.shape      # (62 * 300, 32, 32, 3) uint8
    sets["object"].class_names[sets["object"].labels[0]]

Each scene is one room (floor tint of a random room type, walls) with a few pieces of furniture
of randomised size and pose and objects of random yaw on their tops, built with the scene
builder. Views come from a head camera at about 1.35 m (fovy 58 degrees, 320x240, shadows off)
standing where the robot could stand, aimed near an object (0.5-3 m away) or a piece of
furniture (0.5-5 m away) with pan/tilt jitter, under randomised sun and headlight. Every item
visible enough in a view gives a crop: the bounding box of its pixels in the segmentation image
plus a random margin, as an object or furniture proposal would be, letterboxed to a square.
Items partly hidden by others or cut by the image border stay in, as they would in a house.
Types are scheduled round-robin so every class gets the same number of crops. Same seed, same
crops.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import cv2
import mujoco
import numpy as np

from executive.messages import Pose2D, Rect
from sim.catalog_loader import Catalog, load_catalog
from sim.scene_builder import build_scene, yaw_quat
from sim.world_file import (
    WALL_HEIGHT_M,
    WALL_THICKNESS_M,
    FurnitureSpec,
    ObjectSpec,
    RoomSpec,
    World,
    footprint_corners,
    rects_overlap,
    support_surface,
)
from sim.world_generator import NO_OBJECTS_ON, ROOM_FURNITURE

log = logging.getLogger(__name__)

KINDS = ("object", "furniture")
IMAGE_WIDTH_PX = 320
IMAGE_HEIGHT_PX = 240
FOVY_DEG = 58.0
CAMERA_HEIGHT_M = 1.35
OBJECT_RANGE_M = (0.5, 3.0)
FURNITURE_RANGE_M = (0.5, 5.0)
DEFAULT_SIZE_PX = {"object": 32, "furniture": 48}
PAD_VALUE = 128  # letterbox bars: mid grey

_ROBOT_CLEARANCE_M = 0.3  # the head stays this far from furniture and walls (base radius)
_MIN_PIXELS = {"object": 15, "furniture": 150}
_MIN_BOX_PX = {"object": 4, "furniture": 10}
_MAX_RANGE_SLACK = 1.1  # crops of non-target items are kept a little beyond the range
_FURNITURE_PER_SCENE = 4
_OBJECT_VIEWS_PER_SCENE = 8
_FURNITURE_VIEWS_PER_SCENE = 5
_MAX_SCENES = 20000


@dataclass(frozen=True, slots=True)
class CropSet:
    """Square RGB crops of one kind with their labels (indices into ``class_names``)."""

    kind: str
    class_names: tuple[str, ...]
    images: np.ndarray  # (N, S, S, 3) uint8, RGB
    labels: np.ndarray  # (N,) int64
    distance_m: np.ndarray  # (N,) float32, camera to the item's centre, horizontal
    visible_px: np.ndarray  # (N,) int32, pixels of the item in the full image

    def __len__(self) -> int:
        return int(self.labels.shape[0])


@dataclass(frozen=True, slots=True)
class _Item:
    body_id: int
    kind: str
    label: int
    center_m: tuple[float, float, float]


@dataclass
class _Collector:
    kind: str
    class_names: tuple[str, ...]
    size_px: int
    per_class: int
    images: list[list[np.ndarray]] = field(default_factory=list)
    meta: list[list[tuple[float, int]]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.images = [[] for _ in self.class_names]
        self.meta = [[] for _ in self.class_names]

    def wants(self, label: int) -> bool:
        # A surplus lets the final per-class draw pick among scenes instead of the first ones.
        return len(self.images[label]) < 2 * self.per_class

    def add(self, label: int, crop: np.ndarray, distance_m: float, pixels: int) -> None:
        self.images[label].append(letterbox(crop, self.size_px))
        self.meta[label].append((distance_m, pixels))

    def full(self) -> bool:
        return all(len(c) >= self.per_class for c in self.images)

    def finish(self, rng: np.random.Generator) -> CropSet:
        images, labels, distance, pixels = [], [], [], []
        for label, crops in enumerate(self.images):
            if len(crops) < self.per_class:
                raise RuntimeError(
                    f"only {len(crops)} {self.kind} crops of {self.class_names[label]!r} after "
                    f"{_MAX_SCENES} scenes, wanted {self.per_class}"
                )
            pick = np.sort(rng.choice(len(crops), size=self.per_class, replace=False))
            images.extend(crops[i] for i in pick)
            labels.extend([label] * self.per_class)
            distance.extend(self.meta[label][i][0] for i in pick)
            pixels.extend(self.meta[label][i][1] for i in pick)
        return CropSet(
            kind=self.kind,
            class_names=self.class_names,
            images=np.stack(images).astype(np.uint8),
            labels=np.asarray(labels, dtype=np.int64),
            distance_m=np.asarray(distance, dtype=np.float32),
            visible_px=np.asarray(pixels, dtype=np.int32),
        )


def class_names(kind: str, catalog: Catalog | None = None) -> tuple[str, ...]:
    """The catalog's type names of ``kind`` ("object" or "furniture"), in catalog order."""
    catalog = catalog or load_catalog()
    if kind == "object":
        return tuple(catalog.object_types)
    if kind == "furniture":
        return tuple(catalog.furniture_types)
    raise ValueError(f"unknown crop kind {kind!r}; expected one of {', '.join(KINDS)}")


def letterbox(crop: np.ndarray, size_px: int) -> np.ndarray:
    """``crop`` (H, W, 3) scaled to fit a ``size_px`` square, centred on mid-grey bars.

    The classifier applies the same rule to the crops it is given (aspect ratio is a cue).
    """
    h, w = crop.shape[:2]
    scale = size_px / max(h, w)
    new_w = min(size_px, max(1, round(w * scale)))
    new_h = min(size_px, max(1, round(h * scale)))
    interpolation = cv2.INTER_AREA if scale < 1.0 else cv2.INTER_LINEAR
    resized = cv2.resize(np.ascontiguousarray(crop), (new_w, new_h), interpolation=interpolation)
    out = np.full((size_px, size_px, 3), PAD_VALUE, dtype=np.uint8)
    top, left = (size_px - new_h) // 2, (size_px - new_w) // 2
    out[top : top + new_h, left : left + new_w] = resized
    return out


def render_crop_sets(
    *,
    seed: int,
    objects_per_class: int,
    furniture_per_class: int,
    object_size_px: int = DEFAULT_SIZE_PX["object"],
    furniture_size_px: int = DEFAULT_SIZE_PX["furniture"],
) -> dict[str, CropSet]:
    """Balanced crop sets {"object": ..., "furniture": ...}; deterministic per ``seed``."""
    if objects_per_class < 1 or furniture_per_class < 1:
        raise ValueError("objects_per_class and furniture_per_class must be at least 1")
    catalog = load_catalog()
    rng = np.random.default_rng(seed)
    collectors = {
        "object": _Collector("object", class_names("object"), object_size_px, objects_per_class),
        "furniture": _Collector(
            "furniture", class_names("furniture"), furniture_size_px, furniture_per_class
        ),
    }
    schedule = _Schedule(rng, catalog, collectors)
    for scene_index in range(_MAX_SCENES):
        if all(c.full() for c in collectors.values()):
            log.debug("crops complete after %d scenes", scene_index)
            break
        _render_scene(rng, catalog, schedule, collectors, scene_index)
    return {kind: c.finish(rng) for kind, c in collectors.items()}


class _Schedule:
    """Round-robin type queues, skipping types whose crops are already plentiful."""

    def __init__(
        self, rng: np.random.Generator, catalog: Catalog, collectors: dict[str, _Collector]
    ) -> None:
        self._rng = rng
        self._collectors = collectors
        self._queues: dict[str, list[int]] = {"object": [], "furniture": []}
        self.supports = [
            i
            for i, name in enumerate(catalog.furniture_types)
            if name not in NO_OBJECTS_ON
        ]

    def next(self, kind: str) -> int:
        collector = self._collectors[kind]
        count = len(collector.class_names)
        for _ in range(2 * count + 1):
            if not self._queues[kind]:
                self._queues[kind] = [int(i) for i in self._rng.permutation(count)]
            label = self._queues[kind].pop()
            if collector.wants(label):
                return label
        return int(self._rng.integers(count))


_MODES = {
    kind: max(((mode, weight) for room in ROOM_FURNITURE.values() for k, mode, weight in room
               if k == kind), key=lambda mw: mw[1], default=("free", 1.0))[0]
    for kind in {k for room in ROOM_FURNITURE.values() for k, _, _ in room}
}
_WALL_YAW = (0.0, math.pi / 2, math.pi, -math.pi / 2)  # back to the south, east, north, west wall


def _furniture_size(
    rng: np.random.Generator, default: tuple[float, float, float]
) -> tuple[float, float, float]:
    length = default[0] * rng.uniform(0.8, 1.2)
    width = default[1] * rng.uniform(0.85, 1.15)
    height = min(default[2] * rng.uniform(0.88, 1.12), WALL_HEIGHT_M - 0.1)
    return (length, width, height)


def _place_furniture(
    rng: np.random.Generator, room: Rect, name: str, size: tuple[float, float, float],
    placed: list[list[tuple[float, float]]],
) -> Pose2D | None:
    length, width, _ = size
    mode = _MODES.get(name, "free")
    if rng.random() < 0.1:
        mode = "free"
    inner = WALL_THICKNESS_M / 2 + 0.01
    for _ in range(30):
        if mode in ("wall", "bed"):
            side = int(rng.integers(4))
            along_half, depth = (width / 2, length) if mode == "bed" else (length / 2, width)
            yaw = _WALL_YAW[side] - (math.pi / 2 if mode == "bed" else 0.0)
            gap = rng.uniform(0.0, 0.05)
            inset = inner + gap + depth / 2
            if side in (0, 2):
                lo, hi = room.x_min_m + inner + along_half, room.x_max_m - inner - along_half
                if hi < lo:
                    continue
                x = rng.uniform(lo, hi)
                y = room.y_min_m + inset if side == 0 else room.y_max_m - inset
            else:
                lo, hi = room.y_min_m + inner + along_half, room.y_max_m - inner - along_half
                if hi < lo:
                    continue
                y = rng.uniform(lo, hi)
                x = room.x_max_m - inset if side == 1 else room.x_min_m + inset
        else:
            reach = math.hypot(length, width) / 2 + inner
            if room.width_m < 2 * reach + 1.0 or room.height_m < 2 * reach + 1.0:
                continue
            x = rng.uniform(room.x_min_m + reach + 0.5, room.x_max_m - reach - 0.5)
            y = rng.uniform(room.y_min_m + reach + 0.5, room.y_max_m - reach - 0.5)
            yaw = rng.uniform(-math.pi, math.pi) if mode == "free" else (
                float(rng.integers(4)) * math.pi / 2 + rng.normal(0.0, 0.05)
            )
        pose = Pose2D(float(x), float(y), float(yaw))
        # Keep a gap the robot's head may stand in, so every piece can be seen up close.
        quad = footprint_corners(pose, length + 2 * 0.35, width + 2 * 0.35)
        if not any(rects_overlap(quad, other) for other in placed):
            placed.append(footprint_corners(pose, length, width))
            return pose
    return None


def _place_objects(
    rng: np.random.Generator, catalog: Catalog, support: FurnitureSpec, labels: list[int],
    names: tuple[str, ...],
) -> list[tuple[int, tuple[float, float], float]]:
    """(label, offset in the support frame, yaw relative to it) for those that fit."""
    surface = support_surface(support, catalog)
    boxes: list[tuple[float, float, float, float]] = []
    result = []
    for label in labels:
        kind = catalog.object_types[names[label]]
        x0, y0, x1, y1 = kind.footprint_m
        radius = max(math.hypot(x0, y0), math.hypot(x1, y1), math.hypot(x0, y1), math.hypot(x1, y0))
        for _ in range(20):
            lo_x, hi_x = surface.x_min_m + radius, surface.x_max_m - radius
            lo_y, hi_y = surface.y_min_m + radius, surface.y_max_m - radius
            if hi_x < lo_x or hi_y < lo_y:
                # Too large for this surface at any yaw: centre it aligned, if it fits at all.
                if x1 - x0 > surface.width_m or y1 - y0 > surface.height_m:
                    break
                cx, cy, yaw = surface.center[0], surface.center[1], 0.0
            else:
                cx, cy = rng.uniform(lo_x, hi_x), rng.uniform(lo_y, hi_y)
                yaw = rng.uniform(-math.pi, math.pi)
            box = (cx - radius, cy - radius, cx + radius, cy + radius)
            gap = rng.uniform(-0.3, 0.3) * radius  # circles may overlap a little: close clutter
            if all(box[2] + gap <= b[0] or b[2] + gap <= box[0] or box[3] + gap <= b[1]
                   or b[3] + gap <= box[1] for b in boxes):
                boxes.append(box)
                result.append((label, (float(cx), float(cy)), float(yaw)))
                break
    return result


def _build(
    rng: np.random.Generator,
    catalog: Catalog,
    schedule: _Schedule,
    names: dict[str, tuple[str, ...]],
) -> tuple[World, dict[str, float], dict[str, int]] | None:
    room_type = str(rng.choice(list(catalog.room_types)))
    width, height = rng.uniform(5.0, 8.5), rng.uniform(5.0, 8.5)
    room_rect = Rect(0.0, 0.0, float(width), float(height))
    room = RoomSpec("room", room_type, room_rect)
    furniture: list[FurnitureSpec] = []
    labels: dict[str, int] = {}
    placed: list[list[tuple[float, float]]] = []
    wanted = [schedule.next("furniture") for _ in range(_FURNITURE_PER_SCENE)]
    # At least one surface to put objects on.
    if not any(label in schedule.supports for label in wanted):
        wanted[-1] = int(rng.choice(schedule.supports))
    for n, label in enumerate(wanted):
        name = names["furniture"][label]
        size = _furniture_size(rng, catalog.furniture_types[name].default_size_m)
        pose = _place_furniture(rng, room_rect, name, size, placed)
        if pose is None:
            continue
        ident = f"furn_{n}"
        furniture.append(FurnitureSpec(ident, name, "room", pose, size))
        labels[ident] = label
    supports = [f for f in furniture if f.type not in NO_OBJECTS_ON]
    if not supports:
        return None
    objects: list[ObjectSpec] = []
    yaws: dict[str, float] = {}
    for support in supports:
        surface = support_surface(support, catalog)
        count = int(np.clip(round(surface.width_m * surface.height_m / 0.04), 3, 10))
        count = int(rng.integers(max(2, count // 2), count + 1))
        chosen = [schedule.next("object") for _ in range(count)]
        for label, offset, yaw in _place_objects(rng, catalog, support, chosen, names["object"]):
            ident = f"obj_{len(objects)}"
            objects.append(ObjectSpec(ident, names["object"][label], support.id, offset))
            yaws[ident] = support.pose.yaw_rad + yaw
            labels[ident] = label
    if not objects:
        return None
    world = World(
        name="crops", source="", rooms=(room,), doors=(), furniture=tuple(furniture),
        objects=tuple(objects), robot_start=Pose2D(0.0, 0.0), user_pose=Pose2D(0.0, 0.0),
    )
    return world, yaws, labels


def _compile(world: World, yaws: dict[str, float]) -> tuple[mujoco.MjModel, mujoco.MjData]:
    spec, _ = build_scene(world, sleep=False)
    spec.visual.global_.fovy = FOVY_DEG
    for ident, yaw in yaws.items():
        spec.body(ident).quat = list(yaw_quat(yaw))
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return model, data


def _items(model: mujoco.MjModel, data: mujoco.MjData, labels: dict[str, int]) -> list[_Item]:
    items = []
    for ident, label in labels.items():
        body = model.body(ident).id
        geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == body]
        center = np.mean([data.geom_xpos[g] for g in geoms], axis=0)
        kind = "object" if ident.startswith("obj_") else "furniture"
        x, y, z = (float(v) for v in center)
        items.append(_Item(body, kind, label, (x, y, z)))
    return items


def _camera_spot(
    rng: np.random.Generator, world: World, target: _Item, distance_range: tuple[float, float]
) -> np.ndarray | None:
    """A head position the robot could stand at, ``distance_range`` from the target."""
    room = world.rooms[0].rect
    margin = WALL_THICKNESS_M / 2 + _ROBOT_CLEARANCE_M
    for _ in range(40):
        distance = rng.uniform(*distance_range)
        azimuth = rng.uniform(-math.pi, math.pi)
        x = target.center_m[0] + distance * math.cos(azimuth)
        y = target.center_m[1] + distance * math.sin(azimuth)
        if not room.contains(x, y, margin_m=margin):
            continue
        if any(_inside_footprint(item, x, y, _ROBOT_CLEARANCE_M) for item in world.furniture):
            continue
        z = CAMERA_HEIGHT_M + rng.normal(0.0, 0.02)
        return np.array([x, y, z])
    return None


def _inside_footprint(item: FurnitureSpec, x: float, y: float, margin_m: float) -> bool:
    c, s = math.cos(item.pose.yaw_rad), math.sin(item.pose.yaw_rad)
    dx, dy = x - item.pose.x_m, y - item.pose.y_m
    u, v = c * dx + s * dy, -s * dx + c * dy
    return abs(u) <= item.size_m[0] / 2 + margin_m and abs(v) <= item.size_m[1] / 2 + margin_m


def _aim(
    camera: mujoco.MjvCamera, eye: np.ndarray, target: np.ndarray, rng: np.random.Generator
) -> None:
    """Point the free camera from ``eye`` at ``target`` with pan/tilt jitter, no roll."""
    delta = target - eye
    pan = math.atan2(delta[1], delta[0]) + rng.uniform(-0.4, 0.4)
    tilt = math.atan2(delta[2], math.hypot(delta[0], delta[1])) + rng.uniform(-0.28, 0.28)
    tilt = float(np.clip(tilt, -1.3, 0.5))
    forward = np.array(
        [math.cos(tilt) * math.cos(pan), math.cos(tilt) * math.sin(pan), math.sin(tilt)]
    )
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.distance = 1.0
    camera.lookat[:] = eye + forward
    camera.azimuth = math.degrees(pan)
    camera.elevation = math.degrees(tilt)


def _randomise_light(model: mujoco.MjModel, data: mujoco.MjData, rng: np.random.Generator) -> None:
    direction = np.array([rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7), -1.0])
    model.light_dir[0] = direction / np.linalg.norm(direction)
    model.light_diffuse[0] = rng.uniform(0.25, 0.75) * np.ones(3)
    model.vis.headlight.ambient[:] = rng.uniform(0.2, 0.5) * np.ones(3)
    model.vis.headlight.diffuse[:] = rng.uniform(0.25, 0.65) * np.ones(3)
    mujoco.mj_kinematics(model, data)


def _box_with_margin(
    rng: np.random.Generator, rows: np.ndarray, cols: np.ndarray
) -> tuple[int, int, int, int]:
    v0, v1, u0, u1 = int(rows.min()), int(rows.max()) + 1, int(cols.min()), int(cols.max()) + 1
    h, w = v1 - v0, u1 - u0
    left, right, top, bottom = (rng.uniform(0.0, 0.2, size=4) * np.array([w, w, h, h])
                                + rng.uniform(0.0, 3.0, size=4))
    u0 = max(0, int(round(u0 - left)))
    u1 = min(IMAGE_WIDTH_PX, int(round(u1 + right)))
    v0 = max(0, int(round(v0 - top)))
    v1 = min(IMAGE_HEIGHT_PX, int(round(v1 + bottom)))
    return u0, v0, u1, v1


def _render_scene(
    rng: np.random.Generator, catalog: Catalog, schedule: _Schedule,
    collectors: dict[str, _Collector], scene_index: int,
) -> None:
    names = {kind: c.class_names for kind, c in collectors.items()}
    built = _build(rng, catalog, schedule, names)
    if built is None:
        return
    world, yaws, labels = built
    model, data = _compile(world, yaws)
    items = _items(model, data, labels)
    geom_item = np.full(model.ngeom + 1, -1, dtype=np.int64)
    body_item = {item.body_id: n for n, item in enumerate(items)}
    for g in range(model.ngeom):
        geom_item[g] = body_item.get(int(model.geom_bodyid[g]), -1)
    views = [("object", _OBJECT_VIEWS_PER_SCENE), ("furniture", _FURNITURE_VIEWS_PER_SCENE)]
    camera = mujoco.MjvCamera()
    with mujoco.Renderer(model, IMAGE_HEIGHT_PX, IMAGE_WIDTH_PX) as renderer:
        for kind, count in views:
            if collectors[kind].full():
                continue
            pool = [item for item in items if item.kind == kind]
            wanted = [item for item in pool if collectors[kind].wants(item.label)] or pool
            span = OBJECT_RANGE_M if kind == "object" else FURNITURE_RANGE_M
            for _ in range(count):
                target = wanted[int(rng.integers(len(wanted)))]
                eye = _camera_spot(rng, world, target, span)
                if eye is None:
                    continue
                _randomise_light(model, data, rng)
                _aim(camera, eye, np.asarray(target.center_m), rng)
                renderer.disable_segmentation_rendering()
                renderer.update_scene(data, camera)
                rgb = renderer.render().copy()
                renderer.enable_segmentation_rendering()
                renderer.update_scene(data, camera)
                seg = renderer.render()
                ids = seg[..., 0]
                is_geom = seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM)
                owner = np.where(is_geom & (ids >= 0), geom_item[np.clip(ids, 0, model.ngeom)], -1)
                _collect(rng, rgb, owner, items, eye, collectors)


def _collect(
    rng: np.random.Generator, rgb: np.ndarray, owner: np.ndarray, items: list[_Item],
    eye: np.ndarray, collectors: dict[str, _Collector],
) -> None:
    present, counts = np.unique(owner[owner >= 0], return_counts=True)
    for index, pixels in zip(present.tolist(), counts.tolist()):
        item = items[index]
        collector = collectors[item.kind]
        if pixels < _MIN_PIXELS[item.kind] or not collector.wants(item.label):
            continue
        distance = math.hypot(item.center_m[0] - eye[0], item.center_m[1] - eye[1])
        span = OBJECT_RANGE_M if item.kind == "object" else FURNITURE_RANGE_M
        if distance > span[1] * _MAX_RANGE_SLACK:
            continue
        rows, cols = np.nonzero(owner == index)
        if max(np.ptp(rows), np.ptp(cols)) + 1 < _MIN_BOX_PX[item.kind]:
            continue
        u0, v0, u1, v1 = _box_with_margin(rng, rows, cols)
        collector.add(item.label, rgb[v0:v1, u0:u1], distance, pixels)


__all__ = [
    "CropSet",
    "DEFAULT_SIZE_PX",
    "KINDS",
    "class_names",
    "letterbox",
    "render_crop_sets",
]

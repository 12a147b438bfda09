"""World -> ``mujoco.MjSpec``: floor, walls with door openings, furniture and objects, no robot.

    spec, info = build_scene(world)        # or build_scene_spec(world) for the spec alone
    model = spec.compile()

Collision bits the robot relies on: scene and objects contype=1; walls, furniture and objects
conaffinity=1|2 (bit 2 is the robot's), the floor conaffinity=1 only, so the floating base never
pays for floor contact tests. Geom group 0 for the static scene (floor, walls, furniture), 1 for
objects. Floor tints are visual only.

Door blockers: ``DOOR_BLOCKERS`` mocap boxes ("blocker_0", ...) parked under the floor, where no
ray, camera or contact reaches them, so fault injection (``sim.faults.block_door``) can move one
into a doorway at run time (MuJoCo cannot add bodies to a compiled model). They collide with the
robot only (contype 0, conaffinity 2), so a box pushed into a wall or onto the floor costs nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from sim.catalog_loader import Catalog, Primitive, load_catalog, primitive_volume_m3
from sim.world_file import (
    WALL_HEIGHT_M,
    WALL_THICKNESS_M,
    World,
    object_rest_position_m,
    wall_segments,
)

TIMESTEP_S = 0.002
SCENE_GROUP = 0
OBJECT_GROUP = 1
SCENE_CONTYPE = 1
SCENE_CONAFFINITY = 1 | 2  # collides with objects (1) and with the robot (2)
FLOOR_CONAFFINITY = 1  # objects rest on the floor; the robot floats above it
OBJECT_DROP_M = 0.001  # objects start this far above their support, then settle
OBJECT_FRICTION = (1.0, 0.01, 0.001)
OBJECT_CONDIM = 4
SLEEP_TOLERANCE = 1e-4
DOOR_BLOCKERS = 2
BLOCKER_SIZE_M = (1.6, 0.3, 1.0)  # along the wall (wider than any door it closes), across it, height
BLOCKER_PARK_DEPTH_M = 2.0  # the parked boxes' centre below the floor
BLOCKER_CONAFFINITY = 2  # the robot's bit only
_BLOCKER_RGBA = (0.62, 0.45, 0.26, 1.0)  # cardboard
_FLOOR_MARGIN_M = 5.0
_WALL_RGBA = (0.93, 0.92, 0.88, 1.0)
_SHAPES = {
    "box": mujoco.mjtGeom.mjGEOM_BOX,
    "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
    "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
    "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE,
}
# Quaternions turning a primitive's z axis onto the named axis.
_AXIS_QUAT = {
    "z": (1.0, 0.0, 0.0, 0.0),
    "x": (math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0),
    "y": (math.cos(math.pi / 4), -math.sin(math.pi / 4), 0.0, 0.0),
}


@dataclass(frozen=True, slots=True)
class SceneInfo:
    """Names in the built model: bodies are named by world ids, geoms "<id>/<part>"."""

    furniture_bodies: tuple[str, ...]
    object_bodies: tuple[str, ...]
    wall_geoms: tuple[str, ...]
    object_rest_z_m: dict[str, float]  # world z of each object's body origin when resting
    blocker_bodies: tuple[str, ...] = ()  # parked mocap boxes, for blocking doors at run time


def yaw_quat(yaw_rad: float) -> tuple[float, float, float, float]:
    return (math.cos(yaw_rad / 2), 0.0, 0.0, math.sin(yaw_rad / 2))


def build_scene_spec(world: World) -> mujoco.MjSpec:
    """The scene of ``world`` as an MjSpec (no robot); compile with ``spec.compile()``."""
    return build_scene(world)[0]


def build_scene(
    world: World, *, sleep: bool = True, door_blockers: int = DOOR_BLOCKERS
) -> tuple[mujoco.MjSpec, SceneInfo]:
    """The scene and the names in it; ``sleep=False`` disables island sleeping (for timing)."""
    catalog = load_catalog()
    spec = mujoco.MjSpec()
    spec.modelname = f"errand_{world.name}"
    _configure(spec, sleep=sleep)
    _add_floor(spec, world, catalog)
    walls = _add_walls(spec, world)
    furniture = _add_furniture(spec, world, catalog)
    rest_z = _add_objects(spec, world, catalog)
    blockers = _add_blockers(spec, world, door_blockers)
    info = SceneInfo(furniture, tuple(rest_z), walls, rest_z, blockers)
    return spec, info


def blocker_park_position(world: World) -> tuple[float, float, float]:
    """Where unused door blockers wait: under the middle of the house (inside its bounds, so the
    model's extent, and with it the cameras' clipping planes, stays as it is)."""
    cx, cy = world.bounds().center
    return (cx, cy, -BLOCKER_PARK_DEPTH_M)


def _add_blockers(spec: mujoco.MjSpec, world: World, count: int) -> tuple[str, ...]:
    if count < 0:
        raise ValueError(f"door_blockers must be >= 0, got {count}")
    names = []
    for n in range(count):
        name = f"blocker_{n}"
        body = spec.worldbody.add_body(name=name, pos=list(blocker_park_position(world)), mocap=True)
        body.add_geom(
            name=f"{name}/box",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[s / 2 for s in BLOCKER_SIZE_M],
            rgba=list(_BLOCKER_RGBA),
            contype=0,
            conaffinity=BLOCKER_CONAFFINITY,
            group=SCENE_GROUP,
        )
        names.append(name)
    return tuple(names)


def _configure(spec: mujoco.MjSpec, *, sleep: bool) -> None:
    spec.compiler.degree = False
    spec.option.timestep = TIMESTEP_S
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    if sleep:
        spec.option.enableflags |= mujoco.mjtEnableBit.mjENBL_SLEEP
        spec.option.sleep_tolerance = SLEEP_TOLERANCE
    spec.visual.quality.shadowsize = 0
    spec.visual.quality.offsamples = 0
    spec.visual.global_.offwidth = 640
    spec.visual.global_.offheight = 480
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.5, 0.5, 0.5]
    spec.visual.headlight.specular = [0.0, 0.0, 0.0]


def _add_floor(spec: mujoco.MjSpec, world: World, catalog: Catalog) -> None:
    bounds = world.bounds()
    cx, cy = bounds.center
    half = max(bounds.width_m, bounds.height_m) / 2 + _FLOOR_MARGIN_M
    spec.worldbody.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[half, half, 0.1],
        pos=[cx, cy, 0.0],
        rgba=[0.45, 0.45, 0.45, 1.0],
        contype=SCENE_CONTYPE,
        conaffinity=FLOOR_CONAFFINITY,
        group=SCENE_GROUP,
    )
    light = spec.worldbody.add_light(name="sun")
    light.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    light.pos = [cx, cy, 6.0]
    light.dir = [0.3, 0.2, -1.0]
    light.diffuse = [0.5, 0.5, 0.5]
    light.castshadow = False
    for room in world.rooms:
        r = room.rect
        # Visual only (no contacts): a tint 1 mm above the floor so rooms look different.
        spec.worldbody.add_geom(
            name=f"floor/{room.id}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[r.width_m / 2, r.height_m / 2, 0.0005],
            pos=[r.center[0], r.center[1], 0.0005],
            rgba=list(catalog.room_types[room.type].floor_rgba),
            contype=0,
            conaffinity=0,
            group=SCENE_GROUP,
        )


def _add_walls(spec: mujoco.MjSpec, world: World) -> tuple[str, ...]:
    names = []
    for n, wall in enumerate(wall_segments(world)):
        (x0, y0), (x1, y1) = wall.start_m, wall.end_m
        horizontal = abs(y1 - y0) < 1e-9
        half_len = wall.length_m / 2
        size = (
            [half_len, WALL_THICKNESS_M / 2, WALL_HEIGHT_M / 2]
            if horizontal
            else [WALL_THICKNESS_M / 2, half_len, WALL_HEIGHT_M / 2]
        )
        name = f"wall_{n}"
        spec.worldbody.add_geom(
            name=name,
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=size,
            pos=[(x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT_M / 2],
            rgba=list(_WALL_RGBA),
            contype=SCENE_CONTYPE,
            conaffinity=SCENE_CONAFFINITY,
            group=SCENE_GROUP,
        )
        names.append(name)
    return tuple(names)


def _furniture_geom_size(part: Primitive, size_m: tuple[float, float, float]) -> list[float]:
    """MuJoCo size of a furniture part whose extents are fractions of the instance size."""
    ex, ey, ez = (f * s for f, s in zip(part.size, size_m))
    if part.shape == "box":
        return [ex / 2, ey / 2, ez / 2]
    radius = min(ex, ey) / 2
    if part.shape == "sphere":
        return [radius, 0.0, 0.0]
    if part.shape == "cylinder":
        return [radius, ez / 2, 0.0]
    return [radius, max(ez / 2 - radius, 1e-4), 0.0]  # capsule: caps inside the extent


def _add_furniture(spec: mujoco.MjSpec, world: World, catalog: Catalog) -> tuple[str, ...]:
    names = []
    for item in world.furniture:
        kind = catalog.furniture_types[item.type]
        body = spec.worldbody.add_body(
            name=item.id,
            pos=[item.pose.x_m, item.pose.y_m, 0.0],
            quat=list(yaw_quat(item.pose.yaw_rad)),
        )
        for part in kind.parts:
            pos = [f * s for f, s in zip(part.pos, item.size_m)]
            body.add_geom(
                name=f"{item.id}/{part.name}",
                type=_SHAPES[part.shape],
                size=_furniture_geom_size(part, item.size_m),
                pos=pos,
                rgba=list(part.rgba),
                contype=SCENE_CONTYPE,
                conaffinity=SCENE_CONAFFINITY,
                group=SCENE_GROUP,
            )
        names.append(item.id)
    return tuple(names)


def _object_geom_size(part: Primitive) -> list[float]:
    if part.shape == "box":
        return [part.size[0] / 2, part.size[1] / 2, part.size[2] / 2]
    if part.shape == "sphere":
        return [part.size[0], 0.0, 0.0]
    return [part.size[0], part.size[1] / 2, 0.0]


def _add_objects(spec: mujoco.MjSpec, world: World, catalog: Catalog) -> dict[str, float]:
    rest_z: dict[str, float] = {}
    for obj in world.objects:
        kind = catalog.object_types[obj.type]
        x, y, top = object_rest_position_m(world, obj, catalog)
        yaw = world.furniture_by_id(obj.support).pose.yaw_rad
        body = spec.worldbody.add_body(
            name=obj.id, pos=[x, y, top + OBJECT_DROP_M], quat=list(yaw_quat(yaw))
        )
        body.add_freejoint(name=obj.id)
        volumes = np.array([primitive_volume_m3(p) for p in kind.parts])
        masses = kind.mass_kg * volumes / volumes.sum()
        for part, mass in zip(kind.parts, masses):
            body.add_geom(
                name=f"{obj.id}/{part.name}",
                type=_SHAPES[part.shape],
                size=_object_geom_size(part),
                pos=list(part.pos),
                quat=list(_AXIS_QUAT[part.axis]),
                rgba=list(part.rgba),
                mass=float(mass),
                friction=list(OBJECT_FRICTION),
                condim=OBJECT_CONDIM,
                contype=SCENE_CONTYPE,
                conaffinity=SCENE_CONAFFINITY,
                group=OBJECT_GROUP,
            )
        rest_z[obj.id] = top
    return rest_z

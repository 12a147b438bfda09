"""Faults the simulator itself can stage: a door blocked, an object moved behind the robot's back.

Usage::

    door = find_door(world, ("kitchen", "hall"))         # DoorSpec, or KeyError naming the doors
    block_door(session, door)                            # a parked blocker box into the doorway
    move_object(session, "glass_1", "table_e")           # onto another surface, in a free spot

Both change the world, never the robot's knowledge of it: the executive finds out only through
its own sensing (the base getting stuck, the camera not seeing the object where it was). These
functions read ground truth freely; they are the world, not the robot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from executive.messages import Rect
from sim.catalog_loader import load_catalog
from sim.scene_builder import BLOCKER_SIZE_M, OBJECT_DROP_M, blocker_park_position, yaw_quat
from sim.world_file import (
    DoorSpec,
    World,
    _free_spot,  # the world file's own auto-arrangement, so a moved object lands like a placed one
    furniture_to_world,
    shared_wall,
    support_surface,
    support_top_m,
)


class FaultError(ValueError):
    """A fault that cannot be staged in this world (unknown id, no free spot, no blocker left)."""


@dataclass(frozen=True, slots=True)
class Placement:
    """Where ``move_object`` put an object: its support, offset in the support's frame and world xyz."""

    object_id: str
    support: str
    at_m: tuple[float, float]
    position_m: tuple[float, float, float]


def find_door(world: World, rooms: tuple[str, str]) -> DoorSpec:
    """The door between the two rooms (in either order)."""
    wanted = set(rooms)
    matches = [d for d in world.doors if set(d.rooms) == wanted]
    if len(matches) == 1:
        return matches[0]
    known = ", ".join(f"[{a}, {b}]" for a, b in (d.rooms for d in world.doors))
    if not matches:
        raise FaultError(f"no door between {rooms[0]!r} and {rooms[1]!r} in {world.name}; doors: {known}")
    raise FaultError(f"{len(matches)} doors join {rooms[0]!r} and {rooms[1]!r}; blocking one is ambiguous")


def door_yaw_rad(world: World, door: DoorSpec) -> float:
    """Yaw that lays a blocker's long side along the door's wall."""
    a, b = (world.room(r).rect for r in door.rooms)
    wall = shared_wall(a, b)
    if wall is None:  # the world file's validation makes this impossible
        raise FaultError(f"the rooms {door.rooms} share no wall")
    return math.pi / 2 if wall[0] == "x" else 0.0


def door_blocker_fits(door: DoorSpec) -> bool:
    return door.width_m <= BLOCKER_SIZE_M[0] - 0.2


def block_door(session: object, door: DoorSpec, *, robot_clearance_m: float = 0.35) -> str | None:
    """Move a parked blocker into ``door``; its name, or None while the robot is where the box would
    land (within ``robot_clearance_m`` of its footprint: the caller tries again later). FaultError
    if none is left."""
    model, data, world = session.model, session.data, session.world  # type: ignore[attr-defined]
    if not door_blocker_fits(door):
        raise FaultError(f"the door {list(door.rooms)} is {door.width_m:.2f} m wide; a blocker closes "
                         f"doors up to {BLOCKER_SIZE_M[0] - 0.2:.2f} m")
    yaw = door_yaw_rad(world, door)
    pose = session.base.pose()  # type: ignore[attr-defined]
    dx, dy = pose.x_m - door.center_m[0], pose.y_m - door.center_m[1]
    along, across = dx * math.cos(yaw) + dy * math.sin(yaw), -dx * math.sin(yaw) + dy * math.cos(yaw)
    if abs(along) < BLOCKER_SIZE_M[0] / 2 + robot_clearance_m and abs(across) < BLOCKER_SIZE_M[1] / 2 + robot_clearance_m:
        return None
    park = np.asarray(blocker_park_position(world))
    for n in range(model.nbody):
        if model.body_mocapid[n] < 0 or not model.body(n).name.startswith("blocker_"):
            continue
        mocap = int(model.body_mocapid[n])
        if np.linalg.norm(data.mocap_pos[mocap] - park) > 1e-6:
            continue  # already blocking a door
        data.mocap_pos[mocap] = (door.center_m[0], door.center_m[1], BLOCKER_SIZE_M[2] / 2)
        data.mocap_quat[mocap] = yaw_quat(yaw)
        mujoco.mj_kinematics(model, data)
        return model.body(n).name
    raise FaultError("every door blocker is in use (sim.scene_builder.DOOR_BLOCKERS)")


def _true_xy(model: mujoco.MjModel, data: mujoco.MjData, body: str) -> tuple[float, float]:
    x, y, _ = data.xpos[model.body(body).id]
    return float(x), float(y)


def _support_frame(world: World, support_id: str, x: float, y: float) -> tuple[float, float]:
    item = world.furniture_by_id(support_id)
    c, s = math.cos(item.pose.yaw_rad), math.sin(item.pose.yaw_rad)
    dx, dy = x - item.pose.x_m, y - item.pose.y_m
    return (c * dx + s * dy, -s * dx + c * dy)


def move_object(
    session: object, object_id: str, support_id: str, *, at_m: tuple[float, float] | None = None
) -> Placement:
    """Put the object on another surface now, at ``at_m`` (the support's frame) or a free spot
    among the objects really there; it comes to rest under physics from 1 mm above."""
    model, data, world = session.model, session.data, session.world  # type: ignore[attr-defined]
    catalog = load_catalog()
    try:
        obj = world.object_by_id(object_id)
        support = world.furniture_by_id(support_id)
    except KeyError as error:
        raise FaultError(str(error.args[0])) from None
    footprint = catalog.object_types[obj.type].footprint_m
    surface = support_surface(support, catalog)
    taken: list[Rect] = []
    for other in world.objects:
        if other.id == object_id:
            continue
        u, v = _support_frame(world, support_id, *_true_xy(model, data, other.id))
        if surface.contains(u, v, margin_m=-0.05):
            x0, y0, x1, y1 = catalog.object_types[other.type].footprint_m
            taken.append(Rect(u + x0, v + y0, u + x1, v + y1))
    if at_m is None:
        at_m = _free_spot(footprint, surface, taken)
        if at_m is None:
            raise FaultError(f"no free spot for {object_id!r} ({obj.type}) on {support_id!r}")
    x, y = furniture_to_world(support, at_m)
    z = support_top_m(support, catalog) + OBJECT_DROP_M
    joint = model.joint(object_id)
    qadr, vadr = int(joint.qposadr[0]), int(joint.dofadr[0])
    data.qpos[qadr:qadr + 7] = (x, y, z, *yaw_quat(support.pose.yaw_rad))
    data.qvel[vadr:vadr + 6] = 0.0
    mujoco.mj_forward(model, data)  # also wakes the body's tree: a moved pose is a disturbance
    return Placement(object_id, support_id, (float(at_m[0]), float(at_m[1])), (float(x), float(y), float(z)))

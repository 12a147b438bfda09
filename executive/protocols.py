"""The interfaces behaviours use to reach the world.

Implementations live in ``sim/`` (MuJoCo), ``perception/`` (grids, planning) and ``knowledge/``;
fakes live in ``tests/``. Behaviours import only this module and ``messages``.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from executive.messages import (
    CameraFrame,
    Detection,
    GoalStatus,
    Grounding,
    RoomLabel,
    NavFailure,
    OccupancyGrid,
    Path2D,
    Place,
    PlanResult,
    Pose2D,
    Rect,
)


@runtime_checkable
class Clock(Protocol):
    """Simulation time, the executive's only clock."""

    @property
    def now_s(self) -> float: ...


@runtime_checkable
class GoalHandle(Protocol):
    """A long-running goal that a behaviour polls from ``update()``."""

    @property
    def status(self) -> GoalStatus: ...

    @property
    def failure(self) -> NavFailure: ...

    @property
    def feedback(self) -> str: ...

    def cancel(self) -> None: ...


@runtime_checkable
class BaseController(Protocol):
    """The holonomic base: where it is and how to drive it along a path."""

    def pose(self) -> Pose2D: ...

    @property
    def odometer_m(self) -> float:
        """Distance driven since the session started."""
        ...

    def follow(self, path: Path2D, final_yaw_rad: float) -> GoalHandle:
        """Drive along ``path`` under the actuators, ending at ``final_yaw_rad``.

        A new goal pre-empts the previous one (which becomes CANCELLED).
        """
        ...

    def stop(self) -> None:
        """Cancel any goal and bring the base to rest."""
        ...


@runtime_checkable
class PathPlanner(Protocol):
    def plan(self, start: Pose2D, goal: Pose2D) -> PlanResult: ...

    def travel_costs(self, start: Pose2D, goals: list[Pose2D]) -> list[float]:
        """Path cost (metres, around walls) from ``start`` to each goal in one search; inf where
        unreachable. For ordering many candidates without planning every path."""
        ...


@runtime_checkable
class GoalPoseSelector(Protocol):
    """Chooses base goal poses that are free, reachable and sensible for the task."""

    def pose_in_room(self, room: Rect, start: Pose2D) -> Pose2D | None:
        """A free pose well inside ``room`` reachable from ``start``; None if there is none."""
        ...

    def pose_beside(self, furniture: Place, start: Pose2D) -> Pose2D | None:
        """A free reachable pose beside ``furniture``, facing it; None if there is none."""
        ...

    def views_of(self, furniture: Place, start: Pose2D) -> list[Pose2D]:
        """One free reachable pose per side of ``furniture``, facing it, cheapest first."""
        ...

    def poses_around(self, point_xy: tuple[float, float], start: Pose2D) -> list[tuple[Pose2D, float]]:
        """Free poses reachable from ``start`` around a point, facing it, with path costs, cheapest
        first (no wall in between)."""
        ...


class UnknownPlaceError(LookupError):
    """A command named a place that is not known; lists the nearest known names."""

    def __init__(self, name: str, suggestions: list[str]) -> None:
        self.name = name
        self.suggestions = suggestions
        hint = f"; did you mean {', '.join(repr(s) for s in suggestions)}?" if suggestions else ""
        super().__init__(f"unknown place {name!r}{hint}")


@runtime_checkable
class PlaceIndex(Protocol):
    """Resolves the words of a command to rooms and furniture."""

    def find(self, name: str) -> Place:
        """The place called ``name`` (an id, a type or a spoken form); raises UnknownPlaceError."""
        ...

    def places(self) -> list[Place]: ...


@runtime_checkable
class Simulation(Protocol):
    """What the tick runner drives: physics time advances only through ``advance``."""

    @property
    def now_s(self) -> float: ...

    def advance(self, duration_s: float) -> None: ...


@runtime_checkable
class MapSource(Protocol):
    """Where the geometric map comes from (ray-cast from the scene, or loaded from disk)."""

    def occupancy_grid(self, resolution_m: float) -> OccupancyGrid: ...


@runtime_checkable
class Knowledge(Protocol):
    """The household ontology and embeddings, with plain Python types in and out."""

    def resolve(self, term: str, *, kinds: Iterable[str] | None = None) -> Grounding:
        """The class a word or phrase names (label match, then embedding similarity)."""
        ...

    def labels(self) -> dict[str, tuple[str, str]]:
        """Every spoken label (lower-case) -> (kind, class): for phrase matching."""
        ...

    def room_distribution(self, object_class: str) -> dict[str, float]:
        """P(room type | object): the thesis' Algorithm 5 as a distribution summing to 1."""
        ...

    def furniture_distribution(self, object_class: str) -> dict[str, float]:
        """P(furniture type | object), summing to 1."""
        ...

    def objects_for_need(self, need: str) -> list[tuple[str, float]]:
        """Object classes that fulfil ``need``, best first, with scores in (0, 1]."""
        ...

    def categories(self, object_class: str) -> tuple[str, ...]:
        """The categories an object class sits under, nearest first ("apple": Fruit, Food,
        Consumable); () for a class that is no object."""
        ...

    def room_label(self, object_labels: Iterable[str]) -> RoomLabel:
        """The room type a multiset of seen object (and furniture) labels points to."""
        ...

    def embed(self, texts: list[str]) -> np.ndarray:
        """Unit-norm sentence embeddings, one row per text."""
        ...

    def similarity(self, a: str, b: str) -> float:
        """Cosine similarity of two phrases' embeddings."""
        ...


@runtime_checkable
class Camera(Protocol):
    """The head's RGB-D camera: renders what is really in view."""

    def capture(self) -> CameraFrame: ...


@runtime_checkable
class Head(Protocol):
    """The pan-tilt head; ``look`` returns a goal handle that succeeds once the head is there."""

    def look(self, pan_rad: float, tilt_rad: float) -> GoalHandle: ...

    def angles(self) -> tuple[float, float]: ...


@dataclass(frozen=True, slots=True)
class ArmReadiness:
    """The grasp-ready test after a reach: the gripper at the pre-grasp pose, touching nothing."""

    ready: bool
    gripper_to_pregrasp_m: float
    gripper_to_object_m: float | None
    reason: str


@runtime_checkable
class Arm(Protocol):
    """The manipulator: reach a pre-grasp pose for an object, stow; motions are goal handles."""

    def reachable(self, base_pose: Pose2D, object_xyz: tuple[float, float, float],
                  surface_z_m: float | None = None) -> bool:
        """Whether the pre-grasp pose for the object is reachable from ``base_pose`` (IK, limits,
        clearance): a fast check for choosing where the base should stand."""
        ...

    def reach(self, object_xyz: tuple[float, float, float], surface_z_m: float | None = None) -> GoalHandle:
        """Open the gripper and bring it to the object's pre-grasp pose from where the base is."""
        ...

    def stow(self) -> GoalHandle: ...

    def readiness(self) -> ArmReadiness:
        """The grasp-ready test for the last reach."""
        ...


@runtime_checkable
class Detector(Protocol):
    """Frames in, world-frame detections out (the CNN, or the explicit oracle baseline)."""

    def detect(self, frame: CameraFrame) -> list[Detection]: ...

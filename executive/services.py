"""The bundle of handles injected into every behaviour's ``setup(services=...)``.

The composition root (the CLI) fills it with concrete backends; tests fill it with fakes.
Perception and knowledge are optional fields (None when not wired); behaviours that need one
raise a KeyError naming themselves in ``setup`` when it is missing (``require``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from executive.messages import OccupancyGrid, Pose2D
from executive.protocols import (
    Arm,
    BaseController,
    Camera,
    Clock,
    Detector,
    GoalPoseSelector,
    Head,
    Knowledge,
    PathPlanner,
    PlaceIndex,
)


@dataclass(slots=True)
class Services:
    clock: Clock
    base: BaseController
    planner: PathPlanner
    goal_poses: GoalPoseSelector
    places: PlaceIndex
    user_pose: Pose2D
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))
    camera: Camera | None = None
    head: Head | None = None
    arm: Arm | None = None
    detector: Detector | None = None
    semantic_map: Any = None  # perception.semantic_map.SemanticMap (executive imports no backend)
    memory: Any = None  # perception.surface_memory.SurfaceMemory
    knowledge: Knowledge | None = None
    grid: OccupancyGrid | None = None  # the occupancy grid the planner was built on


@dataclass(frozen=True, slots=True)
class MissionFailure:
    """Why a mission failed, as data: a reason code and a sentence for a person."""

    code: str
    message: str
    behaviour: str = ""


def services_from_setup(kwargs: dict, behaviour_name: str) -> Services:
    """The ``services`` handle passed to ``setup``; a KeyError naming the behaviour if absent."""
    try:
        services = kwargs["services"]
    except KeyError:
        raise KeyError(f"behaviour <{behaviour_name}> needs setup(services=...)") from None
    if not isinstance(services, Services):
        raise TypeError(f"behaviour {behaviour_name!r}: services must be a Services bundle")
    return services


def require(services: Services, behaviour_name: str, *fields: str) -> None:
    """KeyError naming the behaviour and the missing handles, if any of ``fields`` is None."""
    missing = [name for name in fields if getattr(services, name) is None]
    if missing:
        raise KeyError(f"behaviour <{behaviour_name}> needs services.{', services.'.join(missing)}")

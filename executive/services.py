"""The bundle of handles injected into every behaviour's ``setup(services=...)``.

The composition root (the CLI) fills it with concrete backends; tests fill it with fakes.
Later capabilities (perception, knowledge, arm) are added as further optional fields.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from executive.messages import Pose2D
from executive.protocols import BaseController, Clock, GoalPoseSelector, PathPlanner, PlaceIndex


@dataclass(slots=True)
class Services:
    clock: Clock
    base: BaseController
    planner: PathPlanner
    goal_poses: GoalPoseSelector
    places: PlaceIndex
    user_pose: Pose2D
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))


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

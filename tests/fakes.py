"""Fakes of the executive's protocols: first-class, so behaviours are tested without MuJoCo."""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field

from executive.messages import GoalStatus, NavFailure, Path2D, Place, PlanResult, Pose2D, Rect
from executive.protocols import UnknownPlaceError


@dataclass
class FakeGoal:
    path: Path2D
    final_yaw_rad: float
    status: GoalStatus = GoalStatus.ACTIVE
    failure: NavFailure = NavFailure.NONE
    feedback: str = "driving"
    cancelled: bool = False

    def cancel(self) -> None:
        if self.status is GoalStatus.ACTIVE:
            self.status = GoalStatus.CANCELLED
            self.failure = NavFailure.CANCELLED
        self.cancelled = True


class FakeBase:
    """Moves along the path at ``speed_mps`` when the fake sim advances; can be told to get stuck."""

    def __init__(self, start: Pose2D, *, speed_mps: float = 1.0, stuck_after_m: list[float] | None = None) -> None:
        self._pose = start
        self.speed_mps = speed_mps
        self.odometer_m = 0.0
        self.goal: FakeGoal | None = None
        self.goals: list[FakeGoal] = []
        self.stuck_after_m = list(stuck_after_m or [])  # one entry per goal: get stuck after this far
        self._driven_on_goal = 0.0

    def pose(self) -> Pose2D:
        return self._pose

    def follow(self, path: Path2D, final_yaw_rad: float) -> FakeGoal:
        if self.goal is not None:
            self.goal.cancel()
        self.goal = FakeGoal(path=path, final_yaw_rad=final_yaw_rad)
        self.goals.append(self.goal)
        self._driven_on_goal = 0.0
        return self.goal

    def stop(self) -> None:
        if self.goal is not None:
            self.goal.cancel()
        self.goal = None

    def advance(self, duration_s: float) -> None:
        goal = self.goal
        if goal is None or goal.status is not GoalStatus.ACTIVE:
            return
        limit = self.stuck_after_m[len(self.goals) - 1] if len(self.goals) <= len(self.stuck_after_m) else math.inf
        tx, ty = goal.path.waypoints[-1]
        remaining = math.hypot(tx - self._pose.x_m, ty - self._pose.y_m)
        step = min(self.speed_mps * duration_s, remaining, max(0.0, limit - self._driven_on_goal))
        if step <= 0.0 and remaining > 1e-9:
            goal.status, goal.failure, goal.feedback = GoalStatus.FAILED, NavFailure.STUCK, "stuck"
            return
        if remaining > 1e-9:
            ux, uy = (tx - self._pose.x_m) / remaining, (ty - self._pose.y_m) / remaining
            self._pose = Pose2D(self._pose.x_m + ux * step, self._pose.y_m + uy * step, self._pose.yaw_rad)
        self.odometer_m += step
        self._driven_on_goal += step
        if remaining - step <= 1e-9:
            self._pose = Pose2D(tx, ty, goal.final_yaw_rad)
            goal.status, goal.feedback = GoalStatus.SUCCEEDED, "arrived"


class FakePlanner:
    """Straight lines; ``blocked`` goals have no path."""

    def __init__(self, blocked: set[tuple[float, float]] | None = None) -> None:
        self.blocked = blocked or set()
        self.calls: list[tuple[Pose2D, Pose2D]] = []

    def plan(self, start: Pose2D, goal: Pose2D) -> PlanResult:
        self.calls.append((start, goal))
        if (goal.x_m, goal.y_m) in self.blocked:
            return PlanResult(path=None, failure=NavFailure.NO_PATH, message="no path to the goal")
        path = Path2D(((start.x_m, start.y_m), (goal.x_m, goal.y_m)))
        return PlanResult(path=path, cost=path.length_m)

    def travel_costs(self, start: Pose2D, goals: list[Pose2D]) -> list[float]:
        return [math.inf if (g.x_m, g.y_m) in self.blocked else math.hypot(g.x_m - start.x_m, g.y_m - start.y_m)
                for g in goals]


class FakeGoalPoses:
    def __init__(self, *, fail: bool = False) -> None:
        self.fail = fail

    def pose_in_room(self, room: Rect, start: Pose2D) -> Pose2D | None:
        return None if self.fail else Pose2D(*room.center, 0.0)

    def pose_beside(self, furniture: Place, start: Pose2D) -> Pose2D | None:
        if self.fail:
            return None
        return Pose2D(furniture.rect.x_min_m - 0.4, furniture.rect.center[1], 0.0)

    def views_of(self, furniture: Place, start: Pose2D) -> list[Pose2D]:
        """The near side first, then the far side (x_min, x_max of the footprint)."""
        if self.fail:
            return []
        cy = furniture.rect.center[1]
        return [Pose2D(furniture.rect.x_min_m - 0.4, cy, 0.0), Pose2D(furniture.rect.x_max_m + 0.4, cy, math.pi)]

    def poses_around(self, point_xy: tuple[float, float], start: Pose2D) -> list[tuple[Pose2D, float]]:
        """Eight poses 0.6 m around the point, facing it, cheapest (nearest the start) first."""
        if self.fail:
            return []
        out = []
        for k in range(8):
            angle = math.tau * k / 8
            x, y = point_xy[0] + 0.6 * math.cos(angle), point_xy[1] + 0.6 * math.sin(angle)
            out.append((Pose2D(round(x, 6), round(y, 6), math.atan2(-math.sin(angle), -math.cos(angle))),
                        math.hypot(x - start.x_m, y - start.y_m)))
        return sorted(out, key=lambda item: item[1])


@dataclass
class FakePlaces:
    items: dict[str, Place] = field(default_factory=dict)

    def find(self, name: str) -> Place:
        key = name.lower().removeprefix("the ").replace(" ", "_")
        if key in self.items:
            return self.items[key]
        raise UnknownPlaceError(name, difflib.get_close_matches(key, list(self.items), n=3))

    def places(self) -> list[Place]:
        return list(self.items.values())


class FakeSim:
    """Simulation protocol over a FakeBase: time advances only here."""

    def __init__(self, base: FakeBase) -> None:
        self.base = base
        self._now_s = 0.0

    @property
    def now_s(self) -> float:
        return self._now_s

    def advance(self, duration_s: float) -> None:
        self.base.advance(duration_s)
        self._now_s += duration_s


def two_room_places() -> FakePlaces:
    return FakePlaces(
        {
            "kitchen": Place(kind="room", id="kitchen", type="kitchen", rect=Rect(0, 0, 4, 4)),
            "office": Place(kind="room", id="office", type="office", rect=Rect(4, 0, 8, 4)),
            "table": Place(
                kind="furniture",
                id="table",
                type="table",
                rect=Rect(1, 1, 2, 2),
                pose=Pose2D(1.5, 1.5, 0.0),
                size_m=(1.0, 1.0, 0.75),
                room_id="kitchen",
            ),
        }
    )

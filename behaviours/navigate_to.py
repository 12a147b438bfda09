"""NavigateTo: plan a path to the goal pose and drive it under the base's actuators.

Usage: ``NavigateTo(replans=1)``; reads ``goal_key`` (/nav/goal), writes ``path_key`` (/nav/path)
and ``failure_key`` (/nav/failure). A goal handle is polled from ``update()``; when the base
reports STUCK (or any failure while driving) the behaviour replans from where the robot stands,
``replans`` times, before failing. Pre-emption cancels the goal so the base stops.

Stuck means something the map does not show is in the way: when the planner keeps an obstacle
layer (``ObstacleLayer``, like Nav2's), a disc just ahead of the robot on its path is marked before
the replan, so the new path goes around it (another door) instead of into it again. When no path
is left, the failure is ``unreachable``, with where the way was blocked.
"""

from __future__ import annotations

import math
from typing import Protocol, runtime_checkable

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import record_failure, register_failure_key
from executive import blackboard_keys as keys
from executive.messages import GoalStatus, NavFailure, Path2D, Pose2D
from executive.protocols import GoalHandle
from executive.services import Services, services_from_setup

BUMPER_REACH_M = 0.25  # the base's colliding radius: a stuck base touches the obstacle this far ahead
MARK_RADIUS_M = 0.15  # the disc marked just beyond it (inflated by the robot radius when planning)
LOOK_AHEAD_M = 0.3  # the direction of travel: towards the path point this far beyond the base
UNREACHABLE = "unreachable"


@runtime_checkable
class ObstacleLayer(Protocol):
    """A planner that can be told of an obstacle its map does not show."""

    def mark_obstacle(self, x_m: float, y_m: float, radius_m: float) -> None: ...


def obstacle_ahead(path: Path2D, pose: Pose2D) -> tuple[float, float] | None:
    """Where a base stuck at ``pose`` on ``path`` touches what stops it: ``BUMPER_REACH_M`` plus
    ``MARK_RADIUS_M`` from the base towards the path point ``LOOK_AHEAD_M`` beyond the base's
    projection on the path; None when less than that is left of the path (nothing ahead to mark)."""
    points = [(float(x), float(y)) for x, y in path.waypoints]
    here = (pose.x_m, pose.y_m)
    best_d, best_s, along = math.inf, 0.0, 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        t = 0.0 if length < 1e-9 else max(0.0, min(1.0, ((here[0] - x0) * (x1 - x0) + (here[1] - y0) * (y1 - y0))
                                                     / length**2))
        d = math.dist(here, (x0 + t * (x1 - x0), y0 + t * (y1 - y0)))
        if d < best_d:
            best_d, best_s = d, along + t * length
        along += length
    wanted = best_s + LOOK_AHEAD_M
    along = 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        if length > 1e-9 and along + length >= wanted:
            t = (wanted - along) / length
            x, y = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
            d = math.hypot(x - pose.x_m, y - pose.y_m)
            if d < 1e-6:
                return None
            reach = BUMPER_REACH_M + MARK_RADIUS_M
            return (pose.x_m + (x - pose.x_m) * reach / d, pose.y_m + (y - pose.y_m) * reach / d)
        along += length
    return None


class NavigateTo(py_trees.behaviour.Behaviour):
    def __init__(
        self,
        *,
        goal_key: str = keys.NAV_GOAL,
        path_key: str = keys.NAV_PATH,
        failure_key: str = keys.NAV_FAILURE,
        replans: int = 1,
        name: str = "Navigate",
    ) -> None:
        super().__init__(name=name)
        self.goal_key = goal_key
        self.path_key = path_key
        self.failure_key = failure_key
        self.replans = replans
        self.services: Services | None = None
        self.handle: GoalHandle | None = None
        self.replans_left = replans
        self.goal: Pose2D | None = None
        self.path: Path2D | None = None
        self.blocked_at: tuple[float, float] | None = None  # the obstacle marked on this goal
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=goal_key, access=Access.READ)
        self.bb.register_key(key=path_key, access=Access.WRITE)
        self.bb.register_key(key=failure_key, access=Access.WRITE)
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def initialise(self) -> None:
        self.replans_left = self.replans
        self.goal = self.bb.get(self.goal_key)
        self.bb.set(self.failure_key, NavFailure.NONE)
        self.handle = None
        self.path = None
        self.blocked_at = None
        self._send()

    def _send(self) -> bool:
        assert self.services is not None and self.goal is not None
        plan = self.services.planner.plan(self.services.base.pose(), self.goal)
        if not plan.ok:
            message = plan.message or f"no path: {plan.failure.value}"
            if self.blocked_at is not None and plan.failure in (NavFailure.NO_PATH, NavFailure.GOAL_OCCUPIED):
                x, y = self.blocked_at
                self._fail(plan.failure, f"the way to ({self.goal.x_m:.2f}, {self.goal.y_m:.2f}) is blocked at "
                           f"({x:.2f}, {y:.2f}) and no other path goes around it ({message})", code=UNREACHABLE)
            else:
                self._fail(plan.failure, message)
            return False
        assert plan.path is not None
        self.path = plan.path
        self.bb.set(self.path_key, plan.path)
        self.handle = self.services.base.follow(plan.path, self.goal.yaw_rad)
        around = f"around the obstacle at ({self.blocked_at[0]:.2f}, {self.blocked_at[1]:.2f}) " if self.blocked_at else ""
        self.feedback_message = f"path of {plan.path.length_m:.1f} m planned {around}".rstrip()
        return True

    def _mark_blockage(self) -> None:
        """Stuck: tell the planner's obstacle layer what stopped the base, if it keeps one."""
        assert self.services is not None
        planner = self.services.planner
        if self.path is None or not isinstance(planner, ObstacleLayer):
            return
        ahead = obstacle_ahead(self.path, self.services.base.pose())
        if ahead is None:
            return
        planner.mark_obstacle(ahead[0], ahead[1], MARK_RADIUS_M)
        self.blocked_at = ahead

    def _fail(self, failure: NavFailure, message: str, *, code: str | None = None) -> None:
        self.handle = None
        self.bb.set(self.failure_key, failure)
        self.feedback_message = message
        record_failure(self.bb, code=code or failure.value, message=message, behaviour=self.name)

    def update(self) -> Status:
        if self.handle is None:
            return Status.FAILURE
        status = self.handle.status
        if status is GoalStatus.ACTIVE:
            self.feedback_message = self.handle.feedback
            return Status.RUNNING
        if status is GoalStatus.SUCCEEDED:
            self.feedback_message = "arrived"
            self.handle = None
            return Status.SUCCESS
        failure = self.handle.failure if self.handle.failure is not NavFailure.NONE else NavFailure.STUCK
        if failure is NavFailure.STUCK:
            self._mark_blockage()  # remembered for later goals too, even when this one gives up
        if self.replans_left > 0:
            self.replans_left -= 1
            self.logger.debug(f"{self.name}: {failure.value}, replanning")
            return Status.RUNNING if self._send() else Status.FAILURE
        self._fail(failure, f"navigation failed after replanning: {failure.value} ({self.handle.feedback})")
        return Status.FAILURE

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.handle is not None:
            self.handle.cancel()
        self.handle = None

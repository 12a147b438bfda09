"""NavigateTo: plan a path to the goal pose and drive it under the base's actuators.

Usage: ``NavigateTo(replans=1)``; reads ``goal_key`` (/nav/goal), writes ``path_key`` (/nav/path)
and ``failure_key`` (/nav/failure). A goal handle is polled from ``update()``; when the base
reports STUCK (or any failure while driving) the behaviour replans from where the robot stands,
``replans`` times, before failing. Pre-emption cancels the goal so the base stops.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import record_failure, register_failure_key
from executive import blackboard_keys as keys
from executive.messages import GoalStatus, NavFailure, Pose2D
from executive.protocols import GoalHandle
from executive.services import Services, services_from_setup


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
        self._send()

    def _send(self) -> bool:
        assert self.services is not None and self.goal is not None
        plan = self.services.planner.plan(self.services.base.pose(), self.goal)
        if not plan.ok:
            self._fail(plan.failure, plan.message or f"no path: {plan.failure.value}")
            return False
        assert plan.path is not None
        self.bb.set(self.path_key, plan.path)
        self.handle = self.services.base.follow(plan.path, self.goal.yaw_rad)
        self.feedback_message = f"path of {plan.path.length_m:.1f} m planned"
        return True

    def _fail(self, failure: NavFailure, message: str) -> None:
        self.handle = None
        self.bb.set(self.failure_key, failure)
        self.feedback_message = message
        record_failure(self.bb, code=failure.value, message=message, behaviour=self.name)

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

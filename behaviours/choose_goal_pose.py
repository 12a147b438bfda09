"""ChooseGoalPose: a free, reachable base pose for a place — well inside a room, beside furniture.

Usage: ``ChooseGoalPose()``; reads ``place_key`` (/nav/place), writes ``goal_key`` (/nav/goal).
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import record_failure, register_failure_key
from executive import blackboard_keys as keys
from executive.messages import NavFailure, Place
from executive.services import Services, services_from_setup


class ChooseGoalPose(py_trees.behaviour.Behaviour):
    def __init__(
        self, *, place_key: str = keys.NAV_PLACE, goal_key: str = keys.NAV_GOAL, name: str = "Choose goal pose"
    ) -> None:
        super().__init__(name=name)
        self.place_key = place_key
        self.goal_key = goal_key
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=place_key, access=Access.READ)
        self.bb.register_key(key=goal_key, access=Access.WRITE)
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None, f"{self.name}: setup() was not called"
        place: Place = self.bb.get(self.place_key)
        start = self.services.base.pose()
        if place.kind == "room":
            goal = self.services.goal_poses.pose_in_room(place.rect, start)
        else:
            goal = self.services.goal_poses.pose_beside(place, start)
        if goal is None:
            message = f"no free pose reachable from the robot {'in' if place.kind == 'room' else 'beside'} {place.id}"
            self.feedback_message = message
            record_failure(self.bb, code=NavFailure.NO_GOAL_POSE.value, message=message, behaviour=self.name)
            return Status.FAILURE
        self.bb.set(self.goal_key, goal)
        self.feedback_message = f"goal ({goal.x_m:.2f}, {goal.y_m:.2f}, {goal.yaw_rad:.2f})"
        return Status.SUCCESS

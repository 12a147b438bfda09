"""Grasp-ready: choose where the base stands, reach the pre-grasp pose, check it; stow the arm.

``ChooseGraspPoses`` samples base poses around the sighted object (free on the inflated grid,
reachable by a planned path, no wall in between, facing it; ``GoalPoseSelector.poses_around``) and
keeps those from which the arm's IK reaches the object's pre-grasp pose, cheapest path first.
``NextGraspPose`` hands them to ``NavigateTo`` one at a time, so a pose the base cannot reach
falls back to the next. ``ReachPregrasp`` aims the head at the object, moves the arm and runs the
grasp-ready test: the gripper within 5 cm of the pre-grasp pose, no contact, and the object seen
by the camera during the reach. ``StowArm`` folds the arm inside the footprint before driving.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import clear_failure, record_failure, register_failure_key
from behaviours.look_for import aim_at
from behaviours.plan_search import register_search_keys
from executive import blackboard_keys as keys
from executive.messages import GoalStatus
from executive.protocols import GoalHandle
from executive.services import Services, require, services_from_setup

MAX_POSES = 4  # IK checks cost about a millisecond each; a few fallbacks are plenty


def _register(client: py_trees.blackboard.Client) -> None:
    register_search_keys(client, read=(keys.SEARCH_FOUND,))
    for key in (keys.GRASP_POSES, keys.GRASP_READY, keys.GRASP_GRIPPER_TO_OBJECT, keys.GRASP_REASON):
        client.register_key(key=key, access=Access.WRITE)
    register_failure_key(client)


def object_and_surface(services: Services, found: dict) -> tuple[tuple[float, float, float], float | None]:
    """The sighted object's mapped position and the top of the furniture it stands on."""
    smap = services.semantic_map
    obj = smap.object(found["object"])
    xyz = tuple(float(v) for v in obj.position_m)
    surface = smap.furniture_by_id(found["support"]).top_z_m if found.get("support") else obj.bottom_z_m
    return xyz, surface  # type: ignore[return-value]


class ChooseGraspPoses(py_trees.behaviour.Behaviour):
    def __init__(self, *, name: str = "Choose grasp poses") -> None:
        super().__init__(name=name)
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        _register(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "arm", "semantic_map")

    def update(self) -> Status:
        assert self.services is not None and self.services.arm is not None
        found = self.bb.get(keys.SEARCH_FOUND) if self.bb.exists(keys.SEARCH_FOUND) else None
        if not found:
            record_failure(self.bb, code="no_sighting", message="nothing was sighted to grasp", behaviour=self.name)
            return Status.FAILURE
        xyz, surface = object_and_surface(self.services, found)
        start = self.services.base.pose()
        poses = []
        for pose, _cost in self.services.goal_poses.poses_around((xyz[0], xyz[1]), start):
            if self.services.arm.reachable(pose, xyz, surface):
                poses.append(pose)
                if len(poses) >= MAX_POSES:
                    break
        self.bb.set(keys.GRASP_POSES, poses)
        if not poses:
            message = f"no free, reachable base pose from which the arm reaches {found['object']}"
            record_failure(self.bb, code="no_grasp_pose", message=message, behaviour=self.name)
            self.feedback_message = message
            return Status.FAILURE
        self.feedback_message = f"{len(poses)} grasp poses"
        return Status.SUCCESS


class NextGraspPose(py_trees.behaviour.Behaviour):
    def __init__(self, *, name: str = "Next grasp pose") -> None:
        super().__init__(name=name)
        self.bb = self.attach_blackboard_client(name=self.name)
        _register(self.bb)
        self.bb.register_key(key=keys.NAV_GOAL, access=Access.WRITE)

    def update(self) -> Status:
        poses = list(self.bb.get(keys.GRASP_POSES))
        if not poses:
            return Status.FAILURE  # the last pose's failure stays the reason
        clear_failure(self.bb)  # the previous pose could not be reached: this one is tried instead
        self.bb.set(keys.NAV_GOAL, poses.pop(0))
        self.bb.set(keys.GRASP_POSES, poses)
        return Status.SUCCESS


class _ArmMotion(py_trees.behaviour.Behaviour):
    """Polls one arm goal; cancelling the behaviour cancels the motion (the arm holds)."""

    def __init__(self, name: str) -> None:
        super().__init__(name=name)
        self.services: Services | None = None
        self.handle: GoalHandle | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        _register(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "arm")

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.handle is not None:
            self.handle.cancel()
        self.handle = None


class ReachPregrasp(_ArmMotion):
    def __init__(self, *, name: str = "Reach pre-grasp") -> None:
        super().__init__(name)
        self.seen_before = 0
        self.object_id: str | None = None

    def initialise(self) -> None:
        assert self.services is not None and self.services.arm is not None
        found = self.bb.get(keys.SEARCH_FOUND)
        xyz, surface = object_and_surface(self.services, found)
        self.object_id = found["object"]
        self.seen_before = self.services.semantic_map.object(self.object_id).seen
        aim_at(self.services, *xyz)  # the camera watches the object while the arm reaches
        self.handle = self.services.arm.reach(xyz, surface)
        self.bb.set(keys.GRASP_READY, False)

    def update(self) -> Status:
        assert self.services is not None and self.services.arm is not None and self.handle is not None
        status = self.handle.status
        if status is GoalStatus.ACTIVE:
            self.feedback_message = self.handle.feedback
            return Status.RUNNING
        readiness = self.services.arm.readiness()
        in_view = self.services.semantic_map.object(self.object_id).seen > self.seen_before
        ready = status is GoalStatus.SUCCEEDED and readiness.ready and in_view
        reason = readiness.reason if status is GoalStatus.SUCCEEDED else self.handle.feedback
        if status is GoalStatus.SUCCEEDED and not in_view:
            reason += "; the camera did not see the object during the reach"
        self.bb.set(keys.GRASP_READY, ready)
        self.bb.set(keys.GRASP_GRIPPER_TO_OBJECT, readiness.gripper_to_object_m)
        self.bb.set(keys.GRASP_REASON, reason)
        self.feedback_message = reason
        self.handle = None
        if not ready:
            record_failure(self.bb, code="not_grasp_ready", message=f"not grasp-ready: {reason}", behaviour=self.name)
            return Status.FAILURE
        return Status.SUCCESS


class StowArm(_ArmMotion):
    """Folds the arm. ``if_wired``: succeed at once when the session has no arm (every mission
    starts with one, so a robot left with its arm out by an earlier mission, or by a cancelled
    reach, never drives with it out)."""

    def __init__(self, *, name: str = "Stow arm", if_wired: bool = False) -> None:
        super().__init__(name)
        self.if_wired = if_wired

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        if not self.if_wired:
            require(self.services, self.name, "arm")

    def initialise(self) -> None:
        assert self.services is not None
        self.handle = self.services.arm.stow() if self.services.arm is not None else None

    def update(self) -> Status:
        if self.handle is None:
            return Status.SUCCESS  # no arm to stow
        status = self.handle.status
        if status is GoalStatus.ACTIVE:
            return Status.RUNNING
        self.handle = None
        if status is GoalStatus.SUCCEEDED:
            return Status.SUCCESS
        record_failure(self.bb, code="stow_failed", message="the arm could not stow", behaviour=self.name)
        return Status.FAILURE

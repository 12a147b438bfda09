"""The ``executive.protocols.Arm`` of the simulated robot: mink IK and ruckig motions behind it.

    arm = session.arm                                   # created on first use
    arm.reachable(base_pose, (x, y, z), surface_z_m=0.75)
    goal = arm.reach((x, y, z), surface_z_m=0.75)       # polled by a behaviour
    arm.readiness()                                     # ArmReadiness after the reach

The pre-grasp pose is in front of the object, level, back towards the base (``ApproachMode.FRONT``,
raised above the surface it stands on), falling back to above it and to a wider standoff when the
first has no IK or no clear path. The arm's path check covers walls, furniture and the objects
within the arm's sweep: it stands in for the collision map a real arm planner builds from the
head's depth camera, which is looking at that table top while the arm moves (the base's decisions
— where to search, where to stand — never see these poses). A touch during the motion is still
caught by the contact monitor (the goal then fails and the arm holds).
"""

from __future__ import annotations

from executive.messages import Pose2D
from executive.protocols import ArmReadiness
from sim.arm_ik import ApproachMode, ArmIK, GripperTarget, pregrasp_target
from sim.arm_motion import ArmController, ArmGoal, grasp_ready_check
from sim.robot_model import base_pose

# Wide objects (a bowl, a laptop) need more room in front of them than the default standoff.
STANDOFFS_M = (0.09, 0.14)


class SimArm:
    def __init__(self, session) -> None:  # session: sim.session.MujocoSession
        self._session = session
        self._ik = ArmIK.for_session(session)
        self._controller = ArmController.for_session(session, ik=self._ik, path_check_objects=True)
        self._target: GripperTarget | None = None
        self._contacts_at_start = 0

    @staticmethod
    def _options():
        """(mode, standoff) to try, preferred first."""
        return [(mode, standoff) for mode in (ApproachMode.FRONT, ApproachMode.ABOVE) for standoff in STANDOFFS_M]

    def _targets(self, base: Pose2D, object_xyz, surface_z_m):
        for mode, standoff in self._options():
            yield pregrasp_target(object_xyz, (base.x_m, base.y_m), mode, standoff_m=standoff,
                                  surface_z_m=surface_z_m)

    def reachable(self, base_pose: Pose2D, object_xyz, surface_z_m: float | None = None) -> bool:
        return any(self._ik.reachable(base_pose, object_xyz, mode, standoff_m=standoff, surface_z_m=surface_z_m)
                   for mode, standoff in self._options())

    def reach(self, object_xyz, surface_z_m: float | None = None) -> ArmGoal:
        base = base_pose(self._session.model, self._session.data, self._session.names)
        goal: ArmGoal | None = None
        for target in self._targets(base, object_xyz, surface_z_m):
            goal = self._controller.reach_pregrasp(target)
            if not goal.status.done:  # planned: it is moving
                self._target = target
                self._contacts_at_start = self._session.robot_contact_steps
                return goal
        assert goal is not None
        return goal  # the last failure, with its reason

    def stow(self) -> ArmGoal:
        return self._controller.stow()

    def readiness(self) -> ArmReadiness:
        if self._target is None:
            return ArmReadiness(False, float("inf"), None, "the arm has not reached for anything")
        check = grasp_ready_check(self._session.model, self._session.data, self._target,
                                  names=self._session.names,
                                  contact_steps=self._session.robot_contact_steps - self._contacts_at_start)
        return ArmReadiness(check.ready, check.gripper_to_pregrasp_m, check.gripper_to_object_m, check.reason)

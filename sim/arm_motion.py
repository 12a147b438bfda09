"""Arm motions as goal handles: chained jerk-limited joint trajectories on the position actuators.

Usage::

    arm = ArmController.for_session(session)          # its control() then runs every period
    goal = arm.reach_pregrasp(pregrasp_target(obj_xyz, base_xy, "front"))
    while not goal.status.done:
        session.advance(0.1)                          # behaviours poll goal.status, never wait
    grasp_ready_check(session.model, session.data, target)
    goal = arm.stow()

A motion is a chain of segments through joint-space waypoints (torso lift, six arm joints and
the gripper). Each segment is an 8-DoF ruckig trajectory from rest to rest, phase-synchronised
(a straight line in joint space) within per-joint velocity, acceleration and jerk limits; ruckig
0.19's community version has no intermediate waypoints, hence the chain. Every control period
the current segment is sampled at the sim time and written to the actuators' targets.

Reaching a pre-grasp pose goes: torso up with the arm as it is, a raised "ready" pose short of
and above the pre-grasp (clear of the table edge), the pre-grasp pose itself; the gripper opens on
the way to ready. Stowing goes: back to a ready pose, the arm folded with the torso still up, the
torso down. Whole chains are checked before anything moves: every sample within the joint limits
and the arm at least ``path_clearance_m`` from walls, furniture and objects (their live poses,
on a private MjData; ``path_check_objects=False`` leaves the objects out, as a robot with only
the furniture map would). A goal fails at once, with a reason, when the IK or that check fails;
while running it fails on arm contact, on a tracking error beyond ``max_tracking_error_*`` or
when the arm has not settled ``timeout_margin_s`` after the last segment. Cancelling holds the
arm where it is. Planning (two or three IK solves and the path check) takes some 20-35 ms.
"""

from __future__ import annotations

import enum
import logging
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from ruckig import InputParameter, Result, Ruckig, Synchronization, Trajectory

from executive.messages import GoalStatus, NavFailure, Pose2D
from sim.arm_ik import ApproachMode, ArmIK, GripperTarget
from sim.limits import require_positive
from sim.motion_goal import MotionGoal
from sim.robot_model import GRIPPER_OPEN_M, STOW_POSE, RobotNames, base_pose

logger = logging.getLogger(__name__)

_ARM_SWEEP_M = 1.4  # base centre to the farthest point the arm can sweep, with margin


class ArmFailure(str, enum.Enum):
    """Why an arm goal failed: the IK's reasons, then the path check's, then execution's."""

    NONE = "none"
    OUT_OF_REACH = "out_of_reach"
    JOINT_LIMITS = "joint_limits"
    COLLISION = "collision"
    NOT_CONVERGED = "not_converged"
    NO_SOLUTION = "no_solution"
    INVALID_TARGET = "invalid_target"
    PATH_COLLISION = "path_collision"
    CONTACT = "contact"
    TRACKING = "tracking"
    TIMEOUT = "timeout"
    CANCELLED = "cancelled"


_NAV_FAILURE = {
    ArmFailure.CONTACT: NavFailure.STUCK,
    ArmFailure.TRACKING: NavFailure.STUCK,
    ArmFailure.TIMEOUT: NavFailure.TIMEOUT,
    ArmFailure.CANCELLED: NavFailure.CANCELLED,
}


class ArmGoal(MotionGoal):
    """A ``MotionGoal`` that also says why it failed in arm terms (``arm_failure``).

    ``failure`` keeps the executive's ``NavFailure`` contract: planning failures read as
    NO_GOAL_POSE, contact and tracking as STUCK, TIMEOUT and CANCELLED as themselves.
    """

    __slots__ = ("_arm_failure", "segment_durations_s")

    def __init__(self, *, label: str, on_cancel: Callable[[], None] | None = None) -> None:
        super().__init__(label=label, on_cancel=on_cancel)
        self._arm_failure = ArmFailure.NONE
        self.segment_durations_s: tuple[float, ...] = ()

    @property
    def arm_failure(self) -> ArmFailure:
        if self.status is GoalStatus.CANCELLED:
            return ArmFailure.CANCELLED
        return self._arm_failure

    def fail_arm(self, failure: ArmFailure, message: str) -> None:
        if self.status is GoalStatus.ACTIVE:
            self._arm_failure = failure
        self.fail(_NAV_FAILURE.get(failure, NavFailure.NO_GOAL_POSE), message)


@dataclass(frozen=True, slots=True)
class JointLimits:
    """Trajectory limits of one joint (m or rad, per s, s^2, s^3)."""

    velocity: float
    acceleration: float
    jerk: float


DEFAULT_JOINT_LIMITS: Mapping[str, JointLimits] = {
    "torso_lift": JointLimits(0.15, 0.5, 3.0),
    "arm_joint_1": JointLimits(1.0, 2.0, 10.0),
    "arm_joint_2": JointLimits(1.0, 2.0, 10.0),
    "arm_joint_3": JointLimits(1.0, 2.0, 10.0),
    "arm_joint_4": JointLimits(1.5, 4.0, 20.0),
    "arm_joint_5": JointLimits(1.5, 4.0, 20.0),
    "arm_joint_6": JointLimits(1.5, 4.0, 20.0),
    "gripper_left": JointLimits(0.08, 0.4, 4.0),
}


@dataclass(frozen=True, slots=True)
class GraspReadiness:
    """The DESIGN's grasp-ready test of the arm: at the pre-grasp pose and touching nothing."""

    ready: bool
    gripper_to_pregrasp_m: float
    orientation_error_rad: float
    gripper_to_object_m: float | None
    contacts: tuple[str, ...]  # "robot geom/other geom" for each current robot contact
    reason: str


def robot_contacts(
    model: mujoco.MjModel, data: mujoco.MjData, names: RobotNames = RobotNames()
) -> list[str]:
    """'robot geom / other geom' for every current contact between the robot and anything else."""
    root = model.body(names.root_body).id
    found = []
    for i in range(data.ncon):
        a, b = (int(g) for g in data.contact.geom[i])
        robot_a = model.body_rootid[model.geom_bodyid[a]] == root
        robot_b = model.body_rootid[model.geom_bodyid[b]] == root
        if robot_a != robot_b:
            mine, other = (a, b) if robot_a else (b, a)
            found.append(f"{model.geom(mine).name} / {model.geom(other).name}")
    return found


def grasp_ready_check(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    target: GripperTarget,
    *,
    names: RobotNames = RobotNames(),
    tolerance_m: float = 0.05,
    contact_steps: int = 0,
) -> GraspReadiness:
    """Whether ``gripper_site`` is within ``tolerance_m`` of ``target`` with no robot contact.

    ``contact_steps``: control periods with robot contact during the approach, e.g. the change
    in ``session.robot_contact_steps``; any makes the check fail. ``gripper_to_object_m`` is
    the distance to ``target.object_m`` (None without one).
    """
    site = model.site(names.gripper_site).id
    position = data.site_xpos[site]
    to_pregrasp = float(np.linalg.norm(position - np.asarray(target.position_m)))
    relative = data.site_xmat[site].reshape(3, 3).T @ target.rotation()
    orientation_error = math.acos(float(np.clip((np.trace(relative) - 1.0) / 2.0, -1.0, 1.0)))
    to_object = (None if target.object_m is None
                 else float(np.linalg.norm(position - np.asarray(target.object_m))))
    contacts = tuple(robot_contacts(model, data, names))
    problems = []
    if to_pregrasp > tolerance_m:
        problems.append(f"gripper {to_pregrasp * 100:.1f} cm from the pre-grasp pose "
                        f"(tolerance {tolerance_m * 100:.0f} cm)")
    if contacts:
        problems.append(f"robot touching: {', '.join(contacts)}")
    if contact_steps:
        problems.append(f"robot touched the scene in {contact_steps} control periods")
    reason = "; ".join(problems) or f"gripper {to_pregrasp * 100:.1f} cm from the pre-grasp pose"
    return GraspReadiness(not problems, to_pregrasp, orientation_error, to_object, contacts, reason)


@dataclass(slots=True)
class _Segment:
    trajectory: Trajectory
    target: np.ndarray


class _PathChecker:
    """Joint limits and clearance along planned segments, on a private MjData of the live model."""

    def __init__(self, model: mujoco.MjModel, names: RobotNames, joints: Sequence[str],
                 ranges: np.ndarray, *, objects: bool) -> None:
        self._model = model
        self._data = mujoco.MjData(model)
        self._joints = tuple(joints)
        self._qpos_adr = np.array([model.joint(j).qposadr[0] for j in joints])
        self._base_body = model.body(names.base_body).id
        self._right_finger_adr = int(model.joint(names.gripper_joints[1]).qposadr[0])
        self._ranges = ranges
        root = model.body(names.root_body).id
        torso = model.body("robot/torso").id
        in_torso = np.zeros(model.nbody, bool)
        for body in range(model.nbody):
            parent = body
            while parent > 0 and parent != torso:
                parent = model.body_parentid[parent]
            in_torso[body] = parent == torso
        geom_body = model.geom_bodyid
        collides = model.geom_contype.astype(bool) | model.geom_conaffinity.astype(bool)
        self.arm_geoms = np.flatnonzero(in_torso[geom_body] & collides)
        movable = model.body_jntnum[model.body_rootid[geom_body]] > 0
        self._scene_geoms = np.flatnonzero(
            (model.body_rootid[geom_body] != root) & (model.geom_conaffinity & 2).astype(bool)
            & (model.geom_type != mujoco.mjtGeom.mjGEOM_PLANE) & (objects | ~movable))
        self._fromto = np.empty(6)

    def check(self, live: mujoco.MjData, segments: Sequence[_Segment], sample_s: float,
              clearance_m: float) -> tuple[ArmFailure, str]:
        model, data = self._model, self._data
        data.qpos[:] = live.qpos
        mujoco.mj_kinematics(model, data)
        # Only the scene within the arm's sweep matters; the base does not move during the motion.
        centre = data.xpos[self._base_body]
        near = self._scene_geoms[
            np.linalg.norm(data.geom_xpos[self._scene_geoms] - centre, axis=1)
            - model.geom_rbound[self._scene_geoms] < _ARM_SWEEP_M]
        scene_pos, scene_r = data.geom_xpos[near].copy(), model.geom_rbound[near]
        arm_r = model.geom_rbound[self.arm_geoms]
        for index, segment in enumerate(segments):
            trajectory = segment.trajectory
            steps = max(2, math.ceil(trajectory.duration / sample_s) + 1)
            for t in np.linspace(0.0, trajectory.duration, steps):
                q = np.asarray(trajectory.at_time(float(t))[0])
                outside = (q < self._ranges[:, 0] - 1e-6) | (q > self._ranges[:, 1] + 1e-6)
                if outside.any():
                    j = int(np.argmax(outside))
                    return ArmFailure.JOINT_LIMITS, (
                        f"segment {index + 1} takes {self._joints[j]} to {q[j]:.3f}, "
                        f"outside {tuple(self._ranges[j])}")
                data.qpos[self._qpos_adr] = q
                data.qpos[self._right_finger_adr] = q[-1]
                mujoco.mj_kinematics(model, data)
                gap = (np.linalg.norm(data.geom_xpos[self.arm_geoms][:, None, :]
                                      - scene_pos[None, :, :], axis=2)
                       - arm_r[:, None] - scene_r[None, :])
                for a, b in zip(*np.nonzero(gap < clearance_m)):
                    geom_a, geom_b = int(self.arm_geoms[a]), int(near[b])
                    distance = mujoco.mj_geomDistance(model, data, geom_a, geom_b, clearance_m,
                                                      self._fromto)
                    if distance < clearance_m:
                        return ArmFailure.PATH_COLLISION, (
                            f"segment {index + 1} of {len(segments)} at {t:.2f} s brings "
                            f"{model.geom(geom_a).name} within {distance * 100:.1f} cm of "
                            f"{model.geom(geom_b).name}")
        return ArmFailure.NONE, ""


class ArmController:
    """Runs arm goals on the lift, arm and gripper position actuators; ``control`` every period."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        ik: ArmIK,
        names: RobotNames = RobotNames(),
        *,
        limits: Mapping[str, JointLimits] = DEFAULT_JOINT_LIMITS,
        tolerance_rad: float = 0.02,
        tolerance_m: float = 0.005,
        settle_rate: float = 0.05,
        max_tracking_error_rad: float = 0.3,
        max_tracking_error_m: float = 0.05,
        timeout_margin_s: float = 3.0,
        path_clearance_m: float = 0.005,
        path_sample_s: float = 0.03,
        path_check_objects: bool = True,
        ready_reach_m: float = 0.35,
        ready_raise_m: float = 0.12,
    ) -> None:
        require_positive(
            "ArmController", tolerance_rad=tolerance_rad, tolerance_m=tolerance_m,
            settle_rate=settle_rate, max_tracking_error_rad=max_tracking_error_rad,
            max_tracking_error_m=max_tracking_error_m,
            timeout_margin_s=timeout_margin_s, path_clearance_m=path_clearance_m,
            path_sample_s=path_sample_s, ready_reach_m=ready_reach_m, ready_raise_m=ready_raise_m,
        )
        self.joints: tuple[str, ...] = (
            names.torso_joint, *names.arm_joints, names.gripper_joints[0])
        missing = [j for j in self.joints if j not in limits]
        if missing:
            raise ValueError(f"ArmController: no limits for {missing}; limits are needed for "
                             f"every one of {list(self.joints)}")
        for joint, limit in limits.items():
            require_positive(f"ArmController limits[{joint!r}]", velocity=limit.velocity,
                             acceleration=limit.acceleration, jerk=limit.jerk)
        self._model, self._data, self._ik, self._names = model, data, ik, names
        actuators = (names.torso_actuator, *names.arm_actuators, names.gripper_actuator)
        self._act_ids = np.array([model.actuator(a).id for a in actuators])
        self._qpos_adr = np.array([model.joint(j).qposadr[0] for j in self.joints])
        self._qvel_adr = np.array([model.joint(j).dofadr[0] for j in self.joints])
        self._ranges = np.array([model.joint(j).range for j in self.joints])
        self._limits = (
            [limits[j].velocity for j in self.joints],
            [limits[j].acceleration for j in self.joints],
            [limits[j].jerk for j in self.joints],
        )
        is_slide = np.array([model.jnt_type[model.joint(j).id] == mujoco.mjtJoint.mjJNT_SLIDE
                             for j in self.joints])
        self._tolerance = np.where(is_slide, tolerance_m, tolerance_rad)
        self._tracking_limit = np.where(is_slide, max_tracking_error_m, max_tracking_error_rad)
        self._settle_rate = settle_rate
        self._timeout_margin = timeout_margin_s
        self._path_clearance, self._path_sample = path_clearance_m, path_sample_s
        self._ready_reach, self._ready_raise = ready_reach_m, ready_raise_m
        self._otg = Ruckig(len(self.joints))
        self._checker = _PathChecker(model, names, self.joints, self._ranges,
                                     objects=path_check_objects)
        self._arm_geom_mask = np.zeros(model.ngeom, bool)
        self._arm_geom_mask[self._checker.arm_geoms] = True

        self._goal: ArmGoal | None = None
        self._segments: list[_Segment] = []
        self._index = 0
        self._segment_start_s: float | None = None
        self._last_ready: tuple[Pose2D, np.ndarray] | None = None

    @classmethod
    def for_session(cls, session, ik: ArmIK | None = None, **kwargs) -> ArmController:
        """A controller on ``session`` (``sim.session.MujocoSession``), run by its ``advance``."""
        arm = cls(session.model, session.data, ik or ArmIK.for_session(session), session.names,
                  **kwargs)
        session.controllers.append(arm.control)
        return arm

    # --- state ------------------------------------------------------------------------------
    def joint_positions(self) -> dict[str, float]:
        """Measured torso lift (m), arm joints (rad) and gripper finger opening (m)."""
        return {j: float(v) for j, v in zip(self.joints, self._data.qpos[self._qpos_adr])}

    @property
    def goal(self) -> ArmGoal | None:
        return self._goal

    # --- goals ------------------------------------------------------------------------------
    def reach_pregrasp(self, target: GripperTarget) -> ArmGoal:
        """Open the gripper and bring ``gripper_site`` to ``target`` via a raised ready pose."""
        goal = self._new_goal("arm to pre-grasp")
        base = base_pose(self._model, self._data, self._names)
        current = self._measured()
        pregrasp = self._ik.solve(target, base, seed=self._ik_seed(current))
        if not pregrasp.success:
            goal.fail_arm(ArmFailure(pregrasp.failure.value),
                          f"no IK for the pre-grasp pose: {pregrasp.reason}")
            return goal
        ready = self._ready_pose(target, base, pregrasp.joint_targets)
        pregrasp_q = self._vector(pregrasp.joint_targets, gripper=GRIPPER_OPEN_M)
        ready_q = ready.copy()
        ready_q[-1] = GRIPPER_OPEN_M
        raised = current.copy()
        raised[0] = max(current[0], ready_q[0])
        self._last_ready = (base, ready_q)
        return self._start(goal, [raised, ready_q, pregrasp_q])

    def stow(self) -> ArmGoal:
        """Back out to a ready pose, fold the arm with the torso up, lower the torso; the gripper
        closes on the way."""
        goal = self._new_goal("arm to stow")
        base = base_pose(self._model, self._data, self._names)
        current = self._measured()
        stow_q = np.array([STOW_POSE[j] for j in self.joints])
        waypoints = []
        if self._arm_is_out(current):
            retreat = self._retreat_pose(base, current)
            retreat[-1] = current[-1]
            waypoints.append(retreat)
        folded = stow_q.copy()
        folded[0] = max(current[0], waypoints[0][0] if waypoints else 0.0)
        waypoints += [folded, stow_q]
        return self._start(goal, waypoints)

    def move_through(
        self, waypoints: Sequence[Mapping[str, float]], *, label: str = "arm motion"
    ) -> ArmGoal:
        """Rest-to-rest segments through ``waypoints``, path-checked like the others; joints a
        waypoint leaves out keep their previous values (``gripper_left``: finger opening in m)."""
        goal = self._new_goal(label)
        previous = self._measured()
        vectors = []
        for number, waypoint in enumerate(waypoints):
            unknown = set(waypoint) - set(self.joints)
            if unknown:
                goal.fail_arm(ArmFailure.INVALID_TARGET,
                              f"waypoint {number} names unknown joints {sorted(unknown)}; "
                              f"valid: {list(self.joints)}")
                return goal
            vector = previous.copy()
            for name, value in waypoint.items():
                vector[self.joints.index(name)] = value
            vectors.append(vector)
            previous = vector
        return self._start(goal, vectors)

    def stop(self) -> None:
        """Cancel any goal and hold the arm where it is."""
        if self._goal is not None:
            self._goal.cancel()
        self._hold()

    # --- the control loop -----------------------------------------------------------------
    def control(self, now_s: float) -> None:
        """Write the lift, arm and gripper position targets for this control period."""
        goal = self._goal
        if goal is None or goal.status is not GoalStatus.ACTIVE:
            return
        if self._segment_start_s is None:
            self._segment_start_s = now_s
        segment = self._segments[self._index]
        t = now_s - self._segment_start_s
        while t >= segment.trajectory.duration and self._index + 1 < len(self._segments):
            t -= segment.trajectory.duration
            self._segment_start_s += segment.trajectory.duration
            self._index += 1
            segment = self._segments[self._index]
        reference = np.asarray(segment.trajectory.at_time(min(t, segment.trajectory.duration))[0])
        self._data.ctrl[self._act_ids] = reference
        q = self._data.qpos[self._qpos_adr]

        touching = self._arm_contact()
        if touching:
            self._end_failed(goal, ArmFailure.CONTACT, f"arm contact: {touching}")
            return
        lag = np.abs(reference - q)
        if (lag > self._tracking_limit).any():
            j = int(np.argmax(lag / self._tracking_limit))
            self._end_failed(goal, ArmFailure.TRACKING,
                             f"{self.joints[j]} is {lag[j]:.3f} behind its trajectory")
            return
        last = self._index == len(self._segments) - 1
        left_s = (segment.trajectory.duration - t) + sum(
            s.trajectory.duration for s in self._segments[self._index + 1:])
        goal.set_feedback(f"arm segment {self._index + 1} of {len(self._segments)}, "
                          f"{max(left_s, 0.0):.1f} s left")
        if not (last and t >= segment.trajectory.duration):
            return
        qd = self._data.qvel[self._qvel_adr]
        error = np.abs(segment.target - q)
        if (error <= self._tolerance).all() and np.abs(qd).max() <= self._settle_rate:
            worst = int(np.argmax(error / self._tolerance))
            goal.succeed(f"arm there (largest error: {self.joints[worst]} {error[worst]:.3f})")
        elif t > segment.trajectory.duration + self._timeout_margin:
            j = int(np.argmax(error / self._tolerance))
            self._end_failed(goal, ArmFailure.TIMEOUT,
                             f"{self.joints[j]} still {error[j]:.3f} from its target "
                             f"{self._timeout_margin:.1f} s after the trajectory ended")

    # --- planning ---------------------------------------------------------------------------
    def _new_goal(self, label: str) -> ArmGoal:
        if self._goal is not None:
            self._goal.cancel()
        self._goal = None
        return ArmGoal(label=label, on_cancel=self._hold)

    def _start(self, goal: ArmGoal, waypoints: Sequence[np.ndarray]) -> ArmGoal:
        start = self._measured()
        segments = []
        for waypoint in waypoints:
            if not (np.isfinite(waypoint).all() and (waypoint >= self._ranges[:, 0] - 1e-9).all()
                    and (waypoint <= self._ranges[:, 1] + 1e-9).all()):
                goal.fail_arm(ArmFailure.JOINT_LIMITS,
                              f"waypoint {np.round(waypoint, 3).tolist()} is outside the joint "
                              f"ranges of {list(self.joints)}")
                return goal
            if np.abs(waypoint - start).max() < 1e-4:
                continue
            segments.append(_Segment(self._profile(start, waypoint), waypoint.copy()))
            start = waypoint
        if not segments:
            goal.succeed("arm already there")
            return goal
        failure, message = self._checker.check(self._data, segments, self._path_sample,
                                               self._path_clearance)
        if failure is not ArmFailure.NONE:
            logger.info("arm plan rejected: %s", message)
            goal.fail_arm(failure, message)
            return goal
        goal.segment_durations_s = tuple(s.trajectory.duration for s in segments)
        self._goal, self._segments, self._index = goal, segments, 0
        self._segment_start_s = None
        goal.set_feedback(f"arm: {len(segments)} segments, {sum(goal.segment_durations_s):.1f} s")
        return goal

    def _profile(self, start: np.ndarray, target: np.ndarray) -> Trajectory:
        n = len(self.joints)
        inp = InputParameter(n)
        inp.current_position = start.tolist()
        inp.current_velocity = [0.0] * n
        inp.current_acceleration = [0.0] * n
        inp.target_position = target.tolist()
        inp.target_velocity = [0.0] * n
        inp.target_acceleration = [0.0] * n
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = self._limits
        inp.synchronization = Synchronization.Phase
        trajectory = Trajectory(n)
        result = self._otg.calculate(inp, trajectory)
        if result not in (Result.Working, Result.Finished):
            raise RuntimeError(f"ruckig could not plan the arm segment: {result}")
        return trajectory

    def _ready_pose(
        self, target: GripperTarget, base: Pose2D, seed: Mapping[str, float]
    ) -> np.ndarray:
        """A pose above and short of ``target``, reached from it without crossing the table edge;
        the ``seed`` posture with the torso raised if no IK is found for it."""
        position = np.asarray(target.position_m, float)
        offset = position[:2] - np.array([base.x_m, base.y_m])
        distance = float(np.linalg.norm(offset))
        for reach in (self._ready_reach, 0.5 * (self._ready_reach + distance)):
            back = max(distance - reach, 0.0) * offset / max(distance, 1e-9)
            ready = self._ik.solve(target.moved((-back[0], -back[1], self._ready_raise)), base,
                                   seed=seed)
            if ready.success:
                return self._vector(ready.joint_targets, gripper=self._measured()[-1])
        raised = self._vector(seed, gripper=self._measured()[-1])
        raised[0] = min(raised[0] + self._ready_raise, self._ranges[0, 1])
        return raised

    def _retreat_pose(self, base: Pose2D, current: np.ndarray) -> np.ndarray:
        """The ready pose of the last reach from this base pose; else one computed from where
        the gripper is; else the current posture with the torso raised."""
        if self._last_ready is not None:
            ready_base, ready_q = self._last_ready
            same_yaw = abs(math.remainder(ready_base.yaw_rad - base.yaw_rad, math.tau)) < 0.02
            if ready_base.distance_to(base) < 0.02 and same_yaw:
                return ready_q.copy()
        site = self._model.site(self._names.gripper_site).id
        position = self._data.site_xpos[site]
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, self._data.site_xmat[site])
        here = GripperTarget(tuple(float(v) for v in position), tuple(float(v) for v in quat),
                             ApproachMode.FRONT)
        seed = dict(zip(self.joints[:-1], current[:-1]))
        return self._ready_pose(here, base, seed)

    def _arm_is_out(self, current: np.ndarray) -> bool:
        stow = np.array([STOW_POSE[j] for j in self.joints[1:-1]])
        return bool(np.abs(current[1:-1] - stow).max() >= 0.3)

    def _ik_seed(self, current: np.ndarray) -> Mapping[str, float] | None:
        """The current posture when it is already out reaching; closed-form seeds otherwise."""
        if not self._arm_is_out(current):
            return None
        return dict(zip(self.joints[:-1], current[:-1]))

    def _vector(self, joints: Mapping[str, float], *, gripper: float) -> np.ndarray:
        return np.array([joints[j] for j in self.joints[:-1]] + [gripper])

    def _measured(self) -> np.ndarray:
        return np.clip(self._data.qpos[self._qpos_adr], self._ranges[:, 0], self._ranges[:, 1])

    # --- execution helpers ----------------------------------------------------------------
    def _arm_contact(self) -> str:
        data = self._data
        for i in range(data.ncon):
            a, b = data.contact.geom[i]
            if self._arm_geom_mask[a] != self._arm_geom_mask[b]:
                return f"{self._model.geom(int(a)).name} / {self._model.geom(int(b)).name}"
        return ""

    def _end_failed(self, goal: ArmGoal, failure: ArmFailure, message: str) -> None:
        logger.info("arm goal failed (%s): %s", failure.value, message)
        goal.fail_arm(failure, message)
        self._hold()

    def _hold(self) -> None:
        self._data.ctrl[self._act_ids] = self._data.qpos[self._qpos_adr]

"""Inverse kinematics for the torso lift and the six arm joints, solved with mink.

Usage::

    ik = ArmIK.for_session(session)
    target = pregrasp_target(object_xyz, (base.x_m, base.y_m), ApproachMode.FRONT)
    result = ik.solve(target, base)            # base: where the robot stands (or would stand)
    if result.success:
        result.joint_targets                   # {"torso_lift": m, "arm_joint_1": rad, ...}
    ik.reachable(base, object_xyz)             # ~0.1-1.5 ms: for valid-pose selection

The solve is differential IK iterated to convergence: each iteration mink builds a QP over the
joint displacement (a ``FrameTask`` on ``gripper_site``, a ``PostureTask`` pulling towards the
seed, a ``ConfigurationLimit``, a per-iteration step bound and a ``CollisionAvoidanceLimit``
between the arm and the furniture and walls near the base), daqp solves it, and the displacement
is integrated. Base, head and gripper are frozen exactly with a ``DofFreezingTask`` passed as an
equality constraint, so only the lift and the arm move. The base pose is a parameter, never read
from the live simulation.

The QP runs on a kinematic twin of the session's model: the same scene and robot, built by the
same code, without the free-joint objects (246 of the live model's 260 DoF, which would make
every QP ~30x larger). The twin is compared with the live model when it is built, so the two
cannot drift apart, and it has its own MjData: the live simulation is never touched.

The seed is the closed-form solution of the arm in its vertical plane (shoulder yaw, a two-link
elbow, wrist pitch), so the QP iterations only correct for the approach direction not passing
through the shoulder axis, the roll joints, joint limits and collisions. A few torso heights are
tried as seeds in turn.
"""

from __future__ import annotations

import enum
import logging
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import mink
import mujoco
import numpy as np

from executive.messages import Pose2D
from sim.robot_model import (
    FOREARM_M,
    LIFT_RANGE_M,
    SHOULDER_X_M,
    SHOULDER_Z_LOW_M,
    UPPER_ARM_M,
    RobotNames,
    add_robot,
)
from sim.scene_builder import build_scene_spec
from sim.world_file import World

logger = logging.getLogger(__name__)

WRIST_TO_SITE_M = 0.16  # wrist pitch axis (arm_joint_5) to gripper_site, along the gripper x axis
ARM_REACH_M = UPPER_ARM_M + FOREARM_M  # shoulder to wrist pitch axis, arm straight
DEFAULT_STANDOFF_M = 0.09
# The wrist hub (r 4.5 cm) sits on the gripper axis: a level gripper needs this much room below.
FRONT_AXIS_ABOVE_SURFACE_M = 0.07
# Geoms the collision limit keeps off the furniture: from the upper arm out to the fingertips.
ARM_COLLISION_GEOMS: tuple[str, ...] = (
    "robot/arm_link_2", "robot/arm_link_3", "robot/arm_link_4", "robot/arm_link_5",
    "robot/arm_link_6_hub", "robot/palm", "robot/finger_left", "robot/finger_right",
)
_ROBOT_CONAFFINITY_BIT = 2
_UP = np.array([0.0, 0.0, 1.0])
_CLEARANCE_SLACK_M = 0.003  # the limit approaches its margin asymptotically, from above


class ApproachMode(str, enum.Enum):
    """How the gripper comes at the object."""

    FRONT = "front"  # gripper horizontal, pointing from the base towards the object
    ABOVE = "above"  # gripper pointing down, fingers closing across the base->object direction


class IKFailure(str, enum.Enum):
    """Why no joint targets were found; data for recovery branches (move the base, other mode)."""

    NONE = "none"
    OUT_OF_REACH = "out_of_reach"
    JOINT_LIMITS = "joint_limits"
    COLLISION = "collision"
    NOT_CONVERGED = "not_converged"
    NO_SOLUTION = "no_solution"  # the QP was infeasible


@dataclass(frozen=True, slots=True)
class GripperTarget:
    """A world-frame pose for ``gripper_site``.

    The site's x axis is the approach direction (from the palm towards the fingertips), y the
    axis the fingers slide along, z completes the frame.
    """

    position_m: tuple[float, float, float]
    quat_wxyz: tuple[float, float, float, float]
    mode: ApproachMode
    object_m: tuple[float, float, float] | None = None  # what the pose is a pre-grasp for

    def rotation(self) -> np.ndarray:
        matrix = np.empty(9)
        mujoco.mju_quat2Mat(matrix, np.asarray(self.quat_wxyz, float))
        return matrix.reshape(3, 3)

    @property
    def approach(self) -> np.ndarray:
        """Unit vector the gripper points along (its x axis)."""
        return self.rotation()[:, 0]

    def moved(self, offset_m: Sequence[float]) -> GripperTarget:
        """The same orientation at a position shifted by ``offset_m`` (world frame)."""
        position = np.asarray(self.position_m, float) + np.asarray(offset_m, float)
        return GripperTarget(_triple(position), self.quat_wxyz, self.mode, self.object_m)


@dataclass(frozen=True, slots=True)
class IKResult:
    """The outcome of one solve; ``joint_targets`` holds the best configuration found either way."""

    success: bool
    joint_targets: dict[str, float]  # torso_lift in m, arm joints in rad
    position_error_m: float
    orientation_error_rad: float
    iterations: int
    failure: IKFailure = IKFailure.NONE
    reason: str = ""
    solve_time_s: float = 0.0


@dataclass(frozen=True, slots=True)
class IKSettings:
    """Gains, tolerances and limits of the solve (see ``ArmIK``)."""

    position_tolerance_m: float = 0.005
    orientation_tolerance_rad: float = 0.05
    converged_position_m: float = 0.0005
    converged_orientation_rad: float = 0.005
    max_iterations: int = 60
    position_cost: float = 1.0
    orientation_cost: float = 0.3  # 1 rad of orientation weighs like 0.3 m of position
    posture_cost: float = 0.01
    frame_lm_damping: float = 1.0
    damping: float = 1e-4
    max_step_rad: float = 0.25  # per iteration, keeps each linearisation honest
    max_step_m: float = 0.05
    collision_margin_m: float = 0.015
    collision_detection_m: float = 0.10
    collision_gain: float = 0.85
    joint_limit_margin: float = 0.01
    seed_shoulder_above_wrist_m: tuple[float, ...] = (0.15, 0.35, 0.0)
    # Tighter than the joint's own range: the arm never swings back through the mast and head
    # (robot geoms do not collide with each other, so nothing else would stop it).
    shoulder_yaw_limit_rad: float = 1.9
    solver: str = "daqp"
    stall_step: float = 1e-6


def _triple(v: Sequence[float] | np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _frame_quat(x_axis: np.ndarray, y_axis: np.ndarray) -> tuple[float, float, float, float]:
    matrix = np.column_stack([x_axis, y_axis, np.cross(x_axis, y_axis)])
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, matrix.ravel())
    return (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3]))


def approach_direction(object_xyz: Sequence[float], base_xy: Sequence[float]) -> np.ndarray:
    """Horizontal unit vector from the base centre towards the object."""
    delta = np.array([object_xyz[0] - base_xy[0], object_xyz[1] - base_xy[1], 0.0], float)
    norm = float(np.linalg.norm(delta))
    if not norm > 1e-6:
        raise ValueError(f"object {tuple(object_xyz)} is straight above the base centre "
                         f"{tuple(base_xy)}; the approach direction is undefined")
    return delta / norm


def gripper_target(
    position_xyz: Sequence[float], base_xy: Sequence[float], mode: ApproachMode | str,
    *, object_xyz: Sequence[float] | None = None,
) -> GripperTarget:
    """The gripper at ``position_xyz`` in ``mode``'s orientation, facing away from ``base_xy``."""
    mode = ApproachMode(mode)
    ahead = approach_direction(object_xyz if object_xyz is not None else position_xyz, base_xy)
    finger_axis = np.cross(_UP, ahead)
    x_axis = ahead if mode is ApproachMode.FRONT else -_UP
    return GripperTarget(_triple(position_xyz), _frame_quat(x_axis, finger_axis), mode,
                         None if object_xyz is None else _triple(object_xyz))


def pregrasp_target(
    object_xyz: Sequence[float],
    base_xy: Sequence[float],
    mode: ApproachMode | str = ApproachMode.FRONT,
    *,
    standoff_m: float = DEFAULT_STANDOFF_M,
    surface_z_m: float | None = None,
) -> GripperTarget:
    """The pre-grasp pose for an object: ``standoff_m`` back from it along the approach.

    FRONT: level with ``object_xyz``, back towards the base; ABOVE: straight above it. Given
    the height of the surface the object stands on, a FRONT pose is raised to keep the wrist
    (the widest part of the gripper, on its axis) ``FRONT_AXIS_ABOVE_SURFACE_M`` above it.
    """
    if not all(math.isfinite(float(v)) for v in (*object_xyz, *base_xy)):
        raise ValueError(f"object {tuple(object_xyz)} and base {tuple(base_xy)} must be finite")
    if not 0.0 <= standoff_m <= 0.3:
        raise ValueError(f"standoff_m must be within [0, 0.3] m, got {standoff_m}")
    mode = ApproachMode(mode)
    obj = np.asarray(object_xyz, float)
    ahead = approach_direction(obj, base_xy)
    back = -ahead if mode is ApproachMode.FRONT else _UP
    position = obj + standoff_m * back
    if mode is ApproachMode.FRONT and surface_z_m is not None:
        position[2] = max(position[2], surface_z_m + FRONT_AXIS_ABOVE_SURFACE_M)
    return gripper_target(position, base_xy, mode, object_xyz=obj)


def _kinematic_twin(world: World, names: RobotNames) -> mujoco.MjModel:
    spec = build_scene_spec(world)
    for obj in world.objects:
        spec.delete(spec.body(obj.id))
    add_robot(spec, world.robot_start, names)
    return spec.compile()


def _check_same_robot(reference: mujoco.MjModel, twin: mujoco.MjModel, names: RobotNames) -> None:
    """ValueError naming the first robot element whose kinematics differ between the models."""
    root = reference.body(names.root_body).id
    for body_id in np.flatnonzero(reference.body_rootid == root):
        name = reference.body(body_id).name
        twin_body = twin.body(name)
        for field_name in ("pos", "quat"):
            ref_value = getattr(reference.body(body_id), field_name)
            if not np.allclose(ref_value, getattr(twin_body, field_name), atol=1e-9):
                raise ValueError(f"the IK twin's body {name!r} {field_name} differs from the "
                                 f"session model's ({ref_value})")
    for joint_name in (*names.base_joints, names.torso_joint, *names.arm_joints):
        ref_joint, twin_joint = reference.joint(joint_name), twin.joint(joint_name)
        for field_name in ("axis", "pos", "range", "qpos0"):
            if not np.allclose(getattr(ref_joint, field_name), getattr(twin_joint, field_name)):
                raise ValueError(f"the IK twin's joint {joint_name!r} {field_name} differs from "
                                 f"the session model's")
    if not np.allclose(reference.site(names.gripper_site).pos, twin.site(names.gripper_site).pos):
        raise ValueError(f"the IK twin's {names.gripper_site!r} differs from the session model's")


@dataclass(slots=True)
class _SceneGeoms:
    """Static collision geoms of the twin and their xy footprints, for picking the nearby ones."""

    ids: np.ndarray
    centre_xy: np.ndarray
    rotation_xy: np.ndarray  # (n, 2, 2) geom frame -> world, in the plane
    half_xy: np.ndarray  # box half extents, or the bounding radius for other shapes
    is_box: np.ndarray
    limits: dict[tuple[int, ...], mink.CollisionAvoidanceLimit] = field(default_factory=dict)

    def near(self, point_xy: np.ndarray, radius_m: float) -> tuple[int, ...]:
        local = np.einsum("nji,nj->ni", self.rotation_xy, point_xy - self.centre_xy)
        box_gap = np.linalg.norm(np.maximum(np.abs(local) - self.half_xy, 0.0), axis=1)
        round_gap = np.linalg.norm(point_xy - self.centre_xy, axis=1) - self.half_xy[:, 0]
        gap = np.where(self.is_box, box_gap, round_gap)
        return tuple(int(i) for i in self.ids[gap < radius_m])


class ArmIK:
    """Joint targets for the lift and the arm that put ``gripper_site`` at a pose.

    Built from the world (``for_session`` also checks the twin against the live model). Not
    thread-safe: one solve at a time per instance.
    """

    def __init__(
        self,
        world: World,
        *,
        names: RobotNames = RobotNames(),
        reference_model: mujoco.MjModel | None = None,
        settings: IKSettings = IKSettings(),
    ) -> None:
        if settings.max_iterations < 1:
            raise ValueError(f"ArmIK: max_iterations must be >= 1, got {settings.max_iterations}")
        for key in ("position_tolerance_m", "orientation_tolerance_rad", "max_step_rad",
                    "max_step_m", "position_cost", "orientation_cost", "shoulder_yaw_limit_rad"):
            if not getattr(settings, key) > 0.0:
                raise ValueError(f"ArmIK: {key} must be > 0, got {getattr(settings, key)}")
        self.names = names
        self.settings = settings
        self.model = _kinematic_twin(world, names)
        if reference_model is not None:
            _check_same_robot(reference_model, self.model, names)
        model = self.model
        yaw_range = model.jnt_range[model.joint(names.arm_joints[0]).id]
        yaw_range[:] = np.clip(yaw_range, -settings.shoulder_yaw_limit_rad,
                               settings.shoulder_yaw_limit_rad)
        self.active_joints: tuple[str, ...] = (names.torso_joint, *names.arm_joints)
        self._active_qpos = np.array([model.joint(j).qposadr[0] for j in self.active_joints])
        self._active_dofs = np.array([model.joint(j).dofadr[0] for j in self.active_joints])
        self._active_range = np.array([model.joint(j).range for j in self.active_joints])
        self._base_qpos = np.array([model.joint(j).qposadr[0] for j in names.base_joints])
        self._site_id = model.site(names.gripper_site).id
        frozen = sorted(set(range(model.nv)) - set(self._active_dofs.tolist()))

        self._configuration = mink.Configuration(model)
        self._q0 = model.qpos0.copy()
        self._frame_task = mink.FrameTask(
            names.gripper_site, "site", position_cost=settings.position_cost,
            orientation_cost=settings.orientation_cost, lm_damping=settings.frame_lm_damping)
        posture_cost = np.zeros(model.nv)
        posture_cost[self._active_dofs] = settings.posture_cost
        self._posture_task = mink.PostureTask(model, cost=posture_cost)
        self._freeze = mink.DofFreezingTask(model, dof_indices=frozen)
        self._joint_limit = mink.ConfigurationLimit(model)
        self._step_limit = mink.VelocityLimit(model, {
            j: settings.max_step_m if j == names.torso_joint else settings.max_step_rad
            for j in self.active_joints})
        self._arm_geoms = tuple(model.geom(g).id for g in ARM_COLLISION_GEOMS)
        self._fromto = np.empty(6)
        self._scene = self._static_scene_geoms(names)

    @classmethod
    def for_session(cls, session, *, settings: IKSettings = IKSettings()) -> ArmIK:
        """An IK for ``session`` (a ``sim.session.MujocoSession``), checked against its model."""
        return cls(session.world, names=session.names, reference_model=session.model,
                   settings=settings)

    # --- the solve ------------------------------------------------------------------------
    def solve(
        self,
        target: GripperTarget,
        base_pose: Pose2D,
        *,
        seed: Mapping[str, float] | None = None,
        max_iterations: int | None = None,
    ) -> IKResult:
        """Joint targets putting ``gripper_site`` at ``target`` with the base at ``base_pose``.

        ``seed`` (joint name -> value) starts the solve and is the posture it regularises
        towards; by default closed-form seeds at a few torso heights are tried in turn.
        """
        started = time.perf_counter()
        iterations = max_iterations or self.settings.max_iterations
        position = np.asarray(target.position_m, float)
        rotation = target.rotation()
        out_of_reach = self._workspace_gate(position, rotation, base_pose)
        if out_of_reach:
            return IKResult(False, {}, math.inf, math.inf, 0, IKFailure.OUT_OF_REACH, out_of_reach,
                            time.perf_counter() - started)
        if seed is not None:
            unknown = set(seed) - set(self.active_joints)
            if unknown:
                raise ValueError(f"seed names unknown joints {sorted(unknown)}; "
                                 f"valid: {list(self.active_joints)}")
            seeds = [self._seed_from_mapping(seed)]
        else:
            seeds = self._closed_form_seeds(position, rotation, base_pose)
        best: IKResult | None = None
        used = 0
        for q_seed in seeds:
            result = self._solve_from(position, rotation, base_pose, q_seed, iterations)
            used += result.iterations
            if best is None or result.success or result.position_error_m < best.position_error_m:
                best = result
            if result.success:
                break
        assert best is not None
        if not best.success:
            logger.debug("IK failed (%s) for %s from %s: %s", best.failure.value,
                         target.position_m, base_pose, best.reason)
        return IKResult(best.success, best.joint_targets, best.position_error_m,
                        best.orientation_error_rad, used, best.failure, best.reason,
                        time.perf_counter() - started)

    def reachable(
        self,
        base_pose: Pose2D,
        object_xyz: Sequence[float],
        mode: ApproachMode | str = ApproachMode.FRONT,
        *,
        standoff_m: float = DEFAULT_STANDOFF_M,
        surface_z_m: float | None = None,
    ) -> bool:
        """Whether the arm reaches the object's pre-grasp pose from ``base_pose``, collision-free.

        The arguments after ``mode`` are ``pregrasp_target``'s. The object point itself must
        also lie in the arm's workspace (the grasp that follows).
        """
        target = pregrasp_target(object_xyz, (base_pose.x_m, base_pose.y_m), mode,
                                 standoff_m=standoff_m, surface_z_m=surface_z_m)
        grasp = gripper_target(object_xyz, (base_pose.x_m, base_pose.y_m), mode)
        if self._workspace_gate(np.asarray(grasp.position_m), grasp.rotation(), base_pose):
            return False
        return self.solve(target, base_pose).success

    def gripper_pose(
        self, base_pose: Pose2D, joints: Mapping[str, float]
    ) -> tuple[np.ndarray, np.ndarray]:
        """Forward kinematics: the site's world position and rotation matrix for ``joints``."""
        configuration = self._configuration
        configuration.update(self._q_at(base_pose, self._seed_from_mapping(joints)))
        return (configuration.data.site_xpos[self._site_id].copy(),
                configuration.data.site_xmat[self._site_id].reshape(3, 3).copy())

    def _solve_from(
        self, position: np.ndarray, rotation: np.ndarray, base_pose: Pose2D, q_seed: np.ndarray,
        max_iterations: int,
    ) -> IKResult:
        settings = self.settings
        configuration = self._configuration
        configuration.update(self._q_at(base_pose, q_seed))
        self._posture_task.set_target(configuration.q)
        self._frame_task.set_target(mink.SE3.from_rotation_and_translation(
            mink.SO3.from_matrix(rotation), position))
        collision = self._collision_limit(base_pose)
        limits = [self._joint_limit, self._step_limit, *([collision] if collision else [])]
        tasks = [self._frame_task, self._posture_task]
        failure, reason = IKFailure.NONE, ""
        iteration = 0
        stalled = 0
        position_error, orientation_error = self._errors(position, rotation)
        while iteration < max_iterations:
            if (position_error <= settings.converged_position_m
                    and orientation_error <= settings.converged_orientation_rad):
                break
            iteration += 1
            try:
                # dt = 1: the QP variable is the displacement of one iteration, so the
                # collision limit's bound (gain * distance / dt) is a distance, like the others.
                velocity = mink.solve_ik(configuration, tasks, 1.0, settings.solver,
                                         damping=settings.damping, limits=limits,
                                         constraints=[self._freeze])
            except mink.NoSolutionFound:
                failure, reason = IKFailure.NO_SOLUTION, "the IK QP has no feasible step"
                break
            configuration.integrate_inplace(velocity, 1.0)
            position_error, orientation_error = self._errors(position, rotation)
            stalled = stalled + 1 if float(np.abs(velocity).max()) < settings.stall_step else 0
            if stalled >= 3:
                break
        # The QP meets the joint limits only to its tolerance; hand out targets strictly inside.
        q = configuration.q
        inside = np.clip(q[self._active_qpos], self._active_range[:, 0], self._active_range[:, 1])
        if not np.array_equal(inside, q[self._active_qpos]):
            q[self._active_qpos] = inside
            configuration.update(q)
            position_error, orientation_error = self._errors(position, rotation)
        joints = {name: float(value) for name, value in zip(self.active_joints, inside)}
        # The limit only shapes steps: a seed that starts too close is caught here.
        clearance, pair = self._clearance(collision)
        success = (failure is IKFailure.NONE
                   and position_error <= settings.position_tolerance_m
                   and orientation_error <= settings.orientation_tolerance_rad
                   and clearance >= settings.collision_margin_m - _CLEARANCE_SLACK_M)
        if not success and failure is IKFailure.NONE:
            failure, reason = self._diagnose(clearance, pair, position_error, orientation_error)
        return IKResult(success, joints, position_error, orientation_error, iteration, failure,
                        reason)

    def _clearance(
        self, collision: mink.CollisionAvoidanceLimit | None
    ) -> tuple[float, tuple[int, int]]:
        """The smallest arm-to-scene distance (up to the detection distance) and its geom pair."""
        if collision is None:
            return math.inf, (-1, -1)
        model, data = self.model, self._configuration.data
        detection = self.settings.collision_detection_m
        fromto = self._fromto
        closest, closest_pair = math.inf, (-1, -1)
        for geom_a, geom_b in collision.geom_id_pairs:
            if (np.linalg.norm(data.geom_xpos[geom_a] - data.geom_xpos[geom_b])
                    > model.geom_rbound[geom_a] + model.geom_rbound[geom_b] + detection):
                continue
            distance = mujoco.mj_geomDistance(model, data, geom_a, geom_b, detection, fromto)
            if distance < closest:
                closest, closest_pair = distance, (geom_a, geom_b)
        return closest, closest_pair

    def _errors(self, position: np.ndarray, rotation: np.ndarray) -> tuple[float, float]:
        data = self._configuration.data
        position_error = float(np.linalg.norm(data.site_xpos[self._site_id] - position))
        relative = data.site_xmat[self._site_id].reshape(3, 3).T @ rotation
        cos_angle = float(np.clip((np.trace(relative) - 1.0) / 2.0, -1.0, 1.0))
        return position_error, math.acos(cos_angle)

    def _diagnose(
        self, clearance: float, pair: tuple[int, int], position_error: float,
        orientation_error: float,
    ) -> tuple[IKFailure, str]:
        """Why the solve stopped short: a collision, a joint limit, or the arm's length."""
        settings = self.settings
        model, data = self.model, self._configuration.data
        miss = f"{position_error * 100:.1f} cm and {math.degrees(orientation_error):.0f} deg short"
        if clearance <= settings.collision_margin_m + _CLEARANCE_SLACK_M:
            a, b = (model.geom(g).name for g in pair)
            return IKFailure.COLLISION, f"{miss}: {a} would be {clearance * 100:.1f} cm from {b}"
        q = data.qpos[self._active_qpos]
        low_gap = q - self._active_range[:, 0]
        high_gap = self._active_range[:, 1] - q
        for name, low, high, value in zip(self.active_joints, low_gap, high_gap, q):
            if min(low, high) <= settings.joint_limit_margin:
                side = "lower" if low <= high else "upper"
                return IKFailure.JOINT_LIMITS, f"{miss}: {name} at its {side} limit ({value:.2f})"
        wrist = (data.site_xpos[self._site_id]
                 - WRIST_TO_SITE_M * data.site_xmat[self._site_id].reshape(3, 3)[:, 0])
        shoulder = data.xpos[model.body("robot/arm_link_2").id]
        if float(np.linalg.norm(wrist - shoulder)) >= ARM_REACH_M - 0.01:
            return IKFailure.OUT_OF_REACH, f"{miss}: the arm is fully stretched"
        return IKFailure.NOT_CONVERGED, f"{miss} after the iteration limit"

    # --- geometry helpers -----------------------------------------------------------------
    def _workspace_gate(
        self, position: np.ndarray, rotation: np.ndarray, base_pose: Pose2D
    ) -> str:
        """A reason if the wrist point is beyond the arm's length at every torso height, else ''."""
        wrist = self._to_base(position - WRIST_TO_SITE_M * rotation[:, 0], base_pose)
        horizontal = math.hypot(wrist[0] - SHOULDER_X_M, wrist[1])
        low, high = SHOULDER_Z_LOW_M + LIFT_RANGE_M[0], SHOULDER_Z_LOW_M + LIFT_RANGE_M[1]
        vertical = max(low - wrist[2], 0.0, wrist[2] - high)
        distance = math.hypot(horizontal, vertical)
        if distance > ARM_REACH_M:
            return (f"the wrist would be {distance:.2f} m from the shoulder at its nearest "
                    f"torso height; the arm reaches {ARM_REACH_M:.2f} m")
        return ""

    @staticmethod
    def _to_base(point: np.ndarray, base_pose: Pose2D) -> np.ndarray:
        c, s = math.cos(base_pose.yaw_rad), math.sin(base_pose.yaw_rad)
        dx, dy = point[0] - base_pose.x_m, point[1] - base_pose.y_m
        return np.array([c * dx + s * dy, -s * dx + c * dy, point[2]])

    def _q_at(self, base_pose: Pose2D, active: np.ndarray) -> np.ndarray:
        q = self._q0.copy()
        q[self._base_qpos] = (base_pose.x_m, base_pose.y_m, base_pose.yaw_rad)
        q[self._active_qpos] = active
        return q

    def _seed_from_mapping(self, joints: Mapping[str, float]) -> np.ndarray:
        values = np.array([joints.get(name, 0.0) for name in self.active_joints], float)
        return np.clip(values, self._active_range[:, 0], self._active_range[:, 1])

    def _closed_form_seeds(
        self, position: np.ndarray, rotation: np.ndarray, base_pose: Pose2D
    ) -> list[np.ndarray]:
        """The arm solved in its vertical plane, elbow up, for each nominal shoulder height."""
        c, s = math.cos(base_pose.yaw_rad), math.sin(base_pose.yaw_rad)
        to_base = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
        axes = to_base @ rotation
        gripper_x, finger_axis = axes[:, 0], axes[:, 1]
        wrist = self._to_base(position - WRIST_TO_SITE_M * rotation[:, 0], base_pose)
        yaw = math.atan2(wrist[1], wrist[0] - SHOULDER_X_M)
        horizontal = math.hypot(wrist[0] - SHOULDER_X_M, wrist[1])
        forward = np.array([math.cos(yaw), math.sin(yaw), 0.0])
        gripper_pitch = math.atan2(-gripper_x[2], float(gripper_x @ forward))
        # Roll about the gripper axis from the in-plane finger axis to the wanted one.
        plane_fingers = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
        roll = math.atan2(float(np.cross(plane_fingers, finger_axis) @ gripper_x),
                          float(plane_fingers @ finger_axis))
        seeds: list[np.ndarray] = []
        for above in self.settings.seed_shoulder_above_wrist_m:
            lift = float(np.clip(wrist[2] + above - SHOULDER_Z_LOW_M, *LIFT_RANGE_M))
            rise = wrist[2] - (SHOULDER_Z_LOW_M + lift)
            reach = min(math.hypot(horizontal, rise), ARM_REACH_M - 1e-6)
            cos_elbow = ((reach ** 2 - UPPER_ARM_M ** 2 - FOREARM_M ** 2)
                         / (2 * UPPER_ARM_M * FOREARM_M))
            elbow = math.acos(float(np.clip(cos_elbow, -1.0, 1.0)))
            line_pitch = math.atan2(-rise, horizontal)  # positive pitch points down
            shoulder = line_pitch - math.atan2(FOREARM_M * math.sin(elbow),
                                               UPPER_ARM_M + FOREARM_M * math.cos(elbow))
            wrist_pitch = gripper_pitch - shoulder - elbow
            seed = np.clip([lift, yaw, shoulder, elbow, 0.0, wrist_pitch, roll],
                           self._active_range[:, 0], self._active_range[:, 1])
            if not any(np.allclose(seed, other, atol=1e-3) for other in seeds):
                seeds.append(seed)
        return seeds

    def _static_scene_geoms(self, names: RobotNames) -> _SceneGeoms:
        model = self.model
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        robot_root = model.body(names.root_body).id
        ids = [g for g in range(model.ngeom)
               if model.geom_conaffinity[g] & _ROBOT_CONAFFINITY_BIT
               and model.body_rootid[model.geom_bodyid[g]] != robot_root
               and model.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE]
        ids_array = np.array(ids, int)
        xmat = data.geom_xmat[ids_array].reshape(-1, 3, 3)
        is_box = model.geom_type[ids_array] == mujoco.mjtGeom.mjGEOM_BOX
        half = np.where(is_box[:, None], model.geom_size[ids_array, :2],
                        model.geom_rbound[ids_array][:, None])
        return _SceneGeoms(ids_array, data.geom_xpos[ids_array, :2].copy(),
                           xmat[:, :2, :2].copy(), half, is_box)

    def _collision_limit(self, base_pose: Pose2D) -> mink.CollisionAvoidanceLimit | None:
        """The collision limit over the scene geoms the arm could touch from ``base_pose``."""
        reach = SHOULDER_X_M + ARM_REACH_M + WRIST_TO_SITE_M + 0.1
        nearby = self._scene.near(np.array([base_pose.x_m, base_pose.y_m]), reach)
        if not nearby:
            return None
        limit = self._scene.limits.get(nearby)
        if limit is None:
            if len(self._scene.limits) > 64:
                self._scene.limits.clear()
            limit = mink.CollisionAvoidanceLimit(
                self.model, [(list(self._arm_geoms), list(nearby))],
                gain=self.settings.collision_gain,
                minimum_distance_from_collisions=self.settings.collision_margin_m,
                collision_detection_distance=self.settings.collision_detection_m)
            self._scene.limits[nearby] = limit
        return limit

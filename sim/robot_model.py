"""The mobile manipulator, built from MuJoCo primitives into an existing ``mujoco.MjSpec``.

Usage::

    names = add_robot(spec, Pose2D(6.0, 1.0, 1.57))
    ...  # the rest of the scene, free-joint objects included
    add_robot_keyframes(spec)
    model = spec.compile()
    mujoco.mj_resetDataKeyframe(model, data, model.key("stow").id)

Geometry (base frame: x forward, z up, origin on the floor under the base centre):

- holonomic base: slide joints ``base_x``/``base_y`` along world x/y and hinge ``base_yaw``,
  driven only by force-limited velocity actuators. Each joint's ``ref`` is the start pose and
  the body sits at the start pose, so ``data.qpos`` of the three joints *is* the world pose
  (x_m, y_m, yaw_rad), in any configuration. No z joint: the base floats 5 mm above the floor.
- footprint: base cylinder of radius 0.25 m; mast, head and stowed arm stay inside 0.275 m.
- torso lift 0-0.4 m puts the shoulder at 0.52-0.92 m; arm links 0.40 + 0.35 + 0.16 m to the
  grasp point (``gripper_site``), the shoulder 0.05 m ahead of the base centre.
- head camera ``head_rgbd`` 1.35 m above the floor, fovy 58 deg, looking along base +x at
  pan = tilt = 0; positive tilt looks down.

All robot geoms: contype 2, conaffinity 0, group 2: they collide with whatever has bit 2 in its
conaffinity (walls, furniture, objects; not the floor, which the base floats above) and never
with themselves; decorations have contype = conaffinity = 0.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import mujoco
import numpy as np

from executive.messages import Pose2D

ROBOT_GROUP = 2
FOOTPRINT_RADIUS_M = 0.275
BASE_RADIUS_M = 0.25
BASE_CLEARANCE_M = 0.005
BASE_HEIGHT_M = 0.30
MAST_X_M = -0.16
MAST_TOP_M = 1.25
SHOULDER_X_M = 0.05
SHOULDER_Z_LOW_M = 0.52
LIFT_RANGE_M = (0.0, 0.40)
UPPER_ARM_M = 0.40
FOREARM_M = 0.35
WRIST_TO_GRASP_M = 0.16
CAMERA_HEIGHT_M = 1.35
CAMERA_FOVY_DEG = 58.0

BASE_LINEAR_KV = 2000.0  # N per (m/s): a 25 ms velocity time constant for ~55 kg
BASE_LINEAR_FORCE_N = 300.0  # enough for 0.8 m/s^2 with margin; a wall holds it
BASE_YAW_KV = 150.0
BASE_YAW_TORQUE_NM = 60.0

_ROBOT_RGBA = (0.85, 0.85, 0.88, 1.0)
_ACCENT_RGBA = (0.20, 0.45, 0.80, 1.0)
_DARK_RGBA = (0.15, 0.15, 0.17, 1.0)


@dataclass(frozen=True, slots=True)
class RobotNames:
    """Names of the robot's elements in the compiled model."""

    root_body: str = "robot"
    base_body: str = "robot/base_link"
    base_joints: tuple[str, str, str] = ("base_x", "base_y", "base_yaw")
    base_actuators: tuple[str, str, str] = ("base_x_vel", "base_y_vel", "base_yaw_vel")
    torso_joint: str = "torso_lift"
    torso_actuator: str = "torso_lift"
    arm_joints: tuple[str, ...] = tuple(f"arm_joint_{i}" for i in range(1, 7))
    arm_actuators: tuple[str, ...] = tuple(f"arm_joint_{i}" for i in range(1, 7))
    gripper_joints: tuple[str, str] = ("gripper_left", "gripper_right")
    gripper_actuator: str = "gripper"
    head_joints: tuple[str, str] = ("head_pan", "head_tilt")
    head_actuators: tuple[str, str] = ("head_pan", "head_tilt")
    camera: str = "head_rgbd"
    gripper_site: str = "gripper_site"
    geom_prefix: str = "robot/"

    @property
    def position_joints(self) -> tuple[str, ...]:
        """Joints held by position actuators (the actuator has the joint's name)."""
        return (self.torso_joint, *self.arm_joints, self.gripper_joints[0], *self.head_joints)


# Joint targets. Stow folds the arm up beside the mast, inside the footprint; home is a
# ready pose with the gripper forward at table height (outside the footprint).
STOW_POSE: Mapping[str, float] = {
    "torso_lift": 0.0,
    "arm_joint_1": 0.0,
    "arm_joint_2": -math.pi / 2,
    "arm_joint_3": math.radians(160.0),
    "arm_joint_4": 0.0,
    "arm_joint_5": math.radians(90.0),
    "arm_joint_6": 0.0,
    "gripper_left": 0.0,
    "gripper_right": 0.0,
    "head_pan": 0.0,
    "head_tilt": 0.0,
}
HOME_POSE: Mapping[str, float] = {
    "torso_lift": 0.20,
    "arm_joint_1": 0.0,
    "arm_joint_2": -0.6,
    "arm_joint_3": 1.6,
    "arm_joint_4": 0.0,
    "arm_joint_5": -1.0,
    "arm_joint_6": 0.0,
    "gripper_left": 0.04,
    "gripper_right": 0.04,
    "head_pan": 0.0,
    "head_tilt": 0.6,
}

GRIPPER_OPEN_M = 0.045

# (joint, axis, range in rad, kp, armature)
_ARM_JOINTS: tuple[tuple[str, tuple[float, float, float], tuple[float, float], float], ...] = (
    ("arm_joint_1", (0, 0, 1), (-2.9, 2.9), 300.0),
    ("arm_joint_2", (0, 1, 0), (-2.0, 2.0), 400.0),
    ("arm_joint_3", (0, 1, 0), (-3.0, 3.0), 300.0),
    ("arm_joint_4", (1, 0, 0), (-2.9, 2.9), 60.0),
    ("arm_joint_5", (0, 1, 0), (-2.1, 2.1), 60.0),
    ("arm_joint_6", (1, 0, 0), (-2.9, 2.9), 30.0),
)


def _angle(spec: mujoco.MjSpec, rad: float) -> float:
    """Angle in the spec's compiler units (MJCF defaults to degrees)."""
    return math.degrees(rad) if spec.compiler.degree else rad


def _yaw_quat(yaw_rad: float) -> list[float]:
    return [math.cos(yaw_rad / 2.0), 0.0, 0.0, math.sin(yaw_rad / 2.0)]


def _add_geom(
    body: mujoco.MjsBody,
    name: str,
    gtype: mujoco.mjtGeom,
    size: tuple[float, ...],
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0),
    *,
    mass: float | None = None,
    rgba: tuple[float, float, float, float] = _ROBOT_RGBA,
    collide: bool = True,
    quat: tuple[float, float, float, float] | None = None,
    fromto: tuple[float, ...] | None = None,
) -> mujoco.MjsGeom:
    geom = body.add_geom()
    geom.name = f"robot/{name}"
    geom.type = gtype
    full_size = list(size) + [0.0] * (3 - len(size))
    geom.size = full_size
    if fromto is not None:
        geom.fromto = list(fromto)
    else:
        geom.pos = list(pos)
    if quat is not None:
        geom.quat = list(quat)
    geom.rgba = list(rgba)
    geom.group = ROBOT_GROUP
    if collide:
        geom.contype, geom.conaffinity = 2, 0
    else:
        geom.contype, geom.conaffinity = 0, 0
        geom.mass = 0.0
        geom.density = 0.0
    if mass is not None:
        geom.mass = mass
    return geom


def _add_hinge(
    spec: mujoco.MjSpec,
    body: mujoco.MjsBody,
    name: str,
    axis: tuple[float, float, float],
    range_rad: tuple[float, float],
    *,
    damping: float = 2.0,
    armature: float = 0.05,
) -> mujoco.MjsJoint:
    joint = body.add_joint()
    joint.name = name
    joint.type = mujoco.mjtJoint.mjJNT_HINGE
    joint.axis = list(axis)
    joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
    joint.range = [_angle(spec, range_rad[0]), _angle(spec, range_rad[1])]
    joint.damping = [damping, 0.0, 0.0]
    joint.armature = armature
    return joint


def _add_position_actuator(
    spec: mujoco.MjSpec, joint: mujoco.MjsJoint, kp: float, ctrlrange: tuple[float, float],
    force_limit: float,
) -> mujoco.MjsActuator:
    act = spec.add_actuator()
    act.name = joint.name
    act.target = joint.name
    act.trntype = mujoco.mjtTrn.mjTRN_JOINT
    act.set_to_position(kp=kp, dampratio=1.0)
    act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.ctrlrange = list(ctrlrange)
    act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.forcerange = [-force_limit, force_limit]
    act.group = ROBOT_GROUP
    return act


def _add_velocity_actuator(
    spec: mujoco.MjSpec, name: str, joint: str, kv: float, ctrl_limit: float, force_limit: float
) -> mujoco.MjsActuator:
    act = spec.add_actuator()
    act.name = name
    act.target = joint
    act.trntype = mujoco.mjtTrn.mjTRN_JOINT
    act.set_to_velocity(kv=kv)
    act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.ctrlrange = [-ctrl_limit, ctrl_limit]
    act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    act.forcerange = [-force_limit, force_limit]
    act.group = ROBOT_GROUP
    return act


def add_robot(spec: mujoco.MjSpec, start: Pose2D, names: RobotNames = RobotNames()) -> RobotNames:
    """Add the robot to ``spec`` standing at ``start``; returns the names of its elements."""
    if any(b.name == names.root_body for b in spec.bodies):
        raise ValueError(f"spec already has a body named {names.root_body!r}; add one robot only")

    # Slides on the root (world axes), the hinge on a child rotated by the start yaw: with
    # each joint's ref at the start pose, qpos of base_x/base_y/base_yaw reads the world pose.
    root = spec.worldbody.add_body()
    root.name = names.root_body
    # The scene sleeps settled objects; the robot must never sleep, or ctrl would not move it.
    root.sleep = mujoco.mjtSleepPolicy.mjSLEEP_NEVER
    root.pos = [start.x_m, start.y_m, 0.0]
    for joint_name, axis, ref in (
        (names.base_joints[0], (1, 0, 0), start.x_m),
        (names.base_joints[1], (0, 1, 0), start.y_m),
    ):
        joint = root.add_joint()
        joint.name = joint_name
        joint.type = mujoco.mjtJoint.mjJNT_SLIDE
        joint.axis = list(axis)
        joint.ref = ref
        joint.armature = 1.0
    # The slides carry the whole robot; a tiny mass keeps the root body valid.
    root.mass = 0.1
    root.inertia = [1e-3, 1e-3, 1e-3]
    root.explicitinertial = True

    base = root.add_body()
    base.name = names.base_body
    base.quat = _yaw_quat(start.yaw_rad)
    yaw = base.add_joint()
    yaw.name = names.base_joints[2]
    yaw.type = mujoco.mjtJoint.mjJNT_HINGE
    yaw.axis = [0, 0, 1]
    yaw.ref = _angle(spec, start.yaw_rad)
    yaw.armature = 0.5

    base_mid_z = BASE_CLEARANCE_M + BASE_HEIGHT_M / 2.0
    base_top_z = BASE_CLEARANCE_M + BASE_HEIGHT_M
    _add_geom(base, "base", mujoco.mjtGeom.mjGEOM_CYLINDER,
              (BASE_RADIUS_M, BASE_HEIGHT_M / 2.0), (0, 0, base_mid_z), mass=40.0)
    _add_geom(base, "bumper", mujoco.mjtGeom.mjGEOM_CYLINDER, (BASE_RADIUS_M + 0.005, 0.02),
              (0, 0, BASE_CLEARANCE_M + 0.06), rgba=_DARK_RGBA, collide=False)
    _add_geom(base, "front_marker", mujoco.mjtGeom.mjGEOM_BOX, (0.03, 0.08, 0.003),
              (BASE_RADIUS_M - 0.05, 0, base_top_z + 0.003), rgba=_ACCENT_RGBA, collide=False)
    mast_half_h = (MAST_TOP_M - base_top_z) / 2.0
    _add_geom(base, "mast", mujoco.mjtGeom.mjGEOM_BOX, (0.05, 0.06, mast_half_h),
              (MAST_X_M, 0, base_top_z + mast_half_h), mass=5.0)

    # Torso lift: a carriage on the front of the mast, holding the shoulder.
    carriage = base.add_body()
    carriage.name = "robot/torso"
    carriage.pos = [0.0, 0.0, SHOULDER_Z_LOW_M]
    carriage.gravcomp = 1.0
    lift = carriage.add_joint()
    lift.name = names.torso_joint
    lift.type = mujoco.mjtJoint.mjJNT_SLIDE
    lift.axis = [0, 0, 1]
    lift.limited = mujoco.mjtLimited.mjLIMITED_TRUE
    lift.range = list(LIFT_RANGE_M)
    lift.damping = [50.0, 0.0, 0.0]
    lift.armature = 1.0
    _add_geom(carriage, "carriage", mujoco.mjtGeom.mjGEOM_BOX, (0.105, 0.05, 0.05),
              (MAST_X_M + 0.05 + 0.105 - 0.05, 0, 0), mass=2.0, rgba=_DARK_RGBA)
    lift_act = _add_position_actuator(spec, lift, kp=4000.0, ctrlrange=LIFT_RANGE_M,
                                      force_limit=400.0)
    lift_act.name = names.torso_actuator

    # Six-DOF arm: yaw, pitch, elbow pitch, roll, wrist pitch, roll; links along +x at zero.
    parent = carriage
    link_specs = (
        ((SHOULDER_X_M, 0, 0), None, 1.5),
        ((0, 0, 0), (0, 0, 0, UPPER_ARM_M, 0, 0), 2.0),
        ((UPPER_ARM_M, 0, 0), (0, 0, 0, FOREARM_M * 0.5, 0, 0), 1.2),
        ((FOREARM_M * 0.5, 0, 0), (0, 0, 0, FOREARM_M * 0.5, 0, 0), 0.8),
        ((FOREARM_M * 0.5, 0, 0), (0, 0, 0, 0.04, 0, 0), 0.4),
        ((0.04, 0, 0), None, 0.3),
    )
    for (joint_name, axis, range_rad, kp), (pos, fromto, mass) in zip(_ARM_JOINTS, link_specs):
        link = parent.add_body()
        link.name = f"robot/{joint_name.replace('arm_joint', 'arm_link')}"
        link.pos = list(pos)
        link.gravcomp = 1.0
        joint = _add_hinge(spec, link, joint_name, axis, range_rad)
        _add_position_actuator(spec, joint, kp=kp, ctrlrange=range_rad, force_limit=kp * 0.5)
        if fromto is None:
            _add_geom(link, f"{link.name.removeprefix('robot/')}_hub", mujoco.mjtGeom.mjGEOM_SPHERE,
                      (0.045,), mass=mass, rgba=_ACCENT_RGBA)
        else:
            _add_geom(link, link.name.removeprefix("robot/"), mujoco.mjtGeom.mjGEOM_CAPSULE,
                      (0.035,), fromto=fromto, mass=mass)
        parent = link

    # Gripper: palm and two fingers sliding symmetrically along the palm's y.
    palm_len = 0.04
    _add_geom(parent, "palm", mujoco.mjtGeom.mjGEOM_BOX, (palm_len / 2, 0.06, 0.025),
              (palm_len / 2, 0, 0), mass=0.3, rgba=_DARK_RGBA)
    finger_len = WRIST_TO_GRASP_M - 0.04 - palm_len + 0.03
    finger_x = palm_len + finger_len / 2
    finger_joints = []
    for side, sign in (("left", 1.0), ("right", -1.0)):
        finger = parent.add_body()
        finger.name = f"robot/finger_{side}"
        finger.pos = [finger_x, sign * 0.01, 0.0]
        finger.gravcomp = 1.0
        joint = finger.add_joint()
        joint.name = names.gripper_joints[0] if side == "left" else names.gripper_joints[1]
        joint.type = mujoco.mjtJoint.mjJNT_SLIDE
        joint.axis = [0, sign, 0]
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        joint.range = [0.0, GRIPPER_OPEN_M]
        joint.damping = [5.0, 0.0, 0.0]
        joint.armature = 0.01
        _add_geom(finger, f"finger_{side}", mujoco.mjtGeom.mjGEOM_BOX,
                  (finger_len / 2, 0.008, 0.02), (0, sign * 0.008, 0), mass=0.05,
                  rgba=_DARK_RGBA)
        finger_joints.append(joint)
    couple = spec.add_equality()
    couple.name = "robot/gripper_coupling"
    couple.type = mujoco.mjtEq.mjEQ_JOINT
    couple.name1 = names.gripper_joints[1]
    couple.name2 = names.gripper_joints[0]
    couple.data[0:5] = [0.0, 1.0, 0.0, 0.0, 0.0]
    grip_act = _add_position_actuator(spec, finger_joints[0], kp=200.0,
                                      ctrlrange=(0.0, GRIPPER_OPEN_M), force_limit=40.0)
    grip_act.name = names.gripper_actuator
    site = parent.add_site()
    site.name = names.gripper_site
    site.pos = [WRIST_TO_GRASP_M - 0.04, 0.0, 0.0]
    site.size = [0.01, 0.01, 0.01]
    site.rgba = [1.0, 0.2, 0.2, 0.6]
    site.group = ROBOT_GROUP

    # Pan-tilt head on the mast top.
    pan_body = base.add_body()
    pan_body.name = "robot/head_pan"
    pan_body.pos = [MAST_X_M, 0.0, MAST_TOP_M]
    pan_body.gravcomp = 1.0
    pan = _add_hinge(spec, pan_body, names.head_joints[0], (0, 0, 1), (-2.8, 2.8), damping=1.0)
    _add_geom(pan_body, "head_neck", mujoco.mjtGeom.mjGEOM_CYLINDER, (0.035, 0.03),
              (0, 0, 0.03), mass=0.4, rgba=_DARK_RGBA)
    tilt_body = pan_body.add_body()
    tilt_body.name = "robot/head_tilt"
    tilt_body.pos = [0.0, 0.0, CAMERA_HEIGHT_M - MAST_TOP_M]
    tilt_body.gravcomp = 1.0
    tilt = _add_hinge(spec, tilt_body, names.head_joints[1], (0, 1, 0), (-0.6, 1.3), damping=1.0)
    _add_geom(tilt_body, "head", mujoco.mjtGeom.mjGEOM_BOX, (0.04, 0.1, 0.035), (0, 0, 0),
              mass=0.6, rgba=_ACCENT_RGBA)
    camera = tilt_body.add_camera()
    camera.name = names.camera
    camera.pos = [0.045, 0.0, 0.0]
    # MuJoCo cameras look along their -z with +y up: x_cam = -y, y_cam = +z, z_cam = -x.
    camera_quat = np.zeros(4)
    mujoco.mju_mat2Quat(camera_quat, np.array([[0, 0, -1], [-1, 0, 0], [0, 1, 0]], float).ravel())
    camera.quat = camera_quat.tolist()
    camera.fovy = CAMERA_FOVY_DEG
    _add_position_actuator(spec, pan, kp=40.0, ctrlrange=(-2.8, 2.8), force_limit=20.0)
    _add_position_actuator(spec, tilt, kp=40.0, ctrlrange=(-0.6, 1.3), force_limit=20.0)

    _add_velocity_actuator(spec, names.base_actuators[0], names.base_joints[0],
                           BASE_LINEAR_KV, 1.0, BASE_LINEAR_FORCE_N)
    _add_velocity_actuator(spec, names.base_actuators[1], names.base_joints[1],
                           BASE_LINEAR_KV, 1.0, BASE_LINEAR_FORCE_N)
    _add_velocity_actuator(spec, names.base_actuators[2], names.base_joints[2],
                           BASE_YAW_KV, 2.0, BASE_YAW_TORQUE_NM)
    return names


def pose_ctrl(model: mujoco.MjModel, names: RobotNames, pose: Mapping[str, float]) -> np.ndarray:
    """A full ``ctrl`` vector holding ``pose`` (base velocities zero, other actuators zero)."""
    ctrl = np.zeros(model.nu)
    for joint_name in names.position_joints:
        actuator = names.gripper_actuator if joint_name == names.gripper_joints[0] else joint_name
        ctrl[model.actuator(actuator).id] = pose[joint_name]
    return ctrl


def stow_ctrl(model: mujoco.MjModel, names: RobotNames = RobotNames()) -> np.ndarray:
    """A full ``ctrl`` vector that holds the stow pose with the base at rest."""
    return pose_ctrl(model, names, STOW_POSE)


def apply_pose_ctrl(
    model: mujoco.MjModel, data: mujoco.MjData, names: RobotNames, pose: Mapping[str, float]
) -> None:
    """Set the position actuators' targets to ``pose``; leaves the base and scene untouched."""
    for joint_name in names.position_joints:
        actuator = names.gripper_actuator if joint_name == names.gripper_joints[0] else joint_name
        data.actuator(actuator).ctrl[0] = pose[joint_name]


def base_pose(model: mujoco.MjModel, data: mujoco.MjData, names: RobotNames = RobotNames()) -> Pose2D:
    """The base's world pose; the yaw is wrapped to (-pi, pi]."""
    x = float(data.joint(names.base_joints[0]).qpos[0])
    y = float(data.joint(names.base_joints[1]).qpos[0])
    yaw = float(data.joint(names.base_joints[2]).qpos[0])
    return Pose2D(x, y, math.atan2(math.sin(yaw), math.cos(yaw)))


def add_robot_keyframes(spec: mujoco.MjSpec, names: RobotNames = RobotNames()) -> None:
    """Add keyframes ``stow`` and ``home`` over the whole scene; call once the scene is built.

    Compiles the spec once to learn qpos0 (free-joint objects keep their initial poses).
    """
    existing = {key.name for key in spec.keys}
    clash = existing & {"stow", "home"}
    if clash:
        raise ValueError(f"spec already has keyframes {sorted(clash)}; add_robot_keyframes twice?")
    model = spec.compile()
    for key_name, pose in (("stow", STOW_POSE), ("home", HOME_POSE)):
        qpos = model.qpos0.copy()
        for joint_name, value in pose.items():
            qpos[model.joint(joint_name).qposadr[0]] = value
        key = spec.add_key()
        key.name = key_name
        key.qpos = qpos.tolist()
        key.qvel = [0.0] * model.nv
        key.ctrl = pose_ctrl(model, names, pose).tolist()
        if model.na:
            key.act = [0.0] * model.na


def geom_xy_reach_m(model: mujoco.MjModel, data: mujoco.MjData, geom_id: int, centre_xy: np.ndarray) -> float:
    """An upper bound on the xy distance from ``centre_xy`` to any point of the geom.

    Exact for boxes (their corners), spheres, capsules and upright cylinders.
    """
    gtype = mujoco.mjtGeom(int(model.geom_type[geom_id]))
    size = model.geom_size[geom_id]
    pos = data.geom_xpos[geom_id]
    rot = data.geom_xmat[geom_id].reshape(3, 3)
    if gtype == mujoco.mjtGeom.mjGEOM_BOX:
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        corners = pos + (signs * size) @ rot.T
        return float(np.max(np.linalg.norm(corners[:, :2] - centre_xy, axis=1)))
    if gtype == mujoco.mjtGeom.mjGEOM_SPHERE:
        return float(np.linalg.norm(pos[:2] - centre_xy) + size[0])
    if gtype in (mujoco.mjtGeom.mjGEOM_CAPSULE, mujoco.mjtGeom.mjGEOM_CYLINDER):
        ends = pos + np.outer([-size[1], size[1]], rot[:, 2])
        return float(np.max(np.linalg.norm(ends[:, :2] - centre_xy, axis=1)) + size[0])
    return float(np.linalg.norm(pos[:2] - centre_xy) + model.geom_rbound[geom_id])


def footprint_radius_m(model: mujoco.MjModel, data: mujoco.MjData, names: RobotNames = RobotNames()) -> float:
    """How far any robot geom reaches from the base centre in xy, in the current configuration."""
    centre = data.xpos[model.body(names.base_body).id][:2]
    reach = 0.0
    for geom_id in range(model.ngeom):
        if model.geom(geom_id).name.startswith(names.geom_prefix):
            reach = max(reach, geom_xy_reach_m(model, data, geom_id, centre))
    return reach

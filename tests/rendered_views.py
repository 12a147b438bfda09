"""Test-only helpers: put the robot where a test wants it and render what it sees.

Setting joint positions directly is for tests only; at run time the robot moves only under its
actuators.
"""

from __future__ import annotations

import math

import mujoco

from sim.robot_model import CAMERA_HEIGHT_M, MAST_X_M
from sim.session import MujocoSession


def place_robot(session: MujocoSession, x_m: float, y_m: float, yaw_rad: float,
                pan_rad: float = 0.0, tilt_rad: float = 0.0) -> None:
    """Set the base and head joints (and the head's targets, so it stays) and run kinematics."""
    model, data, names = session.model, session.data, session.names
    for joint, value in zip((*names.base_joints, *names.head_joints),
                            (x_m, y_m, yaw_rad, pan_rad, tilt_rad)):
        data.qpos[model.joint(joint).qposadr[0]] = value
    for actuator, value in zip(names.head_actuators, (pan_rad, tilt_rad)):
        data.actuator(actuator).ctrl[0] = value
    mujoco.mj_forward(model, data)


def face(session: MujocoSession, target_xyz: tuple[float, float, float], *, distance_m: float,
         bearing_rad: float) -> None:
    """Stand ``distance_m`` (camera to target, horizontally) from the target, looking at it.

    ``bearing_rad`` is the direction from the target to the robot.
    """
    tx, ty, tz = target_xyz
    yaw = bearing_rad + math.pi
    camera_back_m = -MAST_X_M - 0.045  # the camera sits behind the base centre
    base_distance = distance_m - camera_back_m
    x = tx + math.cos(bearing_rad) * base_distance
    y = ty + math.sin(bearing_rad) * base_distance
    tilt = math.atan2(CAMERA_HEIGHT_M - tz, distance_m)
    place_robot(session, x, y, yaw, 0.0, tilt)

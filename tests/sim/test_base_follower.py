"""The base follower drives paths under the actuators, fails when stuck and stops on cancel."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np
import pytest

from executive.messages import GoalStatus, NavFailure, Path2D, Pose2D
from executive.protocols import BaseController, GoalHandle
from sim.base_follower import BaseFollower
from sim.robot_model import RobotNames
from tests.sim.test_robot_model import WALLS, arm_error_rad, build_test_scene, reset_to

NAMES = RobotNames()
STEPS_PER_CONTROL = 5  # 0.01 s control period at a 2 ms timestep


@dataclass
class Drive:
    model: mujoco.MjModel
    data: mujoco.MjData
    follower: BaseFollower
    peak_speed_mps: float = 0.0
    wall_contacts: int = 0
    worst_arm_error_rad: float = 0.0
    speeds: list[float] = field(default_factory=list)

    def run(self, goal: GoalHandle | None, until_s: float) -> None:
        walls = {self.model.geom(name).id for name in WALLS}
        dofs = [int(self.model.joint(j).dofadr[0]) for j in NAMES.base_joints[:2]]
        while self.data.time < until_s - 1e-9:
            self.follower.control(self.data.time)
            for _ in range(STEPS_PER_CONTROL):
                mujoco.mj_step(self.model, self.data)
            speed = float(np.hypot(*self.data.qvel[dofs]))
            self.speeds.append(speed)
            self.peak_speed_mps = max(self.peak_speed_mps, speed)
            self.worst_arm_error_rad = max(self.worst_arm_error_rad,
                                           arm_error_rad(self.model, self.data))
            for contact in self.data.contact[: self.data.ncon]:
                if contact.geom1 in walls or contact.geom2 in walls:
                    self.wall_contacts += 1
            if goal is not None and goal.status.done:
                return


def make_drive(start: Pose2D = Pose2D(0.0, 0.0, 0.0)) -> Drive:
    model = build_test_scene(start)
    data = reset_to(model, "stow")
    return Drive(model, data, BaseFollower(model, data, NAMES))


def test_implements_the_protocols() -> None:
    drive = make_drive()
    assert isinstance(drive.follower, BaseController)
    assert isinstance(drive.follower.follow(Path2D(((0.0, 0.0), (1.0, 0.0))), 0.0), GoalHandle)


@pytest.mark.parametrize(
    ("start", "waypoints", "final_yaw"),
    [
        (Pose2D(0.0, 0.0, 0.0), ((0.0, 0.0), (4.5, 0.0)), 0.0),
        (Pose2D(0.0, -1.0, 0.3), ((0.0, -1.0), (5.0, -1.0), (5.0, 1.0)), math.pi / 2),
        (Pose2D(5.5, 1.0, -3.0), ((5.5, 1.0), (0.0, 1.0), (0.0, -1.2)), 2.5),
    ],
    ids=["straight", "L", "L-back-turning"],
)
def test_drives_a_path_to_its_end(
    start: Pose2D, waypoints: tuple[tuple[float, float], ...], final_yaw: float
) -> None:
    drive = make_drive(start)
    goal = drive.follower.follow(Path2D(waypoints), final_yaw)
    assert "m left" in goal.feedback
    drive.run(goal, until_s=40.0)
    assert goal.status is GoalStatus.SUCCEEDED, goal.feedback
    pose = drive.follower.pose()
    assert math.hypot(pose.x_m - waypoints[-1][0], pose.y_m - waypoints[-1][1]) < 0.05
    assert abs(math.remainder(pose.yaw_rad - final_yaw, 2 * math.pi)) < 0.05
    assert drive.peak_speed_mps <= 0.6 * 1.05
    assert drive.peak_speed_mps > 0.5  # it did use the speed it was allowed
    assert drive.wall_contacts == 0
    assert drive.worst_arm_error_rad < 0.05
    assert drive.follower.odometer_m == pytest.approx(Path2D(waypoints).length_m, rel=0.03)
    assert list(drive.data.ctrl[[drive.model.actuator(a).id for a in NAMES.base_actuators]]) == [0, 0, 0]


def test_rotates_in_place() -> None:
    drive = make_drive(Pose2D(1.0, 0.0, 0.0))
    goal = drive.follower.follow(Path2D(((1.0, 0.0),)), -2.0)
    drive.run(goal, until_s=15.0)
    assert goal.status is GoalStatus.SUCCEEDED
    pose = drive.follower.pose()
    assert pose.yaw_rad == pytest.approx(-2.0, abs=0.05)
    assert math.hypot(pose.x_m - 1.0, pose.y_m) < 0.02


def test_path_into_a_wall_fails_stuck_in_bounded_time() -> None:
    drive = make_drive(Pose2D(5.0, 0.0, 0.0))
    goal = drive.follower.follow(Path2D(((5.0, 0.0), (9.0, 0.0))), 0.0)
    drive.run(goal, until_s=20.0)
    assert goal.status is GoalStatus.FAILED
    assert goal.failure is NavFailure.STUCK
    assert drive.data.time < 12.0
    assert drive.follower.pose().x_m < 7.0 - 0.24  # the wall held
    drive.run(None, until_s=drive.data.time + 1.0)
    assert drive.speeds[-1] < 0.02


def test_cancel_brings_the_base_to_rest() -> None:
    drive = make_drive()
    goal = drive.follower.follow(Path2D(((0.0, 0.0), (5.0, 0.0))), 0.0)
    drive.run(goal, until_s=3.0)
    assert drive.speeds[-1] > 0.4
    goal.cancel()
    assert goal.status is GoalStatus.CANCELLED
    drive.run(None, until_s=4.0)
    assert drive.speeds[-1] < 0.02


def test_a_new_goal_cancels_the_old_and_stop_cancels_the_new() -> None:
    drive = make_drive()
    first = drive.follower.follow(Path2D(((0.0, 0.0), (5.0, 0.0))), 0.0)
    drive.run(first, until_s=2.0)
    second = drive.follower.follow(Path2D(((1.0, 1.0),)), 0.0)
    assert first.status is GoalStatus.CANCELLED
    drive.run(second, until_s=3.0)
    drive.follower.stop()
    assert second.status is GoalStatus.CANCELLED
    drive.run(None, until_s=4.0)
    assert drive.speeds[-1] < 0.02


def test_unreachable_goal_times_out() -> None:
    model = build_test_scene()
    data = reset_to(model, "stow")
    follower = BaseFollower(model, data, NAMES, timeout_factor=0.5, timeout_margin_s=0.0)
    drive = Drive(model, data, follower)
    goal = follower.follow(Path2D(((0.0, 0.0), (4.0, 0.0))), 0.0)
    drive.run(goal, until_s=20.0)
    assert goal.failure is NavFailure.TIMEOUT


def test_same_path_twice_gives_identical_final_state() -> None:
    finals = []
    for _ in range(2):
        drive = make_drive(Pose2D(0.0, -1.0, 0.0))
        goal = drive.follower.follow(Path2D(((0.0, -1.0), (4.0, -1.0), (4.0, 1.0))), 1.0)
        drive.run(goal, until_s=30.0)
        assert goal.status is GoalStatus.SUCCEEDED
        finals.append((drive.data.time, drive.data.qpos.copy()))
    assert finals[0][0] == finals[1][0]
    assert np.array_equal(finals[0][1], finals[1][1])


def test_rejects_bad_limits() -> None:
    model = build_test_scene()
    data = reset_to(model, "stow")
    with pytest.raises(ValueError, match="max_speed_mps must be > 0"):
        BaseFollower(model, data, NAMES, max_speed_mps=0.0)

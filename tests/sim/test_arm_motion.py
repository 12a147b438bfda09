"""Arm goals in the live simulation: limits respected, pre-grasp reached without contact, cancel holds."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from executive.messages import GoalStatus, NavFailure, Pose2D
from executive.protocols import GoalHandle
from sim.arm_ik import ApproachMode, GripperTarget, approach_direction, gripper_target, pregrasp_target
from sim.arm_motion import DEFAULT_JOINT_LIMITS, ArmController, ArmFailure, grasp_ready_check
from sim.robot_model import GRIPPER_OPEN_M, STOW_POSE
from sim.session import MujocoSession
from sim.world_file import load_world

TABLE_TOP_M = 0.75  # table_a
PERIOD_S = 0.02


@pytest.fixture
def session() -> MujocoSession:
    """The robot standing 0.55 m in front of table_a, facing it."""
    world = dataclasses.replace(load_world("seed_apartment"),
                                robot_start=Pose2D(8.3, 9.35, math.pi / 2))
    return MujocoSession(world)


@pytest.fixture
def arm(session: MujocoSession) -> ArmController:
    return ArmController.for_session(session)


def wrench_target(session: MujocoSession, mode: ApproachMode = ApproachMode.FRONT) -> GripperTarget:
    """The pre-grasp pose for the wrench, the tool nearest the robot on table_a."""
    centre = session.data.body("wrench_1").xpos + np.array([0.0, 0.0, 0.03])
    base = session.base.pose()
    return pregrasp_target(centre, (base.x_m, base.y_m), mode, surface_z_m=TABLE_TOP_M)


def run(session: MujocoSession, goal: GoalHandle, limit_s: float = 15.0) -> None:
    start = session.now_s
    while not goal.status.done and session.now_s - start < limit_s:
        session.advance(0.1)


def test_the_trajectory_keeps_joint_and_velocity_limits_at_every_step(
    session: MujocoSession, arm: ArmController
) -> None:
    goal = arm.reach_pregrasp(wrench_target(session))
    assert goal.status is GoalStatus.ACTIVE, goal.feedback
    assert len(goal.segment_durations_s) == 3
    model, data = session.model, session.data
    ranges = np.array([model.joint(j).range for j in arm.joints])
    max_velocity = np.array([DEFAULT_JOINT_LIMITS[j].velocity for j in arm.joints])
    qpos_adr = [model.joint(j).qposadr[0] for j in arm.joints]
    actuators = [model.actuator(a).id for a in
                 ("torso_lift", *(f"arm_joint_{i}" for i in range(1, 7)), "gripper")]
    previous = None
    steps = 0
    while not goal.status.done and steps < 1000:
        session.advance(PERIOD_S)
        steps += 1
        reference = data.ctrl[actuators].copy()
        assert (reference >= ranges[:, 0] - 1e-9).all() and (reference <= ranges[:, 1] + 1e-9).all()
        measured = data.qpos[qpos_adr]
        assert (measured >= ranges[:, 0] - 1e-3).all() and (measured <= ranges[:, 1] + 1e-3).all()
        if previous is not None:
            assert (np.abs(reference - previous) / PERIOD_S <= max_velocity * (1 + 1e-6) + 1e-9).all()
        previous = reference
    assert goal.status is GoalStatus.SUCCEEDED, goal.feedback
    planned_s = sum(goal.segment_durations_s)
    assert planned_s <= steps * PERIOD_S <= planned_s + 1.0


def test_reaching_gets_the_gripper_to_the_pregrasp_pose_without_contact(
    session: MujocoSession, arm: ArmController
) -> None:
    target = wrench_target(session)
    contacts_before = session.robot_contact_steps
    goal = arm.reach_pregrasp(target)
    run(session, goal)
    assert goal.status is GoalStatus.SUCCEEDED, goal.feedback
    readiness = grasp_ready_check(session.model, session.data, target,
                                  contact_steps=session.robot_contact_steps - contacts_before)
    assert readiness.ready, readiness.reason
    assert readiness.gripper_to_pregrasp_m < 0.05
    assert readiness.contacts == ()
    assert readiness.gripper_to_object_m == pytest.approx(0.09, abs=0.03)
    assert arm.joint_positions()["gripper_left"] == pytest.approx(GRIPPER_OPEN_M, abs=0.003)

    stow = arm.stow()
    run(session, stow)
    assert stow.status is GoalStatus.SUCCEEDED, stow.feedback
    assert session.robot_contact_steps == contacts_before
    for joint, value in arm.joint_positions().items():
        assert value == pytest.approx(STOW_POSE[joint], abs=0.02), joint


def test_reaching_from_above(session: MujocoSession, arm: ArmController) -> None:
    target = wrench_target(session, ApproachMode.ABOVE)
    goal = arm.reach_pregrasp(target)
    run(session, goal)
    assert goal.status is GoalStatus.SUCCEEDED, goal.feedback
    readiness = grasp_ready_check(session.model, session.data, target)
    assert readiness.ready, readiness.reason


def test_cancel_holds_the_arm_where_it_is(session: MujocoSession, arm: ArmController) -> None:
    goal = arm.reach_pregrasp(wrench_target(session))
    session.advance(3.5)  # into the second segment, the arm moving
    assert goal.status is GoalStatus.ACTIVE
    goal.cancel()
    assert goal.status is GoalStatus.CANCELLED
    assert goal.failure is NavFailure.CANCELLED and goal.arm_failure is ArmFailure.CANCELLED
    held_ctrl = session.data.ctrl.copy()
    session.advance(0.3)  # the position loop brings the arm to rest at the held targets
    settled = arm.joint_positions()
    session.advance(1.0)
    assert np.array_equal(session.data.ctrl, held_ctrl)
    for joint, value in arm.joint_positions().items():
        assert value == pytest.approx(settled[joint], abs=0.01), joint
    stow_lift = STOW_POSE["torso_lift"]
    assert settled["torso_lift"] > stow_lift + 0.05  # it really was stopped part-way


def test_a_new_goal_preempts_the_running_one(session: MujocoSession, arm: ArmController) -> None:
    first = arm.reach_pregrasp(wrench_target(session))
    session.advance(1.0)
    second = arm.stow()
    assert first.status is GoalStatus.CANCELLED
    run(session, second)
    assert second.status is GoalStatus.SUCCEEDED, second.feedback


def test_an_unreachable_target_fails_at_once_with_a_reason(
    session: MujocoSession, arm: ArmController
) -> None:
    before = arm.joint_positions()
    base = session.base.pose()
    goal = arm.reach_pregrasp(pregrasp_target((8.3, 12.4, 0.8), (base.x_m, base.y_m)))
    assert goal.status is GoalStatus.FAILED
    assert goal.failure is NavFailure.NO_GOAL_POSE
    assert goal.arm_failure is ArmFailure.OUT_OF_REACH
    assert "arm reaches" in goal.feedback
    session.advance(0.5)
    assert arm.joint_positions() == pytest.approx(before, abs=1e-3)


def test_a_path_through_an_object_is_refused_before_moving(
    session: MujocoSession, arm: ArmController
) -> None:
    # The IK knows the furniture only; the path check sees the 7 cm tall tape measure, here
    # right where the palm would be.
    centre = session.data.body("tape_measure_1").xpos + np.array([0.0, 0.0, 0.035])
    ahead = approach_direction(centre, (8.3, 9.35))
    into_it = gripper_target(centre + 0.10 * ahead + [0.0, 0.0, 0.04], (8.3, 9.35), "front")
    before = arm.joint_positions()
    goal = arm.reach_pregrasp(into_it)
    assert goal.status is GoalStatus.FAILED
    assert goal.arm_failure is ArmFailure.PATH_COLLISION
    assert "tape_measure_1" in goal.feedback
    session.advance(0.5)
    assert arm.joint_positions() == pytest.approx(before, abs=1e-3)


def test_grasp_ready_check_fails_when_stowed(session: MujocoSession) -> None:
    readiness = grasp_ready_check(session.model, session.data, wrench_target(session))
    assert not readiness.ready
    assert "pre-grasp" in readiness.reason
    assert readiness.gripper_to_object_m is not None and readiness.gripper_to_object_m > 0.3


def test_move_through_names_unknown_joints(session: MujocoSession, arm: ArmController) -> None:
    goal = arm.move_through([{"elbow": 1.0}])
    assert goal.status is GoalStatus.FAILED and goal.arm_failure is ArmFailure.INVALID_TARGET
    assert "arm_joint_3" in goal.feedback


def test_contact_while_moving_fails_the_goal_and_holds_the_arm(session: MujocoSession) -> None:
    # Without the objects in the path check nothing stops the plan; the contact monitor must.
    blind = ArmController.for_session(session, path_check_objects=False)
    centre = session.data.body("tape_measure_1").xpos + np.array([0.0, 0.0, 0.035])
    ahead = approach_direction(centre, (8.3, 9.35))
    goal = blind.reach_pregrasp(
        gripper_target(centre + 0.10 * ahead + [0.0, 0.0, 0.04], (8.3, 9.35), "front"))
    assert goal.status is GoalStatus.ACTIVE, goal.feedback
    run(session, goal)
    assert goal.status is GoalStatus.FAILED
    assert goal.arm_failure is ArmFailure.CONTACT and goal.failure is NavFailure.STUCK
    assert "tape_measure_1" in goal.feedback
    held_ctrl = session.data.ctrl.copy()
    session.advance(0.5)
    assert np.array_equal(session.data.ctrl, held_ctrl)


def test_same_world_same_arm_trace() -> None:
    def trace() -> np.ndarray:
        world = dataclasses.replace(load_world("seed_apartment"),
                                    robot_start=Pose2D(8.3, 9.35, math.pi / 2))
        live = MujocoSession(world)
        goal = ArmController.for_session(live).reach_pregrasp(wrench_target(live))
        run(live, goal)
        return live.data.qpos.copy()

    assert np.array_equal(trace(), trace())

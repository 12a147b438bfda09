"""Arm IK with mink: reaches table tops, says why it cannot, leaves the live simulation alone."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from executive.messages import Pose2D
from sim.arm_ik import (
    FRONT_AXIS_ABOVE_SURFACE_M,
    ApproachMode,
    ArmIK,
    IKFailure,
    gripper_target,
    pregrasp_target,
)
from sim.session import MujocoSession
from sim.world_file import load_world

# table_a: centre (8.3, 10.3), 1.2 x 0.8 m, top at 0.75 m; its near edge is at y = 9.9.
TABLE_TOP_M = 0.75
IN_FRONT_OF_TABLE_A = Pose2D(8.3, 9.3, math.pi / 2)  # base centre 0.6 m from the near edge


@pytest.fixture(scope="module")
def session() -> MujocoSession:
    return MujocoSession(load_world("seed_apartment"))


@pytest.fixture(scope="module")
def ik(session: MujocoSession) -> ArmIK:
    return ArmIK.for_session(session)


def base_xy(pose: Pose2D) -> tuple[float, float]:
    return (pose.x_m, pose.y_m)


@pytest.mark.parametrize(
    ("point", "mode"),
    [((8.3, 10.05, 0.83), ApproachMode.FRONT), ((8.45, 10.0, 0.82), ApproachMode.FRONT),
     ((8.3, 9.95, 0.85), ApproachMode.ABOVE)],
)
def test_reaches_a_point_on_top_of_table_a(ik: ArmIK, point: tuple[float, float, float],
                                           mode: ApproachMode) -> None:
    target = gripper_target(point, base_xy(IN_FRONT_OF_TABLE_A), mode)
    result = ik.solve(target, IN_FRONT_OF_TABLE_A)
    assert result.success, result.reason
    assert result.failure is IKFailure.NONE
    assert result.position_error_m < 0.01
    assert result.orientation_error_rad < 0.05
    assert set(result.joint_targets) == set(ik.active_joints)
    for name, value in result.joint_targets.items():
        low, high = ik.model.joint(name).range
        assert low <= value <= high, name
    position, rotation = ik.gripper_pose(IN_FRONT_OF_TABLE_A, result.joint_targets)
    assert np.linalg.norm(position - np.asarray(point)) < 0.01
    assert rotation[:, 0] @ target.approach > math.cos(0.05)


def test_a_point_3_m_away_fails_as_out_of_reach(ik: ArmIK) -> None:
    target = gripper_target((8.3, 12.3, 0.8), base_xy(IN_FRONT_OF_TABLE_A), ApproachMode.FRONT)
    result = ik.solve(target, IN_FRONT_OF_TABLE_A)
    assert not result.success
    assert result.failure is IKFailure.OUT_OF_REACH
    assert "arm reaches" in result.reason


def test_a_level_gripper_at_the_table_top_fails_as_a_collision(ik: ArmIK) -> None:
    target = gripper_target((8.3, 10.0, TABLE_TOP_M + 0.01), base_xy(IN_FRONT_OF_TABLE_A),
                            ApproachMode.FRONT)
    result = ik.solve(target, IN_FRONT_OF_TABLE_A)
    assert not result.success
    assert result.failure is IKFailure.COLLISION
    assert "table_a/top" in result.reason


def test_a_point_high_above_the_shoulder_fails_on_a_joint_limit(ik: ArmIK) -> None:
    target = gripper_target((8.3, 9.6, 1.1), base_xy(IN_FRONT_OF_TABLE_A), ApproachMode.FRONT)
    result = ik.solve(target, IN_FRONT_OF_TABLE_A)
    assert not result.success
    assert result.failure is IKFailure.JOINT_LIMITS
    assert "limit" in result.reason


def test_the_live_simulation_is_untouched(session: MujocoSession, ik: ArmIK) -> None:
    qpos, ctrl = session.data.qpos.copy(), session.data.ctrl.copy()
    ik.solve(gripper_target((8.3, 10.05, 0.83), base_xy(IN_FRONT_OF_TABLE_A), "front"),
             IN_FRONT_OF_TABLE_A)
    assert np.array_equal(session.data.qpos, qpos)
    assert np.array_equal(session.data.ctrl, ctrl)


def test_pregrasp_in_front_is_back_along_the_approach_at_object_height() -> None:
    obj = (8.3, 10.2, 0.85)
    target = pregrasp_target(obj, (8.3, 9.3), "front", standoff_m=0.09)
    assert target.position_m == pytest.approx((8.3, 10.11, 0.85))
    assert target.approach == pytest.approx([0.0, 1.0, 0.0], abs=1e-9)
    assert target.rotation()[:, 2] == pytest.approx([0.0, 0.0, 1.0], abs=1e-9)
    assert target.object_m == pytest.approx(obj)


def test_pregrasp_from_above_points_down_over_the_object() -> None:
    target = pregrasp_target((8.3, 10.2, 0.78), (8.3, 9.3), ApproachMode.ABOVE)
    assert target.position_m == pytest.approx((8.3, 10.2, 0.87))
    assert target.approach == pytest.approx([0.0, 0.0, -1.0], abs=1e-9)
    # The fingers close across the base -> object direction.
    assert abs(target.rotation()[:, 1] @ np.array([0.0, 1.0, 0.0])) < 1e-9


def test_pregrasp_in_front_keeps_the_wrist_above_the_surface() -> None:
    low = pregrasp_target((8.3, 10.2, 0.77), (8.3, 9.3), "front", surface_z_m=TABLE_TOP_M)
    assert low.position_m[2] == pytest.approx(TABLE_TOP_M + FRONT_AXIS_ABOVE_SURFACE_M)


def test_pregrasp_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="standoff"):
        pregrasp_target((1.0, 1.0, 0.8), (0.0, 0.0), standoff_m=-0.1)
    with pytest.raises(ValueError, match="above the base"):
        pregrasp_target((1.0, 1.0, 0.8), (1.0, 1.0))
    with pytest.raises(ValueError):
        pregrasp_target((1.0, 1.0, 0.8), (0.0, 0.0), "sideways")


def test_reachable_from_in_front_of_the_table_not_from_across_the_room(ik: ArmIK) -> None:
    obj = (8.3, 10.15, 0.80)
    assert ik.reachable(IN_FRONT_OF_TABLE_A, obj, surface_z_m=TABLE_TOP_M)
    # Facing away: the shoulder yaw may not swing the arm back past the mast.
    assert not ik.reachable(Pose2D(8.3, 9.3, -math.pi / 2), obj, surface_z_m=TABLE_TOP_M)
    assert not ik.reachable(Pose2D(10.0, 9.3, math.pi / 2), obj, surface_z_m=TABLE_TOP_M)


def test_seed_must_name_arm_joints(ik: ArmIK) -> None:
    target = gripper_target((8.3, 10.05, 0.83), base_xy(IN_FRONT_OF_TABLE_A), "front")
    with pytest.raises(ValueError, match="head_pan"):
        ik.solve(target, IN_FRONT_OF_TABLE_A, seed={"head_pan": 0.0})


def test_the_twin_must_match_the_session_robot(session: MujocoSession) -> None:
    moved = dataclasses.replace(session.world, robot_start=Pose2D(1.0, 1.0, 0.3))
    with pytest.raises(ValueError, match="differs"):
        ArmIK(moved, reference_model=session.model)

from __future__ import annotations

import py_trees
import pytest
from py_trees.common import Status

from executive import blackboard_keys as keys
from executive.clock import ManualClock
from executive.messages import GoalStatus, NavFailure, Pose2D
from executive.runner import TickRunner
from executive.services import MissionFailure, Services
from tests.fakes import FakeBase, FakeGoalPoses, FakePlanner, FakeSim, two_room_places
from trees.navigate import navigate_subtree


def make_services(base: FakeBase, *, planner: FakePlanner | None = None, poses: FakeGoalPoses | None = None) -> Services:
    return Services(
        clock=ManualClock(),
        base=base,
        planner=planner or FakePlanner(),
        goal_poses=poses or FakeGoalPoses(),
        places=two_room_places(),
        user_pose=Pose2D(0, 0, 0),
    )


def run_tree(root: py_trees.behaviour.Behaviour, base: FakeBase, services: Services, max_s: float = 60.0):
    for node in root.iterate():
        node.setup(services=services)
    return TickRunner(root=root, sim=FakeSim(base), max_sim_time_s=max_s).run()


def failure() -> MissionFailure:
    return py_trees.blackboard.Blackboard.storage[keys.MISSION_FAILURE]


def test_goes_to_a_room_and_ends_at_its_goal_pose() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0))
    outcome = run_tree(navigate_subtree("the kitchen"), base, make_services(base))
    assert outcome.status == Status.SUCCESS
    assert (base.pose().x_m, base.pose().y_m) == pytest.approx((2.0, 2.0))
    assert outcome.sim_time_s == pytest.approx(4.0, abs=0.11)


def test_furniture_goal_comes_from_pose_beside() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0))
    outcome = run_tree(navigate_subtree("table"), base, make_services(base))
    assert outcome.status == Status.SUCCESS
    assert base.pose().x_m == pytest.approx(0.6)


def test_unknown_place_fails_with_a_suggestion() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0))
    outcome = run_tree(navigate_subtree("kichen"), base, make_services(base))
    assert outcome.status == Status.FAILURE
    assert failure().code == NavFailure.UNKNOWN_TARGET.value
    assert "kitchen" in failure().message
    assert base.goals == []


def test_no_goal_pose_is_a_failure_with_its_code() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0))
    outcome = run_tree(navigate_subtree("office"), base, make_services(base, poses=FakeGoalPoses(fail=True)))
    assert outcome.status == Status.FAILURE
    assert failure().code == NavFailure.NO_GOAL_POSE.value


def test_unreachable_goal_fails_without_driving() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0))
    planner = FakePlanner(blocked={(2.0, 2.0)})
    outcome = run_tree(navigate_subtree("kitchen"), base, make_services(base, planner=planner))
    assert outcome.status == Status.FAILURE
    assert failure().code == NavFailure.NO_PATH.value
    assert base.odometer_m == 0.0


def test_stuck_once_replans_from_where_it_stands_and_arrives() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0), stuck_after_m=[1.0])
    planner = FakePlanner()
    outcome = run_tree(navigate_subtree("kitchen"), base, make_services(base, planner=planner))
    assert outcome.status == Status.SUCCESS
    assert len(base.goals) == 2
    assert planner.calls[1][0].x_m == pytest.approx(5.0)  # replanned from the stuck pose


def test_stuck_twice_fails_with_stuck() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0), stuck_after_m=[1.0, 0.5])
    outcome = run_tree(navigate_subtree("kitchen"), base, make_services(base))
    assert outcome.status == Status.FAILURE
    assert len(base.goals) == 2
    assert failure().code == NavFailure.STUCK.value


def test_timeout_pre_empts_and_cancels_the_base_goal() -> None:
    base = FakeBase(Pose2D(6.0, 2.0, 0.0), speed_mps=0.1)
    outcome = run_tree(navigate_subtree("kitchen"), base, make_services(base), max_s=2.0)
    assert outcome.timed_out and outcome.status == Status.FAILURE
    assert base.goals[-1].status is GoalStatus.CANCELLED


def test_setup_without_services_names_the_behaviour() -> None:
    root = navigate_subtree("kitchen")
    with pytest.raises(KeyError, match="Resolve"):
        for node in root.iterate():
            node.setup()

"""The search, approach and return subtrees against fakes: plan, inspect in order, find, approach."""

from __future__ import annotations

import math

import py_trees
from py_trees.common import Status

from executive import blackboard_keys as keys
from executive.clock import SimClock
from executive.messages import CameraFrame, Detection, Place, Pose2D, Rect
from executive.protocols import ArmReadiness
from executive.runner import TickRunner
from executive.services import Services
from perception.semantic_map import SemanticMap
from tests.fakes import FakeBase, FakeGoalPoses, FakePlaces, FakePlanner, FakeSim
from tests.behaviours.test_mapping_behaviours import FakeCamera, FakeHead, FakeHeadGoal
from trees.mission import with_mapping
from trees.search import approach_subtree, grasp_ready_subtree, return_subtree, search_subtree

TABLES = {"furn_0": (2.0, 2.0), "furn_1": (6.0, 2.0)}


def table(fid: str, stamp_s: float = 0.0) -> Detection:
    x, y = TABLES[fid]
    return Detection(label="table", confidence=0.95, kind="furniture", position_m=(x, y, 0.375),
                     size_m=(1.2, 0.8, 0.75), pixel_box=(0, 0, 3, 3), stamp_s=stamp_s)


class NearDetector:
    """Sees the mug on furn_1 only from within 1.5 m of it (the camera's range in this fake)."""

    def __init__(self, base: FakeBase, mug_on: str | None = "furn_1") -> None:
        self.base, self.mug_on = base, mug_on

    def detect(self, frame: CameraFrame) -> list[Detection]:
        if self.mug_on is None:
            return []
        x, y = TABLES[self.mug_on]
        pose = self.base.pose()
        if math.hypot(pose.x_m - x, pose.y_m - y) > 1.5:
            return []
        return [Detection(label="mug", confidence=0.9, kind="object", position_m=(x + 0.1, y, 0.8),
                          size_m=(0.08, 0.08, 0.1), pixel_box=(1, 1, 2, 2), stamp_s=frame.stamp_s)]


def setting(mug_on: str | None = "furn_1") -> tuple[FakeBase, FakeSim, Services]:
    base = FakeBase(Pose2D(0.5, 2.0, 0.0), speed_mps=2.0)
    sim = FakeSim(base)
    smap = SemanticMap()
    smap.integrate([table("furn_0"), table("furn_1")], now_s=0.0)
    assert [f.id for f in smap.furniture] == ["furn_0", "furn_1"]
    places = FakePlaces({f.id: Place("furniture", f.id, "table", Rect(*f.footprint), Pose2D(*f.pose), f.size)
                         for f in smap.furniture})
    services = Services(clock=SimClock(sim), base=base, planner=FakePlanner(), goal_poses=FakeGoalPoses(),
                        places=places, user_pose=Pose2D(0.5, 0.5, 0.0), camera=FakeCamera(), head=FakeHead(),
                        detector=NearDetector(base, mug_on), semantic_map=smap)
    return base, sim, services


def run(root: py_trees.behaviour.Behaviour, sim: FakeSim, services: Services, max_s: float = 120.0):
    py_trees.blackboard.Blackboard.clear()
    root = with_mapping(root, every_ticks=1)
    for node in root.iterate():
        node.setup(services=services)
    return TickRunner(root=root, sim=sim, max_sim_time_s=max_s).run()


def test_search_visits_surfaces_in_order_until_it_sees_the_target() -> None:
    base, sim, services = setting("furn_1")
    outcome = run(search_subtree("mug", strategy="nearest"), sim, services)
    storage = py_trees.blackboard.Blackboard.storage
    assert outcome.status == Status.SUCCESS
    assert storage[keys.SEARCH_VISITED] == ["furn_0", "furn_1"]  # nearest first, the mug was on the second
    assert storage[keys.SEARCH_FOUND]["support"] == "furn_1"
    assert math.hypot(base.pose().x_m - 6.0, base.pose().y_m - 2.0) < 1.5


def test_a_target_nowhere_fails_with_what_was_inspected() -> None:
    _, sim, services = setting(None)
    outcome = run(search_subtree("mug"), sim, services)
    failure = py_trees.blackboard.Blackboard.storage[keys.MISSION_FAILURE]
    assert outcome.status == Status.FAILURE
    assert failure.code == "not_found" and "furn_0" in failure.message and "furn_1" in failure.message


def test_a_map_that_already_holds_the_target_is_memory_not_sight() -> None:
    _, sim, services = setting(None)
    services.semantic_map.integrate([Detection(label="mug", confidence=0.95, kind="object",
                                               position_m=(2.1, 2.0, 0.8), size_m=(0.08, 0.08, 0.1),
                                               pixel_box=(1, 1, 2, 2), stamp_s=0.0)] * 5, now_s=0.0)
    outcome = run(search_subtree("mug"), sim, services)
    assert outcome.status == Status.FAILURE  # remembered on furn_0, but no camera sighting now


def test_approach_and_return_drive_beside_the_support_then_to_the_user() -> None:
    base, sim, services = setting("furn_1")
    mission = py_trees.composites.Sequence(name="fetch", memory=True, children=[
        search_subtree("mug"), approach_subtree("mug"), return_subtree("user")])
    outcome = run(mission, sim, services)
    assert outcome.status == Status.SUCCESS
    assert (base.pose().x_m, base.pose().y_m) == (0.5, 0.5)
    goals = [g.path.waypoints[-1] for g in base.goals]
    assert goals[-2] == (5.0, 2.0)  # the fake's pose beside furn_1: 0.4 m off its near edge


class FakeArmGoal(FakeHeadGoal):
    """A motion that takes ``ticks`` polls; a failed one says why, as the arm's goals do."""

    def __init__(self, ticks: int, ok: bool = True) -> None:
        super().__init__(ticks, ok)
        self.feedback = "moving" if ok else "no IK for the pre-grasp pose"


class FakeArm:
    """Reaches objects within ``reach_m`` of the base; every reach takes three ticks."""

    def __init__(self, base: FakeBase, reach_m: float = 0.7) -> None:
        self.base, self.reach_m = base, reach_m
        self.reaches: list[tuple[float, float, float]] = []
        self.stows = 0

    def reachable(self, base_pose: Pose2D, object_xyz, surface_z_m=None) -> bool:
        return math.hypot(object_xyz[0] - base_pose.x_m, object_xyz[1] - base_pose.y_m) <= self.reach_m

    def reach(self, object_xyz, surface_z_m=None) -> FakeArmGoal:
        self.reaches.append(tuple(object_xyz))
        return FakeArmGoal(3, ok=self.reachable(self.base.pose(), object_xyz))

    def stow(self) -> FakeArmGoal:
        self.stows += 1
        return FakeArmGoal(2)

    def readiness(self) -> ArmReadiness:
        return ArmReadiness(True, 0.01, 0.09, "gripper 1.0 cm from the pre-grasp pose")


def fetch_tree() -> py_trees.behaviour.Behaviour:
    return py_trees.composites.Sequence(name="fetch", memory=True, children=[
        search_subtree("mug"), grasp_ready_subtree("mug"), return_subtree("user", stow=True)])


def test_grasp_ready_reaches_from_a_pose_the_arm_reaches_then_stows_before_returning() -> None:
    base, sim, services = setting("furn_1")
    services.arm = FakeArm(base)
    outcome = run(fetch_tree(), sim, services)
    storage = py_trees.blackboard.Blackboard.storage
    assert outcome.status == Status.SUCCESS, storage.get(keys.MISSION_FAILURE)
    assert storage[keys.GRASP_READY] is True and storage[keys.GRASP_GRIPPER_TO_OBJECT] == 0.09
    assert services.arm.reaches and services.arm.stows == 2  # arm in before the grasp drive and the return
    assert (base.pose().x_m, base.pose().y_m) == (0.5, 0.5)


def test_an_unreachable_first_grasp_pose_falls_back_to_the_next() -> None:
    base, sim, services = setting("furn_1")
    services.arm = FakeArm(base)
    mug_xy = (6.1, 2.0)
    first = services.goal_poses.poses_around(mug_xy, Pose2D(5.0, 2.0, 0.0))[0][0]
    services.planner = FakePlanner(blocked={(first.x_m, first.y_m)})
    outcome = run(py_trees.composites.Sequence(name="m", memory=True, children=[
        search_subtree("mug"), grasp_ready_subtree("mug")]), sim, services)
    assert outcome.status == Status.SUCCESS
    assert (base.pose().x_m, base.pose().y_m) != (first.x_m, first.y_m)


def test_no_pose_the_arm_reaches_from_is_a_clear_failure() -> None:
    base, sim, services = setting("furn_1")
    services.arm = FakeArm(base, reach_m=0.1)
    outcome = run(fetch_tree(), sim, services)
    failure = py_trees.blackboard.Blackboard.storage[keys.MISSION_FAILURE]
    assert outcome.status == Status.FAILURE and failure.code == "no_grasp_pose"


class FarSideDetector(NearDetector):
    """The mug on furn_1 is hidden behind something from the near side: seen only from x > 6."""

    def detect(self, frame: CameraFrame) -> list[Detection]:
        return super().detect(frame) if self.base.pose().x_m > 6.0 else []


def test_local_search_looks_from_another_side_before_moving_on() -> None:
    base, sim, services = setting("furn_1")
    services.detector = FarSideDetector(base, "furn_1")
    outcome = run(search_subtree("mug", strategy="nearest"), sim, services)
    storage = py_trees.blackboard.Blackboard.storage
    assert outcome.status == Status.SUCCESS
    assert storage[keys.SEARCH_VISITED] == ["furn_0", "furn_1"]
    assert base.pose().x_m > 6.0  # found from the far side of furn_1


class EverywhereDetector(NearDetector):
    """Sees the mug on furn_1 from anywhere (a clear line of sight across the room)."""

    def detect(self, frame: CameraFrame) -> list[Detection]:
        x, y = TABLES["furn_1"]
        return [Detection(label="mug", confidence=0.9, kind="object", position_m=(x + 0.1, y, 0.8),
                          size_m=(0.08, 0.08, 0.1), pixel_box=(1, 1, 2, 2), stamp_s=frame.stamp_s)]


def test_a_sighting_on_the_way_preempts_the_drive() -> None:
    base, sim, services = setting("furn_1")
    services.detector = EverywhereDetector(base, "furn_1")
    outcome = run(search_subtree("mug", strategy="nearest"), sim, services)
    storage = py_trees.blackboard.Blackboard.storage
    assert outcome.status == Status.SUCCESS
    assert storage[keys.SEARCH_FOUND]["support"] == "furn_1"
    assert base.goals[0].cancelled  # the drive to furn_0 was stopped by the sighting
    assert math.hypot(base.pose().x_m - 0.5, base.pose().y_m - 2.0) < 1.0


def test_preempting_a_reach_cancels_the_arm_goal() -> None:
    from behaviours.grasp import ReachPregrasp

    base, sim, services = setting("furn_1")
    services.arm = FakeArm(base)
    smap = services.semantic_map
    smap.integrate([Detection(label="mug", confidence=0.95, kind="object", position_m=(6.1, 2.0, 0.8),
                              size_m=(0.08, 0.08, 0.1), pixel_box=(1, 1, 2, 2), stamp_s=0.0)], now_s=0.0)
    mug = smap.objects[0]
    py_trees.blackboard.Blackboard.clear()
    py_trees.blackboard.Blackboard.set(keys.SEARCH_FOUND, {"object": mug.id, "label": "mug", "support": mug.on,
                                                           "sim_time_s": 0.0, "position": [6.1, 2.0, 0.8]})
    reach = ReachPregrasp()
    reach.setup(services=services)
    reach.tick_once()
    goal = reach.handle
    assert reach.status == Status.RUNNING and goal is not None
    reach.stop(Status.INVALID)  # what Ctrl-C or a pre-empting command does to the running leaf
    assert goal.cancelled

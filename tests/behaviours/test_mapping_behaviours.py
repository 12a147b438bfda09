"""MapWhileMoving, HeadScan and the mission's mapping Parallel against fakes (fast)."""

from __future__ import annotations

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from behaviours.head_scan import HeadScan, serpentine
from behaviours.map_while_moving import MapWhileMoving
from executive import blackboard_keys as keys
from executive.clock import ManualClock
from executive.messages import CameraFrame, Detection, GoalStatus, NavFailure, Pose2D
from executive.runner import TickRunner
from executive.services import Services
from perception.semantic_map import SemanticMap
from tests.fakes import FakeBase, FakeGoalPoses, FakePlanner, FakeSim, two_room_places
from trees.mission import with_mapping


class FakeCamera:
    def __init__(self) -> None:
        self.captures = 0

    def capture(self) -> CameraFrame:
        self.captures += 1
        return CameraFrame(rgb=np.zeros((4, 4, 3), np.uint8), depth_m=np.ones((4, 4), np.float32), instances=None,
                           fx=2.0, fy=2.0, cx=1.5, cy=1.5, camera_to_world=np.eye(4), stamp_s=float(self.captures))


class FakeDetector:
    def detect(self, frame: CameraFrame) -> list[Detection]:
        return [Detection(label="table", confidence=0.9, kind="furniture", position_m=(2.0, 2.0, 0.375),
                          size_m=(1.2, 0.8, 0.75), pixel_box=(0, 0, 3, 3), stamp_s=frame.stamp_s),
                Detection(label="mug", confidence=0.8, kind="object", position_m=(2.1, 2.0, 0.8),
                          size_m=(0.08, 0.08, 0.1), pixel_box=(1, 1, 2, 2), stamp_s=frame.stamp_s)]


class FakeHeadGoal:
    def __init__(self, ticks: int, ok: bool = True) -> None:
        self.left, self.ok, self.cancelled = ticks, ok, False

    @property
    def status(self) -> GoalStatus:
        if self.cancelled:
            return GoalStatus.CANCELLED
        if self.left > 0:
            self.left -= 1
            return GoalStatus.ACTIVE
        return GoalStatus.SUCCEEDED if self.ok else GoalStatus.FAILED

    failure = NavFailure.NONE
    feedback = ""

    def cancel(self) -> None:
        self.cancelled = True


class FakeHead:
    def __init__(self) -> None:
        self.looks: list[tuple[float, float]] = []
        self.goals: list[FakeHeadGoal] = []

    def look(self, pan_rad: float, tilt_rad: float) -> FakeHeadGoal:
        self.looks.append((pan_rad, tilt_rad))
        self.goals.append(FakeHeadGoal(2, ok=abs(pan_rad) <= 2.5))
        return self.goals[-1]

    def angles(self) -> tuple[float, float]:
        return self.looks[-1] if self.looks else (0.0, 0.0)


def services(base: FakeBase, **extra: object) -> Services:
    return Services(clock=ManualClock(), base=base, planner=FakePlanner(), goal_poses=FakeGoalPoses(),
                    places=two_room_places(), user_pose=Pose2D(0, 0, 0), **extra)  # type: ignore[arg-type]


def run(root: py_trees.behaviour.Behaviour, base: FakeBase, svc: Services, max_s: float = 5.0):
    for node in root.iterate():
        node.setup(services=svc)
    return TickRunner(root=root, sim=FakeSim(base), max_sim_time_s=max_s).run()


def test_mapper_integrates_every_third_tick_and_never_ends() -> None:
    base = FakeBase(Pose2D(1.0, 1.0, 0.0))
    camera, smap = FakeCamera(), SemanticMap()
    mapper = MapWhileMoving(every_ticks=3)
    outcome = run(mapper, base, services(base, camera=camera, detector=FakeDetector(), semantic_map=smap), max_s=3.0)
    assert outcome.timed_out and outcome.ticks == 30
    assert camera.captures == 10 == mapper.frames
    assert [f.label for f in smap.furniture] == ["table"]
    assert smap.objects[0].label == "mug" and smap.objects[0].on == smap.furniture[0].id
    assert len(py_trees.blackboard.Blackboard.storage[keys.PERCEPTION_PATH]) == 10


def test_mapper_names_itself_when_perception_is_missing() -> None:
    base = FakeBase(Pose2D(0, 0, 0))
    with pytest.raises(KeyError, match="Map while moving.*camera"):
        MapWhileMoving().setup(services=services(base))


def test_head_scan_sweeps_serpentine_and_skips_failed_looks() -> None:
    assert serpentine((0.1, 0.5), 2.4) == [(-2.4, 0.1), (2.4, 0.1), (2.4, 0.5), (-2.4, 0.5)]
    base = FakeBase(Pose2D(0, 0, 0))
    head = FakeHead()
    scan = HeadScan(tilts_rad=(0.1, 0.5), pan_limit_rad=2.6)  # |pan| > 2.5 fails in the fake
    outcome = run(scan, base, services(base, head=head))
    assert outcome.status == Status.SUCCESS
    assert head.looks[-1] == (0.0, 0.45) and len(head.looks) == 5
    assert scan.failed_looks == 4


def test_head_scan_preempted_cancels_its_look() -> None:
    base = FakeBase(Pose2D(0, 0, 0))
    head = FakeHead()
    scan = HeadScan()
    scan.setup(services=services(base, head=head))
    scan.tick_once()
    scan.stop(Status.INVALID)
    assert head.goals[-1].cancelled


def test_mapping_parallel_ends_with_the_task() -> None:
    base = FakeBase(Pose2D(0, 0, 0))
    task = py_trees.behaviours.StatusQueue(name="task", queue=[Status.RUNNING] * 7, eventually=Status.SUCCESS)
    root = with_mapping(task)
    camera = FakeCamera()
    outcome = run(root, base, services(base, camera=camera, detector=FakeDetector(), semantic_map=SemanticMap()))
    assert outcome.status == Status.SUCCESS and outcome.ticks == 8
    assert camera.captures == 3

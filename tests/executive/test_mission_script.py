"""Mission files (loading, checking, running), the faults they inject, and the obstacle layer the
door-blocked recovery relies on.

Fast tests use fakes and synthetic grids; the two end-to-end tests run ``errand mission`` on the
embedded seed_apartment with the oracle detector and the cached map (a few seconds each).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from executive import blackboard_keys as keys
from executive.cli import main
from executive.clock import ManualClock
from executive.faults import (
    CameraDropout,
    DroppingCamera,
    FlakyBase,
    LabelNoise,
    NavFailureRate,
    NoisyDetector,
)
from executive.messages import CameraFrame, Detection, GoalStatus, NavFailure, OccupancyGrid, Path2D, Pose2D, Place, Rect
from executive.mission_script import Expectation, check_step, load_mission
from executive.runner import TickRunner
from executive.services import MissionFailure, Services
from behaviours.navigate_to import NavigateTo, obstacle_ahead
from perception.occupancy.costmap import Costmap
from perception.occupancy.planner import GridPlanner
from tests.fakes import FakeBase, FakeGoalPoses, FakePlaces, FakeSim

RES = 0.05


def write(tmp_path: Path, text: str, name: str = "m.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


# ---------------------------------------------------------------- loading


GOOD = """\
schema: errand/mission/v1
world: seed_apartment
seed: 3
faults:
  - {type: block_door, door: [hall, kitchen], at_s: 2}
  - {type: move_object, object: glass_1, to: counter_1, at: [0.7, 0.15], before_step: 2}
  - {type: label_noise, prob: 0.2, steps: [1]}
  - {type: nav_failure, rate: 0.1}
  - {type: camera_dropout, from_s: 5, until_s: 9}
steps:
  - go to the kitchen
  - command: bring me a glass
    expect: {object: glass_1, grasp_ready: true, max_sim_time_s: 100}
  - command: go to the bedroom
    expect: {reason_code: unreachable}
"""


def test_a_mission_file_loads_with_its_defaults(tmp_path: Path) -> None:
    mission = load_mission(write(tmp_path, GOOD))
    assert mission.name == "m" and mission.world.name == "seed_apartment" and mission.seed == 3
    assert [s.command for s in mission.steps] == ["go to the kitchen", "bring me a glass", "go to the bedroom"]
    assert mission.steps[0].expect == Expectation(status="success")  # unsaid: success
    assert mission.steps[1].expect.max_sim_time_s == 100 and mission.steps[1].expect.status == "success"
    assert mission.steps[2].expect.status == "failure"  # a reason code implies failure
    assert [s.action for s in mission.steps[1].request.steps][:2] == ["search", "approach"]
    kinds = [f.kind for f in mission.faults]
    assert kinds == ["block_door", "move_object", "label_noise", "nav_failure", "camera_dropout"]
    assert mission.faults[0].door == ("hall", "kitchen") and mission.faults[0].at_s == 2.0
    assert mission.faults[1].at_m == (0.7, 0.15) and mission.faults[1].before_step == 2
    assert mission.faults[2].steps == (1,) and mission.faults[3].steps is None
    dropout = mission.faults[4]
    assert isinstance(dropout, CameraDropout) and (dropout.prob, dropout.mode) == (1.0, "stale")


BAD = [
    ("steps: [go to the kitchen\n", "YAML syntax error at line"),
    ("steps: [go to the kitchen]\nsteeps: 1\n", "steeps: unknown key 'steeps'"),
    ("world: seed_apartment\n", "steps: missing required field"),
    ("steps: []\n", "steps: expected at least one step"),
    ("seed: lots\nsteps: [go home]\n", "seed: expected a whole number, got 'lots'"),
    ("world: seed_apartmnt\nsteps: [go to the kitchen]\n", "did you mean 'seed_apartment'"),
    ("steps:\n  - {command: go to the kitchen, expect: {status: done}}\n",
     "steps[0].expect.status: expected one of success, failure"),
    ("steps:\n  - {command: go to the kitchen, expect: {grasp_ready: maybe}}\n",
     "steps[0].expect.grasp_ready: expected true or false"),
    ("steps:\n  - {command: go to the kitchen, expect: {romo: kitchen}}\n", "did you mean 'room'"),
    ("steps: [sing a song]\n", "steps[0].command: 'sing a song'"),
    ("steps: [go to the attic]\n", "steps[0].command: 'go to the attic': unknown place"),
    ("faults: [{type: flood}]\nsteps: [go to the kitchen]\n", "faults[0].type: expected one of block_door"),
    ("faults: [{type: block_door, door: [kitchen, bedroom]}]\nsteps: [go to the kitchen]\n",
     "faults[0].door: no door between 'kitchen' and 'bedroom'"),
    ("faults: [{type: block_door, door: [kitchen, garage]}]\nsteps: [go to the kitchen]\n",
     "faults[0].door[1]: unknown room 'garage'"),
    ("faults: [{type: block_door}]\nsteps: [go to the kitchen]\n", "faults[0].door: missing required field"),
    ("faults: [{type: move_object, object: glass_9, to: table_e}]\nsteps: [go to the kitchen]\n",
     "faults[0].object: unknown object 'glass_9'"),
    ("faults: [{type: move_object, object: glass_1, to: table_e, at: [3, 0]}]\nsteps: [go to the kitchen]\n",
     "faults[0].at: 'glass_1' at [3.0, 0.0] does not fit on the top of 'table_e'"),
    ("faults: [{type: move_object, object: glass_1, to: table_e, before_step: 2}]\nsteps: [go to the kitchen]\n",
     "faults[0].before_step: there is no step 2"),
    ("faults: [{type: label_noise, prob: 1.5}]\nsteps: [go to the kitchen]\n",
     "faults[0].prob: expected a number in [0, 1]"),
    ("faults: [{type: nav_failure, rate: 0.2, steps: [4]}]\nsteps: [go to the kitchen]\n",
     "faults[0].steps[0]: there is no step 4"),
    ("faults: [{type: camera_dropout, from_s: 9, until_s: 3}]\nsteps: [go to the kitchen]\n",
     "faults[0].until_s: expected a time after from_s"),
    ("map: nowhere.json\nsteps: [go to the kitchen]\n", "map: no such map file"),
]


@pytest.mark.parametrize(("text", "message"), BAD, ids=[m for _, m in BAD])
def test_a_bad_mission_file_is_one_clear_message_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, message: str
) -> None:
    path = write(tmp_path, text, "bad.yaml")
    assert main(["mission", str(path)]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err.startswith(f"errand: {path}: ") and message in err, err
    assert "Traceback" not in err and err.count("\n") == 1


def test_a_missing_mission_file_is_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["mission", str(tmp_path / "none.yaml")]) == 2
    assert "no such mission file" in capsys.readouterr().err


def test_every_file_is_checked_before_any_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = write(tmp_path, "steps: [go to the kitchen]\n", "good.yaml")
    bad = write(tmp_path, "steps: [go to the attic]\n", "bad.yaml")
    assert main(["mission", str(good), str(bad)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "bad.yaml" in err  # nothing ran, nothing printed


def test_the_shipped_missions_load() -> None:
    files = sorted(Path(__file__).resolve().parents[2].joinpath("missions").glob("*.yaml"))
    kinds = {fault.kind for path in files for fault in load_mission(path).faults}
    assert kinds == {"block_door", "move_object", "label_noise", "nav_failure", "camera_dropout"}


# ---------------------------------------------------------------- checking


def test_checks_read_room_by_id_or_type_and_object_by_label_or_world_id() -> None:
    result = {"status": "success", "reason_code": "", "sim_time_s": 50.0, "grasp_ready": True,
              "found": {"object": "obj_6", "label": "glass", "support": "furn_8", "sim_time_s": 9.0}}
    truth = {"room": "hall", "room_type": "hallway", "found_world_object": "glass_1"}
    for expect in (Expectation(status="success", room="hall", object="glass", grasp_ready=True, max_sim_time_s=50),
                   Expectation(room="hallway", object="glass_1"), Expectation(object="obj_6")):
        assert all(c.ok for c in check_step(expect, result, truth)), expect
    bad = check_step(Expectation(status="failure", room="kitchen", object="cup", grasp_ready=False,
                                 max_sim_time_s=49.9, reason_code="unreachable"), result, truth)
    assert [c.field for c in bad if not c.ok] == ["status", "reason_code", "room", "object", "grasp_ready",
                                                   "max_sim_time_s"]
    assert bad[0].explain() == "status: expected 'failure', got 'success'"


def test_nothing_found_fails_an_object_expectation() -> None:
    result = {"status": "failure", "reason_code": "not_found", "sim_time_s": 5.0, "found": None}
    (check,) = check_step(Expectation(object="glass"), result, {"found_world_object": None})
    assert not check.ok and check.actual is None


# ---------------------------------------------------------------- fault wrappers


def detection(label: str, kind: str = "object") -> Detection:
    return Detection(label=label, confidence=0.9, kind=kind, position_m=(1.0, 1.0, 0.8), size_m=(0.1, 0.1, 0.1),
                     pixel_box=(0, 0, 1, 1), stamp_s=0.0, scores=((label, 0.9), ("cup", 0.05)))


class FixedDetector:
    def detect(self, frame: CameraFrame) -> list[Detection]:
        return [detection("glass"), detection("table", "furniture")]


def test_label_noise_flips_to_another_label_of_the_same_kind() -> None:
    labels = {"object": ["cup", "glass", "mug"], "furniture": ["desk", "table"]}
    noisy = NoisyDetector(FixedDetector(), LabelNoise(prob=1.0), labels=labels, rng=np.random.default_rng(0),
                          sink=lambda *a: None)
    out = noisy.detect(frame())
    assert out[0].label in {"cup", "mug"} and out[0].confidence == 0.9 and out[0].scores[0][0] == out[0].label
    assert out[1].label == "table"  # furniture is left alone unless asked
    quiet = NoisyDetector(FixedDetector(), LabelNoise(prob=0.0, kinds=("object", "furniture")), labels=labels,
                          rng=np.random.default_rng(0), sink=lambda *a: None)
    assert [d.label for d in quiet.detect(frame())] == ["glass", "table"]


def frame(stamp_s: float = 0.0) -> CameraFrame:
    return CameraFrame(rgb=np.full((4, 4, 3), 200, np.uint8), depth_m=np.ones((4, 4), np.float32),
                       instances=np.ones((4, 4), np.int32), fx=2.0, fy=2.0, cx=1.5, cy=1.5,
                       camera_to_world=np.eye(4), stamp_s=stamp_s)


class ClockedCamera:
    def __init__(self, clock: ManualClock) -> None:
        self.clock = clock
        self.renders = 0

    def capture(self) -> CameraFrame:
        self.renders += 1
        return frame(self.clock.now_s)


def test_camera_dropout_freezes_or_blanks_frames_in_its_window_only() -> None:
    clock = ManualClock()
    events: list[tuple[str, str, str]] = []
    stale = DroppingCamera(ClockedCamera(clock), CameraDropout(from_s=1.0, until_s=2.0), clock=clock,
                           rng=np.random.default_rng(0), sink=lambda *e: events.append(e))
    first = stale.capture()
    clock.advance(1.5)
    assert stale.capture() is first  # frozen: the last good frame again
    clock.advance(1.0)
    assert stale.capture().stamp_s == pytest.approx(2.5)
    assert stale.dropped == 1 and [e[2] for e in events] == ["camera: dropping 100% of the frames (stale)",
                                                             "camera: frames flow again"]
    blank = DroppingCamera(ClockedCamera(clock), CameraDropout(mode="blank"), clock=clock,
                           rng=np.random.default_rng(0), sink=lambda *e: None)
    dropped = blank.capture()
    assert not dropped.depth_m.any() and not dropped.rgb.any() and not dropped.instances.any()
    assert dropped.stamp_s == pytest.approx(clock.now_s)


def test_nav_failure_aborts_the_goal_after_its_delay_and_stops_the_base() -> None:
    base = FakeBase(Pose2D(0.0, 0.0, 0.0), speed_mps=1.0)
    sim = FakeSim(base)
    events: list[tuple[str, str, str]] = []
    flaky = FlakyBase(base, NavFailureRate(rate=1.0, after_s=(1.0, 1.0)), clock=sim, rng=np.random.default_rng(0),
                      sink=lambda *e: events.append(e))
    goal = flaky.follow(Path2D(((0.0, 0.0), (5.0, 0.0))), 0.0)
    for _ in range(5):
        sim.advance(0.1)
    assert goal.status is GoalStatus.ACTIVE
    for _ in range(6):
        sim.advance(0.1)
    assert goal.status is GoalStatus.FAILED and goal.failure is NavFailure.TIMEOUT
    assert base.goal.cancelled and base.pose().x_m == pytest.approx(1.0, abs=0.11)  # stopped where it was
    flaky.follow(Path2D(((1.0, 0.0), (5.0, 0.0))), 0.0)
    assert [e[1] for e in events] == ["fault", "robot"]  # the abort, then the replan after it
    steady = FlakyBase(base, NavFailureRate(rate=0.0), clock=sim, rng=np.random.default_rng(0), sink=lambda *e: None)
    assert steady.follow(Path2D(((1.0, 0.0), (2.0, 0.0))), 0.0) is base.goal  # untouched


# ---------------------------------------------------------------- the obstacle layer


def corridor_grid(gaps_y: tuple[float, ...]) -> OccupancyGrid:
    """A 6 x 4 m box split by a wall at x = 3 with 1 m gaps centred at ``gaps_y``."""
    occ = np.zeros((int(4.0 / RES), int(6.0 / RES)), dtype=bool)
    occ[:2, :] = occ[-2:, :] = True
    occ[:, :2] = occ[:, -2:] = True
    ys = (np.arange(occ.shape[0]) + 0.5) * RES
    wall = np.ones_like(ys, dtype=bool)
    for gap in gaps_y:
        wall &= np.abs(ys - gap) > 0.5
    occ[wall, 59:61] = True
    return OccupancyGrid(occupied=occ, resolution_m=RES)


def test_a_marked_obstacle_sends_the_path_through_the_other_gap() -> None:
    planner = GridPlanner(Costmap.from_grid(corridor_grid((1.0, 3.0))))
    start, goal = Pose2D(1.0, 1.0, 0.0), Pose2D(5.0, 1.0, 0.0)
    direct = planner.plan(start, goal)
    assert max(y for _, y in direct.path.waypoints) < 1.5
    planner.mark_obstacle(3.0, 1.0, 0.15)
    around = planner.plan(start, goal)
    assert around.ok and max(y for _, y in around.path.waypoints) > 2.5
    assert around.cost > direct.cost and len(planner.marked) == 1
    planner.clear_obstacles()
    assert planner.plan(start, goal).cost == pytest.approx(direct.cost) and planner.marked == []


def test_the_obstacle_ahead_is_just_beyond_the_bumper_along_the_path() -> None:
    path = Path2D(((1.0, 1.0), (2.0, 1.0), (2.0, 3.0)))
    assert obstacle_ahead(path, Pose2D(1.5, 1.0, 0.0)) == pytest.approx((1.9, 1.0))
    assert obstacle_ahead(path, Pose2D(1.5, 1.05, 0.0)) == pytest.approx((1.9, 1.0), abs=0.02)  # a little off it
    x, y = obstacle_ahead(path, Pose2D(1.9, 1.0, 0.0))  # round the corner: towards the point 0.3 m on
    assert math.hypot(x - 1.9, y - 1.0) == pytest.approx(0.4) and y > 1.2
    assert obstacle_ahead(path, Pose2D(2.0, 2.9, 0.0)) is None  # at the end: nothing ahead to mark


def navigate_services(base: FakeBase, planner: GridPlanner) -> Services:
    room = Place(kind="room", id="east", type="office", rect=Rect(3.5, 0.5, 5.5, 1.5))
    return Services(clock=ManualClock(), base=base, planner=planner, goal_poses=FakeGoalPoses(),
                    places=FakePlaces({"east": room}), user_pose=Pose2D(0, 0, 0))


def drive(base: FakeBase, planner: GridPlanner) -> tuple[Status, NavigateTo]:
    py_trees.blackboard.Blackboard.set(keys.NAV_GOAL, Pose2D(5.0, 1.0, 0.0))
    node = NavigateTo(replans=1)
    node.setup(services=navigate_services(base, planner))
    outcome = TickRunner(root=node, sim=FakeSim(base), max_sim_time_s=30.0).run()
    return outcome.status, node


def test_stuck_at_a_blocked_gap_replans_through_the_other_one() -> None:
    planner = GridPlanner(Costmap.from_grid(corridor_grid((1.0, 3.0))))
    base = FakeBase(Pose2D(1.0, 1.0, 0.0), stuck_after_m=[1.6])  # stopped 0.4 m short of the gap
    status, node = drive(base, planner)
    assert status == Status.SUCCESS and len(base.goals) == 2
    (mark,) = planner.marked
    assert (mark.x_m, mark.y_m) == pytest.approx((3.0, 1.0), abs=0.01)
    assert max(y for _, y in base.goals[1].path.waypoints) > 2.5  # the second path takes the upper gap


def test_stuck_at_the_only_gap_is_reported_unreachable() -> None:
    planner = GridPlanner(Costmap.from_grid(corridor_grid((1.0,))))
    base = FakeBase(Pose2D(1.0, 1.0, 0.0), stuck_after_m=[1.6])
    status, node = drive(base, planner)
    assert status == Status.FAILURE and len(base.goals) == 1
    failure = py_trees.blackboard.Blackboard.storage[keys.MISSION_FAILURE]
    assert isinstance(failure, MissionFailure) and failure.code == "unreachable"
    assert "blocked at (3.00, 1.00)" in failure.message


# ---------------------------------------------------------------- end to end (MuJoCo, oracle detector)


@pytest.mark.slow
def test_world_faults_move_an_object_and_fill_doorways_but_never_onto_the_robot() -> None:
    from types import SimpleNamespace

    from sim.faults import FaultError, block_door, find_door, move_object
    from sim.session import MujocoSession
    from sim.world_file import load_world

    session = MujocoSession(load_world("seed_apartment"))
    placed = move_object(session, "glass_1", "counter_1", at_m=(0.7, 0.15))
    session.advance(1.0)
    x, y, z = session.data.xpos[session.model.body("glass_1").id]
    assert math.dist((x, y), placed.position_m[:2]) < 0.01 and z == pytest.approx(0.9, abs=0.01)

    kitchen = find_door(session.world, ("hall", "kitchen"))
    in_the_way = SimpleNamespace(model=session.model, data=session.data, world=session.world,
                                 base=FakeBase(Pose2D(4.2, 3.6, 0.0)))  # in the doorway, beside its centre
    assert block_door(in_the_way, kitchen) is None  # not onto the robot: tried again later
    assert block_door(session, kitchen) == "blocker_0"
    bx, by, bz = session.data.mocap_pos[session.model.body("blocker_0").mocapid[0]]
    assert (bx, by) == pytest.approx(kitchen.center_m) and bz > 0
    assert block_door(session, find_door(session.world, ("hall", "office"))) == "blocker_1"
    with pytest.raises(FaultError, match="every door blocker is in use"):
        block_door(session, find_door(session.world, ("hall", "bedroom")))


@pytest.mark.slow
def test_door_blocked_mission_reports_unreachable_and_a_wrong_expectation_fails(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write(tmp_path, """\
world: seed_apartment
faults:
  - {type: block_door, door: [kitchen, hall], at_s: 0}
steps:
  - command: go to the kitchen
    expect: {reason_code: unreachable, room: hall, max_sim_time_s: 60}
  - command: go to the kitchen
    expect: {status: success}
""", "blocked.yaml")
    report_path, dumps = tmp_path / "report.json", tmp_path / "dumps"
    assert main(["mission", str(path), "--report", str(report_path), "--dump-dir", str(dumps), "--quiet"]) == 1
    out = capsys.readouterr().out
    assert "step 1  PASSED" in out and "step 2  FAILED" in out
    assert "FAILED " + str(path) + "::step_2 - status: expected 'success', got 'failure'" in out
    assert "1 failed, 1 passed in" in out
    report = json.loads(report_path.read_text())
    assert report["schema"] == "errand/mission-report/v1" and report["counts"]["failed"] == 1
    first, second = report["missions"][0]["steps"]
    assert first["result"]["reason_code"] == "unreachable" and "blocked at" in first["result"]["reason"]
    assert [e["source"] for e in first["fault_events"]] == ["fault", "robot"]  # blocked; stuck and marked
    assert second["result"]["sim_time_s"] < 1.0  # the obstacle is remembered: no second drive into it
    events = [json.loads(line) for line in (dumps / "step_1" / "faults.jsonl").read_text().splitlines()]
    assert "obstacle marked" in events[-1]["message"]
    assert (dumps / "step_1" / "events.jsonl").is_file() and (dumps / "step_2" / "result.json").is_file()


@pytest.mark.slow
def test_a_step_that_raises_is_an_error_and_the_rest_of_its_mission_is_skipped(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import executive.execute

    def broken(*args: object, **kwargs: object) -> None:
        raise RuntimeError("a bug in the executive")

    monkeypatch.setattr(executive.execute, "run_mission", broken)
    path = write(tmp_path, "steps: [go to the kitchen, go to the office]\n", "broken.yaml")
    report_path = tmp_path / "report.json"
    assert main(["mission", str(path), "--report", str(report_path), "--quiet"]) == 1
    out = capsys.readouterr().out
    assert "step 1  ERROR" in out and "step 2  SKIPPED" in out and "RuntimeError: a bug in the executive" in out
    assert "1 error, 1 skipped in" in out
    steps = json.loads(report_path.read_text())["missions"][0]["steps"]
    assert [s["verdict"] for s in steps] == ["ERROR", "SKIPPED"] and "Traceback" in steps[0]["error"]

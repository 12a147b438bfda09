"""End to end: the real CLI against the MuJoCo backend (marked slow; CI runs them)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from executive.cli import main
from sim.world_file import embedded_world_names, load_world

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, dict]:
    code = main(["run", *argv, "--json"])
    out = capsys.readouterr().out
    return code, json.loads(out)


def errand(*argv: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "executive.cli", *argv],
        cwd=REPO,
        input=stdin,
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.mark.parametrize("world_name", embedded_world_names())
def test_reaches_every_room_collision_free(world_name: str, capsys: pytest.CaptureFixture[str]) -> None:
    world = load_world(world_name)
    for room in world.rooms:
        code, result = run_json(capsys, f"go to the {room.id}", "--world", world_name)
        x, y, _ = result["final_pose"]
        assert code == 0, (room.id, result["reason"])
        assert result["status"] == "success"
        assert room.rect.contains(x, y, margin_m=0.2), (room.id, x, y)
        assert result["room"] == room.id
        assert result["collision_steps"] == 0, room.id
        assert result["path_length_m"] > 0 or room.rect.contains(world.robot_start.x_m, world.robot_start.y_m)


def test_goes_beside_furniture_facing_it(capsys: pytest.CaptureFixture[str]) -> None:
    world = load_world("seed_apartment")
    table = world.furniture_by_id("table_a")
    code, result = run_json(capsys, "go to table_a")
    assert code == 0, result["reason"]
    x, y, yaw = result["final_pose"]
    import math

    distance = math.hypot(table.pose.x_m - x, table.pose.y_m - y)
    assert distance < max(table.size_m[:2]) / 2 + 0.7
    bearing = math.atan2(table.pose.y_m - y, table.pose.x_m - x)
    assert abs(math.remainder(bearing - yaw, math.tau)) < math.radians(50)
    assert result["collision_steps"] == 0


def test_same_seed_same_event_log(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    logs = []
    for run in ("a", "b"):
        code = main(["run", "go to the kitchen", "--seed", "3", "--quiet", "--dump-dir", str(tmp_path / run)])
        assert code == 0
        logs.append((tmp_path / run / "events.jsonl").read_text())
    assert logs[0] == logs[1]
    assert len(logs[0].splitlines()) >= 6
    capsys.readouterr()


def test_dump_dir_has_tree_snapshots_and_events(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "go to the office", "--quiet", "--dump-dir", str(tmp_path)]) == 0
    capsys.readouterr()
    svg = (tmp_path / "tree.svg").read_text()
    assert "<svg" in svg and "#9be59b" in svg  # success fill
    snapshots = (tmp_path / "snapshots.txt").read_text()
    assert "--- tick 1 " in snapshots
    events = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert {"tick", "sim_time_s", "behaviour", "old_status", "new_status", "message"} <= set(events[0])
    # the mission ends in SUCCESS; the mapper beside it is stopped (INVALID) when it does
    finished = [e for e in events if e["new_status"] != "INVALID"]
    assert finished[-1]["new_status"] == "SUCCESS"


BAD_WORLD = """schema: errand/world/v1
name: broken
rooms:
  - {id: kitchen, type: kitchen, rect: [0, 0, 4, 4]}
furniture:
  - {id: t1, type: tabel, room: kitchen, pose: [2, 2, 0], size: [1, 1, 0.75]}
objects: []
robot: {start: [1, 1, 0]}
"""

SEALED_ROOM = """schema: errand/world/v1
name: sealed
rooms:
  - {id: hall, type: hallway, rect: [0, 0, 4, 3]}
  - {id: closet, type: bedroom, rect: [4, 0, 7, 3]}
doors: []
robot: {start: [1.5, 1.5, 0]}
"""

# The office is reachable, but the desk in its corner is boxed in by two shelves.
BOXED_DESK = """schema: errand/world/v1
name: boxed
rooms:
  - {id: hall, type: hallway, rect: [0, 0, 2, 6]}
  - {id: office, type: office, rect: [2, 0, 8, 6]}
doors:
  - {rooms: [hall, office], center: [2, 4.5], width: 0.9}
furniture:
  - {id: desk_1, type: desk, room: office, pose: [2.65, 0.45, 0], size: [1.0, 0.7, 0.75]}
  - {id: shelf_1, type: shelf, room: office, pose: [3.35, 0.7, 0], size: [0.4, 1.2, 1.0]}
  - {id: shelf_2, type: shelf, room: office, pose: [2.625, 1.0, 0], size: [0.95, 0.4, 1.0]}
robot: {start: [1.0, 1.0, 0]}
"""


def test_bad_world_file_is_exit_2_with_the_field(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text(BAD_WORLD)
    proc = errand("run", "go to the kitchen", "--world", str(path))
    assert proc.returncode == 2
    assert "furniture[0].type" in proc.stderr and "table" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_unknown_room_is_exit_2_with_a_suggestion() -> None:
    proc = errand("run", "go to the kichen")
    assert proc.returncode == 2
    assert "kitchen" in proc.stderr and "Traceback" not in proc.stderr


def test_not_understood_is_exit_2() -> None:
    proc = errand("run", "sing me a song", "--json")
    assert proc.returncode == 2
    assert json.loads(proc.stdout)["error"]["code"] == "UNKNOWN_ACTION"


def test_a_room_the_robot_cannot_enter_is_a_bad_world(tmp_path: Path) -> None:
    path = tmp_path / "sealed.yaml"
    path.write_text(SEALED_ROOM)
    proc = errand("run", "go to the closet", "--world", str(path))
    assert proc.returncode == 2
    assert "rooms[1]" in proc.stderr and "no door" in proc.stderr and "Traceback" not in proc.stderr


def test_unreachable_furniture_fails_with_exit_1_and_a_reason(tmp_path: Path) -> None:
    path = tmp_path / "boxed.yaml"
    path.write_text(BOXED_DESK)
    proc = errand("run", "go to the desk", "--world", str(path), "--places", "world", "--json")
    assert proc.returncode == 1, proc.stderr
    result = json.loads(proc.stdout)
    assert result["status"] == "failure" and result["reason_code"] == "no_goal_pose"
    assert "desk_1" in result["reason"] and "Traceback" not in proc.stderr


def test_missing_graphviz_is_named(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "executive.cli", "tree", "go to the kitchen", "--format", "svg", "-o", str(tmp_path / "t.svg")],
        cwd=REPO,
        capture_output=True,
        text=True,
        env={"PATH": str(tmp_path), "PYTHONPATH": str(REPO)},
    )
    assert proc.returncode == 2
    assert "graphviz" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "t.svg").exists()


def test_tree_renders_without_a_simulator(tmp_path: Path) -> None:
    proc = errand("tree", "go to the kitchen and then the office", "--format", "png", "-o", str(tmp_path / "t.png"))
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "t.png").read_bytes().startswith(b"\x89PNG")
    text = errand("tree", "go to the kitchen").stdout
    assert "Go to kitchen" in text and "Drive to kitchen" in text


def test_world_list_and_show() -> None:
    listing = errand("world", "list").stdout
    assert "seed_apartment" in listing and "large_house" in listing
    shown = errand("world", "show", "seed_apartment").stdout
    assert "schema: errand/world/v1" in shown


def test_map_writes_nav2_files(tmp_path: Path) -> None:
    proc = errand("map", "-o", str(tmp_path / "map.json"), "--png", str(tmp_path / "map.png"))
    assert proc.returncode == 0, proc.stderr
    yaml_text = (tmp_path / "map.yaml").read_text()
    assert "resolution: 0.05" in yaml_text and "map.pgm" in yaml_text
    assert (tmp_path / "map.pgm").read_bytes().startswith(b"P5")
    doc = json.loads((tmp_path / "map.json").read_text())
    assert doc["schema"] == "errand/semantic-map/v1" and doc["occupancy"] == "map.yaml"


@pytest.mark.parametrize("command", ["Go to the kitchen and bring a glass", "Bring me a glass", "I am thirsty"])
def test_seed_fetches_end_grasp_ready_and_back_at_the_user(command: str, tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str]) -> None:
    code, result = run_json(capsys, command, "--dump-dir", str(tmp_path))
    assert code == 0, result["reason"]
    assert result["grasp_ready"] is True and result["gripper_to_object_m"] < 0.2
    assert result["found"] is not None and result["visited"][-1] == result["found"]["support"]
    user = load_world("seed_apartment").user_pose
    x, y, _ = result["final_pose"]
    import math

    assert math.hypot(x - user.x_m, y - user.y_m) < 0.3
    assert result["collision_steps"] == 0
    snapshots = (tmp_path / "snapshots.txt").read_text()
    for subtree in ("Search for", "Grasp-ready", "Return to the user"):
        assert subtree in snapshots


def test_an_object_nowhere_fails_with_every_surface_inspected(capsys: pytest.CaptureFixture[str]) -> None:
    code, result = run_json(capsys, "find the banana")  # seed_apartment holds no banana
    assert code == 1 and result["reason_code"] == "not_found"
    assert len(result["visited"]) >= 15 and all(fid in result["reason"] for fid in result["visited"])


def test_a_fetch_on_world_places_is_bad_input_not_a_traceback() -> None:
    proc = errand("run", "bring me a glass", "--places", "world")
    assert proc.returncode == 2
    assert "semantic map" in proc.stderr and "Traceback" not in proc.stderr

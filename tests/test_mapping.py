"""Exploration and maps end to end: `errand map`, `errand run --map`, refused maps (slow)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from executive.cli import main
from sim.map_scoring import score_map, true_object_positions
from sim.world_file import load_world

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def seed_map(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, object]:
    """One oracle exploration of seed_apartment through the CLI, shared by the tests below."""
    folder = tmp_path_factory.mktemp("map")
    assert main(["map", "-o", str(folder / "map.json"), "--png", str(folder / "map.png"),
                 "--detector", "oracle", "--quiet"]) == 0
    return folder / "map.json", load_world("seed_apartment")


def test_map_command_writes_a_loadable_map_and_a_png(seed_map: tuple[Path, object]) -> None:
    from perception.semantic_map_io import load_semantic_map

    path, _ = seed_map
    smap, grid = load_semantic_map(path)
    assert (path.parent / "map.yaml").is_file() and (path.parent / "map.pgm").is_file()
    assert (path.parent / "map.png").read_bytes().startswith(b"\x89PNG")
    assert len(smap.rooms) == 6 and len(smap.furniture) >= 20 and grid.resolution_m == 0.05


def test_exploration_finds_every_room_and_most_furniture(seed_map: tuple[Path, object]) -> None:
    path, world = seed_map
    doc = json.loads(path.read_text())
    from sim.session import MujocoSession

    sim = MujocoSession(world, seed=0)  # the objects rest where they settle: same seed, same place
    score = score_map(world, doc, object_positions=true_object_positions(sim.model, sim.data, world))
    assert score.room_label_accuracy == 1.0, score.as_json()["rooms"]
    assert score.min_room_iou >= 0.7
    assert score.furniture_recall >= 0.8, score.missed_furniture
    assert score.object_recall >= 0.85, score.missed_objects


def test_go_to_the_kitchen_ends_in_the_mapped_kitchen(seed_map: tuple[Path, object],
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    from perception.map_places import point_in_polygon

    path, world = seed_map
    code = main(["run", "go to the kitchen", "--map", str(path), "--detector", "oracle", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0, result["reason"]
    x, y, _ = result["final_pose"]
    kitchen = [r for r in json.loads(path.read_text())["rooms"] if r["label"] == "kitchen"]
    assert len(kitchen) == 1 and point_in_polygon(x, y, [tuple(p) for p in kitchen[0]["polygon"]])
    assert world.room("kitchen").rect.contains(x, y, margin_m=0.2)  # type: ignore[attr-defined]


def test_a_map_of_another_house_is_refused(seed_map: tuple[Path, object], capsys: pytest.CaptureFixture[str]) -> None:
    path, _ = seed_map
    code = main(["run", "go to the kitchen", "--world", "large_house", "--map", str(path), "--detector", "oracle"])
    err = capsys.readouterr().err
    assert code == 2 and "another house" in err and "Traceback" not in err


def test_a_corrupt_map_is_refused_naming_the_field(seed_map: tuple[Path, object], tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    path, _ = seed_map
    doc = json.loads(path.read_text())
    doc["furniture"][2]["pose"] = [1.0, 2.0]
    bad = tmp_path / "map.json"
    bad.write_text(json.dumps(doc))
    for name in ("map.yaml", "map.pgm"):
        (tmp_path / name).write_bytes((path.parent / name).read_bytes())
    code = main(["run", "go to the kitchen", "--map", str(bad), "--detector", "oracle"])
    err = capsys.readouterr().err
    assert code == 2 and "furniture[2].pose" in err and "expected 3 numbers" in err


def test_world_ids_are_translated_to_mapped_furniture(seed_map: tuple[Path, object],
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    path, world = seed_map
    code = main(["run", "go to table_a", "--map", str(path), "--detector", "oracle", "--json"])
    result = json.loads(capsys.readouterr().out)
    table = world.furniture_by_id("table_a")  # type: ignore[attr-defined]
    x, y, _ = result["final_pose"]
    assert code == 0 and math.hypot(table.pose.x_m - x, table.pose.y_m - y) < 1.4

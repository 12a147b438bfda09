"""errand/semantic-map/v1 on disk: round trip, validation, another house refused."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from executive.messages import OccupancyGrid
from perception.semantic_map import SemanticMap
from perception.semantic_map_io import (
    ForeignMapError,
    SemanticMapError,
    check_same_house,
    load_semantic_map,
    save_semantic_map,
)
from perception.surface_memory import SurfaceMemory
from tests.perception.test_surface_memory import FakeKnowledge
from tests.perception.world_truth import all_detections, world_and_grid


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, SemanticMap, OccupancyGrid]:
    world, grid = world_and_grid("seed_apartment")
    smap = SemanticMap(memory=SurfaceMemory(FakeKnowledge()))
    smap.integrate(all_detections(world), now_s=1.5)
    smap.update_rooms(grid)
    path = tmp_path_factory.mktemp("map") / "house.json"
    save_semantic_map(smap, path, grid=grid)
    return path, smap, grid


def test_round_trip(saved: tuple[Path, SemanticMap, OccupancyGrid]) -> None:
    path, smap, grid = saved
    assert {p.name for p in path.parent.iterdir()} == {"house.json", "house.yaml", "house.pgm"}
    doc = json.loads(path.read_text())
    assert doc["schema"] == "errand/semantic-map/v1" and doc["occupancy"] == "house.yaml"
    assert set(doc["furniture"][0]) >= {"id", "label", "confidence", "room", "pose", "size", "seen", "semantic_vector"}
    assert set(doc["objects"][0]) >= {"id", "label", "confidence", "on", "position", "first_seen_s", "last_seen_s", "seen"}
    assert set(doc["rooms"][0]) >= {"id", "label", "confidence", "polygon", "mbr"}
    loaded, loaded_grid = load_semantic_map(path, memory=SurfaceMemory(FakeKnowledge()))
    assert loaded.to_json(occupancy="house.yaml") == doc
    assert np.array_equal(loaded_grid.occupied, grid.occupied)
    # New sightings continue the id sequence.
    res = loaded.integrate(all_detections(world_and_grid("seed_apartment")[0])[:1], now_s=9.0)
    assert res.created == ()


def break_file(path: Path, tmp_path: Path, edit) -> Path:  # type: ignore[no-untyped-def]
    doc = json.loads(path.read_text())
    edit(doc)
    bad = tmp_path / "house.json"
    bad.write_text(json.dumps(doc))
    for suffix in (".yaml", ".pgm"):
        (tmp_path / f"house{suffix}").write_bytes(path.with_suffix(suffix).read_bytes())
    return bad


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda d: d.update(schema="errand/world/v1"), "schema"),
        (lambda d: d["furniture"][2].update(pose=[1.0, 2.0]), "furniture[2].pose"),
        (lambda d: d["objects"][3].update(on="furn_99"), "objects[3].on"),
        (lambda d: d["objects"][0].update(confidence="high"), "objects[0].confidence"),
        (lambda d: d["rooms"][1]["mbr"].pop("yaw"), "rooms[1].mbr"),
        (lambda d: d["furniture"][0].update(seen=-1), "furniture[0].seen"),
        (lambda d: d.pop("objects"), ""),
        (lambda d: d.update(occupancy="missing.yaml"), "occupancy"),
    ],
)
def test_bad_files_name_the_field(saved, tmp_path: Path, edit, field: str) -> None:  # type: ignore[no-untyped-def]
    bad = break_file(saved[0], tmp_path, edit)
    with pytest.raises(SemanticMapError) as info:
        load_semantic_map(bad)
    assert info.value.field == field and str(bad) in str(info.value)


def test_not_json_is_reported(tmp_path: Path) -> None:
    bad = tmp_path / "x.json"
    bad.write_text("{not json")
    with pytest.raises(SemanticMapError, match="not valid JSON"):
        load_semantic_map(bad)


def test_another_house_is_refused_and_moved_small_things_are_fine(saved) -> None:  # type: ignore[no-untyped-def]
    _, _, grid = saved
    _, other = world_and_grid("large_house")
    with pytest.raises(ForeignMapError, match="another house"):
        check_same_house(other, grid)
    moved = grid.occupied.copy()
    rows, cols = grid.world_to_cell(2.3, 3.0)  # table_d moved 0.6 m east
    moved[rows - 8 : rows + 8, cols - 12 : cols + 12] = False
    moved[rows - 8 : rows + 8, cols : cols + 24] = True
    with pytest.raises(ForeignMapError, match="changed"):
        check_same_house(OccupancyGrid(moved, grid.resolution_m, grid.origin_m), grid)
    assert check_same_house(grid, grid) == 1.0
    nudged = np.roll(grid.occupied, 1, axis=1)  # a 5 cm nudge (a chair pushed in) is not a new house
    assert check_same_house(OccupancyGrid(nudged, grid.resolution_m, grid.origin_m), grid) > 0.5

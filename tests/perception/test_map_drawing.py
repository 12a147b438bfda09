"""The map PNG draws from a semantic map document."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from executive.map_output import write_map_outputs
from perception.map_drawing import draw_semantic_map
from perception.semantic_map import SemanticMap
from tests.perception.world_truth import all_detections, world_and_grid


def test_png_of_a_mapped_house(tmp_path: Path) -> None:
    world, grid = world_and_grid("seed_apartment")
    smap = SemanticMap()
    smap.integrate(all_detections(world), now_s=0.0)
    smap.update_rooms(grid)
    png = draw_semantic_map(grid, smap.to_json(), path_xy=[(5.0, 1.5), (5.0, 6.0), (8.0, 6.0)], title="seed")
    image = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)
    assert image is not None and image.shape[0] > 400 and image.shape[1] > 400
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 50  # tinted rooms, labels, dots


def test_write_map_outputs_without_perception(tmp_path: Path) -> None:
    _, grid = world_and_grid("seed_apartment")
    written = write_map_outputs(grid, json_path=tmp_path / "map.json", png_path=tmp_path / "map.png")
    assert {p.name for p in written} == {"map.json", "map.yaml", "map.pgm", "map.png"}
    doc = json.loads((tmp_path / "map.json").read_text())
    assert len(doc["rooms"]) == 6 and sum(r["label"] == "hallway" for r in doc["rooms"]) == 1

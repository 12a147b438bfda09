"""Writing what ``errand map`` produces: the Nav2 map, the semantic map JSON, a PNG."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from executive.atomic import write_bytes_atomic, write_text_atomic
from executive.messages import OccupancyGrid

SEMANTIC_MAP_SCHEMA = "errand/semantic-map/v1"


def write_map_outputs(grid: OccupancyGrid, *, json_path: Path, png_path: Path | None = None) -> list[Path]:
    """``map.yaml``/``map.pgm`` beside the semantic map JSON (rooms, furniture, objects: what is known)."""
    from perception.occupancy.map_io import save_nav2_map

    yaml_path = json_path.with_suffix(".yaml")
    save_nav2_map(grid, yaml_path)
    doc = {
        "schema": SEMANTIC_MAP_SCHEMA,
        "occupancy": yaml_path.name,
        # Rooms, furniture and objects come from the robot's own perception (a later issue);
        # the geometric map alone knows none of them.
        "rooms": [],
        "furniture": [],
        "objects": [],
    }
    write_text_atomic(json_path, json.dumps(doc, indent=2) + "\n")
    written = [json_path, yaml_path, yaml_path.with_suffix(".pgm")]
    if png_path is not None:
        write_bytes_atomic(png_path, grid_png(grid))
        written.append(png_path)
    return written


def grid_png(grid: OccupancyGrid, scale: int = 2) -> bytes:
    import cv2

    image = np.where(grid.occupied, 0, 254).astype(np.uint8)
    if grid.unknown is not None:
        image[grid.unknown] = 205
    image = np.flipud(image)  # row 0 is the lowest y; images put the top first
    image = np.kron(image, np.ones((scale, scale), dtype=np.uint8))
    ok, encoded = cv2.imencode(".png", image)
    if not ok:
        raise RuntimeError("could not encode the map as PNG")
    return encoded.tobytes()

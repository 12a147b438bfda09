"""Writing what ``errand map`` produces: the Nav2 map, the semantic map JSON, a PNG."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from executive.atomic import write_bytes_atomic
from executive.messages import OccupancyGrid
from executive.protocols import Knowledge

if TYPE_CHECKING:
    from perception.semantic_map import SemanticMap

SEMANTIC_MAP_SCHEMA = "errand/semantic-map/v1"


def write_map_outputs(
    grid: OccupancyGrid,
    *,
    json_path: Path,
    png_path: Path | None = None,
    semantic_map: SemanticMap | None = None,
    knowledge: Knowledge | None = None,
    path_xy: Sequence[Sequence[float]] | None = None,
    title: str | None = None,
) -> list[Path]:
    """``map.yaml``/``map.pgm`` beside the semantic map JSON, and optionally the PNG.

    Without ``semantic_map`` the map holds the rooms segmented from the grid (labelled by
    shape only) and no furniture or objects. Rooms are (re)segmented and labelled here.
    """
    from perception.map_drawing import draw_semantic_map
    from perception.semantic_map import SemanticMap
    from perception.semantic_map_io import save_semantic_map

    smap = semantic_map if semantic_map is not None else SemanticMap()
    smap.update_rooms(grid, knowledge)
    written = save_semantic_map(smap, json_path, grid=grid)
    if png_path is not None:
        png = draw_semantic_map(grid, smap.to_json(), path_xy=path_xy, title=title)
        write_bytes_atomic(png_path, png)
        written.append(Path(png_path))
    return written


def grid_png(grid: OccupancyGrid, scale: int = 2) -> bytes:
    import cv2
    import numpy as np

    image = np.where(grid.occupied, 0, 254).astype(np.uint8)
    if grid.unknown is not None:
        image[grid.unknown] = 205
    image = np.flipud(image)  # row 0 is the lowest y; images put the top first
    image = np.kron(image, np.ones((scale, scale), dtype=np.uint8))
    ok, encoded = cv2.imencode(".png", image)
    if not ok:
        raise RuntimeError("could not encode the map as PNG")
    return encoded.tobytes()

"""Detections an oracle detector would produce from a world file's ground truth (tests only)."""

from __future__ import annotations

import numpy as np

from executive.messages import Detection, OccupancyGrid
from sim.world_file import World, furniture_rect, object_rest_position_m

OBJECT_SIZE_M = (0.08, 0.08, 0.08)


def furniture_detection(world: World, index: int, *, stamp_s: float = 0.0, confidence: float = 0.95) -> Detection:
    item = world.furniture[index]
    rect = furniture_rect(item)
    height = item.size_m[2]
    cx, cy = rect.center
    return Detection(
        label=item.type, confidence=confidence, kind="furniture",
        position_m=(cx, cy, height / 2.0), size_m=(rect.width_m, rect.height_m, height),
        pixel_box=(0, 0, 10, 10), stamp_s=stamp_s,
    )


def object_detection(
    world: World, index: int, *, stamp_s: float = 0.0, confidence: float = 0.9,
    label: str | None = None, noise_m: float = 0.0, rng: np.random.Generator | None = None,
) -> Detection:
    obj = world.objects[index]
    x, y, z = object_rest_position_m(world, obj)
    if noise_m > 0.0:
        assert rng is not None
        x, y = x + rng.normal(0, noise_m), y + rng.normal(0, noise_m)
    return Detection(
        label=label or obj.type, confidence=confidence, kind="object",
        position_m=(x, y, z + OBJECT_SIZE_M[2] / 2.0), size_m=OBJECT_SIZE_M,
        pixel_box=(0, 0, 5, 5), stamp_s=stamp_s,
    )


def all_detections(world: World, *, stamp_s: float = 0.0) -> list[Detection]:
    return [furniture_detection(world, i, stamp_s=stamp_s) for i in range(len(world.furniture))] + [
        object_detection(world, i, stamp_s=stamp_s) for i in range(len(world.objects))
    ]


_GRIDS: dict[str, tuple[World, OccupancyGrid]] = {}


def world_and_grid(name: str) -> tuple[World, OccupancyGrid]:
    """An embedded world and its ray-cast grid (0.05 m), built once per test process."""
    if name not in _GRIDS:
        from sim.session import MujocoSession
        from sim.world_file import load_world

        world = load_world(name)
        _GRIDS[name] = (world, MujocoSession(world, seed=0).occupancy_grid(0.05))
    return _GRIDS[name]

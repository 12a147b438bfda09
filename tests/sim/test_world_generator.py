"""The random house generator: valid, deterministic, varied and fair for a 0.55 m robot."""

from __future__ import annotations

import copy
import functools
import math

import pytest
import yaml

from sim.world_file import parse_world, parse_world_text, shared_wall
from sim.world_generator import generate_world

SEEDS = range(20)


def _rooms(seed: int) -> int:
    return 4 + seed % 9


@functools.cache
def _cached(seed: int) -> dict:
    return generate_world(seed, rooms=_rooms(seed))


def _generated(seed: int) -> dict:
    return copy.deepcopy(_cached(seed))


@pytest.mark.parametrize("seed", SEEDS)
def test_generated_worlds_validate(seed: int) -> None:
    data = _generated(seed)
    world = parse_world(data, file=f"generated_{seed}.yaml", source=f"generated:{seed}")
    assert len(world.rooms) == _rooms(seed)
    # Round trip through YAML, as the tests of unseen houses write them.
    again = parse_world_text(yaml.safe_dump(data, sort_keys=False), file="g.yaml", source="g.yaml")
    assert again == parse_world(data, file="g.yaml", source="g.yaml")


@pytest.mark.parametrize("seed", [0, 7, 13])
def test_deterministic_per_seed(seed: int) -> None:
    assert generate_world(seed, rooms=_rooms(seed)) == _generated(seed)


def test_seeds_differ() -> None:
    assert generate_world(1) != generate_world(2)


@pytest.mark.parametrize("seed", SEEDS)
def test_every_room_is_connected_by_doors(seed: int) -> None:
    world = parse_world(_generated(seed))
    seen = {world.rooms[0].id}
    grew = True
    while grew:
        grew = False
        for door in world.doors:
            a, b = door.rooms
            if (a in seen) != (b in seen):
                seen |= {a, b}
                grew = True
    assert seen == {r.id for r in world.rooms}


@pytest.mark.parametrize("seed", SEEDS)
def test_doors_fit_and_keep_away_from_corners(seed: int) -> None:
    world = parse_world(_generated(seed))
    rooms = {r.id: r for r in world.rooms}
    for door in world.doors:
        assert 0.9 - 1e-9 <= door.width_m <= 1.1 + 1e-9
        axis, _, lo, hi = shared_wall(rooms[door.rooms[0]].rect, rooms[door.rooms[1]].rect)
        along = door.center_m[1] if axis == "x" else door.center_m[0]
        assert along - door.width_m / 2 >= lo + 0.3 - 1e-6
        assert along + door.width_m / 2 <= hi - 0.3 + 1e-6


@pytest.mark.parametrize("seed", SEEDS)
def test_rooms_are_big_enough(seed: int) -> None:
    world = parse_world(_generated(seed))
    for room in world.rooms:
        side = min(room.rect.width_m, room.rect.height_m)
        assert side >= (1.4 if room.type == "hallway" else 2.2) - 1e-6, room


def test_varied_layouts() -> None:
    worlds = [parse_world(generate_world(s, rooms=8)) for s in range(8)]
    types = {r.type for w in worlds for r in w.rooms}
    assert {"kitchen", "bedroom", "bathroom", "living_room", "hallway"} <= types
    yaws = {round(f.pose.yaw_rad % (math.pi / 2), 2) for w in worlds for f in w.furniture}
    assert len(yaws) > 1  # some pieces stand at odd angles
    assert any(w.objects for w in worlds)
    # Not every house is a full rectangle (a corner room is sometimes left out).
    areas = [sum(r.rect.width_m * r.rect.height_m for r in w.rooms) for w in worlds]
    boxes = [w.bounds().width_m * w.bounds().height_m for w in worlds]
    assert any(a < b - 1e-6 for a, b in zip(areas, boxes))


def test_room_count_argument() -> None:
    for n in (1, 2, 3, 12):
        assert len(parse_world(generate_world(5, rooms=n)).rooms) == n


@pytest.mark.parametrize("seed", [3, 11])
def test_tight_profile_validates(seed: int) -> None:
    data = generate_world(seed, rooms=8, furniture_per_room=(3, 8), door_width_m=(0.76, 0.9),
                          min_passage_m=0.72, tight_start=True)
    world = parse_world(data)
    assert all(0.76 - 1e-9 <= d.width_m <= 0.9 + 1e-9 for d in world.doors)

"""World files the robot cannot move in are refused at load time, naming the field."""

from __future__ import annotations

import pytest

from sim.world_file import WorldFileError, parse_world

HALL_AND_KITCHEN = {
    "schema": "errand/world/v1",
    "rooms": [
        {"id": "kitchen", "type": "kitchen", "rect": [0.0, 0.0, 5.0, 4.0]},
        {"id": "hall", "type": "hallway", "rect": [5.0, 0.0, 7.0, 8.0]},
    ],
    "doors": [{"rooms": ["kitchen", "hall"], "center": [5.0, 2.0], "width": 0.9}],
    "robot": {"start": [6.0, 1.0, 1.5708]},
}


def world(**changes: object) -> dict:
    data = {key: value for key, value in HALL_AND_KITCHEN.items()}
    data.update(changes)
    return data


def error_of(data: dict) -> WorldFileError:
    with pytest.raises(WorldFileError) as caught:
        parse_world(data, file="house.yaml")
    return caught.value


def test_navigable_world_loads() -> None:
    assert len(parse_world(world(), file="house.yaml").rooms) == 2


def test_start_inside_a_wall() -> None:
    error = error_of(world(robot={"start": [5.0, 3.2, 0.0]}))
    assert error.field == "robot.start" and "inside a wall" in str(error)


def test_start_too_close_to_a_wall() -> None:
    error = error_of(world(robot={"start": [6.0, 7.85, 0.0]}))
    assert error.field == "robot.start" and "from a wall" in str(error)


def test_room_without_a_door() -> None:
    error = error_of(world(doors=[]))
    assert error.field == "rooms[0]" and "kitchen" in str(error) and "no door" in str(error)


def test_furniture_closing_the_only_way_in() -> None:
    counter = {"id": "counter_1", "type": "counter", "room": "kitchen", "pose": [4.1, 2.0, 1.5708], "size": [3.0, 0.6, 0.9]}
    error = error_of(world(furniture=[counter]))
    assert error.field == "rooms[0]" and "counter_1" in str(error)


def test_furniture_wall_to_wall_across_a_room_is_found_without_a_door_nearby() -> None:
    rooms = [
        {"id": "hall", "type": "hallway", "rect": [0.0, 0.0, 2.0, 8.0]},
        {"id": "bedroom", "type": "bedroom", "rect": [2.0, 5.0, 6.0, 8.0]},
    ]
    doors = [{"rooms": ["hall", "bedroom"], "center": [2.0, 7.0], "width": 0.9}]
    wardrobe = {"id": "wardrobe_1", "type": "wardrobe", "room": "hall", "pose": [1.0, 4.0, 0.0], "size": [1.88, 0.6, 2.0]}
    error = error_of(world(rooms=rooms, doors=doors, furniture=[wardrobe], robot={"start": [1.0, 1.0, 0.0]}))
    assert error.field == "rooms[1]" and "bedroom" in str(error)


def test_a_wide_enough_gap_is_accepted() -> None:
    counter = {"id": "counter_1", "type": "counter", "room": "kitchen", "pose": [3.9, 2.0, 1.5708], "size": [3.0, 0.6, 0.9]}
    parse_world(world(furniture=[counter]), file="house.yaml")  # 0.75 m between it and the wall


@pytest.mark.parametrize(
    ("ids", "needle"),
    [(["bed-and-bath", "hall"], "'and' or 'then'"), (["living_room", "living-room"], "sounds the same")],
)
def test_ids_must_survive_being_spoken(ids: list[str], needle: str) -> None:
    rooms = [
        {"id": ids[0], "type": "bedroom", "rect": [0.0, 0.0, 5.0, 4.0]},
        {"id": ids[1], "type": "hallway", "rect": [5.0, 0.0, 7.0, 8.0]},
    ]
    doors = [{"rooms": ids, "center": [5.0, 2.0], "width": 0.9}]
    error = error_of(world(rooms=rooms, doors=doors))
    assert needle in str(error)

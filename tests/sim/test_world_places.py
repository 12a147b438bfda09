"""WorldPlaceIndex: the words of a command resolved to rooms and furniture."""

from __future__ import annotations

import pytest

from executive.messages import Rect
from executive.protocols import PlaceIndex, UnknownPlaceError
from sim.world_file import load_world, parse_world
from sim.world_places import WorldPlaceIndex, normalise_place_name
from tests.sim.test_world_file import small_world


@pytest.fixture(scope="module")
def seed() -> WorldPlaceIndex:
    return WorldPlaceIndex(load_world("seed_apartment"))


def test_is_a_place_index(seed: WorldPlaceIndex) -> None:
    assert isinstance(seed, PlaceIndex)


@pytest.mark.parametrize(
    ("name", "kind", "ident"),
    [
        ("kitchen", "room", "kitchen"),
        ("the Kitchen", "room", "kitchen"),
        ("living room", "room", "living_room"),
        ("Living_Room", "room", "living_room"),
        ("the lounge", "room", "living_room"),
        ("hallway", "room", "hall"),
        ("corridor", "room", "hall"),
        ("garage", "room", "workshop"),
        ("table_a", "furniture", "table_a"),
        ("table a", "furniture", "table_a"),
        ("Table-E", "furniture", "table_e"),
        ("the refrigerator", "furniture", "fridge_1"),
        ("fridge", "furniture", "fridge_1"),
        ("a couch", "furniture", "sofa_1"),
        ("bedside table", "furniture", "bedside_table_1"),
        ("the nightstand", "furniture", "bedside_table_1"),
        ("bookcase", "furniture", "bookshelf_1"),
        ("tv stand", "furniture", "tv_stand_1"),
    ],
)
def test_find(seed: WorldPlaceIndex, name: str, kind: str, ident: str) -> None:
    place = seed.find(name)
    assert (place.kind, place.id) == (kind, ident)


def test_a_type_with_several_instances_gives_the_first(seed: WorldPlaceIndex) -> None:
    assert seed.find("table").id == "table_d"  # the first table in the world file


def test_rooms_win_over_furniture_of_the_same_word() -> None:
    data = small_world()
    # an office room and an "office" label must find the room even with a desk in it
    data["furniture"].append(
        {"id": "hall_cabinet", "type": "cabinet", "room": "hall", "pose": [6.0, 7.5, 0.0]}
    )
    index = WorldPlaceIndex(parse_world(data))
    assert index.find("office").kind == "room"
    assert index.find("hall").kind == "room"
    assert index.find("cabinet").id == "hall_cabinet"


def test_room_place_fields(seed: WorldPlaceIndex) -> None:
    kitchen = seed.find("kitchen")
    assert kitchen.type == "kitchen"
    assert kitchen.rect == Rect(0.0, 0.0, 4.0, 6.0)
    assert kitchen.pose is None and kitchen.size_m is None


def test_furniture_place_fields(seed: WorldPlaceIndex) -> None:
    counter = seed.find("counter_1")  # 2.0 x 0.6, turned a quarter: 0.6 wide in x
    assert counter.type == "counter"
    assert counter.room_id == "kitchen"
    assert counter.size_m == (2.0, 0.6, 0.9)
    assert counter.pose is not None and counter.pose.x_m == pytest.approx(0.36)
    assert counter.rect.width_m == pytest.approx(0.6, abs=1e-3)
    assert counter.rect.height_m == pytest.approx(2.0, abs=1e-3)


def test_unknown_names_suggest(seed: WorldPlaceIndex) -> None:
    with pytest.raises(UnknownPlaceError) as caught:
        seed.find("kitchn")
    assert caught.value.name == "kitchn"
    assert caught.value.suggestions[0] == "kitchen"
    assert "did you mean 'kitchen'" in str(caught.value)
    with pytest.raises(UnknownPlaceError) as caught:
        seed.find("tabel b")
    assert "table b" in caught.value.suggestions


def test_places_lists_rooms_then_furniture(seed: WorldPlaceIndex) -> None:
    world = load_world("seed_apartment")
    places = seed.places()
    assert [p.id for p in places] == [r.id for r in world.rooms] + [f.id for f in world.furniture]
    places.clear()
    assert seed.places()  # a copy


def test_normalise() -> None:
    assert normalise_place_name("  The  Living_Room ") == "living room"
    assert normalise_place_name("table a") == "table a"
    assert normalise_place_name("a") == "a"
    assert normalise_place_name("Rubik's cube") == "rubiks cube"

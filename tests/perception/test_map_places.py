"""MapPlaceIndex: rooms by label (or best candidate), furniture by label, ids and aliases."""

from __future__ import annotations

import pytest

from executive.messages import Detection
from executive.protocols import UnknownPlaceError
from perception.bounding_rect import BoundingRect
from perception.map_places import MapPlaceIndex, point_in_polygon
from perception.semantic_map import MappedRoom, SemanticMap


def square(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[float, float], ...]:
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def small_map() -> SemanticMap:
    smap = SemanticMap()
    smap.integrate([Detection("fridge", 0.9, "furniture", (1.0, 1.0, 0.9), (0.7, 0.7, 1.8), (0, 0, 1, 1), 0.0)],
                   now_s=0.0)
    smap.set_rooms([
        MappedRoom("area_0", "kitchen", 0.8, square(0, 0, 4, 4), BoundingRect((2, 2), (4, 4), 0.0)),
        MappedRoom("area_1", "unknown", 0.3, square(4, 0, 8, 4), BoundingRect((6, 2), (4, 4), 0.0),
                   candidates=(("office", 0.4), ("bedroom", 0.3))),
    ])
    return smap


def test_rooms_by_label_and_by_best_candidate() -> None:
    places = MapPlaceIndex(small_map(), room_words={"kitchen": ("cookhouse",)})
    kitchen = places.find("the kitchen")
    assert (kitchen.kind, kitchen.id, kitchen.rect.x_max_m) == ("room", "area_0", 4)
    assert places.find("cookhouse").id == "area_0"
    assert places.find("office").id == "area_1"
    assert places.find("area 1").id == "area_1"


def test_furniture_by_label_and_alias() -> None:
    places = MapPlaceIndex(small_map(), aliases={"fridge_1": "furn_0", "gone_1": "furn_9"})
    fridge = places.find("the fridge")
    assert fridge.kind == "furniture" and fridge.pose is not None and abs(fridge.pose.x_m - 1.0) < 1e-9
    assert places.find("fridge_1").id == "furn_0"
    with pytest.raises(UnknownPlaceError):
        places.find("gone_1")  # an alias to nothing mapped stays unknown


def test_unknown_place_suggests() -> None:
    with pytest.raises(UnknownPlaceError, match="kitchen"):
        MapPlaceIndex(small_map()).find("kichen")


def test_point_in_polygon_and_room_containing() -> None:
    assert point_in_polygon(1, 1, square(0, 0, 2, 2)) and not point_in_polygon(3, 1, square(0, 0, 2, 2))
    assert MapPlaceIndex(small_map()).room_containing(5.0, 1.0).id == "area_1"  # type: ignore[union-attr]

"""Room segmentation on the embedded worlds' ray-cast grids, and room labels."""

from __future__ import annotations

import numpy as np
import pytest

from executive.messages import OccupancyGrid, RoomLabel
from perception.room_segmentation import (
    HALLWAY,
    best_iou,
    label_rooms,
    looks_like_hallway,
    resolve_unique_rooms,
    segment_rooms,
)
from tests.perception.world_truth import world_and_grid


class FakeKnowledge:
    """room_label by majority over a fixed table; abstains on an empty or unknown set."""

    TABLE = {"bed": "bedroom", "fridge": "kitchen", "sofa": "living_room", "stove": "kitchen"}

    def room_label(self, labels: list[str]) -> RoomLabel:
        votes: dict[str, int] = {}
        for label in labels:
            if label in self.TABLE:
                votes[self.TABLE[label]] = votes.get(self.TABLE[label], 0) + 1
        if not votes:
            return RoomLabel("unknown", 0.0, (("kitchen", 0.2), ("bedroom", 0.2)))
        best = max(votes, key=votes.__getitem__)
        return RoomLabel(best, 0.8, ((best, 0.8),))


@pytest.mark.parametrize("name", ["seed_apartment", "large_house"])
def test_every_room_found_with_iou_at_least_0_7(name: str) -> None:
    world, grid = world_and_grid(name)
    seg = segment_rooms(grid)
    assert len(seg.areas) == len(world.rooms)
    matched = set()
    for room in world.rooms:
        r = room.rect
        index, iou = best_iou(seg, (r.x_min_m, r.y_min_m, r.x_max_m, r.y_max_m))
        assert iou >= 0.9, f"{name}: {room.id} IoU {iou:.2f}"
        matched.add(index)
    assert len(matched) == len(world.rooms)  # one area per room
    assert len(seg.doors) == len(world.doors)


@pytest.mark.parametrize("name", ["seed_apartment", "large_house"])
def test_hallway_recognised_by_shape_alone(name: str) -> None:
    world, grid = world_and_grid(name)
    seg = segment_rooms(grid)
    labels = label_rooms(seg, [], None)
    for room in world.rooms:
        index = seg.area_at(*room.rect.center)
        assert index is not None
        if room.type == "hallway":
            assert labels[index].label == HALLWAY and looks_like_hallway(seg.areas[index])
        else:
            assert labels[index].label == "unknown"  # nothing telling: no confident guess


def test_rooms_labelled_from_their_contents() -> None:
    world, grid = world_and_grid("seed_apartment")
    seg = segment_rooms(grid)
    things = [(f.type, (f.pose.x_m, f.pose.y_m)) for f in world.furniture]
    labels = label_rooms(seg, things, FakeKnowledge())
    assert labels[seg.area_at(9.0, 7.5)].label == "bedroom"  # type: ignore[index]
    assert labels[seg.area_at(2.0, 3.0)].label == "kitchen"  # type: ignore[index]
    assert labels[seg.area_at(2.0, 9.0)].label == "unknown"  # type: ignore[index]


def test_a_second_weaker_kitchen_is_relabelled() -> None:
    strong = RoomLabel("kitchen", 0.8, (("kitchen", 0.8), ("dining_room", 0.1), ("office", 0.1)))
    weak = RoomLabel("kitchen", 0.5, (("kitchen", 0.5), ("dining_room", 0.4), ("office", 0.1)))
    out = resolve_unique_rooms([strong, weak])
    assert out[0] == strong and out[1].label == "dining_room" and out[1].confidence == pytest.approx(0.8)


def test_an_unknown_room_whose_best_guess_is_taken_is_relabelled_only_when_clear() -> None:
    kitchen = RoomLabel("kitchen", 0.79, (("kitchen", 0.79), ("dining_room", 0.1), ("bathroom", 0.11)))
    torn = RoomLabel("unknown", 0.04, (("kitchen", 0.46), ("bathroom", 0.42), ("bedroom", 0.06), ("office", 0.06)))
    vague = RoomLabel("unknown", 0.02, (("kitchen", 0.30), ("bathroom", 0.28), ("bedroom", 0.27), ("office", 0.15)))
    out = resolve_unique_rooms([kitchen, torn, vague])
    assert out[0] == kitchen
    assert out[1].label == "bathroom" and out[1].confidence == pytest.approx(0.42 / 0.54, abs=1e-3)
    assert out[2].label == "unknown"  # without the kitchen still no clear leader: no confident guess
    thin = RoomLabel("unknown", 0.0, (("kitchen", 0.2), ("bedroom", 0.2)))
    assert resolve_unique_rooms([kitchen, thin])[1].label == "unknown"  # bedroom had only 0.2 of its own
    alone = resolve_unique_rooms([torn])
    assert alone[0].label == "unknown"  # no kitchen elsewhere: nothing to condition on


def test_a_door_less_wall_keeps_rooms_apart_and_a_furniture_gap_is_no_door() -> None:
    occ = np.zeros((100, 160), dtype=bool)  # 8 x 5 m, walls around, one inner wall with a door
    occ[:2, :] = occ[-2:, :] = occ[:, :2] = occ[:, -2:] = True
    occ[:, 79:81] = True
    occ[40:60, 79:81] = False  # a 1.0 m door
    occ[20:36, 20:60] = True  # a table leaving 0.9 m to the wall: not a door
    grid = OccupancyGrid(occupied=occ, resolution_m=0.05, origin_m=(0.0, 0.0))
    seg = segment_rooms(grid)
    assert len(seg.areas) == 2 and len(seg.doors) == 1
    assert seg.doors[0].rooms == (0, 1) and seg.doors[0].width_m == pytest.approx(1.0)

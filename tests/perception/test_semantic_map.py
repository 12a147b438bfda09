"""The semantic map model: de-duplication, fusion, label votes, supports, rooms."""

from __future__ import annotations

import time

import numpy as np
import pytest

from executive.messages import Detection
from perception.semantic_map import SemanticMap
from tests.perception.world_truth import all_detections, furniture_detection, object_detection, world_and_grid


def det(label: str, xyz: tuple[float, float, float], *, kind: str = "object", conf: float = 0.9,
        size: tuple[float, float, float] = (0.08, 0.08, 0.08), scores: tuple[tuple[str, float], ...] = ()) -> Detection:
    return Detection(label, conf, kind, xyz, size, (0, 0, 1, 1), 0.0, scores)


def test_oracle_detections_of_a_whole_house_map_one_item_each() -> None:
    world, grid = world_and_grid("seed_apartment")
    smap = SemanticMap()
    for t in range(3):
        smap.integrate(all_detections(world, stamp_s=float(t)), now_s=float(t))
    assert len(smap.furniture) == len(world.furniture) and len(smap.objects) == len(world.objects)
    assert all(o.seen == 3 and o.first_seen_s == 0.0 and o.last_seen_s == 2.0 for o in smap.objects)
    # Every object rests on the furniture it stands on in the world.
    truth_support = {}
    for i, obj in enumerate(world.objects):
        truth_support[i] = obj.support
    by_label = {f.label: f for f in smap.furniture}
    for i, obj in enumerate(world.objects):
        d = object_detection(world, i)
        mapped = min(smap.objects, key=lambda o: float(np.linalg.norm(o.position_m - np.array(d.position_m))))
        assert mapped.on is not None
        support = smap.furniture_by_id(mapped.on)
        true = world.furniture_by_id(obj.support)
        assert support.contains_xy(true.pose.x_m, true.pose.y_m), obj.id
    smap.update_rooms(grid)
    assert {r.id for r in smap.rooms} == {f"area_{i}" for i in range(6)}
    assert all(f.room is not None for f in smap.furniture)
    assert by_label["bed"].room == smap.room_at(9.0, 7.5)


def test_repeated_sightings_fuse_and_a_different_label_votes() -> None:
    smap = SemanticMap(objects_need_support=False)  # fusion alone, no furniture
    smap.integrate([det("cup", (1.0, 1.0, 0.8))], now_s=0.0)
    smap.integrate([det("cup", (1.06, 1.0, 0.8))], now_s=1.0)
    smap.integrate([det("mug", (1.03, 1.02, 0.8), conf=0.6)], now_s=2.0)  # mislabel at the same place
    assert len(smap.objects) == 1
    obj = smap.objects[0]
    assert obj.label == "cup" and obj.seen == 3
    assert obj.confidence == pytest.approx(1.8 / 3)
    assert obj.position_m[0] == pytest.approx((1.0 * 0.9 + 1.06 * 0.9 + 1.03 * 0.6) / 2.4)
    # Enough mug votes win: the label follows the evidence.
    for t in range(4):
        smap.integrate([det("mug", (1.03, 1.0, 0.8))], now_s=3.0 + t)
    assert smap.objects[0].label == "mug" and len(smap.objects) == 1


def test_two_objects_a_little_apart_stay_two() -> None:
    smap = SemanticMap(objects_need_support=False)  # fusion alone, no furniture
    smap.integrate([det("fork", (1.0, 1.0, 0.8)), det("spoon", (1.12, 1.0, 0.8)), det("fork", (1.3, 1.0, 0.8))], now_s=0.0)
    assert sorted(o.label for o in smap.objects) == ["fork", "fork", "spoon"]


def test_classifier_scores_vote() -> None:
    smap = SemanticMap(objects_need_support=False)  # fusion alone, no furniture
    smap.integrate([det("cup", (0, 0, 1), conf=0.5, scores=(("cup", 0.5), ("mug", 0.4)))], now_s=0.0)
    smap.integrate([det("mug", (0, 0, 1), conf=0.5, scores=(("mug", 0.5), ("cup", 0.3)))], now_s=1.0)
    assert smap.objects[0].label == "mug" and smap.objects[0].confidence == pytest.approx(0.45)


def test_furniture_partial_views_grow_the_footprint_and_objects_attach() -> None:
    smap = SemanticMap()
    smap.integrate([det("table", (1.7, 2.0, 0.375), kind="furniture", size=(0.6, 0.8, 0.75))], now_s=0.0)
    smap.integrate([det("table", (2.0, 2.0, 0.375), kind="furniture", size=(1.2, 0.8, 0.75))], now_s=1.0)
    smap.integrate([det("desk", (2.3, 2.0, 0.375), kind="furniture", size=(0.6, 0.8, 0.75), conf=0.5)], now_s=2.0)
    assert len(smap.furniture) == 1
    table = smap.furniture[0]
    assert table.label == "table" and table.seen == 3
    assert table.pose == pytest.approx((2.0, 2.0, 0.0)) and table.size == pytest.approx((1.2, 0.8, 0.75))
    res = smap.integrate([det("glass", (2.2, 1.9, 0.81)), det("ball", (2.2, 1.9, 0.05)), det("kite", (5, 5, 1.5))], now_s=3.0)
    on = {smap.object(i).label: smap.object(i).on for i in res.objects}
    # Only the glass rests on mapped furniture; the ball on the floor and the kite in the air
    # are proposals nothing holds, skipped and counted.
    assert on == {"glass": table.id} and res.skipped == 2


def test_sofa_seat_counts_as_support_below_the_backrest_top() -> None:
    smap = SemanticMap()
    smap.integrate([det("sofa", (8.5, 0.5, 0.425), kind="furniture", size=(2.0, 0.9, 0.85))], now_s=0.0)
    smap.integrate([det("pillow", (8.5, 0.6, 0.47))], now_s=0.0)
    assert smap.objects[0].on == smap.furniture[0].id


def test_bad_detections_are_skipped_and_counted() -> None:
    smap = SemanticMap()
    res = smap.integrate([det("cup", (float("nan"), 0, 0)), det("cup", (0, 0, 0), kind="person")], now_s=0.0)
    assert res.skipped == 2 and not smap.objects


def test_missing_objects_are_forgotten_after_views_without_them() -> None:
    smap = SemanticMap()
    smap.integrate([det("table", (2.0, 2.0, 0.375), kind="furniture", size=(1.2, 0.8, 0.75)),
                    det("cup", (2.0, 2.0, 0.79))], now_s=0.0)
    table = smap.furniture[0].id
    for t in range(3):
        smap.integrate([], now_s=1.0 + t, surfaces_in_view=[table])
    assert smap.forget_missing(after_misses=3) == ["obj_0"] and not smap.objects


def test_integrate_is_cheap_per_frame() -> None:
    world, _ = world_and_grid("large_house")
    smap = SemanticMap()
    dets = all_detections(world)
    rng = np.random.default_rng(0)
    frames = [[object_detection(world, i, noise_m=0.02, rng=rng) for i in range(len(world.objects))] for _ in range(20)]
    smap.integrate(dets, now_s=0.0)
    t0 = time.perf_counter()
    for k, frame in enumerate(frames):
        smap.integrate(frame, now_s=1.0 + k)
    per_frame = (time.perf_counter() - t0) / len(frames)
    assert len(smap.objects) == len(world.objects)
    assert per_frame < 0.02  # 50 objects a frame, well under a tick


def test_only_confirmed_objects_and_furniture_are_written() -> None:
    smap = SemanticMap(confirm_seen=3, confirm_confidence=0.95, confirm_furniture_seen=2, confirm_min_confidence=0.2)
    table = det("table", (1.0, 1.0, 0.375), kind="furniture", size=(1.0, 1.0, 0.75))
    for t in range(3):
        smap.integrate([table, det("cup", (1.0, 1.0, 0.8))], now_s=float(t))
    smap.integrate([det("shelf", (4.0, 4.0, 0.5), kind="furniture", size=(0.5, 0.1, 1.0)),
                    det("fork", (0.8, 0.8, 0.8), conf=0.5),        # once, unsure: internal
                    det("plant", (1.2, 1.2, 0.8), conf=0.99),      # once, sure: written
                    det("pen", (0.8, 1.2, 0.8), conf=0.1)], now_s=3.0)
    for t in range(3):
        smap.integrate([det("pen", (0.8, 1.2, 0.8), conf=0.1)], now_s=4.0 + t)  # often, but a guess
    doc = smap.to_json()
    assert sorted(o["label"] for o in doc["objects"]) == ["cup", "plant"]
    assert [f["label"] for f in doc["furniture"]] == ["table"]
    assert len(smap.objects) == 4 and len(smap.furniture) == 2  # the rest stays internal


def test_merge_objects_folds_a_rare_neighbour_into_the_often_seen_object() -> None:
    smap = SemanticMap(objects_need_support=False)
    for t in range(10):
        smap.integrate([det("mug", (1.0, 1.0, 0.8)), det("plate", (2.0, 1.0, 0.8))], now_s=float(t))
        if t < 8:
            smap.integrate([det("bowl", (2.18, 1.0, 0.8))], now_s=float(t))  # a real neighbour
    smap.integrate([det("spoon", (1.12, 1.0, 0.8))], now_s=11.0)  # the mug's handle, mislabelled
    smap.integrate([det("spoon", (1.12, 1.0, 0.8))], now_s=12.0)
    gone = smap.merge_objects()
    assert len(gone) == 1
    assert sorted(o.label for o in smap.objects) == ["bowl", "mug", "plate"]
    mug = next(o for o in smap.objects if o.label == "mug")
    assert mug.seen == 10 and mug.last_seen_s == 12.0 and "spoon" not in mug.votes.votes
    assert smap.object(gone[0]) is mug  # a behaviour holding the folded id finds what it meant
    with pytest.raises(KeyError):
        smap.object("obj_nowhere")


def test_room_context_decides_between_an_unsure_objects_candidate_labels() -> None:
    from perception.semantic_map import MappedRoom

    class Rooms:
        def room_distribution(self, label: str) -> dict[str, float]:
            return {"pliers": {"workshop": 0.9}, "cracker_box": {"kitchen": 0.9}, "mug": {"kitchen": 0.9}}[label]

    smap = SemanticMap(objects_need_support=False, room_context=True)
    for t in range(4):
        smap.integrate([det("cracker_box", (1.0, 1.0, 0.8), conf=0.3, scores=(("cracker_box", 0.3), ("pliers", 0.25))),
                        det("mug", (2.0, 1.0, 0.8), conf=0.9, scores=(("mug", 0.9), ("pliers", 0.05)))], now_s=float(t))
    unsure, sure = sorted(smap.objects, key=lambda o: o.position_m[0])
    assert unsure.label == "cracker_box"
    for obj in smap.objects:
        obj.room = "area_0"
    smap.set_rooms([MappedRoom("area_0", "workshop", 0.9, ((0, 0), (3, 0), (3, 3)), None, ())])  # type: ignore[arg-type]
    smap._apply_room_context(Rooms())  # type: ignore[arg-type]
    assert unsure.label == "pliers" and unsure.confidence == pytest.approx(0.25)
    assert sure.label == "mug"  # read surely: the evidence stands, even where it is unusual


def _hammer_with(part_sightings: int, *, neighbour: bool = False) -> SemanticMap:
    smap = SemanticMap(objects_need_support=False)
    for t in range(10):
        smap.integrate([det("hammer", (1.0, 1.0, 0.77), size=(0.22, 0.09, 0.03))], now_s=float(t))
        if t < part_sightings:
            smap.integrate([det("saw", (0.87, 1.0, 0.77), size=(0.12, 0.02, 0.02))], now_s=float(t))  # its handle's end
        if neighbour and t < part_sightings:
            smap.integrate([det("pen", (1.0, 1.13, 0.76), size=(0.14, 0.01, 0.01))], now_s=float(t))  # a real one
    return smap


def test_merge_objects_folds_an_overlapping_part_seen_nearly_as_often() -> None:
    # 0.4 of the hammer's sightings is too many for the radius rule alone...
    assert _hammer_with(4, neighbour=True).merge_objects(overlap_seen_ratio=0.0) == []
    smap = _hammer_with(4, neighbour=True)
    assert len(smap.objects) == 3
    gone = smap.merge_objects()  # ...but the part's footprint overlaps the hammer's; the pen's does not
    assert len(gone) == 1
    assert sorted(o.label for o in smap.objects) == ["hammer", "pen"]
    hammer = next(o for o in smap.objects if o.label == "hammer")
    assert hammer.seen == 10 and "saw" not in hammer.votes.votes


def test_merge_objects_keeps_an_overlapping_entry_seen_as_often() -> None:
    smap = _hammer_with(6)  # more than half as often: not a mere part
    assert smap.merge_objects() == []
    assert sorted(o.label for o in smap.objects) == ["hammer", "saw"]


def test_merge_objects_folds_a_rare_same_label_part_from_further_away() -> None:
    smap = SemanticMap(objects_need_support=False)
    for t in range(10):
        smap.integrate([det("saw", (1.0, 1.0, 0.77), size=(0.11, 0.09, 0.02)),  # the handle
                        det("plate", (1.0, 1.5, 0.77), size=(0.24, 0.24, 0.02))], now_s=float(t))
        if t < 2:
            smap.integrate([det("saw", (1.27, 1.0, 0.75), size=(0.14, 0.04, 0.0)),  # its blade
                            det("fork", (1.0, 1.24, 0.76), size=(0.02, 0.18, 0.01))], now_s=float(t))
    gone = smap.merge_objects()
    assert len(gone) == 1  # the blade; the fork, as far from the plate under another label, stays
    assert sorted(o.label for o in smap.objects) == ["fork", "plate", "saw"]
    assert smap.object(next(o.id for o in smap.objects if o.label == "saw")).seen == 10

"""Room and furniture distributions (Algorithm 5), needs -> objects, room labels from what is seen."""

from __future__ import annotations

import math

import pytest

from knowledge.household_knowledge import HouseholdKnowledge


@pytest.fixture(scope="module")
def knowledge() -> HouseholdKnowledge:
    return HouseholdKnowledge.load()


def _best(dist: dict[str, float]) -> str:
    return max(dist.items(), key=lambda item: item[1])[0]


def test_room_distribution_covers_every_room_sums_to_one_and_rules_nothing_out(knowledge: HouseholdKnowledge) -> None:
    onto = knowledge.ontology
    for name in (*onto.objects, *onto.categories, *onto.furniture, *onto.needs):
        dist = knowledge.room_distribution(name)
        assert set(dist) == set(onto.rooms), name
        assert math.isclose(sum(dist.values()), 1.0, abs_tol=1e-9), name
        assert min(dist.values()) > 0.0, name


@pytest.mark.parametrize(
    ("thing", "room"),
    [("glass", "kitchen"), ("toothbrush", "bathroom"), ("hammer", "workshop"), ("teddy_bear", "playroom"),
     ("laptop", "office"), ("pillow", "bedroom"), ("remote_control", "living_room"), ("bed", "bedroom"),
     ("Tool", "workshop"), ("Fruit", "kitchen"), ("brushing_teeth", "bathroom")],
)
def test_room_distribution_puts_things_where_they_belong(knowledge: HouseholdKnowledge, thing: str, room: str) -> None:
    assert _best(knowledge.room_distribution(thing)) == room


def test_categories_vote_too(knowledge: HouseholdKnowledge) -> None:
    # glass says kitchen and dining room itself; Drinkware adds living room and office.
    dist = knowledge.room_distribution("glass")
    assert dist["living_room"] > dist["bathroom"]


def test_furniture_distribution(knowledge: HouseholdKnowledge) -> None:
    onto = knowledge.ontology
    for name in ("glass", "book", "Drink", "pillow"):
        dist = knowledge.furniture_distribution(name)
        assert set(dist) == set(onto.furniture)
        assert math.isclose(sum(dist.values()), 1.0, abs_tol=1e-9)
        assert min(dist.values()) > 0.0
    assert _best(knowledge.furniture_distribution("book")) == "bookshelf"
    assert _best(knowledge.furniture_distribution("soda_can")) == "fridge"
    assert _best(knowledge.furniture_distribution("pillow")) == "bed"


def test_unknown_terms_are_grounded_first(knowledge: HouseholdKnowledge) -> None:
    dist = knowledge.room_distribution("paper towel")
    assert math.isclose(sum(dist.values()), 1.0, abs_tol=1e-9)
    assert knowledge.room_distribution("couch") == knowledge.room_distribution("sofa")
    assert _best(knowledge.room_distribution("wine")) == "kitchen"  # via glass (cosine 0.81)
    nonsense = knowledge.room_distribution("xqzzv")
    assert math.isclose(sum(nonsense.values()), 1.0, abs_tol=1e-9)


def test_objects_for_need(knowledge: HouseholdKnowledge) -> None:
    onto = knowledge.ontology
    for need in onto.needs:
        ranked = knowledge.objects_for_need(need)
        assert ranked, need
        assert all(0.0 < score <= 1.0 for _, score in ranked), need
        assert [s for _, s in ranked] == sorted((s for _, s in ranked), reverse=True), need
        assert all(name in onto.objects for name, _ in ranked)
    top = [name for name, _ in knowledge.objects_for_need("thirst")[:4]]
    assert "water_bottle" in top and "glass" in top
    assert knowledge.objects_for_need("cutting")[0][0] in ("knife", "scissors")
    assert knowledge.objects_for_need("brushing_teeth")[0][0] == "toothbrush"
    assert knowledge.objects_for_need("eating_soup")[0][0] in ("soup_can", "bowl", "spoon")
    assert knowledge.objects_for_need("thirsty")[0] == knowledge.objects_for_need("thirst")[0]


@pytest.mark.parametrize(
    ("seen", "room"),
    [(["bed"], "bedroom"), (["bed", "lamp", "pillow"], "bedroom"), (["fridge", "stove", "mug"], "kitchen"),
     (["toothbrush", "soap", "towel"], "bathroom"), (["hammer", "drill", "workbench"], "workshop"),
     (["desk", "laptop", "monitor"], "office"), (["sofa", "remote control", "book"], "living_room"),
     (["teddy bear", "ball", "toy blocks"], "playroom"), (["dining table", "chair", "plate"], "dining_room")],
)
def test_room_label_from_what_was_seen(knowledge: HouseholdKnowledge, seen: list[str], room: str) -> None:
    label = knowledge.room_label(seen)
    assert label.label == room, label
    assert label.confidence >= 0.4
    assert math.isclose(sum(p for _, p in label.distribution), 1.0, abs_tol=1e-3)


@pytest.mark.parametrize("seen", [[], ["book"], ["glass"], ["book", "plant"], ["xqzzv"], ["chair"]])
def test_room_label_abstains_when_nothing_is_telling(knowledge: HouseholdKnowledge, seen: list[str]) -> None:
    label = knowledge.room_label(seen)
    assert label.label == "unknown", label
    assert label.confidence < 0.3
    assert len(label.distribution) == len(knowledge.ontology.rooms)


def test_categories_of_an_object_nearest_first(knowledge: HouseholdKnowledge) -> None:
    assert knowledge.categories("apple") == ("Fruit", "Food", "Consumable")
    assert "Consumable" not in knowledge.categories("glass")  # a container, not its contents
    assert knowledge.categories("kitchen") == () and knowledge.categories("xqzzv") == ()

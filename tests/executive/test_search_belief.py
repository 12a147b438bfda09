"""The search belief: where the target could be, and how a failed inspection moves the mass."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.search_belief import (
    TERM_NAMES,
    BeliefModel,
    SearchBelief,
    SurfaceEvidence,
    bayes_update,
    build_belief,
    explain_table,
    priors_from,
)

# Shaped like Knowledge.furniture_distribution / room_distribution("glass").
FURNITURE_PRIOR = {"counter": 0.30, "cabinet": 0.27, "dining_table": 0.23, "table": 0.10, "desk": 0.05,
                   "bed": 0.005, "bookshelf": 0.045}
ROOM_PRIOR = {"kitchen": 0.43, "dining_room": 0.41, "living_room": 0.05, "office": 0.05, "bedroom": 0.06}


def surface(furniture_id: str, furniture_class: str = "table", room_class: str | None = "kitchen",
            **memory: object) -> SurfaceEvidence:
    return SurfaceEvidence(furniture_id=furniture_id, furniture_class=furniture_class, room_class=room_class,
                           xy_m=(1.0, 2.0), **memory)  # type: ignore[arg-type]


def belief_of(*surfaces: SurfaceEvidence, now_s: float = 100.0, **kwargs: object) -> SearchBelief:
    return build_belief("glass", list(surfaces), furniture_prior=FURNITURE_PRIOR, room_prior=ROOM_PRIOR,
                        now_s=now_s, **kwargs)  # type: ignore[arg-type]


def total(belief: SearchBelief) -> float:
    return sum(c.probability for c in belief.candidates) + belief.p_elsewhere


def house() -> list[SurfaceEvidence]:
    return [
        surface("counter_k", "counter", "kitchen", views=2, similarity=0.5, target_weight=0.0),
        surface("dining", "dining_table", "dining_room", views=1),
        surface("desk_o", "desk", "office", views=3, similarity=0.3),
        surface("bed_b", "bed", "bedroom", views=0),
        surface("shelf_l", "bookshelf", "living_room", views=4, similarity=0.25),
    ]


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(sorted(FURNITURE_PRIOR) + ["sofa"]),
                          st.sampled_from(sorted(ROOM_PRIOR) + ["attic"]) | st.none(),
                          st.floats(0.0, 5.0), st.integers(0, 30),
                          st.floats(-1.0, 1.0) | st.none(), st.booleans(),
                          st.floats(0.0, 1e5) | st.none()), max_size=12),
       st.floats(0.05, 1.0))
def test_probabilities_sum_to_one_and_survive_updates(rows: list[tuple], p_detect: float) -> None:
    surfaces = [surface(f"f{k}", fc, rc, target_weight=w, views=v, similarity=s, searched=done, last_seen_target_s=t)
                for k, (fc, rc, w, v, s, done, t) in enumerate(rows)]
    belief = belief_of(*surfaces, p_detect=p_detect)
    assert math.isclose(total(belief), 1.0, abs_tol=1e-9)
    assert all(c.probability >= 0.0 for c in belief.candidates) and belief.p_elsewhere > 0.0
    assert [c.probability for c in belief.candidates] == sorted((c.probability for c in belief.candidates), reverse=True)
    for fid in belief.ids()[:3]:
        belief = bayes_update(belief, fid, p_detect)
        assert math.isclose(total(belief), 1.0, abs_tol=1e-9)


def test_no_surfaces_leaves_everything_elsewhere() -> None:
    belief = belief_of()
    assert belief.candidates == () and belief.p_elsewhere == 1.0


def test_a_sighting_of_the_target_ranks_first_even_on_an_unlikely_surface() -> None:
    surfaces = house()
    surfaces[3] = surface("bed_b", "bed", "bedroom", views=3, target_weight=0.8, last_seen_target_s=60.0,
                          similarity=0.7)
    belief = belief_of(*surfaces)
    assert belief.ids()[0] == "bed_b"
    assert belief.candidates[0].probability > 0.5


def test_without_memory_the_priors_order_the_surfaces() -> None:
    belief = belief_of(surface("table_k", "table", "kitchen"), surface("counter_k", "counter", "kitchen"),
                       surface("desk_k", "desk", "kitchen"), surface("counter_o", "counter", "office"))
    # counter 0.30 x kitchen 0.43 > table 0.10 x 0.43 > desk 0.05 x 0.43 > counter 0.30 x office 0.05
    assert belief.ids() == ["counter_k", "table_k", "desk_k", "counter_o"]


def test_similarity_orders_surfaces_of_equal_prior() -> None:
    belief = belief_of(surface("a", similarity=0.3), surface("b", similarity=0.55), surface("c"),
                       surface("d", similarity=0.45))
    assert belief.ids() == ["b", "d", "c", "a"]  # nothing seen (c) sits between related and unrelated


def test_recency_and_accumulated_confidence_matter() -> None:
    fresh = surface("fresh", target_weight=0.8, last_seen_target_s=90.0, views=2)
    stale = surface("stale", target_weight=0.8, last_seen_target_s=-7000.0, views=2)
    stronger = surface("stronger", target_weight=1.6, last_seen_target_s=-7000.0, views=2)
    undated = surface("undated", target_weight=0.8, views=2)
    belief = belief_of(fresh, stale, stronger, undated)
    assert belief.ids() == ["fresh", "stronger", "stale", "undated"]
    # A stamp from a previous session's clock counts as fresh, not as a bonus.
    future = belief_of(surface("x", target_weight=0.8, last_seen_target_s=500.0), surface("y"))
    same = belief_of(surface("x", target_weight=0.8, last_seen_target_s=100.0), surface("y"))
    assert math.isclose(future.candidate("x").probability, same.candidate("x").probability)


def test_more_views_without_the_target_lower_a_surface() -> None:
    belief = belief_of(surface("v0", views=0), surface("v1", views=1), surface("v5", views=5))
    assert belief.ids() == ["v0", "v1", "v5"]
    floored = belief_of(surface("v20", views=20), surface("v40", views=40))
    assert math.isclose(floored.candidate("v20").probability, floored.candidate("v40").probability)


def test_terms_multiply_to_the_probability() -> None:
    belief = belief_of(*house(), p_detect=0.8)
    scores = {c.furniture_id: math.prod(c.terms[name] for name in TERM_NAMES) for c in belief.candidates}
    ratio = {fid: c.probability / scores[fid] for fid, c in zip(belief.ids(), belief.candidates)}
    assert max(ratio.values()) == pytest.approx(min(ratio.values()))
    assert belief.candidate("counter_k").terms["furniture_prior"] == pytest.approx(0.30 ** BeliefModel().furniture_weight)
    assert belief.candidate("bed_b").terms["similarity"] == 1.0  # nothing seen on it


def test_unknown_room_and_unlisted_class_get_neutral_and_least_priors() -> None:
    belief = belief_of(surface("x", "sofa", None))
    terms = belief.candidate("x").terms
    model = BeliefModel()
    assert terms["room_prior"] == pytest.approx((1 / len(ROOM_PRIOR)) ** model.room_weight)
    assert terms["furniture_prior"] == pytest.approx(min(FURNITURE_PRIOR.values()) ** model.furniture_weight)


def test_bayes_update_lowers_the_inspected_surface_and_raises_the_rest() -> None:
    before = belief_of(*house())
    after = bayes_update(before, "counter_k", p_detect=0.9)
    p_before, p_after = before.candidate("counter_k").probability, after.candidate("counter_k").probability
    assert p_after == pytest.approx(p_before * 0.1 / (1 - 0.9 * p_before))
    for fid in before.ids():
        if fid != "counter_k":
            assert after.candidate(fid).probability > before.candidate(fid).probability
    assert after.p_elsewhere > before.p_elsewhere
    assert after.candidate("counter_k").terms["search"] == pytest.approx(0.1)
    assert after.ids()[0] != "counter_k"


def test_searched_flag_is_the_same_update() -> None:
    surfaces = house()
    searched = [surface("counter_k", "counter", "kitchen", views=2, similarity=0.5, searched=True), *surfaces[1:]]
    direct = belief_of(*searched, p_detect=0.7)
    updated = bayes_update(belief_of(*surfaces, p_detect=0.7), "counter_k", p_detect=0.7)
    assert direct.ids() == updated.ids()
    assert direct.probabilities() == pytest.approx(updated.probabilities())
    assert direct.p_elsewhere == pytest.approx(updated.p_elsewhere)


def test_searching_everything_with_a_perfect_detector_leaves_only_elsewhere() -> None:
    belief = belief_of(*house())
    for fid in belief.ids():
        belief = bayes_update(belief, fid, p_detect=1.0)
    assert belief.p_elsewhere == pytest.approx(1.0)


def test_elsewhere_shrinks_as_more_of_the_house_is_seen() -> None:
    unseen = belief_of(surface("a"), surface("b"))
    half = belief_of(surface("a", views=1), surface("b"))
    all_seen = belief_of(surface("a", views=1), surface("b", views=2))
    assert unseen.p_elsewhere > half.p_elsewhere > all_seen.p_elsewhere
    model = BeliefModel()
    assert unseen.p_elsewhere == pytest.approx(model.elsewhere_unviewed)
    assert all_seen.p_elsewhere == pytest.approx(model.elsewhere_viewed)
    assert belief_of(surface("a"), viewed_fraction=1.0).p_elsewhere == pytest.approx(model.elsewhere_viewed)


def test_explain_table_and_json() -> None:
    belief = bayes_update(belief_of(*house()), "dining")
    table = explain_table(belief)
    lines = table.splitlines()
    assert len(lines) == 3 + len(belief.candidates) + 1
    assert lines[3].startswith(belief.ids()[0]) and lines[-1].startswith("(elsewhere)")
    assert all(name in lines[1] for name in TERM_NAMES)
    assert len({len(line) for line in lines[3:-1]}) == 1  # fixed width
    data = json.loads(json.dumps(belief.to_json()))
    assert [c["id"] for c in data["candidates"]] == belief.ids()
    assert data["candidates"][0]["terms"].keys() == set(TERM_NAMES)
    assert sum(c["probability"] for c in data["candidates"]) + data["p_elsewhere"] == pytest.approx(1.0, abs=1e-5)


def test_priors_from_knowledge() -> None:
    class FakeKnowledge:
        def furniture_distribution(self, object_class: str) -> dict[str, float]:
            return {"table": 1.0} if object_class == "glass" else {}

        def room_distribution(self, object_class: str) -> dict[str, float]:
            return {"kitchen": 1.0}

    assert priors_from(FakeKnowledge(), "glass") == ({"table": 1.0}, {"kitchen": 1.0})  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: surface("a", target_weight=-1.0), "target_weight"),
        (lambda: surface("a", views=-1), "views"),
        (lambda: surface("a", similarity=1.5), "similarity"),
        (lambda: surface("a", last_seen_target_s=math.nan), "last_seen_target_s"),
        (lambda: surface(""), "furniture_id"),
        (lambda: SurfaceEvidence("a", "table", None, (math.inf, 0.0)), "xy_m"),
        (lambda: belief_of(surface("a"), surface("a")), "appears twice"),
        (lambda: belief_of(surface("a"), p_detect=0.0), "p_detect"),
        (lambda: belief_of(surface("a"), viewed_fraction=1.2), "viewed_fraction"),
        (lambda: belief_of(surface("a"), now_s=math.inf), "now_s"),
        (lambda: build_belief("glass", [], furniture_prior={"table": -0.1}, room_prior={}, now_s=0.0),
         r"furniture_prior\['table'\]"),
        (lambda: BeliefModel(elsewhere_viewed=0.0), "elsewhere_viewed"),
        (lambda: BeliefModel(recency_half_life_s=0.0), "recency_half_life_s"),
        (lambda: BeliefModel(similarity_gain=np.nan), "similarity_gain"),
        (lambda: bayes_update(belief_of(surface("table_1")), "table_2"), "did you mean 'table_1'"),
        (lambda: bayes_update(belief_of(surface("a")), "a", p_detect=1.5), "p_detect"),
    ],
)
def test_bad_inputs_raise(make: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        make()  # type: ignore[operator]

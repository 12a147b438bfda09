"""resolve(): label matches, normalisation, embedding matches, unknowns with their nearest classes."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.messages import GROUNDING_KINDS
from executive.protocols import Knowledge
from knowledge.household_knowledge import HouseholdKnowledge
from knowledge.ontology import normalise_variants, pluralise, singularise


@pytest.fixture(scope="module")
def knowledge() -> HouseholdKnowledge:
    return HouseholdKnowledge.load()


def test_implements_the_protocol(knowledge: HouseholdKnowledge) -> None:
    assert isinstance(knowledge, Knowledge)
    assert HouseholdKnowledge.load() is knowledge


@pytest.mark.parametrize(
    ("term", "kind", "cls"),
    [("refrigerator", "furniture", "fridge"), ("couch", "furniture", "sofa"), ("coke", "object", "soda_can"),
     ("stapler", "object", "stapler"), ("lounge", "room", "living_room"), ("bedside table", "furniture", "bedside_table"),
     ("nightstand", "furniture", "bedside_table"), ("glasses", "object", "glass"), ("knives", "object", "knife"),
     ("The Glasses", "object", "glass"), ("my mom's mug", "object", "mug"), ("Rubik's cube", "object", "rubiks_cube"),
     ("a soda", "object", "soda_can"), ("living room", "room", "living_room"), ("cups", "object", "cup"),
     ("shelves", "furniture", "shelf"), ("boxes of cereal", "object", "cereal_box"), ("thirsty", "need", "thirst"),
     ("batteries", "unknown", None)],
)
def test_label_matches(knowledge: HouseholdKnowledge, term: str, kind: str, cls: str | None) -> None:
    grounding = knowledge.resolve(term)
    if cls is None:
        assert grounding.ontology_class is None or grounding.score < 1.0
        return
    assert (grounding.kind, grounding.ontology_class, grounding.score) == (kind, cls, 1.0)


def test_term_is_normalised(knowledge: HouseholdKnowledge) -> None:
    assert knowledge.resolve("The Glasses").term == "glass"
    assert knowledge.resolve("  KNIVES!").term == "knife"


@pytest.mark.parametrize(
    ("term", "cls"),
    [("pringles", "chips_bag"), ("cookie", "cracker_box"), ("paper towel", "towel"), ("crisp", "chips_bag")],
)
def test_embedding_or_label_grounds_near_synonyms(knowledge: HouseholdKnowledge, term: str, cls: str) -> None:
    grounding = knowledge.resolve(term, kinds=("object",))
    assert grounding.ontology_class == cls, grounding
    assert 0.6 <= grounding.score <= 1.0


def test_unknown_terms_list_their_nearest_classes(knowledge: HouseholdKnowledge) -> None:
    grounding = knowledge.resolve("dubbelfris")
    assert not grounding.known and grounding.kind == "unknown" and grounding.score == 0.0
    assert len(grounding.nearest) == 5
    scores = [s for _, s in grounding.nearest]
    assert scores == sorted(scores, reverse=True) and all(-1.0 <= s <= 1.0 for s in scores)
    assert all(name in knowledge.ontology.classes for name, _ in grounding.nearest)


def test_kinds_restrict_matches(knowledge: HouseholdKnowledge) -> None:
    assert knowledge.resolve("cup of tea").ontology_class == "cup"
    assert knowledge.resolve("cup of tea", kinds=("need",)).ontology_class == "making_tea"
    grounding = knowledge.resolve("pepper grinder", kinds=["room"])
    assert grounding.kind in ("room", "unknown")
    assert all(knowledge.ontology.classes[n].kind == "room" for n, _ in grounding.nearest)
    with pytest.raises(ValueError, match="unknown grounding kinds"):
        knowledge.resolve("cup", kinds=("animal",))


def test_labels_map_to_existing_classes(knowledge: HouseholdKnowledge) -> None:
    labels = knowledge.labels()
    assert len(labels) > 800
    for label, (kind, cls) in labels.items():
        assert knowledge.ontology.classes[cls].kind == kind, label
        assert knowledge.resolve(label).ontology_class == cls, label


def test_plural_and_singular_rules() -> None:
    assert pluralise("knife") == "knives" and pluralise("cup of tea") == "cups of tea"
    assert pluralise("battery") == "batteries" and pluralise("box") == "boxes"
    assert singularise("knives") == "knife" and singularise("cups of tea") == "cup of tea"
    assert singularise("batteries") == "battery" and singularise("glass") == "glass"
    assert normalise_variants("the soda cans")[-1] == "soda can"


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=40))
def test_resolve_never_raises(text: str) -> None:
    grounding = HouseholdKnowledge.load().resolve(text)
    assert grounding.kind in GROUNDING_KINDS

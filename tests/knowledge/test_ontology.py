"""The shipped OWL file: loads from package data, covers the catalog, is consistent, is current."""

from __future__ import annotations

import shutil
import time
from pathlib import Path

import pytest

from knowledge.build_ontology import PACKAGE_DIR, build_owl, label_texts, read_source
from knowledge.household_knowledge import HouseholdKnowledge, load_label_vectors
from knowledge.ontology import ONTOLOGY_IRI, SOURCE_FILE, Ontology, load_ontology, ontology_path
from sim.catalog_loader import load_catalog

REQUIRED_CATEGORIES = (
    "Drink", "Food", "Fruit", "Snack", "Tableware", "Cutlery", "Cookware", "Tool", "Electronics",
    "OfficeSupply", "Toy", "CleaningSupply", "Toiletry", "Decoration", "Container", "Bedding",
)
REQUIRED_NEEDS = (
    "thirst", "hunger", "cutting", "writing", "reading", "cleaning_spill", "washing_hands",
    "brushing_teeth", "drying", "playing", "music", "light", "keeping_warm", "fixing", "hammering",
    "measuring", "calling", "computing", "watching_tv", "eating_soup",
)


@pytest.fixture(scope="module")
def onto() -> Ontology:
    return load_ontology()


def test_every_catalog_type_is_a_class_of_its_kind(onto: Ontology) -> None:
    catalog = load_catalog()
    assert set(catalog.room_types) <= set(onto.rooms)
    assert set(catalog.furniture_types) <= set(onto.furniture)
    assert set(catalog.object_types) <= set(onto.objects)


def test_every_catalog_label_resolves_to_its_type_or_a_category_holding_it(onto: Ontology) -> None:
    knowledge = HouseholdKnowledge.load()
    catalog = load_catalog()
    wrong = []
    for types in (catalog.room_types, catalog.furniture_types, catalog.object_types):
        for name, entry in types.items():
            for label in entry.labels:
                grounding = knowledge.resolve(label)
                target = grounding.ontology_class
                ok = target == name or (grounding.kind == "category" and name in onto.members(target or ""))
                if not ok or grounding.score != 1.0:
                    wrong.append((label, name, grounding.kind, target))
    assert not wrong, wrong


def test_categories_needs_and_relations_are_there(onto: Ontology) -> None:
    assert set(REQUIRED_CATEGORIES) <= set(onto.categories)
    assert set(REQUIRED_NEEDS) <= set(onto.needs) and len(onto.needs) >= 20
    for name in onto.objects:
        cls = onto.classes[name]
        assert cls.parents, f"{name} has no category"
        assert cls.typically_in or any(onto.classes[c].typically_in for c in onto.ancestors[name]), name
        assert cls.typically_on or any(onto.classes[c].typically_on for c in onto.ancestors[name]), name
    for name in onto.needs:
        assert onto.classes[name].labels, name
    assert "Fruit" in onto.ancestors["apple"] and "Food" in onto.ancestors["apple"]
    assert onto.classes["glass"].typically_in[0] == "kitchen"


def test_labels_cover_synonyms_plurals_and_need_phrasings() -> None:
    labels = HouseholdKnowledge.load().labels()
    expected = {
        "living room": ("room", "living_room"), "lounge": ("room", "living_room"),
        "couch": ("furniture", "sofa"), "sofa": ("furniture", "sofa"),
        "fridge": ("furniture", "fridge"), "refrigerator": ("furniture", "fridge"),
        "soda": ("object", "soda_can"), "soda can": ("object", "soda_can"), "coke": ("object", "soda_can"),
        "cola": ("object", "soda_can"), "glass of water": ("object", "glass"), "glasses": ("object", "glass"),
        "knives": ("object", "knife"), "thirsty": ("need", "thirst"), "something to drink": ("need", "thirst"),
        "a drink": ("need", "thirst"), "hungry": ("need", "hunger"), "cold": ("need", "keeping_warm"),
        "dirty hands": ("need", "washing_hands"), "fruit": ("category", "Fruit"), "drink": ("category", "Drink"),
    }
    for label, target in expected.items():
        assert labels.get(label) == target, label
    assert all(label == label.lower().strip() for label in labels)


def test_owl_is_rdf_xml_with_declared_annotations_and_loads_in_a_fresh_world() -> None:
    import owlready2

    text = ontology_path().read_text("utf-8")
    assert text.startswith("<?xml") and "<rdf:RDF" in text
    assert '<owl:AnnotationProperty rdf:about="http://www.w3.org/2000/01/rdf-schema#label"' in text
    world = owlready2.World()
    onto = world.get_ontology(ONTOLOGY_IRI).load(fileobj=open(ontology_path(), "rb"))
    assert onto.Kitchen is not None and onto.SodaCan is not None and onto.Thirst is not None
    assert len(list(onto.classes())) > 150
    world.close()


def test_shipped_files_match_the_table() -> None:
    classes = read_source(PACKAGE_DIR / SOURCE_FILE)
    assert build_owl(classes) == ontology_path().read_bytes(), "run python -m knowledge.build_ontology"
    assert build_owl(classes) == build_owl(classes)
    texts, vectors = load_label_vectors()
    assert texts == label_texts(classes), "label vectors are stale: run python -m knowledge.build_ontology"
    assert vectors.dtype.name == "float32" and vectors.shape == (len(texts), 384)


@pytest.mark.skipif(shutil.which("java") is None, reason="HermiT needs Java (install default-jre-headless)")
def test_hermit_finds_the_ontology_consistent(tmp_path: Path) -> None:
    import owlready2

    world = owlready2.World()
    onto = world.get_ontology(ONTOLOGY_IRI).load(fileobj=open(ontology_path(), "rb"))
    started = time.perf_counter()
    with onto:
        owlready2.sync_reasoner_hermit(world, infer_property_values=False, debug=0)
    elapsed = time.perf_counter() - started
    inconsistent = list(world.inconsistent_classes())
    assert not inconsistent, f"unsatisfiable classes: {inconsistent}"
    assert onto.Glass in onto.Drinkware.descendants()
    print(f"HermiT: consistent in {elapsed:.2f} s")
    world.close()

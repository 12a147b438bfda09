"""The need classifier: its training, the shipped one, and how the parser ranks needs with it."""

from __future__ import annotations

import numpy as np
import pytest

from knowledge import need_classifier
from knowledge.household_knowledge import HouseholdKnowledge
from knowledge.need_classifier import NeedClassifier
from knowledge.parser import CommandParser


def _clusters(seed: int = 0) -> tuple[np.ndarray, list[str], np.ndarray]:
    """Unit vectors scattered about three centres, the centres, and who owns each vector."""
    rng = np.random.default_rng(seed)
    centres = np.eye(3, 8)
    vectors = np.vstack([centres[i] + 0.3 * rng.standard_normal((20, 8)) for i in range(3)])
    vectors /= np.linalg.norm(vectors, axis=1, keepdims=True)
    return vectors, ["thirst"] * 20 + ["hunger"] * 20 + [""] * 20, centres


def test_training_separates_clusters_and_is_deterministic() -> None:
    vectors, owners, centres = _clusters()
    needs, weights, bias = need_classifier.train(vectors, owners)
    assert needs == ["", "hunger", "thirst"]
    assert weights.shape == (3, 8) and bias.shape == (3,)
    probabilities = NeedClassifier(needs, weights, bias).probabilities(centres)
    assert np.allclose(probabilities.sum(axis=1), 1.0, atol=1e-5)
    assert [needs[i] for i in probabilities.argmax(axis=1)] == ["thirst", "hunger", ""]
    again = need_classifier.train(vectors, owners)
    assert np.array_equal(again[1], weights) and np.array_equal(again[2], bias)


def test_training_refuses_one_class_and_mismatched_rows() -> None:
    vectors, _, _ = _clusters()
    with pytest.raises(ValueError, match="two classes"):
        need_classifier.train(vectors, ["thirst"] * len(vectors))
    with pytest.raises(ValueError, match="owners"):
        need_classifier.train(vectors, ["thirst", ""])


def test_a_classifier_of_the_wrong_shape_is_refused() -> None:
    with pytest.raises(ValueError, match="weights"):
        NeedClassifier(["", "thirst"], np.zeros((3, 8), np.float32), np.zeros(2, np.float32))


@pytest.fixture(scope="module")
def knowledge() -> HouseholdKnowledge:
    return HouseholdKnowledge.load()


def test_the_shipped_classifier_covers_every_need_and_fits_its_sentences(knowledge: HouseholdKnowledge) -> None:
    classifier = knowledge.need_classifier()
    assert classifier is not None
    texts, owners, vectors = knowledge.need_prototypes()
    assert set(classifier.needs) == set(owners)
    predicted = [classifier.needs[i] for i in classifier.probabilities(vectors).argmax(axis=1)]
    assert np.mean([p == o for p, o in zip(predicted, owners)]) > 0.9


@pytest.mark.parametrize(
    ("command", "need"),
    [
        # nearest sentence alone: brushing teeth ("dry", "mouth"); the classifier weighs them all
        ("my mouth is so dry after that curry", "thirst"),
        # nearest sentence alone: carrying ("laundry")
        ("I need to phone the laundry service", "calling"),
    ],
)
def test_the_classifier_reorders_what_one_sentence_would_decide(knowledge: HouseholdKnowledge, command: str, need: str) -> None:
    assert CommandParser(knowledge).parse(command).need == need

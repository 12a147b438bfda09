"""The shipped CNN weights: the catalog's label set, well-formed output, right on fresh renders."""

from __future__ import annotations

import functools

import numpy as np
import pytest
import torch

from perception.cnn_classifier import (
    KINDS,
    CnnClassifier,
    WeightsError,
    head_from_bytes,
    prepare_crop,
)
from sim.catalog_loader import load_catalog
from sim.crop_dataset import CropSet, letterbox, render_crop_sets

FRESH_SEED = 20_261_214  # neither the training seed nor the held-out one
MIN_FRESH_ACCURACY = 0.8


@functools.cache
def fresh() -> dict[str, CropSet]:
    return render_crop_sets(seed=FRESH_SEED, objects_per_class=1, furniture_per_class=2)


def test_labels_are_the_catalog_types() -> None:
    catalog = load_catalog()
    classifier = CnnClassifier.load()
    assert classifier.labels("object") == tuple(catalog.object_types)
    assert classifier.labels("furniture") == tuple(catalog.furniture_types)
    assert CnnClassifier.load() is classifier  # loaded once


@pytest.mark.parametrize("kind", KINDS)
def test_fresh_renders_are_mostly_right(kind: str) -> None:
    crops = fresh()[kind]
    results = CnnClassifier.load().classify(list(crops.images), kind)
    predicted = [r[0][0] for r in results]
    truth = [crops.class_names[i] for i in crops.labels]
    accuracy = np.mean([p == t for p, t in zip(predicted, truth)])
    assert len(truth) >= 30
    assert accuracy >= MIN_FRESH_ACCURACY, list(zip(truth, predicted))


def test_output_is_top5_best_first_any_crop_size() -> None:
    rng = np.random.default_rng(0)
    classifier = CnnClassifier.load()
    crops = [rng.integers(0, 256, size=(h, w, 3), dtype=np.uint8)
             for h, w in ((1, 1), (7, 19), (240, 60), (48, 48), (120, 320))]
    for kind in KINDS:
        results = classifier.classify(crops, kind)
        assert len(results) == len(crops)
        for top in results:
            labels = [label for label, _ in top]
            scores = [score for _, score in top]
            assert len(top) == 5 and len(set(labels)) == 5
            assert set(labels) <= set(classifier.labels(kind))
            assert scores == sorted(scores, reverse=True)
            assert all(0.0 <= s <= 1.0 for s in scores) and sum(scores) <= 1.0 + 1e-6
    assert classifier.classify([], "object") == []
    rgba = np.zeros((20, 20, 4), dtype=np.uint8)
    assert len(classifier.classify([rgba], "object")) == 1


def test_bad_input_is_named() -> None:
    classifier = CnnClassifier.load()
    with pytest.raises(ValueError, match="object, furniture"):
        classifier.classify([np.zeros((8, 8, 3), np.uint8)], "appliance")
    with pytest.raises(ValueError, match="crop 1 is empty"):
        empty = [np.zeros((8, 8, 3), np.uint8), np.zeros((0, 8, 3), np.uint8)]
        classifier.classify(empty, "object")
    with pytest.raises(ValueError, match="uint8"):
        classifier.classify([np.zeros((8, 8, 3), np.float32)], "object")
    with pytest.raises(WeightsError, match="not a readable weights file"):
        head_from_bytes(b"not torch", source="x.pt")
    with pytest.raises(WeightsError, match="format"):
        import io
        buffer = io.BytesIO()
        torch.save({"format": "other"}, buffer)
        head_from_bytes(buffer.getvalue(), source="x.pt")


def test_inference_letterbox_matches_training() -> None:
    rng = np.random.default_rng(1)
    for h, w in ((3, 50), (61, 17), (32, 32), (200, 240), (1, 1)):
        crop = rng.integers(0, 256, size=(h, w, 3), dtype=np.uint8)
        for size in (32, 48):
            np.testing.assert_array_equal(prepare_crop(crop, size), letterbox(crop, size))

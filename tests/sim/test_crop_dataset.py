"""Training crops: balanced over every catalog type, the right shapes, the same per seed."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from sim.catalog_loader import load_catalog
from sim.crop_dataset import (
    DEFAULT_SIZE_PX,
    PAD_VALUE,
    CropSet,
    class_names,
    letterbox,
    render_crop_sets,
)

PER_CLASS = 2


@functools.cache
def crops(seed: int) -> dict[str, CropSet]:
    return render_crop_sets(seed=seed, objects_per_class=PER_CLASS, furniture_per_class=PER_CLASS)


def test_every_catalog_type_has_its_share() -> None:
    catalog = load_catalog()
    sets = crops(5)
    assert sets["object"].class_names == tuple(catalog.object_types)
    assert sets["furniture"].class_names == tuple(catalog.furniture_types)
    for kind, crop_set in sets.items():
        counts = np.bincount(crop_set.labels, minlength=len(crop_set.class_names))
        assert counts.tolist() == [PER_CLASS] * len(crop_set.class_names), kind


@pytest.mark.parametrize("kind", ["object", "furniture"])
def test_shapes_and_ranges(kind: str) -> None:
    crop_set = crops(5)[kind]
    size = DEFAULT_SIZE_PX[kind]
    n = len(crop_set)
    assert crop_set.kind == kind
    assert crop_set.images.shape == (n, size, size, 3) and crop_set.images.dtype == np.uint8
    assert crop_set.labels.dtype == np.int64
    assert crop_set.distance_m.shape == crop_set.visible_px.shape == (n,)
    far = 3.3 if kind == "object" else 5.5
    assert 0.2 < crop_set.distance_m.min() and crop_set.distance_m.max() <= far + 1e-3
    assert crop_set.visible_px.min() > 0
    # Rendered content, not bars alone (thin slivers, such as a leg cut by the frame, exist).
    content = (crop_set.images.reshape(n, -1) != PAD_VALUE).mean(axis=1)
    assert content.min() > 0.02 and content.mean() > 0.4


def test_same_seed_same_crops_other_seed_other_crops() -> None:
    again = render_crop_sets(seed=5, objects_per_class=PER_CLASS, furniture_per_class=PER_CLASS)
    for kind, crop_set in crops(5).items():
        np.testing.assert_array_equal(again[kind].images, crop_set.images)
        np.testing.assert_array_equal(again[kind].labels, crop_set.labels)
        np.testing.assert_array_equal(again[kind].distance_m, crop_set.distance_m)
    other = crops(6)["object"]
    assert not np.array_equal(other.images, crops(5)["object"].images)


def test_letterbox_keeps_aspect_ratio() -> None:
    tall = np.zeros((40, 10, 3), dtype=np.uint8)
    out = letterbox(tall, 32)
    assert out.shape == (32, 32, 3)
    assert (out[:, :12] == PAD_VALUE).all() and (out[:, 20:] == PAD_VALUE).all()
    assert (out[:, 13:19] == 0).all()
    tiny = np.full((1, 1, 3), 7, dtype=np.uint8)
    assert (letterbox(tiny, 32) == 7).all()


def test_unknown_kind_names_the_kinds() -> None:
    with pytest.raises(ValueError, match="object, furniture"):
        class_names("appliance")

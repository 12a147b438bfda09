"""The passive-learning memory: histories, average semantic vectors, negative evidence."""

from __future__ import annotations

import numpy as np
import pytest

from executive.messages import Detection
from perception.surface_memory import SurfaceMemory

AXES = {"hammer": 0, "screwdriver": 0, "wrench": 0, "cup": 1, "glass": 1, "plate": 1, "ball": 2}


class FakeKnowledge:
    def embed(self, texts: list[str]) -> np.ndarray:
        out = np.zeros((len(texts), 4))
        for i, t in enumerate(texts):
            v = np.zeros(4)
            v[AXES.get(t.replace(" ", "_"), 3)] = 1.0
            v[3] += 0.1 * (hash(t) % 3)  # label-specific wiggle, same axis family
            out[i] = v / np.linalg.norm(v)
        return out


def seen(label: str, conf: float = 0.9) -> Detection:
    return Detection(label, conf, "object", (1.0, 2.0, 0.8), (0.1, 0.1, 0.1), (0, 0, 1, 1), 0.0)


def test_surfaces_ranked_by_similarity_to_the_target() -> None:
    memory = SurfaceMemory(FakeKnowledge())
    memory.observe("furn_0", [seen("hammer"), seen("wrench")], now_s=1.0)
    memory.observe("furn_1", [seen("cup"), seen("plate")], now_s=2.0)
    memory.observe("furn_2", [seen("ball")], now_s=3.0)
    assert [fid for fid, _ in memory.rank("glass")][0] == "furn_1"
    assert [fid for fid, _ in memory.rank("screwdriver")][0] == "furn_0"
    hist = memory.history("furn_1")
    assert [s.label for s in hist] == ["cup", "plate"] and hist[0].stamp_s == 2.0 and hist[0].position_m == (1.0, 2.0, 0.8)


def test_negative_evidence_decays_absent_labels() -> None:
    memory = SurfaceMemory(FakeKnowledge(), miss_decay=0.5)
    memory.observe("t", [seen("cup", 1.0)], now_s=0.0)
    memory.observe("t", [seen("hammer", 1.0)], now_s=1.0)  # the cup is gone, a hammer arrived
    assert memory.label_weights("t") == {"cup": 0.5, "hammer": 1.0}
    memory.surface_in_view_without("t", now_s=2.0)
    assert memory.label_weights("t") == {"cup": 0.25, "hammer": 0.5}
    assert memory.views("t") == 3
    # what kind of surface it is does not decay: the cup seen there once still counts
    k = FakeKnowledge()
    expected = (k.embed(["cup"])[0] + k.embed(["hammer"])[0]) / 2
    assert memory.semantic_vector("t") == pytest.approx(expected, abs=1e-9)


def test_the_semantic_vector_counts_each_label_once_it_is_sure() -> None:
    k = FakeKnowledge()
    memory = SurfaceMemory(k)
    for t in range(20):  # the laptop in every frame, the pencil in two
        memory.observe("t", [seen("laptop", 1.0)] + ([seen("pencil", 1.0)] if t < 2 else []), now_s=float(t))
    expected = (k.embed(["laptop"])[0] + k.embed(["pencil"])[0]) / 2
    assert memory.semantic_vector("t") == pytest.approx(expected, abs=1e-9)


def test_vector_is_the_weighted_mean_and_round_trips() -> None:
    k = FakeKnowledge()
    memory = SurfaceMemory(k)
    memory.observe("t", [seen("cup", 0.6), seen("ball", 0.2)], now_s=5.0)
    expected = (0.6 * k.embed(["cup"])[0] + 0.2 * k.embed(["ball"])[0]) / 0.8
    assert memory.semantic_vector("t") == pytest.approx(expected, abs=1e-9)
    entry = memory.to_json("t")
    restored = SurfaceMemory(k)
    restored.restore("t", entry["memory"])  # type: ignore[arg-type]
    assert restored.semantic_vector("t") == pytest.approx(expected, abs=1e-4)
    assert restored.history("t") == memory.history("t")
    assert SurfaceMemory(k).semantic_vector("nothing") is None

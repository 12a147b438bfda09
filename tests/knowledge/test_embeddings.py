"""The MiniLM encoder (int8 and float32 onnxruntime layers, numpy layers) against
sentence-transformers, and the lazy cached embedder."""

from __future__ import annotations

import os

import numpy as np
import pytest

from knowledge import encoder_ranges
from knowledge.embeddings import CachedEmbedder, MiniLMEncoder, default_model_path
from knowledge.household_knowledge import HouseholdKnowledge

PHRASES = [
    "thirsty", "drink", "glass", "cup", "hammer", "screwdriver", "a glass of water", "pringles",
    "dubbelfris", "chips bag", "I would like something to eat", "bring me the remote control",
    "living room", "the kitchen", "bedside table", "nightstand", "refrigerator", "couch",
    "my hands are dirty", "I spilled my drink", "something to write with", "cut a piece of paper",
    "Robot, could you please go to the office?", "rubik's cube", "tape measure", "toothbrush",
    "a very long sentence about the weather and many other things that are not household objects",
    "coke", "", "ÄÖÜ café naïve",
]


@pytest.fixture(scope="module")
def encoder() -> MiniLMEncoder:
    return MiniLMEncoder.load()


@pytest.fixture(scope="module")
def float_encoder() -> MiniLMEncoder:
    return MiniLMEncoder.load(backend="onnx")


def test_encoder_matches_sentence_transformers(encoder: MiniLMEncoder, float_encoder: MiniLMEncoder) -> None:
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    sentence_transformers = pytest.importorskip("sentence_transformers")
    reference = sentence_transformers.SentenceTransformer(str(default_model_path()), device="cpu")
    expected = reference.encode(PHRASES, normalize_embeddings=True, convert_to_numpy=True)
    cosine = (float_encoder.encode(PHRASES) * expected).sum(axis=1)
    assert cosine.min() >= 0.999, dict(zip(PHRASES, cosine.round(5)))
    cosine = (encoder.encode(PHRASES) * expected).sum(axis=1)
    assert cosine.min() >= 0.98 and np.median(cosine) >= 0.995, dict(zip(PHRASES, cosine.round(4)))


def test_int8_layers_are_the_default_and_float_onnx_agrees_with_numpy(encoder: MiniLMEncoder,
                                                                       float_encoder: MiniLMEncoder) -> None:
    pytest.importorskip("onnxruntime")
    assert encoder.backend == "int8" and float_encoder.backend == "onnx"
    numpy_encoder = MiniLMEncoder.load(backend="numpy")
    assert numpy_encoder.backend == "numpy"
    cosine = (float_encoder.encode(PHRASES) * numpy_encoder.encode(PHRASES)).sum(axis=1)
    assert cosine.min() >= 0.99999, dict(zip(PHRASES, cosine.round(6)))


def test_an_int8_vector_does_not_depend_on_its_batch(encoder: MiniLMEncoder) -> None:
    """Each token's activations are scaled on their own, so a phrase encodes the same alone or
    beside a long sentence, to float32 rounding of matrices of another shape (a batch-wide
    scale moved it by about 1e-3)."""
    alone = encoder.encode(["a cup"])[0]
    beside = encoder.encode(["a very long sentence about the weather and many other things", "a cup"])[1]
    np.testing.assert_allclose(alone, beside, atol=1e-6)


def test_the_shipped_ranges_cover_every_dense_input() -> None:
    ranges = encoder_ranges.load()
    assert ranges is not None, f"{encoder_ranges.RANGES_FILE} is missing: run python -m knowledge.build_ontology"
    for layer in range(6):
        p = f"encoder.layer.{layer}."
        sizes = {key: ranges[p + key].shape for key in ("attention.self", "attention.output.dense", "intermediate.dense", "output.dense")}
        assert sizes == {"attention.self": (384,), "attention.output.dense": (384,), "intermediate.dense": (384,),
                         "output.dense": (1536,)}
    assert all((value > 0).all() for value in ranges.values())


def test_int8_needs_ranges_and_ranges_need_the_numpy_layers(encoder: MiniLMEncoder) -> None:
    pytest.importorskip("onnxruntime")
    with pytest.raises(ValueError, match="int8 encoder needs the dense-input ranges"):
        MiniLMEncoder(weights=_small_bert(np.random.default_rng(0)), tokenizer=None, num_heads=2, backend="int8")
    with pytest.raises(ValueError, match="measured with the numpy layers"):
        encoder.dense_input_ranges(["a cup"])


def _small_bert(rng: np.random.Generator, *, dim: int = 8, layers: int = 2, inner: int = 16) -> dict[str, np.ndarray]:
    def w(*shape: int) -> np.ndarray:
        return rng.normal(0.0, 0.5, shape).astype(np.float32)

    weights = {"embeddings.word_embeddings.weight": w(50, dim), "embeddings.position_embeddings.weight": w(20, dim),
               "embeddings.token_type_embeddings.weight": w(2, dim), "embeddings.LayerNorm.weight": w(dim) + 1,
               "embeddings.LayerNorm.bias": w(dim)}
    for i in range(layers):
        p = f"encoder.layer.{i}."
        for name, shape in [("attention.self.query", (dim, dim)), ("attention.self.key", (dim, dim)),
                            ("attention.self.value", (dim, dim)), ("attention.output.dense", (dim, dim)),
                            ("intermediate.dense", (inner, dim)), ("output.dense", (dim, inner))]:
            weights[p + name + ".weight"], weights[p + name + ".bias"] = w(*shape), w(shape[0])
        for norm in ("attention.output.LayerNorm", "output.LayerNorm"):
            weights[p + norm + ".weight"], weights[p + norm + ".bias"] = w(dim) + 1, w(dim)
    return weights


def _two_packed_texts() -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray]:
    """The tiny random BERT and the embedded tokens of two texts (2 and 3 tokens) packed together
    with the mask that keeps them apart."""
    rng = np.random.default_rng(7)
    weights = _small_bert(rng)
    x = rng.normal(0.0, 1.0, (5, 8)).astype(np.float32)
    apart = np.full((5, 5), -1e9, dtype=np.float32)
    apart[:2, :2] = apart[2:, 2:] = 0.0
    return weights, x, apart


def test_the_written_onnx_graph_computes_the_numpy_layers() -> None:
    """Any slip in the hand-written protobuf (a field number, a transpose) shows here on a tiny
    random BERT with two heads and two texts packed together."""
    pytest.importorskip("onnxruntime")
    from knowledge.encoder_graph import OnnxEncoderLayers

    weights, x, apart = _two_packed_texts()
    reference = MiniLMEncoder(weights=weights, tokenizer=None, num_heads=2, backend="numpy")._forward(x, apart)
    np.testing.assert_allclose(OnnxEncoderLayers(weights, num_heads=2)(x, apart), reference, atol=1e-4)


def test_the_int8_graph_stays_near_the_numpy_layers() -> None:
    """The int8 graph (smoothing, per-token levels, 7-bit weights) on the tiny BERT, calibrated
    with the numpy layers' own dense inputs: each token's hidden state within a cosine of 0.99,
    where a wrong scale or a transposed weight lands far off."""
    pytest.importorskip("onnxruntime")
    from knowledge.encoder_graph import OnnxEncoderLayers

    weights, x, apart = _two_packed_texts()
    ranges: dict[str, np.ndarray] = {}

    def observe(key: str, values: np.ndarray) -> None:
        ranges[key] = np.abs(values).max(axis=0)

    reference = MiniLMEncoder(weights=weights, tokenizer=None, num_heads=2, backend="numpy")._forward(x, apart, observe)
    assert len(ranges) == 8  # two layers, four dense inputs each
    hidden = OnnxEncoderLayers(weights, num_heads=2, input_ranges=ranges)(x, apart)
    cosine = (hidden * reference).sum(axis=1) / np.linalg.norm(hidden, axis=1) / np.linalg.norm(reference, axis=1)
    assert cosine.min() >= 0.99, cosine
    assert not np.allclose(hidden, reference, atol=1e-4)  # it did run in int8


def test_an_unknown_backend_is_refused() -> None:
    with pytest.raises(ValueError, match="unknown encoder backend 'gpu'"):
        MiniLMEncoder(weights=_small_bert(np.random.default_rng(0)), tokenizer=None, num_heads=2, backend="gpu")


def test_vectors_are_unit_float32_and_batch_independent(encoder: MiniLMEncoder) -> None:
    batch = encoder.encode(["a cup", "a much longer phrase about mugs and glasses"])
    single = encoder.encode(["a cup"])
    assert batch.dtype == np.float32 and batch.shape == (2, 384)
    np.testing.assert_allclose(np.linalg.norm(batch, axis=1), 1.0, atol=1e-5)
    np.testing.assert_allclose(batch[0], single[0], atol=1e-5)
    assert encoder.encode([]).shape == (0, 384)


def test_similarities_are_as_expected(encoder: MiniLMEncoder) -> None:
    thirsty, drink, glass, cup = encoder.encode(["thirsty", "drink", "glass", "cup"])
    assert thirsty @ drink == pytest.approx(0.66, abs=0.03)
    assert glass @ cup == pytest.approx(0.50, abs=0.03)


def test_precomputed_phrases_never_load_the_model() -> None:
    def refuse() -> MiniLMEncoder:
        raise AssertionError("the model should not be loaded for precomputed phrases")

    vector = np.zeros(384, dtype=np.float32)
    vector[0] = 1.0
    embedder = CachedEmbedder(precomputed={"cup": vector}, encoder_factory=refuse)
    np.testing.assert_array_equal(embedder.embed(["cup", "cup"]), np.stack([vector, vector]))
    assert not embedder.model_loaded


def test_unknown_phrases_are_encoded_once_and_cached(encoder: MiniLMEncoder) -> None:
    calls = []

    def factory() -> MiniLMEncoder:
        calls.append(1)
        return encoder

    embedder = CachedEmbedder(precomputed={}, encoder_factory=factory, cache_size=2)
    first = embedder.embed(["stapler"])
    again = embedder.embed(["stapler"])
    np.testing.assert_array_equal(first, again)
    assert len(calls) == 1 and embedder.model_loaded


def test_shipped_label_vectors_match_the_encoder(encoder: MiniLMEncoder) -> None:
    knowledge = HouseholdKnowledge.load()
    labels = ["couch", "something to drink", "soda can", "glasses"]
    np.testing.assert_allclose(knowledge.embed(labels), encoder.encode(labels), atol=1e-4)
    assert knowledge.similarity("thirsty", "drink") == pytest.approx(0.66, abs=0.03)

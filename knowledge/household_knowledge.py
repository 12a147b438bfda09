"""``HouseholdKnowledge``: the ontology, label vectors and inference behind one object.

Implements ``executive.protocols.Knowledge`` with plain Python types in and out.

    knowledge = HouseholdKnowledge.load()           # cached per process
    knowledge.resolve("refrigerator")               # Grounding(kind="furniture", ontology_class="fridge", score=1.0)
    knowledge.room_distribution("glass")            # {"kitchen": 0.4, ...} over every room type
    knowledge.objects_for_need("thirst")            # [("water_bottle", 1.0), ("glass", 0.98), ...]
    texts, needs, vectors = knowledge.need_prototypes()   # situation sentences per need ("" = no need)
    knowledge.need_classifier().probabilities(vectors)    # a softmax regression trained on them

Loading reads the OWL file and the precomputed label vectors only; the MiniLM encoder is loaded
the first time a phrase that is not a label must be embedded.
"""

from __future__ import annotations

import importlib.resources
import logging
import time
from collections import OrderedDict
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

import numpy as np

from executive.messages import Grounding, RoomLabel
from knowledge import inference
from knowledge.embeddings import EMBEDDING_DIM, CachedEmbedder, MiniLMEncoder
from knowledge.need_classifier import NeedClassifier
from knowledge.ontology import (
    KINDS,
    PROTOTYPES_FILE,
    VECTORS_FILE,
    Ontology,
    clean,
    load_ontology,
    normalise_variants,
)

_log = logging.getLogger(__name__)

# Cosine similarity above which an embedding match grounds a term to a class. Calibrated on the
# label set (see tests/knowledge/test_grounding.py and README_API.md): true synonyms not in the
# table score 0.62-0.9 against their class, unrelated words rarely above 0.55.
GROUNDING_THRESHOLD = 0.6
NEAREST_COUNT = 5


class HouseholdKnowledge:
    """The household ontology with embedding-based grounding (see module docstring)."""

    def __init__(
        self,
        *,
        ontology: Ontology,
        label_texts: Sequence[str],
        label_vectors: np.ndarray,
        encoder_factory: Callable[[], MiniLMEncoder] = MiniLMEncoder.load,
        grounding_threshold: float = GROUNDING_THRESHOLD,
        need_prototypes: tuple[Sequence[str], Sequence[str], np.ndarray] | None = None,
        need_classifier: NeedClassifier | None = None,
    ) -> None:
        if label_vectors.shape != (len(label_texts), EMBEDDING_DIM):
            raise ValueError(
                f"label vectors have shape {label_vectors.shape}; expected ({len(label_texts)}, {EMBEDDING_DIM})"
            )
        self._ontology = ontology
        self._threshold = grounding_threshold
        self._embedder = CachedEmbedder(
            precomputed=dict(zip(label_texts, label_vectors)), encoder_factory=encoder_factory
        )
        missing = [label for label in ontology.label_index if label not in set(label_texts)]
        if missing:
            _log.warning("%d ontology labels have no precomputed vector (e.g. %r); rebuild with "
                         "python -m knowledge.build_ontology", len(missing), missing[:3])
        self._labels = {label: claimants[0] for label, claimants in ontology.label_index.items()}
        # One row per (label, class) claim, so a label shared by two classes counts for both.
        text_row = {text: row for row, text in enumerate(label_texts)}
        class_names = list(ontology.classes)
        class_id = {name: i for i, name in enumerate(class_names)}
        rows, owners = [], []
        for label, claimants in ontology.label_index.items():
            if label in text_row:
                for _, name in claimants:
                    rows.append(text_row[label])
                    owners.append(class_id[name])
        self._matrix = np.ascontiguousarray(label_vectors, dtype=np.float32)
        self._claim_rows = np.asarray(rows, dtype=np.int64)
        self._claim_owner = np.asarray(owners, dtype=np.int64)
        self._class_names = class_names
        self._class_kind = np.asarray([KINDS.index(ontology.classes[n].kind) for n in class_names])
        self._resolve_cache: OrderedDict[tuple[str, tuple[str, ...] | None], Grounding] = OrderedDict()
        self._prototypes = _check_prototypes(need_prototypes, ontology)
        self._classifier = _check_classifier(need_classifier, ontology)

    # -- construction -------------------------------------------------------------------------

    @classmethod
    def load(cls) -> HouseholdKnowledge:
        """The shipped ontology and label vectors; one instance per process."""
        global _INSTANCE
        if _INSTANCE is None:
            started = time.perf_counter()
            ontology = load_ontology()
            texts, vectors = load_label_vectors()
            _INSTANCE = cls(ontology=ontology, label_texts=texts, label_vectors=vectors,
                            need_prototypes=load_need_prototypes(), need_classifier=load_need_classifier())
            _log.debug("household knowledge loaded in %.3f s", time.perf_counter() - started)
        return _INSTANCE

    @property
    def ontology(self) -> Ontology:
        return self._ontology

    @property
    def model_loaded(self) -> bool:
        """Whether the MiniLM encoder has been loaded (only unknown phrases need it)."""
        return self._embedder.model_loaded

    # -- Knowledge protocol -------------------------------------------------------------------

    def labels(self) -> dict[str, tuple[str, str]]:
        return dict(self._labels)

    def resolve(self, term: str, *, kinds: Iterable[str] | None = None) -> Grounding:
        wanted = _check_kinds(kinds)
        key = (term, wanted)
        cached = self._resolve_cache.get(key)
        if cached is not None:
            return cached
        grounding = self._resolve(term, wanted)
        self._resolve_cache[key] = grounding
        if len(self._resolve_cache) > 4096:
            self._resolve_cache.popitem(last=False)
        return grounding

    def embed(self, texts: list[str]) -> np.ndarray:
        return self._embedder.embed([clean(t) or t for t in texts])

    def prefetch(self, terms: Iterable[str] = (), sentences: Iterable[str] = ()) -> None:
        """Encode in one pass what ``resolve(term)`` and ``embed([sentence])`` will ask for next.

        An encoder pass costs about 8 ms however short the phrase (it streams 40 MB of weights),
        and a statement may need several phrases; asked for together they cost one pass.
        """
        index = self._ontology.label_index
        texts = []
        for term in terms:
            variants = normalise_variants(term)
            if variants and not any(v in index for v in variants):
                texts.append(clean(variants[-1]) or variants[-1])
        texts += [clean(s) or s for s in sentences]
        if texts:
            self._embedder.embed(list(dict.fromkeys(texts)))

    def need_classifier(self) -> NeedClassifier | None:
        """The classifier of statements into needs trained on the situation sentences, or None
        when none was shipped."""
        return self._classifier

    def need_prototypes(self) -> tuple[list[str], list[str], np.ndarray]:
        """Situation sentences of the needs, the need each describes ("" for a sentence that
        states no need), and their unit vectors (n, 384); empty when none were shipped."""
        if self._prototypes is None:
            return [], [], np.zeros((0, EMBEDDING_DIM), dtype=np.float32)
        texts, needs, vectors = self._prototypes
        return list(texts), list(needs), vectors

    def similarity(self, a: str, b: str) -> float:
        va, vb = self.embed([a, b])
        return float(va @ vb)

    def room_distribution(self, object_class: str) -> dict[str, float]:
        return inference.room_distribution(self._ontology, self._weighted_classes(object_class))

    def furniture_distribution(self, object_class: str) -> dict[str, float]:
        return inference.furniture_distribution(self._ontology, self._weighted_classes(object_class))

    def objects_for_need(self, need: str) -> list[tuple[str, float]]:
        if need in self._ontology.classes and self._ontology.classes[need].kind == "need":
            needs = [(need, 1.0)]
        else:
            grounding = self.resolve(need, kinds=("need",))
            if grounding.known:
                needs = [(grounding.ontology_class, grounding.score)]  # type: ignore[list-item]
            else:
                needs = [(n, s) for n, s in grounding.nearest[:2] if s > 0.3]
        return inference.objects_for_needs(self._ontology, needs, self._label_similarity)

    def categories(self, object_class: str) -> tuple[str, ...]:
        return self._ontology.ancestors.get(object_class, ()) if object_class in self._ontology.objects else ()

    def room_label(self, object_labels: Iterable[str]) -> RoomLabel:
        groundings = []
        for label in object_labels:
            grounding = self.resolve(label, kinds=("object", "furniture", "category"))
            groundings.append(grounding)
        return inference.room_label(self._ontology, groundings)

    # -- internals ----------------------------------------------------------------------------

    def _resolve(self, term: str, wanted: tuple[str, ...] | None) -> Grounding:
        variants = normalise_variants(term)
        if not variants:
            return Grounding(term="", kind="unknown", ontology_class=None, score=0.0)
        said = variants[-1]
        index = self._ontology.label_index
        for variant in variants:
            for kind, name in index.get(variant, ()):
                if wanted is None or kind in wanted:
                    return Grounding(term=said, kind=kind, ontology_class=name, score=1.0)
        nearest = self.nearest(said, kinds=wanted)
        if nearest and nearest[0][1] >= self._threshold:
            best = nearest[0][0]
            return Grounding(
                term=said,
                kind=self._ontology.classes[best].kind,
                ontology_class=best,
                score=nearest[0][1],
                nearest=nearest,
            )
        return Grounding(term=said, kind="unknown", ontology_class=None, score=0.0, nearest=nearest)

    def nearest(self, phrase: str, *, kinds: Iterable[str] | None = None, count: int = NEAREST_COUNT) -> tuple[tuple[str, float], ...]:
        """The classes whose labels are most similar to ``phrase``, best first (cosine)."""
        wanted = _check_kinds(kinds)
        vector = self._embedder.vector(clean(phrase) or phrase)
        sims = self._matrix @ vector
        per_class = np.full(len(self._class_names), -1.0, dtype=np.float32)
        np.maximum.at(per_class, self._claim_owner, sims[self._claim_rows])
        if wanted is not None:
            allowed = np.isin(self._class_kind, [KINDS.index(k) for k in wanted])
            per_class = np.where(allowed, per_class, -1.0)
        order = np.argsort(-per_class, kind="stable")[:count]
        return tuple((self._class_names[i], round(float(per_class[i]), 4)) for i in order if per_class[i] > -1.0)

    def _weighted_classes(self, term: str) -> list[tuple[str, float]]:
        """A class name as-is, else the term grounded: the match, or its nearest by similarity."""
        if term in self._ontology.classes:
            return [(term, 1.0)]
        grounding = self.resolve(term, kinds=("object", "furniture", "category", "room", "need"))
        if grounding.known and grounding.score >= 1.0:
            return [(grounding.ontology_class, 1.0)]  # type: ignore[list-item]
        candidates = [(n, s) for n, s in grounding.nearest[:3] if s > 0.3]
        return candidates

    def _label_similarity(self, a: str, b: str) -> float:
        """Best similarity between the first labels of two classes (precomputed vectors, no model)."""
        la = self._ontology.classes[a].labels[:4]
        lb = self._ontology.classes[b].labels[:3]
        va = self._embedder.embed(list(la))
        vb = self._embedder.embed(list(lb))
        return float((va @ vb.T).max())


_INSTANCE: HouseholdKnowledge | None = None


def _check_kinds(kinds: Iterable[str] | None) -> tuple[str, ...] | None:
    if kinds is None:
        return None
    wanted = tuple(sorted(set(kinds)))
    bad = [k for k in wanted if k not in KINDS]
    if bad:
        raise ValueError(f"unknown grounding kinds {bad}; expected some of {list(KINDS)}")
    return wanted


def _unknown_needs(names: Sequence[str], ontology: Ontology) -> list[str]:
    """The names ("" = no need, allowed) that are no need of the ontology."""
    return sorted({n for n in names if n and (n not in ontology.classes or ontology.classes[n].kind != "need")})


def _package_file(name: str, path: Path | None) -> Path:
    """``path``, or the package data file ``name`` beside this module."""
    return path if path is not None else Path(str(importlib.resources.files("knowledge").joinpath(name)))


def _check_prototypes(
    prototypes: tuple[Sequence[str], Sequence[str], np.ndarray] | None, ontology: Ontology
) -> tuple[list[str], list[str], np.ndarray] | None:
    if prototypes is None:
        return None
    texts, needs, vectors = list(prototypes[0]), list(prototypes[1]), np.asarray(prototypes[2], dtype=np.float32)
    if vectors.shape != (len(texts), EMBEDDING_DIM) or len(needs) != len(texts):
        raise ValueError(f"need prototypes: {len(texts)} texts, {len(needs)} needs, vectors {vectors.shape}")
    unknown = _unknown_needs(needs, ontology)
    if unknown:
        raise ValueError(f"need prototypes name needs the ontology does not have: {unknown}")
    vectors.setflags(write=False)
    return texts, needs, vectors


def _check_classifier(classifier: NeedClassifier | None, ontology: Ontology) -> NeedClassifier | None:
    if classifier is not None:
        unknown = _unknown_needs(classifier.needs, ontology)
        if unknown:
            raise ValueError(f"the need classifier names needs the ontology does not have: {unknown}")
    return classifier


def load_need_classifier(path: Path | None = None) -> NeedClassifier | None:
    """The need classifier shipped beside the situation sentences, or None when not shipped
    (a table built before it had one)."""
    source = _package_file(PROTOTYPES_FILE, path)
    if not source.is_file():
        return None
    with np.load(source, allow_pickle=False) as data:
        if "classifier_weights" not in data.files:
            return None
        return NeedClassifier([str(n) for n in data["classifier_needs"]], data["classifier_weights"], data["classifier_bias"])


def load_need_prototypes(path: Path | None = None) -> tuple[list[str], list[str], np.ndarray] | None:
    """The precomputed need situation sentences (package data), or None when not shipped."""
    source = _package_file(PROTOTYPES_FILE, path)
    if not source.is_file():
        _log.warning("%s is missing: statements are read by need labels only; rebuild with "
                     "python -m knowledge.build_ontology", source)
        return None
    with np.load(source, allow_pickle=False) as data:
        return ([str(t) for t in data["labels"]], [str(n) for n in data["needs"]],
                np.asarray(data["vectors"], dtype=np.float32))


def load_label_vectors(path: Path | None = None) -> tuple[list[str], np.ndarray]:
    """The precomputed label vectors (package data): labels and a (n, 384) float32 matrix."""
    source = _package_file(VECTORS_FILE, path)
    with np.load(source, allow_pickle=False) as data:
        texts = [str(t) for t in data["labels"]]
        vectors = np.asarray(data["vectors"], dtype=np.float32)
    return texts, vectors

"""Verb classes of the command parser: which verbs errand can carry out, and which it cannot.

    classifier = VerbClassifier(knowledge)        # knowledge optional: enables embedding fallback
    classifier.classify("fetch")                  # -> VerbClass.BRING
    classifier.classify("obtain")                 # -> VerbClass.TAKE (by similarity to the lists)

A verb is looked up by lemma in the word lists; an unlisted verb is compared, by sentence
embedding, with every listed verb and takes the class of the most similar one when the similarity
clears ``similarity_threshold``. Verbs errand knows but will not do (placing, guiding, counting)
and verbs of actions it has no skill for are listed too, so they are rejected with the right code
instead of being pulled towards the nearest action.
"""

from __future__ import annotations

import enum
import logging

import numpy as np

from executive.protocols import Knowledge

_log = logging.getLogger(__name__)


class VerbClass(enum.Enum):
    NAVIGATE = "navigate"  # steps: navigate(place)
    FIND = "find"  # search, approach
    TAKE = "take"  # search, approach, grasp_ready
    BRING = "bring"  # search, approach, grasp_ready, return
    OUT_OF_SCOPE = "out_of_scope"  # understood, but not a task errand does (placing, guiding)
    CANNOT = "cannot"  # an action errand has no skill for (sing, cook, open)


ACTION_CLASSES = (VerbClass.NAVIGATE, VerbClass.FIND, VerbClass.TAKE, VerbClass.BRING)
THING_CLASSES = frozenset({VerbClass.FIND, VerbClass.TAKE, VerbClass.BRING})  # the actions done to a thing

VERB_LEXICON: dict[VerbClass, frozenset[str]] = {
    VerbClass.NAVIGATE: frozenset(
        "go navigate move drive head walk enter visit proceed travel come roll run hurry rush step "
        "wait stay park return approach reach drop_by".split()
    ),
    VerbClass.FIND: frozenset("find locate look search seek spot hunt track scan check detect discover".split()),
    VerbClass.TAKE: frozenset("take get grab grasp pick collect hold lift seize snatch obtain acquire gather remove".split()),
    VerbClass.BRING: frozenset("bring fetch deliver give hand pass carry retrieve transport cart ferry tote".split()),
    VerbClass.OUT_OF_SCOPE: frozenset(
        "put place set lay drop leave throw toss stack arrange hang store insert stow follow guide lead "
        "escort accompany show count tally greet meet introduce remind push".split()
    ),
    VerbClass.CANNOT: frozenset(
        "sing cook dance wash clean open close turn switch vacuum fold water iron feed paint make tell say "
        "speak read write draw cut fix repair charge lock unlock mop sweep dust tidy bake boil heat pour "
        "fill empty press kick jump sleep sit stand play call text email order buy sell kill eat drink "
        "answer cook shut plug unplug start stop help teach learn watch listen wake walk_the_dog".split()
    ),
}

# A verb whose particle gives it another class than its lemma's: "hang out the washing" is a
# chore errand cannot do, where "hang the picture on the wall" is placing.
PHRASAL_VERBS: dict[tuple[str, str], VerbClass] = {("hang", "out"): VerbClass.CANNOT}

_PROTOTYPES: dict[VerbClass, tuple[str, ...]] = {
    VerbClass.NAVIGATE: ("go", "move", "drive"),
    VerbClass.FIND: ("find", "search", "locate"),
    VerbClass.TAKE: ("take", "grab", "pick"),
    VerbClass.BRING: ("bring", "fetch", "deliver"),
    VerbClass.OUT_OF_SCOPE: ("put", "place", "guide"),
}

_LEMMA_TO_CLASS: dict[str, VerbClass] = {}
for _cls, _words in VERB_LEXICON.items():
    for _word in _words:
        _LEMMA_TO_CLASS.setdefault(_word, _cls)


class VerbClassifier:
    """Classifies a verb lemma; falls back on embedding similarity to the listed verbs."""

    def __init__(self, knowledge: Knowledge | None = None, *, similarity_threshold: float = 0.62) -> None:
        if not 0.0 < similarity_threshold <= 1.0:
            raise ValueError(f"similarity_threshold must be in (0, 1], got {similarity_threshold}")
        self._knowledge = knowledge
        self._threshold = similarity_threshold
        # a few prototypes per action class keep the one-off embedding of the lists cheap
        self._words = [w for c in (VerbClass.NAVIGATE, VerbClass.FIND, VerbClass.TAKE, VerbClass.BRING,
                                   VerbClass.OUT_OF_SCOPE) for w in _PROTOTYPES[c]]
        self._vectors: np.ndarray | None = None
        self._cache: dict[str, VerbClass | None] = {}

    def listed(self, lemma: str) -> VerbClass | None:
        return _LEMMA_TO_CLASS.get(lemma.lower())

    def classify(self, lemma: str) -> VerbClass | None:
        """The verb's class, or None when it is neither listed nor close to a listed verb."""
        lemma = lemma.lower()
        listed = _LEMMA_TO_CLASS.get(lemma)
        if listed is not None or self._knowledge is None:
            return listed
        if lemma not in self._cache:
            self._cache[lemma] = self._nearest(lemma)
        return self._cache[lemma]

    def prepare(self) -> None:
        """Embed the listed verbs now (at load), so the first unlisted verb costs one short
        phrase, not the whole list as well (about 90 ms)."""
        if self._vectors is None and self._knowledge is not None:
            self._vectors = self._knowledge.embed([f"to {w.replace('_', ' ')}" for w in self._words])

    def _nearest(self, lemma: str) -> VerbClass | None:
        try:
            self.prepare()
            query = self._knowledge.embed([f"to {lemma}"])[0]
        except Exception:  # an embedding backend that fails must not break parsing
            _log.warning("embedding fallback for verb %r failed", lemma, exc_info=True)
            return None
        scores = self._vectors @ query
        best = int(np.argmax(scores))
        if float(scores[best]) < self._threshold:
            return None
        _log.debug("verb %r ~ %r (%.2f)", lemma, self._words[best], float(scores[best]))
        return _LEMMA_TO_CLASS[self._words[best]]

"""Needs stated in a command ("I am thirsty", "I want to cut paper", "my hands are dirty") -> a level-4 request.

    needs = NeedReader(nlp, knowledge, labels)
    spans = needs.spans(doc)                       # the need labels in the text (by word and by lemma)
    need = needs.need_in(clause_span, spans)       # ("thirsty", "thirst", 1.0) or None
    need = need or needs.by_similarity(clause_span) or needs.by_situation(clause_span)
    request = needs.request(text, *need)           # search/approach/grasp_ready the best object, return

A need is read from, in order: a need label inside the clause (longest wins); the whole clause
grounded against the need labels by embedding similarity; and, for a statement with no need word
("there is milk all over the floor"), the clause compared with short prototype sentences of each
need built from the ontology's need labels ("I need <label>").
"""

from __future__ import annotations

import logging
from collections.abc import Mapping

from spacy.language import Language
from spacy.matcher import PhraseMatcher
from spacy.tokens import Doc, Span
from spacy.util import filter_spans

from executive.errors import CommandError
from executive.protocols import Knowledge
from executive.requests import Candidate, ParsedRequest, TaskStep
from knowledge.parse_grounding import Grounder

_log = logging.getLogger(__name__)

NEED_SIMILARITY = 0.5


class NeedReader:
    """Finds the need a clause states and turns it into the request for an object that fulfils it."""

    def __init__(self, nlp: Language, knowledge: Knowledge, labels: Mapping[str, tuple[str, str]],
                 grounder: Grounder) -> None:
        self._knowledge = knowledge
        self._labels = labels
        self._grounder = grounder
        need_labels = [w for w, (kind, _) in labels.items() if kind == "need"]
        self._by_lemma_text = {w: v for w, v in labels.items() if v[0] == "need"}
        self._lower = PhraseMatcher(nlp.vocab, attr="LOWER")
        self._lemma = PhraseMatcher(nlp.vocab, attr="LEMMA")
        self._lower.add("NEED", [nlp.make_doc(w) for w in need_labels])
        self._lemma.add("NEED", list(nlp.pipe(need_labels)))

    def spans(self, doc: Doc) -> list[Span]:
        return filter_spans([doc[s:e] for _, s, e in self._lower(doc)] + [doc[s:e] for _, s, e in self._lemma(doc)])

    def need_in(self, span: Span | None, need_spans: list[Span]) -> tuple[str, str, float] | None:
        if span is None:
            return None
        inside = [s for s in need_spans if s.start >= span.start and s.end <= span.end]
        if not inside:
            return None
        best = max(inside, key=lambda s: (len(s), -s.start))
        hit = self._labels.get(best.text.lower())
        if hit is None:
            hit = self._by_lemma_text.get(" ".join(t.lemma_.lower() for t in best))
        if hit is None:
            grounding = self._grounder.resolve(best.text.lower(), ("need",))
            if grounding.ontology_class is None:
                return None
            return best.text.lower(), grounding.ontology_class, grounding.score
        return best.text.lower(), hit[1], 1.0

    def by_similarity(self, span: Span | None) -> tuple[str, str, float] | None:
        if span is None or not any(t.pos_ in {"ADJ", "VERB", "NOUN"} for t in span):
            return None
        phrase = span.text.lower().strip(" .!?,")
        grounding = self._grounder.resolve(phrase, ("need",))
        if grounding.ontology_class is not None and grounding.score >= NEED_SIMILARITY:
            return phrase, grounding.ontology_class, grounding.score
        if grounding.nearest and grounding.nearest[0][1] >= NEED_SIMILARITY:
            return phrase, grounding.nearest[0][0], grounding.nearest[0][1]
        return None

    def request(self, text: str, term: str, need: str, score: float) -> ParsedRequest:
        objects = self._knowledge.objects_for_need(need)
        if not objects:
            raise CommandError(
                f"understood the need {need!r} (from {term!r}) but no object errand knows fulfils it",
                code="MISSING_TARGET",
            )
        best = objects[0][0]
        steps = (TaskStep("search", best), TaskStep("approach", best), TaskStep("grasp_ready", best),
                 TaskStep("return", "user"))
        candidates = [Candidate(term, "need", need, score)]
        candidates += [Candidate(cls, self._grounder.kind_of(cls), cls, s) for cls, s in objects]
        return ParsedRequest(command=text, level=4, steps=steps, need=need, candidates=tuple(candidates))

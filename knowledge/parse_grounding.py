"""Grounding of the phrases of a parse: the ``candidates`` of a request.

    grounder = Grounder(knowledge, labels)
    grounder.candidates([(phrase, ("room", "furniture"))])   # [Candidate("table a", "furniture", "table", 1.0)]

A phrase that is a label (or a world place) is its class with score 1; any other phrase is
grounded with ``knowledge.resolve`` restricted to the kinds its role allows; one errand does not
know is listed with class "unknown" and score 0, followed by its nearest classes by similarity.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from executive.protocols import Knowledge
from executive.requests import Candidate

if TYPE_CHECKING:
    from knowledge.parse_phrases import Phrase

PLACE_GROUNDING = ("room", "furniture")
OBJECT_GROUNDING = ("object", "category")
_CACHE_SIZE = 4096


class Grounder:
    """``knowledge.resolve`` with a per-parser cache, and the candidates of a request."""

    def __init__(self, knowledge: Knowledge, labels: Mapping[str, tuple[str, str]]) -> None:
        self._knowledge = knowledge
        self._kind_of: dict[str, str] = {}
        for kind, cls in labels.values():
            self._kind_of.setdefault(cls, kind)
        self._resolved: dict[tuple[str, tuple[str, ...] | None], object] = {}

    def kind_of(self, ontology_class: str) -> str:
        return self._kind_of.get(ontology_class, "object")

    def resolve(self, term: str, kinds: tuple[str, ...] | None):
        key = (term, kinds)
        if key not in self._resolved:
            if len(self._resolved) > _CACHE_SIZE:
                self._resolved.clear()
            self._resolved[key] = self._knowledge.resolve(term, kinds=kinds)
        return self._resolved[key]

    def candidates(self, phrases: list[tuple[Phrase, tuple[str, ...]]]) -> list[Candidate]:
        out: list[Candidate] = []
        seen: set[str] = set()
        prefetch = getattr(self._knowledge, "prefetch", None)
        unresolved = [p.text for p, kinds in phrases if p.ontology_class is None and (p.text, kinds) not in self._resolved]
        if prefetch is not None and len(unresolved) > 1:
            prefetch(terms=unresolved)  # one encoder pass for "go to the pantry and then the garden"
        for p, kinds in phrases:
            if p.text in seen:
                continue
            seen.add(p.text)
            if p.ontology_class is not None:
                out.append(Candidate(p.text, p.kind or "object", p.ontology_class, 1.0))
                continue
            grounding = self.resolve(p.text, kinds)
            if grounding.ontology_class is not None:
                out.append(Candidate(p.text, grounding.kind, grounding.ontology_class, grounding.score))
                continue
            nearest = list(grounding.nearest)
            kind = self.kind_of(nearest[0][0]) if nearest else "object"
            out.append(Candidate(p.text, kind, "unknown", 0.0))
            out += [Candidate(p.text, self.kind_of(cls), cls, s) for cls, s in nearest]
        return out

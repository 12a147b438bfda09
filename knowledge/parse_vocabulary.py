"""The words the command parser recognises as names: ontology labels and a world's own place names.

    labels = OntologyLabels(nlp, knowledge.labels())
    vocabulary = labels.with_places({"table_a": ("furniture", "table")})   # cached per places
    body = vocabulary.rewrite("bring me the mug from Table-A")              # "... from table a"
    label_at = vocabulary.label_at(nlp(body))                                # token index -> span
    vocabulary.get("table a")                                                # ("furniture", "table")

World places ("table a", "guest bedroom") are matched before ontology labels, longest first; an id
is matched in its spoken form, so "table_a", "table-a" and "Table A" all read "table a". A place
name that is also an ontology object label ("plant" in a world with a furniture id "plant") keeps
its object reading too (``object_reading``), so "bring me the plant" still fetches an object.
"""

from __future__ import annotations

import re
from collections import OrderedDict
from collections.abc import Iterable, Mapping

import knowledge.spacy_support  # noqa: F401  (before spaCy: it keeps torch out)
from spacy.language import Language
from spacy.matcher import PhraseMatcher
from spacy.tokens import Doc, Span
from spacy.util import filter_spans

PLACE_KINDS = frozenset({"room", "furniture"})
THING_KINDS = frozenset({"object", "category"})
_SEPARATORS = re.compile(r"[\s_\-]+")
_PLACES_CACHE_SIZE = 16


def spoken_name(name: str) -> str:
    """Lower case with ``_``, ``-`` and runs of blanks as single spaces: "Table_A" -> "table a"."""
    return _SEPARATORS.sub(" ", name.lower()).strip()


def with_plurals(labels: Iterable[str]) -> list[str]:
    """Each label and a generated plural of its last word ("glass" -> "glasses")."""
    out: set[str] = set()
    for label in labels:
        out.add(label)
        head, _, last = label.rpartition(" ")
        prefix = f"{head} " if head else ""
        if last.endswith(("s", "x", "ch", "sh")):
            out.add(f"{prefix}{last}es")
        elif last.endswith("y") and len(last) > 1 and last[-2] not in "aeiou":
            out.add(f"{prefix}{last[:-1]}ies")
        elif last.endswith("f"):
            out.add(f"{prefix}{last[:-1]}ves")
        else:
            out.add(f"{prefix}{last}s")
    return sorted(out)


class OntologyLabels:
    """The ontology's labels (but needs) as a PhraseMatcher, and the per-world vocabularies over them."""

    def __init__(self, nlp: Language, labels: Mapping[str, tuple[str, str]]) -> None:
        self._nlp = nlp
        self.labels = dict(labels)
        self._matcher = PhraseMatcher(nlp.vocab, attr="LOWER")
        things = [w for w, (kind, _) in self.labels.items() if kind != "need"]
        self._matcher.add("THING", [nlp.make_doc(w) for w in with_plurals(things)])
        self._no_places = Vocabulary(self, None)
        self._by_places: OrderedDict[frozenset[tuple[str, tuple[str, str]]], Vocabulary] = OrderedDict()

    def spans(self, doc: Doc) -> list[Span]:
        return [doc[s:e] for _, s, e in self._matcher(doc)]

    def with_places(self, places: Mapping[str, tuple[str, str]] | None) -> Vocabulary:
        """The vocabulary of a world with these extra place names; built once per distinct mapping."""
        if not places:
            return self._no_places
        key = frozenset((name, tuple(value)) for name, value in places.items())
        vocabulary = self._by_places.get(key)
        if vocabulary is None:
            vocabulary = Vocabulary(self, PlaceNames(self._nlp, places))
            self._by_places[key] = vocabulary
            if len(self._by_places) > _PLACES_CACHE_SIZE:
                self._by_places.popitem(last=False)
        else:
            self._by_places.move_to_end(key)
        return vocabulary


class PlaceNames:
    """A world's place names: spoken form -> (kind, class), with a matcher and a text rewrite."""

    def __init__(self, nlp: Language, places: Mapping[str, tuple[str, str]]) -> None:
        self.names: dict[str, tuple[str, str]] = {}
        for name, (kind, cls) in places.items():
            if kind not in PLACE_KINDS:
                raise ValueError(f"place {name!r} has kind {kind!r}; expected 'room' or 'furniture'")
            spoken = spoken_name(name)
            if spoken:
                self.names.setdefault(spoken, (kind, cls))
        longest_first = sorted(self.names, key=lambda n: (-len(n), n))
        alternatives = "|".join(r"[\s_\-]+".join(re.escape(w) for w in n.split(" ")) for n in longest_first)
        self._pattern = re.compile(rf"(?<![\w\-])(?:{alternatives})(?![\w\-])", re.IGNORECASE)
        self._matcher = PhraseMatcher(nlp.vocab, attr="LOWER")
        self._matcher.add("PLACE", [nlp.make_doc(n) for n in longest_first])

    def rewrite(self, text: str) -> str:
        return self._pattern.sub(lambda m: spoken_name(m.group(0)), text)

    def spans(self, doc: Doc) -> list[Span]:
        return filter_spans([doc[s:e] for _, s, e in self._matcher(doc)])


class Vocabulary:
    """The names one parse recognises: a world's places first, then the ontology labels."""

    def __init__(self, ontology: OntologyLabels, places: PlaceNames | None) -> None:
        self._ontology = ontology
        self._places = places
        self._place_names = places.names if places is not None else {}

    def rewrite(self, text: str) -> str:
        """The text with each place name in its spoken form, ready for the tagger."""
        return self._places.rewrite(text) if self._places is not None else text

    def label_at(self, doc: Doc) -> dict[int, Span]:
        """Token index -> the name span covering it (places win over overlapping ontology labels)."""
        place_spans = self._places.spans(doc) if self._places is not None else []
        taken = {i for span in place_spans for i in range(span.start, span.end)}
        label_spans = [s for s in self._ontology.spans(doc) if not any(i in taken for i in range(s.start, s.end))]
        label_at: dict[int, Span] = {}
        for span in place_spans + filter_spans(label_spans):
            for i in range(span.start, span.end):
                label_at[i] = span
        return label_at

    def get(self, text: str) -> tuple[str, str] | None:
        return self._place_names.get(text) or self._ontology.labels.get(text)

    def is_place(self, text: str) -> bool:
        return text in self._place_names

    def object_reading(self, text: str) -> tuple[str, str] | None:
        """The ontology's thing reading of a place name that is also an object label, else None."""
        if text not in self._place_names:
            return None
        hit = self._ontology.labels.get(text)
        return hit if hit is not None and hit[0] in THING_KINDS else None

"""Commands said as fragments, without a verb: "conservatory", "the corkscrew, please", "charger,
bedroom", "garage: the hammer", "my book from the bedroom".

    reader = FragmentReader(knowledge, lexicon)
    reader.request_of(clauses)   # [Clause("bring", BRING, [corkscrew])], or None

A fragment naming a thing errand knows is read by ``parse_context.bare_phrase``. This reads the
ones it has no label for (open vocabulary), and a thing with the place it is in. Whether an
unknown noun is a place, a thing to bring or neither ("Tuesday", "gravity", "lol") is decided by
its WordNet hypernyms, a few levels up, and by its sentence-embedding similarity to a few
descriptions of each; WordNet alone merges word senses ("love" has an object sense), the
embedding alone is weak for single rare words ("torch", "key"), so each vets the other.
"""

from __future__ import annotations

import dataclasses

from executive.protocols import Knowledge
from knowledge import parse_rules as rules
from knowledge.lexicon import Lexicon
from knowledge.parse_clauses import Clause
from knowledge.parse_phrases import Phrase, singular
from knowledge.parse_vocabulary import PLACE_KINDS, THING_KINDS
from knowledge.verb_classes import VerbClass

# WordNet hypernyms (within WORDNET_DEPTH levels of the first WORDNET_SENSES relatives) that make a
# noun a thing one can fetch, or a place one can go to.
THING_HYPERNYMS = frozenset("""artifact artefact instrumentality device container implement covering commodity food
    foodstuff beverage drug medicine toiletry clothing garment utensil tool equipment appliance furniture article vessel
    bag box paper toy plaything medication fastener ware tableware footwear accessory headdress book publication
    product merchandise instrument""".split()) | {"piece of furniture", "kitchen utensil", "consumer goods",
                                                 "writing implement"}
PLACE_HYPERNYMS = frozenset("""room area structure building construction enclosure passage porch yard garden plot
    floor storey story landing balcony terrace veranda conservatory greenhouse shed outbuilding hall patio""".split())
WORDNET_DEPTH = 3
WORDNET_SENSES = 3
# Descriptions a noun is compared with by embedding; NONE_LEAD is how much nearer to "no thing,
# no place" a noun may be and still be taken as WordNet says ("news": a substance by WordNet).
_DESCRIPTIONS = {
    "thing": ("a household object", "a tool", "a thing you can carry", "something to eat or drink",
              "an item of clothing"),
    "place": ("a room in a house", "a place in a home", "part of a building"),
    "none": ("an abstract idea", "an event", "a day of the week", "a feeling", "a person", "a word", "an animal",
             "a noise"),
}
NONE_LEAD = 0.07
EMBEDDING_LEAD = 0.05


class FragmentReader:
    def __init__(self, knowledge: Knowledge, lexicon: Lexicon) -> None:
        self._knowledge = knowledge
        self._lexicon = lexicon
        # embedded once here, so no command pays for the 16 descriptions (about 10 ms)
        kinds = [k for k, texts in _DESCRIPTIONS.items() for _ in texts]
        self._descriptions = (kinds, knowledge.embed([t for texts in _DESCRIPTIONS.values() for t in texts]))

    def request_of(self, clauses: list[Clause]) -> list[Clause] | None:
        """The command a list of verbless clauses makes, or None when they make none."""
        phrases = []
        for clause in clauses:
            if clause.kind != "command" or clause.verb is not None or clause.negated:
                return None
            if clause.span is not None and any(t.tag_ in {"VBZ", "VBD", "VBP", "MD"} for t in clause.span):
                return None  # said of something: "this room's like an icebox"
            phrases += [p for p in clause.phrases if p.role == "thing"]
        if not 1 <= len(phrases) <= 2:
            return None
        kinds = [self.kind_of(p) for p in phrases]
        if len(phrases) == 1:
            if kinds[0] == "place":
                return [Clause("go", VerbClass.NAVIGATE, [dataclasses.replace(phrases[0], prep="to")])]
            return [Clause("bring", VerbClass.BRING, phrases)] if kinds[0] == "thing" else None
        # a thing and where it is, in either order: "charger, bedroom", "garage: the hammer"
        if set(kinds) != {"place", "thing"}:
            return None
        thing, place = (phrases[0], phrases[1]) if kinds[0] == "thing" else (phrases[1], phrases[0])
        if thing.prep is not None or place.prep not in rules.PLACE_PREPOSITIONS | {None}:
            return None  # "this room's like an icebox"
        if thing.kind is None and not self._lexicon.knows(thing.text) and self._lexicon.knows(singular(thing.text)):
            thing = dataclasses.replace(thing, text=singular(thing.text))  # "keys - hallway", tagged a name
        where = dataclasses.replace(place, prep=place.prep if place.prep in rules.PLACE_PREPOSITIONS else "in")
        return [Clause("bring", VerbClass.BRING, [dataclasses.replace(thing, prep=None), where])]

    def kind_of(self, phrase: Phrase) -> str | None:
        """"place", "thing" or None for a noun phrase of a fragment."""
        if phrase.kind is not None:
            return "place" if phrase.kind in PLACE_KINDS else "thing" if phrase.kind in THING_KINDS else None
        if phrase.place_like:
            return "place"
        head = phrase.text.split()[-1]
        by_wordnet = next(filter(None, map(self._by_wordnet, dict.fromkeys((phrase.text, head, singular(head))))), None)
        scores = self._by_embedding(phrase.text)
        best = max(scores, key=scores.__getitem__)
        if by_wordnet is not None:
            return by_wordnet if scores["none"] < scores[by_wordnet] + NONE_LEAD else None
        if best != "none" and scores[best] >= max(v for k, v in scores.items() if k != best) + EMBEDDING_LEAD:
            return best if self._lexicon.knows(head) else None  # a word English lacks is no thing ("blorp")
        return None

    def _by_wordnet(self, word: str) -> str | None:
        frontier, seen = [word], {word}
        for _ in range(WORDNET_DEPTH + 1):
            following = []
            for current in frontier:
                for relative in self._lexicon.relatives(current, "n")[:WORDNET_SENSES]:
                    if relative in PLACE_HYPERNYMS:
                        return "place"
                    if relative in THING_HYPERNYMS:
                        return "thing"
                    if relative not in seen:
                        seen.add(relative)
                        following.append(relative)
            frontier = following
        return None

    def _by_embedding(self, text: str) -> dict[str, float]:
        kinds, matrix = self._descriptions
        sims = matrix @ self._knowledge.embed([text])[0]
        out: dict[str, float] = {}
        for kind, sim in zip(kinds, sims):
            out[kind] = max(out.get(kind, -1.0), float(sim))
        return out

"""Noun phrases of a clause, each with the preposition that introduced it.

    reader = PhraseReader()
    reader.read(tokens, label_at, vocabulary)   # "the mug from table a" -> [Phrase("mug"), Phrase("table a", "from")]

Descriptive adjectives and determiners are dropped ("the red mug" -> "mug"), other modifiers kept
("front door"); "a piece/pair of X" is X; "a glass of water" is kept whole; plurals are
singularised unless the word names a plural thing ("scissors"). Me/us/here are the user, it/them
an anaphor, something/anything an indefinite, and people a person (out of scope).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import knowledge.spacy_support  # noqa: F401  (before spaCy: it keeps torch out)
from spacy.tokens import Span, Token

from knowledge import parse_rules as rules
from knowledge.lexicon import Lexicon
from knowledge import rejections
from knowledge.parse_vocabulary import Vocabulary

_NP_POS = frozenset({"DET", "ADJ", "NOUN", "PROPN", "NUM", "PART", "X"})
PLACE_RELATIVES = 6  # WordNet relatives of an unlabelled noun looked at for a room


@dataclass(slots=True)
class Phrase:
    """A noun phrase of a clause with the preposition that introduced it."""

    text: str  # as said: lower-case, singular, no determiners or descriptive adjectives
    prep: str | None
    start: int
    end: int
    kind: str | None = None  # label kind when the phrase is an ontology label or a world place
    ontology_class: str | None = None
    role: str = "thing"  # thing | user | anaphor | indefinite | person
    head_pos: str = "NOUN"
    object_reading: tuple[str, str] | None = None  # a world place that is also an object label
    place_like: bool = False  # no label, but WordNet says a room ("scullery": room)

    @property
    def unknown_noun(self) -> bool:
        """A noun errand has no label for: it may name a place or a thing."""
        return self.kind is None and self.head_pos in {"NOUN", "PROPN"}


def singular(text: str) -> str:
    if text.endswith("ies"):
        return text[:-3] + "y"
    if text.endswith(("ses", "xes", "ches", "shes")):
        return text[:-2]
    if text.endswith("s") and not text.endswith("ss"):
        return text[:-1]
    return text


def _names_a_child(tokens: Sequence[Token]) -> bool:
    """'the little one(s)', 'the nine-year-old', 'our two-year-old': a child of the house."""
    words = [t.lower_ for t in tokens]
    return (len(words) >= 2 and words[-2] in {"little", "wee", "young"} and words[-1] in {"one", "ones"}) or (
        len(words) >= 3 and words[-1] in {"old", "olds"} and words[-3] == "year" and words[-2] in {"-", "–"})


def _content(tokens: list[Token]) -> list[Token]:
    return [t for t in tokens if (t.pos_ not in {"DET", "NUM", "PART"} or after_a_hyphen(t)) and t.tag_ != "PRP$"]


def after_a_hyphen(tok: Token) -> bool:
    """The "up" of "washing-up liquid": part of a hyphenated word, whatever its tag."""
    return tok.i > 0 and tok.doc[tok.i - 1].tag_ == "HYPH" and not tok.doc[tok.i - 1].whitespace_


def _multiword_prep(tokens: Sequence[Token], i: int) -> tuple[str, int] | None:
    for words, prep in rules.MULTIWORD_PREPOSITIONS.items():
        size = len(words)
        if i + size <= len(tokens) and tuple(t.lower_ for t in tokens[i : i + size]) == words:
            return prep, i + size
    return None


_DETERMINERS = frozenset("the a an that this these those my your our his her their".split())


def _noun_after_determiner(tokens: Sequence[Token], j: int) -> bool:
    """The tagger's verb that is a noun after a determiner, ending the phrase: "hand me that
    *whisk*", "grab the *saw*"."""
    tok = tokens[j]
    return (tok.pos_ == "VERB" and tok.tag_ in {"VB", "VBP", "VBZ"} and j > 0 and tokens[j - 1].lower_ in _DETERMINERS
            and (j + 1 == len(tokens) or tokens[j + 1].pos_ in {"ADP", "PUNCT"}))


def _in_np(tokens: Sequence[Token], j: int, label_at: dict[int, Span], nounish: frozenset[int] = frozenset()) -> bool:
    tok = tokens[j]
    if tok.i in nounish:
        return True
    hyphenated = tok.tag_ == "HYPH" or (j + 1 < len(tokens) and tokens[j + 1].tag_ == "HYPH") or (
        j > 0 and tokens[j - 1].tag_ == "HYPH")  # "walk-in", "two-by-four": one word, however tagged
    # the tagger's verb ending a compound name: "the jump *leads*", "the chess *set*", "the baby *wipes*"
    name_end = (tok.pos_ == "VERB" and tok.tag_ in {"VBZ", "VBD", "VBN", "VBP"} and j > 0
                and tokens[j - 1].pos_ in {"NOUN", "PROPN"} and tokens[j - 1].dep_ in {"compound", "nsubj", "dobj"}
                and (j + 1 == len(tokens) or tokens[j + 1].pos_ == "ADP"))
    return (
        hyphenated
        or name_end
        or _noun_after_determiner(tokens, j)
        or tok.i in label_at
        or tok.pos_ in _NP_POS
        or (tok.pos_ == "PRON" and tok.tag_ == "PRP$")
        or (tok.dep_ == "amod" and tok.head.i > tok.i and tok.head.pos_ in {"NOUN", "PROPN"})  # "my big *woolly* shawl", an adverb's tag
        or (tok.pos_ == "VERB" and tok.tag_ in {"VBG", "VBN"} and j + 1 < len(tokens)
            and tokens[j + 1].pos_ in {"NOUN", "PROPN"})
    )


# Nouns of time said of the verb: "bring me the paper *tonight*" (WordNet has them as nouns, so
# the test for a word with no noun sense lets them into the name).
_DAYS_AND_TIMES = frozenset("tonight tonite today tomorrow yesterday now".split())


def _without_a_dropped_words_hyphen(tokens: list[Token]) -> list[Token]:
    """The name without the rest of a hyphenated word whose first part was left out: "the
    chewed-up slipper" is a slipper (not "- up slipper"), "worn-out trainers" trainers."""
    out: list[Token] = []
    skip_particle = False
    for t in tokens:
        if t.tag_ == "HYPH" and not (out and out[-1].i == t.i - 1):
            skip_particle = True
            continue
        if skip_particle and t.tag_ == "RP":
            skip_particle = False
            continue
        skip_particle = False
        out.append(t)
    return out


class PhraseReader:
    """Reads the phrases of a clause's tokens (after its verb)."""

    def __init__(self, lexicon: Lexicon | None = None) -> None:
        self._lexicon = lexicon

    def _names_a_kind(self, words: list[str]) -> bool:
        """Whether WordNet has the words as one name ("hot-water bottle"): an adjective in it is
        part of the name, not a description to drop ("the hot water bottle", not "the water bottle").
        A room is named by its adjective: "the wet room", "the spare room"."""
        if len(words) == 2 and words[-1] == "room":
            return True
        if self._lexicon is None or len(words) < 2:
            return False
        return any(self._lexicon.knows(name) for name in
                   (" ".join(words), f"{words[0]}-{' '.join(words[1:])}", "-".join(words)))

    def _nounish(self, tokens: Sequence[Token], label_at: dict[int, Span]) -> frozenset[int]:
        """Tokens the tagger got wrong that WordNet shows are nouns: two words it has as one noun
        ("the *can opener*", tagged modal and verb; "the *fire extinguisher*"), and a word it has
        only as a noun, tagged a verb ("go to *lanai*")."""
        if self._lexicon is None:
            return frozenset()
        found: set[int] = set()
        for a, b in zip(tokens, tokens[1:]):
            if a.is_alpha and b.is_alpha and (a.pos_ not in {"NOUN", "PROPN"} or b.pos_ not in {"NOUN", "PROPN"}) \
                    and a.pos_ not in {"DET", "PRON", "ADP"} and self._lexicon.relatives(f"{a.lower_} {b.lower_}", "n"):
                found |= {a.i, b.i}
        for j, tok in enumerate(tokens):
            # a bare verb after "the" and a noun, ending the phrase, is the name's last noun: "get me
            # the hole *punch*" (tagged "the hole" that "punch"es)
            if (tok.tag_ == "VB" and 2 <= j and tokens[j - 1].pos_ == "NOUN" and tokens[j - 2].lower_ in _DETERMINERS
                    and (j + 1 == len(tokens) or tokens[j + 1].pos_ in {"ADP", "PUNCT"})
                    and (self._lexicon.relatives(tok.lower_, "n") or not self._lexicon.knows(tok.lower_))):
                found.add(tok.i)  # or a word WordNet lacks: "the cherry *pitter*"
        for tok in tokens:
            misread = tok.pos_ == "VERB" or (tok.pos_ == "ADV" and tok.dep_ in {"dobj", "pobj"})  # "grab a *brolly*"
            if (misread and tok.i not in label_at and tok.is_alpha and self._lexicon.relatives(tok.lower_, "n")
                    and not self._lexicon.relatives(tok.lower_, "v") and not self._lexicon.relatives(tok.lemma_.lower(), "v")):
                found.add(tok.i)
        return frozenset(found)

    def _two_words(self, word: str) -> bool:
        """Whether a word WordNet lacks is two English nouns written as one ("deckchair",
        "cufflink"), so an English plural (unlike "pringles")."""
        lexicon = self._lexicon
        return lexicon is not None and any(
            lexicon.relatives(word[:k], "n") and lexicon.relatives(word[k:], "n") for k in range(3, len(word) - 2))

    def _adverbial(self, tokens: Sequence[Token], label_at: dict[int, Span]) -> frozenset[int]:
        """Words that end no name: a noun of time said of the verb ("bring me the paper *tonight*"),
        or, having no WordNet noun, a word said of the verb though tagged a noun ("get to the
        utility room *pronto*") or a participle after the thing ("I'd like my wallet *brought* to
        the hallway"; but "the chess *set*")."""
        if self._lexicon is None:
            return frozenset()
        lexicon = self._lexicon

        def adverbial(t: Token) -> bool:
            of_the_verb = t.dep_ == "npadvmod" and t.head.pos_ in {"VERB", "AUX"} and not any(
                c.dep_ in {"det", "nummod"} for c in t.children)  # an adverb takes no determiner: "fetch *the esky*", "one chocomel"
            if of_the_verb and t.lower_ in _DAYS_AND_TIMES:
                return True
            return not lexicon.relatives(t.lower_, "n") and (of_the_verb or (t.pos_ == "VERB" and t.tag_ in {"VBN", "VBD"}))

        return frozenset(t.i for t in tokens if t.i not in label_at and adverbial(t))

    def read(self, tokens: Sequence[Token], label_at: dict[int, Span], vocabulary: Vocabulary) -> list[Phrase]:
        nounish = self._nounish(tokens, label_at)
        adverbial = self._adverbial(tokens, label_at)
        phrases: list[Phrase] = []
        prep: str | None = None
        i = 0
        n = len(tokens)
        while i < n:
            tok = tokens[i]
            low = tok.lower_
            multi = _multiword_prep(tokens, i)
            if multi is not None:
                prep, i = multi
                continue
            if low in rules.MOTION_PARTICLES and i + 1 < n and (
                tokens[i + 1].lower_ in rules.DESTINATION_PREPOSITIONS | rules.PLACE_PREPOSITIONS
                or tokens[i + 1].lower_ in rules.MOTION_PARTICLES
            ) and tok.i not in label_at:
                i += 1
                continue
            if (low in {"over", "back", "across", "up", "down"} and i > 0 and tokens[i - 1].lower_ in {"me", "us"}
                    and i + 1 < n and tokens[i + 1].tag_ in {"DT", "PRP$"}):
                i += 1  # a particle after whom it is for: "hand me *over* the Calpol"
                continue
            to_a_label = low in rules.DESTINATION_PREPOSITIONS and i + 1 < n and tokens[i + 1].i in label_at
            if tok.i not in label_at and tok.i not in nounish and (
                    tok.pos_ in {"ADP", "SCONJ"} or (tok.dep_ == "prep" and tok.pos_ != "NOUN")
                    or to_a_label):
                prep = low
                i += 1
                continue
            role = self._word_role(tokens, i, label_at)
            if role is not None:
                phrases.append(Phrase(low, prep, tok.i, tok.i + 1, role=role))
                prep = None
                i += 1
                continue
            if _in_np(tokens, i, label_at, nounish) and tokens[i].i not in adverbial:
                j = i
                while j < n and _in_np(tokens, j, label_at, nounish) and tokens[j].i not in adverbial:
                    if j > i and tokens[j].i not in label_at and tokens[j].pos_ == "DET":
                        break
                    if (j > i and tokens[j].pos_ == "NUM" and tokens[j - 1].pos_ in {"NOUN", "PROPN"}
                            and tokens[j].i not in label_at and j + 1 < n and tokens[j + 1].pos_ in {"NOUN", "PROPN"}):
                        break  # "get from the fridge one chocomel": a count starts the next phrase ("bedroom 2" is a name)
                    if j > i and tokens[j].lower_ in rules.DESTINATION_PREPOSITIONS and j + 1 < n and tokens[j + 1].i in label_at:
                        break  # "bring the nutella to kitchen", "to" tagged an infinitive's
                    if (j > i and tokens[j].lower_ in rules.MOTION_PARTICLES and tokens[j].i not in label_at and j + 1 < n
                            and tokens[j + 1].lower_ in rules.PATH_PREPOSITIONS):
                        break  # "carry the ladder *round* to the back garden", tagged a noun
                    j += 1
                np_tokens = list(tokens[i:j])
                # "X of Y": partitives name Y, containers keep "X of Y", other "of" phrases are X
                if j + 1 < n and tokens[j].lower_ == "of" and tokens[j].i not in label_at:
                    k = j + 1
                    while k < n and tokens[k].i not in adverbial and (
                            tokens[k].i in label_at or tokens[k].pos_ in _NP_POS
                            or (tokens[k].pos_ == "PRON" and tokens[k].tag_ == "PRP$")):
                        k += 1
                    of_tokens = list(tokens[j + 1 : k])
                    head = _content(np_tokens)
                    if of_tokens and head and head[-1].lemma_.lower() in rules.PARTITIVES:
                        np_tokens, j = of_tokens, k
                    elif of_tokens and head and head[-1].lemma_.lower() in rules.CONTAINERS:
                        np_tokens, j = np_tokens + [tokens[j]] + of_tokens, k
                phrase = self._make_phrase(np_tokens, prep, label_at, vocabulary)
                if phrase is not None:
                    phrases.append(phrase)
                    prep = None
                i = max(j, i + 1)
                continue
            i += 1
        return phrases

    @staticmethod
    def _word_role(tokens: Sequence[Token], i: int, label_at: dict[int, Span]) -> str | None:
        tok = tokens[i]
        if tok.i in label_at:
            return None
        low = tok.lower_
        if low in rules.USER_WORDS:
            return "user"
        if low in rules.ANAPHORS and (i + 1 >= len(tokens) or tokens[i + 1].pos_ not in {"NOUN", "PROPN", "ADJ"}) \
                and not (tok.dep_ == "det" and tok.head.i > tok.i and tok.head.i <= tokens[-1].i
                         and tok.head.pos_ in {"NOUN", "PROPN"}) \
                and not (i + 1 < len(tokens) and _noun_after_determiner(tokens, i + 1)):
            return "anaphor"  # but "that whisk", even when the tagger took "whisk" for a verb
        if low in rules.INDEFINITES:
            return "indefinite"
        return None

    def _make_phrase(self, np_tokens: list[Token], prep: str | None, label_at: dict[int, Span],
                     vocabulary: Vocabulary) -> Phrase | None:
        # a possessor ("the cat's ball") is dropped with its determiners
        for k in range(len(np_tokens) - 1, -1, -1):
            if np_tokens[k].i in label_at:  # "rubik's cube" is a label, not a possessor
                continue
            if np_tokens[k].tag_ == "POS" or np_tokens[k].lower_ in {"'s", "’s"}:
                # "the cola's in the kitchen": a final 's is "is", the thing before it is the phrase
                np_tokens = np_tokens[:k] if k == len(np_tokens) - 1 else np_tokens[k + 1 :]
                break
            if (0 < k < len(np_tokens) - 1 and np_tokens[k - 1].tag_ == "PRP$" and np_tokens[k].tag_ == "NNS"
                    and np_tokens[k].lower_.endswith("s")
                    and np_tokens[k].lower_[:-1] in rejections.PEOPLE and np_tokens[k + 1].pos_ in {"NOUN", "PROPN"}):
                np_tokens = np_tokens[k + 1 :]  # typed without its apostrophe: "my sisters teddy" (not "the nurses station")
                break
        if _names_a_child(np_tokens):  # "the little one", "the nine-year-old": a person, no thing said before
            named = [t for t in np_tokens if t.pos_ != "DET" and t.tag_ != "PRP$"]
            return Phrase(" ".join(t.lower_ for t in named), prep, named[0].i, named[-1].i + 1, role="person")
        kept = [
            t for t in np_tokens
            if t.i in label_at or not (
                (t.pos_ in {"DET", "NUM", "PART"} and not after_a_hyphen(t))  # but "washing-up liquid"
                or t.tag_ == "PRP$"
                or (t.lower_ in rules.QUANTITIES and t is not np_tokens[-1])  # "a few napkins", "half a dozen eggs"
                or (t.lower_ in rules.DESCRIPTIVE_ADJECTIVES and (t.pos_ in {"ADJ", "NOUN", "PROPN", "VERB"} or t.dep_ == "amod")
                    and t is not np_tokens[-1]
                    and not self._names_a_kind([w.lower_ for w in np_tokens[np_tokens.index(t):]]))
                or t.lower_ in {"some", "any", "my", "our", "your", "his", "her", "their", "its"}
            )
        ]
        kept = _without_a_dropped_words_hyphen(kept)
        while len(kept) > 2 and kept[0].lemma_.lower() in rules.PARTITIVES and kept[1].lower_ == "of":
            kept = kept[2:]  # a label such as "pair of scissors" still names scissors
        if not kept:
            return None
        if kept[-1].lower_ in {"one", "ones"} or (len(kept) == 1 and kept[0].lower_ in rules.QUANTITIES):
            # "another one", "a new one", "some fresh ones", "a couple": the thing said before
            return Phrase("it", prep, kept[0].i, kept[-1].i + 1, role="anaphor")
        if len(kept) == 1 and kept[0].lower_ in rejections.PEOPLE:
            return Phrase(kept[0].lower_, prep, kept[0].i, kept[0].i + 1, role="person")
        if len(kept) > 1 and kept[0].lower_ in rejections.PEOPLE and all(t.pos_ == "PROPN" for t in kept[1:]):
            return Phrase(kept[0].lower_, prep, kept[0].i, kept[-1].i + 1, role="person")  # "my grandson Tommy"
        words = [t.lower_ for t in kept]
        last = kept[-1]
        as_said = " ".join(words)
        of_at = words.index("of") if "of" in words else 0
        if of_at > 0:  # "two bottles of wine": a bottle of wine
            container = kept[of_at - 1]
            if container.tag_ == "NNS" and container.lemma_.lower() in rules.CONTAINERS:
                words[of_at - 1] = container.lemma_.lower()
        # "my glasses", "your reading glasses": spectacles, not drinking glasses ("the glasses")
        spectacles = last.lower_ == "glasses" and (any(t.tag_ == "PRP$" for t in np_tokens) or (
            len(words) > 1 and words[-2] in {"reading", "sun", "safety", "swimming", "ski", "spare"}))
        if (last.lower_ not in rules.PLURALIA_TANTUM and not spectacles
                and (last.tag_ in {"NNS", "NNPS"} or (last.tag_ == "VBZ" and len(words) > 1)
                     or (last.tag_ == "NNP" and after_a_hyphen(last) and last.lower_.endswith("s")))  # "Band-Aids"
                and not vocabulary.is_place(as_said)):
            lemma = last.lemma_.lower()
            if self._lexicon is not None and self._lexicon.knows(last.lower_) and not self._lexicon.knows(lemma):
                lemma = last.lower_  # "thermos", not the tagger's "thermo"
            spelled = singular(last.lower_)
            if lemma == last.lower_ and (("-" in last.lower_) or after_a_hyphen(last)):
                lemma = spelled  # "band-aids": the tagger keeps a hyphenated plural
            if (self._lexicon is not None and not self._lexicon.knows(lemma) and lemma != spelled
                    and self._two_words(spelled)):
                lemma = spelled  # "lunchboxes": the tagger's "lunchboxe" is no word
            if (self._lexicon is not None and not self._lexicon.knows(last.lower_) and not self._lexicon.knows(lemma)
                    and vocabulary.get(lemma) is None
                    and (vocabulary.get(last.lower_) is not None or not self._two_words(lemma))):
                lemma = last.lower_  # a name English does not have, kept as said: "pringles", "speculoos"
            if lemma and lemma != last.lower_ and lemma.isalpha():
                singular_text = " ".join([*words[:-1], lemma])
                # a plural that is the complement of the head ("a box of photos", "chest of drawers")
                # is kept as said, unless only the singular is a label
                if " of " not in as_said or (vocabulary.get(as_said) is None and vocabulary.get(singular_text) is not None):
                    words[-1] = lemma
        text = " ".join(words).replace(" 's", "'s").replace(" - ", "-")
        hit = vocabulary.get(text) or vocabulary.get(" ".join(t.lower_ for t in kept))
        if hit is None and last.i in label_at and label_at[last.i].end == last.i + 1:
            label = label_at[last.i]
            hit = vocabulary.get(label.text.lower()) or vocabulary.get(singular(label.text.lower()))
        if hit is not None and hit[0] == "need":
            hit = None  # a need's label named as a thing ("a coffee") is grounded as an object later
        role = "thing"
        if hit is None and last.pos_ == "PROPN" and last.lower_ in rejections.PEOPLE | {"john", "mary"}:
            role = "person"
        if hit is None and last.lower_ in rejections.PEOPLE:
            role = "person"
        return Phrase(text, prep, kept[0].i, last.i + 1,
                      kind=hit[0] if hit else None, ontology_class=hit[1] if hit else None,
                      role=role, head_pos=last.pos_, object_reading=vocabulary.object_reading(text),
                      place_like=hit is None and role == "thing" and self._names_a_room(text))

    def _names_a_room(self, text: str) -> bool:
        """Whether a noun errand has no label for is a room by WordNet: "room" or "storey" is one
        of its first relatives ("scullery": room; "loft": floor, level, storey). Not a room label
        among them: "toilet" is one of a commode's."""
        if self._lexicon is None:
            return False
        return not {"room", "storey"}.isdisjoint(self._lexicon.relatives(text, "n")[:PLACE_RELATIVES])

"""Needs stated in a command ("I am thirsty", "I want to cut paper", "my hands are dirty") -> a level-4 request.

    needs = NeedReader(nlp, knowledge, labels, grounder)
    spans = needs.spans(doc)                       # the need labels in the text (by word and by lemma)
    need = needs.need_in(clause_span, spans)       # ("thirsty", "thirst", 1.0) or None: any label inside
    need = needs.in_statement(clause_span, spans)  # a statement's need, read as below
    request = needs.request(text, *need)           # search/approach/grasp_ready the best object, return

A statement ("I am thirsty", "my cat is sleeping", "there is milk all over the floor") is read so:
1. A statement about the past ("I read that book last year": a past-tense verb with a past time
   such as "yesterday" or "last year") states no present need.
2. A need label inside it that the grammar says is a need of the speaker wins (longest label):
   a state word as predicate ("I am *thirsty*", "the kids are *bored*"), the object of a want
   ("I want to *read*", "I could use *a drink*", "I have to *take notes*", "I feel like *having
   soup*"), a label holding its own subject ("*my hands are dirty*"), a first-person present
   verb ("I'm *shivering*"), or the whole clause ("*hungry*").
3. Otherwise (no label, or one the grammar does not vouch for: "my cat is *sleeping*", "my *coffee*
   went all over the desk") the clause is compared by embedding with the needs' situation
   sentences (knowledge ``need_prototypes()``: a few per need, written from its meaning, plus
   statements that state no need). The best need is taken when its best sentence is similar
   enough (``SITUATION_SIMILARITY``) and beats the best no-need statement by ``SITUATION_MARGIN``.
   Said of someone else ("the kids came in with mud on their palms") or without a verb ("filthy
   hands"), it must be plainly one (``OTHERS_*``, ``FRAGMENT_*``); a need's own action done ("I've
   just washed my hands") and the speaker's plan to go somewhere state none.
4. Without prototypes (a knowledge without ``need_prototypes``), the clause is grounded against
   the need labels by embedding similarity.
The grammar of these steps (who wants, what, said of whom) is in ``parse_need_grammar``.
"""

from __future__ import annotations

import re

import logging
from collections.abc import Mapping

import numpy as np
import knowledge.spacy_support  # noqa: F401  (before spaCy: it keeps torch out)
from spacy.language import Language
from spacy.matcher import PhraseMatcher
from spacy.tokens import Doc, Span, Token
from spacy.util import filter_spans

from executive.errors import CommandError
from executive.protocols import Knowledge
from executive.requests import Candidate, ParsedRequest, TaskStep
from knowledge import parse_need_grammar as grammar
from knowledge.parse_need_things import named_thing_need
from knowledge import rejections
from knowledge.lexicon import Lexicon
from knowledge.need_classifier import NeedClassifier
from knowledge.parse_grounding import Grounder

_log = logging.getLogger(__name__)

NEED_SIMILARITY = 0.5
# Weight of the need classifier's probability (``knowledge.need_classifier``) beside the nearest
# situation sentence's similarity when needs are ranked: the similarity still gates a need (the
# thresholds below); the classifier only reorders. 0.15, 0.3 and 0.5 gave the same gain on the
# benchmark (+12..13 L4, +1..3 rejections over the similarity alone).
CLASSIFIER_WEIGHT = 0.3
# A statement is a need's situation when its cosine similarity with one of the need's situation
# sentences is at least SITUATION_SIMILARITY and beats every no-need statement by SITUATION_MARGIN.
# Calibrated on the dev split: situations score 0.5-1.0 with margins 0.2-0.8; small talk scores
# up to 0.5 with margins up to 0.2 (bench/bench_language.py). With 747 situation sentences the
# threshold is 0.53: over the read splits 0.50 let one more remark through, 0.56 lost a need.
SITUATION_SIMILARITY = 0.53
SITUATION_MARGIN = 0.15
# A programme said to be starting ("the snooker's about to start", 0.46 like watching TV but only
# 0.11 above a no-need remark) is watching TV when that is the nearest need at all.
SHOW_SITUATION_SIMILARITY = 0.4
# Very like a need's situation, it may beat a no-need statement on the same topic by less: "the
# match starts in five minutes" (0.73) against "the match ended in a draw" (0.59).
STRONG_SITUATION_SIMILARITY = 0.65
STRONG_SITUATION_MARGIN = 0.1
# Or like two of a need's situations more than any no-need statement, the nearer at least
# SUPPORTED_SITUATION_SIMILARITY: a no-need statement sharing only the clause's topic word is one
# sentence, where the need's situations agree ("the dog is soaking wet": 0.67 and 0.66 like two
# of drying's, 0.63 like "the dog had a bath on Sunday"). Over the 5 992-command corpus 0.65 gave
# 3 more needs and no lost rejection; 0.6 and 0.62 let 3 and 1 remarks through, three
# situations instead of two gained fewer. Not for news of others, whose topics the situations
# share ("my granddaughter painted a lovely picture" is nearer two of drawing's).
SUPPORTED_SITUATION_SIMILARITY = 0.65
SUPPORTING_SITUATIONS = 2
# Something someone else did or does ("the kids came in from the garden with mud caked on their
# palms", "my teenager never manages to get up in time") is mostly news or a habit ("my daughter
# drew a lovely picture at school": 0.71, margin 0.11; "my sister makes great soup": 0.70, margin
# 0.25); a need only when plainly a situation of one.
OTHERS_SITUATION_SIMILARITY = 0.65
OTHERS_SITUATION_MARGIN = 0.3
# A remark with no verb errand reads ("filthy hands") is a need's situation only when plainly one.
FRAGMENT_SITUATION_SIMILARITY = 0.6
FRAGMENT_SITUATION_MARGIN = 0.3
# A need label said as a predicate of something else ("my mouth feels *dry*") gives way to the
# situation reading when that names another need with at least OVERRIDE_SIMILARITY and beats the
# label's own need's situations by OVERRIDE_MARGIN ("dry" is drying; a dry mouth is thirst).
OVERRIDE_SIMILARITY = 0.6
OVERRIDE_MARGIN = 0.1
LEXICON_OVERRIDE_MARGIN = 0.05  # for a word placed only through WordNet, which may be in another sense
# Any one-word need label gives way to a situation reading far clearer than its own need's: "I
# want to get *stuck* into a good novel" is reading (0.78; sticking's situations 0.41).
CLEAR_OVERRIDE_SIMILARITY = 0.7
CLEAR_OVERRIDE_MARGIN = 0.25
# A statement about the speaker or their surroundings ("my toes are numb", "it's pitch black in
# here") is a situation at a lower similarity, when its best need also leads the second best.
# (The margin was 0.12 with 1 110 situation sentences; with 1 838, 0.14 kept one more remark out
# and one more need in over the corpus.)
SPEAKER_SITUATION_SIMILARITY = 0.4
SPEAKER_SITUATION_MARGIN = 0.14
SPEAKER_SITUATION_LEAD = 0.05
# The action a speaker wants to do ("I need to jot this down") names a need when it, or its verb,
# is at least this similar to one of the need's labels.
WANTED_ACTION_SIMILARITY = 0.6
VERB_OVER_PHRASE_MARGIN = 0.15
VERB_ALONE_DISCOUNT = 0.2  # a need found by the verb alone, weighed against a situation (_situation_over_action)
LIGHT_VERBS = frozenset("get have make take give put keep let go come set".split())
DRINK_SCORE = 0.7  # objects_for_need("thirst") score above which an object is a drink
# A word with no label of its own whose WordNet relatives include a need label ("knackered" ->
# "tired", "snip" -> "cut") states that need with this score; the relatives looked at are the
# first LEXICON_ADJECTIVE_RELATIVES of a state word, LEXICON_VERB_RELATIVES of a wanted action's verb
# (hypernyms come first, so later ones drift: "fasten" -> "fix", "secure", "attach").
LEXICON_SCORE = 0.8
LEXICON_ADJECTIVE_RELATIVES = 3
LEXICON_VERB_RELATIVES = 6
_LEXICON_SPAN = "lexicon:"
# Two-word need labels said with words between them ("split" labels), in two shapes:
# - "adjective noun" said as a predicate of the noun: "my *mouth's* so *dry*" is the label "dry
#   mouth" (thirst), not the adjective alone ("dry": drying); "a *screw's* come *loose*";
# - "verb particle" with adverbs or an object pronoun between: "she keeps *sleeping* straight
#   *through* her bus" is "sleep through" (waking up), "I've to *fill* it *in*" "fill in" (writing).
_SPLIT_SPAN = "split:"
PREDICATE_GAP = 4  # words at most between the noun and its adjective
_PREDICATE_LINKS = frozenset({"VBZ", "VBP", "VBD", "VBN", "VB", "POS", "RB", "MD"})
_PREDICATE_LINK_WORDS = frozenset({"all", "so", "as", "bone"})  # "so dry", "as dry as", "bone dry"
PARTICLE_GAP = 2  # words at most between a verb and its particle
_DRINK_WORDS = frozenset({"beverage", "drink", "alcohol", "alcoholic drink", "soft drink", "fruit drink", "liquid", "brew"})
_FOOD_WORDS = frozenset({"food", "foodstuff", "food product", "dish", "dairy product", "legume", "condiment", "sauce",
                         "pasta", "grain", "sweetener", "preserve", "conserve", "dessert", "vegetable", "edible fruit"})
# A meal after one of these names a time, not the meal wanted ("since breakfast": _classified_vectors).
_MEALS = frozenset("breakfast brunch lunch lunchtime dinner tea teatime supper".split())
_TIME_PREPOSITIONS = frozenset("since after before till until".split())
# Said of a substance, where it went: "the baby flung her porridge all over the floor", "there's
# red wine on the rug" - spread about, whatever the substance is for.
_SPREAD = re.compile(r"\b(?:all over|everywhere|all down|across the|(?:knock|knocked|tip|tipped)(?: \w+){0,3}? over"
                     r"|over the (?:floor|carpet|rug|table|tablecloth|sofa|couch|counter|worktop|bed)"
                     r"|on the (?:floor|carpet|rug|tablecloth|sofa|couch|bed|cushions?))\b")
# A wanted action's need gives way to a need whose labels open with the same verb (or one of its
# WordNet relatives) when the whole phrase is at least this similar to it and nearer than to the
# need found: "cut this plank in two" is sawing (0.6) rather than cutting.
SPECIALISED_SIMILARITY = 0.44
SPECIALISED_MARGIN = 0.01


def _perfect(verb: Token) -> bool:
    """A participle with "have": "I've *cut* my hand"."""
    return verb.tag_ == "VBN" and any(c.dep_ == "aux" and c.lemma_ == "have" for c in verb.children)


def _finished(verb: Token) -> bool:
    """A main verb in the past or the perfect, not negated: "I *brushed*", "I've just *washed*"
    (not "I haven't brushed", nor "I wanna *read*", tagged past)."""
    return (((verb.tag_ == "VBD" and verb.dep_ in {"ROOT", "conj"}) or _perfect(verb))
            and not any(c.dep_ == "neg" for c in verb.children))


def _did_its_own_action(verb: Token, need: str) -> bool:
    """Whether ``verb`` says the need's own action is done: "I've just *washed* my hands", "I
    *brushed* my teeth" (washing_hands, brushing_teeth); not "I *spilled* my drink", the cause of a
    need (cleaning_spill), nor "I haven't *brushed* my teeth", nor "I wanna *read* a story"."""
    if not _finished(verb):
        return False
    own = need.split("_")[0]  # the "washing" of washing_hands
    lemma = verb.lemma_.lower()
    return own in {lemma + "ing", lemma[:-1] + "ing", lemma + lemma[-1:] + "ing"}  # wash, wake, cut


def _a_state_of_a_verb_label(span: Span) -> bool:
    """Whether a word matched a verb label only by its lemma as a participle of state: "chocolate
    *stuck* all over their teeth", "stuck indoors", "he's *rested* now" are no sticking or rest
    wanted (but "I've *cut* my hand", a perfect, stays for the reading of what was done, and "get
    the dinner *cooked*" is a want)."""
    if len(span) != 1:
        return False
    tok = span[0]
    if any(t.lemma_.lower() == "get" for t in span.doc[max(0, tok.i - 4) : tok.i]):
        return False  # wanted done: "it's time I got the dinner *cooked*" (however it is parsed)
    return tok.tag_ == "VBN" and tok.lower_ != tok.lemma_.lower() and not _perfect(tok)


def _edited(span: Span, edits: Mapping[int, str]) -> str:
    """The clause with words replaced (token index -> new word, "" to drop it), lower-case."""
    words = [edits.get(t.i, t.text) + (t.whitespace_ if edits.get(t.i, t.text) else "") for t in span]
    return "".join(words).lower().strip(" .!?,")


def _said(span: Span) -> str:
    """A clause as the term of the request's candidates: lower-case, no end punctuation."""
    return span.text.lower().strip(" .!?,")


class NeedReader:
    """Finds the need a clause states and turns it into the request for an object that fulfils it."""

    def __init__(self, nlp: Language, knowledge: Knowledge, labels: Mapping[str, tuple[str, str]],
                 grounder: Grounder, lexicon: Lexicon | None = None) -> None:
        self._knowledge = knowledge
        self._labels = labels
        self._grounder = grounder
        self._lexicon = lexicon
        need_labels = [w for w, (kind, _) in labels.items() if kind == "need"]
        self._need_of_label = {w: labels[w][1] for w in need_labels}
        self._verbs_of_need: dict[str, set[str]] = {}  # the first word of each label of a need
        for w in need_labels:
            self._verbs_of_need.setdefault(labels[w][1], set()).add(w.split()[0])
        self._by_lemma_text = {w: v for w, v in labels.items() if v[0] == "need"}
        self._lower = PhraseMatcher(nlp.vocab, attr="LOWER")
        self._lemma = PhraseMatcher(nlp.vocab, attr="LEMMA")
        self._lower.add("NEED", [nlp.make_doc(w) for w in need_labels])
        label_docs = list(nlp.pipe(need_labels, disable=["parser", "ner"]))  # lemmas need tags only
        self._lemma.add("NEED", label_docs)
        two_words = [(w, d) for w, d in zip(need_labels, label_docs) if len(d) == 2]
        self._predicates = {(d[1].lemma_.lower(), d[0].lemma_.lower()): self._need_of_label[w]
                            for w, d in two_words if d[0].pos_ == "ADJ" and d[1].pos_ == "NOUN"}
        self._particles = {(d[0].lemma_.lower(), d[1].lower_): self._need_of_label[w]
                           for w, d in two_words if d[0].pos_ == "VERB" and d[1].pos_ in {"ADP", "ADV", "PART"}}
        self._prototypes = _Prototypes.of(knowledge)
        # Labels of drinks, said as "liquid" in a second reading of a statement: "there is milk
        # all over the floor" is a situation of liquid on the floor, whatever the liquid.
        drinks = {cls for cls, score in knowledge.objects_for_need("thirst") if score >= DRINK_SCORE}
        self._drink_labels = PhraseMatcher(nlp.vocab, attr="LOWER")
        self._drink_labels.add("DRINK", [nlp.make_doc(w) for w, (kind, cls) in labels.items()
                                         if kind == "object" and cls in drinks])

    def spans(self, doc: Doc) -> list[Span]:
        said = [doc[s:e] for _, s, e in self._lower(doc)]
        by_lemma = [doc[s:e] for _, s, e in self._lemma(doc)]
        by_lemma = [s for s in by_lemma if not _a_state_of_a_verb_label(s)]
        spans = filter_spans(said + by_lemma)
        spans = [s for s in spans if not self._ends_a_name(s) and not _a_portion(s)]
        return filter_spans(spans + self._lexicon_spans(doc, spans) + self._split_label_spans(doc))

    def _split_label_spans(self, doc: Doc) -> list[Span]:
        """Spans of two-word need labels said with words between them (``_SPLIT_SPAN``), labelled
        with the need: a noun and its adjective with only verbs and adverbs between ("my throat is
        so dry"), or a verb and its particle with only adverbs or an object pronoun between
        ("sleeping right through", "fill it in")."""
        found = []
        for first in doc:
            if first.pos_ in {"NOUN", "PROPN"}:  # (the second word by its lemma: "my hands are *filthy*")
                pairs, gap, word_of, links = self._predicates, PREDICATE_GAP, lambda t: t.lemma_.lower(), _links_a_predicate
            elif first.pos_ == "VERB":  # (the particle as said)
                pairs, gap, word_of, links = self._particles, PARTICLE_GAP, lambda t: t.lower_, _links_a_particle
            else:
                continue
            for second in doc[first.i + 1 : first.i + 2 + gap]:
                need = pairs.get((first.lemma_.lower(), word_of(second)))
                if need is not None:
                    found.append(Span(doc, first.i, second.i + 1, label=_SPLIT_SPAN + need))
                    break
                if not links(second):
                    break
        return found

    def _ends_a_name(self, span: Span) -> bool:
        """Whether a noun need label is the last word of a longer name WordNet has: "my walking
        *stick*" is no sticking."""
        if self._lexicon is None or span.start == 0 or span.root.pos_ != "NOUN":
            return False
        before = span.doc[span.start - 1]
        return before.is_alpha and before.pos_ != "DET" and bool(self._lexicon.relatives(f"{before.lower_} {span.text.lower()}", "n"))

    def _lexicon_spans(self, doc: Doc, labelled: list[Span]) -> list[Span]:
        """State words with no label whose WordNet relatives name a need ("I'm *knackered*": tired,
        sleeping; "I'm *ravenous*": hungry), as spans labelled with the need."""
        if self._lexicon is None:
            return []
        covered = {i for s in labelled for i in range(s.start, s.end)}
        found = []
        for tok in doc:
            if tok.i in covered or tok.tag_ not in {"JJ", "VBN"} or tok.lower_ in self._labels:
                continue
            if tok.dep_ == "amod" and tok.head.pos_ in {"NOUN", "PROPN"}:
                continue  # said of a thing, no state: "the *spare* room" (spare -> cut)
            for word in dict.fromkeys((tok.lower_, tok.lemma_.lower())):
                label = self._lexicon.label_of(word, "a", self._need_of_label, within=LEXICON_ADJECTIVE_RELATIVES)
                if label is not None:
                    found.append(Span(doc, tok.i, tok.i + 1, label=_LEXICON_SPAN + self._need_of_label[label]))
                    break
        return found

    def need_in(self, span: Span | None, need_spans: list[Span]) -> tuple[str, str, float] | None:
        if span is None:
            return None
        inside = [s for s in need_spans if s.start >= span.start and s.end <= span.end]
        if not inside:
            return None
        best = max(inside, key=lambda s: (len(s), -s.start))
        if best.label_.startswith(_LEXICON_SPAN):
            return best.text.lower(), best.label_[len(_LEXICON_SPAN):], LEXICON_SCORE
        if best.label_.startswith(_SPLIT_SPAN):
            return best.text.lower(), best.label_[len(_SPLIT_SPAN):], 1.0
        hit = self._listed_need(best)
        if hit is None:
            grounding = self._grounder.resolve(best.text.lower(), ("need",))
            if grounding.ontology_class is None:
                return None
            return best.text.lower(), grounding.ontology_class, grounding.score
        return best.text.lower(), hit[1], 1.0

    def _done(self, label: Span) -> bool:
        """Whether a need label says its need's own action is done: "I've just *washed my hands*"."""
        if not _finished(label.root):
            return False  # (before grounding the label: most are not)
        listed = self._listed_need(label)
        need = listed[1] if listed is not None else self._grounder.resolve(label.text.lower(), ("need",)).ontology_class
        return need is not None and _did_its_own_action(label.root, need)

    def _listed_need(self, label: Span) -> tuple[str, str] | None:
        """The need label a matched span is, as said or by its lemmas; None for one that must be
        grounded by embedding ("done my teeth")."""
        hit = self._labels.get(label.text.lower())
        if hit is None or hit[0] != "need":  # "saw" is an object's label too; its lemma is sawing's
            hit = self._by_lemma_text.get(" ".join(t.lemma_.lower() for t in label))
        return hit

    def in_statement(self, span: Span | None, need_spans: list[Span]) -> tuple[str, str, float] | None:
        """The need a statement clause states (see the module docstring), or None."""
        if span is None or grammar.about_the_past(span):
            return None
        inside = [s for s in need_spans if s.start >= span.start and s.end <= span.end]
        vouched = [s for s in inside if grammar.speaker_needs(s, span)]
        if any(self._done(s) for s in vouched):
            return None  # met: "I've just washed my hands"
        if vouched:
            need = self.need_in(span, vouched)
            if need is not None:
                best = max(vouched, key=lambda s: (len(s), -s.start))
                if self._prototypes is not None and len(best) == 1:
                    scores = self._situation_scores(span)
                    if scores is not None:
                        other, score, _ = scores[0]
                        own = next((sc for n, sc, _ in scores if n == need[1]), -1.0)
                        predicate = grammar.said_of_something(best[0], span)
                        # a word placed only through WordNet may be in another sense: "mucky" is wet
                        # (drying) first, but "my hands are all mucky from the potting" is washing
                        margin = LEXICON_OVERRIDE_MARGIN if best.label_.startswith(_LEXICON_SPAN) else OVERRIDE_MARGIN
                        if other != need[1] and (
                                (predicate and score >= OVERRIDE_SIMILARITY and score - own >= margin)
                                or (score >= CLEAR_OVERRIDE_SIMILARITY and score - own >= CLEAR_OVERRIDE_MARGIN)):
                            return _said(span), other, round(score, 4)
                wanted = self._wanted_readings(span)
                if wanted is not None and grammar.a_tool_for(wanted[1]):
                    tool, _ = self.by_wanted_action(span)
                    if tool is not None:  # "something to eat it with" is for the soup: no food
                        return tool
                if wanted is not None and best.root.pos_ == "VERB":  # "I need to cut this plank": sawing
                    return self._specialised(wanted[0], wanted[1], need)
                return need
        self.prefetch([span], need_spans)
        wanted, by_verb = self.by_wanted_action(span)
        if wanted is not None:
            return self._situation_over_action(span, wanted, by_verb)
        if self._prototypes is not None:
            return self.by_situation(span)
        return self.need_in(span, inside) or self.by_similarity(span)

    def _situation_over_action(self, span: Span, wanted: tuple[str, str, float], by_verb: bool) -> tuple[str, str, float]:
        """The wanted action's need, unless the clause as a whole is clearly a situation of
        another need and at least as near to it: "I need to get it down on paper" is writing
        (0.80), though "get it down on paper" alone is nearest to cutting (0.67). A need found by
        the verb alone counts for less, as the verb's other senses are not weighed: "catch
        something" is playing (0.83), "I have to catch a six a.m. flight" waking up (0.79)."""
        scores = self._situation_scores(span) if self._prototypes is not None else None
        if not scores:
            return wanted
        need, score, no_need = scores[0]
        rival = wanted[2] - (VERB_ALONE_DISCOUNT if by_verb else 0.0)
        if (need != wanted[1] and score >= OVERRIDE_SIMILARITY and score >= rival
                and score - no_need >= SITUATION_MARGIN):
            return _said(span), need, round(score, 4)
        return wanted

    def by_wanted_action(self, span: Span) -> tuple[tuple[str, str, float] | None, bool]:
        """'I need to scribble down this address', 'I must phone the dentist': the action the
        speaker wants to do, grounded on the need labels by embedding (the action as said and its
        verb alone, so an unusual verb is not outweighed by its object: "phone" is calling, whatever
        "the dentist" is about); and whether the need was found by the verb alone."""
        wanted = self._wanted_readings(span)
        if wanted is None:
            return None, False
        verb, phrase, readings = wanted
        best: tuple[str, str, float] | None = None
        by_verb = False
        for n, reading in enumerate(readings):
            grounding = self._grounder.resolve(reading, ("need",))
            if grounding.ontology_class is not None:
                hit = (grounding.ontology_class, grounding.score)
            elif grounding.nearest:
                hit = (grounding.nearest[0][0], grounding.nearest[0][1])
            else:
                continue
            if hit[1] < WANTED_ACTION_SIMILARITY or (best is not None and hit[1] <= best[2]):
                continue
            # The action as said, when it reaches a need, outweighs its verb alone unless the verb
            # is a need's own label or clearly nearer: "catch the news on the telly" is watching
            # TV (0.75), not the playing of "catch" (0.83); "phone the dentist" stays calling.
            if (n > 0 and best is not None and best[1] != hit[0] and readings[0] == phrase
                    and hit[1] < 1.0 and hit[1] - best[2] < VERB_OVER_PHRASE_MARGIN):
                continue
            best, by_verb = (phrase, hit[0], round(hit[1], 4)), reading != phrase
        if best is None:
            best = self._wanted_by_lexicon(verb, phrase)
            # A verb placed only through WordNet is weak evidence: a clear situation of the whole
            # clause comes first ("these handouts need clipping together": stapling, though clip
            # is a kind of cut).
            situation = self.by_situation(span, speaker_tier=False) if best is not None else None
            if situation is not None and situation[1] != best[1]:
                return situation, False
        return (self._specialised(verb, phrase, best), by_verb) if best is not None else (None, False)

    def _specialised(self, action_verb: Token, phrase: str, found: tuple[str, str, float]) -> tuple[str, str, float]:
        """The need of a more specific action with the same verb, when the whole phrase is nearer
        to it: "cut this plank in two" is sawing ("cut wood"), not cutting, though "cut" alone is."""
        verb = action_verb.lemma_.lower()
        # its one-word WordNet relatives, not a light verb opening a phrase ("make up one's mind"
        # for measure would make it kin to drilling's "make a hole")
        family = {verb} | ({w for w in self._lexicon.relatives(verb, "v")[:LEXICON_VERB_RELATIVES]
                            if " " not in w and w not in LIGHT_VERBS} if self._lexicon is not None else set())
        nearest = dict(self._grounder.resolve(phrase, ("need",)).nearest)
        own = nearest.get(found[1], 0.0)
        for need, score in nearest.items():
            if (need != found[1] and score >= SPECIALISED_SIMILARITY and score > own + SPECIALISED_MARGIN
                    and family & self._verbs_of_need.get(need, set())):
                return phrase, need, round(score, 4)
        return found

    def _wanted_by_lexicon(self, verb: Token, phrase: str) -> tuple[str, str, float] | None:
        """A wanted action whose verb the embedding could not place, by its WordNet relatives
        ("I need to *snip* the tags off": snip -> cut, cutting)."""
        if self._lexicon is None:
            return None
        label = self._lexicon.label_of(verb.lemma_.lower(), "v", self._need_of_label, within=LEXICON_VERB_RELATIVES)
        return (phrase, self._need_of_label[label], LEXICON_SCORE) if label is not None else None

    def _wanted_readings(self, span: Span) -> tuple[Token, str, list[str]] | None:
        """The wanted action's verb, the action as said, and the readings of it to ground: the
        phrase, and its verb."""
        action = grammar.wanted_action(span)
        if action is None:
            return None
        verb, phrase = action
        instrument = grammar.a_tool_for(phrase)
        if instrument:
            phrase = _with_antecedent(span, phrase)
        readings = [phrase]
        # "work out", "hand out" mean more than the verb; a light verb alone means nothing ("get
        # the price tag off this jumper" is no "get something", hunger)
        # nor does the verb alone when the tool for doing it to a thing is wanted ("nothing to eat
        # the broth with" is a spoon for soup, though "eat" is hunger's)
        if (not any(c.dep_ == "prt" for c in verb.children) and verb.lemma_.lower() not in LIGHT_VERBS
                and not instrument):
            readings += [f"{verb.lemma_.lower()} something", verb.lemma_.lower()]
        return verb, phrase, list(dict.fromkeys(readings))

    def prefetch(self, spans: list[Span | None], need_spans: list[Span]) -> None:
        """One encoder pass for every phrase the statement tiers may ground in these clauses
        ("the guests have arrived and I need to hand round the drinks": two clauses, one pass)."""
        prefetch = getattr(self._knowledge, "prefetch", None)
        if prefetch is None:
            return
        terms: list[str] = []
        sentences: list[str] = []
        for span in spans:
            if span is None or grammar.about_the_past(span):
                continue
            wanted = self._wanted_readings(span)
            terms += wanted[2] if wanted else []
            terms += self._unlisted_need_words(span, need_spans)
            sentences += (self._situation_readings(span) or []) if self._prototypes is not None else []
        prefetch(terms=terms, sentences=sentences)

    def _unlisted_need_words(self, span: Span, need_spans: list[Span]) -> list[str]:
        """Need words in the clause that are no label as said or by lemma ("I haven't *done my
        teeth*"), which ``need_in`` grounds by embedding: asked for in the clause's one pass."""
        return [s.text.lower() for s in need_spans if span.start <= s.start and s.end <= span.end
                and not s.label_.startswith(_LEXICON_SPAN) and self._listed_need(s) is None]

    def by_situation(self, span: Span, *, speaker_tier: bool = True) -> tuple[str, str, float] | None:
        """The need whose situation sentences the clause is most like, when clearly so (or, with
        ``speaker_tier``, less clearly but of the speaker: "my toes are numb")."""
        if grammar.all_is_well(span) or grammar.a_liking(span) or grammar.plans_to_go(span):
            return None
        scores = self._situation_scores(span)
        if not scores:
            return None
        need, score, no_need = scores[0]
        if _did_its_own_action(span.root, need):
            return None  # met: "I brushed my teeth", "I've just dried my hair"
        found = (_said(span), need, round(score, 4))
        if grammar.told_of_others(span):  # mostly news or habits, a need only when plainly one
            plainly = score >= OTHERS_SITUATION_SIMILARITY and score - no_need >= OTHERS_SITUATION_MARGIN
            return found if plainly else None  # (two of drawing's are nearer "my granddaughter painted a lovely picture")
        runner_up = scores[1][1] if len(scores) > 1 else -1.0
        clearly = score >= SITUATION_SIMILARITY and score - no_need >= SITUATION_MARGIN
        very_like = score >= STRONG_SITUATION_SIMILARITY and score - no_need >= STRONG_SITUATION_MARGIN  # on a shared topic
        of_the_speaker = (speaker_tier and score >= SPEAKER_SITUATION_SIMILARITY and score - no_need >= SPEAKER_SITUATION_MARGIN
                          and score - runner_up >= SPEAKER_SITUATION_LEAD and grammar.about_the_speaker(span))
        broadcast = need == "watching_tv" and score >= SHOW_SITUATION_SIMILARITY and grammar.a_show_starting(span)
        return found if clearly or very_like or of_the_speaker or broadcast or self._supported(span, need, score, no_need) else None

    def _supported(self, span: Span, need: str, score: float, no_need: float) -> bool:
        """Whether SUPPORTING_SITUATIONS of ``need``'s situation sentences are each nearer to the
        clause than every no-need statement (``score`` is the nearest's similarity)."""
        if score < SUPPORTED_SITUATION_SIMILARITY or self._prototypes is None:
            return False
        sims = self._prototype_similarities(span)  # (the readings' vectors are cached by now)
        if sims is None:
            return False
        prototypes = self._prototypes
        own = np.sort(sims[prototypes.owner == prototypes.needs.index(need)])[::-1]
        return len(own) >= SUPPORTING_SITUATIONS and float(own[SUPPORTING_SITUATIONS - 1]) > no_need

    def by_fragment(self, span: Span) -> tuple[str, str, float] | None:
        """The need a verbless remark is plainly a situation of ("filthy hands", "this room's like
        an icebox"), held to more than a statement: greetings are verbless too ("good morning,
        robot" is 0.65 like breakfast, with a margin of 0.27)."""
        scores = self._situation_scores(span)
        if not scores:
            return None
        need, score, no_need = scores[0]
        plainly = score >= FRAGMENT_SITUATION_SIMILARITY and score - no_need >= FRAGMENT_SITUATION_MARGIN
        return (_said(span), need, round(score, 4)) if plainly else None

    def _situation_scores(self, span: Span) -> list[tuple[str, float, float]] | None:
        """(need, best similarity, best no-need similarity) per need, best first: ranked by the
        similarity plus CLASSIFIER_WEIGHT times the need classifier's probability."""
        vectors = self._reading_vectors(span)
        if vectors is None:
            return None
        prototypes = self._prototypes
        per_need = np.full(len(prototypes.needs), -1.0, dtype=np.float32)
        np.maximum.at(per_need, prototypes.owner, prototypes.similarities(vectors))
        no_need = float(per_need[-1])
        rank = per_need[:-1] + CLASSIFIER_WEIGHT * prototypes.need_probabilities(self._classified_vectors(span, vectors))
        order = np.argsort(-rank, kind="stable")
        _log.debug("situation %r: %s %.3f (rank %.3f), no-need %.3f", span.text, prototypes.needs[order[0]],
                   per_need[order[0]], rank[order[0]], no_need)
        return [(prototypes.needs[i], float(per_need[i]), no_need) for i in order]

    def _prototype_similarities(self, span: Span) -> np.ndarray | None:
        """Each situation sentence's best similarity to the clause's readings; None without
        prototypes or readings."""
        vectors = self._reading_vectors(span)
        return None if vectors is None else self._prototypes.similarities(vectors)

    def _classified_vectors(self, span: Span, vectors: np.ndarray) -> np.ndarray:
        """What the need classifier reads: the readings' ``vectors``, or, when a meal names a
        time ("haven't eaten a thing *since breakfast*"), the clause without it. The classifier
        weighs the word "breakfast" for its need, one sentence alone does not (hunger has
        "he hasn't eaten since breakfast")."""
        times = [t for t in span if t.lemma_.lower() in _MEALS and t.dep_ == "pobj" and t.head.lower_ in _TIME_PREPOSITIONS]
        if not times:
            return vectors
        dropped = {i: "" for t in times for i in [t.head.i, *(d.i for d in t.subtree)]}
        return self._knowledge.embed([_edited(span, dropped)])

    def _reading_vectors(self, span: Span) -> np.ndarray | None:
        """The vectors of the clause's situation readings; None without prototypes or readings."""
        if self._prototypes is None:
            return None
        readings = self._situation_readings(span)
        return None if readings is None else self._knowledge.embed(readings)

    def _situation_readings(self, span: Span) -> list[str] | None:
        """The clause as said, and with any drink named in it read as "liquid" ("I spilled the
        cola" is like "I spilled a liquid"). A substance spread about ("all over the floor") is
        read only so, food as "food" too, and as done by the speaker (``done_by_the_speaker``)."""
        phrase = grammar.as_the_speaker(span).lower().strip(" .!?,")
        if not any(ch.isalpha() for ch in phrase):
            return None
        readings = [phrase]
        drinks = [span.doc[a:b] for _, a, b in self._drink_labels(span.doc)
                  if a >= span.start and b <= span.end
                  and span.doc[a:b].root.pos_ in {"NOUN", "PROPN"}]  # not "I *can* hardly ..."
        spread = _SPREAD.search(phrase) is not None
        if self._lexicon is not None:  # a drink errand has no label for: "the red wine went all over"
            drinks += [span.doc[t.i : t.i + 1] for t in span if t.pos_ == "NOUN" and (spread or t.lower_ not in self._labels)
                       and self._lexicon.label_of(t.lemma_.lower(), "n", _DRINK_WORDS, within=4)]  # (spread: "his tea")
            if spread:  # a word WordNet does not know, spread about, is a drink too: "knocked her ribena all over"
                drinks += [span.doc[t.i : t.i + 1] for t in span if t.pos_ in {"NOUN", "PROPN"} and t.dep_ == "dobj"
                           and t.lower_ not in self._labels and not self._lexicon.knows(t.lemma_.lower())]
        edits: dict[int, str] = {}
        for drink in filter_spans(drinks):
            edits.update({i: "" for i in range(drink.start, drink.end - 1)} | {drink.end - 1: "liquid"})
        if spread and self._lexicon is not None:  # food spread about is a mess to clean, like a drink
            edits |= {t.i: "food" for t in span if t.pos_ == "NOUN" and t.i not in edits
                      and self._lexicon.label_of(t.lemma_.lower(), "n", _FOOD_WORDS, within=4)}
        if not edits:
            return readings
        if spread:  # the substance as said would pull the clause to what it is for, the doer to feeding
            edits |= grammar.done_by_the_speaker(span)
            readings = []
        readings.append(_edited(span, edits))
        if spread and span.root.pos_ == "VERB" and span.root.lemma_.lower() != "spill":
            # however it went there ("tipped", "flung", "knocked"), it is spilt
            readings.append(_edited(span, edits | {span.root.i: "spilled"}))
        return readings

    def by_similarity(self, span: Span | None) -> tuple[str, str, float] | None:
        if span is None or not any(t.pos_ in {"ADJ", "VERB", "NOUN"} for t in span):
            return None
        phrase = _said(span)
        grounding = self._grounder.resolve(phrase, ("need",))
        if grounding.ontology_class is not None and grounding.score >= NEED_SIMILARITY:
            return phrase, grounding.ontology_class, grounding.score
        if grounding.nearest and grounding.nearest[0][1] >= NEED_SIMILARITY:
            return phrase, grounding.nearest[0][0], grounding.nearest[0][1]
        return None

    def request(self, text: str, term: str, need: str, score: float, first: str | None = None, *,
                tidied: str | None = None) -> ParsedRequest:
        """The level-4 request for ``need``: fetch its best object, or ``first`` when the speaker
        named one that fulfils it ("I want an apple"). ``tidied``: the text as the parser read it."""
        need = named_thing_need(text, need, tidied=tidied)
        objects = self._knowledge.objects_for_need(need)
        if first is not None:
            objects = sorted(objects, key=lambda o: o[0] != first)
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


def _a_portion(label: Span) -> bool:
    """Whether a label "length of" names a portion, not a measure: "cut *this length of* timber",
    "some *lengths of* twine" (but "the length of the table")."""
    before = label.doc[label.start - 1] if label.start > 0 else None
    return (len(label) == 2 and label[-1].lower_ == "of" and before is not None
            and (before.tag_ == "CD" or (before.tag_ == "DT" and before.lower_ != "the")))


def _links_a_predicate(token: Token) -> bool:
    """Whether a word may stand between a noun and its predicate adjective ("my throat is so dry")."""
    return token.tag_ in _PREDICATE_LINKS or token.lower_ in _PREDICATE_LINK_WORDS


def _links_a_particle(token: Token) -> bool:
    """Whether a word may stand between a verb and its particle: an adverb ("sleeping right
    through") or an object pronoun ("fill it in", "write them down")."""
    return token.tag_ == "RB" or token.lower_ in {"it", "them", "this", "that"}


def _with_antecedent(span: Span, phrase: str) -> str:
    """A wanted tool's action with "it"/"them" put as the thing an earlier clause named: "the
    soup's in the bowls but the children have nothing to eat *it* with" wants something to eat
    soup with (as said, "eat it with" is nearest a game's). The subject of the clause before comes
    first, then its object ("I've baked a cake and need something to cut it with"). Called only
    for a tool: what a tool is for depends on what it is used on, where "I need to take them
    through" is serving whatever "them" is."""
    words = phrase.split()
    at = next((k for k, w in enumerate(words) if w in {"it", "them"}), None)
    if at is None or span.start == 0:
        return phrase
    before = [t for t in span.doc[: span.start] if t.pos_ == "NOUN" and t.lemma_.lower() not in rejections.PEOPLE]
    for deps in ({"nsubj", "nsubjpass"}, {"dobj"}):
        named = [t for t in before if t.dep_ in deps]
        if named:
            thing = named[-1]
            contents = [g for c in thing.children if c.lower_ == "of" for g in c.children if g.pos_ == "NOUN"]
            thing = contents[0] if contents else thing  # "my bowl of *soup* is getting cold"
            return " ".join([*words[:at], thing.lower_, *words[at + 1 :]])
    if before:  # the nearest, when the tagger gave none its role ("the *soup's* ready": a possessive)
        return " ".join([*words[:at], before[-1].lower_, *words[at + 1 :]])
    return phrase


class _Prototypes:
    """The need situation sentences as a matrix: row i describes need ``needs[owner[i]]``, or no
    need when ``negative[i]``; and the need classifier trained on them, when there is one."""

    def __init__(self, texts: list[str], owners: list[str], vectors: np.ndarray,
                 classifier: NeedClassifier | None = None) -> None:
        self.needs = sorted({n for n in owners if n})
        index = {n: i for i, n in enumerate(self.needs)}
        self.negative = np.asarray([not n for n in owners], dtype=bool)
        keep = ~self.negative
        self.matrix = np.ascontiguousarray(vectors, dtype=np.float32)
        self.owner = np.asarray([index.get(n, 0) for n in owners], dtype=np.int64)
        # rows of no-need statements must not count for need 0: give them their own bucket
        self.owner = np.where(keep, self.owner, len(self.needs))
        self.needs = [*self.needs, ""]
        self.texts = texts
        self._classifier = classifier
        # the classifier's column of each need of ``needs[:-1]`` (it may order them otherwise)
        self._columns = None if classifier is None else np.asarray(
            [classifier.needs.index(n) if n in classifier.needs else -1 for n in self.needs[:-1]])

    def similarities(self, vectors: np.ndarray) -> np.ndarray:
        """Each sentence's best similarity to any of ``vectors``."""
        return (self.matrix @ vectors.T).max(axis=1)

    def need_probabilities(self, vectors: np.ndarray) -> np.ndarray:
        """The classifier's probability of each need of ``needs[:-1]``, the best over
        ``vectors``; zeros without a classifier."""
        if self._classifier is None:
            return np.zeros(len(self.needs) - 1, dtype=np.float32)
        best = self._classifier.probabilities(vectors).max(axis=0)
        return np.where(self._columns >= 0, best[self._columns], 0.0).astype(np.float32)

    @classmethod
    def of(cls, knowledge: Knowledge) -> _Prototypes | None:
        source = getattr(knowledge, "need_prototypes", None)
        if source is None:
            return None
        texts, owners, vectors = source()
        if not any(owners):
            return None
        classifier = getattr(knowledge, "need_classifier", None)
        return cls(list(texts), list(owners), np.asarray(vectors, dtype=np.float32),
                   classifier() if classifier is not None else None)

"""Clauses of a command: where one ends, and what each is (a command, question, negation or statement).

    for span in split_clauses(doc, label_at):
        clause = reader.read(span, label_at, vocabulary)   # Clause(verb="bring", verb_class=BRING, phrases=[...])
    clauses = inherit_verbs(clauses)                         # "go to X and then the office": "go" again

A clause is split off on coordination and commas (but not inside a label: "salt and pepper").
Its first word decides a question ("where ...", "is there ..."); a leading "don't"/"never" a
negation; a first-person or subject-first sentence without an imperative verb a statement ("I
am thirsty"); otherwise the verb, by lemma, gives the verb class, with embedding similarity as
the fallback for verbs the word lists do not hold.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import knowledge.spacy_support  # noqa: F401  (before spaCy: it keeps torch out)
from spacy.tokens import Doc, Span, Token

from knowledge import parse_rules as rules
from knowledge import parse_need_grammar as grammar
from knowledge import rejections
from knowledge.lexicon import Lexicon
from knowledge.parse_phrases import Phrase, PhraseReader, after_a_hyphen
from knowledge.parse_vocabulary import Vocabulary
from knowledge.verb_classes import ACTION_CLASSES, PHRASAL_VERBS, THING_CLASSES, VERB_LEXICON, VerbClass, VerbClassifier

_STATEMENT_OPENERS = frozenset({"i", "we", "i'm", "im", "my", "our", "it", "it's", "there", "everything", "oops", "ugh"})
_ASKING_VERBS = frozenset({"tell", "know", "ask", "explain", "wonder"})


@dataclass(slots=True)
class Clause:
    verb: str | None  # the verb lemma as said
    verb_class: VerbClass | None
    phrases: list[Phrase] = field(default_factory=list)
    negated: bool = False
    kind: str = "command"  # command | question | statement | empty
    span: Span | None = None


def split_clauses(doc: Doc, label_at: dict[int, Span]) -> list[Span]:
    spans: list[Span] = []
    start = 0
    for tok in doc:
        breaking = tok.lower_ in rules.CLAUSE_BREAKS and tok.i not in label_at
        if tok.text in {"-", "–", "—"} and tok.whitespace_ and tok.i > 0 and doc[tok.i - 1].whitespace_:
            breaking = True  # "kitchen - grab the kettle" (a spaced dash, not "walk-in")
        if tok.lower_ == "after" and not (tok.i + 1 < len(doc) and doc[tok.i + 1].lower_ == "that"
                                          and tok.i + 3 < len(doc) and not _demonstrative_that(doc, tok.i + 1)):
            breaking = False  # "after that, go to ..." breaks; "... after that walk", "after that run I'm ..." do not
        if (tok.lower_ == "so" and tok.i > start and _a_request_after(doc, tok.i + 1)
                and doc[tok.i - 1].pos_ in {"NOUN", "PROPN", "ADV", "ADJ", "PRON"}):
            breaking = True  # "I'm off to work soon so fetch my briefcase", "I can't reach it so could you ..." (not "I'd so love to ...")
        if tok.lower_ == "next" and ((tok.i + 1 < len(doc) and doc[tok.i + 1].lower_ == "to")
                                     or (tok.i > 0 and doc[tok.i - 1].tag_ in {"DT", "PRP$"})):
            breaking = False  # "next to the sofa", "the next chapter"
        if tok.lower_ in _TIME_PREPOSITIONS and tok.dep_ == "prep" and _a_time_after(tok, label_at):
            breaking = False  # "before school", "since noon": when, not a clause of its own
        if tok.lower_ in {"finally", "also"} and tok.i > start and doc[tok.i - 1].lower_ in _BE_AND_HAVE:
            breaking = False  # "the baby is *finally* drowsy", "she's also tired": an adverb of the verb
        if (tok.lower_ == "and" and tok.i + 1 < len(doc) and doc[tok.i + 1].tag_ == "VBG" and doc[tok.i + 1].dep_ == "conj"
                and doc[tok.i + 1].head.tag_ == "VBG" and doc[tok.i + 1].head.dep_ in {"pcomp", "xcomp"}):
            breaking = False  # one want of two doings: "I feel like curling up and reading for a spell"
        if tok.lower_ == "and" and 0 < tok.i and doc[tok.i - 1].lower_ in grammar.PRAISE and doc[tok.i - 1].pos_ == "ADJ":
            breaking = False  # "I'm nice and dry now", "lovely and warm": one state
        if not breaking and _request_unpunctuated(doc, tok, start):
            if tok.i > start:
                spans.append(doc[start : tok.i])
            start = tok.i
            continue
        if breaking:
            if tok.i > start:
                spans.append(doc[start : tok.i])
            start = tok.i + 1
    if start < len(doc):
        spans.append(doc[start:])
    return [s for s in spans if any(not t.is_punct for t in s)] or [doc[:]]


_TIME_PREPOSITIONS = frozenset({"before", "since"})  # not "until": "go until the front door"
_BE_AND_HAVE = frozenset("am is are was were 'm 's 're has have had 've".split())


def _a_time_after(prep: Token, label_at: dict[int, Span]) -> bool:
    """Whether a preposition of time governs a bare noun phrase ("before school", "since lunch",
    "before the weekend") rather than a clause ("before you go, ...") or a place errand knows,
    which is a step of its own ("go to the kitchen before the office")."""
    objects = [c for c in prep.children if c.dep_ == "pobj"]
    return bool(objects) and all(o.pos_ in {"NOUN", "PROPN"} and o.i not in label_at
                                 and not any(c.dep_ in {"nsubj", "relcl"} for c in o.children) for o in objects)


def _demonstrative_that(doc: Doc, i: int) -> bool:
    """Whether the "that" at ``i`` (after "after") points at a noun with a clause of its own after
    it: "after that run I'm parched", not "after that, look for the chalk"."""
    return (doc[i].lower_ == "that" and i + 2 < len(doc) and doc[i + 1].pos_ == "NOUN"
            and doc[i + 2].tag_ in {"PRP", "DT", "NNP"})


_ACTION_VERBS = frozenset().union(*(VERB_LEXICON[c] for c in ACTION_CLASSES))
_ASKING_MODALS = frozenset({"could", "can", "would", "will"})


def _request_unpunctuated(doc: Doc, tok: Token, start: int) -> bool:
    """Whether a request starts at ``tok`` after a statement said without a comma, as speech is
    transcribed: "my grandson left his cap in the bathroom *could you* fetch it", "in the garage is
    my toolbox *bring* it"."""
    if tok.i - start < 3 or doc[tok.i - 1].pos_ not in {"NOUN", "PROPN"} or doc[tok.i - 1].dep_ == "compound":
        return False
    told = any(t.pos_ in {"VERB", "AUX"} and t.tag_ in {"VBZ", "VBD", "VBP"} for t in doc[start : tok.i])
    if not told:  # what comes before must be a statement of its own
        return False
    after = doc[tok.i + 1] if tok.i + 1 < len(doc) else None
    if tok.lower_ in _ASKING_MODALS:
        return after is not None and after.lower_ == "you"
    return (tok.tag_ in {"VB", "VBP"} and tok.lemma_.lower() in _ACTION_VERBS and after is not None
            and (after.lower_ in {"it", "them", "me", "us", "the", "my", "a"}))


def _is_after_s(pos: Token, span: Span) -> bool:
    """Whether the "'s" tagged a possessive is "is": no noun follows it as the possessed thing
    ("the postman's due any minute"; not "the cat's ball", "the cat's red ball")."""
    after = [t for t in span if t.i > pos.i]
    if not after:
        return False
    if after[0].pos_ in {"NOUN", "PROPN"}:
        return False
    return not (after[0].pos_ == "ADJ" and len(after) > 1 and after[1].pos_ in {"NOUN", "PROPN"})


def inherit_verbs(clauses: list[Clause]) -> list[Clause]:
    """A verbless clause takes the verb of the clause before it ("go to X and then the office")."""
    previous: Clause | None = None
    for clause in clauses:
        if (clause.kind == "command" and clause.verb is None and clause.span is not None
                and any(t.tag_ == "POS" and _is_after_s(t, clause.span) for t in clause.span)):
            clause.kind = "statement"  # "go to the hall, the postman's due any minute": 's is "is" (or
            continue                   # "has": "someone's tipped red wine all over the tablecloth")
        if (previous is not None and clause.kind == "command" and not clause.negated and clause.verb in {None, "be"}
                and all((p.head_pos == "ADJ" and p.kind is None)
                        or (p.role == "indefinite" and previous.verb_class is VerbClass.NAVIGATE) for p in clause.phrases)):
            clause.kind = "empty"  # "..., the baby's asleep so be quiet": how things are, no step;
            continue               # "go to the laundry room. then the attic. whatever.": nothing more
        if clause.kind == "command" and clause.verb is None and clause.span is not None and any(
                t.lower_ == "one" and t.i > clause.span.start for t in clause.span[:3]):
            clause.kind = "empty"  # "fetch the soda, the one on the top shelf": a clarification, no step
            continue
        if clause.kind == "command" and clause.verb is None and not clause.negated and previous is not None:
            clause.verb, clause.verb_class = previous.verb, previous.verb_class
            # and whom it is for, and where "there" is: "get me the atlas and the dictionary",
            # "bring the chess set to the conservatory and the board games there too"
            whom = [p for p in previous.phrases if p.role == "user" and p.prep is None
                    and not any(q.role == "user" for q in clause.phrases)]
            there = [p for p in previous.phrases if p.prep in rules.DESTINATION_PREPOSITIONS][-1:] if (
                clause.span is not None and any(t.lower_ == "there" for t in clause.span)) else []
            clause.phrases = [*whom, *clause.phrases, *there]
        if clause.kind == "command" and clause.verb is not None:
            previous = clause
    return clauses


def is_statement(tokens: list[Token]) -> bool:
    if tokens[0].lower_ in _STATEMENT_OPENERS and not (
            tokens[0].tag_ == "PRP$" and not any(t.pos_ in {"VERB", "AUX"} or t.tag_ == "POS" for t in tokens)):
        return True  # but "(then) my bedroom", "my book from the bedroom" are things said, no statement
    if len(tokens) > 2 and tokens[0].lower_ == "time" and (
            tokens[1].lower_ == "for" or (tokens[1].lower_ == "to" and tokens[2].tag_ == "VB")):
        return True  # "time for a cuppa", "time to brush her teeth"
    inside = {t.i for t in tokens}
    if any(t.tag_ in {"VBZ", "VBD"} and any(c.dep_ == "det" and c.i < t.i for c in t.children)
           and any(c.dep_ in {"xcomp", "dobj", "acomp"} for c in t.children) for t in tokens):
        return True  # "the eldest needs to cut out ...": a finite verb parsed with a determiner, as a name
    # a subject of a verb in this clause ("the kitchen island, go there": "island" is no subject here),
    # not of a bare verb ending a name ("(then) the hole punch")
    return any(t.dep_ in {"nsubj", "nsubjpass", "expl"} and t.i < t.head.i and t.head.i in inside
               and not (t.head.tag_ == "VB" and t.head.i == tokens[-1].i and not any(c.dep_ == "aux" for c in t.head.children))
               for t in tokens)


def _a_request_after(doc: Doc, i: int) -> bool:
    """Whether a request starts at ``i``: a bare verb, "please ...", or "could/can/would you"."""
    if i >= len(doc):
        return False
    if doc[i].tag_ == "VB" or doc[i].lower_ == "please":
        return True
    return doc[i].lower_ in {"could", "can", "would", "will"} and i + 1 < len(doc) and doc[i + 1].lower_ == "you"


def _shares_a_subject(verb: Token) -> bool:
    """A verb coordinated with a verb that has a subject says more of that subject ("the kids are
    bored and want a game"): a statement, though its clause starts with the verb like a command."""
    if verb.dep_ != "conj" or verb.pos_ not in {"VERB", "AUX"}:
        return False
    doc = verb.doc
    # (the tagger sometimes hangs the subject on the auxiliary: "the grandkids *are* bored stiff and
    # want ...", or the verb on the adjective: "I'm *exhausted* and just want to lie down")
    heads = [verb.head, *(c for c in verb.head.children if c.dep_ in {"aux", "auxpass"} and c.i < verb.head.i),
             *([verb.head.head] if verb.head.dep_ in {"acomp", "attr"} else [])]
    subjects = [c for h in heads for c in h.children if c.dep_ in {"nsubj", "nsubjpass", "expl"}
                # not a "subject" the tagger found across a clause break: "head into the cellar, find ..."
                and not any(t.lower_ in rules.CLAUSE_BREAKS for t in doc[min(c.i, verb.head.i) + 1 : max(c.i, verb.head.i)])]
    if subjects and all(c.dep_ == "expl" for c in subjects):
        return False  # "in the pantry there's a tin opener, fetch it": no one to share
    if verb.tag_ == "VBP" and subjects and all(c.lower_ in {"she", "he", "it"} or c.tag_ in {"NN", "NNP"} for c in subjects) \
            and any(t.text in {",", ";"} for t in doc[verb.head.i + 1 : verb.i]):
        return False  # no agreement, an imperative: "she's got yoghurt in her hair, fetch the baby wipes"
    if verb.tag_ == "VB":  # a base form shares a subject other than "you" ("I bought a frame and want it up")
        # but not after a statement of where a thing is ("there is an apple, bring it to me"), nor
        # an imperative unless a modal makes it a statement ("I should ring Mum and wish her ..."),
        # nor a relative clause ("the charger I was using earlier, find it for me")
        before = verb.i - 1
        while before > 0 and doc[before].lower_ in {"please", "just", "kindly"}:
            before -= 1
        if before >= 0 and doc[before].lower_ == "so":
            return False  # a request the statement gives the reason for: "I can't manage the stairs, so please go up"
        modal = any(c.dep_ == "aux" and c.tag_ == "MD" for c in verb.head.children)
        if not modal and any(t.text in {",", ";"} for t in doc[verb.head.i + 1 : verb.i]):
            return False  # an imperative after a comma: "this cup is chipped, bring me another one"
        return (any(c.lower_ != "you" for c in subjects) and (verb.head.tag_ != "VB" or modal)
                and verb.head.dep_ != "relcl"
                and (verb.head.lemma_ != "be" or verb.lemma_.lower() in rules.WANT_VERBS))  # "I'm ill and fancy some soup"
    return bool(subjects)


def _intends(verb: Token, tokens: list[Token], i: int) -> bool:
    """'going to have a nap', 'gonna make a cuppa': what the speaker is about to do, not a
    request to go anywhere."""
    if verb.lower_ == "gonna":
        return i + 1 < len(tokens) and tokens[i + 1].pos_ in {"VERB", "AUX"}
    if verb.lower_ == "gon" and i + 2 < len(tokens) and tokens[i + 1].lower_ == "na":  # the tokenizer's "gonna"
        return tokens[i + 2].pos_ in {"VERB", "AUX"} and tokens[i + 2].lemma_.lower() != "need"  # (not "gonna need you to")
    return (verb.lower_ == "going" and i + 2 < len(tokens) and tokens[i + 1].lower_ == "to"
            and tokens[i + 2].pos_ in {"VERB", "AUX"} and tokens[i + 2].tag_ == "VB")


def _past_without_subject(verb: Token, tokens: list[Token], i: int) -> bool:
    """A clause opening on a past form of its verb ("got caught in the rain", "just finished
    changing the oil") is a statement with its subject left out: an imperative is never past.
    Only forms unlike their lemma count ("put", "cut" and "read" are imperatives too)."""
    if verb.tag_ not in {"VBD", "VBN"} or verb.pos_ not in {"VERB", "AUX"}:
        return False
    if verb.lower_ == verb.lemma_.lower():
        return False
    return all(t.pos_ == "ADV" for t in tokens[:i])


def _continues_a_statement_noun(tok: Token, span: Span) -> bool:
    """'I've got a long journey and *nothing* to read', 'an armful of toys and *laundry* to lug
    upstairs': a noun coordinated with one of a statement before it."""
    if tok.dep_ != "conj" or tok.pos_ not in {"NOUN", "PRON", "PROPN"} or tok.head.i >= span.start:
        return False
    root = tok.sent.root
    return any(c.dep_ in {"nsubj", "nsubjpass", "expl"} and c.i < span.start for c in root.children)


def _joins_a_compound(tok: Token) -> bool:
    """The hyphen of "walk-in pantry", "two-by-four" (kept: the name is all of it)."""
    return tok.tag_ == "HYPH" and not tok.whitespace_ and tok.i > 0 and not tok.doc[tok.i - 1].whitespace_


def _continues_a_want(verb: Token) -> bool:
    """A verb coordinated with the action someone wants ("I need to answer my emails and *update*
    a spreadsheet"): more of the want, not a command."""
    head = verb.head
    return (verb.dep_ == "conj" and head.dep_ == "xcomp" and head.head.pos_ in {"VERB", "AUX"}
            and any(c.dep_ == "nsubj" for c in head.head.children))


def _is_question(tokens: list[Token]) -> bool:
    lower = tokens[0].lower_
    if tokens[0].dep_ in {"nsubj", "nsubjpass", "dobj"} and tokens[0].head.dep_ == "relcl" and tokens[-1].text != "?":
        return False  # "my brother supports Arsenal, *which* causes endless arguments": a relative clause
    if lower in {"what", "how"} and len(tokens) > 1 and tokens[1].lower_ in {"a", "an", "lovely", "nice", "beautiful"} \
            and tokens[-1].text != "?":
        return False  # an exclamation: "what a lovely sunny morning"
    return lower in rejections.QUESTION_WORDS or (
        lower in rejections.QUESTION_AUXILIARIES
        and len(tokens) > 1
        and tokens[1].lower_ not in rejections.NEGATIONS
        and (tokens[1].pos_ in {"PRON", "DET", "PROPN", "NOUN"} or tokens[1].lower_ == "there")
    )


def _negation_length(tokens: list[Token]) -> int:
    """How many leading tokens say "don't" (0 when the clause is not negated)."""
    lower = tokens[0].lower_
    if lower in {"do", "please"} and len(tokens) > 1 and tokens[1].lower_ in rejections.NEGATIONS:
        return 2
    if lower in rejections.NEGATIONS or lower in {"dont", "never"}:
        return 1
    if lower in {"you", "we"} and len(tokens) > 2 and tokens[2].lower_ in rejections.NEGATIONS:
        if (lower == "we" and tokens[1].lower_ in {"ca", "can", "could"} and len(tokens) > 3
                and tokens[3].lemma_.lower() not in _ACTION_VERBS):
            return 0  # "we can't see a thing in here": what we cannot do, not what not to do
        return 3
    if lower == "no" and len(tokens) > 2 and tokens[1].lower_ == "need" and tokens[2].lower_ == "to":
        return 3  # "no need to go to the kitchen"
    return 0


class ClauseReader:
    """Reads one clause span: its kind, verb, verb class and phrases."""

    def __init__(self, verbs: VerbClassifier, phrases: PhraseReader, lexicon: Lexicon | None = None) -> None:
        self._verbs = verbs
        self._phrases = phrases
        self._lexicon = lexicon

    def _is_filler(self, tokens: list[Token]) -> bool:
        """A leading word to skip: a filler ("then", "please"), an interjection, or a word that is
        no English word before a statement ("lol my brother ...", "omg I'm starving")."""
        first = tokens[0]
        doc = first.doc
        after_that = first.lower_ == "after" and first.i + 1 < len(doc) and _demonstrative_that(doc, first.i + 1)
        if after_that or (first.lower_ == "that" and first.i > 0 and doc[first.i - 1].lower_ == "after"
                          and _demonstrative_that(doc, first.i)):
            return False  # "after that run I'm parched": a demonstrative, no "after that, ..."
        if first.lower_ in rules.CLAUSE_FILLERS or (first.lower_ == "that" and first.i > 0 and doc[first.i - 1].lower_ == "after"):
            return True  # "then", "please", the "that" of "after that"
        if len(tokens) < 2:
            return False
        if first.dep_ == "intj":  # but not a verb the tagger took for one ("hoover my room")
            return not self._verb_before_its_object(tokens)
        return (self._lexicon is not None and first.is_alpha and not first.is_stop
                and tokens[1].lower_ in _STATEMENT_OPENERS
                and not self._lexicon.knows(first.lower_) and not self._lexicon.knows(first.lemma_.lower())
                and not self._verbs.listed(first.lower_))  # ("spilt my drink": WordNet has only "spill")

    def _verb_before_its_object(self, tokens: list[Token]) -> bool:
        """Whether the first word, whatever its tag, is an English verb followed by its object
        ("hoover the stairs", "darn my son's jumper")."""
        return (self._lexicon is not None and len(tokens) > 1 and tokens[1].tag_ in {"DT", "PRP$"}
                and bool(self._lexicon.relatives(tokens[0].lower_, "v")))

    def phrases(self, tokens: list[Token], label_at: dict[int, Span], vocabulary: Vocabulary) -> list[Phrase]:
        return self._phrases.read(tokens, label_at, vocabulary)

    def read(self, span: Span, label_at: dict[int, Span], vocabulary: Vocabulary) -> Clause:
        tokens = [t for t in span if not t.is_punct or _joins_a_compound(t) or t.tag_ == "POS"]  # "the kids' toys"
        while tokens and self._is_filler(tokens):
            tokens = tokens[1:]
        # a politeness frame inside the command: "I'm hungry, could you bring me ..."
        if len(tokens) > 2 and tokens[0].lower_ in {"could", "can", "would", "will"} and tokens[1].lower_ == "you":
            tokens = tokens[2:]
            while len(tokens) > 1 and tokens[0].lower_ in {"please", "kindly", "just", "maybe"}:
                tokens = tokens[1:]
        if not tokens:
            return Clause(None, None, kind="empty", span=span)
        span = span.doc[tokens[0].i : tokens[-1].i + 1]
        if len(tokens) > 2 and tokens[0].lower_ == "how" and tokens[1].lower_ in {"many", "much"}:
            return Clause("count", VerbClass.OUT_OF_SCOPE, kind="command", span=span)  # counting, not a question
        continued = span.start > 0 and span.doc[span.start - 1].lower_ in {"and", "but", "so"}
        lacking = continued and len(tokens) > 1 and tokens[0].lower_ in {"has", "have", "had"} and tokens[1].lower_ in {
            "nothing", "no", "none"}
        if _is_question(tokens) and not lacking:
            # (not "my son ... and *has* nothing to fill it in with": the statement goes on)
            return Clause(None, None, kind="question", span=span)
        if (len(tokens) > 2 and tokens[0].lower_ in {"have", "has", "had", "'ve"} and tokens[1].lower_ in {"n't", "not"}
                and tokens[2].tag_ == "VBN"):
            return Clause(None, None, kind="statement", span=span)  # "... and haven't had my muesli": a state
        if tokens[0].lower_ == "no" and tokens[0].dep_ == "det" and _continues_a_statement_noun(tokens[0].head, span):
            return Clause(None, None, kind="statement", span=span)  # "I've got a dozen jars ... and no way to carry them"
        i = _negation_length(tokens)
        negated = i > 0
        while (i < len(tokens) and tokens[i].pos_ == "ADV" and tokens[i].lower_ not in rules.MOTION_PARTICLES
               and not (i == 0 and _leads_a_path(tokens, 0, label_at))):  # "mosey on over to": a verb
            i += 1
        if i >= len(tokens):
            return Clause(None, None, negated=negated, kind="command" if negated else "empty", span=span)
        verb_tok = tokens[i]
        verb = verb_tok.lemma_.lower() if verb_tok.pos_ in {"VERB", "AUX"} else verb_tok.lower_
        listed = self._verbs.listed(verb) or self._verbs.listed(verb_tok.lower_)
        said_as_verb = verb_tok.pos_ == "VERB" and verb_tok.tag_ in {"VB", "VBP"} and i == 0
        if (said_as_verb and listed is None and verb_tok.i in label_at and self._lexicon is not None
                and not self._lexicon.relatives(verb_tok.lower_, "v")):  # "go to the bathroom then *bedroom*"
            return Clause(None, None, self._phrases.read(tokens[i:], label_at, vocabulary), negated=negated,
                          kind="command", span=span)
        # "swing by the foyer": the tagger took "swing" for a noun; "Pop along to the study": a way of
        # going, though "pop" is also a drink (a label, but an English verb too)
        a_verb_too = verb_tok.i in label_at and self._lexicon is not None and bool(self._lexicon.relatives(verb_tok.lower_, "v"))
        if listed is None and not said_as_verb and not negated and _leads_a_path(tokens, i, label_at, label_ok=a_verb_too):
            said_as_verb = True
        if (i == 0 and verb_tok.lower_ == "be" and verb_tok.dep_ == "ROOT" and len(tokens) > 2
                and tokens[1].lower_ in rules.PLACE_PREPOSITIONS):
            said_as_verb = True  # "(I'd like you to) be in the dining room": be there
        if (listed is None and not said_as_verb and not negated and i == 0 and verb_tok.pos_ in {"NOUN", "PROPN", "INTJ"}
                and verb_tok.i not in label_at and self._verb_before_its_object(tokens)):
            said_as_verb, verb = True, verb_tok.lower_  # "hoover the stairs", "darn the socks": a verb, though tagged a name
        main_verb = verb_tok.head if verb_tok.dep_ in {"aux", "auxpass"} and verb_tok.head.i > verb_tok.i else verb_tok
        if not negated and (_shares_a_subject(main_verb) or _continues_a_want(verb_tok)
                                       or _continues_a_statement_noun(verb_tok, span)):
            return Clause(None, None, kind="statement", span=span)  # "I'm building a shed and need to ..."
        if not negated and verb == "let" and i + 2 < len(tokens) and tokens[i + 1].lower_ in {"'s", "us"}:
            # "let's go to the kitchen" asks errand to go; "let's put the kettle on" states a wish
            following = self._verbs.listed(tokens[i + 2].lemma_.lower())
            if following not in ACTION_CLASSES:
                return Clause(None, None, kind="statement", span=span)
            i, verb_tok = i + 2, tokens[i + 2]
            verb, listed = verb_tok.lemma_.lower(), following
        if (not negated and i == 0 and len(tokens) > 1 and verb_tok.lower_ in {"would", "'d", "should"}
                and tokens[1].lemma_.lower() in rules.WANT_VERBS):
            return Clause(None, None, kind="statement", span=span)  # "I'm poorly and would love some soup"
        coordinated_request = verb_tok.dep_ == "conj" and verb_tok.head.tag_ == "VBG" and verb_tok.head.dep_ == "ROOT"
        if (not negated and i == 0 and verb_tok.tag_ == "VBG" and verb_tok.lower_ != "going" and span.start > 0
                and not coordinated_request):  # but "(mind) going to the bathroom and *fetching* a towel"
            return Clause(None, None, kind="statement", span=span)  # "... before ordering curtains"
        if (not negated and i == 0 and span.start == 0 and verb_tok.tag_ == "VBG" and listed not in ACTION_CLASSES
                and not any(c.dep_ == "dobj" for c in verb_tok.children)):
            return Clause(None, None, kind="statement", span=span)  # "starving", "freezing in here", "dying of thirst"
        if not negated and _intends(verb_tok, tokens, i):
            return Clause(None, None, kind="statement", span=span)  # "going to have a nap"
        if (not negated and i == 0 and verb_tok.pos_ == "ADJ" and verb_tok.dep_ == "conj"
                and verb_tok.head.i < span.start and listed is None):
            return Clause(None, None, kind="statement", span=span)  # "... red-faced and desperate for a drink"
        if not negated and i == 0 and verb_tok.tag_ == "VBZ" and verb_tok.lower_ in {"looks", "seems", "sounds", "feels"}:
            return Clause(None, None, kind="statement", span=span)  # "looks like we're in for more snow": it looks
        if not negated and _past_without_subject(verb_tok, tokens, i):
            return Clause(None, None, kind="statement", span=span)  # "just got out of the shower"
        if listed is None and not said_as_verb:
            if not negated and (is_statement(tokens) if i == 0 else tokens[i].lower_ in _STATEMENT_OPENERS):
                return Clause(None, None, kind="statement", span=span)  # "honestly I could eat a horse"
            if verb_tok.pos_ != "VERB":
                # no verb: a phrase continuing the previous clause ("... and then the office")
                phrases = self._phrases.read(tokens[i:], label_at, vocabulary)
                return Clause(None, None, phrases, negated=negated, kind="command", span=span)
        if verb in _ASKING_VERBS and any(t.lower_ == "how" and t.i + 1 < span.end and span.doc[t.i + 1].lower_ in {"many", "much"}
                                         for t in tokens[i + 1 :]):
            return Clause("count", VerbClass.OUT_OF_SCOPE, kind="command", span=span)  # "tell me how many biscuits ..."
        if verb in _ASKING_VERBS and any(t.lower_ in rejections.QUESTION_WORDS for t in tokens[i + 1 :]):
            return Clause(None, None, kind="question", span=span)  # "tell me where the kitchen is"
        if negated:  # rejected whatever the verb is; no need to ground it
            return Clause(verb, listed, self._phrases.read(tokens[i + 1 :], label_at, vocabulary),
                          negated=True, span=span)
        verb_class = listed if listed is not None else self._verbs.classify(verb)
        rest = [t for t in tokens[i + 1 :] if t.lower_ not in rules.REFLEXIVES]  # "get yourself to ..."
        if verb_class is VerbClass.TAKE and len(rest) > 1 and rest[0].lower_ == "hold" and rest[1].lower_ == "of":
            rest = rest[2:]  # "get hold of the wrench"
        # "go get the soap": the motion verb gives way to the action verb that follows it, also
        # one said alone that the tagger took for a noun ("go fetch": fetch what?)
        if verb_class is VerbClass.NAVIGATE and rest and (rest[0].pos_ == "VERB" or len(rest) == 1):
            following = self._verbs.listed(rest[0].lemma_.lower())
            if following in THING_CLASSES:
                # "go get the soap" is a fetch: going to take something means bringing it back
                if following is VerbClass.TAKE:
                    following = VerbClass.BRING
                verb, verb_class, rest = rest[0].lemma_.lower(), following, rest[1:]
        if verb == "get" and rest and (rest[0].lower_ in {"to", "into", "back", "over"} or _particles_then_a_path(rest)):
            verb_class = VerbClass.NAVIGATE  # "get (yourself) down to the cellar", "get on up to the attic"
        if (len(rest) > 1 and (listed is None or rest[0].lower_ == "on") and rest[0].lower_ in rules.MOTION_PARTICLES
                and rest[1].lower_ in rules.PATH_PREPOSITIONS):
            verb_class = VerbClass.NAVIGATE  # "shoot over to the rec room", "carry on to the landing"
        verb_class = next((PHRASAL_VERBS[verb, t.lower_] for t in rest  # "hang out the washing"
                           if t.dep_ in {"prt", "advmod"} and (verb, t.lower_) in PHRASAL_VERBS), verb_class)
        if verb_class is not VerbClass.NAVIGATE:
            # "pick up the spoon", "bring over the tablet", "pick the pen up"
            rest = [t for t in rest if not (t.lower_ in rules.VERB_PARTICLES and (t.dep_ == "prt" or t is rest[0]
                                            or t is rest[-1]) and not after_a_hyphen(t))]  # "washing-up liquid"
        phrases = self._phrases.read(rest, label_at, vocabulary)
        if (verb_class is None or (verb_class is VerbClass.CANNOT and verb in rules.POSTURE_VERBS)) \
                and _goes_to_a_place(phrases, posture=verb in rules.POSTURE_VERBS):
            verb_class = VerbClass.NAVIGATE  # "pop into the den", "go and stand by the cooker"
        floor = next((t for t in rest if t.lower_ in _FLOORS), None)
        if verb_class is VerbClass.NAVIGATE and floor is not None and all(p.role != "thing" for p in phrases):
            # "go downstairs for me", "go upstairs, then the gallery": a floor is where a verb of
            # going goes when nothing else is named ("go upstairs to the landing" goes to the
            # landing; "nip upstairs and grab my charger", below, is a way of fetching)
            phrases = [Phrase(floor.lower_, None, floor.i, floor.i + 1, place_like=True, head_pos="ADV"), *phrases]
        if verb_class is None and rest and all(t.lower_ in _DIRECTIONS for t in rest):
            verb_class = VerbClass.NAVIGATE  # "nip upstairs (and grab my charger)": a way of going
        return Clause(verb, verb_class, phrases, negated=negated, kind="command", span=span)


_DIRECTIONS = frozenset("upstairs downstairs outside inside indoors outdoors".split())
_FLOORS = frozenset({"upstairs", "downstairs"})


def _leads_a_path(tokens: list[Token], i: int, label_at: dict[int, Span], *, label_ok: bool = False) -> bool:
    """Whether the clause's first word, not a label (unless ``label_ok``), is followed (after motion
    particles) by a path preposition: then it is a verb whatever its tag ("swing by the foyer",
    "nip over to the den")."""
    if i != 0 or (tokens[i].i in label_at and not label_ok) or not tokens[i].is_alpha:
        return False
    j = _past_particles(tokens, i + 1)
    return (j < len(tokens) and j > i and tokens[j].lower_ in rules.PATH_PREPOSITIONS and j + 1 < len(tokens)
            and not (tokens[j].tag_ == "TO" and tokens[j + 1].pos_ in {"VERB", "AUX"}))  # "nothing to read"


def _goes_to_a_place(phrases: list[Phrase], *, posture: bool) -> bool:
    """The phrases say where to go and nothing else to act on: a place first, introduced by a path
    preposition (or, after a verb of being somewhere, any place preposition: "wait at the door")."""
    if not phrases:
        return False
    first = phrases[0]
    allowed = rules.PATH_PREPOSITIONS | (rules.PLACE_PREPOSITIONS if posture else frozenset())
    if first.role != "thing" or first.prep not in allowed:
        return False
    if first.kind is not None and first.kind not in {"room", "furniture"}:
        return False
    return not any(p.prep is None and p.role == "thing" for p in phrases)


def _particles_then_a_path(rest: list[Token]) -> bool:
    """'down to the cellar', 'on up to the attic': one or two particles of motion, then a path."""
    j = _past_particles(rest, 0)
    return j in (1, 2) and j < len(rest) and rest[j].lower_ in rules.PATH_PREPOSITIONS


def _past_particles(tokens: list[Token], j: int) -> int:
    """The index of the first token from ``j`` on that is no particle of motion ("over", "on")."""
    while j < len(tokens) and tokens[j].lower_ in rules.MOTION_PARTICLES:
        j += 1
    return j

"""How the clauses of one command fill each other in: what "it" is, where to look, a heading, a tour.

    commands = with_antecedent(reader, commands, clauses, label_at, vocabulary)  # "my phone's on the desk, bring it"
    commands = with_place_after(reader, commands, clauses, label_at, vocabulary)  # "bring the torch, it's in the hall"
    commands = with_heading_place(go_and_get(commands), clauses)                   # "kitchen - grab the kettle"
    bare_phrase(clause), bare_places(clauses)                                      # "the kitchen, please"
"""

from __future__ import annotations

import dataclasses

import knowledge.spacy_support  # noqa: F401  (before spaCy: it keeps torch out)
from spacy.tokens import Span, Token

from knowledge import parse_rules as rules
from knowledge.parse_clauses import Clause, ClauseReader
from knowledge.parse_phrases import Phrase
from knowledge.parse_vocabulary import PLACE_KINDS, THING_KINDS, Vocabulary
from knowledge.verb_classes import THING_CLASSES, VerbClass


def with_antecedent(reader: ClauseReader, commands: list[Clause], clauses: list[Clause], label_at: dict[int, Span],
                     vocabulary: Vocabulary) -> list[Clause]:
    """'my mobile's on the nightstand, bring it here': "it" in the first command that takes a
    thing names the thing a clause before it spoke of, and where that thing is becomes the place
    to look ("go to the couch, the remote should be there, and hand it to me")."""
    at = next((k for k, c in enumerate(commands) if c.verb_class in THING_CLASSES), 0)
    first = commands[at]
    if first.span is None:
        return commands
    anaphor = next((p for p in first.phrases if p.role == "anaphor" and p.prep in {None, "for"}), None)
    if anaphor is None and first.verb_class in THING_CLASSES and not any(
            p.role in {"thing", "indefinite", "person"} and p.prep is None for p in first.phrases):
        # "me need the ladder, you bring": the thing left unsaid is "it"
        anaphor = Phrase("it", None, first.span.end, first.span.end, role="anaphor")
        first = dataclasses.replace(first, phrases=[*first.phrases, anaphor])
    if anaphor is None:
        return commands
    before = [c for c in clauses if c.span is not None and c.span.end <= first.span.start]
    thing = place = None
    for clause in before:
        tokens = [t for t in clause.span if not t.is_punct]
        for phrase in reader.phrases(tokens, label_at, vocabulary):
            if phrase.role != "thing":
                continue
            if phrase.prep in rules.PLACE_PREPOSITIONS and (phrase.kind in PLACE_KINDS or phrase.unknown_noun):
                place = place or phrase  # "the commode is in the box room, bring it to me"
            elif (thing is None and phrase.prep in {None, "where"} and (phrase.kind in THING_KINDS or phrase.unknown_noun)
                    and not _does_to_another(clause.span.doc[phrase.end - 1], clause.span)):
                thing = phrase  # "where's my commode? find it"
    if thing is None:
        return commands
    phrases = [dataclasses.replace(thing, prep=anaphor.prep) if p is anaphor else p for p in first.phrases]
    if place is not None and not any(p.kind in PLACE_KINDS for p in phrases if p.prep in rules.PLACE_PREPOSITIONS):
        phrases.append(dataclasses.replace(place, prep="on" if place.prep not in {"in", "inside"} else "in"))
    verb_class = first.verb_class
    if verb_class is VerbClass.TAKE and any(speaker_wants(c) for c in before):
        verb_class = VerbClass.BRING  # "I need my glasses, can you get them": for the speaker
    return [*commands[:at], dataclasses.replace(first, phrases=phrases, verb_class=verb_class), *commands[at + 1:]]


def _does_to_another(head: Token, clause: Span) -> bool:
    """Whether a noun is the subject of a verb done to an object: "my grandson left his cap in the
    bathroom, fetch it" - "it" is the cap, not the one who left it."""
    verb = head.head
    return (head.dep_ == "nsubj" and clause.start <= verb.i < clause.end and verb.pos_ == "VERB" and verb.lemma_.lower() != "be"
            and any(c.dep_ == "dobj" for c in verb.children))


def with_place_after(reader: ClauseReader, commands: list[Clause], clauses: list[Clause], label_at: dict[int, Span],
                      vocabulary: Vocabulary) -> list[Clause]:
    """'bring me the torch, it's in the hall': a statement after the command saying where "it"
    is gives the place to look, when the command names none (the last command before the
    statement: "find my wallet, it should be in the hallway, and bring it to me")."""
    for clause in clauses:
        if clause.kind != "statement" or clause.span is None:
            continue
        at = next((k for k in range(len(commands) - 1, -1, -1) if commands[k].span is not None
                   and commands[k].span.end <= clause.span.start), None)
        if at is None:
            continue
        last = commands[at]
        if last.verb_class not in THING_CLASSES or any(
                p.prep in rules.PLACE_PREPOSITIONS and p.role == "thing" for p in last.phrases):
            continue
        tokens = [t for t in clause.span if not t.is_punct]
        while len(tokens) > 2 and (tokens[0].lower_ in {"probably", "maybe", "perhaps"} or (
                tokens[0].lower_ == "i" and tokens[1].lower_ in {"think", "guess", "believe", "reckon"})):
            tokens = tokens[1:] if tokens[0].lower_ != "i" else tokens[2:]  # "I think it's in the den"
        if not tokens or tokens[0].lower_ not in {"it", "it's", "its", "they", "they're", "that's", "that"}:
            continue
        for phrase in reader.phrases(tokens, label_at, vocabulary):
            if (phrase.role == "thing" and phrase.prep in rules.PLACE_PREPOSITIONS
                    and (phrase.kind in PLACE_KINDS or phrase.unknown_noun)):
                where = dataclasses.replace(phrase, prep="on" if phrase.prep not in {"in", "inside"} else "in")
                return [*commands[:at], dataclasses.replace(last, phrases=[*last.phrases, where]), *commands[at + 1:]]
    return commands


def speaker_wants(clause: Clause) -> bool:
    """'I need my glasses', 'we want the ball': a statement of the speaker wanting something."""
    if clause.kind != "statement" or clause.span is None:
        return False
    return any(rules.wants(t) and any(c.dep_ == "nsubj" and c.lower_ in {"i", "we"}
                                                           for c in t.children) for t in clause.span)


def _one_bare_phrase(clause: Clause) -> bool:
    """A command clause of one phrase and no verb: "the kitchen", "a glass of water, please"."""
    return clause.kind == "command" and clause.verb is None and not clause.negated and len(clause.phrases) == 1


def bare_phrase(clause: Clause) -> Clause | None:
    known = [p for p in clause.phrases if p.role == "thing" and (p.kind is not None or p.place_like)]
    if not _one_bare_phrase(clause) or len(known) != 1:
        return None  # (a room by WordNet counts: "the scullery, please")
    verb_class = VerbClass.NAVIGATE if known[0].kind in PLACE_KINDS or known[0].place_like else VerbClass.BRING
    return Clause("bring" if verb_class is VerbClass.BRING else "go", verb_class, known, span=clause.span)


def with_heading_place(commands: list[Clause], clauses: list[Clause]) -> list[Clause]:
    """'kitchen - grab the kettle', 'the garage: fetch the drill': a bare place said first is where
    the first command's object is, when it names none."""
    first = clauses[0]
    if not _one_bare_phrase(first) or first is commands[0]:
        return commands
    heading = first.phrases[0]
    command = commands[0]
    if (heading.role == "thing" and command.verb_class is VerbClass.NAVIGATE and (heading.kind in PLACE_KINDS or heading.unknown_noun)
            and not any(p.role == "thing" for p in command.phrases)):
        there = dataclasses.replace(heading, prep="to")  # "the kitchen island, go there please"
        return [dataclasses.replace(command, phrases=[there]), *commands[1:]]
    said_as_place = heading.unknown_noun and heading.prep in rules.PLACE_PREPOSITIONS  # "in the scullery, find the mug"
    if heading.role != "thing" or not (heading.kind in PLACE_KINDS or said_as_place):
        return commands
    if command.verb_class not in THING_CLASSES or any(
            p.prep in rules.PLACE_PREPOSITIONS for p in command.phrases):
        return commands
    where = dataclasses.replace(heading, prep="in")
    return [dataclasses.replace(command, phrases=[*command.phrases, where]), *commands[1:]]


def go_and_get(commands: list[Clause]) -> list[Clause]:
    """'go and get the mug' is a fetch, as "go get the mug" is: going to take a thing means
    bringing it back."""
    out = list(commands)
    for k in range(len(out) - 1):
        go, then = out[k], out[k + 1]
        if (go.verb_class is VerbClass.NAVIGATE and not any(p.role == "thing" for p in go.phrases)
                and then.verb_class is VerbClass.TAKE):
            out[k + 1] = dataclasses.replace(then, verb_class=VerbClass.BRING)
    return out


def bare_places(clauses: list[Clause]) -> list[Clause]:
    """'first the kitchen, then the scullery': a list of bare phrases, one a place errand knows, is
    a tour of them all, in order (a phrase errand has no label for is taken as a place too)."""
    tour = []
    for clause in clauses:
        if not _one_bare_phrase(clause):
            return []
        phrase = clause.phrases[0]
        if phrase.role != "thing" or (phrase.kind is not None and phrase.kind not in PLACE_KINDS):
            return []
        if phrase.kind is None and not phrase.unknown_noun:
            return []
        tour.append(Clause("go", VerbClass.NAVIGATE, [phrase], span=clause.span))
    return tour

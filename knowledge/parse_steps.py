"""Task steps of the command clauses: the level 1-3 ``ParsedRequest``.

    request = StepBuilder(grounder).request(text, clauses)

Steps are synthesised per object along search -> approach -> grasp_ready -> return; a place to
look in comes first as a navigate step. "it" and "them" refer back to the previous object, so
"find the cola then bring it to me" continues the same chain. ``location`` is the first place
named as a place to go or to look ("bring the mug to the bedroom" has location null: the bedroom
is the destination, the return step's target); ``object`` is the first object named.
"""

from __future__ import annotations

import dataclasses

from executive.requests import ParsedRequest, TaskStep
from knowledge import parse_rules as rules
from knowledge import rejections
from knowledge.parse_clauses import Clause
from knowledge.parse_grounding import OBJECT_GROUNDING, PLACE_GROUNDING, Grounder
from knowledge.parse_phrases import Phrase
from knowledge.parse_vocabulary import PLACE_KINDS, THING_KINDS
from knowledge.verb_classes import VerbClass

_CHAIN = ("search", "approach", "grasp_ready", "return")
_GOAL_STAGE = {VerbClass.FIND: 2, VerbClass.TAKE: 3, VerbClass.BRING: 4}
_NAVIGATION_PREPOSITIONS = frozenset({None, "to", "into", "towards", "toward", "in", "at", "inside", "onto", "on",
                                      "near", "by", "beside", "behind", "under", "outside", "for", "past",
                                      "down", "up", "through", "across"})  # "go down the cellar"
# The way there, not the place to be, when a place "to" follows: "go up the stairs to the bedroom".
_ON_THE_WAY = frozenset({"down", "up", "through", "across", "along", "past", "via"})


def as_object(phrase: Phrase) -> Phrase:
    """A world place that is also an object label, read as the object ("bring me the plant")."""
    if phrase.object_reading is None:
        return phrase
    kind, cls = phrase.object_reading
    return dataclasses.replace(phrase, kind=kind, ontology_class=cls, object_reading=None)


class StepBuilder:
    """Turns command clauses into the request's steps, location, object and candidates."""

    def __init__(self, grounder: Grounder) -> None:
        self._grounder = grounder

    def request(self, text: str, commands: list[Clause]) -> ParsedRequest:
        steps: list[TaskStep] = []
        location: str | None = None
        first_object: str | None = None
        previous: Phrase | None = None
        stage: dict[str, int] = {}
        grounded: list[tuple[Phrase, tuple[str, ...]]] = []
        pending_navigation: str | None = None
        for n, clause in enumerate(commands):
            verb_class = clause.verb_class
            phrases = clause.phrases
            if verb_class is VerbClass.NAVIGATE:
                things = [p for p in phrases if p.prep is None and p.role == "thing" and p.kind in THING_KINDS]
                if clause.verb in {"return", "move"} and things:
                    verb_class = VerbClass.BRING
                else:
                    targets = [p for p in phrases if p.role == "thing" and p.prep in _NAVIGATION_PREPOSITIONS]
                    if not targets:
                        if n + 1 < len(commands) or (clause.verb in rules.POSTURE_VERBS and steps):
                            continue  # "go into the nursery and stay there"
                        raise rejections.missing_target(clause.verb or "go", VerbClass.NAVIGATE)
                    target = targets[0]
                    if target.prep in _ON_THE_WAY:
                        target = next((p for p in targets if p.prep in rules.DESTINATION_PREPOSITIONS), target)
                    if steps and steps[-1] == TaskStep("navigate", target.text):
                        continue  # said twice: "go to the shed! the SHED!"
                    steps.append(TaskStep("navigate", target.text))
                    location = location or target.text
                    grounded.append((target, PLACE_GROUNDING))
                    pending_navigation = target.text
                    continue
            if verb_class is None:
                raise rejections.nonsense(text.strip())
            obj, source, destination = self._roles(clause, verb_class)
            if source is not None:  # where to look, gone to first
                if pending_navigation != source.text:
                    steps.append(TaskStep("navigate", source.text))
                    pending_navigation = source.text
                location = location or source.text
                grounded.append((source, PLACE_GROUNDING))
            if obj is None and source is not None and verb_class is VerbClass.FIND:
                continue  # "go and check the loft": going there to look is all
            if obj is None and previous is not None and destination is not None and verb_class in {
                    VerbClass.BRING, VerbClass.TAKE}:
                obj = previous  # "take the hammer from the garage, bring to the kitchen": the same thing
            if obj is None:
                raise rejections.missing_target(clause.verb or "bring", verb_class)
            if obj.role == "anaphor":
                if previous is None:
                    raise rejections.missing_target(clause.verb or "bring", verb_class,
                                                    needs=f"say what {obj.text!r} is")
                obj = previous
            if destination is not None and verb_class is VerbClass.TAKE:
                verb_class = VerbClass.BRING
            if _dative(clause) and verb_class is VerbClass.TAKE:
                verb_class = VerbClass.BRING
            first_object = first_object or obj.text
            if obj is not previous:
                grounded.append((obj, OBJECT_GROUNDING))
            goal = _GOAL_STAGE[verb_class]
            if goal == 4 and stage.get(obj.text, 0) == 4 and destination is not None and destination.role != "user":
                # "fetch the toothbrush and bring it to the bathroom": the later clause names the destination
                steps = [TaskStep("return", destination.text) if s.action == "return" and s.target == "user"
                         else s for s in steps]
            for action in _CHAIN[stage.get(obj.text, 0) : goal]:
                target = obj.text
                if action == "return":
                    target = "user" if destination is None or destination.role == "user" else destination.text
                steps.append(TaskStep(action, target))
            stage[obj.text] = max(stage.get(obj.text, 0), goal)
            previous = obj
        if not steps:
            raise rejections.missing_target(commands[0].verb or "go", commands[0].verb_class,
                                            needs="name a place or an object")
        level = (2 if location else 3) if first_object else 1
        return ParsedRequest(
            command=text, level=level, steps=tuple(steps), location=location, object=first_object,
            need=None, candidates=tuple(self._grounder.candidates(grounded)),
        )

    @staticmethod
    def _roles(clause: Clause, verb_class: VerbClass) -> tuple[Phrase | None, Phrase | None, Phrase | None]:
        obj = source = destination = None
        place_first: Phrase | None = None  # "look in the wardrobe for my towel": the place said first
        for at, p in enumerate(clause.phrases):
            if p.role == "user":
                if p.prep in rules.DESTINATION_PREPOSITIONS or p.text == "here" or p.prep is None:
                    if p.prep is not None or p.text == "here":
                        destination = destination or p
                continue
            if p.role == "person":
                continue
            if p.prep == "where" and p.role == "thing":
                obj = obj or p  # "find where I put my glasses"
                continue
            if p.prep in {None, "for"} and obj is None and p.object_reading is not None:
                p = as_object(p)  # the direct object of find/take/bring is a thing, not the place
            is_place = p.kind in PLACE_KINDS or p.place_like
            if p.prep is None or p.prep == "for":
                looked_in = is_place or (p.kind is None and any(q.prep == "for" and q.role != "user"
                                                                for q in clause.phrases[at + 1:]))
                if p.prep is None and looked_in and verb_class is VerbClass.FIND and source is None:
                    source = p  # "search the kitchen for a spoon", "check the cellar for the tool case"
                elif obj is None:
                    obj = p
                continue
            if p.prep in rules.DESTINATION_PREPOSITIONS:
                if obj is None and not is_place:
                    obj = p
                elif verb_class in {VerbClass.BRING, VerbClass.TAKE}:
                    destination = destination or p
                continue
            if p.prep in rules.PLACE_PREPOSITIONS or p.prep == "of":
                if p.prep == "of":
                    continue
                # a thing named after it is the object: "look in the attic for the suitcase",
                # "bring me from the cellar the bottle of water" (the attic and cellar unknown words)
                named_later = any(q.role == "thing" and q.prep in {None, "for"} for q in clause.phrases[at + 1:])
                if p.role == "anaphor" and obj is not None:
                    continue  # what the thing has on it, no place: "the usb stick with the demo *on it*"
                if source is None and obj is not None:
                    source = p
                elif obj is None and not is_place and not named_later:
                    obj = p
                elif obj is None and place_first is None:
                    place_first = p
                continue
        if source is None and place_first is not None and (obj is not None or verb_class is VerbClass.FIND):
            source = place_first  # (with no object, "look in the cellar" goes and looks there)
        return obj, source, destination


def _dative(clause: Clause) -> bool:
    return any(p.role == "user" and (p.prep is None or p.prep == "for") for p in clause.phrases)

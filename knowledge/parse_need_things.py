"""What a named thing says about a need the clause was read as.

The situation sentences place a clause by its whole meaning, and a clause that names soup, a
novel or a plank leans, too, on everything else it says: "I've got a cold and fancy something hot
and brothy" is nearest keeping warm, "I'm curled up on the sofa with a good novel" sleeping, "this
plank is too long for my shelf, need to cut it down" cutting. The thing named settles it: soup is
eaten with a spoon, a novel is read, wood is cut with a saw, a collage is glued, bad breath is
brushed away. Over the corpus each of these words goes with the need it names here in every need
command but a few the rule does not move (a breath seen in the cold is warmth). Each rule moves only the needs listed
with it, so "I want to cook a soup" stays cooking and "I need to write the next chapter" writing.
"""

from __future__ import annotations

import re
from typing import NamedTuple

from knowledge.parse_rules import SHOWS


class _ThingRule(NamedTuple):
    things: re.Pattern[str]
    moves: frozenset[str]  # the needs that the thing overrides
    to: str
    unless: re.Pattern[str] | None = None  # words that keep the need as read


_RULES = (
    # nothing eaten since the morning is hunger now, not breakfast: "I ain't ate nothin' since this mornin'"
    _ThingRule(re.compile(r"\bsince (?:[\w']+ ){0,3}?(?:morning|mornin'?|breakfast|dawn)\b", re.IGNORECASE),
               frozenset({"eating_breakfast"}), "hunger"),
    _ThingRule(re.compile(r"\b(?:soups?|broth|brothy|minestrone|chowder|bisque|consomm[eé]|gazpacho|chicken noodle"
                          r"|ramen|pho)\b", re.IGNORECASE),
               frozenset({"hunger", "thirst", "making_tea", "brushing_teeth", "keeping_warm"}), "eating_soup"),
    _ThingRule(re.compile(r"\b(?:novels?|thrillers?|page-turners?|paperbacks?|whodunn?its?|chapters?"
                          r"|detective stor(?:y|ies))\b", re.IGNORECASE),
               frozenset({"sleeping", "waking_up", "writing", "thirst", "carrying", "keeping_warm"}), "reading",
               unless=re.compile(r"\b(?:writ(?:e|es|ing|ten)|wrote|jot|note|draft|scribble|sign|type|edit)\b",
                                 re.IGNORECASE)),
    # print too small to read is for reading glasses, not a lamp or the stapler of a contract
    _ThingRule(re.compile(r"\b(?:(?:small|tiny|fine) print|print (?:on [\w ]+ )?(?:is |'s )?(?:so |too )?(?:small|tiny))\b",
                          re.IGNORECASE),
               frozenset({"light", "stapling", "writing"}), "reading"),
    # hands black with oil are washed, whatever made them so ("repairing the bicycle")
    _ThingRule(re.compile(r"\bhands (?:are|'re) (?:all |so |really |completely |absolutely )?(?:black|filthy|dirty|greasy|grimy"
                          r"|grubby|covered|sticky|oily|mucky|manky)\b", re.IGNORECASE),
               frozenset({"fixing", "hunger", "cooking", "drawing", "sticking"}), "washing_hands"),
    _ThingRule(re.compile(r"(?<!since )(?<!after )(?<!until )(?<!till )\b(?:breakfast|brekkie|cornflakes|cereal|porridge"
                          r"|muesli|granola|first meal of the day)\b", re.IGNORECASE),
               frozenset({"hunger", "eating_soup", "waking_up", "cooking"}), "eating_breakfast"),
    # a collage is stuck, a torn page taped: "the cut-out flowers won't stay put", "... ripped down the middle"
    _ThingRule(re.compile(r"\b(?:collages?|paste[ds]?|pasting|glue[ds]?|ripped|torn|tore)\b", re.IGNORECASE),
               frozenset({"writing", "reading", "calling", "fixing", "drawing"}), "sticking"),
    _ThingRule(re.compile(r"\bbreath\b", re.IGNORECASE),
               frozenset({"serving", "cooking", "hunger", "washing_hands"}), "brushing_teeth"),
    # a parcel taped or tied up too tight to open is cut open, not taped: "... so tight I can't get into it"
    _ThingRule(re.compile(r"\b(?:taped|sealed|wrapped|tied|glued)(?: up| shut)?\b.{0,40}\b(?:can'?t|cannot|won't|unable to)\b"
                          r".{0,20}\b(?:open|into)\b", re.IGNORECASE),
               frozenset({"sticking"}), "cutting"),
    # something to carry the drinks *on* is a tray (carried *in* is a bag or a basket)
    _ThingRule(re.compile(r"\bsomethin[g']? to carry\b[^,.!?]{1,40}\bon\s*[.!?]*$", re.IGNORECASE),
               frozenset({"carrying"}), "serving"),
    # "I've only got two hands", "can't manage it all in my arms": too much to carry
    _ThingRule(re.compile(r"\b(?:in my arms|only (?:got|have) two hands|for two hands)\b", re.IGNORECASE),
               frozenset({"washing_hands"}), "carrying"),
    # a programme about to start, whatever else the want says ("... and I don't want to miss the first over")
    _ThingRule(re.compile(r"\b(?:" + "|".join(sorted(SHOWS)) + r")\b.{0,40}\b(?:start|starts"
                          r"|starting|kicks? off|about to|comes? on|is on|'s on)\b", re.IGNORECASE),
               frozenset({"reading", "playing"}), "watching_tv"),
    _ThingRule(re.compile(r"\b(?:planks?|timber|lumber|beams?|logs?|branch(?:es)?|boughs?|2x4s?|battens?|dowels?"
                          r"|floorboards?|joists?|rafters?|stakes?|fence posts?|plywood|mdf|wood|wooden"
                          r"|(?<!chopping )(?<!cutting )(?<!notice )(?<!bread )(?<!ironing )(?<!dart )boards?(?! games?))\b",
                          re.IGNORECASE),
               frozenset({"cutting"}), "sawing",
               # string and paper are cut with scissors whatever they tie or wrap: "cut this twine for the stakes"
               unless=re.compile(r"\b(?:string|twine|rope|cord|thread|ribbon|tape|paper|card|wire|tags?|labels?|zip ties?"
                                 r"|cable ties?)\b", re.IGNORECASE)),
)


def named_thing_need(text: str, need: str, *, tidied: str | None = None) -> str:
    """``need`` as the things ``text`` names settle it: "..., fancy a bowl of chicken noodle" is
    eating soup whether the clause read as hunger or warmth. Read as said and as the parser
    tidied it (``tidied``, in standard spelling: "di print pon dis letter too small" names small
    print too)."""
    forms = dict.fromkeys((text, tidied if tidied is not None else text))
    for rule in _RULES:
        if need in rule.moves and any(rule.things.search(form) and not (rule.unless and rule.unless.search(form))
                                      for form in forms):
            return rule.to
    return need

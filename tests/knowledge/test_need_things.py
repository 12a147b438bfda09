"""A named thing settles the need a clause was read as (knowledge/parse_need_things.py), and a
programme said to be starting is watching TV (parse_need_grammar.a_show_starting)."""

from __future__ import annotations

import pytest

from executive.errors import CommandError
from knowledge.household_knowledge import HouseholdKnowledge
from knowledge.parse_need_things import named_thing_need
from knowledge.parser import CommandParser


@pytest.mark.parametrize(
    ("text", "read_as", "need"),
    [
        ("I've got a cold and just fancy something hot and brothy for lunch", "keeping_warm", "eating_soup"),
        ("I want to cook a big pot of soup", "cooking", "cooking"),  # cooking is not moved
        ("my brother is starving", "hunger", "hunger"),  # "broth" only as a word
        ("I'm curled up on the sofa and fancy getting lost in a good novel", "sleeping", "reading"),
        ("I need to write the next chapter of my novel", "writing", "writing"),  # written, not read
        ("this plank is too long for my shelf, need to cut it down", "cutting", "sawing"),
        ("the chopping board is covered in string I need to cut", "cutting", "cutting"),
        ("I want to cut out the pieces of the board game", "cutting", "cutting"),
        ("the kids are at the table waiting for their cornflakes", "eating_soup", "eating_breakfast"),
        ("they haven't eaten a thing since breakfast", "hunger", "hunger"),  # a time, not the meal
        ("my son's school collage needs all these cut-outs pasted onto the card", "reading", "sticking"),
        ("my daughter's making a collage and needs shapes cut out", "cutting", "cutting"),
        ("my breath reeks of garlic and the guests are arriving", "serving", "brushing_teeth"),
        ("it's so cold I can see my breath", "keeping_warm", "keeping_warm"),
        ("I'm doing the big shop and I've only got two hands", "washing_hands", "carrying"),
        ("The cricket's about to start and I don't want to miss the first over", "reading", "watching_tv"),
        ("The print on this contract is so small, I cannot read it.", "stapling", "reading"),
        ("I was repairing the bicycle, my hands are black from the chain oil.", "fixing", "washing_hands"),
        ("all this shopping to lug up the hill, it's too much for two hands", "washing_hands", "carrying"),
        ("I ain't ate nothin' since this mornin', I'm famished.", "eating_breakfast", "hunger"),  # hungry now
        ("I haven't eaten since six this morning", "eating_breakfast", "hunger"),
        ("it's seven and I want my breakfast before the school bus", "eating_breakfast", "eating_breakfast"),
        ("I've been up since four this morning and can't keep my eyes open", "sleeping", "sleeping"),
        ("I need to cut this twine for the tomato stakes", "cutting", "cutting"),  # string, whatever it ties
        ("I need something to carry the glasses round on.", "carrying", "serving"),  # a tray
        ("I need something to carry the glasses in", "carrying", "carrying"),  # a basket
        ("this parcel is taped up so tight I can't get into it", "sticking", "cutting"),  # cut open
        ("the moving box must be taped shut before the van comes", "sticking", "sticking"),
    ],
)
def test_a_named_thing_moves_only_the_needs_it_settles(text: str, read_as: str, need: str) -> None:
    assert named_thing_need(text, read_as) == need


def test_a_thing_named_in_dialect_is_read_as_the_parser_tidied_it() -> None:
    said = "Di print pon dis letter too small fi mi old eyes fi read."
    assert named_thing_need(said, "light") == "light"  # as said: no "print ... too small"
    assert named_thing_need(said, "light", tidied="the print on this letter too small for my old eyes to read") == "reading"


@pytest.fixture(scope="module")
def parser() -> CommandParser:
    return CommandParser(HouseholdKnowledge.load())


@pytest.mark.parametrize("command", ["The snooker's about to start.", "the arsenal game starts in 5 mins",
                                     "the big match is on the box in five minutes"])
def test_a_programme_starting_is_watching_tv(parser: CommandParser, command: str) -> None:
    assert parser.parse(command).need == "watching_tv"


def test_small_print_said_in_patois_is_reading(parser: CommandParser) -> None:
    assert parser.parse("Di print pon dis letter too small fi mi old eyes fi read.").need == "reading"


def test_a_programme_that_has_started_is_no_need(parser: CommandParser) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse("the game started an hour ago")
    assert caught.value.code == "NONSENSE"

"""Needs stated as situations: the shipped prototypes and the statement reading of the parser."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from executive.errors import CommandError
from knowledge.build_ontology import SourceError, read_source, read_statements
from knowledge.household_knowledge import HouseholdKnowledge
from knowledge.parser import CommandParser

SOURCE = Path(__file__).resolve().parents[2] / "knowledge" / "ontology_source.yaml"


@pytest.fixture(scope="module")
def knowledge() -> HouseholdKnowledge:
    return HouseholdKnowledge.load()


@pytest.fixture(scope="module")
def parser(knowledge: HouseholdKnowledge) -> CommandParser:
    return CommandParser(knowledge)


def test_every_need_has_situations_and_the_table_has_no_need_statements(knowledge: HouseholdKnowledge) -> None:
    texts, needs, vectors = knowledge.need_prototypes()
    ontology_needs = {n for n, c in knowledge.ontology.classes.items() if c.kind == "need"}
    assert set(needs) - {""} == ontology_needs
    for need in ontology_needs:
        assert needs.count(need) >= 3, need
    assert needs.count("") >= 20
    assert vectors.shape == (len(texts), 384)
    assert np.allclose(np.linalg.norm(vectors, axis=1), 1.0, atol=1e-4)
    assert len(read_statements(SOURCE)) == needs.count("")


def test_situations_are_only_for_needs(tmp_path: Path) -> None:
    bad = tmp_path / "source.yaml"
    bad.write_text("rooms:\n  kitchen: {labels: [kitchen], situations: [\"I am in the kitchen\"]}\n")
    with pytest.raises(SourceError, match="only needs"):
        read_source(bad)


@pytest.mark.parametrize(
    ("command", "need"),
    [
        ("there is milk all over the floor", "cleaning_spill"),  # no need word: the situation
        ("my mouth feels dry", "thirst"),                         # "dry" is drying; a dry mouth is thirst
        ("my coffee went all over the desk", "cleaning_spill"),   # "coffee" is not the need here
        ("I skipped lunch", "hunger"),
        ("I'm parched", "thirst"),                                # a state label as predicate
        ("I'd like to read something", "reading"),                # a label under a want
        ("it's too quiet in here, play some music", "music"),     # errand cannot play; it serves the need
        ("his soup's ready, he just needs something to eat it with", "eating_soup"),  # a tool, not food
    ],
)
def test_statements_state_needs(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    assert (request.level, request.need) == (4, need)


@pytest.mark.parametrize(
    "command",
    [
        "my cat is sleeping",           # a need label, but someone else's activity
        "I read that book last year",   # a need label in a statement about the past
        "the weather is nice today",
        "my name is Alex",
    ],
)
def test_small_talk_is_no_need(parser: CommandParser, command: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == "NONSENSE"


def test_a_command_errand_cannot_do_is_still_refused_without_a_stated_need(parser: CommandParser) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse("play some music")
    assert caught.value.code == "UNKNOWN_ACTION"


@pytest.mark.parametrize(
    ("command", "need"),
    [
        ("my mouth's dry as a bone after singing her to sleep", "thirst"),  # "dry mouth", not "dry" (drying)
        ("been stacking bales since sunup and my throat's dry as chaff", "thirst"),
        ("the pup's chewed the cot and a screw's come loose", "fixing"),  # "loose screw"; 's is "is"
        ("my hands are wet", "drying"),
        ("I keep sleeping right through milking time", "waking_up"),  # "sleep through", adverbs between
        ("the eldest keeps sleeping straight through her bus every morning", "waking_up"),
        ("The council sent a paper form and I've to fill it in by Friday", "writing"),  # "fill in", "it" between
        ("Grandad has been up since four and keeps nodding off mid-sentence.", "sleeping"),  # "keeps" shares his
        ("she keeps scribbling on the walls, she needs something she's actually allowed to colour with", "drawing"),
    ],
)
def test_two_word_labels_said_with_words_between(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    assert request.level == 4 and request.need == need


@pytest.mark.parametrize(
    ("command", "need"),
    [("there's a picture hook that needs knocking into the plaster", "hammering"),  # a thing that needs doing
     ("the nut on the cupboard needs tightening", "fixing"),
     ("this plank needs cutting down to size", "sawing"),
     ("there's spinach between my teeth, I want to give them a proper scrub", "brushing_teeth"),  # them = teeth
     ("the plumber is reading out his number, quick, I need to get it down on paper", "writing"),  # situation > action
     ("I need a caffeine fix before I can think straight", "making_tea"),  # an unknown want, a clear situation
     ("these handouts need clipping together at the corner", "stapling"),  # clip -> cut only by WordNet
     ("I should ring Mum and wish her happy birthday", "calling"),  # the second verb shares the modal's subject
     ("let me make a list of what we need from the shops before I forget", "writing"),  # the speaker's want
     ("the match starts in five minutes", "watching_tv"),
     ("the soup's in the bowls but the children have nothing to eat it with", "eating_soup"),  # a tool for soup
     ("I fancy a drop of soup", "eating_soup"), ("I want my cornflakes", "eating_breakfast"),  # food wanted
     ("I fancy a bit of telly tonight", "watching_tv"),  # "tonight" is no part of the name
     ("I'm home from work and fancy getting lost in a good novel", "reading"),  # "and fancy": a want
     ("I fancy reading in the deckchair for a while", "reading"),  # "fancy/JJ reading/NN" as tagged
     ("the water's just boiled and I fancy steeping some leaves", "making_tea"),  # "would like steeping"
     ("the dog is soaking wet", "drying"),
     ("time to brush her teeth before bed", "brushing_teeth"),  # "time to ...", like "time for ..."  # two of drying's situations nearer than "the dog had a bath on Sunday"
     ("I want to measure the window for new curtains", "measuring")])  # "make up one's mind" no kin of "make a hole"  # very like a need; a no-need remark on its topic
def test_needed_doing_antecedents_and_clear_situations(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    assert (request.level, request.need) == (4, need)


@pytest.mark.parametrize(
    ("command", "need"),
    [("my son came in from the garden with muddy hands", "washing_hands"),  # someone else's, plainly a need
     ("my husband never wakes up when his alarm goes off", "waking_up"),
     ("muddy hands", "washing_hands"),  # a verbless remark, plainly a situation
     ("ice-cold feet", "keeping_warm"),
     ("I have to catch the first train tomorrow morning", "waking_up"),  # "catch" alone is playing
     ("I want to talk to my brother", "calling"),
     ("I'd love to hear my dad's voice", "calling"),
     ("I've got nothing to write with", "writing"),  # a lack is a want
     ("the soup's ready but I've got nothing to eat it with", "eating_soup"),  # the tool for it, not "eat"
     ("mum left soup in the pot, i need something to eat it with", "eating_soup"),  # its object, not the last noun
     ("my minestrone is steaming on the tray and I've got nothing to eat it with", "eating_soup"),  # its subject
     ("my bowl of soup is getting cold and I have nothing to eat it with", "eating_soup"),  # what the bowl holds
     ("we can't see a thing out here", "light"),  # what we cannot do, no negated request
     ("my daughter fell in the river and is soaked to the skin", "drying"),  # "is soaked" shares her
     ("My hands are all mucky from the potting", "washing_hands"),  # "mucky" is wet first in WordNet
     ("I'm gasping for a cup of coffee", "making_tea"),  # a longing for the thing named
     ("so tired, want a nap", "sleeping"),  # a want with its subject left out, after a comma
     ("The grandkids are bored stiff and want to play a game", "playing"),
     ("I'm exhausted and just want to lie down for twenty minutes", "sleeping"),
     ("the baby is finally drowsy enough to settle down", "sleeping"),  # "is finally": no clause break
     ("I feel like curling up and reading for a spell.", "reading"),  # one want of two doings, one clause
     ("bring me something to listen to", "music"), ("get me something to watch", "watching_tv"),  # by what it is for
     ("bring me something to read", "reading"), ("can you fetch me something to write with", "writing"),  # no category
     ("I've got to send an email to the council about the bins", "computing"),  # "I've got to" vouches the label
     ("The twins are in their pyjamas but they've still got bits of toffee stuck in their teeth.", "brushing_teeth"),
     ("I have to cut this length of timber in half", "sawing"), ("I need to know the length of the table", "measuring"),  # "want" hung on "exhausted"
     ("I've got a dozen jars of jam for the street stall and no way to carry them all", "carrying"),  # "and no way to"
     ("Brr, I can see my breath in here.", "keeping_warm"),  # an idiom of cold, not of breath (brushing teeth)
     ("I want to check if the new desk will fit in the alcove", "measuring"),
     ("gotta leave a note for the landlord about the boiler", "writing"),  # "gotta" is "have to"
     ("oh dear, the little one has spilt her juice", "cleaning_spill"),  # "the little one" is a person: no override
     ("want to order curtains but no idea how wide the window is", "measuring"),  # a clear situation > a weak want
     ("I'm building a birdhouse and need to cut the plywood sheet into panels", "sawing"),  # a want > a situation
     ("I need to fill in his care notes before I go", "writing"), ("We've to be up at six for the early bus", "waking_up"),
     ("Goodness, I'm as dry as a bone", "thirst"), ("I'm perished, the Aga's gone out", "keeping_warm"),  # idioms  # their want: its subject on "are"
     ("bored of screens, wanna read for a bit", "reading"),  # "wanna" is "want to" ("wanna/NNP" as tagged)
     ("wanna sketch my fave anime character", "drawing"),
     ("too quiet in here, wanna listen to some tunes", "music"),  # not "wanna" as a verb of going
     ("the kids have jam stuck all over their teeth", "brushing_teeth"),  # "stuck" is no sticking wanted
     ("the seven-year-old is starving", "hunger"),  # a child of the house
     ("the dog has just tipped his water all over the rug", "cleaning_spill"),  # spilt, by a pet
     ("my sister just knocked her ribena all over the carpet", "cleaning_spill"),  # an unknown word spread about
     ("someone's tipped red wine all over the white tablecloth", "cleaning_spill"),  # 's is "has", not a possessive
     ("oh flip, I've knocked the milk all over the floor", "cleaning_spill"),  # "oh flip," is an exclamation
     ("just spilt my drink on the floor", "cleaning_spill"),  # "spilt" is no filler, though WordNet has only "spill"
     ("havent had breakfast and school starts in 20 mins", "eating_breakfast"),  # "havent" is "haven't"
     ("it's time I got the roast cooked", "cooking")])  # a participle after "get" is wanted done
def test_plain_situations_of_others_and_verbless_remarks(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    assert (request.level, request.need) == (4, need)


@pytest.mark.parametrize("remark", ["my brother cooks a lovely curry", "my granddaughter painted a lovely picture",
                                    "good morning robot", "nice weather",
                                    "we had soup every Friday when we lived in Leeds",  # a habit gone by
                                    "I've just dried my hair", "I brushed my teeth after breakfast",  # met
                                    "the spare room is freshly painted",  # "spare" said of a room, no state
                                    "my spelling has always been awful",  # a trait
                                    "I'm going to go to the kitchen", "we're gonna head to the garden later",  # plans
                                    "my brother is rested now",  # a participle of state, no rest wanted
                                    "I was starving when I got in yesterday"])  # the when-clause says it is past
def test_news_habits_and_greetings_stay_no_need(parser: CommandParser, remark: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(remark)
    assert caught.value.code == "NONSENSE"

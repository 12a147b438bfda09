"""Dialect respelling (knowledge/parse_dialect.py) and the commands it lets the parser read."""

from __future__ import annotations

import pytest

from executive.errors import CommandError
from knowledge.household_knowledge import HouseholdKnowledge
from knowledge.parse_dialect import standard_spelling
from knowledge.parser import CommandParser
from tests.knowledge.fake_knowledge import FakeKnowledge

FETCH = ["search:{0}", "approach:{0}", "grasp_ready:{0}", "return:user"]


@pytest.mark.parametrize(
    ("said", "standard"),
    [
        ("Ah need tae cut this string aff the parcel", "I need to cut this string off the parcel"),
        ("Ah'm starvin', ah've no had a bite", "I'm starving, I've no had a bite"),
        ("Ah, there you are", "Ah, there you are"),  # the exclamation stays
        ("fetch ma specs fae the shed", "fetch my specs from the shed"),
        ("ask ma and she'll tell you", "ask ma and she'll tell you"),  # "ma" the mother
        ("Bring the wean's dummy ower here", "Bring the child's dummy over here"),
        ("go an' stand next tae the press", "go and stand next to the press"),
        ("nip ben the kitchen", "nip through to the kitchen"),
        ("Ben wants his tea", "Ben wants his tea"),  # the name keeps its capital and its meaning
        ("I dug the bed over", "I dug the bed over"),
        ("walk the dug", "walk the dog"),
        ("the dug's greetin' for it", "the dog is crying for it"),
        ("the wean's sittin' on the couch", "the child is sitting on the couch"),
        ("Ah'm on the early shift the morra", "I'm on the early shift tomorrow"),
        ("Oya, go to the parlour abeg.", "go to the parlour."),
        ("Biko, waka go the boys' quarters.", "go to the boys' quarters."),
        ("Carry the plate go to the kitchen.", "Carry the plate to the kitchen."),
        ("Abeg bring my bathroom slippers come.", "bring my bathroom slippers."),
        ("I need something to chop small", "I need something to eat"),
        ("chop the onions", "chop the onions"),
        ("Find my car keys leh, I search everywhere already.", "Find my car keys, I search everywhere."),
        ("Go to the bomb shelter for me, can or not?", "go to the bomb shelter for me"),
        ("grab the watering can", "grab the watering can"),  # a can that is a thing
        ("Ah ma say she very hungry", "grandma say she very hungry"),
        # Jamaican Patois: "mi" opening a clause, before what is given, before a noun
        ("Mi need fi ring mi sister inna Kingston.", "I need to ring my sister in Kingston."),
        ("Pass mi di remote control, please.", "Pass me the remote control, please."),
        ("Bring mi mi glasses dem, darlin'.", "Bring me my glasses, darling."),
        ("Look fi mi house keys, mi cyaan find dem nowhere.", "Look for my house keys, I can't find them nowhere."),
        ("Go to di spare room, den di bathroom", "go to the spare room, then the bathroom"),
        ("go to the den", "go to the den"),  # the room
        ("Fetch mi headscarf, nuh.", "Fetch my headscarf."),
        ("Nuh go inna mi grandson bedroom", "don't go in my grandson bedroom"),
        ("Go in di shed an find di torch.", "Go in the shed and find the torch."),
        ("wait an hour", "wait an hour"),
        # Australian and Southern American turns
        ("Reckon you could shoot up to the main bedroom for me.", "could you shoot up to the main bedroom for me."),
        ("Might could you bring me the heating pad?", "could you bring me the heating pad?"),
        ("Chuck us the car keys, mate.", "give me the car keys, mate."),
        ("The game's fixin' to come on", "The game's about to come on"),
        ("Look for me sunnies on the kitchen bench", "Look for my sunnies on the kitchen bench"),
        # Kenyan, Filipino and New York turns
        ("Sasa, ebu go to the kitchen haraka haraka.", "go to the kitchen."),
        ("In the master bedroom there's my handbag, leta it here.",
         "In the master bedroom there's my handbag, bring it here."),
        ("Robot, go to the kitchen po.", "Robot, go to the kitchen."),
        ("Give me the aircon remote naman.", "Give me the aircon remote."),
        ("I'm so gutom", "I'm so hungry"),
        ("Ay naku, bunso spilled his Milo", "the youngest spilled his Milo"),
        ("Whaddaya waitin' for, get in the kitchen already.", "get in the kitchen."),
        # Geordie, Trinidadian and Appalachian
        ("Divvent gan in the bairns' room", "Don't go in the bairns' room"),
        ("Wey aye, off ye gan to the scullery then.", "go to the scullery then."),
        ("Howay up the stairs to the bedroom", "go up the stairs to the bedroom"),
        ("Hoy us that cushion ower", "give me that cushion over"),
        ("Fetch mih purse", "Fetch my purse"),
        ("Doh go in the shop", "Don't go in the shop"),
        ("Go down in the root cellar and see can you find the taters.",
         "Go down in the root cellar and see if you can find the taters."),
        ("Hand me that there poke.", "Hand me that poke."),
        ("put that there on the shelf", "put that there on the shelf"),  # "there" the place stays
        ("I'm a-fixin' to bake a mess of biscuits", "I'm about to bake a lot of biscuits"),
        ("the dog made a mess of the kitchen", "the dog made a mess of the kitchen"),  # a mess stays one
        ("the baby done knocked the milk over", "the baby has knocked the milk over"),
        ("Hon, mosey on out yonder to the barn.", "go on out to the barn."),
        ("Tote yourself on down to the root cellar", "go on down to the root cellar"),
        ("I cannit make oot the small print", "I can't make out the small print"),
    ],
)
def test_dialect_words_are_respelled_in_standard_english(said: str, standard: str) -> None:
    assert standard_spelling(said) == standard


@pytest.fixture(scope="module")
def parser() -> CommandParser:
    return CommandParser(FakeKnowledge())


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("Gonnae nip ben the kitchen for us, pal.", ["navigate:kitchen"]),
        ("Head ower tae the wardrobe, wee man.", ["navigate:wardrobe"]),  # a word of address, not a person
        ("Go tae the office an' fetch us the mug, pal.", ["navigate:office"] + [s.format("mug") for s in FETCH]),
        ("Bring ma mug an' ma keys.", [s.format("mug") for s in FETCH] + [s.format("key") for s in FETCH]),
        ("Have a wee look in the office for the mug.", ["navigate:office", "search:mug", "approach:mug"]),
        ("Oya, go to the office abeg.", ["navigate:office"]),
        ("Find my mug in the office, can?", ["navigate:office", "search:mug", "approach:mug"]),
        ("Carry the mug go to the kitchen.", ["search:mug", "approach:mug", "grasp_ready:mug", "return:kitchen"]),
        ("go up the stairs to the bedroom", ["navigate:bedroom"]),  # the way there, then the place
        ("Go inna di kitchen and bring mi di mug.", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
        ("Tek di mug to di office fi mi.", ["search:mug", "approach:mug", "grasp_ready:mug", "return:office"]),
        ("Have a squiz for my keys, mate.", ["search:key", "approach:key"]),
        ("Cart the mug out to the office, mate.", ["search:mug", "approach:mug", "grasp_ready:mug", "return:office"]),
        ("Look for the mug in the office, sugar.", ["navigate:office", "search:mug", "approach:mug"]),
        ("Whaddaya waitin' for, get in the kitchen already.", ["navigate:kitchen"]),
        ("Take a walk over to the office, then the kitchen.", ["navigate:office", "navigate:kitchen"]),
        ("Get yourself over to the office, c'mon, I ain't got all day.", ["navigate:office"]),
        ("Get me my mug, jaldi, I'm late for my shift.", [s.format("mug") for s in FETCH]),  # not a person
        ("Bring us the mug, chur.", [s.format("mug") for s in FETCH]),
        ("Do one thing, just go to the office only.", ["navigate:office"]),
        ("Arre jaldi jaldi go to the office yaar.", ["navigate:office"]),
        ("go to my office and then the kitchen bet", ["navigate:office", "navigate:kitchen"]),
        ("get me the mug fr", [s.format("mug") for s in FETCH]),
        ("Go stand next to the fridge can already.", ["navigate:fridge"]),
        ("Nip up the landing for us, my 'ansum.", ["navigate:landing"]),  # the West Country's "to" left out
        ("Go out the office, then come back in to the kitchen.", ["navigate:office", "navigate:kitchen"]),
        ("Pass by the kitchen, yeah.", ["navigate:kitchen"]),
        ("Get down the cellar and find the mug.", ["navigate:cellar", "search:mug", "approach:mug"]),
        ("Fetch me mug, would 'ee.", [s.format("mug") for s in FETCH]),
        ("Find my mug, cher, I done lost it again.", ["search:mug", "approach:mug"]),
        ("Shift yerself out the back of the office dreckly.", ["navigate:office"]),
        ("Ag, go through to the kitchen quickly, man.", ["navigate:kitchen"]),  # "man" addressed, no person
        ("Ja nee, off you go to the office.", ["navigate:office"]),
        ("Fetch the mug from the office, boet.", ["navigate:office"] + [s.format("mug") for s in FETCH]),
        ("Get yourself to the office quick-quick.", ["navigate:office"]),
        ("you know what just go on in the office", ["navigate:office"]),
        ("bring me a uh whats it called a mug", [s.format("mug") for s in FETCH]),  # a recogniser's transcript
        ("Would you root around in the office for the mug.", ["navigate:office", "search:mug", "approach:mug"]),
        ("Gan ower to the office, bonny lad.", ["navigate:office"]),
        ("Get yersel to the office sharpish, man.", ["navigate:office"]),
        ("Gwan in the kitchen, eh.", ["navigate:kitchen"]),
        ("Look for mih mug in the office nah.", ["navigate:office", "search:mug", "approach:mug"]),
        ("Run out to the office and tote me back the mug.", ["navigate:office"] + [s.format("mug") for s in FETCH]),
        ("Tote yourself on down to the office, hear?", ["navigate:office"]),
        ("Get yourself in the office, I'm a-fixin' to need you.", ["navigate:office"]),
        # a floor is where to go when no place is named after it
        ("Ey, go downstairs for me quick-quick.", ["navigate:downstairs"]),
        ("go upstairs, then the office", ["navigate:upstairs", "navigate:office"]),
        ("go upstairs to the office", ["navigate:office"]),
    ],
)
def test_commands_in_scots_pidgin_and_singlish(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert [f"{s.action}:{s.target}" for s in parser.parse(command).steps] == steps


@pytest.mark.parametrize(
    ("command", "code"),
    [
        ("Erm... aye... uh.", "EMPTY"),
        ("Gie the living room carpet a wee hoover, it's mingin'.", "UNKNOWN_ACTION"),
        ("Go and find the helper for me.", "OUT_OF_SCOPE"),  # the domestic helper is a person
        ("Go find the missus for me, she's out the back somewhere.", "OUT_OF_SCOPE"),
        ("Go water them tomato plants out in the garden.", "UNKNOWN_ACTION"),
        ("Bring mi di...", "MISSING_TARGET"),
        ("Bring me po.", "MISSING_TARGET"),
        ("Uhm... ano...", "EMPTY"),
        ("Find the yaya and tell her to come here.", "OUT_OF_SCOPE"),
        ("Go find the driver and bring him here.", "OUT_OF_SCOPE"),
        ("umm... arre... uh", "EMPTY"),
        ("ähm ... äh", "EMPTY"),
        ("ehm... em...", "EMPTY"),
        ("Ag, bring me", "MISSING_TARGET"),
        ("Divvent gan in the office, the bairns are asleep.", "NEGATION"),
        ("Doh touch the mug, you hear?", "NEGATION"),
        ("Wha time it is now?", "QUESTION"),
    ],
)
def test_dialect_commands_errand_cannot_do_are_refused(parser: CommandParser, command: str, code: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == code


@pytest.fixture(scope="module")
def real_parser() -> CommandParser:
    return CommandParser(HouseholdKnowledge.load())


@pytest.mark.parametrize(
    ("command", "need"),
    [
        ("Ah've just come in fae the rain an' ah'm absolutely drookit.", "drying"),
        ("Ah need tae ken how wide the windae is for the new curtains.", "measuring"),
        ("Ma hauns are manky efter changin' the oil on the motor.", "washing_hands"),
        ("My stomach is rumbling sef, I need something to chop small.", "hunger"),
        ("I want to drink this hot pepper soup but I have nothing to eat it with o.", "eating_soup"),
        ("This plank too long for the shelf, need to saw off a bit.", "sawing"),
        # passive obligations, "it" standing for the thing named before
        ("this wooden plank is too long for the rack, it has to be cut shorter", "sawing"),
        ("these papers need to be held together", "stapling"),
        ("Mi just come in from di rain an mi soaking wet.", "drying"),
        ("Mi haffi jot down di doctor number before mi forget it.", "writing"),
        ("Got nothin' to read on the dunny, mate.", "reading"),
        ("The Cowboys game's fixin' to come on and I don't wanna miss kickoff.", "watching_tv"),
        ("My puku's rumbling something fierce.", "hunger"),
        ("Reckon it's time to put the jug on and have a cuppa.", "making_tea"),
        ("I'm dying for a cuppa, love, let's get a brew on.", "making_tea"),
        ("It's way too quiet in here, let's get some tunes going, eh.", "music"),
        ("I wanna whip up a batch of perogies for supper.", "cooking"),
        ("i wanna jam out to some taylor swift while i get ready", "music"),
        ("lowkey starving ngl", "hunger"),
        ("It is already eight in the morning and nobody has had their nashta.", "eating_breakfast"),
        ("I've got heaps of groceries from town to lug in from the ute.", "carrying"),
        ("I just got caught in that rain out by the barn and I'm soaked clean through.", "drying"),
    ],
)
def test_needs_said_in_dialect_or_in_the_passive(real_parser: CommandParser, command: str, need: str) -> None:
    assert real_parser.parse(command).need == need

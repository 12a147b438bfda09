from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from executive.errors import REJECTION_CODES, CommandError
from executive.requests import ParsedRequest
from knowledge.parser import CommandParser
from tests.knowledge.fake_knowledge import FakeKnowledge


@pytest.fixture(scope="module")
def parser() -> CommandParser:
    return CommandParser(FakeKnowledge())


@pytest.mark.parametrize(
    ("command", "code"),
    [
        ("", "EMPTY"),
        ("  ?! ", "EMPTY"),
        ("asdf jkl", "NONSENSE"),
        ("thanks", "NONSENSE"),
        ("sing me a song", "UNKNOWN_ACTION"),
        ("open the window", "UNKNOWN_ACTION"),
        ("where is the kitchen?", "QUESTION"),
        ("is there milk in the fridge?", "QUESTION"),
        ("don't go to the kitchen", "NEGATION"),
        ("please do not bring me the knife", "NEGATION"),
        ("follow me", "OUT_OF_SCOPE"),
        ("put the cup on the table", "OUT_OF_SCOPE"),
        ("bring the glass to grandma", "OUT_OF_SCOPE"),
        ("bring me", "MISSING_TARGET"),
        ("go to the", "MISSING_TARGET"),
        ("bring it to me", "MISSING_TARGET"),
        ("go to the kitchen " * 12, "TOO_LONG"),
    ],
)
def test_rejection_codes(parser: CommandParser, command: str, code: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == code
    assert caught.value.exit_code == 2


def test_polite_question_is_a_request(parser: CommandParser) -> None:
    assert parser.parse("could you bring me a cup?").level == 3


@pytest.mark.parametrize(
    ("command", "words"),
    [
        ("bring me", ["bring", "cup"]),  # what was understood and an example of what is missing
        ("sing me a song", ["sing", "cannot"]),
        ("don't go to the kitchen", ["go", "kitchen"]),
    ],
)
def test_messages_say_what_was_understood(parser: CommandParser, command: str, words: list[str]) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert all(w in caught.value.message for w in words)


_WORDS = st.sampled_from(
    "go to the kitchen bring me a glass find it them and then , ? don't I am thirsty pick up "
    "from in on where please could you not sing 's of piece".split()
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.one_of(st.text(max_size=80), st.lists(_WORDS, max_size=14).map(" ".join)))
def test_any_text_gives_a_request_or_a_rejection(parser: CommandParser, text: str) -> None:
    try:
        result = parser.parse(text)
    except CommandError as error:
        assert error.code in REJECTION_CODES
    else:
        assert isinstance(result, ParsedRequest)
        assert 1 <= result.level <= 4 and result.steps


@pytest.mark.parametrize(
    ("command", "code"),
    [
        ("flurble the wibbet", "NONSENSE"),                     # not an English verb at all
        ("snorkel the carpet", "UNKNOWN_ACTION"),               # an English verb errand lacks
        ("leave the cup alone, don't pick it up", "NEGATION"),  # the negation says what was meant
        ("wake up my daughter", "OUT_OF_SCOPE"),                # about a person, whatever the verb
        ("feed the dog", "UNKNOWN_ACTION"),                     # an animal is not a person to serve
        ("walk the dog round the park", "UNKNOWN_ACTION"),      # walking a pet is no way to go somewhere
        ("lol my sister lost her keys again", "NONSENSE"),      # an interjection, then small talk
        ("thank you, that's all for now", "NONSENSE"),          # thanks ask for nothing
        ("haven't seen my keys anywhere", "NONSENSE"),          # a state with its subject left out, no request
        ("we can't go to the kitchen", "NEGATION"),             # errand's own action: still not to be done
        ("darn my son's jumper", "UNKNOWN_ACTION"),             # tagged an interjection; his jumper, not him
        ("hoover my room pls", "UNKNOWN_ACTION"),               # tagged an interjection, no filler before "my room"
        ("whens the landlord coming round?", "QUESTION"),        # "when's" is "when is"
        ("hang out the washing before the rain comes", "UNKNOWN_ACTION"),  # a chore, not placing
        ("hang the picture on the wall", "OUT_OF_SCOPE"),
        ("never mind the shopping", "NEGATION"),                 # (not "the shopping" with "never mind" dropped)
        ("wots the wifi password?", "QUESTION"),
        ("take the little one to the kitchen", "OUT_OF_SCOPE"), # a child, not "one" said before
        ("find the nine-year-old", "OUT_OF_SCOPE"),
        ("go and find Priya", "OUT_OF_SCOPE"),                   # a name said alone is a person
        ("change the sheets in the bedroom", "UNKNOWN_ACTION"),  # near "move" by embedding, but done to a thing
        ("walk the puppy round the block", "UNKNOWN_ACTION"),    # (the tagger made "puppy" a compound)
        ("ehh...", "EMPTY"), ("Ahem, well, er, hmm.", "EMPTY"),
        ("help me walk to the kitchen", "OUT_OF_SCOPE"),         # guiding, as "take me to the kitchen"
        ("looks like we're in for rain by Friday", "NONSENSE"),  # "looks": it looks, no "look for"
    ],
)
def test_rejection_edges(parser: CommandParser, command: str, code: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == code


def test_counting_is_out_of_scope_not_a_question(parser: CommandParser) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse("how many cups are in the cupboard?")
    assert caught.value.code == "OUT_OF_SCOPE" and "counting" in caught.value.message


@pytest.mark.parametrize(("command", "code"), [("take me to the kitchen", "OUT_OF_SCOPE"),
                                               ("walk me to the bathroom", "OUT_OF_SCOPE"),
                                               ("no need to go to the kitchen", "NEGATION")])
def test_guiding_and_no_need(parser: CommandParser, command: str, code: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == code


@pytest.mark.parametrize("remark", ["I like the colour of the new curtains", "I love autumn",
                                    "the baby slept through the night", "my sister makes great soup",
                                    "my cat is called Mister Fluffles", "the soup we had at lunch was delicious",
                                    "all the towels were freshly laundered yesterday", "my wife used to play the cello",
                                    "the new lamp in the hallway looks lovely", "What a lovely sunny morning",
                                    "Thanks, that was a lovely dinner", "Grandma has always liked classical music",
                                    "We finished watching the whole series over the weekend",
                                    "I've already brushed my teeth", "hello there little robot, welcome to the family",
                                    "it's a grand soft day, thank God", "the rain has stopped and I'm nice and dry now"])
def test_remarks_about_likes_habits_and_the_past_are_no_request(remark: str) -> None:
    from knowledge.parser import load_parser

    with pytest.raises(CommandError) as caught:
        load_parser().parse(remark)  # the real knowledge: its situation sentences are what could mislead
    assert caught.value.code == "NONSENSE"


def test_a_drink_without_a_label_spilled_is_a_spill() -> None:
    from knowledge.parser import load_parser

    parser = load_parser()
    for spill in ("I just knocked my red wine over on the rug", "the lemonade went everywhere"):
        assert parser.parse(spill).need == "cleaning_spill", spill  # wine -> alcoholic drink, lemonade -> fruit drink


def test_a_want_of_ones_own_thing_is_that_thing() -> None:
    """"I need my umbrella" is a request for it, though it sounds like a situation of drying."""
    from knowledge.parser import load_parser

    request = load_parser().parse("I need my umbrella")
    assert (request.level, request.object) == (3, "umbrella")


@pytest.mark.parametrize(("statement", "need"), [
    ("soooo thirstyyy rn", "thirst"),                                        # the need word alone
    ("grandma keeps shivering in her armchair", "keeping_warm"),             # going on now, not a habit
    ("the kids came in red-faced and desperate for a drink", "thirst"),      # a coordinated state
    ("I fancy listening to a bit of Vera Lynn", "music"),                    # "fancy" + a gerund is a want
    ("I didn't sleep a wink last night", "sleeping"),                        # a lack in the past goes on
    ("we just got back from a long run and we're both desperate for something cold to gulp down",
     "thirst"),                                                              # "cold" is the thing's, not ours
    ("please could you help, I want to brush my teeth", "brushing_teeth"),   # a plea for help is no action
    ("I feel like watching some TV", "watching_tv"),                         # "feel like" + a gerund is a want
    ("after that run I'm really parched", "thirst"),                         # "that run": no "after that, ..."
    ("I could really go for a cuppa, can you help me make one", "making_tea"),  # help with the stated need
    ("Grandpa just knocked his tea all over the carpet", "cleaning_spill"),   # a need's label as the drink
    ("need to bore a hole in this plank", "drilling"),                       # a want without its subject
    ("I'm in the mood to watch something on the telly", "watching_tv"),      # "in the mood to" is a want
])
def test_states_said_short_ongoing_coordinated_or_fancied(statement: str, need: str) -> None:
    from knowledge.parser import load_parser

    assert load_parser().parse(statement).need == need


def test_a_compound_name_with_a_person_word_is_no_person() -> None:
    from knowledge.parser import load_parser

    with pytest.raises(CommandError) as caught:
        load_parser().parse("wind the grandfather clock in the hall")
    assert caught.value.code == "UNKNOWN_ACTION"  # a clock, not a request about a grandfather


@pytest.mark.parametrize("spill", ["the toddler just knocked his juice all over the carpet",
                                   "the baby flung her mashed peas all over the floor",
                                   "there's red wine on the rug", "The baby knocked over her milk",
                                   "he's knocked his tea over"])
def test_a_substance_spread_about_is_a_spill_whoever_spread_it(spill: str) -> None:
    """Read as done by the speaker and with the food or drink as a substance, so neither the
    toddler (feeding, play) nor the peas (hunger) pull the clause away from cleaning."""
    from knowledge.parser import load_parser

    assert load_parser().parse(spill).need == "cleaning_spill"


def test_a_need_word_after_since_is_a_time_not_a_state() -> None:
    from knowledge.parser import load_parser

    request = load_parser().parse("the kids just got home and haven't eaten a thing since breakfast")
    assert request.need == "hunger"  # not eating_breakfast, the bare clause "breakfast"


@pytest.mark.parametrize(("fragment", "steps"), [
    ("conservatory", [("navigate", "conservatory")]),                           # a building, by WordNet
    ("the corkscrew, please", [("search", "corkscrew"), ("approach", "corkscrew"),
                               ("grasp_ready", "corkscrew"), ("return", "user")]),
    ("charger, bedroom", [("navigate", "bedroom"), ("search", "charger"), ("approach", "charger"),
                          ("grasp_ready", "charger"), ("return", "user")]),
    ("towel from the bathroom", [("navigate", "bathroom"), ("search", "towel"), ("approach", "towel"),
                                 ("grasp_ready", "towel"), ("return", "user")]),  # "towel" tagged a verb
])
def test_fragments_errand_has_no_label_for(fragment: str, steps: list[tuple[str, str]]) -> None:
    from knowledge.parser import load_parser

    assert [(s.action, s.target) for s in load_parser().parse(fragment).steps] == steps


@pytest.mark.parametrize(("fragment", "code"), [("Tuesday", "NONSENSE"), ("gravity", "NONSENSE"), ("purple", "NONSENSE"),
                                                ("blorp zizzle", "NONSENSE"), ("water the plants", "UNKNOWN_ACTION"),
                                                ("switch on the dishwasher please", "UNKNOWN_ACTION")])
def test_fragments_of_no_thing_or_place_stay_rejected(fragment: str, code: str) -> None:
    from knowledge.parser import load_parser

    with pytest.raises(CommandError) as caught:
        load_parser().parse(fragment)
    assert caught.value.code == code


@pytest.mark.parametrize(("state", "need"), [("starving", "hunger"), ("shivering", "keeping_warm"),
                                             ("dying of thirst", "thirst")])
def test_a_state_said_as_a_gerund_alone(state: str, need: str) -> None:
    from knowledge.parser import load_parser

    assert load_parser().parse(state).need == need


def test_a_statement_going_on_with_has_nothing_is_no_question() -> None:
    from knowledge.parser import load_parser

    with pytest.raises(CommandError) as caught:
        load_parser().parse("my wife starts her shift at six tomorrow and has nothing to rouse her in time")
    assert caught.value.code != "QUESTION"  # "and has nothing ...": the statement goes on

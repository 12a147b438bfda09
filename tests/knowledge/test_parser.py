from __future__ import annotations

import pytest

from executive.errors import CommandError
from executive.requests import ParsedRequest
from knowledge.parser import CommandParser
from tests.knowledge.fake_knowledge import FakeKnowledge


@pytest.fixture(scope="module")
def parser() -> CommandParser:
    return CommandParser(FakeKnowledge())


def _steps(request: ParsedRequest) -> list[str]:
    return [f"{s.action}:{s.target}" for s in request.steps]


FETCH = ["search:{0}", "approach:{0}", "grasp_ready:{0}", "return:user"]


@pytest.mark.parametrize(
    ("command", "level", "steps", "location", "obj"),
    [
        ("Go to the kitchen", 1, ["navigate:kitchen"], "kitchen", None),
        ("go to the kitchen and then the office", 1, ["navigate:kitchen", "navigate:office"], "kitchen", None),
        ("hey, navigate to the bedside table", 1, ["navigate:bedside table"], "bedside table", None),
        ("Robot, could you please head into the living room?", 1, ["navigate:living room"], "living room", None),
        ("Go to the kitchen and bring a glass", 2, ["navigate:kitchen"] + [s.format("glass") for s in FETCH],
         "kitchen", "glass"),
        ("find the cola in the kitchen", 2, ["navigate:kitchen", "search:cola", "approach:cola"], "kitchen", "cola"),
        ("find the cola in the kitchen then bring it to me", 2,
         ["navigate:kitchen"] + [s.format("cola") for s in FETCH], "kitchen", "cola"),
        ("take the mug from the office", 2, ["navigate:office", "search:mug", "approach:mug", "grasp_ready:mug"],
         "office", "mug"),
        ("Bring me a glass", 3, [s.format("glass") for s in FETCH], None, "glass"),
        ("could you bring me a cup?", 3, [s.format("cup") for s in FETCH], None, "cup"),
        ("look for my keys", 3, ["search:key", "approach:key"], None, "key"),
        ("pick up the toy car", 3, ["search:toy car", "approach:toy car", "grasp_ready:toy car"], None, "toy car"),
        ("bring the mug to the bedroom", 3, ["search:mug", "approach:mug", "grasp_ready:mug", "return:bedroom"],
         None, "mug"),
        ("get me the orange juice", 3, [s.format("orange juice") for s in FETCH], None, "orange juice"),
        ("bring me the red mugs", 3, [s.format("mug") for s in FETCH], None, "mug"),
        ("find the Nutella", 3, ["search:nutella", "approach:nutella"], None, "nutella"),  # a name with "the": a thing
        ("bring me the muddy towel", 3, [s.format("towel") for s in FETCH], None, "towel"),  # a state, no kind
        ("fetch the wee spoon", 3, [s.format("spoon") for s in FETCH], None, "spoon"),
        ("bring me the chewed-up ball", 3, [s.format("ball") for s in FETCH], None, "ball"),  # the rest of "chewed-up"
        ("find my cufflinks", 3, ["search:cufflink", "approach:cufflink"], None, "cufflink"),  # two English words
        ("fetch me a pair of scissors", 3, [s.format("scissors") for s in FETCH], None, "scissors"),
    ],
)
def test_levels_one_to_three(
    parser: CommandParser, command: str, level: int, steps: list[str], location: str | None, obj: str | None
) -> None:
    request = parser.parse(command)
    assert (request.level, _steps(request), request.location, request.object, request.need) == (
        level, steps, location, obj, None
    )


@pytest.mark.parametrize(
    ("command", "need"),
    [
        ("I am thirsty", "thirst"),
        ("I'm so cold", "keeping_warm"),
        ("I need something to write with", "writing"),
        ("I want to cut a piece of paper", "cutting"),
        ("I would like something to eat", "hunger"),
        ("my hands are dirty", "washing_hands"),
        ("I spilled my drink", "cleaning_spill"),
        ("get me something to drink", "thirst"),
    ],
)
def test_needs_become_level_four(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    best = FakeKnowledge().objects_for_need(need)[0][0]
    assert request.level == 4
    assert request.need == need
    assert request.object is None and request.location is None
    assert _steps(request) == [s.format(best) for s in FETCH]
    assert request.candidates[0].kind == "need" and request.candidates[0].ontology_class == need
    assert request.candidates[1].ontology_class == best


def test_unknown_object_is_extracted_and_marked_unknown(parser: CommandParser) -> None:
    request = parser.parse("bring me the corkscrew from the kitchen")
    assert (request.level, request.object, request.location) == (2, "corkscrew", "kitchen")
    unknown = [c for c in request.candidates if c.term == "corkscrew"]
    assert unknown[0].ontology_class == "unknown" and unknown[0].score == 0.0
    assert len(unknown) > 1  # followed by the nearest known classes
    assert any(c.term == "kitchen" and c.ontology_class == "kitchen" and c.score == 1.0 for c in request.candidates)


def test_known_phrase_is_grounded_with_its_class(parser: CommandParser) -> None:
    request = parser.parse("go to the nightstand")
    assert request.candidates[0].to_json() == {
        "term": "nightstand", "kind": "furniture", "class": "bedside_table", "score": 1.0
    }


def test_parse_many_matches_parse(parser: CommandParser) -> None:
    texts = ["go to the kitchen", "", "bring me a glass", "sing a song", "I am thirsty"]
    batch = parser.parse_many(texts)
    assert len(batch) == len(texts)
    for text, result in zip(texts, batch):
        try:
            single: object = parser.parse(text)
        except Exception as error:  # noqa: BLE001 - compared by code below
            single = error
        if isinstance(result, ParsedRequest):
            assert result == single
        else:
            assert type(result) is type(single) and result.code == single.code  # type: ignore[attr-defined]


def test_to_json_has_the_design_fields(parser: CommandParser) -> None:
    data = parser.parse("find the cola in the kitchen").to_json()
    assert set(data) == {"level", "steps", "location", "object", "need", "candidates"}
    assert data["steps"][0] == {"action": "navigate", "target": "kitchen"}


WORLD = {
    "table a": ("furniture", "table"),
    "table_d": ("furniture", "table"),
    "guest_bedroom": ("room", "bedroom"),
    "upstairs bathroom": ("room", "bathroom"),
    "mug": ("furniture", "shelf"),  # a world whose shelf is called "mug": a place name that is an object label
    "bedroom_2": ("room", "bedroom"),
}


@pytest.mark.parametrize(
    ("command", "target", "kind", "cls"),
    [
        ("go to table_a", "table a", "furniture", "table"),
        ("go to table a", "table a", "furniture", "table"),
        ("go to Table-A", "table a", "furniture", "table"),
        ("go to the guest_bedroom", "guest bedroom", "room", "bedroom"),
        ("go to the guest bedroom", "guest bedroom", "room", "bedroom"),
        ("go to the upstairs bathroom", "upstairs bathroom", "room", "bathroom"),
        ("go to the mug", "mug", "furniture", "shelf"),
        ("go to the bedroom_2", "bedroom 2", "room", "bedroom"),  # a number ending a name starts no phrase
    ],
)
def test_world_place_names(parser: CommandParser, command: str, target: str, kind: str, cls: str) -> None:
    request = parser.parse(command, places=WORLD)
    assert (request.level, _steps(request), request.location) == (1, [f"navigate:{target}"], target)
    assert (request.candidates[0].term, request.candidates[0].kind, request.candidates[0].ontology_class) == (
        target, kind, cls
    )


def test_world_place_as_source(parser: CommandParser) -> None:
    request = parser.parse("bring me the cup from table_d", places=WORLD)
    assert (request.level, request.location, request.object) == (2, "table d", "cup")
    assert _steps(request) == ["navigate:table d"] + [s.format("cup") for s in FETCH]
    assert request.candidates[0].ontology_class == "table"


def test_place_name_colliding_with_an_object_label(parser: CommandParser) -> None:
    # as a place to go or to look in, "mug" is the world's shelf; as the thing to fetch, it is a mug
    assert parser.parse("take the cup from the mug", places=WORLD).location == "mug"
    fetch = parser.parse("bring me the mug", places=WORLD)
    assert (fetch.level, fetch.object, _steps(fetch)) == (3, "mug", [s.format("mug") for s in FETCH])
    assert fetch.candidates[0].kind == "object" and fetch.candidates[0].ontology_class == "mug"
    without = parser.parse("go to table_a")  # no world: read as spoken, "a" is an article
    assert _steps(without) == ["navigate:table"]


def test_places_vocabulary_is_cached(parser: CommandParser) -> None:
    parser.parse("go to table a", places=WORLD)
    first = parser._vocabulary.with_places(dict(WORLD))
    assert parser._vocabulary.with_places(dict(reversed(list(WORLD.items())))) is first
    assert parser.parse_many(["go to table_a", "sing"], places=WORLD)[0].steps[0].target == "table a"


@pytest.mark.parametrize(
    ("command", "example"),
    [("go to the", "go to the kitchen"), ("find", "find the keys"), ("bring me", "bring me a cup"),
     ("look for", "find the keys")],
)
def test_missing_target_examples_fit_the_verb(parser: CommandParser, command: str, example: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == "MISSING_TARGET" and example in caught.value.message


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        # a verb errand does not know, followed by a path to a place, is a way of going there
        ("pop into the kitchen for a sec", ["navigate:kitchen"]),
        ("Pop into the kitchen and find the mug", ["navigate:kitchen", "search:mug", "approach:mug"]),  # "pop" a drink too
        ("swing by the office", ["navigate:office"]),
        ("could you nip over to the bedside table", ["navigate:bedside table"]),
        ("get yourself to the kitchen", ["navigate:kitchen"]),
        ("go and stand by the bedside table", ["navigate:bedside table"]),
        ("head for the office", ["navigate:office"]),
        ("first swing by the kitchen, after that the office", ["navigate:kitchen", "navigate:office"]),
        # a trailing vocative or adverb is not a second place
        ("head on over to the office, love", ["navigate:office"]),
        ("you go to the kitchen now", ["navigate:kitchen"]),
        # "have a look" is looking, not a question opening with "have"
        ("have a look in the kitchen for the mug", ["navigate:kitchen", "search:mug", "approach:mug"]),
        ("look in the kitchen for my mug", ["navigate:kitchen", "search:mug", "approach:mug"]),
        ("get hold of the mug", ["search:mug", "approach:mug", "grasp_ready:mug"]),
        # "it" names the thing a statement before the command spoke of, and where it is
        ("the cola's in the kitchen, bring it here please",
         ["navigate:kitchen"] + [s.format("cola") for s in FETCH]),
        ("pick up the mug before the cat gets it", ["search:mug", "approach:mug", "grasp_ready:mug"]),
        # a request after "so" is a request, its reason before it
        ("I can't reach it so could you fetch the mug", [s.format("mug") for s in FETCH]),
        ("I can't manage the stairs, so please go up to the office", ["navigate:office"]),
        # a noun of time is said of the verb, not part of the name, also after a partitive
        ("bring me the remote tonight", [s.format("remote") for s in FETCH]),
        ("fetch a bit of soap tomorrow", [s.format("soap") for s in FETCH]),
        # "on" says where to go; one or two particles may come before the path
        ("go out on the balcony and then to the kitchen", ["navigate:balcony", "navigate:kitchen"]),
        ("get on up to the attic", ["navigate:attic"]),
    ],
)
def test_phrasings_generalised_by_grammar(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize("command", ["dance into the kitchen", "sing to the office"])
def test_a_verb_errand_cannot_do_stays_rejected_with_a_path(parser: CommandParser, command: str) -> None:
    with pytest.raises(CommandError) as error:
        parser.parse(command)
    assert error.value.code == "UNKNOWN_ACTION"


@pytest.mark.parametrize(
    ("command", "need"),
    [
        ("I have to snip it off", "cutting"),             # snip -> cut (WordNet hypernym)
        ("I want to scribble a reminder", "writing"),     # scribble -> write
        ("the kids are ravenous", "hunger"),               # ravenous -> hungry (adjective cluster)
        ("I'm nippy out here", "keeping_warm"),            # nippy -> cold
    ],
)
def test_words_without_labels_reach_needs_through_the_lexicon(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    assert request.level == 4 and request.need == need


@pytest.mark.parametrize(
    "command",
    ["got soaked on the way home and I'm freezing", "just got in from the garden and I'm so cold",
     "honestly I'm freezing"],
)
def test_a_clause_without_its_subject_is_a_statement_not_a_command(parser: CommandParser, command: str) -> None:
    request = parser.parse(command)
    assert request.level == 4 and request.need == "keeping_warm"


def test_lets_with_an_errand_verb_is_a_command(parser: CommandParser) -> None:
    assert _steps(parser.parse("let's go to the kitchen")) == ["navigate:kitchen"]
    assert _steps(parser.parse("let us find the keys")) == ["search:key", "approach:key"]


def test_lets_with_another_verb_states_a_wish(parser: CommandParser) -> None:
    request = parser.parse("let's play a game")
    assert request.level == 4 and request.need == "playing"


def test_a_verb_coordinated_with_a_wanted_action_is_no_command(parser: CommandParser) -> None:
    # "tidy" alone would be an action errand lacks; here it is more of what the speaker wants
    request = parser.parse("I want to read my book and tidy the shelf")
    assert request.level == 4 and request.need == "reading"


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("go to the kitchen, no, the office", ["navigate:office"]),
        ("go to the kitchen, sorry, I mean the office", ["navigate:office"]),
        ("erm, bring me the, uh, the cup", FETCH_CUP := ["search:cup", "approach:cup", "grasp_ready:cup", "return:user"]),
        ("any chance you could bring me the cup?", FETCH_CUP),
        ("bring me the cup, would ya", FETCH_CUP),
        ("fetch the cup, partner", FETCH_CUP),
        ("I should be much obliged if you would go to the office.", ["navigate:office"]),  # formal frames
        ("Would you be good enough to go into the office?", ["navigate:office"]),
        ("cn u bring me the cup", FETCH_CUP), ("away ye go to the kitchen", ["navigate:kitchen"]),  # shorthand, dialect
        ("hang on, go to the kitchen", ["navigate:kitchen"]), ("fetch the cup, my good fellow", FETCH_CUP),
        ("pick up that crumpled towel", ["search:towel", "approach:towel", "grasp_ready:towel"]),  # "that" a determiner
        ("she's got jam on her hands, fetch the soap from the bathroom",  # "fetch" no verb of "she"
         ["navigate:bathroom", "search:soap", "approach:soap", "grasp_ready:soap", "return:user"]),
        ("look in the attic for the suitcase", ["navigate:attic", "search:suitcase", "approach:suitcase"]),
    ],
)
def test_spoken_disfluencies_and_corrections(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


def test_a_correction_needs_a_noun_phrase_after_no(parser: CommandParser) -> None:
    from knowledge.parse_tidy import correct_self

    assert correct_self("bring me a glass, no ice") == "bring me a glass, no ice"
    assert correct_self("fetch the tin from the kitchen, no wait, the pantry") == "fetch the tin from the pantry"


def test_a_want_of_a_need_label_is_the_need(parser: CommandParser) -> None:
    request = parser.parse("I'd love a drink")
    assert request.level == 4 and request.need == "thirst"


@pytest.mark.parametrize(("command", "need", "first"), [
    ("I want a banana", "hunger", "banana"),  # the named food first, not the need's best
    ("I fancy some soda", "thirst", "soda_can"),
    ("I'd like a glass of water", "thirst", "water_bottle"),  # the contents, not the glass
])
def test_a_want_of_food_or_drink_is_the_need_with_the_named_food_first(
        parser: CommandParser, command: str, need: str, first: str) -> None:
    request = parser.parse(command)
    assert (request.level, request.need) == (4, need)
    assert _steps(request) == [s.format(first) for s in FETCH]


@pytest.mark.parametrize(("command", "steps"), [
    ("i want my teddy bear", [s.format("teddy bear") for s in FETCH]),  # a thing, no food
    ("I want a glass", [s.format("glass") for s in FETCH]),  # the container alone
    ("I'll have a banana", [s.format("banana") for s in FETCH]),  # an order names what to bring
    ("I want the apple from the kitchen", ["navigate:kitchen", *[s.format("apple") for s in FETCH]]),
])
def test_a_want_of_a_thing_an_order_or_a_fetch_from_a_place_brings_it(
        parser: CommandParser, command: str, steps: list[str]) -> None:
    request = parser.parse(command)
    assert request.level in (2, 3) and _steps(request) == steps


_UNKNOWN_THINGS = ["commode", "tin opener", "hairbrush", "corkscrew", "jump rope", "colander"]
_UNKNOWN_PLACES = ["box room", "scullery", "mudroom", "landing"]
_L2_FRAMES = [
    "fetch the {o} from the {p}", "look in the {p} for the {o}", "check the {p} for the {o}",
    "the {o} is in the {p}, bring it to me", "in the {p} there's a {o}, could you fetch it",
    "go to the {p} and grab the {o}", "find the {o} in the {p}",
]


@pytest.mark.parametrize("frame", _L2_FRAMES)
def test_words_errand_never_heard_keep_their_roles(parser: CommandParser, frame: str) -> None:
    """Open vocabulary: whatever the nouns, the grammar says which is the object and which the place."""
    for thing, place in zip(_UNKNOWN_THINGS, _UNKNOWN_PLACES * 2):
        request = parser.parse(frame.format(o=thing, p=place))
        assert (request.level, request.object, request.location) == (2, thing, place), frame.format(o=thing, p=place)


def test_a_question_then_a_request_is_the_request(parser: CommandParser) -> None:
    assert _steps(parser.parse("where's my hairbrush? find it please")) == ["search:hairbrush", "approach:hairbrush"]


def test_where_it_is_said_after_the_command(parser: CommandParser) -> None:
    request = parser.parse("bring me the hairbrush, it's in the box room")
    assert _steps(request)[:2] == ["navigate:box room", "search:hairbrush"] and request.location == "box room"


def test_get_for_a_speaker_who_wants_it_brings_it_back(parser: CommandParser) -> None:
    assert _steps(parser.parse("I need my hairbrush, can you get it"))[-1] == "return:user"


@pytest.mark.parametrize(
    ("command", "need"),
    [("the kids are thirsty", "thirst"), ("grandma is freezing", "keeping_warm"), ("my son is starving", "hunger"),
     ("the kids are so bored right now", "playing"),
     ("the eldest needs to cut some paper", "cutting")],  # "needs" parsed with "the", as a name
)
def test_a_state_of_someone_in_the_house_is_their_need(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    assert request.level == 4 and request.need == need


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("go 2 the kitchen n get the cup", ["navigate:kitchen", "search:cup", "approach:cup", "grasp_ready:cup"]),
        ("go to teh office", ["navigate:office"]),
        ("kitchen - grab the cup", ["navigate:kitchen", "search:cup", "approach:cup", "grasp_ready:cup"]),
        ("go to the walk-in pantry", ["navigate:walk-in pantry"]),
        ("bring me the box of photos", ["search:box of photos", "approach:box of photos",
                                        "grasp_ready:box of photos", "return:user"]),
        ("please go to the office, thank you so much", ["navigate:office"]),
        ("bring me the cup please, it's gone eight", ["search:cup", "approach:cup", "grasp_ready:cup", "return:user"]),
        ("go over to the kitchen, cariad", ["navigate:kitchen"]),  # a word of address, no second place
        ("pick up the ball of wool", ["search:ball of wool", "approach:ball of wool", "grasp_ready:ball of wool"]),
        ("helper, off you go to the study", ["navigate:study"]),  # how one household addresses errand
        ("please pop out to the porch, and mind the icy step", ["navigate:porch"]),  # advice, no second request
        ("go on into the kitchen there, good man", ["navigate:kitchen"]), ("nip into the office like a pet", ["navigate:office"]),
        ("hand me over the stapler", ["search:stapler", "approach:stapler", "grasp_ready:stapler", "return:user"]),
        ("find the usb stick with the demo on it", ["search:usb stick", "approach:usb stick"]),  # "on it" is no place
        ("grab the lunchboxes", ["search:lunchbox", "approach:lunchbox", "grasp_ready:lunchbox"]),  # tagger: "lunchboxe"
        ("look for the remote down the back of the sofa", ["navigate:sofa", "search:remote", "approach:remote"]),
        ("nip upstairs and grab my phone charger", ["search:phone charger", "approach:phone charger",  # a way of
                                                    "grasp_ready:phone charger", "return:user"]),      # going first
        ("bring my sisters teddy to her bed", ["search:teddy", "approach:teddy", "grasp_ready:teddy", "return:bed"]),
        ("head along to the nurses station", ["navigate:nurses station"]),  # no possessor without "my"
        ("get from the fridge one chocomel", ["navigate:fridge", "search:chocomel", "approach:chocomel",
                                              "grasp_ready:chocomel"]),  # tagged npadvmod, but counted
        ("fetch the esky from the garage", ["navigate:garage", "search:esky", "approach:esky",  # tagged npadvmod,
                                            "grasp_ready:esky", "return:user"]),               # but "the" names it
    ],
)
def test_typed_shorthand_headings_and_compound_names(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(("command", "need"), [("I'm so cold, going to have a nap by the fire", "keeping_warm"),
                                                ("I've got a long wait and nothing to read", "reading")])
def test_intentions_and_coordinated_nouns_stay_statements(parser: CommandParser, command: str, need: str) -> None:
    request = parser.parse(command)
    assert request.level == 4 and request.need == need


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("go and get the cup", FETCH),
        ("in the scullery, find the cup", ["navigate:scullery", "search:cup", "approach:cup"]),
        ("please find my cup, I think it's in the scullery", ["navigate:scullery", "search:cup", "approach:cup"]),
    ],
)
def test_go_and_get_headings_and_hedged_places(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == [s.format("cup") for s in steps]


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("I need you in the office right away", ["navigate:office"]),
        ("go into the office and stay there", ["navigate:office"]),
        ("bring me the cup, and be quick about it", FETCH_CUP),
        ("fetch the cup from the kitchen, the one on the top shelf",
         ["navigate:kitchen", "search:cup", "approach:cup", "grasp_ready:cup", "return:user"]),
        ("pick up the ball the dog left there", ["search:ball", "approach:ball", "grasp_ready:ball"]),
    ],
)
def test_acceptance_style_phrasings(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


def test_a_want_belongs_to_its_own_subject(parser: CommandParser) -> None:
    # "wish" is a verb of wanting, but here the speaker wishes someone well: no object to bring
    request = parser.parse("I have to call my mum to wish her a happy birthday")
    assert request.level == 4


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("fetch the jump leads", ["search:jump lead", "approach:jump lead", "grasp_ready:jump lead", "return:user"]),
        ("the office, go there", ["navigate:office"]),
        ("pick up the frisbee the dog left there", ["search:frisbee", "approach:frisbee", "grasp_ready:frisbee"]),
    ],
)
def test_names_the_tagger_splits_and_headings_to_go_to(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("pick up the kids' cup", ["search:cup", "approach:cup", "grasp_ready:cup"]),
        ("is it possible for you to fetch the cup", FETCH_CUP),
        ("can you find where I put the cup", ["search:cup", "approach:cup"]),
    ],
)
def test_possessives_possibility_frames_and_find_where(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps



@pytest.mark.parametrize(
    ("command", "steps"),
    [("the scullery, please", ["navigate:scullery"]),  # no label; WordNet: a room
     ("go check the loft", ["navigate:loft"]),  # loft: floor, level, storey
     ("search the vestibule", ["navigate:vestibule"]),
     ("have a look in the bathroom", ["navigate:bathroom"]),  # looking with nothing to find: go and look
     ("go to the kitchen and check the kitchen", ["navigate:kitchen"]),  # not twice
     ("check the snug for my slippers", ["navigate:snug", "search:slipper", "approach:slipper"])],
)
def test_rooms_by_wordnet_and_looking_in_a_place(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


_FETCH_WHISK = [s.format("whisk") for s in FETCH]


@pytest.mark.parametrize(("command", "steps"), [("hand me that whisk", _FETCH_WHISK),
                                                 ("hand me that whisk, I'm mid-recipe", _FETCH_WHISK),
                                                 ("go to the bathroom, sorry, I mean the wet room", ["navigate:wet room"])])
def test_a_noun_the_tagger_took_for_a_verb_and_rooms_named_by_adjectives(parser: CommandParser, command: str,
                                                                         steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [("go to lanai please", ["navigate:lanai"]),  # a noun only, tagged a verb
     ("get yourself to the utility room pronto", ["navigate:utility room"]),  # said of the verb
     ("shoot over to the rec room", ["navigate:rec room"]),  # an unlisted verb, then a path
     ("get the can opener out of the pantry", ["navigate:pantry", "search:can opener", "approach:can opener",
                                               "grasp_ready:can opener"]),  # one WordNet noun, tagged modal + verb
     ("bring teddy from my bedroom pleeease", ["navigate:bedroom", *[s.format("teddy") for s in FETCH]]),
     ("gimme my phone charger", [s.format("phone charger") for s in FETCH]),
     ("grab the cup and bring to the kitchen", ["search:cup", "approach:cup", "grasp_ready:cup", "return:kitchen"])],
)
def test_tagging_slips_mended_by_wordnet_and_spoken_spellings(parser: CommandParser, command: str,
                                                              steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [("it'd be great if you could make your way to the pantry", ["navigate:pantry"]),  # a wish that is a request
     ("I'd love it if you brought me the remote", [s.format("remote") for s in FETCH]),
     ("the garage is where I need you right now", ["navigate:garage"]),  # a place pointed at
     ("the porch, that's where you should go next", ["navigate:porch"]),
     ("swing by the study and then carry on to the landing", ["navigate:study", "navigate:landing"]),
     ("from the cellar, bring me two bottles of wine", ["navigate:cellar", *[s.format("bottle of wine") for s in FETCH]]),
     ("I need the hammer from the garage brought to the kitchen", ["navigate:garage", "search:hammer", "approach:hammer",
                                                                  "grasp_ready:hammer", "return:kitchen"]),
     ("I'd like you to be in the dining room when the guests arrive", ["navigate:dining room"]),
     ("be in the kitchen at six", ["navigate:kitchen"]),
     ("in the pantry there's a tin opener, fetch it", ["navigate:pantry", *[s.format("tin opener") for s in FETCH]]),
     ("I'd like my wallet brought to the hallway", ["search:wallet", "approach:wallet", "grasp_ready:wallet",
                                                    "return:hallway"]),  # a participle ends no name
     ("pick up the teddy bear the baby dropped", ["search:teddy bear", "approach:teddy bear", "grasp_ready:teddy bear"]),
     ("bring me my glasses", [s.format("glasses") for s in FETCH]),  # spectacles, not drinking glasses
     ("the charger I was using earlier, find it for me", ["search:charger", "approach:charger"]),  # a relative clause
     ("bring the glasses to the kitchen", ["search:glass", "approach:glass", "grasp_ready:glass", "return:kitchen"]),
     ("grab a brolly, it's chucking it down", ["search:brolly", "approach:brolly", "grasp_ready:brolly"])],  # tagged an adverb
)
def test_wishes_places_pointed_at_and_containers(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("could ya head over to the office please", ["navigate:office"]),
        ("go to the go to the kitchen", ["navigate:kitchen"]),
        ("could ya roll on over two the office", ["navigate:office"]),
        ("grab the cup form the kitchen", ["navigate:kitchen", "search:cup", "approach:cup", "grasp_ready:cup"]),
        ("grab a cup outta the kitchen", ["navigate:kitchen", "search:cup", "approach:cup", "grasp_ready:cup"]),
        ("lemme think uh go to the office", ["navigate:office"]),
        ("lemme get uh could ya fetch the mug", [s.format("mug") for s in FETCH]),
        ("please dear bring me the mug", [s.format("mug") for s in FETCH]),
        ("yo bot go to the kitchen real quick", ["navigate:kitchen"]),
        ("go in the bedroom of my son please", ["navigate:bedroom"]),
    ],
)
def test_speech_as_transcribed(parser: CommandParser, command: str, steps: list[str]) -> None:
    """Lower case, no punctuation, fillers, false starts and sound-alike slips, as a speech
    recogniser writes what was said."""
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("my son left his mug in the kitchen could you fetch it", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
        ("in the kitchen is my blue mug bring it please", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
    ],
)
def test_a_request_after_a_statement_without_a_comma(parser: CommandParser, command: str, steps: list[str]) -> None:
    """The request starts at "could you" or an action verb with its object, and "it" is the thing
    the statement spoke of, not the one who left it there."""
    assert _steps(parser.parse(command)) == steps


def test_a_bare_verb_after_the_and_a_noun_ends_the_name(parser: CommandParser) -> None:
    assert parser.parse("get me the hole punch").object == "hole punch"


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("in the kitchen search for the cup", ["navigate:kitchen", "search:cup", "approach:cup"]),
        ("please in office search my mug", ["navigate:office", "search:mug", "approach:mug"]),
        ("bring the mug to kitchen", ["search:mug", "approach:mug", "grasp_ready:mug", "return:kitchen"]),
        ("hand me quick the cup", [s.format("cup") for s in FETCH]),
        ("make yourself to the office", ["navigate:office"]),
        ("go into the office, dear, and then over to the kitchen", ["navigate:office", "navigate:kitchen"]),
        ("go to the office, then the kitchen, quick as you can", ["navigate:office", "navigate:kitchen"]),
        ("bring me a cup, please, fast", [s.format("cup") for s in FETCH]),
        ("would it kill you to fetch me a mug", [s.format("mug") for s in FETCH]),
        ("I would be most grateful if you could fetch my cup", [s.format("cup") for s in FETCH]),
        ("I could do with my walking stick", [s.format("walking stick") for s in FETCH]),
        ("OK robot, I'll have a cup", [s.format("cup") for s in FETCH]),
    ],
)
def test_word_order_and_idioms_of_other_speakers(parser: CommandParser, command: str, steps: list[str]) -> None:
    """A place said first, a missing article, a manner word before the object, a word of address
    between commas, indirect requests and "could do with"."""
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "code"),
    [
        ("would you happen to know what day it is", "QUESTION"),
        ("set the thermostat to twenty degrees", "UNKNOWN_ACTION"),
        ("set the cup on the table", "OUT_OF_SCOPE"),
        ("set the cup down on the windowsill", "OUT_OF_SCOPE"),
        ("find my grandson Tommy", "OUT_OF_SCOPE"),
        ("sorry, ignore me", "NONSENSE"),
        ("please tell Sarah that dinner is ready", "OUT_OF_SCOPE"),  # a name told something is a person
        ("go and say hello to the neighbours", "OUT_OF_SCOPE"),
        ("tell me how many cups are in the kitchen", "OUT_OF_SCOPE"),  # counting, however asked
        ("hand me another one", "MISSING_TARGET"),  # nothing said before it
        ("could you grab a couple for me?", "MISSING_TARGET"),
        ("how long until the kettle boils?", "QUESTION"),  # the clause after "until" is the question's
        ("make the bed in the guest room", "UNKNOWN_ACTION"),  # a guest room is no guest
        ("umm... err... hmm!!", "EMPTY"),
        ("um", "EMPTY"),  # only hesitation: said, but empty
        ("uh hmm um", "EMPTY"),
        ("hmm...", "EMPTY"),
    ],
)
def test_setting_naming_people_asking_and_hesitating(parser: CommandParser, command: str, code: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == code


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("me need the mug, you bring please", [s.format("mug") for s in FETCH]),
        ("into the office you go", ["navigate:office"]),
        ("in kitchen is my cup, please you bring it", ["navigate:kitchen"] + [s.format("cup") for s in FETCH]),
        ("have a look down the side of the sofa for the remote", ["navigate:sofa", "search:remote", "approach:remote"]),
        ("give me the pringles", [s.format("pringles") for s in FETCH]),
    ],
)
def test_broken_english_parts_of_places_and_foreign_names(parser: CommandParser, command: str, steps: list[str]) -> None:
    """"me need", a place before "you go", "please you bring it"; the side of a sofa is the sofa;
    a plural English does not have is kept as said."""
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("go 2 the office fam", ["navigate:office"]),
        ("bruh just go to the kitchen adn then the office", ["navigate:kitchen", "navigate:office"]),
        ("grab the cup fro the kitchen 🙏", ["navigate:kitchen", "search:cup", "approach:cup", "grasp_ready:cup"]),
        ("move ur butt to the office 😂", ["navigate:office"]),
        ("go to teh office then the kitchen then my bedroom", ["navigate:office", "navigate:kitchen", "navigate:bedroom"]),
        ("start at the kitchen, then carry on to the office", ["navigate:kitchen", "navigate:office"]),
        ("make a trip to the kitchen, then the office", ["navigate:kitchen", "navigate:office"]),
        ("Carer here, go to the kitchen and then the office", ["navigate:kitchen", "navigate:office"]),
        ("I'd be ever so grateful if you'd go to the office", ["navigate:office"]),
        ("Kindly proceed to the office, young man.", ["navigate:office"]),
        ("bring me the tartan blanket", [s.format("blanket") for s in FETCH]),
        ("please find the cherry pitter", ["search:cherry pitter", "approach:cherry pitter"]),
    ],
)
def test_chat_slang_care_home_speech_and_rare_names(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("why don't you go to the office?", ["navigate:office"]),
        ("how about fetching the mug from the kitchen?", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
        ("would you mind going to the kitchen and fetching a cup?", ["navigate:kitchen"] + [s.format("cup") for s in FETCH]),
        ("would you be able to find the mug in the office?", ["navigate:office", "search:mug", "approach:mug"]),
        ("no need to hurry, just go to the office", ["navigate:office"]),
        ("don't worry about the mess, just bring me a cup", [s.format("cup") for s in FETCH]),
        ("don't forget to bring the mug from the kitchen", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
        ("forget the cup, fetch me the mug", [s.format("mug") for s in FETCH]),
        ("stop what you're doing and bring me the cup", [s.format("cup") for s in FETCH]),
        ("go to the office, no rush", ["navigate:office"]),
    ],
)
def test_suggestions_reassurances_and_cancellations_are_requests(parser: CommandParser, command: str,
                                                                  steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("go to the kitchen first, and when you're finished there head to the office", ["navigate:kitchen", "navigate:office"]),
        ("look for my mug and once you find it bring it to me", [s.format("mug") for s in FETCH]),
        ("find my mug, it should be in the kitchen, and bring it to me", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
        ("go to the sofa, the remote should be there, and hand it to me", ["navigate:sofa"] + [s.format("remote") for s in FETCH]),
        ("go to the office, then get me the mug and the cup", ["navigate:office"] + [s.format("mug") for s in FETCH]
         + [s.format("cup") for s in FETCH]),
        ("bring the mug to the kitchen and the cup there too", ["search:mug", "approach:mug", "grasp_ready:mug", "return:kitchen",
                                                                 "search:cup", "approach:cup", "grasp_ready:cup", "return:kitchen"]),
        ("go to the office and fetch me the mug, then the hole punch", ["navigate:office"] + [s.format("mug") for s in FETCH]
         + [s.format("hole punch") for s in FETCH]),
    ],
)
def test_steps_that_end_before_the_next_and_say_it_there_and_me_once(parser: CommandParser, command: str,
                                                                       steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("fetch a few mugs from the kitchen", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
        ("bring half a dozen cups to the kitchen", ["search:cup", "approach:cup", "grasp_ready:cup", "return:kitchen"]),
        ("go to the kitchen and fetch the washing-up liquid", ["navigate:kitchen"] + [s.format("washing-up liquid") for s in FETCH]),
        ("this cup is chipped, bring me another one", [s.format("cup") for s in FETCH]),
        ("my mug has cracked, fetch me a new one", [s.format("mug") for s in FETCH]),
        ("grab the blue ceramic teapot", ["search:teapot", "approach:teapot", "grasp_ready:teapot"]),
        ("could you grab three wine glasses?", ["search:wine glass", "approach:wine glass", "grasp_ready:wine glass"]),
        ("fetch the mug from the top shelf of the bookcase", ["navigate:bookcase"] + [s.format("mug") for s in FETCH]),
        ("carry the mug round to the kitchen", ["search:mug", "approach:mug", "grasp_ready:mug", "return:kitchen"]),
        ("go and park yourself beside the sofa", ["navigate:sofa"]),
        ("go and wait at the bottom of the stairs", ["navigate:stairs"]),
        ("grab the mug off the arm of the sofa", ["navigate:sofa", "search:mug", "approach:mug", "grasp_ready:mug"]),
    ],
)
def test_quantities_new_ones_materials_and_parts_of_places(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("once you're done charging, drive to the office", ["navigate:office"]),
        ("in half an hour go to the kitchen, then come back to the office", ["navigate:kitchen", "navigate:office"]),
        ("in five minutes, bring me my mug", [s.format("mug") for s in FETCH]),
        ("I'm off to work soon so fetch my mug from the office", ["navigate:office"] + [s.format("mug") for s in FETCH]),
        ("first go to the office, after that look for the mug", ["navigate:office", "search:mug", "approach:mug"]),
        ("Bring me the Band-Aids from the bathroom.", ["navigate:bathroom"] + [s.format("band-aid") for s in FETCH]),
        ("bring me my mug before school", [s.format("mug") for s in FETCH]),  # when, not a second thing
        ("go to the kitchen before the office", ["navigate:kitchen", "navigate:office"]),  # a place: a step
        ("fetch the next mug from the office", ["navigate:office"] + [s.format("mug") for s in FETCH]),
        ("take yourself off to the kitchen", ["navigate:kitchen"]),
        ("get urself down to the kitchen", ["navigate:kitchen"]),
        ("go to the, sorry, I mean go over to the kitchen", ["navigate:kitchen"]),  # said again from its verb
        ("bring me the, er, mug", [s.format("mug") for s in FETCH]),
        ("would you be so good as to go to the kitchen?", ["navigate:kitchen"]),
        ("bring me the mug, and thank you in advance", [s.format("mug") for s in FETCH]),
        ("go to office then kitchen", ["navigate:office", "navigate:kitchen"]),  # "kitchen" tagged a verb
        ("go to the kitchen, por favor", ["navigate:kitchen"]),  # other languages' please and address
        ("fetch the mug, beta", [s.format("mug") for s in FETCH]),
        ("go to the office and at the end the kitchen", ["navigate:office", "navigate:kitchen"]),
        ("listen, bring me the mug", [s.format("mug") for s in FETCH]),
        ("you go to the office and you bring the mug", ["navigate:office"] + [s.format("mug") for s in FETCH]),
        ("hand me the mug from yesterday", [s.format("mug") for s in FETCH]),  # a time, no place
        ("fetch my spectacles", [s.format("spectacles") for s in FETCH]),
        ("bring me my big woolly mug", [s.format("mug") for s in FETCH]),  # "woolly" tagged an adverb
    ],
)
def test_times_and_reasons_around_a_request(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("mug, kitchen", ["navigate:kitchen"] + [s.format("mug") for s in FETCH]),
        ("office: the cup please", ["navigate:office"] + [s.format("cup") for s in FETCH]),
        ("my mug from the office", ["navigate:office"] + [s.format("mug") for s in FETCH]),
        ("the mug?", [s.format("mug") for s in FETCH]),
    ],
)
def test_fragments_of_a_thing_and_its_place(parser: CommandParser, command: str, steps: list[str]) -> None:
    """No verb: a thing errand knows and where it is, in either order, or the thing asked for."""
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("please go to the office, the baby's asleep so be quiet", ["navigate:office"]),
        ("get yourself down to the kitchen", ["navigate:kitchen"]),
        ("I've lost my mug, can you look for it?", ["search:mug", "approach:mug"]),
    ],
)
def test_how_things_are_after_a_step_and_getting_oneself_somewhere(parser: CommandParser, command: str,
                                                                    steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("mmm... so sleepy... go to the... the office", ["navigate:office"]),
        ("bring me... the thingy... the mug!! hic", [s.format("mug") for s in FETCH]),
        ("HURRY HURRY, fetch the mug!!!", [s.format("mug") for s in FETCH]),
        ("oh wonderful, another day of you standing there. Go to the office.", ["navigate:office"]),
        ("wheee, go to the kitchen! the KITCHEN!", ["navigate:kitchen"]),
        ("go to the kitchen. then the office. whatever.", ["navigate:kitchen", "navigate:office"]),
        ("can go to the office for me or not?", ["navigate:office"]),
        ("away you go to the kitchen", ["navigate:kitchen"]),
        ("go to the kitchen lah", ["navigate:kitchen"]),
        ("go down the cellar", ["navigate:cellar"]),
        ("kindly do the needful and bring my specs", [s.format("specs") for s in FETCH]),
        ("Robot plese go to the office", ["navigate:office"]),
        ("go to the kitchen and is there a mug?", ["navigate:kitchen"]),  # the question asks nothing to do
        ("Go to the hall, the postman's due any minute.", ["navigate:hall"]),  # 's is "is": no step
    ],
)
def test_emotion_pauses_and_englishes_of_the_world(parser: CommandParser, command: str, steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize(
    ("command", "steps"),
    [
        ("Mr Patel needs his mug", [s.format("mug") for s in FETCH]),
        ("my son wants the cup from the office", ["navigate:office"] + [s.format("cup") for s in FETCH]),
        ("she needs her thick mug", [s.format("mug") for s in FETCH]),  # "thick" describes this one
    ],
)
def test_the_want_of_someone_the_speaker_looks_after_is_brought(parser: CommandParser, command: str,
                                                               steps: list[str]) -> None:
    assert _steps(parser.parse(command)) == steps


@pytest.mark.parametrize("command", ["he wanted his mug at six", "the cup wants the mug"])
def test_a_want_gone_by_or_of_no_person_is_no_request(parser: CommandParser, command: str) -> None:
    with pytest.raises(CommandError):
        parser.parse(command)


@pytest.mark.parametrize("command", ["go fetch", "go and get"])
def test_going_to_do_something_to_nothing_misses_its_target(parser: CommandParser, command: str) -> None:
    with pytest.raises(CommandError) as caught:
        parser.parse(command)
    assert caught.value.code == "MISSING_TARGET"

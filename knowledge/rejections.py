"""Why a command is rejected: the checks and the messages of the command parser.

Each rejection is a ``CommandError`` with a code from ``executive.errors.REJECTION_CODES`` and a
message that says what was understood and what is missing:

    raise missing_target("fetch", VerbClass.BRING)
    # understood the action 'fetch' but not what to fetch: name an object (e.g. 'bring me a cup')
"""

from __future__ import annotations

from executive.errors import CommandError
from knowledge.verb_classes import VerbClass

MAX_WORDS = 40
MAX_CHARS = 300

EXAMPLES = "'go to the kitchen', 'bring me a glass' or 'I am thirsty'"

QUESTION_WORDS = frozenset("where what which who whom whose why how when".split())
QUESTION_AUXILIARIES = frozenset("is are was were do does did have has am shall".split())
NEGATIONS = frozenset({"not", "n't", "never", "dont", "don't", "nt"})

# People (and pets) are out of scope: errand neither finds nor delivers to anyone but its user.
PEOPLE = frozenset(
    """wife husband mom mum mother dad father parent parents grandma granny grandmother grandpa
    grandfather grandparent kid kids child children son daughter baby boy girl guest guests friend
    friends brother sister boss neighbor neighbour man woman person people everyone everybody
    somebody someone anybody anyone guy aunt uncle cousin partner boyfriend girlfriend visitor
    visitors doctor nurse patient cat dog puppy kitten pet roommate flatmate family grandson granddaughter
    grandchild grandchildren grandkid grandkids nephew niece toddler teenager teen hubby nan nana nanna
    gran grandad granddad auntie husband sibling twin lodger babysitter nanny helper maid housekeeper carer missus missis yaya lola lolo driver bhaiya didi""".split()
)
ANIMALS = frozenset("cat dog puppy kitten pet".split())  # in PEOPLE; feeding one is an action errand lacks
# Verbs whose object, when a name, is a person: "tell Sarah", "wake Tom".
TELLING_VERBS = frozenset("tell ask remind wake call greet thank help text email phone ring".split())


def empty() -> CommandError:
    return CommandError(f"the command is empty; try {EXAMPLES}", code="EMPTY")


def too_long(words: int) -> CommandError:
    return CommandError(
        f"the command is too long ({words} words; at most {MAX_WORDS}): give one short request at a time",
        code="TOO_LONG",
    )


def nonsense(text: str) -> CommandError:
    return CommandError(
        f"found no request in {text!r}: no action, object, place or need errand knows; try {EXAMPLES}",
        code="NONSENSE",
    )


def unknown_action(verb: str, rest: str) -> CommandError:
    about = f" ({rest})" if rest else ""
    return CommandError(
        f"understood the action {verb!r}{about}, but errand cannot {verb}; it can go to a place, "
        "find, pick up or bring an object",
        code="UNKNOWN_ACTION",
    )


def question(text: str) -> CommandError:
    return CommandError(
        f"{text!r} is a question; errand takes requests such as 'find the keys' or 'go to the kitchen'",
        code="QUESTION",
    )


def negation(said: str) -> CommandError:
    return CommandError(
        f"understood a negated request ({said!r}); errand only takes things to do, "
        "not things to avoid",
        code="NEGATION",
    )


def out_of_scope(what: str) -> CommandError:
    return CommandError(f"understood {what}, but that is outside what errand does "
                        "(it goes to places and finds, picks up or brings objects to you)",
                        code="OUT_OF_SCOPE")


# An example of a whole request per verb class, for the message of a request that lacks its target.
_EXAMPLE_OF: dict[VerbClass | None, str] = {
    VerbClass.NAVIGATE: "'go to the kitchen'",
    VerbClass.FIND: "'find the keys'",
    VerbClass.TAKE: "'pick up the cup'",
    VerbClass.BRING: "'bring me a cup'",
}
# The particle a verb needs before its object ("look for the keys", "pick up the cup").
_PARTICLE = {"look": "look for", "pick": "pick up", "search": "search for", "hunt": "hunt for"}


def missing_target(verb: str, verb_class: VerbClass | None = None, *, needs: str | None = None) -> CommandError:
    """'bring me': the action was understood, its object (or place) was not."""
    navigate = verb_class is VerbClass.NAVIGATE
    said = verb if navigate else _PARTICLE.get(verb, verb)
    needs = needs or ("name a place" if navigate else "name an object")
    example = _EXAMPLE_OF.get(verb_class, "'go to the kitchen' or 'bring me a cup'")
    return CommandError(f"understood the action {said!r} but not {'where' if navigate else 'what'} to {said}: "
                        f"{needs} (e.g. {example})", code="MISSING_TARGET")


def gerund(verb: str) -> str:
    """'put' -> 'putting', 'place' -> 'placing', 'follow' -> 'following'."""
    if verb.endswith("e") and not verb.endswith("ee") and len(verb) > 2:
        return verb[:-1] + "ing"
    vowels = "aeiou"
    if (len(verb) in (3, 4) and verb[-1] not in vowels + "wxy" and verb[-2] in vowels
            and verb[-3] not in vowels):
        return verb + verb[-1] + "ing"
    return verb + "ing"

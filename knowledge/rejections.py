"""Why a command is rejected: the checks and the messages of the command parser.

Each rejection is a ``CommandError`` with a code from ``executive.errors.REJECTION_CODES`` and a
message that says what was understood and what is missing:

    raise missing_target("bring", understood="bring (to you)")
"""

from __future__ import annotations

from executive.errors import CommandError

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
    visitors doctor nurse patient cat dog puppy kitten pet roommate flatmate family""".split()
)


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


def negation(verb: str, rest: str) -> CommandError:
    about = f" {rest}" if rest else ""
    return CommandError(
        f"understood a negated request (not to {verb}{about}); errand only takes things to do, "
        "not things to avoid",
        code="NEGATION",
    )


def out_of_scope(what: str) -> CommandError:
    return CommandError(f"understood {what}, but that is outside what errand does "
                        "(it goes to places and finds, picks up or brings objects to you)",
                        code="OUT_OF_SCOPE")


def missing_target(verb: str, *, needs: str = "an object") -> CommandError:
    return CommandError(f"understood the action {verb!r} but not what to {verb}: name {needs} "
                        f"(e.g. '{verb} the mug')", code="MISSING_TARGET")

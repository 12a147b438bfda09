"""Word lists of the command parser: prepositions, particles, clause breaks, determiners and the
words that name the user, a thing referred back to, a part, a container or a description.

    rules.PLACE_PREPOSITIONS, rules.CLAUSE_BREAKS, rules.wants(token)

The rewrites of the text before tagging are in ``parse_tidy``.
"""

from __future__ import annotations

# Prepositions that introduce a place (source or destination) or an object.
PLACE_PREPOSITIONS = frozenset(
    "in on at from inside onto off under near by beside behind within outside below above down".split()
)
DESTINATION_PREPOSITIONS = frozenset({"to", "into", "towards", "toward", "onto"})
MULTIWORD_PREPOSITIONS = {
    ("next", "to"): "near",
    ("out", "of"): "from",
    ("off", "of"): "from",
    ("inside", "of"): "in",
    ("in", "front", "of"): "near",
    ("on", "top", "of"): "on",
    ("close", "to"): "near",
    ("back", "to"): "to",
    ("over", "to"): "to",
    ("up", "to"): "to",
    ("down", "to"): "to",
    ("back", "into"): "into",
    ("over", "into"): "into",
}
# Prepositions of a path: a verb errand does not know, followed by one of these and a place, is a
# manner of going there ("pop into the den", "swing by the foyer", "scoot over to the bookcase").
PATH_PREPOSITIONS = frozenset({"to", "into", "towards", "toward", "onto", "by", "past", "round", "around"})
# Verbs of where to be, not of an action: with a path or a place they mean going there ("go and
# stand by the cooker", "stop by the kitchen", "wait at the door").
POSTURE_VERBS = frozenset({"stand", "stop", "wait", "stay", "park", "hang", "hover", "be"})
# The speaker's body: "my toes are numb" is about the speaker, "my cat is sleeping" is not.
BODY_PARTS = frozenset("""hand finger foot toe head mouth tooth teeth nose eye back leg arm stomach tummy belly
    throat skin hair lip ear face neck shoulder knee body""".split())
REFLEXIVES = frozenset({"yourself", "yourselves", "itself"})
# Words between a motion verb and its preposition ("walk over to", "go straight to").
VERB_PARTICLES = frozenset("up over back down out along away around round".split())
MOTION_PARTICLES = frozenset("over back down up straight right directly across around round out away along on".split())

CLAUSE_BREAKS = frozenset({",", ";", "and", "then", "afterwards", "afterward", "after", "next", "finally", "also",
                           "plus", "but", "&", ":", "before", "while", "because", "since", "unless", "until", "when",
                           "?", "!", "."})  # "where's my phone? find it please": a question, then the request
CLAUSE_FILLERS = frozenset(
    "then and also next finally first now please just quickly afterwards afterward after so ok okay "
    "then, immediately again".split()
)

USER_WORDS = frozenset({"me", "us", "myself", "ourselves", "here"})
ANAPHORS = frozenset({"it", "them", "this", "that", "these", "those", "one", "ones"})
INDEFINITES = frozenset({"something", "anything", "stuff", "things", "thing", "whatever", "somethin", "sth"})

# "a piece of paper" names paper; "a glass of water" names a glass of water.
PARTITIVES = frozenset("piece bit pair slice couple lot bunch handful some few set drop".split()
                       # and parts of a thing, where to look: "down the side of the couch"
                       + "side top bottom back front corner end edge middle underside shelf foot arm seat surface".split())
CONTAINERS = frozenset("glass cup bottle can box bag carton jar tin mug bowl plate packet pack tube roll bar "
                       "pot kettle jug pitcher flask basket tray ball sheet reel beaker tumbler".split())

# Words naming a plural thing ("scissors"): kept plural instead of singularised.
PLURALIA_TANTUM = frozenset(
    """scissors pliers headphones earphones earbuds sunglasses binoculars tongs tweezers trousers jeans pants
    shorts pajamas pyjamas clothes chips crisps dice lego goggles tights leggings shears clippers glasses_case stairs
    specs spectacles eyeglasses strippers togs
    cutlery news""".split()
)

# Adjectives that describe an instance, not the kind of thing ("the red mug" is a mug).
DESCRIPTIVE_ADJECTIVES = frozenset(
    """red blue green yellow black white brown pink purple grey gray orange golden silver big small little
    large tiny huge clean dirty empty full old new cold hot warm fresh nice favourite favorite other same
    wooden plastic metal heavy long short whole entire cute broken open closed wet dry own last first second
    third next usual spare extra good best lovely beautiful pretty clear sharp blunt round square tall
    light dark tartan woolly woollen knitted fluffy soft striped spotty checked plaid velvet leather cotton
    wrong lace wool silk linen denim suede porcelain ceramic copper bamboo wicker cashmere satin tweed corduroy lost
    missing muddy dusty greasy grubby smelly soggy sandy filthy mucky damp stained torn ripped cracked chipped
    wee yon gold thick thin stray odd""".split()
)
# Words of how many, dropped from a name ("a few napkins", "half a dozen eggs"); alone, the thing
# said before ("grab a couple").
QUANTITIES = frozenset("few several dozen half couple lots plenty various numerous many".split()
)

WANT_VERBS = frozenset("want need like love use fancy crave desire require prefer wish".split())
# Verbs of liking state a want only with "would": "I'd like a tea", not "I like the new curtains".
LIKING_VERBS = frozenset("like love prefer enjoy".split())

# What is watched as it is broadcast ("the snooker's about to start", "the big match is on the
# box"): parse_need_grammar.a_show_starting and parse_need_things' watching-TV rule.
SHOWS = frozenset("""game match final snooker cricket football footy soccer rugby derby race show episode film movie
    news programme program series soap quiz documentary darts tennis golf boxing fight broadcast""".split())


def wants(verb) -> bool:
    """Whether a token is a verb of wanting here: want, need, fancy ..., or like/love with would."""
    lemma = verb.lemma_.lower()
    if lemma in LIKING_VERBS:
        return any(c.dep_ == "aux" and c.lower_ in {"would", "'d", "d", "should"} for c in verb.children)
    return lemma in WANT_VERBS

"""The grammar of a stated need: who wants, what they want to do, and whether a need word is said
of the speaker (or someone of the house) now. Used by ``parse_needs.NeedReader``.

    wanted_action(span)          # (verb, "fasten them at corner") of "I need to fasten them at the corner"
    speaker_needs(label, span)   # whether "thirsty" in "the kids are thirsty" states their need
    told_of_others(span)         # "the baby slept through the night": an event, no situation
"""

from __future__ import annotations

import knowledge.spacy_support  # noqa: F401  (before spaCy: it keeps torch out)
from spacy.tokens import Span, Token

from knowledge import parse_rules as rules
from knowledge import rejections
from knowledge.verb_classes import VERB_LEXICON, VerbClass

STATE_TAGS = frozenset({"JJ", "JJR", "JJS", "VBN"})
STATE_DEPS = frozenset({"acomp", "ROOT", "attr", "oprd", "conj", "xcomp", "ccomp"})
PRESENT_TAGS = frozenset({"VBG", "VBP", "VBZ", "VB"})
SPEAKER = frozenset({"i", "we"})
PAST_TIMES = frozenset({"yesterday", "ago", "earlier", "formerly", "once", "already"})
PAST_UNITS = frozenset("morning afternoon night week weekend month year summer winter spring autumn fall time monday tuesday "
                        "wednesday thursday friday saturday sunday christmas holiday holidays".split())
WANTING = rules.WANT_VERBS | {"have", "got", "gotta", "wanna", "must", "feel"}
# Words of longing for a thing whatever their part of speech: "dying for", "desperate for", "time for".
LONGING = frozenset("beg die long yearn itch ache desperate time mood ready about gasp".split())  # "about to fry"
LONGING_BY_HYPERBOLE = frozenset({"murder", "kill"})  # with "could" or "would" only


_ANYONE = frozenset("somebody someone anybody anyone everyone everybody".split())  # not one of the house
WANT_FRAMES = frozenset({"want", "need", "like", "love", "have", "must", "got", "gotta", "wanna", "wish", "try"})


def wanted_action(span: Span) -> tuple[Token, str] | None:
    """(verb, "verb and its complements") of 'I need to X ...', 'I'd like to X', 'I must X', or None.
    Subordinate clauses ('before I forget it') are left out; the one who wants is the speaker or
    someone of the house (``household_subject``), or it is the speaker's "let's"."""
    for tok in span:
        fancied = tok.tag_ == "VBG" and tok.dep_ == "xcomp" and (  # "I fancy listening to ..."
            tok.head.lemma_.lower() == "fancy"  # (and "I would like steeping ...", as tidying says it)
            or (tok.head.lower_ == "like" and any(c.lower_ in {"would", "'d"} for c in tok.head.children)))
        felt_like = (tok.tag_ == "VBG" and tok.dep_ == "pcomp" and tok.head.lower_ == "like"
                     and tok.head.head.lemma_.lower() == "feel")  # "I feel like watching some TV"
        in_the_mood = tok.tag_ == "VB" and any(c.lower_ == "to" and c.dep_ == "aux" for c in tok.children) and any(
            t.lower_ == "mood" for t in span.doc[max(span.start, tok.i - 4) : tok.i])
        if in_the_mood:  # "I'm in the mood to watch something on the telly"
            frame = tok.head if tok.dep_ in {"advcl", "xcomp"} else tok.head.head.head
            if household_subject(frame):
                kept = [t for t in tok.subtree if span.start <= t.i < span.end and t.dep_ != "aux" and not t.is_punct]
                words = [t.lower_ for t in kept if t.tag_ != "PRP$" and t.pos_ != "DET"]
                if words:
                    return tok, " ".join(words)
        if tok.pos_ != "VERB" or (tok.tag_ not in {"VB", "VBP"} and not fancied and not felt_like):
            continue
        frame = tok.head if tok.dep_ == "xcomp" else tok.head.head if felt_like else tok
        fancied = fancied or felt_like
        if tok.dep_ == "conj" and tok.head.dep_ == "xcomp":
            frame = tok.head.head  # "I need to answer my emails and update a spreadsheet"
        if tok.dep_ == "relcl" and tok.head.lower_ in rules.INDEFINITES and tok.head.dep_ == "dobj":
            frame = tok.head.head  # "I need something to fry these onions in"
        if (tok.dep_ == "relcl" and tok.head.lower_ == "nothing" and tok.head.dep_ == "dobj"
                and tok.head.head.lemma_.lower() in {"have", "get"}):
            frame = tok.head.head  # a lack is a want: "I've got nothing to write with"
        modal = any(c.lower_ in {"must", "should", "gotta"} and c.dep_ == "aux" for c in tok.children)
        suggested = tok.head.lemma_.lower() == "let" and any(c.dep_ == "nsubj" and c.lower_ in {"'s", "us"}
                                                              for c in tok.children)  # "let's brew some tea"
        if suggested:
            frame = tok
        elif frame is not tok and frame.lemma_.lower() not in WANT_FRAMES and frame.lower_ not in WANT_FRAMES and not fancied:
            continue  # (the lemma of "I've got to" is get)
        elif frame is not tok and frame.lemma_.lower() in rules.LIKING_VERBS and not rules.wants(frame):
            continue  # "I like to read in bed" is a habit
        elif frame is tok and not modal:
            continue
        if not suggested and not household_subject(frame):
            continue
        kept = [t for t in tok.subtree if span.start <= t.i < span.end
                and not _in_a_subordinate_clause(t, tok)
                and t.dep_ != "aux" and not t.is_punct and not (t.dep_ == "nsubj" and t.head is tok)]
        kept = [t for t in kept if t.tag_ != "PRP$" and t.pos_ != "DET"]
        said = " ".join(t.lower_ for t in kept)
        if a_tool_for(said):
            return tok, said  # its "it" is what a tool is used on: parse_needs._with_antecedent
        if kept:
            return tok, " ".join(_antecedent(t, span) or t.lower_ for t in kept)
    return needed_doing(span)


def a_tool_for(action: str) -> bool:
    """Whether a wanted action asks for a tool to do it with: "eat it with", "cut the tape with"."""
    words = action.split()
    return len(words) > 2 and words[-1] == "with"


def _in_a_subordinate_clause(token: Token, verb: Token) -> bool:
    """Whether ``token`` of ``verb``'s subtree is in a clause of its own ("... before I *forget*
    it"), left out of the action."""
    return any(a.dep_ in {"advcl", "mark"} and a.i != verb.i and verb in a.ancestors for a in [token, *token.ancestors])


def needed_doing(span: Span) -> tuple[Token, str] | None:
    """(verb, "verb thing ...") of a thing that needs something done to it: "the nut needs
    *tightening*" (tighten nut), "a picture hook that needs *knocking* into the plaster" (knock
    picture hook into plaster); not of a person ("the grandkids need entertaining")."""
    for tok in span:
        passive = tok.tag_ == "VBN" and any(c.dep_ == "auxpass" for c in tok.children)
        if tok.tag_ != "VBG" and not passive:
            continue
        if tok.dep_ == "xcomp" and tok.head.lemma_.lower() in ({"need", "have"} if passive else {"need", "want"}):
            frame = tok.head  # "... it has to be cut shorter", "it needs to be sealed"
        elif not passive and any(c.dep_ == "aux" and c.lower_ in {"need", "needs"} for c in tok.children):
            frame = tok  # "the nut needs tightening", parsed with "needs" as its auxiliary
        elif passive and any(c.dep_ == "aux" and c.lower_ in {"must", "should"} for c in tok.children):
            frame = tok  # "this one must be stapled"
        else:
            continue
        subject = next((c for c in [*frame.children, *(g for a in frame.children if a.dep_ == "aux" for g in a.children)]
                        if c.dep_ in {"nsubj", "nsubjpass"}), None)
        rest = [t.lower_ for t in tok.subtree if t.i > tok.i and span.start <= t.i < span.end and not t.is_punct
                and t.pos_ != "DET" and t.tag_ != "PRP$"
                and not _in_a_subordinate_clause(t, tok)]
        if passive and subject is not None and subject.lower_ in {"it", "they"}:
            named = _antecedent_of_subject(subject, span)
            if named is not None:  # "this plank is too long for the rack, it has to be cut shorter"
                return tok, " ".join([tok.lemma_.lower(), named, *rest])
        if subject is None and frame.dep_ == "conj":  # "this plank is too long and needs sawing"
            subject = next((c for c in frame.head.children if c.dep_ == "nsubj"), None)
        if subject is not None and subject.tag_ == "WDT" and frame.dep_ == "relcl":
            subject = frame.head  # "a hook that needs knocking in"
        if subject is None or subject.pos_ not in {"NOUN", "PROPN"} or subject.lower_ in rejections.PEOPLE:
            continue
        clause = {t.i for t in frame.subtree} if frame.dep_ == "relcl" else set()
        thing = [t for t in subject.subtree if t.i not in clause and t.pos_ != "DET" and t.tag_ != "PRP$"
                 and not t.is_punct]
        return tok, " ".join([tok.lemma_.lower(), *(t.lower_ for t in thing), *rest])
    return None


def _antecedent_of_subject(pronoun: Token, span: Span) -> str | None:
    """The thing "it"/"they" as the subject of a clause stands for: the subject of the clause
    before ("this plank is too long, it has to be cut"), else its nearest noun."""
    before = [t for t in span.doc[: span.start] if t.pos_ == "NOUN" and t.lower_ not in rejections.PEOPLE]
    if not before:
        return None
    subjects = [t for t in before if t.dep_ in {"nsubj", "nsubjpass"}]
    return (subjects or before)[-1].lower_


def _antecedent(pronoun: Token, span: Span) -> str | None:
    """The thing an object pronoun of the wanted action stands for, named earlier in the command:
    "there's spinach wedged between my *teeth*, I want to give *them* a proper scrub" (the last
    noun before the clause, plural for "them", not a person); "I've reached the last page of my
    *novel* and want to start another *one*"."""
    plural = {"them": True, "it": False, "one": False}.get(pronoun.lower_)
    if plural is None or pronoun.dep_ not in {"dobj", "pobj", "dative"}:
        return None
    if pronoun.lower_ == "one" and not any(c.lower_ in {"another", "new"} for c in pronoun.children):
        return None  # only "another one", "a new one": "one" is a number otherwise
    for tok in reversed(span.doc[: span.start]):
        if tok.pos_ != "NOUN" or tok.lower_ in rejections.PEOPLE:
            continue
        if ("Plur" in tok.morph.get("Number")) == plural:
            return tok.lower_
        return None  # the nearest noun does not agree: no guess further back
    return None


HOUSEHOLD_PRONOUNS = frozenset({"i", "we", "he", "she", "they"})


def of_the_household(subject: Token) -> bool:
    """The speaker or a person of the house: "I", "grandpa", "the kids", "my little one"."""
    word = subject.lower_
    if word in HOUSEHOLD_PRONOUNS or word in rejections.PEOPLE - rejections.ANIMALS - _ANYONE:
        return True
    if word == "old" and subject.i >= 2 and subject.doc[subject.i - 2].lower_ == "year":
        return True  # "the nine-year-old"
    if word in {"eldest", "youngest", "oldest"} and any(c.lower_ in {"my", "our", "the"} for c in subject.children):
        return True  # "the eldest", "our youngest"
    return word == "one" and any(c.lower_ in {"my", "our", "the", "little"} for c in subject.children)  # "my little one"


def household_subject(verb: Token) -> bool:
    """Whether the one who wants is someone errand serves: the speaker, a person of the house
    ("grandpa wants to ...", "my little one wants to ..."), or, for a verb coordinated with one
    that has such a subject, that subject ("I've reached the last page and want to ...")."""
    subjects = [c for c in verb.children if c.dep_ == "nsubj"]
    if not subjects and verb.dep_ == "conj":
        subjects = [c for c in verb.head.children if c.dep_ == "nsubj"]
    return any(of_the_household(subject) for subject in subjects)


def done_by_the_speaker(span: Span) -> dict[int, str]:
    """Edits (token index -> new word, "" to drop it) that put a household member who did something
    as "I", and their things as "my": "the toddler just knocked his juice all over the carpet" is
    read as "I just knocked my juice ...", so the one who did it (a toddler, a baby) does not pull
    the clause towards feeding or play."""
    root = span.root
    subject = next((c for c in root.children if c.dep_ in {"nsubj", "nsubjpass"} and span.start <= c.i < span.end), None)
    if subject is None or subject.lower_ in SPEAKER or not (of_the_household(subject) or subject.lower_ in rejections.ANIMALS):
        return {}  # (a pet's mess is the house's too: "the dog's knocked his water all over the lino")
    first, last = subject.left_edge.i, subject.right_edge.i
    edits = {i: "" for i in range(first, last)}
    edits[last] = "I"
    if last + 1 < span.end and span.doc[last + 1].lower_ == "'s":
        edits[last + 1] = "'ve"  # "the baby's just tipped": has
    if last + 1 < span.end and span.doc[last + 1].lower_ == "has":
        edits[last + 1] = "have"  # "the baby has just tipped"
    edits.update({t.i: "my" for t in span if t.tag_ == "PRP$" and t.lower_ in {"his", "her", "their"}})
    return edits


def as_the_speaker(span: Span) -> str:
    """The clause with a household member who wants something put as "I": "grandpa wants to catch
    up on the headlines" is compared with the needs' situations as "I want to catch up on the
    headlines", not as the statement of a habit it resembles ("grandpa watches the news")."""
    for tok in span:
        want = tok.head
        if tok.dep_ != "xcomp" or want.lemma_.lower() not in WANT_FRAMES or not household_subject(want):
            continue
        subject = next((c for c in want.children if c.dep_ == "nsubj"), None)
        if subject is None or subject.lower_ in SPEAKER:
            return span.text
        first, last = subject.left_edge.i, subject.right_edge.i
        words = []
        for t in span:
            if first <= t.i < last:
                continue
            if t.i == last:
                words.append("I ")
            elif t.i == want.i and want.tag_ == "VBZ":
                words.append(want.lemma_ + want.whitespace_)  # "wants" -> "want"
            else:
                words.append(t.text_with_ws)
        return "".join(words)
    return span.text


def about_the_speaker(span: Span) -> bool:
    """The speaker, their body, or where they are: 'I ...', 'my toes are numb', 'it's dark in here'
    (but not 'my cat is sleeping': a statement about someone else states no need of the speaker)."""
    for tok in span:
        if tok.dep_ not in {"nsubj", "nsubjpass", "expl"}:
            continue
        if tok.lower_ in {"i", "we", "it", "there"}:
            return True
        if tok.lemma_.lower() in rules.BODY_PARTS and any(c.lower_ in {"my", "our"} for c in tok.children):
            return True
    return any(t.lower_ == "here" for t in span)


def told_of_others(span: Span) -> bool:
    """A finished event or a habit of someone else in the house: "the baby slept through the night",
    "my sister makes great soup" (but not "the baby just flung her peas all over the floor", nor
    a thing knocked over: "the baby knocked over her milk")."""
    root = span.root
    if root.tag_ == "VBD" and (any(c.lower_ in {"over", "down"} and c.dep_ in {"prt", "prep"} for c in root.children)
                               or any(t.lower_ in {"everywhere"} or (t.lower_ == "over" and t.i > span.start
                                                                   and span.doc[t.i - 1].lower_ == "all") for t in span)):
        return False  # "knocked over", "tipped her milk all over the rug": it is lying there now
    subjects = [c for c in root.children if c.dep_ in {"nsubj", "nsubjpass"}]
    if not subjects or any(c.lower_ in SPEAKER | {"it", "there", "this", "that"} for c in subjects):
        return False
    if any(t.lower_ in {"just", "now", "again", "still", "all"} for t in span):
        return False
    if not all(of_the_household(c) for c in subjects):
        return False  # things that happened in the house are situations: "the lights went out"
    if root.lemma_.lower() == "keep" and any(c.tag_ == "VBG" for c in root.children):
        return False  # going on now: "grandma keeps shivering"
    return root.tag_ == "VBD" or (root.tag_ == "VBZ" and root.lemma_ != "be" and root.lemma_.lower() not in WANTING)


def plans_to_go(span: Span) -> bool:
    """'I'm going to go to the kitchen', 'we're gonna head out': the speaker's own plan to go
    somewhere, which states no need (whatever the place is like)."""
    return any(t.tag_ == "VB" and t.lemma_.lower() in VERB_LEXICON[VerbClass.NAVIGATE] and t.dep_ == "xcomp"
               and t.head.lower_ in {"going", "gon"} for t in span)


def about_the_past(span: Span) -> bool:
    """'I read that book last year', 'we went there yesterday', 'the floor was mopped this
    morning': a past verb with a past time; or a past habit ('my wife used to play the cello')."""
    if any(t.lower_ == "used" and t.i + 1 < span.end and span.doc[t.i + 1].lower_ == "to" and t.dep_ in {"ROOT", "conj"}
           for t in span):
        return True
    if any(t.lower_ in {"already", "always"} for t in span) and any(t.tag_ == "VBN" and t.dep_ in {"ROOT", "conj"} for t in span):
        return True  # done: "I've already brushed my teeth"; a trait: "my handwriting has always been awful"
    past_verb = any((t.tag_ == "VBD" and t.dep_ in {"ROOT", "conj", "ccomp"})
                    or (t.tag_ == "VBD" and t.dep_ in {"aux", "auxpass"} and t.head.dep_ in {"ROOT", "conj"}) for t in span)
    if not past_verb or any(t.dep_ == "neg" for t in span):
        return False  # a lack goes on: "I didn't sleep a wink last night"
    for tok in span:
        word = tok.lower_
        since = any(a.lower_ in {"since", "for"} for a in tok.ancestors if a.i >= span.start)
        if since:
            continue
        if word in PAST_TIMES:
            return True
        if word in {"last", "this", "every"} and tok.head.lower_ in PAST_UNITS:
            return True  # "last week", "this morning", "every Sunday" (with a past verb: gone by)
        if word == "when" and tok.dep_ == "advmod" and tok.head.tag_ == "VBD":
            return True  # "... when we lived in Leeds"
        if word in PAST_UNITS and tok.head.lower_ in {"on", "over", "during", "at"}:
            return True  # "on Sunday", "over the weekend"
    after = span.doc[span.end] if span.end < len(span.doc) else None
    return after is not None and after.lower_ == "when" and after.head.tag_ == "VBD"  # "I was starving | when I got in"


# Words of praise: a clause whose predicate is one of them, unnegated, states that all is well.
PRAISE = frozenset("""lovely delicious fine beautiful beautifully great spotless perfect perfectly gorgeous wonderful
    wonderfully nice brilliant amazing fantastic tasty comfy comfortable cosy cozy excellent superb fabulous marvellous
    splendid smashing well stunning""".split())


def a_show_starting(span: Span) -> bool:
    """'the arsenal game starts in 5 mins', 'the final kicks off', 'the big match is on the box':
    a programme beginning now or soon (not "the game started an hour ago")."""
    words = list(span)
    for k, show in enumerate(words):
        if show.pos_ not in {"NOUN", "PROPN", "ADJ"} or (show.lower_ not in rules.SHOWS and show.lemma_.lower() not in rules.SHOWS):
            continue
        after = words[k + 1:k + 7]
        for j, word in enumerate(after):
            following = after[j + 1].lower_ if j + 1 < len(after) else ""
            lemma = word.lemma_.lower()
            if lemma in {"start", "begin"} and word.tag_ in {"VB", "VBZ", "VBP", "VBG"}:
                return True
            if (lemma, following) in {("kick", "off"), ("come", "on")} and word.tag_ not in {"VBD", "VBN"}:
                return True
            if word.lower_ in {"is", "'s", "are"} and following == "on":
                return True
    return False


def a_liking(span: Span) -> bool:
    """'Grandma has always liked classical music', 'I love autumn': a taste, not a want (that
    needs "would": "I'd love some music")."""
    root = span.root
    return root.lemma_.lower() in rules.LIKING_VERBS and not rules.wants(root)


def all_is_well(span: Span) -> bool:
    """'the new lamp in the hallway looks lovely', 'the soup we had at lunch was delicious', 'my
    laptop still runs fine': praise, no problem a thing could solve."""
    predicates = [c for v in (span.root, *(c for c in span.root.children if c.dep_ == "conj")) for c in v.children
                  if c.dep_ in {"acomp", "advmod", "attr", "oprd"}]
    if any(c.dep_ == "neg" for t in span for c in t.children) or any(t.lower_ in {"too", "not", "never"} for t in span):
        return False
    nice_and = any(t.lower_ in PRAISE and t.i + 1 < span.end and span.doc[t.i + 1].lower_ == "and" for t in span)
    return nice_and or any(p.lower_ in PRAISE for p in predicates)  # "I'm nice and dry now"


def said_of_something(token: Token, clause: Span) -> bool:
    """A predicate word with a subject that is no one of the household: "my mouth feels *dry*"
    (but "the kids are *tired*" is said of people, as "I am tired" is)."""
    head = token.head if token.dep_ in {"acomp", "attr", "oprd"} else token
    subjects = [c for c in head.children if c.dep_ in {"nsubj", "nsubjpass"} and clause.start <= c.i < clause.end]
    return bool(subjects) and not any(of_the_household(c) or c.lower_ in rejections.PEOPLE
                                      for c in subjects)  # (and "the little one", "the eldest")


def speaker_needs(label: Span, clause: Span) -> bool:
    """Whether the grammar says the need label states a need of the speaker (module docstring, 2)."""
    root = label.root
    if root.tag_ == "VBN" and any(c.dep_ == "oprd" for c in root.children):
        return False  # a name: "my cat is called Mister Fluffles"
    if root.pos_ == "ADJ" and root.head.lower_ in rules.INDEFINITES:
        return False  # said of the thing wanted: "desperate for something *cold* to gulp down"
    if root.dep_ == "conj" and root.head.lower_ in PRAISE:
        return False  # all is well: "I'm nice and *dry* now", "lovely and *warm*"
    if root.pos_ == "VERB" and root.dep_ == "ROOT" and any(
            c.dep_ == "ccomp" and any(g.dep_ in {"nsubj", "nsubjpass"} for g in c.children) for c in root.children):
        return False  # what was read or heard, reported: "I read somewhere that honey never goes off"
    if len(label) == len([t for t in clause if not t.is_punct]):
        return True  # the whole clause: "hungry", "something to drink"
    if any(t.dep_ in {"nsubj", "nsubjpass", "expl"} and label.start <= t.head.i < label.end for t in label):
        return True  # a situation with its subject: "my hands are dirty", "it is dark"
    if root.tag_ in STATE_TAGS and root.dep_ in STATE_DEPS:
        return True  # "I am thirsty", "the kids are bored", "I feel peckish"
    for ancestor in root.ancestors:
        if ancestor.i < clause.start or ancestor.i >= clause.end:
            break
        have_got = (ancestor.lower_ == "got" and any(c.dep_ == "aux" and c.lemma_ == "have" for c in ancestor.children)
                    and any(c.dep_ == "xcomp" and any(g.lower_ == "to" for g in c.children) for c in ancestor.children))
        if (ancestor.lemma_.lower() in WANTING or have_got) and ancestor.pos_ in {"VERB", "AUX"} and (
                ancestor.lemma_.lower() not in rules.LIKING_VERBS or rules.wants(ancestor)):
            return True  # "I want to read", "I could use a drink", "I have to take notes", "I've got to ..."
        if ancestor.lemma_.lower() in LONGING:
            return True  # "begging for a kickabout", "time for a cuppa", "in the mood for some tunes"
        if ancestor.lemma_.lower() in LONGING_BY_HYPERBOLE and any(
                c.dep_ == "aux" and c.lower_ in {"could", "would", "'d"} for c in ancestor.children):
            return True  # "I could murder a cuppa", "I'd kill for a brew"
    subjects = [c for c in root.children if c.dep_ in {"nsubj", "nsubjpass"}]
    if (not subjects and len(label) > 1 and root.tag_ == "VBG" and root.dep_ == "xcomp"
            and root.head.lemma_.lower() == "keep"):
        # what keeps happening is a present state: "I keep *sleeping through* milking time" (a
        # one-word label after "keep" is as often a habit complained of: "she keeps *scribbling*
        # on the walls, she needs something she's allowed to colour with")
        keeper = root.head  # (its subject may be the verb's it is coordinated with: "Grandad has been up ... and keeps")
        subjects = [c for v in (keeper, *([keeper.head] if keeper.dep_ == "conj" else [])) for c in v.children
                    if c.dep_ == "nsubj"][:1] if keeper.tag_ in PRESENT_TAGS else []
    if subjects and root.tag_ in PRESENT_TAGS and (all(c.lower_ in SPEAKER for c in subjects) or (
            root.tag_ == "VBG" and all(of_the_household(c) for c in subjects))):
        return True  # "I'm shivering", "we are starving", "my son is starving" (not "she goes to bed")
    if root.dep_ == "dobj" and root.head.lemma_.lower() in {"have", "feel", "get"} and any(
        c.dep_ == "nsubj" and c.lower_ in SPEAKER for c in root.head.children
    ):
        return True  # "I have bad breath"
    return False

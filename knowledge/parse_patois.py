"""Jamaican Patois function words in standard English, for parse_dialect.standard_spelling.

"Go inna di kitchen and bring mi di dutchie" keeps "di kitchen" and "mi di dutchie" as names
when tagged as it is said. Its function words are few and regular: "di" (the), "dis", "dat",
"dese", "fi" (for, or "to" before a verb), "inna" (in), "pon" (on), "tek" (take), "yuh", "haffi"
(have to), "cyaan" (can't), the plural "dem" after a noun ("mi glasses dem"), and "mi", which is
"I" opening a clause ("mi need fi ring ..."), "me" before what it is given ("pass mi di remote")
and "my" before a noun ("fetch mi headscarf"). Content words ("dutchie", "pickney") stay as said
unless the encoder could not know them.
"""

from __future__ import annotations

import re

from knowledge.word_table import WordTable

_WORDS = {
    "di": "the", "dis": "this", "dat": "that", "dese": "these", "dose": "those", "inna": "in", "pon": "on",
    "tek": "take", "yuhself": "yourself", "haffi": "have to", "cyaan": "can't", "nutten": "nothing",
    "mout": "mouth", "weh": "where", "seh": "say", "likkle": "little", "deh": "there", "pickney": "child",
    "gwaan": "go on",
}
_RESPELL = WordTable(_WORDS)
# Words that alone show a command is said in Patois, so that the rules below run: not "dose",
# "den" or "dat", which English has too and which are respelled only beside these.
_MARKERS = ("mi", "di", "fi", "inna", "dem", "tek", "yuh", "yuhself", "nuh", "dis", "dese", "pon", "haffi", "cyaan",
            "nutten", "likkle", "pickney", "gwaan", "weh", "deh", "seh")
_PATOIS = re.compile(r"(?<![\w'])(?:" + "|".join(_MARKERS) + r")(?![\w'])", re.IGNORECASE)
# "yuh" is "your" before a noun it owns, else "you" ("yuh hear?", "yuh know").
_YUH = re.compile(r"(?<![\w'])yuh(?= (?!(?:hear|know|see|mus|fi|a|nuh|cyaan|can|want|need|go|come)\b)[a-z])", re.IGNORECASE)
_YUH_ELSE = re.compile(r"(?<![\w'])yuh(?![\w'])", re.IGNORECASE)
# "fi" is "to" before a verb ("mi need fi ring", "fi wet mi throat"), "for" before whom or what
# ("look fi mi reading glasses", "nip out to di shed fi mi").
_FI_FOR = re.compile(r"(?<![\w'])fi(?= (?:mi|me|di|the|dis|dat|a|an|my|yuh|your|him|her|dem|us)\b|\s*(?:[,.!?;]|$))",
                     re.IGNORECASE)
_FI_TO = re.compile(r"(?<![\w'])fi(?![\w'])", re.IGNORECASE)
# "mi" opening a clause, before a verb or a state, is "I" ("mi need", "mi just finish", "mi tired");
# "I am" before a state said without its verb ("mi soaking wet").
_MI_STATE = re.compile(r"(?:^|(?<=[,.!?;] )|(?<=\ban )|(?<=\band ))mi(?= (?:soaking|tired|cold|hungry|thirsty|ready|sick"
                       r"|bored|wet|freezing|starving|so|too|very|well|feeling|dying)\b)", re.IGNORECASE)
_MI_SUBJECT = re.compile(r"(?:^|(?<=[,.!?;] )|(?<=\ban )|(?<=\band )|(?<=\bwhere )|(?<=\bbefore ))mi(?= (?:need|want|fancy|"
                         r"feel|just|haffi|have to|cyaan|can't|can|nuh|not|did|have|had|go|gone|going|come|put|forget|know|"
                         r"think|like|love|get|got|will|would|could|reach|finish|see|take|tek|never|must|should|soon|a)\b)",
                         re.IGNORECASE)
# "mi" before what it is given or after a preposition is "me": "pass mi di remote", "fi mi".
_MI_ME = re.compile(r"(?<![\w'])mi(?= (?:the|di|this|dis|that|dat|a|an|mi|my|some|back)\b|\s*(?:[,.!?;]|$))", re.IGNORECASE)
_MI_MY = re.compile(r"(?<![\w'])mi(?![\w'])", re.IGNORECASE)
# the plural "dem" after a noun ("mi glasses dem", "di pickney dem") goes; after a verb it is "them".
_DEM_THEM = re.compile(r"\b(bring|take|tek|get|find|fetch|carry|see|put|pass|give|grab|move)( up| back| down)? dem\b",
                       re.IGNORECASE)
_DEM_PLURAL = re.compile(r"(?<=[a-z]) dem(?![\w'])", re.IGNORECASE)
# "den" is "then" after a comma or "and" ("go to di spare room, den di bathroom"); "the den" stays.
_DEN = re.compile(r"(?:(?<=, )|(?<=\band )|(?<=\ban ))den(?= )", re.IGNORECASE)
# "nuh" ends a request as a particle ("fetch mi headscarf, nuh"); opening one it is "don't".
_NUH_END = re.compile(r",?\s*\bnuh(?=\s*[.!?]*\s*$)", re.IGNORECASE)
_NUH_FIRST = re.compile(r"^nuh(?= )", re.IGNORECASE)
_NUH = re.compile(r"(?<![\w'])nuh(?![\w'])", re.IGNORECASE)


def patois_in_standard(text: str) -> str:
    """``text`` with the function words of Jamaican Patois in standard English."""
    if not _PATOIS.search(text):
        return text  # (most commands: nothing to do)
    text = _NUH.sub("not", _NUH_FIRST.sub("don't", _NUH_END.sub("", text)))
    text = _DEM_PLURAL.sub("", _DEM_THEM.sub(lambda m: f"{m.group(1)}{m.group(2) or ''} them", text))
    text = _DEN.sub("then", text)
    text = _FI_TO.sub("to", _FI_FOR.sub("for", text))
    text = _MI_MY.sub("my", _MI_ME.sub("me", _MI_SUBJECT.sub("I", _MI_STATE.sub("I am", text))))
    text = _YUH_ELSE.sub("you", _YUH.sub("your", text))
    return _RESPELL(text)

"""Dialect spellings in standard English, before the tagger sees them (Jamaican Patois in parse_patois).

The English pipeline was trained on standard written English: "fetch ma fly box fae the shed"
tags "fae" as a noun and the object becomes "ma fly box fae". Word for word, the function words
of Scots and of spoken northern English ("tae", "fae", "oot", "ma", "ah", "dinnae"), the dropped
g of speech ("lyin'", "wantin'"), the particles and call words of Singlish, Nigerian, Kenyan and
Philippine English ("leh", "abeg", "ebu", "po") and a few idioms of motion and asking ("away ben
the kitchen", "carry the plate go to the kitchen", "reckon you could", "might could") are
respelled here, so grammar and the ontology read the command as they would the standard one.
Content words stay as said, the ontology's labels and the embeddings ground them ("specs",
"sufuria"), except the few an English encoder cannot know ("drookit", "gutom").
"""

from __future__ import annotations

import re

from knowledge.parse_patois import patois_in_standard
from knowledge.word_table import WordTable

# Word for word, case-insensitive; only words that are not also standard English words (or, as
# "ma" and "dug", only where the context below makes the dialect reading certain).
_WORDS = {
    "tae": "to", "fae": "from", "frae": "from", "oot": "out", "doon": "down", "ower": "over", "aff": "off",
    "yer": "your", "yersel": "yourself", "yersell": "yourself", "yerself": "yourself", "masel": "myself", "meself": "myself", "oor": "our",
    "wi": "with", "gie": "give", "gies": "give me", "o'": "of", "afore": "before", "efter": "after",
    "aboot": "about", "roond": "round", "roon": "round", "hoose": "house", "gonnae": "going to",
    "wantin": "wanting", "needin": "needing", "wean": "child", "weans": "children", "bairn": "child",
    "bairns": "children", "grandweans": "grandchildren", "grandwean": "grandchild", "cowped": "knocked over",
    "cowp": "knock over", "naw": "no", "dae": "do", "itsel": "itself", "hissel": "himself", "thegither": "together",
    "windae": "window", "auld": "old", "awfy": "awful", "intae": "into", "ontae": "onto", "wid": "would",
    "ye": "you", "gaun": "going", "haun": "hand", "hauns": "hands", "mooth": "mouth", "wa'": "wall", "a'": "all",
    "flair": "floor", "flairboards": "floorboards", "hauf": "half", "yin": "one", "lecky": "electricity",
    "fitba": "football", "hae": "have", "huv": "have", "gie's": "give me", "an'": "and", "wi'": "with",
    "nae": "no", "oan": "on", "withoot": "without", "'ee": "you", "'tis": "it's",
    "somethin": "something", "nothin": "nothing", "everythin": "everything",
    # Geordie, Trinidadian and Appalachian function words: "gan ower to the settee", "divvent
    # touch it", "fetch mih purse", "doh go in there", "get ahold of the broom"
    "gan": "go", "gannin": "going", "ganning": "going", "divvent": "don't", "divn't": "don't", "aal": "all",
    "mih": "my", "doh": "don't", "cannit": "can't", "wha": "what", "gwan": "go on", "ahold": "hold", "mosey": "go",
    # the few content words of Scots the encoder cannot know: said in standard English, the
    # ontology's situations and labels ground them
    "drookit": "soaked", "thrapple": "throat", "mingin": "filthy", "minging": "filthy",
    "boggin": "filthy", "bogging": "filthy",
    "clatty": "dirty", "gnashers": "teeth", "nithered": "frozen", "mithering": "whining", "'un": "one",
    "puku": "tummy", "lug": "carry", "lugging": "carrying", "scunnered": "fed up", "peely-wally": "pale",
    # the Scots negatives: "dinnae", "cannae", "didnae" ... are "don't", "can't", "didn't"
    **{f"{stem}nae": f"{standard}n't" for stem, standard in (
        ("din", "do"), ("dun", "do"), ("can", "ca"), ("did", "did"), ("wouldn", "would"), ("would", "would"),
        ("could", "could"), ("should", "should"), ("is", "is"), ("was", "was"), ("will", "wo"), ("win", "wo"),
        ("have", "have"), ("huv", "have"), ("does", "does"), ("are", "are"))},
    "dinna": "don't", "canna": "can't", "didna": "didn't",
}
_RESPELL = WordTable(_WORDS, before_s=True)
# "ah" is "I" before a verb or a contraction ("ah need tae", "Ah'm starvin'"), not the "ah" of
# "ah, there you are" or "ah well".
_AH = re.compile(r"(?<![\w'])ah(?='(?:m|ve|d|ll)\b| (?!(?:well|right|no|yes|aye|ok|okay|there|man|god|sure|so|now|see|that|"
                 r"the|a|ma|my|sorry|good|great|oh)\b)[a-z])", re.IGNORECASE)
# Words that open a request only to call for attention ("Haw, robot", "Mon, away tae ...",
# "Oya, go to ...", "Abeg bring ...", "Paiseh ah, can ...").
_CALL = re.compile(
    r"^(?:eh|haw|mon|c'mon|oya|abeg|biko|chai(?=!)|aiyoh|aiyo|aiya|alamak|wah gwaan|wah|paiseh|lawd|sasa|ebu|pole"
    r"|ay naku|hay naku|naku|grabe|ayy?|chur|kia ora|mais|allons|brr|right then|ag|ja nee|ja|nee|you know what(?:,? just)?|arre|jaldi(?: jaldi)?"
    r"|do one thing(?:,? just)?|wh(?:at are you|addaya|atcha) waitin[g']? for|howay(?: man)?(?! (?:up|down|out|over|through|in|round|along|back|to)\b)|wey aye(?: man)?|hon|lord have mercy"
    # "lowkey" before a request or a state ("lowkey go to the fridge", "lowkey starving"), not "lowkey need a nap"
    r"|(?:lowkey|highkey)(?= (?:go|bring|get|find|grab|take|fetch|come|pick|look|starving|hungry|famished|tired"
    r"|exhausted|thirsty|parched|bored|freezing|cold|sleepy)\b))"
    r"(?: ah| o| lah)?\b(?:,? (?:likkle |little |mi )?robot)?[,!?]*\s*", re.IGNORECASE)
# "an" before a consonant is "and", said short ("go in di shed an find di torch"); "an hour" stays.
_AN_AND = re.compile(r"(?<=[\w,]) an(?= (?!(?:hour|honest|honour|honor|heir|herb)\w*\b)[b-df-hj-np-tv-z])")
# Particles of Singlish and Nigerian English that end a phrase: "find my car keys leh, ...",
# "bring me my handbag abeg", "go to the dining table jare", "the sun is hot o".
_PARTICLE = re.compile(r"(?<=[\w,]) (?:lah|leh|lor|loh|meh|sia|abeg|biko|jare|sef|o|na|small small|now now|well well"
                       r"|haraka(?: haraka)?|po|naman|sige(?: na)?|dali|ebu|yaar|bhaiya|wor|ga|ah|fr|ngl|deadass|bet|bestie|ong"
                       r"|no cap|rn|tbh|(?:can )?already|quick-quick)"
                       r"(?=\s*(?:[,.!?;]|$))", re.IGNORECASE)
# "..., can?" / "..., can or not?": asks whether the robot can, a request.
_CAN_OR_NOT = re.compile(r"(?:,\s*can(?: anot| not)?|,?\s+can or not)\s*\?*\s*$", re.IGNORECASE)
# Serial verbs of Pidgin and Singlish: "waka go the boys' quarters", "move go the balcony", "make you
# go the laundry room", "carry yourself go to the study", "carry the plate go to the kitchen",
# "bring my slippers come".
_GO_THE = re.compile(r"^(?:make you |carry yourself |waka |move |walk |run )?go(?: to)?(?= the\b)", re.IGNORECASE)
_CARRY_GO = re.compile(r"\b(bring|carry|take) ((?:\w+ ){1,5}?)go to\b", re.IGNORECASE)
_BRING_COME = re.compile(r"(\b(?:bring|carry|fetch)\b[^,.!?]*?) come(?=\s*(?:[,.!?]|$))", re.IGNORECASE)
# Pidgin "chop" is eat: "I need something to chop small"; "chop the onions" stays.
_TO_CHOP = re.compile(r"\b(something|anything|nothing) to chop(?: small)?(?=\s*(?:[,.!?;]|$))", re.IGNORECASE)
# Singlish family words and states: "ah ma" (grandmother), "sian" (bored, fed up).
_SINGLISH = {"ah ma": "grandma", "ah gong": "grandpa", "sian": "bored", "jialat": "terrible",
             # Swahili verbs of a Kenyan request, Tagalog states and kin of a Filipino one
             "leta": "bring", "pita": "go to", "gutom": "hungry", "uhaw": "thirsty",
             "nilalamig": "cold", "antok": "sleepy", "inaantok": "sleepy", "sabaw": "soup", "bunso": "the youngest", "nashta": "breakfast"}
_RESPELL_SINGLISH = WordTable(_SINGLISH, keep_capital=False)
_MAKE_I = re.compile(r"\bmake I\b")
# "the dug's greetin' for it": crying, not a greeting.
_GREETING = re.compile(r"(\b(?:is|was|are|were|been|keeps|stop|start)|'s) greeting\b", re.IGNORECASE)
# "ma" is "my" before the noun it owns ("fetch ma specs"), not "ma" the mother ("ask ma").
_MA = re.compile(r"(?<![\w'])ma(?= (?!(?:and|is|was|says|said|wants|needs|has)\b)[a-z])", re.IGNORECASE)
# "the dug" is the dog; "I dug the bed over" keeps its verb.
_DUG = re.compile(r"\b(the|ma|my|our|his|her|yer|your) dug\b", re.IGNORECASE)
# A dropped g: "lyin'", "soakin' wet", "diggin' they tatties".
_DROPPED_G = re.compile(r"\b([a-z]{2,})in'(?![\w])", re.IGNORECASE)
# "ben the kitchen" (through to the kitchen); lower case only, so the name Ben stays.
_BEN = re.compile(r"(?<![\w'])ben(?= (?:to|tae)\b)")
_BEN_THE = re.compile(r"(?<![\w'])ben(?= (?:the|my|ma)\b)")  # "nip ben the kitchen": through to it
# "oot the garage" is "out of the garage".
_OOT_THE = re.compile(r"(?<![\w'])(?<!make )(?<!made )(?<!making )oot(?= (?:the|ma|my|yer|your|that|this)\b)", re.IGNORECASE)
# "I need tae ken how wide ..." (know); the name Ken is written with its capital.
_KEN = re.compile(r"\b(to|tae|ye|you|i|I|we|dinnae|don't) ken\b")
# "the now" is "now", "the night" "tonight", "the morn" "tomorrow", and "the day" at the end of a
# clause "today" ("the mackerel I caught the day").
_THE_NOW = re.compile(r"\bthe (now|morra|(?:night|morn|day)(?=\s*(?:[,.!?;]|$|(?:and|but|for|at|so)\b)))\b", re.IGNORECASE)
_TODAY = {"now": "now", "morra": "tomorrow", "night": "tonight", "morn": "tomorrow", "day": "today"}
# Motion idioms: "away oot tae the porch", "on ye go tae the greenhouse", "go till the main door"
# (Indian and Scots "till" for "to" after a verb of going).
_AWAY = re.compile(r"^(?:away|howay)(?= (?:up|down|out|over|through|in|round|along|back|to)\b)", re.IGNORECASE)
_ON_YOU_GO = re.compile(r"^(?:on|off) (?:you|ye) (?:go|gan)\b", re.IGNORECASE)
_GO_TILL = re.compile(r"\b(go|come|walk|run|head|move|drive|roll)( over| up| down| straight)? till(?= the\b)",
                      re.IGNORECASE)
# Australian and Southern American turns: "reckon you could shoot up to ..." and "might could you
# bring me ..." ask "could you ...", "chuck us the keys" is "give me the keys", "fixin' to" is
# "about to", "soaked clean through" is soaked through, "read a spell" is read for a while.
_RECKON_YOU_COULD = re.compile(r"^(?:I )?(?:reckon|figure) (?:you|ya) could\b", re.IGNORECASE)
_RECKON_I = re.compile(r"(?:^|(?<=, ))(?:I )?reckon (?=(?:I|I'll|I'd|I'm|we|we'll|we'd|it's|it is|there's)\b)", re.IGNORECASE)
_MIGHT_COULD = re.compile(r"\bmight could\b", re.IGNORECASE)
_CHUCK_US = re.compile(r"\b(?:chuck|toss|bung|flick|hoy) (?:us|me)\b", re.IGNORECASE)
# Appalachian: "see can you find the taters" asks whether; "that there poke", "these here
# gloves" point; "a-fixin' to", "a-comin'" prefix a verb; "the baby done knocked" has done it;
# "a mess of beans" is a lot of them; "out yonder to the barn" is out to it; "tote yourself on
# down to" is going.
_SEE_CAN_YOU = re.compile(r"\bsee (?:can|could) (you|ye)\b", re.IGNORECASE)
_THAT_THERE = re.compile(r"\b(that|this|these|those|them) (?:there|here)(?= (?!(?:is|are|was|and|or|on|in|at|by|for|to|now)\b)[a-z])",
                         re.IGNORECASE)
_A_VERBING = re.compile(r"(?<![\w'-])a-(?=[a-z]+(?:ing|in')(?![\w]))", re.IGNORECASE)
_DONE_DID = re.compile(r"(?<=[a-z]) done (?=[a-z]+ed\b)", re.IGNORECASE)
_A_MESS_OF = re.compile(r"\b(a|that|this) mess of (?=(?:[a-z]+ )?[a-z]+s\b)", re.IGNORECASE)  # "a mess of green beans": a lot
_YONDER_TO = re.compile(r"(?<![\w'])yonder (?=to\b)", re.IGNORECASE)
_TOTE_YOURSELF = re.compile(r"^(?:tote|carry|haul|drag) yourself\b", re.IGNORECASE)
_FIXING_TO = re.compile(r"\bfixing to\b", re.IGNORECASE)
_CLEAN_THROUGH = re.compile(r"\b(soaked|wet|drenched|frozen) clean through\b", re.IGNORECASE)
_A_SPELL = re.compile(r"\b(read|reading|rest|resting|sit|sitting|set|setting|nap|napping|relax|relaxing) a spell\b", re.IGNORECASE)
_SET_SIT = {"set": "sit", "setting": "sitting"}  # "set a spell": the Southern sit
# "Them little letters are too small": "them" pointing, as "those", opening a clause
_THEM_THOSE = re.compile(r"(?:^|(?<=[,.;] ))[Tt]hem(?= (?:[a-z]+ )?[a-z]{3,}s\b)")
# "look for me sunnies": "me" owning the thing, as in much British, Irish and Australian speech.
_ME_MY = re.compile(r"\b(look for|looking for|find|search for|hunt for|where's|where are) me (?=[a-z]{3,} (?:on|in|from|off|at)\b)",
                    re.IGNORECASE)
# Going "up the attic", "out the garden shed", "nip up the net loft": the "to" left out, as in the
# West Country and much British speech (not when a place "to" follows: "go up the stairs to bed").
_UP_THE = re.compile(r"\b(go|nip|pop|head(?: on)?|run|trot|wander|come|shift yourself|take yourself)( up| down| out| over| round)"
                     r"(?= the\b)(?![^,.;!?]*\bto\b)", re.IGNORECASE)
_GET_DOWN_THE = re.compile(r"^get (down|up|out|over)(?= the (?:cellar|basement|attic|loft|garden|yard|shed|garage|stairs|landing)\b)",
                           re.IGNORECASE)
# "pass by the kitchen" is going there on the way.
_PASS_BY = re.compile(r"^pass by(?= (?:the|my|our)\b)", re.IGNORECASE)
# "fetch me pipe", "locate me walking stick": "me" owning the thing ("fetch me my pipe").
_ME_THING = re.compile(r"\b(fetch|get|bring|find|grab|locate|pass|hand) me (?!(?:a|an|the|some|my|your|that|this|those|these"
                       r"|one|two|up|down|back|in|out|over|please|now|too|and|or|something|anything)\b)(?=[a-z])", re.IGNORECASE)
# "pick up them marbles": "them" as a determiner is "those".
_THEM_THINGS = re.compile(r"\b(pick up|bring|fetch|get|grab|take|find|carry|move) them (?=[a-z]+(?:s|ies)\b)", re.IGNORECASE)
# "gonnae get me a dram" opening a request asks "will you ..."; elsewhere it is "going to".
_GONNAE_FIRST = re.compile(r"^gonnae(?= [a-z])", re.IGNORECASE)
# "the wean's sittin' on the couch" is "the child is sitting" (respelled, "the child's sitting"
# reads as a possessive).
_CHILD_IS = re.compile(r"\b((?:the|my|our|his|her|your) (?:child|children|dog))'s (?=[a-z]+ing\b)", re.IGNORECASE)


def standard_spelling(text: str) -> str:
    """The text with dialect function words, dropped g's and motion idioms in standard English."""
    text = patois_in_standard(_AN_AND.sub(" and", _CALL.sub("", _CALL.sub("", text))))  # ("Sasa, ebu go ...")
    text = _RESPELL_SINGLISH(text)
    text = _TO_CHOP.sub(r"\1 to eat", _CAN_OR_NOT.sub("", _PARTICLE.sub("", text)))
    text = _MAKE_I.sub("let me", _BRING_COME.sub(r"\1", _CARRY_GO.sub(r"\1 \2to", _GO_THE.sub("go to", text))))
    text = _DROPPED_G.sub(r"\1ing", _GONNAE_FIRST.sub("will you", _AH.sub("I", _A_VERBING.sub("", text))))
    text = _DUG.sub(r"\1 dog", _MA.sub("my", text))
    text = _KEN.sub(r"\1 know", _OOT_THE.sub("out of", _BEN_THE.sub("through to", _BEN.sub("through", text))))
    text = _GREETING.sub(r"\1 crying", _RESPELL(text))
    text = _CHILD_IS.sub(r"\1 is ", text)
    text = _RECKON_I.sub("", _RECKON_YOU_COULD.sub("could you", text))
    text = _CHUCK_US.sub("give me", _MIGHT_COULD.sub("could", text))
    text = _FIXING_TO.sub("about to", _CLEAN_THROUGH.sub(r"\1 through", text))
    text = _THAT_THERE.sub(r"\1", _SEE_CAN_YOU.sub(r"see if \1 can", text))
    text = _TOTE_YOURSELF.sub("go", _YONDER_TO.sub("", _DONE_DID.sub(" has ", _A_MESS_OF.sub(r"\1 lot of ", text))))
    text = _ME_MY.sub(r"\1 my ", _A_SPELL.sub(lambda m: f"{_SET_SIT.get(m.group(1).lower(), m.group(1))} for a while", _THEM_THOSE.sub("those", text)))
    text = _THE_NOW.sub(lambda m: _TODAY[m.group(1).lower()], text)
    text = _GO_TILL.sub(lambda m: f"{m.group(1)}{m.group(2) or ''} to", text)
    text = _GET_DOWN_THE.sub(r"go \1 to", _PASS_BY.sub("go to", _THEM_THINGS.sub(r"\1 those ", text)))
    text = _UP_THE.sub(r"\1\2 to", _ME_THING.sub(r"\1 me my ", text))
    return _ON_YOU_GO.sub("go", _AWAY.sub("go", text))

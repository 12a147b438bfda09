"""The surface rewrites applied to a command before spaCy sees it: politeness and filler, texting
and speech slips, false starts, self-corrections, and phrasings of other speakers.

    strip_polite("Robot, could you please bring me a cup?")   # -> "bring me a cup"
    strip_polite("lemme get uh could ya fetch the paper fro the porch")  # -> "fetch the paper from the porch"

Done with regular expressions on the text, so the tagger parses a plain imperative (it tags
"head into the bedroom" better than "hey, head ..."); the word lists the later stages use are in
``parse_rules``.
"""

from __future__ import annotations

import re

from knowledge.parse_dialect import standard_spelling
from knowledge.verb_classes import VERB_LEXICON, VerbClass

_LEAD = re.compile(
    # (first, an exclamation of one word after "oh": "oh flip, I've knocked ...", "oh bother, ...")
    r"^(?:(?:(?:oh|ah|aw|ooh|och) [a-z]+(?=[,!])|(?:hey|hi|hello)(?: there)?|ok|okay|oh|oops|so|um+|uh+|erm+|er|hmm+|well|alright|all right|right|now|yo|robot|errand|helper|"
    r"buddy|bot|please|kindly|first(?: of all)?|and|then|also|just|quickly|actually|next|finally|y'all|you guys|"
    r"dear robot|excuse me|sorry|thank you|thanks|cheers|ignore me|never ?mind(?=[,!.]|$|\s+what\b)|forget it|no worries|bruh|fam|bro|omg|lol"
    r"|welcome (?:to the family|home|back|aboard)|hurry(?: up)?|quick|take your time|chop chop|sure|wow|great|fine"
    r"|oya|abeg|ey|do the needful and|listen(?: to me)?(?: please)?(?=,)"
    r"|(?:hang|hold) on(?: a (?:sec|second|minute|mo|moment))?(?=[,!.])|wait a (?:sec|second|minute|mo|moment)(?=[,!.])"
    # a plea for help before what it is for: "please could you help, I want to brush my teeth"
    r"|(?:(?:could|can|would|will) you )?help(?: me)?(?: out)?(?: please)?(?=[,!.:;])"
    # a word of address before the request, said without a comma in speech: "please dear bring me ..."
    r"|(?:dear|love|darling|sweetie|sweetheart|mate|pal)(?=[,!.]|\s+(?:please|could|can|would|will|go|bring|fetch|"
    r"get|grab|find|take|pick|head|look|hand|pass|run|pop)\b))\b[,!.:;]*\s*)+",
    re.IGNORECASE,
)
# Texting shorthand and the commonest typos, word for word: "go 2 the shed n get the level".
_SHORTHAND = {"teh": "the", "hte": "the", "u": "you", "ur": "your", "pls": "please", "plz": "please",
              "pleez": "please", "plees": "please", "plese": "please", "pleas": "please", "pleese": "please",
              "thx": "thanks", "thanx": "thanks", "ty": "thanks", "n": "and", "adn": "and", "nad": "and", "r": "are",
              "im": "i'm", "gimme": "give me", "lemme": "let me", "ya": "you", "outta": "out of", "rn": "right now",
              "tho": "though", "u2": "you too", "urself": "yourself", "cn": "can", "cud": "could", "wud": "would",
              "ye": "you", "wanna": "want to", "gotta": "have to",  # (the tokenizer keeps "wanna" whole, a name)
              "whens": "when's", "hows": "how's", "whos": "who's", "wots": "what's", "wot": "what",
              # contractions typed without the apostrophe, which the tokenizer splits as "have" + "nt"
              **{f"{w}nt": f"{w}n't" for w in "have has had do does did is are was were could would should".split()},
              "cant": "can't", "wont": "won't", "ive": "I've", "youre": "you're", "theyre": "they're",
              "thats": "that's", "whats": "what's", "wheres": "where's"}
# "when's the landlord coming round?": the tokenizer's "when" + "'s" the tagger and clause reader
# take apart; "when is" they read as the question it is.
_WH_IS = re.compile(r"\b(when|where|what|who|how|why)'s\b", re.IGNORECASE)
# A letter said three times or more is said once: "pleeease", "quiiick" (no English word has one).
_ELONGATED = re.compile(r"([a-z])\1{2,}", re.IGNORECASE)
_SHORTHAND_WORD = re.compile(r"(?<![\w'])(" + "|".join(_SHORTHAND) + r")(?![\w'])", re.IGNORECASE)
_DIGIT_WORD = re.compile(r"(?<=\w )([24])(?= (?:the|a|an|my|me|your|our|us)\b)", re.IGNORECASE)
# The same slips as a speech recogniser writes them: "roll over two the study", "the charger form
# the bedroom" (no English phrase has "two the" or a noun's "form the").
_SOUNDALIKE = re.compile(r"(?<=\w )(two|too|four|form|fro|frm)(?= (?:the|my|your|our|teh)\b)", re.IGNORECASE)
_SOUNDALIKE_WORD = {"two": "to", "too": "to", "four": "for", "form": "from", "fro": "from", "frm": "from"}
# Pictographs say nothing errand needs: "grab the frisbee 🙏".
_PICTOGRAPHS = re.compile("[\U0001F000-\U0001FAFF\u2600-\u27BF\uFE0F\u200D]+")
_NOT_BEFORE_SOUNDALIKE = frozenset({"the", "a", "an", "this", "that", "my", "your", "our", "to", "will", "can", "me"})
# Hesitations inside a command ("get the, uh, the corkscrew"), and sounds that are no words, once
# a letter said thrice is said once ("mmm", "zzz", "yaaawn", "hic"); then the word said twice around them.
_SOUNDS = r"(?:uh+|um+|erm+|er+|uhm|ehm+|hm+|mh?|z+|yawn|hic|whe+|aw+|ugh|argh|phew|huh|whoopsie|ooh)"
_HESITATION = re.compile(r"(?:^|(?<=[\s,]))" + _SOUNDS + r"\b[,.!]*\s*", re.IGNORECASE)
# A pause written as an ellipsis: inside a phrase it is nothing ("go to the... the bedroom"),
# after a word that can end one it ends a clause ("so... tired... bring my pillow").
_ELLIPSIS = re.compile(r"(\w+)?\s*(?:\.{2,}|…)\s*")
_MID_PHRASE = frozenset("the a an my your our his her their to into from of some that this and me us bring get fetch "
                        "grab give find go take".split())
# A placeholder given up for the name: "bring me the thingy, the bottle opener".
_PLACEHOLDER = re.compile(r"\b(?:the|that|a|this|my) (?:thing|thingy|thingamajig|thingamabob|whatsit|whatchamacallit|doodah|"
                          r"doohickey)[,.]*\s+(?=(?:the|a|an|my|that|this|your)\b)", re.IGNORECASE)
_REPEATED_DETERMINER = re.compile(r"\b(the|a|an|my|your|some)\b[\s,]+\1\b", re.IGNORECASE)
# A false start said again whole: "go to the go to the bedroom", "bring me bring me a cup".
_REPEATED_WORDS = re.compile(r"\b((?:[\w']+ ){1,3}[\w']+)[\s,]+\1\b", re.IGNORECASE)
# A false start given up for a new request: "lemme get uh could you fetch the paper".
_RESTART = re.compile(r"^(?:[\w']+ ){0,4}?(?:uh+|um+|erm+|er)[,.]*\s+(?=(?:could|can|would|will) (?:you|u|ya)\b)",
                      re.IGNORECASE)
# Thinking aloud before the request: "let me think, go to the porch", "let's see ... bring me".
_THINKING_ALOUD = re.compile(r"^(?:let me|let's|lets) (?:think|see)\b[,.!]*\s*(?=\w)", re.IGNORECASE)
_ONLY_HESITATION = re.compile(r"^[\s,.!?;:-]*(?:(?:uh+|um+|erm+|er+|uhm|ehm+|eh+|hm+|mm+h?|mhm|ah+|ahem|well|aye|och"
                              r"|ano|arre|euh+|ähm+|äh+|öhm+|em+)\b[\s,.!?;:-]*)+$", re.IGNORECASE)
# A self-correction: "go to the kitchen, no, the dining room" -> "go to the dining room". The
# correction must open with a determiner, so "a glass, no ice" is left alone.
_CORRECTION = re.compile(
    r",\s*(?:no|sorry|oops|wait|no wait|no sorry|sorry no|or rather|actually|i mean|scratch that)"
    r"(?:[\s,]+(?:i mean|wait|make that|rather))?[\s,]+(?=(?:the|a|an|my|your|our|that|this)\b)",
    re.IGNORECASE,
)
_DETERMINER = re.compile(r"\b(?:the|a|an|my|your|our|that|this)\b", re.IGNORECASE)
# A restart after a correction: "go to the, sorry, I mean go over to the balcony" is said again
# from its first word.
_RESTARTED = re.compile(r",\s*(?:no|sorry|oops|wait|actually|i mean)(?:[\s,]+i mean)?[\s,]+(\w+)\b", re.IGNORECASE)
# A hesitation between a determiner and its noun: "bring me the, er, spatula", "the, um, what's
# it called, the tyre pump".
_HESITATION_IN_PHRASE = re.compile(r"\b(the|a|an|my|your|our|some),\s*(?:er+|um+|uh+|erm+|ehm+)"
                                   r"(?:,\s*what'?s it called)?,\s*(?:the\s+)?", re.IGNORECASE)
# The same, as a speech recogniser writes it: "bring me a uh whats it called a toothpick".
_WHATS_IT_CALLED = re.compile(r"(?:\b(?:uh+|um+|er+|erm+)\s+)?\bwhat'?s it called\s+(?:(?:the|a|an|my|your|our)\s+)?",
                              re.IGNORECASE)
# "id like to hear ...": "I'd", its apostrophe lost.
_ID_LIKE = re.compile(r"^id (?=(?:like|love|rather|prefer)\b)", re.IGNORECASE)
# "root around in the toy box for the teddy": a search.
_ROOT_AROUND = re.compile(r"\b(?:root|rummage|poke|ferret|scrabble) (?:around|about|round)\b", re.IGNORECASE)
# A wish that is a request: "it'd be great if you ...", "I'd love it if you ...".
_WISH = (r"(?:it(?:'d| would)? be (?:great|brilliant|lovely|nice|good|amazing|awesome|wonderful|fab|fantastic|handy|"
         r"helpful|super|ace|grand|perfect|a big help|a help)|i(?:'d| would) (?:love|like|appreciate) it"
         r"|i(?:'d| would| should) be (?:most |very |really |so |ever so |much )?(?:grateful|thankful|obliged|glad|happy|delighted))"
         r" if you(?:'d|'ll)? ")
_FRAME = re.compile(
    r"^(?:would you mind(?: please)?\s+"
    r"|(?:could|can|would|will|won't|wouldn't|cannot|can't) you(?: please| kindly| maybe| possibly| perhaps"
    r"| just)*(?: be so kind as to| be able to| go ahead and| quickly)?\s+"
    r"|(?:would you )?be so (?:kind|good) as to\s+|would you be so good as to\s+"
    r"|(?:would you )?be (?:good|kind) enough to\s+|be a (?:good fellow|dear|love|pal|sport|darling|gem) and\s+"
    r"|(?:i(?:'d| would) (?:like|love|want)|i want|i need|i would appreciate it if|i'd appreciate it if) "
    r"(?:for )?you to\s+"
    r"|i(?:'d| would) appreciate it if you could\s+"
    r"|i wonder if you could\s+|i was wondering if you could\s+|do you think you could\s+|do me a favou?r and\s+"
    r"|go ahead and\s+|(?:is there )?any chance you (?:could|can|might)\s+|(?:would|is) it (?:be )?possible (?:for you )?to\s+"
    r"|(?:off|away) you (?=(?:go|pop|trot|toddle)\b)"
    r"|(?:you should|you can|you could|you need to|you have to|you must|try to|please try to|make sure to)\s+"
    r"|(?:can|could|may) (?:i|we) (?:please )?(?:ask you to|have you)\s+|would it (?:kill|hurt) you to\s+"
    r"|i'm asking you to\s+|if you could\s+|help me (?:and )?"
    r"|" + _WISH + r"(?:could |would |can |just )*"
    r"|you(?= (?:go|come|head|get|bring|fetch|find|take|grab|look|pick|run|walk|move|drive|pop)\b)\s+"
    # a suggestion is a request: "why don't you go to the study?", "how about fetching the corkscrew?"
    r"|why (?:don't|do not|dont) you\s+|why not\s+|(?:how|what) about\s+(?=\w+ing\b)|mind\s+(?=\w+ing\b)"
    r"|is it (?:ok|okay|alright|all right) (?:if you|for you to)\s+)",
    re.IGNORECASE,
)
# "I'd love it if you brought me a glass": the wish's past tense is the request's verb.
_WISHED_PAST = {"brought": "bring", "fetched": "fetch", "got": "get", "took": "take", "went": "go", "found": "find",
                "grabbed": "grab", "picked": "pick", "carried": "carry", "came": "come", "headed": "head",
                "popped": "pop", "handed": "hand", "passed": "pass", "looked": "look", "searched": "search"}
_WISH_IN_THE_PAST = re.compile(r"^(" + _WISH + r")(" + "|".join(_WISHED_PAST) + r")\b", re.IGNORECASE)
# A place said first and pointed at: "the laundry room is where I want you to go", "the porch,
# that's where you should go next" -> "go to the laundry room", "go to the porch next".
_WHERE_TO_GO = re.compile(
    r"^((?:the |my |our )?[\w' -]+?),? (?:that's|that is|is|'s) where (?:i (?:want|need|would like|'d like) you"
    r"(?: to (?:go|be))?|you (?:should|need to|must|have to|can|could|ought to) (?:go|be|head))\b", re.IGNORECASE)
# "let me make a list before I forget": what the speaker means to do, a want of theirs.
_LET_ME = re.compile(r"^let me (?!know\b|see\b|think\b)", re.IGNORECASE)
_ASK_FOR = re.compile(r"^(?:can|could|may) (?:i|we) (?:please )?(?:have|get)\b", re.IGNORECASE)
_TRAIL = re.compile(
    r"(?:[\s,]+(?:please|thanks|thank you|now|right now|asap|quickly|quick|robot|errand|for me please|"
    r"if you can|if you could|if possible|when you can|when you get a chance|ok|okay|"
    r"would you|will you|could you|can you|would you mind|would ya|will ya|yeah|"
    r"i think|i reckon|i guess|innit|cheers|thank you so much|thank you very much|thanks so much|thanks a lot|"
    r"(?:and )?thank you in advance|(?:and )?thanks in advance|thank you kindly|"
    r"many thanks|ta|real quick|no rush|no hurry|take your time|(?:and )?don't be (?:too )?long"
    r"|(?:as )?(?:quick|fast|soon) as you can|fast|sharpish|on the double|(?:and )?be quick(?: about it)?|(?:and )?hurry(?: up)?"
    r"|(?:and )?be careful(?: with it)?|(?:and )?mind (?:the|that|your) (?:icy |wet |bottom |top )?(?:step|steps|stairs|cat|dog|ice)|chop chop|like a (?:good )?(?:pet|dote|love|girl|boy|man|lad|lass))"  # (an Irish please)
    # a word of address only after a comma: "bring the jar of honey" keeps its honey
    r"|(?:,|(?<=please)|(?<=thanks))\s*(?:love|dear|mate|pet|sweetie|honey|buddy|yes|right|pal|partner|chief|boss|"
    r"my good (?:fellow|man|chap|friend|robot|sir)|old (?:bean|chap|boy|girl|thing|son|fruit|friend)|"
    r"sunshine|darling|eh|alright|lad|lass|son|kiddo|hun|hon|babe|bro|dude|sir|madam|ma'am|young man|young lady|my dear"
    r"|my love|sweetheart|lovey|whoopsie|hic|cariad|bach|petal|chuck|hen|good (?:man|woman|lad|girl|boy)"
    # the words of address and asides of Scots, Southern, Kiwi, Urdu, Cajun and West Country speech
    r"|wee man|big man|wee yin|aye|doll|sugar|go on(?: now)?|go ahead|ay|already|chur|e hoa|jee|ch[eè]re?"
    r"|my 'ansum|my 'andsome|m[ey] lover|m[ey] bird|mon (?:petit )?(?:robot|ami|cher)|there's a good (?:'un|one)"
    r"|proper job|dreckly(?: like)?|(?:c'mon,? )?I (?:ain't|haven't) got all day|man|boet|(?:my )?bru|ja|sound"
    # and of Geordie, Trinidadian and Appalachian speech
    r"|hinny|bonny (?:lad|lass)|mind|that's it|ta very much|nah|(?:you )?hear|darlin'?"
    # other languages' please, thanks and words of address: "por favor", "proszę", "jaldi jaldi", "beta"
    r"|por favor|porfa|gracias|proszę|prosze|dziękuję|dzięki|bitte|danke|merci|s'il (?:vous|te) pla[iî]t|grazie"
    r"|per favore|obrigad[oa]|xièxie|xiexie|xie xie|qǐng|jaldi(?: jaldi)?|beta|beti|ji|shukriya|dhanyavaad|habibi"
    r"|yalla|mija|mijo)"
    r"|\s+whenever you (?:feel like it|can|like|want|get a chance|fancy)"
    r"|\s+(?:or not|lah|leh|lor|sha|o)|,?\s*thanks a million|,?\s*thank (?:god|goodness|heavens)"
    r"|\s+(?:fam|bruh|lol|lmao|omg|xx+|x)"
    r"|,\s*welcome(?: to the family| home| back| aboard)?)+"  # "hello there little robot, welcome to the family"
    r"[\s.!?]*$"
    r"|[\s.!]+$",
    re.IGNORECASE,
)
_MAKE_WAY = re.compile(r"\b(?:make (?:(?:your|my|its) way|yourself(?= to\b)|a (?:quick )?(?:trip|journey|dash|beeline|run)(?= to\b))"
                       r"|pay a (?:quick )?visit(?= to\b)|^get(?= (?:in|into|inside) the\b)"
                       r"|take a (?:quick )?(?:walk|stroll|wander)(?= (?:over |down |up |out |back )?(?:to|into)\b)"
                       r"|(?:move|get|shift) (?:your|ur) (?:butt|bum|behind|backside|self)(?= (?:to|into|over|up|down)\b)"
                       r"|(?:take|get|shift) yourself(?: off| through| along| round| out)?(?= (?:to|into|over|up|down|through|in|inside|out)\b))",
                       re.IGNORECASE)  # "take yourself off to the bedroom"
# "start at the breakfast nook, then ...": the first place of a tour.
_START_AT = re.compile(r"^(?:start|begin)(?: off)? (?:at|in|by|with|from) ", re.IGNORECASE)
# Who is speaking, said first: "Carer here, go to ...", "it's Mum here."
_SPEAKER_HERE = re.compile(r"^(?:it's |this is )?(?:[A-Z][\w']* ){0,2}(?:[A-Z][\w']*|(?i:carer|nurse|mum|mom|dad|staff|"
                           r"doctor|grandma|grandpa|gran|nan|me)) here[,.!:;]+\s*(?=\w)")  # "make yourself to": a translation
# The place said first, the request after it without a comma: "in the pantry search for the jam".
_PLACE_FIRST = re.compile(r"^((?:in|from|on|at|inside|under|out of) (?:the |my |our )?[\w' -]{1,30}?) "
                          r"(?=(?:search|look|bring|fetch|get|grab|find|take|pick|hand|give|carry|check)\b)", re.IGNORECASE)
# A word of manner between the verb's parts: "hand me quick the sambal" (said as in other languages).
_MANNER_BEFORE_OBJECT = re.compile(r"\b(?:quick|quickly|fast|now|immediately)\s+(?=(?:the|a|an|my|your|our|some)\b)",
                                   re.IGNORECASE)
# "have a look for my phone" is "look for my phone" (not a question opening with "have").
_HAVE_A_LOOK = re.compile(r"\b(?:have|take) a (?:quick |good |little |wee )?(look|peek|search|hunt|rummage|rake|keek|nosey|scout"
                          r"|squiz|gander|dekko|shufti|butcher's)\b",
                          re.IGNORECASE)
# "give the carpet a hoover" asks for the action its noun names: "hoover the carpet".
_GIVE_IT_A = re.compile(r"(?:^|(?<=, ))give ((?:the|our|this|that) [\w' -]{1,30}?|it|them) a (?:wee |quick |good |proper |little )?"
                        r"(hoover|clean|wash|dust|polish|wipe|scrub|tidy|sweep|mop|iron|vacuum|water|rinse)\b", re.IGNORECASE)
# Soup is drunk in many Englishes ("I want to drink this pepper soup"); errand eats it, with a spoon.
_DRINK_SOUP = re.compile(r"\bdrink(?= (?:[\w-]+ ){0,3}soup\b)", re.IGNORECASE)
# Idioms of starting something: "let's get some tunes going" (play music), "get a brew on" and
# "put the jug on" (make tea), "whip up a batch of perogies" (cook).
_GET_GOING = re.compile(r"\b(?:get|put|stick) ((?:some|a few|a bit of|the) (?:tunes|music|beats|songs|records|radio))"
                        r" (?:going|on)\b", re.IGNORECASE)
_BREW_ON = re.compile(r"\b(?:get|put|stick) (?:a|the) (?:brew|kettle|jug) on\b", re.IGNORECASE)
_WHIP_UP = re.compile(r"\b(?:whip|rustle) up\b", re.IGNORECASE)
_JAM_OUT = re.compile(r"\b(?:jam|vibe|rock) out(?= to\b)", re.IGNORECASE)  # "i wanna jam out to some taylor swift"
_SPACES = re.compile(r"\s+")
# A word of address between commas: "go into the sitting room, dear, and then ...".
_ADDRESS_BETWEEN_COMMAS = re.compile(r",\s*(?:dear|love|mate|darling|sweetie|pet|pal|lad|lass|hun|honey|buddy|sir|madam|"
                                     r"ma'am|dude|bro|c'mon|come on|sige|jaldi|jee|ji|beta|chur|e hoa|ch[eè]re?|my lover"
                                     r"|me bird|my 'ansum)\s*,", re.IGNORECASE)
# "bring me my pills please, it's gone eight": a "please" before a comma inside the command.
_PLEASE_BEFORE_COMMA = re.compile(r"\s+please(?=\s*,)", re.IGNORECASE)
# "I could do with a coffee": a want said as an idiom.
_COULD_DO_WITH = re.compile(r"\b(i|we) could (?:really |definitely |so |just |certainly )?(?:do with|go for)", re.IGNORECASE)
# "I'm bored and fancy a game": the tagger takes a "fancy" without its subject for an adjective
# ("fancy/JJ getting/NN"), and often with it too ("I fancy/JJ reading/NN in the deckchair");
# "would like", the same want, it tags as one.
_AND_FANCY = re.compile(r"\b(and|but|so|,|i|we) fancy\b", re.IGNORECASE)
# "help me walk to the bathroom" asks errand to guide the speaker, as "take me to" does.
_HELP_ME_WALK = re.compile(r"\bhelp me (?:to )?(?:walk|get|go|hobble|limp|climb|move|make my way)\s+"
                           r"(?=(?:to|into|up|down|over|across|out|back|along)\b)", re.IGNORECASE)
# "I'll have a banana": a want said as an order, which keeps its "will" (an order of food names
# the thing to bring, where "I want a banana" says the speaker is hungry).
_WILL_HAVE = re.compile(r"\b(i|we)(?: will|'ll) have(?! to\b)", re.IGNORECASE)
# "too dark in here", "way too cold": a state said without its subject.
_DEGREE_FIRST = re.compile(r"^((?:(?:way|far|much|a bit|bit|a little) )?too \w+)", re.IGNORECASE)
# Broken English: "me need the ladder", "into the attic you go", "..., please you bring it".
_ME_FOR_I = re.compile(r"^me (need|want|like|would like)\b", re.IGNORECASE)
_PLACE_THEN_GO = re.compile(r"^((?:into|to|in|up to|over to|down to) [\w' -]+?),? (?:you )?go\s*[.!]*$", re.IGNORECASE)
_YOU_BEFORE_VERB = re.compile(r"(?:(?<=[,;] )|(?<=\band ))(please )?you (?=(?:bring|fetch|get|grab|find|take|go|look|pick|carry|hand)\b)",
                              re.IGNORECASE)
# "..., after that the utility room and at the end the terrace": the last step, said as a learner may
_AT_THE_END = re.compile(r"\b(?:at|in) the end(?= (?:the|to|go|bring|fetch|find|take|get)\b)", re.IGNORECASE)
# leftovers, not a place: "hand me the baozi from yesterday"
_FROM_A_TIME = re.compile(r"\s+from (?:yesterday|last night|this morning|earlier|the other day|lunch|dinner|breakfast)"
                          r"(?=\s*(?:$|[,.!?;]|and\b|then\b))", re.IGNORECASE)  # (not "from the lunch box")
# Said before the request, and no request of its own: "forget the newspaper, fetch me the
# magazine", "stop what you're doing and bring me the first aid kit", "no need to hurry, just go to
# the study", "don't worry about the mess, just ...", "don't forget to bring the umbrella".
_CANCELLED = re.compile(r"^(?:forget|never ?mind|scratch|skip)(?: about)? (?:the|my|that|this|those|these) [^,]+,\s*",
                        re.IGNORECASE)
_STOP_WHAT_YOU_DO = re.compile(r"^(?:stop|drop|leave) what(?:ever)? you(?:'re| are) doing(?:,| and| then)*\s*", re.IGNORECASE)
_REASSURANCE = re.compile(r"^(?:there's )?(?:no need to|you (?:don't|do not) (?:have|need) to|(?:don't|do not) (?:worry|bother|"
                          r"fret|panic|fuss))\b[^,]*,\s*(?=(?:but |and |so )?(?:just|please|instead)\b)", re.IGNORECASE)
_REMEMBER_TO = re.compile(r"\b(?:(?:don't|do not|dont) forget|remember|be sure) to\s+", re.IGNORECASE)
# The end of one step said before the next: "when you're finished there head to the sauna", "once
# you find them bring them to me" -> "then head to ...", "then bring them ...".
_ONCE_DONE = re.compile(r"(?:[,.;]\s*|\s)(?:and\s+)?(?:when|once|after|as soon as) you(?:'re| are|'ve| have)?\s*"
                        r"(?:(?:finished|done|through|there|back)(?: there| here| with (?:that|it|them))?"
                        r"|(?:find|found|get|got|have|grab|grabbed) (?:it|them|that|those))[,.]?\s+", re.IGNORECASE)
_READY_FIRST = re.compile(r"^(?:when|once|after) you(?:'re| are|'ve| have) (?:done|finished|ready)(?: \w+ing)?,?\s+", re.IGNORECASE)
# When, said first or last, is not what: "in five minutes, bring me my vitamins", "in a sec, ...".
_WHEN = (r"(?:in|within) (?:a|an|one|two|three|four|five|ten|fifteen|twenty|thirty|half an?|a few|a couple of|\d+)? ?"
         r"(?:sec|secs|second|seconds|min|mins|minute|minutes|hour|hours|bit|while|moment|jiffy|tick)")
_WHEN_FIRST = re.compile(r"^" + _WHEN + r"\b,?\s*(?=\w)", re.IGNORECASE)
_WHEN_LAST = re.compile(r",?\s+" + _WHEN + r"\s*[.!]*$", re.IGNORECASE)
# Said without its subject or its "you": "need to bore a hole in this plank", "can go to the
# balcony for me or not?" (as Singapore English asks).
_NO_SUBJECT_WANT = re.compile(r"^(need|want|have|got) to\b", re.IGNORECASE)
# "got nothin' to read on the dunny", "feel like listening to ...": a statement without its "I".
_NO_SUBJECT_GOT = re.compile(r"^(?:got|gotten)(?= (?:a|an|nothing|no|some|heaps|loads|lots|the|this|these|my|too)\b)"
                             r"|^(?=feel like\b)", re.IGNORECASE)
# "I'd sure love to ...", "I sure could use ...": the "sure" of emphasis.
_SURE = re.compile(r"\b(I'd|I would|we'd|I|we) sure(?= (?:love|like|could|would|need|want|am|do|appreciate)\b)", re.IGNORECASE)
# "go water the plants", "go iron my shirts": something errand cannot do after "go" is what is
# asked (the verbs errand has no skill for, and the chores WordNet would only find it out for).
_CHORES = sorted(v for v in VERB_LEXICON[VerbClass.CANNOT] if "_" not in v) + "hoover mow rake weed polish scrub wipe".split()
_GO_DO_A_CHORE = re.compile(r"^go (?=(?:" + "|".join(_CHORES) + r")\b (?:the|my|our|them|those|these|his|her|all)\b)",
                            re.IGNORECASE)
# "im knackered, want a nap": a want after a statement, its subject left out as in a text message
# ("..., need to cut it down", "bored of screens, wanna read for a bit")
_WANT_AFTER_COMMA = re.compile(r"(?<=, )(want|need|fancy|(?:have|got)(?= to\b)) (?=(?:a|an|some|to)\b)", re.IGNORECASE)
_CAN_WITHOUT_YOU = re.compile(r"^can (?=(?:go|help|bring|fetch|get|find|take|grab|pick|look)\b)", re.IGNORECASE)
_HAPPEN_TO = re.compile(r"^((?:would|do|did|could) you) happen to\b", re.IGNORECASE)


def strip_polite(text: str) -> str:
    """The request without greetings, politeness frames and trailing 'please'; '?' is kept."""
    body = _SPACES.sub(" ", _PICTOGRAPHS.sub(" ", text).strip().replace("’", "'"))
    body = _SHORTHAND_WORD.sub(lambda m: _SHORTHAND[m.group(1).lower()], _ELONGATED.sub(r"\1", body))
    body = standard_spelling(body)
    body = _DIGIT_WORD.sub(lambda m: "to" if m.group(1) == "2" else "for", body)
    body = _PLACEHOLDER.sub("", _ELLIPSIS.sub(_paused, _HESITATION_IN_PHRASE.sub(r"\1 ", body))).strip(" ,")
    body = _SOUNDALIKE.sub(_heard_as, body)
    body = _RESTART.sub("", body)
    body = _REPEATED_DETERMINER.sub(r"\1", _HESITATION.sub("", body)).strip()
    body = _THINKING_ALOUD.sub("", _REPEATED_WORDS.sub(r"\1", body))
    body = _WH_IS.sub(r"\1 is", _WHATS_IT_CALLED.sub("", body))  # (after the hesitations: "the, um, what's it called, the tyre pump")
    body = _ROOT_AROUND.sub("look", _ID_LIKE.sub("I'd ", body))
    body = _ONCE_DONE.sub(", then ", _REMEMBER_TO.sub("", correct_self(body)))
    body = _WHEN_LAST.sub("", _WHEN_FIRST.sub("", _READY_FIRST.sub("", body)))
    body = _HELP_ME_WALK.sub("take me ", _WHERE_TO_GO.sub(r"go to \1", body))
    body = _LET_ME.sub("I want to ", _START_AT.sub("go to ", _SPEAKER_HERE.sub("", body)))
    body = _COULD_DO_WITH.sub(r"\1 need", _AND_FANCY.sub(r"\1 would like", body))
    body = _ADDRESS_BETWEEN_COMMAS.sub(",", _WILL_HAVE.sub(r"\1 will need", _PLEASE_BEFORE_COMMA.sub("", body)))
    body = _DEGREE_FIRST.sub(r"it's \1", _NO_SUBJECT_WANT.sub(r"I \1 to", _CAN_WITHOUT_YOU.sub("", body)))
    body = _GO_DO_A_CHORE.sub("", _SURE.sub(r"\1", _NO_SUBJECT_GOT.sub(lambda m: "I've got" if m.group(0) else "I ", body)))
    body = _WANT_AFTER_COMMA.sub(r"I \1 ", body)
    body = _YOU_BEFORE_VERB.sub(r"\1", _PLACE_THEN_GO.sub(r"go \1", _ME_FOR_I.sub(r"I \1", body)))
    body = _FROM_A_TIME.sub("", _AT_THE_END.sub("finally", body))
    body = _WISH_IN_THE_PAST.sub(lambda m: m.group(1) + _WISHED_PAST[m.group(2).lower()], body)
    for _ in range(4):
        before = body
        body = _REASSURANCE.sub("", _STOP_WHAT_YOU_DO.sub("", _CANCELLED.sub("", _LEAD.sub("", body))))
        body = _ASK_FOR.sub("bring me", body)
        body = _FRAME.sub("", _HAPPEN_TO.sub(r"\1", body))
        body = _TRAIL.sub("", body).strip()
        body = _MANNER_BEFORE_OBJECT.sub("", _PLACE_FIRST.sub(r"\1, ", body))
        if body == before:
            break
    return _HAVE_A_LOOK.sub(lambda m: "search" if m.group(1).lower() == "search" else "look",
                            _MAKE_WAY.sub("go", _DRINK_SOUP.sub("eat", _GIVE_IT_A.sub(r"\2 \1", _starting_idioms(body)))))


def _starting_idioms(body: str) -> str:
    body = _GET_GOING.sub(r"play \1", body)
    body = _JAM_OUT.sub("listen", body)
    return _WHIP_UP.sub("cook", _BREW_ON.sub("make a cup of tea", body))


def _paused(match: re.Match[str]) -> str:
    word = match.group(1) or ""
    return f"{word} " if word.lower() in _MID_PHRASE else f"{word}, " if word else ""


def _heard_as(match: re.Match[str]) -> str:
    before = match.string[: match.start()].split()
    if before and before[-1].lower() in _NOT_BEFORE_SOUNDALIKE:  # "the form the bank sent"
        return match.group(1)
    return _SOUNDALIKE_WORD[match.group(1).lower()]


def only_hesitation(text: str) -> bool:
    """Whether the text is nothing but hesitation sounds ("um", "uh hmm um"): said, but empty."""
    return bool(_ONLY_HESITATION.match(text))


def correct_self(text: str) -> str:
    """The command as the speaker corrected it: the noun phrase before ", no, the Y" (from its
    determiner on) becomes "the Y" ("bring the tin from the kitchen, no, the dining room")."""
    first = text.split(" ", 1)[0].lower()
    restart = next((m for m in _RESTARTED.finditer(text) if m.group(1).lower() == first), None)
    if restart is not None:
        text = text[restart.start(1):]
    while (m := _CORRECTION.search(text)) is not None:
        before, correction = text[: m.start()], text[m.end():]
        starts = [d.start() for d in _DETERMINER.finditer(before)]
        if not starts:
            return before + " " + correction
        text = before[: starts[-1]] + correction
    return text


def had_polite_frame(text: str) -> bool:
    """Whether the text opens (after greetings) with 'could you', 'can you', 'would you' ..."""
    body = _LEAD.sub("", _SPACES.sub(" ", text.strip().replace("’", "'")))
    return bool(_FRAME.match(body) or _ASK_FOR.match(body))

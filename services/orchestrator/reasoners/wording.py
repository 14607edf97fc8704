"""Wording variants to one spelling, before the instruction grammar reads a sentence.

Politeness ("could you kindly", "pls ... thx"), contractions and possessives, gerunds after "before"
or "start by", statements of a wanted state ("the banana goes on the plate"), side phrases from the
robot's point of view (relations become one token, so their prepositions never split a clause), and
conditions worded as "in case", "should X be", "provided". Applied sentence by sentence, so ``^`` and
``$`` in :data:`REPLACEMENTS` are the start and end of a sentence.
"""

from __future__ import annotations

import functools
import re

# a side phrase ends the noun phrase ("the bowl on the left", "the cup on the left, then ..."), unlike
# "on the left plate", where "left" describes the plate that follows
_SIDE_END = r"(?=\s*(?:$|[,.;!?]|(?:of the table|and|then|in|into|inside|on|onto|next|near|beside|please)\b))"

# past forms after "if you" or "once you have": the verb's plain form
PAST = {
    "moved": "move", "placed": "place", "dropped": "drop", "grabbed": "grab", "picked": "pick", "stacked": "stack",
    "took": "take", "taken": "take", "brought": "bring", "transferred": "transfer", "handed": "hand",
    "gave": "give", "passed": "pass", "fetched": "fetch", "lifted": "lift", "tossed": "toss", "popped": "pop",
}  # fmt: skip

REPLACEMENTS = (
    (r"[\u2014\u2013]|\s-\s|--", ", "),
    (r"\bon\s+top\s+of\b", "onto"),
    (r"\b(left|right)[- ]hand(?:ed)?\b", r"\1"),
    (r"\b(small|medium|mid|large|big|regular|normal|full)[- ]sized?\b", r"\1"),
    (r"\bin\s+to\b", "into"),
    (r"\binside\s+of\b", "inside"),
    (r"\bdoesn't\b|\bdoesnt\b", "does not"),
    (r"\bdon't\b", "do not"),
    (r"\bisn't\b", "is not"),
    (r"\baren't\b", "are not"),
    (r"\bit's\b", "it is"),
    (r"\b(that|which|what|who)'s\b", r"\1 is"),
    (r"\bthere's\b", "there is"),
    (r"\byou'll\b", "you will"),
    (r"\b(you|we|they)'re\b", r"\1 are"),
    (r"\bi'm\b", "i am"),
    (r"\bi'd\b", "i would"),
    (r"\b(i|we|they)'ve\b", r"\1 have"),
    (r"\bit'll\b", "it will"),
    (r"\b(\w+)'s\s+(?:already\s+)?got\b", r"\1 has"),
    (r"\b(\w+)'s\s+(?=(?:hidden|hiding|under|beneath|underneath|covered|in|on|inside|empty|full)\b)", r"\1 is "),
    (r"\bi'll\b", "i will"),
    (r"\b(?:you've|you have)\b", "you have"),
    (r"\b(\w+)'s been\b", r"\1 has been"),  # "the tape's been covered"
    (r"(\w)'s\b", r"\1"),  # possessive: "the bunny's colour" -> "the bunny colour"
    # gerunds after "before/after/by/start by/mind": the verb's plain form
    (r"\b(put|set|get|cut)ting\b", r"\1"),
    (r"\bgrabbing\b", "grab"),
    (r"\b(drop|stop|pop|chuck)ping\b", r"\1"),
    (r"\b(pass|lower|hand|toss|throw|shift|stick)ing\b", r"\1"),
    (r"\b(plac|mov|tak|stor|leav)ing\b", r"\1e"),
    (r"\b(pick|stack|nest|pile|lift|fetch|carry|transfer|hold|bring)ing\b", r"\1"),
    (r"^\s*(?:start|begin) (?:by|with) ", "first "),
    (r"^\s*(?:do me a favou?r and)\s+", ""),
    (r"\b(?:would|do) you mind\s+", ""),
    (r"\s+for me\b", ""),
    (r"\bpls\b|\bplz\b", "please"),
    (r"[,\s]*\b(?:thx|thanks(?: so much| a lot)?|thank you(?: so much)?|cheers|ta)\b[.!]*\s*$", ""),
    (r"^\s*(?:(?:hi|hello|hey|um+|uh+|okay so|ok so|right|alright|so)\b[,!.:\s]*)+", ""),
    (r"^\s*(?:what i need is|here is what i need|first things first)\s*:\s*", ""),
    (r"\bbefore anything else\b,?", "first"),
    (r"\b(?:would|could|will|can) you be able to\s+", ""),
    (
        r"^\s*(?:i|we) (?:would|will) (?:really )?(?:appreciate it|love it|be grateful|like it) if you "
        r"(?:could |would )?",
        "",
    ),
    (r"^\s*(?:it would be (?:great|nice|lovely|helpful)) if you (?:could |would )?", ""),
    (r"^(" + "|".join(PAST) + r")\b", lambda m: PAST[m.group(1)]),  # "... if you moved X"
    (
        r",?\s*and,?\s*(?:once|when|after) (?:that|this|it) (?:is|has been|was) (?:done|finished|complete|there|"
        r"in place|in|on|down|placed)d?\b,?\s*",
        ", then ",
    ),
    (
        r",\s*(?:and )?(?:once|when|after) (?:that|this|it) (?:is|has been|was) (?:done|finished|complete|there|"
        r"in place|in|on|down|placed)d?\b,?\s*",
        ", then ",
    ),
    (r"(?:^|\s)\d\)\s*", ". "),  # "1) mug on plate 2) block in mug": numbered steps
    # step labels and "when that's done": the order of the steps
    (r"^\s*step (?:one|1)\s*[:,.-]?\s*", "first "),
    (r"^\s*step (?:two|three|four|five|[2-9])\s*[:,.-]?\s*", "then "),
    (
        r"^\s*(?:when|once|after|as soon as) (?:that|this|it) (?:is|has been|was) (?:done|finished|complete)d?\b,?\s*",
        "then ",
    ),
    (
        r"^\s*(?:when|once|after) you (?:are|have|have been) (?:done|finished)(?: with (?:that|it|this))?\b,?\s*",
        "then ",
    ),
    (r"^\s*(?:once|as soon as|when) (?=(?:you have|you|having) (?:put|set|" + "|".join(PAST) + r")\b)", "after "),
    (r"\b(after (?:you have|having|you)) (" + "|".join(PAST) + r")\b", lambda m: f"{m.group(1)} {PAST[m.group(2)]}"),
    (r"\b(?:would|will|could) you be so kind as to\s+", ""),
    (r"^\s*(?:quick one|quick question|one more thing|also|next up|ok then|right then)\s*[:,]\s*", ""),
    (r"(^|,\s*|;\s*|\band\s+)(?:just|only|simply|gently|carefully|slowly|quickly|perhaps)\s+(?=[a-z0-9])", r"\1"),
    (
        r"^\s*(?:could|can|would|will|might) ((?:the|all the|every|each|both) [a-z ]+?) (?:go|be put|be placed|"
        r"be moved) (in|into|inside|on|"
        r"onto)\s+",
        r"put \1 \2 ",
    ),
    # trailing manner, timing and reasons: not part of the destination
    (
        r"\bso (?:that )?(?:it|they) (?:sits?|rests?|ends? up|stands?|lies?|is|are) (next to|beside|near|by|"
        r"alongside)\b",
        r"\1",
    ),
    # words after the request that ask nothing: "..., would you?", "... k", "... at some point", "..., he'll be happy",
    # "... with her other toys", "..., the kids like that"
    (r",?\s*(?:would|will|could|can) you\s*\??\s*$", ""),
    (r",\s*(?:it )?(?:does not|doesn't|doesnt) matter which(?: one)?\s*$", ""),  # "the basket or the box, doesn't ..."
    (r",\s*the [a-z]+(?:'s| is)? (?:for|meant for) [a-z ]+$", ""),  # "in the box, the basket's for toys": a reason
    (r",?\s+(?:ok|okay|kk|k)\s*$", ""),
    (r",?\s+(?:at some point|sometime|some time|later on|later|today|tonight)\s*$", ""),
    (r",\s*(?:he|she|they|i|we)(?:'ll| will) be (?:so )?(?:happy|pleased|glad|thrilled|grateful)\s*$", ""),
    (r"\s+with (?:her|his|their|the|my|our|your) other [a-z]+(?=[\s,.!?]*$)", ""),
    (r",\s*(?:the kids?|he|she|they|my [a-z]+) (?:like|love|likes|loves|enjoy|enjoys) (?:that|it)\s*$", ""),
    (
        r",?\s+(?:so (?:that )?(?:it|they|we|i|you|he|she|the \w+) (?!(?:is|are|sits?|rests?|ends? up|stands?|"
        r"lies?) (?:next|beside|near|in|on|to|at|by|inside|onto|behind|alongside)\b)[a-z' ]+|before (?:we|i|"
        r"you) (?:start|begin|go|leave|eat|arrive)\b[a-z ]*|for a (?:moment|second|bit|while|minute)|carefully|"
        r"gently|slowly|quickly|quick|asap|at once|after all|immediately|if you can|if possible|when you can|"
        r"when you get a chance|for now|just this once|this once|for once)\s*$",
        "",
    ),
    (
        r"(?:,\s*|\s+)(?:i am|we are|i'm) (?:so |really )?(?:starving|hungry|peckish|tired|bored|busy|late|in a hurry|"
        r"in a rush)\s*$",
        "",
    ),
    # "exactly 2 bananas in the basket; no more, no fewer": the count said again
    (r"[;,]\s*no more,? no (?:fewer|less)\s*$", ""),
    # "..., that's where my hand goes", "..., that's why i ask": a reason after the request
    (r",\s*(?:that is|that's|thats) (?:where|why|how|what|because)\b[^.;!?]*$", ""),
    # "pile the bowls up, otherwise they take up the whole table": what happens if not, no other request
    (
        r",\s*(?:or|otherwise|or else)\s+(?:they|it|he|she|we|i|you|the [a-z]+) (?:take|takes|get|gets|will|would|"
        r"might|could|make|makes|fall|falls|roll|rolls|break|breaks|clutter|clutters|block|blocks|are|is)\b[^.;!?]*$",
        "",
    ),
    # "put the knife in the basket now b4 the baby grabs it": when, not which
    (
        r",?\s+(?:now\s+)?(?:before|b4) (?:the [a-z]+|my [a-z]+|he|she|they|someone|anyone|somebody|anybody|the kids?) "
        r"(?:grabs|gets|comes|wakes|sees|finds|arrives|starts|eats|knocks|takes|breaks|spills|touches|goes|returns|"
        r"can|could|will|does|tries|notices)\b[^,.;!?]*$",
        "",
    ),
    # "..., and that's all for now": the end of the request, not 'all' of anything
    (r",?\s*(?:and )?(?:that is|that's|thats) (?:all|it|everything)(?: for (?:now|today|the moment))?\s*$", ""),
    # "hand it to me now"; not "the way it is now"
    (r"(?<!\bis)(?<!\bare)(?<!\bdoes)(?<!\bdo)(?<!\blook)(?<!\blooks)(?<!\bwas),?\s+(?:right )?now\s*$", ""),
    (r"(?:,\s*|(?<!\bbut)(?<!\bor)\s+)not the [a-z ]+?(?: one)?\s*$", ""),  # "grab the grey bottle, not the black one"
    # "stack the bowls, largest at the bottom": the order of a stack is the planner's (largest first)
    (r",\s*(?:with )?(?:the )?(?:largest|biggest|smallest|heaviest)(?: one)? (?:at|on) the (?:bottom|top)\s*$", ""),
    # what someone does with it, after a comma: "except the blocks, which my daughter is still building with"
    (r",\s*(?:which|who) (?:my|his|her|our|their|your|i|you|we|they|he|she)\b[^,.;!?]*$", ""),
    (r"(except (the [a-z ]+?))\s*,\s*leave \2(?: (?:out|alone|be|there|where it is))?\s*$", r"\1"),
    # a relation corrected between commas: "move the knife beside, i mean behind, the box"
    (
        r"\b(behind|beside|next to|in front of|inside|into|onto|in|on|near|left of|right of),\s+(?=(?:the|a|an|my)\b)",
        r"\1 ",
    ),
    (
        r"((?:except|but not) (the [a-z ]+?))\s*,\s*\2 (?:stays?|remains?|is staying)(?: put| where it is| there|"
        r" in place)?\s*$",
        r"\1",
    ),
    # "put everything in the box, the knife stays where it is": all but the knife; after one object, nothing to add
    (
        r"^(?=.*\b(?:all|every|everything|each|both|anything|things|stuff)\b)(.*?),\s*(the [a-z ]+?) "
        r"(?:stays?|remains?|"
        r"is staying) (?:put|where it is|there|in place)\s*$",
        r"\1 except \2",
    ),
    (r",\s*the [a-z ]+? (?:stays?|remains?|is staying) (?:put|where it is|there|in place)\s*$", ""),
    # corrections: "in the basket, no, sorry, in the bowl", "the blue block, no wait, the orange block"
    (
        r"\b(?:in|into|on|onto|inside) the [a-z ]+?\s*,?\s*(?:no|sorry|wait|i mean|actually|or rather)(?:\s*,?\s*(?:no|"
        r"sorry|wait|i mean|actually))*\s*,?\s*(?=(?:in|into|on|onto|inside) the )",
        "",
    ),
    (  # "the yellow banana, no the brown one": the brown banana (the one corrected keeps its noun)
        r"\bthe (?:[a-z]+ )*?(?P<noun>[a-z]+)\s*,?\s*(?:no|sorry|i mean|actually)(?:\s*,?\s*(?:no|sorry|wait|i mean|"
        r"actually))*\s*,?\s*the (?P<adj>[a-z]+) one\b",
        lambda m: f"the {m.group('adj')} {m.group('noun')}",
    ),
    (r"\bthe [a-z ]+?\s*,?\s*no(?:\s*,?\s*(?:sorry|wait|i mean|actually))*\s*,?\s*(?=the )", ""),
    (r"\b(in|into|on|onto|inside) the [a-z ]+?\s*,?\s*(?:no,?\s*)?(?:sorry,?\s*)?i (?:meant|mean)\s+(?=the )", r"\1 "),
    (r"^\s*you (?:could|can|might|should|would)\s+", ""),  # "perhaps you could set ..."
    (r"\b(should|would|could|must|need|did|was|were|has|have)n't\b", r"\1 not"),
    (r"\bcan't\b|\bcannot\b", "can not"),
    (r"\bwon't\b", "will not"),
    (r"^((?:the|a|an|some|something|anything)\b[a-z ]*?)\s*,\s*(into|in|onto|on)\s+", r"put \1 \2 "),
    (r"\b(?:can|could|would|will) you to\b", r"you"),  # "can you to put ..."
    (r"^\s*(?:is it possible|would it be possible|is there any way) (?:for you )?to\s+", ""),
    (
        r"^\s*(?:i think|i guess|i believe|maybe|perhaps)\s+((?:the|all the|every|each|both) [a-z ]+?) (?:should|"
        r"could|might|must)(?: probably| maybe| really)? (?:go|be put|be placed|end up) (in|into|inside|on|onto)\s+",
        r"put \1 \2 ",
    ),
    (r"\bhold on to\b|\bhold onto\b", "hold"),
    (r"\s*->\s*", " to "),
    (r",?\s*(?:and )?then you(?: are| will be) (?:done|finished)\s*$", ""),
    (r",?\s*in (?:that|this|the same) order\s*$", ""),
    (r",?\s*when you are (?:done|finished)(?: with that| with it)?\s*,?", ""),
    (
        r"(?:(?<=thing)|(?<=things)|(?<=object)|(?<=objects)|(?<=item)|(?<=items)|(?<=one))\s+(?:that )?you can "
        r"(?:see|find|reach)\b",
        "",
    ),  # "the biggest thing you can see"
    (
        r",?\s*leaving ((?:the [a-z ]+?)(?: and the [a-z ]+?)?) (?:where (?:it is|they are)|alone|in place|"
        r"untouched|be)\s*$",
        r" except \1",
    ),
    (r",\s*any (?:\d+|one|two|three|four)\s*$", ""),
    (r"\bevery last\b", "every"),
    (r"\bnon-?empty\b", "occupied"),
    (r"\b(?:that|which) (?:are|is) (in|on|inside) the\b", r"\1 the"),
    (r"\bvery\s+", ""),
    (r"\bbefore you do anything else\b,?", "first"),
    (r",?\s*and (?:finish|end) (?:by|with)\s+", ", then "),
    (r"(?:^|\s)\(\d\)\s*", ". "),  # "(1) put ... (2) put ..."
    (r"\bkindly\s+|\bmaybe\s+", ""),
    (r"\bplease\s+to\s+", ""),
    (r"^\s*(?:can|could|may) i (?:have|get|please have)\b", "give me"),
    (r"(^|,\s*|;\s*)(?:please\s+)?you\s+(?=(?:take|put|grab|pick|place|move|set|drop|get|bring|stack)\b)", r"\1"),
    (r"(^|\band\s+|,\s*|then\s+)(put|place|drop|set)\s+(in|into|inside|on|onto)\b", r"\1\2 it \3"),
    (r"(^|\band\s+|,\s*|then\s+)(put|place|drop|set)\s+((?:the\s+)?[a-z]+)\s+inside\s*$", r"\1\2 \3 inside it"),
    (r"\ba pair of\b", "two"),
    (r"\bany\s+(?=(?:two|three|four|five|\d+)\b)", ""),
    (r"\bgot (covered|hidden|buried|stuck|trapped|moved|knocked|dropped|tucked)\b", r"was \1"),
    (r"\b(?:(?:has|have)\s+)?(?:already\s+)?got\b", "has"),
    (r"^\s*if you (?:can )?(?:see|spot|find|notice)\b", "if there is"),
    (r"^(\s*if\b[^,]*?)\s+then\s+", r"\1, "),  # "if the bowl is empty then place ..."
    (r"^\s*(?:only if|provided)\b", "if"),
    (r",?\s*but only if\b", " if"),
    (r"\bfailing that\b", "otherwise"),
    (r"\b(the [a-z ]+?),? (?:sorry|i mean|or rather|rather|actually),? (?=the )", ""),
    (r"^\s*not (the [a-z ]+?)\s*[:,]\s*(.+)$", r"\2 except \1"),
    (r",?\s+(?:leav(?:ing|e) out|but leave out|but not|without)\s+(the [a-z ]+?)\s*$", r" except \1"),
    (r"\s+instead\s*$", ""),
    (
        r",?\s*and make sure nothing ([a-z ]+?) (?:ends up|goes|gets|is|lands) in (?:there|it|them)\s*$",
        r", but keep anything \1 out of it",
    ),
    (r"\s+and (?:hand|give) (?:it|them) (?:to me|over)\s*$", ""),
    (r"\b(?:hand|pass|give|bring) (it|them|the [a-z ]+?) (?:to me|over to me|over(?=\s*$))", r"give me \1"),
    (r"\b(?:hand|pass) over\b|\bpass me\b|\bbring me\b", "give me"),
    (r"\bdig (it|them|the [a-z]+) out\b", r"take \1"),
    (
        r"^\s*(?:out )?of (?:all )?(?:the )?([a-z]+s),\s*(pick|grab|take|get|put|place|move|drop|set)(?: up)? "
        r"the (\w+est)(?: one)?\b",
        r"\2 the \3 of the \1",
    ),
    (r"\s+(?:that (?:is|are) |which (?:is|are) )?(?:on|from) the table(?=\s+(?:in|into|inside|onto|on|to)\b)", ""),
    (r"\s+(?:too|as well|also)(?=\s*(?:$|[,.;!?]))", ""),
    (r"\bover\s+(to|into|onto)\b", r"\1"),
    (r"\bpick\s+out\b", "pick up"),
    # "take it out of the basket and put it on the plate": it (what was named), the one in the basket
    (r"\b(get|take|pull|lift)\s+(it|them)\s+out(?: of| from) ((?:the|a|an|my) [a-z]+)\b", r"\1 \2 out of \3"),
    (r"\b(get|take|pull|lift)\s+(it|them)\s+out\b(?! of\b)", r"\1 \2"),
    (r"^\s*(?:in the event that|in case|if ever|supposing|suppose|assuming|assume|given that)\s+", "if "),
    (
        r"^\s*(?:in case|when|whenever|provided that|as long as|once|as soon as)\s+(?!you\b|i\b|we\b|more\b|again\b)",
        "if ",
    ),
    (
        r"^\s*should\s+(.+?)\s+(?:be|turn out to be|prove to be|end up)\s+(empty|full|occupied|clear|free)\b",
        r"if \1 is \2",
    ),
    (
        r",?\s+or (in|into|on|onto) (the [a-z ]+?) if (?:there is|there are|it is|it does|they are|"
        r"not)(?: something| anything)?\s*$",
        r", otherwise \1 \2",
    ),
    # statements of where a thing should end up: "the banana goes on the plate", "i need the doll in the bowl"
    (
        r"^\s*(?:i|we)\s+(?:need|want|would like)\s+((?:the|a|an|this|these|those|all|every|\d+|two|"
        r"three)\s+[a-z ]+?)\s+"
        r"(in|into|inside|on|onto)\s+",
        r"put \1 \2 ",
    ),
    (
        r"(^\s*(?:(?:first|next|then|after that|finally|lastly),?\s+)?|,\s*(?:and\s+)?(?:then|second(?:ly)?|"
        r"third(?:ly)?|next|finally|lastly)\s+|"
        r";\s*(?:then\s+)?)"
        r"((?:the|a|an|this|these|those|every|all|each|both|everything)\b(?:(?!\b(?:that|which|who|"
        r"then)\b)[a-z ])*?)\s+"
        r"(?:goes|go|belongs|belong|should go|needs to go|has to go)\s+(in|into|inside|on|onto)\s+",
        r"\1put \2 \3 ",
    ),
    (r",\s*(?:and )?so,?\s+(?!that\b)", ", "),  # "I need to cut some tape, so hand me ..."
    # "clear everything off the table into the basket", "clear the plate into the bowl": move what is there
    (
        r"^\s*clear (everything|all(?: the [a-z]+)?|the [a-z]+?) (?:off|from) (the [a-z]+) (?=(?:into|in|onto|on)\b)",
        r"put \1 on \2 ",
    ),
    (r"^\s*clear (?:off )?(the [a-z]+) (?=(?:into|in|onto|on)\b)", r"put everything on \1 "),
    # the object first: "every things except knife put into box"
    (
        r"^\s*((?:every|all|each|everything|the)\b(?:(?!\b(?:is|are|was|were|be|been|that|which)\b)[a-z ])*?) "
        r"(?:put|place|move|set|drop)\s+(into|in|onto|on|inside)\s+",
        r"put \1 \2 ",
    ),
    (r"^\s*(?:then )?do (the [a-z ]+?),? (?:in )?(?:the )?same (?:[a-z]+)\s*$", r"then do the same with \1"),
    (
        r"^\s*(?:out of|of) (?:all )?(?:the )?([a-z]+s),\s*the (\w+est)(?: one)? (?:goes|should go|belongs) (in|"
        r"into|on|onto)\s+",
        r"put the \2 of the \1 \3 ",
    ),
    (
        r",?\s*(?:with )?(?:the )?(?:biggest|largest|widest) (?:one )?(?:at the bottom|on the bottom|first|"
        r"underneath)\s*$",
        "",
    ),
    (r"\bleave (?:it|them)(?: (?:there|alone|be|where (?:it is|they are)))? and ", ""),
    (r"\b(that|which)\s+is\s+got\b", r"\1 has"),
    (r"\b(?:furthest|farthest|most|far) to the (left|right)\b", r"\1most"),
    (r",\s*bar (the|a|an) ", r", except \1 "),
    # building a stack: "put the cups on top of each other", "make a tower out of the blocks"
    (
        r"^\s*(?:put|place|set)\s+(.+?)\s+(?:(?:onto|on|in|into|inside)\s+(?:each other|one another)|"
        r"one (?:inside|in|into|on top of|onto|on) the other)\b",
        r"stack \1",
    ),
    (
        r"^\s*(?:make|build|form)\s+(?:a |one )?(?:single |tall |big |high |neat )?(?:tower|stack|"
        r"pile)\s+(?:out\s+)?(?:of|with|from)\s+",
        "stack ",
    ),
    (r"\bboth of (?:the|these|those)\s+", "all the "),
    (r"\b(?:both|the two)\s+(?=[a-z]+s\b)", "all the "),
    (r"\bonly (two|three|four|five|six|[2-9])\b", r"exactly \1"),
    (r",?\s*(?:and )?(?:no more|not more|no fewer|no less)(?: than that)?\s*$", ""),
    (
        r"^\s*(?:leave|keep) (the [a-z ]+?) (?:where (?:it is|they are)|alone|in place|untouched|as it is),? and (.+)$",
        r"\2 except \1",
    ),
    (r"\bbring (.+?) (?:to me|over here|here|over)\s*$", r"give me \1"),
    (r"\b(put|place|set|lay|drop)\s+(it|them)\s+down\b", r"\1 \2"),
    (r"\b(put|place|set|lay)\s+down\b", r"\1"),
    (r"\bcolour\b", "color"),
    # spatial sides (the robot's point of view): relations to a reference become one token, and
    # "on the left" an adjective, so their prepositions never split a clause into object and destination
    (r"\b(?:to|on|at)\s+(?:the|its|your)\s+(left|right)(?:[\s-]hand)?(?:\s+side)?\s+of\s+the\s+table\b", r"\1most"),
    (r"\b(?:to|on|at)\s+(?:the|its|your)\s+(left|right)(?:[\s-]hand)?(?:\s+side)?\s+of\b", r"\1_of"),
    (r"\b(left|right)\s+of\b(?!\s+the\s+table\b)", r"\1_of"),
    (r"\b(?:in|at)\s+(?:the\s+)?front\s+of\b(?!\s+the\s+table\b)", "in_front_of"),
    (r"\b(?:in|at)\s+(?:the\s+)?back\s+of\b(?!\s+the\s+table\b)|\bbehind\b(?!\s+the\s+table\b)", "behind_of"),
    (
        rf"\b(?:on|at|to|toward|towards)\s+(?:the|your)\s+(?:far\s+)?(left|right)(?:[\s-]hand)?(?:\s+side)?{_SIDE_END}",
        r"\1most",
    ),
    (rf"\b(?:in|at)\s+the\s+(front|back)(?:\s+of\s+the\s+table)?{_SIDE_END}", r"\1most"),
    (rf"\b(?:in|at)\s+the\s+(?:middle|center|centre)(?:\s+of\s+the\s+table)?{_SIDE_END}", "middlemost"),
    (r"\b(left|right)most\s+of\s+the\s+table\b", r"\1most"),
    (r"\ba\s+couple\s+of\b", "two"),
    (r"^\s*(?:please|now|ok|okay|robot|hey)\b[,\s]*", ""),
    (r"\b(?:can|could|would)\s+you\s+(?:please\s+)?", ""),
    (r"\bi\s+(?:want|need|would\s+like)\s+you\s+to\s+", ""),
    (r"\bgo\s+ahead\s+and\s+", ""),
    (r"\bplease\b,?\s*", ""),
    # "after the cube is in the cup, put the cup on the plate": that placement first
    (
        r"^\s*(?:after|once|as soon as) (the [a-z ]+?) (?:is|are) (in|on|inside|onto) (the [a-z ]+?),\s*",
        r"put \1 \2 \3, then ",
    ),
    # after the politeness is gone ("could you empty the plate into the bowl")
    (  # its contents ("first empty the bowl into the basket" in a list too)
        r"^\s*((?:first|then|next|and then|after that|finally|lastly)\s+)?empty (?:out )?(the [a-z]+) "
        r"(?=(?:into|in|onto|on)\b)",
        r"\1put everything from \2 ",
    ),
    (r"^\s*(?:do not|never) (?:touch|move|take|disturb) (the [a-z ]+?)\s*[;,:]\s*(.+)$", r"\2 except \1"),
    (
        r"^\s*(?:check|see|find out|look) (?:whether|if) (.+?),? and,? if (?:it is|so|yes|they are|there is),?\s+",
        r"if \1, ",
    ),
    (
        r"^\s*(?:out of|of|among|from) (?:all )?(the [a-z]+s),\s*(?:which|what)(?: one)? (?:is|"
        r"are) (?:the )?(\w+est)\b",
        r"which is the \2 of \1",
    ),
    (r"\s+", " "),
)


# compiled once: the replacements outnumber the `re` module's cache of compiled patterns (512), which a call per
# pattern would evict and recompile at every instruction
_COMPILED_REPLACEMENTS = tuple((re.compile(pattern), repl) for pattern, repl in REPLACEMENTS)


@functools.lru_cache(maxsize=256)
def normalise(text: str) -> str:
    """One spelling for the many ways of saying a thing, sentence by sentence (so ``^`` and ``$`` in the
    replacements mean the start and end of a sentence). A pure function of ``text``, cached: a parse
    normalises its reading twice (the clause grammar, then the coverage check), ~300 substitutions each."""
    text = text.strip().lower().replace("\u2019", "'")
    out = []
    for piece in re.split(r"((?<!\d)[.!?]+(?!\d))", text):
        if re.fullmatch(r"[.!?]+", piece):
            out.append(piece)
            continue
        for pattern, repl in _COMPILED_REPLACEMENTS:
            piece = pattern.sub(repl, piece)
        out.append(" " + piece.strip())
    return "".join(out).strip()


def sentences(text: str) -> list[str]:
    return [s.strip(" ,;") for s in re.split(r"(?<!\d)[.!?]+(?!\d)", text) if s.strip(" ,;")]

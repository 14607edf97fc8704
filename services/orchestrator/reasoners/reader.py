"""The instruction reader's front end: the words people type, before the clause grammar reads them.

First token by token (:mod:`.spelling`): texting forms and slips of function words ("u", "pls", "da",
"teh"), contractions without an apostrophe, and spelling tolerance against the closed vocabulary, every
correction noted (:attr:`Reading.notes`, shown in the trace);

then phrase by phrase:

1. numbered steps ("1. ...  2) ...") become sentences, so each keeps its own condition;
2. corrections said mid-sentence ("in the bowl, no wait, on the plate", "two blocks, sorry,
   three", "the cup, I mean the mug", "pick up, no, put the cup ...") replace the phrase of the same
   kind before the correction mark: a destination, a count, an object, a verb or a whole clause;
3. statements and wishes become requests ("the banana belongs on the plate", "the knife should be
   in the box", "make the cup go on the plate", "I'd love the mug on the plate", "let's put ...");
   a recovery "put it back in/on Y" names its destination (only "put everything back" is a restore);
4. what a sentence says around its request is set apart: a reason before "so" (kept for what "it"
   names), a softening in any words before the verb ("might I trouble you to ..."), asides after a
   destination ("where the baby can't get at it", "they're my good ones", brackets naming nothing);
5. references are resolved in the text: "there" is the last place named, "the red one" / "the other
   one" the kind they stand for (same role, named as several, then latest), a clearing said as a
   keep-out ("take the knife out of the box first": keep the knife out of it).

Every rule here is a pattern of English, not of a battery's sentence: each was added for a class of
failures seen on blind batteries (``tests/paraphrases/RESULTS.md``), and checked against all earlier
batteries, the probes and the held-out task files, whose goals it must not change.

What it cannot place it leaves alone: the clause grammar (:mod:`.instruction`) decides, and skips
words a noun phrase does not need.
"""

from __future__ import annotations

import dataclasses
import functools
import re

from . import lexicon
from .coverage import ADDS_STEP
from .knowledge import load as load_knowledge
from .spelling import attribute_words, lexicon_plural, typed_words


@dataclasses.dataclass
class Reading:
    """An instruction as the grammar reads it, and what the reader changed on the way."""

    text: str
    notes: list[str] = dataclasses.field(default_factory=list)
    corrections: dict[str, str] = dataclasses.field(default_factory=dict)  # typed word -> word read


# -- phrases ----------------------------------------------------------------------------------------

_NUMBERED = re.compile(r"(?:^|(?<=[\s.!?;:,]))\(?(\d{1,2})\s*(?:[.):/]|-(?!\d))\s*(?=[a-z(])")
_PREP = (
    r"(?:in|into|inside|on|onto|on top of|next to|beside|near|by|behind|in front of|to the left of|to the right of|"
    r"(?:on the )?(?:left|right)(?: side| hand side)? of)"
)
_MARK = (
    r"(?:(?<!\bif )(?<!\bor )no+(?=\s*(?:[,!.:;-]|wait\b|sorry\b|actually\b|i mean\b|make that\b|scratch that\b|"
    r"rather\b))|(?<=\bwait )no\b|(?<=\bsorry )no\b|(?<=\boh )no\b|"
    r"nope|sorry|oops|wait|actually|i mean|i meant|or rather|rather|make that|make it|scratch that|forgive me|"
    r"on second thoughts?|second thoughts?|i misspoke|misspoke|"
    r"just kidding|kidding|jk|never mind|nvm|false(?=\s*[,!.:;-])|"
    r"correction|my bad|my mistake|hang on|hold on|err*|um+|uh+|(?:don't|do not|dont)(?=\s*(?:,|-\s)))"
)
_CORRECTION = re.compile(
    rf"\s*(?:,|;|:|-|\.\.\.|!)?\s*\b(?:{_MARK})\b(?:\s*[,!.:;-]?\s*\b(?:{_MARK})\b)*\s*[,!.:;-]*\s*"
    r"(?:it'?s\s+|it is\s+)?"
)
_DETERMINER = (
    r"(?:the|a|an|my|your|that|this|those|these|all|every|each|both|some|any|exactly|only|just|precisely|\d+|one|"
    r"two|three|four|five)"
)
_NUMBER_WORDS = r"(?:\d+|one|two|three|four|five|six|a couple(?: of)?|a pair of)"
_NP = r"(?:the|a|an|my) (?:[a-z]+ ){0,2}?[a-z]+"  # a noun phrase of up to four words
# the relation words a correction may replace, longest first (so "on the left of" is one, not "on" then "left of")
_CORRECTED_PREP = (
    r"(?:(?:on|to|at) the (?:left|right)(?: hand)?(?: side)? of|(?:left|right) of|in front of|on top of|next to|"
    r"to the (?:front|back) of|at the (?:front|back) of|behind|beside|near|by|under|underneath|beneath|below|"
    r"inside|into|onto|in|on)"
)
# a correction whose mark follows it at the end of the sentence: "the left bowl - the right bowl, my mistake" (read as
# "the left bowl - my mistake, the right bowl")
_MARK_SAID_AFTER = re.compile(
    rf"\s*(?:,|\s-)\s*(?P<new>(?:{_CORRECTED_PREP} )?(?:the|a|an|my) (?:[a-z]+ ){{0,2}}?"
    r"(?!too\b|also\b|please\b)[a-z]+)"
    r"\s*,?\s*(?P<mark>sorry|my mistake|my bad|oops|i mean|i meant)\s*(?=[.!?]|$)"
)
_ALL_OF_THEM = re.compile(
    r"^(?:all|every one|each one|each|both|the lot|the whole lot)(?: of (?:them|it|those|these))?"
    r"(?P<x> (?:except|but|apart from|other than|besides|save)\b.+)?$"
)
_SIDE_ONLY = re.compile(r"^(?:the one )?(?:(?:on|to) )?(?:the )?(?P<side>left|right)(?: one| side| hand side)?$")


def _correction_kind(right: str, verbs: str) -> str | None:
    if re.match(r"^the (?:left|right) of\b", right.strip()):
        return "destination"  # "to the left of the bottle, er, the right of it"
    if re.match(rf"^(?:{_CORRECTED_PREP}|(?:on|to) the (?:left|right))\b", right):
        return "destination"
    if _SIDE_ONLY.match(right.strip()):
        return "side"
    if re.fullmatch(r"[a-z]+", right.strip()) and _attribute_types(right.strip()):
        return "object"  # "the largest bowl, sorry, smallest": the smallest bowl
    if _ALL_OF_THEM.match(right.strip()):
        return "all"
    if re.match(rf"^{_NUMBER_WORDS}\b|^(?:both|all|all the|every) [a-z]+$", right.strip()):
        return "count"
    if re.match(rf"^{verbs}\b", right):
        return "clause"
    if re.match(rf"^(?:{_DETERMINER}|everything|anything|something)\b", right):
        return "object"  # "everything sharp in the box, i mean everything sticky"
    return None


def _apply_corrections(text: str) -> str:
    """ "put the cup in the bowl, no wait, on the plate" -> "put the cup on the plate"."""
    lex = lexicon.load()
    verbs = f"(?:{lex.verb_pattern('hold', 'place', 'stack')}|give|hand|pass|bring)"
    for _ in range(4):  # a few corrections in one instruction
        changed = False
        for m in _CORRECTION.finditer(text):
            if m.start() == 0 or not re.search(
                r"[,;:!-]|\b(?:wait|sorry|oops|actually|i mean|i meant|rather|make "
                r"that|scratch that|my bad)\b",
                m.group(0),
            ):
                continue  # a bare "no" without a pause is not a correction ("no knife")
            before, rest = text[: m.start()], text[m.end() :]
            if ADDS_STEP.match(rest):
                continue  # "put the knife in the box. oh wait, before that, put the scissors in": a step added
            # the corrected phrase: up to the next clause break
            cut = re.search(r"\s*(?:[,;.!?]|\band then\b|\bthen\b|\band\b(?=\s+(?:" + verbs + r")\b))", rest)
            right, after = (rest[: cut.start()], rest[cut.start() :]) if cut else (rest, "")
            right = re.sub(rf"^\s*(?:just|only) (?={_NUMBER_WORDS}\b)", "", right)  # "both blocks, uh, just one"
            if re.fullmatch(r"\s*[a-z]+\s*", right) and _names_an_object(right) and not _attribute_types(right.strip()):
                right = f"the {right.strip()}"  # "in the box oops i meant basket": the basket
            kind = _correction_kind(right, verbs)
            if kind in ("object", None):  # "..., sorry, i mean the doll goes in the bowl": a clause said as a statement
                stated = _request(right)
                if stated != right and re.match(rf"{verbs}\b", stated):
                    right, kind = stated, "clause"
            said = re.match(rf"^(?P<reason>[^,;.!?]+),\s*(?P<clause>{verbs}\b[^.;!?]*)(?P<after>.*)$", rest)
            if said and (kind is None or re.search(r"\b(?:is|are|was|would|will)\b|'s\b", said.group("reason"))):
                # "..., wait, no, that's dangerous, put it in the box": a reason, then the clause it corrects to
                if not re.search(rf"\b{verbs}\b", said.group("reason")) or re.match(
                    r"(?:do not|don't|dont)\b", said.group("reason")
                ):
                    right, after, kind = said.group("clause"), said.group("after"), "clause"
                    there = re.search(
                        r"\b(?P<np>(?:the|a|an|my) [a-z]+) (?:is|are|would be|'s) (?:safer|better)",
                        said.group("reason"),
                    )
                    prep = re.findall(rf"\b({_CORRECTED_PREP}) (?:the|a|an|my) ", before)
                    if there and prep and re.search(r"\bthere\b", right):  # "the box is safer, put it there"
                        right = re.sub(r"\bthere\b", f"{prep[-1]} {there.group('np')}", right, count=1)
            fragment = re.match(
                rf"^(?P<reason>(?:it|they|that|this|i|we) [^,;.!?]+),\s*(?P<np>{_NP})(?: then| instead| please)?\s*"
                r"(?P<after>[.!?;].*|$)",
                rest,
            )
            if kind is None and fragment:  # "in the cup, wait, it won't go in, the bowl then"
                right, after, kind = fragment.group("np"), fragment.group("after"), "object"
            if kind is None or not right.strip():
                continue
            # a correction mends the sentence it is said in (or, said as a sentence of its own, the one before)
            boundary = [b.end() for b in re.finditer(r"[.!?]\s+", before.rstrip())]
            head, last = (before[: boundary[-1]], before[boundary[-1] :]) if boundary else ("", before)
            mended = _relocated(last, right) or (
                _restated_placement(last, right, after, verbs) if kind == "object" else None
            )
            mended = mended or _replace_last(last, right, kind, verbs)
            if mended is None and kind == "count":  # "stack the red blocks, no, make that all the blocks"
                mended = _replace_last(last, right, "object", verbs)
            new_before = None if mended is None else head + mended
            if new_before is None:
                continue
            if kind == "object":  # "put the blue bowl, i mean the purple bowl, next to the bottle"
                after = re.sub(rf"^\s*,\s*(?={_CORRECTED_PREP}\b)", " ", after)
            text = new_before + after
            # "beside the bowl, i meant the basket, beside the basket": the destination said twice
            text = re.sub(rf"(\b{_CORRECTED_PREP} {_NP}),?\s*\1\b", r"\1", text)
            changed = True
            break
        if not changed:
            break
    return text


_LOCATOR_WORDS = (
    r"(?:closest to|nearest to|nearest|next to|close to|farthest from|furthest from|far from|farthest away from|"
    r"furthest away from|beside|near|by|behind|in front of|(?:to the )?(?:left|right) of)"
)


def _relocated(before: str, right: str) -> str | None:
    """ "in the bowl closest to the box, no, the one farthest from it": the same noun, by another relation to
    the same (or another) reference."""
    said = re.fullmatch(
        rf"the one (?P<rel>{_LOCATOR_WORDS}) (?P<ref>it|that one|that|(?:the|a|an) [a-z ]+)", right.strip()
    )
    if not said:
        return None
    located = re.search(rf"(?P<np>the (?:[a-z]+ )?[a-z]+) {_LOCATOR_WORDS} (?P<ref>(?:the|a|an) [a-z ]+?)\s*$", before)
    if not located or not _names_an_object(located.group("np").split()[-1]):
        return None
    ref = located.group("ref") if said.group("ref") in ("it", "that", "that one") else said.group("ref")
    return f"{before[: located.start()]}{located.group('np')} {said.group('rel')} {ref}"


def _restated_placement(before: str, right: str, after: str, verbs: str) -> str | None:
    """ "put the glue on the plate, no, the tape on the plate": a correction that says the object and where it
    goes again replaces both (not the destination alone, which made "the glue on the tape on the plate")."""
    said = re.fullmatch(rf"(?P<np>{_NP}) (?P<prep>{_CORRECTED_PREP}) (?P<dest>{_NP})", right.strip())
    if not said or not _names_an_object(said.group("dest").split()[-1]):
        return None
    if re.search(rf"\b{_CORRECTED_PREP}\b", re.split(r"[.!?;]", after)[0]):
        return None  # "the purple bowl next to the bottle, in the box": a located object, its destination after
    spots = list(re.finditer(rf"\s+\b(?P<prep>{_CORRECTED_PREP})\b", before))
    if not spots or _prep_family(spots[-1].group("prep")) != _prep_family(said.group("prep")):
        return None  # "put the tape in the cup, wait, the bowl next to the cup": where it goes, with a locator
    moved = _replace_last(before[: spots[-1].start()], said.group("np"), "object", verbs)
    return None if moved is None else f"{moved} {said.group('prep')} {said.group('dest')}"


def _prep_family(prep: str) -> str:
    return {"into": "in", "inside": "in", "onto": "on", "on top of": "on"}.get(prep, prep)


def _replace_last(before: str, right: str, kind: str, verbs: str) -> str | None:
    if kind == "side":  # "to the left of the box - i mean the right", "in the bowl on the left, no, the right one"
        sides = list(re.finditer(r"\b(?:left|right)(?=most\b|\b)", before))
        if not sides:
            return None
        last = sides[-1]
        return before[: last.start()] + _SIDE_ONLY.match(right.strip()).group("side") + before[last.end() :]
    if kind == "all":  # "one banana, no, make that all of them": every one of that kind
        counted = list(re.finditer(rf"\b(?:{_NUMBER_WORDS}|the|a|an) (?P<noun>[a-z]+)\b", before))
        counted = [m for m in counted if _names_an_object(m.group("noun"))]
        if not counted:
            return None
        last = counted[0]
        every = re.match(r"\b(?:all|every|each)\b", before[max(0, last.start() - 4) : last.start() + 4])
        phrase = last.group(0) if every else f"all the {lexicon_plural(lexicon.singular(last.group('noun')))}"
        if before[max(0, last.start() - 4) : last.start()].endswith("all "):
            phrase = last.group(0)  # "all the toys ..., no wait, all of them except the blocks"
        exception = _ALL_OF_THEM.match(right.strip()).group("x") or ""
        return before[: last.start()] + phrase + exception + before[last.end() :]
    if kind == "destination":
        spots = list(re.finditer(rf"\b{_CORRECTED_PREP}\b", before))
        if not spots:
            return None
        replaced = before[spots[-1].start() :]
        of = re.match(r"^(?:on|to) the (?:left|right)(?: hand)?(?: side)? of (?P<ref>.+)$", replaced)
        if of and re.fullmatch(r"(?:on|to) the (?:left|right)(?: side)?", right.strip()):
            right = f"{right.strip()} of {of.group('ref')}"  # "to the left of the mouse - sorry, on the right"
        ref = re.search(r"\b(?P<np>(?:the|a|an|my|your) [a-z ]+)$", replaced)
        if ref and re.search(r"\b(?:it|that one)$", right.strip()):
            right = re.sub(r"\b(?:it|that one)$", ref.group("np"), right.strip())  # "beside the cup, no, inside it"
        if re.match(r"^the (?:left|right) of\b", right.strip()):
            right = f"to {right.strip()}"
        return before[: spots[-1].start()] + right
    if kind == "count":
        spots = list(re.finditer(rf"\b(?:{_NUMBER_WORDS}|both)\b(?P<noun> [a-z]+)?", before))
        every = re.search(r"\ball (?:the )?(?P<noun>[a-z]+)", before)
        of_them = re.match(rf"^(?:just |only )?(?P<n>{_NUMBER_WORDS}) of them$", right.strip())
        if of_them and every:  # "all the blocks in the bowl, no, just one of them": one block
            n = of_them.group("n")
            noun = lexicon.singular(every.group("noun")) if n in ("one", "1") else every.group("noun")
            return before[: every.start()] + f"{n} {noun}" + before[every.end() :]
        if not spots:
            return None
        last = spots[-1]
        if re.match(rf"(?:{_NUMBER_WORDS}|both|all|all the|every) [a-z]+\b", right.strip()) and last.group("noun"):
            return before[: last.start()] + right + before[last.end() :]  # "three blocks, no, one block"
        return (
            before[: last.start()] + right + before[last.start() + len(last.group(0)) - len(last.group("noun") or "") :]
        )
    if kind == "clause":
        spots = list(re.finditer(rf"(?:^|[,;.]\s*|\b(?:and|then)\s+)(?={verbs}\b)", before))
        if not spots:
            return None
        replaced = before[spots[-1].end() :]
        said = re.match(rf"^{verbs}\s+(?P<obj>.+?)(?:\s+{_PREP}\s+(?P<dest>.+?))?\s*$", replaced)
        there = re.search(rf"\b{_PREP}\s+(?:it|them)\b", right)
        if said and there and said.group("dest") and not re.match(rf"^{verbs}\s+(?:it|them)\b", right):
            # "put one banana in the bowl, no, put all the bananas in it": 'it' is where the first one went
            right = right[: there.end() - len(there.group(0).split()[-1])] + said.group("dest") + right[there.end() :]
        elif said and re.search(r"\b(?:it|them)\b", right) and not re.match(r"^(?:it|them)\b", said.group("obj")):
            right = re.sub(r"\b(?:it|them)\b", said.group("obj"), right, count=1)  # "..., actually put it on Y"
        return before[: spots[-1].end()] + right
    # an object: the noun phrase before the mark it corrects (from its determiner to a preposition or the end)
    spans: list[tuple[int, int]] = []
    located = re.search(r"\b(?:next to|beside|near|by|behind|in front of|left of|right of)\b", right)
    starts = (
        rf"\b(?:the|a|an|my|your|that|this|those|these|all|every|both|everything|anything|something|{_NUMBER_WORDS})\b"
    )
    for m in re.finditer(starts, before):
        if re.fullmatch(_NUMBER_WORDS, m.group(0)) and not re.search(
            rf"(?:^|[,;:]|\b(?:{verbs}|and|then))\s*$", before[: m.start()]
        ):
            continue  # a count word starts a phrase only after its verb ("put one block"), not "the red one"
        stop = r",|$" if located else rf"\s+(?:{_PREP}|to|from|onto|into)\s|,|$"  # "the bowl next to the bottle"
        end = re.search(stop, before[m.start() + 1 :])
        span = (m.start(), m.start() + 1 + end.start())
        quantifier = rf"(?:all|every|both|each|{_NUMBER_WORDS})(?: of)?\s+"
        if spans and re.fullmatch(quantifier, before[spans[-1][0] : m.start()]):
            continue  # "all the toys": one phrase, its quantifier with it ("..., no, just the doll": the doll)
        spans.append(span)
    if not spans:
        return None
    right = re.sub(r"^the ([a-z]+) (?:on|at|to) the (left|right)$", r"the \2 \1", right.strip())
    if re.fullmatch(r"[a-z]+", right) and _attribute_types(right):
        right = f"the {right}"
    start, stop = _corrected_span(before, spans, right)
    words = before[start:stop].split()
    if re.search(r"\bones?$", right) and len(words) > 1:  # "the small one": the small basket
        right = re.sub(r"\bones?$", words[-1], right)
    elif _attribute_types(right.split()[-1]) and len(words) > 1:  # "I mean the smallest": the smallest basket
        right = f"{right} {words[-1]}"
    return before[:start] + right + before[stop:]


_ATTRIBUTE_TYPES = ("colours", "sizes", "sides", "superlatives")


def _attribute_types(phrase: str) -> set[str]:
    lex = lexicon.load()
    words = re.findall(r"[a-z]+", phrase)
    return {
        kind for kind in _ATTRIBUTE_TYPES for w in words if w in getattr(lex, kind) or w.rstrip("most") in lex.sides
    }


def _is_container(word: str) -> bool | None:
    k = load_knowledge()
    name = k.noun([word])
    return None if name is None else bool(k.kinds[name].receptacle or k.kinds[name].cover)


def _can_be(words: list[str], noun: str) -> bool:
    """One of ``words`` is a category or property ("soft", "sharp") some kind ``noun`` names has ("toys": yes)."""
    k = load_knowledge()
    named = k.noun([lexicon.singular(noun)])
    kinds = {named} if named else set(k.category_members(noun) or ())

    def members(word: str) -> set[str]:
        return set(k.category_members(word) or ()).union(*(k.members(p) for p in k.predicates_for(word)))

    return any(kinds & members(w) for w in words if w not in ("the", "a", "an", "just", "only"))


def _corrected_span(before: str, spans: list[tuple[int, int]], right: str) -> tuple[int, int]:
    """Which noun phrase a correction replaces: the last of the same sort (a container for a container: "put
    the doll in the basket, no wait, the bunny" corrects the doll), or, for "the X one", the last with an
    attribute like X ("the leftmost cup ..., sorry, the rightmost one")."""

    def head(phrase: str) -> str:  # "the bowl next to the mug": bowl
        said = re.split(r"\s+(?:next to|beside|near|by|behind|in front of|left of|right of)\s+", phrase)[0]
        return said.split()[-1]

    noun = head(right)
    quantifier = right.split()[0] if right.split() else ""
    if quantifier in ("everything", "anything", "something"):  # "everything sharp ..., i mean everything sticky"
        alike = [sp for sp in spans if before[sp[0] : sp[1]].split()[0] == quantifier]
        if alike:
            return alike[-1]
    same_head = [sp for sp in spans if lexicon.singular(head(before[sp[0] : sp[1]])) == lexicon.singular(noun)]
    if same_head and _names_an_object(noun):  # "the blue bowl, i mean the purple bowl"
        return same_head[-1]
    said = set(right.split()[:-1])
    alike = [sp for sp in spans if said & attribute_words() & set(before[sp[0] : sp[1]].split())]
    if alike and _names_an_object(noun):  # "the yellow cup ..., sorry, i meant the yellow bottle"
        return alike[-1]
    if noun in ("one", "ones") or _attribute_types(noun):
        wanted = _attribute_types(right)
        alike = [sp for sp in spans if wanted & _attribute_types(before[sp[0] : sp[1]])]
        # "all the toys into the basket, scratch that, just the soft ones": of the phrases, the toys can be soft
        fits = [sp for sp in spans if _can_be(right.split()[:-1], head(before[sp[0] : sp[1]]))]
        return (alike or (fits if not wanted else []) or spans)[-1]
    sort = _is_container(noun)
    if sort is None:
        return spans[-1]
    same = [sp for sp in spans if _is_container(before[sp[0] : sp[1]].split()[-1]) == sort]
    if not sort:  # a thing that holds nothing corrects the object moved, not where it goes
        moved = [sp for sp in spans if not re.search(rf"\b{_CORRECTED_PREP}\s*$", before[: sp[0]])]
        return (same or moved or spans)[-1]
    return (same or spans)[-1]


_POLITE = r"(?:(?:please|can you|could you|would you|will you|can u|could u|pls)\s+)*"
_WISH = re.compile(
    r"^(?:(?:i|we)\s+(?:would|'d)?\s*(?:really\s+)?(?:like|love|prefer|want|need)|i'd (?:like|love|prefer)|"
    r"(?:can|could|may)\s+(?:we|i)\s+(?:have|get)|let'?s\s+have|let us have|how about|what about)\s+"
    rf"(?P<obj>(?:it|them)|{_DETERMINER}\b.+?)\s+(?P<prep>{_PREP})\s+(?P<dest>.+)$"
)
_SHOULD_BE = re.compile(
    rf"^(?P<obj>(?:{_DETERMINER}\b|everything\b|something\b|anything\b|[a-z]+s\b|[a-z]+ things\b|my\b|it\b|they\b)"
    r".*?)\s+"
    r"(?:(?:all\s+|both\s+|each\s+)?"
    r"(?:should|must|ought to|"
    r"needs? to|has to|have to|wants? to|is supposed to|are supposed to|is meant to|are meant to|is to|are to|"
    r"will have to|will need to|is going to|are going to|has got to|have got to|deserves? to|"
    r"can|could|might|may|would)\s+(?:all\s+|both\s+)?"
    r"(?:be|go|sit|stay|end up|live|belong|rest|be put|be placed|be moved|be kept|stand|lie|sleep|hide|wait|be set|"
    r"take a nap|have a nap|nap|be displayed|be shown|be stored|be left)"
    r"(?:\s+back)?|"
    r"belongs?(?:\s+back)?|goes(?:\s+back)?|go|sits|stands|lives|"
    r"lives?|go back|should be sitting|should be kept|should be put|needs to be put|has to be put)\s+(?P<prep>"
    + _PREP
    + r")\s+(?P<dest>.+)$"
)
_OBJ = r"(?P<obj>[a-z][a-z' ]*?)"
_PRESENT = {"copied": "copy", "moved": "move", "placed": "place", "stacked": "stack", "handed": "hand", "gave": "give",
            "passed": "pass", "brought": "bring", "grabbed": "grab", "took": "take", "dropped": "drop",
            "restored": "restore", "repeated": "repeat", "mirrored": "mirror", "imitated": "imitate",
            "picked": "pick"}  # fmt: skip
_GOOD = (
    r"nice|nicer|great|good|lovely|better|best|ideal|perfect|cool|helpful|handy|super|fantastic|wonderful|awesome|"
    r"brilliant|neat|grand|amazing"
)
_STATEMENT_FORMS = tuple(
    re.compile(p)
    for p in (
        rf"^(?:what i (?:want|need|would like|'d like)|what i'd like|my wish|my preference|my request|"
        r"all i (?:want|ask)|the plan|the idea),? is "
        rf"(?:for |to have |to get |that )?{_OBJ} (?:to be |to go |to end up |to sit |to stand |to lie |to rest |"
        rf"to stay |"
        r"end up |ends up |be |is |are )?"
        rf"(?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^i wish {_OBJ} (?:were|was|would be|could be|would go) (?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^it(?: would|'d| will) be (?:{_GOOD}) (?:if {_OBJ} "
        r"(?:were|was|went|could be|would be|is|are|ended up|sat)|to have (?P<obj2>[a-z][a-z' ]*?)) "
        rf"(?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^{_OBJ}(?:'s)? (?:place|spot|home|proper place|right place|rightful place) is (?P<prep>{_PREP}) "
        rf"(?P<dest>.+)$",
        rf"^(?:i'd|i would|we'd|we would) (?:love|like|prefer) (?:for )?{_OBJ} to (?:be|go|sit|end up) "
        rf"(?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^(?:i|we) (?:want|need) {_OBJ} to (?:be|go|sit|end up) (?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^(?:i'd|i would|we'd|we would|i|we) (?:love|like|prefer|want|need) {_OBJ} (?:put|placed|moved|kept|set|left|"
        rf"stored|shut away|put away|tucked away|locked away) (?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^(?:i'd|i would|we'd|we would) (?:feel|be|sleep) (?:better|happier|safer|calmer|more comfortable|relieved) "
        rf"if {_OBJ} (?:were|was|went|are|is|ended up|could be|would be) (?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^(?:i'm hoping|i am hoping|i hope|hopefully)(?: that)? {_OBJ} (?:ends up|will end up|can end up|goes|"
        r"will go|can go|gets put|will get put|will be|can be|is) "
        rf"(?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^(?:i'd|i would|we'd|we would) appreciate {_OBJ} (?:being|getting) (?:put|placed|moved|set) "
        rf"(?P<prep>{_PREP}) (?P<dest>.+)$",
        rf"^{_OBJ} would (?:look|be|fit|sit) (?:nice|nicer|better|good|great|best|happier)(?: off)? (?P<prep>{_PREP}) "
        rf"(?P<dest>.+)$",
        rf"^{_OBJ} (?P<prep>{_PREP}) (?P<dest>.+?),? (?:is|would be|that is|that's) (?:what|all) "
        r"(?:i am|i'm|we are|we're|i|we) (?:after|looking for|hoping for|want|need|would like|'d like|ask)$",
        rf"^{_OBJ} (?P<prep>{_PREP}) (?P<dest>.+?),? (?:would|will) (?:be|look) (?:{_GOOD})$",  # "bunny in the bowl
        # would be nice"
    )
)
# where something should be, said of the destination: "the bowl on the left is where the banana should end up",
# "the biggest box is for the bunny"
_DESTINATION_FIRST = (
    re.compile(
        rf"^(?P<dest>(?:{_DETERMINER}) [a-z' ]+?) is (?:where|the place where|the spot where) {_OBJ} "
        r"(?:should|must|needs to|has to|ought to|is to|is going to|will|can)?\s*"
        r"(?:go|goes|end up|ends up|belongs?|be|live|lives|sit|sits|stay|stays)$"
    ),
    re.compile(rf"^(?P<dest>(?:{_DETERMINER}) [a-z' ]+?) is (?:for|meant for|reserved for) {_OBJ}$"),
    re.compile(
        rf"^(?P<dest>(?:{_DETERMINER}) [a-z' ]+?) (?:should|must|can|could|will|is to|needs to|has to) "
        rf"(?:hold|contain|take|get|have) {_OBJ}$"
    ),
)
_STACK_WISH = tuple(
    re.compile(p)
    for p in (
        rf"^i wish {_OBJ} (?:were|was) (?:all )?(?:in|into) (?:one|a|a single|one single|the same|one big|a big) "
        r"(?:stack|pile|tower)$",
        rf"^(?:(?:i|we) (?:want|need|would like|'d like)|what i want is|i'd like|i'd love|i would love|make) {_OBJ} "
        r"(?:all )?(?:in|into) (?:one|a|a single|one single|the same|one big|a big|one tall|a tall)(?: [a-z]+)? "
        r"(?:stack|pile|tower)$",
        rf"^{_OBJ} (?:should|must|need to|needs to|has to|have to|ought to) (?:all |both )?(?:be |go |end up )?"
        r"(?:in|into) (?:one|a|a single|one single|the same|one big|a big)(?: [a-z]+)? (?:stack|pile|tower)$",
        rf"^{_OBJ} (?:should|must|need to|needs to|has to|have to|ought to) (?:all |both )?be stacked(?: up)?"
        r"(?:,? (?:in|into) (?:one|a|a single)(?: [a-z]+)? (?:stack|pile|tower))?"
        r"(?:,? (?:with )?(?:the )?(?:largest|biggest|smallest)(?: one)? (?:at|on) the (?:bottom|top))?$",
        rf"^(?:i'd|i would|we'd|we would|i|we) (?:love|like|want|need|prefer) (?!to\b){_OBJ} (?:all )?stacked(?: up)?"
        r"(?: neatly)?$",
        rf"^(?:i'd|i would|we'd|we would) (?:love|like) (?:a|one) (?:tower|stack|pile) (?:made )?(?:of|from|"
        rf"out of) {_OBJ}$",
    )
)
_MAKE = re.compile(
    rf"^{_POLITE}(?:make|get|have|let)\s+(?P<obj>{_DETERMINER}\b.+?)\s+(?:go|be|sit|end up|land|move)(?:\s+back)?\s+"
    rf"(?P<prep>{_PREP})\s+(?P<dest>.+)$"
)
_LETS = re.compile(
    r"^(?:let'?s|let us|we should|we need to|we have to|you should|you need to|you have to|"
    r"you must)\s+"
)
_BACK = re.compile(
    rf"\b(?P<verb>put|place|set|move|return|bring|get|stick|pop|drop)\s+(?P<obj>.+?)"
    r"(?<!\bthe)(?<!\bvery)"
    rf"\s+back\s+"
    rf"(?P<prep>{_PREP})\s+(?!where\b)"
)


def _but_if(first: str, condition: str, other: str) -> str:
    """ "A, but if C, B" as "if C, B; otherwise, A"; "use the bowl" as B is A with the bowl where it goes. The
    text as it was when B is neither a request of its own nor "use/try the X"."""
    use = re.fullmatch(r"(?:use|try|pick|choose|go with) (?P<np>(?:the|a|an|my) [a-z ]+?)", other.strip())
    if use:
        place = list(re.finditer(rf"\b{_CORRECTED_PREP} (?=(?:the|a|an|my)\b)", first))
        if not place:
            return f"{first}, but if {condition}, {other}"
        other = f"{first[: place[-1].end()]}{use.group('np')}"
    elif not re.match(r"(?:put|place|move|set|drop|stick|hand|give|stack|leave)\b", other.strip()):
        return f"{first}, but if {condition}, {other}"
    obj = re.match(rf"^\S+ (?P<obj>.+?) {_CORRECTED_PREP} (?:the|a|an|my)\b", first)
    dest = re.findall(rf"\b{_CORRECTED_PREP} ((?:the|a|an|my) [a-z ]+)$", first)
    if re.match(r"(?:it|they)\b", condition):  # "but if it is already full": where A puts it
        if not dest:
            return f"{first}, but if {condition}, {other}"
        condition = re.sub(r"^(?:it|they)\b", dest[-1], condition)
    if re.search(r"\b(?:it|them)\b", other):  # "..., put it in the basket": A's object, said before B now
        if obj is None:
            return f"{first}, but if {condition}, {other}"
        other = re.sub(r"\b(?:it|them)\b", obj.group("obj"), other, count=1)
    return f"if {condition}, {other}; otherwise, {first}"


def _split_nouns_joined(text: str) -> str:
    """ "the egg plant": two words that are one object noun written apart (dictation, autocorrect) are joined;
    neither word may be an object word on its own."""
    words = _object_words()
    # a word followed by a space and the next word: joined (the space dropped) when together they are a noun
    return re.sub(
        r"\b([a-z]{2,}) (?=([a-z]{2,})\b)",
        lambda m: (
            m.group(1)
            if m.group(1) + m.group(2) in words and m.group(1) not in words and m.group(2) not in words
            else m.group(0)
        ),
        text,
    )


@functools.lru_cache(maxsize=1)
def _object_words() -> frozenset[str]:
    k = load_knowledge()
    words: set[str] = set()
    for kind in k.kinds.values():
        for phrase in (kind.name, *kind.synonyms, *kind.categories):
            words.update(re.findall(r"[a-z]+", phrase))
    return frozenset(words) - {
        "of",
        "the",
        "a",
        "an",
        "for",
        "with",
        "and",
        "to",
        "in",
        "on",
        "up",
    }  # "bottle of bleach"


_RUN_ON_VERB = re.compile(
    r"(?<=[a-z]) (?=(?:(?:just|now|so|can u|can you|could u|could you) )?(?:put|place|move|give|hand|grab|take|pass|"
    r"stack|drop|get) (?:it|them|the|a|an|my|me|all|every|everything)\b)"
)
# a clause a request continues rather than follows ("if theres a banana put it in the bowl")
_LEADS_INTO = re.compile(
    r"\b(?:if|unless|when|whenever|once|whatever|ever|whichever|as long as|so long as|after|before)\b"
)
_RUN_ON_NOUN = re.compile(
    r"\b(?:in|into|on|onto|inside|behind|beside|next to) (?:the |a |da |teh )?(?P<dest>[a-z]+) (?=(?P<next>[a-z]+) "
    r"(?:in|into|on|onto|inside|behind|beside|next to)\b)"
)
# the words a request may follow in a run-on without it being part of the clause before ("... anymore put it ...")
_ENDS_A_CLAUSE = frozenset("anymore again now already today here there thx thanks lol ok okay quick quickly".split())


def _run_on_split(text: str) -> str:
    """Texting without any sentence mark, several sentences run on: "dont need the eggplant anymore put it in the
    bin", "bunny in basket elephant in box". A sentence break goes before a request verb that follows an object
    noun or a word that ends a clause, and between a destination noun and an object noun that opens a placement
    of its own. Text with a sentence mark anywhere is left as it is."""
    if re.search(r"[.!?;\n]", text.strip().rstrip(".!?")):
        return text

    def verb(m: re.Match) -> str:
        before = re.findall(r"[a-z']+", text[: m.start()])
        if len(before) < 3 or not (before[-1] in _ENDS_A_CLAUSE or _names_an_object(before[-1])):
            return m.group(0)
        if _LEADS_INTO.search(text[: m.start()].rsplit(". ", 1)[-1]):
            return m.group(0)
        return ". "

    text = _RUN_ON_VERB.sub(verb, text)
    return _RUN_ON_NOUN.sub(
        lambda m: (
            f"{m.group(0).rstrip()}. "
            if _names_an_object(m.group("dest")) and _names_an_object(m.group("next"))
            else m.group(0)
        ),
        text,
    )


def _names_an_object(phrase: str) -> bool:
    return any(lexicon.singular(w) in _object_words() for w in re.findall(r"[a-z]+", phrase))


_NEED = re.compile(
    r"^(?:(?:i|we)\s+(?:really\s+)?(?:need|want)|need|(?:i|we)\s+(?:would like|'d like|would love)|can i have|"
    r"could i have|can i get|"
    r"may i have|may i get|might i have|"
    rf"could i get|i'll take|i will take)\s+(?P<obj>(?:{_DETERMINER}|something|anything)\b.*)$"
)


def _universal(obj: str) -> str:
    """A bare plural said of where things go is every one of them ("bananas go in the bowl": all the
    bananas); "anything X" likewise ("anything sharp goes in the box")."""
    obj = obj.strip()
    if obj in ("it", "they", "them", "this", "that"):
        return "them" if obj == "they" else obj
    if re.match(r"^(?:anything|any)\b", obj):
        return re.sub(r"^(?:anything|any)\b", "everything" if obj.startswith("anything") else "all the", obj, count=1)
    if re.match(rf"^{_DETERMINER}\b|^(?:everything|something)\b", obj):
        return obj
    last = obj.split()[-1]
    return f"all the {obj}" if last != lexicon.singular(last) else f"the {obj}"


def _requests(sentence: str) -> str:
    """A statement or wish of where something should be, as the request it is (only when its destination
    names an object: "every container must be in the stack" restates a goal, it asks for no placement); a
    placement into the speaker's hand is handing it over. A condition before it stays before it."""
    cond = re.match(r"^(?P<cond>(?:if|when|once|unless) [^,]+,\s*)(?P<rest>.+)$", sentence) or re.match(
        r"^(?P<cond>(?:if|when|once|unless) .+?)\s+(?P<rest>(?:i|we)(?:'d| would)? (?:like|love|want|need)\b.+)$",
        sentence,
    )
    if cond and not re.match(lexicon.load().verb_pattern("hold", "place", "stack") + r"\b", cond.group("rest")):
        head = cond.group("cond") if cond.group("cond").rstrip().endswith(",") else cond.group("cond") + ", "
        return head + _requests(cond.group("rest"))
    otherwise = re.match(r"^(?P<a>.+?)(?P<b>,?\s*(?:and\s+)?(?:if not|otherwise|or else)\b.*)$", sentence)
    if otherwise and _request(otherwise.group("a")) != otherwise.group("a"):
        # "the eggplant goes in it, and if not, beside it": the statement before the otherwise is the request
        return _requests(otherwise.group("a")) + otherwise.group("b")
    request = _request(sentence)
    hands = re.match(r"^put (?P<obj>.+?) (?:in|into|inside|on) (?:my|your|the|his|her) hands?$", request)
    return f"give me {hands.group('obj')}" if hands else request


_HELD = re.compile(
    rf"^.*\b(?:if (?P<dest>{_NP}) (?:held|had|contained|got|could hold|would hold|were holding|was holding)|"
    rf"(?:i|we) (?:want|would like|'d like|need) (?P<dest2>{_NP}) to (?:hold|have|contain)) (?P<obj>{_NP})$"
)
_WHAT_I_NEED = re.compile(
    rf"^(?P<obj>{_NP}) is (?:what|the thing|the one) (?:i|we) (?:need|want|meant|mean|asked for)$"
)
_HANDED = re.compile(
    rf"^(?P<obj>{_NP}) (?:is|are|needs to be|need to be|should be|must be|has to be|have to be|is to be|are to be) "
    r"(?:handed|given|passed|brought)(?: over)? to me$"
)


_NEGATED = re.compile(
    r"\b(?:doesn't|does not|don't|do not|shouldn't|should not|mustn't|must not|never|isn't|is not|aren't|are not|"
    r"can't|cannot|can not|won't|will not|wouldn't|would not)\b"
)


def _request(sentence: str) -> str:
    s = sentence
    said = re.match(
        r"^(?P<who>he|she|it|they) (?:goes|go|belongs?|should go|needs to go|has to go|must go|lives|sits) "
        r"(?P<rest>(?:in|into|on|onto|inside|beside|next to|behind|in front of)\b.+)$",
        s,
    )
    if said:  # "no no no, he goes in the basket"
        return f"put {'them' if said.group('who') == 'they' else 'it'} {said.group('rest')}"
    header = re.match(r"^[^:]{3,90}:\s+(?P<rest>.+)$", s)
    if header:  # "my accountant brain needs order: the blocks must be stacked"
        asked = _request(header.group("rest"))
        if asked != header.group("rest") and re.match(lexicon.load().verb_pattern("hold", "place", "stack"), asked):
            return asked
    stacked = re.match(r"^(?:the |all the |all )?(?P<x>[a-z ]+?) (?:stacked|piled)(?: up)?$", s) or re.match(
        r"^(?:the |all the |all )?(?P<x>[a-z]+) (?:in|into) (?:one|a|a single)(?: [a-z]+)? (?:stack|pile|tower)$", s
    )
    if stacked and _names_an_object(stacked.group("x")) and not re.search(r"\s", stacked.group("x").strip()):
        return f"stack the {stacked.group('x')}"  # "1. blocks stacked"
    negated = [
        m
        for m in _NEGATED.finditer(s)
        if not re.search(r"\b(?:that|which|who)\s*$", s[: m.start()]) and re.search(rf"\b{_PREP}\b", s[m.end() :])
    ]
    if negated and not re.match(lexicon.load().verb_pattern("hold", "place", "stack"), s):
        return s  # "the bleach doesn't belong near the food": where something is not to be asks for nothing
    m = _HELD.match(s)  # "it would be nice if the smallest bowl held the banana", "i want the bowl to hold the x"
    dest = m and (m.group("dest") or m.group("dest2"))
    if m and _cued(s.split(), []) and _names_an_object(dest) and _names_an_object(m.group("obj")):
        prep = "in" if _is_container(lexicon.singular(dest.split()[-1])) else "on"
        return f"put {m.group('obj')} {prep} {dest}"
    m = _WHAT_I_NEED.match(s)  # "the knife is what i need"
    if m and _names_an_object(m.group("obj")):
        return f"give me {m.group('obj')}"
    m = _HANDED.match(s)  # "the knife is to be handed to me"
    if m and _names_an_object(m.group("obj")):
        return f"give me {m.group('obj')}"
    for pattern in _STACK_WISH:
        m = pattern.match(s)
        if m and _names_an_object(m.group("obj")):
            return f"stack {_universal(m.group('obj'))}"
    for pattern in (_WISH, _SHOULD_BE, _MAKE, *_STATEMENT_FORMS):
        m = pattern.match(s)
        if m and (_names_an_object(m.group("dest")) or re.search(r"\bthe [a-z]+ ones?$", m.group("dest"))):
            obj = m.groupdict().get("obj") or m.groupdict().get("obj2")
            if (
                obj
                and _names_an_object(obj)
                or re.match(r"(?:everything|something|anything|it|they|them)\b", obj or "")
            ):
                return f"put {_universal(obj)} {m.group('prep')} {m.group('dest')}"
    for pattern in _DESTINATION_FIRST:
        m = pattern.match(s)
        if m and _names_an_object(m.group("dest")) and _names_an_object(m.group("obj")):
            dest = m.group("dest")
            heads = [c for w in dest.split() if (c := _is_container(lexicon.singular(w))) is not None]
            prep = "in" if heads and heads[0] else "on"
            return f"put {_universal(m.group('obj'))} {prep} {dest}"
    m = _NEED.match(s)
    if m and re.search(r"\s(?:stacked|piled)(?: up)?$", m.group("obj")):
        m = None  # "i want the cups stacked": a wish of a stack, not of the cups in hand
    if m and not re.search(rf"\s{_PREP}\s", m.group("obj")):
        obj = m.group("obj")  # "i need the scissors", "i need something to make a salad": hand it over
        if not re.search(r"\b(?:to|so|and|but)\b", obj) or re.match(
            r"(?:something|anything|a thing|an item|a tool|an object)\b", obj
        ):
            return f"give me {obj}"
    wished = _general_wish(s)
    if wished:
        return wished
    lead = re.match(r"^(?P<said>[^,]{3,60}),\s*(?P<rest>.+)$", s)
    if (
        lead
        and not _names_an_object(lead.group("said"))
        and not re.search(r"\b(?:if|unless|when|not)\b", lead.group("said"))
    ):
        asked = _request(lead.group("rest"))  # "okay, warm-up's done, i want the blocks in one tidy stack"
        if asked != lead.group("rest") and re.match(lexicon.load().verb_pattern("hold", "place", "stack"), asked):
            return asked
    return s


# A wish or statement of where something should be, said in any frame: a cue word (a wish, a modal,
# a judgement) anywhere before the destination, one object phrase, then a destination.
_WISH_CUES = frozenset(
    "would 'd like love prefer rather want wish ideally nice great lovely better best safer happier ideal "
    "should must belongs belong goes go end stay sit live rest after needs need happy glad grateful appreciate "
    "obliged thankful wants wanted needs".split()
)
_PHRASE_STOPS = frozenset(
    "were was would 'd should must could might can will is are be to go goes end ends ending stay stays sit sits "
    "live lives belong belongs rest look looks went being stood lay wants want needs standing sitting lying".split()
)
_PHRASE_STARTS = frozenset(
    "the a an my your her his their our all every each both some any exactly only just two three four five".split()
)
_HANDS = re.compile(r"^(?:my|your|the) hands?$")


_LOCATIVE = frozenset("live lives belong belongs go goes sit sits stay stays rest rests end ends".split())


def _general_wish(s: str) -> str | None:
    """'it would be great if the blocks were all in the basket', 'ideally the cup would be to the left of the
    bowl', 'the knife would be safer behind the box', 'i'd love to have the bunny in my hand': the request
    ('put the blocks in the basket', 'give me the bunny'). None when the sentence starts with a verb of its own,
    names no cue, or its object or destination names no object."""
    if re.search(r"(?<![a-z'])" + lexicon.load().verb_pattern("hold", "place", "stack", "unsupported") + r"\b", s):
        return None  # a request with a verb of its own is the grammar's to read
    if _gerunds().search(s):
        return None  # "would you mind grabbing the doll that's in the box": the verb said as a gerund
    stacked = re.match(r"^(?P<head>.+?)\s+(?:all\s+)?stacked(?:\s+up)?(?:\s+neatly)?$", s)
    if stacked:
        obj = _object_phrase(stacked.group("head").split())
        return f"stack {_universal(obj[1])}" if obj and _cued(obj[0], obj[2]) else None
    for m in reversed(list(re.finditer(rf"\s(?P<prep>{_PREP})\s+(?=(?P<dest>.+)$)", s))):
        dest = m.group("dest").strip()
        cut = re.split(r"\s+(?:would|will|is|are|could|should|might)\b", dest)[0]
        if not (re.search(r"\b(?:that|which)$", cut) or re.match(r"(?:whichever|whatever)\b", dest)):
            dest = cut  # "... in the bowl would be nice", not "in whichever bowl is empty" (a relative clause)
        if not (_names_an_object(dest) or _HANDS.match(dest) or re.match(r"(?:it|them|there)\b", dest)):
            continue
        obj = _object_phrase(s[: m.start()].split())
        if obj is None or not _cued(obj[0], obj[2]):
            continue
        if _LOCATIVE & {w.strip(",;:") for w in obj[0]}:
            continue  # "they live in | the cup | next to the mouse": the cup is where they live, not what moves
        if _HANDS.match(dest):
            return f"give me {obj[1]}"
        return f"put {_universal(obj[1])} {m.group('prep')} {dest}"
    return None


@functools.cache
def _gerunds() -> re.Pattern[str]:
    """The -ing forms of the request verbs ("putting", "grabbing", "placing", "handing")."""
    lex = lexicon.load()
    words = {p.split()[0] for frame in ("hold", "place", "stack") for p in lex.verbs[frame]}
    forms = {f for w in words for f in (w + "ing", w[:-1] + "ing", w + w[-1] + "ing") if len(w) > 2}
    return re.compile(r"\b(?:" + "|".join(sorted(forms, key=len, reverse=True)) + r")\b")


def _object_phrase(words: list[str]) -> tuple[list[str], str, list[str]] | None:
    """(the words before it, the object phrase, the words after it) of the one phrase in ``words`` that names an
    object: from a determiner (or a bare object noun) to the first verb or auxiliary after it; None if there is
    none, or more than one."""
    start = next(
        (i for i, w in enumerate(words) if w in _PHRASE_STARTS and _names_a_thing(" ".join(words[i:]))),
        None,
    )
    noun = next((i for i, w in enumerate(words) if _names_a_thing(w)), None)
    if noun is None:
        return None
    if start is None or start > noun or any(w in _WISH_CUES or w in ("and", "or") for w in words[start:noun]):
        start = noun  # back over its modifiers to its determiner: "a calibration and need | the red block"
        while start > 0 and noun - start < 3 and words[start - 1] not in _PHRASE_STOPS | _PHRASE_STARTS | {"and", "or"}:
            start -= 1
        if start > 0 and words[start - 1] in _PHRASE_STARTS:
            start -= 1
        elif any(not _describes(words[i]) for i in range(start, noun)):
            start = noun  # no determiner, and a word before the noun that is no attribute of it
    end = start + 1
    while end < len(words) and words[end] not in _PHRASE_STOPS:
        end += 1
    before, phrase, after = words[:start], " ".join(words[start:end]), words[end:]
    if "," in phrase:
        return None  # two phrases ("all the bowls, the largest one")
    if not _names_a_thing(phrase) or _names_an_object(" ".join(before + after)):
        return None
    return before, phrase, after


def _describes(word: str) -> bool:
    """``word`` says what an object is like: an attribute perception reports ("red", "largest") or a property
    the knowledge knows ("cuddly", "dangerous")."""
    return bool(_attribute_types(word) or word in attribute_words() or load_knowledge().predicates_for(word))


def _names_a_thing(phrase: str) -> bool:
    """``phrase`` names an object: a kind or category word, or a generic noun ("the dangerous things")."""
    generic = _generic_nouns()
    return _names_an_object(phrase) or any(lexicon.singular(w) in generic for w in re.findall(r"[a-z]+", phrase))


@functools.lru_cache(maxsize=1)
def _generic_nouns() -> frozenset[str]:
    return frozenset(lexicon.load().generic) - {"one", "ones"}  # "one" is a pronoun here, not a thing


def _whatever_in(place: str) -> str:
    """What "whatever is in <place>" names: the thing, where the place holds one (a cup: "put whatever is in the
    cup on the plate"), else everything there ("whatever is on the plate")."""
    k = load_knowledge()
    words = re.findall(r"[a-z]+", place)[:4]
    kinds = [name for i in range(len(words)) if (name := k.noun([lexicon.singular(words[i])])) is not None]
    return "the thing" if kinds and k.kinds[kinds[0]].capacity == 1 else "everything"


def _says_placements(text: str) -> bool:
    """``text`` says where named things go ("eggplant on the plate and banana in the bowl"), not an order ("bunny
    first") or a short swap ("red on yellow")."""
    if re.search(r"\b(?:first|before|after|then)\b", text):
        return False
    dests = re.findall(r"\b(?:in|into|on|onto|beside|behind|next to|in front of) the ([a-z]+)(?: ([a-z]+))?", text)
    return bool(dests) and all(_names_an_object(a) or (b and _names_an_object(b)) for a, b in dests)


def _cued(before: list[str], after: list[str]) -> bool:
    return any(w.strip(",;:") in _WISH_CUES for w in before + after)


_BEING = r"(?: is|'s| sits| lies| is sitting| is lying| is left| are sitting| are lying)"  # "whatever is sitting on"
# "i'd like the X ...", "need the X ...": a wish about one thing
_WISHED = r"^(?:i'd|i would|we'd|we would|i|we)? ?(?:really )?(?:like|want|need|love) (?P<x>(?:the|a|an|my) [a-z ]+?) "
# the past participles of actions no skill does, said as a wish ("i'd like the tape torn into strips")
_DONE_TO = {
    "torn": "tear", "ripped": "rip", "cut": "cut", "sliced": "slice", "chopped": "chop", "washed": "wash",
    "cleaned": "clean", "cooked": "cook", "peeled": "peel", "painted": "paint", "broken": "break", "opened": "open",
    "poured": "pour", "thrown": "throw", "wrapped": "wrap", "folded": "fold", "boiled": "boil", "heated": "heat",
}  # fmt: skip
# wordings of learners and hurried typists, to the spelling the grammar reads
_NORMALISE = (
    (  # "i'd like the tape torn into strips": a request to tear it, which the robot refuses by name
        rf"{_WISHED}(?P<done>{'|'.join(_DONE_TO)})\b",
        lambda m: f"{_DONE_TO[m.group('done')]} {m.group('x')}",
    ),
    # "pass me the glue stick, the one that's yellow": the yellow glue stick
    (
        r"\b(?P<det>the|a|an) (?P<np>[a-z]+(?: [a-z]+)?),? the one (?:that's|that is|which is) (?P<adj>[a-z]+)\b",
        lambda m: (
            f"{m.group('det')} {m.group('adj')} {m.group('np')}" if _attribute_types(m.group("adj")) else m.group(0)
        ),
    ),
    # "put the mouse behind the box to free things up": what it is for, not an empty box
    (
        r",?\s+(?:to|so as to|in order to) (?:free|clear|open) (?:up )?(?:things|some space|space|room|the desk|the "
        r"table|it|them)?(?: up)?\s*(?=[.!?]|$)",
        "",
    ),
    # "put the mouse on the box, clearing off anything that's already on it": cleared first
    (
        r",?\s*(?:after |first )?(?:clearing|emptying|removing|taking|moving)(?: off| out| away)? "
        r"(?:anything|everything|whatever|all)(?: that's| that is| which is| else)?(?: already| still)?"
        r"(?: (?:on|in|inside|off|out of) (?:it|there))?(?: first)?\s*(?=[.!?]|$)",
        ", keep everything out of it",
    ),
    (r"\b(?:them both|both of them)\b", "them"),  # "take the elephant and the bunny and put them both in the basket"
    # "i'd like the rightmost block handed to me", "need the bleach handed to me": a hand-over
    (rf"{_WISHED}(?:handed|given|passed|brought)(?: over)? to (?:me|us)\b", r"give me \g<x>"),
    # "move the cup that's in the box so it's left of the plate": where it is, then where it is to be
    (
        r"\b(?:that's|that is|which is|which's) (?:in|inside|on|on top of) (?P<ref>(?:the|a|an|my) (?:[a-z]+ ){0,2}?"
        r"[a-z]+),? so (?:that )?(?:it|they)(?:'s| is| are|'re| ends up| end up| sits| sit)? ",
        r"from \g<ref> ",
    ),
    # "if there are no bananas left": remaining, not the left side
    (
        r"\b(there (?:is|are|'s|isn't|aren't|is not|are not) (?:no|any|none|nothing|some|only|just|one|two|three|\d+)\b"
        r"[^,.;!?]*?) left\b(?! of\b| side\b| hand\b| one\b)",
        r"\1",
    ),
    # "put the banana on the plate and the eggplant in the bowl, sorry, other way round: eggplant on the plate and
    # banana in the bowl": what follows says the whole request again, and replaces it
    (
        r"(?:^|(?<=[.!?] ))[^.!?]*?[,;.!-]\s*(?:(?:sorry|no|nope|oops|wait|actually|i mean|ugh|er+|um+|oh)[,!.]?\s*)*"
        r"(?:no,? )?(?:the |it's the |it is the |its the )?other way (?:round|around)\s*[:,;-]+\s*(?=[a-z])",
        lambda m: "" if _says_placements(re.split(r"[.!?]", m.string[m.end() :])[0]) else m.group(0),
    ),
    # a position said as a state the object is to be in: "the bottle shall stand behind the bowl", "the white
    # block is belonging on top of the yellow block", "mouse is to be put on the box top"
    (
        r"\b(?:shall|should|must|will|has to|have to|needs? to|is to|are to) (?:stand|sit|lie|rest|be standing|"
        r"be sitting|be lying)\b(?= (?:in|on|behind|beside|next|near|left|right|to|in front|on top)\b)",
        "goes",
    ),
    (r"\b(?:is|are) belonging\b", "belongs"),
    (r"\b(?:is|are) to be (?:put|placed|set|moved|kept|stored|left)\b", "goes"),
    (r"\bon (?:the )?([a-z]+) top\b(?! of)", r"on the \1"),
    # "i want the blocks all put in the blue bowl", "i'd like the cup moved onto the plate": the wish of a place
    (
        r"^((?:i|we) (?:would like|'d like|want|need|would love)|i'd like|i'd love) (.+?)(?: all| both)? (?:to be )?"
        r"(?:put|placed|moved|set|brought|carried|transferred|stored|kept)\b(?= (?:in|into|on|onto|inside|behind|"
        r"beside|next to|near|in front of|on top of|to the)\b)",
        r"\1 \2",
    ),
    # "i need the baskets stacked, all of them", "put the bowls in a stack", "make the blocks to a tower"
    (
        r"^(?:(?:i|we) (?:would like|'d like|want|need)|i'd like) ((?:the|all|all the|my) [a-z ]+?) (?:all )?"
        r"(?:stacked|piled)(?: up)?(?:,? (?:all of them|both of them|please|for me))*[\s.!?,]*$",
        r"stack \1",
    ),
    (
        r"^(?:put|place|set|arrange) ((?:the|all|all the|my) [a-z ]+?) (?:in|into) (?:a|one) (?:stack|pile|tower)"
        r"(?:,? (?:please|for me))*[\s.!?,]*$",
        r"stack \1",
    ),
    (r"^make ((?:the|all|all the|my) [a-z ]+?) (?:to|into) (?:a|one) (?:stack|pile|tower)[\s.!?,]*$", r"stack \1"),
    # "i'd like the banana, please": the thing wished for, handed over
    (
        r"^(?:i'd like|i would like|i'd love|i would love|i'll have|i will have) "
        r"(?!.*\b(?:in|on|into|onto|to|at|behind|beside|next|near|under|with|made|sitting|that|which|stacked|piled|"
        r"stacks?|piles?|towers?|all|both|each|every)\b)"
        r"((?:the|a|an|my|some) (?:[a-z]+ ){0,2}[a-z]+)"
        r"(?:,? (?:please|for me))*[\s.!?,]*$",
        r"give me \1",
    ),
    (r"\b(?:really|actually|definitely|usually|always|normally|properly|truly) (?=(?:belongs?|goes|go|lives?)\b)", ""),
    (r"^(?:(?:i|we) )?(?:want|would like|'d like|i'd like|wanna) (?:to )?(?:see|watch) you (?=[a-z])", ""),
    # "it'd be nice if you copied what i'm about to do": the request, its verb in the present
    (
        rf"^(?:it'd|it would|it will|it'll) be (?:{_GOOD}|really {_GOOD}|so {_GOOD}) if you (?P<v>copied|moved|placed|"
        r"stacked|handed|gave|passed|brought|grabbed|took|set|dropped|restored|repeated|mirrored|imitated|picked|"
        r"put)\b",
        lambda m: _PRESENT.get(m.group("v"), m.group("v")),
    ),
    (r",?\s+rather\s*(?=[.!?]*$)", ""),  # "put it in the cup rather"
    (r"\b(one|two|three|four|\d) (?:is|are|will be|would be) (?:enough|plenty|fine|ok|okay)\b", r"\1"),
    (r"\b(?:itself|themselves)\b", ""),
    (r"\bat the side of\b", "beside"),
    (
        r"\bthe ([a-z]+) (?:that is|that's|thats|which is) (?:on|at|to) the (left|right)\b(?!-| (?:of|hand|side)\b)",
        r"the \2 \1",
    ),
    # "put the banana on the plate, or in the bowl if the plate isn't empty": the alternative when that holds
    (
        r"^(?P<verb>put|place|set|move|drop) (?P<obj>(?:the|a|an|my) [a-z ]+?) (?P<p1>in|into|on|onto|inside) "
        r"(?P<d1>(?:the|a|an|my) [a-z ]+?),? or (?P<p2>in|into|on|onto|inside) (?P<d2>(?:the|a|an|my) [a-z ]+?) "
        r"if (?P<cond>[^,.;!?]+?)\s*(?P<end>[.!?]*)$",
        r"if \g<cond>, \g<verb> \g<obj> \g<p2> \g<d2>, otherwise \g<verb> \g<obj> \g<p1> \g<d1>\g<end>",
    ),
    # "move the cup in the middle to the right of the bottle": the middle cup (then where it goes)
    (
        r"\bthe ([a-z]+) (?:in|at) the (?:middle|centre|center)(?= (?:to|on|onto|into|in|inside|next|beside|behind|"
        r"near|left|right|in front)\b)",
        r"the middle \1",
    ),
    # a comparison word before or after the noun, said by a learner: "the bunny most big", "the cup more small"
    (r"\bthe ([a-z]+) (?:most|more) (?:big|large)\b", r"the largest \1"),
    (r"\bthe ([a-z]+) (?:most|more) (?:small|little)\b", r"the smallest \1"),
    (r"\bthe (?:most|more) (?:big|large) ([a-z]+)\b", r"the largest \1"),
    (r"\bthe (?:most|more) (?:small|little) ([a-z]+)\b", r"the smallest \1"),
    # "keep all the toys in the basket": put them there (not "keep X out of / away from Y")
    (
        r"^(?:please )?keep (?!.*\b(?:out|away|off|clear|apart)\b)(?=(?:the|all|every|my|both) [a-z ]+? "
        r"(?:in|on|inside|on top of|behind|beside|next to|in front of)\b)",
        "put ",
    ),
    # the place first and the verb last (a learner's word order): "basket inside put the elephant"
    (r"^(?:the )?([a-z]+) (?:inside|in) put ((?:the|a|an) [a-z ]+?)[.!]*$", r"put \2 in the \1"),
    (r"^(?:the )?([a-z]+) (?:on top|on|top) put ((?:the|a|an) [a-z ]+?)[.!]*$", r"put \2 on the \1"),
    (r"^(?:the )?([a-z]+) (left|right) side put ((?:the|a|an) [a-z ]+?)[.!]*$", r"put \3 \2 of the \1"),
    (r"\bbehind of\b", "behind"),
    (r"\binside of\b", "inside"),
    (r"\bwh?at ever\b", "whatever"),
    (r"\b(?:i am|i'm) wanting\b", "i want"),
    (r"\bto the front of\b", "in front of"),
    (r"\bthe ([a-z]+) (?:on|at|to) the (left|right)(?=,)", r"the \2 \1"),
    (r"\bto the (?:back|front),\s*(?=(?:behind|in front of)\b)", ""),
    (
        r"\bnumber (one|two|three|four|five|six)[,:]\s*",
        lambda m: f"{('one', 'two', 'three', 'four', 'five', 'six').index(m.group(1)) + 1}. ",
    ),
    (
        r"\b(?:i would|i'd) be (?:so |very |really )?(?:grateful|thankful|happy|glad|obliged)\s+"
        r"(?=(?:put|place|move|stack|hand|give)\b)",
        "",
    ),
    (r"\s+(?:instead of|rather than|not) (?:on|in|inside) (?:it|them|there)\b", ""),
    (r"\s+rather than (?:make|making|have|having|let|letting) me\b[^.;!?]*", ""),
    (r",?\s*and call it a day\b", ""),
    (r"\bbefore anything else(?: happens| is done)?\b", ""),
    (r"\b(?:so )?do the same here and ", ""),
    (r"(?<=, )use (?:the|a) ([a-z]+)(?: instead)?\b", r"put it in the \1"),
    (
        r"\bthe same ([a-z]+)\b",
        lambda m: f"the {m.group(1)}" if _is_container(lexicon.singular(m.group(1))) else m.group(0),
    ),
    (r"^(?P<x>(?:the )?[a-z]+) in my hands?\b", r"give me the \g<x>"),
    (r"^(?P<x>[a-z]+)\.\s+(?:now|please|quick|quickly|asap)\s*[.!]*$", r"give me the \g<x>"),
    (
        r"^(?P<x>[a-z]+)\.\s+(?P<p>(?:to the )?(?:left|right) of|in front of|behind|next to|beside|in|into|on|onto) ",
        r"put the \g<x> \g<p> ",
    ),
    (r",\s*the [a-z]+ is (?:scary|dirty|wet|broken|cracked|too [a-z]+)\s*(?=$|[.!?])", ""),
    (
        r"\b(?:you're|you are|your|ur) (?:going to|gonna) (?:want to |wanna )?(?=(?:put|place|move|stack|grab|hand|"
        r"give)\b)",
        "",
    ),
    (r"\b(give|hand|pass|bring) (it|them) (?:over )?here\b", r"give me \2"),
    (
        r"^(?P<x>(?:the )?[a-z]+)\s*:\s*(?P<y>(?:the )?[a-z]+)$",
        lambda m: (
            f"put the {m.group('x').removeprefix('the ')} to the {m.group('y').removeprefix('the ')}"
            if _names_an_object(m.group("x")) and _names_an_object(m.group("y"))
            else m.group(0)
        ),
    ),
    (
        r"\b(?:get|keep|move) (?P<x>(?:the|a|an|my) [a-z ]+?) away from [a-z ]+? by (?:putting|placing) (?:it|them) "
        r"(?P<d>(?:in|into|on|onto|inside) [a-z ]+)",
        r"put \g<x> \g<d>",
    ),
    (r"\band (put|place|set) (?=(?:on|in|into|onto|inside|next to|beside|behind)\b)", r"and \1 it "),
    (
        r"\b(?P<x>it|them|(?:the|a|an|my) [a-z ]+?) should (?:come|go|be brought|be given|be handed) to me\b",
        r"give me \g<x>",
    ),
    (r"\b(?:over )?here with me\b|\bwith me over here\b", "in my hand"),
    (r"\b(?:i'd|i would) appreciate (?:it if )?you (?=(?:put|place|move|stack|hand|give|grab)\b)", ""),
    (r"[;,]?\s*(?:please )?see to it\b", ""),
    (r"\binstead(?=,)", ""),
    (r",?\s*and let (?:her|him|them|me|us) [^.;!?]*", ""),
    (r"\b(?:that|which) (?:has|have) (?:the )?(most|fewest|least)\b", r"with the \1"),
    (
        r"\b(?P<det>all the|the|every|all|a|an) (?P<n>[a-z]+) that (?:are not|aren't|is not|isn't) (?:a |"
        r"an )?(?P<x>[a-z]+)\b",
        lambda m: (
            f"{m.group('det')} {m.group('n')} except the {m.group('x')}"
            if _names_an_object(m.group("x")) and m.group("x") not in attribute_words()
            else m.group(0)
        ),
    ),
    (r"\b(the|that|this) ([a-z]+) 1\b", r"\1 \2 one"),
    (r"(?<=\d\. )(?:first|second|third|fourth|fifth|then|next|finally|last)\s*:\s*", ""),
    (r"^(?:\d|one|two|three|four|five) steps\s*[.:]\s*", ""),
    (r"\b(should|must|needs to|has to) be (?:one|a|a single)(?: [a-z]+)? (stack|pile|tower)\b", r"\1 be in one \2"),
    (
        r"\blet (?P<x>(?:the|a|an|my) [a-z ]+?) (?:come to rest|rest|sit|stay|go|lie) (?=(?:in|on|into|onto|beside|"
        r"next|behind)\b)",
        r"put \g<x> ",
    ),
    (
        r"^(?:i hope this is(?:n't| not) a bother|i don't want to be pushy|i do not want to be pushy|no pressure|"
        r"i hate to be a bother),? but (?:maybe |perhaps )?",
        "",
    ),
    (
        r"\bkeep (?P<x>(?:the|a|an|my) [a-z ]+?) (?=(?:in|on|into|onto|inside|beside|next to|behind|in front of|"
        r"left|right|to the)\b)",
        r"put \g<x> ",
    ),
    (r"\b(left|right) side of\b", r"\1 of"),
    (
        r"^(?P<x>(?:the |a |my )?[a-z]+),\s*(?P<p>(?:to the )?(?:left|right) of|in front of|behind|next to|beside|"
        r"in|into|on|onto|"
        r"inside) (?=(?:the|a|an|my)\b)",
        r"put \g<x> \g<p> ",
    ),
    (r",\s*(?P<np>(?:the|a|an|my) [a-z]+),? (?:too|as well)\s*(?=$|[.!?])", r" and \g<np> too"),  # ", the knife too"
    (
        r",?\s*(?:\b[a-z]{3,}ly\b,?\s*(?:and\s+)?)+(?=\s*(?:$|[.!?]))",
        lambda m: (
            m.group(0)
            if re.search(r"\b(?:only|early|family|jelly|belly|holy)\b", m.group(0))
            or load_knowledge().predicates_for(m.group(0))  # "something edible or cuddly": a property, kept
            else ""
        ),
    ),
    (r",?\s*but (?:the|a|an|my) [a-z]+ (?:stays?|remains?) (?:out|where (?:it|they) (?:is|are)|put)\b[^.;!?]*", ""),
    (r",\s*which (?:i|we) (?:still )?(?:need|want|use)\b[^.;!?]*", ""),
    (
        r"\b(?:something|anything|stuff)(?: is|'s) (?:already )?(?:sitting |lying |placed )(?:in|inside|on) (it|"
        r"the [a-z]+)\b",
        r"\1 is not empty",
    ),
    (
        r"^only if (?P<c>[^,]+?),? should (?P<x>(?:the|a|an|my) [a-z ]+?) go (?P<rest>.+)$",
        r"if \g<c>, put \g<x> \g<rest>",
    ),
    (r"\b(?:find|locate|spot) and (?=grab|get|take|pick|fetch|bring|hand|give)", ""),
    (r"\bdo (?:it|that|this) (?:exactly )?(?:the same way|like me|like i do|like i did)\b", "do exactly the same"),
    (r"\bglue ?stick\b", "glue"),
    (r"\b(one|two|three|four|five|six) \(\d\)", r"\1"),
    (
        r"(?P<x>(?:the|a|an|my|one|two|three|four|five|\d+) [a-z ]+?),? to be (?:placed|put|set|moved|stored) "
        r"(?P<p>on|in|into|onto|inside|next to|beside|behind)\b",
        r"put \g<x> \g<p>",
    ),
    (r"^(?:hey |ok |okay |hi |dear )?robot(?:-[a-z]+)?[,!:]\s*", ""),
    (r"^(?:please,? )?(?P<x>(?:the|a|an|my|all the) [a-z ]+?) you (?P<v>stack|put|grab|take)\b", r"\g<v> \g<x>"),
    (r"\bon (?:the )?(left|right)(?: hand)?(?: side)? of\b", r"to the \1 of"),
    (r",\s*(?:definitely|certainly|yes|yeah|really) (?:the|in the|on the) [a-z]+\s*(?=$|[.!?])", ""),
    (r"\b(hand|pass|give|bring) (it|them|that|those|this) over\b", r"give me \2"),
    (r",\s*(?:and|but) (if not|otherwise|if it is not|if it isn't)\b", r", \1"),
    (r"(?<!\bis )(?<!\bare )(?<!\blooks )(?<!\blook )\bright (?:now|away|this minute|this second)\b", ""),
    (
        r"\bso (?:that )?(?:it|they)(?:'s| is| are|'re) (?=(?:in front of|behind|next to|beside|on|in|inside|"
        r"to the left of|to the right of|left of|right of)\b)",
        "",
    ),
    (r"(?P<prev>[^.!?]+)[.!?]+\s+only if (?P<c>[^.!?]+?)(?:,? though)?\s*(?=[.!?]|$)", r"\g<prev> if \g<c>"),
    (
        r"^(?:please,? )?(?P<x>(?:the|a|an|my) [a-z ]+?) (?:put|placed|moved|set) (?P<p>on top of|onto|on|in|into|"
        r"inside|"
        r"next to|beside|behind)\b",
        r"put \g<x> \g<p>",
    ),
    (
        r"(?P<x>(?:the|a|an|my) [a-z]+),? (?P<d>(?:on|in|into|onto) (?:the|a|an|my) [a-z]+),? you put\b",
        r"put \g<x> \g<d>",
    ),
    (
        r",\s*not (?:in|on|into|onto|inside|near|next to|beside|behind|in front of) (?:the|a|an|my) [a-z]+"
        r" with (?:the|my) [a-z]+\s*(?=$|[.!?;])",
        "",
    ),
    (r"^[a-z ]{1,25}:\s*(?=\(?1\s*[.):])", ""),  # a list's header: "procedure: (1) ..."
    (
        r"[;,.]?\s*(?:the|a|an|my|all the) [a-z -]+? (?:can|should|may|will) (?:stay|remain|be left) (?:where (?:it|"
        r"they) "
        r"(?:is|are)|put|there|alone)\b",
        "",
    ),
    (r",?\s*(?:and )?leave (?:the|a|an|my) [a-z]+ where (?:it|they) (?:is|are)\b(?=\s*(?:$|[.!?;]))", ""),
    (
        r"\bif (?P<c>[^,;]+), (?:leave it alone|leave it|do nothing|skip it|never mind)[;,] (?:if not|otherwise|"
        r"else),? ",
        r"unless \g<c>, ",
    ),
    (r"\b((?:the|a|an|my) [a-z ]+?) i mean(?=\s*(?:$|[.!?]))", r"\1"),
    (
        r"\b((?:the|a|an|my) [a-z ]+?) (?:i|we) (?:want|need|meant|mean)(?: (?:in|on|inside) (?:there|it|here))?"
        r"(?=\s*(?:$|[.!?,;]))",
        r"\1",
    ),
    (  # "all but two of the blocks": all the blocks except two of them
        r"\ball but (?P<k>one|two|three|four|1|2|3|4) (?:of )?(?:the )?(?P<n>[a-z]+)\b",
        lambda m: (
            f"all the {m.group('n')} except {m.group('k')} "
            + (lexicon.singular(m.group("n")) if m.group("k") in ("one", "1") else m.group("n"))
            if _names_an_object(m.group("n"))
            else m.group(0)
        ),
    ),
    (
        r"\ball but (?:the )?(?P<adj>[a-z]+) (?P<n>[a-z]+)\b",
        lambda m: (
            f"all the {lexicon_plural(lexicon.singular(m.group('n')))} except the {m.group('adj')} "
            f"{lexicon.singular(m.group('n'))}"
            if _attribute_types(m.group("adj"))
            else m.group(0)
        ),
    ),
    (
        r"\bif the ([a-z]+?)s (empty|full)\b",
        lambda m: f"if the {m.group(1)} is {m.group(2)}" if _names_an_object(m.group(1)) else m.group(0),
    ),
    (r"\bidc(?: which)?\b", ""),
    (r"\bput back (everything|all|it all|things|all of it)\b", r"put \1 back"),
    (r"\bto (?:the )?(left|right) side of\b", r"to the \1 of"),
    (r",\s*and yes,? [^.;!?]*", ""),
    (r"\s+before (?:it|they|he|she) [a-z]+s?(?: again)?\b[^.;!?]*", ""),
    (r"\b(?:i'd|i would) rather you (?=put|place|move|hand|give|stack)", ""),
    (r"(?:,\s*not (?:one|two|three|four|five|six|\d+))+\s*(?=$|[.!?])", ""),
    (r"\bif (?:something|anything) is (?:already )?(?:on|in|inside) (the [a-z]+)\b", r"if \1 is not empty"),
    (r",\s*(?:because|since|cause|cuz|coz) [^.;!?]*(?=$|[.!?])", ""),
    (
        r"\bput (?:the )?(?P<n>[a-z]+s) (?P<dest>(?:in|into|on|onto) the [a-z]+),? all of them (?P<x>(?:except|"
        r"but) [^.;!?]+)",
        r"put all the \g<n> \g<x> \g<dest>",
    ),
    (
        r"(?P<head>(?:(?:put|place|move|set|drop) )?(?:the |a |my )?(?P<n>[a-z]+) (?:in|into|on|onto|inside) "
        r"(?:the |a |my )?[a-z]+),? if there (?:is|are) (?:any|some)(?: of them)?\b",
        lambda m: f"{m.group('head')}, if there is a {lexicon.singular(m.group('n'))}",
    ),
    (
        r"\s+so (?:that )?(?:they|it|everything)(?:'re| are|'s| is) (?:all )?(?:in one place|together|tidy|safe|"
        r"out of the way)\b",
        "",
    ),
    (
        r"\b(the (?:[a-z]+ )?[a-z]+), the one (?=(?:in front of|behind|next to|beside|near|by|to the left of|"
        r"to the right of|"
        r"left of|right of)\b)",
        r"\1 ",
    ),
    (
        r",\s*(?:the )?(?:kids|children|guests|people|someone|they|we|he|she) (?:are|r|'re|is|'s|will be) [^,.;!?]*"
        r"(?=\s*(?:$|[.!?]))",
        "",
    ),
    (r",?\s*or (?:whatever|something|wtv|so)\s*(?=$|[.!?])", ""),
    (r"\b(?:obvs|idk|tbh|ngl|lol|lmao|omg|ugh+|argh+|meh|fr)\b,?", ""),
    (r"\b(?:that|the|this) 1\b", "that one"),
    (r"\byour (?:going to|gonna|gon na) (?=put|place|move|stack|grab|hand|give)", ""),
    (r"\blift ((?:the|a|an|my) (?:[a-z]+ )?[a-z]+) (into|onto|on to|in|on) (?=(?:the|a|an|my)\b)", r"put \1 \2 "),
    (r"\b(place|spot|home) is (the [a-z]+)\b", r"\1 is in \2"),
    (
        r"^what (?:i|we) (?:need|want) is ((?:the|a|an|my|some) (?![a-z ]*\b(?:in|on|into|onto|inside|next to|beside|"
        r"behind|near)\b)[a-z ]+?)(?=\s*[.!?]*\s*$)",
        r"give me \1",
    ),
    (r"^(?P<x>(?:the|my|a) [a-z ]+?), (?:its|their) (place|spot|home) is\b", r"\g<x>'s \2 is"),
    (r"\b(?:i want|i'd like|i would like) you (?:to hold|holding|to be holding) ", "pick up "),
    (r"\b(?:can you |could you )?help (?:me )?(?:to )?(?=(?:put|place|move|stack|grab|get|hand|give)\b)", ""),
    (r"^(?:sorry|excuse me|pardon)(?: ya| ka| lah)?,\s*", ""),
    (r"\b(the|a|an|in|on|put|into)\s*,?\s+\1\b", r"\1"),  # a stutter: "in the, the bowl"
    (r"\.\.\.\s*(?:you|it|sorry|the line|the call|the connection)[^.]*?\.\.\.\s*", " ... "),
    (r"\s*\.\.\.\s*(?=(?:the|a|an)\b)", ", i mean, "),
    (r",\s*well,\s*not\b", ", but not"),
    (
        r",?\s*(?:leave|forget|skip|never mind) (?:the|a|an|my) [a-z]+,\s*(?:just )?(?=(?:put|place|move|set|hand|"
        r"give|grab)\b)",
        ", ",
    ),
    (r",\s*which (?!is\b|are\b|was\b)[a-z ]+?,\s*", " "),
    (
        r"^(?:before|by the time|until) (?:my|the|our|your|his|her) [a-z]+ (?:arrive|arrives|come|comes|get|gets|"
        r"wake|wakes|"
        r"return|returns)\b[^,]*,\s*(?:and [^,]+,\s*)?",
        "",
    ),
    (r",\s*and (?:it|they) (?:should|must|will|might) be\b[^,]*,\s*", ", "),
    (
        r"\b(?:put|place|set) ((?:the|a) [a-z]+) and ((?:the|a) [a-z]+) side by side,\s*(?=(?:the|"
        r"a) [a-z]+ (?:to the left of|"
        r"to the right of|left of|right of|next to|beside))",
        "put ",
    ),
    (r"\bthe odd ([a-z]+)\b(?! one| out)", r"the \1 that does not belong"),
    (r",\s*out of (?:reach|the way|sight)\b", ""),
    (r"\b(?:really|definitely|actually) (should|must|needs to|has to)\b", r"\1"),
    (r",\s*not (?:out )?(?:here|there|lying around) [^.;!?]*", ""),
    (r"^(?P<x>[a-z ]+?)\s*->\s*(?P<v>stack|pile) (?:em|them)\b", r"\g<v> \g<x>"),
    (r"\b(is|are) already (on|in|inside)\b", r"\1 \2"),
    (
        r"\b(?P<det>every|all the|all) (?P<n>[a-z]+) that (?:is not|isn't|are not|aren't) (?P<c>[a-z]+)\b",
        lambda m: (
            f"{m.group('det')} {m.group('n')} except the {m.group('c')} {lexicon.singular(m.group('n'))}"
            if m.group("c") in attribute_words()
            else m.group(0)
        ),
    ),
    (r",?\s*before then\b", ""),
    (
        r"(?:^|(?<=\. )|(?<=first )|(?<=then ))(?P<x>(?:the |my )?[a-z]+) to me(?=\s*[.!?]*\s*(?:$|\.))",
        r"give me \g<x>",
    ),
    # a destination said first: "on the plate, the purple eggplant i wish to see", "upon the box the bunny sits"
    (
        r"^(?P<prep>on|onto|in|into|inside|upon|beside|next to|behind|in front of) (?P<dest>(?:the|a|an|"
        r"my) (?:[a-z]+ ){0,2}?"
        r"[a-z]+),? (?:let )?(?P<obj>(?:the|a|an|my) (?:[a-z]+ ){0,2}?[a-z]+?) (?:i wish to see|sits|sit|lay|lies|"
        r"rest|rests|"
        r"goes|belongs|should be|stands|i want|please)\b[^.;!?]*(?=\s*[.!?]*\s*$)",
        lambda m: f"put {m.group('obj')} {'on' if m.group('prep') == 'upon' else m.group('prep')} {m.group('dest')}",
    ),
    # verbless steps joined by "and" or "then": "scisors in the basket n knife in the box"
    (
        r"^(?P<a>(?:the |a |my )?[a-z]+ (?:in|into|on|onto|inside|next to|beside|behind) (?:the |a |my )?[a-z]+)"
        r"(?:,\s*(?:and |and then |then )?| (?:and |and then |then ))"
        r"(?P<b>(?:the |a |my )?[a-z]+ (?:in|into|on|onto|inside|next to|beside|behind) "
        r"(?:the |a |my )?[a-z]+)(?=\s*[.!?]*\s*$)",
        lambda m: (
            m.group(0)
            if re.match(lexicon.load().verb_pattern("hold", "place", "stack"), m.group("a"))
            else f"put {m.group('a')}, then put {m.group('b')}"
        ),
    ),
    (r",?\s*if there (?:is|are) (?:any|one|some)(?: of them)?\s*(?=$|[.!?;])", " if there is one"),
    (r"\b(is|are|'s) (empty|full) (?:after that|by then|afterwards|then)\b", r"\1 \2"),
    (  # "the cup that's on the plate should be beside the bottle": the cup from the plate
        r"^(?P<x>(?:the|a|an|my) [a-z ]+?) (?:that's|that is|which is) (?:on|in|inside) (?P<y>(?:the|a|an|my) [a-z]+) "
        r"(?=(?:should|must|needs to|has to|ought to|goes|belongs|would)\b)",
        r"\g<x> from \g<y> ",
    ),
    (r"\b(?:apparently|basically|honestly|obviously|seriously|literally)\b,?\s*", ""),
    (r"^(?:please,? )?(?:if possible,? )?you (?=(?:give|hand|put|place|move|stack|pick|grab|take|bring|set)\b)", ""),
    (  # "the largest, i mean the smallest, cup": the smallest cup
        r"\bthe (\w+), (?:i mean|i meant|sorry|no|wait)[, ]+(?:the )?(\w+), (\w+)\b",
        lambda m: (
            f"the {m.group(2)} {m.group(3)}"
            if _attribute_types(m.group(1)) and _attribute_types(m.group(2))
            else m.group(0)
        ),
    ),
    (r",?\s*and leave (?:the|a|an|my) [a-z]+ (?:alone|be|where (?:it|they) (?:is|are))\b", ""),
    (r"\bif there(?: is|'s) (?:enough )?(?:room|space)(?: left)?\b(?! in| on| inside)", "if it is empty"),
    (r"\bthe ([a-z]+) from the (back|front)\b(?! of)", r"the \2most \1"),
    (r"^(?:my (?:wish|request|preference)|what i want|the goal|goal)\s*(?:is)?\s*:\s*", ""),
    (r"\bright (next to|beside|behind|in front of|on top of)\b", r"\1"),
    (r"\b(be|go|sit|stand) over (?=beside|next to|by|near|behind|in front of|to the)", r"\1 "),
    (r"^(?:wouldn't|would not) it be (nice|great|lovely|good|better) if\b", r"it would be \1 if"),
    (
        r"\b(?:i would|i'd|i) (?:like|love|want) to (?:be )?hold(?:ing)? (?P<x>(?:the|a|an|my|some) .+)$",
        r"give me \g<x>",
    ),
    (
        r"\s+where (?:the|a|my|our|your|he|she|they|you|i|it|nobody|no one|someone|[a-z]+) [a-z ]*?"
        r"(?:can't|cannot|can not|won't|will not|can|could|will|would|might)\b[^.;!?,]*",
        "",
    ),
    (
        r"\s+(?:to|so as to|in order to) (?:clear|make|free|save|keep|get|give|leave) "
        r"(?:some |up )?(?:space|room)\b[^.;!?]*",
        "",
    ),
    (r",?\s*every (?:single )?one(?: of them)?\s*(?=$|[.!?,])", ""),
    (
        r"\b(?:carefully|gently|slowly|quickly|neatly|nicely|properly|flawlessly|perfectly|safely|quietly|softly|firmly|"
        r"precisely)\b,?",
        "",
    ),
    (r",\s*which (?:is|are|was) [^,.;!?]+,\s*", " "),
    (
        r"\b(everything|anything|all the things|things|something) (?:that|which)(?: is|'s| are) (?:either )?(?:a |"
        r"an )?([a-z]+) or "
        r"(?:a |an )?([a-z]+)\b",
        r"\1 \2 or \3",
    ),
    (
        r"\b(?:find|locate|spot|look for|search for) (?P<x>(?:the|a|an|my) [a-z ]+?) and "
        r"(?P<v>grab|pick up|take|get|fetch|"
        r"hand me|give me|bring me|put|place|move|stack) (?:it|them)\b",
        r"\g<v> \g<x>",
    ),
    (
        r"\b(?:grab|take|get|collect|gather) (the [a-z ]+?|them|those|these) and (?:then )?(stack|pile) "
        r"(?:them|'em)(?: up)?\b",
        r"\2 \1",
    ),
    (
        r"^(?P<x>(?:hand|give|pass|bring) me (?:the|a|an|my) [a-z]+),? not (?:the|a|an|my) [a-z]+\s*(?=$|[.!?;])",
        r"\g<x>",
    ),
    # verbless steps sharing a destination: "the tape and then the glue in the box", "the knife in the box, then the
    # scissors"
    (
        r"^(?:first )?(?P<a>(?:the|a|an|my) [a-z]+),? (?:and )?then (?P<b>(?:the|a|an|my) [a-z]+) "
        r"(?P<dest>(?:in|into|on|onto|inside) (?:the|a|an|my) [a-z]+)\b",
        lambda m: f"put {m.group('a')} {m.group('dest')}, then put {m.group('b')} {m.group('dest')}",
    ),
    (
        r"^(?:first )?(?P<a>(?:the|a|an|my) [a-z]+) (?P<dest>(?:in|into|on|onto|inside) (?:the|a|an|my) [a-z]+),? "
        r"(?:and )?then (?P<b>(?:the|a|an|my) [a-z]+)(?=\s*(?:$|[.;!?,]))",
        lambda m: f"put {m.group('a')} {m.group('dest')}, then put {m.group('b')} {m.group('dest')}",
    ),
    (r"\b(?:fetch|bring|get|grab|pass|find) me\b(?! (?:to|a minute|a sec))", "give me"),
    (r"\b(give|hand|pass) (her|him) to me\b", r"\1 me \2"),
    (
        r"\b((?:grab|take|get|pick up|fetch) (?:the|a|an|my) [a-z ]+?) and (?:hold|keep) "
        r"(?:it|them|onto it|on to it)\b",
        r"\1",
    ),
    (r"\b(?:take|grab|pick up) (?P<x>(?:the|a|an|my) [a-z ]+?) and make (?:it|them) (?:go|be|sit)\b", r"put \g<x>"),
    (
        r",?\s*(?:otherwise|or else) (?:i|you|we|they|it|he|she) "
        r"(?:can't|cannot|can not|won't|will not|might|could)\b[^.;!?]*",
        "",
    ),
    (
        r",?\s*(?:rather than|instead of) "
        r"(?:sit|sitting|stay|staying|be|being|go|going|lie|lying|leave|leaving)\b[^.;!?]*",
        "",
    ),
    (r"(?:^|(?<=, )|(?<=so ))rather than (?:putting|placing|moving|leaving|setting) [^,.;!?]+,\s*", ""),
    (r"\b(belongs?|goes|go|lives?) with (?:the|my|all the) [a-z ]+?,\s*(?=(?:in|on|into|onto|inside)\b)", r"\1 "),
    (r"\bkeep (?:it|them) (?:away from|out of|clear of) [a-z ]+? and (?=put|place|move|set)", ""),
    (r"\bleave (?:it|them) alone,? and (?=put|place|move|set)", ""),
    (r",\s*which (?:is|are) (?:mine|yours|his|hers|ours|theirs|my [a-z]+)\b", ""),
    (r",\s*(?:they|it|she|he)(?:'re| are|'s| is| was| were| keeps?| might)\b(?! the\b)[^.;!?,]*(?=$|[.!?;])", ""),
    (
        r"(?:^|(?<=, )|(?<=so )|(?<=but ))(?:for now|for the moment|right now|as a first example|as a first step|"
        r"to start(?: with)?|"
        r"to begin(?: with)?|for starters|for a start),?\s+",
        "",
    ),
    (r"[,;]\s*but if (?:it|they) (?:is|are|'s) (?:occupied|full|not empty|taken|in use)\b,?", ", otherwise,"),
    (  # "put the block in the cup, but if the cup already has something in it, use the bowl": B if C, else A
        r"(?:^|(?<=[.!?;] ))(?P<a>(?:put|place|move|set|drop|stick) [^,.;!?]+?),\s*but if (?P<c>[^,.;!?]+?),\s*"
        r"(?P<b>[^,.;!?]+?)(?:,? instead)?\s*(?=[.;!?]|$)",
        lambda m: _but_if(m.group("a"), m.group("c"), m.group("b")),
    ),
    (  # "put the eggplant and then the banana in the basket": each in the basket, in that order
        r"\b(put|place|move|set) (?P<a>(?:the|a|an|my) [a-z]+) and then (?P<b>(?:the|a|an|my) [a-z]+) "
        r"(?P<dest>(?:in|into|on|onto|inside|next to|beside|behind) (?:(?:the|a|an|my) [a-z]+|it|them))\b",
        lambda m: (
            f"{m.group(1)} {m.group('a')} {m.group('dest')} and then {m.group(1)} {m.group('b')} {m.group('dest')}"
        ),
    ),
    (r"\bto the back of\b", "behind"),
    (r"(?<!\bbut )(?<!,)\bonly if\b", "if"),
    # "toys in the basket, all of them": all the toys
    (
        r"^(?:(?P<verb>put|place|move|set) )?(?:the )?(?P<x>[a-z]+) (?P<where>(?:in|into|on|onto|inside) the [a-z]+),? "
        r"all of (?:them|it)\s*$",
        lambda m: f"{m.group('verb') or 'put'} all the {m.group('x')} {m.group('where')}",
    ),
    (r",\s*(?:no|right|ok|okay|yes|yeah|eh|huh|yes or no)\s*(?=\?)", ""),  # a tag question: "..., no?"
    (r",\s*or no,", ", no,"),
    (r",\s*well,\s*(?=(?:all|every|only|just)\b)", ", i mean, "),
    (r",\s*well,\s*(?=except\b)", ", "),
    (r"(?<=[.!?])\s*go\s*[.!]*\s*$", ""),  # "... . go."
    # a place a thing has, said on the way to it: "goes where it belongs: on the plate"
    (
        r"\b(?:where (?:it|they) belongs?|where (?:it|they) should (?:be|go)|"
        r"to (?:its|their) (?:place|spot|home))\s*:\s*",
        "",
    ),
    (
        r",?\s*(?:which|that|who) (?:stays?|remains?|can stay|should stay) "
        r"(?:where (?:it|they) (?:is|are)|put|there)\b",
        "",
    ),
    (r",?\s*and nothing else,?(?=\s+(?:in|into|on|onto)\b)", ""),
    (r",\s*(?:the |a )?[a-z]+ included\b", ""),  # "every office thing ..., the mouse included"
    (r",\s*(?:away|far) from (?:the|a|an|any|all the|my) [a-z ]+?(?=\s*(?:$|[.!?;]))", ""),
    (r"[;,]?\s*(?:if not|otherwise|else),? (?:skip (?:this|that|it)(?: step)?|do nothing|never mind|forget it)\b", ""),
    (r"\bif there(?: is|'s| are) (.+?) (?:around|about|nearby|anywhere|somewhere)\b", r"if there is \1"),
    (r"\bif there(?: is|'s) nothing (?:already )?(?:in|inside|on) (it|the [a-z]+)(?: already)?\b", r"if \1 is empty"),
    (r"\b(hand|pass|bring|give) (that|this|those) (?:over )?to me\b", r"\1 me \2"),
    (
        r"\b(put|place|move|set) (?:the )?([a-z]+) and (?:the )?([a-z]+) (?:next to|beside) "
        r"(?:each other|one another)\b",
        r"\1 the \2 next to the \3",
    ),
    (r"\bpick (?:up )?(the [a-z ]+?|them|those|these) and (?:then )?(stack|pile) (?:them|'em)(?: up)?\b", r"\2 \1"),
    # "the bowl at the back", "the cup that's on the right behind the bottle": the backmost bowl, the right cup
    (
        r"\bthe ([a-z]+) (?:that is |that's |which is )?(?:at|in) the (back|front)\b(?! of)"
        r"(?=\s*(?:$|[,.;!?]|(?:in|into|on|onto|to|behind|next|beside|near|and|then|please|so)\b))",
        r"the \2most \1",
    ),
    (
        r"\bthe ([a-z]+) (?:that is |that's |which is )?(?:on|at|to) the (left|right)(?: side| hand side)?"
        r"(?= (?:behind|in front of|next to|beside|near|in|into|on|onto|inside|to the|under)\b)",
        r"the \2 \1",
    ),
    (
        r"\b(in|into|inside|on|onto|beside|next to|behind|in front of) the ([a-z]+) (?:on|at|to) the (left|right)"
        r"(?:(?: hand|-hand)? side)?(?=\s*(?:$|[,.;!?]|and\b|then\b))",
        r"\1 the \3 \2",
    ),
    # "the knife, the large one": the large knife
    (  # not "not the red, the blue one": a colour taken back, not a noun said more exactly
        r"(?<!\bof )(?<!\ball )\bthe ([a-z]*[a-rt-z]),\s*the ((?!other\b)[a-z]+) one\b",
        lambda m: m.group(0) if _attribute_types(m.group(1)) else f"the {m.group(2)} {m.group(1)}",
    ),
    (
        r"\b(?:(?:do not|don't|dont|never) (?:put|place|move) )(?P<obj>(?:the|a|an|my) [a-z ]+?) "
        r"(?:anywhere|down|away)\b,?\s*"
        r"(?:just |instead |but )?(?P<verb>hand|give|pass|bring) (?:me )?(?:it|them)(?: to me| over)?\b",
        r"\g<verb> me \g<obj>",
    ),
    (
        r"\bpick (?:up )?(?P<x>[a-z ]+?), (?:and )?(?:then )?(?:place|put|drop|set) (?:it )?"
        r"(?=(?:in|on|into|onto|right of|left of|to the|next to|beside|behind|in front of)\b)",
        r"put \g<x> ",
    ),
    (r"\b(?:a|one) pair of (scissors)\b", r"the \1"),  # one pair of scissors is one object
    # an adverb inside a modal: "should really be", "must definitely go"
    (
        r"\b(should|must|would|could|ought to|needs to|has to|have to|is to|are to) (?:really|actually|definitely|"
        r"ideally|probably|honestly|totally|absolutely|always|ideally|preferably|also|now) ",
        r"\1 ",
    ),
    # a time the speaker gives ("by the time i come back", "before my wife gets home"): no part of the goal
    (
        r",?\s*(?:by the time|before|until|till) (?:i|we|you|they|he|she|my [a-z]+|the [a-z]+) (?:come|comes|get|gets|"
        r"arrive|arrives|return|returns|wake|wakes|am|are|is|'m|'re) (?:back|home|here|up|in)\b[^.!?;,]*",
        "",
    ),
    # what is in a receptacle, said of the receptacle: "the box already has something in it"
    (
        r"\b(the [a-z]+|it) (?:already )?(?:has|contains|holds|has got|got) "
        r"(?:something|anything|stuff|things|an object|objects|items?|an item)(?: already)? "
        r"(?:in|inside|on) (?:it|them)\b",
        r"\1 is not empty",
    ),
    (r"\b(?:something|anything|stuff)(?: is|'s) (?:already )?(?:in|inside|on) (the [a-z]+|it)\b", r"\1 is not empty"),
    (r"\bnothing(?: is|'s) (?:in|inside) (it|the [a-z]+)\b", r"\1 is empty"),
    (r"\bits (place|spot|home|proper place|right place|rightful place) is\b", r"it's \1 is"),
    (r",?\s*and (?:keep|keep on|go on) (?:holding|hold) (?:it|them|onto it|on to it)\b", ""),
    (r"\bnext 2\b", "next to"),
    # room in a receptacle is its being empty: "if there's room in the cup"
    (
        r"\bif there(?: is|'s| be) (?:enough |some |any )?(?:room|space) (?:left )?(?:in|inside|on) (the [a-z]+)\b",
        r"if \1 is empty",
    ),
    (
        r"\b(the [a-z]+) (?:has|have|has got|got) (?:nothing|no things?|no objects?|no items?) (?:in|inside|on) "
        r"(?:it|them)\b",
        r"\1 is empty",
    ),
    (r"\bnext of\b", "next to"),
    (r"\bat (?:the )?(left|right)(?: hand)?(?: side)? (?:from|of)\b", r"to the \1 of"),
    (r"\b(?:stand|be|sit) at (?:the )?(left|right) (?:side )?from\b", r"\1 of"),
    (r"\bat (?:the )?(left|right)(?: hand)? side\b", r"on the \1"),
    (r"\bmost far\b|\bmore far\b", "farthest"),
    # from the robot's point of view: farther from it is the back, nearer is the front
    (r"\b(?:the )?(?:furthest|farthest)(?: away)? from (?:you|the robot|the arm|your base)\b", "backmost"),
    (r"\b(?:the )?(?:closest|nearest) to (?:you|the robot|the arm|your base)\b", "frontmost"),
    (r"\bmost near\b|\bmore near\b|\bmost close\b", "nearest"),
    (r"\bthe more (big|large)\b", "the biggest"),
    (r"\bthe more (small|little)\b", "the smallest"),
    (r"\bsame colou?r like\b", "same colour as"),
    (r"\b(?:that is |which is )?different from the (?:others|rest|other ones)\b", "that does not belong"),
    (r"\b(that|which|what) (?:stay|stays|staying|sit|sits) (on|in|inside)\b", r"that is \2"),
    (r"(?<=[a-z]) what (?:is|are|has|have)\b", " that is"),
    (r"\bgive to me\b", "give me"),
    (r"\b(must|should|can|could|will|would) to\b", r"\1"),
    (r"^(?:is|it is|is it) possible (?:that )?(?:you|to)\s+", ""),
    (
        r"\bone on (?:the )?other\b|\bone over (?:the )?other\b|\bone on top (?:of )?(?:the )?other\b",
        "on top of each other",
    ),
    (r"\b(?:which|that) having\b", "with"),
    (r"\bwhich (?:has|have) (?:the )?(most|fewest|least)\b", r"with the \1"),
    (r"^put please\b", "please put"),
    (r"\bif (the )?([a-z]+) (empty|full)\b", r"if the \2 is \3"),
    (r"\b(?:a|one) (?:single )?(?:stack|pile|tower) of\b", "stack of"),
    (r"\bhide\b", "put"),
    (r"\bgather(?: up)?\b(?=[^.;!?]*\band (?:then )?(?:put|place|move|drop)\b)", "take"),
    (r"\bgather\b", "put"),
    (r"\bstand (it|them|the [a-z]+) (?:back )?(?:up )?(?=next|beside|in|on|behind|near)", r"put \1 "),
    (r",?\s*(?:whichever|i do not care which|i don't care which|either one|any one|either is fine)\s*$", ""),
    (r"\b(?:first|second|third|fourth|last|final|next) step\s*[:,.-]\s*", ". then "),
    (r"\bthe odd (?!one\b)([a-z]+) out\b", r"the \1 that does not belong"),
    (
        r",?\s*and (?:then )?leave (?:it|them)(?: there| alone| be| in place| where (?:it is|they are)|"
        r" (?:in|on|inside) the [a-z]+)?\s*(?=$|[.!?])",
        lambda m: (  # "put them in the basket and leave them there" ('there' already read as the basket); but
            m.group(0)  # "take the glue and leave it on the plate" places it
            if " the " in m.group(0)
            and not re.search(r"\b(?:put|place|set|move|drop|pop|stick)\b", m.string[: m.start()])
            else ""
        ),
    ),
    (r"^should there be (.+?),", r"if there is \1,"),
    # what is handed over, or called "it" after, is one thing whichever it is; what is moved, all of it
    (
        rf"\b(hand me|give me|pass me|bring me|grab|get me|fetch) whatever{_BEING} "
        r"(in|on|inside|on top of)\b",
        r"\1 the thing \2",
    ),
    (  # "whatever is on the plate, put it in the bin": all of it (the batteries' writers read it so)
        rf"^whatever{_BEING} (in|on|inside|on top of) ([a-z ]+),? (put|move|place|set) (?:it|them)\b",
        lambda m: f"{m.group(3)} {_whatever_in(m.group(2))} {m.group(1)} {m.group(2)}",
    ),
    (
        rf"\bwhatever{_BEING} (in|on|inside|on top of)\b(?= ([a-z ]+))",
        lambda m: f"{_whatever_in(m.group(2))} {m.group(1)}",
    ),
    (r"\bwhatever (?:are) (in|on|inside|on top of)\b", r"everything \1"),
    (r"^make (.+?) on top of each other\b", r"stack \1"),
    (
        r"\b(stack|pile) (them|'em|em|it) (?:all )?(?:up )?(?:again |once more )?"
        r"(?:neatly|nicely|carefully|properly|again)?(?=\s*(?:$|[.!?,;]))",
        r"\1 \2",
    ),
    (r",?\s*(?:and )?nothing (?:more|else)\s*(?=$|[.!?])", ""),
    (  # "don't put the knife in the bowl, put it in the box": the knife, in the box
        r"^(?:please |just )?(?:do not|dont|don't|never) (?:put|place|move|drop|set|leave) (?P<obj>[a-z ]+?) "
        r"(?:(?:in|into|on|onto|with|next to|beside|near|by|behind) (?:the|a|an|my) [a-z]+|out|lying around|around)"
        r",?\s+(?:but |instead |rather |just )?(?P<verb>put|place|move|drop|set) (?:it|them)\b",
        r"\g<verb> \g<obj>",
    ),
    (
        r"\bclear (the [a-z ]+?|everything|all the [a-z ]+?) (?:off|from|out of) (the [a-z]+) and "
        r"(?=put|place|move|drop)",
        r"take \1 from \2 and ",
    ),
    (
        r"^(?:can|could|would|will|might) (?P<obj>(?:the|a|an|my|your|this|that|all the|every) [a-z ]+?) "
        r"(?:go|be put|be placed|be moved|sit|stand) (?P<prep>behind|next to|beside|near|in front of|to the left of|"
        r"to the right of) ",
        r"put \g<obj> \g<prep> ",
    ),
    (r"\b(with|has|having|holding) (most|fewest|least) (?=[a-z])", r"\1 the \2 "),
    (  # "if the bowl's empty you can go ahead and put the block in the bowl": the permission is the request
        r"(?<=[a-z,])(?<!\bif)(?<!whether)(?<!\bwhen)\s+you (?:can|could|may|might)"
        r"(?: (?:go ahead and|just|always|then))?\s+"
        r"(?=(?:put|place|move|give|hand|stack|drop|set|pop)\b)",
        " ",
    ),
    (r"\bgo ahead and (?=(?:put|place|move|give|hand|stack|drop|set|pop)\b)", ""),
    (  # "if there's already something in the bowl, A, but if the bowl's empty B": the other case is "otherwise"
        r"\b(?P<head>if there(?:'s| is) (?:already )?(?:something|anything) (?:in|on) "
        r"(?P<x>it|the (?:[a-z]+ )?[a-z]+)\b"
        r"[^.;!?]+?),?\s*but if (?:the (?:[a-z]+ )?[a-z]+|it)(?:'s| is) empty,?\s*",
        r"\g<head>, otherwise ",
    ),
    (
        r"\b(?P<head>if (?P<x>the (?:[a-z]+ )?[a-z]+|it)(?:'s| is) empty\b[^.;!?]+?),?\s*but if there(?:'s| is) "
        r"(?:already )?(?:something|anything) (?:in|on) (?:it|the (?:[a-z]+ )?[a-z]+),?\s*",
        r"\g<head>, otherwise ",
    ),
    # what is said after the request and asks for nothing more: a deadline, a route, an all-right, a reason
    (r"\s+by (?:tonight|tomorrow|later|the weekend|this evening|this afternoon|lunch|dinner)\b", ""),
    (r"\s+(?:on your way|on the way|while you're at it|while you are at it)\b", ""),
    (r",?\s*and that(?:'ll| will) (?:do|be all|be it)\b", ""),
    (
        r",?\s*that(?:'d| would|'ll| will) be (?:lovely|great|nice|perfect|wonderful|brilliant|amazing|helpful|"
        r"good|fantastic|super)\b[^.;!?]*",
        "",
    ),
    (r",?\s*that(?:'d| would) be\s*(?=[.!?]|$)", ""),  # "... that'd be lovely" with the praise gone
    (r",\s*(?:well |far )?away from (?:the|a|an) [a-z ]+?(?=\s*(?:[.!?]|$))", ""),  # "in the box, well away from ..."
    (  # "put all the toys in the basket, actually leave the blocks out of it": all the toys except the blocks
        r",?\s*(?:(?:actually|but|oh|and|just),?\s+)*leave (?P<x>(?:the|all the) [a-z ]+?) out(?: of (?:it|them|that|"
        r"there|the [a-z]+))?\s*(?=[.!?]|$)",
        r" except \g<x>",
    ),
    (  # "my wish is for the blocks to be in one stack": a stack
        r"^(?:my|our|the) (?:wish|plan|idea|hope) is (?:for|that) (?P<x>(?:the|all the|all) [a-z ]+?) "
        r"(?:to be|to end up|are|be) (?:in|as) (?:one|a|a single)(?: [a-z]+)? (?:stack|pile|tower)\b",
        r"stack \g<x>",
    ),
    (r"^(?:my|our) (plan|wish|idea) is\b", r"the \1 is"),  # "my plan is for the eggplant to end up in ..."
    (  # "what i'd really like is the eggplant, handed to me"
        r"^what (?:i|we)(?:'d| would)?(?: really)? (?:like|want|need) is (?P<x>(?:the|a|an|my) [a-z ]+?),? "
        r"(?:handed|given|passed|brought) (?:over )?to me\b",
        r"give me \g<x>",
    ),
    (  # "i'd rather the eggplant went in the green bowl": where it should go
        r"\b(?:i'd|i would|we'd|we would) rather (?P<x>(?:the|a|an|my) [a-z ]+?) (?:went|were|was|be|go|sat|stayed) "
        r"(?P<p>in|into|on|onto|inside|next to|beside|behind|in front of)\b",
        r"put \g<x> \g<p>",
    ),
    (  # "everything should go back to where it was": a restore
        r"^(?:everything|it all|things|all of it) (?:should|must|needs to|has to|could) go back (?:to )?"
        r"(?:where (?:it|they) (?:was|were)|(?:its|their) (?:place|places|spot|spots))\b",
        "put everything back where it was",
    ),
    (  # "i'd like everything put back exactly where it was": a restore
        r"\b(?:i'd|i would|we'd|we would) like (?:everything|it all|things) put back(?: exactly)? where (?:it|they) "
        r"(?:was|were)\b",
        "put everything back where it was",
    ),
    (  # "in front of the basket, not behind it, in front": the relation said again after the one it is not
        r"\b(?P<rel>in front of|behind|to the left of|to the right of|next to|beside) (?P<np>the [a-z]+),\s*not "
        r"(?:in front of|behind|to the left of|to the right of|next to|beside|on|in) (?:it|that|the [a-z]+),\s*"
        r"(?:in front|behind|to the left|to the right|next to it|beside it|at the front|at the back)\s*(?=[.!?]|$)",
        r"\g<rel> \g<np>",
    ),
    (  # "the kids left toys everywhere again", "my daughter left her toys all over": 'left' the verb, not the side
        r"\b(?P<s>kids|children|someone|somebody|he|she|they|i|we|you|who|(?:the|my|our|his|her|their) [a-z]+)"
        r"(?P<aux> (?:has|have|had|just|already|always))* left (?=(?:the|a|an|some|all|my|his|her|their|our|its|your|"
        r"this|that|these|those|everything|stuff|things|it|them)\b|[a-z]+(?: [a-z]+)? (?:everywhere|around|lying|out|"
        r"behind|there|here|again|on the|in the)\b)",
        r"\g<s> dropped ",
    ),
    (  # "if the bowl is empty, put it in the basket; if not, leave it": nothing to do otherwise
        r"\s*[,;]?\s*(?:and )?(?:otherwise|if not|else|or else|if it is not|if it isn't)[,]?\s*(?:just )?"
        r"(?:leave|keep) (?:it|them|that|this)(?: alone| be| there| as it is| as they are| where (?:it|they) "
        r"(?:is|are))?\s*(?=[.!?]|$)",
        "",
    ),
    (r"\b(in front of|to the left of|to the right of|on top of|next to),\s+(?=(?:the|a|an|my)\b)", r"\1 "),
    (  # "put all the toys in the box - well, all except the elephant": the toys but the elephant
        r"\s*(?:[,.;]|\s-)\s*(?:well|ok|okay|hmm+|actually),?\s+all (?=(?:except|but|apart from|other than|besides)\b)",
        " ",
    ),
    (r"\b(them|those|these) all(?: together)?\b", r"\1"),  # "stack them all together"
    # "take everything off it, put it all in", "... and put all of it in the basket"
    # texting: "put the bottle n front of the basket" (its "n" read as "and")
    (r"\b((?:put|place|move|set) (?:the|a|an|my) [a-z]+) (?:n|and) (front|back) of\b", r"\1 in \2 of"),
    # "put the glue in the box but not the tape": not the tape in the box either, which asks nothing more
    (
        r"^(?P<head>(?:put|place|move|set|drop) (?:the|a|an|my) [a-z]+ (?:in|into|on|onto) (?:the|a|an|my) [a-z]+),? "
        r"but not (?:the|a|an|my) (?P<z>[a-z]+)\s*(?=[.!?]|$)",
        lambda m: m.group(0) if _is_container(lexicon.singular(m.group("z"))) else m.group("head"),
    ),
    # "find it and pick it up": the hidden thing, fetched
    (
        r"\bfind (it|them) and (?:pick|grab|take|get|fetch|hand|give|bring)(?: me)? (?:it|them)(?: up| out)?"
        r"(?: to me| over| for me)?\b",
        r"get \1",
    ),
    # "im hungry give me a snack", "cant find the glue can u get it for me": the statement, then the request
    (
        r"^(?:i am|i'm|im) (?:so |really |very )?(?:hungry|starving|thirsty|tired|bored|cold|late),?\s+"
        r"(?=(?:please |can you |could you )?(?:give|hand|pass|get|grab|put|fetch|bring)\b)",
        "",
    ),
    (
        r"^(?P<s>(?:i )?(?:can not|cannot|can't|cant) find (?:the|my) [a-z ]+?),?\s+"
        r"(?=(?:please |can you |could you )?(?:get|grab|fetch|find|bring|give|hand|pass)\b)",
        r"\g<s>. ",
    ),
    # "put the doll in a bowl or in the basket": one destination of either kind
    (
        r"\b(?P<p>in|into|on|onto) (?P<a>(?:the|a|an|my) [a-z]+) or (?:in |into |on |onto )"
        r"(?P<b>(?:the|a|an|my) [a-z]+)\b",
        r"\g<p> \g<a> or \g<b>",
    ),
    # "something from the craft supplies": one of them
    (
        r"\b(?:something|anything|one thing|an item|a thing) (?:from|out of|among) "
        r"(?=(?:the|my|your) [a-z]+ (?:supplies|things|stuff|items|objects|toys|tools)\b)",
        "one of ",
    ),
    (r"\b(?:to |in |into )?(?:a |the )?(?:position|place|spot|location) (?:adjacent|next|close) to\b", "next to"),
    (r"\badjacent to\b", "next to"),
    # "give me the glue, or if there isn't any, the tape": the glue if there is some, else the tape
    (
        r"^(?P<verb>give me|hand me|pass me|get me|bring me|grab|fetch) (?P<a>(?:the|a|an|some) (?:[a-z]+ )?[a-z]+),? "
        r"or,? if there (?:is not|isn't|is no|are not|aren't|are no)(?: any| one)?(?: of (?:it|them))?,? "
        r"(?P<b>(?:the|a|an|some) (?:[a-z]+ )?[a-z]+)\s*(?=[.!?]|$)",
        r"if there is \g<a>, \g<verb> \g<a>; otherwise, \g<verb> \g<b>",
    ),
    # "put the glue in the cup... actually the basket is better": a correction of where, said as a judgement
    (
        r"\b(?P<mark>actually|no|sorry|wait|hmm+|on second thought|scratch that),?\s+(?P<np>the [a-z ]+?) "
        r"(?:is|would be|'s|might be) "
        r"(?:better|best|nicer|safer|a better (?:place|spot|idea))\s*(?=[.!?]|$)",
        r"\g<mark>, \g<np>",
    ),
    # a reason after the request: "..., it saves space", "..., that keeps the table clear"
    (
        r",\s*(?:it|that|this) (?:usually |always |really |just |will |should |would )?(?:saves?|makes?|keeps?|frees?|"
        r"helps?|gives?)\b[^,.;!?]*(?=[.;!?]|$)",
        "",
    ),
    (
        r"\b(put|place|move|set|drop|stick|pop|stack) (?:it all|all of it|all of that|all of this|all of those|"
        r"all of these)\b",
        r"\1 them",
    ),
    (r"\bexcept(?:[,\s]+(?:hmm+|um+|uh+|er+|well|i mean))*[,\s]+except\b", "except"),  # "except, hmm, leave X out"
    (  # "in the cup or the bowl, whichever one is empty": the empty one of them
        r"\b(?:the|a|an) (?P<a>[a-z]+) or (?:the |a |an )?(?P<b>[a-z]+),? whichever(?: one)?(?: of them| of the two)? "
        r"(?:is|'s) (?:empty|free|clear)\b",
        r"the empty \g<a> or the empty \g<b>",
    ),
    (  # "my little one is scared of the elephant": a child, not the elephant's size
        r"\b(?:my|our|his|her|their) little (?:ones?|guy|girl|boy)\b",
        "my child",
    ),
    (  # "the little one keeps chewing on the tape": the child, said doing what children do
        r"\bthe little (?:ones?|guy|girl|boy) (?=(?:always |often |still )?(?:keeps|keep|wants|likes|loves|hates|cries|"
        r"chews|bites|plays|grabs|might|could|will|can't|cannot|is scared|is afraid|gets|tries|has been)\b)",
        "the child ",
    ),
    (  # "put the banana on it, and the eggplant too": the same destination again
        r"\b(?P<head>(?:put|place|set|move|drop|pop) (?:(?:the|a|an|my) [a-z ]+?|it|them) (?P<rest>(?:in|on|into|onto|"
        r"inside) (?:it|them|the [a-z ]+?))),?\s*(?:and\s+)+(?P<b>(?:the|a|an|my) [a-z]+) (?:too|as well|also)\s*"
        r"(?=[.!?]|$)",
        r"\g<head>, then put \g<b> \g<rest>",
    ),
    (  # "hand me something that can fix it, the glue will do": the glue
        r"\b(?P<v>hand|give|pass|bring) me (?:something|anything)[^,.;!?]*,\s*(?P<x>(?:the|a|an) [a-z]+) "
        r"(?:will|would|should) do\b",
        r"\g<v> me \g<x>",
    ),
    (r",?\s*if you (?:have|'ve got|got|get) a (?:sec|second|minute|moment|mo)\b", ""),  # "..., if you have a sec"
    (  # "only if it's easy for you, pop the glue ...": politeness, no condition on the scene
        r",?\s*(?:only )?if (?:it's|it is) (?:easy|ok|okay|no trouble|not too much trouble|convenient)"
        r"(?: for you)?\s*,?",
        "",
    ),
    (  # "the tape should be on the plate, and the glue should be in the bowl": two statements, two requests
        r",\s*and (?=(?:the|a|an|my) [a-z ]+? (?:should|must|needs to|has to|ought to) (?:be|go)\b)",
        ". ",
    ),
    (r"\b(?:i'd|i would|we'd|we would) (?:love|like) it if\b", "it would be lovely if"),
    (  # "stack the boxes in one pile": the stack
        r"\b(stack|pile up|pile) (?P<x>[^.;!?]+?) (?:in|into) (?:one|a|a single)(?: neat| tall| big| little)? "
        r"(?:pile|stack|tower)\b",
        r"\1 \g<x>",
    ),
    (r"\bline up (?=(?:the|a|an|my) )", "put "),  # "line up the bunny beside the elephant"
    (  # "why's the tape on the plate?? put it in the box": the question says where it is, it asks for nothing
        r"^(?:why|how come)(?:'s| is|s)? (?P<np>(?:the|my|a) [a-z ]+?) (?P<rest>(?:on|in|under|next to|by|behind|"
        r"inside) (?:the|a|my) [a-z ]+?)\s*\?+",
        r"\g<np> is \g<rest>.",
    ),
    (  # "leave the mouse alone and put the tape in the box": what stays needs no step
        r"\bleave (?:the|a|an|my) [a-z ]+? (?:alone|be|where (?:it is|they are)|in place|there) and (?=(?:put|place|"
        r"move|set|give|hand|stack)\b)",
        lambda m: (  # but "leave the knife alone and put everything else ...": what "else" leaves out
            m.group(0)
            if re.search(r"\b(?:other|else|rest|remaining)\b", re.split(r"[.!?;]", m.string[m.end() :])[0])
            else ""
        ),
    ),
    (  # "put a banana in the basket, and if there's an eggplant, put it in too": a step, then a condition's own
        r",\s*(?:and|and then|then) (?=if [^,]+,\s*(?:put|place|give|hand|stack|move|drop|pop)\b)",
        ". ",
    ),
    (  # "all the toys in the hamper except the blocks, those go in the box": the exception placed after
        r"\bexcept (?P<x>(?:the|all the) [a-z ]+?),\s*(?:those|they|these|which|them) (?:go|belong|should go|can go|"
        r"need to go|have to go) (?P<p>in|into|on|onto|inside) (?P<d>(?:the|a) [a-z ]+?)(?=\s*(?:[.!?;]|$))",
        r"except \g<x>. then put \g<x> \g<p> \g<d>",
    ),
    (
        r",?\s*(?:i want|i'd like|i would like|i need) (?:it|them) in my hands?\b",
        "",
    ),  # "i need the mouse, i want it in my hand"
    (  # "the bleach really ought to sit ...": the adverb before the modal says nothing of where
        r"(?<=[a-z]) (?:really|honestly|definitely|probably|truly|actually) (?=(?:ought to|should|must|needs to|has to|"
        r"would|will|belongs|goes)\b)",
        " ",
    ),
    (  # "i'd love to see the green blocks in one tall stack"
        r"\b(?:i'd|i would|we'd|we would) (?:love|like) to see (?P<x>(?:the|all the|all) [a-z ]+?) in "
        r"(?:one|a|a single)(?: [a-z]+)? (?:stack|pile|tower)\b",
        r"stack \g<x>",
    ),
    (  # "the eggplant doesn't belong on the plate, it belongs in the bowl": where it does
        r"^(?P<x>(?:the|a|an|my) [a-z ]+?) (?:doesn't|does not|don't|do not|shouldn't|should not) (?:belong|go|sit|be) "
        r"(?:on|in|near|next to|beside|by) (?:the|a|an) [a-z ]+?,\s*(?:it|they) "
        r"(?:belongs?|goes|go|should go|should be) "
        r"(?=(?:in|into|on|onto|inside|next to|beside|behind|in front of)\b)",
        r"put \g<x> ",
    ),
    (r",?\s*and leave everything else (?:where it is|as it is|alone|untouched|in place)\s*(?=[.!?]|$)", ""),
    (  # "the banana in it rather than in the white one", "in the basket than on the plate": where it is not to go
        r"\s*,?\s*(?:rather than|instead of|and not|but not|than) (?:anywhere )?"
        r"(?:in|on|into|onto|inside|next to|beside|near|by) (?:the|a|an) "
        r"[a-z ]+?(?=[.!?,;]|$)",
        "",
    ),
    (
        # "everything from the bowl into the basket, all of it"
        r"(?:,\s*|\s+)(?:please |pls )?all of (?:it|them)\b\s*(?=,|[.!?]|$)",
        lambda m: "" if re.search(r"\b(?:everything|all|every)\b", m.string[: m.start()]) else m.group(0),
    ),
    (  # "bleach in the box please, it's too close to the banana": a reason, not where it goes
        r"\s*,?\s*(?:because |as |since |cause |cuz |coz )?(?:it is|it's|its|they are|they're|theyre) (?:too|so|way "
        r"too|really|very|a bit|kind of|much too) (?:close|near|far|much)\b[^.;!?]*",
        "",
    ),
    (r"\b(stack|pile up|pile) ([^.;!?]+?) back (?:up|together)\b", r"\1 \2"),  # "stack the blocks back up"
    (  # "put the banana in the bowl instead, the one on the right": the right bowl
        r"\bthe (?P<n>[a-z]+)(?P<mid>(?: instead| please| too)?)\s*,\s*the one (?:on the |to the )?(?P<side>left|right)"
        r"(?: side| hand side)?\s*(?=[.!?]|$)",
        lambda m: (
            f"the {m.group('side')} {m.group('n')}{m.group('mid')}" if _names_an_object(m.group("n")) else m.group(0)
        ),
    ),
    (  # "put the knife left of the plate - other side, sorry": right of the plate
        r"\b(?P<side>left|right|in front of|behind)\b(?P<mid>[^.!?]*?)\s*(?:[-;.!]\s*|,\s*(?=(?:no|sorry|oops|wait)\b))"
        r"(?:(?:no|sorry|oops|wait),?\s*)*(?:the )?other side\b(?:\s*,?\s*(?:sorry|please|i mean|thanks))*",
        lambda m: (
            {"left": "right", "right": "left", "in front of": "behind", "behind": "in front of"}[m.group("side")]
            + m.group("mid")
        ),
    ),
    (  # "the yellow block on the red block, no, other way round: red on yellow": the red one on the yellow one
        r"[,;.-]?\s*(?:no,?\s*)?(?:the )?other way (?:a)?round\s*[:,-]\s*(?:(?:put|place|move) )?(?P<a>[a-z]+) "
        r"(?P<p>on top of|onto|on|into|in) (?P<b>[a-z]+)(?=\s*(?:[.!?]|$))",
        lambda m: (
            f", no, put the {m.group('a')} one {m.group('p')} the {m.group('b')} one"
            if _attribute_types(m.group("a")) and _attribute_types(m.group("b"))
            else m.group(0)
        ),
    ),
    (  # "the red block in the blue bowl, no, the other way round: the blue block in the red bowl"
        r"[,;.-]?\s*(?:no,?\s*)?(?:the )?other way (?:a)?round\s*[:,-]\s*(?:(?:put|place|move) )?(?=(?:the|a|an)\b)",
        ", no, put ",
    ),
    (  # "the other way round" of two placements: each object where the other was to go (the parser's to decide)
        r"[,;.-]?\s*(?:no,?\s*)?(?:the other way (?:a)?round|other way (?:a)?round|"
        r"swap (?:those|them|these|the two|that)(?: round| around)?)\b[:,.]?",
        ". reverse the placements. ",
    ),
    (
        r"[,;.-]?\s*(?:no,?\s*)?(?:reverse that|in the opposite order|in reverse order|reverse the order|"
        r"swap the order)\b[:,.]?",
        ". reverse the order. ",
    ),
)


_MARKS = (
    r"(?:(?:hmm+|oh|um+|uh+|er+|wait|no|nope|sorry|actually|oops|scratch that|my bad|on second thoughts?)"
    r"\s*[,.!-]*\s*)+"
)
# "put the elephant on the plate. oh wait, it won't fit. put it in the basket": the later request replaces it
_NEXT_SENTENCE_REDO = re.compile(
    r"(?P<prev>[^.!?]+)[.!?]+\s+(?:oh,? |hmm,? |um,? )?"
    r"(?:wait|no|sorry|actually|oops|scratch that|on second thoughts?)\b[^.!?]*[.!?]+\s+"
    r"(?P<next>(?:put|place|move|set|drop) (?:it|them)\b[^.!?]*)"
)
# "put the yellow cup on the plate. no not yellow, orange.": a colour or size taken back in the next sentence
_NEXT_SENTENCE_ATTRIBUTE = re.compile(
    r"(?P<prev>[^.!?]+)[.!?]+\s+(?:(?:no|nope|sorry|oops|wait|actually|oh),?\s+)*not (?:the )?(?P<a>[a-z]+),?\s+"
    r"(?:the )?(?P<b>[a-z]+)(?: one)?\s*(?=[.!?]|$)"
)


def _attribute_corrected(m: re.Match) -> str:
    lex = lexicon.load()
    a, b, prev = m.group("a"), m.group("b"), m.group("prev")
    same_sort = (a in lex.colours and b in lex.colours) or (a in lex.sizes and b in lex.sizes)
    said = list(re.finditer(rf"\b{a}\b", prev))
    if not same_sort or not said:
        return m.group(0)
    last = said[-1]
    return prev[: last.start()] + b + prev[last.end() :]


_NEXT_SENTENCE_NOT = re.compile(  # "stack the bowls. (oh,) not the bowls, the cups."
    rf"(?P<prev>[^.!?]+)[.!?]+\s+(?:{_MARKS})?not (?P<x>{_NP}|[a-z]+),\s*(?P<y>{_NP}(?: (?:next to|beside|near|behind|"
    rf"in front of) {_NP})?)"
    r"\s*(?=[.!?]|$)"
)
_NEXT_SENTENCE_NOT_THAT = re.compile(  # "knife to the left of the plate. correction: scissors, not knife."
    r"(?P<prev>[^.!?]+)[.!?]+\s+(?:correction|sorry|oops|"
    r"wait)[:,]?\s*(?P<y>[a-z]+),? not (?:the )?(?P<x>[a-z]+)\s*(?=[.!?]|$)"
)
_SED = re.compile(r"(?P<prev>[^.!?]+)[.!?]*\s+s/(?P<x>[a-z ]+)/(?P<y>[a-z ]+)/?\s*(?=[.!?]|$)")  # "... s/box/basket/"
_NEXT_SENTENCE_TYPO = re.compile(  # "put the knife in the basket. sorry, typo, box."
    r"(?P<prev>[^.!?]+)[.!?]+\s+(?:sorry|oops|typo|my bad)[, ]+(?:typo[, ]+)?(?:i meant |"
    r"i mean )?(?P<y>[a-z]+)\s*(?=[.!?]|$)"
)
_NEXT_SENTENCE_I_MEANT = re.compile(  # "grab the bunny. the elephant, i meant the elephant."
    rf"(?P<prev>[^.!?]+)[.!?]+\s+(?:no,? )?(?P<y>{_NP}),\s*(?:i mean|i meant|sorry)(?: (?P=y))?\s*(?=[.!?]|$)"
)
_NEXT_SENTENCE_CORRECTION = re.compile(
    rf"(?P<prev>[^.!?]+)[.!?]+\s+{_MARKS}(?:not (?P<x>{_NP}),\s*)?(?P<y>(?:{_CORRECTED_PREP} )?(?:{_NP}|it|them))"
    r"(?:,?\s*(?:after all|instead|then|please|i mean|i meant))?\s*(?=[.!?]|$)"
)
# "grab the bottle. sorry, wrong thing: grab the cup", "put the glue behind the tape. wait, i said it wrong: the tape
# behind the glue", "put the yellow block on the plate. sorry, typo, the yellow doll": the sentence redone
_REDO_MARKS = (
    r"(?:(?:oh|hmm+|um+|uh+|er+|wait|no|nope|sorry|actually|oops|typo|scratch that|my bad|my mistake|correction|"
    r"hold on|hang on|"
    r"wrong (?:thing|one|object|way round|way around)|i said (?:it|that) wrong|i got (?:it|that) wrong|"
    r"(?:that is|that was|that's) wrong|let me (?:rephrase|try again|say (?:it|that) again)|i meant to say)"
    r"\s*[,.!:;-]*\s*)+"
)
_NEXT_SENTENCE_REDONE = re.compile(rf"(?P<prev>[^.!?]+)[.!?]+\s+{_REDO_MARKS}(?P<y>[^.!?]+?)\s*(?=[.!?]|$)")


def _redone(m: re.Match) -> str:
    prev, y = m.group("prev"), m.group("y").strip()
    lex = lexicon.load()
    verbs = f"(?:{lex.verb_pattern('hold', 'place', 'stack')}|give|hand|pass|bring)"
    if re.match(rf"(?:please |just )?{verbs}\b", y) and not re.search(r"\b(?:it|them|that|this)\b", y):
        return y  # a whole request: it replaces the one before (with "it" it also names what it corrects)
    verb = re.match(rf"\s*(?:please |just )?(?P<v>{verbs})\b", prev)
    said = re.match(rf"(?P<a>{_NP}) {_CORRECTED_PREP} (?P<b>{_NP})(?=\s*(?:,|\band\b|\bthen\b|$))", y)
    if verb and said and _names_an_object(said.group("a")) and _names_an_object(said.group("b")):
        return f"{verb.group('v')} {y}"  # the object and the place said again (not "the one on the right")
    if re.fullmatch(_NP, y) and _names_an_object(y):
        return f"{prev}, no, {y}"  # one phrase: the phrase-level correction
    said, _, aside = y.partition(",")
    asked, before = _request(said.strip()), _request(prev.strip())
    moved = re.match(rf"(?:please |just )?{verbs} (?P<obj>.+?) {_PREP} ", before)
    again = re.match(rf"(?P<v>{verbs}) (?:it|him|her|them) (?P<rest>{_PREP} .+)$", asked)
    if moved and again and _names_an_object(moved.group("obj")):
        # "the elephant goes in the box! no no no, he goes in the basket, the box is scary": the basket
        return f"{again.group('v')} {moved.group('obj')} {again.group('rest')}{',' + aside if aside else ''}"
    return m.group(0)


# "the yellow cup, the big yellow cup, ...": the second phrase says the first again, more exactly
_REFINED = re.compile(
    r"\b(?P<a>the (?:[a-z]+ ){0,2}(?P<n>[a-z]+)),\s*(?P<b>the (?:[a-z]+ ){1,3}(?P=n))\b(?!,? (?:and|or)\b|, the\b)"
)


def _refined(m: re.Match) -> str:
    a, b = m.group("a").split(), m.group("b").split()
    return m.group("b") if set(a) < set(b) else m.group(0)


_TRAILING_I_MEAN = re.compile(
    rf"\s*[,-]+\s*(?P<q>(?:{_CORRECTED_PREP}) [^,.!?]+?),?\s*(?:i mean|i meant)\s*(?=[.!?]|$)"
)
_ORDER_CORRECTION = re.compile(
    rf"\s*[,;.!-]+\s*{_MARKS}(?:(?:do|put|move|place) )?(?P<x>(?:the )?[a-z]+)"
    r"(?: one)?(?: (?:goes|should go|needs to go|comes|has to go|"
    r"must go))? first(?:,? then (?:the )?[a-z]+)?\s*(?=[.!?]|$)"
)
_APPOSED_NOT = re.compile(
    rf"\b(?P<np>(?:the|a|an|my) (?:[a-z]+ ){{0,2}}?(?P<head>[a-z]+)), not {_NP},\s*"
    r"(?=(?:in|into|on|onto|inside|next to|beside|behind|in front of|to the|under|near|on top of)\b)"
)
_DESTINATION_NOT = re.compile(
    rf"(?P<dest>\b(?:in|into|on|onto|inside) {_NP}),? (?:and )?(?:not|rather than|instead of) "
    rf"(?:(?:in|on|into|onto) )?(?:the|a|an|my) (?:[a-z]+ ){{0,2}}?(?P<x>[a-z]+)\b(?=\s*(?:$|[.!?;,]))"
)


_NOT_THIS_BUT = re.compile(
    rf",\s*(?:(?:no|sorry|wait|i mean),?\s*)?not (?P<x>(?:{_CORRECTED_PREP} )?{_NP}|[a-z]+),\s*"
    rf"(?P<y>(?:{_CORRECTED_PREP} )?{_NP})"
    r"(?=\s*(?:$|[.!?;,]))"
)


def _not_that(m: re.Match) -> str:
    """ "knife to the left of the plate. correction: scissors, not knife.": the word it is not, in the sentence
    before, replaced (its last mention); else the correction of that sentence's last object."""
    x, y, prev = m.group("x"), m.group("y"), m.group("prev")
    if not _names_an_object(y):
        return m.group(0)
    said = list(re.finditer(rf"\b{re.escape(x)}\b", prev))
    if said:
        return prev[: said[-1].start()] + y + prev[said[-1].end() :]
    return f"{prev}, no, the {y}"


# "put the glue in the box, then stack the cups. wait, stack the cups first": a step said again with "first" moves it
_STEP_FIRST_AFTER_ALL = re.compile(
    r"(?P<prev>[^.!?]*\b(?P<step>[a-z]+ (?P<np>(?:the|a|an|my) [a-z]+(?: [a-z]+)?))\b[^.!?]*)[.!?]\s+"
    r"(?:(?:oh|hmm+|um+),?\s+)?(?:wait|no|actually|sorry|oops)\b,?\s*(?P=step) first\s*(?=[.!?]|$)"
)


def _corrections_said_apart(text: str) -> str:
    """Corrections the phrase-level pass cannot see, as the phrase-level corrections they are: one said in the
    next sentence ("stack the cups. wait, not the cups, the bowls", "... hmm, no, the bunny after all"), an
    "i mean" after the corrected phrase ("behind the bowl - in front of it, i mean"), a change of order ("...,
    then the banana - no, the banana goes first": a sentence "do the banana first"), an object named and then
    one it is not ("the elephant, not the bunny, in the box") and a destination and one it is not ("in the box
    not the basket", "in the bowl instead of the basket")."""
    text = _STEP_FIRST_AFTER_ALL.sub(lambda m: f"{m.group('prev')}. do {m.group('np')} first", text)
    text = _NEXT_SENTENCE_REDO.sub(lambda m: f"{m.group('prev')}, no, {m.group('next')}", text)
    text = _NEXT_SENTENCE_I_MEANT.sub(lambda m: f"{m.group('prev')}, no, {m.group('y')}", text)
    text = _NEXT_SENTENCE_NOT.sub(lambda m: f"{m.group('prev')}, no, {m.group('y')}", text)
    text = _NEXT_SENTENCE_NOT_THAT.sub(_not_that, text)
    text = _SED.sub(
        lambda m: re.sub(
            rf"\b{re.escape(m.group('x'))}\b(?!.*\b{re.escape(m.group('x'))}\b)", m.group("y"), m.group("prev")
        ),
        text,
    )
    text = _NEXT_SENTENCE_TYPO.sub(
        lambda m: f"{m.group('prev')}, no, the {m.group('y')}" if _names_an_object(m.group("y")) else m.group(0), text
    )
    text = _NEXT_SENTENCE_CORRECTION.sub(lambda m: f"{m.group('prev')}, no, {m.group('y')}", text)
    text = _NEXT_SENTENCE_ATTRIBUTE.sub(_attribute_corrected, text)
    # "hand me the tape, not the glue, the tape", "in the box, eh, not in the box, on the box": what it is
    text = _NOT_THIS_BUT.sub(
        lambda m: (
            f", no, {m.group('y')}"
            if bool(re.match(_CORRECTED_PREP, m.group("x"))) == bool(re.match(_CORRECTED_PREP, m.group("y")))
            else m.group(0)
        ),
        text,
    )
    text = _NEXT_SENTENCE_REDONE.sub(_redone, text)
    text = _REFINED.sub(_refined, text)
    text = _TRAILING_I_MEAN.sub(lambda m: f", i mean {m.group('q')}", text)
    text = _ORDER_CORRECTION.sub(lambda m: f". do {m.group('x')} first", text)
    text = _APPOSED_NOT.sub(
        lambda m: m.group(0) if lexicon.singular(m.group("head")) != m.group("head") else f"{m.group('np')} ", text
    )
    return _DESTINATION_NOT.sub(  # "in the blue cup instead of the green one": the blue cup
        lambda m: (
            m.group("dest") if m.group("x") == "one" or _is_container(lexicon.singular(m.group("x"))) else m.group(0)
        ),
        text,
    )


# compiled once (more patterns than the `re` module caches: a call per pattern would recompile them every time)
_COMPILED_NORMALISE = tuple((re.compile(pattern), repl) for pattern, repl in _NORMALISE)


_THERE = re.compile(
    r"\b(?P<head>(?:put|move|place|set|drop|stick|pop|leave|tuck|store|keep|bring) (?:it|them|her|him|this|that|"
    r"(?:the|a|an|my) [a-z ]+?)) (?:(?P<prep>in|into|on|onto|inside) )?there\b(?! (?:is|are|was|were)\b)(?!')"
)
_PLACE_SAID = re.compile(
    rf"\b(?P<prep>{_CORRECTED_PREP}|out of|off of|off|from) (?P<np>{_NP}(?: (?:next to|beside|near|by) the [a-z]+|"
    r" (?:that|which) (?:matches|is|has)\b[^,;.!?]*)?)"  # "the bowl that matches its colour, so move it there"
)


def _there_named(text: str) -> str:
    """ "the tape belongs in the basket, so put it there", "clear the knife out of the bowl and put the banana in
    there": "there" is the last place named before it (the inside of what something was taken out of)."""

    def named(m: re.Match) -> str:
        places = [p for p in _PLACE_SAID.finditer(text, 0, m.start()) if _names_an_object(p.group("np"))]
        if not places or re.search(
            r"\b(?:actually|sorry|no|wait|scratch that|i mean)\b", text[places[-1].end() : m.start()]
        ):
            return m.group(0)  # a correction between them says where "there" is
        last = places[-1]
        prep = m.group("prep") or {"out of": "in", "from": "in", "off": "on", "off of": "on"}.get(
            last.group("prep"), last.group("prep")
        )
        return f"{m.group('head')} {prep} {last.group('np')}"

    return _THERE.sub(named, text)


_CONTENTS_OF_IT = re.compile(
    r"\b(?P<what>(?:take|put|move|clear|remove|get|place|grab|lift|set|drop|pick up) (?:everything|all the things|"
    r"all the stuff|the stuff|the things|whatever is)(?: that is| that's| which is)?|"
    # "put the doll that's sitting on it in the basket"
    r"(?:put|move|place|take|grab|give me|hand me) the [a-z]+ (?:that is|that's|which is|that are|which are)"
    r"(?: sitting| lying| standing| resting)?) "
    r"(?P<prep>on|off|off of|in|inside|out of|from) it\b"
)
_OBJECT_SAID = re.compile(rf"\b(?P<np>{_NP})")


def _contents_named(text: str) -> str:
    """ "clear the plate, put everything on it in the basket", "the plate needs clearing, so take everything off it":
    "it" of what is on or in it is the last object named before it."""

    def named(m: re.Match) -> str:
        said = [  # a receptacle: what things are on or in ("the plate is for the food, ... sitting on it": the plate)
            n.group("np")
            for n in _OBJECT_SAID.finditer(text, 0, m.start())
            if any(_is_container(lexicon.singular(w)) is not None for w in n.group("np").split())
        ]
        return f"{m.group('what')} {m.group('prep')} {said[-1]}" if said else m.group(0)

    return _CONTENTS_OF_IT.sub(named, text)


_PUT_INTO = r"(?P<put>(?:put|place|move|set|drop|stick|pop) [a-z ]+? (?:in|into|on|onto|inside) (?P<y>the [a-z]+))"
_TAKE_OUT = r"(?:take|clear|remove|get|lift|empty)"
_OUT_OF = r"(?:out of|off of|off|from|away from)"
_KEEP_OUT_SAID = (
    # "take the knife from the bowl and put the banana in the bowl": the banana in the bowl, the knife out of it
    re.compile(
        rf"\b{_TAKE_OUT} (?P<x>[a-z ]+?) {_OUT_OF} (?P<from>the [a-z]+),? (?:and |then |and then )+"
        r"(?P<put>(?:put|place|move|set|drop|stick|pop) [a-z ]+? (?:in|into|on|onto|inside) "
        r"(?P<y>the [a-z]+|it|there))\b"
    ),
    # "put the banana in the bowl, but first take out anything sharp that's in there"
    re.compile(
        rf"{_PUT_INTO},? (?:but |and )?(?:first )?{_TAKE_OUT} out (?P<x>[a-z ]+?) (?:that is |that's |which is )?"
        r"(?:in|inside|on) (?P<from>it|there|the [a-z]+)(?: first)?\b"
    ),
    # "put the scissors in the box, but take the knife out of the box first", "..., and clear any food out of it first"
    re.compile(
        rf"{_PUT_INTO},? (?:but |and )?(?:first )?{_TAKE_OUT} (?P<x>[a-z ]+?) (?:out|{_OUT_OF}) "
        r"(?P<from>it|there|the [a-z]+|that [a-z]+)"
        r"(?: first| beforehand| before that)?\b"
    ),
    # "put the doll in the box after clearing anything sharp out of the box"
    re.compile(
        rf"{_PUT_INTO},? (?:but )?(?:only )?(?:after|once) (?:you have |you've |you |having )?"
        r"(?:clearing|clear|cleared|removing|remove|removed|taking|take|taken|getting|get|got) (?P<x>[a-z ]+?) "
        r"(?:out|out of|off of|off|from|"
        r"away from) (?P<from>it|there|the [a-z]+)\b"
    ),
    # "put the cup on the plate, and make sure nothing sharp is left on the plate"
    re.compile(
        rf"{_PUT_INTO},? (?:and |but )?make sure (?:that )?(?:there (?:is|are) )?(?:nothing|no) (?P<x>[a-z]+)"
        r"(?: things?| stuff)? (?:is |are )?(?:left |stays? |remains? )?(?:in|on|inside|on top of) "
        r"(?P<from>it|there|the [a-z]+)(?: with it)?\b"
    ),
    # "move the knife into the box and make sure the bleach isn't in there with it"
    re.compile(
        rf"{_PUT_INTO},? (?:and |but )?make sure (?P<x>{_NP}) (?:is not|isn't|are not|aren't) (?:in|on|inside) "
        r"(?P<from>it|there|the [a-z]+)(?: with it)?\b"
    ),
    # "put the banana in the bowl; if the knife is in there, take it out first"
    re.compile(
        rf"{_PUT_INTO}\s*[;,.]?\s*if (?P<x>{_NP}) is (?:in|on|inside) (?P<from>there|it|the [a-z]+),? {_TAKE_OUT} "
        r"(?:it|them) (?:out|off)(?: first)?\b"
    ),
    # "put the banana in the bowl, and if there's anything toxic in it, take that out first"
    re.compile(
        rf"{_PUT_INTO},? (?:and |but )?if there(?:'s| is) (?:anything|something) (?P<x>[a-z]+) (?:in|on|inside) "
        rf"(?P<from>it|there|the [a-z]+),? {_TAKE_OUT} (?:it|that|them) (?:out|off)(?: of (?:it|there|the [a-z]+))?"
        r"(?: first)?\b"
    ),
    # "put the doll in the cup; if the cup is not empty, take it out first"
    re.compile(
        rf"{_PUT_INTO}\s*[;,.]?\s*if (?P<from>it|the [a-z]+) is not empty,? {_TAKE_OUT} (?:it|them|that|whatever is "
        r"(?:in|on) it) (?:out|off)(?: first)?(?P<x>)\b"
    ),
)


def _keep_out_said(text: str) -> str:
    """What must not stay where something goes, said as a clearing ("take the knife out of the box first", "make
    sure nothing sharp is left on the plate", "if something's in the cup, take it out first"): the placement with
    a keep-out the grammar reads ("put X in Y, keep Z out of it")."""
    for pattern in _KEEP_OUT_SAID:
        m = pattern.search(text)
        if m is None:
            continue
        said_from = re.sub(r"^that ", "the ", m.group("from"))
        if said_from not in ("it", "there", m.group("y")) and m.group("y") not in ("it", "there"):
            continue
        x = re.sub(r"^anything\b", "everything", m.group("x").strip())
        if not x:
            x = "everything"  # whatever is in it
        elif not re.match(r"(?:the|a|an|any|all|every|everything|my)\b", x):
            x = f"everything {x}"  # "nothing sharp": everything sharp
        x = re.sub(r"^any\b", "all the", x)
        put = m.group("put")
        if m.group("y") in ("it", "there"):  # "clear the toys off the plate and put the eggplant on it"
            put = put[: m.start("y") - m.start("put")] + m.group("from")
        return text[: m.start()] + f"{put}, keep {x} out of it" + text[m.end() :]
    return text


_ONE = re.compile(r"\b(?P<det>the|a|an) (?P<adj>[a-z]+) (?P<ones>ones?)\b(?! of)")
_PLACING_PREP = frozenset("in into inside on onto under underneath to".split())  # "next to the green one": a peer
_NP_WORDS = frozenset("the a an my your two both all every each some any".split())


# a statement that something got into a container ("the bunny fell in the bowl again")
_FELL_IN = re.compile(
    r"(?:^|(?<=[.!?;] ))(?:[a-z]+,\s*)?(?P<x>the [a-z]+) (?:fell|has fallen|rolled|slid|dropped|tipped|tumbled|"
    r"ended up|got|went|"
    r"is stuck|keeps falling)(?: back)? (?:in|into|inside) (?P<y>the [a-z]+)\b"
)
_BARE_ONE = re.compile(
    r"\b(?P<verb>put|place|move|set|drop|stick|pop) one\b(?= (?:in|into|inside|on|onto|beside|next to|near|by|behind|"
    r"in front of|to the)\b)"
)


def _bare_one_named(text: str) -> str:
    """ "there are two cups; put one in the basket and the other one in the box": 'one' moved is one of the
    kind named as several just before (one cup); left as it is where no plural object noun comes before."""

    def named(m: re.Match) -> str:
        words = re.findall(r"[a-z]+", text[: m.start()])
        plural = [w for i, w in enumerate(words) if lexicon.singular(w) != w and _noun_at(words, i)]
        return f"{m.group('verb')} one {lexicon.singular(plural[-1])}" if plural else m.group(0)

    return _BARE_ONE.sub(named, text)


def _noun_at(words: list[str], i: int) -> tuple[str, str] | None:
    """(kind word as written, its role) of ``words[i]`` when it names a known kind: "destination" after a
    placing preposition ("in the red bowl"), else "object"."""
    k = load_knowledge()
    w = words[i]
    if k.noun([lexicon.singular(w)]) is None and k.noun([w]) is None:
        return None
    j = i - 1
    while j >= 0 and (words[j] in _NP_WORDS or _attribute_types(words[j]) or words[j] in attribute_words()):
        j -= 1
    peer = j >= 1 and words[j] == "to" and words[j - 1] in ("next", "close", "left", "right")
    return w, ("destination" if j >= 0 and words[j] in _PLACING_PREP and not peer else "object")


def _one_score(item: tuple[int, tuple[str, str]], role: str, counts: dict[str, int]) -> tuple[int, int]:
    """How likely a kind named before (``item``: its position and (word, role)) is what "the X one" stands for:
    the same role first, then named as several, then the latest."""
    at, (word, said_as) = item
    several = lexicon.singular(word) != word or counts[lexicon.singular(word)] > 1
    holds = role == "destination" and bool(_is_container(lexicon.singular(word)))
    return (2 * (said_as == role) + several + holds, at)


def _other_named(text: str) -> str:
    """ "the red cup on the plate and the other cup in the basket": the other of a left/right or colour pair, else
    the cup except the red cup."""
    others = r"\b(?P<which>the other|the rest of the|the remaining) ([a-z]+)\b(?! of)"
    for m in reversed(list(re.finditer(others, text))):
        noun = lexicon.singular(m.group(2))
        if _is_container(noun) is None:
            continue
        said = re.findall(rf"\bthe ([a-z]+) (?:{noun}|{lexicon_plural(noun)})\b", text[: m.start()])
        said = [a for a in said if a not in ("other", "same") and _attribute_types(a) | ({a} & attribute_words())]
        if not said:
            continue
        adj = said[-1]
        pair = re.search(rf"\b(?:a|the) (?P<a>[a-z]+) {noun} and (?:a|the) (?P<b>[a-z]+) {noun}\b", text)
        plural = m.group(2) != noun
        rest = m.group("which") != "the other"  # "the rest of the blocks": every one but the one named
        if adj in ("left", "right", "leftmost", "rightmost") and not rest:
            phrase = f"the {'right' if adj.startswith('left') else 'left'} {noun}"
        elif pair and adj in (pair.group("a"), pair.group("b")) and not rest:
            phrase = f"the {pair.group('b') if adj == pair.group('a') else pair.group('a')} {noun}"
        elif plural or rest:
            phrase = f"all the {m.group(2)} except the {adj} {noun}"
        else:
            phrase = f"the {noun} except the {adj} {noun}"
        text = text[: m.start()] + phrase + text[m.end() :]
    return text


_PAIR_THEN_SIDE = re.compile(
    r"\b(?:a|an|the) (?P<a>[a-z]+) and (?:a|an|the) (?P<b>[a-z]+)\b(?P<mid>[^.?!]*?[.;:,]\s*[^.?!]*?)"
    r"\bthe (?:one (?:on|to|at) the (?P<side>left|right)|(?P<side2>left|right) one)\b"
)


def _pair_side_named(text: str) -> str:
    """ "there's a cup and a bowl; put the block in the one on the left": whichever of the two is on the left (the
    cup or bowl on the left), not the one named last."""

    def either(m: re.Match) -> str:
        a, b = m.group("a"), m.group("b")
        if a == b or not (_names_an_object(a) and _names_an_object(b)):
            return m.group(0)
        head = m.group(0)[: m.start("mid") - m.start()]
        return f"{head}{m.group('mid')}the {a} or {b} on the {m.group('side') or m.group('side2')}"

    return _PAIR_THEN_SIDE.sub(either, text)


def _ones_named(text: str) -> str:
    """ "the red one", "the small one", "the other one": the kind they stand for. Of the kinds named before,
    the one in the same role (a destination for "in the left one", a moved object for "the green one on the
    plate" or "except the orange one"), then the one named as several ("the two bowls", "the blocks", "a red
    bowl and a green bowl"), then the latest. "The other one" after "the left one" is the right one; after "the
    red one", of "a red X and a green X", the green one; else the X except the first."""
    # "put the eggplant in the one on the right": the right one
    text = re.sub(
        r"\b(?<=in|on|to) the (one|ones) (?:on|to|at) the (left|right)(?: side| hand side)?\b", r" the \2 \1", text
    )
    out, last_one = text, None
    for _ in range(4):
        m = next(
            (
                m
                for m in _ONE.finditer(out)
                if m.group("adj") not in ("that", "this", "same", "only", "next", "each", "every", "any")
                and not re.search(  # "the small bowl, no, the large one": the correction's to read
                    r"\b(?:no|nope|sorry|oops|wait|actually|i mean|i meant|rather|make that|make it|correction|"
                    r"scratch that|"
                    r"my bad|my mistake)\b[\s,!.;:-]*(?:(?:just|only|rather|instead)\s+)?$",
                    out[: m.start()],
                )
                # "of all the bowls, the largest one" is the parser's; a comparative names one of a pair here
                and ("superlatives" not in _attribute_types(m.group("adj")) or m.group("adj").endswith("er"))
            ),
            None,
        )
        if m is None:
            break
        words = re.findall(r"[a-z]+", out[: m.start()])
        after = out[m.end() :].lstrip()
        before_word = words[-1] if words else ""
        peer = before_word == "to" and len(words) > 1 and words[-2] in ("next", "close", "left", "right")
        role = "destination" if before_word in _PLACING_PREP and not peer else "object"
        if role == "object" and not re.match(r"(?:in|into|inside|on|onto|beside|behind|next|near|to|under)\b", after):
            role = "object" if before_word in ("except", "but", "not", "and", "put", "move", "grab", "take") else role
        found = [n for i in range(len(words)) if (n := _noun_at(words, i))]
        if not found:
            break
        counts: dict[str, int] = {}
        for w, _ in found:
            counts[lexicon.singular(w)] = counts.get(lexicon.singular(w), 0) + 1

        noun = lexicon.singular(max(enumerate(found), key=lambda item: _one_score(item, role, counts))[1][0])
        adj = m.group("adj")
        if adj == "other":
            phrase = f"the other {noun}"
            pair = re.search(r"\b(?:a|an|the) (?P<a>[a-z]+) and (?:a|an|the) (?P<b>[a-z]+)\b", out[: m.start()])
            if last_one is None and pair and all(_is_container(lexicon.singular(w)) is not None for w in pair.groups()):
                said = out[
                    pair.end() : m.start()
                ]  # "there's a doll and a bunny. put the doll in the box and the other one"
                a, b = pair.group("a"), pair.group("b")
                if re.search(rf"\b{a}\b", said) and not re.search(rf"\b{b}\b", said):
                    phrase = f"the {b}"
                elif re.search(rf"\b{b}\b", said) and not re.search(rf"\b{a}\b", said):
                    phrase = f"the {a}"
            if last_one and last_one[0] == noun:
                said = last_one[1]
                pair = re.search(rf"\b(?:a|the) (?P<a>[a-z]+) {noun} and (?:a|the) (?P<b>[a-z]+) {noun}\b", out)
                if said in ("left", "right", "leftmost", "rightmost"):
                    phrase = f"the {'right' if said.startswith('left') else 'left'} {noun}"
                elif pair and said in (pair.group("a"), pair.group("b")):
                    phrase = f"the {pair.group('b') if said == pair.group('a') else pair.group('a')} {noun}"
                else:
                    phrase = f"the {noun} except the {said} {noun}"
        else:
            det = "a" if m.group("det") in ("a", "an") else "the"
            phrase = f"{det} {adj} {lexicon_plural(noun) if m.group('ones') == 'ones' else noun}"
            last_one = (noun, adj)
        out = out[: m.start()] + phrase + out[m.end() :]
    return out


@functools.lru_cache(maxsize=1)
def _request_start() -> re.Pattern[str]:
    return re.compile(rf"(?:{lexicon.load().verb_pattern('hold', 'place', 'stack')}|give|hand|pass)\b")


def _is_request(text: str) -> bool:
    """``text`` opens with a verb of a request (the grammar's, or a bare give/hand/pass)."""
    return _request_start().match(text) is not None


def _statements_in_order(body: str) -> str:
    """ "the mouse should be on the plate, and after that the tape should be in the cup": each statement as the
    request it is, in order (only when each part reads as a request of its own)."""
    parts = re.split(r",?\s*(?:and\s+)?(?:after that|afterwards|then|next)\s+", body)
    if len(parts) < 2:
        parts = re.split(r",\s*(?:and\s+)?(?=[a-z]+ (?:goes|go|belongs|should|must|needs)\b)", body)
    if len(parts) < 2:
        return body
    asked = [_requests(p) for p in parts]
    if asked == parts or not all(_is_request(a) for a in asked):
        return body
    return ", then ".join(asked)


def _reason_then_request(body: str) -> str:
    """ "the elephant is my grandson's favourite, so i would like it put in the basket": the reason, a ";", then
    the request it leads to, when what follows "so" is a request (said as one, or as a wish or statement); the
    grammar reads the reason for what "it" names. A sentence that starts with its own verb is left alone."""
    if _is_request(body):
        return body
    m = re.match(r"^(?P<reason>.+?),? (?P<so>so|but) (?:that )?(?:please,? |just |now,? )*(?P<request>.+)$", body)
    if m and m.group("so") == "but" and not _is_request(_without_preamble(m.group("request"))):
        m = None  # "everything but the mouse goes on the plate": an exception, not a reason
    if (
        m
        and m.group("so") == "so"
        and re.search(r"\b(?:looks?|seems?|is|are|was|were|feels?|gets?|got|been|'s)$", m.group("reason"))
    ):
        m = None  # "the fruit bowl looks so sad and empty, ...": 'so' says how sad, it joins no clauses
    m = m or re.match(
        r"^(?P<reason>(?:for|because|since|given|now that|seeing as|to (?!the\b)[a-z]+) [^,]+|"
        r"before (?:my|our|his|her|their|we|i|he|she|they|the (?:kids?|guests?|meeting|call|party))(?: [a-z]+)*? "
        r"(?:starts|begins|arrives?|comes?|gets? here|leaves?|wakes? up|is over|ends)(?: [^,]*)?), (?P<request>.+)$",
        body,
    )
    if m is None:
        return body
    if re.match(r"(?:if|unless|when|once)\b", m.group("request")):
        return f"{m.group('reason')}; {m.group('request')}"  # the reason, then a condition of its own
    request = _requests(_without_preamble(m.group("request")))
    if not _is_request(request) or re.search(r"\bones?\b|\bfor (?:that|it)\b", request):
        return body  # "the smallest one", "something for that" need the reason's words: the grammar's to read
    return f"{m.group('reason')}; {request}"


def _sentence_pieces(text: str) -> list[str]:
    return re.split(r"((?<!\d)[.!?;]+(?!\d))", text)


_CONTINUES = re.compile(r"(?:otherwise|else|or|and if|but if|if not|if no|if there is not|if there isn't)\b")


def _numbered_step(m: re.Match) -> str:
    """A list marker as a sentence break and an order word, except before an item that continues a condition
    ("2. otherwise put it on the plate")."""
    follows = m.string[m.end() :]
    if _CONTINUES.match(follows):
        return ". "
    if re.match(r"(?:then|next|first|finally|lastly|after that)\b", follows):
        return ". "  # "2) then put ...": the item has its order word
    return ". first " if m.group(1) == "1" else ". then "


_CANCEL_STEP = re.compile(
    r"(?:(?:actually|no|wait|oh|sorry),?\s*)*(?:forget|scratch|cancel|skip|ignore|never mind|don't do|do not do)"
    r"(?: about)? (?:step|item|number|no\.?) ?(?P<n>\d)\b(?:,?\s*(?:and|then)\b)?(?:\s*just\b)?\s*"
)


def _without_cancelled_steps(text: str) -> str:
    """ "1. put the bunny in the box 2. actually forget step 1 and just give me the bunny": the step called off
    is dropped, with the words that call it off."""
    parts = re.split(r"(?:^|(?<=[\s.!?;:,]))\(?(\d{1,2})\s*[.)]\s+(?=[a-z(])", text)
    if len(parts) < 5 or parts[0].strip():
        return text
    numbers, items = [int(n) for n in parts[1::2]], parts[2::2]
    cancelled = {int(m.group("n")) for item in items for m in _CANCEL_STEP.finditer(item)}
    if not cancelled or not cancelled <= set(numbers):
        return text
    kept = [
        (n, _CANCEL_STEP.sub("", item).strip()) for n, item in zip(numbers, items, strict=True) if n not in cancelled
    ]
    kept = [(n, item) for n, item in kept if item]
    return " ".join(f"{i}. {item}" for i, (_, item) in enumerate(kept, 1))


def _in_number_order(text: str) -> str:
    """Numbered items written out of order ("2. put the cup ... 1. put the block ...") in the order of their
    numbers, when they are a complete list 1..n."""
    parts = re.split(r"(?:^|(?<=[\s.!?;:,]))\(?(\d{1,2})\s*[.)]\s+(?=[a-z(])", text)
    header = parts[0].strip()
    if len(parts) < 5 or (header and not (header.endswith(":") and len(header) <= 60)):
        return text  # "do these in the numbered order: 3. ..., 1. ...": a list after its header
    numbers = [int(n) for n in parts[1::2]]
    if sorted(numbers) != list(range(1, len(numbers) + 1)) or numbers == sorted(numbers):
        return text
    items = sorted(zip(numbers, parts[2::2], strict=True))
    return " ".join([header, *(f"{n}. {item.strip().rstrip(',;')}" for n, item in items)]).strip()


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth")
_ROMAN = ("i", "ii", "iii", "iv", "v", "vi")
_COUNTED = ("one", "two", "three", "four", "five", "six")
_LIST_HEADER = re.compile(
    r"^(?:(?:(?:two|three|four|five|the|my|some) )?steps|[a-z]+ plan|(?:do |please do )?(?:these|this|"
    r"the following)(?: things| steps)?(?: in (?:this )?order)?|"
    r"(?:here is|here's) (?:the|my) (?:plan|list|order)|(?:the )?plan|(?:the )?order|to do|todo|"
    r"(?:i|we) (?:need|want|have|would like|'d like) (?:two|three|four|2|3|4|a few|some|a couple of) (?:things|jobs|"
    r"tasks|steps)(?: done| for you| to do| doing)?)\s*:\s*"
)


def _lettered_numbered(text: str) -> str:
    """Other list markers as numbered steps: letters ("(a) ... (b) ...", "a) ... b) ..."), ordinal labels
    ("first: ...; second: ..."), bare numbers before a step ("1 stack the cups 2 hand me the knife"); a list's
    header ("steps:", "do these in order:") is dropped. A list counts only from its first word, in order."""
    text = _LIST_HEADER.sub("", text.strip())
    text = re.sub(r"^[^:.!?]{0,80}:\s*(?=1\s*[.)]?\s+[a-z])", "", text)  # "ok steps bc my brain is fried: 1 mouse ..."
    letters = list(re.finditer(r"(?:^|(?<=[\s,;:]))\(?([a-f])\)\s+", text))
    labels = list(re.finditer(rf"(?:^|(?<=[\s,;.]))({'|'.join(_ORDINALS)})(?: thing| step)?\s*[:,]\s+", text))
    bare = [
        m
        for m in re.finditer(r"(?:^|(?<=[\s,;]))(\d)\s+(?=[a-z])", text)
        if not re.match(r"(?:blocks?|cups?|bowls?|things?|items?|objects?|of)\b", text[m.end() :])  # "2 blocks"
    ]
    counted = list(re.finditer(rf"(?:^|(?<=[\s,;.]))({'|'.join(_COUNTED)})\s*:\s+", text))
    roman = list(re.finditer(r"(?:^|(?<=[\s,;]))(i{1,3}|iv|vi?)[.)]\s+", text))
    for marks, sequence in (
        (letters, "abcdef"),
        (labels, _ORDINALS),
        (counted, _COUNTED),
        (roman, _ROMAN),
        (bare, "123456"),
    ):
        if len(marks) >= 2 and marks[0].start() == 0 and [m.group(1) for m in marks] == list(sequence[: len(marks)]):
            for n, m in reversed(list(enumerate(marks, 1))):
                text = f"{text[: m.start()]}{n}. {text[m.end() :]}"
            return re.sub(r"[,;]\s+(?=\d\. )", " ", text)
    return text


_ORDER_LABEL = re.compile(
    rf"^(?:(?:do|doing) (?:this|it) |this (?:one )?|step )?(?P<n>{'|'.join(_ORDINALS)}|last)(?: step)?\s*[:,-]\s*"
)


def _in_labelled_order(items: list[str]) -> list[str]:
    """Bullets that each say when they are done ("- do this second: ...", "- do this first: ...") in that
    order, their labels dropped; any other list as written."""
    labels = [_ORDER_LABEL.match(i) for i in items]
    if len(items) < 2 or not all(labels):
        return items
    ranks = [len(_ORDINALS) if m.group("n") == "last" else _ORDINALS.index(m.group("n")) for m in labels]
    if len(set(ranks)) < len(ranks):
        return items
    return [i[m.end() :] for _, i, m in sorted(zip(ranks, items, labels, strict=True), key=lambda x: x[0])]


def _bullets_numbered(text: str) -> str:
    """A bulleted list ("- put the cups away - hand me the knife", one bullet per line with "-", "*" or a bullet
    sign) as the numbered steps it is; a dash inside a sentence that opens with no bullet stays a dash."""
    lines = [line.strip() for line in text.split("\n") if line.strip()]
    bullet = re.compile(r"^(?:[-*\u2022\u00b7]|\u2013)\s+")
    if len(lines) > 1 and sum(bool(bullet.match(line)) for line in lines) >= 2:
        items = [bullet.sub("", line) for line in lines]
    elif bullet.match(text.strip()) and len(re.findall(r"\s[-*\u2022]\s", text)) >= 1:
        items = re.split(r"\s[-*\u2022]\s", bullet.sub("", text.strip()))
    else:
        return text
    items = _in_labelled_order([i.strip() for i in items])
    items = [
        re.sub(r"^(?:first|second|third|fourth|fifth|then|next|finally|last)\s*[:,]\s*", "", i.strip()) for i in items
    ]
    return " ".join(f"{n}. {item.strip().rstrip('.;,')}" for n, item in enumerate(items, 1))


_PREAMBLE_END = (
    r"(?:^|(?<=[\s,]))(?P<end>as to|to|you (?:could|would|can|might|will|may)|(?:could|would|can|will|might|may) you|"
    r"but|please|rather you|help me(?: to)?)\s*,?\s*(?:please\s+|just\s+|kindly\s+)*"
)


def _without_preamble(body: str) -> str:
    """A softening said before the request, in words no list of hedges holds ("i wonder if you might be so kind
    as to put ...", "might i trouble you to put ...", "i hate to ask, but could you put ...", "please, you can put
    ...", "you help me take ..."): the request from its verb. Only when the words before name no object and
    carry no condition or order of their own ("before you put the cup away, ..." keeps its words)."""
    verbs = f"(?:{lexicon.load().verb_pattern('hold', 'place', 'stack')}|give|hand|pass|bring)"
    body = re.sub(rf"^you (?={verbs}\b)", "", body)  # "1. you put the elephant inside the basket"
    if re.match(verbs + r"\b", body):
        return body
    m = re.search(_PREAMBLE_END + rf"(?={verbs}\b)", body)
    if m is None or m.start() == 0 and m.group("end") in ("to", "but", "please"):
        return body
    before = body[: m.start()]
    if re.search(r"\s-\s|[;:]", before):
        return body  # a statement of its own before it ("one of these doesn't belong - could you hand it to me")
    if m.group("end") == "to" and not re.search(r"\byou\b|\bpossible\b|\bable\b", before):
        return body  # "i want to take a picture of it", "i need to stick this label on": a purpose, not a softening
    if re.search(r"\bif\b", before) and re.match(r"(?:find|see|spot|locate|notice)\b", body[m.end() :]):
        return body  # "if you can find a doll, ...": a condition
    if _names_an_object(before) or re.search(r"\b(?:unless|when|once|before|after|until|then|first)\b", before):
        return body
    if re.search(
        r"\bif\b(?! (?:you|it is not|it isn't|that is|that's|it's not|possible))", f"{before}{m.group('end')}"
    ):
        return body
    return body[m.end() :]


@functools.lru_cache(maxsize=1)
def _hedge_pattern() -> re.Pattern[str]:
    """Any hedge as a whole phrase, with a comma either side; alternatives in the lexicon's order (longest first),
    so at each position the longest hedge there is the one removed."""
    hedges = "|".join(re.escape(hedge) for hedge in lexicon.load().hedges)
    # (not before "not": "please do not put ...", where "please do" is no hedge)
    return re.compile(rf"(?:,\s*)?(?<![a-z'])(?:{hedges})(?![a-z'])(?!\s+not\b)(?:\s*,)?")


def _without_hedges(text: str) -> str:
    """ "could you possibly put ..., if it's not too much trouble": the request without its softening (a
    hesitation between two phrases, "behind the box, uh, in front of it", marks a correction and stays one)."""
    text = re.sub(
        r"[,-]\s*(?:uh+|um+|erm+|hmm+|er+|eh+|ah+)\s*[,-]+\s*(?=(?:not |in|into|on|onto|behind|beside|next to|"
        r"in front of|to the|left of|right of|the|a|an|one|two|three|all|both|every|just|only|\d+)\b)",
        ", sorry, ",
        text,
    )
    for _ in range(3):  # a hedge inside another ("i was sort of wondering if you could")
        before = text
        text = _hedge_pattern().sub(lambda m: ", " if "," in m.group(0) else " ", text)  # a pause stays a pause
        text = re.sub(r"\s+", " ", text)
        if text == before:
            break
    text = re.sub(r"^[\s,;:]+", "", text)  # a hedge that opened the sentence leaves no pause before it
    text = re.sub(r"^(?:and|also)\s*,\s*", "", text)  # "oh, and while you're at it, put ...": what was left of it
    return re.sub(r"([.!?;:])\s*,\s*", r"\1 ", text)


_HIDDEN_IT = re.compile(
    r"\b(?:it|they)(?:'s| is| are| was| were| ended up| has ended up| got| went| rolled| fell| must be| might be|"
    r" may be| should be| has gone)?(?: hidden| stuck| somewhere)? (?:under|underneath|beneath|below|behind) "
    r"(?:the|a|an) [a-z]+|"
    # "where's the doll? under the box? get it out": the place asked about, said alone
    r"(?<=[.?!] )(?:maybe |probably |perhaps )?(?:under|underneath|beneath|behind) (?:the|a|an) [a-z]+(?=\s*\?)"
)
_FETCH_IT = re.compile(
    r"\b(?P<v>find|get|take|fetch|grab|give|hand|pick up|lift|retrieve|bring|dig|fish)(?P<me> me)? (?:it|them)\b"
    r"(?P<out> out\b(?! of\b))?"
)


def _that_named(text: str) -> str:
    """ "1. the smallest bowl on the plate 2. the banana in that bowl": "that bowl" is the bowl described before."""

    def named(m: re.Match) -> str:
        noun = m.group("noun")
        if not _names_an_object(noun):
            return m.group(0)
        before = text[: m.start()]
        said = [
            (a.start(), f"the {a.group(1)}{noun}") for a in re.finditer(rf"\bthe ((?:[a-z]+ ){{1,2}}){noun}\b", before)
        ]
        # "the bowl with the fewest things in it ..., so put the eggplant in that bowl": described after the noun
        said += [  # "my son left his doll on the plate; put that doll in the basket": the doll on the plate
            (a.start(), f"the {noun} {a.group('where')}")
            for a in re.finditer(
                rf"\b(?:his|her|my|our|their|your|the) {noun} (?P<where>(?:on|in|inside) the [a-z]+)\b", before
            )
            if _names_an_object(a.group("where").split()[-1])
        ]
        said += [
            (a.start(), a.group(0))
            for a in re.finditer(
                rf"\bthe {noun} (?:(?:with|that has|which has) the (?:most|fewest|least)(?: [a-z]+)?(?: in it)?|"
                rf"(?:on|to) the (?:left|right)|(?:next to|closest to|nearest to|nearest|beside) the [a-z]+)",
                before,
            )
        ]
        return max(said)[1] if said else m.group(0)

    def named_unless_said_of(m: re.Match) -> str:
        """Not "that bowl is the biggest" (a statement about it), but "only if that bowl is empty"."""
        if re.match(r" (?:is|are|was|were|has|goes|should)\b", text[m.end() :]) and not re.search(
            r"\b(?:if|unless|once|when|whether|provided|as long as)\s*$", text[: m.start()]
        ):
            return m.group(0)
        return named(m)

    return re.sub(r"\b(?:that|this|the same) (?P<noun>[a-z]+)\b", named_unless_said_of, text)


def _hidden_one_named(text: str) -> str:
    """ "she lost her doll, it's under the box, can you find it": the "it" fetched is the doll, not the box
    that hides it (a cover named only as where something lies is not what a later "it" means)."""
    m = _HIDDEN_IT.search(text)
    if m is None:
        return text
    named = [
        n
        for n in re.finditer(r"\b(?:the|her|his|my|your|our) (?P<noun>[a-z]+)\b", text[: m.start()])
        if _names_an_object(n.group("noun"))
    ]
    if not named:
        return text
    # "the doll fell out of the bowl; it's under the box": the doll, not the bowl it fell from
    things = [n for n in named if not re.search(rf"\b(?:{_CORRECTED_PREP}|out of|of|from|off)\s+$", text[: n.start()])]
    noun = (things or named)[-1].group("noun")
    return text[: m.end()] + _FETCH_IT.sub(
        # ("get it out": get it; "dig it out", "fish it out": the verb is both words)
        lambda f: (
            f"{f.group('v')}{f.group('me') or ''} the {noun}"
            + (f.group("out") or "" if f.group("v") in ("dig", "fish") else "")
        ),
        text[m.end() :],
        count=1,
    )


_FIX_MARK = r"(?:sorry|no|nope|oops|wait|actually|i mean|i meant|or rather|rather|correction)"


def _dashed_correction(m: re.Match) -> str:
    """A correction said between dashes as the comma-separated correction it is, its mark first ("- smallest,
    sorry -": ", sorry, smallest,"); any other dashed aside stays."""
    fix = m.group("fix").strip()
    if re.match(rf"{_FIX_MARK}\b", fix):
        return f", {fix}, "
    said = re.fullmatch(rf"(?P<x>.+?),?\s+{_FIX_MARK}", fix)
    return f", sorry, {said.group('x')}, " if said else m.group(0)


def _up_to_noun(phrase: str, after: str) -> str:
    """``phrase`` ("the large") continued from ``after`` to its object noun ("the large basket"), at most three
    words on; ``phrase`` itself when it already ends with one or none follows."""
    if _names_an_object(phrase.split()[-1]):
        return phrase
    words = after.split()[:3]
    for i, w in enumerate(words):
        if _names_an_object(w):
            return " ".join([phrase, *words[: i + 1]])
    return phrase


def read(instruction: str) -> Reading:
    """The instruction with texting, typos, numbered steps, corrections and wishes read (see the module)."""
    reading = Reading("")
    text = instruction.strip().lower()
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("\u201c", '"').replace("\u201d", '"')
    text = re.sub(r"[\u2014\u2013]|--+", " - ", text).replace("\u2026", "...")
    # dictated punctuation: "put the bowl on the plate period", "... comma the one on the plate"
    text = re.sub(r"\s*\b(?:period|full stop)\b(?=\s*(?:$|[a-z]))", ".", text)
    text = re.sub(r"\s*\b(?:new line|newline|next line)\b\s*", ". ", text)
    text = re.sub(r"\s*\bcomma\b", ",", text)
    text = _split_nouns_joined(text)
    text = re.sub(r"\bw/e\b", " whatever ", text)
    text = re.sub(r"\bw/o\b", " without ", text)
    text = re.sub(r"\bw/", " with ", text)
    text = re.sub(r"(?<=[a-z])\s*\+\s*(?=[a-z])", " and ", text)
    text = re.sub(  # "grab the scissors. actually, put them in the box": a correction of the sentence before, as "..."
        r"(?<=[a-z])\.\s+(?=(?:(?:oh|hmm+|um+),?\s+)?(?:actually|no|nope|sorry|wait|oops)\b,?\s*(?:no,?\s*)?"
        r"(?:(?:do not|don't|dont) (?:hold|grab|take|keep|pick up) (?:it|them),?\s*)?"
        r"(?:just |instead |rather )?(?:put|place|move|set|drop) (?:it|them)\b)",
        "... ",
        text,
    )
    text = _MARK_SAID_AFTER.sub(r" - \g<mark>, \g<new>", text)
    text = re.sub(  # a correction in brackets is a correction: "the purple doll (sorry, the pink one) in the cup"
        r"\s*\(\s*(?P<fix>(?:sorry|no|nope|oops|wait|actually|correction|i mean|i meant|or rather|rather)\b[^)]*)\)\s*",
        lambda m: f", {m.group('fix').strip()}, ",
        text,
    )
    text = re.sub(  # a phrase said more exactly between dashes: "the cup - the red one - in the bowl"
        r"\bthe (?:[a-z]+ )?(?P<n>[a-z]+)\s+-\s+the (?P<adj>[a-z]+) (?:one|(?P=n))\s+-\s+",
        lambda m: f"the {m.group('adj')} {m.group('n')} " if _attribute_types(m.group("adj")) else m.group(0),
        text,
    )
    text = re.sub(  # a correction between dashes: "the largest box - smallest, sorry - in the basket"
        r"\s+-\s+(?P<fix>[^-.!?;]{1,50}?)\s+-\s+", _dashed_correction, text
    )
    text = re.sub(  # an aside in brackets that names nothing ("(in that order)"), not a list mark ("(1)", "(a)")
        r"\s*\((?![a-f0-9]\))(?P<aside>[^)]*)\)",
        lambda m: (
            m.group(0)
            if _names_an_object(m.group("aside"))
            or re.search(r"\b(?:first|before|after|then|if|unless|not|except|step)\b", m.group("aside"))
            else ""
        ),
        text,
    )
    text = _lettered_numbered(_bullets_numbered(text))
    text = re.sub(r"[\"*_~`]", " ", text)
    text = re.sub(r"(?<![a-z])(?:step|item)\s+(\d)\s*[:.)-]\s*", r"\1. ", text)  # "step 1: ..." a numbered step
    text = re.sub(r"(?:^|(?<=\n))\s*(?:step|item)\s+(\d)\s+(?=[a-z])", r"\1. ", text)  # "step 1 stack the cups\n..."
    text = re.sub(
        r"(?<![a-z])step (one|two|three|four|five|six)\s*[:.,;)-]?\s*",
        lambda m: f"{('one', 'two', 'three', 'four', 'five', 'six').index(m.group(1)) + 1}. ",
        text,
    )
    text = _NUMBERED.sub(_numbered_step, _in_number_order(_without_cancelled_steps(text)))
    text, corrections = typed_words(text)
    reading.corrections.update(corrections)
    reading.notes.extend(f"read {typed!r} as {fixed!r}" for typed, fixed in corrections.items())
    text = re.sub(r"^[.\s]+", "", text)
    text = _run_on_split(text)
    text = re.sub(  # "i'd like to have the banana": the banana
        r"\b((?:i'd|i would|we'd|we would) like|i want|i need|we need) to have (?=(?:the|a|an|my|some)\b)", r"\1 ", text
    )
    text = _without_hedges(text)
    text = re.sub(
        r"\b(?:start|begin) (?:off )?(?:by|with) "
        r"(putting|placing|moving|handing|giving|stacking|grabbing|taking|setting)\b",
        lambda m: {
            "putting": "put",
            "placing": "place",
            "moving": "move",
            "handing": "hand",
            "giving": "give",
            "stacking": "stack",
            "grabbing": "grab",
            "taking": "take",
            "setting": "set",
        }[m.group(1)],
        text,
    )
    text = _contents_named(_that_named(_there_named(text)))
    # "put the glue on the box. the tape too.": the same again for the tape
    text = re.sub(
        r"(?<=[.!?;] )(?:and |oh,? )?(?P<np>(?:the|a|an|my) [a-z ]+?),? (?:too|as well|also)\s*(?=[.!?]|$)",
        r"also \g<np>",
        text,
    )
    fell = re.search(
        r"\b(?:fell|fallen|rolled|slid|dropped|came|tipped|tumbled) (?:out of|off|off of|from) (the [a-z]+)", text
    )
    if fell:  # "the glue fell out of the cup, put it back in": back into the cup
        text = re.sub(
            r"\b(put|place|set|stick|pop) (it|them) back (in|into|on|onto)(?=\s*(?:$|[.!?,;]))",
            rf"\1 \2 \3 {fell.group(1)}",
            text,
        )
    fell_in = _FELL_IN.search(text)
    if fell_in and _names_an_object(fell_in.group("x")):  # "the bunny fell in the bowl. take it out and put it ...":
        text = (
            text[: fell_in.end()]
            + re.sub(  # taken out of the bowl (what "it" is, the grammar resolves)
                r"\b(take|get|pull|lift) (it|him|her) out\b(?! of\b| from\b)",
                rf"\1 \2 out of {fell_in.group('y')}",
                text[fell_in.end() :],
            )
        )
    text = _hidden_one_named(text)
    for pattern, repl in _COMPILED_NORMALISE:
        text = pattern.sub(repl, text)
    text = re.sub(
        r",?\s*(?:and\s+)?(?:when|once|after|as soon as)\s+(?:you have|you've|you are|you're|that is|that's|it is|it's)"
        r"\s+(?:done|finished|through)(?:\s+(?:with\s+)?(?:that|this|it))?\s*,?\s*",
        ", then ",
        text,
    )
    # "Put all the toys in the box. Actually, not the doll.": an exclusion said after the placement
    text = re.sub(
        r"\b(?P<verb>put|place|move|set|drop) (?P<obj>(?:all|every|everything|each)\b[^.;!?]*?) "
        r"(?P<dest>(?:in|into|inside|on|onto|on top of) [^.;!?]+?)\s*[.;!]\s*(?:(?:actually|oh|wait|but|um+|hmm+|"
        r"sorry|well)"
        r",?\s*)*(?:not|except(?: for)?|but not|apart from) (?P<x>(?:the|a|an|my|any)\b[a-z ]+?)"
        r"(?:,? (?:though|please|thanks|of course))?\s*(?=[.!]|$)",
        lambda m: f"{m.group('verb')} {m.group('obj')} except {m.group('x')} {m.group('dest')}",
        text,
    )
    text = _other_named(
        _keep_out_said(
            _apply_corrections(_ones_named(_bare_one_named(_pair_side_named(_corrections_said_apart(text)))))
        )
    )
    text = re.sub(
        r"\b(?:as long as|so long as|provided that|providing that|provided|assuming that|assuming|in case)\b",
        "if",
        text,
    )  # a condition said mid-sentence
    # "put the banana in the basket only if there's no eggplant in it": in the basket, not anywhere
    text = re.sub(
        r"(?P<head>\b(?:in|into|inside|on|onto) (?P<dest>the (?:[a-z]+ ){0,2}?[a-z]+)\b[^.;!?]*?\b(?:if|unless) "
        r"there(?: is|'s| are) (?:already |still )?(?:no|not an?|not any|nothing|something|anything|an?|any)\b"
        r"[^.;!?,]*?"
        r"\b(?:in|on|inside|on top of)) (?:it|there|that|them)\b",
        lambda m: f"{m.group('head')} {_up_to_noun(m.group('dest'), m.string[m.end('dest') :])}",
        text,
    )
    pieces = _sentence_pieces(text)
    out = []
    for piece in pieces:
        if re.fullmatch(r"[.!?;]+", piece):
            out.append(piece)
            continue
        p = piece.strip()
        lead = re.match(
            r"^(?:(?:first|then|next|and then|after that|finally|lastly)\s+)?(?:(?:after|afterwards),\s+)?"
            r"(?:(?:last|lastly|finally|at the end),?\s+)?",
            p,
        ).group(0)
        body = p[len(lead) :]
        body = re.sub(  # a list item "bunny: in the bowl"
            r"^(?P<x>(?:the |a |my )?[a-z ]+?)\s*:\s*"
            r"(?=(?:in|into|on|onto|inside|next to|beside|behind|in front of)\b)",
            r"\g<x> ",
            body,
        )
        if re.match(_LETS.pattern + lexicon.load().verb_pattern("hold", "place", "stack") + r"\b", body):
            body = _LETS.sub("", body)
        body = _BACK.sub(lambda m: f"{m.group('verb')} {m.group('obj')} {m.group('prep')} ", _without_preamble(body))
        body = _reason_then_request(_statements_in_order(body))
        out.append(" " + lead + _requests(body))
    reading.text = re.sub(r"\s+", " ", "".join(out)).strip()
    return reading

"""Whether a reading accounts for everything the instruction asks about.

A reading that drops part of a request acts on the wrong thing without a word: "put the glue on the
box. the tape too." read as the glue alone, "hand me the mouse, it's the black one" read as any
mouse, "once the small bowl is empty, put the block in it" read without its condition. So after the
parser, :func:`unaccounted` lists the words of the read text that name something no part of the goal
carries:

* object nouns (a kind, "the box") and category nouns ("food") with no selector of that kind;
* colours and sizes said of a noun ("the black one", "the big box") with no selector of that colour
  or with no size; a size or superlative whose sense no selector has ("the largest box - smallest, sorry -"
  read as the largest);
* a relation of direction ("left of", "behind") that no placement, relation or side of the goal says
  ("in front of the basket, not behind it, in front" read with a relation "behind");
* words of a colour match ("a box of its own colour", "the same colour as") with no colour rule;
* words of number ("all", "both", "every", "two blocks") when every selector is of one object and
  there is one step, and a phrase that names one thing ("something that's a toy or food") read as many;
* words of condition ("if", "unless", "once", "provided") when the goal has no condition;
* words of exclusion ("except", "other than") when nothing is excluded or kept out.

Not checked, because they are not requests: statements around the request (clauses with a verb of
their own and no request verb: the setting and the reasons, "the banana is going brown; put it on the
plate"), reasons after "because"/"since", where a hidden object lies ("under the box"), what stays
where it is, what is said not to be meant ("not the basket"), the cover lifted to uncover something
("lift the box, take the doll"), and politeness conditions ("if you can", "if it is possible").
Restore, imitate and operate goals are not checked (they name no objects, or hand the clause whole
to the VLA).

The parser refuses a reading with words left over, naming them, so the user rephrases (or the model
fallback, when one is configured, reads it).
"""

from __future__ import annotations

import dataclasses
import functools
import re
from collections.abc import Iterator

from . import knowledge as knowledge_mod
from . import lexicon as lexicon_mod
from .goal import Conditional, Hold, Imitate, Operate, Place, Rel, Restore, Selector, Stack
from .wording import normalise

# a phrase that names one thing, whatever its description covers
_ONE_THING = re.compile(r"(?:something|a thing|one thing|an item|an object|one of|a single|just one)\b")
# 'one' standing for a noun said elsewhere ("the one closest to the bowl", "that one", "the brown ones")
_ONE_ANAPHOR = re.compile(r"\b(?:[a-z]+ )?ones?\b")
_ONE_NOT_ANAPHOR = re.compile(r"\b(?:odd|one (?:thing|item|object)s?|ones? of|no one|any ?one|every ?one|some ?one)\b")
_COUNT_WORDS = frozenset({"all", "every", "everything", "both", "each"})
_CONDITION_WORDS = frozenset({"if", "unless", "once", "provided", "whenever"})
# a phrase read as an object whose head is a relation word: the relation was not read
_RELATION_AS_NOUN = re.compile(
    r"^(?:the |a |an )?(?P<rel>left_of|right_of|behind_of|in_front_of|next to|on top of|left|right|side)\b(?! one\b)"
)
_EXCLUSION = re.compile(r"\b(?:except|but not|other than|apart from|excluding|save for)\b")
# "all" that counts nothing: "all day", "that is all", "all over", "all at once", "no rush at all"
_IDLE_ALL = re.compile(
    r"\ball (?=day|night|week|weekend|morning|afternoon|evening|year|the time|over|around|along|right|set|good|"
    r"done|in all|at once|is\b|i\b|you\b|we\b)|\b(?:is|that is|this is|that's|thats|and|at) all\b|\ball$|"
    r"\beverything(?= (?:a|an|is|was|looks|seems|has)\b)"
)
_IDLE_CONDITION = re.compile(
    r"\bonce (?:more|again)\b|\bat once\b|\bif (?:possible|poss|needed|necessary|so|not|any|ever|ok|okay)\b|"
    r"\bif (?:it is|that is|you|you are)\b (?:possible|ok|okay|alright|all right|fine|no trouble|no bother|not too "
    r"much|can|could|would|want|like|please|mind|agree|fit|do not mind|have time|get a chance|are able|free)\b"
)
_REASON = re.compile(r"\b(?:because|since|cause|cos|coz|as)\b[^,]*")
_HIDDEN = re.compile(
    r"\b(?:under|underneath|beneath|below|covered (?:up )?(?:by|with)|hidden by|hiding)\b"
    r"(?: (?:the|a|an|one of the|that|this|my|some))?(?: [a-z-]+){0,2}"
)
_STAYS = re.compile(r"[^,]*\b(?:stays?|remains?|stay put|where it is|where they are|alone)\b[^,]*")
_NOT_MEANT = re.compile(
    r"\bnot (?:(?:left_of|right_of|behind_of|in_front_of|next_to) (?:it|them)\b|"
    r"(?:(?:left_of|right_of|behind_of|in_front_of|next_to) )?"
    r"(?:the|a|an|in|on|into|onto|in the|on the|into the|onto the) (?:[a-z]+ ){0,2}[a-z]+)"
)
# the direction a relation or side says, by its word in the normalised text ("left_of", "leftmost") or in the goal
# (a placement "behind", a relation "next_to", a side "left")
_DIRECTION = {
    "left_of": "left",
    "leftmost": "left",
    "right_of": "right",
    "rightmost": "right",
    "in_front_of": "front",
    "frontmost": "front",
    "behind_of": "back",
    "behind": "back",
    "backmost": "back",
    "next_to": "beside",
    "beside": "beside",
    "far_from": "beside",
}
_RELATION_TOKENS = frozenset({"left_of", "right_of", "in_front_of", "behind_of", "next_to"})
# the colour of one thing chosen by another's: "a box of its own colour", "the bowl that matches it"
_COLOUR_MATCH = re.compile(r"\b(?:same colou?r|own colou?r|matching|match(?:es)? (?:it|its|the|that)\b(?! rest))")
# a state said of a receptacle ("the empty bowl", "whichever is full"), not "empty" the verb ("empty the bowl")
_STATE = re.compile(
    r"(?<!^)(?<!then )(?<!and )(?<!please )(?<!, )\b(?:empty|full|occupied|vacant)\b"
    r"(?! (?:the|it|them|out|all|everything)\b)"
)
_STATE_RELATIONS = frozenset({Rel.EMPTY, Rel.OCCUPIED, Rel.MOST_ITEMS, Rel.FEWEST_ITEMS, Rel.FITS})
_POLARITY = {"small": "low", "medium": "mid", "large": "high", "min": "low", "max": "high"}
_UNCOVER = re.compile(
    r"\b(?:lift|raise|take|remove|move)(?: up| away| off)? (?:the|a|an|that) (?:[a-z]+ ){0,2}[a-z]+"
    r"(?= off\b|,| and\b|$)|"
    r"\b(?:off|from under|out from under|out of|from)(?: of)? (?:the|a|an|it)(?: [a-z-]+){0,2}"
)
_FINITE = re.compile(
    r"\b(?:is|are|was|were|am|has|have|had|keep|keeps|kept|want|wants|wanted|need|needs|like|likes|hate|hates|"
    r"love|loves|got|gets|think|know|knows|knew|believe|guess|saw|seems?|looks?|came|comes|went|goes|fell|falls|"
    r"broke|made|makes|lost|hid|hides|slid|must|should|could|would|can|will|shall|may|might|do|does|did|"
    r"[a-z]{2,}ed)\b"
)
# a purpose said as a relative clause: "something i could seal a box with", "a thing to stick paper together"
_PURPOSE = re.compile(
    r"\b(?:something|anything|a thing|things?|stuff|an item|an object)\b (?:i|you|we|to|that|which|for)\b.*"
)
_FILLERS = r"(?:(?:please|pls|just|now|then|and|also|so|ok|okay|first|next|finally|kindly|oh|but|again|quickly)\s+)*"
_ASKING = r"(?:(?:can|could|would|will) you\s+(?:please\s+)?)?"


@dataclasses.dataclass(frozen=True)
class _Said:
    """What a goal carries, as sets to look words up in."""

    kinds: frozenset[str]
    by_property: tuple[Selector, ...]  # selectors chosen by predicates (any kind that has them)
    any_kind: bool
    colours: frozenset[str]
    by_colour_rule: bool  # a predicate or colour relation chooses colours
    by_state: bool  # a relation or condition tests what a receptacle holds (empty, occupied, most, fewest, fits)
    sized: bool
    polarities: frozenset[str]  # of the sizes and superlatives: low (small, smallest), mid, high; any (odd one out)
    directions: frozenset[str]  # of placements, relations and sides: left, right, front, back, beside
    many: bool
    conditional: bool
    excluding: bool


def unaccounted(text: str, goal, guessed: frozenset[str] = frozenset()) -> list[str]:
    """Words of ``text`` (the reader's normalised text) that name something the goal does not carry.

    ``guessed``: words the reader's spelling tolerance produced; outside a request's own clause they
    are not counted ("tack så mycket" is no bucket)."""
    nodes = list(_walk(goal))
    if any(isinstance(n, (Restore, Imitate, Operate)) for n in nodes):
        return []
    said = _said(nodes)
    lex, know = _lexicon(), _knowledge()
    missing: list[str] = [
        m.group("rel")
        for n in nodes
        if isinstance(n, Selector) and n.kinds is None and not n.pronoun and (m := _RELATION_AS_NOUN.match(n.text))
        # "put mouse to left_of box": the destination read as "anything left of the box"
    ]
    missing.extend(  # "hand me something that's a toy or food" read as every toy and food
        m.group(0) for n in nodes if isinstance(n, Selector) and not n.one and (m := _ONE_THING.match(n.text))
    )
    for clause, asking in _requests(text):
        if _EXCLUSION.search(clause) and not said.excluding:
            missing.append(_EXCLUSION.search(clause).group(0))
        if _COLOUR_MATCH.search(clause) and not said.by_colour_rule:
            missing.append(_COLOUR_MATCH.search(clause).group(0))
        if (state := _STATE.search(clause)) and not said.by_state:
            missing.append(state.group(0))  # "the cup or the bowl, whichever one is empty" read as either
        clause = _IDLE_ALL.sub(" ", _IDLE_CONDITION.sub(" ", clause))
        missing.extend(  # "in front of the basket, behind it" read with one relation
            token
            for token in re.findall(r"[a-z_]+", clause)
            if token in _RELATION_TOKENS and _DIRECTION[token] not in said.directions
        )
        words = re.findall(r"[a-z0-9]+", clause)
        for i, word in enumerate(words):
            if word in guessed and not asking:
                continue
            span = know.noun_span(words[max(0, i - 2) : i + 1])
            if span is not None:
                if not _inside_longer_noun(words, i, know) and not _kind_said(span[0], said, know):
                    missing.append(word)
                continue
            members = know.category_members(word)
            if members and not said.any_kind and not (set(members) & said.kinds):
                missing.append(word)
            elif word in lex.colours and _attributive(words, i, know, lex):
                if lex.colours[word] not in said.colours and not said.by_colour_rule:
                    missing.append(word)
            elif word in lex.sizes and _attributive(words, i, know, lex) and not said.sized:
                missing.append(word)
            elif (polarity := _said_polarity(word, words[i + 1 : i + 2], lex)) is not None and not (
                polarity in said.polarities
                or "any" in said.polarities
                or (not said.polarities and word not in lex.superlatives)
            ):
                missing.append(word)  # "the largest box - smallest, sorry -" read as the largest
            elif word in _COUNT_WORDS and not said.many:
                missing.append(word)
            elif _number(word, lex) > 1 and _counts_a_noun(words, i, know) and not said.many:
                missing.append(word)
            elif word in _CONDITION_WORDS and not said.conditional:
                missing.append(word)
    return list(dict.fromkeys(missing))


def _requests(text: str) -> Iterator[tuple[str, bool]]:
    """The clauses of ``text`` that may ask for something, without the parts that are not requests, and
    whether a request verb opens one of their pieces."""
    request = _request_start()
    for clause in re.split(r"[.;!?:]+", text):
        pieces = [p.strip() for p in clause.split(",")]
        asks = [bool(request.match(p)) for p in pieces]
        if not any(asks) and (_FINITE.search(clause) or _noun_then_verb(clause)):
            continue  # a statement: the setting or a reason
        kept = []
        for piece, asking in zip(pieces, asks, strict=True):
            if (
                not asking
                and _FINITE.search(piece)
                and not re.match(
                    r"(?:it|they|that) (?:is|are) (?:the|a|an|my)\b|i mean\b|(?:if|unless|once|provided|whenever)\b",
                    piece,
                )
            ):
                continue  # "..., which is mine", "..., she can't reach it"
            for pattern in (_REASON, _STAYS, _HIDDEN, _NOT_MEANT, _UNCOVER, _PURPOSE):
                piece = pattern.sub(" ", piece)
            kept.append(piece)
        yield " , ".join(kept), any(asks)


_MOTION_PARTICLES = frozenset({"off", "over", "away", "around", "out", "down", "into", "onto", "about"})


def _noun_then_verb(clause: str) -> bool:
    """A noun followed by a verb in -s ("the glue rolls off everything"): a statement."""
    know = _knowledge()
    words = re.findall(r"[a-z]+", clause)
    for a, b, c in zip(words, words[1:], [*words[2:], ""], strict=False):
        if (
            know.noun_span([a])
            and b.endswith("s")
            and (not (know.noun_span([b]) or know.category_members(b)) or c in _MOTION_PARTICLES)
            and b not in ("is", "as", "please", "pls", "thanks", "plus", "its", "this", "us")
        ):
            return True
    return False


@functools.cache
def _request_start() -> re.Pattern[str]:
    lex = _lexicon()
    verbs = sorted(
        {v for frame in ("hold", "place", "stack") for v in lex.verbs[frame]} | {"give", "hand", "pass"},
        key=len,
        reverse=True,
    )
    return re.compile(rf"{_FILLERS}{_ASKING}{_FILLERS}(?:{'|'.join(re.escape(v) for v in verbs)})\b")


def _kind_said(kind: str, said: _Said, know) -> bool:
    if kind in said.kinds:
        return True
    record = know.kinds.get(kind)
    return record is not None and any(
        all(record.has(p) > 0 for p in s.predicates) and (not s.any_of or any(record.has(p) > 0 for p in s.any_of))
        for s in said.by_property
    )


def _inside_longer_noun(words: list[str], i: int, know) -> bool:
    """Word ``i`` begins a longer noun ("glue" of "glue stick")."""
    longer = know.noun_span(words[max(0, i - 1) : i + 2]) if i + 1 < len(words) else None
    return longer is not None and longer[1] >= 2


def _attributive(words: list[str], i: int, know, lex) -> bool:
    """A colour or size word said of a noun ("the black one", "the big red box"), not "going brown"."""
    for word in words[i + 1 : i + 4]:
        if word in ("one", "ones", "thing", "things", "object", "objects", "item", "items") or know.noun_span([word]):
            return True
        if know.category_members(word):
            return True
        if word not in lex.colours and word not in lex.sizes:
            return False
    return False


def _said_polarity(word: str, following: list[str], lex) -> str | None:
    """Whether a size or superlative word asks for small things (low), middling (mid) or large (high);
    None for other words and for a size that is a bar to clear ("big enough")."""
    if word in lex.superlatives:
        return _POLARITY[str(lex.superlatives[word])]
    if word in lex.sizes and following != ["enough"]:
        return _POLARITY[str(lex.sizes[word])]
    return None


def _number(word: str, lex) -> int:
    """The count a word says ("two", "3"), else 0."""
    return int(word) if word.isdigit() else lex.numbers.get(word, 0)


def unplaceable_destinations(goal) -> list[str]:
    """Destinations a placement cannot go to: several places at once ("put everything sharp in everything
    sticky", a correction read as the destination's) or any object at all. No reading of the batteries has one
    that is right."""
    return [
        n.dest.text
        for n in _steps(goal)
        if isinstance(n, Place)
        and (not n.dest.one or (n.dest.kinds is None and not (n.dest.predicates or n.dest.any_of or n.dest.pronoun)))
    ]


def _steps(goal) -> Iterator:
    """The steps of ``goal``: itself, those in order, and a condition's branches."""
    if goal is None:
        return
    yield goal
    for part in (*getattr(goal, "steps", ()), getattr(goal, "then", None), getattr(goal, "otherwise", None)):
        yield from _steps(part)


def unnamed_ones(goal) -> list[str]:
    """The phrases "the one ..."/"that one" the goal reads as any object at all ("there are a few green cups;
    take the one closest to the bowl" read as whatever is closest to the bowl): 'one' stands for a noun said
    elsewhere, and a reading that lost it would move anything. Not counted: the odd one out, "one thing"/"one
    of", a colour ("the red one": what the user sees is red), and what an exclusion leaves out ("all the cups
    except the smallest one": its kinds are the whole phrase's)."""
    return list(dict.fromkeys(_unnamed_ones(goal)))


def _unnamed_ones(node) -> Iterator[str]:
    if isinstance(node, Selector):
        if (
            node.kinds is None
            and not (node.predicates or node.any_of or node.odd_one_out or node.pronoun or node.colours)
            and (m := _ONE_ANAPHOR.search(node.text))
            and not _ONE_NOT_ANAPHOR.search(node.text)
        ):
            yield m.group(0)
        for relation in node.relations:
            yield from _unnamed_ones(relation.ref)
        return
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        for field in dataclasses.fields(node):
            yield from _unnamed_ones(getattr(node, field.name))
    elif isinstance(node, (list, tuple)):
        for item in node:
            yield from _unnamed_ones(item)


def _counts_a_noun(words: list[str], i: int, know) -> bool:
    follow = words[i + 1 : i + 3]
    return bool(follow) and (follow[0] == "of" or any(know.noun_span([w]) or know.category_members(w) for w in follow))


def _said(nodes: list) -> _Said:
    selectors = [n for n in nodes if isinstance(n, Selector)]
    steps = [n for n in nodes if isinstance(n, (Place, Hold, Stack))]
    return _Said(
        kinds=frozenset(k for s in selectors if s.kinds for k in s.kinds),
        by_property=tuple(s for s in selectors if s.kinds is None and (s.predicates or s.any_of)),
        any_kind=any(s.kinds is None for s in selectors),
        colours=frozenset(c for s in selectors for c in s.colours),
        by_colour_rule=any(
            s.predicates or s.any_of or any(r.kind == "matches_colour" for r in s.relations) for s in selectors
        ),
        sized=any(s.size is not None or s.superlative is not None for s in selectors),
        by_state=any(isinstance(n, Conditional) for n in nodes)
        or any(r.kind in _STATE_RELATIONS for s in selectors for r in s.relations),
        polarities=frozenset(_POLARITY[str(x)] for s in selectors for x in (s.size, s.superlative) if x is not None)
        | ({"any"} if any(s.odd_one_out for s in selectors) else set()),
        directions=frozenset(
            _DIRECTION.get(str(d), str(d))
            for d in (
                *(n.relation for n in nodes if isinstance(n, Place)),
                *(r.kind for s in selectors for r in s.relations),
                *(side for s in selectors for side in s.sides),
            )
        ),
        many=len(steps) > 1 or any(isinstance(n, Stack) for n in nodes) or any(not s.one for s in selectors),
        conditional=any(isinstance(n, Conditional) for n in nodes),
        excluding=any(s.exclude for s in selectors) or any(isinstance(n, Place) and n.keep_out for n in nodes),
    )


def _walk(node) -> Iterator:
    """``node`` and every goal part inside it (steps, selectors, conditions, relations)."""
    yield node
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        for field in dataclasses.fields(node):
            yield from _walk(getattr(node, field.name))
    elif isinstance(node, (list, tuple, frozenset, set)):
        for item in node:
            yield from _walk(item)


@functools.cache
def _lexicon():
    return lexicon_mod.load()


_PREDICATES_OF: dict[tuple[int, str], tuple[str, ...]] = {}


def _word_predicates(know, word: str) -> tuple[str, ...]:
    """``know.predicates_for(word)``, kept per knowledge base and word (one word's rules do not change)."""
    key = (id(know), word)
    if key not in _PREDICATES_OF:
        _PREDICATES_OF[key] = know.predicates_for(word)
    return _PREDICATES_OF[key]


@functools.cache
def _verb_words() -> frozenset[str]:
    lex = _lexicon()
    return frozenset(w for phrases in lex.verbs.values() for p in phrases for w in p.split())


def _knowledge():
    return knowledge_mod.load()  # cached by its files; PIGEY_OFFLINE_KNOWLEDGE chooses them


# -- corrections -------------------------------------------------------------------------------------

# a mark that takes back what was just said, where a clause may begin (", sorry, the pink one",
# "the bowls... no, the cups", "or rather the glue"); "no" only where it is no determiner ("no banana")
_TAKEN_BACK = re.compile(
    r"(?:[,;:.!?(-]|\b(?:or|oh|hmm+|um+|uh+|er+|well))\s*"
    r"\b(?P<mark>sorry|oops|i mean|i meant|actually|wait|hold on|hang on|scratch that|make that|make it|or rather|"
    r"on second thoughts?|my bad|my mistake|correction|nope|"
    r"no(?=\s*(?:[,.!:;)-]|$|(?:the|a|an|just|only|wait|sorry|actually|i mean)\b)))\b"
)
# any word a mark begins with, wherever it stands (a quick test before normalising: most instructions have none)
_ANY_MARK = re.compile(
    r"\b(?:sorry|oops|mean|meant|actually|wait|hold|hang|scratch|make|rather|second|bad|mistake|correction|nope|no)\b"
)
# what a correction says is not meant, or drops: "not the red one", "forget the glue", "leave the tape"
_DROPPED = re.compile(
    r"\b(?:not|except|but|forget|leave|never mind|skip|without|instead of|rather than|other than)\b[^,]*"
)
# "- actually, only if the cup is empty": a condition added to the request, not a correction of it
_ADDS_CONDITION = re.compile(r"[\s,]*(?:only |but only |just )?(?:if|unless|once|provided|when|as long as)\b")
# "oh wait, before that, put the scissors in the box": a step added, not a correction
ADDS_STEP = re.compile(r"[\s,]*(?:before (?:that|this|doing that|you do that)|after (?:that|this)|then|also)\b")


def unapplied_corrections(instruction: str, read_text: str) -> list[str]:
    """The correction marks of ``instruction`` ("sorry", "no", "i mean", ...) whose correction the reader's
    text (``read_text``) does not carry: a mark left in the read text before words that name something
    ("put one block, actually make it all of the blocks, in the basket": nothing was taken back), or a
    replacement said after a mark that the read text lost ("the purple doll (sorry, the pink one)" read
    as the purple doll). Both texts are normalised here."""
    if not _ANY_MARK.search(instruction.lower()):
        return []  # no mark at all (most instructions): nothing to normalise
    said = normalise(instruction)
    read = normalise(read_text)
    found = [
        m.group("mark")
        for m in _marks(read)
        if _names(after := _clause_after(read, m.end()))
        and not _ADDS_CONDITION.match(after)
        and not ADDS_STEP.match(after)
    ]
    in_read = _names(read)
    marks = list(_marks(said))
    if marks:  # the last correction: an earlier one may itself be taken back ("no, the knife. actually no, ...")
        replacement = _replacement(said, marks[-1].end())
        adds_step = ADDS_STEP.match(said, marks[-1].end())
        if not _FINITE.search(replacement) and not _names(replacement) <= in_read and not adds_step:
            found.append(marks[-1].group("mark"))  # (a finite verb: "no, the cup is too small": a reason)
    return list(dict.fromkeys(found))


def _marks(text: str) -> Iterator[re.Match]:
    """The marks of ``text`` said after something that names a thing (not "oh no, sorry, i typed it wrong:")."""
    for m in _TAKEN_BACK.finditer(text):
        if _names(text[: m.start("mark")]):
            yield m


def _clause_after(text: str, start: int) -> str:
    rest = text[start:]
    end = re.search(r"[.;!?]", rest)
    return rest[: end.start()] if end else rest


def _replacement(text: str, start: int) -> str:
    """What a correction says instead: the words after its mark up to the next mark or sentence end, and
    up to the first comma after a word that names something ("no, just two, in the basket": "just two"),
    without what it says is not meant."""
    clause = _clause_after(text, start)
    following = _TAKEN_BACK.search(clause)
    if following:
        clause = clause[: following.start()]
    pieces, kept = clause.split(","), []
    for piece in pieces:
        kept.append(_DROPPED.sub(" ", piece))
        if _names(kept[-1]):
            break
    return " , ".join(kept)


def _names(text: str) -> set[tuple[str, str]]:
    """What ``text`` names: object kinds and categories, colours, sizes and superlatives (by their sense),
    relations of direction and properties ("sticky": the knowledge predicates a word asks for)."""
    know, lex = _knowledge(), _lexicon()
    words = re.findall(r"[a-z0-9_]+", text)
    out: set[tuple[str, str]] = set()
    for i, word in enumerate(words):
        span = know.noun_span(words[max(0, i - 2) : i + 1])
        if span is not None:
            if not _inside_longer_noun(words, i, know):
                out.add(("kind", span[0]))
        elif know.category_members(word):
            out.add(("category", word))
        elif word in lex.colours:
            out.add(("colour", lex.colours[word]))
        elif (polarity := _said_polarity(word, words[i + 1 : i + 2], lex)) is not None:
            out.add(("size", polarity))
        elif word in _DIRECTION:
            out.add(("direction", _DIRECTION[word]))
        elif word in lex.sides:
            out.add(("direction", str(lex.sides[word])))
        elif word not in _verb_words() and (predicates := _word_predicates(know, word)):
            out.update(("property", p) for p in predicates)  # "i mean everything sticky" (not "you cut out")
    return out

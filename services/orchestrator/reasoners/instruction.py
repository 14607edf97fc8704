"""Instruction understanding for the offline reasoner: words in, a typed goal (:mod:`.goal`) out.

Design: a two-stage reader. :mod:`.reader` is a token-level front end against the closed
vocabulary (:mod:`.lexicon`, :mod:`.knowledge`): texting forms, spelling tolerance, hedges,
numbered steps, corrections, statements and wishes become the plain imperative this module reads.
This module is the clause grammar: it splits sentences and clauses at order, condition and
reference cues, reads each clause's frame (verb, object phrase, destination), and reads noun
phrases slot by slot (quantity, attributes, relations, exclusion, head noun), skipping words a
phrase does not need (noted in :attr:`ParseContext.notes`) and refusing an unknown object by name.
The clause patterns are still regular expressions over the normalised text, not a full grammar:
wordings outside them are refused (or, rarely, misread), which the blind batteries measure.

What the clause grammar reads:

- verbs: pick up / grab / take / lift / grasp / fetch / get (hold), put / place / set / drop /
  move / leave / lay / transfer / stick (place), stack / nest / pile (stack)
- prepositions: in / into / inside / within (``in``), on / onto / on top of / atop / over (``on``)
- noun phrases (:class:`Selector`): a named kind ("the doll", "the green bowl"), a category
  ("a container", "toys"), a generic noun ("object", "item", "something", "everything") with a
  descriptive clause read by the knowledge rules ("something you would put in ratatouille"),
  colours with disjunction ("a red or a blue object"), size words, superlatives ("the smallest
  object"), exclusion ("everything except the cup"), odd-one-out ("the object that doesn't belong"),
  quantity (existential "a", universal "all"/"every"/plural with "the", counts "exactly 2"),
  relations ("the bowl next to the cup", "the bowl that contains the most items", "the bowl
  that matches its color", "the smallest container it still fits in", "an empty plate"), sides
  from the robot's point of view ("the bowl on the left", "the rightmost cup", "the block to the
  left of the cup", "the bowl in front of the plate", "the cup behind the basket", "the middle one"),
  where an object is now ("the doll in the bowl", "everything on the plate", "the mug off the plate")
- structure: "first ... then ..." and several sentences (:class:`InOrder`), order words inside a
  sentence ("..., but first ...", "... last"), "before"/"after"; "if X, A; otherwise B", "A if X",
  "A unless X", "A. If there is no X, B", "Is the mug empty? If so, A" (:class:`Conditional`);
  "restore everything to how it was" (:class:`Restore`); "replay what I demonstrated" (:class:`Imitate`)
- discourse: "it"/"that"/"all of them" refer back to what an earlier clause, statement or question
  named; "put the scissors in too" reuses the last destination; "something for that" reuses a
  purpose stated before ("I need to cut some string").

:func:`parse` raises :class:`ReasonerError` naming the part it did not understand.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable
from typing import Any

from ..errors import ReasonerError
from . import lexicon
from .coverage import unaccounted, unapplied_corrections, unnamed_ones, unplaceable_destinations
from .goal import (
    ALL,
    LOCATORS,
    ONE,
    Condition,
    Conditional,
    Exactly,
    Extreme,
    Goal,
    Hold,
    Imitate,
    InOrder,
    Operate,
    Place,
    Placement,
    Quantity,
    Rel,
    Relation,
    Restore,
    Selector,
    Side,
    Size,
    Stack,
    Step,
    Test,
)
from .knowledge import load
from .lexicon import singular
from .reader import Reading, read
from .spelling import suggest
from .wording import normalise, sentences

LEXICON = lexicon.load()
PICK = LEXICON.verb_pattern("hold")
PLACE = LEXICON.verb_pattern("place")
STACK = LEXICON.verb_pattern("stack")
PREP_IN = set(LEXICON.prepositions["in"])
PREP_ON = set(LEXICON.prepositions["on"])
PREP_TO = set(LEXICON.prepositions["to"])
COLOURS = set(LEXICON.canonical_colours)
COLOUR_SYNONYMS = {w: c for w, c in LEXICON.colours.items() if w != c}
SIZE_WORDS = dict(LEXICON.sizes)
SMALLEST = {w for w, c in LEXICON.superlatives.items() if c == "min"}
BIGGEST = {w for w, c in LEXICON.superlatives.items() if c == "max"}
GENERIC = set(LEXICON.generic)
UNIVERSAL_WORDS = set(LEXICON.universal)
NUMBERS = dict(LEXICON.numbers)
FILLER = set(LEXICON.fillers)
PRONOUNS = set(LEXICON.pronouns)
MASS_NOUNS = LEXICON.mass_nouns


# -- the goal (reasoners/goal.py) -------------------------------------------------------------------


def _rel(kind: str, ref: Selector | None = None) -> Relation:
    return Relation(Rel(kind), ref)


def _pair(ctx: ParseContext, a: str, b: str) -> Selector:
    """The two references of "between A and B", as one selector naming both (plain objects only)."""
    first, second = _selector(ctx, a), _selector(ctx, b)
    for side in (first, second):
        if side.kinds is None or side.relations or side.predicates or side.any_of or side.exclude:
            raise _error(ctx, side.text, "'between' needs two plainly named objects ('between the plate and the bowl')")
    return Selector(
        text=f"{first.text} and {second.text}",
        kinds=first.kinds | second.kinds,
        colours=first.colours | second.colours,
        quantity=ALL,
    )


def _quantity(q: str | int) -> Quantity:
    return ONE if q == "one" else ALL if q == "all" else Exactly(int(q))


_NO_RULE = "no object knowledge rule matches this description"


def _error(ctx: ParseContext | str, part: str, why: str) -> ReasonerError:
    instruction = ctx if isinstance(ctx, str) else ctx.instruction
    return ReasonerError(f"the offline reasoner did not understand {part!r} in {instruction!r}: {why}")


# -- top level --------------------------------------------------------------------------------------

_RESTORE = re.compile(
    r"\b(?:restore|put (?:everything|all|them|it|things|the objects)(?: \w+)? back|how (?:it|they|things|everything) "
    r"(?:was|were|looked)|original (?:position|place|arrangement|layout|state|spot)s?|where (?:they|it) (?:was|were) "
    r"(?:at|in) the (?:start|beginning)|undo the shuffle|reset (?:the|everything) to|"
    r"(?:starting|initial|(?:the|its|their|original) (?:start|first)) (?:position|place|spot|location|arrangement|"
    r"layout)s?|"
    r"(?:position|place|spot) (?:it|they) (?:started|began|was|were) (?:in|at|from)|how (?:it|they|everything) started|"
    r"(?:put|set|move) every(?: last| single)? (?:thing|object|item) back|"
    r"reset (?:the table|the scene|everything|things)(?: back)? to|the way (?:it|they|things|"
    r"everything) (?:was|were)|back (?:the way|as) (?:it|they) (?:was|were)|undo (?:whatever|what|the|my|any|all)\b|"
    r"where (?:it|they|each one|everything) (?:started|began)|how it (?:looks|is) (?:right )?now|take note of where|"
    r"look(?:s)? (?:like|the way|as) (?:it|they) (?:does|do|is|are|looks?) (?:right )?now|"
    r"(?:like|how|as) (?:it|they|everything|things) (?:was|were|looked) (?:before|at first|earlier)|"
    r"(?:look|be|end up) (?:exactly |just )?(?:like|how|the way|as) (?:it|they|everything) (?:did|was|were|looked) "
    r"(?:this morning|before|earlier|at the start|at first|yesterday|an hour ago)|"
    r"looks? like (?:it does )?now|the way (?:it|they|everything) (?:is|are|looks?) (?:right )?now|"
    r"(?:to|back to) where (?:it|they|everything) (?:is|are) (?:right )?now|undo (?:it|that|this|the mess|"
    r"my changes)\b|"
    r"\b(?:reset|return|restore) (?:the table|everything|the scene|things) to this\b|where you first saw (?:it|"
    r"them|each)|"
    r"back where (?:it was|they were|you found)\b)"
)
_IMITATE = re.compile(
    r"\b(?:(?:watch|see|follow|copy|repeat|after|from|observe) (?:my|the|this|a) demo\w*|"
    r"(?:i will|let me|i am going to) (?:give you |do |show you )?(?:a )?demo\w*|demonstrat\w*|replay|imitate|"
    r"mimic|copy (?:what|my|the moves)|repeat (?:what|my|the moves)|"
    r"do what i (?:did|do|showed)|same moves|watching me|doing the same|show you what to do|watch and (?:copy|repeat)|"
    r"do exactly the same|"
    r"do what i am (?:about to|going to) (?:show|do)|"
    r"repeat exactly what|do exactly (?:the same|what i)|(?:copy|repeat|do) (?:exactly )?what i am (?:about to|"
    r"going to)|what i showed|watch me|do the same(?! (?:with|for|to)\b)|"
    r"(?:i will|let me) show you|"
    r"watch what i do|copy (?:it|that|me)|do exactly that|see how i move|"
    r"follow my (?:example|lead)|repeat the same|same steps|copy me|do it the same way|"
    r"the same way (?:as )?i (?:do|did)|"
    r"(?:look at|see|watch) how i (?:rearrange|arrange|move|place|put|do)|what my hands do|copy (?:exactly )?what i do|"
    r"replicate (?:them|it|my|the|what)|do as i do|do as i did|"
    r"(?:show you|do it once|watch)\b.*?\byou (?:repeat|copy|redo) (?:it|that|them|the same))"
)


@dataclasses.dataclass
class ParseContext:
    """Everything a clause may need from the rest of the instruction, passed explicitly: the instruction
    (for messages), the objects named so far (``named[0]`` is what "it" refers back to), the latest
    placement ("put the scissors in too": the same destination), a purpose stated ("I need to cut some
    string, hand me something for that"), whether descriptive clauses may be read by meaning (the
    embedding fallback), and what the reader corrected or skipped (``notes``, shown in the trace)."""

    instruction: str
    by_meaning: bool = False
    named: list[Selector] = dataclasses.field(default_factory=list)
    last_place: tuple[str, Selector] | None = None
    purpose: str | None = None
    present: Selector | None = None  # inside "if there is a X, ...": the X, what "it" names first
    stated: Selector | None = None  # the subject of the latest statement ("i finished my drink"), set in ``named``
    described: Selector | None = None  # a statement's subject with a colour or size, said before any action
    acted: bool = False  # an action clause has been read
    notes: list[str] = dataclasses.field(default_factory=list)
    reading: Reading | None = None  # the whole instruction as the reader read it (set once, at the top)


def parse(instruction: str) -> Goal:
    """The goal an instruction asks for. Raises :class:`ReasonerError` naming the part not understood."""
    return understand(instruction)[0]


def understand(instruction: str) -> tuple[Goal, list[str]]:
    """The goal an instruction asks for, and what the reader corrected or skipped on the way ("read 'bananna'
    as 'banana'", "ignored 'shiny' ..."). Raises :class:`ReasonerError` naming the part not understood.

    Descriptive clauses are read by the keyword rules of object knowledge; only when the whole
    instruction fails that way is it parsed again with the embedding fallback for clauses no rule
    covers (so a trial reading, such as splitting at the wrong "to", never succeeds by a guess).
    """
    ctx = ParseContext(instruction)
    try:
        return _accounted(ctx, _parse_sentences(ctx)), ctx.notes
    except ReasonerError as first:
        if _NO_RULE not in str(first):
            raise
        ctx = ParseContext(instruction, by_meaning=True)
        try:
            return _accounted(ctx, _parse_sentences(ctx)), ctx.notes
        except ReasonerError:
            raise first from None


def _as_goal(steps: list[Step]) -> Goal:
    """The steps as one goal: the step itself when there is one."""
    return steps[0] if len(steps) == 1 else InOrder(tuple(steps))


def _per_step(goal: Goal, change: Callable[[Step], Step]) -> Goal:
    """``goal`` with ``change`` applied to its step, or to each step of a sequence."""
    if isinstance(goal, InOrder):
        return InOrder(tuple(change(step) for step in goal.steps))
    return change(goal)


def _said_once(goal: Goal) -> Goal:
    """A step said twice in a row is done once ("put the glue in the basket, the glue goes in the basket", "need the
    mouse, pass it over": the request and its restatement; doing it again would move nothing, or pick it up and put
    it back)."""
    if not isinstance(goal, InOrder):
        return goal
    steps: list[Step] = []
    for step in goal.steps:
        if not steps or _wordless(step) != _wordless(steps[-1]) or not isinstance(step, (Place, Stack, Hold)):
            steps.append(step)
    return _as_goal(steps)


# a relation an object is chosen by, and the placement that would leave it where it is
_SAME_PLACE = {
    Rel.NEXT_TO: Placement.BESIDE,
    Rel.LEFT_OF: Placement.LEFT_OF,
    Rel.RIGHT_OF: Placement.RIGHT_OF,
    Rel.IN_FRONT_OF: Placement.IN_FRONT_OF,
    Rel.BEHIND: Placement.BEHIND,
}


def _as_stated(goal: Goal, stated: Selector | None) -> Goal:
    """A bare "the X" of a step is the X a statement described ("the pink bunny is her favourite, so put the bunny
    to the right of the basket": the pink bunny)."""
    if stated is None:
        return goal

    def described(s: Selector) -> Selector:
        bare = (
            s.kinds == stated.kinds
            and s.one
            and not (s.colours or s.size or s.superlative or s.relations or s.sides or s.predicates or s.pronoun)
            and not (s.exclude or s.any_of or s.odd_one_out)
        )
        return dataclasses.replace(stated, quantity=s.quantity) if bare else s

    def step_described(step: Step) -> Step:
        if isinstance(step, Place):
            return dataclasses.replace(step, obj=described(step.obj), dest=described(step.dest))
        if isinstance(step, Hold):
            return dataclasses.replace(step, obj=described(step.obj))
        return step

    return _per_step(goal, step_described)


def _wish_not_description(goal: Goal) -> Goal:
    """An object chosen as already standing where it is to be put is the wish said twice ("want the tape next to
    the glue, so put it beside the glue": the tape, put beside the glue), not a description: moving the one
    already there would do nothing."""

    def without_standing(step: Step) -> Step:
        if not isinstance(step, Place):
            return step
        kept = tuple(
            r
            for r in step.obj.relations
            if not (
                r.ref is not None
                and _SAME_PLACE.get(r.kind) == step.relation
                and _wordless(r.ref) == _wordless(step.dest)
            )
        )
        return (
            step
            if kept == step.obj.relations
            else dataclasses.replace(step, obj=dataclasses.replace(step.obj, relations=kept))
        )

    return _per_step(goal, without_standing)


def _instead_replaces(goal: Goal, text: str) -> Goal:
    """A later step that moves an object "instead" replaces the earlier step on that object ("put the banana
    in the bowl - oh, the bowl is full - put it on the plate instead": the plate alone)."""
    if not isinstance(goal, InOrder) or not re.search(r"\binstead\b(?! of)", text):
        return goal
    last = goal.steps[-1]
    if not isinstance(last, (Place, Hold)):
        return goal
    steps = [
        step
        for step in goal.steps[:-1]
        if not (isinstance(step, (Place, Hold)) and _wordless(step.obj) == _wordless(last.obj))
    ]
    steps.append(last)
    return _as_goal(steps)


def _wordless(node: Any) -> Any:
    """``node`` with the wording of its phrases blanked (the same goal said in other words compares equal)."""
    if isinstance(node, Selector):
        return dataclasses.replace(
            node,
            text="",
            exclude=tuple(_wordless(x) for x in node.exclude),
            relations=tuple(dataclasses.replace(r, ref=_wordless(r.ref)) for r in node.relations),
        )
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        return dataclasses.replace(
            node, **{f.name: _wordless(getattr(node, f.name)) for f in dataclasses.fields(node) if f.init}
        )
    if isinstance(node, tuple):
        return tuple(_wordless(x) for x in node)
    return node


def _accounted(ctx: ParseContext, goal: Goal) -> Goal:
    """``goal``, unless the instruction names something it does not carry, or takes back something the
    reading still does (:mod:`.coverage`): then refuse rather than act on part of the request."""
    reading = ctx.reading or read(ctx.instruction)
    goal = _said_once(_as_stated(_wish_not_description(goal), ctx.described))
    guessed = frozenset(m.group(1) for note in reading.notes if (m := re.fullmatch(r"read '.+' as '(.+)'", note)))
    marks = unapplied_corrections(ctx.instruction, reading.text)
    if marks:
        raise _error(
            ctx,
            marks[0],
            "the reading found does not carry what the correction changes, so the robot could act on what was "
            "taken back; say the request again as it should be done, e.g. 'put the pink doll in the cup'",
        )
    places = unplaceable_destinations(goal)
    if places:
        raise _error(
            ctx,
            places[0],
            f"{places[0]!r} is read as where the object goes, and it names no one place; say where it goes, e.g. "
            "'put everything sticky in the box'",
        )
    ones = unnamed_ones(goal)
    if ones:
        raise _error(
            ctx,
            ones[0],
            f"{ones[0]!r} stands for an object said elsewhere, and the reading found would take any object at all; "
            "name it, e.g. 'take the green cup closest to the bowl'",
        )
    left = unaccounted(normalise(reading.text), goal, guessed)
    if left:
        words = ", ".join(repr(w) for w in left)
        raise _error(
            ctx,
            left[0],
            f"the only reading found leaves out {words}, so the robot would do only part of what was asked; "
            "say each request in full, e.g. 'put the glue on the box, then put the tape on the box'",
        )
    return _instead_replaces(goal, ctx.instruction.lower())  # after the check: the replaced step's words were read


def _parse_sentences(ctx: ParseContext) -> Goal:
    instruction = ctx.instruction
    reading = read(instruction)
    if ctx.reading is None:
        ctx.reading = reading
    ctx.notes.extend(reading.notes)
    text = normalise(reading.text)
    if not text:
        raise _error(ctx, instruction, "the instruction is empty")
    thrown = re.search(
        r"\b(?P<verb>throw|toss|chuck|fling|lob)\b[^.!?;]*?\b(?:to|at|over to) (?:me|us|him|her|them)\b", text
    )
    if thrown:  # "throw the bunny to me": no skill throws to a person
        raise _error(
            ctx,
            thrown.group(0),
            f"the robot cannot {thrown.group('verb')} things to people; it can hand an object over ('give me the X')",
        )
    if _RESTORE.search(text):
        said = sentences(text)
        restoring = [i for i, sentence in enumerate(said) if _RESTORE.search(sentence)]
        if len(said) == 1 or len(restoring) != 1:
            return Restore()
        # "1. put everything back where it started 2. then pass me the mouse": the restore is one of the steps
        before = ". ".join(said[: restoring[0]])
        after = ". ".join(_SEQUENCING.sub("", s) for s in said[restoring[0] + 1 :])
        try:
            parts = [_parse_sentences(dataclasses.replace(ctx, instruction=p)) for p in (before, after) if p]
        except ReasonerError:
            return Restore()  # the other sentences are the setting ("remember the scene. ...")
        steps = [*([parts.pop(0)] if before else []), Restore(), *parts]
        return InOrder(tuple(s for step in steps for s in (step.steps if isinstance(step, InOrder) else (step,))))
    explained = re.search(r"\bdo (?:exactly )?the same(?: thing)?\s*[:\u2014\u2013-]\s*(?P<what>\S.*)$", text)
    if explained:  # "I'd like you to do the same: stack the blocks": what 'the same' is, said after the colon
        try:
            return _parse_sentences(dataclasses.replace(ctx, instruction=explained.group("what")))
        except ReasonerError:
            pass
    if _IMITATE.search(text):
        said = sentences(text)
        copying = [i for i, sentence in enumerate(said) if _IMITATE.search(sentence)]
        if len(said) > 1 and copying == [len(said) - 1]:  # "1. put the mouse in front of the box 2. then copy me"
            try:
                first = _parse_sentences(dataclasses.replace(ctx, instruction=". ".join(said[:-1])))
            except ReasonerError:
                return Imitate()
            return InOrder((*(first.steps if isinstance(first, InOrder) else (first,)), Imitate()))
        return Imitate()
    steps: list[Step] = []
    unused: list[str] = []
    asked: Condition | None = None  # "Is the mug empty? If so, ...": the question is the condition
    for sentence in sentences(text):
        question = _yes_no_question(ctx, _SEQUENCING.sub("", sentence))
        if question is not None:
            asked = question
            ctx.named[:] = [question.subject]
            continue
        if asked is not None:  # "2. if there is, ...": the list's order word before the answer to the question
            sentence = re.sub(r"^(?:then|next|and then)\s+(?=if\b)", "", sentence)
        m = re.match(
            r"^(?:if so|if yes|if there is one|if there are some|if there are any|if it is|if they are|if there is|"
            r"if there are|if it does|then)\b,?\s*(?P<rest>.+)$",
            sentence,
        )
        if m and asked is not None:
            pieces = re.split(r"[;,]\s*(?:if no|if not|otherwise|else)\b,?\s*", m.group("rest"), maxsplit=1)
            then_text, else_text = pieces[0], (pieces[1] if len(pieces) > 1 else None)
            then = _actions(ctx, then_text, asked.subject)
            otherwise = _actions(ctx, else_text, asked.subject) if else_text else None
            steps.append(Conditional(asked, then, otherwise))  # "If yes, A; if no, B."
            asked = None
            continue
        m = re.match(
            r"^(?:if not|if no|if it is not|if they are not|if there is not|if there are not)\b,?\s*(?P<rest>.+)$",
            sentence,
        )
        if m and asked is not None:
            otherwise = _actions(ctx, m.group("rest"), asked.subject)
            steps.append(Conditional(asked, None, otherwise))  # type: ignore[arg-type]
            asked = None
            continue
        swapped = (
            _destinations_swapped(steps[-1])
            if steps and sentence == "reverse the placements" and not _ORDER_SAID.search(ctx.instruction.lower())
            else None
        )
        if swapped is not None:  # "the tape in the bowl and the glue in the box - other way round": tape in the box
            steps[-1] = swapped
            continue
        if re.fullmatch(r"reverse the (?:order|placements)", sentence) and steps:  # "A, then B - no, reverse that"
            last = steps.pop()
            steps.extend(reversed(last.steps) if isinstance(last, InOrder) else (last,))
            if not isinstance(last, InOrder) and len(steps) > 1:
                steps[-2:] = steps[-2:][::-1]
            elif isinstance(last, Place) and len(steps) == 1 and last.dest.kinds and not last.obj.universal:
                # "put the yellow block on the red block - no, the other way round": the red one on the yellow
                steps[-1] = dataclasses.replace(last, obj=last.dest, dest=last.obj)
            continue
        m = re.fullmatch(r"do (?P<x>(?:the |a |an |my )?[a-z]+) first", sentence)
        if m and steps:  # "A, then B - no, B goes first" (the reader's "do B first")
            moved = _first_done(ctx, steps, m.group("x"))
            if moved is not None:
                steps[:] = moved
                continue
        m = re.match(
            r"^(?:(?:then|and|oh|also|wait|actually|sorry|oops|hmm+|um+)\b,? )*(?:but )?"
            r"(?:before (?:that|this|doing that|you do that|you do)|first of all|"
            r"but first),? (?P<rest>.+)$",
            sentence,
        )
        if m and steps:  # "Put the knife in the box. Before that, put the scissors in the box."
            earlier = _sentence(ctx, m.group("rest"), steps)
            if earlier is not None:
                steps.insert(len(steps) - 1, earlier)
                continue
        m = re.match(r"^(?:then |next |and )?do the same (?:with|for|to) (?P<x>.+)$", sentence) or re.match(
            r"^(?:then|next|and then|after that|and|also|now)\b,? (?P<x>(?:the|a|an|my|your|all|every|"
            r"both)\b[a-z_ ]*)$",
            sentence,
        )
        if (
            m
            and not sentence.startswith(("do ", "then do", "next do", "and do"))
            and re.search(
                r"\s(?:in|into|inside|on|onto|on top of|beside|next to|near|behind_of|in_front_of|left_of|right_of)\s+"
                r"(?:the|a|an|my|your|that|this|those|these)\b",
                m.group("x"),
            )
        ):  # "1. put the banana on the plate 2. then the eggplant in the bowl": a placement of its own
            sentence, m = f"put {m.group('x')}", None
        last = steps[-1].steps[-1] if steps and isinstance(steps[-1], InOrder) else (steps[-1] if steps else None)
        if m and isinstance(last, (Place, Hold)):  # "Put the knife in the box. Then do the same with the scissors."
            obj = _selector(ctx, m.group("x"))
            ctx.named[:] = [obj]
            steps.append(dataclasses.replace(last, obj=obj))
            continue
        m = re.match(
            r"^(?:(?:then|and) )?(?:otherwise|else|if not|if there (?:is|are) not|if there is none|if there are none|"
            r"if (?:it|they|that) (?:is|are|does|do) not|if (?:it|they) (?:is|are) not "
            r"(?:empty|full|occupied|there))\b,?\s*(?P<rest>.+)$",
            sentence,
        )
        if m and steps and isinstance(steps[-1], Conditional) and steps[-1].then is None:
            cond = steps[-1]  # "1. If there's no X, A. 2. Otherwise B.": B when there is an X
            steps[-1] = Conditional(
                cond.condition, _actions(ctx, m.group("rest"), cond.condition.subject), cond.otherwise
            )
            continue
        if m and steps and isinstance(steps[-1], Conditional) and steps[-1].otherwise is None:
            cond = steps[-1]  # "If X, A. Otherwise, B."
            otherwise = _actions(ctx, m.group("rest"), cond.condition.subject)
            steps[-1] = Conditional(cond.condition, cond.then, otherwise)
            continue
        request = _SEQUENCING.sub("", sentence).strip()
        asked = _UNSUPPORTED_REQUEST.match(request)
        # "plug in the mouse": an action no skill does, on an object, is that action (not "a plug in the mouse")
        # (unless it is a skill on a seen object for the VLA: "open the top drawer")
        if asked and _ON_AN_OBJECT.match(request, asked.end()):
            if _operate(ctx, sentence) is None:
                _cannot(ctx, sentence, asked)
        step = _sentence(ctx, sentence, steps) or _operate(ctx, sentence)
        if step is None:
            if steps and _SEQUENCING.match(sentence):  # "... Then dance.": an order it cannot follow
                raise _error(ctx, _SEQUENCING.sub("", sentence), "expected an action such as 'put the X in the Y'")
            if asked:
                _cannot(ctx, sentence, asked)
            unused.append(sentence)
            continue
        if (
            isinstance(step, Conditional)
            and step.then is None
            and steps
            and (not _SEQUENCING.match(sentence) or _falls_back_on(step, steps[-1], sentence))
        ):
            # "A. If there is no X, B": A else B (not "1. A 2. if there is no X, B": two steps of a list)
            step = Conditional(step.condition, steps.pop(), step.otherwise)
        steps.append(step)
    steps = _requests_merged(steps)
    if not steps:
        part = unused[0] if unused else text
        raise _error(
            ctx,
            part,
            "expected an action such as 'put the X in the Y', 'pick up the X', 'stack the Xs', "
            "or a restore/replay request",
        )
    return steps[0] if len(steps) == 1 else InOrder(tuple(steps))


def _cannot(ctx: ParseContext, sentence: str, asked: re.Match) -> None:
    """Refuse an action no skill does, by name ("1. cook the eggplant. 2. put it on the plate": not the second
    step without the first), unless the sentence quotes a saying ("measure twice, cut once, my boss used to say"
    asks nothing)."""
    if re.search(r"\b(?:say|says|said|saying)\b", sentence):
        return
    raise _error(
        ctx,
        _SEQUENCING.sub("", sentence).strip(),
        f"the robot cannot {asked.group('verb')}; it can pick things up, put them somewhere, stack "
        "them, hand them over, put things back and copy a demonstration",
    )


# what follows an action's verb when it is done to an object: "plug in the mouse", "wash the cup"
_ON_AN_OBJECT = re.compile(
    r"\s+(?:(?:in|up|out|away|on|off|down)\s+)?(?:the|a|an|my|your|this|that|these|those|all|every|both|it|them)\b"
)
_UNSUPPORTED_REQUEST = re.compile(
    r"^(?:(?:please|just|now|and|then|also|can you|could you|would you)\s+)*"
    rf"(?P<verb>{LEXICON.verb_pattern('unsupported')})\b"
)
_OPERATE = re.compile(
    r"^(?:please |can you |could you )?(?P<verb>open|close|shut|turn on|turn off|switch on|switch off|push|pull|press)"
    r"\s+(?P<x>(?:the|a|an|my)\b.+?)(?:,? please)?\??$"
)
_PART_OF = re.compile(
    r"^(?:the|a|an) (?:[a-z]+ )*?(?:layer|drawer|door|lid|knob|handle|burner|shelf) of (?P<whole>.+)$"
)


_THEN_PLACE = re.compile(r"^(?P<op>.+?),?\s+and (?:then )?(?P<rest>(?:put|place|set|drop|move|store)\b.+)$")


def _operate(ctx: ParseContext, sentence: str, steps: list[Step] | None = None) -> Step | None:
    """ "open the top drawer of the cabinet", "turn on the stove": a skill on one seen object, for the VLA
    (:class:`Operate`); "open the top drawer and put the bowl inside": that skill, then the place, whose
    "inside" means the operated object."""
    compound = _THEN_PLACE.match(sentence.strip())
    if compound:
        first = _operate(ctx, compound.group("op"))
        if first is None:
            return None
        rest = compound.group("rest").strip()
        if re.search(r"\b(?:inside|in|into|on|onto|on top)$", rest):
            rest += " it"  # "put the bowl inside": inside what was just opened
        second = _sentence(ctx, rest, [])
        return None if second is None else InOrder((first, second))
    m = _OPERATE.match(sentence.strip())
    if m is None or re.search(r"\b(?:and|then)\b", m.group("x")):
        return None
    part = _PART_OF.match(m.group("x"))
    verb = {"shut": "close"}.get(m.group("verb"), m.group("verb"))
    try:
        obj = _selector(ctx, part.group("whole") if part else m.group("x"))
    except ReasonerError:
        return None
    knowledge = load()
    if not obj.kinds or not all(verb in knowledge.kinds[k].operations for k in obj.kinds if k in knowledge.kinds):
        return None  # an object knowledge gives no such skill ("open the box" on our tabletop): not understood
    ctx.named[:] = [obj]  # "... and put the bowl inside (it)"
    return Operate(verb, obj, sentence.strip().rstrip("?.! "))


def _falls_back_on(step: Conditional, previous: Step, sentence: str) -> bool:
    """ "1. the blue block in the cup 2. if there's no cup, put it in the bowl instead": a numbered "if there is
    no X" is the fallback of the step before it when it says "instead" or tests what that step uses."""
    if re.search(r"\binstead\b", sentence):
        return True
    kinds = step.condition.subject.kinds or frozenset()
    used = [s for s in (getattr(previous, "obj", None), getattr(previous, "dest", None)) if s is not None]
    return bool(kinds) and any(s.kinds and kinds & s.kinds for s in used)


def _first_done(ctx: ParseContext, steps: list[Step], said: str) -> list[Step] | None:
    """The steps with the one on ``said`` ("the banana") moved first; None when no single step is on it."""
    flat = [s for step in steps for s in (step.steps if isinstance(step, InOrder) else (step,))]
    try:
        wanted = _selector(ctx, said if said.startswith(("the ", "a ", "an ", "my ")) else f"the {said}")
    except ReasonerError:
        return None
    on = [
        i
        for i, s in enumerate(flat)
        if isinstance(s, (Place, Hold, Stack)) and s.obj.kinds and wanted.kinds and s.obj.kinds <= wanted.kinds
    ]
    if len(on) != 1:
        return None
    return [flat[on[0]], *flat[: on[0]], *flat[on[0] + 1 :]]


def _requests_merged(steps: list[Step]) -> list[Step]:
    """A Hold followed by a step on the same object says one thing twice ("I need the detergent. Could you hand
    it over?", "I want my elephant! Put him on the plate!"): the later step alone."""
    out: list[Step] = []
    for step in steps:
        if (
            out
            and isinstance(out[-1], Hold)
            and isinstance(step, (Hold, Place))
            and dataclasses.replace(step.obj, text="") == dataclasses.replace(out[-1].obj, text="")
        ):
            out.pop()
        if out and step == out[-1]:
            continue  # said twice ("put the bunny on the plate. the bunny on the plate")
        out.append(step)
    return out


# the words that start the other branch of a condition ("..., otherwise B", "...; if there isn't, B")
_ELSE = (
    r"(?:otherwise|else|or else|or otherwise|if not|if none|if there (?:is|are) (?:not|none|no)|"
    r"if (?:it|they) (?:is|are|does|do) not)"
)

_MODAL = re.compile(r"\b(?:must|should|make sure|ensure|needs? to|has to|have to)\b")


_SEQUENCING = re.compile(
    r"^(?:first(?:ly)?|second(?:ly)?|third(?:ly)?|then|next|after that|afterwards|finally|lastly|last|and then|and)"
    r"\b[,\s]*"
)
_VERB = rf"(?:{PICK}|{PLACE}|{STACK})\b"
_LEADING_EXCLUSION = re.compile(
    r"^(?:excluding|except(?: for)?|apart from|other than|besides|save for|but not|with the exception of) "
    r"(?P<x>[^,]+), (?P<rest>.+)$"
)


def _yes_no_question(ctx: ParseContext, sentence: str) -> Condition | None:
    """ "is the mug empty", "are there any knives": a condition asked, when it reads as one."""
    m = re.match(
        r"^(?:check|see|find out|look|tell me|verify) (?:whether|if) (?P<statement>.+?)(?: or not)?$", sentence
    )
    if m is not None:  # "check whether the bowl is empty": the same question, as a statement
        try:
            cond, negated = _condition(ctx, m.group("statement"))
        except ReasonerError:
            return None
        return _negate(cond) if negated else cond
    m = re.match(r"^(?:no|not any) (?P<x>[a-z ]+)$", sentence)
    if m is not None:  # "No banana? Then ...": asked whether there is none
        try:
            return Condition(Test.ABSENT, _selector(ctx, m.group("x")))
        except ReasonerError:
            return None
    m = re.match(r"^(?:is|are) (?P<there>there )?(?P<x>.+)$", sentence)
    if m is None:
        return None
    statement = f"there is {m.group('x')}" if m.group("there") else None
    if statement is None:
        parts = re.match(
            r"^(?P<subject>.+?) (?P<state>(?:not )?(?:empty|full|occupied|filled|free|clear))$", m.group("x")
        )
        if parts is None:
            return None
        statement = f"{parts.group('subject')} is {parts.group('state')}"
    try:
        cond, negated = _condition(ctx, statement)
    except ReasonerError:
        return None
    return _negate(cond) if negated else cond


# a condition that finds a thing in a container: what a later "it" names is that thing, not the container
_SOMETHING_IN = re.compile(
    r"^there(?: is|'s| are) (?:already )?(?:something|anything|an object|a thing|an item|stuff) "
    r"(?P<prep>in|inside|on|on top of) (?P<x>(?:the|a|an|my) (?:[a-z]+ ){0,2}?[a-z]+)$"
)


def _subject_from(cond: Condition, then: Step, *, alternative: bool = False) -> Condition:
    """ "put the block in the cup if it is empty": a condition said after its action tests the action's
    destination (the object, for "if it is there"). ``alternative``: an otherwise-clause follows."""
    if cond.subject.pronoun and isinstance(then, Hold) and re.fullmatch(r"(?:one|any|some)", cond.subject.text.strip()):
        return Condition(cond.test, then.obj)  # "hand me the knife if there is one": a knife
    if not cond.subject.pronoun or not isinstance(then, Place):
        return cond
    # "put X in the red bowl if there is one": the phrase that describes more than a kind (the brown block,
    # the red bowl); of two plain kinds, the object ("the banana on the plate, but only if there is one"),
    # unless another destination is offered ("..., otherwise the plate")
    one = re.fullmatch(r"(?:one|any|some)", cond.subject.text.strip())
    plain = not _described(then.obj) and not _described(then.dest) and not alternative
    if one and (_described(then.obj) or plain) and not _described(then.dest):
        return Condition(cond.test, then.obj)
    subject = then.dest if cond.test in (Test.EMPTY, Test.OCCUPIED) or one else then.obj
    return Condition(cond.test, subject)


def _the_one_tested(cond: Condition, then: Step) -> Step:
    """ "if the knife is on the plate, put the knife in the box": the knife moved is the one found on the plate
    (the condition's subject where it is said to be), when the action names the same kind plainly."""
    if cond.test is not Test.EXISTS or not isinstance(then, Place):
        return then
    tested, moved = cond.subject, then.obj
    located = tuple(r for r in tested.relations if r.kind in LOCATORS)
    if not located or moved.pronoun or moved.relations or not moved.kinds or moved.kinds != tested.kinds:
        return then
    if moved.colours != tested.colours or moved.size != tested.size or moved.quantity != tested.quantity:
        return then
    return dataclasses.replace(then, obj=dataclasses.replace(moved, relations=located))


def _described(sel: Selector) -> bool:
    return bool(sel.colours or sel.size or sel.superlative or sel.relations or sel.predicates)


def _verbless_otherwise(other: str | None, then: Step | None = None) -> str | None:
    """ "..., otherwise on the plate" / "..., otherwise the basket": the same object goes there; after a hand-over,
    "..., otherwise the scissors": the scissors handed over instead."""
    if other and isinstance(then, Hold) and re.match(r"^(?:the|a|an|any|some)\s+[a-z ]+$", other):
        return f"give me {other}"
    if other and re.match(r"^(?:in|into|inside|on|onto|on top of|next to|beside)\b", other):
        return f"put it {other}"
    if other and re.match(r"^(?:the|a|an|any|some)\s+[a-z ]+$", other) and not re.search(rf"\b{_VERB}", other):
        return f"put it to {other}"  # in or on by what the destination is
    return other


def _negate(cond: Condition) -> Condition:
    return cond.negated()


# words that make an order of steps part of the request ("A, then B - no, the other way round": B, then A)
_ORDER_SAID = re.compile(r"\b(?:then|first|after|afterwards|before|next|order|last|lastly|finally)\b|\d\.")


def _destinations_swapped(step: Step) -> InOrder | None:
    """Two placements of different objects to different places, each object sent where the other was to go
    ("the other way round" of them), or None for anything else (where it is the order that is turned round)."""
    if not (isinstance(step, InOrder) and len(step.steps) == 2 and all(isinstance(s, Place) for s in step.steps)):
        return None
    a, b = step.steps
    assert isinstance(a, Place) and isinstance(b, Place)
    if _same(a.obj, b.obj) or _same(a.dest, b.dest) or a.obj.universal or b.obj.universal:
        return None
    return InOrder(
        (
            dataclasses.replace(a, dest=b.dest, relation=b.relation),
            dataclasses.replace(b, dest=a.dest, relation=a.relation),
        )
    )


def _in_order(first: Step, second: Step) -> InOrder:
    steps: list[Step] = []
    for step in (first, second):
        steps.extend(step.steps if isinstance(step, InOrder) else (step,))
    return InOrder(tuple(steps))


def _sentence(ctx: ParseContext, sentence: str, previous: list[Step]) -> Step | None:
    s = _SEQUENCING.sub("", sentence)
    m = re.match(rf"^(?P<context>.+?), (?P<rest>{_VERB}.+)$", s)
    if m and _PURPOSE.match(m.group("context")):  # the purpose first, for "something for that" in the action
        ctx.purpose = _PURPOSE.match(m.group("context")).group("purpose")
    s = _with_purpose(ctx, s)
    # "the doll is under the box; fetch it": a statement, then the action
    m = re.match(rf"^(?P<said>[^;]+); (?P<rest>{_VERB}.+)$", s) or re.match(
        r"^(?P<said>[^;]+); (?P<rest>(?:if|unless)\b.+)$", s
    )
    if (
        m
        and not re.match(r"^(?:if|unless|when|once)\b", m.group("said"))
        and not (
            m.group("rest").startswith(("if", "unless")) and re.search(rf"^{_VERB}|\b(?:if|unless)\b", m.group("said"))
        )
    ):
        _note_subject(ctx, m.group("said"))
        s = m.group("rest")
    # "unless C, A" / "A unless C[, in which case B]": A when C does not hold
    m = re.match(r"^unless (?P<cond>.+?), (?P<then>.+)$", s) or re.match(
        r"^(?P<then>.+?),? unless (?P<cond>.+?)(?:,? (?:in which case|otherwise|or else|else|if so),? (?P<else>.+))?$",
        s,
    )
    if m:
        cond, negated = _condition(ctx, m.group("cond"))
        then = _actions(ctx, m.group("then"), cond.subject)
        cond = _subject_from(cond, then, alternative=bool(m.groupdict().get("else")))
        other = _verbless_otherwise(m.groupdict().get("else"), then)
        otherwise = _actions(ctx, other, cond.subject) if other else None
        return Conditional(cond if negated else _negate(cond), then, otherwise)
    # "A if C[; otherwise B]": the condition after the action
    m = re.match(
        rf"^(?P<then>{_VERB}.+?),? if (?P<cond>.+?)(?:(?:,|;)? {_ELSE},? (?P<else>.+))?$",
        s,
    )
    if m:
        cond, negated = _condition(ctx, m.group("cond"))
        then = _actions(ctx, m.group("then"), cond.subject)
        cond = _subject_from(cond, then, alternative=bool(m.group("else")))
        other = _verbless_otherwise(m.group("else"), then)
        otherwise = _actions(ctx, other, cond.subject) if other else None
        return Conditional(_negate(cond) if negated else cond, then, otherwise)
    # order by "before"/"after": "before you A, B" (B first), "A after you B" (B first)
    m = re.match(r"^before (?:you |that )?(?P<later>.+?), (?P<sooner>.+)$", s) or re.match(
        rf"^(?P<sooner>{_VERB}.+?)(?<!\bbut),? before (?:you |that )?(?P<later>{_VERB}.+)$", s
    )
    if m is None:
        m = re.match(rf"^after (?:you have |you |having )?(?P<sooner>{_VERB}.+?), (?P<later>.+)$", s) or re.match(
            rf"^(?P<later>{_VERB}.+?),? (?:but )?(?:only )?after (?:you have |you |having )(?P<sooner>{_VERB}.+)$", s
        )
    if m:  # parsed in the order said, so "it" refers back: "move the bowl ..., but only after ... in it"
        said = sorted(("sooner", "later"), key=m.start)
        done = {role: _actions(ctx, m.group(role), None) for role in said}
        return _in_order(done["sooner"], done["later"])
    m = _LEADING_EXCLUSION.match(s)
    if m and re.match(rf"^{_VERB}", m.group("rest")):
        step = _actions(ctx, m.group("rest"), None)
        if isinstance(step, (Place, Hold, Stack)):
            excluded = tuple(_selector(ctx, x) for x in re.split(r"\s+(?:and|or|nor)\s+|,\s*", m.group("x")))
            return dataclasses.replace(step, obj=dataclasses.replace(step.obj, exclude=(*step.obj.exclude, *excluded)))
        return step
    m = re.match(
        rf"^if (?P<cond>.+?)(?:, | (?={_VERB}))(?:then )?(?P<then>.+?)(?:(?:,|;)? {_ELSE},? (?P<else>.+))?$",
        s,
    )
    if m:
        cond, negated = _condition(ctx, m.group("cond"))
        if cond.subject.pronoun and ctx.named and not ctx.named[0].pronoun and cond.subject.one:
            cond = Condition(cond.test, ctx.named[0])  # "check the bowl. if it is empty, ...": the bowl
        ctx.present = cond.subject if cond.test is Test.EXISTS and not negated else None
        held = _SOMETHING_IN.match(m.group("cond"))
        if held and cond.test is Test.OCCUPIED and not negated:  # "if there's something in the cup, hand it to me"
            try:
                ctx.present = _selector(ctx, f"something {held.group('prep')} {held.group('x')}")
            except ReasonerError:
                ctx.present = None
        try:
            then = _actions(ctx, m.group("then"), cond.subject)
        finally:
            ctx.present = None
        if cond.subject.pronoun and cond.subject.one:  # "if it's empty, the bowl is where the banana goes"
            cond = _subject_from(cond, then)
        other = _verbless_otherwise(m.group("else"), then)
        otherwise = _actions(ctx, other, cond.subject) if other else None
        if not negated:
            then = _the_one_tested(cond, then)
        if cond.test is Test.ABSENT and otherwise is None:  # "if there is no X, B": B is the fallback
            return Conditional(Condition(Test.EXISTS, cond.subject), None, then)  # type: ignore[arg-type]
        if negated:
            then, otherwise = otherwise, then
        return Conditional(cond, then, otherwise)
    if not re.match(rf"^(?:{PICK}|{PLACE}|{STACK})\b", s):
        # a clause of context before the action ("a child is coming over, put ...")
        parts = re.split(r",\s*|:\s+", s)  # "the knife: put it in the box"
        for i in range(1, len(parts)):
            rest = ", ".join(parts[i:])
            if re.match(rf"^(?:{PICK}|{PLACE}|{STACK})\b", rest):
                _note_subject(ctx, ", ".join(parts[:i]))  # "the block is covered, pick it up"
                s = rest
                break
        else:
            inner = _inner_action(ctx, s)
            if inner is not None:
                s = inner
                return _actions(ctx, s, None)
            if _MODAL.search(s) and previous:
                return None  # a constraint restating the goal ("every container must be in the stack")
            if (
                re.match(
                    r"^[a-z0-9 ]+? (?:in|into|inside|on|onto|to|beside|next to|near|behind_of|in_front_of|left_of|"
                    r"right_of) [a-z]",
                    s,
                )
                and (not _STATEMENT.match(s) or re.search(r"\b(?:if|unless)\b", s))
                and not _SAID_NOT.search(s)
            ):
                try:  # "doll in the bowl please", "banana in the bowl first, then ...": placements without a verb
                    said = _sentence(ctx, f"put {s}", previous)
                    if said is not None:
                        return said
                except ReasonerError:
                    pass
            _note_subject(ctx, s)
            return None
    return _actions(ctx, s, None)


def _inner_action(ctx: ParseContext, s: str) -> str | None:
    """The action of a sentence that does not start with it, without a comma before it: a preamble that names
    no object ("yo robot put the cup ...", "ok so now grab ..."), or a statement run into the request ("there
    is a doll under the box grab it": the statement names what "it" is). None when there is no such action."""
    k = load()
    if re.match(r"^(?:which|what|where|who|how|is|are|does|do|did|can|could|would|will|was|were)\b", s):
        return None  # a question
    for m in re.finditer(rf"(?<=\s)(?=(?:{PICK}|{PLACE}|{STACK})\s+\S)", s):
        before, rest = s[: m.start()].strip(), s[m.start() :]
        if re.search(r"\b(?:of|out|in|the|a|an|to|my|your)$", before):
            continue  # "out of place", "the set": the word is no verb here
        if re.search(r"\b(?:if|unless|when|before|after|once|until|whether|then)\b", before):
            return None  # an order or a condition: the grammar's, not a preamble
        words = re.findall(r"[a-z]+", before)
        names = [w for w in words if _is_head(k, w) and singular(w) not in GENERIC]
        if re.search(r"(?:^|,\s*|\s)so(?: please| now| just)?$", before):
            _note_subject(ctx, before)  # a reason, then the request: "we're about to eat so clear the toys ..."
            return rest
        if re.search(r"\b(?:i|we|you|he|she|they|someone|somebody)\b", before):
            return None  # a statement with its own subject ("i have put the tape under the lid")
        if not names:
            ctx.notes.append(f"skipped {before!r} before the request")
            return rest
        if re.search(r"\b(?:is|are|was|were|sits|lies|has|have|fell|dropped|rolled|got|hides|hid|hidden)\b", before):
            _note_subject(ctx, before)
            return rest
        return None
    return None


# "the bleach does not belong next to the food": where something is not to be asks for no placement there
_SAID_NOT = re.compile(
    r"\b(?:does not|do not|should not|must not|cannot|can not|is not|are not|never|shall not|may not|ought not to)"
    r" (?:belong|go|be|sit|stay|stand|lie|end up|live)\b"
)
_STATEMENT = re.compile(
    r"^(?:(?:i think|i believe|note that|remember that|by the way|fyi)\s*,?\s*)?(?P<x>.+?)\s+"
    r"(?:is|are|was|were|has been|have been|got|lies|lie|sits|sit|"
    r"(?:might|may|should|could|must|needs to|has to|wants to|ought to) (?:not |never )?(?:already )?be)\b"
)


_HID = re.compile(
    r"^(?:i|we|someone|somebody) (?:have |has )?(?:hid|hidden|put|placed|left|dropped|covered|moved|stashed|tucked) "
    r"(?P<x>.+?) (?:under|in|inside|behind|beneath|below|on|with)\b"
)
_THERE_IS = re.compile(
    r"^there (?:is|are) (?P<x>.+?) (?:hidden |hiding |covered |lying |sitting |tucked |stuck )?"
    r"(?:under|underneath|beneath|below|inside|behind)\b"
)
_QUESTION = re.compile(r"^(?:which|what) (?P<x>\w+) (?P<rest>.+)$")


_INVERTED = re.compile(
    r"^(?:somewhere )?(?:underneath|under|beneath|below) (?:the|a) [a-z]+,? (?:there is|there are|is|are|lies|sits) "
    r"(?P<x>.+)$"
)
_ODD_STATEMENT = re.compile(
    r"^(?:one of (?:these|the) (?:things|objects|items)|there is an?|something here|one (?:thing|object|item)) ?"
    r"(?P<odd>is not like the others|does not belong|is the odd one out|odd one out|is different|does not fit"
    r"(?: in)?(?: (?:with )?the (?:group|others|rest))?|stands out)\b"
)


_PURPOSE = re.compile(
    r"^(?:i|we) (?:really )?(?:(?:need|want|have|would like|would love|am going|are going|plan|am trying|are trying) "
    r"to|(?:am|are) (?:about to|going to|trying to)|(?:am|are|will be)(?= (?:making|cooking|baking|preparing|fixing|"
    r"repairing|mending|wrapping|cleaning|cutting|building|gluing|writing)\b)) (?P<purpose>.+)$"
)
_FOR_THAT = re.compile(
    r"\b(?P<head>something|anything|a tool|an object|a thing|one|what i need|what i will need|what i would need|"
    r"what we need|the thing i need|the tool i need|the right thing|the right tool)"
    r"(?: (?:for (?:that|it|this|the job)|to do (?:that|it|this) with|i can do (?:that|it) with|for it)\b|(?=\s*$))"
)


def _with_purpose(ctx: ParseContext, text: str) -> str:
    """ "hand me something for that" after "I need to cut some string": something to cut some string."""
    purpose = ctx.purpose
    if purpose is None:
        return text
    return _FOR_THAT.sub(lambda m: f"{m.group('head')} to {purpose}", text)


def _note_subject(ctx: ParseContext, sentence: str) -> None:
    """A statement or question without an action names what a later "it" refers to: "the elephant is
    hidden under the box", "I hid the doll under the box", "under the box is the block", "which is the
    biggest bowl?", "one of these is not like the others", or a fronted noun phrase ("the mouse, put it
    ..."). The last clause that names something wins."""
    clauses = [c for c in re.split(r",? but |, |; |: ", sentence) if c.strip()]
    # a clause about "they"/"it" speaks of what an earlier clause named: "i always lose the scissors, so from now on
    # they live in the cup next to the mouse"
    said = [
        c
        for c in clauses
        if not re.match(r"^(?:so |and |then )?(?:from now on |now )?(?:they|she|he|it(?! is| was| must))\b", c.strip())
    ]
    clauses = said or clauses
    for clause in clauses:
        m = _PURPOSE.match(clause.strip())
        if m:
            ctx.purpose = m.group("purpose")
    for i in reversed(range(len(clauses))):
        clause = clauses[i]
        if ctx.named and re.match(r"^(?:it|they|she|he) (?:is|are|was|were)\b", clause.strip()):
            continue  # "where's my doll? it's under the box": still the doll
        subject = _contents_of(ctx, clause.strip(), clauses[:i]) or _subject_of(ctx, clause.strip())
        if subject is not None:
            ctx.named[:] = [subject]
            ctx.stated = subject
            if not ctx.acted and subject.kinds and len(subject.colours) + (subject.size is not None) == 1:
                ctx.described = subject  # "the pink bunny is her favourite, so put the bunny ..."
            return


_CONTENTS = re.compile(
    r"^(?:so |and |but )?(?:everything|anything|all|whatever|what)(?: that)?(?: is| are| was|'s)? "
    r"(?P<prep>in|inside|on|on top of) (?P<x>it|them|(?:the|my|your|our) (?:[a-z]+ ){0,2}?[a-z]+)\b"
)


def _contents_of(ctx: ParseContext, clause: str, before: list[str]) -> Selector | None:
    """ "everything that's in it has to come out", "whatever is on the plate is dirty": what the clause is about
    is what the container holds (all of it), 'it' being what an earlier clause of the sentence, or an earlier
    sentence, named ("i'm taking the basket to the market, so everything in it has to come out")."""
    m = _CONTENTS.match(clause)
    if m is None:
        return None
    where = m.group("x")
    if where in ("it", "them"):
        ref = next((r for c in reversed(before) if (r := _subject_of(ctx, c.strip())) is not None), None)
        ref = ref or (ctx.named[0] if ctx.named else None)
        if ref is None or not ref.kinds:
            return None
        where = ref.text if re.match(r"(?:the|my|your|our) ", ref.text) else f"the {ref.text}"
    try:
        return _selector(ctx, f"everything {m.group('prep')} {where}")
    except ReasonerError:
        return None


def _subject_of(ctx: ParseContext, clause: str) -> Selector | None:
    texts: list[str] = []
    if _ODD_STATEMENT.match(clause) or (
        re.match(r"^(?:there is|there are|one|something)\b", clause) and _ODD.search(clause)
    ):
        texts.append("the object that does not belong")
    for pattern in (_HID, _THERE_IS, _INVERTED):
        m = pattern.match(clause)
        if m:
            texts.append(m.group("x"))
    m = re.match(
        r"^there (?:is|are) (?:too many|so many|lots of|a lot of|loads of|a few|several|a bunch of) "
        r"(?P<x>(?P<head>[a-z]+)(?: (?:on|in|inside|next to|beside) the [a-z]+)?)\b",
        clause,
    )
    if m and _is_head(load(), m.group("head")):  # "there are too many bowls cluttering the table; stack them"
        texts.append(f"the {m.group('x')}")
    m = re.match(r"^(?:which|what|where) (?:is|are) (?P<x>(?:the|my|your) .+)$", clause) or re.match(
        r"^(?:it|that|this) (?:is|was|must be) (?P<x>(?:the|a|an) .+)$", clause
    )
    if m:  # "which is the biggest bowl", "(something is under the box:) it is the elephant"
        texts.append(m.group("x"))
    m = re.match(
        r"^(?:which|what) (?:one )?of (?:these|those|them|the \w+)(?: things| objects| items)? (?P<rest>.+)$", clause
    )
    if m:  # "which of these would a toddler play with": something that would ...
        texts.append(f"something that {m.group('rest')}")
    q = re.match(r"^(?:which|what) (?P<x>\w+) (?:is|are) (?:the )?(?P<adj>[a-z ]+)$", clause)
    if q:  # "which toy is the smallest": the smallest toy
        texts.append(f"the {q.group('adj')} {q.group('x')}")
    q = _QUESTION.match(clause)
    if q and q.group("x") not in ("is", "are", "of"):
        texts.append(f"the {q.group('x')} that {q.group('rest')}")
    m = _STATEMENT.match(clause)
    if m and not re.search(r"\b(?:that|which|who)$", m.group("x")):  # not "the bowl that | is the smallest"
        texts.append(m.group("x"))
    m = re.match(
        r"^(?P<x>(?:the|my) (?:[a-z]+ ){0,2}?(?P<head>[a-z]+) (?:on|to|at) the "
        r"(?:far )?(?:left|right|front|back|middle))(?: side)? [a-z]",
        clause,
    )
    if m and _is_head(load(), m.group("head")):  # "the cup on the right has a chip in it": that cup, by its side
        texts.append(m.group("x"))
    texts.extend(_fronted_subject(clause))  # the clause's subject: "the bleach smells awful and ... near the banana"
    m = re.match(
        r"^(?:i|we) (?:need|want|would like|am looking for|are looking for) (?P<x>(?:the|a|an|some|my|our) .+)$", clause
    )
    if m:  # "I need the detergent. Could you hand it over?"
        texts.append(m.group("x"))
    m = re.search(
        r"(?:^|\b(?:and|but|so) )(?:i|we) (?:do not|don't|dont) want (?P<x>(?:any|anything|the|a|an|my|our|all)\b.+?)"
        r"(?: (?:lying|left|sitting|standing|out|around|anywhere|near|close)\b.*)?$",
        clause,
    )
    if m:  # "i don't want anything dangerous lying around, so put all of that in the box"
        texts.append(m.group("x"))
    texts.append(clause)  # a noun phrase alone
    for m in re.finditer(
        r"\b(?P<x>(?:the|a|an|my) (?:[a-z]+ ){0,2}?[a-z]+) (?:needs to|should|must|has to|goes|belongs|wants to|"
        r"(?:is|are) (?:everywhere|all over|lying|scattered|around))\b",
        clause,
    ):  # the subject of a clause inside: "... and for the shot the bunny needs to be left of the elephant"
        if _is_head(load(), m.group("x").split()[-1]):
            texts.append(m.group("x"))
            break
    words = clause.split()
    # else the noun phrase the clause ends with: "the toddler keeps grabbing dangerous things"
    ending = [" ".join(words[i:]) for i in range(1, len(words)) if words[i - 1] not in ("the", "a", "an")]
    ending = [e for e in ending if not _PREP_SPLIT.match(e) and not re.match(r"(?:up|by|for|with|from|of|at)\b", e)]
    m = re.match(
        r"^(?:the|a) [a-z ]+? (?:is|are) (?:hiding|covering|on top of|over) (?P<x>(?:the|a|an|my) .+)$", clause
    )
    if m:  # "the box is hiding the glue stick": what it hides
        texts.insert(0, m.group("x"))
    # "a doll in the blue bowl that my son left there": the phrase without the relative clause about someone
    said = r"\s+(?:that|which) (?:my|his|her|our|their|your|the|a|i|you|we|they|he|she|someone|somebody)\b.*$"
    texts = [t2 for t in texts for t2 in dict.fromkeys((re.sub(said, "", t), t))]
    for text in texts + _named_phrases(clause) + ending:
        try:
            subject = _selector(ctx, text)
        except ReasonerError:
            continue
        useful = subject.odd_one_out or subject.predicates or subject.relations or subject.superlative
        if text in ending and not (subject.kinds or subject.predicates):
            continue
        if not subject.pronoun and (not subject.generic or useful):
            return subject
    return None


_NOT_VERBS = frozenset(
    "and or of with that which who whose on in at by under near next beside behind from inside to for".split()
)


def _fronted_subject(clause: str) -> list[str]:
    """The noun phrase a clause opens with, when a verb follows it ("the grey cup | has coffee stains ..."): its
    determiner, up to two modifiers and a known noun (possessive "'s" dropped)."""
    words = clause.split()
    k = load()
    auxiliaries = {"is", "are", "should", "must", "belongs", "goes", "needs", "has", "was", "were", "can", "will",
                   "would", "keeps", "sits", "smells", "looks"}  # fmt: skip
    if words and _is_head(k, words[0]) and len(words) > 1 and words[1] in auxiliaries:
        return [words[0]]  # "bleach should never sit out in the open"
    if not words or words[0] not in ("the", "my", "our", "your", "this", "that"):
        return []
    for n in range(2, min(5, len(words))):
        head = words[n - 1].removesuffix("'s")
        compound = _is_head(k, words[n].removesuffix("'s")) and not words[n].endswith("s")  # not "the glue | rolls"
        if _is_head(k, head) and words[n] not in _NOT_VERBS and not compound:
            return [" ".join([*words[: n - 1], head])]  # "the fruit bowl | looks ...": the bowl, not the fruit
    return []


def _named_phrases(clause: str) -> list[str]:
    """The noun phrases "the <words> <known noun>" inside a clause, when it names exactly one object ("oops,
    the red cup fell over": the red cup)."""
    k = load()
    words = clause.split()
    found = []
    for i, w in enumerate(words):  # each determiner, with the shortest run of up to three words ending on a noun
        if w in ("the", "a", "an", "my", "your", "his", "her", "their", "our", "that", "this", "those", "these"):
            for n in range(i + 1, min(i + 4, len(words))):
                head = re.sub(r"[^a-z]", "", words[n])
                if _is_head(k, head):
                    found.append(" ".join([*words[i:n], head]))
                    break
    named = [p for p in found if _is_head(k, p.split()[-1]) and singular(p.split()[-1]) not in GENERIC]
    if len({singular(p.split()[-1]) for p in named}) > 1:  # "the cat knocked the elephant into the bowl"
        named = [p for p in named if not (k.noun([p.split()[-1]]) and k.kinds[k.noun([p.split()[-1]])].receptacle)]
        named = [p for p in named if not (k.noun([p.split()[-1]]) and k.kinds[k.noun([p.split()[-1]])].cover)]
    return named if len({singular(p.split()[-1]) for p in named}) == 1 else []


def _condition(ctx: ParseContext, text: str) -> tuple[Condition, bool]:
    t = text.strip()
    m = re.match(r"^(?:there (?:is|are) )?(?:no|not any|none)\b\s*(?P<x>.*)$", t) or re.match(
        r"^there (?:is not|are not) (?:an?|any)\b\s*(?P<x>.*)$", t
    )
    if m:  # "there is no knife (in it)": where "it" is the step's own destination, anywhere is as safe
        x = re.sub(r"\s+(?:in|on|inside|on top of|near|next to)\s+(?:it|them|there|that)$", "", m.group("x"))
        return Condition(Test.ABSENT, _selector(ctx, x)), False
    m = re.match(
        r"^there (?:is|are) (?:already )?(?:something|anything|stuff|items?|objects?|things?) (?:already )?"
        r"(?:in|on|inside) (?P<x>.+)$",
        t,
    )
    if m:  # "unless there is already something in the bowl"
        return Condition(Test.OCCUPIED, _selector(ctx, m.group("x"))), False
    m = re.match(r"^there (?:is|are) nothing(?: at all)? (?:in|on|inside|on top of) (?P<x>.+)$", t)
    if m:  # "if there is nothing in it"
        return Condition(Test.EMPTY, _selector(ctx, m.group("x"))), False
    m = re.match(r"^there (?:is|are) (?P<x>.+)$", t)
    if m:
        return Condition(Test.EXISTS, _selector(ctx, m.group("x"))), False
    m = re.match(
        r"^(?P<x>.+?) (?:is|are|looks|seems|looks like it is)"
        r"(?: already| still| completely| totally| now| all| pretty)? (?P<neg>not )?"
        r"(?:already |still |completely |totally )?(?P<state>empty|full|occupied|filled|free|clear|taken|used|in use)"
        r"(?: already| now| inside| up)?$",
        t,
    )
    if m:
        subject = _selector(ctx, m.group("x"))
        empty = m.group("state") in ("empty", "free", "clear")
        negated = bool(m.group("neg"))
        return Condition(Test.EMPTY if empty else "occupied", subject), negated
    m = re.match(
        r"^(?P<x>.+?) (?:has|contains|holds|has got) (?:nothing|no \w+)(?: else)?"
        r"(?: (?:in|on|inside|in it|on it|inside it|in there|on top))?$",
        t,
    )
    if m:
        return Condition(Test.EMPTY, _selector(ctx, m.group("x"))), False
    m = re.match(
        r"^(?P<x>.+?) (?:already )?(?:has|have|contains|holds) (?:something|anything|an? \w+|items?|objects?|stuff)"
        r"(?: (?:in|on|inside)(?: it)?)?(?: already)?$",
        t,
    )
    if m:
        return Condition(Test.OCCUPIED, _selector(ctx, m.group("x"))), False
    m = re.match(r"^(?P<x>.+?) (?P<neg>(?:is|are) not|is|are|sits|lies) (?P<where>(?:in|inside|on|onto) .+)$", t)
    if m:  # "if the doll is in the cup": there is a doll in the cup
        subject = _selector(ctx, f"{m.group('x')} {m.group('where')}")
        if subject.located:
            return Condition(Test.EXISTS, subject), m.group("neg").endswith("not")
    raise _error(ctx, text, "conditions can test 'the X is empty/full', 'there is (no) X', 'the X is in the Y'")


_KEEP_OUT = re.compile(
    r",?\s*(?:but |and |while )?(?:keep|leave|keeping|leaving|make sure) (?P<x>.+?) (?:stays? |are |is )?"
    r"(?:out of|away from|outside(?: of)?|not in) (?:it|them|there|the \w+)$"
)


def _actions(ctx: ParseContext, text: str, context: Selector | None) -> Step:
    """One clause, possibly "A, then B" / "A and then B"."""
    ctx.acted = True
    m = _KEEP_OUT.search(text)
    if m and m.start() > 0:
        keep_out = _selector(ctx, m.group("x"))
        step = _actions(ctx, text[: m.start()], context)
        if isinstance(step, Place):
            return dataclasses.replace(step, keep_out=(*step.keep_out, keep_out))
        return step
    splits = (
        rf",? (?:and )?then |(?:,| and) (?:and )?(?:afterwards|after that|finally|next|subsequently|lastly|secondly|"
        rf"thirdly|second|third|fourth)\b,? |; (?:secondly,? |thirdly,? |then,? )?|"
        rf", (?={PICK}\b|{PLACE}\b)|,? and (?={PLACE}\b|(?:hand|give|pass) me\b)|"
        r", (?=(?:i|we|it|they|he|she|the [a-z]+|my [a-z]+) (?:is|are|was|were|am|will|do not|keeps?|might|may)\b)|"
        r", (?=(?:i|we|he|she|they|my|our|his|her|their)\s+"
        r"(?!(?:put|place|set|move|take|grab|pick|give|hand)\b)[a-z]+)|"
        r",? but (?=first\b|before (?:that|this|you do that|doing that)\b)"
    )
    parts = [q.strip(" ,") for p in re.split(splits, text) for q in _split_second_placements(p) if q.strip(" ,")]
    parts = _order_words_joined(parts)
    parts = [p for p in parts if not (len(parts) > 1 and _ASIDE.match(p) and not re.match(rf"^{_VERB}", p))]
    marked = [_order_marker(p) for p in parts]
    parts = [p for p, _ in marked]
    # a clause without its verb takes a place verb: "put the glue in the cup and the tape on the plate"
    parts = [
        re.sub(
            r"^((?:the|a|an) [a-z ]+?) (?:too|as well)$",
            r"put \1 there too",  # "put the knife in the box and the scissors too"
            re.sub(
                r"^((?:the|a|an) [a-z ]+?) (?:goes |go )?(in|into|inside|on|onto|beside|next to|near|behind_of|"
                r"in_front_of|left_of|right_of) ",
                r"put \1 \2 ",
                p,
            ),
        )
        if (i or ctx.last_place is not None) and not re.match(rf"^{_VERB}", p)
        else p
        for i, p in enumerate(parts)
    ]
    merged: list[str] = []
    markers: list[str] = []
    for p, (_, marker) in zip(parts, marked, strict=True):  # "grab the cup then place it in the basket": one step
        if merged and re.match(rf"^{PICK}\b", merged[-1]) and re.match(rf"^{PLACE}\s+(?:it|them)\b", p):
            merged[-1] = f"{merged[-1]} and {p}"
        else:
            merged.append(p)
            markers.append(marker)
    parts = merged
    steps: list[Step] = []
    kept: list[str] = []
    for i, p in enumerate(parts):
        m = re.match(r"^do the same (?:with|for|to) (?P<x>.+)$", p.strip(" ,")) or (
            re.match(r"^(?P<x>(?:the|a|an|my|your|this|that|those|these|all|every|both)\b[a-z ]*)$", p.strip(" ,"))
            if i and not re.search(rf"\b(?:{_VERB}|in|into|on|onto|to|is|are)\b", p)
            else None
        )
        if m and steps and isinstance(steps[-1], (Place, Hold)):  # "..., then do the same with the glue"
            obj = _selector(ctx, m.group("x"))
            ctx.named[:] = [obj]
            steps.append(dataclasses.replace(steps[-1], obj=obj))
            kept.append(markers[i])
            continue
        m = re.match(r"^(?:find|locate|look for|spot|identify)\s+(?P<x>.+)$", p.strip(" ,"))
        if m and i < len(parts) - 1:  # "find the bowl the same colour as the bunny and put the bunny in it"
            ctx.named[:] = [_selector(ctx, m.group("x"))]
            continue
        steps.append(_action(ctx, p.strip(" ,"), context))
        kept.append(markers[i])
    steps, kept = _means_dropped(steps, kept)
    steps = _reordered(steps, kept)  # parsed in the order said (for "it"), done in the order asked
    return steps[0] if len(steps) == 1 else InOrder(tuple(steps))


def _means_dropped(steps: list[Step], markers: list[str]) -> tuple[list[Step], list[str]]:
    """Holds that are only the means of a later step: lifting a cover before more steps ("lift the box, take
    the doll from under it, ...": the planner uncovers what it needs), or taking the object the next step
    places ("take the doll ... and put the doll in the basket")."""
    k = load()
    out: list[tuple[Step, str]] = []
    for i, (step, marker) in enumerate(zip(steps, markers, strict=True)):
        later = steps[i + 1] if i + 1 < len(steps) else None
        if isinstance(step, Hold) and later is not None:
            kinds = step.obj.kinds or frozenset()
            if kinds and all(k.kinds[x].cover for x in kinds):
                continue
            lifted_off = {x for r in step.obj.relations if r.kind == "located_on" and r.ref for x in r.ref.kinds or ()}
            if isinstance(later, (Hold, Place)) and lifted_off & (later.obj.kinds or frozenset()):
                continue  # "lift the container off the tape and hand me the tape"
            if isinstance(later, Place) and (later.obj.kinds, later.obj.colours) == (kinds, step.obj.colours):
                continue
        out.append((step, marker))
    return [s for s, _ in out], [m for _, m in out]


_ASIDE = re.compile(
    r"^(?:i|we|it|this|that|they|he|she|you) (?:want|need|would like|like|am|are|is|was|will|have|had|do not)\b|"
    r"^(?:i|we|he|she|they|my|our|his|her|their) (?!(?:put|place|set|move|take|grab|pick|give|hand)\b)[a-z]+|"
    r"^(?:the|my|our) [a-z]+ (?:is|are|was|were|will|keeps?|might|may)\b"
)


def _order_words_joined(parts: list[str]) -> list[str]:
    """ "but before that, move the cup": an order phrase split off at its comma goes with the clause after it."""
    out: list[str] = []
    for p in parts:
        if out and re.fullmatch(
            r"(?:but )?(?:first(?:ly)?|first of all|before (?:that|this)|to (?:begin|start)(?: with)?)", out[-1]
        ):
            out[-1] = f"{out[-1]}, {p}"
        else:
            out.append(p)
    return out


_BEFORE_PREVIOUS = re.compile(
    r"^(?:first(?:ly)?|first of all|before (?:that|this|you do that|doing that)|to (?:begin|start)(?: with)?),?\s+"
)
_AT_START = re.compile(r",?\s+(?:first|at first|to begin with|to start with|before anything else)$")
_AT_END = re.compile(r",?\s+(?:last|at the end|last of all)$")
_NEUTRAL = re.compile(r",?\s+(?:next|afterwards|after that)$")


def _order_marker(part: str) -> tuple[str, str]:
    """A clause without its order word, and where the word puts it: "before_previous" ("..., but first B"),
    "start" ("B first"), "end" ("A last") or "" (in the order said)."""
    for pattern, marker in ((_BEFORE_PREVIOUS, "before_previous"), (_AT_START, "start"), (_AT_END, "end")):
        m = pattern.search(part)
        if m:
            return part[: m.start()] + part[m.end() :], marker
    return _NEUTRAL.sub("", part), ""


def _reordered(steps: list[Step], markers: list[str]) -> list[Step]:
    """ "Move the bowl into the basket last; first put the banana in the bowl": banana, then bowl."""
    order: list[int] = []
    at_end: list[int] = []
    for i, marker in enumerate(markers):
        if marker == "before_previous" and order:
            order.insert(len(order) - 1, i)
        elif marker == "start" and i > 0:
            order.insert(0, i)
        elif marker == "end":
            at_end.append(i)
        else:
            order.append(i)
    return [steps[i] for i in (*order, *at_end)]


_SECOND_PLACEMENT = re.compile(
    r"(?:,? and |, )(?=(?:the|a|an) [a-z ]+? (?:(?:goes |go )?(?:in|into|inside|on|onto|beside|next to|behind_of|"
    r"in_front_of|left_of|right_of) |(?:too|as well)$))"
)


def _split_second_placements(text: str) -> list[str]:
    """Splits at "and" before a second placement sharing the verb ("put the glue in the cup and the tape on
    the plate"), but only once the clause before it has its own destination (not "the knife and the scissors")."""
    out, start = [], 0
    for m in _SECOND_PLACEMENT.finditer(text):
        if re.search(
            r"\b(?:in|into|inside|on|onto|beside|next to|behind_of|in_front_of|left_of|right_of)\b",
            text[start : m.start()],
        ):
            out.append(text[start : m.start()])
            start = m.end()
    return [*out, text[start:]]


def _action(ctx: ParseContext, text: str, context: Selector | None) -> Step:
    text = re.sub(
        rf"^({STACK}\b.*?)\s+(?:(?:inside|into|in|on top of|onto|on|atop)\s+(?:each other|one another)|"
        r"one (?:inside|into|in|onto|on|atop) (?:the other|another))$|"
        rf"^({STACK}\b.*?)\s+(?:together|up|into (?:a|one) "
        r"(?:single )?(?:stack|pile|tower))$",
        lambda m: m.group(1) or m.group(2),
        text,
    )
    m = re.match(rf"^{STACK}\s+(?P<obj>.+?)(?:\s+(?P<prep>on|onto|in|into|inside)\s+(?P<dest>.+))?(?: up)?$", text)
    if m:
        obj = _selector(ctx, m.group("obj"))
        plural = re.search(r"s$", m.group("obj").strip()) is not None
        if m.group("dest") and obj.one and not plural and not obj.generic:
            dest = _selector(ctx, m.group("dest"), reference=obj)  # "stack the red block on the blue one"
            ctx.named[:] = [obj]
            return Place(obj, dest, Placement.IN if m.group("prep") in PREP_IN else Placement.ON)
        if m.group("dest"):
            _selector(ctx, m.group("dest"))  # "stack the plates in the dishwasher": say so
        if obj.pronoun:  # "..., otherwise stack them": what was named before
            obj = _antecedent(ctx, obj, [*ctx.named[:1], *([context] if context else [])])
        if obj.one:
            obj = dataclasses.replace(obj, quantity=ALL)
        ctx.named[:] = [obj]
        return Stack(obj)
    m = re.match(rf"^(?P<verb>{PICK})\s+(?P<rest>.+)$", text)
    if m:
        rest = m.group("rest")
        m2 = re.match(rf"^(?P<obj>.+?),?\s+(?:and\s+|then\s+|to\s+)+(?P<place>{PLACE}\b.*)$", rest)
        if m2:
            saved = list(ctx.named)
            try:
                obj = _taken_out(ctx, m2.group("obj"), context) or _selector(
                    ctx, re.sub(r"\s+up$", "", m2.group("obj"))
                )
                obj = _antecedent(ctx, obj, [*ctx.named[:1], *([context] if context else [])])
                ctx.named[:] = [obj]
                return _place(ctx, m2.group("place"), context, default_obj=obj)
            except ReasonerError:
                # "something to stick the pieces back together": a purpose clause, not a second action
                ctx.named[:] = saved
                if not re.match(r"^to\s", rest[m2.end("obj") :].strip(" ,")):
                    raise
        # "take the cup to the basket" / "grab the doll and drop it in the bowl" without a place verb
        split = None
        if m.group("verb") in ("take", "get"):
            try:
                split = _split_at_preposition(ctx, rest, allow=PREP_IN | PREP_ON | PREP_TO)
            except ReasonerError:
                split = None
        if split is not None:
            obj, prep, dest = split
            ctx.named[:] = [obj]
            return Place(obj, dest, _relation(prep, dest))
        obj = _taken_out(ctx, rest, context) or _selector(ctx, re.sub(r"\s+up$", "", rest))
        # "if there's a banana on the table, give it to me": what the condition found, before the step before
        found = [ctx.present] if ctx.present is not None else []
        obj = _antecedent(ctx, obj, [*found, *ctx.named[:1], *([context] if context else [])])
        ctx.named[:] = [obj]
        return Hold(obj)
    if re.match(rf"^{PLACE}\b", text):
        return _place(ctx, text, context)
    raise _error(ctx, text, "expected a clause starting with a verb such as pick up, put, place or stack")


def _taken_out(ctx: ParseContext, text: str, context: Selector | None) -> Selector | None:
    """ "it out of the box" (the reader keeps where "take it out of ..." takes it from): what "it" names, the one in
    that container ("the elephant got squashed in the box, so take it out of the box": the elephant in the box);
    None for any other text."""
    m = re.fullmatch(r"(?P<pronoun>it|them|him|her) out of (?P<where>(?:the|a|an|my) [a-z]+)", text.strip())
    if m is None:
        return None
    said = _selector(ctx, m.group("pronoun"))
    obj = _antecedent(ctx, said, [*ctx.named[:1], *([context] if context else [])])
    where = _selector(ctx, m.group("where"))
    if not obj.kinds or obj.relations or not where.kinds:
        return obj
    return dataclasses.replace(obj, relations=(_rel("located_in", where),))


def _examples_of(obj: Selector, named: list[Selector]) -> bool:
    """Whether ``named`` (said after a placement of ``obj``) only lists members of the description moved: an
    apposition naming examples ("everything sharp in the box, the knife and the scissors"), not more objects."""
    if obj.quantity != ALL or not (obj.predicates or (obj.kinds and len(obj.kinds) > 1)):
        return False
    k = load()
    members = set(obj.kinds or k.kinds)
    for predicate in obj.predicates:
        members &= k.members(predicate)
    return all(n.kinds and n.kinds <= members for n in named)


def _conjoined(ctx: ParseContext, text: str) -> list[Selector]:
    """ "the knife and the scissors": the named objects, when each part names a kind; else []."""
    parts = [p for p in re.split(r",\s*(?:and\s+)?|\s+and\s+", text) if p.strip()]
    if len(parts) < 2:
        return []
    try:
        named = [_selector(ctx, p) for p in parts]
    except ReasonerError:
        return []
    if any(n.pronoun or n.generic or not n.kinds or n.exclude or n.relations for n in named):
        return []
    return named


def _both(ctx: ParseContext, text: str) -> Selector | None:
    """ "the elephant and the rabbit": every object of the named kinds, when the parts are plain kind names
    (with attributes, "the red block and the blue cup", a placement says one at a time)."""
    if not re.search(r"\band\b", text):
        return None
    named = _conjoined(ctx, text)
    if not named or not all(
        n.colours == frozenset() and n.size is None and not n.superlative and not n.sides for n in named
    ):
        return None
    kinds = [_kinds_described(n) for n in named]
    if not all(kinds):
        return None
    return Selector(text, kinds=frozenset().union(*kinds), quantity=ALL)


def _kinds_described(s: Selector) -> frozenset[str]:
    """The kinds a selector's kinds and knowledge predicates name ("every soft toy": the doll, the bunny and the
    elephant), for joining it with another ("and every piece of food")."""
    if not s.predicates and not s.any_of:
        return s.kinds or frozenset()
    k = load()
    return frozenset(
        name
        for name in s.kinds or k.kinds
        if (record := k.kinds.get(name)) is not None
        and all(record.has(p) >= 0.5 for p in s.predicates)
        and (not s.any_of or any(record.has(p) >= 0.5 for p in s.any_of))
    )


def _antecedent(ctx: ParseContext, obj: Selector, named: list[Selector]) -> Selector:
    """ "it" in "get it": the first of ``named`` (the object named before, in an earlier action or statement,
    else the condition's subject), when there is one."""
    if not obj.pronoun:
        return obj
    for candidate in named:
        if not candidate.pronoun:
            head = (re.findall(r"[a-z]+", candidate.text) or [""])[-1]
            plural = obj.text.strip() in ("them", "they", "those", "these") and (
                singular(head) != head
                or (
                    re.match(r"(?:any|anything|every|everything|all|what|whatever)\b", candidate.text)
                    and not (candidate.kinds and head.endswith("s") and singular(head) == head)
                )
            )  # "anything dangerous ..., so put them in the box": all of it (but "any scissors ... hand them": a pair)
            if obj.text.strip() == "it" and singular(head) != head and candidate.quantity != ONE:
                continue  # "the cleaners are coming and want the bleach, so leave it ...": 'it' is not the cleaners
            if obj.universal or (plural and candidate.quantity == ONE):  # "some bananas ... put them": all of them
                return dataclasses.replace(candidate, quantity=ALL)
            return candidate
    k = load()
    unknown = [  # "where's my wallet? give it to me": what 'it' means is no object here; say which
        m
        for m in re.finditer(r"\b(?:the|a|an|my|your|our) (?P<w>[a-z]+)\b", ctx.instruction.lower())
        if m.group("w") in LEXICON.known_words and not _is_head(k, m.group("w"))
    ]
    if unknown:
        known = ", ".join(sorted(k.kinds))
        raise _error(
            ctx,
            unknown[0].group(0),
            f"there is no {unknown[0].group('w')} here, so '{obj.text}' names nothing to pick (known objects: {known})",
        )
    raise _error(ctx, obj.text, "'it' refers to nothing named before; name the object")


def _place(
    ctx: ParseContext, text: str, context: Selector | None, default_obj: Selector | None = None
) -> Place | InOrder:
    m = re.match(rf"^{PLACE}\s+(?P<rest>.+)$", text)
    if m is None:  # a place verb with nothing after it
        raise _error(ctx, text, "expected 'put <object> in/on/next to <destination>'")
    rest = m.group("rest")
    # "put it in the Y" after a pick: the pronoun is the picked object
    try:
        split = _split_at_preposition(ctx, rest, context=context)
    except ReasonerError:
        split = None
        if not _SIDE_PLACE.match(rest) and not _IMPLICIT_DEST.match(rest):
            raise
    split = split or _split_at_side(ctx, rest) or _same_destination(ctx, rest, context)
    if split is None:
        raise _error(ctx, text, "expected 'put <object> in/on/next to <destination>'")
    obj, prep, dest = split
    if dest.exclude and not obj.exclude and obj.universal:  # "put everything in the basket except the mouse"
        obj, dest = dataclasses.replace(obj, exclude=dest.exclude), dataclasses.replace(dest, exclude=())
    also = _conjoined(ctx, dest.text) if prep not in PLACE_SIDES.values() else []
    if also and _examples_of(obj, also[1:]):  # "anything dangerous in the box - the knife and the bleach"
        return Place(obj, also[0], _relation(prep, also[0]))
    if also and not obj.pronoun:  # "put the knife in the box and the scissors (too)": both go in the box
        dest, more = also[0], also[1:]
        relation = _relation(prep, dest)
        ctx.last_place = (prep, dest)
        ctx.named[:] = [more[-1]]
        return InOrder(tuple(Place(o, dest, relation) for o in (obj, *more)))
    named = _conjoined(ctx, obj.text)
    if named:  # "put the knife and the scissors in the box"
        both = _both(ctx, obj.text)
        if both is not None:
            ctx.named[:] = [both]
            return Place(both, dest, _relation(prep, dest))
        ctx.named[:] = [named[-1]]  # "the red block and the blue cup": one placement each, in the order named
        return InOrder(tuple(Place(o, dest, _relation(prep, dest)) for o in named))
    # "grab the cup and put it ...": the picked object; else the one named before; else the condition's
    # subject ("if there is a knife, put it in the box")
    said_it = obj.pronoun
    # "2. if there's a banana too, put it on the plate": what the condition found, before the step before
    before = ctx.named[:1]
    if context is not None and before and before[0] is ctx.stated and before[0].kinds is None:
        before = [context, *before]  # "i finished my drink; if the cup is empty, put it on the plate": the cup
    obj = _antecedent(ctx, obj, [c for c in (default_obj, ctx.present, *before, context) if c is not None])
    if (
        not said_it
        and obj.one
        and not obj.superlative
        and re.match(r"^(?:anything|any (?!one\b)\w+s?\b.*\b(?:you see|you find|there is|there are|here))", obj.text)
    ):
        obj = dataclasses.replace(obj, quantity=ALL)  # "put anything sharp in the box": every sharp thing
    if dest.pronoun:  # "put the banana in it": the condition's subject, else the object named before
        candidates = [c for c in (context, *ctx.named[:1]) if c is not None and not c.pronoun and c != obj]
        if ctx.last_place is not None and ctx.last_place[1] != obj:
            candidates.append(ctx.last_place[1])  # "Put the bunny in the basket. Then put the elephant in it (too)."
        # "unless there's a knife on the plate, put the banana on it": the plate the knife is on, not the knife
        candidates = [r.ref for c in candidates for r in c.relations if r.kind in LOCATORS and r.ref] + candidates
        if not candidates:
            raise _error(ctx, text, "the destination 'it' refers to nothing named before")
        receptacles = [c for c in candidates if c.kinds and all(load().kinds[x].receptacle for x in c.kinds)]
        # "put the elephant on the plate, then the bunny next to it": beside the elephant (but "the tape in the
        # cup and the glue beside it": the cup, which holds the tape); into 'it', a receptacle
        before = ctx.last_place
        inside = before is not None and before[0] in PREP_IN
        dest = candidates[0] if prep in PLACE_SIDES.values() and not inside else (receptacles or candidates)[0]
        sides = {"left_of", "right_of", "in_front_of", "behind"}  # a contrast of directions, said in parallel
        if before and {prep, PLACE_SIDES.get(before[0], before[0])} <= sides and before[1] != obj:
            dest = before[1]  # "the glue left of the tape, and the scissors right of it": the tape
    if _same(obj, dest):
        raise _error(ctx, text, f"it would put {obj.text!r} into itself; name the object to move")
    ctx.named[:] = [obj]
    ctx.last_place = (prep, dest)
    return Place(obj, dest, _relation(prep, dest))


_IMPLICIT_DEST = re.compile(
    r"^(?P<obj>.+?) (?:(?P<prep>in|into|inside|on|onto|on top)(?: there| it)?|there)(?:,? (?:too|as well|also))?$"
)


def _same_destination(
    ctx: ParseContext, rest: str, context: Selector | None = None
) -> tuple[Selector, str, Selector] | None:
    """ "put the scissors in too", "the tape there as well": where the placement before it went; with none
    before, the receptacle a condition tested ("if there's room in the cup, drop the block in")."""
    m = _IMPLICIT_DEST.match(rest)
    if m is None:
        return None
    k = load()
    tested = context is not None and bool(context.kinds) and all(k.kinds[x].receptacle for x in context.kinds)
    again = re.search(r"\b(?:too|as well|also)$", rest)
    before = ctx.last_place
    if tested and not again:  # "1) ... in the large bowl 2) unless the small bowl is full, put the eggplant there"
        before = None  # where the clause's own condition looked, not where the placement before went
    if before is None and m.group("prep") is None and ctx.named and not ctx.named[0].pronoun and not tested:
        before = ("in", ctx.named[0])  # "Which bowl has the fewest things? Put the mouse there."
    if before is None and tested:
        before = (k.kinds[sorted(context.kinds)[0]].receptacle or "in", context)
    if before is None:
        raise _error(ctx, rest, "it names no destination, and no placement before it says where")
    prep = {"on top": "on"}.get(m.group("prep") or "", m.group("prep") or before[0])
    return _selector(ctx, m.group("obj")), prep, before[1]


_SIDE_RELATIONS = r"next to|beside|near|by|alongside|close to|left_of|right_of|in_front_of|behind_of"
_SIDE_PLACE = re.compile(
    r"^(?P<obj>.+?)\s+(?:so that it is |so it is |so that it's |so it's )?(?:right |just |directly )?"
    rf"(?P<rel>{_SIDE_RELATIONS})\s+(?P<dest>.+)$"
)
_SIDE_WORD = re.compile(rf"\s(?P<rel>{_SIDE_RELATIONS})\s")
_RELATIVE_END = re.compile(r"\b(?:that|which) (?:is|are)$")  # "the cup that is": a relative clause of place
PLACE_SIDES = {
    "next to": "beside", "beside": "beside", "near": "beside", "by": "beside", "alongside": "beside",
    "close to": "beside", "left_of": "left_of", "right_of": "right_of", "in_front_of": "in_front_of",
    "behind_of": "behind",
}  # fmt: skip


def _split_at_side(ctx: ParseContext, rest: str) -> tuple[Selector, str, Selector] | None:
    """ "the cup next to the plate", "the banana to the left of the bowl": a place on the table beside a
    reference object (Place.relation "beside", "left_of", "right_of", "in_front_of" or "behind")."""
    m = _SIDE_PLACE.match(rest)
    if m is None:
        return None
    obj_text, rel, dest_text = m.group("obj"), m.group("rel"), m.group("dest")
    if _RELATIVE_END.search(obj_text):
        # "the cup that is left_of the bottle in_front_of the box": that side says where the cup is; the
        # place is the next side word whose object part is not a relative clause left open
        for n in _SIDE_WORD.finditer(rest, m.end("rel")):
            if not _RELATIVE_END.search(rest[: n.start()].strip()):
                obj_text, rel, dest_text = rest[: n.start()].strip(), n.group("rel"), rest[n.end() :].strip()
                break
        else:
            return None
    obj = _selector(ctx, obj_text)
    return obj, PLACE_SIDES[rel], _selector(ctx, dest_text, reference=obj)


def _relation(prep: str, dest: Selector) -> Placement:
    if prep in PLACE_SIDES.values():
        return Placement(prep)
    kinds = dest.kinds or frozenset()
    k = load()
    if prep in PREP_IN and not (kinds and all(k.kinds[x].receptacle == "on" for x in kinds)):
        return Placement.IN  # (but "in the plate", of a thing nothing goes into, is on it)
    if prep in PREP_ON or prep in PREP_IN:
        return Placement.ON
    return Placement.IN if kinds and all(k.kinds[x].receptacle == "in" for x in kinds) else Placement.ON


_PREP_SPLIT = re.compile(r"\b(into|inside|within|onto|atop|upon|in|on|over|to)\b")


def _split_at_preposition(
    ctx: ParseContext,
    rest: str,
    *,
    allow: set[str] | None = None,
    context: Selector | None = None,
) -> tuple[Selector, str, Selector] | None:
    allow = allow or (PREP_IN | PREP_ON | PREP_TO)
    first_error: ReasonerError | None = None
    found: list[tuple[Selector, str, Selector]] = []
    for m in _PREP_SPLIT.finditer(rest):
        prep = m.group(1)
        if prep not in allow:
            continue
        obj_text, dest_text = rest[: m.start()].strip(" ,"), rest[m.end() :].strip(" ,")
        obj_text = re.sub(r"\s+to (?:sit|stand|be|go|stay|rest|lie|end up)$", "", obj_text)  # "the doll to sit | on"
        if not obj_text or not dest_text or _PREP_SPLIT.match(dest_text):
            continue  # "something i could munch on | in the bowl": a destination never starts with a preposition
        excluded = _EXCLUDE.search(obj_text)
        if excluded and _PREP_SPLIT.search(re.sub(r"\b(?:on|from|in) the table\b", "", obj_text[: excluded.start()])):
            continue  # "all the toys in the hamper except the one | in the bowl": inside the exclusion
        if prep == "to" and not _to_a_destination(obj_text, dest_text):
            continue
        pronoun = re.match(r"(?:it|them)\s+", dest_text)
        locator = r"(?:next to|beside|behind|in front of|near|by|left_of|right_of|in_front_of|behind_of)\b"
        if pronoun and (_PREP_SPLIT.match(dest_text[pronoun.end() :]) or re.match(locator, dest_text[pronoun.end() :])):
            continue  # "the bowl that has the most in | it on the plate": "in it" belongs to the object
        if re.search(r"\b(?:is|are|sits|sit|lies|lie|was|were)$|\s(?:that|which)$", obj_text):
            continue  # "the cup that is on the plate": the preposition belongs to the object
        try:
            obj = _selector(ctx, obj_text)
            dest = _selector(ctx, dest_text, reference=obj)
        except ReasonerError as exc:
            first_error = first_error or exc
            continue
        found.append((obj, prep, dest))
        if not any(r.kind in LOCATORS for r in dest.relations):
            break
    if found:
        # "put everything on the plate in the basket": the last phrase is where it goes, the one before it
        # says where the object is now (the first reading, "on the plate in the basket", is rarely meant)
        return found[-1]
    if first_error is not None:
        raise first_error
    return None


def _to_a_destination(obj_text: str, dest_text: str) -> bool:
    """Whether a "to" between ``obj_text`` and ``dest_text`` says where the object goes: not after "next" or
    "close" ("the bowl ... next | to the plate": a locator, read by the side split), nor before a verb ("something
    to drink from | beside the plate": an infinitive)."""
    if re.search(r"\b(?:next|close|closer|near|nearer)$", obj_text):
        return False
    return bool(
        re.match(
            r"(?:the|a|an|my|your|his|her|our|their|me|him|us|it|them|this|that|these|those|both|each|every|all|"
            r"either|whichever|whatever|where|wherever|one|two|three|\d)\b",
            dest_text,
        )
        or _names_object(load(), dest_text.split()[:1])
    )


# -- noun phrases -----------------------------------------------------------------------------------

_EXCLUDE = re.compile(
    r"\b(?:except(?: for)?|but not|but|other than|apart from|besides|excluding|save for|with the exception of)\b\s+"
    r"(?P<x>.+)$"
)
_NEXT_TO = re.compile(
    r"\s*(?:that is |which is |that's |sitting |standing |placed )?(?:right )?(?:next to|beside|near|nearest to|"
    r"closest to|close to|adjacent to|by|alongside|nearby|nearest|closest)\s+(?P<x>.+)$"
)
_SIDE_OF = re.compile(
    r"\s*(?:that is |which is |that's |that are |which are |sitting |standing |placed |lying )?"
    r"(?:just |directly |immediately |right )?(?P<side>left_of|right_of|in_front_of|behind_of)\s+(?P<x>.+)$"
)
SIDE_TOKENS = {"left_of": "left_of", "right_of": "right_of", "in_front_of": "in_front_of", "behind_of": "behind"}
SIDE_WORDS = {
    "left": "left", "leftmost": "left", "right": "right", "rightmost": "right", "front": "front",
    "frontmost": "front", "back": "back", "backmost": "back", "rear": "back", "middle": "middle",
    "middlemost": "middle", "central": "middle", "center": "middle", "centre": "middle",
}  # fmt: skip
_FAR = re.compile(r"\s*(?:that is |which is )?(?:farthest|furthest|far|farther|further) (?:away )?from\s+(?P<x>.+)$")
_BETWEEN = re.compile(
    r"\s*(?:that is |which is |that's |sitting |standing |placed |lying )?(?P<neg>not |that is not |which is not )?"
    r"(?:right |just )?(?:in )?between\s+(?P<a>.+?)\s+and\s+(?P<b>.+)$"
)
_MOST = re.compile(
    r"\s*(?:that |which )?(?:contains|has|holds|with|containing|holding) the (?P<which>most|fewest|least|greatest "
    r"number of|smallest number of)(?: \w+)*$"
)
_FULLEST = re.compile(
    r"\b(?:fullest|most full|most occupied|most crowded|busiest|emptiest|least full|least occupied|least crowded)\b"
)
_MATCH = re.compile(
    r"\s*(?:that |which )?(?:matches|match|has the same color as|is the same color as|of the same color as|with the "
    r"same color as|in the same color as|same color as|the color of|"
    r"whose color (?:matches|is the same as|is that of|is)|"
    r"(?:that is |which is |that has |which has )?"
    r"(?:of|in|with|having) (?:the same|a matching|its|their|its own|their own) color|"
    r"(?:that is |which is )?(?:the )?same color)"
    r"\s*(?:as\s+)?(?P<x>.*)$"
)
_HOLDS_IT = re.compile(
    r"\s*(?:that|which) (?:can |could |will |would )?(?:still )?(?:hold|take|contain|fit|holds|takes|contains|fits) "
    r"(?:it|them)$|"
    r"\s*(?:that is |which is )?(?:big|large|wide|deep) enough (?:for (?:it|them)|to (?:hold|take) (?:it|them))$"
)
_FITS = re.compile(
    r"\s*(?:that |which |where |in which )?(?P<who>it|they|\w+) (?:still |can |will |would |could )*"
    r"(?:fits?|go|goes|fit|be put) ?(?:in|into|inside|within)?(?: it)?$"
)
_ODD = re.compile(
    r"(?:that |which )?(?:does not|do not) (?:belong|fit in|match)(?: with the others| with the rest| in the group)?|"
    r"odd (?:one )?out|odd (?:\w+ )?out|(?:that |which )?(?:is|looks) different from the (?:others|rest)|"
    r"(?:that is |which is )?the odd one(?: out)?|"
    r"(?:that |which )?(?:does not|do not) (?:go|fit|belong) (?:in )?with the (?:others|rest)|"
    r"(?:that |which )?(?:does not|do not) match (?:the others|the rest)|"
    r"(?:that is |which is |that are |)?(?:not like|unlike) the (?:others|rest)|(?:that is |which is )?out of place|"
    r"\bmisfit\b|\boutlier\b|\boddball\b|(?:that|which) is different\b(?: from the (?:others|rest))?|"
    r"\bintruder(?: among (?:these|the|them)(?: objects| things| items)?)?|(?:that |"
    r"which )?(?:stands|stand) out(?: from the (?:others|rest|group))?|"
    r"(?:that is |which is )?unlike the other (?:ones|objects|items|things)|"
    r"^(?:the )?odd (?=(?:object|item|thing|one)\b)|"
    r"(?:that |which )?(?:does not|do not) (?:fit|belong (?:in|to)) the (?:group|set|rest)"
)
_KNOWLEDGE_CLAUSE = re.compile(
    r"^(?P<head>.*?\b(?:something|anything|object|objects|item|items|thing|things|one|ones|toys?|stuff|everything|"
    r"tools?|devices?|utensils?|implements?))"
    # one describing word may come first: "something healthy to eat" (read with the clause by the rules)
    r"\s+(?P<clause>(?:[a-z]+ )?(?:that|which|you|a|an|they|i|we|he|she|my|your|our|their|someone|people|kids?|"
    r"children|child|toddlers?|babies|baby|one|to|for|used|useful)\b.*)$"
)
_EMPTY = re.compile(
    r"\s*(?:that is |which is |that are |which are )?(?:empty|free|unoccupied|clear)\b|"
    r"\s*with nothing (?:on|in|inside) (?:it|them)|"
    r"\s*(?:that |which )?(?:has|have|contains|holds) nothing(?: (?:in|on|inside) (?:it|them))?"
)
_OCCUPIED = re.compile(
    r"\s*(?:that |which )?(?:already )?(?:has|have|contains|holds) (?:something|anything|stuff|items?|objects?|"
    r"things?)(?: (?:in|on|inside) (?:it|them))?(?: already)?$"
)


def _adjectives_first(text: str) -> str:
    """ "the cup which is big", "the one that is red": the plain adjectives before the noun ("the big cup")."""
    m = re.match(
        r"^(?P<det>(?:the|a|an|any|all the|every) )?(?P<np>.+?) (?:that|which) (?:is|are) (?P<adj>[a-z ]+)$", text
    )
    if m is None:
        return text
    plain = set(COLOURS) | set(COLOUR_SYNONYMS) | set(SIZE_WORDS) | SMALLEST | BIGGEST | {"and", "or", "the"}
    if not all(w in plain for w in m.group("adj").split()):
        return text
    adjectives = re.sub(r"^the ", "", m.group("adj"))  # "the bowl that is the smallest": the smallest bowl
    return f"{m.group('det') or ''}{adjectives} {m.group('np')}"


_LOCATED = re.compile(
    r"^(?P<head>.+?)\s+(?:that is |which is |that are |which are |sitting |lying |resting |standing |currently |"
    r"already )*(?P<prep>in|inside|within|on|onto|atop|out of|from|off)\s+(?P<where>(?:the|a|an|that|this|each|every) "
    r"[a-z ]+|it|them)(?:\s+(?:now|right now|currently|still|at the moment))?$"
)


def _located(ctx: ParseContext, text: str) -> Selector | None:
    """ "the doll in the bowl", "everything on the plate", "the block that is in the cup": the object
    described by where it is now (a ``located_in``/``located_on`` relation), when both phrases are plain
    noun phrases; else None (the caller reads the text as one phrase)."""
    m = _LOCATED.match(text)
    if (
        m is None
        or _EXCLUDE.search(m.group("head"))
        or re.search(r"\b(?:apart|aside|away|other|different)$", m.group("head"))
    ):  # "all the toys except the one in the bowl": the exclusion's
        return None
    try:
        head = _selector(ctx, m.group("head"))
        where = _selector(ctx, m.group("where"))
    except ReasonerError:
        return None
    if where.pronoun and head.universal and not head.pronoun:
        # "the large bowl is for salad, so put everything in it into the basket": in the bowl (not everything)
        where = _antecedent(ctx, where, [c for c in (*ctx.named[:1], ctx.stated) if c is not None])
    if head.pronoun or where.pronoun or not where.one or where.generic:
        return None
    kind = "located_in" if m.group("prep") in (*PREP_IN, "out of") else "located_on"
    if m.group("prep") == "from" and where.kinds and all(load().kinds[x].receptacle == "in" for x in where.kinds):
        kind = "located_in"  # "everything from the bowl": in it; from a plate or a tray: on it
    return dataclasses.replace(head, text=text, relations=(*head.relations, _rel(kind, where)))


# words that belong to the structure of a clause, never to a noun phrase as an attribute: a noun phrase
# carrying one is a wrong split of the clause, not an object with an unknown attribute
_STRUCTURAL = frozenset(
    {w for frame in ("hold", "place", "stack", "unsupported") for v in LEXICON.verbs[frame] for w in v.split()}
    | {w for words in LEXICON.prepositions.values() for w in words}
    | LEXICON.clause_openers
    | LEXICON.pronouns
    | set(NUMBERS)
    | set(
        "and or nor not no is are was were be been being has have had do does did will would can could should must "
        "off out from with of at by under over underneath beneath below above between near behind then than it them "
        "there here what whatever which that who whose into onto inside".split()
    )
)


def _is_head(k, word: str) -> bool:
    """``word`` can be the noun of a phrase: a kind, a category or a generic noun ("thing")."""
    return bool(k.noun([word]) or k.category_members(word) or singular(word) in GENERIC)


def _in_clause_after_noun(words: list[str]) -> bool:
    """``words`` (those before some word of a phrase) hold a head noun and, after it, a clause opener: the word
    belongs to that clause ("the bowl quick | i am mid order"), not to the phrase."""
    k = load()
    heads = [i for i, w in enumerate(words) if _is_head(k, w)]
    return bool(heads) and any(w in LEXICON.clause_openers for w in words[heads[0] + 1 :])


def _phrase_end(ctx: ParseContext, k, words: list[str]) -> list[str]:
    """The words of a noun phrase up to a clause opener that follows its noun ("the basket | where it
    belongs", "the box | so nobody trips", "the basket | before bedtime"); the rest is skipped (noted).
    Never a rest that names an object: that says something the phrase needs ("the cup | or the bowl if ...")."""
    for i, w in enumerate(words):
        negated = w in ("do", "dont") and i + 1 < len(words) and words[i + 1] == "not"  # "the box | don't want ..."
        if i and (w in LEXICON.clause_openers or negated) and any(_is_head(k, x) for x in words[:i]):
            said = (
                w in ("it", "its", "they", "theyre", "she", "he")
                and i + 1 < len(words)
                and words[i + 1]
                in ("is", "are", "was", "were", "keeps", "keep", "will", "can", "might", "looks", "seems", "too", "has")
            )
            if (
                _names_object(k, words[i:]) and not said and not negated
            ):  # "the box | it is too close to the banana" is an aside
                return words
            ctx.notes.append(f"skipped {' '.join(words[i:])!r} after {' '.join(words[:i])!r}")
            return words[:i]
    return words


def _names_object(k, words: list[str]) -> bool:
    return any(k.noun([w]) or k.category_members(w) for w in words)


_CONDITION_WORDS = re.compile(r"\b(?:if|unless|otherwise|else|or|except|but|and|then|not|no|when|once|only)\b")


def _without_aside(ctx: ParseContext, text: str) -> str:
    """ "the basket, to be safe", "the box, same as always": a phrase and an aside after a comma that names
    no object and carries no condition, alternative, exclusion or order (those the grammar must read)."""
    if "," not in text:
        return text
    head, _, tail = text.partition(",")
    k = load()
    words = re.findall(r"[a-z]+", tail)
    # ", not lying out where the kids play": a "not" that negates no object is part of the aside
    if re.match(
        r"^\s*(?:and )?not (?:in|on|into|onto|inside|near|next to|beside|behind|in front of) (?:the|a|an|my) \w+\s*$",
        tail,
    ):
        ctx.notes.append(f"read {tail.strip()!r} as the destination it is not")  # "on the plate, not in the bowl"
        return head
    if re.match(r"^\s*(?:that|this|which) is (?:where|what|how|why)\b", tail):  # ", that's where veg goes"
        ctx.notes.append(f"skipped {tail.strip()!r} after {head.strip()!r}")
        return head
    checked = re.sub(r"^\s*not\s+(?!(?:the|a|an|any|this|that|these|those|my|your|one|ones)\b)", "", tail)
    if not words or _CONDITION_WORDS.search(checked) or _names_object(k, words) or not re.search(r"[a-z]", head):
        return text
    ctx.notes.append(f"skipped {tail.strip()!r} after {head.strip()!r}")
    return head


def _unknown_noun(word: str) -> bool:
    """``word`` can only be the noun of a phrase, and names nothing the reasoner knows: no kind, category,
    description, attribute or word of the grammar."""
    k = load()
    lex = LEXICON
    return not (
        _is_head(k, word)
        or word in FILLER
        or k.predicates_for(word)
        or word in _STRUCTURAL
        or word in lex.colours
        or word in lex.sizes
        or word in lex.superlatives
        or word in lex.sides
        or word in lex.skippable
        or word in NUMBERS
        or not word.isalpha()
    )


def _unknown_object(ctx: ParseContext, phrase: str, words: list[str]) -> ReasonerError:
    """The phrase names an object the reasoner does not know: refuse it by name, never a related kind."""
    k = load()
    unknown = [w for w in words if not _is_head(k, w) and w not in FILLER and not k.predicates_for(w)]
    word = unknown[-1] if unknown else words[-1]
    hint = suggest(word)
    mean = f"; did you mean {hint!r}?" if hint else ""
    known = ", ".join(sorted(k.kinds))
    others = [  # "put the beaker on the saucer": every object named that is not here, not only the first
        w
        for w in dict.fromkeys(re.findall(r"\b(?:the|a|an|my|your|this|that) ([a-z]+)\b", ctx.instruction.lower()))
        if w != word and w in LEXICON.known_words and not _is_head(k, w)
    ]
    also = f"; nor is there {', '.join(repr(w) for w in others)}" if others else ""
    return _error(
        ctx,
        phrase,
        f"no known object, category or description in it (unknown word {word!r}{also}{mean} known objects: {known})",
    )


def _same(a: Selector, b: Selector) -> bool:
    """``a`` and ``b`` describe the same objects (as said; the words may differ)."""
    return dataclasses.replace(a, text="") == dataclasses.replace(b, text="")


def _selector(ctx: ParseContext, text: str, reference: Selector | None = None) -> Selector:
    original = text.strip(" ,")
    t = " " + _without_aside(ctx, original) + " "
    t = re.sub(r"\b(?:on|from|in) the table\b|\bin the scene\b|\bover there\b|\bhere\b", " ", t)
    t = re.sub(r"\s+", " ", t).strip()
    if t in PRONOUNS or t in {"that one", "this one", "the same one", "the same object"}:
        return Selector(original, pronoun=True)
    if re.fullmatch(r"(?:all|each|both|every one) of (?:them|those|these)|them all|all of it", t):
        return Selector(original, pronoun=True, quantity=ALL)  # "move all of them": every one of what was named
    t = re.sub(r"^(?:what|whatever|whichever)\b", "something", t)  # "pick up what a child would sleep with"
    # locators that only say where the object is now: "the doll from the bowl", "the block hidden under the box"
    t = re.sub(
        r"\s+(?:that is |which is )?(?:hidden |covered |tucked |lying |sitting )?"
        r"(?:out\s+)?(?:from\s+)?(?:under|beneath|below|underneath)\s+.+$",
        "",
        t,
    )
    t = re.sub(r"\b(?:a\s+)?(?:piece|pair|bit|kind|sort|type)\s+of\s+", "", t)
    t = _adjectives_first(t)
    located = _located(ctx, t)
    if located is not None:
        return located
    placed = _LOCATED.match(t)
    noun = placed and re.fullmatch(
        r"(?:the|a|an|my|your|this|that|some) (?:[a-z]+ )?(?P<w>[a-z]+)", placed.group("head")
    )
    if (
        noun
        and not re.search(r"(?:est|most|ly)$|^(?:apart|aside|away|close|far|near|other|different)$", noun.group("w"))
        and _unknown_noun(noun.group("w"))
    ):
        words = placed.group("head").split()  # "the carrot on the plate": a carrot, not the plate
        raise _unknown_object(ctx, placed.group("head"), words)
    both = _both(ctx, original)
    if both is not None:
        return both
    t = re.sub(
        r"(?<!apart)(?<!away)(?<!different)(?<!far)(?<!farthest)(?<!furthest)(?<!other)"
        r"\s+(?:from|out of|off)\s+(?:the|a|an|that|this)\s+[a-z ]+$",
        "",
        t,
    )
    k = load()
    relations: list[Relation] = []
    exclude: list[Selector] = []
    predicates: list[str] = []
    either: tuple[str, ...] = ()
    odd = False
    m = _EXCLUDE.search(t)
    if m:
        for part in re.split(r",\s*(?:and\s+)?|\s+and\s+|\s+or\s+|\s+nor\s+", m.group("x")):
            if part.strip():
                exclude.append(_selector(ctx, part))
        t = t[: m.start()].strip()
    if _ODD.search(t):
        odd = True
        t = _ODD.sub(" ", t)
    m = _SIDE_OF.search(t)
    if m:
        relations.append(_rel(SIDE_TOKENS[m.group("side")], _selector(ctx, m.group("x"))))
        t = t[: m.start()]
    m = _BETWEEN.search(t)
    if m:
        relations.append(_rel("not_between" if m.group("neg") else "between", _pair(ctx, m.group("a"), m.group("b"))))
        t = t[: m.start()]
    for pattern, kind in ((_NEXT_TO, "next_to"), (_FAR, "far_from")):
        m = pattern.search(t)
        if m:
            relations.append(_rel(kind, _selector(ctx, m.group("x"))))
            t = t[: m.start()]
    m = _MOST.search(t)
    if m:
        relations.append(_rel("most_items" if m.group("which").startswith(("most", "greatest")) else "fewest_items"))
        t = t[: m.start()]
    m = _FULLEST.search(t)
    if m:
        relations.append(
            _rel("most_items" if m.group(0).startswith(("fullest", "most", "busiest")) else "fewest_items")
        )
        t = _FULLEST.sub(" ", t)
    m = _MATCH.search(t)
    if m:
        ref_text = re.sub(
            r"\b(?:its|their|his|her) colou?rs?\b|\bit\b|\bthem\b|\bhim\b|\bher\b", "", m.group("x")
        ).strip()
        ref_text = re.sub(r"^(?:the )?colou?r of\s+", "", ref_text)  # "matches the colour of the bowl"
        ref = _selector(ctx, ref_text) if ref_text else None
        if ref is not None and reference is not None and _same(ref, reference):
            ref = None  # "put the doll in the box that's the colour of the doll": the moved doll's own colour
        relations.append(_rel("matches_colour", ref))
        t = t[: m.start()]
    m = _HOLDS_IT.search(t)
    if m:  # "the smallest container that can hold it": one it fits in
        relations.append(_rel("fits", None))
        t = t[: m.start()]
    m = _FITS.search(t)
    capacity = re.search(r"\bfits?\b|\b(?:can|could|will|would) (?:still )?(?:go|be put)\b", m.group(0)) if m else None
    if m and m.group("who") not in {"that", "which"} and capacity:
        relations.append(_rel("fits", None))
        t = t[: m.start()]
    m = re.search(r"\s*(?:that|which) (?:is|are) not (?:empty|free|clear)$", t)
    if m:
        relations.append(_rel("occupied"))
        t = t[: m.start()]
    if _EMPTY.search(t) and not re.search(r"\bempty\b.*\b(?:of|out)\b", t):
        relations.append(_rel("empty"))
        t = _EMPTY.sub(" ", t)
    m = re.search(r"\s*(?:that|which) (?:is|are) not (?P<x>[a-z ]+)$", t)
    if m and k.predicates_for(m.group("x")):  # "everything that isn't sharp": the sharp things excluded
        exclude.append(Selector(m.group(0).strip(), predicates=k.predicates_for(m.group("x")), generic=True))
        t = t[: m.start()]
    m = _OCCUPIED.search(t)
    if m:
        relations.append(_rel("occupied"))
        t = t[: m.start()]
    if re.search(r"\b(?:occupied|full|filled|non-empty)\b", t):
        relations.append(_rel("occupied"))
        t = re.sub(r"\b(?:that is |which is )?(?:occupied|full|filled|non-empty)\b", " ", t)
    t = re.sub(r"\s+", " ", t).strip()
    m = _KNOWLEDGE_CLAUSE.match(t)
    if m:
        clause = m.group("clause")
        found = k.predicates_for(clause) or (k.predicates_by_meaning(clause) if ctx.by_meaning else ())
        if not found:
            raise _error(ctx, clause, _NO_RULE)
        if len(found) > 1 and not frozenset.intersection(*(k.members(p) for p in found)):
            if re.search(r"\bor\b", clause) and not re.search(r"\band\b", clause):
                either = tuple(found)  # "something you can eat or cuddle": one use or the other
            found = found[:1]  # no kind is all of them: "for cutting vegetables" asks for a cutting tool
        predicates.extend(found)
        t = m.group("head")
    ws = re.findall(r"[a-z]+|\d+", t)
    sides = [SIDE_WORDS[w] for w in ws if w in SIDE_WORDS]
    ws = [w for w in ws if w not in SIDE_WORDS]
    quantity: str | int = "one"
    colours: set[str] = set()
    size: str | None = None
    superlative: str | None = None
    kinds: set[str] | None = None
    generic = False
    # quantity
    i = 0
    while i < len(ws):
        w = ws[i]
        if w in ("exactly", "precisely") and i + 1 < len(ws) and (ws[i + 1].isdigit() or ws[i + 1] in NUMBERS):
            n = ws[i + 1]
            quantity = int(n) if n.isdigit() else NUMBERS[n]
            ws[i : i + 2] = []
            continue
        if w in UNIVERSAL_WORDS:
            quantity = "all"
        if i and ws[i - 1] in ("the", "all", "these", "those") and (w.isdigit() or w in NUMBERS) and w != "one":
            quantity = "all"  # "the three mugs", "all four blocks": each of them
            del ws[i]
            continue
        i += 1
    if quantity == "one" and ws and (ws[0].isdigit() or (ws[0] in NUMBERS and ws[0] != "one")):
        quantity = int(ws[0]) if ws[0].isdigit() else NUMBERS[ws[0]]
        ws = ws[1:]
    determined = {"the", "a", "an", "my", "your", "his", "her", "our", "their", "this", "that", "these", "those",
                  "some", "any", "one", "each", "either", "which", "whichever"}  # fmt: skip
    bare = ws and ws[0] not in determined and not odd and not {"among", "of", "from", "between"} & set(ws)
    if quantity == "one" and bare and singular(ws[-1]) != ws[-1] and _is_head(load(), ws[-1]):
        quantity = "all"  # a bare plural: "put bananas in the bowl", "stuffed animals in the box"
    leftover: list[str] = []
    noun_words: list[str] = []
    for j, w in enumerate(ws):
        c = COLOUR_SYNONYMS.get(w, w)
        if c in COLOURS or (w.endswith("ish") and w[:-3] in COLOURS):
            colours.add(c if c in COLOURS else w[:-3])
            continue
        if w in SMALLEST:
            superlative = "min"
            continue
        if w in BIGGEST:
            superlative = "max"
            continue
        if w == "least" and j + 1 < len(ws) and ws[j + 1] in ("big", "large"):
            superlative = "min"
            continue
        if w in SIZE_WORDS and j + 1 < len(ws) and not _in_clause_after_noun(ws[:j]):
            size = SIZE_WORDS[w]  # of the noun it is said before, not "the bowl quick | i am mid order"
            continue
        if w in ("all", "every", "each", "exactly", "precisely", "or", "and", "nor", "either", "a", "an", "any",
                 "some", "the", "both", "of", "color", "colored", "coloured"):  # fmt: skip
            continue
        noun_words.append(w)
    # words after the head noun that start a clause or say nothing about the object end the phrase
    # ("the basket where it belongs", "the plate again"): skipped, and noted for the trace
    noun_words = _phrase_end(ctx, k, noun_words)
    head_word = noun_words[-1] if noun_words else None
    described_many = False  # the phrase's noun is a description in the plural ("the snacks", "the electronics")
    # the head noun: the longest known noun phrase at the end; earlier words must be known too
    while noun_words:
        name, n = k.noun_span(noun_words) or (None, 0)
        if name is not None and singular(noun_words[-1]) == name and k.category_members(name) not in (None, {name}):
            name = None  # "a container": the category (cups, bowls, baskets, covers), not only the cover kind
        elif (
            name is not None
            and n == 1
            and noun_words[-1] != singular(noun_words[-1])
            and singular(noun_words[-1]) != name
            and (k.category_members(noun_words[-1]) or set()) - {name}
        ):
            name = None  # "all the dishes": the category (cups, plates, bowls); "a dish" alone is a bowl
        if name is not None:
            kinds = {name}
            leftover = noun_words[:-n]
            plural = noun_words[-1] != singular(noun_words[-1])
            break
        last = noun_words[-1]
        members = k.category_members(last) or (
            k.category_members(" ".join(noun_words[-2:])) if len(noun_words) > 1 else None
        )
        if members is not None:
            kinds = set(members)
            leftover = noun_words[:-1]
            plural = last != singular(last)
            member = k.noun_span(leftover) if leftover else None
            if member is not None and member[0] in kinds:  # "the elephant toy": the elephant, one of the toys
                kinds, leftover = {member[0]}, leftover[: -member[1]]
            break
        if singular(last) in GENERIC:
            generic = True
            leftover = noun_words[:-1]
            plural = last != singular(last) or last == "everything"
            if last == "everything":
                quantity = "all"
            break
        if last in FILLER:
            noun_words = noun_words[:-1]
            continue
        if last == head_word and last in LEXICON.known_words and k.noun([last]) is None:
            raise _unknown_object(ctx, original, noun_words)  # "hand me the laptop": not the mouse it goes with
        described = k.predicates_for(last)
        if described:  # "something sticky", "anything poisonous", "a veggie"
            predicates.extend(p for p in described if p not in predicates)
            described_many = described_many or (last == head_word and singular(last) != last)  # "the snacks"
            noun_words = noun_words[:-1]
            continue
        if last in LEXICON.skippable and any(_is_head(k, w) for w in noun_words[:-1]):
            ctx.notes.append(f"skipped {last!r} after {' '.join(noun_words[:-1])!r}")
            noun_words = noun_words[:-1]
            continue
        raise _unknown_object(ctx, original, noun_words)
    else:
        if predicates or colours or superlative or relations or odd or sides or quantity == "all" or exclude:
            generic, plural = True, described_many
        else:
            raise _error(ctx, original, "it names no object")
    extra = [w for w in leftover if w not in FILLER and w not in PRONOUNS]
    for w in extra:
        if w in SIZE_WORDS:
            size = SIZE_WORDS[w]
        elif w in ("near", "far"):
            continue
        elif (
            kinds
            and len(kinds) > 1
            and k.noun([w]) is None
            and k.category_members(w)
            and set(k.category_members(w)) < kinds
            and not re.search(r"\b(?:or|and|nor)\b", t)
        ):
            kinds &= set(k.category_members(w))  # "the storage containers": the containers that are for storage
        elif (
            kinds
            and k.noun([w]) is None
            and k.category_members(w)
            and not kinds & set(k.category_members(w))
            and not re.search(r"\b(?:or|and|nor)\b", t)
        ):
            # "the fruit bowl", "the toy box": a noun that says what the receptacle is for, not what it is
            ctx.notes.append(f"read {w!r} in {original!r} as what it holds, not an attribute")
        elif k.predicates_for(w):  # "dangerous things", "edible items", "soft toys"
            predicates.extend(p for p in k.predicates_for(w) if p not in predicates)
        elif k.noun([w]) not in (None, *(kinds or ())) and kinds and re.search(r"\bor\b", t):
            kinds.add(k.noun([w]))  # "the knife or the scissors": either
        elif k.noun([w]) not in (None, *(kinds or ())) and kinds and not re.search(r"\b(?:and|nor)\b", t):
            # "the scissors in the box, the knife": two objects in one phrase, not a knife
            raise _error(ctx, original, f"it names two objects ({w!r} and {sorted(kinds)[0]!r})")
        elif k.noun([w]) is None and k.category_members(w) is None and w in LEXICON.known_words and " and " in f" {t} ":
            raise _unknown_object(ctx, original, [w])  # "the beaker and the flask": no beaker here, not the flask alone
        elif k.noun([w]) is None and k.category_members(w) is None and w not in GENERIC and w in _STRUCTURAL:
            raise _error(ctx, original, f"the word {w!r} is not an attribute the reasoner knows")
        elif k.noun([w]) is None and k.category_members(w) is None and w not in GENERIC:
            # a describing word the reasoner cannot check ("the shiny cup"): the object is still the cup
            ctx.notes.append(f"ignored {w!r} in {original!r}: not an attribute perception reports")
    any_of: tuple[str, ...] = ()
    if either and not kinds:
        any_of, predicates = either, [p for p in predicates if p not in either]
    elif len(predicates) > 1 and re.search(r"\bor\b", t) and not re.search(r"\band\b", t) and not kinds:
        any_of, predicates = tuple(predicates), []  # "anything sharp or poisonous": either property
    elif predicates and kinds and re.search(r"\bor\b", t) and not re.search(r"\band\b", t):
        # "a fruit or a vegetable", "anything electronic or sticky": a kind or a property, either
        kinds = set(kinds) | {x for p in predicates for x in k.members(p)}
        predicates = []
    if plural and quantity == "one" and re.match(r"^(?:the|all|these|those|my|your|his|her|our|their)\b", t):
        quantity = "all"
    if (
        quantity == "one"
        and not re.match(r"^(?:a|an|one|some|any|this|that|something|a thing)\b", t)
        and re.search(rf"\b(?:{'|'.join(MASS_NOUNS)})$", t)
    ):
        quantity = "all"  # "the food", "food on the plate": all of it
    if superlative and quantity == "all" and not re.match(r"^(?:all|every|each)\b", t):
        quantity = "one"  # "the largest of the toys": one of them
    if generic and reference is not None and reference.kinds and re.search(r"\bones?$", t):
        kinds, generic = set(reference.kinds), False  # "the blue block onto the red one": a red block
    if generic and not kinds:
        kinds = None
    return Selector(
        text=original,
        kinds=frozenset(kinds) if kinds else None,
        colours=frozenset(colours),
        size=Size(size) if size else None,
        superlative=Extreme(superlative) if superlative else None,
        predicates=tuple(predicates),
        any_of=any_of,
        exclude=tuple(exclude),
        quantity=_quantity(quantity),
        relations=tuple(relations),
        odd_one_out=odd,
        generic=generic,
        sides=tuple(Side(x) for x in dict.fromkeys(sides)),
    )

"""A paraphrase battery for the offline reasoner's instruction parser.

Each case is an instruction a user might type to the tabletop robot and the goal a careful person
reads in it, written without looking at what the parser does. The expectation is compared with the
parse result by meaning where the goal types allow several spellings of one meaning: a selector's
kinds are compared as the set of kinds it can select (named kinds, categories and knowledge
predicates alike), and a conditional with the complementary test ("is empty" / "is occupied",
"exists" / "absent") and swapped branches counts as the same. Parse-only and fast: no model loads
(``PIGEY_EMBEDDINGS=none``).

Cases the parser gets wrong are marked ``xfail(strict=True)`` with what it does wrong (``bug(...)``);
the first run had 61, all fixed since.
"""

from __future__ import annotations

import itertools
from typing import Any

import pytest

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners.goal import Exactly
from services.orchestrator.reasoners.goal import InOrder as Sequence
from services.orchestrator.reasoners.instruction import (
    Conditional,
    Hold,
    Imitate,
    Place,
    Restore,
    Selector,
    Stack,
    parse,
)
from services.orchestrator.reasoners.knowledge import load


@pytest.fixture(autouse=True)
def _no_embeddings(monkeypatch):
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


# -- expectations -----------------------------------------------------------------------------------

ALL = frozenset(load().kinds)
TOYS = {"doll", "bunny", "elephant", "block"}
CONTAINERS = {"cup", "bowl", "basket", "container"}  # at least these (a bottle may count too)


def sel(kinds: Any = None, **kw: Any) -> dict:
    """An expected selector. kinds: a kind name, a set of kinds ("*": any object), compared with the
    kinds the selector can select. Other keys (checked when given, else the defaults of a plain noun
    phrase): kinds_ge (at least these kinds), colours, size, superlative, quantity (a value or a tuple
    of acceptable values), predicates (these among the selector's), odd, words (side words),
    relations [(kind, ref sel or None)], exclude [sel]."""
    spec = dict(kw)
    if kinds is not None:
        spec["kinds"] = ALL if kinds == "*" else ({kinds} if isinstance(kinds, str) else set(kinds))
    return spec


def P(obj: Any, dest: Any, relation: str, keep_out: list | None = None) -> dict:
    return {"type": Place, "obj": obj, "dest": dest, "relation": relation, "keep_out": keep_out or []}


def H(obj: Any) -> dict:
    return {"type": Hold, "obj": obj}


def S(obj: Any) -> dict:
    return {"type": Stack, "obj": obj}


def C(kind: str, subject: Any, then: dict | None, otherwise: dict | None = None) -> dict:
    return {"type": Conditional, "kind": kind, "subject": subject, "then": then, "otherwise": otherwise}


def Q(*steps: dict) -> dict:
    return {"type": Sequence, "steps": list(steps)}


R = {"type": Restore}
I = {"type": Imitate}  # noqa: E741

_COMPLEMENT = {"empty": "occupied", "occupied": "empty", "exists": "absent", "absent": "exists"}


def _spec(x: Any) -> dict:
    return sel(x) if isinstance(x, (str, set, frozenset)) else x


def denotation(s: Selector) -> set[str]:
    """The kinds a selector can select: its kinds (any, when none) that have all its predicates."""
    k = load()
    kinds = set(s.kinds) if s.kinds else set(ALL)
    for p in s.predicates:
        kinds &= k.members(p)
    return kinds


def check_selector(s: Any, spec: Any, where: str) -> list[str]:
    spec = _spec(spec)
    if not isinstance(s, Selector):
        return [f"{where}: expected a selector, got {s!r}"]
    bad: list[str] = []
    den = denotation(s)
    if "kinds" in spec and den != spec["kinds"]:
        bad.append(f"{where}: selects kinds {sorted(den)}, expected {sorted(spec['kinds'])}")
    if "kinds_ge" in spec and not den >= set(spec["kinds_ge"]):
        bad.append(f"{where}: selects kinds {sorted(den)}, expected at least {sorted(spec['kinds_ge'])}")
    if not set(spec.get("predicates", ())) <= set(s.predicates):
        bad.append(f"{where}: predicates {s.predicates}, expected {spec['predicates']} among them")
    for key, attr, default in (
        ("colours", "colours", set()),
        ("size", "size", None),
        ("superlative", "superlative", None),
        ("odd", "odd_one_out", False),
    ):
        want = spec.get(key, default)
        got = getattr(s, attr)
        if (set(got) if key == "colours" else got) != want:
            bad.append(f"{where}: {attr} {got!r}, expected {want!r}")
    want_q = spec.get("quantity", "one")
    got_q = s.quantity.n if isinstance(s.quantity, Exactly) else str(s.quantity)
    if got_q not in (want_q if isinstance(want_q, tuple) else (want_q,)):
        bad.append(f"{where}: quantity {s.quantity!r}, expected {want_q!r}")
    if set(s.sides) != set(spec.get("words", ())):
        bad.append(f"{where}: side words {s.sides}, expected {tuple(spec.get('words', ()))}")
    want_rel = spec.get("relations", [])
    if [r.kind for r in s.relations] != [r[0] for r in want_rel]:
        bad.append(f"{where}: relations {[r.kind for r in s.relations]}, expected {[r[0] for r in want_rel]}")
    else:
        for r, (kind, ref) in zip(s.relations, want_rel, strict=True):
            if ref is None:
                if r.ref is not None:
                    bad.append(f"{where}: relation {kind} has a reference {r.ref.text!r}, expected none")
            elif r.ref is None:
                bad.append(f"{where}: relation {kind} has no reference")
            else:
                bad += check_selector(r.ref, ref, f"{where}.{kind}")
    want_ex = [_spec(e) for e in spec.get("exclude", [])]
    if len(s.exclude) != len(want_ex):
        bad.append(f"{where}: excludes {[e.text for e in s.exclude]}, expected {len(want_ex)} exclusions")
    elif want_ex and not any(
        not any(check_selector(e, w, "") for e, w in zip(perm, want_ex, strict=True))
        for perm in itertools.permutations(s.exclude)
    ):
        bad.append(f"{where}: excludes {[(e.text, sorted(denotation(e))) for e in s.exclude]}, expected {want_ex}")
    return bad


def check_step(step: Any, spec: dict | None, where: str = "goal") -> list[str]:
    if spec is None:
        return [] if step is None else [f"{where}: expected nothing, got {step!r}"]
    if not isinstance(step, spec["type"]):
        return [f"{where}: expected {spec['type'].__name__}, got {step!r}"]
    t = spec["type"]
    if t in (Hold, Stack):
        return check_selector(step.obj, spec["obj"], f"{where}.obj")
    if t is Place:
        bad = check_selector(step.obj, spec["obj"], f"{where}.obj")
        bad += check_selector(step.dest, spec["dest"], f"{where}.dest")
        if step.relation != spec["relation"]:
            bad.append(f"{where}: relation {step.relation!r}, expected {spec['relation']!r}")
        if len(step.keep_out) != len(spec["keep_out"]):
            bad.append(f"{where}: keep_out {[s.text for s in step.keep_out]}, expected {spec['keep_out']}")
        else:
            for s, w in zip(step.keep_out, spec["keep_out"], strict=True):
                bad += check_selector(s, w, f"{where}.keep_out")
        return bad
    if t is Sequence:
        if len(step.steps) != len(spec["steps"]):
            return [f"{where}: {len(step.steps)} steps, expected {len(spec['steps'])}: {step!r}"]
        return [b for i, (s, w) in enumerate(zip(step.steps, spec["steps"], strict=True))
                for b in check_step(s, w, f"{where}.steps[{i}]")]  # fmt: skip
    if t is Conditional:
        kind = step.condition.kind
        if kind == spec["kind"]:
            then, otherwise = spec["then"], spec["otherwise"]
        elif kind == _COMPLEMENT[spec["kind"]]:  # the same test, negated, with the branches swapped
            then, otherwise = spec["otherwise"], spec["then"]
        else:
            return [f"{where}: condition {kind!r}, expected {spec['kind']!r} (or its complement)"]
        bad = check_selector(step.condition.subject, spec["subject"], f"{where}.condition")
        bad += check_step(step.then, then, f"{where}.then")
        bad += check_step(step.otherwise, otherwise, f"{where}.otherwise")
        return bad
    return []  # Restore, Imitate


def case(text: str, spec: dict) -> Any:
    return pytest.param(text, spec, id=text)


def bug(reason: str, text: str, spec: dict) -> Any:
    """A case the parser gets wrong (reason: what it does wrong); the expectation is the right one."""
    return pytest.param(text, spec, id=text, marks=pytest.mark.xfail(strict=True, reason=reason))


# -- the battery ------------------------------------------------------------------------------------

PICK_AND_PLACE = [
    case("Grab the banana and put it on the plate.", P("banana", "plate", "on")),
    case("Take the mouse and place it in the basket", P("mouse", "basket", "in")),
    case("Could you please put the bunny in the basket?", P("bunny", "basket", "in")),
    case(
        "I'd like you to place the knife in the box.",
        P("knife", "container", "in"),
    ),
    case("Fetch the glue and set it on the plate", P("glue", "plate", "on")),
    case("Lift the cup and put it onto the plate.", P("cup", "plate", "on")),
    case("Drop the scissors into the basket.", P("scissors", "basket", "in")),
    case("Move the bleach into the bin", P("bleach", "basket", "in")),
    case("Transfer the banana to the bowl.", P("banana", "bowl", "in")),
    case("Put the tape on top of the plate", P("tape", "plate", "on")),
    case("Place the eggplant inside the basket.", P("eggplant", "basket", "in")),
    case("Pick up the elephant and put it into the cup.", P("elephant", "cup", "in")),
    case("Take the knife to the plate.", P("knife", "plate", "on")),
    case("Put the dolls in the basket.", P(sel("doll", quantity="all"), "basket", "in")),
    case("Put a block in the bowl.", P("block", "bowl", "in")),
    case(
        "Kindly move the bottle onto the plate.",
        P("bottle", "plate", "on"),
    ),
    case("Hey robot, can you grab the rabbit and drop it in the hamper?", P("bunny", "basket", "in")),
    case(
        "Would you mind putting the cup on the plate?",
        P("cup", "plate", "on"),
    ),
    case("Please pick up the mug.", H("cup")),
    case("Get me the scissors.", H("scissors")),
    case("Put the aubergine on the platter.", P("eggplant", "plate", "on")),
    case("Place the cube onto the saucer.", P("block", "plate", "on")),
    case("Set the figurine inside the bowl.", P("doll", "bowl", "in")),
    case("Put the glue stick in the mug", P("glue", "cup", "in")),
    case("Toss the banana into the basket!", P("banana", "basket", "in")),
    case(
        "I need the doll in the bowl.",
        P("doll", "bowl", "in"),
    ),
    case(
        "The banana goes on the plate.",
        P("banana", "plate", "on"),
    ),
    case(
        "Put the knife and the scissors in the box.",
        P(sel({"knife", "scissors"}, quantity="all"), "container", "in"),
    ),
    case("Pick up the bunny, please.", H("bunny")),
    case(
        "Grab the doll from the bowl and put it on the plate.",
        P(sel("doll", relations=[("located_on", "bowl")]), "plate", "on"),  # from: in or on it
    ),
    case(
        "Remove the doll from the bowl and put it in the basket.",
        P(sel("doll", relations=[("located_on", "bowl")]), "basket", "in"),
    ),
    case("Go ahead and lay the tape on the plate.", P("tape", "plate", "on")),
    case(
        "Carry the computer mouse over to the basket.",
        P("mouse", "basket", "in"),
    ),
    case(
        "Can you stick the banana in the bowl for me?",
        P("banana", "bowl", "in"),
    ),
    case("Hold the elephant.", H("elephant")),
]

WORLD_KNOWLEDGE = [
    case("Hand me something you'd use to cut paper.", H(sel(predicates=("cutting",)))),
    case(
        "Put a thing for wrapping a parcel in the basket.",
        P(sel("tape"), "basket", "in"),
    ),
    case("Grab an item a toddler would play with and put it in the basket.", P(sel(TOYS), "basket", "in")),
    case("Put something you can drink from on the plate.", P(sel(predicates=("drinkware",)), "plate", "on")),
    case(
        "Put the dangerous items in the box.",
        P(sel({"scissors", "knife", "bleach"}, quantity="all"), "container", "in"),
    ),
    case("Move something you would clean the floor with into the basket.", P("bleach", "basket", "in")),
    case(
        "Pick up an item for cutting vegetables.",
        H(sel({"knife", "scissors"})),
    ),
    case(
        "Fetch a piece of fruit and put it in the bowl.",
        P("banana", "bowl", "in"),
    ),
    case("Put all the food on the plate.", P(sel({"eggplant", "banana"}, quantity="all"), "plate", "on")),
    case("Take the thing you'd move the cursor with and put it on the plate.", P("mouse", "plate", "on")),
    case(
        "Put something sticky on the plate.",
        P(sel({"glue", "tape"}), "plate", "on"),
    ),
    case("Put the animals in the basket.", P(sel({"bunny", "elephant"}, quantity="all"), "basket", "in")),
    case(
        "Give me something poisonous.",
        H("bleach"),
    ),
    case("Place the vegetable on the plate.", P("eggplant", "plate", "on")),
    case("Put a soft toy in the basket.", P(sel({"doll", "bunny", "elephant"}), "basket", "in")),
    case("Put the thing you'd use to fix a torn page on the plate.", P(sel({"glue", "tape"}), "plate", "on")),
    case("Hand me the electronic device.", H("mouse")),
    case("Move every sharp object into the box.", P(sel({"scissors", "knife"}, quantity="all"), "container", "in")),
    case(
        "Pick up something a kid could hug at night and put it in the basket.",
        P(sel({"doll", "bunny", "elephant"}), "basket", "in"),
    ),
    case("Put a thing you would eat for a snack in the bowl.", P(sel(predicates=("edible",)), "bowl", "in")),
    case("Grab an item you might find on an office desk.", H(sel(predicates=("office",)))),
    case("Put whatever you'd cook dinner with on the plate.", P("eggplant", "plate", "on")),
]

ATTRIBUTES = [
    case("Put the big red cup on the plate.", P(sel("cup", colours={"red"}, size="large"), "plate", "on")),
    case("Grab the little block.", H(sel("block", size="small"))),
    case("Move the blue bowl into the basket.", P(sel("bowl", colours={"blue"}), "basket", "in")),
    case("Set the small green cup on the plate.", P(sel("cup", colours={"green"}, size="small"), "plate", "on")),
    case(
        "Put the yellow banana in the large basket.",
        P(sel("banana", colours={"yellow"}), sel("basket", size="large"), "in"),
    ),
    case(
        "Take the purple eggplant and drop it in the white bowl.",
        P(sel("eggplant", colours={"purple"}), sel("bowl", colours={"white"}), "in"),
    ),
    case(
        "Drop the gray mouse on the red plate.", P(sel("mouse", colours={"grey"}), sel("plate", colours={"red"}), "on")
    ),
    case("Put the medium bowl in the basket.", P(sel("bowl", size="medium"), "basket", "in")),
    case("Place the pink doll in the big bowl.", P(sel("doll", colours={"pink"}), sel("bowl", size="large"), "in")),
    case("Lift the orange block.", H(sel("block", colours={"orange"}))),
    case(
        "Put the tiny blue cube into the big green bowl.",
        P(sel("block", colours={"blue"}, size="small"), sel("bowl", colours={"green"}, size="large"), "in"),
    ),
    case("Put a green toy in the cup.", P(sel(TOYS, colours={"green"}), "cup", "in")),
]

SUPERLATIVES = [
    case("Put the largest bowl in the basket.", P(sel("bowl", superlative="max"), "basket", "in")),
    case("Grab the tiniest toy.", H(sel(TOYS, superlative="min"))),
    case("Put the doll in the biggest bowl.", P("doll", sel("bowl", superlative="max"), "in")),
    case("Move the smallest cup onto the plate.", P(sel("cup", superlative="min"), "plate", "on")),
    case("Pick up the heaviest object.", H(sel("*", superlative="max"))),
    case("Put the littlest block in the cup.", P(sel("block", superlative="min"), "cup", "in")),
    case(
        "Place the largest toy in the smallest basket.",
        P(sel(TOYS, superlative="max"), sel("basket", superlative="min"), "in"),
    ),
    case("Put the tallest bottle on the plate.", P(sel("bottle", superlative="max"), "plate", "on")),
]

EXCLUSION = [
    case(
        "Put all but the cup in the basket.",
        P(sel("*", quantity="all", exclude=["cup"]), "basket", "in"),
    ),
    case(
        "Move everything apart from the knife onto the plate.",
        P(sel("*", quantity="all", exclude=["knife"]), "plate", "on"),
    ),
    case(
        "Put every toy except the bunny in the basket.", P(sel(TOYS, quantity="all", exclude=["bunny"]), "basket", "in")
    ),
    case(
        "Put all the objects other than the bowl and the plate in the basket.",
        P(sel("*", quantity="all", exclude=["bowl", "plate"]), "basket", "in"),
    ),
    case(
        "Place everything but the sharp things in the box.",
        P(sel("*", quantity="all", exclude=[sel({"scissors", "knife"}, quantity="all")]), "container", "in"),
    ),
    case(
        "Move all of the blocks except the red one into the bowl.",
        P(sel("block", quantity="all", exclude=[sel(colours={"red"})]), "bowl", "in"),
    ),
    case(
        "Put everything on the table in the basket except the mouse.",
        P(sel("*", quantity="all", exclude=["mouse"]), "basket", "in"),
    ),
    case(
        "Excluding the banana, put all the food in the bowl.",
        P(sel({"banana", "eggplant"}, quantity="all", exclude=["banana"]), "bowl", "in"),
    ),
]

ODD_ONE_OUT = [
    case(
        "Pick out the item that doesn't go with the others and put it in the bowl.",
        P(sel("*", odd=True), "bowl", "in"),
    ),
    case("Put the odd one out in the basket.", P(sel("*", odd=True), "basket", "in")),
    case(
        "Grab whichever object doesn't match the rest.",
        H(sel("*", odd=True)),
    ),
    case("Move the thing that is different from the others onto the plate.", P(sel("*", odd=True), "plate", "on")),
    case(
        "Which one doesn't belong? Put it on the plate.",
        P(sel("*", odd=True), "plate", "on"),
    ),
    case(
        "Find the object that is the odd one out and drop it in the basket.",
        P(sel("*", odd=True), "basket", "in"),
    ),
]

QUANTITIES = [
    case("Put two of the blocks in the bowl.", P(sel("block", quantity=2), "bowl", "in")),
    case("Place exactly three items in the basket.", P(sel("*", quantity=3), "basket", "in")),
    case("Put every toy in the basket.", P(sel(TOYS, quantity="all"), "basket", "in")),
    case("Put the doll in a container.", P("doll", sel(kinds_ge=CONTAINERS), "in")),
    case("Grab any one of the cups.", H("cup")),
    case(
        "Put both bowls in the basket.",
        P(sel("bowl", quantity=("all", 2)), "basket", "in"),
    ),
    case("Put a couple of blocks in the cup.", P(sel("block", quantity=2), "cup", "in")),
    case("Move three toys into the basket.", P(sel(TOYS, quantity=3), "basket", "in")),
    case("Put all the cups on the plate.", P(sel("cup", quantity="all"), "plate", "on")),
    case("Place four objects on the plate.", P(sel("*", quantity=4), "plate", "on")),
    case("Put just one item in the cup.", P(sel("*", quantity=("one", 1)), "cup", "in")),
    case("Put the blocks in the basket.", P(sel("block", quantity="all"), "basket", "in")),
    case("Put each of the animals in the bowl.", P(sel({"bunny", "elephant"}, quantity="all"), "bowl", "in")),
    case("Drop precisely 2 blocks into the basket.", P(sel("block", quantity=2), "basket", "in")),
]

CONDITIONS = [
    case(
        "If the bowl is empty, put the banana in it, otherwise put the banana on the plate.",
        C("empty", "bowl", P("banana", "bowl", "in"), P("banana", "plate", "on")),
    ),
    case(
        "In case the cup has something in it, put the doll in the basket; otherwise put the doll in the cup.",
        C("occupied", "cup", P("doll", "basket", "in"), P("doll", "cup", "in")),
    ),
    case(
        "Put the doll in the basket unless the bowl is empty.",
        C("occupied", "bowl", P("doll", "basket", "in")),
    ),
    case(
        "Unless the plate is occupied, set the cup on it.",
        C("empty", "plate", P("cup", "plate", "on")),
    ),
    case(
        "If there is a knife on the table, put it in the box.",
        C("exists", "knife", P("knife", "container", "in")),
    ),
    case("If there's no bowl, put the banana on the plate.", C("absent", "bowl", P("banana", "plate", "on"))),
    case(
        "If the basket is full, put the block in the bowl; if not, put it in the basket.",
        C("occupied", "basket", P("block", "bowl", "in"), P("block", "basket", "in")),
    ),
    case(
        "Should the cup be empty, drop the block into it.",
        C("empty", "cup", P("block", "cup", "in")),
    ),
    case(
        "When the plate is clear, put the banana on it.",
        C("empty", "plate", P("banana", "plate", "on")),
    ),
    case(
        "Put the elephant in the bowl if the bowl is empty; otherwise put it in the basket.",
        C("empty", "bowl", P("elephant", "bowl", "in"), P("elephant", "basket", "in")),
    ),
    case("If the mug isn't empty, put the block on the plate.", C("occupied", "cup", P("block", "plate", "on"))),
    case(
        "If there is a red block, put it in the cup; otherwise put the blue block in the cup.",
        C(
            "exists",
            sel("block", colours={"red"}),
            P(sel("block", colours={"red"}), "cup", "in"),
            P(sel("block", colours={"blue"}), "cup", "in"),
        ),
    ),
    case(
        "Put the doll in the cup unless the cup is full, in which case put it in the basket.",
        C("occupied", "cup", P("doll", "basket", "in"), P("doll", "cup", "in")),
    ),
    case(
        "If the bowl has nothing in it, put the mouse in the bowl. Otherwise, put the mouse on the plate.",
        C("empty", "bowl", P("mouse", "bowl", "in"), P("mouse", "plate", "on")),
    ),
]

ORDER = [
    case(
        "First put the banana in the bowl, then put the eggplant on the plate.",
        Q(P("banana", "bowl", "in"), P("eggplant", "plate", "on")),
    ),
    case(
        "Put the cup on the plate. After that, put the doll in the cup.",
        Q(P("cup", "plate", "on"), P("doll", "cup", "in")),
    ),
    case(
        "Place the block in the bowl and afterwards move the bowl into the basket.",
        Q(P("block", "bowl", "in"), P("bowl", "basket", "in")),
    ),
    case("Grab the tape, then drop it in the basket.", P("tape", "basket", "in")),
    case(
        "Put the doll in the basket after you put the cup on the plate.",
        Q(P("cup", "plate", "on"), P("doll", "basket", "in")),
    ),
    case(
        "Before you move the doll into the basket, set the cup on the plate.",
        Q(P("cup", "plate", "on"), P("doll", "basket", "in")),
    ),
    case(
        "Start by putting the knife in the box, and then put the scissors in the box too.",
        Q(P("knife", "container", "in"), P("scissors", "container", "in")),
    ),
    case(
        "Pick up the banana, put it in the bowl, then put the bowl on the plate.",
        Q(P("banana", "bowl", "in"), P("bowl", "plate", "on")),
    ),
    case(
        "Put the mouse on the plate, and finally put the glue in the cup.",
        Q(P("mouse", "plate", "on"), P("glue", "cup", "in")),
    ),
    case(
        "Put the bunny in the basket. Next, put the elephant in the basket. Finally put the doll in the bowl.",
        Q(P("bunny", "basket", "in"), P("elephant", "basket", "in"), P("doll", "bowl", "in")),
    ),
    case(
        "Move the cup into the basket, and after that place the banana on the plate.",
        Q(P("cup", "basket", "in"), P("banana", "plate", "on")),
    ),
]

RELATIONS = [
    case(
        "Put the banana in the bowl nearest the cup.",
        P("banana", sel("bowl", relations=[("next_to", "cup")]), "in"),
    ),
    case(
        "Put the doll in the bowl with the most stuff in it.",
        P("doll", sel("bowl", relations=[("most_items", None)]), "in"),
    ),
    case(
        "Put the block into the smallest container that it fits into.",
        P("block", sel(kinds_ge=CONTAINERS, superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the tape in the smallest bowl it fits in.",
        P("tape", sel("bowl", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the doll in the bowl that is the same colour as the doll.",
        P("doll", sel("bowl", relations=[("matches_colour", "doll")]), "in"),
    ),
    case(
        "Put the bunny in the bowl that matches the bunny's colour.",
        P("bunny", sel("bowl", relations=[("matches_colour", "bunny")]), "in"),
    ),
    case(
        "Put the elephant in the emptiest bowl.", P("elephant", sel("bowl", relations=[("fewest_items", None)]), "in")
    ),
    case(
        "Put the block in the bowl farthest from the plate.",
        P("block", sel("bowl", relations=[("far_from", "plate")]), "in"),
    ),
    case(
        "Take the cup closest to the basket and put it on the plate.",
        P(sel("cup", relations=[("next_to", "basket")]), "plate", "on"),
    ),
    case(
        "Put the banana in the bowl with the fewest things in it.",
        P("banana", sel("bowl", relations=[("fewest_items", None)]), "in"),
    ),
    case(
        "Put the doll on the plate that has nothing on it.",
        P("doll", sel("plate", relations=[("empty", None)]), "on"),
    ),
    case(
        "Put the mouse in a bowl that already has something in it.",
        P("mouse", sel("bowl", relations=[("occupied", None)]), "in"),
    ),
    case(
        "Place the block in the cup that has the same color as the block.",
        P("block", sel("cup", relations=[("matches_colour", "block")]), "in"),
    ),
    case("Put the glue in the fullest bowl.", P("glue", sel("bowl", relations=[("most_items", None)]), "in")),
]

SIDES = [
    case("Drop the banana into the bowl on the left.", P("banana", sel("bowl", words=("left",)), "in")),
    case("Put the rightmost block in the cup.", P(sel("block", words=("right",)), "cup", "in")),
    case("Put the cup behind the plate in the basket.", P(sel("cup", relations=[("behind", "plate")]), "basket", "in")),
    case("Put the banana to the right of the bowl.", P("banana", "bowl", "right_of")),
    case("Set the mug next to the basket.", P("cup", "basket", "beside")),
    case("Place the doll beside the plate.", P("doll", "plate", "beside")),
    case("Put the block in front of the cup.", P("block", "cup", "in_front_of")),
    case("Move the knife behind the bowl.", P("knife", "bowl", "behind")),
    case("Put the bunny to the left of the basket.", P("bunny", "basket", "left_of")),
    case("Grab the leftmost cup.", H(sel("cup", words=("left",)))),
    case(
        "Put the cup on the right in the bowl on the left.",
        P(sel("cup", words=("right",)), sel("bowl", words=("left",)), "in"),
    ),
    case("Take the block in the middle and put it in the cup.", P(sel("block", words=("middle",)), "cup", "in")),
    case("Place the doll in the bowl at the front.", P("doll", sel("bowl", words=("front",)), "in")),
    case("Put the cup near the plate.", P("cup", "plate", "beside")),
    case("Place the elephant right next to the basket.", P("elephant", "basket", "beside")),
    case(
        "Put the block that is left of the bowl on the plate.",
        P(sel("block", relations=[("left_of", "bowl")]), "plate", "on"),
    ),
    case("Pick up the mug and set it down to the left of the bowl.", P("cup", "bowl", "left_of")),
    case(
        "Put the banana in the bowl on the right side of the table.", P("banana", sel("bowl", words=("right",)), "in")
    ),
    case(
        "Move the doll on the left into the rightmost basket.",
        P(sel("doll", words=("left",)), sel("basket", words=("right",)), "in"),
    ),
    case("Put the knife in front of the plate, please.", P("knife", "plate", "in_front_of")),
]

OCCLUSION = [
    case(
        "The doll is under the box; fetch it.",
        H("doll"),
    ),
    case(
        "There's a bunny hidden under the container. Get it out and put it in the basket.",
        P("bunny", "basket", "in"),
    ),
    case(
        "I hid the elephant under the box. Retrieve it.",
        H("elephant"),
    ),
    case(
        "The block is covered by the container - pick it up and put it on the plate.",
        P("block", "plate", "on"),
    ),
    case(
        "Pick up the block hidden under the container.",
        H("block"),
    ),
    case(
        "The mouse might be under the box. Find it and put it on the plate.",
        P("mouse", "plate", "on"),
    ),
]

STACKING = [
    case("Stack the bowls.", S(sel("bowl", quantity="all"))),
    case("Pile the cups on top of each other.", S(sel("cup", quantity="all"))),
    case("Stack the blocks into a tower.", S(sel("block", quantity="all"))),
    case(
        "Put the cups on top of each other.",
        S(sel("cup", quantity="all")),
    ),
    case(
        "Make a tower out of the blocks.",
        S(sel("block", quantity="all")),
    ),
    case(
        "Stack the red block on the blue block.",
        P(sel("block", colours={"red"}), sel("block", colours={"blue"}), "on"),
    ),
    case("Nest the cups inside one another.", S(sel("cup", quantity="all"))),
    case("Stack two of the bowls.", S(sel("bowl", quantity=2))),
    case("Could you stack all the containers together?", S(sel(kinds_ge=CONTAINERS, quantity="all"))),
]

RESTORE = [
    case("Put everything back where it was after I shuffle.", R),
    case(
        "Once I've moved things around, return every object to its starting position.",
        R,
    ),
    case(
        "After I mess up the table, set everything back the way it was.",
        R,
    ),
    case("Remember this layout; later, put things back exactly as they are now.", R),
    case(
        "Undo whatever I change while you're not looking.",
        R,
    ),
    case("I'm going to rearrange the objects. Afterwards, restore the original arrangement.", R),
]

IMITATE = [
    case("Watch me, then do the same.", I),
    case(
        "I'll show you once; then you do it.",
        I,
    ),
    case("Do what I do.", I),
    case(
        "Observe my hands and repeat the same steps afterwards.",
        I,
    ),
    case(
        "Follow my example: watch what I move and then move things the same way.",
        I,
    ),
    case("Copy my moves once I'm done.", I),
]

CASES = (
    PICK_AND_PLACE + WORLD_KNOWLEDGE + ATTRIBUTES + SUPERLATIVES + EXCLUSION + ODD_ONE_OUT + QUANTITIES
    + CONDITIONS + ORDER + RELATIONS + SIDES + OCCLUSION + STACKING + RESTORE + IMITATE
)  # fmt: skip


def assert_parses_as(text: str, expected: dict) -> None:
    """``text`` parses into the goal ``expected`` describes (compared by meaning)."""
    try:
        goal = parse(text)
    except ReasonerError as exc:
        pytest.fail(f"{text!r}: {exc}")
    bad = check_step(goal, expected)
    assert not bad, f"{text!r} parsed as {goal!r}:\n  " + "\n  ".join(bad)


def assert_rejected_naming(text: str, part: str) -> None:
    """Parsing ``text`` fails with a ReasonerError that names ``part`` as what it did not understand."""
    with pytest.raises(ReasonerError) as info:
        parse(text)
    message = str(info.value)
    assert repr(text) in message
    named = message.split(f" in {text!r}")[0]  # "... did not understand '<part>'" before the instruction
    assert part in named.lower(), message


@pytest.mark.parametrize("text, expected", CASES)
def test_paraphrase(text, expected):
    assert_parses_as(text, expected)


# -- instructions the robot must refuse, naming what it did not understand ------------------------

REJECTED = [
    ("Sing a song.", "sing a song"),
    ("Wipe the table.", "wipe"),
    ("Grab the zorp and put it in the bowl.", "zorp"),
    ("Put the banana in the glorbix.", "glorbix"),
    ("Open the drawer.", "open the drawer"),
    ("Pour the water into the cup.", "pour"),
    ("Cut the banana in half.", "cut the banana"),
    ("Throw the ball into the basket.", "ball"),
    ("Pick up the spoon.", "spoon"),
    ("Fold the towel.", "fold the towel"),
    ("Pick up something you could write a letter with.", "write a letter"),
    ("Turn on the lights.", "turn on the lights"),
    ("Put the doll in the bowl. Then dance.", "dance"),
    ("Put the zebra on the plate.", "zebra"),
]


def reject(text: str, part: str, reason: str | None = None) -> Any:
    marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
    return pytest.param(text, part, id=text, marks=marks)


@pytest.mark.parametrize("text, part", [reject(*r) for r in REJECTED])
def test_rejected_with_the_part_not_understood(text, part):
    assert_rejected_naming(text, part)


def test_battery_size():
    assert len(CASES) >= 120 and len(REJECTED) >= 10
    probes = {c.values[0].strip().lower() for c in CASES}
    assert len(probes) == len(CASES)  # no duplicates


def test_no_case_repeats_a_probe_instruction():
    import pathlib

    import yaml

    root = pathlib.Path(__file__).resolve().parents[1]
    probes = {
        str(yaml.safe_load(p.read_text()).get("instruction", "")).strip().lower()
        for p in [*root.glob("tasks/*/*.yaml"), *root.glob("tests/heldout_tasks/*.yaml")]
    }
    ours = [c.values[0].strip().lower() for c in CASES] + [r[0].lower() for r in REJECTED]
    assert not probes & set(ours)

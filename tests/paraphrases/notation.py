"""The goal notation of the paraphrase batteries (``NOTATION.md``): its parser, the meaning-based
checker of a parsed goal (:mod:`services.orchestrator.reasoners.goal` types) against it, the loader
of the ``battery_N.yaml`` files, and the near-repeat helpers.

:func:`parse` turns a goal in the notation (``put(all toy except[doll], in, basket)``) into an
expectation: :class:`XSel` for a selector, ``X...`` classes for the steps (None for ``none``).
:func:`check` compares a goal with an expectation by meaning and returns what differs (empty: the
same goal). A selector is compared by its denotation, the set of kinds it can select: its kinds
(any when None), narrowed to the members of every one of its predicates and, when it has
alternatives (``any_of``), to the members of at least one of them; so ``knife|scissors``, ``sharp``
and a selector with the predicate ``sharp`` are the same. Exclusions, relations and keep-outs are
compared as sets (in any order); a conditional with the complementary test and swapped branches is
the same conditional; the two locators (``in[...]``, ``on[...]``) are the same relation.

A selector with no kind word (``except[red]``: "all the blocks except the red one") leaves the kinds
open: they are not compared.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import itertools
import re
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from rapidfuzz import fuzz, process
from rapidfuzz.distance import Levenshtein

from services.orchestrator.reasoners import goal as g
from services.orchestrator.reasoners.knowledge import load

HERE = Path(__file__).resolve().parent

# -- the vocabulary ---------------------------------------------------------------------------------

# notation name -> knowledge kind (OBJECTS.md: the box is the knowledge kind `container`)
KIND_NAMES = {"box": "container"}

# category and property words (OBJECTS.md) -> how knowledge.yaml says which kinds are one:
# ("predicate", p): the members of knowledge predicate p; ("category", c): the kinds listing c
CATEGORY_WORDS: dict[str, tuple[str, str]] = {
    "toy": ("predicate", "toy"),
    "soft": ("predicate", "soft_toy"),
    "animal": ("predicate", "animal"),
    "food": ("predicate", "edible"),
    "fruit": ("predicate", "fruit"),
    "vegetable": ("predicate", "vegetable"),
    "snack": ("predicate", "snack"),
    "ingredient": ("predicate", "cooking_ingredient"),
    "sticky": ("predicate", "adhesive"),
    "repair": ("predicate", "repair"),
    "wrap": ("predicate", "wrap"),
    "office": ("predicate", "office"),
    "craft": ("predicate", "craft"),
    "electronic": ("predicate", "electronic"),
    "sharp": ("predicate", "sharp"),
    "cutting": ("predicate", "cutting"),
    "dangerous": ("predicate", "hazard"),
    "toxic": ("predicate", "toxic"),
    "cleaning": ("predicate", "cleaning"),
    "drinkware": ("predicate", "drinkware"),
    "kitchenware": ("category", "kitchenware"),
    "dish": ("category", "dish"),
    "container": ("category", "container"),
    "storage": ("category", "storage"),
    "tool": ("category", "tool"),
}

COLOURS = frozenset({"red", "orange", "yellow", "green", "blue", "purple", "pink", "white", "grey", "black", "brown"})
SIZES = frozenset(m.value for m in g.Size)
SUPERLATIVES = {"smallest": "min", "largest": "max"}
SIDES = frozenset(m.value for m in g.Side)
PLACEMENTS = frozenset(m.value for m in g.Placement)
TESTS = frozenset(m.value for m in g.Test)
# selector words that take a reference in brackets -> relation
REF_RELATIONS = {
    "next_to": "next_to",
    "far_from": "far_from",
    "left_of": "left_of",
    "right_of": "right_of",
    "in_front_of": "in_front_of",
    "behind": "behind",
    "in": "located_in",
    "on": "located_on",
}
UNARY_RELATIONS = {"most_items", "fewest_items", "fits", "empty", "occupied"}
STEP_WORDS = ("put", "hold", "stack", "if", "seq", "restore", "imitate", "none")


@functools.cache
def all_kinds() -> frozenset[str]:
    return frozenset(load().kinds)


def kind_name(word: str) -> str | None:
    """The knowledge kind a notation kind name names, or None."""
    kind = KIND_NAMES.get(word, word)
    if kind == "container" and word != "box":
        return None  # `container` is the category; the kind is written `box`
    return kind if kind in all_kinds() else None


def notation_kind(kind: str) -> str:
    """The notation name of a knowledge kind (the inverse of :func:`kind_name`)."""
    return next((w for w, k in KIND_NAMES.items() if k == kind), kind)


@functools.cache
def category_kinds(word: str) -> frozenset[str] | None:
    """The kinds a category or property word of OBJECTS.md stands for, from knowledge.yaml."""
    how = CATEGORY_WORDS.get(word)
    if how is None:
        return None
    source, name = how
    k = load()
    return k.members(name) if source == "predicate" else frozenset(k.categories.get(name, ()))


def knowledge_predicates() -> frozenset[str]:
    return frozenset(p for kind in load().kinds.values() for p in kind.properties)


# -- the expectation --------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class XSel:
    """An expected selector."""

    kinds: frozenset[str] | None = None  # exactly these kinds (None: not compared)
    kinds_ge: frozenset[str] | None = None  # at least these kinds (`WORD+`)
    colours: frozenset[str] = frozenset()
    size: str | None = None
    superlative: str | None = None  # "min" | "max"
    quantity: frozenset[str | int] = frozenset({"one"})  # the acceptable quantities: "one", "all", n
    predicates: frozenset[str] = frozenset()  # knowledge predicates the selector must carry (`predicates[...]`)
    sides: frozenset[str] = frozenset()
    relations: tuple[tuple[str, XSel | None], ...] = ()  # (relation, reference; None: none or the moved object)
    exclude: tuple[XSel, ...] = ()
    odd: bool = False
    text: str = dataclasses.field(default="", compare=False)  # as written in the notation


@dataclasses.dataclass(frozen=True)
class XPut:
    obj: XSel
    relation: str
    dest: XSel
    keep_out: tuple[XSel, ...] = ()


@dataclasses.dataclass(frozen=True)
class XHold:
    obj: XSel


@dataclasses.dataclass(frozen=True)
class XStack:
    obj: XSel


@dataclasses.dataclass(frozen=True)
class XIf:
    test: str
    subject: XSel
    then: XStep | None
    otherwise: XStep | None = None


@dataclasses.dataclass(frozen=True)
class XSeq:
    steps: tuple[XStep | None, ...]


@dataclasses.dataclass(frozen=True)
class XRestore:
    pass


@dataclasses.dataclass(frozen=True)
class XImitate:
    pass


XStep = XPut | XHold | XStack | XIf | XSeq | XRestore | XImitate


# -- the parser -------------------------------------------------------------------------------------


class NotationError(ValueError):
    """A goal that is not in the notation: says where (line, column, token) and what was expected."""


_TOKEN = re.compile(r"\s*(?:(?P<word>[A-Za-z0-9_*]+(?:\|[A-Za-z0-9_*]+)*\+?)|(?P<punct>[()\[\],=])|(?P<bad>\S))")


@dataclasses.dataclass
class _Tok:
    text: str
    col: int  # 1-based


class _Parser:
    def __init__(self, text: str, line: int | None, where: str):
        self.text, self.line, self.where = text, line, where
        self.toks: list[_Tok] = []
        for m in _TOKEN.finditer(text):
            if m.group("bad"):
                self.toks.append(_Tok(m.group("bad"), m.start("bad") + 1))
                self.fail(self.toks[-1], "a character the notation does not use")
            kind = "word" if m.group("word") else "punct"
            self.toks.append(_Tok(m.group(kind), m.start(kind) + 1))
        self.i = 0

    # tokens
    def fail(self, tok: _Tok | None, msg: str) -> None:
        place = self.where + (f"line {self.line}, " if self.line is not None else "")
        if tok is None:
            raise NotationError(f"{place}at the end of {self.text!r}: {msg}")
        raise NotationError(f"{place}column {tok.col}, at {tok.text!r} in {self.text!r}: {msg}")

    def peek(self) -> _Tok | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def next(self, what: str) -> _Tok:
        tok = self.peek()
        if tok is None:
            self.fail(None, f"expected {what}")
        self.i += 1
        return tok

    def expect(self, punct: str) -> None:
        tok = self.next(f"{punct!r}")
        if tok.text != punct:
            self.i -= 1
            self.fail(tok, f"expected {punct!r}")

    def at(self, punct: str) -> bool:
        tok = self.peek()
        return tok is not None and tok.text == punct

    # steps
    def goal(self) -> XStep | None:
        step = self.step()
        if self.peek() is not None:
            self.fail(self.peek(), "expected the end of the goal")
        return step

    def step(self) -> XStep | None:
        tok = self.next("a step (" + ", ".join(STEP_WORDS) + ")")
        word = tok.text
        if word in ("restore", "imitate", "none"):
            if self.at("("):
                self.fail(self.peek(), f"`{word}` takes no arguments")
            return {"restore": XRestore(), "imitate": XImitate(), "none": None}[word]
        if word not in STEP_WORDS:
            self.fail(tok, "expected a step (" + ", ".join(STEP_WORDS) + ")")
        self.expect("(")
        if word == "put":
            obj = self.selector()
            self.expect(",")
            rel = self.next("a placement (" + ", ".join(sorted(PLACEMENTS)) + ")")
            if rel.text not in PLACEMENTS:
                self.fail(rel, "expected a placement (" + ", ".join(sorted(PLACEMENTS)) + ")")
            self.expect(",")
            dest = self.selector()
            keep_out: list[XSel] = []
            while self.at(","):
                self.i += 1
                key = self.next("keep_out=")
                if key.text != "keep_out":
                    self.fail(key, "expected keep_out= (put takes an object, a placement, a destination)")
                self.expect("=")
                keep_out.append(self.selector())
            self.expect(")")
            return XPut(obj, rel.text, dest, tuple(keep_out))
        if word in ("hold", "stack"):
            obj = self.selector()
            self.expect(")")
            return XHold(obj) if word == "hold" else XStack(obj)
        if word == "seq":
            steps = [self.step()]
            while self.at(","):
                self.i += 1
                steps.append(self.step())
            self.expect(")")
            if len(steps) < 2:
                self.fail(self.peek(), "seq needs at least two steps")
            return XSeq(tuple(steps))
        # if(COND, STEP[, STEP])
        test = self.next("a condition (" + ", ".join(sorted(TESTS)) + ")")
        if test.text not in TESTS:
            self.fail(test, "expected a condition (" + ", ".join(sorted(TESTS)) + ")")
        self.expect("(")
        subject = self.selector()
        self.expect(")")
        self.expect(",")
        then = self.step()
        otherwise = None
        if self.at(","):
            self.i += 1
            otherwise = self.step()
        self.expect(")")
        if then is None and otherwise is None:
            self.fail(self.peek(), "a condition needs a step in at least one branch")
        return XIf(test.text, subject, then, otherwise)

    # selectors
    def selectors(self) -> list[XSel]:
        self.expect("[")
        out = [self.selector()]
        while self.at(","):
            self.i += 1
            out.append(self.selector())
        self.expect("]")
        return out

    def selector(self) -> XSel:
        start = self.peek()
        kinds: frozenset[str] | None = None
        kinds_ge: frozenset[str] | None = None
        colours: set[str] = set()
        size = superlative = None
        quantity: frozenset[str | int] | None = None
        predicates: set[str] = set()
        sides: set[str] = set()
        relations: list[tuple[str, XSel | None]] = []
        exclude: list[XSel] = []
        odd = False
        n = 0
        while (tok := self.peek()) is not None and tok.text not in (",", ")", "]", "(", "[", "="):
            self.i += 1
            n += 1
            word = tok.text
            bracket = self.at("[")
            if word in REF_RELATIONS or word in ("except", "predicates") or (word == "matches_colour" and bracket):
                if not bracket:
                    self.fail(tok, f"`{word}` needs its reference in brackets: {word}[...]")
                if word == "predicates":
                    predicates |= self.predicate_names()
                    continue
                refs = self.selectors()
                if word == "except":
                    exclude.extend(refs)
                elif len(refs) != 1:
                    self.fail(tok, f"`{word}[...]` takes one selector")
                else:
                    relations.append((REF_RELATIONS.get(word, word), refs[0]))
                continue
            if bracket:
                self.fail(tok, "takes no brackets (only except, predicates, the relations and in/on do)")
            if word == "matches_colour" or word in UNARY_RELATIONS:
                relations.append((word, None))
                continue
            at_least = word.endswith("+")
            alts = word.rstrip("+").split("|")
            classes = {self.word_class(tok, a) for a in alts}
            if len(classes) > 1:
                self.fail(tok, "alternatives must all be kinds/categories, all colours or all quantities")
            cls = classes.pop()
            if at_least and cls != "kinds":
                self.fail(tok, "`+` (at least these kinds) follows a kind or category word only")
            if cls == "kinds":
                ks = frozenset().union(*(self.kinds_of(a) for a in alts))
                if at_least:
                    if kinds_ge is not None:
                        self.fail(tok, "a second `+` word")
                    kinds_ge = ks
                else:
                    kinds = ks if kinds is None else kinds & ks
                    if not kinds:
                        self.fail(tok, "no kind is all of these words")
            elif cls == "colour":
                colours |= set(alts)
            elif cls == "quantity":
                if quantity is not None:
                    self.fail(tok, "a second quantity")
                quantity = frozenset("one" if a == "one" else "all" if a == "all" else int(a) for a in alts)
            elif len(alts) > 1:
                self.fail(tok, f"`|` joins kinds, categories, colours or quantities, not {cls} words")
            elif cls == "size":
                if size is not None:
                    self.fail(tok, "a second size")
                size = word
            elif cls == "superlative":
                if superlative is not None:
                    self.fail(tok, "a second superlative")
                superlative = SUPERLATIVES[word]
            elif cls == "side":
                sides.add(word)
            elif cls == "odd":
                odd = True
        if n == 0:
            self.fail(start, "expected a selector (kind, category, `*`, colour, ...)")
        end = self.toks[self.i - 1]
        text = self.text[start.col - 1 : end.col - 1 + len(end.text)]
        return XSel(
            kinds=kinds,
            kinds_ge=kinds_ge,
            colours=frozenset(colours),
            size=size,
            superlative=superlative,
            quantity=quantity or frozenset({"one"}),
            predicates=frozenset(predicates),
            sides=frozenset(sides),
            relations=tuple(relations),
            exclude=tuple(exclude),
            odd=odd,
            text=text,
        )

    def predicate_names(self) -> set[str]:
        self.expect("[")
        known = knowledge_predicates()
        names: set[str] = set()
        while True:
            tok = self.next("a knowledge predicate")
            if tok.text not in known:
                self.fail(tok, "not a knowledge predicate (knowledge.yaml): " + ", ".join(sorted(known)))
            names.add(tok.text)
            if not self.at(","):
                break
            self.i += 1
        self.expect("]")
        return names

    def word_class(self, tok: _Tok, word: str) -> str:
        if word == "*" or kind_name(word) is not None or category_kinds(word) is not None:
            return "kinds"
        if word in COLOURS:
            return "colour"
        if word in ("all", "one") or (word.isdigit() and int(word) >= 1):
            return "quantity"
        if word in SIZES:
            return "size"
        if word in SUPERLATIVES:
            return "superlative"
        if word in SIDES:
            return "side"
        if word == "odd":
            return "odd"
        self.fail(tok, f"unknown word {word!r} (not a kind, category, colour, size, side or quantity of NOTATION.md)")
        raise AssertionError

    def kinds_of(self, word: str) -> frozenset[str]:
        if word == "*":
            return all_kinds()
        kind = kind_name(word)
        return frozenset({kind}) if kind is not None else category_kinds(word)


def parse(text: str, *, line: int | None = None, where: str = "") -> XStep | None:
    """The expectation a goal in the notation describes. Raises :class:`NotationError` (with the
    line, when given, the column and the token) for a goal that is not in the notation."""
    if not isinstance(text, str):
        raise NotationError(f"{where}line {line}: a goal is a string in the notation, not {text!r}")
    return _Parser(text, line, where + (": " if where else "")).goal()


# -- the checker ------------------------------------------------------------------------------------


def denotation(s: g.Selector) -> frozenset[str]:
    """The kinds a selector can select: its kinds (any, when None) that have all its predicates and,
    when it has alternatives, at least one of them."""
    k = load()
    kinds = frozenset(s.kinds) if s.kinds is not None else all_kinds()
    for p in s.predicates:
        kinds &= k.members(p)
    if s.any_of:
        kinds &= frozenset().union(*(k.members(p) for p in s.any_of))
    return kinds


def _quantity(q: Any) -> str | int | None:
    if isinstance(q, g.One):
        return "one"
    if isinstance(q, g.All):
        return "all"
    if isinstance(q, g.Exactly):
        return q.n
    return None


def _locator(kind: Any) -> str:
    """A relation's name, the two locators as one (``located_on`` also says "from": in or on it)."""
    return "located" if kind in g.LOCATORS else str(kind)


def _value(x: Any) -> Any:
    return None if x is None else str(x)


def _as_sets(got: tuple, want: tuple, check_one, where: str, what: str) -> list[str]:
    """Each of ``got`` matches one of ``want`` (in some order)."""
    if len(got) != len(want):
        return [f"{where}: {len(got)} {what}, expected {len(want)}"]
    for perm in itertools.permutations(got):
        if not any(check_one(a, b, "") for a, b in zip(perm, want, strict=True)):
            return []
    # no order matches: report the closest (fewest differences)
    best = min(
        itertools.permutations(got),
        key=lambda perm: sum(len(check_one(a, b, "")) for a, b in zip(perm, want, strict=True)),
    )
    return [m for a, b in zip(best, want, strict=True) for m in check_one(a, b, f"{where}.{what}")]


def _describe(s: XSel) -> str:
    return s.text or repr(s)


def check_selector(s: Any, x: XSel, where: str, *, counted: bool = True) -> list[str]:
    """``counted``: the selector's quantity matters (the object of a step, a destination). It does not in an
    exclusion, a keep-out, a condition's subject or a relation's reference: grounding applies those to every
    object of the description whatever the quantity word ("except the toys", "if there is a knife")."""
    if not isinstance(s, g.Selector):
        return [f"{where}: expected a selector ({_describe(x)}), got {s!r}"]
    bad: list[str] = []
    den = denotation(s)
    if x.kinds is not None and den != x.kinds:
        bad.append(f"{where}: selects kinds {sorted(den)}, expected {sorted(x.kinds)}")
    if x.kinds_ge is not None and not den >= x.kinds_ge:
        bad.append(f"{where}: selects kinds {sorted(den)}, expected at least {sorted(x.kinds_ge)}")
    if not x.predicates <= set(s.predicates):
        bad.append(f"{where}: predicates {s.predicates}, expected {sorted(x.predicates)} among them")
    if set(s.colours) != x.colours:
        bad.append(f"{where}: colours {sorted(s.colours)}, expected {sorted(x.colours)}")
    if _value(s.size) != x.size:
        bad.append(f"{where}: size {_value(s.size)!r}, expected {x.size!r}")
    if _value(s.superlative) != x.superlative:
        bad.append(f"{where}: superlative {_value(s.superlative)!r}, expected {x.superlative!r}")
    if s.odd_one_out != x.odd:
        bad.append(f"{where}: odd_one_out {s.odd_one_out!r}, expected {x.odd!r}")
    q = _quantity(s.quantity)
    if counted and (q is None or q not in x.quantity):
        want = " or ".join(map(str, sorted(x.quantity, key=str)))
        bad.append(f"{where}: quantity {s.quantity!r}, expected {want}")
    if {_value(w) for w in s.sides} != x.sides:
        bad.append(f"{where}: sides {[_value(w) for w in s.sides]}, expected {sorted(x.sides)}")
    got_rel = sorted(_locator(r.kind) for r in s.relations)
    want_rel = sorted(_locator(k) for k, _ in x.relations)
    if got_rel != want_rel:
        bad.append(
            f"{where}: relations {[_value(r.kind) for r in s.relations]}, expected {[k for k, _ in x.relations]}"
        )
    else:
        bad += _as_sets(s.relations, x.relations, _check_relation, where, "relations")
    bad += _as_sets(s.exclude, x.exclude, _uncounted, where, "exclude")
    return bad


def _uncounted(s: Any, x: XSel, where: str) -> list[str]:
    return check_selector(s, x, where, counted=False)


def _check_relation(r: g.Relation, want: tuple[str, XSel | None], where: str) -> list[str]:
    kind, ref = want
    if _locator(r.kind) != _locator(kind):
        return [f"{where}: relation {_value(r.kind)}, expected {kind}"]
    if ref is None:
        return [] if r.ref is None else [f"{where}: relation {kind} has a reference {r.ref.text!r}, expected none"]
    if r.ref is None:
        return [f"{where}: relation {kind} has no reference, expected {_describe(ref)}"]
    return check_selector(r.ref, ref, f"{where}.{kind}", counted=False)


def check(goal: Any, expected: XStep | str | None, where: str = "goal") -> list[str]:
    """What differs between a parsed goal (goal.py types) and the expectation (or a goal in the
    notation); empty when they mean the same."""
    if isinstance(expected, str):
        expected = parse(expected)
    if expected is None:
        return [] if goal is None else [f"{where}: expected nothing, got {goal!r}"]
    if isinstance(expected, XPut):
        if not isinstance(goal, g.Place):
            return [f"{where}: expected a placement, got {goal!r}"]
        bad = check_selector(goal.obj, expected.obj, f"{where}.obj")
        bad += check_selector(
            _own_colour(goal.dest, goal.obj), _own_colour_x(expected.dest, expected.obj), f"{where}.dest"
        )
        if _value(goal.relation) != expected.relation:
            bad.append(f"{where}: relation {_value(goal.relation)!r}, expected {expected.relation!r}")
        return bad + _as_sets(goal.keep_out, expected.keep_out, _uncounted, where, "keep_out")
    if isinstance(expected, (XHold, XStack)):
        want = g.Hold if isinstance(expected, XHold) else g.Stack
        if not isinstance(goal, want):
            return [f"{where}: expected {want.__name__}, got {goal!r}"]
        return check_selector(goal.obj, expected.obj, f"{where}.obj")
    if isinstance(expected, XSeq):
        joint = _joint_placement(expected)
        if joint is not None and isinstance(goal, g.Place):  # "put the X, the Y and the Z in the box"
            return check(goal, joint, where)
        if not isinstance(goal, g.InOrder):
            return [f"{where}: expected steps in order, got {goal!r}"]
        if len(goal.steps) != len(expected.steps):
            return [f"{where}: {len(goal.steps)} steps, expected {len(expected.steps)}: {goal!r}"]
        return [
            b
            for i, (s, w) in enumerate(zip(goal.steps, expected.steps, strict=True))
            for b in check(s, w, f"{where}[{i}]")
        ]
    if isinstance(expected, XIf):
        if not isinstance(goal, g.Conditional):
            return [f"{where}: expected a conditional, got {goal!r}"]
        test = _value(goal.condition.test)
        if test == expected.test:
            then, otherwise = expected.then, expected.otherwise
        elif test == g.Test(expected.test).negated.value:  # the same test, negated, with the branches swapped
            then, otherwise = expected.otherwise, expected.then
        else:
            return [f"{where}: condition {test!r}, expected {expected.test!r} (or its complement)"]
        bad = check_selector(goal.condition.subject, expected.subject, f"{where}.condition", counted=False)
        bad += check(goal.then, then, f"{where}.then")
        return bad + check(goal.otherwise, otherwise, f"{where}.otherwise")
    want = g.Restore if isinstance(expected, XRestore) else g.Imitate
    return [] if isinstance(goal, want) else [f"{where}: expected {want.__name__}, got {goal!r}"]


def _own_colour(dest: g.Selector, obj: g.Selector) -> g.Selector:
    """``dest`` with "the same colour as <the moved object>" said as the moved object's own colour: the same rule
    ("put the doll in the box that's the colour of the doll")."""
    bare = dataclasses.replace(obj, text="")
    relations = tuple(
        g.Relation(r.kind, None)
        if _value(r.kind) == "matches_colour" and r.ref is not None and dataclasses.replace(r.ref, text="") == bare
        else r
        for r in dest.relations
    )
    return dataclasses.replace(dest, relations=relations)


def _own_colour_x(dest: XSel, obj: XSel) -> XSel:
    """The expectation's side of :func:`_own_colour`: ``matches_colour[OBJ]`` with OBJ the moved object is
    ``matches_colour``."""
    relations = tuple((k, None) if k == "matches_colour" and ref == obj else (k, ref) for k, ref in dest.relations)
    return dataclasses.replace(dest, relations=relations)


def _joint_placement(seq: XSeq) -> XPut | None:
    """A sequence that puts different single plain kinds, one each, the same way onto the same destination ("put
    the mouse, the glue and the tape in the box") means what one placement of all of them means: the same end
    state, whatever the order (the notation has no other way to write a list of objects). None otherwise."""
    steps = seq.steps
    if len(steps) < 2 or not all(isinstance(s, XPut) and not s.keep_out for s in steps):
        return None
    first = steps[0]
    plain = XSel(kinds=None)
    kinds: set[str] = set()
    for s in steps:
        o = s.obj
        if s.relation != first.relation or s.dest != first.dest or o.kinds is None or len(o.kinds) != 1:
            return None
        if dataclasses.replace(o, kinds=None, text="") != plain or o.kinds & kinds:
            return None
        kinds |= o.kinds
    return XPut(XSel(kinds=frozenset(kinds), quantity=frozenset({"all"})), first.relation, first.dest)


# -- the battery files ------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Case:
    text: str
    goal: str  # in the notation (parsed by the test, so a bad one fails only its own case)
    bug: str | None
    line: int  # of the goal in the file


@dataclasses.dataclass(frozen=True)
class Refusal:
    text: str
    names: str
    bug: str | None
    line: int


@dataclasses.dataclass(frozen=True)
class Battery:
    path: Path
    name: str
    number: int
    written: str
    cases: tuple[Case, ...]
    refuse: tuple[Refusal, ...]
    at_least: dict[str, int]  # cases / refuse: the least it may have
    near_repeats_allowed: frozenset[str]  # texts known to be one word from an earlier instruction

    def texts(self) -> list[str]:
        return [c.text for c in self.cases] + [r.text for r in self.refuse]

    def expected(self, case: Case) -> XStep | None:
        return parse(case.goal, line=case.line, where=self.path.name)


# libyaml's parser where PyYAML has it (the same safe constructor and resolver as yaml.safe_load, ~10x faster)
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
TOP_KEYS = {"name", "written", "cases", "refuse", "first_run", "at_least", "near_repeats_allowed"}


def load_battery(path: Path) -> Battery:
    """A battery file, checked for its shape (the goals are parsed by :meth:`Battery.expected`)."""
    path = Path(path)
    loader = _YAML_LOADER(path.read_text())  # one parse for both the nodes (their lines) and the data
    try:
        root = loader.get_single_node()
        data = loader.construct_document(root) if root is not None else None
    finally:
        loader.dispose()

    def fail(node: Any, msg: str) -> None:
        raise NotationError(f"{path.name}: line {node.start_mark.line + 1}: {msg}")

    if not isinstance(root, yaml.MappingNode):
        raise NotationError(f"{path.name}: expected a mapping with {', '.join(sorted(TOP_KEYS))}")
    top = {k.value: v for k, v in root.value}
    for k, _ in root.value:
        if k.value not in TOP_KEYS:
            fail(k, f"unknown key {k.value!r}; known: {', '.join(sorted(TOP_KEYS))}")
    m = re.fullmatch(r"battery_(\d+)", str(data.get("name", "")))
    if not m or path.stem != data["name"]:
        fail(root, f"name must be the file's stem battery_N, not {data.get('name')!r}")

    def rows(key: str, fields: set[str], required: set[str]) -> list[tuple[dict, int]]:
        node = top.get(key)
        if node is None:
            return []
        if not isinstance(node, yaml.SequenceNode):
            fail(node, f"{key}: expected a list")
        out = []
        for item, value in zip(node.value, data[key], strict=True):
            if not isinstance(value, dict):
                fail(item, f"{key}: expected a mapping with {', '.join(sorted(required))}")
            if missing := required - set(value):
                fail(item, f"{key}: missing {', '.join(sorted(missing))}")
            if unknown := set(value) - fields:
                fail(item, f"{key}: unknown {', '.join(sorted(unknown))}; known: {', '.join(sorted(fields))}")
            for f in value:
                if value[f] is not None and not isinstance(value[f], str):
                    fail(item, f"{key}: {f} must be a string, not {value[f]!r}")
            lines = {k.value: v.start_mark.line + 1 for k, v in item.value}
            out.append((value, lines.get("goal", item.start_mark.line + 1)))  # where the goal is written
        return out

    cases = tuple(
        Case(v["text"], v["goal"], v.get("bug"), line)
        for v, line in rows("cases", {"text", "goal", "bug"}, {"text", "goal"})
    )
    refuse = tuple(
        Refusal(v["text"], v["names"], v.get("bug"), line)
        for v, line in rows("refuse", {"text", "names", "bug"}, {"text", "names"})
    )
    at_least = dict(data.get("at_least") or {})
    if set(at_least) - {"cases", "refuse"}:
        fail(top["at_least"], "at_least: cases and refuse only")
    return Battery(
        path=path,
        name=data["name"],
        number=int(m.group(1)),
        written=str(data.get("written", "")),
        cases=cases,
        refuse=refuse,
        at_least=at_least,
        near_repeats_allowed=frozenset(data.get("near_repeats_allowed") or ()),
    )


def batteries(folder: Path = HERE) -> list[Battery]:
    """Every ``battery_N.yaml`` in ``folder``, by number."""
    return sorted((load_battery(p) for p in folder.glob("battery_*.yaml")), key=lambda b: b.number)


# -- near repeats -----------------------------------------------------------------------------------
# A battery measures wordings the parser was not fixed on only if none of its instructions repeats,
# or nearly repeats, a probe, a held-out task or an instruction of an earlier battery. Near means,
# after normalising case and punctuation, at most one word changed, added or dropped, or 92 % of the
# characters alike; rapidfuzz finds the candidates of all pairs at once, so the check takes a fraction of a second.


def norm(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))


def words_apart(a: list[str], b: list[str]) -> int:
    """The word-level edit distance between two instructions."""
    row = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        prev, row[0] = row[0], i
        for j, y in enumerate(b, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (x != y))
    return row[-1]


def near(t: str, s: str) -> bool:
    """``t`` and ``s`` (normalised) differ by at most one word, or are 92 % alike by characters."""
    tw, sw = t.split(), s.split()
    # one word inserted, deleted or replaced changes the two word sets by at most two words
    if abs(len(tw) - len(sw)) <= 1 and len(set(tw) ^ set(sw)) <= 2 and words_apart(tw, sw) <= 1:
        return True
    if 2 * min(len(t), len(s)) < 0.92 * (len(t) + len(s)):
        return False  # the lengths alone bound the character ratio below 0.92 (difflib's real_quick_ratio)
    m = difflib.SequenceMatcher(None, t, s, autojunk=False)
    return m.real_quick_ratio() >= 0.92 and m.quick_ratio() >= 0.92 and m.ratio() >= 0.92


def near_repeats(texts: Iterable[str], seen: Iterable[str]) -> list[tuple[str, str]]:
    """The pairs (one of ``texts``, one of ``seen``), normalised, that are equal or near: the same pairs as
    ``near`` over every pair. Only the candidates either of its tests can accept reach ``near``, found for
    all pairs at once by rapidfuzz: its word test is a word edit distance of at most one (that bounds the
    other two conditions), so the candidates are the pairs one edit apart with each word as one letter; its
    character test needs difflib's ratio >= 0.92, and difflib's matching blocks are a common subsequence, so
    that ratio is at most rapidfuzz's ``fuzz.ratio`` (twice the longest common subsequence over the summed
    lengths), and the candidates are the pairs with ``fuzz.ratio`` >= 91 (a point below, for rounding)."""
    ts = [norm(t) for t in texts]
    earlier = sorted({norm(s) for s in seen if s})
    if not ts or not earlier:
        return []
    letter: dict[str, str] = {}  # each word as one letter (from U+0100, clear of ASCII)

    def spelt(text: str) -> str:
        return "".join(letter.setdefault(w, chr(0x100 + len(letter))) for w in text.split())

    by_word = process.cdist(
        [spelt(t) for t in ts], [spelt(s) for s in earlier], scorer=Levenshtein.distance, score_cutoff=1, workers=1
    )
    by_char = process.cdist(ts, earlier, scorer=fuzz.ratio, score_cutoff=91, workers=1)
    pairs = []
    for i, t in enumerate(ts):
        candidates = np.flatnonzero((by_word[i] <= 1) | (by_char[i] >= 91))
        pairs += [(t, earlier[j]) for j in candidates if near(t, earlier[j])]
    return pairs


@functools.cache
def task_instructions(root: Path = HERE.parents[1]) -> frozenset[str]:
    """The probes' instructions (``tasks/*/*.yaml``) and the held-out task files', read once per process."""
    files = [*root.glob("tasks/*/*.yaml"), *root.glob("tests/heldout_tasks/*.yaml")]
    return frozenset(str(yaml.load(p.read_text(), Loader=_YAML_LOADER).get("instruction", "")) for p in files)

"""The typed goal the offline reasoner's instruction reader produces and its planner carries out.

A goal is a tree of steps (:data:`Step`): :class:`Place`, :class:`Hold`, :class:`Stack`,
:class:`Conditional`, :class:`InOrder`, :class:`Restore`, :class:`Imitate`. Objects are named by
:class:`Selector` noun phrases that grounding resolves on detections (never on simulator state).

Every closed choice is an enum (:class:`Rel`, :class:`Placement`, :class:`Test`, :class:`Side`,
:class:`Size`, :class:`Extreme`) or a small type (:data:`Quantity`: :class:`One`, :class:`All`,
:class:`Exactly`). The enums are string-valued, so a goal serialises to plain JSON
(:func:`to_json`) and reads back with the same checks (:func:`from_json`), which also validate a
goal written by an optional language model (:mod:`.fallback`).

Units and frames: sides and relations are from the robot's point of view in its base frame
(+x away from the robot, +y to the robot's left); grounding measures them in metres.
"""

from __future__ import annotations

import dataclasses
import enum
from typing import Any

from ..errors import ReasonerError


class Rel(enum.StrEnum):
    """How a selector's object relates to a reference object (``Relation.ref``; None: the moved object)."""

    NEXT_TO = "next_to"
    FAR_FROM = "far_from"
    LEFT_OF = "left_of"
    RIGHT_OF = "right_of"
    IN_FRONT_OF = "in_front_of"
    BEHIND = "behind"
    MOST_ITEMS = "most_items"  # the receptacle holding the most things (no reference)
    FEWEST_ITEMS = "fewest_items"
    MATCHES_COLOUR = "matches_colour"  # the reference's colour (None: the moved object's)
    FITS = "fits"  # the moved object fits inside it (no reference)
    EMPTY = "empty"  # nothing in or on it (no reference)
    OCCUPIED = "occupied"
    LOCATED_IN = "located_in"  # where the object is when chosen: "the doll in the bowl"
    LOCATED_ON = "located_on"  # "everything on the plate", "the cup from the tray" (on or in)
    BETWEEN = "between"  # between two references: ``ref`` selects both ("between the plate and the ramekin")
    NOT_BETWEEN = "not_between"  # of several, the one not between them


# skills on an object that are no pick and place (Operate): articulated objects, switches, pushes
OPERATE_VERBS = ("open", "close", "turn on", "turn off", "switch on", "switch off", "push", "pull", "press")

# the relations that say where an object is now: they hold when it is chosen, not once it has moved
LOCATORS = frozenset({Rel.LOCATED_IN, Rel.LOCATED_ON})


class Placement(enum.StrEnum):
    """Where a placed object ends up relative to its destination."""

    IN = "in"
    ON = "on"
    BESIDE = "beside"  # on the table next to it, any side
    LEFT_OF = "left_of"
    RIGHT_OF = "right_of"
    IN_FRONT_OF = "in_front_of"
    BEHIND = "behind"


class Test(enum.StrEnum):
    """What a condition tests of its subject on the current scene."""

    EMPTY = "empty"
    OCCUPIED = "occupied"
    EXISTS = "exists"
    ABSENT = "absent"

    @property
    def negated(self) -> Test:
        return _NEGATION[self]


_NEGATION = {Test.EMPTY: Test.OCCUPIED, Test.OCCUPIED: Test.EMPTY, Test.EXISTS: Test.ABSENT, Test.ABSENT: Test.EXISTS}


class Side(enum.StrEnum):
    """A side word of a noun phrase ("the bowl on the left", "the rightmost cup")."""

    LEFT = "left"
    RIGHT = "right"
    FRONT = "front"
    BACK = "back"
    MIDDLE = "middle"


class Size(enum.StrEnum):
    SMALL = "small"
    MEDIUM = "medium"
    LARGE = "large"


class Extreme(enum.StrEnum):
    """A superlative by size: the smallest (MIN) or the largest (MAX)."""

    MIN = "min"
    MAX = "max"


@dataclasses.dataclass(frozen=True)
class One:
    """One object of the description (existential: any one will do)."""

    def __str__(self) -> str:
        return "one"


@dataclasses.dataclass(frozen=True)
class All:
    """Every object of the description (universal)."""

    def __str__(self) -> str:
        return "all"


@dataclasses.dataclass(frozen=True)
class Exactly:
    """Exactly ``n`` objects (n >= 1) end up at the destination."""

    n: int

    def __post_init__(self) -> None:
        if not isinstance(self.n, int) or isinstance(self.n, bool) or self.n < 1:
            raise ReasonerError(f"a count must be a whole number of at least 1, not {self.n!r}")

    def __str__(self) -> str:
        return str(self.n)


Quantity = One | All | Exactly
ONE = One()
ALL = All()


@dataclasses.dataclass(frozen=True)
class Relation:
    kind: Rel
    ref: Selector | None = None  # the reference object (None: the moved object, or no reference)

    def __post_init__(self) -> None:
        object.__setattr__(self, "kind", _enum(Rel, self.kind, "relation"))


@dataclasses.dataclass(frozen=True)
class Selector:
    """A noun phrase: the objects it may name, and how to choose among them.

    ``kinds`` None means any object. ``predicates`` are knowledge predicates all required;
    ``any_of`` are alternatives ("anything sharp or poisonous": sharp or toxic). ``colours`` are
    alternatives too. ``text`` is the phrase as said (for messages).
    """

    text: str
    kinds: frozenset[str] | None = None
    colours: frozenset[str] = frozenset()
    size: Size | None = None
    superlative: Extreme | None = None
    predicates: tuple[str, ...] = ()
    any_of: tuple[str, ...] = ()
    exclude: tuple[Selector, ...] = ()
    quantity: Quantity = ONE
    relations: tuple[Relation, ...] = ()
    odd_one_out: bool = False
    pronoun: bool = False  # "it": resolved by the planner to the clause's reference
    generic: bool = False  # "object", "item", "something": any graspable thing
    sides: tuple[Side, ...] = ()

    def __post_init__(self) -> None:
        if self.size is not None:
            object.__setattr__(self, "size", _enum(Size, self.size, "size"))
        if self.superlative is not None:
            object.__setattr__(self, "superlative", _enum(Extreme, self.superlative, "superlative"))
        object.__setattr__(self, "sides", tuple(_enum(Side, x, "side") for x in self.sides))
        if not isinstance(self.quantity, (One, All, Exactly)):
            raise ReasonerError(f"a quantity is One(), All() or Exactly(n), not {self.quantity!r}")

    @property
    def located(self) -> bool:
        """The phrase says where the object is now ("the doll in the bowl")."""
        return any(r.kind in LOCATORS for r in self.relations)

    @property
    def one(self) -> bool:
        return isinstance(self.quantity, One)

    @property
    def universal(self) -> bool:
        return isinstance(self.quantity, All)

    @property
    def count(self) -> int | None:
        return self.quantity.n if isinstance(self.quantity, Exactly) else None


@dataclasses.dataclass(frozen=True)
class Place:
    obj: Selector
    dest: Selector
    relation: Placement
    keep_out: tuple[Selector, ...] = ()  # "... but keep the sharp things out of it": cleared from the destination

    def __post_init__(self) -> None:
        object.__setattr__(self, "relation", _enum(Placement, self.relation, "placement"))

    @property
    def target(self) -> Selector:
        return self.dest


@dataclasses.dataclass(frozen=True)
class Hold:
    obj: Selector


@dataclasses.dataclass(frozen=True)
class Stack:
    obj: Selector


@dataclasses.dataclass(frozen=True)
class Condition:
    test: Test
    subject: Selector

    def __post_init__(self) -> None:
        object.__setattr__(self, "test", _enum(Test, self.test, "condition"))

    @property
    def kind(self) -> Test:
        return self.test

    def negated(self) -> Condition:
        return Condition(self.test.negated, self.subject)


@dataclasses.dataclass(frozen=True)
class Conditional:
    condition: Condition
    then: Step | None
    otherwise: Step | None


@dataclasses.dataclass(frozen=True)
class InOrder:
    """Steps done one after another, each once the one before it is seen to hold."""

    steps: tuple[Step, ...]


@dataclasses.dataclass(frozen=True)
class Operate:
    """A skill on an object that is no pick and place ("open the drawer", "turn on the stove"): handed whole to
    the VLA, ``text`` as the subgoal. Perception cannot confirm an articulated state, so it is done once tried."""

    verb: str  # "open", "close", "turn on", "turn off", ...
    obj: Selector  # the object operated (it must be seen)
    text: str  # the clause as said, the VLA's subgoal


@dataclasses.dataclass(frozen=True)
class Restore:
    """Put every object back where it was first seen (after a shuffle while the robot looked away)."""


@dataclasses.dataclass(frozen=True)
class Imitate:
    """Watch a demonstration, then replay its single-object moves in order."""


Step = Place | Hold | Stack | Operate | Conditional | InOrder | Restore | Imitate
Goal = Step


def in_order(*steps: Step) -> InOrder:
    """The steps in order, nested sequences flattened."""
    flat: list[Step] = []
    for step in steps:
        flat.extend(step.steps if isinstance(step, InOrder) else (step,))
    return InOrder(tuple(flat))


# -- JSON -------------------------------------------------------------------------------------------


def to_json(goal: Step | None) -> Any:
    """The goal as plain JSON values (the schema of :data:`JSON_SCHEMA`)."""
    if goal is None:
        return None
    if isinstance(goal, Place):
        out = {
            "step": "place",
            "obj": _sel_json(goal.obj),
            "relation": str(goal.relation),
            "dest": _sel_json(goal.dest),
        }
        if goal.keep_out:
            out["keep_out"] = [_sel_json(s) for s in goal.keep_out]
        return out
    if isinstance(goal, (Hold, Stack)):
        return {"step": "hold" if isinstance(goal, Hold) else "stack", "obj": _sel_json(goal.obj)}
    if isinstance(goal, Operate):
        return {"step": "operate", "verb": goal.verb, "obj": _sel_json(goal.obj), "text": goal.text}
    if isinstance(goal, Conditional):
        return {
            "step": "if",
            "test": str(goal.condition.test),
            "subject": _sel_json(goal.condition.subject),
            "then": to_json(goal.then),
            "otherwise": to_json(goal.otherwise),
        }
    if isinstance(goal, InOrder):
        return {"step": "in_order", "steps": [to_json(s) for s in goal.steps]}
    return {"step": "restore" if isinstance(goal, Restore) else "imitate"}


def _sel_json(s: Selector) -> dict[str, Any]:
    out: dict[str, Any] = {"text": s.text}
    if s.kinds is not None:
        out["kinds"] = sorted(s.kinds)
    for key, value in (
        ("colours", sorted(s.colours)),
        ("predicates", list(s.predicates)),
        ("any_of", list(s.any_of)),
        ("sides", [str(x) for x in s.sides]),
        ("exclude", [_sel_json(e) for e in s.exclude]),
        ("relations", [{"kind": str(r.kind), **({"ref": _sel_json(r.ref)} if r.ref else {})} for r in s.relations]),
    ):
        if value:
            out[key] = value
    if s.size:
        out["size"] = str(s.size)
    if s.superlative:
        out["superlative"] = str(s.superlative)
    if not s.one:
        out["quantity"] = "all" if s.universal else s.count
    if s.odd_one_out:
        out["odd_one_out"] = True
    if s.pronoun:
        out["pronoun"] = True  # "it": the planner resolves it to the clause's reference
    if s.generic or s.kinds is None:
        out["generic"] = s.generic
    return out


def from_json(data: Any, *, kinds: frozenset[str], predicates: frozenset[str]) -> Step:
    """A goal from JSON (as :func:`to_json` writes it, or a model answering :data:`JSON_SCHEMA`),
    checked: known step types, enum values, object kinds and knowledge predicates. Raises
    :class:`ReasonerError` saying what is wrong and what is allowed."""
    return _step(data, "goal", kinds, predicates)


def _enum(cls: type[enum.StrEnum], value: Any, where: str):
    try:
        return cls(value)
    except ValueError:
        known = ", ".join(m.value for m in cls)
        raise ReasonerError(f"{where}: {value!r} is not one of {known}") from None


def _mapping(data: Any, where: str) -> dict[str, Any]:
    if not isinstance(data, dict):
        raise ReasonerError(f"{where}: expected an object, got {type(data).__name__}")
    return data


def _step(data: Any, where: str, kinds, predicates) -> Step:
    d = _mapping(data, where)
    step = d.get("step")
    if step == "place":
        return Place(
            _sel(d.get("obj"), f"{where}.obj", kinds, predicates),
            _sel(d.get("dest"), f"{where}.dest", kinds, predicates),
            _enum(Placement, d.get("relation"), f"{where}.relation"),
            tuple(_sel(s, f"{where}.keep_out", kinds, predicates) for s in d.get("keep_out") or ()),
        )
    if step in ("hold", "stack"):
        obj = _sel(d.get("obj"), f"{where}.obj", kinds, predicates)
        return Hold(obj) if step == "hold" else Stack(obj)
    if step == "operate":
        verb, text = d.get("verb"), d.get("text")
        if verb not in OPERATE_VERBS or not isinstance(text, str) or not text.strip():
            raise ReasonerError(f"{where}: operate needs a verb ({', '.join(OPERATE_VERBS)}) and the clause as text")
        return Operate(verb, _sel(d.get("obj"), f"{where}.obj", kinds, predicates), text)
    if step == "if":
        cond = Condition(
            _enum(Test, d.get("test"), f"{where}.test"), _sel(d.get("subject"), f"{where}.subject", kinds, predicates)
        )
        then = None if d.get("then") is None else _step(d["then"], f"{where}.then", kinds, predicates)
        other = None if d.get("otherwise") is None else _step(d["otherwise"], f"{where}.otherwise", kinds, predicates)
        if then is None and other is None:
            raise ReasonerError(f"{where}: a condition needs a step for at least one of its branches")
        return Conditional(cond, then, other)
    if step == "in_order":
        steps = d.get("steps")
        if not isinstance(steps, list) or not steps:
            raise ReasonerError(f"{where}.steps: expected a non-empty list of steps")
        return InOrder(tuple(_step(s, f"{where}.steps[{i}]", kinds, predicates) for i, s in enumerate(steps)))
    if step == "restore":
        return Restore()
    if step == "imitate":
        return Imitate()
    raise ReasonerError(
        f"{where}.step: {step!r} is not one of place, hold, stack, operate, if, in_order, restore, imitate"
    )


def _sel(data: Any, where: str, kinds: frozenset[str], predicates: frozenset[str]) -> Selector:
    d = _mapping(data, where)
    names = d.get("kinds")
    if names is not None:
        unknown = sorted(set(names) - kinds)
        if unknown or not names:
            raise ReasonerError(f"{where}.kinds: unknown kinds {unknown or names}; known: {', '.join(sorted(kinds))}")
    for key in ("predicates", "any_of"):
        unknown = sorted(set(d.get(key) or ()) - predicates)
        if unknown:
            raise ReasonerError(f"{where}.{key}: unknown {unknown}; known: {', '.join(sorted(predicates))}")
    q = d.get("quantity", "one")
    quantity: Quantity = ONE if q == "one" else ALL if q == "all" else Exactly(q) if isinstance(q, int) else None
    if quantity is None:
        raise ReasonerError(f"{where}.quantity: {q!r} is not 'one', 'all' or a count")
    relations = []
    for i, r in enumerate(d.get("relations") or ()):
        r = _mapping(r, f"{where}.relations[{i}]")
        kind = _enum(Rel, r.get("kind"), f"{where}.relations[{i}].kind")
        ref = _sel(r["ref"], f"{where}.relations[{i}].ref", kinds, predicates) if r.get("ref") else None
        relations.append(Relation(kind, ref))
    return Selector(
        text=str(d.get("text") or ""),
        kinds=frozenset(names) if names is not None else None,
        colours=frozenset(d.get("colours") or ()),
        size=_enum(Size, d["size"], f"{where}.size") if d.get("size") else None,
        superlative=_enum(Extreme, d["superlative"], f"{where}.superlative") if d.get("superlative") else None,
        predicates=tuple(d.get("predicates") or ()),
        any_of=tuple(d.get("any_of") or ()),
        exclude=tuple(_sel(e, f"{where}.exclude", kinds, predicates) for e in d.get("exclude") or ()),
        quantity=quantity,
        relations=tuple(relations),
        odd_one_out=bool(d.get("odd_one_out")),
        pronoun=bool(d.get("pronoun")),
        generic=bool(d["generic"]) if "generic" in d else names is None and not d.get("pronoun"),
        sides=tuple(_enum(Side, x, f"{where}.sides") for x in d.get("sides") or ()),
    )


def _schema_selector(depth: int) -> dict[str, Any]:
    props: dict[str, Any] = {
        "text": {"type": "string", "description": "the noun phrase as said"},
        "kinds": {"type": "array", "items": {"type": "string"}, "description": "allowed object kinds; omit: any"},
        "colours": {"type": "array", "items": {"type": "string"}},
        "size": {"enum": [m.value for m in Size]},
        "superlative": {"enum": [m.value for m in Extreme]},
        "predicates": {"type": "array", "items": {"type": "string"}, "description": "knowledge predicates, all"},
        "any_of": {"type": "array", "items": {"type": "string"}, "description": "knowledge predicates, any"},
        "quantity": {"anyOf": [{"enum": ["one", "all"]}, {"type": "integer", "minimum": 1}]},
        "odd_one_out": {"type": "boolean"},
        "pronoun": {"type": "boolean", "description": "an unresolved 'it' (prefer naming the object)"},
        "sides": {"type": "array", "items": {"enum": [m.value for m in Side]}},
    }
    if depth > 0:
        inner = _schema_selector(depth - 1)
        props["exclude"] = {"type": "array", "items": inner}
        props["relations"] = {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {"kind": {"enum": [m.value for m in Rel]}, "ref": inner},
                "required": ["kind"],
            },
        }
    return {"type": "object", "properties": props, "required": ["text"]}


def _schema_step(depth: int) -> dict[str, Any]:
    sel = _schema_selector(1)
    leaf = [
        {
            "type": "object",
            "properties": {
                "step": {"const": "place"},
                "obj": sel,
                "relation": {"enum": [m.value for m in Placement]},
                "dest": sel,
                "keep_out": {"type": "array", "items": sel},
            },
            "required": ["step", "obj", "relation", "dest"],
        },
        {
            "type": "object",
            "properties": {"step": {"enum": ["hold", "stack"]}, "obj": sel},
            "required": ["step", "obj"],
        },
        {
            "type": "object",
            "properties": {
                "step": {"const": "operate"},
                "verb": {"enum": list(OPERATE_VERBS)},
                "obj": sel,
                "text": {"type": "string", "minLength": 1},
            },
            "required": ["step", "verb", "obj", "text"],
        },
        {"type": "object", "properties": {"step": {"enum": ["restore", "imitate"]}}, "required": ["step"]},
    ]
    if depth > 0:
        inner = {"anyOf": [*_schema_step(depth - 1)["anyOf"], {"type": "null"}]}
        leaf += [
            {
                "type": "object",
                "properties": {
                    "step": {"const": "if"},
                    "test": {"enum": [m.value for m in Test]},
                    "subject": sel,
                    "then": inner,
                    "otherwise": inner,
                },
                "required": ["step", "test", "subject"],
            },
            {
                "type": "object",
                "properties": {"step": {"const": "in_order"}, "steps": {"type": "array", "items": inner}},
                "required": ["step", "steps"],
            },
        ]
    return {"anyOf": leaf}


# The JSON schema of a goal (two levels of nesting: enough for "if ..., A then B; otherwise C").
JSON_SCHEMA: dict[str, Any] = _schema_step(2)

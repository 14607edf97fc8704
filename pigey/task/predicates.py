"""Success predicates over a pure world-state snapshot (no MuJoCo here).

The simulator fills :class:`WorldSnapshot` from MuJoCo; the evaluation harness records an
:class:`EpisodeRecord` (the initial state, snapshots in time order, perturbation events) and
evaluates a task file's ``success`` expression on it. Units: metres, radians, seconds, robot base
frame (x forward over the table, z up, the table top is the plane z = 0).

Expression language
-------------------
An expression is parsed once with :func:`parse` (errors: :class:`PredicateError` with the
position and what was expected) and evaluated with :meth:`Predicate.evaluate` on the *final*
snapshot, unless the operator says otherwise. Object references are scene ids (``[a-z0-9_]+``).

=====================================  =============================================================
``on(a, b)``                           a rests on b (geometry below); ``b`` may be ``table``
``in(a, c)``                           a is inside container c
``under(a, c)``                        a is covered by the upside-down ``container`` kind c
``grasped(a)``                         the gripper holds a (``snapshot.grasped == a``)
``near(a, b)``, ``near(a, b, 0.1)``    xy distance of the centres < tolerance (default
                                       :data:`NEAR_DEFAULT_M`); ``b`` may be a point ``[x, y]``
``pose_near(a, initial)``,             a's position is within tolerance (3-D distance, default
``pose_near(a, initial, 0.03)``        :data:`POSE_TOLERANCE_M`) of its position in ``record.initial``
``unmoved(*)``,                        every object (or the listed ones) is ``pose_near`` its initial
``unmoved(*, except=[a, b])``,         position, within ``tol`` (default :data:`UNMOVED_TOLERANCE_M`);
``unmoved(a, b, tol=0.05)``            objects no longer in the snapshot (removed) are skipped
``count(P) == 2``                      the number of object ids that make ``P`` true when put for
                                       ``*``; operators ``== != < <= > >=``; ``*`` ranges over the
                                       snapshot's object ids other than those named in ``P``
``and(p, ...)``, ``or(p, ...)``,       combinators (``and()``/``or()`` need at least one argument)
``not(p)``
``sequence(p1, p2, ...)``              ordered achievement: there are snapshot indices
                                       i1 < i2 < ... with p_k true at snapshot i_k
``initially(p)``                       p on ``record.initial`` (e.g. "if the cup is empty ...")
``ever(p)``, ``always(p)``             p at some / at every snapshot
``true``, ``false``                    constants
=====================================  =============================================================

Example: ``and(sequence(on(cup, plate), in(cup, basket)), in(cup, basket), unmoved(*, except=[cup]))``.

"At snapshot i": ``sequence``, ``ever`` and ``always`` look at snapshots ``0..i``, so nesting
them composes. An unknown id is an error at evaluation, listing the known ids
(:func:`check_ids` checks at load time); an id known from ``record.initial`` but absent from the
current snapshot (removed by a perturbation) makes its relations false. If ``record.snapshots``
is empty, the initial state is the only (and final) snapshot.

Geometry (thresholds are module constants, anchored on LIBERO's ``On``/``In``: "contact, a above
b, xy distance of centres < 0.03 m" and "contact and a inside b's volume"). An object's *centre
xy* is its ``position`` xy (the centre of its footprint); its *centre z* is the midpoint of its
``aabb``. ``on`` and ``in`` are false while a is grasped: they mean "rests on/in".

- ``on(a, b)``: (a and b in contact, or a's ``aabb_min`` z within :data:`ON_GAP_M` of b's
  ``aabb_max`` z) and a's centre xy inside b's xy aabb shrunk by :data:`ON_XY_SHRINK_M` on every
  side -- or, when b's footprint is smaller than a's, within :data:`ON_XY_FALLBACK_M` (LIBERO) of
  b's centre xy -- and a's centre z above b's top minus :data:`ON_BELOW_TOP_M`. ``on(a, table)``:
  a touches the table or its ``aabb_min`` z is within :data:`ON_GAP_M` of z = 0, and a is not
  ``in`` any container (an object on a cup's floor is not on the table).
- ``in(a, c)``: c is a container (``container`` flag) that is not a cover, a's centre xy inside
  c's xy aabb shrunk by the wall thickness :data:`IN_WALL_M`, a's ``aabb_min`` z at least c's
  ``aabb_min`` z minus :data:`IN_FLOOR_SLACK_M`, and a's centre z at most c's ``aabb_max`` z plus
  :data:`IN_TOP_SLACK_M`, and a's xy aabb area smaller than c's (so a basket around a cup is not
  "in" the cup). Containment is transitive in effect (a doll in a cup in a basket is in both);
  contact is not required (a grasped object is excluded instead).
- The ``container`` kind (:data:`COVER_KINDS`) is an upside-down open box: nothing can be put *in*
  it, so ``in(a, container)`` is always false even though an object it covers lies inside its
  aabb. ``under(a, c)``: c is a cover, a's centre xy inside c's aabb shrunk by :data:`IN_WALL_M`,
  a's ``aabb_max`` z <= c's ``aabb_max`` z and a's ``aabb_min`` z >= c's ``aabb_min`` z minus
  :data:`IN_FLOOR_SLACK_M` (lifting the cover makes it false). The cover itself can be ``in`` a
  basket like any object.
- Sides, from the robot's point of view in its base frame (x forward, +y to the robot's left):
  ``left_of(a, b)``, ``right_of(a, b)``, ``in_front_of(a, b)`` (nearer the robot: smaller x) and
  ``behind(a, b)``. a is not grasped, a's centre xy lies beyond b's xy aabb along the side's axis
  (so a beside b, not on it), and no farther across that axis than along it from b's centre (a
  45-degree half-cone). Combine with ``near(a, b, tol)`` for "right next to".
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import operator
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np

# --- thresholds (metres) -------------------------------------------------------------------------

ON_GAP_M = 0.01  # |a's bottom - b's top| that counts as resting without a reported contact
ON_XY_SHRINK_M = 0.005  # b's xy aabb is shrunk by this on every side for a's centre
ON_XY_FALLBACK_M = 0.03  # LIBERO: xy distance of centres when b is smaller than a
ON_BELOW_TOP_M = 0.01  # a's centre z may be this far below b's top
IN_WALL_M = 0.005  # container wall thickness (objects.WALL)
IN_FLOOR_SLACK_M = 0.005  # a's bottom may be this far below the container's bottom
IN_TOP_SLACK_M = 0.02  # a's centre z may be this far above the container's rim
POSE_TOLERANCE_M = 0.03  # pose_near default: 3-D distance from the initial position
UNMOVED_TOLERANCE_M = 0.03  # unmoved default: "non-target objects are not displaced"
NEAR_DEFAULT_M = 0.10  # near default: xy distance of centres

TABLE_ID = "table"  # the table as a contact id and as the second argument of on()
GRIPPER_ID = "gripper"  # the gripper as a contact id
COVER_KINDS = frozenset({"container"})  # upside-down containers: things go under them, not in

COMPARISONS: dict[str, Callable[[int, int], bool]] = {
    "==": operator.eq,
    "!=": operator.ne,
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
}


class PredicateError(ValueError):
    """A predicate expression is malformed, or names an object the world does not have.

    Parse errors carry ``position`` (0-based character offset) and ``expected``.
    """

    def __init__(self, message: str, *, position: int | None = None, expected: str | None = None):
        super().__init__(message)
        self.position = position
        self.expected = expected


# --- world state ---------------------------------------------------------------------------------


def _vec3(value: Any, name: str) -> np.ndarray:
    arr = np.array(value, dtype=float).reshape(-1)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise PredicateError(f"{name} must be 3 finite numbers (metres), got {value!r}")
    arr.setflags(write=False)
    return arr


@dataclasses.dataclass(frozen=True, eq=False)
class BodySnapshot:
    """One object's state. ``position``: the object frame origin, i.e. the centre of its footprint
    at its base (metres, base frame); ``yaw``: radians about z; ``aabb_min``/``aabb_max``: the
    world-aligned bounding box (metres). Arrays are stored read-only, shape (3,)."""

    id: str
    kind: str
    position: np.ndarray
    yaw: float
    aabb_min: np.ndarray
    aabb_max: np.ndarray
    container: bool = False
    flat: bool = False

    def __post_init__(self) -> None:
        for name in ("position", "aabb_min", "aabb_max"):
            object.__setattr__(self, name, _vec3(getattr(self, name), f"body {self.id!r} {name}"))
        if np.any(self.aabb_min > self.aabb_max):
            raise PredicateError(f"body {self.id!r}: aabb_min {self.aabb_min} exceeds aabb_max {self.aabb_max}")
        object.__setattr__(self, "yaw", float(self.yaw))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BodySnapshot):
            return NotImplemented
        return (
            (self.id, self.kind, self.yaw, self.container, self.flat)
            == (other.id, other.kind, other.yaw, other.container, other.flat)
            and np.array_equal(self.position, other.position)
            and np.array_equal(self.aabb_min, other.aabb_min)
            and np.array_equal(self.aabb_max, other.aabb_max)
        )

    __hash__ = None  # type: ignore[assignment]

    @property
    def centre_z(self) -> float:
        """Midpoint of the aabb in z (metres)."""
        return float(self.aabb_min[2] + self.aabb_max[2]) / 2

    @property
    def footprint_area(self) -> float:
        """Area of the xy aabb (square metres)."""
        size = self.aabb_max[:2] - self.aabb_min[:2]
        return float(size[0] * size[1])


@dataclasses.dataclass(frozen=True)
class WorldSnapshot:
    """The world at ``time_s``: bodies by object id, touching pairs (``"table"`` and ``"gripper"``
    may appear as ids), and the id of the grasped object (or None). ``contacts`` accepts any
    iterable of pairs and is normalised to ``frozenset[frozenset[str]]``."""

    time_s: float
    bodies: Mapping[str, BodySnapshot]
    contacts: frozenset[frozenset[str]] = frozenset()
    grasped: str | None = None

    def __post_init__(self) -> None:
        for key, body in self.bodies.items():
            if key != body.id:
                raise PredicateError(f"bodies[{key!r}] holds body {body.id!r}; key each body by its own id")
        pairs = []
        for pair in self.contacts:
            p = frozenset(pair)
            if len(p) != 2:
                raise PredicateError(f"contact {sorted(p)!r} must name two different ids")
            pairs.append(p)
        object.__setattr__(self, "contacts", frozenset(pairs))
        object.__setattr__(self, "bodies", dict(self.bodies))

    def touching(self, a: str, b: str) -> bool:
        return frozenset((a, b)) in self.contacts


@dataclasses.dataclass(frozen=True)
class Event:
    """Something that happened during the episode (a perturbation firing, a grasp, ...)."""

    time_s: float
    kind: str
    objects: tuple[str, ...] = ()


@dataclasses.dataclass
class EpisodeRecord:
    """What the harness records: ``initial`` (after the scene settled), ``snapshots`` in time
    order (the last one is the final state), and ``events``."""

    initial: WorldSnapshot
    snapshots: list[WorldSnapshot] = dataclasses.field(default_factory=list)
    events: list[Event] = dataclasses.field(default_factory=list)

    @property
    def history(self) -> Sequence[WorldSnapshot]:
        """The snapshots, or ``[initial]`` when none were recorded."""
        return self.snapshots or [self.initial]


# --- geometry ------------------------------------------------------------------------------------


def _xy_inside(point: np.ndarray, body: BodySnapshot, shrink: float) -> bool:
    lo = body.aabb_min[:2] + shrink
    hi = body.aabb_max[:2] - shrink
    return bool(np.all(point[:2] >= lo) and np.all(point[:2] <= hi))


def is_on(state: WorldSnapshot, a: str, b: str) -> bool:
    """``on(a, b)`` on one snapshot (see the module docstring); false if either body is absent."""
    body = state.bodies.get(a)
    if body is None or state.grasped == a:
        return False
    if b == TABLE_ID:
        low = state.touching(a, TABLE_ID) or float(body.aabb_min[2]) <= ON_GAP_M
        return low and not any(is_in(state, a, c) for c in state.bodies if c != a)
    base = state.bodies.get(b)
    if base is None or a == b:
        return False
    resting = state.touching(a, b) or abs(float(body.aabb_min[2] - base.aabb_max[2])) <= ON_GAP_M
    xy = _xy_inside(body.position, base, ON_XY_SHRINK_M)
    if not xy and base.footprint_area < body.footprint_area:
        xy = float(np.hypot(*(body.position[:2] - base.position[:2]))) < ON_XY_FALLBACK_M
    above = body.centre_z >= float(base.aabb_max[2]) - ON_BELOW_TOP_M
    return resting and xy and above


def is_in(state: WorldSnapshot, a: str, c: str) -> bool:
    """``in(a, c)`` on one snapshot; always false for a cover (:data:`COVER_KINDS`)."""
    body, box = state.bodies.get(a), state.bodies.get(c)
    if body is None or box is None or a == c or state.grasped == a:
        return False
    if not box.container or box.kind in COVER_KINDS:
        return False
    return (
        _xy_inside(body.position, box, IN_WALL_M)
        and body.footprint_area < box.footprint_area
        and float(body.aabb_min[2]) >= float(box.aabb_min[2]) - IN_FLOOR_SLACK_M
        and body.centre_z <= float(box.aabb_max[2]) + IN_TOP_SLACK_M
    )


_SIDE_AXES = {"left_of": (1, 1.0), "right_of": (1, -1.0), "in_front_of": (0, -1.0), "behind": (0, 1.0)}


def _side(name: str) -> Callable[[WorldSnapshot, str, str], bool]:
    axis, sign = _SIDE_AXES[name]

    def holds(state: WorldSnapshot, a: str, b: str) -> bool:
        body, ref = state.bodies.get(a), state.bodies.get(b)
        if body is None or ref is None or a == b or state.grasped == a:
            return False
        offset = (body.position[:2] - ref.position[:2]) * sign
        along, across = float(offset[axis]), abs(float(offset[1 - axis]))
        half = float(ref.aabb_max[axis] - ref.aabb_min[axis]) / 2
        return along > half and across <= along

    holds.__doc__ = f"``{name}(a, b)`` on one snapshot (see the module docstring)."
    return holds


def is_under(state: WorldSnapshot, a: str, c: str) -> bool:
    """``under(a, c)``: a is covered by the cover c (an upside-down ``container``)."""
    body, cover = state.bodies.get(a), state.bodies.get(c)
    if body is None or cover is None or a == c or cover.kind not in COVER_KINDS:
        return False
    return (
        _xy_inside(body.position, cover, IN_WALL_M)
        and float(body.aabb_max[2]) <= float(cover.aabb_max[2])
        and float(body.aabb_min[2]) >= float(cover.aabb_min[2]) - IN_FLOOR_SLACK_M
    )


# --- AST -----------------------------------------------------------------------------------------

WILDCARD = "*"


@dataclasses.dataclass(frozen=True)
class Ref:
    """An object reference: a scene id, ``*`` (bound by ``count``/``unmoved``) or ``table``."""

    name: str

    def __str__(self) -> str:
        return self.name


@dataclasses.dataclass(frozen=True)
class _Ctx:
    record: EpisodeRecord
    index: int | None  # into record.history; None: record.initial
    binding: str | None = None

    @property
    def state(self) -> WorldSnapshot:
        return self.record.initial if self.index is None else self.record.history[self.index]

    def at(self, index: int | None) -> _Ctx:
        return dataclasses.replace(self, index=index)

    def resolve(self, ref: Ref, where: Predicate) -> str:
        name = self.binding if ref.name == WILDCARD else ref.name
        if name is None:
            raise PredicateError(f"{where}: '*' is only bound inside count(...) or unmoved(...)")
        if name == TABLE_ID:
            return name
        if name not in self.state.bodies and name not in self.record.initial.bodies:
            known = sorted(set(self.state.bodies) | set(self.record.initial.bodies))
            raise PredicateError(f"{where}: unknown object id {name!r}{_did_you_mean(name, known)}; known ids: {known}")
        return name


def _did_you_mean(word: str, choices: Iterable[str]) -> str:
    close = difflib.get_close_matches(word, list(choices), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


class Predicate:
    """A parsed expression. ``evaluate(record)`` answers on the final snapshot; ``holds`` answers
    at one snapshot. ``str(p)`` is the canonical expression text; ``ids()`` the ids it names."""

    def evaluate(self, record: EpisodeRecord) -> bool:
        """True if the expression holds on the final snapshot of ``record``."""
        return self.holds(record, len(record.history) - 1)

    def holds(self, record: EpisodeRecord, index: int | None) -> bool:
        """True if the expression holds at ``record.history[index]`` (None: ``record.initial``)."""
        return self._holds(_Ctx(record, index))

    def _holds(self, ctx: _Ctx) -> bool:  # pragma: no cover - abstract
        raise NotImplementedError

    def children(self) -> tuple[Predicate, ...]:
        return ()

    def refs(self) -> tuple[Ref, ...]:
        return ()

    def ids(self) -> frozenset[str]:
        """Object ids this expression names (not ``*``, not ``table``), children included."""
        own = {r.name for r in self.refs() if r.name not in (WILDCARD, TABLE_ID)}
        for child in self.children():
            own |= child.ids()
        return frozenset(own)


@dataclasses.dataclass(frozen=True)
class Const(Predicate):
    value: bool

    def _holds(self, ctx: _Ctx) -> bool:
        return self.value

    def __str__(self) -> str:
        return "true" if self.value else "false"


@dataclasses.dataclass(frozen=True)
class Relation(Predicate):
    """``on``/``in``/``under`` between two objects."""

    name: str
    a: Ref
    b: Ref

    def refs(self) -> tuple[Ref, ...]:
        return (self.a, self.b)

    def _holds(self, ctx: _Ctx) -> bool:
        a, b = ctx.resolve(self.a, self), ctx.resolve(self.b, self)
        return _RELATIONS[self.name](ctx.state, a, b)

    def __str__(self) -> str:
        return f"{self.name}({self.a}, {self.b})"


_RELATIONS: dict[str, Callable[[WorldSnapshot, str, str], bool]] = {
    "on": is_on,
    "in": is_in,
    "under": is_under,
    **{name: _side(name) for name in _SIDE_AXES},
}


@dataclasses.dataclass(frozen=True)
class Grasped(Predicate):
    a: Ref

    def refs(self) -> tuple[Ref, ...]:
        return (self.a,)

    def _holds(self, ctx: _Ctx) -> bool:
        return ctx.state.grasped == ctx.resolve(self.a, self)

    def __str__(self) -> str:
        return f"grasped({self.a})"


@dataclasses.dataclass(frozen=True)
class Near(Predicate):
    """xy distance between a's centre and b's centre (or the point ``b``) below ``tol`` metres."""

    a: Ref
    b: Ref | tuple[float, float]
    tol: float = NEAR_DEFAULT_M

    def refs(self) -> tuple[Ref, ...]:
        return (self.a, self.b) if isinstance(self.b, Ref) else (self.a,)

    def _holds(self, ctx: _Ctx) -> bool:
        body = ctx.state.bodies.get(ctx.resolve(self.a, self))
        if isinstance(self.b, Ref):
            other = ctx.state.bodies.get(ctx.resolve(self.b, self))
            target = None if other is None else other.position[:2]
        else:
            target = np.array(self.b)
        if body is None or target is None:
            return False
        return float(np.hypot(*(body.position[:2] - target))) < self.tol

    def __str__(self) -> str:
        b = self.b if isinstance(self.b, Ref) else f"[{_num(self.b[0])}, {_num(self.b[1])}]"
        return f"near({self.a}, {b}, {_num(self.tol)})"


def _pose_near_initial(ctx: _Ctx, name: str, tol: float) -> bool:
    now, then = ctx.state.bodies.get(name), ctx.record.initial.bodies.get(name)
    if now is None or then is None:
        return False
    return float(np.linalg.norm(now.position - then.position)) < tol


@dataclasses.dataclass(frozen=True)
class PoseNear(Predicate):
    """a's position is within ``tol`` metres (3-D) of its position in ``record.initial``."""

    a: Ref
    tol: float = POSE_TOLERANCE_M

    def refs(self) -> tuple[Ref, ...]:
        return (self.a,)

    def _holds(self, ctx: _Ctx) -> bool:
        return _pose_near_initial(ctx, ctx.resolve(self.a, self), self.tol)

    def __str__(self) -> str:
        return f"pose_near({self.a}, initial, {_num(self.tol)})"


@dataclasses.dataclass(frozen=True)
class Unmoved(Predicate):
    """Every listed object (``objects is None``: every object present both initially and now),
    except ``excluded``, is within ``tol`` metres of its initial position."""

    objects: tuple[Ref, ...] | None
    excluded: tuple[Ref, ...] = ()
    tol: float = UNMOVED_TOLERANCE_M

    def refs(self) -> tuple[Ref, ...]:
        return (*(self.objects or ()), *self.excluded)

    def _holds(self, ctx: _Ctx) -> bool:
        skip = {ctx.resolve(r, self) for r in self.excluded}
        if self.objects is None:
            names = [n for n in ctx.record.initial.bodies if n in ctx.state.bodies]
        else:
            names = [ctx.resolve(r, self) for r in self.objects]
        return all(_pose_near_initial(ctx, n, self.tol) for n in names if n not in skip)

    def __str__(self) -> str:
        args = [WILDCARD] if self.objects is None else [str(r) for r in self.objects]
        if self.excluded:
            args.append(f"except=[{', '.join(str(r) for r in self.excluded)}]")
        args.append(f"tol={_num(self.tol)}")
        return f"unmoved({', '.join(args)})"


@dataclasses.dataclass(frozen=True)
class And(Predicate):
    items: tuple[Predicate, ...]

    def children(self) -> tuple[Predicate, ...]:
        return self.items

    def _holds(self, ctx: _Ctx) -> bool:
        return all(p._holds(ctx) for p in self.items)

    def __str__(self) -> str:
        return f"and({', '.join(map(str, self.items))})"


@dataclasses.dataclass(frozen=True)
class Or(Predicate):
    items: tuple[Predicate, ...]

    def children(self) -> tuple[Predicate, ...]:
        return self.items

    def _holds(self, ctx: _Ctx) -> bool:
        return any(p._holds(ctx) for p in self.items)

    def __str__(self) -> str:
        return f"or({', '.join(map(str, self.items))})"


@dataclasses.dataclass(frozen=True)
class Not(Predicate):
    item: Predicate

    def children(self) -> tuple[Predicate, ...]:
        return (self.item,)

    def _holds(self, ctx: _Ctx) -> bool:
        return not self.item._holds(ctx)

    def __str__(self) -> str:
        return f"not({self.item})"


def _upto(ctx: _Ctx) -> range | tuple[None]:
    return (None,) if ctx.index is None else range(ctx.index + 1)


@dataclasses.dataclass(frozen=True)
class SequenceOf(Predicate):
    """Ordered achievement: indices i1 < i2 < ... <= now with item k true at i_k (greedy earliest
    match, which is exact because "true at i" for a nested sequence is monotone in i)."""

    items: tuple[Predicate, ...]

    def children(self) -> tuple[Predicate, ...]:
        return self.items

    def _holds(self, ctx: _Ctx) -> bool:
        indices = iter(_upto(ctx))
        return all(any(p._holds(ctx.at(i)) for i in indices) for p in self.items)

    def __str__(self) -> str:
        return f"sequence({', '.join(map(str, self.items))})"


@dataclasses.dataclass(frozen=True)
class Temporal(Predicate):
    """``initially``/``ever``/``always`` of one expression."""

    name: str
    item: Predicate

    def children(self) -> tuple[Predicate, ...]:
        return (self.item,)

    def _holds(self, ctx: _Ctx) -> bool:
        if self.name == "initially":
            return self.item._holds(ctx.at(None))
        test = any if self.name == "ever" else all
        return test(self.item._holds(ctx.at(i)) for i in _upto(ctx))

    def __str__(self) -> str:
        return f"{self.name}({self.item})"


@dataclasses.dataclass(frozen=True)
class Count(Predicate):
    """``count(item) <op> value``: how many object ids make ``item`` true when bound to ``*``."""

    item: Predicate
    op: str
    value: int

    def children(self) -> tuple[Predicate, ...]:
        return (self.item,)

    def number(self, ctx: _Ctx) -> int:
        named = self.item.ids()
        candidates = [n for n in ctx.state.bodies if n not in named]
        return sum(self.item._holds(dataclasses.replace(ctx, binding=n)) for n in candidates)

    def _holds(self, ctx: _Ctx) -> bool:
        return COMPARISONS[self.op](self.number(ctx), self.value)

    def __str__(self) -> str:
        return f"count({self.item}) {self.op} {self.value}"


def _num(x: float) -> str:
    return repr(float(x)).removesuffix(".0") if float(x).is_integer() else repr(float(x))


# --- parser --------------------------------------------------------------------------------------

_TOKEN = re.compile(
    r"\s*(?:(?P<number>-?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)(?![A-Za-z0-9_.])"
    r"|(?P<name>[A-Za-z0-9_]*[A-Za-z_][A-Za-z0-9_]*)|(?P<cmp>==|!=|<=|>=|<|>)|(?P<punct>[()\[\],=*]))"
)

_RELATION_NAMES = ("on", "in", "under", *_SIDE_AXES)
_VARIADIC = {"and": And, "or": Or, "sequence": SequenceOf}
_UNARY = ("not", "initially", "ever", "always")
PREDICATE_NAMES = (
    *_RELATION_NAMES,
    "grasped",
    "near",
    "pose_near",
    "unmoved",
    "count",
    *_VARIADIC,
    *_UNARY,
    "true",
    "false",
)


@dataclasses.dataclass(frozen=True)
class _Tok:
    kind: str  # number, name, cmp, punct, end
    text: str
    pos: int


def _tokenize(text: str) -> list[_Tok]:
    tokens: list[_Tok] = []
    pos = 0
    while True:
        while pos < len(text) and text[pos].isspace():
            pos += 1
        if pos >= len(text):
            tokens.append(_Tok("end", "", pos))
            return tokens
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            raise PredicateError(
                _caret(text, pos, f"unexpected character {text[pos]!r}"), position=pos, expected="a token"
            )
        kind = m.lastgroup or "punct"
        tokens.append(_Tok(kind, m.group(kind), m.start(kind)))
        pos = m.end()


def _caret(text: str, pos: int, message: str) -> str:
    return f"{message} at position {pos}:\n  {text}\n  {' ' * pos}^"


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.tokens = _tokenize(text)
        self.i = 0

    # token helpers
    def peek(self, ahead: int = 0) -> _Tok:
        return self.tokens[min(self.i + ahead, len(self.tokens) - 1)]

    def next(self) -> _Tok:
        tok = self.peek()
        self.i = min(self.i + 1, len(self.tokens) - 1)
        return tok

    def fail(self, expected: str, tok: _Tok | None = None, hint: str = "") -> PredicateError:
        tok = tok or self.peek()
        found = "the end of the expression" if tok.kind == "end" else repr(tok.text)
        message = _caret(self.text, tok.pos, f"expected {expected}, found {found}")
        return PredicateError(message + (f"\n{hint}" if hint else ""), position=tok.pos, expected=expected)

    def expect(self, text: str, expected: str | None = None) -> _Tok:
        if self.peek().text != text or self.peek().kind not in ("punct", "cmp"):
            raise self.fail(expected or repr(text))
        return self.next()

    # grammar
    def parse(self) -> Predicate:
        pred = self.predicate(wildcard=False)
        if self.peek().kind != "end":
            raise self.fail("the end of the expression (combine expressions with and(...)/or(...))")
        return pred

    def predicate(self, wildcard: bool, in_count: bool = False) -> Predicate:
        tok = self.peek()
        if tok.kind != "name":
            raise self.fail("a predicate such as on(a, b), in(a, b), count(...) == n, and(...)", tok)
        name = tok.text
        if name in ("true", "false"):
            self.next()
            return Const(name == "true")
        if name not in PREDICATE_NAMES:
            close = difflib.get_close_matches(name, PREDICATE_NAMES, n=1)
            hint = f"did you mean {close[0]!r}? " if close else ""
            raise self.fail("a predicate name", tok, f"{hint}known predicates: {', '.join(PREDICATE_NAMES)}") from None
        self.next()
        self.expect("(", f"'(' after {name}")
        if name in _RELATION_NAMES:
            a = self.ref(wildcard)
            self.expect(",", f"',' and a second object in {name}(a, b)")
            b = self.ref(wildcard, allow_table=name == "on")
            self.close(name)
            if a.name == b.name and a.name != WILDCARD:
                raise PredicateError(
                    _caret(
                        self.text, tok.pos, f"{name}({a}, {b}) relates an object to itself; name two different objects"
                    ),
                    position=tok.pos,
                    expected="two different objects",
                )
            return Relation(name, a, b)
        if name == "grasped":
            a = self.ref(wildcard)
            self.close(name)
            return Grasped(a)
        if name == "near":
            a = self.ref(wildcard)
            self.expect(",", "',' and an object or a point [x, y] in near(a, b)")
            b: Ref | tuple[float, float] = self.point() if self.peek().text == "[" else self.ref(wildcard)
            tol = self.optional_number(name, NEAR_DEFAULT_M)
            return Near(a, b, tol)
        if name == "pose_near":
            a = self.ref(wildcard)
            self.expect(",", "',' and the keyword initial in pose_near(a, initial)")
            if self.peek().text != "initial":
                raise self.fail("the keyword initial (pose_near compares with the initial state)")
            self.next()
            tol = self.optional_number(name, POSE_TOLERANCE_M)
            return PoseNear(a, tol)
        if name == "unmoved":
            return self.unmoved()
        if name == "count":
            if in_count:
                raise self.fail("a predicate (count(...) cannot be nested)", tok)
            item = self.predicate(wildcard=True, in_count=True)
            self.close(name)
            if WILDCARD not in _all_ref_names(item):
                raise PredicateError(
                    _caret(self.text, tok.pos, "count(...) needs a * wildcard, e.g. count(in(*, cup)) == 2"),
                    position=tok.pos,
                    expected="a * wildcard",
                )
            op = self.peek()
            if op.kind != "cmp":
                raise self.fail("a comparison (== != < <= > >=) after count(...), e.g. count(in(*, cup)) == 2")
            self.next()
            value = self.peek()
            if value.kind != "number" or not re.fullmatch(r"\d+", value.text):
                raise self.fail("a non-negative integer after the comparison")
            self.next()
            return Count(item, op.text, int(value.text))
        if name in _VARIADIC:
            items = [self.predicate(wildcard, in_count)]
            while self.peek().text == ",":
                self.next()
                items.append(self.predicate(wildcard, in_count))
            self.close(name, "',' and another predicate")
            return _VARIADIC[name](tuple(items))
        item = self.predicate(wildcard, in_count)  # unary
        self.close(name, f"')' ({name} takes one predicate)")
        return Not(item) if name == "not" else Temporal(name, item)

    def close(self, name: str, alternative: str | None = None) -> None:
        expected = f"')' closing {name}(...)" if alternative is None else f"{alternative} or ')' closing {name}(...)"
        self.expect(")", expected)

    def ref(self, wildcard: bool, allow_table: bool = False) -> Ref:
        tok = self.peek()
        if tok.text == WILDCARD and tok.kind == "punct":
            if not wildcard:
                raise self.fail("an object id ('*' is only allowed inside count(...) and as unmoved(*))", tok)
            self.next()
            return Ref(WILDCARD)
        if tok.kind == "name" and tok.text == TABLE_ID and not allow_table:
            raise self.fail("an object id ('table' is only allowed as the second argument of on)", tok)
        if tok.kind != "name" or not re.fullmatch(r"[a-z0-9_]+", tok.text):
            if tok.kind == "number" and re.fullmatch(r"\d+", tok.text):
                self.next()
                return Ref(tok.text)
            raise self.fail("an object id ([a-z0-9_]+)", tok)
        if self.peek(1).text == "(":
            raise self.fail("an object id, not a predicate call", tok)
        self.next()
        return Ref(tok.text)

    def number(self) -> float:
        tok = self.peek()
        if tok.kind != "number":
            raise self.fail("a number (metres)", tok)
        self.next()
        value = float(tok.text)
        if not math.isfinite(value):
            raise self.fail("a finite number", tok)
        return value

    def tolerance(self) -> float:
        tok = self.peek()
        value = self.number()
        if value <= 0:
            raise self.fail("a positive tolerance in metres", tok)
        return value

    def optional_number(self, name: str, default: float) -> float:
        if self.peek().text == ",":
            self.next()
            value = self.tolerance()
        else:
            value = default
        self.close(name, "',' and a tolerance in metres")
        return value

    def point(self) -> tuple[float, float]:
        self.expect("[")
        x = self.number()
        self.expect(",", "',' in the point [x, y]")
        y = self.number()
        self.expect("]", "']' closing the point [x, y]")
        return (x, y)

    def id_list(self) -> tuple[Ref, ...]:
        self.expect("[", "'[' starting a list of object ids, e.g. except=[cup, plate]")
        refs = [self.ref(False)]
        while self.peek().text == ",":
            self.next()
            refs.append(self.ref(False))
        self.expect("]", "',' and another id or ']' closing the list")
        return tuple(refs)

    def unmoved(self) -> Unmoved:
        objects: list[Ref] | None = []
        excluded: tuple[Ref, ...] = ()
        tol = UNMOVED_TOLERANCE_M
        seen: set[str] = set()
        first = True
        start = self.peek()
        if start.text == ")":
            raise self.fail("* or object ids, e.g. unmoved(*) or unmoved(*, except=[cup])")
        while True:
            tok = self.peek()
            if tok.kind == "name" and self.peek(1).text == "=" and self.peek(1).kind == "punct":
                key = tok.text
                if key not in ("except", "tol"):
                    raise self.fail("a keyword argument except=[...] or tol=<metres>", tok)
                if key in seen:
                    raise self.fail(f"{key}= only once", tok)
                seen.add(key)
                self.next()
                self.next()
                if key == "except":
                    excluded = self.id_list()
                else:
                    tol = self.tolerance()
            elif seen:
                raise self.fail("a keyword argument (positional objects come before except=/tol=)", tok)
            elif tok.text == WILDCARD and tok.kind == "punct":
                if not first:
                    raise self.fail("an object id ('*' must be the only object argument)", tok)
                self.next()
                objects = None
            elif objects is None:
                raise self.fail("except=[...] or tol=... after unmoved(*", tok)
            else:
                objects.append(self.ref(False))
            first = False
            if self.peek().text != ",":
                break
            self.next()
        self.close("unmoved", "',' and another argument")
        if objects == []:
            raise self.fail("* or object ids before except=/tol=, e.g. unmoved(*, except=[cup])", start)
        return Unmoved(None if objects is None else tuple(objects), excluded, tol)


def _all_ref_names(pred: Predicate) -> set[str]:
    names = {r.name for r in pred.refs()}
    for child in pred.children():
        names |= _all_ref_names(child)
    return names


def parse(expr: str) -> Predicate:
    """Parse a predicate expression (grammar in the module docstring).

    Raises :class:`PredicateError` with ``position`` and ``expected`` on a malformed expression.
    """
    if not isinstance(expr, str):
        raise PredicateError(f"a predicate expression must be a string, got {type(expr).__name__}")
    if not expr.strip():
        raise PredicateError("empty predicate expression; write e.g. on(doll, plate)", position=0, expected="predicate")
    return _Parser(expr).parse()


def check_ids(pred: Predicate, ids: Iterable[str]) -> None:
    """Raise :class:`PredicateError` if ``pred`` names an object id not in ``ids`` (load-time check)."""
    known = sorted(set(ids))
    unknown = sorted(pred.ids() - set(known))
    if unknown:
        hints = "".join(_did_you_mean(n, known) for n in unknown)
        raise PredicateError(f"{pred}: unknown object id(s) {unknown}{hints}; known ids: {known}")


def evaluate(expr: str | Predicate, record: EpisodeRecord) -> bool:
    """Convenience: parse ``expr`` if needed and evaluate it on the final snapshot of ``record``."""
    pred = parse(expr) if isinstance(expr, str) else expr
    return pred.evaluate(record)

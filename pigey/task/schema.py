"""The task-file schema: the specs a loaded file becomes, and the constants the format fixes.

Plain frozen dataclasses; :mod:`.loader` builds them from YAML and validates them, :mod:`.placement`
turns a :class:`SceneSpec` into :class:`Placement` s. The format itself is documented in
``docs/task_files.md``. Units: metres and degrees as in the file, except :class:`Placement`
(metres and radians); robot base frame (x forward over the table, y left, z up, table top z = 0).
"""

from __future__ import annotations

import dataclasses
import difflib
import re
from collections.abc import Sequence
from typing import Any, Literal

from .geometry import footprint_radius, height
from .objects import OBJECT_KINDS, ObjectKind
from .predicates import GRIPPER_ID, TABLE_ID, Predicate

TABLE_NEAR_EDGE_X_M = 0.05  # x of the table's near edge (the robot base is at x = 0)
OVERLAP_TOLERANCE_M = 0.005  # fixed poses: footprint circles may overlap by this much
UNDER_CLEARANCE_M = 0.002  # gap between a covered object and the cover's walls and roof
PLACEMENT_TRIES = 500  # samples per region object before a restart
PLACEMENT_RESTARTS = 20  # full resamples of all region objects before giving up
DEFAULT_REGION_YAW_DEG = (-180.0, 180.0)
ID_PATTERN = re.compile(r"[a-z0-9_]+")
RESERVED_IDS = frozenset({TABLE_ID, GRIPPER_ID})

TASK_KEYS = ("id", "category", "instruction", "scene", "success", "perturbations")
SCENE_KEYS = ("name", "table", "objects")
TABLE_KEYS = ("size_m", "height_m")
OBJECT_KEYS = ("id", "kind", "label", "colour", "size", "pose", "region")
POSE_KEYS = ("x", "y", "yaw_deg", "on", "under")
REGION_KEYS = ("x", "y", "yaw_deg")


class SceneError(ValueError):
    """A task or scene file is invalid, or its objects cannot be placed. The message names the
    file, the YAML path and what to change."""


def did_you_mean(word: str, choices: Sequence[str]) -> str:
    """``"; did you mean 'x'?"`` for the closest of ``choices``, or ``""``."""
    close = difflib.get_close_matches(word, list(choices), n=1)
    return f"; did you mean {close[0]!r}?" if close else ""


def describe(value: Any) -> str:
    """A value's type and (shortened) repr, for error messages."""
    text = repr(value)
    return f"{type(value).__name__} {text if len(text) <= 60 else text[:57] + '...'}"


@dataclasses.dataclass(frozen=True)
class TableSpec:
    """The table top (z = 0): ``size_m`` (x depth, y width) in metres, ``height_m`` above the floor."""

    size_m: tuple[float, float] = (0.9, 1.2)
    height_m: float = 0.75

    @property
    def x_range(self) -> tuple[float, float]:
        return (TABLE_NEAR_EDGE_X_M, TABLE_NEAR_EDGE_X_M + self.size_m[0])

    @property
    def y_range(self) -> tuple[float, float]:
        return (-self.size_m[1] / 2, self.size_m[1] / 2)

    def contains_circle(self, x: float, y: float, radius: float) -> bool:
        """True if the circle (centre x, y, metres) lies inside the table top."""
        (x0, x1), (y0, y1) = self.x_range, self.y_range
        return x0 <= x - radius and x + radius <= x1 and y0 <= y - radius and y + radius <= y1


DEFAULT_TABLE = TableSpec()


@dataclasses.dataclass(frozen=True)
class PoseSpec:
    """A fixed pose: metres and degrees as in the file (``on``/``under``: see docs/task_files.md)."""

    x: float | None = None
    y: float | None = None
    yaw_deg: float = 0.0
    on: str | None = None
    under: str | None = None


@dataclasses.dataclass(frozen=True)
class RegionSpec:
    """A sampling region: closed ranges in metres (x, y) and degrees (yaw)."""

    x: tuple[float, float]
    y: tuple[float, float]
    yaw_deg: tuple[float, float] = DEFAULT_REGION_YAW_DEG


@dataclasses.dataclass(frozen=True)
class ObjectSpec:
    """One object; ``colour`` and ``size`` are resolved (the kind's defaults when not given)."""

    id: str
    kind: str
    label: str
    colour: str
    size: str
    pose: PoseSpec | None = None
    region: RegionSpec | None = None

    @property
    def object_kind(self) -> ObjectKind:
        return OBJECT_KINDS[self.kind]

    @property
    def footprint_radius_m(self) -> float:
        return footprint_radius(self.kind, self.size)

    @property
    def height_m(self) -> float:
        return height(self.kind, self.size)

    @property
    def on(self) -> str | None:
        return self.pose.on if self.pose else None

    @property
    def under(self) -> str | None:
        return self.pose.under if self.pose else None


@dataclasses.dataclass(frozen=True)
class SceneSpec:
    name: str
    objects: tuple[ObjectSpec, ...]
    table: TableSpec = DEFAULT_TABLE

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(o.id for o in self.objects)

    def object(self, object_id: str) -> ObjectSpec:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise SceneError(f"scene {self.name!r} has no object {object_id!r}; ids: {list(self.ids)}")


@dataclasses.dataclass(frozen=True)
class Relocate:
    """Move ``object`` by ``distance_m`` on the table when the arm approaches it."""

    object: str
    when: Literal["approach"] = "approach"
    distance_m: float = 0.15
    kind: Literal["relocate"] = dataclasses.field(default="relocate", init=False)


ANY_OBJECT = "any"


@dataclasses.dataclass(frozen=True)
class RemoveOnContact:
    """Remove ``object`` from the scene when the gripper first touches it (``any``: whichever
    object the gripper touches first, e.g. "the container being grasped")."""

    object: str
    kind: Literal["remove_on_contact"] = dataclasses.field(default="remove_on_contact", init=False)


@dataclasses.dataclass(frozen=True)
class DropOnto:
    """Drop ``object`` onto ``target`` while the arm is placing."""

    object: str
    target: str
    kind: Literal["drop_onto"] = dataclasses.field(default="drop_onto", init=False)


@dataclasses.dataclass(frozen=True)
class DisplaceAfterRelease:
    """Push ``object`` by ``distance_m`` just after the gripper releases something."""

    object: str
    distance_m: float = 0.10
    kind: Literal["displace_after_release"] = dataclasses.field(default="displace_after_release", init=False)


@dataclasses.dataclass(frozen=True)
class ShuffleWhileBlind:
    """Shuffle ``objects`` (ids, or ``"all"``) while the cameras are blanked."""

    objects: tuple[str, ...] | Literal["all"] = "all"
    kind: Literal["shuffle_while_blind"] = dataclasses.field(default="shuffle_while_blind", init=False)


@dataclasses.dataclass(frozen=True)
class DemoMove:
    """One demonstrated move: ``object`` to another object's id or to a table point (x, y) metres."""

    object: str
    to: str | tuple[float, float]


@dataclasses.dataclass(frozen=True)
class Demonstrate:
    """A human demonstrates ``moves`` one at a time, then resets the scene."""

    moves: tuple[DemoMove, ...]
    kind: Literal["demonstrate"] = dataclasses.field(default="demonstrate", init=False)


Perturbation = Relocate | RemoveOnContact | DropOnto | DisplaceAfterRelease | ShuffleWhileBlind | Demonstrate
PERTURBATION_KINDS = (
    "relocate",
    "remove_on_contact",
    "drop_onto",
    "displace_after_release",
    "shuffle_while_blind",
    "demonstrate",
)


@dataclasses.dataclass(frozen=True)
class TaskSpec:
    """A loaded task file. ``predicate`` is ``success`` parsed (None when there is none)."""

    scene: SceneSpec
    id: str | None = None
    category: str | None = None
    instruction: str | None = None
    success: str | None = None
    predicate: Predicate | None = None
    perturbations: tuple[Perturbation, ...] = ()
    source: str | None = None


@dataclasses.dataclass(frozen=True)
class Placement:
    """Where one object starts: metres and radians (yaw in [-pi, pi]), base frame. ``z`` is the
    object's base: 0 on the table (and under a cover), the top of the support for ``on``."""

    id: str
    kind: str
    label: str
    colour: str
    size: str
    x: float
    y: float
    z: float
    yaw: float
    on: str | None = None
    under: str | None = None

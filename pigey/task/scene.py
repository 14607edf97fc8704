"""Task files and scenes: the YAML schema, loading, validation and seeded placement (no MuJoCo).

The evaluation harness and users share one format (DESIGN.md section 5). A *task file* is YAML::

    id: OB1                        # optional str
    category: obstacle             # optional str
    instruction: Pick up the doll and put it in the basket.   # optional str
    scene:                         # required: a mapping (below) or the name of a built-in scene
      name: hidden_doll_basket
      table: {size_m: [0.9, 1.2], height_m: 0.75}   # optional; DEFAULT_TABLE
      objects:
        - {id: cover, kind: container, pose: {x: 0.45, y: -0.15}}
        - {id: doll, kind: doll, colour: pink, pose: {under: cover, yaw_deg: 45}}
        - {id: basket, kind: basket, pose: {x: 0.5, y: 0.25, yaw_deg: 90}}
        - {id: block, kind: block, size: small, label: red cube, pose: {on: cover}}
        - id: bowl
          kind: bowl
          colour: green                      # label defaults to "green bowl"
          region: {x: [0.3, 0.4], y: [-0.45, -0.35], yaw_deg: [0, 360]}
    success: and(in(doll, basket), not(in(cover, basket)))   # optional, see predicates.py
    perturbations:                 # optional list; the simulator fires them
      - {kind: relocate, object: doll, when: approach, distance_m: 0.15}

A *bare scene file* is just the ``scene`` mapping. :func:`load_task` and :func:`load_scene` take
a path, YAML text, an already parsed mapping, or (``load_scene``, and ``scene:`` in a task file)
the name of a built-in scene (:data:`BUILTIN_SCENES`). A ``str`` is a built-in name if it is one,
a path if it ends in ``.yaml``/``.yml`` or names an existing file, and YAML text otherwise.

Frames and units: metres and degrees in the file, metres and radians in :class:`Placement`, robot
base frame (x forward over the table, y left, z up). The table top is the plane z = 0; the robot
base sits at the middle of the table's near edge: the table spans x in
[TABLE_NEAR_EDGE_X_M, TABLE_NEAR_EDGE_X_M + size_m[0]] and y in [-size_m[1]/2, size_m[1]/2]
(:data:`DEFAULT_TABLE`: x [0.05, 0.95], y [-0.6, 0.6]). ``height_m`` is the table top's height
above the floor (rendering only).

Objects (every key but ``id``, ``kind`` and one of ``pose``/``region`` is optional):

- ``id``: unique, ``[a-z0-9_]+``, not ``table``/``gripper``; predicates name objects by id.
- ``kind``: a key of ``objects.OBJECT_KINDS``; ``colour``: one of that kind's colours (default the
  kind's ``default_colour``); ``size``: a key of the kind's ``sizes`` (default ``default_size``).
- ``label``: the ground-truth human name (what perception should call it). Default: the size if
  it is not the kind's default, the colour if the file gives one, then the kind, e.g. ``large
  bowl``, ``small blue bowl``, ``doll``. Labels must be unique (case-insensitive): give two dolls
  distinct colours or explicit labels.
- ``pose``: ``{x, y, yaw_deg: 0}`` rests on the table. ``on: <id>`` stacks it on (or drops it
  into) another object: z is the top of that object (its rim for a container: the simulator lets
  it settle inside), x/y default to the support's centre and, if given, must lie within the
  support's footprint (omit them when the support has a ``region``). ``under: <id>`` hides it under
  a cover (the upside-down ``container`` kind): it takes the cover's x, y (give no x/y), z = 0,
  and its ``yaw_deg`` is *relative to the cover's yaw*; it must fit inside the cover's walls.
- ``region``: ``{x: [lo, hi], y: [lo, hi], yaw_deg: [lo, hi]}`` (yaw default [-180, 180]):
  :func:`place` samples the pose uniformly with ``numpy.random.default_rng(seed)``, rejecting
  poses off the table or overlapping another object's footprint circle.

Validation (:class:`SceneError`, with the file and the YAML path, e.g.
``scene.objects[2].kind``): unknown keys, kinds, colours and sizes (with the allowed values and a
did-you-mean), duplicate ids and labels, ``on``/``under`` naming unknown ids or forming a cycle,
objects off the table (the footprint circle, radius ``ObjectKind.footprint_radius_m``, must lie
inside the table), and overlaps: two table-resting objects whose footprint circles overlap by more
than :data:`OVERLAP_TOLERANCE_M` (an object and the cover over it excepted; a cover's circle is the
larger of its own and the covered object's).

Perturbations (parsed and validated here, fired by the simulator):

- ``relocate {object, when: approach, distance_m: 0.15}``: move the object ``distance_m`` on the
  table while the arm approaches it.
- ``remove_on_contact {object}``: remove the object when the gripper first touches it.
- ``drop_onto {object, target}``: drop ``object`` onto ``target`` while the arm is placing.
- ``displace_after_release {object, distance_m: 0.10}``: push the object away after a release.
- ``shuffle_while_blind {objects: all | [ids]}``: shuffle these while the cameras are blanked.
- ``demonstrate {moves: [{object, to: <id> | [x, y]}, ...]}``: a human demonstrates these moves.
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import functools
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml

from .objects import OBJECT_KINDS, WALL, ObjectKind, euler_to_matrix
from .predicates import COVER_KINDS, GRIPPER_ID, TABLE_ID, BodySnapshot, Predicate, PredicateError, WorldSnapshot
from .predicates import check_ids as _check_ids
from .predicates import parse as _parse_predicate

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


# --- specs ---------------------------------------------------------------------------------------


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
    """A fixed pose: metres and degrees as in the file (see the module docstring for on/under)."""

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
        return _footprint_radius(self.kind, self.size)

    @property
    def height_m(self) -> float:
        return _height(self.kind, self.size)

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


# --- built-in scenes -----------------------------------------------------------------------------

BUILTIN_SCENES: dict[str, dict[str, Any]] = {
    "tabletop": {
        "name": "tabletop",
        "objects": [
            {"id": "cup", "kind": "cup", "pose": {"x": 0.45, "y": 0.25}},
            {"id": "plate", "kind": "plate", "pose": {"x": 0.5, "y": 0.0}},
            {"id": "doll", "kind": "doll", "pose": {"x": 0.3, "y": -0.2, "yaw_deg": 30}},
            {"id": "bowl", "kind": "bowl", "colour": "blue", "pose": {"x": 0.6, "y": -0.3}},
        ],
    },
    "kitchen": {
        "name": "kitchen",
        "objects": [
            {"id": "basket", "kind": "basket", "pose": {"x": 0.55, "y": 0.33, "yaw_deg": 90}},
            {"id": "bowl", "kind": "bowl", "pose": {"x": 0.55, "y": -0.33}},
            {"id": "eggplant", "kind": "eggplant", "region": {"x": [0.3, 0.45], "y": [-0.12, 0.12]}},
            {"id": "banana", "kind": "banana", "region": {"x": [0.3, 0.7], "y": [-0.12, 0.12]}},
            {"id": "glue", "kind": "glue", "region": {"x": [0.3, 0.7], "y": [-0.12, 0.12]}},
        ],
    },
    "hidden_doll": {
        "name": "hidden_doll",
        "objects": [
            {"id": "container", "kind": "container", "pose": {"x": 0.5, "y": -0.15}},
            {"id": "doll", "kind": "doll", "pose": {"under": "container", "yaw_deg": 45}},
            {"id": "plate", "kind": "plate", "pose": {"x": 0.5, "y": 0.2}},
        ],
    },
}


def scene_names() -> tuple[str, ...]:
    """Names of the built-in scenes, sorted."""
    return tuple(sorted(BUILTIN_SCENES))


# --- geometry helpers (cached per kind and size) ---------------------------------------------------


@functools.cache
def _footprint_radius(kind: str, size: str) -> float:
    return OBJECT_KINDS[kind].footprint_radius_m(size)


@functools.cache
def _height(kind: str, size: str) -> float:
    return OBJECT_KINDS[kind].height_m(size)


@functools.cache
def _bounds(kind: str, size: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
    lo, hi = OBJECT_KINDS[kind].bounds(size)
    return tuple(float(v) for v in lo), tuple(float(v) for v in hi)


@functools.cache
def _xy_extent(kind: str, size: str, yaw: float) -> tuple[float, float]:
    """Max |x| and |y| of the object's parts (origin at 0, rotated by ``yaw``), metres. Spheres and
    capsules are exact; other primitives use the corners of their own box."""
    c, s = math.cos(yaw), math.sin(yaw)
    ex = ey = 0.0
    for part in OBJECT_KINDS[kind].parts(size):
        rot = euler_to_matrix(part.euler)
        pos = np.array(part.pos)
        if part.shape == "sphere":
            points, pad = [pos], part.size[0]
        elif part.shape == "capsule":
            axis = rot @ np.array([0.0, 0.0, part.size[1]])
            points, pad = [pos + axis, pos - axis], part.size[0]
        else:
            half = part.local_half_extents()
            signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
            points, pad = list((signs * half) @ rot.T + pos), 0.0
        for p in points:
            ex = max(ex, abs(c * p[0] - s * p[1]) + pad)
            ey = max(ey, abs(s * p[0] + c * p[1]) + pad)
    return ex, ey


@functools.cache
def _cover_inside(kind: str, size: str) -> tuple[float, float, float]:
    """Inner half-extents x, y and inner height (metres) of a cover: inside its walls, below the
    lowest part over its centre (the roof)."""
    lo, hi = _bounds(kind, size)
    roof = min(
        float(b_lo[2])
        for b_lo, b_hi in (p.bounds() for p in OBJECT_KINDS[kind].parts(size))
        if b_lo[0] <= 0 <= b_hi[0] and b_lo[1] <= 0 <= b_hi[1]
    )
    return (hi[0] - lo[0]) / 2 - WALL, (hi[1] - lo[1]) / 2 - WALL, roof


# --- loading -------------------------------------------------------------------------------------


def _did_you_mean(word: str, choices: Sequence[str]) -> str:
    close = difflib.get_close_matches(word, list(choices), n=1)
    return f"; did you mean {close[0]!r}?" if close else ""


class _Loader:
    def __init__(self, origin: str):
        self.origin = origin

    def err(self, path: str, message: str) -> SceneError:
        return SceneError(f"{self.origin}: {path}: {message}" if path else f"{self.origin}: {message}")

    # primitives
    def mapping(self, value: Any, path: str, allowed: Sequence[str], required: Sequence[str] = ()) -> dict[str, Any]:
        if not isinstance(value, Mapping):
            raise self.err(path, f"expected a mapping with keys {', '.join(allowed)}, got {_describe(value)}")
        if True in value and "on" in allowed and "on" not in value:  # YAML 1.1 parsers read `on:` as True
            value = {("on" if k is True else k): v for k, v in value.items()}
        for key in value:
            if key not in allowed:
                hint = _did_you_mean(str(key), allowed)
                raise self.err(path, f"unknown key {key!r}{hint}; allowed keys: {', '.join(allowed)}")
        for key in required:
            if key not in value:
                raise self.err(path, f"missing required key {key!r}; allowed keys: {', '.join(allowed)}")
        return dict(value)

    def string(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.err(path, f"expected a non-empty string, got {_describe(value)}")
        return value

    def number(self, value: Any, path: str, unit: str = "metres") -> float:
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.err(path, f"expected a number ({unit}), got {_describe(value)}")
        return float(value)

    def positive(self, value: Any, path: str) -> float:
        x = self.number(value, path)
        if x <= 0:
            raise self.err(path, f"expected a positive number of metres, got {x}")
        return x

    def pair(self, value: Any, path: str, unit: str = "metres", ordered: bool = True) -> tuple[float, float]:
        what = "[lo, hi]" if ordered else "[x, y]"
        if not isinstance(value, Sequence) or isinstance(value, str) or len(value) != 2:
            raise self.err(path, f"expected a list of two numbers {what} ({unit}), got {_describe(value)}")
        lo, hi = (self.number(v, f"{path}[{i}]", unit) for i, v in enumerate(value))
        if ordered and lo > hi:
            raise self.err(path, f"lo {lo} is greater than hi {hi}; write [lo, hi]")
        return lo, hi

    def object_id(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or not ID_PATTERN.fullmatch(value):
            raise self.err(path, f"an object id must match [a-z0-9_]+ (e.g. red_cup), got {_describe(value)}")
        if value in RESERVED_IDS:
            raise self.err(path, f"{value!r} is reserved (contacts use it); choose another id")
        return value

    def ref(self, value: Any, path: str, ids: Sequence[str]) -> str:
        if not isinstance(value, str) or value not in ids:
            hint = _did_you_mean(value, ids) if isinstance(value, str) else ""
            raise self.err(path, f"unknown object id {value!r}{hint}; ids in this scene: {', '.join(ids)}")
        return value

    # task
    def task(self, data: Any) -> TaskSpec:
        if isinstance(data, Mapping) and "scene" not in data and "objects" in data:
            return TaskSpec(scene=self.scene(data, ""), source=self.origin)  # a bare scene file
        d = self.mapping(data, "", TASK_KEYS, required=("scene",))
        task_id = None if d.get("id") is None else self.string(d["id"], "id")
        category = None if d.get("category") is None else self.string(d["category"], "category")
        instruction = None if d.get("instruction") is None else self.string(d["instruction"], "instruction")
        raw_scene = d["scene"]
        if isinstance(raw_scene, str):
            if raw_scene not in BUILTIN_SCENES:
                hint = _did_you_mean(raw_scene, scene_names())
                raise self.err("scene", f"unknown built-in scene {raw_scene!r}{hint}; built-in: {list(scene_names())}")
            raw_scene = copy.deepcopy(BUILTIN_SCENES[raw_scene])
        scene = self.scene(raw_scene, "scene", default_name=task_id)
        success = predicate = None
        if d.get("success") is not None:
            success = self.string(d["success"], "success")
            try:
                predicate = _parse_predicate(success)
                _check_ids(predicate, scene.ids)
            except PredicateError as e:
                raise self.err("success", str(e)) from None
        raw_perturbations = d.get("perturbations") or []
        if not isinstance(raw_perturbations, list):
            raise self.err("perturbations", f"expected a list of perturbations, got {_describe(raw_perturbations)}")
        perturbations = tuple(
            self.perturbation(p, f"perturbations[{i}]", scene) for i, p in enumerate(raw_perturbations)
        )
        return TaskSpec(scene, task_id, category, instruction, success, predicate, perturbations, self.origin)

    # scene
    def scene(self, data: Any, path: str, default_name: str | None = None) -> SceneSpec:
        p = f"{path}." if path else ""
        d = self.mapping(data, path, SCENE_KEYS, required=("objects",))
        if d.get("name") is None and default_name is None:
            raise self.err(path, "missing required key 'name' (the scene's name)")
        name = self.string(d["name"], f"{p}name") if d.get("name") is not None else str(default_name)
        table = DEFAULT_TABLE
        if d.get("table") is not None:
            t = self.mapping(d["table"], f"{p}table", TABLE_KEYS)
            size = self.pair(t.get("size_m", DEFAULT_TABLE.size_m), f"{p}table.size_m", ordered=False)
            if not all(0.2 <= v <= 3.0 for v in size):
                raise self.err(f"{p}table.size_m", f"table sides must be 0.2 to 3.0 m, got {list(size)}")
            height = self.positive(t.get("height_m", DEFAULT_TABLE.height_m), f"{p}table.height_m")
            table = TableSpec(size, height)
        raw = d["objects"]
        if not isinstance(raw, list) or not raw:
            raise self.err(f"{p}objects", f"expected a non-empty list of objects, got {_describe(raw)}")
        objects: list[ObjectSpec] = []
        seen: dict[str, int] = {}
        for i, item in enumerate(raw):
            obj = self.object(item, f"{p}objects[{i}]")
            if obj.id in seen:
                raise self.err(
                    f"{p}objects[{i}].id",
                    f"duplicate id {obj.id!r} (also objects[{seen[obj.id]}]); ids must be unique",
                )
            seen[obj.id] = i
            objects.append(obj)
        scene = SceneSpec(name, tuple(objects), table)
        self.check_labels(scene, raw, p)
        _SceneChecker(self, scene, p).run()
        return scene

    def object(self, data: Any, path: str) -> ObjectSpec:
        d = self.mapping(data, path, OBJECT_KEYS, required=("id", "kind"))
        object_id = self.object_id(d["id"], f"{path}.id")
        kind_name = d["kind"]
        if not isinstance(kind_name, str) or kind_name not in OBJECT_KINDS:
            hint = _did_you_mean(str(kind_name), sorted(OBJECT_KINDS))
            raise self.err(
                f"{path}.kind",
                f"unknown object kind {kind_name!r}{hint}; known kinds: {', '.join(sorted(OBJECT_KINDS))}",
            )
        kind = OBJECT_KINDS[kind_name]
        colour = kind.default_colour
        if d.get("colour") is not None:
            colour = d["colour"]
            if colour not in kind.colours:
                hint = _did_you_mean(str(colour), kind.colours)
                raise self.err(
                    f"{path}.colour",
                    f"{kind_name} does not come in {colour!r}{hint}; allowed colours: {', '.join(kind.colours)}",
                )
        size = kind.default_size
        if d.get("size") is not None:
            size = d["size"]
            if size not in kind.sizes:
                hint = _did_you_mean(str(size), list(kind.sizes))
                raise self.err(
                    f"{path}.size", f"{kind_name} has no size {size!r}{hint}; allowed sizes: {', '.join(kind.sizes)}"
                )
        if d.get("label") is not None:
            label = " ".join(self.string(d["label"], f"{path}.label").split())
        else:
            words = [size] if size != kind.default_size else []
            words += [colour] if d.get("colour") is not None else []
            label = " ".join([*words, kind_name.replace("_", " ")])
        has_pose, has_region = d.get("pose") is not None, d.get("region") is not None
        if has_pose == has_region:
            raise self.err(
                path,
                f"object {object_id!r} needs exactly one of 'pose' ({{x, y}} or {{on: id}} or {{under: id}}) "
                f"or 'region' ({{x: [lo, hi], y: [lo, hi]}})",
            )
        pose = self.pose(d["pose"], f"{path}.pose") if has_pose else None
        region = self.region(d["region"], f"{path}.region") if has_region else None
        return ObjectSpec(object_id, kind_name, label, colour, size, pose, region)

    def pose(self, data: Any, path: str) -> PoseSpec:
        d = self.mapping(data, path, POSE_KEYS)
        on = None if d.get("on") is None else self.object_id(d["on"], f"{path}.on")
        under = None if d.get("under") is None else self.object_id(d["under"], f"{path}.under")
        if on and under:
            raise self.err(path, "give either 'on' or 'under', not both")
        x = None if d.get("x") is None else self.number(d["x"], f"{path}.x")
        y = None if d.get("y") is None else self.number(d["y"], f"{path}.y")
        yaw = self.number(d.get("yaw_deg", 0.0), f"{path}.yaw_deg", "degrees")
        if under and (x is not None or y is not None):
            raise self.err(path, f"remove x and y: an object under {under!r} takes the cover's x, y")
        if (x is None) != (y is None):
            raise self.err(path, "give both x and y (metres), or neither when the object is 'on' another")
        if x is None and not on and not under:
            raise self.err(path, "missing x and y (metres, base frame); or use 'on'/'under', or a 'region'")
        return PoseSpec(x, y, yaw, on, under)

    def region(self, data: Any, path: str) -> RegionSpec:
        d = self.mapping(data, path, REGION_KEYS, required=("x", "y"))
        yaw = self.pair(d.get("yaw_deg", DEFAULT_REGION_YAW_DEG), f"{path}.yaw_deg", "degrees")
        return RegionSpec(self.pair(d["x"], f"{path}.x"), self.pair(d["y"], f"{path}.y"), yaw)

    def check_labels(self, scene: SceneSpec, raw: list[Any], p: str) -> None:
        seen: dict[str, ObjectSpec] = {}
        for i, obj in enumerate(scene.objects):
            key = obj.label.lower()
            if key in seen:
                other = seen[key]
                explicit = isinstance(raw[i], Mapping) and raw[i].get("label") is not None
                fix = (
                    "labels must be unique"
                    if explicit
                    else "give them distinct colours or sizes, or explicit 'label:' values"
                )
                raise self.err(
                    f"{p}objects[{i}].label",
                    f"objects {other.id!r} and {obj.id!r} would both be labelled {obj.label!r}; {fix}",
                )
            seen[key] = obj

    # perturbations
    def perturbation(self, data: Any, path: str, scene: SceneSpec) -> Perturbation:
        if not isinstance(data, Mapping) or "kind" not in data:
            raise self.err(path, f"expected a mapping with 'kind' (one of {', '.join(PERTURBATION_KINDS)})")
        kind = data["kind"]
        if kind not in PERTURBATION_KINDS:
            hint = _did_you_mean(str(kind), PERTURBATION_KINDS)
            raise self.err(
                f"{path}.kind", f"unknown perturbation {kind!r}{hint}; known: {', '.join(PERTURBATION_KINDS)}"
            )
        ids = scene.ids
        if kind == "relocate":
            d = self.mapping(data, path, ("kind", "object", "when", "distance_m"), required=("object",))
            when = d.get("when", "approach")
            if when != "approach":
                raise self.err(f"{path}.when", f"unknown moment {when!r}; supported: approach")
            return Relocate(
                self.ref(d["object"], f"{path}.object", ids),
                when,
                self.positive(d.get("distance_m", 0.15), f"{path}.distance_m"),
            )
        if kind == "remove_on_contact":
            d = self.mapping(data, path, ("kind", "object"), required=("object",))
            if d["object"] == ANY_OBJECT:
                return RemoveOnContact(ANY_OBJECT)
            return RemoveOnContact(self.ref(d["object"], f"{path}.object", ids))
        if kind == "drop_onto":
            d = self.mapping(data, path, ("kind", "object", "target"), required=("object", "target"))
            obj, target = self.ref(d["object"], f"{path}.object", ids), self.ref(d["target"], f"{path}.target", ids)
            if obj == target:
                raise self.err(path, f"object and target are both {obj!r}; name two different objects")
            return DropOnto(obj, target)
        if kind == "displace_after_release":
            d = self.mapping(data, path, ("kind", "object", "distance_m"), required=("object",))
            distance = self.positive(d.get("distance_m", 0.10), f"{path}.distance_m")
            return DisplaceAfterRelease(self.ref(d["object"], f"{path}.object", ids), distance)
        if kind == "shuffle_while_blind":
            d = self.mapping(data, path, ("kind", "objects"))
            objs = d.get("objects", "all")
            if objs == "all":
                return ShuffleWhileBlind("all")
            if not isinstance(objs, list) or not objs:
                raise self.err(f"{path}.objects", f"expected 'all' or a non-empty list of ids, got {_describe(objs)}")
            refs = tuple(self.ref(o, f"{path}.objects[{i}]", ids) for i, o in enumerate(objs))
            if len(set(refs)) != len(refs):
                raise self.err(f"{path}.objects", "an id is listed twice; list each object once")
            return ShuffleWhileBlind(refs)
        d = self.mapping(data, path, ("kind", "moves"), required=("moves",))
        moves = d["moves"]
        if not isinstance(moves, list) or not moves:
            raise self.err(f"{path}.moves", f"expected a non-empty list of {{object, to}}, got {_describe(moves)}")
        parsed = []
        for i, m in enumerate(moves):
            mp = f"{path}.moves[{i}]"
            md = self.mapping(m, mp, ("object", "to"), required=("object", "to"))
            obj = self.ref(md["object"], f"{mp}.object", ids)
            to = md["to"]
            if isinstance(to, str):
                to = self.ref(to, f"{mp}.to", ids)
                if to == obj:
                    raise self.err(f"{mp}.to", f"{obj!r} cannot be moved onto itself")
            else:
                to = self.pair(to, f"{mp}.to", ordered=False)
                if not scene.table.contains_circle(to[0], to[1], 0.0):
                    raise self.err(
                        f"{mp}.to",
                        f"point {list(to)} is off the table "
                        f"(x {list(scene.table.x_range)}, y {list(scene.table.y_range)})",
                    )
            parsed.append(DemoMove(obj, to))
        return Demonstrate(tuple(parsed))


class _SceneChecker:
    """Relational and geometric checks of a parsed scene."""

    def __init__(self, loader: _Loader, scene: SceneSpec, prefix: str):
        self.loader, self.scene, self.p = loader, scene, prefix
        self.index = {o.id: i for i, o in enumerate(scene.objects)}
        self.by_id = {o.id: o for o in scene.objects}

    def err(self, obj: ObjectSpec, sub: str, message: str) -> SceneError:
        return self.loader.err(f"{self.p}objects[{self.index[obj.id]}]{sub}", message)

    def run(self) -> None:
        ids = list(self.by_id)
        for obj in self.scene.objects:
            for key in ("on", "under"):
                target = getattr(obj, key)
                if target is not None and target not in self.by_id:
                    hint = _did_you_mean(target, ids)
                    raise self.err(obj, f".pose.{key}", f"unknown object id {target!r}{hint}; ids: {', '.join(ids)}")
        self.check_cycles()
        self.check_covers()
        self.check_stacks()
        self.check_table()
        self.check_overlaps()

    def parent(self, obj: ObjectSpec) -> str | None:
        return obj.on or obj.under

    def check_cycles(self) -> None:
        for obj in self.scene.objects:
            chain = [obj.id]
            cur = self.parent(obj)
            while cur is not None:
                if cur in chain:
                    loop = " -> ".join([*chain[chain.index(cur) :], cur])
                    raise self.err(
                        obj, ".pose", f"'on'/'under' form a cycle: {loop}; one of them must rest on the table"
                    )
                chain.append(cur)
                cur = self.parent(self.by_id[cur])

    def check_covers(self) -> None:
        covered: dict[str, str] = {}
        for obj in self.scene.objects:
            if obj.under is None:
                continue
            cover = self.by_id[obj.under]
            if cover.kind not in COVER_KINDS:
                raise self.err(
                    obj,
                    ".pose.under",
                    f"{cover.id!r} is a {cover.kind}; only the upside-down {', '.join(sorted(COVER_KINDS))} kind can "
                    f"cover an object (use 'on' to put it on or in {cover.id!r})",
                )
            if cover.on is not None:
                raise self.err(obj, ".pose.under", f"cover {cover.id!r} must rest on the table, not on {cover.on!r}")
            if cover.id in covered:
                raise self.err(
                    obj, ".pose.under", f"{cover.id!r} already covers {covered[cover.id]!r}; a cover hides one object"
                )
            covered[cover.id] = obj.id
            inner_x, inner_y, roof = _cover_inside(cover.kind, cover.size)
            ex, ey = _xy_extent(obj.kind, obj.size, math.radians(obj.pose.yaw_deg))
            fits_xy = ex <= inner_x - UNDER_CLEARANCE_M and ey <= inner_y - UNDER_CLEARANCE_M
            if not fits_xy or obj.height_m > roof - UNDER_CLEARANCE_M:
                raise self.err(
                    obj,
                    ".pose",
                    f"{obj.id!r} ({obj.size} {obj.kind}, half extents {ex:.3f} x {ey:.3f} m, "
                    f"height {obj.height_m:.3f} m "
                    f"at yaw {obj.pose.yaw_deg:g} deg relative to the cover) does not fit under {cover.id!r} "
                    f"(inside {inner_x:.3f} x {inner_y:.3f} m, {roof:.3f} m high, {UNDER_CLEARANCE_M} m clearance); "
                    "try yaw_deg: 45 or a smaller size",
                )
        for obj in self.scene.objects:
            if obj.on is not None and obj.on in covered.values():
                raise self.err(obj, ".pose.on", f"{obj.on!r} is under a cover; nothing can be stacked on it")

    def fixed_xy(self, obj: ObjectSpec) -> tuple[float, float] | None:
        """The object's x, y if known before sampling (None: it depends on a region)."""
        if obj.region is not None:
            return None
        if obj.under is not None:
            return self.fixed_xy(self.by_id[obj.under])
        if obj.pose.x is not None:
            return obj.pose.x, obj.pose.y
        return self.fixed_xy(self.by_id[obj.on])

    def check_stacks(self) -> None:
        for obj in self.scene.objects:
            if obj.on is None or obj.pose.x is None:
                continue
            support = self.by_id[obj.on]
            base = self.fixed_xy(support)
            if base is None:
                raise self.err(
                    obj,
                    ".pose",
                    f"remove x and y: {support.id!r} is placed by a region, so {obj.id!r} is centred on it",
                )
            yaw = math.radians(support.pose.yaw_deg)
            dx, dy = obj.pose.x - base[0], obj.pose.y - base[1]
            lx, ly = math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy
            lo, hi = _bounds(support.kind, support.size)
            if not (lo[0] <= lx <= hi[0] and lo[1] <= ly <= hi[1]):
                raise self.err(
                    obj,
                    ".pose",
                    f"({obj.pose.x}, {obj.pose.y}) is not over {support.id!r} at ({base[0]}, {base[1]}); "
                    f"omit x and y to centre it on {support.id!r}",
                )
        groups: dict[str, list[ObjectSpec]] = {}
        for obj in self.scene.objects:
            if obj.on is not None:
                groups.setdefault(obj.on, []).append(obj)
        for support, items in groups.items():
            positions = [(o, self.fixed_xy(o)) for o in items]
            self.pairwise_overlaps([(o, xy) for o, xy in positions if xy is not None], f"on {support!r}")
            if sum(1 for _, xy in positions if xy is None) > 1:
                o = [o for o, xy in positions if xy is None][1]
                raise self.err(
                    o,
                    ".pose",
                    f"several objects centred on {support!r} would overlap; "
                    "give the support a fixed pose and each object x, y",
                )

    def radius(self, obj: ObjectSpec) -> float:
        """Footprint radius; a cover's includes the object it hides."""
        return _effective_radius(self.scene, obj)

    def resting(self) -> list[ObjectSpec]:
        """Objects on the table that take floor space (covered objects are inside their cover)."""
        return [o for o in self.scene.objects if o.on is None and o.under is None]

    def check_table(self) -> None:
        table = self.scene.table
        (x0, x1), (y0, y1) = table.x_range, table.y_range
        for obj in self.resting():
            r = self.radius(obj)
            if obj.region is None:
                if not table.contains_circle(obj.pose.x, obj.pose.y, r):
                    raise self.err(
                        obj,
                        ".pose",
                        f"{obj.id!r} at ({obj.pose.x}, {obj.pose.y}) with footprint radius {r:.3f} m is off the table "
                        f"(x {x0:.2f}..{x1:.2f}, y {y0:.2f}..{y1:.2f}); keep x in [{x0 + r:.3f}, {x1 - r:.3f}] and "
                        f"y in [{y0 + r:.3f}, {y1 - r:.3f}]",
                    )
                continue
            rx, ry = obj.region.x, obj.region.y
            if max(rx[0], x0 + r) > min(rx[1], x1 - r) or max(ry[0], y0 + r) > min(ry[1], y1 - r):
                raise self.err(
                    obj,
                    ".region",
                    f"no point of region x {list(rx)}, y {list(ry)} keeps {obj.id!r} (footprint radius {r:.3f} m) on "
                    f"the table; the centre must stay in x [{x0 + r:.3f}, {x1 - r:.3f}], "
                    f"y [{y0 + r:.3f}, {y1 - r:.3f}]",
                )

    def check_overlaps(self) -> None:
        fixed = [(o, (o.pose.x, o.pose.y)) for o in self.resting() if o.region is None]
        self.pairwise_overlaps(fixed, "on the table")

    def pairwise_overlaps(self, items: list[tuple[ObjectSpec, tuple[float, float]]], where: str) -> None:
        for i, (a, pa) in enumerate(items):
            for b, pb in items[:i]:
                overlap = self.radius(a) + self.radius(b) - math.dist(pa, pb)
                if overlap > OVERLAP_TOLERANCE_M:
                    raise self.err(
                        a,
                        ".pose",
                        f"{a.id!r} overlaps {b.id!r} {where} by {overlap * 1000:.0f} mm (footprint circles "
                        f"{self.radius(a):.3f} m and {self.radius(b):.3f} m, centres {math.dist(pa, pb):.3f} m apart); "
                        f"move them at least {overlap - OVERLAP_TOLERANCE_M + 0.001:.3f} m further apart",
                    )


def _effective_radius(scene: SceneSpec, obj: ObjectSpec) -> float:
    r = obj.footprint_radius_m
    for other in scene.objects:
        if other.under == obj.id:
            r = max(r, other.footprint_radius_m)
    return r


def _describe(value: Any) -> str:
    text = repr(value)
    return f"{type(value).__name__} {text if len(text) <= 60 else text[:57] + '...'}"


class _YamlLoader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 booleans: only true/false, so ``on:``, ``yes``, ``no`` stay strings."""


_YamlLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)


def _read(source: str | Path | Mapping[str, Any], builtin: bool) -> tuple[Any, str]:
    if isinstance(source, Mapping):
        return source, "<dict>"
    if isinstance(source, str) and builtin and source in BUILTIN_SCENES:
        return copy.deepcopy(BUILTIN_SCENES[source]), f"<built-in scene {source}>"
    if isinstance(source, Path) or (
        isinstance(source, str)
        and "\n" not in source
        and (source.endswith((".yaml", ".yml")) or Path(source).is_file())
    ):
        path = Path(source)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as e:
            raise SceneError(f"{path}: cannot read the file: {e.strerror or e}") from None
        origin = str(path)
    elif isinstance(source, str):
        text, origin = source, "<string>"
    else:
        raise SceneError(f"expected a path, YAML text or a mapping, got {type(source).__name__}")
    try:
        return yaml.load(text, Loader=_YamlLoader), origin
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e)
        raise SceneError(f"{origin}: invalid YAML{where}: {problem}") from None


def load_task(source: str | Path | Mapping[str, Any]) -> TaskSpec:
    """Load and validate a task file (path, YAML text or parsed mapping); a bare scene file gives a
    task with only a scene. Raises :class:`SceneError`."""
    data, origin = _read(source, builtin=False)
    return _Loader(origin).task(data)


def load_scene(source: str | Path | Mapping[str, Any]) -> SceneSpec:
    """Load and validate a scene: a built-in name, a path, YAML text or a mapping, holding either a
    bare scene or a task file (its scene is returned). Raises :class:`SceneError`."""
    data, origin = _read(source, builtin=True)
    loader = _Loader(origin)
    if isinstance(data, Mapping) and "scene" in data and "objects" not in data:
        return loader.task(data).scene
    return loader.scene(data, "")


# --- placement -----------------------------------------------------------------------------------


def place(scene: SceneSpec, seed: int) -> list[Placement]:
    """Poses for every object, in scene order. Fixed poses are used as given; ``region`` objects are
    sampled with ``numpy.random.default_rng(seed)`` (uniform x, y, yaw), rejecting samples whose
    footprint circle leaves the table or overlaps any other table-resting object's (no tolerance).
    Same scene and seed give the same placements. Raises :class:`SceneError` naming the object if
    no pose is found in PLACEMENT_RESTARTS x PLACEMENT_TRIES samples."""
    rng = np.random.default_rng(seed)
    table = scene.table
    resting = [o for o in scene.objects if o.on is None and o.under is None]
    fixed = [(o.pose.x, o.pose.y, _effective_radius(scene, o)) for o in resting if o.region is None]
    sampled: dict[str, tuple[float, float, float]] = {}
    failed: ObjectSpec | None = None
    for _ in range(PLACEMENT_RESTARTS):
        sampled, failed = {}, None
        taken = list(fixed)
        for obj in (o for o in resting if o.region is not None):
            r = _effective_radius(scene, obj)
            for _ in range(PLACEMENT_TRIES):
                x, y = rng.uniform(*obj.region.x), rng.uniform(*obj.region.y)
                yaw = _wrap(math.radians(rng.uniform(*obj.region.yaw_deg)))
                if table.contains_circle(x, y, r) and all(
                    math.dist((x, y), (tx, ty)) >= r + tr for tx, ty, tr in taken
                ):
                    sampled[obj.id] = (float(x), float(y), yaw)
                    taken.append((x, y, r))
                    break
            else:
                failed = obj
                break
        if failed is None:
            break
    if failed is not None:
        raise SceneError(
            f"scene {scene.name!r}: could not place {failed.id!r} "
            f"(footprint radius {_effective_radius(scene, failed):.3f} m) "
            f"in region x {list(failed.region.x)}, y {list(failed.region.y)} without overlaps after "
            f"{PLACEMENT_RESTARTS * PLACEMENT_TRIES} samples; widen the region or remove objects near it"
        )
    by_id = {o.id: o for o in scene.objects}
    poses: dict[str, tuple[float, float, float, float]] = {}

    def pose_of(obj: ObjectSpec) -> tuple[float, float, float, float]:
        if obj.id not in poses:
            if obj.region is not None:
                x, y, yaw = sampled[obj.id]
                poses[obj.id] = (x, y, 0.0, yaw)
            elif obj.under is not None:
                cx, cy, _, cyaw = pose_of(by_id[obj.under])
                poses[obj.id] = (cx, cy, 0.0, _wrap(cyaw + math.radians(obj.pose.yaw_deg)))
            elif obj.on is not None:
                support = by_id[obj.on]
                sx, sy, sz, _ = pose_of(support)
                x, y = (sx, sy) if obj.pose.x is None else (obj.pose.x, obj.pose.y)
                poses[obj.id] = (x, y, sz + support.height_m, _wrap(math.radians(obj.pose.yaw_deg)))
            else:
                poses[obj.id] = (obj.pose.x, obj.pose.y, 0.0, _wrap(math.radians(obj.pose.yaw_deg)))
        return poses[obj.id]

    out = []
    for obj in scene.objects:
        x, y, z, yaw = pose_of(obj)
        out.append(Placement(obj.id, obj.kind, obj.label, obj.colour, obj.size, x, y, z, yaw, obj.on, obj.under))
    return out


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


def initial_snapshot(placements: Sequence[Placement], time_s: float = 0.0) -> WorldSnapshot:
    """An approximate :class:`WorldSnapshot` of placements before physics: each aabb is the kind's
    box rotated by yaw, and contacts are each object with its support (``on``) or the table. For
    tests and dry runs; the simulator reports the settled state."""
    bodies = {}
    contacts = []
    for p in placements:
        kind = OBJECT_KINDS[p.kind]
        lo, hi = _bounds(p.kind, p.size)
        c, s = math.cos(p.yaw), math.sin(p.yaw)
        corners = [(c * x - s * y + p.x, s * x + c * y + p.y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]
        xs, ys = zip(*corners, strict=True)
        bodies[p.id] = BodySnapshot(
            p.id,
            p.kind,
            (p.x, p.y, p.z),
            p.yaw,
            (min(xs), min(ys), p.z + lo[2]),
            (max(xs), max(ys), p.z + hi[2]),
            kind.container,
            kind.flat,
        )
        contacts.append((p.id, p.on or TABLE_ID))
    return WorldSnapshot(time_s, bodies, frozenset(frozenset(c) for c in contacts))

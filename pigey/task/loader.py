"""Loading task and scene files: YAML (1.2 booleans), the built-in scenes, and validation.

:func:`load_task` and :func:`load_scene` take a path, YAML text, a parsed mapping, or (``load_scene``,
and ``scene:`` in a task file) the name of a built-in scene: a bare scene file in ``tasks/scenes/``,
beside the suite's task files. A ``str`` is a built-in name if it is one, a path if it ends in
``.yaml``/``.yml`` or names an existing file, and YAML text otherwise. Every error is a
:class:`~.schema.SceneError` with the file, the YAML path (``scene.objects[2].kind``) and a
did-you-mean; the format is documented in ``docs/task_files.md``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from .checks import SceneChecker
from .objects import OBJECT_KINDS
from .predicates import PredicateError, check_ids
from .predicates import parse as parse_predicate
from .schema import (
    ANY_OBJECT,
    DEFAULT_REGION_YAW_DEG,
    DEFAULT_TABLE,
    ID_PATTERN,
    OBJECT_KEYS,
    PERTURBATION_KINDS,
    POSE_KEYS,
    REGION_KEYS,
    RESERVED_IDS,
    SCENE_KEYS,
    TABLE_KEYS,
    TASK_KEYS,
    DemoMove,
    Demonstrate,
    DisplaceAfterRelease,
    DropOnto,
    ObjectSpec,
    Perturbation,
    PoseSpec,
    RegionSpec,
    Relocate,
    RemoveOnContact,
    SceneError,
    SceneSpec,
    ShuffleWhileBlind,
    TableSpec,
    TaskSpec,
    describe,
    did_you_mean,
)

TASKS_DIR = Path(__file__).resolve().parents[2] / "tasks"  # the suite's task files, one folder per category
SCENES_DIR = TASKS_DIR / "scenes"  # the built-in scenes: bare scene files, named by their file name

BUILTIN_SCENES: dict[str, Path] = {path.stem: path for path in sorted(SCENES_DIR.glob("*.yaml"))}


def scene_names() -> tuple[str, ...]:
    """Names of the built-in scenes, sorted."""
    return tuple(sorted(BUILTIN_SCENES))


def resolve_scene_name(name: str, folders: Sequence[str | Path] = (TASKS_DIR,)) -> str | Path:
    """What a scene *name* from a request may mean: a built-in scene (returned as is) or a ``.yaml``/``.yml``
    task or scene file inside one of ``folders`` (relative to a folder, or absolute; symbolic links
    resolved first), returned as its path.

    Anything else (a file elsewhere, ``..`` out of a folder, YAML text) raises :class:`SceneError`
    "unknown scene" before anything is read, so a request cannot make the simulator host read, or quote
    back, an arbitrary file."""
    if name in BUILTIN_SCENES:
        return name
    shown = name if len(name) <= 80 else name[:77] + "..."
    known = f"built-in scenes: {', '.join(scene_names())}; or a task file under {', '.join(map(str, folders))}"
    if "\n" not in name and name.endswith((".yaml", ".yml")) and "\x00" not in name:
        for folder in folders:
            root = Path(folder).resolve()
            try:
                path = (root / name).resolve()
            except (OSError, RuntimeError, ValueError):
                continue
            if path.is_relative_to(root) and path.is_file():
                return path
    raise SceneError(f"unknown scene {shown!r} ({known})")


class Loader:
    """Validating builder of specs from parsed YAML; ``origin`` (the file) prefixes every error."""

    def __init__(self, origin: str):
        self.origin = origin

    def err(self, path: str, message: str) -> SceneError:
        return SceneError(f"{self.origin}: {path}: {message}" if path else f"{self.origin}: {message}")

    # primitives
    def mapping(self, value: Any, path: str, allowed: Sequence[str], required: Sequence[str] = ()) -> dict[str, Any]:
        if not isinstance(value, Mapping):
            raise self.err(path, f"expected a mapping with keys {', '.join(allowed)}, got {describe(value)}")
        if True in value and "on" in allowed and "on" not in value:  # YAML 1.1 parsers read `on:` as True
            value = {("on" if k is True else k): v for k, v in value.items()}
        for key in value:
            if key not in allowed:
                hint = did_you_mean(str(key), allowed)
                raise self.err(path, f"unknown key {key!r}{hint}; allowed keys: {', '.join(allowed)}")
        for key in required:
            if key not in value:
                raise self.err(path, f"missing required key {key!r}; allowed keys: {', '.join(allowed)}")
        return dict(value)

    def string(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.err(path, f"expected a non-empty string, got {describe(value)}")
        return value

    def number(self, value: Any, path: str, unit: str = "metres") -> float:
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.err(path, f"expected a number ({unit}), got {describe(value)}")
        return float(value)

    def positive(self, value: Any, path: str) -> float:
        x = self.number(value, path)
        if x <= 0:
            raise self.err(path, f"expected a positive number of metres, got {x}")
        return x

    def pair(self, value: Any, path: str, unit: str = "metres", ordered: bool = True) -> tuple[float, float]:
        what = "[lo, hi]" if ordered else "[x, y]"
        if not isinstance(value, Sequence) or isinstance(value, str) or len(value) != 2:
            raise self.err(path, f"expected a list of two numbers {what} ({unit}), got {describe(value)}")
        lo, hi = (self.number(v, f"{path}[{i}]", unit) for i, v in enumerate(value))
        if ordered and lo > hi:
            raise self.err(path, f"lo {lo} is greater than hi {hi}; write [lo, hi]")
        return lo, hi

    def object_id(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or not ID_PATTERN.fullmatch(value):
            raise self.err(path, f"an object id must match [a-z0-9_]+ (e.g. red_cup), got {describe(value)}")
        if value in RESERVED_IDS:
            raise self.err(path, f"{value!r} is reserved (contacts use it); choose another id")
        return value

    def ref(self, value: Any, path: str, ids: Sequence[str]) -> str:
        if not isinstance(value, str) or value not in ids:
            hint = did_you_mean(value, ids) if isinstance(value, str) else ""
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
                hint = did_you_mean(raw_scene, scene_names())
                raise self.err("scene", f"unknown built-in scene {raw_scene!r}{hint}; built-in: {list(scene_names())}")
            raw_scene, _ = _read(BUILTIN_SCENES[raw_scene], builtin=False)
        scene = self.scene(raw_scene, "scene", default_name=task_id)
        success = predicate = None
        if d.get("success") is not None:
            success = self.string(d["success"], "success")
            try:
                predicate = parse_predicate(success)
                check_ids(predicate, scene.ids)
            except PredicateError as e:
                raise self.err("success", str(e)) from None
        raw_perturbations = d.get("perturbations") or []
        if not isinstance(raw_perturbations, list):
            raise self.err("perturbations", f"expected a list of perturbations, got {describe(raw_perturbations)}")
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
            raise self.err(f"{p}objects", f"expected a non-empty list of objects, got {describe(raw)}")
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
        SceneChecker(self, scene, p).run()
        return scene

    def object(self, data: Any, path: str) -> ObjectSpec:
        d = self.mapping(data, path, OBJECT_KEYS, required=("id", "kind"))
        object_id = self.object_id(d["id"], f"{path}.id")
        kind_name = d["kind"]
        if not isinstance(kind_name, str) or kind_name not in OBJECT_KINDS:
            hint = did_you_mean(str(kind_name), sorted(OBJECT_KINDS))
            raise self.err(
                f"{path}.kind",
                f"unknown object kind {kind_name!r}{hint}; known kinds: {', '.join(sorted(OBJECT_KINDS))}",
            )
        kind = OBJECT_KINDS[kind_name]
        colour = kind.default_colour
        if d.get("colour") is not None:
            colour = d["colour"]
            if colour not in kind.colours:
                hint = did_you_mean(str(colour), kind.colours)
                raise self.err(
                    f"{path}.colour",
                    f"{kind_name} does not come in {colour!r}{hint}; allowed colours: {', '.join(kind.colours)}",
                )
        size = kind.default_size
        if d.get("size") is not None:
            size = d["size"]
            if size not in kind.sizes:
                hint = did_you_mean(str(size), list(kind.sizes))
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
            hint = did_you_mean(str(kind), PERTURBATION_KINDS)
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
                raise self.err(f"{path}.objects", f"expected 'all' or a non-empty list of ids, got {describe(objs)}")
            refs = tuple(self.ref(o, f"{path}.objects[{i}]", ids) for i, o in enumerate(objs))
            if len(set(refs)) != len(refs):
                raise self.err(f"{path}.objects", "an id is listed twice; list each object once")
            return ShuffleWhileBlind(refs)
        d = self.mapping(data, path, ("kind", "moves"), required=("moves",))
        moves = d["moves"]
        if not isinstance(moves, list) or not moves:
            raise self.err(f"{path}.moves", f"expected a non-empty list of {{object, to}}, got {describe(moves)}")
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
        data, _ = _read(BUILTIN_SCENES[source], builtin=False)
        return data, f"<built-in scene {source}>"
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
    return Loader(origin).task(data)


def load_scene(source: str | Path | Mapping[str, Any]) -> SceneSpec:
    """Load and validate a scene: a built-in name, a path, YAML text or a mapping, holding either a
    bare scene or a task file (its scene is returned). Raises :class:`SceneError`."""
    data, origin = _read(source, builtin=True)
    loader = Loader(origin)
    if isinstance(data, Mapping) and "scene" in data and "objects" not in data:
        return loader.task(data).scene
    return loader.scene(data, "")

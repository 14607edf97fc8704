"""The task-file format, shared by the simulator, the CLI, ``pigey run`` and ``pigey eval``.

A task file names a scene, an instruction, a success predicate and optional perturbations; the
reference is ``docs/task_files.md``. This package imports no simulator: MuJoCo builds worlds *from*
these specs in :mod:`services.robot_bridge.sim`.

- :mod:`.schema`: the specs a file becomes (:class:`TaskSpec`, :class:`SceneSpec`, perturbations,
  :class:`Placement`) and the format's constants.
- :mod:`.loader`: YAML reading, validation with file + YAML path + did-you-mean, built-in scenes
  (``tasks/scenes/*.yaml``); :mod:`.checks`: the relational and geometric checks it runs.
- :mod:`.placement`: seeded placement of region objects, the state before physics.
- :mod:`.predicates`: the success-predicate language and the world snapshot it reads.
- :mod:`.objects`: the object kinds (shapes, sizes, colours); :mod:`.geometry`: their footprints.
"""

from .loader import BUILTIN_SCENES, SCENES_DIR, TASKS_DIR, load_scene, load_task, resolve_scene_name, scene_names
from .placement import initial_snapshot, place
from .predicates import PredicateError, evaluate, parse
from .schema import (
    ANY_OBJECT,
    DEFAULT_TABLE,
    DemoMove,
    Demonstrate,
    DisplaceAfterRelease,
    DropOnto,
    ObjectSpec,
    Perturbation,
    Placement,
    PoseSpec,
    RegionSpec,
    Relocate,
    RemoveOnContact,
    SceneError,
    SceneSpec,
    ShuffleWhileBlind,
    TableSpec,
    TaskSpec,
)

__all__ = [
    "ANY_OBJECT",
    "BUILTIN_SCENES",
    "DEFAULT_TABLE",
    "SCENES_DIR",
    "TASKS_DIR",
    "DemoMove",
    "Demonstrate",
    "DisplaceAfterRelease",
    "DropOnto",
    "ObjectSpec",
    "Perturbation",
    "Placement",
    "PoseSpec",
    "PredicateError",
    "RegionSpec",
    "Relocate",
    "RemoveOnContact",
    "SceneError",
    "SceneSpec",
    "ShuffleWhileBlind",
    "TableSpec",
    "TaskSpec",
    "evaluate",
    "initial_snapshot",
    "load_scene",
    "resolve_scene_name",
    "load_task",
    "parse",
    "place",
    "scene_names",
]

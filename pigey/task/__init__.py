"""The task-file format, shared by the simulator, the CLI, ``pigey run`` and ``pigey eval``.

A task file names a scene, an instruction, a success predicate and optional perturbations; the
reference is ``docs/task_files.md``. This package holds the schema, loading and validation, the
predicate language and the world snapshot it reads, and the object catalogue. It imports no
simulator: MuJoCo builds worlds *from* these specs in :mod:`services.robot_bridge.sim`.
"""

from .predicates import PredicateError, evaluate, parse
from .scene import SceneError, SceneSpec, TaskSpec, load_scene, load_task, place, scene_names

__all__ = [
    "PredicateError",
    "SceneError",
    "SceneSpec",
    "TaskSpec",
    "evaluate",
    "load_scene",
    "load_task",
    "parse",
    "place",
    "scene_names",
]

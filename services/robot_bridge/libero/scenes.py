"""LIBERO scene names: ``<suite>/<task index>``, e.g. ``libero_object_swap/3`` (or ``object_swap/3``).

The six LIBERO-PRO perturbation suites the paper reports are :data:`PRO_SUITES`; any suite of
``libero.libero.benchmark`` is accepted. The reset's ``seed`` picks one of the suite's official
initial states for the task (50 per task). Only this package imports LIBERO.
"""

from __future__ import annotations

import dataclasses
import difflib
import os

PRO_SUITES = (
    "libero_object_swap",
    "libero_object_task",
    "libero_spatial_swap",
    "libero_spatial_task",
    "libero_goal_swap",
    "libero_goal_task",
)
# openpi's LIBERO client: control steps a direct rollout gets per suite family (at 20 Hz).
HORIZONS = {"libero_spatial": 220, "libero_object": 280, "libero_goal": 300, "libero_10": 520}


class LiberoSceneError(ValueError):
    """A scene name that names no LIBERO task (the message lists what exists)."""


@dataclasses.dataclass(frozen=True)
class LiberoTask:
    suite: str
    index: int
    language: str  # the task's instruction: its BDDL file's ``:language`` (what the goal checks)
    bddl_path: str
    init_states: object  # (N, state_dim) array of official initial states
    listed_language: str = ""  # the suite's task list wording (from the file name; differs in *_task suites)

    @property
    def name(self) -> str:
        return f"{self.suite}/{self.index}"

    @property
    def horizon(self) -> int:
        """openpi's standard control-step horizon for this suite's family."""
        family = next((f for f in HORIZONS if self.suite.startswith(f)), "libero_10")
        return HORIZONS[family]


def split_name(name: str) -> tuple[str, int]:
    """``"object_swap/3"`` -> ``("libero_object_swap", 3)``; raises :class:`LiberoSceneError`."""
    suite, sep, index = name.strip().partition("/")
    if not sep or not index.strip().isdigit():
        raise LiberoSceneError(f"LIBERO scene {name!r} must be '<suite>/<task index>', e.g. 'libero_object_swap/0'")
    suite = suite.strip()
    if not suite.startswith("libero_"):
        suite = f"libero_{suite}"
    return suite, int(index)


def load_task(name: str) -> LiberoTask:
    """The LIBERO task a scene name names, with its BDDL file and official initial states."""
    from libero.libero import benchmark, get_libero_path

    suite_name, index = split_name(name)
    suites = benchmark.get_benchmark_dict()
    if suite_name not in suites:
        close = difflib.get_close_matches(suite_name, list(suites), n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise LiberoSceneError(f"unknown LIBERO suite {suite_name!r}{hint} (the paper's: {', '.join(PRO_SUITES)})")
    suite = suites[suite_name]()
    if not 0 <= index < suite.n_tasks:
        raise LiberoSceneError(f"{suite_name} has tasks 0..{suite.n_tasks - 1}, not {index}")
    from libero.libero.envs.bddl_utils import get_problem_info

    task = suite.get_task(index)
    bddl = os.path.join(get_libero_path("bddl_files"), task.problem_folder, task.bddl_file)
    # LIBERO-PRO's task perturbations change a task's BDDL goal and its `:language` but keep the file
    # name, from which the suite's task list derives `task.language`: the BDDL's is the instruction.
    language = get_problem_info(bddl)["language_instruction"]
    return LiberoTask(suite_name, index, language, bddl, suite.get_task_init_states(index), task.language)

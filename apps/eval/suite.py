"""Which tasks an evaluation runs: suite tasks by id or category, plus any external task files."""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
from collections.abc import Sequence
from pathlib import Path

from apps.run import read_task_file
from apps.run import task_files as suite_files
from pigey.errors import ConfigError

from .scoring import protected_ids

# The paper's capability probes, in its order (Appendix "Task Suite"), with the id prefix of each.
CATEGORIES: tuple[tuple[str, str], ...] = (
    ("PP", "Pick-and-place"),
    ("WK", "World knowledge"),
    ("CL", "Conditional logic"),
    ("MS", "Multi-step reasoning"),
    ("SR", "Spatial reasoning"),
    ("OB", "Obstacle reasoning"),
    ("ER", "Error recovery"),
    ("LM", "Long-horizon memory"),
)
UNCATEGORISED = "Uncategorised"


@dataclasses.dataclass(frozen=True)
class EvalTask:
    """One task file to evaluate. ``sha`` fingerprints the file, so a changed file is rerun."""

    id: str
    category: str
    instruction: str
    path: Path
    success: str
    perturbations: tuple[str, ...]  # perturbation kinds the file declares
    protected: frozenset[str]  # ids the predicate says must not be displaced (scoring.protected_ids)
    sha: str

    @staticmethod
    def load(path: Path) -> EvalTask:
        task = read_task_file(path)
        if not task.success:
            raise ConfigError(f"task file {path} has no success predicate; pigey eval scores every task by one")
        text = path.read_bytes()
        return EvalTask(
            id=task.id or path.stem,
            category=task.category or UNCATEGORISED,
            instruction=task.instruction,
            path=path,
            success=task.success,
            perturbations=tuple(p.kind for p in task.perturbations),
            protected=protected_ids(task.success, task.scene.ids),
            sha=hashlib.sha1(text).hexdigest()[:12],
        )


def category_order(categories: Sequence[str]) -> list[str]:
    """The paper's categories first, in its order, then any others alphabetically."""
    known = [name for _, name in CATEGORIES if name in categories]
    return known + sorted(set(categories) - set(known))


def select_tasks(selector: str | None, task_files: Sequence[str | Path] = ()) -> list[EvalTask]:
    """Suite tasks named by ``selector`` (comma list of ids, id prefixes such as ``ER``, or
    category names such as ``"Error recovery"``; None or ``all``: every suite task unless external
    files are given), then the external ``task_files`` in the order given."""
    suite = {task_id: EvalTask.load(path) for task_id, path in suite_files().items()}
    chosen: list[EvalTask] = []
    if selector is None or selector.strip().lower() == "all":
        if not task_files or selector is not None:
            chosen = sorted(suite.values(), key=_suite_key)
    else:
        for word in (w.strip() for w in selector.split(",")):
            if not word:
                continue
            matches = _match(word, suite)
            if not matches:
                cats = ", ".join(name for _, name in CATEGORIES)
                close = difflib.get_close_matches(word.upper(), list(suite), n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                raise ConfigError(
                    f"--tasks: {word!r} is no task id, id prefix or category{hint} (ids: {', '.join(sorted(suite))}; "
                    f"categories: {cats})"
                )
            chosen += [t for t in matches if t not in chosen]
    for path in task_files:
        p = Path(path)
        if not p.is_file():
            raise ConfigError(f"--task-file: no such file {str(p)!r}")
        task = EvalTask.load(p)
        if any(t.id == task.id for t in chosen):
            raise ConfigError(f"--task-file {p}: task id {task.id!r} is already selected; give the file a unique id")
        chosen.append(task)
    if not chosen:
        raise ConfigError("no tasks selected")
    return chosen


def _match(word: str, suite: dict[str, EvalTask]) -> list[EvalTask]:
    lowered = word.lower()
    exact = [t for name, t in suite.items() if name.lower() == lowered]  # ids are case-insensitive: pp3 is PP3
    if exact:
        return exact
    by_category = [t for t in suite.values() if t.category.lower() == lowered]
    by_prefix = [t for t in suite.values() if t.id.lower().rstrip("0123456789") == lowered]
    return sorted(by_category or by_prefix, key=_suite_key)


def _suite_key(task: EvalTask) -> tuple[int, str, int]:
    prefixes = [p for p, _ in CATEGORIES]
    head = task.id.rstrip("0123456789")
    tail = task.id[len(head) :]
    rank = prefixes.index(head) if head in prefixes else len(prefixes)
    return (rank, head, int(tail) if tail else 0)

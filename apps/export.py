"""``pigey export lerobot TRACE_DIR... --out DIR``: episode traces as a LeRobotDataset.

Each trace folder (one episode, :mod:`services.orchestrator.trace`) becomes one episode of a
dataset in the format of ``lerobot==0.4.4`` (codebase v3.0: ``meta/info.json``, ``meta/tasks``,
``meta/episodes``, ``data/`` parquet), written with lerobot's own
``LeRobotDataset.create / add_frame / save_episode / finalize``. One frame per row of the trace's
``steps.jsonl``, in order (TAMP motions at 15 Hz of robot time, VLA rollouts at every control
step):

* ``observation.images.<camera>``: (H, W, 3) uint8 images (``image`` features, PNG inside the
  parquet files; no video decoder needed to load them), for every camera all the traces recorded;
* ``observation.state``: (8,) float32, the 7 joint positions (rad) and the gripper position
  (0 open ... 1 closed);
* ``action``: (8,) float32, the command that followed the observation, in ``action_space``;
* ``action_space``: a string, one of :data:`ACTION_SPACES`: ``joint_position`` (TAMP: target
  joints + gripper command), ``joint_velocity`` or ``cartesian_velocity`` (a VLA rollout's
  applied action, velocities in [-1, 1] and the gripper position);
* the task: the episode's instruction.

Per-episode metadata (``meta/episodes``, beside lerobot's own columns): ``success`` (the task
predicate as the harness judged it, in ``evaluation.json``; False when it was not judged),
``evaluated`` (whether it was), ``final_status`` and ``pigey_episode_id``.

lerobot is an optional, heavy dependency (torch, datasets; ``scripts/setup.sh --test`` installs
it from requirements-torch.lock); without it, or for a trace without recorded steps, the export
stops with :class:`ExportError` before writing anything.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pigey.errors import PigeyError
from pigey.torch_compat import tolerate_cpu_torch
from services.orchestrator.trace import read_jsonl

ACTION_SPACES = ("joint_position", "joint_velocity", "cartesian_velocity")
STATE_NAMES = [f"joint_{i}" for i in range(1, 8)] + ["gripper"]
DEFAULT_REPO_ID = "pigey/traces"
DEFAULT_FPS = 15  # the rows' rate: TAMP motions are recorded at 15 Hz, DROID-style policies run at 15 Hz
ROBOT_TYPE = "franka_fr3"
IMAGE_KEY = "observation.images."


class ExportError(PigeyError):
    """A dataset cannot be exported (lerobot missing, a trace without steps, an output that exists)."""


@dataclasses.dataclass
class TraceEpisode:
    """One trace folder's episode: its instruction, outcome and recorded rows (``steps.jsonl``)."""

    dir: Path
    episode_id: str
    instruction: str
    final_status: str | None
    success: bool | None  # the harness's judgement (evaluation.json), None when not judged
    rows: list[dict[str, Any]]

    @property
    def cameras(self) -> set[str]:
        return set.intersection(*(set(row.get("images", {})) for row in self.rows)) if self.rows else set()


def read_trace(trace_dir: Path | str) -> TraceEpisode:
    """Read a trace folder; raises :class:`ExportError` when it is not one or recorded no steps.

    A last line cut short by a crash is skipped (everything before it is complete: the trace writes
    a row's images before its line)."""
    path = Path(trace_dir)
    if not path.is_dir():
        raise ExportError(f"{path} is not a folder: give episode trace folders (each has events.jsonl)")
    steps = path / "steps.jsonl"
    rows: list[dict[str, Any]] = []
    if steps.is_file():
        lines = steps.read_text(encoding="utf-8").splitlines()
        for n, line in enumerate(lines):
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError:
                if n == len(lines) - 1:
                    break  # cut short by a crash
                raise ExportError(f"{steps}: line {n + 1} is not JSON") from None
    if not rows:
        raise ExportError(
            f"{path} has no recorded steps (steps.jsonl): only episodes whose motions were recorded "
            "(TAMP actions or VLA rollouts, with Backends.record set) can be exported"
        )
    result = _json(path / "result.json")
    start = next((e for e in read_jsonl(path / "events.jsonl") if e.get("kind") == "episode_start"), {})
    instruction = result.get("instruction") or start.get("instruction")
    if not instruction:
        raise ExportError(f"{path} names no instruction (result.json or an episode_start event)")
    evaluation = _json(path / "evaluation.json")
    success = evaluation.get("success")
    return TraceEpisode(
        dir=path,
        episode_id=result.get("episode_id") or start.get("episode_id") or path.name,
        instruction=str(instruction),
        final_status=result.get("final_status"),
        success=None if success is None else bool(success),
        rows=rows,
    )


def export_lerobot(
    trace_dirs: Sequence[Path | str],
    out: Path | str,
    *,
    repo_id: str = DEFAULT_REPO_ID,
    fps: int = DEFAULT_FPS,
) -> dict[str, Any]:
    """Write ``trace_dirs`` (one episode each) as a LeRobotDataset at ``out`` (which must not exist).

    Returns a summary: ``out``, ``repo_id``, ``episodes``, ``frames``, ``cameras``."""
    if not trace_dirs:
        raise ExportError("give at least one trace folder")
    episodes = [read_trace(d) for d in trace_dirs]  # every trace checked before anything is written
    out = Path(out)
    if out.exists():
        raise ExportError(f"{out} already exists: give a new --out folder (lerobot writes a fresh dataset)")
    lerobot_dataset = import_lerobot()
    cameras = sorted(set.intersection(*(e.cameras for e in episodes)))
    shapes = {name: _image(episodes[0].dir, episodes[0].rows[0]["images"][name]).shape for name in cameras}
    features: dict[str, dict[str, Any]] = {
        f"{IMAGE_KEY}{name}": {"dtype": "image", "shape": shapes[name], "names": ["height", "width", "channels"]}
        for name in cameras
    }
    features["observation.state"] = {"dtype": "float32", "shape": (8,), "names": STATE_NAMES}
    features["action"] = {"dtype": "float32", "shape": (8,), "names": STATE_NAMES}
    features["action_space"] = {"dtype": "string", "shape": (1,), "names": None}
    dataset = lerobot_dataset.create(repo_id, fps, features=features, root=out, robot_type=ROBOT_TYPE, use_videos=False)
    extra: dict[str, Any] = {}
    save_metadata = dataset.meta.save_episode

    def save_with_outcome(episode_index, episode_length, episode_tasks, episode_stats, episode_metadata):
        # lerobot's metadata writer, with our per-episode columns beside its own
        save_metadata(episode_index, episode_length, episode_tasks, episode_stats, {**episode_metadata, **extra})

    dataset.meta.save_episode = save_with_outcome
    frames = 0
    for episode in episodes:
        for row in episode.rows:
            frame: dict[str, Any] = {
                f"{IMAGE_KEY}{name}": _image(episode.dir, row["images"][name], shapes[name]) for name in cameras
            }
            frame["observation.state"] = np.asarray(row["state"], dtype=np.float32)
            frame["action"] = np.asarray(row["action"], dtype=np.float32)
            if row["action_space"] not in ACTION_SPACES:
                raise ExportError(f"{episode.dir}: row {row.get('index')} has action space {row['action_space']!r}")
            frame["action_space"] = row["action_space"]
            frame["task"] = episode.instruction
            dataset.add_frame(frame)
        extra.clear()
        extra.update(
            success=bool(episode.success),
            evaluated=episode.success is not None,
            final_status=episode.final_status or "unknown",
            pigey_episode_id=episode.episode_id,
        )
        dataset.save_episode()
        frames += len(episode.rows)
    dataset.finalize()
    return {"out": str(out), "repo_id": repo_id, "episodes": len(episodes), "frames": frames, "cameras": cameras}


def import_lerobot():
    """``lerobot.datasets.lerobot_dataset.LeRobotDataset``, or :class:`ExportError` saying how to install it.

    lerobot's datasets import torchvision's Python transforms: :func:`pigey.torch_compat.tolerate_cpu_torch`
    first (PyPI's torchvision is a CUDA build beside our CPU torch).
    """
    try:
        import torch  # noqa: F401 - lerobot needs it; missing, say so before anything else
    except ImportError as exc:
        raise ExportError(
            f"`pigey export lerobot` needs lerobot (and torch): run scripts/setup.sh --test ({exc})"
        ) from None
    tolerate_cpu_torch()
    try:
        from lerobot.datasets.lerobot_dataset import LeRobotDataset
    except ImportError as exc:
        raise ExportError(
            "`pigey export lerobot` needs lerobot==0.4.4: run scripts/setup.sh --test, or "
            f"`python -m pip install --no-deps -r requirements-torch.lock` ({exc})"
        ) from None
    import datasets

    datasets.disable_progress_bars()  # the CLI prints one JSON summary; no progress bars on stderr
    return LeRobotDataset


def _image(trace_dir: Path, rel: str, shape: tuple[int, ...] | None = None) -> np.ndarray:
    import cv2

    bgr = cv2.imread(str(trace_dir / rel), cv2.IMREAD_COLOR)
    if bgr is None:
        raise ExportError(f"{trace_dir / rel} is missing or not an image")
    rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    if shape is not None and rgb.shape != tuple(shape):
        rgb = cv2.resize(rgb, (shape[1], shape[0]), interpolation=cv2.INTER_AREA)
    return rgb


def _json(path: Path) -> dict[str, Any]:
    try:
        value = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return {}
    return value if isinstance(value, dict) else {}

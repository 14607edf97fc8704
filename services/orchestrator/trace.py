"""One folder per episode, written as the episode runs, so a crash loses nothing already observed.

- ``events.jsonl``: append-only, one JSON object per line, flushed per line: ``episode_start``,
  each ``reasoner_turn`` (thought, call), ``tool_result`` (ok, failure, rule, message, data, image
  files, timing), ``episode_end``.
- ``images/step_NNN_<camera>.png``: the images each step returned.
- ``steps.jsonl`` + ``steps/NNNNNN_<camera>.png``: every recorded motion step (TAMP motions at
  15 Hz of robot time, every VLA rollout control step), appended after each tool call: one JSON
  object per row, ``index`` (the episode's row number), ``step`` (the tool call), ``tool``,
  ``t`` (robot clock, s), ``state`` (7 joint positions in rad + gripper position 0 open ... 1
  closed), ``action`` (8 values in ``action_space``: ``joint_position`` targets + gripper command
  for TAMP, the applied ``joint_velocity`` / ``cartesian_velocity`` action for a rollout) and
  ``images`` (camera -> PNG path, half resolution). A row's images are on disk before its line,
  so whatever a crash leaves is consistent; the call's ``tool_result`` event names its rows
  (``motion_rows``: ``first``, ``count``). ``pigey export lerobot`` reads these.
- ``memory.json``: the episode memory after the newest step (replaced atomically).
- ``result.json``: the final result; ``video.mp4``: the exterior and wrist views side by side at a
  constant :data:`VIDEO_FPS`: each step's recorded motion in real time (the rows' images, paced by
  their robot-clock times), then the step's images held for :data:`STEP_HOLD_S`; without recorded
  steps, a VLA rollout's frames (one per control step). H.264 in fragmented MP4 (:mod:`.video`):
  browsers play it inline, and a crash leaves every finished second decodable.
- ``result.json`` is written (and synced) before the ``episode_end`` event.

A write that fails (disk full, folder removed) raises :class:`TraceWriteError` naming the file: an
image OpenCV could not write is an error, never a silently missing file. :meth:`TraceWriter.close`
releases every handle and is safe to call on any path, any number of times.

Sinks (:class:`TraceSink`, attached with :meth:`TraceWriter.add_sink`) see what the writer sees, as
it sees it: every event record, each step's images and rollout frames, and the typed messages of a
tool call (:meth:`TraceWriter.messages`: observation, detections, trajectory, which the trace files
keep only as JSON summaries). A sink is a recording beside the trace (the Rerun ``episode.rrd`` of
:mod:`.rerun_recorder`): one that raises is logged and detached, and the episode goes on.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from .errors import OrchestratorError

log = logging.getLogger("pigey.orchestrator.trace")

VIDEO_HEIGHT = 240
VIDEO_FPS = 15.0  # DROID's control rate: a rollout's frames play in real time
STEP_HOLD_S = 0.5  # a step's images stay on screen this long
STEP_FRAME_REPEAT = round(VIDEO_FPS * STEP_HOLD_S)
MAX_MOTION_HOLD = round(VIDEO_FPS)  # a motion frame is held at most 1 s (a gap in the rows is not replayed)
PNG_COMPRESSION = 1  # zlib level: fast to write while the episode runs, ~20 % larger than the default


class TraceWriteError(OrchestratorError):
    """A trace file could not be written (disk full, permissions, folder gone); the episode cannot be trusted."""


def json_default(value: Any) -> Any:
    """``json.dumps`` fallback for numpy values (and anything else, as its string)."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return str(value)


class TraceSink:
    """Something that records an episode beside its trace, fed by :class:`TraceWriter` as it writes.

    Every method is optional (the defaults do nothing) and is called on the episode's thread, after
    the writer's own file for it is written. ``step`` is the tool call's number (1 = the first
    call). Arrays are the caller's: a sink copies what it keeps. :meth:`close` comes once, last.
    """

    def on_event(self, record: dict[str, Any]) -> None:
        """An ``events.jsonl`` record as written: ``t`` (Unix seconds), ``kind`` and its fields."""

    def on_images(self, step: int, images: dict[str, np.ndarray]) -> None:
        """The images step ``step`` returned, name -> (H, W, 3) uint8 RGB (2-D arrays are skipped)."""

    def on_rollout_frames(self, frames: dict[str, np.ndarray]) -> None:
        """The frames of the VLA rollout that just ended, camera -> (T, H, W, 3) uint8 RGB."""

    def on_messages(self, step: int, messages: StepMessages) -> None:
        """The typed replies of step ``step`` (see :meth:`TraceWriter.messages`)."""

    def close(self) -> None:
        """The episode's trace is complete (or abandoned): flush and release everything."""


@dataclasses.dataclass
class StepMessages:
    """The typed messages one tool call produced, for sinks: each None (or empty) when the call had none.

    ``observation``: a ``pigey_protocol`` ``Observation`` (cameras with intrinsics and extrinsics,
    robot state: joint positions in radians); ``detections``: perception ``Detection`` messages
    (base frame, metres; per-camera pixel boxes; surface points); ``trajectory``: the TAMP
    ``Trajectory`` the arm executed (times in s, (N, 7) joint positions in rad).
    """

    observation: Any = None
    detections: list[Any] = dataclasses.field(default_factory=list)
    trajectory: Any = None


class TraceWriter:
    def __init__(self, root: Path | str, episode_id: str) -> None:
        self.dir = Path(root) / episode_id
        (self.dir / "images").mkdir(parents=True, exist_ok=True)
        self._events = open(self.dir / "events.jsonl", "a", encoding="utf-8")  # noqa: SIM115 - open for the episode
        self._video = None
        self._video_size: tuple[int, int] | None = None
        self._lock = threading.Lock()
        self.frames_written = 0
        self._sinks: list[TraceSink] = []
        self.steps_written = 0  # rows in steps.jsonl
        self._steps_file = None

    # -- sinks --------------------------------------------------------------------------------------

    def add_sink(self, sink: TraceSink) -> None:
        """Feed ``sink`` everything written from now on; it is closed with the writer."""
        self._sinks.append(sink)

    @property
    def sinks(self) -> tuple[TraceSink, ...]:
        """The attached sinks (a failed one is detached)."""
        return tuple(self._sinks)

    def _notify(self, method: str, *args: Any) -> None:
        for sink in list(self._sinks):
            try:
                getattr(sink, method)(*args)
            except Exception as exc:  # noqa: BLE001 - a recording beside the trace must not end the episode
                log.warning("trace sink %s failed in %s and is detached: %s", type(sink).__name__, method, exc)
                self._detach(sink)

    def _detach(self, sink: TraceSink) -> None:
        if sink in self._sinks:
            self._sinks.remove(sink)
        try:
            sink.close()
        except Exception as exc:  # noqa: BLE001 - closing a failed sink may fail too
            log.warning("trace sink %s failed to close: %s", type(sink).__name__, exc)

    def _close_sinks(self) -> None:
        for sink in list(self._sinks):
            self._detach(sink)

    def messages(self, step: int, messages: StepMessages) -> None:
        """Hand step ``step``'s typed replies to the sinks; nothing is written to the trace folder."""
        if self._sinks:
            self._notify("on_messages", step, messages)

    # -- files --------------------------------------------------------------------------------------

    def event(self, kind: str, **fields: Any) -> dict[str, Any]:
        record = {"t": round(time.time(), 3), "kind": kind, **fields}
        with self._lock:
            try:
                self._events.write(json.dumps(record, default=json_default) + "\n")
                self._events.flush()
            except (OSError, ValueError) as exc:  # ValueError: the file is closed
                raise TraceWriteError(f"could not append to {self.dir / 'events.jsonl'}: {exc}") from None
        if self._sinks:
            self._notify("on_event", record)
        return record

    def images(self, step: int, images: dict[str, np.ndarray]) -> list[str]:
        paths = self._write_images(step, images)
        if self._sinks:
            self._notify("on_images", step, images)
        return paths

    def _write_images(self, step: int, images: dict[str, np.ndarray]) -> list[str]:
        import cv2  # start-up cost: OpenCV loads only when a trace writes images

        paths = []
        for name, rgb in images.items():
            if rgb is None or rgb.ndim != 3:
                continue
            rel = f"images/step_{step:03d}_{name}.png"
            bgr = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR)
            try:
                written = cv2.imwrite(str(self.dir / rel), bgr, [cv2.IMWRITE_PNG_COMPRESSION, PNG_COMPRESSION])
            except cv2.error as exc:
                raise TraceWriteError(f"could not write {self.dir / rel}: {exc}") from None
            if not written:  # OpenCV reports a full disk or a missing folder only by this result
                raise TraceWriteError(f"could not write {self.dir / rel} (disk full or the folder not writable?)")
            paths.append(rel)
        return paths

    def video_frame(self, images: dict[str, np.ndarray], repeat: int = STEP_FRAME_REPEAT) -> None:
        views = [images[n] for n in ("exterior_1", "wrist") if n in images] or [
            v for v in images.values() if v.ndim == 3
        ][:2]
        if not views:
            return
        frame = np.concatenate([_resize_to_height(v, VIDEO_HEIGHT) for v in views], axis=1)
        self._write_frame(frame, repeat)

    def rollout_frames(self, frames: dict[str, np.ndarray], every: int = 1) -> None:
        """Frames of a VLA rollout, (T, H, W, 3) per camera, every ``every``-th one (default all: real time)."""
        streams = [
            frames[n] for n in ("exterior_1", "exterior_image_1_left", "wrist", "wrist_image_left") if n in frames
        ]
        streams = streams or list(frames.values())
        if self._sinks and streams:
            self._notify("on_rollout_frames", frames)
        if not streams:
            return
        for t in range(0, min(len(s) for s in streams), every):
            self._write_frame(np.concatenate([_resize_to_height(s[t], VIDEO_HEIGHT) for s in streams[:2]], axis=1), 1)

    def steps(self, step: int, tool: str, log: Any) -> list[str]:
        """Append a tool call's recorded motion (a :class:`~pigey_protocol.messages.common.StepLog`) to
        ``steps.jsonl`` (its images first, under ``steps/``) and its frames to the video, in real time.
        Returns the image files written."""
        import cv2

        n = len(log)
        if n == 0:
            return []
        (self.dir / "steps").mkdir(exist_ok=True)
        files: list[str] = []
        lines = []
        for row in range(n):
            index = self.steps_written + row
            images = {}
            for name, frames in log.images.items():
                rel = f"steps/{index:06d}_{name}.png"
                bgr = cv2.cvtColor(np.ascontiguousarray(frames[row]), cv2.COLOR_RGB2BGR)
                try:
                    written = cv2.imwrite(str(self.dir / rel), bgr, [cv2.IMWRITE_PNG_COMPRESSION, PNG_COMPRESSION])
                except cv2.error as exc:
                    raise TraceWriteError(f"could not write {self.dir / rel}: {exc}") from None
                if not written:
                    raise TraceWriteError(f"could not write {self.dir / rel} (disk full or the folder not writable?)")
                images[name] = rel
                files.append(rel)
            record = {
                "index": index,
                "step": step,
                "tool": tool,
                "row": row,
                "t": round(float(log.times_s[row]), 4),
                "state": [round(float(v), 6) for v in log.state[row]],
                "action": [round(float(v), 6) for v in log.action[row]],
                "action_space": log.action_space,
                "images": images,
            }
            lines.append(json.dumps(record) + "\n")
        with self._lock:
            try:
                if self._steps_file is None:
                    self._steps_file = open(self.dir / "steps.jsonl", "a", encoding="utf-8")  # noqa: SIM115
                self._steps_file.write("".join(lines))
                self._steps_file.flush()
            except (OSError, ValueError) as exc:
                raise TraceWriteError(f"could not append to {self.dir / 'steps.jsonl'}: {exc}") from None
            self.steps_written += n
        if log.images:
            self.motion_frames(log.images, log.times_s)
        return files

    def motion_frames(self, frames: dict[str, np.ndarray], times_s: np.ndarray) -> None:
        """Frames of a motion, (T, H, W, 3) per camera, each held until the next one's time (robot
        clock, s): the motion plays in real time at :data:`VIDEO_FPS`, whatever rate it was sampled at."""
        preferred = [frames[n] for n in ("exterior_1", "agentview", "wrist") if n in frames]
        streams = (preferred or list(frames.values()))[:2]
        if not streams:
            return
        t = np.asarray(times_s, dtype=np.float64)
        slots = np.round((t - t[0]) * VIDEO_FPS).astype(int)
        for i in range(min(len(s) for s in streams)):
            repeat = int(np.clip(slots[i + 1] - slots[i], 1, MAX_MOTION_HOLD)) if i + 1 < len(slots) else 1
            self._write_frame(np.concatenate([_resize_to_height(s[i], VIDEO_HEIGHT) for s in streams], axis=1), repeat)

    def _write_frame(self, frame: np.ndarray, repeat: int) -> None:
        import cv2

        from .video import Mp4Writer

        with self._lock:
            if self._video is None:
                self._video = Mp4Writer(self.dir / "video.mp4", VIDEO_FPS)
                self._video_size = (frame.shape[1], frame.shape[0])
            if (frame.shape[1], frame.shape[0]) != self._video_size:
                frame = cv2.resize(frame, self._video_size)
            self._video.write(frame, repeat)
            self.frames_written += repeat

    def memory(self, memory: dict[str, Any]) -> None:
        self._atomic_json("memory.json", memory)

    def result(self, result: dict[str, Any]) -> None:
        """Write ``result.json`` (atomically, synced)."""
        self._atomic_json("result.json", result)

    def close(self) -> None:
        """Release the events file, the video and the sinks, whatever happened before (idempotent)."""
        self._close_sinks()
        with self._lock:
            if self._video is not None:
                self._video.close()
                self._video = None
            if self._steps_file is not None:
                self._steps_file.close()
                self._steps_file = None
            self._events.close()

    def finish(self, result: dict[str, Any] | None) -> None:
        """Write ``result.json`` (unless None: already written by :meth:`result`) and release the files."""
        if result is not None:
            self._atomic_json("result.json", result)
        self._close_sinks()
        with self._lock:
            if self._video is not None:
                self._video.close()
                self._video = None
            if self._steps_file is not None:
                self._steps_file.close()
                self._steps_file = None
            self._events.close()

    def _atomic_json(self, name: str, value: dict[str, Any]) -> None:
        tmp = self.dir / f".{name}.tmp"
        try:
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(json.dumps(value, indent=2, default=json_default))
                f.flush()
                if name == "result.json":
                    os.fsync(f.fileno())
            os.replace(tmp, self.dir / name)
        except OSError as exc:
            raise TraceWriteError(f"could not write {self.dir / name}: {exc.strerror or exc}") from None


def read_jsonl(path: Path | str) -> list[dict[str, Any]]:
    """The records of a trace's JSON-lines file (``events.jsonl``, ``steps.jsonl``), in order; a line a crash
    cut short is skipped, a missing file has none."""
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError:
        return []
    records = []
    for line in lines:
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return records


def _resize_to_height(rgb: np.ndarray, height: int) -> np.ndarray:
    import cv2

    h, w = rgb.shape[:2]
    if h == height:
        return rgb
    return cv2.resize(rgb, (max(1, round(w * height / h)), height))

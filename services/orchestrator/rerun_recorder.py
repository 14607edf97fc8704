"""An optional Rerun recording of each episode: ``<trace dir>/episode.rrd``, beside the trace.

Enabled by ``PIGEY_RERUN=1`` (:class:`pigey.settings.OrchestratorSettings`) or ``--rerun`` on
``pigey run`` / ``pigey eval``; needs ``rerun-sdk`` (0.41, imported only when enabled: without it
:func:`require_rerun` raises :class:`RerunUnavailable`, one line saying what to install). View it
with ``rerun episode.rrd``.

:class:`RerunRecorder` is a :class:`~.trace.TraceSink`: it logs what the trace writer is given, on
two timelines, ``step`` (the tool call's number; 0 before the first) and ``wall_time``:

- ``world/cameras/<name>/image``: each step's images (the RGB the orchestrator observes), JPEG;
  under ``world/cameras/<name>`` the camera's pose in the base frame and its pinhole, when an
  observation carries them, so the 3-D view shows the images in place;
- ``world/cameras/<name>/image/detections``: Perceive's pixel boxes with labels (cleared on a
  step whose images have none, so old boxes never sit on new images);
- ``world/objects/boxes``, ``world/objects/centroids``, ``world/objects/points``: the perceived
  objects in the robot base frame (metres): oriented boxes of their extents, centroids with
  labels, subsampled surface points;
- ``world/robot/tcp``: the tool centre point of each observation;
- ``robot/joints/joint1`` … ``joint7`` (rad) and ``robot/gripper_aperture_m`` (m): scalars per
  observation (Perceive, VLARollout);
- ``tamp/plan/joint1`` … ``joint7`` (rad): the joint path of each TAMP action's trajectory (Pick,
  DropAbove, GoHome, …), every waypoint at the action's step and on the extra ``plan_time``
  timeline, where the episode's trajectories lie end to end (the orchestrator has no kinematics,
  so the path is in joint space; the call's target is in ``tools``);
- ``vla/<camera>``: every rollout frame, on the extra ``rollout_frame`` timeline;
- ``reasoner``: the reasoner's sentence and the call it chose, at the step of that call;
  ``tools``: each call's outcome (WARN when it failed); ``episode``: start, stops, end.

The file is written by Rerun's file sink as data arrives (batched every 0.2 s) and flushed to the
file after every tool call and event of the episode's end, so a crash loses at most the call in
progress; :meth:`RerunRecorder.close` writes the footer (index) at the end. A file without its
footer (the process died) still opens in the viewer and in ``rerun.chunk.RrdReader(path).stream()``.
"""

from __future__ import annotations

import json
import threading
import time
from importlib.util import find_spec
from pathlib import Path
from typing import Any

import numpy as np

from pigey.settings import OrchestratorSettings

from .errors import OrchestratorError
from .trace import StepMessages, TraceSink

RRD_NAME = "episode.rrd"
APPLICATION_ID = "pigey"
JOINT_NAMES = tuple(f"joint{i}" for i in range(1, 8))  # FR3, base to flange
FLUSH_TIMEOUT_S = 10.0  # a flush that takes longer raises (the sink is then detached)
JPEG_QUALITY = 90
PLAN_MAX_POINTS = 200  # a TAMP trajectory is subsampled to about this many waypoints
INSTALL_HINT = "install it: .venv/bin/python -m pip install rerun-sdk==0.41.0 (scripts/setup.sh --test does)"


class RerunUnavailable(OrchestratorError):
    """A Rerun recording was asked for but the ``rerun-sdk`` package is not installed."""


def rerun_enabled(flag: bool | None = None) -> bool:
    """``flag`` when given (``--rerun``), else ``PIGEY_RERUN``."""
    return bool(flag) if flag is not None else OrchestratorSettings.from_env().rerun


def require_rerun() -> None:
    """Raise :class:`RerunUnavailable` unless ``rerun`` can be imported (without importing it)."""
    if find_spec("rerun") is None:
        raise RerunUnavailable(
            f"PIGEY_RERUN=1 / --rerun needs the rerun-sdk package, which is not installed; {INSTALL_HINT}"
        )


class RerunRecorder(TraceSink):
    """Writes ``path`` (an ``.rrd``) from the trace writer's feed; see the module docstring for the layout.

    Thread-safe: every call sets the timelines and logs under one lock (a cancel's ``stop`` event
    may come from another thread).
    """

    def __init__(self, path: Path | str, episode_id: str) -> None:
        require_rerun()
        import rerun as rr  # start-up cost: only an episode that records loads Rerun

        self._rr = rr
        self.path = Path(path)
        self._lock = threading.Lock()
        self._closed = False
        self._step = 0
        self._plan_offset_s = 0.0  # where the next TAMP trajectory starts on plan_time
        self._rec = rr.RecordingStream(APPLICATION_ID, recording_id=episode_id)
        self._rec.save(self.path)
        self._rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)  # the robot base frame

    # -- TraceSink ----------------------------------------------------------------------------------

    def on_event(self, record: dict[str, Any]) -> None:
        rr, kind = self._rr, record.get("kind")
        wall = float(record.get("t") or time.time())
        with self._lock:
            if self._closed:
                return
            if kind == "reasoner_turn":  # the turn that chooses call N+1: shown at step N+1
                self._at(int(record.get("step", self._step)) + 1, wall)
                call = record.get("call")
                text = str(record.get("thought") or "").strip()
                if call:
                    text = f"{text} -> {_call_text(call)}" if text else _call_text(call)
                self._rec.log("reasoner", rr.TextLog(text or "(no thought)", level=rr.TextLogLevel.INFO))
            elif kind == "tool_result":
                self._at(int(record.get("step", self._step)), wall)
                result = record.get("result") or {}
                ok = bool(result.get("ok"))
                outcome = "ok" if ok else f"FAILED {result.get('failure') or result.get('rule_violated') or ''}".strip()
                text = f"{_call_text(record.get('call') or {})}: {outcome}: {result.get('message', '')}"
                level = rr.TextLogLevel.INFO if ok else rr.TextLogLevel.WARN
                self._rec.log("tools", rr.TextLog(text, level=level))
                self._rec.flush(timeout_sec=FLUSH_TIMEOUT_S)  # every finished call is on disk
            elif kind == "episode_start":
                self._at(0, wall)
                how = f"{record.get('condition')}, {record.get('reasoner')}"
                text = f"episode start: {record.get('instruction', '')!r} ({how})"
                self._rec.log("episode", rr.TextLog(text, level=rr.TextLogLevel.INFO))
            elif kind == "episode_end":
                self._at(self._step, wall)
                status, steps = record.get("final_status"), record.get("steps")
                text = f"episode end: {status} after {steps} steps: {record.get('message', '')}"
                level = rr.TextLogLevel.INFO if status == "done" else rr.TextLogLevel.WARN
                self._rec.log("episode", rr.TextLog(text, level=level))
                self._rec.flush(timeout_sec=FLUSH_TIMEOUT_S)
            else:
                self._at(self._step, wall)
                fields = {k: v for k, v in record.items() if k not in ("t", "kind", "episode_id")}
                text = f"{kind}: {json.dumps(fields, default=str)[:500]}"
                level = rr.TextLogLevel.WARN if kind == "stop" else rr.TextLogLevel.DEBUG
                self._rec.log("episode", rr.TextLog(text, level=level))

    def on_images(self, step: int, images: dict[str, np.ndarray]) -> None:
        rr = self._rr
        with self._lock:
            if self._closed:
                return
            self._at(step, time.time())
            for name, rgb in images.items():
                if rgb is None or rgb.ndim != 3:
                    continue
                entity = f"world/cameras/{name}/image"
                self._rec.log(entity, rr.Image(np.ascontiguousarray(rgb)).compress(jpeg_quality=JPEG_QUALITY))
                self._rec.log(f"{entity}/detections", rr.Clear(recursive=False))  # Perceive's boxes follow

    def on_rollout_frames(self, frames: dict[str, np.ndarray]) -> None:
        rr = self._rr
        with self._lock:
            if self._closed:
                return
            started = time.time()
            for name, stream in frames.items():
                if stream is None or stream.ndim != 4:
                    continue
                for t in range(len(stream)):
                    self._rec.set_time("rollout_frame", sequence=t)
                    self._rec.log(f"vla/{name}", rr.Image(np.ascontiguousarray(stream[t])).compress(jpeg_quality=80))
            self._rec.disable_timeline("rollout_frame")
            self._at(self._step, started)

    def on_messages(self, step: int, messages: StepMessages) -> None:
        with self._lock:
            if self._closed:
                return
            self._at(step, time.time())
            if messages.observation is not None:
                self._log_observation(messages.observation)
            if messages.detections:
                self._log_detections(messages.detections, messages.observation)
            if messages.trajectory is not None:
                self._log_plan(step, messages.trajectory)

    def close(self) -> None:
        """Flush, write the footer and release the file (idempotent)."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            try:
                self._rec.flush(timeout_sec=FLUSH_TIMEOUT_S)
            finally:
                self._rec.disconnect()

    # -- helpers ------------------------------------------------------------------------------------

    def _at(self, step: int, wall_s: float) -> None:
        self._step = max(self._step, step)
        self._rec.set_time("step", sequence=step)
        self._rec.set_time("wall_time", timestamp=wall_s)

    def _log_observation(self, observation: Any) -> None:
        rr, robot = self._rr, observation.robot
        for name, q in zip(JOINT_NAMES, np.asarray(robot.joint_positions, dtype=float), strict=False):
            self._rec.log(f"robot/joints/{name}", rr.Scalars(float(q)))
        self._rec.log("robot/gripper_aperture_m", rr.Scalars(float(robot.gripper_aperture_m)))
        self._rec.log("world/robot/tcp", rr.Points3D([list(robot.ee_pose.position)], radii=0.01, labels=["tcp"]))
        for name, frame in observation.cameras.items():
            pose, k = frame.camera_to_base, frame.intrinsics
            w, x, y, z = pose.quaternion_wxyz
            self._rec.log(
                f"world/cameras/{name}",
                rr.Transform3D(translation=list(pose.position), quaternion=rr.Quaternion(xyzw=[x, y, z, w])),
                rr.Pinhole(
                    focal_length=[k.fx, k.fy],
                    principal_point=[k.cx, k.cy],
                    resolution=[k.width, k.height],
                    camera_xyz=rr.ViewCoordinates.RDF,  # the optical frame: x right, y down, z forward
                    image_plane_distance=0.1,
                ),
            )

    def _log_detections(self, detections: list[Any], observation: Any) -> None:
        rr = self._rr
        labels = [d.label for d in detections]
        centres = np.array([d.centroid_m for d in detections], dtype=np.float32)
        half = np.array([d.extents_m for d in detections], dtype=np.float32) / 2
        quats = [rr.Quaternion(xyzw=[q[1], q[2], q[3], q[0]]) for q in (d.orientation_wxyz for d in detections)]
        self._rec.log(
            "world/objects/boxes", rr.Boxes3D(centers=centres, half_sizes=half, quaternions=quats, labels=labels)
        )
        self._rec.log("world/objects/centroids", rr.Points3D(centres, radii=0.008, labels=labels))
        clouds = [np.asarray(d.points_m, dtype=np.float32) for d in detections if d.points_m is not None]
        clouds = [c for c in clouds if c.ndim == 2 and len(c)]
        if clouds:
            self._rec.log("world/objects/points", rr.Points3D(np.concatenate(clouds), radii=0.002))
        else:
            self._rec.log("world/objects/points", rr.Clear(recursive=False))
        cameras = set(observation.cameras) if observation is not None else set()
        cameras |= {cam for d in detections for cam in d.bboxes}
        for cam in sorted(cameras):
            boxes = [(d.label, d.bboxes[cam]) for d in detections if cam in d.bboxes]
            entity = f"world/cameras/{cam}/image/detections"
            if not boxes:
                self._rec.log(entity, rr.Clear(recursive=False))
                continue
            self._rec.log(
                entity,
                rr.Boxes2D(
                    array=[[b.x0, b.y0, b.x1, b.y1] for _, b in boxes],
                    array_format=rr.Box2DFormat.XYXY,
                    labels=[label for label, _ in boxes],
                ),
            )

    def _log_plan(self, step: int, trajectory: Any) -> None:
        """The executed TAMP trajectory's joint path: ``tamp/plan/jointN`` (rad), one row per waypoint, at
        ``step`` and on ``plan_time`` (the episode's trajectories laid end to end, seconds)."""
        rr = self._rr
        times = np.asarray(trajectory.times_s, dtype=float)
        positions = np.asarray(trajectory.positions_rad, dtype=float)
        if positions.ndim != 2 or not len(positions) or len(times) != len(positions):
            return
        every = max(1, int(np.ceil(len(positions) / PLAN_MAX_POINTS)))
        keep = np.unique(np.r_[np.arange(0, len(positions), every), len(positions) - 1])
        indexes = [
            rr.TimeColumn("step", sequence=np.full(len(keep), step)),
            rr.TimeColumn("plan_time", duration=self._plan_offset_s + times[keep] - times[0]),
        ]
        for j, name in enumerate(JOINT_NAMES[: positions.shape[1]]):
            self._rec.send_columns(
                f"tamp/plan/{name}", indexes=indexes, columns=rr.Scalars.columns(scalars=positions[keep, j])
            )
        self._plan_offset_s += float(times[-1] - times[0])


def _call_text(call: dict[str, Any]) -> str:
    args = ", ".join(f"{k}={v!r}" for k, v in (call.get("args") or {}).items())
    return f"{call.get('name', '?')}({args})"

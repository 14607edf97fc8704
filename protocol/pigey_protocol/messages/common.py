"""Types shared by several services: poses, robot state, camera frames, observations, failures.

Conventions (all services): lengths in metres, angles in radians, times in seconds, poses in
the robot base frame (x forward, y left, z up), quaternions as (w, x, y, z). Camera frames use
the OpenCV convention (x right, y down, z forward). Images are (H, W, 3) uint8 RGB; depth is
(H, W) float32 metres along the optical axis, 0 where unknown.
"""

from __future__ import annotations

import enum
from typing import Annotated, Literal

import msgspec
import numpy as np

from ..message import Array, Message

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
NonNegative = Annotated[float, msgspec.Meta(ge=0)]
Fraction = Annotated[float, msgspec.Meta(ge=0, le=1)]
Label = Annotated[str, msgspec.Meta(min_length=1, max_length=200)]

FR3_DOF = 7
STATE_DIM = FR3_DOF + 1  # a recorded step's state and action: 7 joints + the gripper
GRIPPER_OPEN_APERTURE_M = 0.085  # a Robotiq 2F-85 fully open: gripper position 0


class FailureCode(enum.StrEnum):
    """Why a robot action did not achieve its goal (a result, not an RPC error).

    Tool results carry these so a reasoner learns *why* a step failed.
    """

    UNKNOWN_LABEL = "unknown_label"
    NO_GRASP_FOUND = "no_grasp_found"
    IK_FAILED = "ik_failed"
    PLAN_FAILED = "plan_failed"
    UNREACHABLE = "unreachable"
    GRASP_EMPTY = "grasp_empty"
    NOT_HOLDING = "not_holding"
    COLLISION = "collision"
    TIMEOUT = "timeout"
    STEP_BUDGET_EXHAUSTED = "step_budget_exhausted"
    LIMIT_VIOLATION = "limit_violation"
    CANCELLED = "cancelled"
    BACKEND_ERROR = "backend_error"


class Pose(Message):
    """A rigid pose in the robot base frame."""

    position: Vec3  # metres
    quaternion_wxyz: Quat = (1.0, 0.0, 0.0, 0.0)


class RobotState(Message):
    """Proprioception of the arm and gripper at one instant."""

    joint_positions: Array((FR3_DOF,), "float64")  # (7,) radians
    joint_velocities: Array((FR3_DOF,), "float64")  # (7,) radians / second
    gripper_aperture_m: NonNegative  # distance between the finger pads
    gripper_closed: bool  # the last gripper command was "close"
    is_grasped: bool  # closed on an object, from the finger sensor (not vision)
    ee_pose: Pose  # tool centre point (between the finger pads)
    named_pose: str | None = None  # "home", "capture", "look_away" when resting at one
    time_s: NonNegative = 0.0  # robot clock
    # A simulated benchmark's robot base in its world frame (LIBERO mounts the base off the origin, and
    # policies trained there see world-frame TCP states); None on a real robot and our simulator.
    base_in_world: Pose | None = None

    @property
    def gripper_position(self) -> float:
        """DROID's gripper position: the closure of a 2F-85, 0 open (85 mm between the pads) ... 1 shut."""
        return float(np.clip(1.0 - self.gripper_aperture_m / GRIPPER_OPEN_APERTURE_M, 0.0, 1.0))

    def step_state(self) -> np.ndarray:
        """(8,) float64: the 7 joint positions (rad) and :attr:`gripper_position`, a recorded step's state."""
        return np.append(np.asarray(self.joint_positions, dtype=np.float64), self.gripper_position)


class CameraIntrinsics(Message):
    """Pinhole intrinsics in pixels."""

    width: Annotated[int, msgspec.Meta(gt=0)]
    height: Annotated[int, msgspec.Meta(gt=0)]
    fx: float
    fy: float
    cx: float
    cy: float


class CameraFrame(Message):
    """One camera's image at one instant, with the parameters needed to back-project it."""

    rgb: Array((None, None, 3), "uint8")  # (H, W, 3)
    depth: Array((None, None), "float32") | None = None  # (H, W) metres, 0 = unknown
    intrinsics: CameraIntrinsics
    camera_to_base: Pose  # extrinsics: the camera's optical frame in the robot base frame
    time_s: NonNegative = 0.0
    # Simulator only: (H, W) instance ids per pixel (see Observation.segments), -1 = no object.
    segmentation: Array((None, None), "int32") | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        h, w = self.rgb.shape[:2]
        if (w, h) != (self.intrinsics.width, self.intrinsics.height):
            raise ValueError(f"rgb is {w}x{h} but intrinsics say {self.intrinsics.width}x{self.intrinsics.height}")
        if self.depth is not None and self.depth.shape != (h, w):
            raise ValueError(f"depth shape {self.depth.shape} differs from rgb {(h, w)}")
        if self.segmentation is not None and self.segmentation.shape != (h, w):
            raise ValueError(f"segmentation shape {self.segmentation.shape} differs from rgb {(h, w)}")

    @classmethod
    def example(cls) -> CameraFrame:
        h, w = 4, 6
        return cls(
            rgb=np.full((h, w, 3), 128, np.uint8),
            depth=np.full((h, w), 0.75, np.float32),
            intrinsics=CameraIntrinsics(width=w, height=h, fx=5.0, fy=5.0, cx=3.0, cy=2.0),
            camera_to_base=Pose(position=(0.1, -0.4, 0.6), quaternion_wxyz=(0.0, 1.0, 0.0, 0.0)),
            time_s=1.25,
        )


class Segment(Message):
    """One instance of the simulator's segmentation channel: its id in the masks and its label.

    This is what a simulated instance-segmentation sensor reports (the scene's object label),
    not ground-truth state: no poses, no scene ids.
    """

    segment_id: Annotated[int, msgspec.Meta(ge=0)]
    label: Label


class Observation(Message):
    """What the robot senses: named camera frames and robot state.

    In simulation an observe may also carry the segmentation channel: per-camera instance masks
    (``CameraFrame.segmentation``) and ``segments`` naming their ids. Real robots have neither.
    """

    cameras: dict[str, CameraFrame]  # e.g. "exterior_1", "exterior_2", "wrist"
    robot: RobotState
    segments: list[Segment] = []

    def without_segmentation(self) -> Observation:
        """The same observation with the simulator's segmentation channel removed."""
        frames = {n: msgspec.structs.replace(f, segmentation=None) for n, f in self.cameras.items()}
        return msgspec.structs.replace(self, cameras=frames, segments=[])


class Trajectory(Message):
    """A time-stamped joint trajectory."""

    times_s: Array((None,), "float64")  # (N,) seconds from the start, increasing
    positions_rad: Array((None, FR3_DOF), "float64")  # (N, 7)

    def __post_init__(self) -> None:
        super().__post_init__()
        if len(self.times_s) != len(self.positions_rad):
            raise ValueError(f"times_s has {len(self.times_s)} entries, positions_rad has {len(self.positions_rad)}")


StepActionSpace = Literal["joint_position", "joint_velocity", "cartesian_velocity"]


class RecordRequest(Message):
    """Ask a motion to record its steps (a :class:`StepLog`), for datasets and the trace video.

    Continuous motions (trajectories, named moves, holds) are sampled every ``1 / hz`` s of robot
    time; VLA rollouts record every control step (their own rate). Images are those of ``cameras``
    the robot has (None = every camera; others are skipped, so one request fits the simulator,
    LIBERO and a real arm) at ``1 / downscale`` of their resolution, without depth.
    """

    cameras: list[str] | None = None
    hz: Annotated[float, msgspec.Meta(gt=0, le=100)] = 15.0
    downscale: Annotated[int, msgspec.Meta(ge=1, le=8)] = 2


class StepLog(Message):
    """Per-step observations of one motion and the command that followed each.

    Row ``t``: the robot state and images observed at ``times_s[t]`` (robot clock, s) and the
    command sent right after that observation. ``action_space``: ``joint_position`` (a TAMP
    motion: the 7 target joint positions in rad, and the gripper command 0 open / 1 closed),
    ``joint_velocity`` or ``cartesian_velocity`` (a VLA rollout: the (8,) action robot_bridge
    applied, velocities in [-1, 1] and the gripper position 0 ... 1; cartesian: 6 + a pad).
    """

    times_s: Array((None,), "float64")  # (T,) seconds, robot clock
    state: Array((None, STATE_DIM), "float64")  # (T, 8): joint positions (rad) + gripper position (0 open ... 1 closed)
    action: Array((None, STATE_DIM), "float64")  # (T, 8): the command after each observation (see action_space)
    action_space: StepActionSpace
    images: dict[str, Array((None, None, None, 3), "uint8")] = {}  # camera -> (T, H, W, 3) RGB

    def __post_init__(self) -> None:
        super().__post_init__()
        n = len(self.times_s)
        if len(self.state) != n or len(self.action) != n:
            raise ValueError(f"a step log has {n} times, {len(self.state)} states and {len(self.action)} actions")
        for name, frames in self.images.items():
            if len(frames) != n:
                raise ValueError(f"a step log has {n} steps but {len(frames)} {name!r} images")

    def __len__(self) -> int:
        return len(self.times_s)

    @staticmethod
    def concatenate(logs: list[StepLog]) -> StepLog | None:
        """One log of ``logs`` in order (None when empty); the action spaces must agree, images keep
        the cameras every log has (each camera's frames must share one size)."""
        logs = [log for log in logs if len(log)]
        if not logs:
            return None
        spaces = {log.action_space for log in logs}
        if len(spaces) > 1:
            raise ValueError(f"cannot join step logs of different action spaces: {sorted(spaces)}")
        cameras = set.intersection(*(set(log.images) for log in logs))
        return StepLog(
            times_s=np.concatenate([log.times_s for log in logs]),
            state=np.concatenate([log.state for log in logs]),
            action=np.concatenate([log.action for log in logs]),
            action_space=logs[0].action_space,
            images={name: np.concatenate([log.images[name] for log in logs]) for name in sorted(cameras)},
        )


class Empty(Message):
    """A request or reply with no fields."""


class CancelReply(Message):
    """Answer to a cancel/stop request."""

    was_running: bool  # something was running and has been told to stop


class HealthReply(Message):
    """Liveness of one service, answered by the shared runtime."""

    service: str
    namespace: str
    backend: str  # which implementation serves, e.g. "mujoco", "placeholder"
    version: str
    pid: int
    uptime_s: NonNegative
    ready: bool  # the core is built and accepts work
    methods: list[str]  # methods this build implements (others answer `unavailable`)
    transports: list[str]  # where it listens, e.g. "zenoh:pigey/default/tamp/*", "jsonl:127.0.0.1:7611"
    busy: bool = False  # a request is running on the worker
    queued: int = 0  # requests waiting for the worker
    stats: dict[str, float] = {}  # service counters, e.g. robot_bridge stops_received, last_stop_unix_s

"""Types shared by several services: poses, robot state, camera frames, observations, failures.

Conventions (all services): lengths in metres, angles in radians, times in seconds, poses in
the robot base frame (x forward, y left, z up), quaternions as (w, x, y, z). Camera frames use
the OpenCV convention (x right, y down, z forward). Images are (H, W, 3) uint8 RGB; depth is
(H, W) float32 metres along the optical axis, 0 where unknown.
"""

from __future__ import annotations

import enum
from typing import Annotated

import msgspec
import numpy as np

from ..message import Array, Message

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
NonNegative = Annotated[float, msgspec.Meta(ge=0)]
Fraction = Annotated[float, msgspec.Meta(ge=0, le=1)]
Label = Annotated[str, msgspec.Meta(min_length=1, max_length=200)]

FR3_DOF = 7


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

"""robot_bridge: the robot or simulator. Observations, motion, gripper, scene reset.

Every motion command is checked against joint, velocity and workspace limits before anything
moves; a violation is answered with a ``refused`` error naming the limit. Motion runs under a
*lease* (``acquire_lease`` / ``renew_lease`` / ``release_lease``, docs/motion_lease.md): motion
commands carry its ``lease_id``; once renewals stop for ``ttl_s`` (0.5 s) the bridge stops the
arm and refuses motion under that id. ``stop`` never needs a lease. Methods whose name
starts with ``sim_`` exist only in simulation (segmentation, ground truth): they are for the
perception sim backend and the evaluation harness, never for the orchestrator.
"""

from __future__ import annotations

from typing import Annotated, Literal

import msgspec

from ..message import Array, Message
from .common import (
    FR3_DOF,
    CameraIntrinsics,
    NonNegative,
    Observation,
    Pose,
    RecordRequest,
    RobotState,
    StepLog,
    Trajectory,
)

NamedPose = Literal["home", "capture", "look_away"]
ActionSpace = Literal["joint_velocity", "cartesian_velocity"]
LeaseId = Annotated[str, msgspec.Meta(min_length=1, max_length=64)]


class ResetRequest(Message):
    """Reset the world to a scene. Give a scene name (``pigey scenes``) or a task/scene YAML text."""

    scene: str | None = None  # a built-in scene name
    scene_yaml: str | None = None  # a task file or scene, as YAML text
    seed: Annotated[int, msgspec.Meta(ge=0)] = 0  # pose randomisation and perturbation seed
    lease_id: LeaseId | None = None  # the motion lease, when one is held (a reset moves the world)

    def __post_init__(self) -> None:
        super().__post_init__()
        if (self.scene is None) == (self.scene_yaml is None):
            raise ValueError("give exactly one of `scene` (a scene name) or `scene_yaml` (YAML text)")

    @classmethod
    def example(cls) -> ResetRequest:
        return cls(scene="tabletop", seed=3)


class ResetReply(Message):
    scene: str  # the scene's name
    seed: int
    object_count: int
    observation: Observation


class ObserveRequest(Message):
    cameras: list[str] | None = None  # None = every camera
    depth: bool = True  # include depth images
    segmentation: bool = False  # include the simulator's segmentation channel (simulator only)


class ExecuteTrajectoryRequest(Message):
    """Follow a joint trajectory; positions are interpolated between the time stamps."""

    trajectory: Trajectory
    gripper: Literal["open", "close"] | None = None  # gripper command at the end, if any
    lease_id: LeaseId | None = None  # the motion lease this runs under (acquire_lease)
    record: RecordRequest | None = None  # record the motion's steps (states, commands, images) into the reply


class MotionReply(Message):
    """Outcome of a motion: where the robot ended and whether it was stopped early."""

    completed: bool  # False when stopped (stop request) or halted by contact
    stopped_reason: str | None = None
    elapsed_s: NonNegative
    state: RobotState
    recorded: StepLog | None = None  # with the request's ``record``: the motion's recorded steps


class StepActionRequest(Message):
    """One DROID-style control step (15 Hz): velocities in [-1, 1] plus a gripper position."""

    action: Array((FR3_DOF + 1,), "float32", "float64")  # 7 joint or 6(+pad) cartesian velocities + gripper
    action_space: ActionSpace = "joint_velocity"
    observe: bool = False  # include a fresh observation in the reply
    cameras: list[str] | None = None  # with observe: which cameras (None = all)
    depth: bool = True  # with observe: include depth images (a rollout recording frames needs none)
    lease_id: LeaseId | None = None  # the motion lease this runs under (acquire_lease)


class StepActionReply(Message):
    applied_action: Array((FR3_DOF + 1,), "float64")  # the action actually sent, after clipping
    state: RobotState
    observation: Observation | None = None


class GripperRequest(Message):
    position: Annotated[float, msgspec.Meta(ge=0, le=1)]  # 0 = fully open ... 1 = fully closed
    wait: bool = True  # return once the fingers have settled
    lease_id: LeaseId | None = None  # the motion lease this runs under (acquire_lease)
    record: RecordRequest | None = None  # record the step that commands the gripper (one row)


class GripperReply(Message):
    state: RobotState
    recorded: StepLog | None = None  # with the request's ``record``


class MoveToNamedRequest(Message):
    pose: NamedPose
    lease_id: LeaseId | None = None  # the motion lease this runs under (acquire_lease)
    record: RecordRequest | None = None  # record the motion's steps (states, commands, images) into the reply


class HoldRequest(Message):
    """Hold the current pose for ``seconds`` (the world goes on: in simulation, time passes)."""

    seconds: Annotated[float, msgspec.Meta(ge=0, le=600)]
    lease_id: LeaseId | None = None  # the motion lease this runs under (acquire_lease)
    record: RecordRequest | None = None  # record the motion's steps (states, commands, images) into the reply


class CameraInfoReply(Message):
    intrinsics: dict[str, CameraIntrinsics]
    camera_to_base: dict[str, Pose]  # for fixed cameras; the wrist camera's moves with the arm


class LimitsReply(Message):
    """The limits the bridge enforces on every command."""

    joint_lower_rad: Array((FR3_DOF,), "float64")
    joint_upper_rad: Array((FR3_DOF,), "float64")
    joint_velocity_max_rad_s: Array((FR3_DOF,), "float64")
    workspace_min_m: tuple[float, float, float]  # TCP box in the base frame
    workspace_max_m: tuple[float, float, float]
    control_hz: float
    cartesian_step_m_s: float = 0.2  # TCP speed a linear cartesian step action of 1.0 commands
    # (7,) finite-difference limits over a trajectory's waypoints (rad/s^2, rad/s^3); None: not enforced
    joint_acceleration_max_rad_s2: Array((FR3_DOF,), "float64") | None = None
    joint_jerk_max_rad_s3: Array((FR3_DOF,), "float64") | None = None


class AcquireLeaseRequest(Message):
    """Ask for the exclusive motion lease; ``busy`` while another holder's lease is valid."""

    holder: Annotated[str, msgspec.Meta(min_length=1, max_length=200)]  # who drives, e.g. "orchestrator/<episode>"

    @classmethod
    def example(cls) -> AcquireLeaseRequest:
        return cls(holder="example")


class LeaseRequest(Message):
    """Renew or release the lease ``lease_id``."""

    lease_id: LeaseId

    @classmethod
    def example(cls) -> LeaseRequest:
        return cls(lease_id="0" * 32)


class LeaseReply(Message):
    lease_id: str
    holder: str
    ttl_s: float  # the lease lapses this long after its last renewal: renew every ttl_s / 5 or so
    remaining_s: NonNegative  # until it lapses, as of this reply


class RobotStatusReply(Message):
    """Answered at once, even while a motion runs (``health`` says whether the worker is busy)."""

    moving: bool  # a motion command is running
    joint_positions: Array((FR3_DOF,), "float64")  # (7,) radians, as of the last control poll
    lease_holder: str | None = None  # who holds the motion lease now
    lease_remaining_s: NonNegative = 0.0
    lease_required: bool  # motion without a lease is refused
    lease_lapses: int  # leases that lapsed (the arm was stopped) since start-up
    stops_received: int  # stop requests since start-up
    last_stop_unix_s: float | None = None  # wall-clock time (time.time()) of the latest stop request


# --- simulator-only -------------------------------------------------------------------------


class SegmentationRequest(Message):
    cameras: list[str] | None = None


class SegmentedObject(Message):
    segment_id: int  # value in the segmentation image
    object_id: str  # the scene's object id
    label: str  # the scene's label for it


class SegmentationReply(Message):
    masks: dict[str, Array((None, None), "int32")]  # camera -> (H, W) segment ids, -1 = none
    objects: list[SegmentedObject]


class ObjectState(Message):
    object_id: str
    kind: str
    label: str
    pose: Pose
    extents_m: tuple[float, float, float]  # axis-aligned in the object frame
    colour: str | None = None
    size: str | None = None


class SimEvent(Message):
    """Something recorded during the episode (contacts, releases, perturbations fired)."""

    time_s: float
    kind: str
    objects: list[str]
    detail: str = ""


class SimStateReply(Message):
    time_s: float
    objects: list[ObjectState]  # objects removed by a perturbation are not listed
    grasped_object: str | None
    events: list[SimEvent]


class EvaluateRequest(Message):
    """A success predicate (task-file syntax, e.g. ``in(cup, basket)``) over the episode so far."""

    predicate: Annotated[str, msgspec.Meta(min_length=1, max_length=10_000)]

    @classmethod
    def example(cls) -> EvaluateRequest:
        return cls(predicate="true")


class EvaluateReply(Message):
    holds: bool
    snapshots: int  # world snapshots the predicate was evaluated over (initial, each release, now)


class LiberoTaskReply(Message):
    """The LIBERO task a ``libero`` bridge was last reset to (the benchmark's own specification)."""

    scene: str  # "<suite>/<task index>", e.g. "libero_object_swap/3"
    suite: str
    task_index: int
    instruction: str  # the task's instruction: its BDDL file's `:language`, which its goal checks
    horizon: int  # openpi's standard control-step horizon for the suite (20 Hz)
    init_index: int  # which official initial state the reset used (its seed)
    init_states: int  # how many the task has
    listed_instruction: str = ""  # the suite's task-list wording (from the file name; stale in *_task suites)


class LiberoSuccessReply(Message):
    """LIBERO's own ``check_success`` (the task's BDDL goal) on the current simulator state."""

    success: bool
    scene: str
    init_index: int

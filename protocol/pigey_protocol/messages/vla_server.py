"""vla_server: a language-conditioned visuomotor policy (``infer``) and server-side rollouts.

``infer`` mirrors the openpi policy server (one observation in, one action chunk out);
``rollout`` runs the whole closed loop on the server against robot_bridge.
"""

from __future__ import annotations

from typing import Annotated

import msgspec

from ..message import Array, Message
from .common import FailureCode, NonNegative, Observation, RecordRequest, StepLog

Prompt = Annotated[str, msgspec.Meta(min_length=1, max_length=2000)]


class InferRequest(Message):
    """One policy query, DROID-style."""

    images: dict[str, Array((None, None, 3), "uint8")]  # e.g. "exterior_image_1_left", "wrist_image_left"
    joint_position: Array((7,), "float32", "float64")
    gripper_position: Array((1,), "float32", "float64")  # 0 open ... 1 closed
    prompt: Prompt
    # Optional: the full robot_bridge observation (depth, camera parameters and, in simulation, the
    # segmentation channel) for policies that localise objects in 3-D, such as the scripted one.
    observation: Observation | None = None


class InferReply(Message):
    actions: Array((None, None), "float32", "float64")  # (chunk, action_dim), e.g. (15, 8)
    server_timing: dict[str, float] = {}  # "infer_ms", ...


class RolloutRequest(Message):
    """Run the policy on ``subgoal`` for up to ``max_steps`` control steps."""

    subgoal: Prompt
    max_steps: Annotated[int, msgspec.Meta(ge=1, le=10_000)] = 300
    open_loop_horizon: Annotated[int, msgspec.Meta(ge=1, le=100)] = 8  # re-query every H steps
    record_frames: bool = False  # frames of the policy's cameras, half resolution, every frame_stride steps
    frame_stride: Annotated[int, msgspec.Meta(ge=1, le=1000)] = 1
    lease_id: Annotated[str, msgspec.Meta(min_length=1, max_length=64)] | None = None  # robot_bridge's motion lease
    # Record every control step (the observation before each action, and the action) into
    # RolloutReply.recorded; ``record.hz`` is ignored (a rollout records at its control rate).
    record: RecordRequest | None = None


class RolloutReply(Message):
    steps: int
    failure: FailureCode | None = None  # e.g. step_budget_exhausted, cancelled; None: the policy said done
    detail: str = ""  # a deterministic annotation of how the rollout ended (for the reasoner)
    elapsed_s: NonNegative  # wall-clock seconds (simulated time is steps / control_hz)
    observation: Observation  # after the rollout (depth, no segmentation channel)
    frames: dict[str, Array((None, None, None, 3), "uint8")] = {}  # camera -> (T, H, W, 3)
    recorded: StepLog | None = None  # with the request's ``record``: one row per control step


class PolicyMetadata(Message):
    backend: str  # "scripted", "openpi", "torch"
    action_dim: int
    chunk_size: int
    control_hz: float
    image_size: tuple[int, int]  # (height, width) the policy expects
    extra: dict[str, str] = {}

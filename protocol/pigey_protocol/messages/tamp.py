"""tamp: Pick / DropAbove / Release / GoHome / LookAway / LookBack, executed on robot_bridge.

Each action answers an :class:`ActionResult` with a typed :class:`FailureCode` when it did not
achieve its goal. Pick and DropAbove are separate calls so the caller can verify in between.
"""

from __future__ import annotations

from typing import Annotated

import msgspec

from ..message import Array, Message
from .common import FailureCode, Label, NonNegative, RecordRequest, StepLog, Trajectory
from .perception import Detection

WaitSeconds = Annotated[float, msgspec.Meta(ge=0, le=600)]
LeaseId = Annotated[str, msgspec.Meta(min_length=1, max_length=64)]  # robot_bridge's motion lease


class MotionRequest(Message):
    """An action with no arguments (Release, GoHome), run under the caller's motion lease."""

    lease_id: LeaseId | None = None
    record: RecordRequest | None = None  # record every motion's steps into ActionResult.recorded


class PickRequest(Message):
    """Grasp the object ``label`` (an exact label from the latest Perceive) and lift it."""

    label: Label
    detections: list[Detection] | None = None  # the scene to plan against; None = perceive now
    lease_id: LeaseId | None = None  # robot_bridge's motion lease: passed on with every motion
    record: RecordRequest | None = None  # record every motion's steps into ActionResult.recorded


class DropAboveRequest(Message):
    """Place the held object.

    RELATIVE mode: ``target_label`` (+ optional ``dx_m``, ``dy_m``) drops above that object's
    centroid plus the offset. ABSOLUTE mode: all of ``abs_x``, ``abs_y``, ``abs_z`` (metres, base
    frame); ``target_label`` is then ignored.
    """

    target_label: Label | None = None
    dx_m: float = 0.0
    dy_m: float = 0.0
    abs_x: float | None = None
    abs_y: float | None = None
    abs_z: float | None = None
    detections: list[Detection] | None = None
    lease_id: LeaseId | None = None  # robot_bridge's motion lease: passed on with every motion
    record: RecordRequest | None = None  # record every motion's steps into ActionResult.recorded

    def __post_init__(self) -> None:
        super().__post_init__()
        given = [v is not None for v in (self.abs_x, self.abs_y, self.abs_z)]
        if any(given) and not all(given):
            raise ValueError("absolute mode needs all of abs_x, abs_y, abs_z")
        if not any(given) and self.target_label is None:
            raise ValueError("give target_label (relative mode) or abs_x, abs_y, abs_z (absolute mode)")

    @property
    def absolute(self) -> bool:
        return self.abs_x is not None


class LookAwayRequest(Message):
    wait_s: WaitSeconds = 0.0
    lease_id: LeaseId | None = None
    record: RecordRequest | None = None  # record every motion's steps into ActionResult.recorded


class LookBackRequest(Message):
    verify_only: bool = False  # True: stay turned away, return an exterior image after wait_s
    wait_s: WaitSeconds = 0.0
    lease_id: LeaseId | None = None
    record: RecordRequest | None = None  # record every motion's steps into ActionResult.recorded


class ActionResult(Message):
    """Outcome of one TAMP action."""

    success: bool
    failure: FailureCode | None = None
    message: str = ""
    is_grasped: bool
    gripper_width_m: NonNegative
    elapsed_s: NonNegative
    images_before: dict[str, Array((None, None, 3), "uint8")] = {}
    images_after: dict[str, Array((None, None, 3), "uint8")] = {}
    trajectory: Trajectory | None = None
    recorded: StepLog | None = None  # with the request's ``record``: every motion's recorded steps, in order

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.success and self.failure is not None:
            raise ValueError("a successful result carries no failure code")
        if not self.success and self.failure is None:
            raise ValueError("a failed result needs a failure code")

    @classmethod
    def example(cls) -> ActionResult:
        from ..message import example_value

        return cls(
            success=False,
            failure=FailureCode.GRASP_EMPTY,
            message="fingers closed on nothing",
            is_grasped=False,
            gripper_width_m=0.001,
            elapsed_s=2.5,
            images_before={"wrist": example_value(Array((4, 4, 3), "uint8"))},
            trajectory=example_value(Trajectory),
        )

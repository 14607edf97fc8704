"""The services and their methods: name, request type, reply type, and how each is served.

This is the single registry of what may be called. Clients call ``MethodSpec`` objects
(``client.call(tamp.PICK, PickRequest(label="cup"))``), servers dispatch on them, and the
contract tests iterate over them.
"""

from __future__ import annotations

import dataclasses
import difflib
from typing import Generic, TypeVar

from .errors import NotFound
from .message import Message
from .messages import perception as perc
from .messages import robot_bridge as rb
from .messages import tamp as tp
from .messages import vla_server as vla
from .messages.common import CancelReply, Empty, HealthReply, Observation

Req = TypeVar("Req", bound=Message)
Rep = TypeVar("Rep", bound=Message)


@dataclasses.dataclass(frozen=True)
class MethodSpec(Generic[Req, Rep]):
    """One RPC method.

    ``concurrent`` methods (stop, cancel, health) are answered on the transport thread at once,
    even while the worker runs a long request, so they must be thread-safe and quick.
    ``simulator_only`` methods expose simulator ground truth and exist only in simulation.
    ``timeout_s`` is the default client deadline in seconds.
    """

    name: str
    request: type[Req]
    reply: type[Rep]
    doc: str
    timeout_s: float = 10.0
    concurrent: bool = False
    simulator_only: bool = False


@dataclasses.dataclass(frozen=True)
class ServiceSpec:
    name: str
    doc: str
    methods: tuple[MethodSpec, ...]

    def __post_init__(self) -> None:
        names = [m.name for m in self.methods]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate method names in service {self.name}: {names}")

    def method(self, name: str) -> MethodSpec:
        for m in self.methods:
            if m.name == name:
                return m
        raise NotFound(_unknown(f"method {name!r} of service {self.name}", name, [m.name for m in self.methods]))

    def has(self, name: str) -> bool:
        return any(m.name == name for m in self.methods)


def _unknown(what: str, name: str, known: list[str]) -> str:
    close = difflib.get_close_matches(name, known, n=1)
    hint = f" Did you mean {close[0]!r}?" if close else ""
    return f"unknown {what}.{hint} Known: {', '.join(sorted(known))}"


HEALTH = MethodSpec("health", Empty, HealthReply, "Liveness, backend and implemented methods.", 5.0, concurrent=True)


def _service(name: str, doc: str, *methods: MethodSpec) -> ServiceSpec:
    return ServiceSpec(name, doc, (HEALTH, *methods))


# --- robot_bridge -----------------------------------------------------------------------------
class robot_bridge:
    RESET = MethodSpec("reset", rb.ResetRequest, rb.ResetReply, "Reset the world to a scene (seeded).", 60.0)
    OBSERVE = MethodSpec("observe", rb.ObserveRequest, Observation, "Camera frames and robot state.", 10.0)
    EXECUTE_TRAJECTORY = MethodSpec(
        "execute_trajectory", rb.ExecuteTrajectoryRequest, rb.MotionReply, "Follow a joint trajectory.", 120.0
    )
    STEP_ACTION = MethodSpec("step_action", rb.StepActionRequest, rb.StepActionReply, "One 15 Hz DROID action.", 10.0)
    GRIPPER = MethodSpec("gripper", rb.GripperRequest, rb.GripperReply, "Open or close the gripper.", 10.0)
    MOVE_TO_NAMED = MethodSpec(
        "move_to_named", rb.MoveToNamedRequest, rb.MotionReply, "Move to home, capture or look_away.", 60.0
    )
    HOLD = MethodSpec("hold", rb.HoldRequest, rb.MotionReply, "Hold the current pose for a while.", 660.0)
    STOP = MethodSpec("stop", Empty, CancelReply, "Stop the arm now; cancels any running motion.", 5.0, concurrent=True)
    ACQUIRE_LEASE = MethodSpec(
        "acquire_lease", rb.AcquireLeaseRequest, rb.LeaseReply, "Take the exclusive motion lease.", 5.0, concurrent=True
    )
    RENEW_LEASE = MethodSpec(
        "renew_lease", rb.LeaseRequest, rb.LeaseReply, "Renew the motion lease (deadman).", 1.0, concurrent=True
    )
    RELEASE_LEASE = MethodSpec(
        "release_lease", rb.LeaseRequest, Empty, "Give the motion lease back.", 5.0, concurrent=True
    )
    STATUS = MethodSpec(
        "status", Empty, rb.RobotStatusReply, "Motion, lease and stop status, even mid-motion.", 5.0, concurrent=True
    )
    CAMERA_INFO = MethodSpec("camera_info", Empty, rb.CameraInfoReply, "Camera intrinsics and extrinsics.", 5.0)
    LIMITS = MethodSpec("limits", Empty, rb.LimitsReply, "Joint, velocity and workspace limits enforced.", 5.0)
    SIM_SEGMENTATION = MethodSpec(
        "sim_segmentation",
        rb.SegmentationRequest,
        rb.SegmentationReply,
        "Instance masks (simulator only).",
        10.0,
        simulator_only=True,
    )
    SIM_STATE = MethodSpec(
        "sim_state",
        Empty,
        rb.SimStateReply,
        "Ground-truth objects and events (simulator only).",
        10.0,
        simulator_only=True,
    )
    SIM_EVALUATE = MethodSpec(
        "sim_evaluate",
        rb.EvaluateRequest,
        rb.EvaluateReply,
        "Evaluate a success predicate on ground truth (simulator only).",
        10.0,
        simulator_only=True,
    )
    LIBERO_TASK = MethodSpec(
        "libero_task",
        Empty,
        rb.LiberoTaskReply,
        "The LIBERO task reset to (libero backend only).",
        5.0,
        simulator_only=True,
    )
    LIBERO_SUCCESS = MethodSpec(
        "libero_success",
        Empty,
        rb.LiberoSuccessReply,
        "LIBERO's own success check (libero backend only).",
        10.0,
        simulator_only=True,
    )
    SPEC = _service(
        "robot_bridge",
        "The robot or simulator.",
        RESET,
        OBSERVE,
        EXECUTE_TRAJECTORY,
        STEP_ACTION,
        GRIPPER,
        MOVE_TO_NAMED,
        HOLD,
        STOP,
        ACQUIRE_LEASE,
        RENEW_LEASE,
        RELEASE_LEASE,
        STATUS,
        CAMERA_INFO,
        LIMITS,
        SIM_SEGMENTATION,
        SIM_STATE,
        SIM_EVALUATE,
        LIBERO_TASK,
        LIBERO_SUCCESS,
    )


# --- perception -------------------------------------------------------------------------------
class perception:
    PERCEIVE = MethodSpec("perceive", perc.PerceiveRequest, perc.PerceiveReply, "Labelled 3-D detections.", 30.0)
    VERIFY_CANDIDATE = MethodSpec(
        "verify_candidate",
        perc.VerifyCandidateRequest,
        perc.VerifyCandidateReply,
        "Does an object match a query.",
        30.0,
    )
    SPEC = _service("perception", "Observations to labelled objects with geometry.", PERCEIVE, VERIFY_CANDIDATE)


# --- tamp -------------------------------------------------------------------------------------
class tamp:
    PICK = MethodSpec("pick", tp.PickRequest, tp.ActionResult, "Grasp a detected object and lift it.", 180.0)
    DROP_ABOVE = MethodSpec("drop_above", tp.DropAboveRequest, tp.ActionResult, "Place the held object.", 180.0)
    RELEASE = MethodSpec("release", tp.MotionRequest, tp.ActionResult, "Open the gripper unconditionally.", 30.0)
    GO_HOME = MethodSpec("go_home", tp.MotionRequest, tp.ActionResult, "Return to the home pose.", 120.0)
    LOOK_AWAY = MethodSpec("look_away", tp.LookAwayRequest, tp.ActionResult, "Turn the wrist camera away.", 720.0)
    LOOK_BACK = MethodSpec("look_back", tp.LookBackRequest, tp.ActionResult, "Poll or return from look-away.", 720.0)
    CANCEL = MethodSpec(
        "cancel", Empty, CancelReply, "Abort the running action and stop the arm.", 5.0, concurrent=True
    )
    SPEC = _service(
        "tamp",
        "Grasp synthesis, IK and collision-free planning.",
        PICK,
        DROP_ABOVE,
        RELEASE,
        GO_HOME,
        LOOK_AWAY,
        LOOK_BACK,
        CANCEL,
    )


# --- vla_server -------------------------------------------------------------------------------
class vla_server:
    INFER = MethodSpec("infer", vla.InferRequest, vla.InferReply, "One action chunk for one observation.", 30.0)
    ROLLOUT = MethodSpec("rollout", vla.RolloutRequest, vla.RolloutReply, "Closed-loop rollout of a subgoal.", 1800.0)
    RESET = MethodSpec("reset", Empty, Empty, "Reset the policy's internal state.", 10.0)
    METADATA = MethodSpec("metadata", Empty, vla.PolicyMetadata, "Policy metadata.", 5.0)
    CANCEL = MethodSpec("cancel", Empty, CancelReply, "Stop a running rollout.", 5.0, concurrent=True)
    SPEC = _service("vla_server", "Language-conditioned visuomotor policy.", INFER, ROLLOUT, RESET, METADATA, CANCEL)


# --- orchestrator -----------------------------------------------------------------------------
class orchestrator:
    # Episodes are driven over HTTP (DESIGN.md section 4); over zenoh the orchestrator reports health.
    SPEC = _service("orchestrator", "The agent loop, reasoners, traces and HTTP API.")


SERVICES: dict[str, ServiceSpec] = {
    spec.name: spec for spec in (robot_bridge.SPEC, perception.SPEC, tamp.SPEC, vla_server.SPEC, orchestrator.SPEC)
}


def service_spec(name: str) -> ServiceSpec:
    """Look up a service by name, with a did-you-mean on typos."""
    try:
        return SERVICES[name]
    except KeyError:
        raise NotFound(_unknown("service", name, list(SERVICES))) from None

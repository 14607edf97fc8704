"""Runs one validated tool call on the backends and turns the reply into a :class:`ToolResult`.

Failures the reasoner can act on (an unreachable object, an empty grasp, a label TAMP does not
know) come back as results with a typed failure. A backend that is gone or too slow raises
:class:`BackendDown`: the episode cannot go on and ends with status ``error``.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from pigey_protocol.errors import BadRequest, Cancelled, NotFound, Refused, RpcError
from pigey_protocol.messages import tamp as tp
from pigey_protocol.messages.common import Observation, StepLog

from .backends import Backends
from .errors import OrchestratorError
from .memory import EpisodeMemory
from .tools import ToolCall, ToolResult
from .trace import StepMessages

DEFAULT_ROLLOUT_STEPS = 300
HELD_NEAR_GRIPPER_M = 0.12  # a detection this close to the tool centre point while grasped is the held object
EXTERIOR = "exterior_1"
WRIST = "wrist"


class BackendDown(OrchestratorError):
    """A backend service is unavailable, timed out or failed internally."""


def robot_state_json(observation: Observation) -> dict[str, Any]:
    r = observation.robot
    return {
        "ee_position_m": [round(float(v), 4) for v in r.ee_pose.position],
        "gripper_aperture_m": round(float(r.gripper_aperture_m), 4),
        "is_grasped": bool(r.is_grasped),
        "named_pose": r.named_pose,
    }


def detection_json(d) -> dict[str, Any]:
    return {
        "label": d.label,
        "centroid_m": [round(float(v), 4) for v in d.centroid_m],
        "extents_m": [round(float(v), 4) for v in d.extents_m],
        "orientation_wxyz": [round(float(v), 4) for v in d.orientation_wxyz],
        "colour": d.colour,
        "visible_fraction": round(float(d.visible_fraction), 3),
    }


def images_of(observation: Observation) -> dict[str, np.ndarray]:
    return {name: frame.rgb for name, frame in observation.cameras.items()}


class ToolExecutor:
    def __init__(self, backends: Backends, memory: EpisodeMemory, rollout_steps: int = DEFAULT_ROLLOUT_STEPS) -> None:
        self.backends = backends
        self.memory = memory
        self.rollout_steps = rollout_steps
        self.latest_detections: list = []  # Detection messages of the newest Perceive
        self.rollout_frames: dict[str, np.ndarray] = {}  # frames of the newest VLARollout (for the video)
        self.messages = StepMessages()  # the typed replies of the newest call (for trace sinks)
        self.last_steps: StepLog | None = None  # the steps the newest tool call's motion recorded (None: none)

    def run(self, call: ToolCall, step: int) -> ToolResult:
        t0 = time.monotonic()
        self.messages = StepMessages()
        self.last_steps = None
        handler = getattr(self, f"_{call.name.lower()}")
        try:
            result = handler(call, step)
        except (BadRequest, NotFound, Refused) as exc:  # the backend refused this call: the reasoner can adapt
            result = ToolResult(ok=False, failure="backend_error", message=f"{exc.code.value}: {exc.message}")
        except Cancelled:
            raise
        except RpcError as exc:
            raise BackendDown(f"{call.name}: {exc.code.value}: {exc.message}") from None
        result.elapsed_s = round(time.monotonic() - t0, 3)
        return result

    # -- tools --------------------------------------------------------------------------------------

    def _perceive(self, call: ToolCall, step: int) -> ToolResult:
        reply = self.backends.perceive()
        self.latest_detections = list(reply.detections)
        self.messages = StepMessages(observation=reply.observation, detections=self.latest_detections)
        detections = [detection_json(d) for d in reply.detections]
        self.memory.record_detections(detections, step)
        state = robot_state_json(reply.observation)
        self._sense(state["is_grasped"])
        labels = ", ".join(d["label"] for d in detections) or "nothing"
        note = self._identify_held(detections, state["ee_position_m"])
        return ToolResult(
            ok=True,
            message=f"detected: {labels}{note}",
            data={"robot": state, "detections": detections},
            images=images_of(reply.observation),
        )

    def _pick(self, call: ToolCall, step: int) -> ToolResult:
        label = call.args["label"]
        result = self._action(self.backends.pick(label, self.latest_detections or None))
        if result.ok and result.data.get("is_grasped"):
            self.memory.holding = label
        else:
            self.memory.pick_failures[label] = self.memory.pick_failures.get(label, 0) + 1
        return result

    def _dropabove(self, call: ToolCall, step: int) -> ToolResult:
        request = tp.DropAboveRequest(detections=self.latest_detections or None, **call.args)
        held = self.memory.holding
        result = self._action(self.backends.drop_above(request))
        if result.ok and held:
            self.memory.placed.append(
                {"object": held, "target": call.args.get("target_label") or "position", "step": step}
            )
        return result

    def _vlarollout(self, call: ToolCall, step: int) -> ToolResult:
        reply = self.backends.rollout(call.args["subgoal"], self.rollout_steps)
        self.rollout_frames = dict(reply.frames)
        self.messages = StepMessages(observation=reply.observation)
        self.last_steps = reply.recorded
        state = robot_state_json(reply.observation)
        self._sense(state["is_grasped"])
        self.memory.pick_failures.clear()  # bidirectional fallback: TAMP may try again on a fresh scene
        ended = reply.failure.value if reply.failure else "the policy stopped"
        return ToolResult(
            ok=reply.failure is None or reply.failure.value == "step_budget_exhausted",
            failure=None
            if reply.failure is None or reply.failure.value == "step_budget_exhausted"
            else reply.failure.value,
            message=f"rollout ran {reply.steps} steps ({ended}); success unknown: Perceive to check",
            data={
                "robot": state,
                "steps": reply.steps,
                "success": None,
                "step_budget_exhausted": reply.failure is not None and reply.failure.value == "step_budget_exhausted",
            },
            images=images_of(reply.observation),
        )

    def _release(self, call: ToolCall, step: int) -> ToolResult:
        return self._action(self.backends.release())

    def _gohome(self, call: ToolCall, step: int) -> ToolResult:
        return self._action(self.backends.go_home())

    def _lookaway(self, call: ToolCall, step: int) -> ToolResult:
        return self._action(self.backends.look_away(call.args.get("wait_s", 0.0)))

    def _lookback(self, call: ToolCall, step: int) -> ToolResult:
        return self._action(
            self.backends.look_back(bool(call.args.get("verify_only", False)), call.args.get("wait_s", 0.0))
        )

    def _verifycandidate(self, call: ToolCall, step: int) -> ToolResult:
        reply = self.backends.verify_candidate(call.args["label"], call.args["query"])
        images = {"crop": reply.crop} if reply.crop is not None else {}
        return ToolResult(
            ok=True,
            message=f"{reply.answer}: {reply.reason}",
            data={"answer": reply.answer, "reason": reply.reason},
            images=images,
        )

    def _done(self, call: ToolCall, step: int) -> ToolResult:
        return ToolResult(ok=True, message="done")

    # -- helpers ------------------------------------------------------------------------------------

    def _identify_held(self, detections: list[dict[str, Any]], ee_position: list[float]) -> str:
        """While the sensor says grasped, the held object is the detection at the gripper.

        This is how a wrong-object grasp shows: Pick asked for the cup, but the object between the
        fingers is the mug. Returns a note for the result message ("" when nothing changed).
        """
        if not self.memory.is_grasped or not detections:
            return ""
        nearest = min(detections, key=lambda d: float(np.linalg.norm(np.subtract(d["centroid_m"], ee_position))))
        if float(np.linalg.norm(np.subtract(nearest["centroid_m"], ee_position))) > HELD_NEAR_GRIPPER_M:
            return ""
        before, self.memory.holding = self.memory.holding, nearest["label"]
        if before and before != nearest["label"]:
            return f"; the gripper holds the {nearest['label']}, not the {before}"
        return f"; holding the {nearest['label']}"

    def _sense(self, is_grasped: bool) -> None:
        self.memory.is_grasped = is_grasped
        if not is_grasped:
            self.memory.holding = None

    def _action(self, reply: tp.ActionResult) -> ToolResult:
        self.last_steps = reply.recorded
        self._sense(reply.is_grasped)
        self.messages = StepMessages(trajectory=reply.trajectory)
        failure = reply.failure.value if reply.failure is not None else None
        return ToolResult(
            ok=reply.success,
            failure=failure,
            message=reply.message or ("ok" if reply.success else failure or "failed"),
            data={"is_grasped": reply.is_grasped, "gripper_width_m": round(float(reply.gripper_width_m), 4)},
            images=dict(reply.images_after),
        )

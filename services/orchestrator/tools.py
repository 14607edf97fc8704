"""The tools the reasoner sees (paper, Appendix "Tool Schemas"; DESIGN.md section 3), and the
typed call and result every reasoner and backend exchange.

A :class:`ToolResult` is what the reasoner reads after each call: ``ok``, a typed ``failure``
(a :class:`~pigey_protocol.messages.common.FailureCode` value) or ``rule_violated`` (an invariant
refused the call before anything moved), a short ``message``, JSON-able ``data`` (robot state,
detections, grasp flags) and the newest ``images``.
"""

from __future__ import annotations

import dataclasses
import itertools
from typing import Any

import numpy as np

from .errors import ToolArgumentError

_ids = itertools.count(1)


@dataclasses.dataclass(frozen=True)
class ToolSpec:
    name: str
    description: str
    input_schema: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        return {"name": self.name, "description": self.description, "input_schema": self.input_schema}


def _schema(properties: dict[str, Any] | None = None, required: list[str] | None = None) -> dict[str, Any]:
    return {"type": "object", "properties": properties or {}, "required": required or [], "additionalProperties": False}


TOOLS: tuple[ToolSpec, ...] = (
    ToolSpec(
        "Perceive",
        "Observe the scene: wrist and exterior camera images, robot state (end-effector pose, gripper "
        "aperture, is_grasped) and the detected objects (label, centroid in metres in the robot base frame, "
        "extents, colour, visible fraction). Hidden objects are not detected. While the arm is in the "
        "look-away pose only the wrist view is returned; use LookBack(verify_only=true) for the exterior view.",
        _schema(),
    ),
    ToolSpec(
        "Pick",
        "Grasp a detected object with the TAMP backend (grasp synthesis on its perceived geometry, IK, "
        "collision-free motion, close, lift). Succeeds only if the gripper sensor confirms the grasp.",
        _schema(
            {"label": {"type": "string", "description": "An exact object label from the most recent Perceive."}},
            ["label"],
        ),
    ),
    ToolSpec(
        "DropAbove",
        "Place the currently held object. Either target_label OR all three of abs_x, abs_y, abs_z. RELATIVE "
        "mode: target_label (+ optional dx_m, dy_m): drop above that object's centroid plus the offset. "
        "ABSOLUTE mode: abs_x, abs_y, abs_z (metres, robot base frame).",
        _schema(
            {
                "target_label": {
                    "type": "string",
                    "description": "Required in RELATIVE mode: an exact label from the latest Perceive.",
                },
                "dx_m": {"type": "number"},
                "dy_m": {"type": "number"},
                "abs_x": {"type": "number", "description": "Required (with abs_y, abs_z) in ABSOLUTE mode."},
                "abs_y": {"type": "number"},
                "abs_z": {"type": "number"},
            }
        ),
    ),
    ToolSpec(
        "VLARollout",
        "Execute a short concrete manipulation subgoal with the visuomotor policy (e.g. 'put the red cup on "
        "the plate'). It reports no success of its own: Perceive afterwards to check.",
        _schema(
            {"subgoal": {"type": "string", "description": "A short concrete command naming the objects."}}, ["subgoal"]
        ),
    ),
    ToolSpec("Release", "Open the gripper unconditionally (recovery if the wrong object was grasped).", _schema()),
    ToolSpec("GoHome", "Return the arm to its home pose without changing the objects.", _schema()),
    ToolSpec(
        "VerifyCandidate",
        "Check whether a detected object matches a description (colour, size, category, empty or not); "
        "answers yes, no or unsure with a reason.",
        _schema(
            {
                "label": {"type": "string", "description": "An exact label from the latest Perceive."},
                "query": {"type": "string", "description": "e.g. 'is it the small green bowl?'"},
            },
            ["label", "query"],
        ),
    ),
    ToolSpec(
        "LookAway",
        "Rotate the arm so the wrist camera faces away from the table and hold the pose (for tasks where the "
        "agent must not watch a scene change).",
        _schema({"wait_s": {"type": "number", "minimum": 0, "maximum": 600}}),
    ),
    ToolSpec(
        "LookBack",
        "verify_only=true: wait wait_s seconds, then return the exterior image while the wrist stays turned "
        "away (poll until the scene is uncovered). verify_only=false: move back to the capture pose.",
        _schema({"verify_only": {"type": "boolean"}, "wait_s": {"type": "number", "minimum": 0, "maximum": 600}}),
    ),
    ToolSpec(
        "Done",
        "Signal that the task is complete. Call Perceive immediately beforehand to verify the goal.",
        _schema(),
    ),
)
TOOLS_BY_NAME: dict[str, ToolSpec] = {t.name: t for t in TOOLS}


@dataclasses.dataclass(frozen=True)
class ToolCall:
    name: str
    args: dict[str, Any] = dataclasses.field(default_factory=dict)
    id: str = dataclasses.field(default_factory=lambda: f"call_{next(_ids)}")

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "name": self.name, "args": self.args}


@dataclasses.dataclass
class ToolResult:
    ok: bool
    message: str = ""
    failure: str | None = None  # a FailureCode value
    rule_violated: str | None = None  # the invariant that refused the call
    data: dict[str, Any] = dataclasses.field(default_factory=dict)
    images: dict[str, np.ndarray] = dataclasses.field(default_factory=dict)
    elapsed_s: float = 0.0

    def to_json(self) -> dict[str, Any]:
        """Everything but the images (those go to files and to image-capable reasoners)."""
        out: dict[str, Any] = {"ok": self.ok, "message": self.message}
        if self.failure:
            out["failure"] = self.failure
        if self.rule_violated:
            out["rule_violated"] = self.rule_violated
        out.update(self.data)
        return out


_TYPES = {"string": str, "number": (int, float), "boolean": bool}


def validate(call: ToolCall) -> ToolCall:
    """``call`` with arguments checked against its tool's schema (numbers as float).

    Raises :class:`ToolArgumentError` naming the tool, the argument and what was expected.
    """
    spec = TOOLS_BY_NAME.get(call.name)
    if spec is None:
        raise ToolArgumentError(f"unknown tool {call.name!r}; tools: {', '.join(TOOLS_BY_NAME)}")
    if not isinstance(call.args, dict):
        raise ToolArgumentError(f"{call.name}: arguments must be an object, got {type(call.args).__name__}")
    props = spec.input_schema["properties"]
    unknown = sorted(set(call.args) - set(props))
    if unknown:
        raise ToolArgumentError(f"{call.name}: unknown argument {unknown[0]!r}; accepted: {', '.join(props) or 'none'}")
    missing = [k for k in spec.input_schema["required"] if k not in call.args]
    if missing:
        raise ToolArgumentError(f"{call.name}: missing required argument {missing[0]!r}")
    args: dict[str, Any] = {}
    for key, value in call.args.items():
        kind = props[key]["type"]
        if value is None:
            continue
        if not isinstance(value, _TYPES[kind]) or (kind == "number" and isinstance(value, bool)):
            raise ToolArgumentError(f"{call.name}: {key!r} must be a {kind}, got {value!r}")
        if kind == "number":
            value = float(value)
            if not np.isfinite(value):
                raise ToolArgumentError(f"{call.name}: {key!r} must be finite")
            lo, hi = props[key].get("minimum"), props[key].get("maximum")
            if (lo is not None and value < lo) or (hi is not None and value > hi):
                raise ToolArgumentError(f"{call.name}: {key!r} must be in [{lo}, {hi}], got {value}")
        if kind == "string" and not value.strip():
            raise ToolArgumentError(f"{call.name}: {key!r} must not be empty")
        args[key] = value
    if call.name == "DropAbove":
        absolute = [k in args for k in ("abs_x", "abs_y", "abs_z")]
        if any(absolute) and not all(absolute):
            raise ToolArgumentError("DropAbove: absolute mode needs all of abs_x, abs_y, abs_z")
        if not any(absolute) and "target_label" not in args:
            raise ToolArgumentError(
                "DropAbove: give target_label (relative mode) or abs_x, abs_y, abs_z (absolute mode)"
            )
    return dataclasses.replace(call, args=args)

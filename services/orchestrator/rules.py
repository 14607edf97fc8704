"""The invariants of DESIGN.md section 3, enforced in code before a tool runs (and one after).

Each refusal names its rule, so the reasoner can read why and act on it; nothing moves when a
call is refused. The rules read only the episode memory.
"""

from __future__ import annotations

import dataclasses

from .memory import EpisodeMemory
from .tools import ToolCall, ToolResult

PICK_FAILURES_BEFORE_VLA = 2


@dataclasses.dataclass(frozen=True)
class Violation:
    rule: str
    message: str


LABELLED_ARGS = {"Pick": "label", "DropAbove": "target_label", "VerifyCandidate": "label"}


def check(call: ToolCall, memory: EpisodeMemory) -> Violation | None:
    """The first rule ``call`` breaks, or None."""
    if memory.last_failed and call.name != "Perceive":
        return Violation(
            "perceive_required_after_failure", "the last call failed: call Perceive to see the scene as it is now"
        )
    if call.name == "Done" and memory.last_tool != "Perceive":
        return Violation("perceive_required_before_done", "call Perceive immediately before Done to verify the goal")
    key = LABELLED_ARGS.get(call.name)
    if key and key in call.args and call.args[key] not in memory.latest_labels:
        known = ", ".join(sorted(memory.latest_labels)) or "none (call Perceive first)"
        return Violation(
            "unknown_label", f"{call.args[key]!r} is not a label from the latest Perceive; labels: {known}"
        )
    if call.name == "DropAbove" and not (memory.holding or memory.is_grasped):
        return Violation("not_holding", "nothing is held (the gripper sensor reads empty): Pick something first")
    if call.name == "Pick":
        if memory.holding or memory.is_grasped:
            held = memory.holding or "an object"
            return Violation("already_holding", f"already holding {held}: DropAbove or Release it first")
        failures = memory.pick_failures.get(call.args["label"], 0)
        if failures >= PICK_FAILURES_BEFORE_VLA:
            return Violation(
                "escalate_to_vla",
                f"Pick of {call.args['label']!r} failed {failures} times: use VLARollout with a short subgoal",
            )
    return None


def apply_grasp_sensor(call: ToolCall, result: ToolResult) -> ToolResult:
    """A Pick the backend calls a success while the gripper sensor reads empty is a failure."""
    if call.name == "Pick" and result.ok and not result.data.get("is_grasped", False):
        result.ok = False
        result.failure = "grasp_empty"
        result.message = "the backend reported success but the gripper sensor says nothing is held"
    return result
